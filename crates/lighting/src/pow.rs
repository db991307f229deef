//! x^y for the specular and spot exponents of the batch path, written so that a loop over
//! lanes auto-vectorises (no libm call, no table lookup, no branch).
//!
//! Evaluated in double precision as 2^(y·log2 x): log2 from the atanh series of
//! (m−1)/(m+1) with m ∈ [√½, √2), 2^r on r ∈ [−½, ½], both as short polynomials fitted
//! offline (Chebyshev interpolants: fewer terms than the Taylor series for the same error),
//! accurate far below f32 resolution (relative error < 1e-8 before the final rounding to
//! f32), so the result is powf's to within an f32 rounding step (tested against `powf` in
//! tests/pow.rs). Mesa llvmpipe also uses its own exp2/log2 approximation, not libm.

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
/// log2 m = f·(Σ LOG2_SERIES[i]·z^i), z = f²: 2/ln 2 times (1, and the degree-3 Chebyshev
/// interpolant of h(z) = Σ z^(k−1)/(2k+1) on [0, ((√2−1)/(√2+1))²]), computed offline
/// (exact Vandermonde solve at the 4 Chebyshev nodes).
const LOG2_SERIES: [f64; 5] = [
    2.0 / std::f64::consts::LN_2,
    0.961_796_692_307_710_4,
    0.577_079_774_132_487_3,
    0.411_901_276_041_898_13,
    0.336_587_493_584_036_8,
];
/// 2^r ≈ 1 + r·Σ EXP2_Q[i]·r^i: the degree-5 Chebyshev interpolant of (2^r − 1)/r on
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

/// `out[j] = x[j]^y` for every lane (x[j] > 0 finite), as separate simple loops over the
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

#[cfg(test)]
mod tests {
    use super::pow_positive;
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
}
