//! The fragment stage on x86-64 with AVX-512, 16 pixels per step, for the AVX-512 kernels:
//! small triangles in 4×4 blocks ([`crate::avx512_block`]) and the span walk's rows
//! ([`shade_row16`]).
//!
//! Every value is computed by the operations of the AVX2 fragment stage
//! ([`crate::avx2_fragment`]) in the same order, which are the portable span shader's, so all
//! kernels draw identical pixels (tested in span.rs against the portable span walk). Lane
//! masks carry coverage and the depth test, and masked loads and stores touch only the
//! pixels drawn: where the colour mask lets every channel through, the stored colours are not
//! read. What it does not handle (blending, secondary-colour planes, 32-bit depth)
//! [`WideShader::new`] declines, and the caller takes the AVX2 kernels.

use core::arch::x86_64::*;

use crate::interp::{COLOR, Interp, W, Z};
use crate::span::{BandTarget, PrimShader, SpanColor, Sum};
use glimmer_state::DepthFunc;

/// Where the fragments' colours come from (the cases this stage handles).
#[derive(Clone, Copy)]
enum WideColor {
    Constant(u32),
    /// Perspective-correct planes, with `bias·(1/w)` added to each RGB channel when some.
    Perspective(Option<f32>),
}

/// The depth stage: test, write, and whether the buffer has 24 bits (else 16).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) struct WideDepth {
    pub func: DepthFunc,
    pub write: bool,
    pub z24: bool,
}

impl WideDepth {
    /// GL's default test with writes on a 24-bit buffer (OSMesa's usual one).
    pub(crate) const LESS: WideDepth = WideDepth { func: DepthFunc::Less, write: true, z24: true };
    /// As [`WideDepth::LESS`], for GL_LEQUAL.
    pub(crate) const LEQUAL: WideDepth = WideDepth { func: DepthFunc::Lequal, write: true, z24: true };
}

/// The per-primitive decisions of the 16-lane fragment stage.
pub(crate) struct WideShader<'s> {
    pub s: &'s PrimShader<'s>,
    color: WideColor,
    pub depth: Option<WideDepth>,
}

impl<'s> WideShader<'s> {
    /// The fragment stage of `s`, or None for what it does not handle.
    #[inline]
    pub(crate) fn new(s: &'s PrimShader<'s>) -> Option<WideShader<'s>> {
        if !s.state.vector || s.state.blend.is_some() {
            return None;
        }
        let color = match s.color {
            SpanColor::Constant(c) => WideColor::Constant(c),
            SpanColor::Perspective(Sum::None) => WideColor::Perspective(None),
            SpanColor::Perspective(Sum::Bias(b)) => WideColor::Perspective(Some(b)),
            SpanColor::Perspective(Sum::Planes(_)) => return None,
        };
        let depth = match s.depth {
            None => None,
            Some((func, write)) => match s.depth_bits {
                16 => Some(WideDepth { func, write, z24: false }),
                24 => Some(WideDepth { func, write, z24: true }),
                _ => return None,
            },
        };
        Some(WideShader { s, color, depth })
    }

    /// The packed constant colour (flat shading, points), or 0 for smooth colours.
    #[inline]
    pub(crate) fn constant_color(&self) -> u32 {
        match self.color {
            WideColor::Constant(c) => c,
            WideColor::Perspective(_) => 0,
        }
    }

    /// Whether `other` (a primitive drawn with the same fragment state) shades as this one
    /// does but for its planes and constant colour: the lanes of both can be shaded together
    /// (see [`TwoPrimitives`]).
    #[inline]
    pub(crate) fn shades_like(&self, other: &WideShader) -> bool {
        let same_color = match (self.color, other.color) {
            (WideColor::Constant(_), WideColor::Constant(_)) => true,
            (WideColor::Perspective(a), WideColor::Perspective(b)) => a.map(f32::to_bits) == b.map(f32::to_bits),
            _ => false,
        };
        same_color && self.depth == other.depth && self.s.mask == other.s.mask
    }
}

/// Where the lanes being shaded take their attribute planes and constant colour from: one
/// primitive ([`OnePrimitive`]), or each lane from one of a pair ([`TwoPrimitives`]).
///
/// The methods are always inlined into their callers, this module's functions compiled for
/// AVX-512 (trait methods cannot carry the target features themselves).
///
/// # Safety
/// The methods may be called only where the CPU has AVX-512 F, VL, DQ and BW, AVX2 and FMA.
pub(crate) trait LanePlanes {
    /// Attribute plane `k` at the lanes' pixel centres: `fma(dady, y, fma(dadx, x, a0))`.
    ///
    /// # Safety
    /// See the trait.
    unsafe fn plane(&self, k: usize, xs: __m512, ys: __m512) -> __m512;
    /// The packed constant colour of the lanes, `c` that of the shader they are shaded with.
    ///
    /// # Safety
    /// See the trait.
    unsafe fn constant(&self, c: u32) -> __m512i;
}

/// Every lane's planes are one primitive's.
pub(crate) struct OnePrimitive<'p>(pub &'p Interp);

