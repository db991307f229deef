//! User clip planes (§2.12): clip-code bits after the view volume's, clipped after it, and
//! the edge along a user plane drawn in LINE mode (Mesa llvmpipe's draw module).

mod common;
use common::*;
use glam::Vec4;
use glimmer_geometry::clip::{USER_PLANE_SHIFT, user_clip_code};
use glimmer_geometry::{DrawScratch, PrimitiveState, draw_prepared};
use glimmer_state::{PolygonMode, PrimitiveMode, UserClipPlanes, VertexColors};

fn gray(r: f32) -> VertexColors {
    VertexColors::both(Vec4::new(r, r, r, 1.0), Vec4::new(0.0, 0.0, 0.0, 1.0))
}

fn planes(list: &[(usize, Vec4)]) -> UserClipPlanes {
    let mut p = UserClipPlanes::NONE;
    for &(i, plane) in list {
        p.planes[i] = plane;
        p.set_enabled(i, true);
    }
    p
}

fn run_clipped(mode: PrimitiveMode, clip: &[Vec4], colors: &[VertexColors], prim: &PrimitiveState, user: &UserClipPlanes) -> Vec<Prim> {
    let mut scratch = DrawScratch::default();
    scratch.prepare_with_user_planes(clip, &viewport(), user);
    let mut rec = Recorder::default();
    draw_prepared(&scratch, mode, clip, colors, None, None, prim, &viewport(), &Default::default(), &mut rec);
    rec.prims
}

fn close(a: Vec4, b: Vec4) -> bool {
    (a - b).abs().max_element() < 1e-5
}

/// v0 is outside the user plane x ≥ 0, v1 and v2 inside; all three inside the view volume.
const TRI: [Vec4; 3] = [
    Vec4::new(-0.5, -0.5, 0.0, 1.0),
    Vec4::new(0.5, -0.5, 0.0, 1.0),
    Vec4::new(0.5, 0.5, 0.0, 1.0),
];

#[test]
fn user_clip_code_bits_follow_the_view_volume_bits() {
    let user = planes(&[(0, Vec4::new(1.0, 0.0, 0.0, 0.0)), (5, Vec4::new(0.0, -1.0, 0.0, 0.25))]);
    // (−0.5, 0.5): x = −0.5 < 0 is out of plane 0; 0.25 − 0.5 < 0 is out of plane 5.
    assert_eq!(user_clip_code(Vec4::new(-0.5, 0.5, 0.0, 1.0), &user), (1 << 6) | (1 << 11));
    assert_eq!(USER_PLANE_SHIFT, 6);
    // On a plane (distance 0) is inside; Mesa's 0 > d test sets no bit for a NaN distance.
    assert_eq!(user_clip_code(Vec4::new(0.0, 0.25, 0.0, 1.0), &user), 0);
    assert_eq!(user_clip_code(Vec4::new(f32::NAN, 0.0, 0.0, 1.0), &user), 0);
    // A disabled plane's equation is ignored.
    let mut off = user;
    off.set_enabled(5, false);
    assert_eq!(user_clip_code(Vec4::new(-0.5, 0.5, 0.0, 1.0), &off), 1 << 6);
}

#[test]
fn triangle_clipped_by_a_user_plane() {
    let cols = [gray(0.0), gray(0.3), gray(0.6)];
    let user = planes(&[(2, Vec4::new(1.0, 0.0, 0.0, 0.0))]);
    let prims = run_clipped(PrimitiveMode::Triangles, &TRI, &cols, &PrimitiveState::default(), &user);
    // Distances d0 = −0.5, d1 = d2 = 0.5. Entering on v0→v1: t = d0/(d0 − d1) = 0.5 from v0:
    //   A = (0, −0.5, 0, 1), colour 0.15. Leaving on v2→v0: t = 0.5 from v0: B = (0, 0, 0, 1),
    //   colour 0.3. Polygon [A, v1, v2, B], fanned as (v1, v2, A), (v2, B, A).
    // GL window (100×100): x = (x + 1)·50, y = (y + 1)·50: A = (50, 25), B = (50, 50).
    assert_eq!(prims.len(), 2);
    let (Prim::Tri { v: t0, .. }, Prim::Tri { v: t1, .. }) = (&prims[0], &prims[1]) else { panic!("{prims:?}") };
    assert_eq!(t0[0].position, window(TRI[1]));
    assert_eq!(t0[1].position, window(TRI[2]));
    assert!(close(gl(t0[2].position), Vec4::new(50.0, 25.0, 0.5, 1.0)), "{:?}", t0[2].position);
    assert!((t0[2].primary.x - 0.15).abs() < 1e-6);
    assert_eq!(t1[0].position, window(TRI[2]));
    assert!(close(gl(t1[1].position), Vec4::new(50.0, 50.0, 0.5, 1.0)), "{:?}", t1[1].position);
    assert!((t1[1].primary.x - 0.3).abs() < 1e-6);
}

