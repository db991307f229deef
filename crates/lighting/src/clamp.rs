//! The clamp of lit colours to \[0, 1\] (§2.14.6), shared by the scalar and the batch paths.

use glimmer_state::Vec4;

/// `v` clamped to \[0, 1\] the way Mesa llvmpipe clamps lit colours: first the minimum with 1,
/// which is 1 for NaN, then the maximum with 0 (which makes −0 +0).
///
/// The specification says nothing of NaN. A lit colour is NaN when a specular term overflows
/// (pow(n·ĥ, srm) = +∞ for an unnormalised normal, times a light-product channel of 0) or when
/// an input is NaN; llvmpipe then draws 1 (measured with OSMesa into a float buffer,
/// `tests/osmesa/t8.c`), where the other order of the two operations would give 0.
#[inline(always)]
pub(crate) fn clamp_lit(v: f32) -> f32 {
    // NaN fails `v < 1.0` (so takes 1), then passes `hi > 0.0`.
    let hi = if v < 1.0 { v } else { 1.0 };
    if hi > 0.0 { hi } else { 0.0 }
}

/// [`clamp_lit`] of each component.
#[inline(always)]
pub(crate) fn clamp_lit4(v: Vec4) -> Vec4 {
    Vec4::new(clamp_lit(v.x), clamp_lit(v.y), clamp_lit(v.z), clamp_lit(v.w))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_is_one_and_the_rest_is_a_clamp() {
        assert_eq!(clamp_lit(f32::NAN).to_bits(), 1.0f32.to_bits());
        assert_eq!(clamp_lit(f32::INFINITY), 1.0);
        assert_eq!(clamp_lit(f32::NEG_INFINITY), 0.0);
        assert_eq!(clamp_lit(-0.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(clamp_lit(-0.25), 0.0);
        assert_eq!(clamp_lit(0.25), 0.25);
        assert_eq!(clamp_lit(1.5), 1.0);
        assert_eq!(clamp_lit(f32::MIN_POSITIVE), f32::MIN_POSITIVE);
        let v = clamp_lit4(Vec4::new(f32::NAN, 0.5, -1.0, 2.0));
        assert_eq!(v, Vec4::new(1.0, 0.5, 0.0, 1.0));
    }
}
