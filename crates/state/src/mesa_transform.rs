//! Mesa's C matrix–vector products (m_xform.h's TRANSFORM_POINT and TRANSFORM_NORMAL), in its
//! order of operations, for the values Mesa computes on the CPU (object-space lights, the
//! raster position) that glimmer must reproduce bit for bit.

use glam::{Mat4, Vec3, Vec4};

/// m·p: ((m0·x + m4·y) + m8·z) + m12·w per row.
pub fn transform_point(m: &Mat4, p: Vec4) -> Vec4 {
    let c = m.to_cols_array();
    let row = |i: usize| c[i] * p.x + c[4 + i] * p.y + c[8 + i] * p.z + c[12 + i] * p.w;
    Vec4::new(row(0), row(1), row(2), row(3))
}

/// The direction times the upper 3×3 of `m` from the left (its transpose applied):
/// ((m0·x + m1·y) + m2·z) for the first component. With the modelview's inverse, the eye
/// normal of object normal `d`.
pub fn transform_normal(m: &Mat4, d: Vec3) -> Vec3 {
    let c = m.to_cols_array();
    let row = |i: usize| c[4 * i] * d.x + c[4 * i + 1] * d.y + c[4 * i + 2] * d.z;
    Vec3::new(row(0), row(1), row(2))
}
