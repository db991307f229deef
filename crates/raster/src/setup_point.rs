//! Point setup, following Mesa llvmpipe's lp_setup_point.c (Mesa 22.3, non-sprite points).
//!
//! Mesa 22.3 rasterizes GL points (no point sprites) with the legacy rule of GL 2.1 §3.4:
//! a square of round(size) pixels (at least 1), see [`setup_point`]. Verified against OSMesa
//! (tests/mesa_compare.rs, points_match_mesa). All attributes are constant: the vertex's.

use crate::fixed::{BOTTOM_EDGE_RULE, FIXED_ONE, MAX_COORD, Rect, snap_iround};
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
    // The centre and size snap to 1/256 pixel with ties away from zero (llvmpipe's point
    // setup uses util_iround, not the triangles' round-to-even): a centre at y = 255 + 128.5/256
    // snaps to 65409, and a 2-pixel point there covers rows 255–256, not 254–255.
    let x0 = snap_iround(px);
    let y0 = snap_iround(py) - adj;
    let fixed_width = FIXED_ONE.max((snap_iround(size) + FIXED_ONE / 2 - 1) & !(FIXED_ONE - 1));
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

/// Set up the box of pixels `x0..=x1` on row `y` (rasterizer coordinates), every attribute
/// `v`'s, of packed colour `color` (a run of a bitmap's set bits); None when it lies outside
/// the framebuffer or `v`'s depth is not finite.
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_pixel_run(v: &SetupVertex, x0: i32, x1: i32, y: i32, color: u32, width: i32, height: i32, state: u32) -> Option<Prim> {
    if !(v.position.z.is_finite() && v.position.w.is_finite()) || x0 > x1 {
        return None;
    }
    let bbox = Rect { x0, y0: y, x1, y1: y }.clip_to(width, height)?;
    Some(Prim::new(Shape::Box, [[0; 2]; 3], bbox, Interp::constant(vertex_attrs(v)), state, PrimColor::Constant(color)))
}

/// Set up the pixels of row `y` (rasterizer coordinates) from column `x0` on whose bit of
/// `mask` is set (bit i: column x0 + i), every attribute `v`'s, of packed colour `color`;
/// None when none of them lies inside the framebuffer or `v`'s depth is not finite.
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_pixel_mask(v: &SetupVertex, x0: i32, y: i32, mask: u64, color: u32, width: i32, height: i32, state: u32) -> Option<Prim> {
    if !(v.position.z.is_finite() && v.position.w.is_finite()) || mask == 0 {
        return None;
    }
    let (first, last) = (x0 + mask.trailing_zeros() as i32, x0 + 63 - mask.leading_zeros() as i32);
    let bbox = Rect { x0: first, y0: y, x1: last, y1: y }.clip_to(width, height)?;
    let xy = [[mask as u32 as i32, (mask >> 32) as u32 as i32], [x0, 0], [0, 0]];
    Some(Prim::new(Shape::RowMask, xy, bbox, Interp::constant(vertex_attrs(v)), state, PrimColor::Constant(color)))
}

#[cfg(test)]
mod tests {
    use super::setup_point;
    use crate::command::SetupVertex;
    use crate::fixed::Rect;
    use glam::Vec4;

    fn bbox(x: f32, y: f32, size: f32) -> Rect {
        let v = SetupVertex { position: Vec4::new(x, y, 0.5, 1.0), primary: Vec4::ONE };
        setup_point(&v, size, 0, 800, 600, 0).unwrap().bbox
    }

    /// The survey's case: y = 255 + 128.5/256 (256·y = 65408.5, a tie) snaps to 65409, so a
    /// 2-pixel point covers rows 255–256 (round-to-even's 65408 gives 254–255).
    #[test]
    fn centre_tie_rounds_away_from_zero() {
        let y = 255.0 + 128.5 / 256.0;
        assert_eq!(bbox(177.5, y, 2.0), Rect { x0: 177, y0: 255, x1: 178, y1: 256 });
        // Size 1 at y = 40 + 0.5/256: 10240.5 → 10241, minus the bottom-edge adjustment: row 40.
        assert_eq!(bbox(12.25, 40.0 + 0.5 / 256.0, 1.0), Rect { x0: 12, y0: 40, x1: 12, y1: 40 });
    }
}
