//! x^y for the specular and spot exponents of the batch path, written so that a loop over
//! lanes auto-vectorises (no libm call, no table lookup, no branch), in two precisions:
//!
//! * [`pow_positive_lanes`], f64: 2^(y·log2 x) with log2 from the atanh series of
//!   (m−1)/(m+1), m ∈ [√½, √2), and 2^r on r ∈ [−½, ½], both as short polynomials fitted
//!   offline (Chebyshev interpolants: fewer terms than the Taylor series for the same error),
//!   accurate far below f32 resolution (relative error < 1e-8 before the final rounding to
//!   f32), so the result is powf's to within an f32 rounding step (tested against `powf`
//!   below), for any positive base;
//! * [`pow_unit_lanes`], f32 (twice the lanes per instruction, no conversions): the same
//!   method with polynomials sized for f32, for bases in (0, 1] (unit n·ĥ, spot cosines),
//!   where its absolute error is below 1e-7 (tested against the f64 power below); the colours
//!   it feeds are sums clamped to [0, 1], so the absolute error is what counts.
//!
//! Mesa llvmpipe also uses its own exp2/log2 approximation for pow, in f32, not libm.

// Index loops over fixed-size lane arrays are the form the vectoriser handles best, and
// `!(x > 0.0)` is meant: it is true for NaN.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

/// Bits of √½ (f64), the lower end of the mantissa range.
const SQRT_HALF_BITS: u64 = 0x3fe6_a09e_667f_3bcd;
/// Adding this to the bits of x moves the exponent boundary from 1 to √½.
const SHIFT: u64 = 0x3ff0_0000_0000_0000 - SQRT_HALF_BITS;
const MANTISSA: u64 = 0x000f_ffff_ffff_ffff;
/// 2^52 as the bits 0x4330…: OR-ing a small integer into the mantissa makes 2^52 + k.
const TWO_52_BITS: u64 = 0x4330_0000_0000_0000;
const TWO_52: f64 = 4_503_599_627_370_496.0;
/// 1.5·2^52: adding and subtracting it rounds to the nearest integer (|t| < 2^51).
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// log2 m = f·(`Σ LOG2_SERIES[i]·z^i`), z = f²: 2/ln 2 times (1, and the degree-3 Chebyshev
/// interpolant of h(z) = Σ z^(k−1)/(2k+1) on [0, ((√2−1)/(√2+1))²]), computed offline
/// (exact Vandermonde solve at the 4 Chebyshev nodes).
const LOG2_SERIES: [f64; 5] = [
    2.0 / std::f64::consts::LN_2,
    0.961_796_692_307_710_4,
    0.577_079_774_132_487_3,
    0.411_901_276_041_898_13,
    0.336_587_493_584_036_8,
];
/// 2^r ≈ 1 + r·`Σ EXP2_Q[i]·r^i`: the degree-5 Chebyshev interpolant of (2^r − 1)/r on
/// [−½, ½], computed offline like LOG2_SERIES.
const EXP2_Q: [f64; 6] = [
    0.693_147_188_026_228_7,
    0.240_226_507_605_678_46,
    0.055_503_571_142_191_58,
    0.009_618_082_557_301_932,
    0.001_339_086_336_462_520_6,
    0.000_154_531_629_397_074_92,
];

/// x^y for finite x > 0 and finite y (the callers guarantee both; x = 0, where the lighting
/// equation wants 0 or 1, is handled by them).
#[cfg(test)]
pub fn pow_positive(x: f32, y: f32) -> f32 {
    let mut out = [0.0f32; 1];
    pow_positive_lanes(&[x], y, &mut out);
    out[0]
}