impl LanePlanes for OnePrimitive<'_> {
    #[inline(always)]
    unsafe fn plane(&self, k: usize, xs: __m512, ys: __m512) -> __m512 {
        let ip = self.0;
        // SAFETY: the CPU has AVX-512 F (the caller's promise).
        unsafe { _mm512_fmadd_ps(_mm512_set1_ps(ip.dady[k]), ys, _mm512_fmadd_ps(_mm512_set1_ps(ip.dadx[k]), xs, _mm512_set1_ps(ip.a0[k]))) }
    }

    #[inline(always)]
    unsafe fn constant(&self, c: u32) -> __m512i {
        // SAFETY: as above.
        unsafe { _mm512_set1_epi32(c as i32) }
    }
}

/// The lanes of `second_lanes` take the planes (and constant colour) of the second primitive
/// of a pair, the others the first's: each lane's value is what its primitive alone gives
/// there.
pub(crate) struct TwoPrimitives<'p> {
    pub first: &'p Interp,
    pub second: &'p Interp,
    pub constants: (u32, u32),
    pub second_lanes: __mmask16,
}

impl LanePlanes for TwoPrimitives<'_> {
    #[inline(always)]
    unsafe fn plane(&self, k: usize, xs: __m512, ys: __m512) -> __m512 {
        // Both planes, then each lane's (selecting the coefficients instead took three
        // blends of two broadcasts each, where the fused multiply-adds take their broadcast
        // operands from memory).
        // SAFETY: the CPU has AVX-512 F (the caller's promise).
        unsafe {
            let (a, b) = (OnePrimitive(self.first).plane(k, xs, ys), OnePrimitive(self.second).plane(k, xs, ys));
            _mm512_mask_blend_ps(self.second_lanes, a, b)
        }
    }

    #[inline(always)]
    unsafe fn constant(&self, _: u32) -> __m512i {
        // SAFETY: as above.
        unsafe { _mm512_mask_blend_epi32(self.second_lanes, _mm512_set1_epi32(self.constants.0 as i32), _mm512_set1_epi32(self.constants.1 as i32)) }
    }
}

/// `avx2_fragment`'s `color_to_unorm8` in 16 lanes: clamp (NaN → 0), `x·(255/256) + 2^15`,
/// the low 8 bits.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn color_to_unorm8(x: __m512) -> __m512i {
    // max(x, 0) returns the second operand, 0, when x is NaN.
    let x = _mm512_min_ps(_mm512_max_ps(x, _mm512_setzero_ps()), _mm512_set1_ps(1.0));
    let t = _mm512_add_ps(_mm512_mul_ps(x, _mm512_set1_ps(255.0 / 256.0)), _mm512_set1_ps(32768.0));
    _mm512_and_si512(_mm512_castps_si512(t), _mm512_set1_epi32(0xff))
}

/// `avx2_fragment`'s `depth_to_unorm` in 16 lanes, for 24 bits (`z24`) or 16.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn depth_to_unorm(z: __m512, z24: bool) -> __m512i {
    let z = _mm512_min_ps(_mm512_max_ps(z, _mm512_setzero_ps()), _mm512_set1_ps(1.0));
    if z24 {
        // Round to nearest in the current rounding mode, as the AVX2 stage does (exact:
        // the product is below 2^24).
        _mm512_cvtps_epi32(_mm512_mul_ps(z, _mm512_set1_ps(16_777_215.0)))
    } else {
        let t = _mm512_add_ps(_mm512_mul_ps(z, _mm512_set1_ps(65535.0 / 65536.0)), _mm512_set1_ps(128.0));
        _mm512_and_si512(_mm512_castps_si512(t), _mm512_set1_epi32(0xffff))
    }
}

/// The lanes of `live` where depth `z` passes `func` against `old` (both below 2^24: signed
/// compares order them as unsigned ones would; each the AVX2 stage's test).
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn depth_pass(func: DepthFunc, live: __mmask16, z: __m512i, old: __m512i) -> __mmask16 {
    match func {
        DepthFunc::Never => 0,
        DepthFunc::Less => _mm512_mask_cmpgt_epi32_mask(live, old, z),
        DepthFunc::Equal => _mm512_mask_cmpeq_epi32_mask(live, z, old),
        DepthFunc::Lequal => _mm512_mask_cmple_epi32_mask(live, z, old),
        DepthFunc::Greater => _mm512_mask_cmpgt_epi32_mask(live, z, old),
        DepthFunc::Notequal => _mm512_mask_cmpneq_epi32_mask(live, z, old),
        DepthFunc::Gequal => _mm512_mask_cmpge_epi32_mask(live, z, old),
        DepthFunc::Always => live,
    }
}

/// The depth test of the lanes `live`, their depth plane's values `z`, against the stored
/// depths `old`: the lanes that pass, and the depths to store there.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn depth_stage(d: WideDepth, z: __m512, old: __m512i, live: __mmask16) -> (__mmask16, __m512i) {
    let z = depth_to_unorm(z, d.z24);
    (depth_pass(d.func, live, z, old), z)
}

