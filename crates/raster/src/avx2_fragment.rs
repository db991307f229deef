//! The fragment stage on x86-64 with AVX2 and FMA, 8 pixels per step, for the AVX2 coverage
//! paths: small boxes in 4×2 blocks (`small_block`) and the span walk's rows (`span`).
//!
//! Every value is computed by the same operations in the same order as the portable span
//! shader ([`crate::span`]'s `shade_span`), so both draw identical pixels (tested in span.rs
//! against the portable paths). What it does not handle [`LaneShader::new`] declines, and the
//! caller takes the portable path: 32-bit depth, the alpha test, blends other than glBlendFunc's
//! under FUNC_ADD without the constant colour, and fog whose 2^t is not fused (see
//! `StateShader::vector`).

use core::arch::x86_64::*;

use crate::interp::{COLOR, N_ATTRS, Planes, SecondaryPlanes, W, Z};
use crate::fragment_state::Fog;
use crate::span::{BandTarget, PrimShader, SpanColor, Sum};
use glimmer_state::gallivm::EXP2_POLY;
use glimmer_state::{BlendFactor, DepthFunc, FogMode};

/// How fragment depths become stored values.
#[derive(Clone, Copy)]
enum DepthFormat {
    Z16,
    Z24,
}

/// Where the fragments' colours come from.
#[derive(Clone, Copy)]
enum LaneColor<'s> {
    Constant(u32),
    /// Perspective-correct planes, plus the colour-sum term.
    Perspective(LaneSum<'s>),
}

/// The colour-sum term (§3.9) of perspective-correct colours (`span`'s `Sum`).
#[derive(Clone, Copy)]
enum LaneSum<'s> {
    None,
    /// `bias·(1/w)` added to each RGB channel.
    Bias(f32),
    /// The secondary colour's planes.
    Planes(&'s SecondaryPlanes),
}

/// The per-primitive constants of the 8-lane fragment stage.
pub(crate) struct LaneShader<'s> {
    s: &'s PrimShader<'s>,
    /// The primitive's attribute planes (`PrimShader::ip`) in 8 lanes each, a0, dadx, dady:
    /// in memory, the plane evaluations take them as operands (no broadcast per step).
    coef: [[__m256; 3]; N_ATTRS],
    depth: Option<(DepthFunc, bool, DepthFormat)>,
    /// The `DEPTH` parameter of [`shade_block`] for `depth`.
    depth_variant: u8,
    color: LaneColor<'s>,
    blend: Option<(LaneFactor, LaneFactor)>,
    /// Fog, drawn with the secondary planes (which hold the fog coordinate, see
    /// [`LaneShader::variant`]).
    fog: Option<&'s Fog>,
}

impl<'s> LaneShader<'s> {
    /// The fragment stage of `s`, or None for what it does not handle.
    ///
    /// Inlined, so that the caller builds it in place: returned, its 600 bytes go through a
    /// memcpy (which LLVM's own inlining choice sometimes left in: +4 % instructions on
    /// small_triangles).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn new(s: &'s PrimShader<'s>) -> Option<LaneShader<'s>> {
        if !s.state.vector {
            return None;
        }
        let (depth, depth_variant) = match s.depth {
            None => (None, DEPTH_ANY),
            Some((func, write)) => match s.depth_bits {
                16 => (Some((func, write, DepthFormat::Z16)), DEPTH_ANY),
                24 => (
                    Some((func, write, DepthFormat::Z24)),
                    match (func, write) {
                        (DepthFunc::Less, true) => DEPTH_LESS,
                        (DepthFunc::Lequal, true) => DEPTH_LEQUAL,
                        _ => DEPTH_ANY,
                    },
                ),
                _ => return None,
            },
        };
        let color = match s.color {
            SpanColor::Constant(c) => LaneColor::Constant(c),
            SpanColor::Perspective(Sum::None) => LaneColor::Perspective(LaneSum::None),
            SpanColor::Perspective(Sum::Bias(b)) => LaneColor::Perspective(LaneSum::Bias(b)),
            SpanColor::Perspective(Sum::Planes(p)) => LaneColor::Perspective(LaneSum::Planes(p)),
        };
        let ip = s.ip;
        let coef = core::array::from_fn(|k| [_mm256_set1_ps(ip.a0[k]), _mm256_set1_ps(ip.dadx[k]), _mm256_set1_ps(ip.dady[k])]);
        Some(LaneShader { s, coef, depth, depth_variant, color, blend: s.state.lane_blend, fog: s.state.fog.as_ref() })
    }

    /// Whether the primitive blends, and whether its colour sum has secondary-colour planes:
    /// the `BLEND` and `SECONDARY` parameters to draw it with (each combination is compiled
    /// on its own, so that the common one carries no code for the others).
    #[inline]
    pub(crate) fn variant(&self) -> (bool, bool) {
        (self.blend.is_some(), matches!(self.color, LaneColor::Perspective(LaneSum::Planes(_))))
    }

    /// The `DEPTH` parameter of [`shade_block`] to draw the primitive with: one of the depth
    /// tests compiled on their own ([`DEPTH_LESS`], [`DEPTH_LEQUAL`]), or [`DEPTH_ANY`].
    #[inline]
    pub(crate) fn depth_variant(&self) -> u8 {
        self.depth_variant
    }
}

