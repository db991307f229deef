//! Clipping against the view volume with every colour interpolated at the position's t.

mod common;
use common::*;
use glam::Vec4;
use glimmer_geometry::clip::{ClipVertex, ClippedPolygon, clip_code, clip_triangle};
use glimmer_geometry::{PrimitiveState, Viewport};
use glimmer_state::{PrimitiveMode, VertexColors};
use proptest::prelude::*;

fn colors(r: f32) -> VertexColors {
    VertexColors {
        front_primary: Vec4::new(r, 0.0, 0.0, 1.0),
        front_secondary: Vec4::new(0.0, r, 0.0, 1.0),
        back_primary: Vec4::new(0.0, 0.0, r, 1.0),
        back_secondary: Vec4::new(r, r, 0.0, 1.0),
    }
}

fn close(a: Vec4, b: Vec4) -> bool {
    (a - b).abs().max_element() < 1e-5
}

#[test]
fn triangle_crossing_the_near_plane() {
    // v0 is behind the near plane (z + w = −2), v1 and v2 are inside (z + w = 1).
    let clip = [
        Vec4::new(-0.5, -0.5, -3.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.5, 0.0, 1.0),
    ];
    let cols = [colors(0.0), colors(0.3), colors(0.6)];
    let prims = run(
        PrimitiveMode::Triangles,
        &clip,
        &cols,
        None,
        &PrimitiveState::default(),
    );
    // Entering on edge v0→v1: the inside vertex v1 is nearer the plane (1 < 2), so
    //   t = d1/(d1 − d0) = 1/(1 + 2) = 1/3 from v1: A = v1 + 1/3·(v0 − v1)
    //   = (0.5 − 1/3, −0.5, 0 − 1, 1) = (1/6, −0.5, −1, 1), colour 0.3 − 1/3·0.3 = 0.2.
    // Leaving on edge v2→v0: t = 1/3 from v2: B = v2 + 1/3·(v0 − v2)
    //   = (−1/6, 1/6, −1, 1), colour 0.6 − 1/3·0.6 = 0.4.
    // Polygon [A, v1, v2, B], fanned as (v1, v2, A), (v2, B, A).
    // GL window (100×100, depth [0,1]): x = (x+1)·50, y = (y+1)·50, z = z·0.5 + 0.5.
    let a = Vec4::new((1.0 / 6.0 + 1.0) * 50.0, 25.0, 0.0, 1.0);
    let b = Vec4::new((1.0 - 1.0 / 6.0) * 50.0, (1.0 / 6.0 + 1.0) * 50.0, 0.0, 1.0);
    let v1 = window(clip[1]);
    let v2 = window(clip[2]);
    assert_eq!(prims.len(), 2);
    let Prim::Tri { v: t0, .. } = &prims[0] else {
        panic!()
    };
    let Prim::Tri { v: t1, .. } = &prims[1] else {
        panic!()
    };
    assert_eq!(t0[0].position, v1);
    assert_eq!(t0[1].position, v2);
    assert!(close(gl(t0[2].position), a), "{:?}", t0[2].position);
    assert_eq!(t1[0].position, v2);
    assert!(close(gl(t1[1].position), b), "{:?}", t1[1].position);
    assert!(close(gl(t1[2].position), a));
    // Front-facing (counter-clockwise), so front colours; the secondary follows the same t.
    assert!((t0[2].primary.x - 0.2).abs() < 1e-6 && (t0[2].secondary.y - 0.2).abs() < 1e-6);
    assert!((t1[1].primary.x - 0.4).abs() < 1e-6 && (t1[1].secondary.y - 0.4).abs() < 1e-6);
    assert_eq!(t0[0].primary.x, 0.3);
}

/// The near plane (clip-code bit 4) only, for [`clip_triangle`].
const NEAR: u8 = 1 << 4;

fn clip_vertex(clip: Vec4) -> ClipVertex {
    let vp = Viewport::new(100, 100);
    ClipVertex { clip, window: vp.vertex_to_window(clip), colors: colors(clip.x) }
}

