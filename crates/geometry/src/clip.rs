//! Clipping against the view volume −w ≤ x, y, z ≤ w (§2.12), interpolating every colour with
//! the same parameter t as the position (§2.14.8).
//!
//! Mesa llvmpipe clips in its draw module (draw_pipe_clip.c):
//! - Clip codes (draw_llvm generate_clipmask), one bit per plane in this order:
//!   x > w, x + w < 0, y > w, y + w < 0, z + w < 0, z > w; a NaN sets the bit.
//! - A triangle is dropped when all its vertices are out on one common plane, passed on
//!   untouched when no vertex is out, and otherwise clipped plane by plane (Sutherland–
//!   Hodgman, planes in the order above, only the planes some vertex is out of).
//! - The distance to a plane is dot(p, plane) with the planes (−1,0,0,1), (1,0,0,1),
//!   (0,−1,0,1), (0,1,0,1), (0,0,1,1), (0,0,−1,1); distance ≥ 0 is inside; a NaN or infinite
//!   distance discards the whole primitive.
//! - An edge makes a new vertex when one end is inside (distance ≥ 0) and the other outside
//!   (< 0): a vertex on the plane (distance 0) is inside, so an edge from another inside vertex
//!   to it is not cut (one from an outside vertex is, and the new vertex is a copy of it).
//! - A new vertex is interpolated from the edge's end nearer to the plane (the inside one on a
//!   tie): from the outside vertex t = d_out/(d_out − d_in), v = out + t·(in − out), else from
//!   the inside one t = d_in/(d_in − d_out), v = in + t·(out − in), for the clip position and
//!   every colour; its window position is then computed from the interpolated clip position.
//! - Edges along a view-volume plane are not polygon edges (no line in LINE mode).
//! - Lines: t0, t1 are the largest entry parameters over the planes; the line is dropped if
//!   t0 + t1 ≥ 1, and an endpoint is replaced only if it was out of some plane.
//! - Points are dropped if their vertex is outside.
//!
//! - User clip planes (§2.12) are further clip-code bits 6.. (bit 6 + i for GL_CLIP_PLANEi),
//!   clipped after the six view-volume planes, in plane order. Mesa's state tracker hands the
//!   draw module each plane in clip coordinates (the eye-space plane times the inverse
//!   projection) and the distance is dot(clip position, plane), as for the view volume. The
//!   clip code bit is set when 0 > distance (a NaN distance sets no bit); in the clip stage
//!   a distance ≥ 0 is inside, as for the other planes.
//! - Unlike a view-volume plane, the edge a user plane cuts along *is* a polygon edge (drawn
//!   in LINE mode): Mesa sets the edge flag of the vertex that leaves a user plane.
//!
//! llvmpipe's x/y guard band (enabled without a depth buffer) does not change triangles: its
//! clip codes ignore it and the clip stage clips triangles against all planes.

use glam::Vec4;
use glimmer_state::{MAX_CLIP_PLANES, UserClipPlanes, VertexColors};

use crate::viewport::window_position;

/// The view-volume planes in Mesa's order; dot(p, plane) ≥ 0 is inside.
pub const PLANES: [Vec4; 6] = [
    Vec4::new(-1.0, 0.0, 0.0, 1.0),
    Vec4::new(1.0, 0.0, 0.0, 1.0),
    Vec4::new(0.0, -1.0, 0.0, 1.0),
    Vec4::new(0.0, 1.0, 0.0, 1.0),
    Vec4::new(0.0, 0.0, 1.0, 1.0),
    Vec4::new(0.0, 0.0, -1.0, 1.0),
];

