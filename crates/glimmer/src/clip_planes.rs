//! glClipPlane / glGetClipPlane (§2.12) and the user clip planes a draw clips against.

use glimmer_state::{gl, plane_times_matrix, GlError, GlResult, UserClipPlanes, Vec4, MAX_CLIP_PLANES};

use crate::command::Command;
use crate::Context;

/// The plane index of GL_CLIP_PLANEi, or INVALID_ENUM.
fn plane_index(plane: u32) -> GlResult<usize> {
    let i = plane.wrapping_sub(gl::CLIP_PLANE0) as usize;
    if i < MAX_CLIP_PLANES { Ok(i) } else { Err(GlError::InvalidEnum) }
}

impl Context {
    /// glClipPlane: compiled into display lists; INVALID_OPERATION between Begin and End,
    /// INVALID_ENUM for a plane past GL_CLIP_PLANE7 (Mesa 22.3.6: MAX_CLIP_PLANES = 8).
    pub fn gl_clip_plane(&mut self, plane: u32, equation: &[f64; 4]) {
        // Mesa converts the doubles to float before anything else (and stores floats in lists).
        let equation = Vec4::new(equation[0] as f32, equation[1] as f32, equation[2] as f32, equation[3] as f32);
        let _ = self.submit(Command::ClipPlane { plane, equation });
    }

    /// glGetClipPlane: the stored eye-space equation as doubles; None (and the error recorded)
    /// between Begin and End (INVALID_OPERATION, checked first as in Mesa) or for a bad plane.
    pub fn gl_get_clip_plane(&mut self, plane: u32) -> Option<[f64; 4]> {
        self.outside_begin_end().ok()?;
        match plane_index(plane) {
            Ok(i) => Some(self.state.transform.clip_planes.planes[i].to_array().map(f64::from)),
            Err(e) => {
                self.record_error(e);
                None
            }
        }
    }

    /// §2.12: the plane is stored as p · M⁻¹ with M the current modelview matrix, so that
    /// dot(stored, eye position) is the plane's value at the vertex's object position. M⁻¹ is
    /// the inverse Mesa 22.3.6 computes (its matrix analysis, then the routine of the matrix's
    /// type; the identity for a singular matrix): see `glimmer_state::mesa_matrix`. Mesa then
    /// brings an enabled plane to clip space at once, analysing the projection.
    pub(crate) fn execute_clip_plane(&mut self, plane: u32, equation: Vec4) -> GlResult {
        let i = plane_index(plane)?;
        let inverse = self.modelview.analysed_inverse();
        self.state.transform.clip_planes.planes[i] = plane_times_matrix(equation, &inverse);
        if self.state.transform.clip_planes.is_enabled(i) {
            self.projection.analyse();
        }
        Ok(())
    }

