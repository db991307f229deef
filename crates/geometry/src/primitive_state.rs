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
    /// Two-sided lighting is on (§2.14.1): back-facing polygons take other colours than
    /// front-facing ones. (Without it, and without culling, a filled triangle's face changes
    /// nothing, and is not worked out.)
    pub two_sided: bool,
    /// GL_POLYGON_STIPPLE is enabled. Mesa llvmpipe stipples in its draw module's pipeline
    /// (the pstipple stage), so every triangle goes through that pipeline then, with its
    /// decomposition of quads and its culling (see `draw_prepared`); the stipple itself is
    /// the rasterizer's.
    pub polygon_stipple: bool,
    /// GL_LINE_STIPPLE with glLineStipple's factor and pattern; None while disabled.
    pub line_stipple: Option<crate::line_stipple::LineStipple>,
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
            two_sided: false,
            polygon_stipple: false,
            line_stipple: None,
        }
    }
}

impl PrimitiveState {
    /// The polygon modes [front, back] as Mesa's state tracker hands them to the driver: when a
    /// face is culled its mode is replaced by the other face's (st_atom_rasterizer.c,
    /// "simplify when culling is active"). This is visible only for zero-area triangles, whose
    /// mode and culling disagree about their face (see `facing`).
    pub fn effective_polygon_modes(&self) -> [PolygonMode; 2] {
        let [mut front, mut back] = self.polygon_mode;
        if let Some(c) = self.cull {
            if c.includes_front() {
                front = back;
            }
            if c.includes_back() {
                back = front;
            }
        }
        [front, back]
    }
}
