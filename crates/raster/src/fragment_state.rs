//! The per-fragment state a primitive is drawn with (§4.1).

use glimmer_state::{BlendFactor, DepthFunc};

/// Everything after coverage and interpolation: colour sum, depth test, blending, masks.
/// A `Scene` keeps one of these per batch of primitives that share it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentState {
    /// GL_DEPTH_TEST
    pub depth_test: bool,
    pub depth_func: DepthFunc,
    /// glDepthMask
    pub depth_write: bool,
    /// GL_BLEND with (src, dst) factors.
    pub blend: Option<(BlendFactor, BlendFactor)>,
    /// glColorMask (r, g, b, a).
    pub color_mask: [bool; 4],
    /// Add the secondary colour to the primary (§3.9). Always on while lighting is enabled.
    pub color_sum: bool,
    /// Flat shading: the colours of the provoking vertex (already copied into every vertex
    /// by geometry) are used as they are, without interpolation.
    pub flat: bool,
}

impl Default for FragmentState {
    fn default() -> Self {
        FragmentState {
            depth_test: false,
            depth_func: DepthFunc::Less,
            depth_write: true,
            blend: None,
            color_mask: [true; 4],
            color_sum: false,
            flat: false,
        }
    }
}