/// [`shade_block`]'s depth stage as [`LaneShader`] says (tested per block).
pub(crate) const DEPTH_ANY: u8 = 0;
/// [`shade_block`]'s depth stage known to be GL_LESS with depth writes on a 24-bit buffer
/// (GL's default test; OSMesa's usual depth buffer): no per-block tests of the test.
pub(crate) const DEPTH_LESS: u8 = 1;
/// As [`DEPTH_LESS`], for GL_LEQUAL.
pub(crate) const DEPTH_LEQUAL: u8 = 2;

impl LaneShader<'_> {
    /// The depth stage `DEPTH` stands for (see [`LaneShader::depth_variant`]).
    #[inline(always)]
    fn depth_of<const DEPTH: u8>(&self) -> Option<(DepthFunc, bool, DepthFormat)> {
        match DEPTH {
            DEPTH_LESS => Some((DepthFunc::Less, true, DepthFormat::Z24)),
            DEPTH_LEQUAL => Some((DepthFunc::Lequal, true, DepthFormat::Z24)),
            _ => self.depth,
        }
    }
}

/// The lane mask (all ones where the bit is set) of the 8 low bits of `bits`.
#[target_feature(enable = "avx2,fma")]
fn lanes_of(bits: u32) -> __m256i {
    let b = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(bits as i32), b), b)
}

/// Attribute plane `k` of the primitive at the lanes' pixel centres: `fma(dady, y, fma(dadx, x, a0))`.
#[target_feature(enable = "avx2,fma")]
fn plane(b: &LaneShader, k: usize, xs: __m256, ys: __m256) -> __m256 {
    let [a0, dadx, dady] = &b.coef[k];
    _mm256_fmadd_ps(*dady, ys, _mm256_fmadd_ps(*dadx, xs, *a0))
}

/// Plane `k` of `ip` at the lanes' pixel centres.
#[target_feature(enable = "avx2,fma")]
fn plane_of<const N: usize>(ip: &Planes<N>, k: usize, xs: __m256, ys: __m256) -> __m256 {
    let inner = _mm256_fmadd_ps(_mm256_set1_ps(ip.dadx[k]), xs, _mm256_set1_ps(ip.a0[k]));
    _mm256_fmadd_ps(_mm256_set1_ps(ip.dady[k]), ys, inner)
}

/// [`crate::fragment::color_to_unorm8_bits`] in 8 lanes: clamp (NaN → 0), `x·(255/256) + 2^15`,
/// the low 8 bits.
#[target_feature(enable = "avx2,fma")]
fn color_to_unorm8(x: __m256) -> __m256i {
    // max(x, 0) returns the second operand, 0, when x is NaN.
    let x = _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    let t = _mm256_add_ps(_mm256_mul_ps(x, _mm256_set1_ps(255.0 / 256.0)), _mm256_set1_ps(32768.0));
    _mm256_and_si256(_mm256_castps_si256(t), _mm256_set1_epi32(0xff))
}