    /// The enabled user planes in clip coordinates (eye plane · P⁻¹ with the current
    /// projection, P⁻¹ as Mesa computes it), as Mesa llvmpipe clips against them; none
    /// enabled costs nothing. This is a draw, where Mesa analyses both matrices.
    pub(crate) fn user_clip_planes(&mut self) -> UserClipPlanes {
        self.modelview.analyse();
        let projection_inverse = self.projection.analysed_inverse();
        let planes = &self.state.transform.clip_planes;
        if planes.enabled == 0 {
            return UserClipPlanes::NONE;
        }
        planes.to_clip_space(&projection_inverse)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> Context {
        Context::new(8, 8).expect("8x8 context")
    }

    fn near(a: [f64; 4], b: [f64; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn plane_is_stored_in_eye_coordinates() {
        let mut c = ctx();
        // M = T(0,0,−5): eye z = object z − 5, so z_obj + 1 ≥ 0 is z_eye + 6 ≥ 0.
        c.gl_translatef(0.0, 0.0, -5.0);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 3, &[0.0, 0.0, 1.0, 1.0]);
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 + 3), Some([0.0, 0.0, 1.0, 6.0]));
        // M = R(90° about z): the object x axis is the eye y axis, so x_obj ≥ 0 is y_eye ≥ 0.
        c.gl_load_identity();
        c.gl_rotatef(90.0, 0.0, 0.0, 1.0);
        c.gl_clip_plane(gl::CLIP_PLANE0, &[1.0, 0.0, 0.0, 0.0]);
        let p = c.gl_get_clip_plane(gl::CLIP_PLANE0).unwrap();
        assert!(near(p, [0.0, 1.0, 0.0, 0.0]), "{p:?}");
        // Mesa 22.3.6 measured: R(30° about z)·T(1,0,0) turns (1,2,3,4) into
        // (−0.133974612, 2.2320509, 3, 3): x_obj = x_eye·cos30 + y_eye·sin30 − 1, y_obj = −x_eye·sin30
        // + y_eye·cos30, so the plane is (cos30 − 2 sin30, sin30 + 2 cos30, 3, 4 − 1).
        c.gl_load_identity();
        c.gl_rotatef(30.0, 0.0, 0.0, 1.0);
        c.gl_translatef(1.0, 0.0, 0.0);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 7, &[1.0, 2.0, 3.0, 4.0]);
        let p = c.gl_get_clip_plane(gl::CLIP_PLANE0 + 7).unwrap();
        let (s, k) = (0.5f64, 3f64.sqrt() / 2.0);
        assert!(near(p, [k - 2.0 * s, s + 2.0 * k, 3.0, 3.0]), "{p:?}");
        assert_eq!(c.get_error(), None);
    }

    #[test]
    fn errors_match_mesa() {
        let mut c = ctx();
        c.gl_clip_plane(gl::CLIP_PLANE0 + 8, &[1.0; 4]);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 - 1), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        c.gl_enable(gl::CLIP_PLANE0 + 8);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        c.gl_begin(gl::TRIANGLES);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 9, &[1.0; 4]); // Begin/End is checked first
        c.gl_end();
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        c.gl_begin(gl::TRIANGLES);
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0), None);
        c.gl_end();
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        // Nothing was stored by the failed calls.
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0), Some([0.0; 4]));
    }

    #[test]
    fn enables_lists_and_attribute_groups() {
        let mut c = ctx();
        let list = c.gl_gen_lists(1);
        c.gl_new_list(list, gl::COMPILE);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 6, &[0.0, 0.0, 1.0, 1.0]);
        c.gl_enable(gl::CLIP_PLANE0 + 6);
        c.gl_end_list();
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 + 6), Some([0.0; 4]), "compiled, not executed");
        c.gl_translatef(0.0, 0.0, 2.0); // the list's plane is transformed when it runs
        c.gl_call_list(list);
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 + 6), Some([0.0, 0.0, 1.0, -1.0]));
        assert!(c.gl_is_enabled(gl::CLIP_PLANE0 + 6));
        // TRANSFORM_BIT saves equations and enables; ENABLE_BIT the enables.
        c.gl_push_attrib(gl::TRANSFORM_BIT);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 6, &[1.0; 4]);
        c.gl_disable(gl::CLIP_PLANE0 + 6);
        c.gl_pop_attrib();
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 + 6), Some([0.0, 0.0, 1.0, -1.0]));
        assert!(c.gl_is_enabled(gl::CLIP_PLANE0 + 6));
        c.gl_push_attrib(gl::ENABLE_BIT);
        c.gl_disable(gl::CLIP_PLANE0 + 6);
        c.gl_enable(gl::CLIP_PLANE0 + 1);
        c.gl_clip_plane(gl::CLIP_PLANE0 + 6, &[1.0; 4]);
        c.gl_pop_attrib();
        assert!(c.gl_is_enabled(gl::CLIP_PLANE0 + 6));
        assert!(!c.gl_is_enabled(gl::CLIP_PLANE0 + 1));
        assert_eq!(c.gl_get_clip_plane(gl::CLIP_PLANE0 + 6), Some([1.0, 1.0, 1.0, -1.0]), "ENABLE_BIT keeps equations");
        assert_eq!(c.get_error(), None);
    }

    #[test]
    fn plane_index_accepts_the_eight_planes_only() {
        assert_eq!(plane_index(gl::CLIP_PLANE0), Ok(0));
        assert_eq!(plane_index(gl::CLIP_PLANE0 + 7), Ok(7));
        assert_eq!(plane_index(gl::CLIP_PLANE0 + 8), Err(GlError::InvalidEnum));
        assert_eq!(plane_index(gl::CLIP_PLANE0 - 1), Err(GlError::InvalidEnum));
    }
}
