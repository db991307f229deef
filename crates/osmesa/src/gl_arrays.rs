//! Vertex arrays (§2.8): the pointer calls, client enables, glDrawArrays / glDrawElements /
//! glArrayElement / glInterleavedArrays, and glPushClientAttrib / glPopClientAttrib.

#![allow(non_snake_case)]

use std::ffi::c_void;

use glimmer::{gl, GlError, GlResult};

use crate::array_fetch::{self, for_each_element, Rule};
use crate::client_state::{ArrayPointer, ClientArrays};
use crate::current::with_current;
use crate::os_context::OsContext;
use crate::types::*;

/// Run a client-state change with GL's error handling (recorded in the Context).
pub(crate) fn client_call(f: impl FnOnce(&mut OsContext) -> GlResult) {
    with_current(|os| {
        if os.gl.is_none() {
            return;
        }
        if let Err(e) = f(os)
            && let Some(gl) = os.gl.as_mut()
        {
            gl.gl_record_error(e);
        }
    })
}

pub(crate) fn set_pointer(a: &mut ArrayPointer, size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    a.size = size;
    a.ty = ty;
    a.stride = stride;
    a.ptr = ptr;
}

/// §2.8 checks: size (INVALID_VALUE), type (INVALID_ENUM), stride (INVALID_VALUE). Every
/// client-state call checks Begin/End before them (Mesa 22.3.6: INVALID_OPERATION, no change).
pub(crate) fn check(size_ok: bool, type_ok: bool, stride: GLsizei) -> GlResult {
    if !size_ok {
        return Err(GlError::InvalidValue);
    }
    if !type_ok {
        return Err(GlError::InvalidEnum);
    }
    if stride < 0 {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check((2..=4).contains(&size), matches!(type_, gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE), stride)?;
        set_pointer(&mut os.client.arrays.vertex, size, type_, stride, ptr);
        Ok(())
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check(true, matches!(type_, gl::BYTE | gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE), stride)?;
        set_pointer(&mut os.client.arrays.normal, 3, type_, stride, ptr);
        Ok(())
    })
}
/// The component types of colour arrays (glColorPointer, glSecondaryColorPointer).
pub(crate) fn is_color_type(type_: GLenum) -> bool {
    matches!(
        type_,
        gl::BYTE | gl::UNSIGNED_BYTE | gl::SHORT | gl::UNSIGNED_SHORT | gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::DOUBLE
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check((3..=4).contains(&size), is_color_type(type_), stride)?;
        set_pointer(&mut os.client.arrays.color, size, type_, stride, ptr);
        Ok(())
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check(true, matches!(type_, gl::UNSIGNED_BYTE | gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE), stride)?;
        set_pointer(&mut os.client.arrays.index, 1, type_, stride, ptr);
        Ok(())
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check(true, true, stride)?;
        set_pointer(&mut os.client.arrays.edge_flag, 1, gl::UNSIGNED_BYTE, stride, ptr);
        Ok(())
    })
}

fn set_client_state(cap: GLenum, on: bool) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        let a = os.client.arrays.by_cap(cap).ok_or(GlError::InvalidEnum)?;
        a.enabled = on;
        Ok(())
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    set_client_state(cap, true);
}
#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    set_client_state(cap, false);
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        os.client.push(mask)
    });
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    client_call(|os| {
        check_outside_begin_end(os)?;
        os.client.pop()
    });
}

/// §2.8 validation shared by the draw calls, in Mesa 22.3.6's order: Begin/End
/// (INVALID_OPERATION), then a negative count (INVALID_VALUE, before a bad mode: Mesa reports
/// glDrawArrays(0x20, 0, -1) as INVALID_VALUE), then the mode (INVALID_ENUM).
pub(crate) fn check_draw(os: &OsContext, mode: GLenum, count: GLsizei) -> GlResult {
    check_outside_begin_end(os)?;
    if count < 0 {
        return Err(GlError::InvalidValue);
    }
    check_mode(mode)
}

pub(crate) fn check_outside_begin_end(os: &OsContext) -> GlResult {
    if os.gl.as_ref().is_some_and(|gl| gl.gl_inside_begin_end()) {
        return Err(GlError::InvalidOperation);
    }
    Ok(())
}