/// Which planes a clip-space position is outside of (bit i = plane i of [`PLANES`]).
///
/// The six "inside" tests x ≤ w, x + w ≥ 0, y ≤ w, y + w ≥ 0, z + w ≥ 0, z ≤ w as two vector
/// compares; a failed (or NaN, unordered) test sets the plane's bit, like Mesa's unordered
/// comparisons. Same bits as [`clip_code_scalar`] (tested).
#[inline]
pub fn clip_code(p: Vec4) -> u8 {
    let w = Vec4::splat(p.w);
    let below = p.cmple(w).bitmask() as u8; // bit 0 x, 1 y, 2 z
    let above = (p + w).cmpge(Vec4::ZERO).bitmask() as u8;
    let (nle, nge) = (!below & 7, !above & 7);
    (nle & 1) | (nge & 1) << 1 | (nle & 2) << 1 | (nge & 2) << 2 | (nge & 4) << 2 | (nle & 4) << 3
}

/// [`clip_code`] written test by test (the reference for its test).
#[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail the inside tests
pub fn clip_code_scalar(p: Vec4) -> u8 {
    (!(p.x <= p.w) as u8)
        | ((!(p.x + p.w >= 0.0) as u8) << 1)
        | ((!(p.y <= p.w) as u8) << 2)
        | ((!(p.y + p.w >= 0.0) as u8) << 3)
        | ((!(p.z + p.w >= 0.0) as u8) << 4)
        | ((!(p.z <= p.w) as u8) << 5)
}

/// The clip-code bit of user plane 0; plane i is bit `USER_PLANE_SHIFT + i`.
pub const USER_PLANE_SHIFT: u32 = 6;

/// The clip-code bits of the enabled user planes (in clip coordinates) that `p` is outside
/// of: Mesa llvmpipe sets a plane's bit when 0 > dot(p, plane).
#[inline]
pub fn user_clip_code(p: Vec4, user: &UserClipPlanes) -> u16 {
    let mut code = 0u16;
    let mut remaining = user.enabled;
    while remaining != 0 {
        let i = remaining.trailing_zeros();
        remaining &= remaining - 1;
        if plane_distance(p, user.planes[i as usize]) < 0.0 {
            code |= 1 << (USER_PLANE_SHIFT + i);
        }
    }
    code
}

/// The plane of clip-code bit `idx`: a view-volume plane for bits 0..6, else a user plane.
#[inline]
fn plane_of(idx: usize, user: &[Vec4; MAX_CLIP_PLANES]) -> Vec4 {
    if idx < PLANES.len() { PLANES[idx] } else { user[idx - PLANES.len()] }
}

/// dot(p, plane), summed left to right like Mesa's dot4.
#[inline]
pub fn plane_distance(p: Vec4, plane: Vec4) -> f32 {
    p.x * plane.x + p.y * plane.y + p.z * plane.z + p.w * plane.w
}

/// A vertex during clipping: its clip position, window position (rasterizer orientation,
/// y down; see [`crate::Viewport::to_window`]) and all four colours.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ClipVertex {
    pub clip: Vec4,
    pub window: Vec4,
    pub colors: VertexColors,
}

#[inline]
fn linterp4(t: f32, out: Vec4, inside: Vec4) -> Vec4 {
    out + (inside - out) * t
}

/// The vertex at `t` from `out` towards `inside`: out + t·(inside − out) for the position
/// and every colour, with the window position recomputed from the new clip position.
#[inline]
pub fn interpolate(
    t: f32,
    out: &ClipVertex,
    inside: &ClipVertex,
    scale: [f32; 3],
    translate: [f32; 3],
) -> ClipVertex {
    let clip = linterp4(t, out.clip, inside.clip);
    let (a, b) = (&out.colors, &inside.colors);
    ClipVertex {
        clip,
        window: window_position(clip, scale, translate),
        colors: VertexColors {
            front_primary: linterp4(t, a.front_primary, b.front_primary),
            front_secondary: linterp4(t, a.front_secondary, b.front_secondary),
            back_primary: linterp4(t, a.back_primary, b.back_primary),
            back_secondary: linterp4(t, a.back_secondary, b.back_secondary),
        },
    }
}

/// Enough room for a triangle clipped by the 6 view-volume and 8 user planes (each plane
/// adds at most one vertex), plus the copy of the first vertex that closes the loop.
pub const MAX_CLIPPED: usize = 3 + 6 + MAX_CLIP_PLANES + 1;