#[test]
fn new_vertex_is_interpolated_from_the_end_nearer_the_plane() {
    let vp = Viewport::new(100, 100);
    let (s, t) = vp.scale_translate();
    // Mesa llvmpipe's rounding: from the end nearer the plane. The edge v1→v0 (x 0.1 → 0.6)
    // meets z = −w a quarter of the way from whichever end is at distance 0.5 (the other is
    // at 1.5): from that end x = 0.1 + 0.25·0.5 rounds to 0.225f32, from the far end
    // 0.6 + 0.75·(0.1 − 0.6) rounds two floats above it.
    let from_near_end = 0.1f32 + 0.25 * (0.6f32 - 0.1);
    let from_far_end = 0.6f32 + 0.75 * (0.1f32 - 0.6);
    assert_eq!(from_near_end, 0.225);
    assert_eq!(from_far_end, f32::from_bits(0.225f32.to_bits() + 2));
    // Inside end nearer: v1, v2 at distance z + w = 0.5, v0 at −1.5.
    let v = [
        clip_vertex(Vec4::new(0.6, 0.0, -2.5, 1.0)),
        clip_vertex(Vec4::new(0.1, 0.0, -0.5, 1.0)),
        clip_vertex(Vec4::new(0.1, 0.5, -0.5, 1.0)),
    ];
    let mut out = ClippedPolygon::default();
    assert!(clip_triangle(v, [true; 3], NEAR, s, t, &mut out));
    // [A (entering v0→v1), v1, v2, B (leaving v2→v0)]; y of B = 0.5 + 0.25·(0 − 0.5).
    let p = out.vertices();
    assert_eq!(p.len(), 4);
    assert_eq!(p[0].clip, Vec4::new(0.225, 0.0, -1.0, 1.0));
    assert_eq!(p[3].clip, Vec4::new(0.225, 0.375, -1.0, 1.0));
    // The colour (red = x here) with the same t, and the window position from the new clip
    // position (Mesa's clipper: unfused (x·oow)·scale + translate).
    assert_eq!(p[0].colors.front_primary.x, 0.225);
    assert_eq!(p[0].window, vp.to_window(p[0].clip));
    // Outside end nearer: v0 at −0.5 from the plane, v1, v2 at 1.5; now x goes 0.1 → 0.6
    // from the outside end.
    let v = [
        clip_vertex(Vec4::new(0.1, 0.0, -1.5, 1.0)),
        clip_vertex(Vec4::new(0.6, 0.0, 0.5, 1.0)),
        clip_vertex(Vec4::new(0.6, 0.5, 0.5, 1.0)),
    ];
    assert!(clip_triangle(v, [true; 3], NEAR, s, t, &mut out));
    let p = out.vertices();
    assert_eq!(p.len(), 4);
    assert_eq!(p[0].clip, Vec4::new(0.225, 0.0, -1.0, 1.0));
    // y: 0 + 0.25·(0.5 − 0).
    assert_eq!(p[3].clip, Vec4::new(0.225, 0.125, -1.0, 1.0));
}

#[test]
fn vertex_on_the_plane_is_inside_and_cuts_no_edge() {
    let (s, t) = Viewport::new(100, 100).scale_translate();
    // v0 on the near plane (z + w = 0), v1 inside, v2 outside. Only the edges v1→v2 and v2→v0
    // go between inside and outside; the one entering at v0 is interpolated from v0 (the
    // nearer end, t = 0), so it is v0 again. Counting distance 0 as a sign change on v0→v1
    // too (Mesa's older clipper) would add a fifth vertex.
    let v = [
        clip_vertex(Vec4::new(0.0, 0.0, -1.0, 1.0)),
        clip_vertex(Vec4::new(0.5, 0.0, 0.0, 1.0)),
        clip_vertex(Vec4::new(0.0, 0.5, -3.0, 1.0)),
    ];
    let mut out = ClippedPolygon::default();
    assert!(clip_triangle(v, [true; 3], NEAR, s, t, &mut out));
    let p = out.vertices();
    assert_eq!(p.len(), 4);
    assert_eq!(p[0], v[0]);
    assert_eq!(p[1], v[1]);
    // v1→v2 leaves: distances 1 and −2, from v1 with t = 1/3.
    assert_eq!(p[2].clip, Vec4::new(0.5 + (1.0 / 3.0) * (0.0 - 0.5), 0.5 / 3.0, -1.0, 1.0));
    assert_eq!(p[3].clip, v[0].clip);
}

