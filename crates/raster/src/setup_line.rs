//! Line setup, following Mesa llvmpipe's lp_setup_line.c (non-smooth, non-multisample lines).
//!
//! llvmpipe draws a line as a parallelogram: for an x-major line, the segment between the
//! endpoints extended vertically by ±width/2 (y-major: horizontally), with the endpoint
//! edges moved by half a pixel along the major axis where needed so that the covered pixels
//! follow the diamond-exit rule: an endpoint's pixel is drawn when the line leaves that
//! pixel's diamond (|dx| + |dy| < ½ around its centre), so the start pixel is drawn if
//! the start lies inside its diamond or the line exits it, and the last pixel is not drawn
//! if the end lies inside its diamond. The width is rounded to an integer (at least 1).
//! Positions and width round as llvmpipe's line setup does (util_iround: halves away from
//! zero), not as its triangle setup does (ties to even): see [`snap_iround`].
//! Colours are interpolated along the major axis only, perspective-correct.
//!
//! All of this happens in rasterizer coordinates (y down), where Mesa applies it.

use crate::fixed::{BOTTOM_EDGE_RULE, FIXED_ONE, MAX_COORD, Rect, iround, snap_iround};
use crate::command::SetupVertex;
use crate::interp::{Planes, SecondaryPlanes, premultiplied, premultiplied_secondary, vertex_attrs};
use crate::prim::{Prim, PrimColor, Shape};
use crate::FragmentState;

/// Mesa's `sign()` in lp_setup_line.c: true for x >= 0.
#[inline]
fn nonneg(x: f32) -> bool {
    x >= 0.0
}

#[inline]
fn fract(f: f32) -> f32 {
    f - f.floor()
}

/// A line's parallelogram and the terms of its attribute planes.
struct LineFrame {
    shape: Shape,
    /// The parallelogram as [`Prim`] stores it (see [`Shape::LineXMajor`]).
    xy: [[i32; 2]; 3],
    bbox: Rect,
    /// The first endpoint as given (the planes are relative to it).
    p1: [f32; 2],
    info_dx: f32,
    info_dy: f32,
    oneoverarea: f32,
}

impl LineFrame {
    /// Planes of values `va` at the first endpoint and `vb` at the second (colours already
    /// multiplied by w): llvmpipe interpolates along the major axis only.
    #[inline(always)]
    fn planes<const N: usize>(&self, va: [f32; N], vb: [f32; N]) -> Planes<N> {
        let mut out = Planes::constant([0.0; N]);
        for k in 0..N {
            let da21 = va[k] - vb[k];
            let dadx = da21 * self.info_dx * self.oneoverarea;
            let dady = da21 * self.info_dy * self.oneoverarea;
            out.dadx[k] = dadx;
            out.dady[k] = dady;
            out.a0[k] = va[k] - (dadx * (self.p1[0] - 0.5) + dady * (self.p1[1] - 0.5));
        }
        out
    }
}

/// Set up a line drawn with fragment state `st` (index `state`); `flat_color`: its packed
/// colour when flat-shaded. With `secondary_stored`, its secondary-colour planes are set up
/// separately ([`setup_line_secondary`]).
///
/// Also compiled for AVX2 (chosen at run time): the same IEEE operations (setup fuses
/// none), with `floor` and the roundings as instructions instead of libm calls (lit
/// wireframes set up three lines a triangle on the application thread).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_line(
    v: &[SetupVertex; 2],
    line_width: f32,
    st: &FragmentState,
    width: i32,
    height: i32,
    state: u32,
    flat_color: u32,
    secondary_stored: bool,
) -> Option<Prim> {
    let f = line_frame(v, line_width, width, height)?;
    let interp = f.planes(premultiplied(vertex_attrs(&v[0])), premultiplied(vertex_attrs(&v[1])));
    // The planes of the (±0) secondary colour are NaN exactly when those of zeros are.
    let color = PrimColor::for_state(st, flat_color, secondary_stored, || f.planes([0.0], [0.0]).has_nan());
    Some(Prim::new(f.shape, f.xy, f.bbox, interp, state, color))
}

/// The secondary-colour planes (from RGB `s` at the endpoints) of the line [`setup_line`]
/// sets up from `v`.
pub(crate) fn setup_line_secondary(v: &[SetupVertex; 2], s: &[[f32; 4]; 3], line_width: f32, width: i32, height: i32) -> Option<SecondaryPlanes> {
    let f = line_frame(v, line_width, width, height)?;
    Some(f.planes(premultiplied_secondary(s[0], v[0].position.w), premultiplied_secondary(s[1], v[1].position.w)))
}

