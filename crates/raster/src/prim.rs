//! A primitive after setup: edge planes, bounding box and attribute planes.

use crate::fixed::{Plane, Rect};
use crate::interp::Interp;
use crate::ScissorBox;

/// A triangle (3 planes), line or point (4 planes each), ready to rasterize.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prim {
    pub planes: [Plane; 4],
    pub n_planes: u8,
    /// Covered pixels lie inside this box (clipped to the framebuffer and the scissor box
    /// when the scene is binned).
    pub bbox: Rect,
    pub interp: Interp,
    /// Index into the scene's deduplicated fragment states.
    pub state: u32,
}

/// glClear of the framebuffer, or of its scissor box (§4.2.3); the colour already unorm8,
/// the depth as given (its conversion depends on the depth buffer, known when the scene is
/// rendered).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClearOp {
    pub color: Option<[u8; 4]>,
    pub color_mask: [bool; 4],
    pub depth: Option<f64>,
    pub scissor: Option<ScissorBox>,
    /// The pixels cleared (rasterizer coordinates): set when the scene is binned, once the
    /// framebuffer size is known.
    pub rect: Rect,
}

/// One binned operation.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Op {
    Clear(ClearOp),
    Prim(Prim),
}
