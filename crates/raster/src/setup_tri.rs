//! Triangle setup, following Mesa llvmpipe's lp_setup_tri.c.

use crate::command::SetupVertex;
use crate::fixed::{MAX_COORD, Rect, snap};
use crate::fragment::pack_color;
use crate::interp::{Interp, SecondaryPlanes, TriangleBasis, premultiplied_secondary};
use crate::prim::{Prim, PrimColor, Shape};
use crate::{FragmentState, RasterVertex};

/// A triangle's fixed-point outline, made positively wound.
#[derive(Debug, PartialEq)]
struct TriFrame {
    /// Positions in rasterizer coordinates, in `order`.
    p: [[f32; 2]; 3],
    /// The vertices in outline order: llvmpipe (flatshade_first = false) swaps vertices 0 and
    /// 1 to make the winding positive.
    order: [usize; 3],
    xy: [[i32; 2]; 3],
    bbox: Rect,
}

/// The outline order of a triangle with snapped vertices (`x`, `y`) and positions `p`, all
/// three made positively wound in place (see `TriFrame::order`), or None for a zero area.
#[inline(always)]
fn wind_positively(x: &mut [i32; 3], y: &mut [i32; 3], p: &mut [[f32; 2]; 3]) -> Option<[usize; 3]> {
    let area = doubled_area(x, y);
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
    Some(order)
}

/// Twice the signed area of the outline with snapped vertices (`x`, `y`), positive where
/// setup keeps the vertex order.
#[inline(always)]
fn doubled_area(x: &[i32; 3], y: &[i32; 3]) -> i64 {
    (x[0] - x[1]) as i64 * (y[2] - y[0]) as i64 - (x[2] - x[0]) as i64 * (y[0] - y[1]) as i64
}

/// Twice the signed area of a triangle as setup sees it: the doubled area of its snapped
/// fixed-point outline (units of (1/256 pixel)²), from window positions `p` in rasterizer
/// orientation; positive where setup (`triangle_frame`) keeps the vertex order, which is where
/// the geometry's float area of the unsnapped positions is positive unless snapping flips a
/// sliver. None for positions setup rejects (not finite, or beyond its fixed-point range).
///
/// Mesa llvmpipe takes a filled triangle's face from this area, not from the float one:
/// for culling in its setup, and for two-sided lighting's choice of colours (measured with
/// OSMesa on a sliver whose two areas disagree; see the geometry's `Batch::emit_triangle`).
pub fn snapped_area2(p: [[f32; 2]; 3]) -> Option<i64> {
    let mut ok = true;
    for q in &p {
        ok &= (q[0].abs() <= MAX_COORD) & (q[1].abs() <= MAX_COORD);
    }
    if !ok {
        return None;
    }
    Some(doubled_area(&p.map(|q| snap(q[0] - 0.5)), &p.map(|q| snap(q[1] - 0.5))))
}

