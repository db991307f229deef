//! Reading the application's vertex arrays (§2.8) into glimmer's [`ArrayData`].
//!
//! All reads are unaligned-safe and bounded by the element range the draw call uses; the
//! pointers themselves are the application's promise, as in any GL.

use glimmer::{gl, ArrayData, Vec3, Vec4};

use crate::client_state::{ArrayPointer, ClientArrays};
use crate::convert;

/// How integer components become floats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// Positions (and texture coordinates): the integer value itself.
    Unnormalized,
    /// Colours and normals from glDrawArrays / glDrawElements: llvmpipe's SNORM / UNORM fetch.
    ArrayNormalized,
    /// Colours and normals through glArrayElement: the immediate-mode Table 2.9 rule.
    ImmediateNormalized,
}

/// Call `emit(i, components)` for elements `first..first + count` of `a` (`size` components
/// each, at most 4), converted by `rule`.
///
/// # Safety
/// `a.ptr` must be readable for every element in the range (the application's promise).
pub unsafe fn for_each_element(a: &ArrayPointer, first: usize, count: usize, rule: Rule, mut emit: impl FnMut(usize, &[f32])) {
    let size = (a.size.clamp(1, 4)) as usize;
    let stride = a.byte_stride();
    let base = a.ptr as *const u8;
    // One loop per component count: with the count a constant, each element is read in one
    // load and its components stay in registers. (With the count a variable, each element
    // was copied by a `memcpy` call into a buffer that was then read as one vector: a load
    // that cannot be forwarded from the copy's narrower stores, half of this function's time
    // on glDrawElements of 3-float positions and normals.)
    macro_rules! walk {
        ($t:ty, $conv:expr) => {{
            let conv = $conv;
            // SAFETY: the caller's promise.
            unsafe {
                match size {
                    1 => walk_elements::<$t, 1>(base, stride, first, count, conv, &mut emit),
                    2 => walk_elements::<$t, 2>(base, stride, first, count, conv, &mut emit),
                    3 => walk_elements::<$t, 3>(base, stride, first, count, conv, &mut emit),
                    _ => walk_elements::<$t, 4>(base, stride, first, count, conv, &mut emit),
                }
            }
        }};
    }
    use Rule::*;
    match (a.ty, rule) {
        (gl::FLOAT, _) => walk!(f32, |x: f32| x),
        (gl::DOUBLE, _) => walk!(f64, |x: f64| x as f32),
        (gl::BYTE, Unnormalized) => walk!(i8, |x: i8| x as f32),
        (gl::BYTE, ArrayNormalized) => walk!(i8, convert::snorm8),
        (gl::BYTE, ImmediateNormalized) => walk!(i8, convert::byte_to_float),
        (gl::UNSIGNED_BYTE, Unnormalized) => walk!(u8, |x: u8| x as f32),
        (gl::UNSIGNED_BYTE, _) => walk!(u8, convert::ubyte_to_float),
        (gl::SHORT, Unnormalized) => walk!(i16, |x: i16| x as f32),
        (gl::SHORT, ArrayNormalized) => walk!(i16, convert::snorm16),
        (gl::SHORT, ImmediateNormalized) => walk!(i16, convert::short_to_float),
        (gl::UNSIGNED_SHORT, Unnormalized) => walk!(u16, |x: u16| x as f32),
        (gl::UNSIGNED_SHORT, _) => walk!(u16, convert::ushort_to_float),
        (gl::INT, Unnormalized) => walk!(i32, |x: i32| x as f32),
        (gl::INT, ArrayNormalized) => walk!(i32, convert::snorm32),
        (gl::INT, ImmediateNormalized) => walk!(i32, convert::int_to_float),
        (gl::UNSIGNED_INT, Unnormalized) => walk!(u32, |x: u32| x as f32),
        (gl::UNSIGNED_INT, ArrayNormalized) => walk!(u32, convert::unorm32_fetch),
        (gl::UNSIGNED_INT, _) => walk!(u32, convert::uint_to_float),
        _ => {}
    }
}

/// [`for_each_element`]'s loop for elements of `N` components of type `T` from `base`,
/// `stride` bytes apart.
///
/// # Safety
/// Elements `first..first + count` must be readable (`N` values of `T` each, unaligned).
#[inline(always)]
unsafe fn walk_elements<T: Copy, const N: usize>(
    base: *const u8,
    stride: usize,
    first: usize,
    count: usize,
    conv: impl Fn(T) -> f32,
    emit: &mut impl FnMut(usize, &[f32]),
) {
    for i in 0..count {
        // SAFETY: the caller guarantees the element lies in the application's array.
        let raw = unsafe { std::ptr::read_unaligned(base.add((first + i) * stride) as *const [T; N]) };
        let mut v = [0f32; 4];
        for (out, &x) in v.iter_mut().zip(raw.iter()) {
            *out = conv(x);
        }
        emit(i, &v[..N]);
    }
}