pub(crate) fn check_mode(mode: GLenum) -> GlResult {
    if mode > gl::POLYGON { Err(GlError::InvalidEnum) } else { Ok(()) }
}

pub(crate) fn check_index_type(type_: GLenum) -> GlResult {
    if matches!(type_, gl::UNSIGNED_BYTE | gl::UNSIGNED_SHORT | gl::UNSIGNED_INT) { Ok(()) } else { Err(GlError::InvalidEnum) }
}

/// Run a draw call. Outside display-list compilation `now` validates it and its error is
/// recorded at once (nothing drawn). While a list is compiled, Mesa 22.3.6 (vbo_save) checks
/// `in_list` instead — in another order, with other codes — and stores the error in the list
/// (raised whenever the list is called, and at once in COMPILE_AND_EXECUTE); the draw is then
/// not compiled.
pub(crate) fn draw_call(
    now: impl FnOnce(&OsContext) -> GlResult,
    in_list: impl FnOnce(&OsContext) -> GlResult,
    draw: impl FnOnce(&mut OsContext),
) {
    with_current(|os| {
        let Some(gl) = os.gl.as_ref() else { return };
        let compiling = gl.gl_is_compiling_list();
        let result = if compiling { in_list(os) } else { now(os) };
        match result {
            Ok(()) => draw(os),
            Err(e) => {
                if let Some(gl) = os.gl.as_mut() {
                    if compiling { gl.gl_compile_error(e) } else { gl.gl_record_error(e) }
                }
            }
        }
    })
}

/// Mesa's list-compile checks of glDrawArrays / glDrawElements: Begin/End, then the mode
/// before the count (the reverse of the immediate checks).
pub(crate) fn check_draw_in_list(os: &OsContext, mode: GLenum, count: GLsizei) -> GlResult {
    check_outside_begin_end(os)?;
    check_mode(mode)?;
    if count < 0 {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    draw_call(
        |os| check_draw(os, mode, count),
        |os| check_draw_in_list(os, mode, count),
        |os| draw_arrays_checked(os, mode, first, count),
    )
}

/// glDrawArrays after validation.
pub(crate) fn draw_arrays_checked(os: &mut OsContext, mode: GLenum, first: GLint, count: GLsizei) {
    // Mesa 22.3.6 raises no error for a negative `first` (GL 1.x has none); nothing is drawn.
    if count <= 0 || first < 0 {
        return;
    }
    let (first, count) = (first as usize, count as usize);
    let Some(reuse) = os.gl.as_mut().map(|gl| gl.reusable_array_data()) else { return };
    // SAFETY: the application promises its enabled arrays hold `first + count` elements.
    if let Some(data) = unsafe { array_fetch::fetch(&os.client.arrays, first, count, reuse) }
        && let Some(gl) = os.gl.as_mut()
    {
        let secondary = unsafe { array_fetch::fetch_secondary(&os.client.arrays, first, count) };
        gl.gl_draw_array_data_with_secondary(mode, data, secondary, None);
    }
}

/// Only the index range the call uses is fetched; the indices are rebased onto it.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    draw_call(
        |os| {
            check_draw(os, mode, count)?;
            check_index_type(type_)
        },
        |os| check_draw_elements_in_list(os, mode, count, type_),
        // SAFETY: the application promises `indices` holds `count` values of `type_`.
        |os| unsafe { draw_elements_checked(os, mode, count, type_, indices) },
    )
}

/// Mesa's list-compile checks of glDrawElements: as for glDrawArrays, then a bad index type,
/// which Mesa 22.3.6 stores as INVALID_VALUE (not INVALID_ENUM) in the list.
pub(crate) fn check_draw_elements_in_list(os: &OsContext, mode: GLenum, count: GLsizei, type_: GLenum) -> GlResult {
    check_draw_in_list(os, mode, count)?;
    check_index_type(type_).map_err(|_| GlError::InvalidValue)
}