#[test]
fn back_colours_are_interpolated_too() {
    // The same triangle wound clockwise: back-facing, back colours, same t = 2/3.
    let clip = [
        Vec4::new(-0.5, -0.5, -3.0, 1.0),
        Vec4::new(0.0, 0.5, 0.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
    ];
    let cols = [colors(0.0), colors(0.6), colors(0.3)];
    let prims = run(
        PrimitiveMode::Triangles,
        &clip,
        &cols,
        None,
        &PrimitiveState { two_sided: true, ..PrimitiveState::default() },
    );
    let got: Vec<f32> = prims
        .iter()
        .flat_map(|p| match p {
            Prim::Tri { v, .. } => v.to_vec(),
            _ => vec![],
        })
        .map(|v| v.primary.z) // back primary lives in blue
        .collect();
    // Vertices: entering on v0→v1 at 2/3·0.6 = 0.4, leaving on v2→v0 at 2/3·0.3 = 0.2.
    for want in [0.4f32, 0.2, 0.6, 0.3] {
        assert!(
            got.iter().any(|g| (g - want).abs() < 1e-6),
            "{want} not in {got:?}"
        );
    }
    assert!(got.iter().all(|&g| g <= 0.6 + 1e-6));
}

#[test]
fn triangle_fully_outside_yields_nothing() {
    // All three right of x = w.
    let clip = [
        Vec4::new(2.0, 0.0, 0.0, 1.0),
        Vec4::new(3.0, 0.5, 0.0, 1.0),
        Vec4::new(2.5, -0.5, 0.0, 1.0),
    ];
    assert!(
        run(
            PrimitiveMode::Triangles,
            &clip,
            &[colors(0.0); 3],
            None,
            &PrimitiveState::default()
        )
        .is_empty()
    );
    // Outside on different planes but not all on one: clipped to nothing is fine, never a panic.
    let clip = [
        Vec4::new(2.0, 2.0, 0.0, 1.0),
        Vec4::new(-2.0, 2.0, 0.0, 1.0),
        Vec4::new(0.0, 3.0, 0.0, 1.0),
    ];
    assert!(
        run(
            PrimitiveMode::Triangles,
            &clip,
            &[colors(0.0); 3],
            None,
            &PrimitiveState::default()
        )
        .is_empty()
    );
}

#[test]
fn triangle_inside_is_untouched() {
    let clip = [
        Vec4::new(-0.5, -0.5, 0.2, 1.0),
        Vec4::new(0.5, -0.5, 0.2, 1.0),
        Vec4::new(0.0, 1.0, -1.0, 1.0),
    ];
    let cols = [colors(0.1), colors(0.2), colors(0.3)];
    let prims = run(
        PrimitiveMode::Triangles,
        &clip,
        &cols,
        None,
        &PrimitiveState::default(),
    );
    assert_eq!(prims.len(), 1);
    let Prim::Tri { v, .. } = &prims[0] else {
        panic!()
    };
    for k in 0..3 {
        assert_eq!(v[k].position, window(clip[k]));
        assert_eq!(v[k].primary, cols[k].front_primary);
        assert_eq!(v[k].secondary, cols[k].front_secondary);
    }
}

#[test]
fn line_clipped_at_the_left_plane() {
    // d = x + w: d0 = −1, d1 = 1.5 → t0 = d0/(d0 − d1) = 0.4;
    // v0' = v0 + 0.4·(v1 − v0) = (−2 + 0.4·2.5, 0 + 0.4·0.5) = (−1, 0.2) → window (0, 60).
    let clip = [
        Vec4::new(-2.0, 0.0, 0.0, 1.0),
        Vec4::new(0.5, 0.5, 0.0, 1.0),
    ];
    let cols = [colors(0.0), colors(1.0)];
    let prims = run(
        PrimitiveMode::Lines,
        &clip,
        &cols,
        None,
        &PrimitiveState::default(),
    );
    assert_eq!(prims.len(), 1);
    let Prim::Line { v, width, .. } = &prims[0] else {
        panic!()
    };
    assert!(
        close(gl(v[0].position), Vec4::new(0.0, 60.0, 0.5, 1.0)),
        "{:?}",
        v[0].position
    );
    assert!((v[0].primary.x - 0.4).abs() < 1e-6);
    assert_eq!(v[1].position, window(clip[1]));
    assert_eq!(*width, 1.0);
}

#[test]
fn line_outside_two_planes_is_dropped() {
    // Crosses the corner region outside the view: t0 + t1 ≥ 1.
    let clip = [
        Vec4::new(-3.0, 0.5, 0.0, 1.0),
        Vec4::new(0.5, 3.0, 0.0, 1.0),
    ];
    assert!(
        run(
            PrimitiveMode::Lines,
            &clip,
            &[colors(0.0); 2],
            None,
            &PrimitiveState::default()
        )
        .is_empty()
    );
}

#[test]
fn points_outside_are_dropped() {
    let clip = [
        Vec4::new(0.0, 0.0, 0.0, 1.0),
        Vec4::new(-1.02, 0.0, 0.0, 1.0),
        Vec4::new(0.0, 0.0, 1.5, 1.0),
    ];
    let prims = run(
        PrimitiveMode::Points,
        &clip,
        &[colors(0.0); 3],
        None,
        &PrimitiveState::default(),
    );
    assert_eq!(prims.len(), 1);
}

#[test]
fn flat_colours_survive_clipping() {
    let clip = [
        Vec4::new(-0.5, -0.5, -3.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.5, 0.0, 1.0),
    ];
    let cols = [colors(0.0), colors(0.3), colors(0.6)];
    let prim = PrimitiveState {
        flat: true,
        ..PrimitiveState::default()
    };
    let prims = run(PrimitiveMode::Triangles, &clip, &cols, None, &prim);
    assert_eq!(prims.len(), 2);
    for p in &prims {
        let Prim::Tri { v, flat } = p else { panic!() };
        assert!(*flat);
        assert!(v.iter().all(|v| v.primary.x == 0.6), "{v:?}");
    }
}

#[test]
fn clip_codes_follow_mesa_plane_order() {
    assert_eq!(clip_code(Vec4::new(2.0, 0.0, 0.0, 1.0)), 0b000001);
    assert_eq!(clip_code(Vec4::new(-2.0, 0.0, 0.0, 1.0)), 0b000010);
    assert_eq!(clip_code(Vec4::new(0.0, 2.0, 0.0, 1.0)), 0b000100);
    assert_eq!(clip_code(Vec4::new(0.0, -2.0, 0.0, 1.0)), 0b001000);
    assert_eq!(clip_code(Vec4::new(0.0, 0.0, -2.0, 1.0)), 0b010000);
    assert_eq!(clip_code(Vec4::new(0.0, 0.0, 2.0, 1.0)), 0b100000);
    // On the boundary counts as inside; NaN as outside everywhere.
    assert_eq!(clip_code(Vec4::new(1.0, -1.0, 1.0, 1.0)), 0);
    assert_eq!(clip_code(Vec4::new(f32::NAN, 0.0, 0.0, 1.0)), 0b11);
}

#[test]
fn nan_vertex_discards_the_triangle_without_panicking() {
    let clip = [
        Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.5, 0.0, 1.0),
    ];
    assert!(
        run(
            PrimitiveMode::Triangles,
            &clip,
            &[colors(0.0); 3],
            None,
            &PrimitiveState::default()
        )
        .is_empty()
    );
}

