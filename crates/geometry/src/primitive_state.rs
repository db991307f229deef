//! The primitive-level state geometry reads: facing, culling, polygon mode, shading, sizes.

use glimmer_state::{Face, FrontFace, PolygonMode};

/// Everything about a draw call that decides which primitives reach rasterization and how.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimitiveState {
    /// glFrontFace (initially CCW).
    pub front_face: FrontFace,
    /// glCullFace when GL_CULL_FACE is enabled; None while it is disabled.
    pub cull: Option<Face>,
    /// glPolygonMode for [front, back] faces (initially FILL, FILL).
    pub polygon_mode: [PolygonMode; 2],
    /// glShadeModel(GL_FLAT).
    pub flat: bool,
    /// glPointSize.
    pub point_size: f32,
    /// glLineWidth.
    pub line_width: f32,
    /// Mesa llvmpipe turns on an x/y guard band when the framebuffer has no depth/stencil
    /// buffer (lp_state_derived.c, check_linear_rasterizer). It changes only how points are
    /// clipped (and lines, in newer Mesa): a point whose centre is left or right of the
    /// viewport is kept and left to the rasterizer's scissor. Triangles are always clipped.
    pub guard_band_xy: bool,
}

impl Default for PrimitiveState {
    fn default() -> Self {
        PrimitiveState {
            front_face: FrontFace::Ccw,
            cull: None,
            polygon_mode: [PolygonMode::Fill; 2],
            flat: false,
            point_size: 1.0,
            line_width: 1.0,
            guard_band_xy: false,
        }
    }
}