/// A position with GL's defaults for missing components: z = 0, w = 1.
#[inline]
pub fn position(v: &[f32]) -> Vec4 {
    Vec4::new(v[0], v.get(1).copied().unwrap_or(0.0), v.get(2).copied().unwrap_or(0.0), v.get(3).copied().unwrap_or(1.0))
}

/// A colour with alpha 1 when the array has three components.
#[inline]
pub fn color(v: &[f32]) -> Vec4 {
    Vec4::new(v[0], v.get(1).copied().unwrap_or(0.0), v.get(2).copied().unwrap_or(0.0), v.get(3).copied().unwrap_or(1.0))
}

/// The vertices `first..first + count` of the enabled arrays, as glDrawArrays draws them,
/// written into the (emptied) buffers of `reuse` (`Context::reusable_array_buffers`). None
/// when the vertex array is disabled (nothing is drawn then).
///
/// # Safety
/// Every enabled array must be readable for the range.
pub unsafe fn fetch(arrays: &ClientArrays, first: usize, count: usize, reuse: ArrayData) -> Option<ArrayData> {
    if !arrays.vertex.active() {
        return None;
    }
    let ArrayData { mut positions, normals, colors, edge_flags } = reuse;
    positions.clear();
    positions.reserve(count);
    let mut data = ArrayData { positions, ..ArrayData::default() };
    unsafe {
        for_each_element(&arrays.vertex, first, count, Rule::Unnormalized, |_, v| data.positions.push(position(v)));
        if arrays.normal.active() {
            let mut normals = emptied(normals, count);
            let n = ArrayPointer { size: 3, ..arrays.normal };
            for_each_element(&n, first, count, Rule::ArrayNormalized, |_, v| normals.push(Vec3::new(v[0], v[1], v[2])));
            data.normals = Some(normals);
        }
        if arrays.color.active() {
            let mut colors = emptied(colors, count);
            for_each_element(&arrays.color, first, count, Rule::ArrayNormalized, |_, v| colors.push(color(v)));
            data.colors = Some(colors);
        }
        if arrays.edge_flag.active() {
            let stride = arrays.edge_flag.byte_stride().max(1);
            let base = arrays.edge_flag.ptr as *const u8;
            let mut flags = emptied(edge_flags, count);
            flags.extend((0..count).map(|i| *base.add((first + i) * stride) != 0));
            data.edge_flags = Some(flags);
        }
    }
    Some(data)
}

/// `v` (or a new vector) emptied, with room for `n` values.
fn emptied<T>(v: Option<Vec<T>>, n: usize) -> Vec<T> {
    let mut v = v.unwrap_or_default();
    v.clear();
    v.reserve(n);
    v
}

/// The secondary colours of elements `first..first + count` (llvmpipe's vertex-fetch
/// conversion, as for colours), if the secondary colour array is enabled.
///
/// # Safety
/// The secondary colour array must be readable for the range.
pub unsafe fn fetch_secondary(arrays: &ClientArrays, first: usize, count: usize) -> Option<Vec<Vec4>> {
    let a = &arrays.secondary_color;
    if !a.active() {
        return None;
    }
    let mut out = Vec::with_capacity(count);
    // SAFETY: the caller's promise.
    unsafe { for_each_element(a, first, count, Rule::ArrayNormalized, |_, v| out.push(color(v))) };
    Some(out)
}

/// Read `count` indices of type `ty` (UNSIGNED_BYTE / SHORT / INT) from `indices`, into the
/// (emptied) buffer `reuse`.
///
/// # Safety
/// `indices` must hold `count` values of `ty`.
pub unsafe fn read_indices(ty: u32, indices: *const std::ffi::c_void, count: usize, reuse: Vec<u32>) -> Option<Vec<u32>> {
    let mut out = emptied(Some(reuse), count);
    unsafe {
        match ty {
            gl::UNSIGNED_BYTE => {
                let p = indices as *const u8;
                out.extend((0..count).map(|i| *p.add(i) as u32));
            }
            gl::UNSIGNED_SHORT => {
                let p = indices as *const u16;
                out.extend((0..count).map(|i| std::ptr::read_unaligned(p.add(i)) as u32));
            }
            gl::UNSIGNED_INT => {
                let p = indices as *const u32;
                out.extend((0..count).map(|i| std::ptr::read_unaligned(p.add(i))));
            }
            _ => return None,
        }
    }
    Some(out)
}