/// Snap, orient and bound a triangle of either winding in a `width`×`height` framebuffer
/// (positions in rasterizer orientation, y down). None for triangles that cover no pixel
/// (zero area after snapping, outside the framebuffer) or have non-finite / absurdly large
/// coordinates.
///
/// The reference for [`triangle_frame`] (x86-64 runs the SSE2 form, the same arithmetic).
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn triangle_frame_scalar(v: &[SetupVertex; 3], width: i32, height: i32) -> Option<TriFrame> {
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
    let order = wind_positively(&mut x, &mut y, &mut p)?;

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

/// [`triangle_frame_scalar`]'s result, from the vertices' (x, y, z, w) as 4-lane vectors:
/// one compare for the range test of each vertex, the six snaps in two conversions and the
/// box from lane-wise minima and maxima. Snapping is monotonic, so the extremes of the
/// scaled positions snap to the extremes of the snapped ones; `cvtps2dq` rounds to nearest,
/// ties to even, as [`snap`] does (below 2^29, exactly).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn triangle_frame(v: &[SetupVertex; 3], width: i32, height: i32) -> Option<TriFrame> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of the x86-64 baseline; register operations, and unaligned 16-byte
    // stores into local arrays of 16 bytes.
    unsafe {
        let pos: [__m128; 3] = [v[0].position.into(), v[1].position.into(), v[2].position.into()];
        // |x|, |y| ≤ MAX_COORD and z, w finite (|z|, |w| ≤ f32::MAX): false for NaN.
        let magnitude = _mm_castsi128_ps(_mm_set1_epi32(0x7fff_ffff));
        let limit = _mm_setr_ps(MAX_COORD, MAX_COORD, f32::MAX, f32::MAX);
        let inside = |q: __m128| _mm_cmple_ps(_mm_and_ps(q, magnitude), limit);
        let all = _mm_and_ps(_mm_and_ps(inside(pos[0]), inside(pos[1])), inside(pos[2]));
        if _mm_movemask_ps(all) != 0xf {
            return None;
        }
        // 256·(p − ½) of (x0, y0, x1, y1) and (x2, y2, x2, y2), as `snap(p − 0.5)` scales.
        let (half, fixed_one) = (_mm_set1_ps(0.5), _mm_set1_ps(crate::fixed::FIXED_ONE as f32));
        let scaled = |q: __m128| _mm_mul_ps(_mm_sub_ps(q, half), fixed_one);
        let s01 = scaled(_mm_movelh_ps(pos[0], pos[1]));
        let s22 = scaled(_mm_movelh_ps(pos[2], pos[2]));
        let mut xy = [[0i32; 4]; 2];
        _mm_storeu_si128(xy[0].as_mut_ptr().cast(), _mm_cvtps_epi32(s01));
        _mm_storeu_si128(xy[1].as_mut_ptr().cast(), _mm_cvtps_epi32(s22));
        let (mut x, mut y) = ([xy[0][0], xy[0][2], xy[1][0]], [xy[0][1], xy[0][3], xy[1][1]]);
        let mut p = [[v[0].position.x, v[0].position.y], [v[1].position.x, v[1].position.y], [v[2].position.x, v[2].position.y]];
        let order = wind_positively(&mut x, &mut y, &mut p)?;
        // (min x, min y) and (max x, max y) of the scaled positions, snapped: the box with
        // llvmpipe's rounding for the bottom-edge convention, (x0, y0, x1, y1) in one vector.
        let lo = _mm_min_ps(s01, s22);
        let hi = _mm_max_ps(s01, s22);
        let lo = _mm_min_ps(lo, _mm_movehl_ps(lo, lo));
        let hi = _mm_max_ps(hi, _mm_movehl_ps(hi, hi));
        let adj = crate::fixed::BOTTOM_EDGE_RULE as i32;
        let edges = _mm_add_epi32(_mm_cvtps_epi32(_mm_movelh_ps(lo, hi)), _mm_setr_epi32(0, adj, -1, adj - 1));
        let mut b = [0i32; 4];
        _mm_storeu_si128(b.as_mut_ptr().cast(), _mm_srai_epi32::<{ crate::fixed::FIXED_ORDER as i32 }>(edges));
        let bbox = Rect { x0: b[0], y0: b[1], x1: b[2], y1: b[3] }.clip_to(width, height)?;
        let xy = [[x[0], y[0]], [x[1], y[1]], [x[2], y[2]]];
        Some(TriFrame { p, order, xy, bbox })
    }
}

#[cfg(not(target_arch = "x86_64"))]
use triangle_frame_scalar as triangle_frame;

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
    // (Arrays written out, not `map`ped: LLVM has left such closures out of line here.)
    let [a, b, c] = f.order;
    let interp = Interp::triangle_of(&basis, [&v[a], &v[b], &v[c]]);
    let color = PrimColor::for_state(st, flat_color, secondary_stored, || !basis.zero_planes_are_zero());
    let mut prim = Prim::new(Shape::Triangle, f.xy, f.bbox, interp, state, color);
    if let Some(offset) = st.polygon_offset {
        prim.z_offset = polygon_offset(&f.p, [v[a].position.z, v[b].position.z, v[c].position.z], offset);
    }
    Some(prim)
}

/// The polygon offset (§3.5.5) of a filled triangle with positions `p` and window depths `z`
/// (in setup's vertex order), for glPolygonOffset's factor and scaled units `[factor, units]`:
/// `units + m·factor`, m the larger of |∂z/∂x| and |∂z/∂y|, computed as Mesa llvmpipe's setup
/// does (lp_do_offset_tri): the slopes from the cross product of the vertex differences
/// times the reciprocal of the doubled area, in f32 without fused operations, and the
/// first slope taken when the comparison is unordered (NaN). The fragment stage adds it to
/// each fragment's interpolated depth. (Out of line: the usual triangle has none, and its
/// setup stays short.)
#[cold]
#[inline(never)]
pub(crate) fn polygon_offset(p: &[[f32; 2]; 3], z: [f32; 3], [factor, units]: [f32; 2]) -> f32 {
    let (dx01, dy01, dz01) = (p[0][0] - p[1][0], p[0][1] - p[1][1], z[0] - z[1]);
    let (dx20, dy20, dz20) = (p[2][0] - p[0][0], p[2][1] - p[0][1], z[2] - z[0]);
    let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
    let dzdx = ((dy01 * dz20 - dz01 * dy20) * ooa).abs();
    let dzdy = ((dz01 * dx20 - dx01 * dz20) * ooa).abs();
    // llvmpipe's `UGT` comparison: the first where greater or unordered.
    let slope = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() { dzdx } else { dzdy };
    units + slope * factor
}