/// `out[j] = x[j]^y` for every lane (`x[j]` > 0 finite), as separate simple loops over the
/// lanes so that each one vectorises.
#[inline(always)]
pub fn pow_positive_lanes<const N: usize>(x: &[f32; N], y: f32, out: &mut [f32; N]) {
    let y = f64::from(y);
    let mut t = [0.0f64; N];
    for j in 0..N {
        t[j] = f64::from(x[j]);
    }
    for j in 0..N {
        let bits = t[j].to_bits();
        // x = 2^e · m, m ∈ [√½, √2).
        let shifted = bits.wrapping_add(SHIFT);
        let m = f64::from_bits((shifted & MANTISSA).wrapping_add(SQRT_HALF_BITS));
        // Integer → f64 without a conversion instruction (vectorises on SSE2/AVX2).
        let e = f64::from_bits(TWO_52_BITS | (shifted >> 52)) - (TWO_52 + 1023.0);
        // log2 m = (2/ln 2)·atanh(f) = f·(2/ln 2)·(1 + z·h(z)), f = (m−1)/(m+1) ∈ [−0.172, 0.172],
        // z = f²: h (the series 1/3 + z/5 + z²/7 + …) by a degree-3 Chebyshev fit on
        // [0, 0.02944] (LOG_H; relative error < 1.7e-11 on 1 + z·h, so < 1e-9 in y·log2 x for
        // y ≤ 128, far below the f32 rounding step of 6e-8), 2/ln 2 folded into the coefficients.
        let f = (m - 1.0) / (m + 1.0);
        let z = f * f;
        let series = LOG2_SERIES[0]
            + z * (LOG2_SERIES[1]
                + z * (LOG2_SERIES[2] + z * (LOG2_SERIES[3] + z * LOG2_SERIES[4])));
        let log2_x = e + f * series;
        // 2^t, t clamped so that 2^k stays a normal f64 (beyond, the f32 result is 0 or ∞ anyway).
        let v = y * log2_x;
        let v = if v > -1020.0 { v } else { -1020.0 };
        t[j] = if v < 1020.0 { v } else { 1020.0 };
    }
    for j in 0..N {
        let kr = t[j] + ROUNDER;
        let k = kr - ROUNDER;
        let r = t[j] - k;
        // Low bits of kr hold k (two's complement); 2^k = (k + 1023) << 52.
        let scale = f64::from_bits(
            (kr.to_bits().wrapping_sub(ROUNDER.to_bits()))
                .wrapping_add(1023)
                .wrapping_shl(52),
        );
        // 2^r, r ∈ [−½, ½]: 1 + r·q(r), q = (2^r − 1)/r by a degree-5 Chebyshev fit (EXP2_Q;
        // relative error < 5.1e-9 on [−½, ½]). The constant term is exactly 1, so integer
        // exponents (r = 0) give exact powers of two.
        let p = 1.0
            + r * (EXP2_Q[0]
                + r * (EXP2_Q[1]
                    + r * (EXP2_Q[2] + r * (EXP2_Q[3] + r * (EXP2_Q[4] + r * EXP2_Q[5])))));
        t[j] = p * scale;
    }
    for j in 0..N {
        out[j] = t[j] as f32;
    }
}

/// Bits of √½ rounded to f32 (just below √½): the lower end of the f32 mantissa range.
const SQRT_HALF_BITS_32: u32 = 0x3f35_04f3;
const SHIFT_32: u32 = 0x3f80_0000 - SQRT_HALF_BITS_32;
const MANTISSA_32: u32 = 0x007f_ffff;
/// 1.5·2^23: adding and subtracting it rounds an f32 to the nearest integer (|t| < 2^22), and
/// the low bits of the sum hold that integer.
const ROUNDER_32: f32 = 12_582_912.0;
/// log2 m = f·(`Σ LOG2_SERIES_32[i]·z^i`), z = f²: 2/ln 2 times (1, and the degree-2 Chebyshev
/// interpolant of h(z) = Σ z^(k−1)/(2k+1) on [0, ((√2−1)/(√2+1))²], relative error 2.7e-9 on
/// 1 + z·h), computed offline like LOG2_SERIES and rounded to f32.
const LOG2_SERIES_32: [f32; 4] = [
    2.885_39,
    0.961_796_94,
    0.576_916_16,
    0.426_748_45,
];
/// EXP2_Q rounded to f32 (relative error of 1 + r·q(r) still 5.1e-9 before f32 rounding).
const EXP2_Q_32: [f32; 6] = [
    // The fitted 0.693 147 188 rounds to the f32 of ln 2.
    std::f32::consts::LN_2,
    0.240_226_5,
    0.055_503_57,
    0.009_618_083,
    0.001_339_086_3,
    0.000_154_531_63,
];

/// Largest x for which [`pow_unit_lanes`] is used: a unit n·ĥ or spot cosine, plus room for
/// the rounding of the dot product that made it.
pub const UNIT_MAX: f32 = 1.0 + 1.0 / 1024.0;

