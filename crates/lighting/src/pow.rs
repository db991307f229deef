//! x^y as Mesa llvmpipe's vertex program computes it, for the specular and spot exponents:
//! gallivm's pow, 2^(y·log2 x), with log2 and 2^x from short minimax polynomials in f32.
//!
//! The steps (facts of gallivm, Mesa 22.3; measured bit for bit with OSMesa float buffers,
//! 3,000 of 3,000 random cases, where the unfused form gives 1,479 and libm's powf 132:
//! `tests/osmesa/t10.c`):
//!
//! * log2 x = e + y·P(y²): x = 2^e·m with m ∈ [1, 2) taken from the bits, y = (m − 1)/(m + 1),
//!   P of degree 4 ([`LOG2_POLY`]);
//! * 2^t: t clamped to [−126.99999, 128], 2^⌊t⌋ made from the bits (2^128 is +∞),
//!   2^(t − ⌊t⌋) from a polynomial of degree 5 ([`EXP2_POLY`], constant term exactly 1);
//! * each polynomial evaluated as its even and odd halves in x² (Horner in each), then
//!   odd·x + even;
//! * every multiply-add of the polynomials and of e + y·P fused where the CPU has FMA (the
//!   JIT compiles for the host and LLVM fuses them there; see [`pow_fuses`]), separate
//!   roundings elsewhere;
//! * a zero base gives 0.
//!
//! The loops over lanes auto-vectorise: no libm call, no table, no branch.

// Index loops over fixed-size lane arrays are the form the vectoriser handles best.
#![allow(clippy::needless_range_loop)]

pub(crate) use glimmer_state::gallivm::EXP2_POLY;
use glimmer_state::gallivm::{exp2, mad};

/// Whether llvmpipe fuses the multiply-adds of its pow on this CPU (see [`glimmer_state::gallivm::fuses`]).
pub fn pow_fuses() -> bool {
    glimmer_state::gallivm::fuses()
}

/// log2 m ≈ y·P(y²), y = (m − 1)/(m + 1): gallivm's degree-4 coefficients (as published, digit
/// for digit), rounded to f32 as its constants are.
#[allow(clippy::excessive_precision)]
pub(crate) const LOG2_POLY: [f32; 5] = [
    2.885_390_093_433_091_783_25_f64 as f32,
    0.961_791_550_404_184_197_881_f64 as f32,
    0.577_440_339_438_736_392_009_f64 as f32,
    0.403_343_858_251_329_912_514_f64 as f32,
    0.406_718_052_498_846_252_698_f64 as f32,
];

/// Largest base of a unit n·ĥ or spot cosine (plus room for the rounding of the dot product
/// that made it): up to it, x^y ≤ 2^(0.0015·y) is finite for every exponent GL allows (≤ 128).
pub const UNIT_MAX: f32 = 1.0 + 1.0 / 1024.0;

/// c0 + c1·x + … + c4·x⁴ as (c0 + x²(c2 + x²c4)) + x·(c1 + x²c3).
#[inline(always)]
fn polynomial5<const FUSED: bool>(x: f32, c: &[f32; 5]) -> f32 {
    let x2 = x * x;
    let even = mad::<FUSED>(x2, mad::<FUSED>(x2, c[4], c[2]), c[0]);
    let odd = mad::<FUSED>(x2, c[3], c[1]);
    mad::<FUSED>(odd, x, even)
}

/// gallivm's log2 of a positive finite x.
#[inline(always)]
fn log2<const FUSED: bool>(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = (((bits & 0x7f80_0000) >> 23) as i32 - 127) as f32;
    let m = f32::from_bits((bits & 0x007f_ffff) | 1.0f32.to_bits());
    let y = (m - 1.0) / (m + 1.0);
    mad::<FUSED>(y, polynomial5::<FUSED>(y * y, &LOG2_POLY), e)
}

/// 2^(y·log2 x) for positive finite x: gallivm's pow without its zero-base select.
#[inline(always)]
fn pow_positive<const FUSED: bool>(x: f32, y: f32) -> f32 {
    exp2::<FUSED>(log2::<FUSED>(x) * y)
}

/// x^y for x ≥ 0 and finite y, as llvmpipe computes it (0 for x = 0).
#[inline(always)]
pub fn pow_llvmpipe<const FUSED: bool>(x: f32, y: f32) -> f32 {
    if x == 0.0 { 0.0 } else { pow_positive::<FUSED>(x, y) }
}

