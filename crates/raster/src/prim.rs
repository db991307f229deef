//! A primitive after setup: edge planes, bounding box and attribute planes.

use crate::fixed::{Plane, Rect};
use crate::interp::Interp;

/// A triangle (3 planes), line or point (4 planes each), ready to rasterize.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prim {
    pub planes: [Plane; 4],
    pub n_planes: u8,
    /// Covered pixels lie inside this box (already clipped to the framebuffer).
    pub bbox: Rect,
    pub interp: Interp,
    /// Index into the scene's deduplicated fragment states.
    pub state: u32,
}

/// glClear of the whole framebuffer; the colour already unorm8, the depth as given (its
/// conversion depends on the depth buffer, known when the scene is rendered).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClearOp {
    pub color: Option<[u8; 4]>,
    pub color_mask: [bool; 4],
    pub depth: Option<f64>,
}

/// One binned operation.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Op {
    Clear(ClearOp),
    Prim(Prim),
}