/// `out[j] = x[j]^y` in single precision, 8 lanes per AVX2 instruction, for
/// `x[j]` ∈ [`f32::MIN_POSITIVE`, [`UNIT_MAX`]] and finite y ≥ 0: the same 2^(y·log2 x) as
/// [`pow_positive_lanes`] with the same kind of polynomials, evaluated in f32.
///
/// Error: t = y·log2 x carries a few f32 roundings (relative ~3·2^-24), which cost
/// ln 2·|t|·3·2^-24 relative in x^y; its largest absolute effect is near t = −1/ln 2, well
/// below 2^-23. Results below 2^-126 (t < −126.5) are returned as 0. The tests below measure
/// the absolute error against the f64 reference; the lighting equation needs absolute error
/// (colours are summed and clamped to [0, 1]), not relative error on tiny powers.
#[inline(always)]
pub fn pow_unit_lanes<const N: usize>(x: &[f32; N], y: f32, out: &mut [f32; N]) {
    let mut t = [0.0f32; N];
    for j in 0..N {
        let bits = x[j].to_bits();
        // x = 2^e · m, m ∈ [√½, √2).
        let shifted = bits.wrapping_add(SHIFT_32);
        let m = f32::from_bits((shifted & MANTISSA_32).wrapping_add(SQRT_HALF_BITS_32));
        let e = ((shifted >> 23) as i32 - 127) as f32;
        // log2 m = (2/ln 2)·atanh(f), f = (m−1)/(m+1) ∈ [−0.172, 0.172] (m − 1 is exact).
        let f = (m - 1.0) / (m + 1.0);
        let z = f * f;
        let series = LOG2_SERIES_32[0]
            + z * (LOG2_SERIES_32[1] + z * (LOG2_SERIES_32[2] + z * LOG2_SERIES_32[3]));
        let v = y * (e + f * series);
        // Clamped so that 2^k is a normal f32 or, at k = −127, the bits of +0.
        let v = if v > -127.0 { v } else { -127.0 };
        t[j] = if v < 127.0 { v } else { 127.0 };
    }
    for j in 0..N {
        let kr = t[j] + ROUNDER_32;
        let k = kr - ROUNDER_32;
        let r = t[j] - k;
        // 2^k = (k + 127) << 23; k = −127 gives 0.
        let scale = f32::from_bits(
            (kr.to_bits().wrapping_sub(ROUNDER_32.to_bits()))
                .wrapping_add(127)
                .wrapping_shl(23),
        );
        // 2^r, r ∈ [−½, ½] (exact: t − k is exact), constant term exactly 1.
        // The higher terms in pairs (Estrin: r² and r⁴ instead of one long Horner chain), so that
        // the pows of consecutive lights overlap in the out-of-order window; the first term is
        // added last, so the large terms are rounded once as with Horner.
        let r2 = r * r;
        let q23 = EXP2_Q_32[2] + r * EXP2_Q_32[3];
        let q45 = EXP2_Q_32[4] + r * EXP2_Q_32[5];
        let q = EXP2_Q_32[0] + (r * EXP2_Q_32[1] + r2 * (q23 + r2 * q45));
        let p = 1.0 + r * q;
        out[j] = p * scale;
    }
}

#[cfg(test)]
mod tests {
    use super::{UNIT_MAX, pow_positive, pow_unit_lanes};
    use proptest::prelude::*;

    /// |a − b| relative to powf's result; results below the smallest normal f32 are compared
    /// absolutely (a subnormal step is 1.4e-45).
    fn close(ours: f32, libm: f32) -> bool {
        (ours - libm).abs() <= 1e-6 * libm.abs().max(f32::MIN_POSITIVE)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// The lighting domain: n·ĥ and spot cosines in (0, 1], exponents in [0, 128].
        #[test]
        fn matches_powf_in_the_lighting_domain(x in 1e-30f32..=1.0, y in 0.0f32..=128.0) {
            let (ours, libm) = (pow_positive(x, y), x.powf(y));
            prop_assert!(close(ours, libm), "{}^{}: {} vs powf {}", x, y, ours, libm);
        }

        /// Near 1, where highlights are: x = 1 − δ.
        #[test]
        fn matches_powf_near_one(delta in 0.0f32..0.01, y in 0.0f32..=128.0) {
            let x = 1.0 - delta;
            let (ours, libm) = (pow_positive(x, y), x.powf(y));
            prop_assert!(close(ours, libm), "{}^{}: {} vs powf {}", x, y, ours, libm);
        }

        /// Unnormalised normals (GL_NORMALIZE off) can give n·ĥ > 1.
        #[test]
        fn matches_powf_above_one(x in 1.0f32..8.0, y in 0.0f32..=40.0) {
            let (ours, libm) = (pow_positive(x, y), x.powf(y));
            prop_assert!(close(ours, libm), "{}^{}: {} vs powf {}", x, y, ours, libm);
        }
    }