/// [`crate::fragment::depth_to_unorm`] for 16 and 24 bits in 8 lanes.
#[target_feature(enable = "avx2,fma")]
fn depth_to_unorm(z: __m256, format: DepthFormat) -> __m256i {
    let z = _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    match format {
        DepthFormat::Z16 => {
            let t = _mm256_add_ps(_mm256_mul_ps(z, _mm256_set1_ps(65535.0 / 65536.0)), _mm256_set1_ps(128.0));
            _mm256_and_si256(_mm256_castps_si256(t), _mm256_set1_epi32(0xffff))
        }
        DepthFormat::Z24 => {
            // Round to nearest, ties to even, in the current rounding mode (the portable path
            // adds and subtracts 2^23, rounding in that mode too): t < 2^24, so the conversion
            // is exact.
            let t = _mm256_mul_ps(z, _mm256_set1_ps(16_777_215.0));
            _mm256_cvtps_epi32(t)
        }
    }
}

/// The lanes where depth `z` passes `func` against `old` (both below 2^24: signed compares
/// order them as unsigned ones would).
#[target_feature(enable = "avx2,fma")]
fn depth_pass(func: DepthFunc, z: __m256i, old: __m256i) -> __m256i {
    let ones = _mm256_set1_epi32(-1);
    match func {
        DepthFunc::Never => _mm256_setzero_si256(),
        DepthFunc::Less => _mm256_cmpgt_epi32(old, z),
        DepthFunc::Equal => _mm256_cmpeq_epi32(z, old),
        DepthFunc::Lequal => _mm256_xor_si256(_mm256_cmpgt_epi32(z, old), ones),
        DepthFunc::Greater => _mm256_cmpgt_epi32(z, old),
        DepthFunc::Notequal => _mm256_xor_si256(_mm256_cmpeq_epi32(z, old), ones),
        DepthFunc::Gequal => _mm256_xor_si256(_mm256_cmpgt_epi32(old, z), ones),
        DepthFunc::Always => ones,
    }
}

/// Pointers to the 4 pixels (4-byte values: depths or packed colours) at `i` of row 0 and,
/// with `two_rows`, at `i − width` of row 1 (the next rasterizer row is the previous stored
/// one).
///
/// # Safety
/// `i + 4 ≤ s.len()`, and with `two_rows` `width ≤ i` and `4 ≤ width` (the rows do not
/// overlap).
#[inline(always)]
unsafe fn block_rows<T>(s: &mut [T], i: usize, width: usize, two_rows: bool) -> (*mut T, Option<*mut T>) {
    debug_assert!(i + 4 <= s.len() && (!two_rows || (width <= i && 4 <= width)), "block outside the band");
    let base = s.as_mut_ptr();
    // SAFETY: both offsets are inside `s` (the caller's promise).
    unsafe { (base.add(i), two_rows.then(|| base.add(i - width))) }
}

/// Load a block's pixels (row 1's lanes zero when it has none).
///
/// # Safety
/// Each pointer addresses 4 readable values of 4 bytes.
#[target_feature(enable = "avx2,fma")]
unsafe fn load_block<T: Copy>(row0: *const T, row1: Option<*mut T>) -> __m256i {
    const { assert!(size_of::<T>() == 4) };
    // SAFETY: each row is 16 readable bytes (the caller's promise); unaligned loads.
    let lo = unsafe { _mm_loadu_si128(row0.cast()) };
    let hi = match row1 {
        Some(r) => unsafe { _mm_loadu_si128(r.cast_const().cast()) },
        None => _mm_setzero_si128(),
    };
    _mm256_set_m128i(hi, lo)
}