/// A convex polygon produced by clipping one triangle. `edges[i]` says whether the edge from
/// vertex i to vertex i+1 (mod len) is a boundary edge of the original polygon.
#[derive(Clone, Copy, Debug)]
pub struct ClippedPolygon {
    pub vertices: [ClipVertex; MAX_CLIPPED],
    pub edges: [bool; MAX_CLIPPED],
    pub len: usize,
}

impl Default for ClippedPolygon {
    fn default() -> Self {
        ClippedPolygon {
            vertices: [ClipVertex::default(); MAX_CLIPPED],
            edges: [false; MAX_CLIPPED],
            len: 0,
        }
    }
}

impl ClippedPolygon {
    pub fn vertices(&self) -> &[ClipVertex] {
        &self.vertices[..self.len]
    }
}

/// Where the edge between `inside` (distance `d_in` ≥ 0 to the plane) and `outside`
/// (`d_out` < 0) crosses the plane, interpolated from the endpoint nearer to the plane:
/// from `outside` with t = d_out/(d_out − d_in) when it is strictly nearer (−d_out < d_in),
/// else from `inside` with t = d_in/(d_in − d_out). Mesa 22.3.6 llvmpipe's clipper does this
/// (the spec leaves the choice); always interpolating from the outside vertex gave near-clipped
/// triangles depths one or more units (of 2^24) off llvmpipe's at up to all of their pixels,
/// in about one triangle in ten of random near-clipped ones (measured with OSMesa; exact with
/// this rule over ~1,500 triangles clipped by the near, far and side planes). t is one
/// division: choosing the end by t < 0.5 with t = distance · 1/(d_in − d_out), as another Mesa
/// version does, puts 4–16 % of their pixels off again.
#[inline]
fn intersection(
    inside: &ClipVertex,
    d_in: f32,
    outside: &ClipVertex,
    d_out: f32,
    scale: [f32; 3],
    translate: [f32; 3],
) -> ClipVertex {
    if -d_out < d_in {
        interpolate(d_out / (d_out - d_in), outside, inside, scale, translate)
    } else {
        interpolate(d_in / (d_in - d_out), inside, outside, scale, translate)
    }
}

/// Clips a triangle against the view-volume planes in `mask` into `out`. Returns false when
/// the triangle produces nothing (fully clipped, or a NaN/infinite distance).
pub fn clip_triangle(
    v: [ClipVertex; 3],
    edges: [bool; 3],
    mask: u8,
    scale: [f32; 3],
    translate: [f32; 3],
    out: &mut ClippedPolygon,
) -> bool {
    clip_triangle_with_user_planes(v, edges, mask as u16, &[Vec4::ZERO; MAX_CLIP_PLANES], scale, translate, out)
}

