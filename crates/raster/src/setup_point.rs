//! Point setup, following Mesa llvmpipe's lp_setup_point.c (Mesa 22.3, non-sprite points).
//!
//! A point of size s (at least 1) covers the pixels whose centres lie in the square of side
//! s centred on the vertex, snapped to 1/256 pixel: left and (GL) bottom sides inclusive,
//! right and top exclusive. All attributes are constant: the vertex's.

use crate::fixed::{FIXED_ONE, MAX_COORD, Plane, Rect, snap, BOTTOM_EDGE_RULE};
use crate::interp::{Interp, vertex_attrs};
use crate::prim::Prim;
use crate::RasterVertex;

pub(crate) fn setup_point(v: &RasterVertex, size: f32, width: i32, height: i32, state: u32) -> Option<Prim> {
    let pos = v.position;
    if !(pos.x.abs() <= MAX_COORD && pos.y.abs() <= MAX_COORD && pos.z.is_finite() && pos.w.is_finite()) {
        return None;
    }
    // llvmpipe clamps to LP_MAX_POINT_WIDTH (255); NaN sizes become 1.
    let size = if size.is_nan() { 1.0 } else { size.min(255.0) };
    let (px, py) = (pos.x, height as f32 - pos.y);
    let adj = BOTTOM_EDGE_RULE as i32;
    let fixed_width = FIXED_ONE.max(snap(size));
    let x0 = snap(px - 0.5) - fixed_width / 2;
    let y0 = snap(py - 0.5) - fixed_width / 2;
    let (x1, y1) = (x0 + fixed_width, y0 + fixed_width);
    let bbox = Rect {
        x0: (x0 + FIXED_ONE - 1) >> 8,
        x1: ((x1 + FIXED_ONE - 1) >> 8) - 1,
        y0: (y0 + FIXED_ONE - 1 + adj) >> 8,
        y1: ((y1 + FIXED_ONE - 1 + adj) >> 8) - 1,
    }
    .clip_to(width, height)?;
    // The covered pixels are exactly the box: four planes that accept it.
    let one = FIXED_ONE as i64;
    let planes = [
        Plane { c: 1 - bbox.x0 as i64, dcdx: -one, dcdy: 0 } .scaled_c(),
        Plane { c: bbox.x1 as i64 + 1, dcdx: one, dcdy: 0 }.scaled_c(),
        Plane { c: 1 - bbox.y0 as i64, dcdx: 0, dcdy: one }.scaled_c(),
        Plane { c: bbox.y1 as i64 + 1, dcdx: 0, dcdy: -one }.scaled_c(),
    ];
    Some(Prim { planes, n_planes: 4, bbox, interp: Interp::constant(vertex_attrs(v)), state })
}

impl Plane {
    /// A plane written in whole pixels (c in pixel units): scale c to match dcdx, dcdy.
    fn scaled_c(self) -> Plane {
        // E = c·256 + dcdy·y − dcdx·x with |dcdx|, |dcdy| = 256 is a pixel-unit test; keep
        // E > 0 for the boundary pixel by subtracting 255 from the scaled constant.
        Plane { c: self.c * FIXED_ONE as i64 - (FIXED_ONE as i64 - 1), ..self }
    }
}