/// The packed colours (RGBA8) of the fragments at the lanes' pixel centres, from the lanes'
/// planes (`lanes`): per channel the perspective-correct plane value times `1/w`, plus the
/// colour-sum bias times `1/w`; or the constant colour.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn colors(w: &WideShader, lanes: &impl LanePlanes, xs: __m512, ys: __m512) -> __m512i {
    match w.color {
        // SAFETY (the planes' and constant's): this function is compiled for the CPU features
        // they need, and runs only where the CPU has them.
        WideColor::Constant(c) => unsafe { lanes.constant(c) },
        WideColor::Perspective(bias) => {
            let oow = _mm512_div_ps(_mm512_set1_ps(1.0), unsafe { lanes.plane(W, xs, ys) });
            let mut c = [0, 1, 2, 3].map(|ch| _mm512_mul_ps(unsafe { lanes.plane(COLOR + ch, xs, ys) }, oow));
            if let Some(bias) = bias {
                let term = _mm512_mul_ps(_mm512_set1_ps(bias), oow);
                for v in &mut c[..3] {
                    *v = _mm512_add_ps(*v, term);
                }
            }
            let [r, g, b, a] = c.map(|v| color_to_unorm8(v));
            let rg = _mm512_or_si512(r, _mm512_slli_epi32::<8>(g));
            let ba = _mm512_or_si512(_mm512_slli_epi32::<16>(b), _mm512_slli_epi32::<24>(a));
            _mm512_or_si512(rg, ba)
        }
    }
}

/// The colours to store over `old` (read only where the colour mask holds channels back):
/// `src` through the colour mask.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn masked_color(w: &WideShader, src: __m512i, old: impl FnOnce() -> __m512i) -> __m512i {
    let mask = w.s.mask;
    if mask == u32::MAX {
        return src;
    }
    let mask = _mm512_set1_epi32(mask as i32);
    _mm512_or_si512(_mm512_and_si512(src, mask), _mm512_andnot_si512(mask, old()))
}

/// The fragment stage of the lanes `live` at pixel centres `xs`, `ys`, their attribute planes
/// and constant colour from `lanes`: the depth test and depth write as `depth` says, then
/// the colours through the colour mask. The lanes' pixels
/// are read by `load` and written by `store` (only the lanes of their mask), given the base
/// pointer of the band's depth values or of its colours (both slices have the same layout).
///
/// # Safety
/// The CPU must have AVX2, FMA and AVX-512 F, VL, DQ and BW; `load` and `store` must be
/// sound for both base pointers (with `depth`, `t` has a depth slice).
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn shade_lanes(
    t: &mut BandTarget,
    w: &WideShader,
    lanes: &impl LanePlanes,
    depth: Option<WideDepth>,
    xs: __m512,
    ys: __m512,
    mut live: __mmask16,
    load: impl Fn(*mut i32, __mmask16) -> __m512i,
    store: impl Fn(*mut i32, __m512i, __mmask16),
) {
    if let Some(d) = depth {
        let base = t.depth.as_mut_ptr().cast::<i32>();
        // SAFETY: the CPU has the features (the caller's promise).
        // The polygon offset after interpolation (see span.rs's `shade_span`; a pair's two
        // triangles have the same, `Prim::pairs_with`).
        let mut zf = unsafe { lanes.plane(Z, xs, ys) };
        if w.s.z_offset != 0.0 {
            zf = _mm512_add_ps(zf, _mm512_set1_ps(w.s.z_offset));
        }
        let (passed, z) = depth_stage(d, zf, load(base, live), live);
        live = passed;
        if d.write {
            store(base, z, live);
        }
        if live == 0 || w.s.mask == 0 {
            return;
        }
    }
    let base = t.color.as_mut_ptr().cast::<i32>();
    let new = masked_color(w, colors(w, lanes, xs, ys), || load(base, live));
    store(base, new, live);
}

/// Shade the `n` pixels (1 to 16) from band index `i` on (rasterizer x = `x` on, row `y`;
/// all inside the band's slices): the span shader's depth test, depth write, colour and
/// colour mask. Nothing past them is read or written.
///
/// # Safety
/// The CPU must have AVX2, FMA and AVX-512 F, VL, DQ and BW; `i + n` is at most the length
/// of the band's slices.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
pub(crate) unsafe fn shade_row16(t: &mut BandTarget, w: &WideShader, i: usize, x: i32, y: i32, n: usize) {
    debug_assert!((1..=16).contains(&n) && i + n <= t.color.len(), "span outside the band");
    let lane_x = _mm512_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0);
    let xs = _mm512_add_ps(_mm512_set1_ps(x as f32), lane_x);
    let ys = _mm512_set1_ps(y as f32);
    let live = (0xffffu32 >> (16 - n)) as __mmask16;
    // SAFETY: values i..i + n are inside both slices (the caller's promise), and masked loads
    // and stores touch only their lanes, all among the first `n`.
    unsafe {
        shade_lanes(
            t,
            w,
            &OnePrimitive(w.s.ip),
            w.depth,
            xs,
            ys,
            live,
            |base, k| _mm512_maskz_loadu_epi32(k, base.add(i)),
            |base, v, k| _mm512_mask_storeu_epi32(base.add(i), k, v),
        )
    };
}