    /// On a dense grid of the lighting domain the result is powf's or one f32 step from it
    /// (powf is itself not always correctly rounded).
    #[test]
    fn within_one_ulp_of_powf_on_a_grid() {
        let mut worst = 0;
        for i in 1..=2000 {
            let x = i as f32 / 2000.0;
            for k in 0..=256 {
                let y = k as f32 * 0.5;
                let (ours, libm) = (pow_positive(x, y), x.powf(y));
                if libm >= f32::MIN_POSITIVE {
                    let ulps = (ours.to_bits() as i64 - libm.to_bits() as i64).abs();
                    worst = worst.max(ulps);
                }
            }
        }
        assert!(worst <= 1, "worst {worst} ulps");
    }

    /// Where highlights are (x close to 1) and where results are small (large exponents), on
    /// finer grids than the one above: x = 1 − i·2^-16 and x = i/2^12, y in steps of 1/16.
    #[test]
    fn within_one_ulp_of_powf_near_one_and_for_large_exponents() {
        let mut worst = 0;
        let xs = (0..4096)
            .map(|i| 1.0 - i as f32 / 65536.0)
            .chain((1..=4096).map(|i| i as f32 / 4096.0));
        for x in xs {
            for k in 0..=2048 {
                let y = k as f32 / 16.0;
                let (ours, libm) = (pow_positive(x, y), x.powf(y));
                if libm >= f32::MIN_POSITIVE {
                    let ulps = (ours.to_bits() as i64 - libm.to_bits() as i64).abs();
                    assert!(ulps <= 1, "{x}^{y}: {ours} vs powf {libm}");
                    worst = worst.max(ulps);
                }
            }
        }
        assert!(worst <= 1, "worst {worst} ulps");
    }

    #[test]
    fn exact_powers() {
        // 0.5^2 = 0.25, 0.5^7 = 1/128, 1^y = 1, x^0 = 1, x^1 = x: all exactly representable.
        assert_eq!(pow_positive(0.5, 2.0), 0.25);
        assert_eq!(pow_positive(0.5, 7.0), 1.0 / 128.0);
        assert_eq!(pow_positive(1.0, 77.5), 1.0);
        assert_eq!(pow_positive(0.3, 0.0), 1.0);
        assert_eq!(pow_positive(0.3, 1.0), 0.3);
        // 0.25^0.5 = 0.5; 2^10 = 1024.
        assert_eq!(pow_positive(0.25, 0.5), 0.5);
        assert_eq!(pow_positive(2.0, 10.0), 1024.0);
    }

    #[test]
    fn tiny_results_underflow_like_powf() {
        // 1e-3^128 = 1e-384: 0 in f32, as powf gives.
        assert_eq!(pow_positive(1e-3, 128.0), 0.0);
        assert_eq!(1e-3f32.powf(128.0), 0.0);
        // 0.5^140 = 2^-140: an f32 subnormal, exactly representable.
        assert_eq!(pow_positive(0.5, 140.0), f32::from_bits(1 << 9)); // 2^9·2^-149
    }

    /// [`pow_unit_lanes`] over `xs` × `ys`, 8 x at a time: (largest absolute error against the
    /// f64 reference (x as f64)^(y as f64), largest absolute error against `powf`, largest
    /// error in f32 ulps where the reference is ≥ 2^-20).
    fn unit_errors(xs: &[f32], ys: impl Iterator<Item = f32> + Clone) -> (f64, f64, u32) {
        let (mut abs, mut abs_powf, mut ulps) = (0.0f64, 0.0f64, 0u32);
        for chunk in xs.chunks(8) {
            let mut x = [1.0f32; 8];
            x[..chunk.len()].copy_from_slice(chunk);
            for y in ys.clone() {
                let mut p = [0.0f32; 8];
                pow_unit_lanes(&x, y, &mut p);
                for j in 0..chunk.len() {
                    let exact = f64::from(x[j]).powf(f64::from(y));
                    abs = abs.max((f64::from(p[j]) - exact).abs());
                    abs_powf = abs_powf.max((p[j] - x[j].powf(y)).abs().into());
                    if exact >= 1.0 / 1048576.0 {
                        let r = exact as f32;
                        let d = (p[j].to_bits() as i64 - r.to_bits() as i64).unsigned_abs();
                        ulps = ulps.max(d as u32);
                    }
                }
            }
        }
        (abs, abs_powf, ulps)
    }

