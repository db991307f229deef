//! Triangle setup, following Mesa llvmpipe's lp_setup_tri.c.

use crate::command::SetupVertex;
use crate::fixed::{MAX_COORD, Rect, snap};
use crate::fragment::pack_color;
use crate::interp::{Interp, SecondaryPlanes, TriangleBasis, premultiplied_secondary};
use crate::prim::{Prim, PrimColor, Shape};
use crate::{FragmentState, RasterVertex};

/// A triangle's fixed-point outline, made positively wound.
struct TriFrame {
    /// Positions in rasterizer coordinates, in `order`.
    p: [[f32; 2]; 3],
    /// The vertices in outline order: llvmpipe (flatshade_first = false) swaps vertices 0 and
    /// 1 to make the winding positive.
    order: [usize; 3],
    xy: [[i32; 2]; 3],
    bbox: Rect,
}

/// Snap, orient and bound a triangle of either winding in a `width`×`height` framebuffer
/// (positions in rasterizer orientation, y down). None for triangles that cover no pixel
/// (zero area after snapping, outside the framebuffer) or have non-finite / absurdly large
/// coordinates.
#[inline(always)]
fn triangle_frame(v: &[SetupVertex; 3], width: i32, height: i32) -> Option<TriFrame> {
    let mut p = [[0.0f32; 2]; 3];
    // One test for all three vertices (`&`, not `&&`: no branch per comparison).
    let mut ok = true;
    for i in 0..3 {
        let pos = v[i].position;
        ok &= (pos.x.abs() <= MAX_COORD) & (pos.y.abs() <= MAX_COORD) & pos.z.is_finite() & pos.w.is_finite();
        p[i] = [pos.x, pos.y];
    }
    if !ok {
        return None;
    }
    // Plain loops, not `array::map` (not always inlined).
    let (mut x, mut y) = ([0i32; 3], [0i32; 3]);
    for i in 0..3 {
        x[i] = snap(p[i][0] - 0.5);
        y[i] = snap(p[i][1] - 0.5);
    }
    let area = (x[0] - x[1]) as i64 * (y[2] - y[0]) as i64 - (x[2] - x[0]) as i64 * (y[0] - y[1]) as i64;
    if area == 0 {
        return None;
    }
    let mut order = [0, 1, 2];
    if area < 0 {
        x.swap(0, 1);
        y.swap(0, 1);
        p.swap(0, 1);
        order.swap(0, 1);
    }

    // Bounding box, inclusive, with llvmpipe's rounding for the bottom-edge convention (adj = 1).
    let adj = crate::fixed::BOTTOM_EDGE_RULE as i32;
    let min_x = x[0].min(x[1]).min(x[2]);
    let max_x = x[0].max(x[1]).max(x[2]);
    let min_y = y[0].min(y[1]).min(y[2]);
    let max_y = y[0].max(y[1]).max(y[2]);
    let bbox = Rect { x0: min_x >> 8, x1: (max_x - 1) >> 8, y0: (min_y + adj) >> 8, y1: (max_y - 1 + adj) >> 8 }
        .clip_to(width, height)?;
    let xy = [[x[0], y[0]], [x[1], y[1]], [x[2], y[2]]];
    Some(TriFrame { p, order, xy, bbox })
}

/// Set up a triangle drawn with fragment state `st` (index `state`); `flat_color`: its
/// packed colour when flat-shaded. With `secondary_stored`, its secondary-colour planes are
/// set up separately ([`setup_triangle_secondary`]) and stored after it.
#[inline(always)]
pub(crate) fn setup_triangle(
    v: &[SetupVertex; 3],
    st: &FragmentState,
    width: i32,
    height: i32,
    state: u32,
    flat_color: u32,
    secondary_stored: bool,
) -> Option<Prim> {
    let f = triangle_frame(v, width, height)?;
    let basis = TriangleBasis::new(&f.p);
    let interp = Interp::triangle_of(&basis, f.order.map(|i| &v[i]));
    let color = PrimColor::for_state(st, flat_color, secondary_stored, || !basis.zero_planes_are_zero());
    Some(Prim::new(Shape::Triangle, f.xy, f.bbox, interp, state, color))
}

/// The secondary-colour planes (from RGB `s` at the vertices) of the triangle
/// [`setup_triangle`] sets up from `v`.
pub(crate) fn setup_triangle_secondary(v: &[SetupVertex; 3], s: &[[f32; 3]; 3], width: i32, height: i32) -> Option<SecondaryPlanes> {
    let f = triangle_frame(v, width, height)?;
    let mut val = [[0.0; 3]; 3];
    for i in 0..3 {
        let j = f.order[i];
        val[i] = premultiplied_secondary(s[j], v[j].position.w);
    }
    Some(SecondaryPlanes::triangle(&TriangleBasis::new(&f.p), val))
}

/// The packed colour of a constant-coloured primitive: the vertex's primary colour, plus its
/// secondary colour with `color_sum` (§3.9), in f32 as the smooth path adds them.
pub(crate) fn constant_color(v: &RasterVertex, color_sum: bool) -> u32 {
    let mut c = v.primary.to_array();
    if color_sum {
        let s = v.secondary.to_array();
        for ch in 0..3 {
            c[ch] += s[ch];
        }
    }
    pack_color(c)
}