/// Store the lanes of `v` into a block's rows.
///
/// # Safety
/// Each pointer addresses 4 writable values of 4 bytes for which every bit pattern is valid
/// (u32 depths, [u8; 4] colours).
#[target_feature(enable = "avx2,fma")]
unsafe fn store_block<T: Copy>(row0: *mut T, row1: Option<*mut T>, v: __m256i) {
    const { assert!(size_of::<T>() == 4) };
    // SAFETY: each row is 16 writable bytes (the caller's promise); unaligned stores.
    unsafe { _mm_storeu_si128(row0.cast(), _mm256_castsi256_si128(v)) };
    if let Some(r) = row1 {
        unsafe { _mm_storeu_si128(r.cast(), _mm256_extracti128_si256::<1>(v)) };
    }
}

/// The secondary colour's RGB times `oow` (the colour-sum terms of [`LaneSum::Planes`]).
#[target_feature(enable = "avx2,fma")]
fn secondary_terms(sp: &SecondaryPlanes, xs: __m256, ys: __m256, oow: __m256) -> [__m256; 3] {
    [0, 1, 2].map(|ch| _mm256_mul_ps(plane_of(sp, ch, xs, ys), oow))
}

/// gallivm's 2^t in 8 lanes, operation for operation [`glimmer_state::gallivm::exp2`] with
/// fused multiply-adds: `minps`/`maxps` return their second operand for NaN, as its selects
/// do.
#[target_feature(enable = "avx2,fma")]
fn exp2(t: __m256) -> __m256 {
    let t = _mm256_min_ps(t, _mm256_set1_ps(128.0));
    let t = _mm256_max_ps(t, _mm256_set1_ps(-126.99999_f64 as f32));
    let whole = _mm256_floor_ps(t);
    let biased = _mm256_sub_epi32(_mm256_castps_si256(_mm256_add_ps(whole, _mm256_set1_ps(127.0 + 8_388_608.0))), _mm256_set1_epi32(0x4b00_0000));
    let scale = _mm256_castsi256_ps(_mm256_slli_epi32::<23>(biased));
    let x = _mm256_sub_ps(t, whole);
    let x2 = _mm256_mul_ps(x, x);
    let c = EXP2_POLY.map(|v| _mm256_set1_ps(v));
    let even = _mm256_fmadd_ps(x2, _mm256_fmadd_ps(x2, c[4], c[2]), c[0]);
    let odd = _mm256_fmadd_ps(x2, _mm256_fmadd_ps(x2, c[5], c[3]), c[1]);
    _mm256_mul_ps(scale, _mm256_fmadd_ps(odd, x, even))
}

/// §3.10: the RGB channels `c` fogged by the factors of the fog coordinates `coord` (the
/// span shader's `Fog::factor` and `Fog::blend`, operation for operation; drawn only where
/// the fog's 2^t is fused, see `StateShader::vector`).
#[target_feature(enable = "avx2,fma")]
fn fog_stage(fog: &Fog, coord: __m256, c: &mut [__m256; 4]) {
    let [p0, p1, p2, p3] = fog.params.map(|p| _mm256_set1_ps(p));
    let negate = |v: __m256| _mm256_xor_ps(v, _mm256_set1_ps(-0.0));
    let f = match fog.mode {
        FogMode::Linear => _mm256_add_ps(_mm256_mul_ps(coord, p0), p1),
        FogMode::Exp => exp2(negate(_mm256_mul_ps(coord, p2))),
        FogMode::Exp2 => {
            let t = _mm256_mul_ps(coord, p3);
            exp2(negate(_mm256_mul_ps(t, t)))
        }
    };
    // max(NaN, 0) is 0, as in the portable clamp.
    let f = _mm256_min_ps(_mm256_max_ps(f, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    let keep = _mm256_sub_ps(_mm256_set1_ps(1.0), f);
    for (v, &fog_color) in c[..3].iter_mut().zip(&fog.color) {
        *v = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(fog_color), keep), _mm256_mul_ps(*v, f));
    }
}