/// x^y for x ≥ 0 and finite y as llvmpipe computes it on this CPU: gallivm's pow, fused as
/// [`pow_fuses`] says (0 for x = 0).
pub fn pow(x: f32, y: f32) -> f32 {
    if pow_fuses() { pow_llvmpipe::<true>(x, y) } else { pow_llvmpipe::<false>(x, y) }
}

/// `out[j] = x[j]^y` ([`pow_llvmpipe`]) for positive finite `x[j]`.
#[inline(always)]
pub(crate) fn pow_lanes<const N: usize, const FUSED: bool>(x: &[f32; N], y: f32, out: &mut [f32; N]) {
    for j in 0..N {
        out[j] = pow_positive::<FUSED>(x[j], y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x^y measured with OSMesa (Mesa 22.3.6 llvmpipe, on a CPU with FMA): the specular term
    /// of a directional light (0, 0, 1, 0) on n = (0, 0, x), white specular, shininess y
    /// (tests/osmesa/t10.c); as bits (x, y, x^y).
    const MEASURED_FUSED: [(u32, u32, u32); 6] = [
        (0x3f54cb5a, 0x42457210, 0x38e48245),
        (0x3f532a34, 0x4286c1b5, 0x361bda7b),
        (0x3f519163, 0x42621899, 0x374d14a9),
        (0x3f100d14, 0x42c0ce72, 0x1782751b),
        (0x3f6c30d2, 0x41777919, 0x3e93532e),
        (0x3f5927de, 0x41d0868a, 0x3c60aad1),
    ];

    #[test]
    fn fused_pow_is_llvmpipes_bit_for_bit() {
        for (x, y, mesa) in MEASURED_FUSED {
            let (x, y) = (f32::from_bits(x), f32::from_bits(y));
            assert_eq!(pow_llvmpipe::<true>(x, y).to_bits(), mesa, "{x}^{y}");
            let mut out = [0.0; 1];
            pow_lanes::<1, true>(&[x], y, &mut out);
            assert_eq!(out[0].to_bits(), mesa, "{x}^{y} in lanes");
        }
    }

    /// Both forms approximate x^y closely over the lighting's domain (bases in (0, 1], and a
    /// little above for unnormalised normals; exponents 0 to 128): relative error below 2e-5
    /// (1.2e-5 measured, largest for large exponents, whose t = y·log2 x carries log2's
    /// error) where 1e-30 ≤ x^y ≤ 1e30.
    #[test]
    fn close_to_the_true_power() {
        let mut worst = 0.0f64;
        for i in 1..=400 {
            let x = i as f32 / 360.0;
            for k in 0..=128 {
                let y = k as f32 + 0.37 * (k % 3) as f32;
                let exact = f64::from(x).powf(f64::from(y));
                if !(1e-30..=1e30).contains(&exact) {
                    continue;
                }
                for p in [pow_llvmpipe::<true>(x, y), pow_llvmpipe::<false>(x, y)] {
                    worst = worst.max((f64::from(p) - exact).abs() / exact);
                }
            }
        }
        assert!(worst < 2e-5, "worst relative error {worst:e}");
    }

    #[test]
    fn exact_cases() {
        for fused in [true, false] {
            let p = |x: f32, y: f32| if fused { pow_llvmpipe::<true>(x, y) } else { pow_llvmpipe::<false>(x, y) };
            // x^0: 2^0 = 1·Q(0) = 1. 1^y: log2 1 = 0. 0^y: 0 (gallivm's select), 0^0 too.
            assert_eq!(p(0.3, 0.0), 1.0);
            assert_eq!(p(1.0, 77.5), 1.0);
            assert_eq!(p(0.0, 5.0), 0.0);
            assert_eq!(p(0.0, 0.0), 0.0);
            // Powers of two to integer exponents: e·y exact, Q(0) = 1.
            assert_eq!(p(0.5, 3.0), 0.125);
            assert_eq!(p(0.25, 10.0), 2f32.powi(-20));
            // 2^t below 2^−127 is 0; at 2^128 and beyond +∞.
            assert_eq!(p(0.5, 127.5), 0.0);
            assert_eq!(p(4.0, 64.0), f32::INFINITY);
        }
    }
}
