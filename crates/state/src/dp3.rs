//! The dot product of Mesa llvmpipe's fixed-function vertex program.
//!
//! Mesa builds fixed-function lighting as a vertex program whose DP3s llvmpipe evaluates one
//! component at a time, summing the products from the last one down: x + (y + z), where
//! glam (and C code) sum (x + y) + z. Quantities Mesa computes in its vertex program (the
//! eye-space normal, n·VP, n·ĥ, ‖VP‖, the spot cosine, the normalisations) use [`dp3()`];
//! those it computes on the CPU when the state changes (a directional light's direction and
//! half vector, the spot direction) keep C's order. (Measured with OSMesa on float colour
//! buffers, where the lit colour of a flat-shaded triangle is stored exactly: see
//! `crates/lighting/tests/osmesa/t9.c`.)

use glam::Vec3;

/// a·b as llvmpipe's DP3: a.x·b.x + (a.y·b.y + a.z·b.z).
#[inline(always)]
pub fn dp3(a: Vec3, b: Vec3) -> f32 {
    (a.x * b.x) + ((a.y * b.y) + (a.z * b.z))
}

/// `v` normalised as the vertex program does (DP3, RSQ, MUL): v·(1/√(v·v)), or zero where
/// that reciprocal is not a positive finite number (v zero, or its square not finite).
#[inline(always)]
pub fn normalize_dp3(v: Vec3) -> Vec3 {
    let rcp = 1.0 / dp3(v, v).sqrt();
    if rcp.is_finite() && rcp > 0.0 { v * rcp } else { Vec3::ZERO }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sum's order shows where the products differ by many orders of magnitude:
    /// 1 + (2⁻²⁴ + 2⁻²⁴) = 1 + 2⁻²³ exactly, while (1 + 2⁻²⁴) + 2⁻²⁴ rounds (ties to even)
    /// to 1 at each step.
    #[test]
    fn sums_from_the_last_component_down() {
        let tiny = 2f32.powi(-24);
        let (a, b) = (Vec3::new(1.0, tiny, tiny), Vec3::ONE);
        assert_eq!(dp3(a, b), 1.0 + 2f32.powi(-23));
        assert_eq!(a.dot(b), 1.0, "glam's order, for contrast");
    }

    #[test]
    fn normalizes_by_the_reciprocal_square_root() {
        // (3, 4, 0): 1/√25 = 0.2 rounded, times each component.
        let r = 1.0f32 / 5.0;
        assert_eq!(normalize_dp3(Vec3::new(3.0, 4.0, 0.0)), Vec3::new(3.0 * r, 4.0 * r, 0.0));
        assert_eq!(normalize_dp3(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(normalize_dp3(Vec3::new(f32::MAX, 0.0, 0.0)), Vec3::ZERO, "v·v overflows");
    }
}