/// The packed colours (RGBA8) of the fragments at the lanes' pixel centres: per channel the
/// perspective-correct plane value times `oow`, plus the colour-sum term times `oow` (the
/// span shader's `shade_channel`).
///
/// `SECONDARY`: as [`LaneShader::variant`] says (without, secondary planes are not read).
#[target_feature(enable = "avx2,fma")]
fn colors<const SECONDARY: bool>(b: &LaneShader, xs: __m256, ys: __m256) -> __m256i {
    match b.color {
        LaneColor::Constant(c) => _mm256_set1_epi32(c as i32),
        LaneColor::Perspective(sum) => {
            let oow = _mm256_div_ps(_mm256_set1_ps(1.0), plane(b, W, xs, ys));
            let mut c = [0, 1, 2, 3].map(|ch| _mm256_mul_ps(plane(b, COLOR + ch, xs, ys), oow));
            match sum {
                LaneSum::None => {}
                LaneSum::Bias(bias) => {
                    let term = _mm256_mul_ps(_mm256_set1_ps(bias), oow);
                    for v in &mut c[..3] {
                        *v = _mm256_add_ps(*v, term);
                    }
                }
                LaneSum::Planes(sp) if SECONDARY => {
                    let terms = secondary_terms(sp, xs, ys, oow);
                    for (v, term) in c[..3].iter_mut().zip(terms) {
                        *v = _mm256_add_ps(*v, term);
                    }
                    if let Some(fog) = b.fog {
                        fog_stage(fog, _mm256_mul_ps(plane_of(sp, 3, xs, ys), oow), &mut c);
                    }
                }
                // Not drawn with this variant (see `LaneShader::variant`).
                LaneSum::Planes(_) => {}
            }
            let [r, g, bl, a] = c.map(|v| color_to_unorm8(v));
            let rg = _mm256_or_si256(r, _mm256_slli_epi32::<8>(g));
            let ba = _mm256_or_si256(_mm256_slli_epi32::<16>(bl), _mm256_slli_epi32::<24>(a));
            _mm256_or_si256(rg, ba)
        }
    }
}

/// The depth test of the lanes `live` against the stored depths `old`: the lanes that pass,
/// and the depths to store (the passing fragments' where `old` was).
#[target_feature(enable = "avx2,fma")]
fn depth_stage(b: &LaneShader, func: DepthFunc, format: DepthFormat, xs: __m256, ys: __m256, old: __m256i, live: __m256i) -> (__m256i, __m256i) {
    // The polygon offset after interpolation (see span.rs's `shade_span`), when there is one
    // (a branch the primitives of a draw all take the same way).
    let mut zf = plane(b, Z, xs, ys);
    if b.s.z_offset != 0.0 {
        zf = _mm256_add_ps(zf, _mm256_set1_ps(b.s.z_offset));
    }
    let z = depth_to_unorm(zf, format);
    let live = _mm256_and_si256(live, depth_pass(func, z, old));
    (live, _mm256_blendv_epi8(old, z, live))
}

/// a·b/255 rounded to nearest for 8-bit a, b in 16-bit lanes (`span`'s `mul_norm`): with
/// t = a·b, (t + (t >> 8) + 0x80) >> 8, which stays below 2^16 (t ≤ 65025: at most 65407).
#[target_feature(enable = "avx2,fma")]
fn mul_norm(a: __m256i, b: __m256i) -> __m256i {
    let t = _mm256_mullo_epi16(a, b);
    _mm256_srli_epi16::<8>(_mm256_add_epi16(_mm256_add_epi16(t, _mm256_srli_epi16::<8>(t)), _mm256_set1_epi16(0x80)))
}

/// The 8-bit blend factor `f` in 16-bit lanes (`span`'s `blend_factor`), for words `s` and
/// `d` (source and destination channels), `sa` and `da` (each pixel's alphas in its four
/// words) and `alpha` (all ones in the alpha words).
#[target_feature(enable = "avx2,fma")]
fn blend_factor(f: LaneFactor, s: __m256i, d: __m256i, sa: __m256i, da: __m256i, alpha: __m256i) -> __m256i {
    let full = _mm256_set1_epi16(255);
    let inv = |x: __m256i| _mm256_sub_epi16(full, x);
    match f {
        LaneFactor::Zero => _mm256_setzero_si256(),
        LaneFactor::One => full,
        LaneFactor::SrcColor => s,
        LaneFactor::OneMinusSrcColor => inv(s),
        LaneFactor::DstColor => d,
        LaneFactor::OneMinusDstColor => inv(d),
        LaneFactor::SrcAlpha => sa,
        LaneFactor::OneMinusSrcAlpha => inv(sa),
        LaneFactor::DstAlpha => da,
        LaneFactor::OneMinusDstAlpha => inv(da),
        // §4.1.8: min(As, 1 − Ad) for RGB, 1 for alpha.
        LaneFactor::SrcAlphaSaturate => _mm256_blendv_epi8(_mm256_min_epu16(sa, inv(da)), full, alpha),
    }
}