/// [`clip_triangle`] against the planes in `mask`, whose bits from [`USER_PLANE_SHIFT`] on
/// are the user planes `user` (in clip coordinates).
pub fn clip_triangle_with_user_planes(
    v: [ClipVertex; 3],
    edges: [bool; 3],
    mask: u16,
    user: &[Vec4; MAX_CLIP_PLANES],
    scale: [f32; 3],
    translate: [f32; 3],
    out: &mut ClippedPolygon,
) -> bool {
    let mut a = ClippedPolygon::default();
    a.vertices[..3].copy_from_slice(&v);
    a.edges[..3].copy_from_slice(&edges);
    a.len = 3;
    let (mut input, mut output) = (&mut a, out);
    let mut swapped = false;
    let mut remaining = mask;
    while remaining != 0 && input.len >= 3 {
        let plane_idx = remaining.trailing_zeros() as usize;
        remaining &= remaining - 1;
        let plane = plane_of(plane_idx, user);
        let is_user_plane = plane_idx >= PLANES.len();
        let n = input.len;
        if n + 1 > MAX_CLIPPED {
            return false;
        }
        // Close the loop with a copy of the first vertex (no rotation of the list).
        input.vertices[n] = input.vertices[0];
        input.edges[n] = input.edges[0];
        let mut prev = input.vertices[0];
        let mut edge_prev = input.edges[0];
        let mut d_prev = plane_distance(prev.clip, plane);
        if !d_prev.is_finite() {
            return false;
        }
        let mut count = 0;
        for i in 1..=n {
            let vert = input.vertices[i];
            let edge = input.edges[i];
            let d = plane_distance(vert.clip, plane);
            if !d.is_finite() {
                return false;
            }
            if d_prev >= 0.0 {
                if count >= MAX_CLIPPED {
                    return false;
                }
                output.vertices[count] = prev;
                output.edges[count] = edge_prev;
                count += 1;
            }
            // Mesa 22.3.6: an edge is cut when it goes from inside (d ≥ 0) to outside (d < 0)
            // or back; a vertex exactly on the plane is inside. (Counting d = 0 as a change of
            // sign, as older Mesa did, adds a copy of that vertex with the clipper's window
            // transform, which the fan then uses: measurably not llvmpipe's depths.)
            let crosses = if d_prev >= 0.0 { d < 0.0 } else { d >= 0.0 };
            if crosses {
                if count >= MAX_CLIPPED {
                    return false;
                }
                if d < 0.0 {
                    // Leaving: the new vertex starts an edge along the clip plane, which is
                    // not a polygon edge for a view-volume plane; Mesa llvmpipe draws it for
                    // a user plane.
                    output.vertices[count] = intersection(&prev, d_prev, &vert, d, scale, translate);
                    output.edges[count] = is_user_plane;
                } else {
                    // Entering: the new vertex continues the clipped original edge.
                    output.vertices[count] = intersection(&vert, d, &prev, d_prev, scale, translate);
                    output.edges[count] = edge_prev;
                }
                count += 1;
            }
            prev = vert;
            edge_prev = edge;
            d_prev = d;
        }
        output.len = count;
        std::mem::swap(&mut input, &mut output);
        swapped = !swapped;
    }
    if input.len < 3 {
        return false;
    }
    // After an odd number of planes the result is already in the caller's buffer.
    if !swapped {
        *output = *input;
    }
    true
}

/// Clips a line against the view-volume planes in `mask` (the OR of both endpoints' codes).
/// Returns the new endpoints, or None when nothing is left.
pub fn clip_line(
    v: [ClipVertex; 2],
    codes: [u8; 2],
    mask: u8,
    scale: [f32; 3],
    translate: [f32; 3],
) -> Option<[ClipVertex; 2]> {
    let codes = codes.map(u16::from);
    clip_line_with_user_planes(v, codes, mask as u16, &[Vec4::ZERO; MAX_CLIP_PLANES], scale, translate)
}

/// [`clip_line`] with user planes: bits from [`USER_PLANE_SHIFT`] on are the planes `user`.
pub fn clip_line_with_user_planes(
    v: [ClipVertex; 2],
    codes: [u16; 2],
    mask: u16,
    user: &[Vec4; MAX_CLIP_PLANES],
    scale: [f32; 3],
    translate: [f32; 3],
) -> Option<[ClipVertex; 2]> {
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    let mut remaining = mask;
    while remaining != 0 {
        let plane = plane_of(remaining.trailing_zeros() as usize, user);
        remaining &= remaining - 1;
        let d0 = plane_distance(v[0].clip, plane);
        let d1 = plane_distance(v[1].clip, plane);
        if !d0.is_finite() || !d1.is_finite() {
            return None;
        }
        if d1 < 0.0 {
            t1 = t1.max(d1 / (d1 - d0));
        }
        if d0 < 0.0 {
            t0 = t0.max(d0 / (d0 - d1));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let a = if codes[0] != 0 {
        interpolate(t0, &v[0], &v[1], scale, translate)
    } else {
        v[0]
    };
    let b = if codes[1] != 0 {
        interpolate(t1, &v[1], &v[0], scale, translate)
    } else {
        v[1]
    };
    Some([a, b])
}