/// The secondary-colour planes (from RGB `s` at the vertices) of the triangle
/// [`setup_triangle`] sets up from `v`.
pub(crate) fn setup_triangle_secondary(v: &[SetupVertex; 3], s: &[[f32; 4]; 3], width: i32, height: i32) -> Option<SecondaryPlanes> {
    let f = triangle_frame(v, width, height)?;
    let mut val = [[0.0; 4]; 3];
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

#[cfg(test)]
mod tests {
    use super::{triangle_frame, triangle_frame_scalar};
    use crate::command::SetupVertex;
    use crate::fixed::MAX_COORD;
    use glam::Vec4;
    use proptest::prelude::*;

    /// A coordinate: anywhere on a small grid of half, quarter and 1/512 pixels (ties of the
    /// snap, shared vertices, zero areas), a random value, the range limit, or not finite.
    fn coordinate() -> impl Strategy<Value = f32> {
        prop_oneof![
            6 => (-8i32..40).prop_map(|k| k as f32 * 0.5),
            2 => (-2048i32..2048).prop_map(|k| k as f32 / 512.0 + 3.0),
            4 => -3000.0f32..3000.0,
            1 => prop_oneof![
                Just(MAX_COORD), Just(-MAX_COORD), Just(MAX_COORD * 1.0000001), Just(MAX_COORD + 0.5),
                Just(f32::INFINITY), Just(f32::NAN), Just(-0.0), Just(1.0e30)
            ],
        ]
    }

    fn vertex() -> impl Strategy<Value = SetupVertex> {
        let zw = prop_oneof![8 => 0.0f32..1.0, 1 => Just(f32::NAN), 1 => Just(f32::INFINITY)];
        (coordinate(), coordinate(), zw.clone(), zw).prop_map(|(x, y, z, w)| SetupVertex {
            position: Vec4::new(x, y, z, w),
            primary: Vec4::ONE,
        })
    }

    /// A triangle rising 0.1 over 10 pixels in x and falling 0.4 over 20 in y: slopes 0.01 and
    /// 0.02, so with factor 2 and (scaled) units 0.001 the offset is 0.001 + 0.02·2 = 0.041;
    /// with the slopes exchanged the larger one is still taken, and a sign change of the
    /// factor or of the slopes' direction gives −0.039 and 0.041.
    #[test]
    fn polygon_offset_is_units_plus_the_larger_slope_times_factor() {
        let p = [[0.0, 0.0], [10.0, 0.0], [0.0, 20.0]];
        let near = |a: f32, b: f32| (a - b).abs() < 1e-7;
        let o = super::polygon_offset(&p, [0.5, 0.6, 0.1], [2.0, 0.001]);
        assert!(near(o, 0.041), "{o}");
        // x and y exchanged (the winding flips; setup's order is kept as given).
        let q = [[0.0, 0.0], [0.0, 10.0], [20.0, 0.0]];
        assert!(near(super::polygon_offset(&q, [0.5, 0.6, 0.1], [2.0, 0.001]), 0.041));
        assert!(near(super::polygon_offset(&p, [0.5, 0.6, 0.1], [-2.0, 0.001]), -0.039));
        assert!(near(super::polygon_offset(&p, [0.5, 0.4, 0.9], [2.0, 0.001]), 0.041));
        // A flat triangle: units alone.
        assert_eq!(super::polygon_offset(&p, [0.3; 3], [5.0, 0.25]), 0.25);
    }

    /// Units in window depth: 2/(2^bits − 1) each (1/65535 and 1/16777215 are the 16- and
    /// 24-bit resolutions).
    #[test]
    fn polygon_offset_units_are_twice_the_resolution() {
        assert_eq!(crate::polygon_offset_units(1.0, 24), (2.0f64 / 16777215.0) as f32);
        assert_eq!(crate::polygon_offset_units(-3.0, 16), (-6.0f64 / 65535.0) as f32);
        assert_eq!(crate::polygon_offset_units(1e5, 24), (2e5f64 / 16777215.0) as f32);
        assert_eq!(crate::polygon_offset_units(1.0, 32), (2.0f64 / 4294967295.0) as f32);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        /// `snapped_area2`, which geometry takes filled triangles' faces from, is the area
        /// setup orients the outline by: a triangle setup keeps has a non-zero snapped area,
        /// its vertex order kept where that is positive and two vertices swapped where it is
        /// negative. (Setup also drops triangles off the framebuffer or with z or w not
        /// finite, whatever their area.)
        #[test]
        fn snapped_area_is_setups_orientation(v in [vertex(), vertex(), vertex()]) {
            let p = v.map(|q| [q.position.x, q.position.y]);
            if let Some(f) = triangle_frame(&v, 1 << 22, 1 << 22) {
                let a = super::snapped_area2(p);
                prop_assert!(a.is_some_and(|a| a != 0), "kept with snapped area {:?}", a);
                let want = if a.unwrap() > 0 { [0, 1, 2] } else { [1, 0, 2] };
                prop_assert_eq!(f.order, want);
            }
        }

        /// The SSE2 outline (one range compare per vertex, vector snaps, box from the extremes)
        /// is the scalar one: same rejection, order, snapped vertices and box, clipped to small
        /// and unclipped framebuffers alike.
        #[test]
        fn vector_frame_is_the_scalar_frame(v in [vertex(), vertex(), vertex()], clip in any::<bool>()) {
            let (w, h) = if clip { (37, 23) } else { (1 << 22, 1 << 22) };
            prop_assert_eq!(triangle_frame(&v, w, h), triangle_frame_scalar(&v, w, h));
        }
    }
}