/// Colours that are an affine function of the clip position: clipping must keep that
/// relation exactly (up to rounding) at every vertex it makes, since it interpolates colours
/// and position with the same t (§2.14.8).
fn affine_colors(p: Vec4, m: [f32; 4]) -> VertexColors {
    let f = |k: f32| Vec4::new(m[0] * p.x + k, m[1] * p.y - k, m[2] * p.z + m[3] * p.w, k);
    VertexColors {
        front_primary: f(0.0),
        front_secondary: f(1.0),
        back_primary: f(2.0),
        back_secondary: f(3.0),
    }
}

proptest! {
    #[test]
    fn clipping_preserves_interpolants(
        pts in prop::array::uniform3((-3.0f32..3.0, -3.0f32..3.0, -3.0f32..3.0, 0.3f32..2.0)),
        m in prop::array::uniform4(-2.0f32..2.0),
    ) {
        let vp = Viewport::new(64, 64);
        let (s, t) = vp.scale_translate();
        let verts = pts.map(|(x, y, z, w)| {
            let clip = Vec4::new(x, y, z, w);
            ClipVertex { clip, window: vp.to_window(clip), colors: affine_colors(clip, m) }
        });
        let mask = verts.iter().fold(0, |a, v| a | clip_code(v.clip));
        let mut out = ClippedPolygon::default();
        if clip_triangle(verts, [true; 3], mask, s, t, &mut out) {
            for v in out.vertices() {
                let want = affine_colors(v.clip, m);
                let tol = 1e-4 * (1.0 + v.clip.abs().max_element());
                for (a, b) in [(v.colors.front_primary, want.front_primary), (v.colors.front_secondary, want.front_secondary),
                               (v.colors.back_primary, want.back_primary), (v.colors.back_secondary, want.back_secondary)] {
                    prop_assert!((a - b).abs().max_element() < tol * 8.0, "{:?} vs {:?}", a, b);
                }
                // Inside the view volume (up to rounding).
                let w = v.clip.w * (1.0 + 1e-5) + 1e-5;
                prop_assert!(v.clip.x.abs() <= w && v.clip.y.abs() <= w && v.clip.z.abs() <= w, "{:?}", v.clip);
                prop_assert_eq!(v.window, vp.to_window(v.clip));
            }
        }
    }
}