/// The blend factors the 8-lane blend computes: glBlendFunc's of GL 1.1, without the constant
/// colour (its primitives go to the portable kernel). A type of its own, so that the factor's
/// `match` in [`blend`] has only these arms: with the four constant ones too, LLVM no longer
/// inlined `blend` into the fragment stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LaneFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
}

impl LaneFactor {
    pub(crate) fn of(f: BlendFactor) -> Option<LaneFactor> {
        Some(match f {
            BlendFactor::Zero => LaneFactor::Zero,
            BlendFactor::One => LaneFactor::One,
            BlendFactor::SrcColor => LaneFactor::SrcColor,
            BlendFactor::OneMinusSrcColor => LaneFactor::OneMinusSrcColor,
            BlendFactor::DstColor => LaneFactor::DstColor,
            BlendFactor::OneMinusDstColor => LaneFactor::OneMinusDstColor,
            BlendFactor::SrcAlpha => LaneFactor::SrcAlpha,
            BlendFactor::OneMinusSrcAlpha => LaneFactor::OneMinusSrcAlpha,
            BlendFactor::DstAlpha => LaneFactor::DstAlpha,
            BlendFactor::OneMinusDstAlpha => LaneFactor::OneMinusDstAlpha,
            BlendFactor::SrcAlphaSaturate => LaneFactor::SrcAlphaSaturate,
            BlendFactor::ConstantColor
            | BlendFactor::OneMinusConstantColor
            | BlendFactor::ConstantAlpha
            | BlendFactor::OneMinusConstantAlpha => return None,
        })
    }
}

/// Source colours `src` blended with the stored `dst` (`span`'s `blend_span`: per channel
/// `min(255, mul_norm(s, fs) + mul_norm(d, fd))`), every channel of 4 pixels at once in
/// 16-bit lanes (twice the lanes, and no shift per channel, of one channel per 32-bit lane).
#[target_feature(enable = "avx2,fma")]
fn blend(src: __m256i, dst: __m256i, sf: LaneFactor, df: LaneFactor) -> __m256i {
    let full = _mm256_set1_epi16(255);
    // Unpacked, each 64 bits hold one pixel's words r, g, b, a: word 3 is its alpha.
    let alpha = _mm256_set1_epi64x(0xffff << 48);
    let channels = |s: __m256i, d: __m256i| {
        let sa = _mm256_shufflehi_epi16::<0xff>(_mm256_shufflelo_epi16::<0xff>(s));
        let da = _mm256_shufflehi_epi16::<0xff>(_mm256_shufflelo_epi16::<0xff>(d));
        let fs = blend_factor(sf, s, d, sa, da, alpha);
        let fd = blend_factor(df, s, d, sa, da, alpha);
        _mm256_min_epu16(_mm256_add_epi16(mul_norm(s, fs), mul_norm(d, fd)), full)
    };
    let zero = _mm256_setzero_si256();
    let lo = channels(_mm256_unpacklo_epi8(src, zero), _mm256_unpacklo_epi8(dst, zero));
    let hi = channels(_mm256_unpackhi_epi8(src, zero), _mm256_unpackhi_epi8(dst, zero));
    // Every word ≤ 255: the saturating pack is exact, and undoes the unpacking's order.
    _mm256_packus_epi16(lo, hi)
}