/// glDrawElements after validation. A NULL `indices` draws nothing (no element buffer exists).
///
/// # Safety
/// `indices` must hold `count` values of `type_`, and the arrays every element they name.
pub(crate) unsafe fn draw_elements_checked(os: &mut OsContext, mode: GLenum, count: GLsizei, type_: GLenum, indices: *const c_void) {
    if count <= 0 || indices.is_null() {
        return;
    }
    let Some(gl) = os.gl.as_mut() else { return };
    let (reuse, reuse_indices) = (gl.reusable_array_data(), gl.reusable_indices());
    // SAFETY: the caller's promise.
    let Some(mut idx) = (unsafe { array_fetch::read_indices(type_, indices, count as usize, reuse_indices) }) else {
        return;
    };
    let (lo, hi) = idx.iter().fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)));
    let span = (hi - lo) as usize + 1;
    // SAFETY: the arrays hold every element the indices name.
    if let Some(data) = unsafe { array_fetch::fetch(&os.client.arrays, lo as usize, span, reuse) } {
        for i in &mut idx {
            *i -= lo;
        }
        // SAFETY: as for the other arrays.
        let secondary = unsafe { array_fetch::fetch_secondary(&os.client.arrays, lo as usize, span) };
        if let Some(gl) = os.gl.as_mut() {
            gl.gl_draw_array_data_with_secondary(mode, data, secondary, Some(idx));
        }
    }
}

/// glArrayElement: the current-attribute calls of element `i` of each enabled array, then
/// the vertex (§2.8). Mesa converts through the immediate-mode calls, so colours and normals
/// take the Table 2.9 rule here, unlike glDrawArrays.
#[unsafe(no_mangle)]
pub extern "C" fn glArrayElement(i: GLint) {
    client_call(|os| {
        if i < 0 {
            return Err(GlError::InvalidValue);
        }
        let arrays: ClientArrays = os.client.arrays;
        let Some(gl) = os.gl.as_mut() else { return Ok(()) };
        let i = i as usize;
        // SAFETY (all reads): the application promises element `i` exists in each enabled array.
        unsafe {
            if arrays.edge_flag.active() {
                let p = arrays.edge_flag.ptr as *const u8;
                gl.gl_edge_flag(*p.add(i * arrays.edge_flag.byte_stride().max(1)) != 0);
            }
            if arrays.normal.active() {
                let n = ArrayPointer { size: 3, ..arrays.normal };
                for_each_element(&n, i, 1, Rule::ImmediateNormalized, |_, v| gl.gl_normal3f(v[0], v[1], v[2]));
            }
            if arrays.color.active() {
                for_each_element(&arrays.color, i, 1, Rule::ImmediateNormalized, |_, v| {
                    let c = array_fetch::color(v);
                    gl.gl_color4f(c.x, c.y, c.z, c.w)
                });
            }
            if arrays.secondary_color.active() {
                // Mesa: a 4-component array sets the current secondary alpha too.
                for_each_element(&arrays.secondary_color, i, 1, Rule::ImmediateNormalized, |_, v| {
                    let c = array_fetch::color(v);
                    gl.gl_secondary_color4f(c.x, c.y, c.z, c.w)
                });
            }
            for (unit, tc) in arrays.tex_coords.iter().enumerate() {
                if tc.active() {
                    let target = gl::TEXTURE0 + unit as u32;
                    for_each_element(tc, i, 1, Rule::Unnormalized, |_, v| {
                        let c = array_fetch::position(v);
                        gl.gl_multi_tex_coord4f(target, c.x, c.y, c.z, c.w)
                    });
                }
            }
            if arrays.index.active() {
                for_each_element(&arrays.index, i, 1, Rule::Unnormalized, |_, v| gl.gl_indexf(v[0]));
            }
            if arrays.vertex.active() {
                for_each_element(&arrays.vertex, i, 1, Rule::Unnormalized, |_, v| {
                    let p = array_fetch::position(v);
                    gl.gl_vertex4f(p.x, p.y, p.z, p.w)
                });
            }
        }
        Ok(())
    })
}