#[inline(always)]
fn line_frame(v: &[SetupVertex; 2], line_width: f32, width: i32, height: i32) -> Option<LineFrame> {
    for q in v {
        let pos = q.position;
        if !(pos.x.abs() <= MAX_COORD && pos.y.abs() <= MAX_COORD && pos.z.is_finite() && pos.w.is_finite()) {
            return None;
        }
    }
    let line_width = if line_width.is_nan() { 1.0 } else { line_width.clamp(1.0, 255.0) };
    let p1 = [v[0].position.x, v[0].position.y];
    let p2 = [v[1].position.x, v[1].position.y];

    let dx = p1[0] - p2[0];
    let dy = p1[1] - p2[1];
    let area = dx * dx + dy * dy;
    if area == 0.0 {
        return None;
    }
    let oneoverarea = 1.0 / area;
    // Direction used for the attribute planes ("preferred wide-lines formula"): the major axis only.
    let (mut info_dx, mut info_dy) = (dx, dy);

    let x1diff = p1[0] - p1[0].floor() - 0.5;
    let mut y1diff = p1[1] - p1[1].floor() - 0.5;
    let mut x2diff = p2[0] - p2[0].floor() - 0.5;
    let mut y2diff = p2[1] - p2[1].floor() - 0.5;
    let _ = &mut y1diff;
    // The width rounds as Mesa's util_iround does: halves away from zero (2.5 → 3).
    let fixed_width = iround(line_width) * FIXED_ONE;
    let half = fixed_width / 2;

    let (mut x_off, mut y_off, mut x_off_end, mut y_off_end) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    // The endpoints in the order the parallelogram is built (Mesa may swap them).
    let (mut s1, mut s2) = (p1, p2);
    let x: [i32; 4];
    let shape;
    let ends;
    let y: [i32; 4];

    if dx.abs() >= dy.abs() {
        // x-major
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if nonneg(x1diff) == nonneg(-dx) {
            false
        } else if nonneg(-y1diff) != nonneg(dy) {
            true
        } else {
            let yi = fract(p1[1]) + x1diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 {
            false
        } else if nonneg(x2diff) != nonneg(-dx) {
            false
        } else if nonneg(-y2diff) == nonneg(dy) {
            true
        } else {
            let yi = fract(p2[1]) + x2diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        info_dx *= 1.0 + dydx * dydx;
        info_dy = 0.0;
        if dx < 0.0 {
            std::mem::swap(&mut s1, &mut s2);
            let will_draw_start = x1diff <= 0.0;
            if will_draw_start != draw_start {
                x_off_end = -x1diff - 0.5;
                y_off_end = x_off_end * dydx;
            }
            // Mesa 22.3 counts an end exactly on a pixel centre column (x2diff = 0) as
            // already drawn here (`sign(x2diff) == sign(-dx) || x2diff == 0`; later Mesa
            // versions test x2diff > 0). Measured with OSMesa: tests/mesa_compare.rs,
            // lines_ending_on_pixel_centres_match_mesa.
            let will_draw_end = x2diff >= 0.0;
            if will_draw_end != draw_end {
                x_off = -x2diff - 0.5;
                y_off = x_off * dydx;
            }
        } else {
            let will_draw_start = x1diff > 0.0;
            if will_draw_start != draw_start {
                x_off = -x1diff + 0.5;
                y_off = x_off * dydx;
            }
            let will_draw_end = x2diff <= 0.0;
            if will_draw_end != draw_end {
                x_off_end = -x2diff + 0.5;
                y_off_end = x_off_end * dydx;
            }
        }
        // Fixed-point positions with ties away from zero (util_iround, see `snap_iround`): an end
        // moved to y − ½ = 185.517578125 (256·y = 47492.5) snaps to 47493, not 47492.
        let xa = snap_iround(s1[0] + x_off - 0.5);
        let xb = snap_iround(s2[0] + x_off_end - 0.5);
        let ya = snap_iround(s1[1] + y_off - 0.5);
        let yb = snap_iround(s2[1] + y_off_end - 0.5);
        x = [xa, xb, xb, xa];
        y = [ya - half, yb - half, yb + half, ya + half];
        shape = Shape::LineXMajor;
        ends = [[xa, ya], [xb, yb], [half, 0]];
    } else {
        // y-major
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if nonneg(-y1diff) == nonneg(dy) {
            false
        } else if nonneg(x1diff) != nonneg(-dx) {
            true
        } else {
            let xi = fract(p1[0]) + y1diff * dxdy;
            xi < 1.0 && xi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 {
            false
        } else if nonneg(-y2diff) != nonneg(dy) {
            false
        } else if nonneg(x2diff) == nonneg(-dx) {
            true
        } else {
            let xi = fract(p2[0]) + y2diff * dxdy;
            xi < 1.0 && xi >= 0.0
        };
        info_dx = 0.0;
        info_dy *= 1.0 + dxdy * dxdy;
        if dy > 0.0 {
            std::mem::swap(&mut s1, &mut s2);
            let (will_draw_start, will_draw_end) =
                // Mesa 22.3: `sign(-y2diff) == sign(dy) || y2diff == 0`, so an end exactly
                // on a pixel centre row counts as drawn (measured with OSMesa, as above).
                if BOTTOM_EDGE_RULE { (y1diff >= 0.0, y2diff <= 0.0) } else { (y1diff > 0.0, y2diff <= 0.0) };
            if will_draw_start != draw_start {
                y_off_end = -y1diff + 0.5;
                x_off_end = y_off_end * dxdy;
            }
            if will_draw_end != draw_end {
                y_off = -y2diff + 0.5;
                x_off = y_off * dxdy;
            }
        } else {
            let (will_draw_start, will_draw_end) =
                if BOTTOM_EDGE_RULE { (y1diff < 0.0, y2diff >= 0.0) } else { (y1diff <= 0.0, y2diff > 0.0) };
            if will_draw_start != draw_start {
                y_off = -y1diff - 0.5;
                x_off = y_off * dxdy;
            }
            if will_draw_end != draw_end {
                y_off_end = -y2diff - 0.5;
                x_off_end = y_off_end * dxdy;
            }
        }
        let xa = snap_iround(s1[0] + x_off - 0.5);
        let xb = snap_iround(s2[0] + x_off_end - 0.5);
        let ya = snap_iround(s1[1] + y_off - 0.5);
        let yb = snap_iround(s2[1] + y_off_end - 0.5);
        x = [xa - half, xb - half, xb + half, xa + half];
        y = [ya, yb, yb, ya];
        shape = Shape::LineYMajor;
        ends = [[xa, ya], [xb, yb], [half, 0]];
    }

    let adj = BOTTOM_EDGE_RULE as i32;
    let min_x = x.iter().copied().min().unwrap_or(0);
    let max_x = x.iter().copied().max().unwrap_or(0);
    let min_y = y.iter().copied().min().unwrap_or(0);
    let max_y = y.iter().copied().max().unwrap_or(0);
    let bbox = Rect {
        x0: (min_x + FIXED_ONE - 1) >> 8,
        x1: ((max_x + FIXED_ONE - 1) >> 8) - 1,
        y0: (min_y + FIXED_ONE - 1 + adj) >> 8,
        y1: ((max_y + FIXED_ONE - 1 + adj) >> 8) - 1,
    }
    .clip_to(width, height)?;

    debug_assert_eq!(Shape::line_outline(shape, &ends), (x, y));
    Some(LineFrame { shape, xy: ends, bbox, p1, info_dx, info_dy, oneoverarea })
}

#[cfg(test)]
mod tests {
    use super::line_frame;
    use crate::command::SetupVertex;
    use glam::Vec4;

    fn vertex(x: f32, y: f32) -> SetupVertex {
        SetupVertex { position: Vec4::new(x, y, 0.5, 1.0), primary: Vec4::ONE }
    }

    /// A line from x = 30.25 leftwards, ending half a 1/256 step right of pixel 10's centre
    /// column (on its centre row): the end lies inside pixel 10's diamond, so no shift, and
    /// its edge snaps to 256·(10.501953125 − ½) = 2560.5 → 2561 (llvmpipe rounds ties away
    /// from zero), right of the centre: pixel 10 is not drawn. Rounding to even (2560) would
    /// put the centre on that edge, which owns it (a left edge), and draw it.
    #[test]
    fn endpoint_tie_rounds_away_from_zero() {
        let v = [vertex(30.25, 20.5), vertex(10.5 + 1.0 / 512.0, 20.5)];
        let f = line_frame(&v, 1.0, 64, 64).unwrap();
        assert_eq!(f.xy[1], [2561, 5120]);
        assert_eq!((f.bbox.x0, f.bbox.y0, f.bbox.y1), (11, 20, 20));
        // Drawn rightwards from there, the start pixel is drawn (diamond exit): its edge moves
        // to x = 9.5, no tie.
        let f = line_frame(&[v[1], v[0]], 1.0, 64, 64).unwrap();
        assert_eq!(f.xy[1], [9 * 256 + 128, 5120]);
        assert_eq!(f.bbox.x0, 10);
    }

    /// An x-major line's half width (fixed point, 1/256 pixel) for glLineWidth `w`.
    fn half_width(w: f32) -> i32 {
        let v = [Vec4::new(10.25, 20.5, 0.5, 1.0), Vec4::new(40.75, 25.0, 0.5, 1.0)].map(|position| SetupVertex { position, primary: Vec4::ONE });
        let f = line_frame(&v, w, 64, 64).expect("the line is inside");
        assert_eq!(f.shape, crate::prim::Shape::LineXMajor);
        f.xy[2][0]
    }

    /// Widths are rounded half away from zero, as llvmpipe rounds them: 2.5 → 3 pixels
    /// (half 1.5 px = 384), 4.5 → 5; 1.5 → 2, 2.49 → 2; below 1 (and NaN) 1.
    #[test]
    fn line_widths_round_half_away_from_zero() {
        assert_eq!([2.5, 4.5, 1.5, 2.49, 3.5, 0.25, f32::NAN].map(half_width), [384, 640, 256, 256, 512, 128, 128]);
    }
}
