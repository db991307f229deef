//! The spotlight factor (§2.14.1, eq. 2.5).

/// cos(crli), computed the way Mesa does: the angle is converted to radians in double
/// precision, its cosine taken in single precision, and a negative result clamped to 0.
/// Mesa llvmpipe: `_CosCutoff = cosf(cutoff·π/180)`, then `max(_CosCutoff, 0)`; so a 90°
/// cutoff gives exactly 0 (single-precision cos(π/2) is −4.4e-8).
pub fn cos_cutoff(cutoff_degrees: f32) -> f32 {
    let radians = (f64::from(cutoff_degrees) * std::f64::consts::PI / 180.0) as f32;
    radians.cos().max(0.0)
}

/// The spot factor of a spotlight (crli ≠ 180) for `x` = P̂pliV · ŝdli, the cosine of the
/// angle between the spot direction and the light→vertex direction.
///
/// §2.14.1 says x ≥ cos(crli) ⇒ x^srli. Mesa llvmpipe tests strictly (`cos < x`, an SLT in
/// ffvertex_prog.c), so a vertex exactly on the cone (e.g. cutoff 0 with the vertex on the
/// axis, or cutoff 90 with the vertex beside the light) gets 0. We do the same.
/// The power is llvmpipe's ([`crate::pow::pow`]). Since cos(crli) ≥ 0 here, x > 0 whenever
/// the power is taken, so the spec's clamped dot (⊙) makes no difference and 0^0 never arises.
#[inline]
pub fn spot_factor(x: f32, cos_cutoff: f32, exponent: f32) -> f32 {
    if x > cos_cutoff {
        if exponent == 0.0 {
            1.0
        } else {
            crate::pow::pow(x, exponent)
        }
    } else {
        0.0
    }
}
