//! Per-fragment operations in llvmpipe's arithmetic: float → unorm conversions, the depth
//! test on unorm integers, and blending in 8-bit fixed point.

use glimmer_state::{BlendEquation, BlendFactor};

use crate::fragment_state::Blend;

/// Float colour → unorm8 as llvmpipe converts fragment colours
/// (lp_build_clamped_float_to_unsigned_norm): clamp to \[0, 1\], then
/// `x·(255/256) + 2^15` in f32, whose low 8 mantissa bits are round(x·255).
#[inline]
pub fn color_to_unorm8(x: f32) -> u8 {
    color_to_unorm8_bits(x) as u8
}

/// [`color_to_unorm8`] as a u32 (no narrowing, so that span loops stay in 32-bit lanes).
#[inline(always)]
pub(crate) fn color_to_unorm8_bits(x: f32) -> u32 {
    // Not `clamp`: max first maps NaN to 0.
    #[allow(clippy::manual_clamp)]
    let x = x.max(0.0).min(1.0);
    let t = x * (255.0 / 256.0) + 32768.0;
    t.to_bits() & 0xff
}

/// Window depth in \[0, 1\] → the depth buffer's unorm value, as llvmpipe converts the
/// interpolated fragment z (lp_build_clamped_float_to_unsigned_norm, 23-bit f32 mantissa):
/// - 16 bits: `z·(65535/65536) + 2^7` in f32, low 16 bits: round(z·65535);
/// - 24 bits: `z · 16777215` in f32, rounded to the nearest integer, ties to even (the width is
///   mantissa + 1: llvmpipe multiplies, then `lp_build_iround`s). Measured with OSMesa: z = 0.25
///   gives 4194304 (4194303.75 rounded), z = f32(1/3) 5592404 (the f32 product 5592404.5, tie to
///   even), z = 0.75 12582911;
/// - 32 bits: `trunc(z · 2^31)`, shifted left once, its top bit copied into bit 0.
#[inline]
pub fn depth_to_unorm(z: f32, bits: u32) -> u32 {
    // Not `clamp`: max first maps NaN to 0.
    #[allow(clippy::manual_clamp)]
    let z = z.max(0.0).min(1.0);
    match bits {
        16 => {
            let t = z * (65535.0 / 65536.0) + 128.0;
            t.to_bits() & 0xffff
        }
        24 => trunc_below_2_24(round_below_2_24(z * 16777215.0)),
        32 => {
            if z >= 1.0 {
                return u32::MAX;
            }
            let v = (z * 2147483648.0) as u32;
            (v << 1) | (v >> 30)
        }
        _ => 0,
    }
}

/// `t` (in [0, 2^24)) rounded to the nearest integer, ties to even: below 2^23, adding and
/// subtracting 2^23 rounds (the sum has no fraction bits); from 2^23 on every f32 is an integer.
/// Branch-free, so the span loops stay vectorised (no libm `roundevenf` call on baseline x86-64).
#[inline(always)]
fn round_below_2_24(t: f32) -> f32 {
    const TWO_23: f32 = 8_388_608.0;
    let r = (t + TWO_23) - TWO_23;
    if t < TWO_23 { r } else { t }
}

/// `trunc(t)` for 0 ≤ t < 2^24, from the bits of t: the mantissa with its implicit 1,
/// shifted right by 23 − exponent (t < 1 shifts everything out). Equal to `t as u32`, but in
/// integer operations that vectorize (LLVM scalarizes the saturating f32 → int casts).
#[inline(always)]
fn trunc_below_2_24(t: f32) -> u32 {
    let b = t.to_bits();
    let mantissa = (b & 0x7f_ffff) | 0x80_0000;
    // 150 − biased exponent = 23 − exponent; t < 1 gives ≥ 24, capped at 31 (→ 0).
    let shift = 150u32.saturating_sub(b >> 23).min(31);
    mantissa >> shift
}

/// Clear value → depth buffer value, as Mesa's util_pack_z (z clamped to \[0, 1\]):
/// each rounds, round(z · (2^bits − 1)) in double. Measured with OSMesa (the depth buffer after
/// glClearDepth + glClear): 0.25 → 16384 / 4194304, 0.1 → 6554 / 1677722, 1e-7 → 0 / 2.
pub(crate) fn clear_depth_to_unorm(z: f64, bits: u32) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    match bits {
        16 => (z * 65535.0).round_ties_even() as u32,
        24 => (z * 16777215.0).round_ties_even() as u32,
        32 => (z * 4294967295.0).round_ties_even() as u32,
        _ => 0,
    }
}

/// An RGBA colour as the packed RGBA8 pixel (R in the low byte) fragments write.
#[inline]
pub(crate) fn pack_color(c: [f32; 4]) -> u32 {
    u32::from_le_bytes(c.map(color_to_unorm8))
}

/// Clear colour → unorm8 (Mesa util_pack_color → float_to_ubyte: round(c·255)).
pub(crate) fn clear_color_to_unorm8(c: [f32; 4]) -> [u8; 4] {
    c.map(color_to_unorm8)
}

/// a·b/255 rounded to nearest, exactly, as llvmpipe's lp_build_mul_norm
/// (t = a·b; (t + (t >> 8) + 0x80) >> 8).
#[inline]
pub(crate) fn mul_norm8(a: u8, b: u8) -> u8 {
    let t = a as u32 * b as u32;
    ((t + (t >> 8) + 0x80) >> 8) as u8
}