/// glViewport(16,16,32,32) + glOrtho(0,32,0,32,−1,1): the OSMesa experiment of the report.
fn clipped_triangle_in(mode: glimmer_state::PolygonMode) -> Vec<Prim> {
    let vp = Viewport {
        x: 16,
        y: 16,
        width: 32,
        height: 32,
        near: 0.0,
        far: 1.0,
        framebuffer_height: 64,
    };
    let obj = [(-10.0f32, 4.0f32), (28.0, 6.0), (14.0, 28.0)];
    let clip: Vec<Vec4> = obj
        .iter()
        .map(|&(x, y)| Vec4::new(x / 16.0 - 1.0, y / 16.0 - 1.0, 0.0, 1.0))
        .collect();
    let s = PrimitiveState {
        polygon_mode: [mode; 2],
        ..PrimitiveState::default()
    };
    let mut rec = Recorder::default();
    glimmer_geometry::draw(
        PrimitiveMode::Triangles,
        &clip,
        &[colors(1.0); 3],
        None,
        None,
        &s,
        &vp,
        &Default::default(),
        &mut rec,
    );
    rec.prims
}

#[test]
fn clipped_triangle_in_point_mode_marks_entry_vertices_only() {
    // Mesa draws 3 points: pixels (16,20), (44,22), (30,44). The vertex where edge v0→v1
    // enters at x = 16 is a polygon vertex; the one where v2→v0 leaves is not.
    // Entry: t = 10/38 along v0→v1, y = 4 + 2·10/38 → window (16, 16 + 4.526).
    let p = clipped_triangle_in(glimmer_state::PolygonMode::Point);
    let pos: Vec<Vec4> = p
        .iter()
        .map(|p| match p {
            Prim::Point { v, .. } => v.gl_window_position(64),
            _ => panic!(),
        })
        .collect();
    assert_eq!(pos.len(), 3);
    assert_eq!(pos[0].truncate().truncate(), glam::Vec2::new(44.0, 22.0));
    assert!(
        (pos[1].truncate().truncate() - glam::Vec2::new(16.0, 16.0 + 4.0 + 20.0 / 38.0))
            .abs()
            .max_element()
            < 1e-4
    );
    assert_eq!(pos[2].truncate().truncate(), glam::Vec2::new(30.0, 44.0));
}

#[test]
fn clipped_triangle_in_line_mode_has_no_edge_along_the_clip_plane() {
    // Mesa draws no line along x = 16 (the clip plane) in LINE mode.
    let p = clipped_triangle_in(glimmer_state::PolygonMode::Line);
    assert_eq!(p.len(), 3);
    for prim in &p {
        let Prim::Line { v, .. } = prim else { panic!() };
        assert!(
            !(v[0].position.x <= 16.0 + 1e-4 && v[1].position.x <= 16.0 + 1e-4),
            "line along the clip plane: {v:?}"
        );
    }
}

/// The vector clip code equals the test-by-test one, NaN, infinities and signed zeros included.
#[test]
fn vector_clip_code_matches_the_scalar_tests() {
    use glimmer_geometry::clip::clip_code_scalar;
    let specials = [0.0, -0.0, 1.0, -1.0, 0.5, -2.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1e-30, -1e30];
    let mut n = 0;
    for &x in &specials {
        for &y in &specials {
            for &z in &specials {
                for &w in &specials {
                    let p = Vec4::new(x, y, z, w);
                    assert_eq!(clip_code(p), clip_code_scalar(p), "{p}");
                    n += (clip_code(p) != 0) as u32;
                }
            }
        }
    }
    assert!(n > 10_000, "most of these are outside some plane");
}
