//! User clip planes (§2.12): up to [`MAX_CLIP_PLANES`] plane equations and their enables.

use glam::{Mat4, Vec4};

/// GL_MAX_CLIP_PLANES: Mesa 22.3.6 llvmpipe reports 8 (GL_CLIP_PLANE0..7 are all valid).
pub const MAX_CLIP_PLANES: usize = 8;

/// A set of user clip planes: the equations and one enable bit per plane (bit i = plane i).
///
/// The context keeps them in eye coordinates (glClipPlane's transformed equation); geometry
/// receives them in clip coordinates (see [`UserClipPlanes::to_clip_space`]). A point p is
/// inside plane i when dot(plane_i, p) ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UserClipPlanes {
    pub planes: [Vec4; MAX_CLIP_PLANES],
    pub enabled: u8,
}

impl UserClipPlanes {
    /// No plane enabled (the initial state: every equation (0,0,0,0), all disabled).
    pub const NONE: UserClipPlanes = UserClipPlanes { planes: [Vec4::ZERO; MAX_CLIP_PLANES], enabled: 0 };

    pub fn is_enabled(&self, i: usize) -> bool {
        i < MAX_CLIP_PLANES && self.enabled & (1 << i) != 0
    }

    pub fn set_enabled(&mut self, i: usize, on: bool) {
        if i < MAX_CLIP_PLANES {
            if on {
                self.enabled |= 1 << i;
            } else {
                self.enabled &= !(1 << i);
            }
        }
    }

    /// The enabled planes carried from eye to clip coordinates by the projection whose inverse
    /// is `projection_inverse`: each becomes plane · P⁻¹ (row vector times the inverse), so that
    /// dot(plane · P⁻¹, P·e) = dot(plane, e). Mesa 22.3.6 llvmpipe does this (`_ClipUserPlane`,
    /// handed to its draw module, which dots it with the clip-space position), with P⁻¹ as
    /// Mesa's matrix code computes it (see [`crate::mesa_matrix`]): a glam inverse differs from
    /// it in the last bits, enough to move the clipped edge of some pixels.
    /// Disabled planes are left as they are.
    pub fn to_clip_space(&self, projection_inverse: &Mat4) -> UserClipPlanes {
        let mut out = *self;
        for (i, p) in out.planes.iter_mut().enumerate() {
            if self.is_enabled(i) {
                *p = plane_times_matrix(*p, projection_inverse);
            }
        }
        out
    }
}

/// The row vector `plane` times `m`: component j is Σᵢ `plane[i]`·m(i, j), summed left to right
/// (the order of Mesa's `_mesa_transform_vector`).
pub fn plane_times_matrix(plane: Vec4, m: &Mat4) -> Vec4 {
    let dot = |c: Vec4| plane.x * c.x + plane.y * c.y + plane.z * c.z + plane.w * c.w;
    Vec4::new(dot(m.x_axis), dot(m.y_axis), dot(m.z_axis), dot(m.w_axis))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_times_matrix_is_row_vector_product() {
        // m has columns (1,2,3,4), (5,6,7,8), ...: m(i, j) = 4j + i + 1.
        let m = Mat4::from_cols_array(&[1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15., 16.]);
        let p = Vec4::new(1.0, 0.0, 2.0, -1.0);
        // component 0: 1·1 + 0·2 + 2·3 − 1·4 = 3; component 1: 5 + 14 − 8 = 11;
        // component 2: 9 + 22 − 12 = 19; component 3: 13 + 30 − 16 = 27.
        assert_eq!(plane_times_matrix(p, &m), Vec4::new(3.0, 11.0, 19.0, 27.0));
    }

    #[test]
    fn clip_space_plane_gives_the_eye_distance() {
        // Ortho-like projection scaling x by 2 and translating z: P·e = (2x, y, z − 1, 1).
        let p = Mat4::from_cols_array(&[2., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., -1., 1.]);
        let mut planes = UserClipPlanes::NONE;
        planes.planes[2] = Vec4::new(1.0, 0.0, 1.0, 0.5); // x + z + 0.5 ≥ 0 in eye space
        planes.set_enabled(2, true);
        let clip = planes.to_clip_space(&p.inverse());
        // P⁻¹ maps c to (c.x/2, c.y, c.z + c.w, c.w): plane · P⁻¹ = (0.5, 0, 1, 1 + 0.5).
        assert_eq!(clip.planes[2], Vec4::new(0.5, 0.0, 1.0, 1.5));
        let e = Vec4::new(0.25, 3.0, -2.0, 1.0); // eye distance 0.25 − 2 + 0.5 = −1.25
        let c = p * e; // (0.5, 3, −3, 1): clip distance 0.25 − 3 + 1.5 = −1.25
        assert_eq!(clip.planes[2].dot(c), -1.25);
    }
}
