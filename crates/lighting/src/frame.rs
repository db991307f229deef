//! The coordinate space the lighting is computed in.
//!
//! §2.14 lights in eye coordinates. Mesa lights in object coordinates instead whenever it can
//! (its `_NeedEyeCoords` false): when every enabled light is directional and not a spotlight,
//! the viewer is at infinity and the modelview preserves lengths (only rotations and
//! translations). It then leaves the normals untransformed and moves the lights into object
//! space on the CPU (`compute_light_positions`): a light's direction through the inverse
//! modelview, and the viewer's direction (0, 0, 1) through the modelview's transpose. The
//! result is the same up to rounding; matching it bit for bit needs the same steps (measured
//! with OSMesa float buffers: `tests/osmesa/t12.c`; a spotlight keeps everything in eye space,
//! 2,000 of 2,000 cases there against at most 485 in object space).

use glimmer_state::mesa_transform::{transform_normal, transform_point};
use glimmer_state::{Light, LightingState, Mat4, Vec3};

/// Where [`crate::LightingSetup`] puts the lights, and so where the normals it is given live.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightingFrame {
    /// Eye coordinates: normals transformed by the inverse transpose of the modelview.
    Eye,
    /// Object coordinates under `modelview` (length-preserving), whose inverse (Mesa's, from
    /// its matrix analysis) is `inverse`: normals used as given (and normalised there with
    /// GL_NORMALIZE).
    Object { modelview: Mat4, inverse: Mat4 },
}

impl LightingFrame {
    /// The frame Mesa lights `state` in under a modelview with this inverse, `length_preserving`
    /// saying whether the modelview's flags are only rotations and translations.
    pub fn for_state(state: &LightingState, modelview: &Mat4, inverse: &Mat4, length_preserving: bool) -> Self {
        let all_directional = state.enabled_lights().all(|(_, l)| !l.is_positional() && !l.is_spot());
        if all_directional && !state.model.local_viewer && length_preserving {
            LightingFrame::Object { modelview: *modelview, inverse: *inverse }
        } else {
            LightingFrame::Eye
        }
    }

    /// `light` as the setup sees it in this frame: its position moved into object space (a
    /// light there is directional and no spotlight).
    pub(crate) fn light(&self, light: &Light) -> Light {
        match self {
            LightingFrame::Eye => *light,
            LightingFrame::Object { inverse, .. } => Light { position: transform_point(inverse, light.position), ..*light },
        }
    }

    /// The direction to a viewer at infinity: +z in eye space; in object space +z through the
    /// modelview's transpose, i.e. its third row.
    pub(crate) fn viewer_direction(&self) -> Vec3 {
        match self {
            LightingFrame::Eye => Vec3::Z,
            LightingFrame::Object { modelview, .. } => transform_normal(modelview, Vec3::Z),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glimmer_state::Vec4;

    #[test]
    fn object_space_only_for_directional_lights_an_infinite_viewer_and_rigid_motions() {
        let mut s = LightingState { enabled: true, ..Default::default() };
        s.lights[0].enabled = true;
        let (m, inv) = (Mat4::from_rotation_z(0.3), Mat4::from_rotation_z(-0.3));
        assert!(matches!(LightingFrame::for_state(&s, &m, &inv, true), LightingFrame::Object { .. }));
        assert_eq!(LightingFrame::for_state(&s, &m, &inv, false), LightingFrame::Eye, "a scale");
        s.model.local_viewer = true;
        assert_eq!(LightingFrame::for_state(&s, &m, &inv, true), LightingFrame::Eye, "local viewer");
        s.model.local_viewer = false;
        s.lights[1].enabled = true;
        s.lights[1].position = Vec4::new(0.0, 0.0, 1.0, 1.0);
        assert_eq!(LightingFrame::for_state(&s, &m, &inv, true), LightingFrame::Eye, "a positional light");
        s.lights[1].enabled = false;
        assert!(matches!(LightingFrame::for_state(&s, &m, &inv, true), LightingFrame::Object { .. }));
        s.lights[0].spot_cutoff = 45.0;
        assert_eq!(LightingFrame::for_state(&s, &m, &inv, true), LightingFrame::Eye, "a spotlight");
    }

    /// Hand-computed with a quarter turn about z (exact in f32): M maps x → y, so the inverse
    /// maps the eye-space direction (0, 1, 0) back to (1, 0, 0); the viewer's +z stays +z.
    #[test]
    fn lights_move_into_object_space() {
        let m = Mat4::from_cols_array(&[0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let inv = m.transpose();
        let frame = LightingFrame::Object { modelview: m, inverse: inv };
        let mut l = Light::initial_set()[0];
        l.position = Vec4::new(0.0, 1.0, 0.0, 0.0);
        let moved = frame.light(&l);
        assert_eq!(moved.position, Vec4::new(1.0, 0.0, 0.0, 0.0));
        assert_eq!(frame.viewer_direction(), Vec3::Z, "a turn about z keeps +z");
        // A quarter turn about x maps object +y to eye +z: the viewer's +z is object +y.
        let rx = Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let frame = LightingFrame::Object { modelview: rx, inverse: rx.transpose() };
        assert_eq!(frame.viewer_direction(), Vec3::Y);
        assert_eq!(LightingFrame::Eye.light(&l), l);
    }
}