#[test]
fn no_enabled_plane_is_the_plain_draw() {
    // An equation that would cut the triangle, but disabled: the triangle passes untouched.
    let mut user = planes(&[(0, Vec4::new(1.0, 0.0, 0.0, 0.0))]);
    user.set_enabled(0, false);
    let cols = [gray(0.0), gray(0.3), gray(0.6)];
    let with = run_clipped(PrimitiveMode::Triangles, &TRI, &cols, &PrimitiveState::default(), &user);
    let without = run(PrimitiveMode::Triangles, &TRI, &cols, None, &PrimitiveState::default());
    assert_eq!(with, without);
    assert_eq!(with.len(), 1);
}

#[test]
fn line_mode_draws_the_edge_along_a_user_plane() {
    // Measured with Mesa 22.3.6 (OSMesa): a GL_LINE triangle cut by a user plane shows a line
    // along the plane, unlike a view-volume plane. Polygon [A, v1, v2, B] (see above): its four
    // edges are A→v1 and v1→v2 (original), v2→B (part of v2→v0) and B→A (on the plane x = 0).
    let cols = [gray(0.0), gray(0.3), gray(0.6)];
    let user = planes(&[(0, Vec4::new(1.0, 0.0, 0.0, 0.0))]);
    let s = PrimitiveState { polygon_mode: [PolygonMode::Line; 2], ..PrimitiveState::default() };
    let prims = run_clipped(PrimitiveMode::Triangles, &TRI, &cols, &s, &user);
    assert_eq!(prims.len(), 4, "{prims:?}");
    let on_plane = prims
        .iter()
        .filter(|p| matches!(p, Prim::Line { v, .. } if (v[0].position.x - 50.0).abs() < 1e-4 && (v[1].position.x - 50.0).abs() < 1e-4))
        .count();
    assert_eq!(on_plane, 1);
}

#[test]
fn user_planes_clip_after_the_view_volume() {
    // v0 is behind the near plane (z + w = −2 < 0) and outside the user plane y ≥ −0.4.
    let clip = [Vec4::new(0.0, -0.5, -3.0, 1.0), Vec4::new(0.5, 0.5, 0.0, 1.0), Vec4::new(-0.5, 0.5, 0.0, 1.0)];
    let cols = [gray(0.0), gray(0.3), gray(0.6)];
    let user = planes(&[(0, Vec4::new(0.0, 1.0, 0.0, 0.4))]);
    let prims = run_clipped(PrimitiveMode::Triangles, &clip, &cols, &PrimitiveState::default(), &user);
    // Near plane first: d = z + w = −2, 1, 1: t = 2/3 from v0 on both edges:
    //   A = (1/3, 1/6, −1, 1) (entering v0→v1), B = (−1/3, 1/6, −1, 1) (leaving v2→v0), both with
    //   y + 0.4 > 0, so the user plane (needed only by v0, which is gone) cuts nothing more.
    // Polygon [A, v1, v2, B] → 2 triangles. (Had the user plane gone first, it would have cut at
    //   y = −0.4 and the near plane would then have made other vertices.)
    assert_eq!(prims.len(), 2);
    let (Prim::Tri { v: t0, .. }, Prim::Tri { v: t1, .. }) = (&prims[0], &prims[1]) else { panic!() };
    let a = gl(t0[2].position);
    assert!(close(a, Vec4::new((1.0 / 3.0 + 1.0) * 50.0, (1.0 / 6.0 + 1.0) * 50.0, 0.0, 1.0)), "{a:?}");
    let b = gl(t1[1].position);
    assert!(close(b, Vec4::new((1.0 - 1.0 / 3.0) * 50.0, (1.0 / 6.0 + 1.0) * 50.0, 0.0, 1.0)), "{b:?}");
}

#[test]
fn points_and_lines_against_a_user_plane() {
    let user = planes(&[(7, Vec4::new(1.0, 0.0, 0.0, 0.0))]);
    let cols = [gray(0.2), gray(0.8)];
    // A point at x = −0.1 is outside and dropped; one at x = 0.1 is drawn.
    let pts = [Vec4::new(-0.1, 0.0, 0.0, 1.0), Vec4::new(0.1, 0.0, 0.0, 1.0)];
    let p = run_clipped(PrimitiveMode::Points, &pts, &cols, &PrimitiveState::default(), &user);
    assert_eq!(p.len(), 1);
    // A line from x = −0.5 to x = 0.5: d0 = −0.5, t0 = d0/(d0 − d1) = 0.5: the first end moves
    // to x = 0 (window x 50) with colour 0.2 + 0.5·0.6 = 0.5; the second end is untouched.
    let line = [Vec4::new(-0.5, 0.2, 0.0, 1.0), Vec4::new(0.5, 0.2, 0.0, 1.0)];
    let l = run_clipped(PrimitiveMode::Lines, &line, &cols, &PrimitiveState::default(), &user);
    let [Prim::Line { v, .. }] = l.as_slice() else { panic!("{l:?}") };
    assert!((v[0].position.x - 50.0).abs() < 1e-4);
    assert!((v[0].primary.x - 0.5).abs() < 1e-6);
    assert_eq!(v[1].position, window(line[1]));
}