/// One channel's blend factor (8-bit) for channel index `ch` (3 = alpha), with the constant
/// colour `constant`.
#[inline]
fn factor(f: BlendFactor, src: [u8; 4], dst: [u8; 4], constant: [u8; 4], ch: usize) -> u8 {
    match f {
        BlendFactor::Zero => 0,
        BlendFactor::One => 255,
        BlendFactor::SrcColor => src[ch],
        BlendFactor::OneMinusSrcColor => 255 - src[ch],
        BlendFactor::DstColor => dst[ch],
        BlendFactor::OneMinusDstColor => 255 - dst[ch],
        BlendFactor::SrcAlpha => src[3],
        BlendFactor::OneMinusSrcAlpha => 255 - src[3],
        BlendFactor::DstAlpha => dst[3],
        BlendFactor::OneMinusDstAlpha => 255 - dst[3],
        // §4.1.8: f = min(As, 1 − Ad) for RGB, 1 for alpha.
        BlendFactor::SrcAlphaSaturate => {
            if ch == 3 {
                255
            } else {
                src[3].min(255 - dst[3])
            }
        }
        BlendFactor::ConstantColor => constant[ch],
        BlendFactor::OneMinusConstantColor => 255 - constant[ch],
        BlendFactor::ConstantAlpha => constant[3],
        BlendFactor::OneMinusConstantAlpha => 255 - constant[3],
    }
}

/// The blend equation `eq` of one channel: the weighted source `s` and destination `d`
/// (products already rounded), or the unweighted `src` and `dst` for MIN and MAX; the sums
/// and differences saturate at 255 and 0, as llvmpipe's 8-bit adds and subtracts do.
#[inline(always)]
pub(crate) fn combine(eq: BlendEquation, s: u32, d: u32, src: u32, dst: u32) -> u32 {
    match eq {
        BlendEquation::Add => (s + d).min(255),
        BlendEquation::Subtract => s.saturating_sub(d),
        BlendEquation::ReverseSubtract => d.saturating_sub(s),
        BlendEquation::Min => src.min(dst),
        BlendEquation::Max => src.max(dst),
    }
}

/// Blending of one unorm8 pixel (the reference for the span version in span.rs): per
/// channel, the equation of the source and destination each times its factor, each product
/// rounded (llvmpipe blends RGBA8 render targets in 8-bit fixed point).
#[inline]
#[allow(dead_code)]
pub(crate) fn blend(src: [u8; 4], dst: [u8; 4], b: &Blend) -> [u8; 4] {
    let mut out = [0u8; 4];
    for ch in 0..4 {
        let (sf, df, eq) = if ch == 3 { (b.src_alpha, b.dst_alpha, b.equation_alpha) } else { (b.src_rgb, b.dst_rgb, b.equation_rgb) };
        let s = mul_norm8(src[ch], factor(sf, src, dst, b.color, ch)) as u32;
        let d = mul_norm8(dst[ch], factor(df, src, dst, b.color, ch)) as u32;
        out[ch] = combine(eq, s, d, src[ch] as u32, dst[ch] as u32) as u8;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bit-level truncation equals the float cast, and the branch-free rounding
    /// `round_ties_even`, on every 61st f32 pattern of [0, 1] times 2^24 − 1, and on the ends.
    #[test]
    fn z24_rounding_matches_round_ties_even() {
        let one = 1.0f32.to_bits();
        let mut b = 0u32;
        while b <= one {
            let t = f32::from_bits(b) * 16777215.0;
            assert_eq!(trunc_below_2_24(t), t as u32, "z bits {b:#x}");
            assert_eq!(depth_to_unorm(f32::from_bits(b), 24), t.round_ties_even() as u32, "z bits {b:#x}");
            b += 61;
        }
        assert_eq!(depth_to_unorm(1.0, 24), 16777215);
        assert_eq!(depth_to_unorm(0.0, 24), 0);
    }

    /// The fragment depths Mesa 22.3.6 llvmpipe stores (OSMesa probe: a flat quad at window
    /// z, depth func ALWAYS, read back with OSMesaGetDepthBuffer), Z24.
    #[test]
    fn z24_fragment_depths_match_mesa() {
        // (window z as f32, Mesa's stored value); the f32 products are 1677721.375,
        // 4194303.75, 5592404.5 (a tie: even), 12582911.25, 2071247.75.
        // The probe's vertex z is (float)(z·2 − 1) from a double z, mapped by the default viewport.
        for (z, want) in [(0.1f64, 1677721u32), (0.25, 4194304), (1.0 / 3.0, 5592404), (0.75, 12582911), (0.123456, 2071248)] {
            let window = (z * 2.0 - 1.0) as f32 * 0.5 + 0.5;
            assert_eq!(depth_to_unorm(window, 24), want, "z {window}");
        }
    }

    /// Mesa's stored clear depths (OSMesa probe, glClearDepth then glClear).
    #[test]
    fn clear_depths_match_mesa() {
        for (bits, z, want) in [(16, 0.25, 16384), (16, 0.1, 6554), (24, 0.25, 4194304), (24, 0.1, 1677722), (24, 1.0 / 3.0, 5592405), (24, 1e-7, 2)] {
            assert_eq!(clear_depth_to_unorm(z, bits), want, "{bits} bits, z {z}");
        }
    }
}
