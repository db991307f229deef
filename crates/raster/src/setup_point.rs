//! Point setup, following Mesa llvmpipe's lp_setup_point.c (Mesa 22.3, non-sprite points).
//!
//! Mesa 22.3 rasterizes GL points (no point sprites) with the legacy rule of GL 2.1 §3.4:
//! a square of round(size) pixels (at least 1), see [`setup_point`]. Verified against OSMesa
//! (tests/mesa_compare.rs, points_match_mesa). All attributes are constant: the vertex's.

use crate::fixed::{BOTTOM_EDGE_RULE, FIXED_ONE, MAX_COORD, Rect, snap};
use crate::command::SetupVertex;
use crate::interp::{Interp, vertex_attrs};
use crate::prim::{Prim, PrimColor, Shape};

/// Set up a point of packed colour `color` (the vertex's primary colour, plus its secondary
/// colour with colour sum).
pub(crate) fn setup_point(v: &SetupVertex, size: f32, color: u32, width: i32, height: i32, state: u32) -> Option<Prim> {
    let pos = v.position;
    if !(pos.x.abs() <= MAX_COORD && pos.y.abs() <= MAX_COORD && pos.z.is_finite() && pos.w.is_finite()) {
        return None;
    }
    // llvmpipe clamps to LP_MAX_POINT_WIDTH (255); NaN sizes become 1.
    let size = if size.is_nan() { 1.0 } else { size.min(255.0) };
    let (px, py) = (pos.x, pos.y);
    let adj = BOTTOM_EDGE_RULE as i32;
    // Mesa's GL legacy (non-sprite) point rule: the size is rounded to a whole number of
    // pixels; odd sizes centre on the pixel containing the vertex, even sizes on the pixel
    // corner nearest to it. In GL window coordinates a size-1 point at (x, y) covers pixel
    // (floor(x), floor(y)).
    let x0 = snap(px);
    let y0 = snap(py) - adj;
    let fixed_width = FIXED_ONE.max((snap(size) + FIXED_ONE / 2 - 1) & !(FIXED_ONE - 1));
    let int_width = fixed_width >> 8;
    let (bx0, by0) = if int_width == 1 {
        (x0 >> 8, y0 >> 8)
    } else if int_width & 1 == 1 {
        ((x0 >> 8) - (int_width - 1) / 2, (y0 >> 8) - (int_width - 1) / 2)
    } else {
        (((x0 + FIXED_ONE / 2) >> 8) - int_width / 2, ((y0 + FIXED_ONE / 2) >> 8) - int_width / 2)
    };
    let bbox = Rect { x0: bx0, y0: by0, x1: bx0 + int_width - 1, y1: by0 + int_width - 1 }.clip_to(width, height)?;
    // The covered pixels are exactly the box: no edges.
    Some(Prim::new(Shape::Box, [[0; 2]; 3], bbox, Interp::constant(vertex_attrs(v)), state, PrimColor::Constant(color)))
}