/// One row of Table 2.5: texture / colour / normal presence and sizes, the colour type,
/// the offsets of colour, normal and vertex, and the packed stride, in bytes.
struct Interleaved {
    tex: Option<i32>,
    color: Option<(i32, GLenum)>,
    normal: bool,
    vertex: i32,
    pc: usize,
    pn: usize,
    pv: usize,
    s: usize,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    const F: usize = 4; // sizeof(GLfloat)
    const C: usize = 4; // 4 unsigned bytes, rounded up to a multiple of F
    let ub = Some((4, gl::UNSIGNED_BYTE));
    let f3 = Some((3, gl::FLOAT));
    let f4 = Some((4, gl::FLOAT));
    let row = |tex, color, normal, vertex, pc, pn, pv, s| Interleaved { tex, color, normal, vertex, pc, pn, pv, s };
    Some(match format {
        gl::V2F => row(None, None, false, 2, 0, 0, 0, 2 * F),
        gl::V3F => row(None, None, false, 3, 0, 0, 0, 3 * F),
        gl::C4UB_V2F => row(None, ub, false, 2, 0, 0, C, C + 2 * F),
        gl::C4UB_V3F => row(None, ub, false, 3, 0, 0, C, C + 3 * F),
        gl::C3F_V3F => row(None, f3, false, 3, 0, 0, 3 * F, 6 * F),
        gl::N3F_V3F => row(None, None, true, 3, 0, 0, 3 * F, 6 * F),
        gl::C4F_N3F_V3F => row(None, f4, true, 3, 0, 4 * F, 7 * F, 10 * F),
        gl::T2F_V3F => row(Some(2), None, false, 3, 0, 0, 2 * F, 5 * F),
        gl::T4F_V4F => row(Some(4), None, false, 4, 0, 0, 4 * F, 8 * F),
        gl::T2F_C4UB_V3F => row(Some(2), ub, false, 3, 2 * F, 0, C + 2 * F, C + 5 * F),
        gl::T2F_C3F_V3F => row(Some(2), f3, false, 3, 2 * F, 0, 5 * F, 8 * F),
        gl::T2F_N3F_V3F => row(Some(2), None, true, 3, 0, 2 * F, 5 * F, 8 * F),
        gl::T2F_C4F_N3F_V3F => row(Some(2), f4, true, 3, 2 * F, 6 * F, 9 * F, 12 * F),
        gl::T4F_C4F_N3F_V4F => row(Some(4), f4, true, 4, 4 * F, 8 * F, 11 * F, 15 * F),
        _ => return None,
    })
}

/// glInterleavedArrays (§2.8, Table 2.5). Texture coordinates are set up like the others
/// but not drawn (glimmer has no texturing).
#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let t = interleaved(format).ok_or(GlError::InvalidEnum)?;
        let s = if stride == 0 { t.s as i32 } else { stride };
        let base = pointer as *const u8;
        let at = |off: usize| base.wrapping_add(off) as *const c_void;
        let a = &mut os.client.arrays;
        a.edge_flag.enabled = false;
        a.index.enabled = false;
        // The client-active unit's array (Mesa).
        a.tex_coord_mut().enabled = t.tex.is_some();
        if let Some(size) = t.tex {
            set_pointer(a.tex_coord_mut(), size, gl::FLOAT, s, at(0));
        }
        a.color.enabled = t.color.is_some();
        if let Some((size, ty)) = t.color {
            set_pointer(&mut a.color, size, ty, s, at(t.pc));
        }
        a.normal.enabled = t.normal;
        if t.normal {
            set_pointer(&mut a.normal, 3, gl::FLOAT, s, at(t.pn));
        }
        a.vertex.enabled = true;
        set_pointer(&mut a.vertex, t.vertex, gl::FLOAT, s, at(t.pv));
        Ok(())
    })
}

/// glGetPointerv for the array pointers (§6.1.11).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    let found = with_current(|os| {
        let gl = os.gl.as_mut()?;
        let a = &os.client.arrays;
        let p = match pname {
            gl::VERTEX_ARRAY_POINTER => a.vertex.ptr,
            gl::NORMAL_ARRAY_POINTER => a.normal.ptr,
            gl::COLOR_ARRAY_POINTER => a.color.ptr,
            crate::client_state::SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.ptr,
            gl::INDEX_ARRAY_POINTER => a.index.ptr,
            gl::TEXTURE_COORD_ARRAY_POINTER => a.tex_coord().ptr,
            gl::EDGE_FLAG_ARRAY_POINTER => a.edge_flag.ptr,
            _ => {
                gl.gl_record_error(GlError::InvalidEnum);
                return None;
            }
        };
        Some(p as usize)
    });
    if let (Some(p), false) = (found, params.is_null()) {
        // SAFETY: GL contract: `params` has room for one pointer.
        unsafe { params.write_unaligned(p as *mut GLvoid) };
    }
}