/// The colours to store over `old` where `live`: the fragments' (blended when enabled)
/// through the colour mask.
macro_rules! color_stage {
    ($b:expr, $xs:expr, $ys:expr, $old:expr, $live:expr) => {{
        let (b, old) = ($b, $old);
        let mut src = colors::<SECONDARY>(b, $xs, $ys);
        if BLEND && let Some((sf, df)) = b.blend {
            src = blend(src, old, sf, df);
        }
        _mm256_blendv_epi8(old, src, _mm256_and_si256($live, _mm256_set1_epi32(b.s.mask as i32)))
    }};
}

/// Shade the lanes `bits` of the 4×2 block at columns `x`..`x + 4`, rows `y` and
/// `y + 1` (only `y` without `two_rows`): the span shader's depth test, depth write, colour,
/// blending and colour mask (`BLEND`, `SECONDARY`: as [`LaneShader::variant`] says;
/// `DEPTH`: as [`LaneShader::depth_variant`] says).
///
/// # Safety
/// The block lies inside the band: `x + 4 ≤ t.width`, row `y` (and `y + 1` with `two_rows`)
/// among the band's rows (the block loop's box is inside its tile, and its quads end within
/// the framebuffer's width).
// Not inlined into the block loop: its register pressure there costs more (+2 % instructions
// on spheres_8lights) than the call. (Its index passed in from the loop instead of computed
// here: +1.5 % instructions.)
#[inline(never)]
#[target_feature(enable = "avx2,fma")]
pub(crate) unsafe fn shade_block<const BLEND: bool, const SECONDARY: bool, const DEPTH: u8>(
    t: &mut BandTarget,
    b: &LaneShader,
    x: i32,
    y: i32,
    bits: u32,
    two_rows: bool,
) {
    let s = b.s;
    let i = t.index(x, y);
    let width = t.width;
    let xs = _mm256_add_ps(_mm256_set1_ps(x as f32), _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0));
    let ys = _mm256_add_ps(_mm256_set1_ps(y as f32), _mm256_setr_ps(0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0));
    let mut live = lanes_of(bits);
    if let Some((func, write, format)) = b.depth_of::<DEPTH>() {
        // SAFETY (the rows' pointers, loads and stores): the block is inside the band (the
        // caller's promise), and the depth slice has the colour slice's layout.
        let (row0, row1) = unsafe { block_rows(t.depth, i, width, two_rows) };
        let old = unsafe { load_block(row0, row1) };
        let (passed, new) = depth_stage(b, func, format, xs, ys, old, live);
        live = passed;
        if write {
            unsafe { store_block(row0, row1, new) };
        }
        if _mm256_testz_si256(live, live) != 0 || s.mask == 0 {
            return;
        }
    }
    // SAFETY: as for the depth rows.
    let (row0, row1) = unsafe { block_rows(t.color, i, width, two_rows) };
    let old = unsafe { load_block(row0, row1) };
    unsafe { store_block(row0, row1, color_stage!(b, xs, ys, old, live)) };
}

