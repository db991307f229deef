//! Triangle setup, following Mesa llvmpipe's lp_setup_tri.c.

use crate::fixed::{MAX_COORD, Plane, Rect, snap};
use crate::interp::{Interp, N_ATTRS, vertex_attrs};
use crate::prim::Prim;
use crate::RasterVertex;

/// Set up a triangle of either winding in a `width`×`height` framebuffer (positions in
/// rasterizer orientation, y down).
/// Returns None for triangles that cover no pixel (zero area after snapping, outside the
/// framebuffer) or have non-finite / absurdly large coordinates.
pub(crate) fn setup_triangle(v: &[RasterVertex; 3], flat: bool, width: i32, height: i32, state: u32) -> Option<Prim> {
    let mut p = [[0.0f32; 2]; 3];
    for i in 0..3 {
        let pos = v[i].position;
        if !(pos.x.abs() <= MAX_COORD && pos.y.abs() <= MAX_COORD && pos.z.is_finite() && pos.w.is_finite()) {
            return None;
        }
        p[i] = [pos.x, pos.y];
    }
    let mut attrs = [vertex_attrs(&v[0]), vertex_attrs(&v[1]), vertex_attrs(&v[2])];
    // Provoking vertex: the last one (GL's default convention), as llvmpipe's flatshade_first = false.
    let flat_color: Option<[f32; N_ATTRS]> = flat.then_some(attrs[2]);

    let mut x = p.map(|q| snap(q[0] - 0.5));
    let mut y = p.map(|q| snap(q[1] - 0.5));
    let area = (x[0] - x[1]) as i64 * (y[2] - y[0]) as i64 - (x[2] - x[0]) as i64 * (y[0] - y[1]) as i64;
    if area == 0 {
        return None;
    }
    if area < 0 {
        // llvmpipe (flatshade_first = false) swaps vertices 0 and 1 to make the winding positive.
        x.swap(0, 1);
        y.swap(0, 1);
        p.swap(0, 1);
        attrs.swap(0, 1);
    }

    // Bounding box, inclusive, with llvmpipe's rounding for the bottom-edge convention (adj = 1).
    let adj = crate::fixed::BOTTOM_EDGE_RULE as i32;
    let min_x = x[0].min(x[1]).min(x[2]);
    let max_x = x[0].max(x[1]).max(x[2]);
    let min_y = y[0].min(y[1]).min(y[2]);
    let max_y = y[0].max(y[1]).max(y[2]);
    let bbox = Rect { x0: min_x >> 8, x1: (max_x - 1) >> 8, y0: (min_y + adj) >> 8, y1: (max_y - 1 + adj) >> 8 }
        .clip_to(width, height)?;

    let planes = [
        Plane::edge(x[0], y[0], x[1], y[1]),
        Plane::edge(x[1], y[1], x[2], y[2]),
        Plane::edge(x[2], y[2], x[0], y[0]),
        Plane::default(),
    ];
    let interp = Interp::triangle(p, attrs, flat_color);
    Some(Prim { planes, n_planes: 3, bbox, interp, state })
}