    /// Measured (2026-12-14 04:05 UTC, this grid of 16.9 M points): largest error 9.05e-8
    /// against the f64 reference and 1.19e-7 against powf (itself rounded to f32); bound asserted
    /// 1e-7.
    /// For comparison the f64 pow is within an f32 rounding of powf (≤ 6e-8 below 1).
    #[test]
    fn unit_pow_within_1e7_of_the_exact_power_on_grids() {
        // x near 1 in steps of 2^-16, x = i/4096, x just above 1 up to UNIT_MAX; y in steps of 1/16.
        let xs: Vec<f32> = (0..4096)
            .map(|i| 1.0 - i as f32 / 65536.0)
            .chain((1..=4096).map(|i| i as f32 / 4096.0))
            .chain((1..=64).map(|i| 1.0 + i as f32 * (UNIT_MAX - 1.0) / 64.0))
            .collect();
        let ys = (0..=2048).map(|k| k as f32 / 16.0);
        let (abs, abs_powf, _) = unit_errors(&xs, ys);
        assert!(abs <= 1e-7, "largest error {abs:e} against the f64 power");
        assert!(abs_powf <= 1.2e-7, "largest error {abs_powf:e} against powf");
    }

    /// Small bases and fractional exponents (x from 2^-126 up, y ≤ 1, results near 1 from
    /// tiny bases): measured largest error 6.0e-8 against the f64 power.
    #[test]
    fn unit_pow_small_bases() {
        let xs: Vec<f32> = (0..1024)
            .map(|i| f32::MIN_POSITIVE * 2f32.powf(i as f32 * 0.123))
            .collect();
        let ys = (0..=256).map(|k| k as f32 / 256.0);
        let (abs, _, _) = unit_errors(&xs, ys);
        assert!(abs <= 1e-7, "largest error {abs:e} against the f64 power");
    }

    #[test]
    fn unit_pow_exact_cases() {
        // 1^y = 1, x^0 = 1, powers of two with integer results: exact (t − k = 0, scale exact).
        let x = [1.0, 0.5, 0.25, 0.3, 1.0, 0.5, 0.125, 1e-30];
        let mut p = [0.0f32; 8];
        pow_unit_lanes(&x, 0.0, &mut p);
        assert_eq!(p, [1.0; 8]);
        pow_unit_lanes(&[1.0, 0.5, 0.25, 0.125, 1.0, 0.5, 0.25, 0.125], 3.0, &mut p);
        assert_eq!(p, [1.0, 0.125, 1.0 / 64.0, 1.0 / 512.0, 1.0, 0.125, 1.0 / 64.0, 1.0 / 512.0]);
        // 0.5^126 = 2^-126, the smallest normal f32, is exact; 0.5^128 = 2^-128 (t clamped to
        // −127) and 1e-3^128 = 1e-384 are returned as 0 (powf: a subnormal 2.9e-39, and 0).
        pow_unit_lanes(&[0.5, 1e-3, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5], 128.0, &mut p);
        assert_eq!((p[0], p[1]), (0.0, 0.0));
        pow_unit_lanes(&[0.5; 8], 126.0, &mut p);
        assert_eq!(p[0], f32::MIN_POSITIVE);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// The lighting domain, x ∈ [2^-126, 1], y ∈ [0, 128]: within 1e-7 of the f64 power.
        #[test]
        fn unit_pow_within_1e7_in_the_lighting_domain(x in f32::MIN_POSITIVE..=1.0f32, y in 0.0f32..=128.0) {
            let (abs, _, _) = unit_errors(&[x], std::iter::once(y));
            prop_assert!(abs <= 1e-7, "{}^{}: error {:e}", x, y, abs);
        }
    }
}