/// Shade the lanes `bits` of the 8 pixels from band index `i` on (rasterizer x = `x` on,
/// row `y`; all 8 inside the band's slices, lanes past the span keep their values): the
/// span shader's depth test, depth write, colour and colour mask.
#[target_feature(enable = "avx2,fma")]
pub(crate) fn shade_row8<const BLEND: bool, const SECONDARY: bool>(t: &mut BandTarget, b: &LaneShader, i: usize, x: i32, y: i32, bits: u32) {
    let s = b.s;
    let xs = _mm256_add_ps(_mm256_set1_ps(x as f32), _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0));
    let ys = _mm256_set1_ps(y as f32);
    let mut live = lanes_of(bits);
    if let Some((func, write, format)) = b.depth {
        let row: &mut [u32; 8] = (&mut t.depth[i..i + 8]).try_into().expect("8 pixels");
        // SAFETY: `row` is 32 readable and writable bytes of u32; unaligned loads and stores.
        let old = unsafe { _mm256_loadu_si256(row.as_ptr().cast()) };
        let (passed, new) = depth_stage(b, func, format, xs, ys, old, live);
        live = passed;
        if write {
            unsafe { _mm256_storeu_si256(row.as_mut_ptr().cast(), new) };
        }
        if _mm256_testz_si256(live, live) != 0 || s.mask == 0 {
            return;
        }
    }
    let row: &mut [[u8; 4]; 8] = (&mut t.color[i..i + 8]).try_into().expect("8 pixels");
    // SAFETY: `row` is 32 readable and writable bytes of plain [u8; 4] pixels (every bit
    // pattern valid); unaligned loads and stores.
    let old = unsafe { _mm256_loadu_si256(row.as_ptr().cast()) };
    let new = color_stage!(b, xs, ys, old, live);
    unsafe { _mm256_storeu_si256(row.as_mut_ptr().cast(), new) };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::span::blend_span;

    const FACTORS: [BlendFactor; 11] = [
        BlendFactor::Zero,
        BlendFactor::One,
        BlendFactor::SrcColor,
        BlendFactor::OneMinusSrcColor,
        BlendFactor::DstColor,
        BlendFactor::OneMinusDstColor,
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
        BlendFactor::DstAlpha,
        BlendFactor::OneMinusDstAlpha,
        BlendFactor::SrcAlphaSaturate,
    ];

    /// Pixels where the 8-lane `blend` differs from the portable `blend_span` for 8 source
    /// and 8 destination pixels (packed RGBA8).
    fn differing(src: [u32; 8], dst: [u32; 8], sf: BlendFactor, df: BlendFactor) -> usize {
        let mut out = [0u32; 8];
        // SAFETY: the callers test for AVX2 and FMA; 32-byte unaligned loads and stores of
        // local arrays.
        unsafe {
            let (s, d) = (_mm256_loadu_si256(src.as_ptr().cast()), _mm256_loadu_si256(dst.as_ptr().cast()));
            let lane = |f| LaneFactor::of(f).expect("a GL 1.1 factor");
            _mm256_storeu_si256(out.as_mut_ptr().cast(), blend(s, d, lane(sf), lane(df)));
        }
        let expected = blend_span(&src, &dst, &crate::fragment_state::Blend::func(sf, df));
        out.iter().zip(&expected).filter(|(a, b)| a != b).count()
    }

    fn avx2_fma() -> bool {
        let present = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
        if !present {
            eprintln!("skipped: this CPU has no AVX2 + FMA");
        }
        present
    }

    /// Every pair of factors, on random pixels with every byte value in each channel.
    #[test]
    fn blend_matches_the_portable_one_for_every_factor_pair() {
        if !avx2_fma() {
            return;
        }
        let mut rnd = crate::test_rng::xorshift(0x0b1e_0d5e);
        let mut pixel = || (0..4).fold(0u32, |p, ch| p | (((rnd() * 256.0) as u32).min(255) << (8 * ch)));
        let mut bad = 0;
        for sf in FACTORS {
            for df in FACTORS {
                for _ in 0..2000 {
                    let (src, dst) = (core::array::from_fn(|_| pixel()), core::array::from_fn(|_| pixel()));
                    bad += differing(src, dst, sf, df);
                }
            }
        }
        assert_eq!(bad, 0, "pixels where the AVX2 blend differs from the portable one");
    }

    /// GL's usual transparency (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) for every source channel
    /// value, source alpha and destination value (the 16-bit products' largest values).
    #[test]
    fn src_alpha_blend_matches_the_portable_one_exhaustively() {
        if !avx2_fma() {
            return;
        }
        let pixel = |r: u32, g: u32, b: u32, a: u32| r | g << 8 | b << 16 | a << 24;
        let mut bad = 0;
        for c in 0..256u32 {
            for alpha in 0..256u32 {
                for d0 in (0..256u32).step_by(8) {
                    let src = core::array::from_fn(|j| pixel(c, 255 - c, c ^ 0x55, (alpha + 37 * j as u32) & 0xff));
                    let dst = core::array::from_fn(|j| {
                        let d = d0 + j as u32;
                        pixel(d, 255 - d, d ^ 0xaa, (d + c) & 0xff)
                    });
                    bad += differing(src, dst, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
                }
            }
        }
        assert_eq!(bad, 0, "pixels where the AVX2 blend differs from the portable one");
    }
}
