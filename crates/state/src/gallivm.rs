//! Mesa llvmpipe's transcendental arithmetic (gallivm, Mesa 22.3) where both the vertex
//! stage and the fragment stage use it: 2^t from a short minimax polynomial in f32, its
//! multiply-adds fused where llvmpipe fuses them. The lighting crate builds its pow on it
//! (specular and spot exponents), the raster crate its fog factors (GL_EXP, GL_EXP2).

/// 2^f ≈ Q(f) on [0, 1): gallivm's degree-5 coefficients, rounded to f32.
#[allow(clippy::excessive_precision)]
pub const EXP2_POLY: [f32; 6] = [
    1.0,
    0.693_153_073_200_168_932_794_f64 as f32,
    0.240_153_617_044_375_388_211_f64 as f32,
    0.055_826_318_053_295_666_477_5_f64 as f32,
    0.008_989_340_090_494_663_911_01_f64 as f32,
    0.001_877_576_675_191_479_126_99_f64 as f32,
];

/// Whether llvmpipe fuses the multiply-adds of these polynomials on this CPU: it compiles
/// for the host, and LLVM fuses them where the CPU has FMA (x86-64 with FMA, every AArch64).
pub fn fuses() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("fma");
    #[cfg(target_arch = "aarch64")]
    return true;
    #[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
    false
}

/// a·b + c, fused or with two roundings.
#[inline(always)]
pub fn mad<const FUSED: bool>(a: f32, b: f32, c: f32) -> f32 {
    if FUSED { a.mul_add(b, c) } else { a * b + c }
}

/// c0 + … + c5·x⁵ as (c0 + x²(c2 + x²c4)) + x·(c1 + x²(c3 + x²c5)).
#[inline(always)]
pub fn polynomial6<const FUSED: bool>(x: f32, c: &[f32; 6]) -> f32 {
    let x2 = x * x;
    let even = mad::<FUSED>(x2, mad::<FUSED>(x2, c[4], c[2]), c[0]);
    let odd = mad::<FUSED>(x2, mad::<FUSED>(x2, c[5], c[3]), c[1]);
    mad::<FUSED>(odd, x, even)
}

/// gallivm's 2^t: t clamped to [−126.99999, 128] (NaN to the upper bound), 2^⌊t⌋ made from
/// the bits (2^128 is +∞), 2^(t − ⌊t⌋) from [`EXP2_POLY`].
#[inline(always)]
pub fn exp2<const FUSED: bool>(t: f32) -> f32 {
    // (Selects, not f32::min/max, whose NaN rules do not vectorise.)
    let t = if t < 128.0 { t } else { 128.0 };
    let t = if t > -126.99999_f64 as f32 { t } else { -126.99999_f64 as f32 };
    let whole = t.floor();
    // 2^⌊t⌋ from its bits: ⌊t⌋ ∈ [−127, 128] gives +0 to +∞. The biased exponent ⌊t⌋ + 127
    // ∈ [0, 255] is read from the low bits of 2^23 + ⌊t⌋ + 127 (exact), which vectorises
    // where a float-to-integer cast (saturating in Rust) is done lane by lane.
    let biased = (whole + (127.0 + 8_388_608.0)).to_bits() - 0x4b00_0000;
    let scale = f32::from_bits(biased << 23);
    scale * polynomial6::<FUSED>(t - whole, &EXP2_POLY)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_powers_and_bounds() {
        for t in [-3.0f32, 0.0, 1.0, 10.0] {
            // Q(0) = 1: integer t gives exactly 2^t.
            assert_eq!(exp2::<true>(t), 2f32.powf(t));
            assert_eq!(exp2::<false>(t), 2f32.powf(t));
        }
        assert_eq!(exp2::<true>(200.0), f32::INFINITY);
        assert_eq!(exp2::<true>(-500.0), 0.0, "2^-127 from the bits is +0");
        assert_eq!(exp2::<true>(f32::NAN), f32::INFINITY, "NaN is clamped to the upper bound");
        let e = exp2::<true>(-0.5);
        assert!((e - std::f32::consts::FRAC_1_SQRT_2).abs() < 2e-7, "{e}");
    }
}
