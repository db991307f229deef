//! Facing, two-sided colour selection, culling and polygon modes.

mod common;
use common::*;
use glam::Vec4;
use glimmer_geometry::{PrimitiveState, draw};
use glimmer_raster::FragmentState;
use glimmer_state::{Face, FrontFace, PolygonMode, PrimitiveMode};

/// Counter-clockwise in window coordinates (y up).
fn ccw() -> Vec<Vec4> {
    vec![
        Vec4::new(-0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.5, 0.0, 1.0),
    ]
}
fn cw() -> Vec<Vec4> {
    let mut v = ccw();
    v.swap(1, 2);
    v
}
/// Three collinear points.
fn zero_area() -> Vec<Vec4> {
    vec![
        Vec4::new(-0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.0, 0.0, 1.0),
        Vec4::new(0.5, 0.5, 0.0, 1.0),
    ]
}

/// The primitive state of these tests: two-sided lighting on (the faces' colours differ).
fn state(front_face: FrontFace, cull: Option<Face>, modes: [PolygonMode; 2]) -> PrimitiveState {
    PrimitiveState {
        front_face,
        cull,
        polygon_mode: modes,
        two_sided: true,
        ..PrimitiveState::default()
    }
}
const FILL: [PolygonMode; 2] = [PolygonMode::Fill; 2];

fn tris(clip: &[Vec4], s: &PrimitiveState) -> Vec<Prim> {
    run(
        PrimitiveMode::Triangles,
        clip,
        &id_colors(clip.len()),
        None,
        s,
    )
}

#[test]
fn ccw_front_takes_front_colours_cw_takes_back() {
    let p = tris(&ccw(), &state(FrontFace::Ccw, None, FILL));
    let Prim::Tri { v, .. } = &p[0] else { panic!() };
    assert!(v.iter().all(|v| !is_back(v)));
    // Secondary colour follows the same face: front secondary is 200 + i.
    assert_eq!(v[1].secondary.x, 201.0);
    let p = tris(&cw(), &state(FrontFace::Ccw, None, FILL));
    let Prim::Tri { v, .. } = &p[0] else { panic!() };
    assert!(v.iter().all(is_back));
    assert_eq!(v[1].secondary.x, 301.0); // back secondary of vertex 1 is 300 + 1
}

#[test]
fn front_face_cw_swaps_the_faces() {
    let p = tris(&cw(), &state(FrontFace::Cw, None, FILL));
    let Prim::Tri { v, .. } = &p[0] else { panic!() };
    assert!(v.iter().all(|v| !is_back(v)));
    let p = tris(&ccw(), &state(FrontFace::Cw, None, FILL));
    let Prim::Tri { v, .. } = &p[0] else { panic!() };
    assert!(v.iter().all(is_back));
}

#[test]
fn culling_each_face() {
    let s = |c| state(FrontFace::Ccw, Some(c), FILL);
    assert!(tris(&ccw(), &s(Face::Front)).is_empty());
    assert_eq!(tris(&cw(), &s(Face::Front)).len(), 1);
    assert_eq!(tris(&ccw(), &s(Face::Back)).len(), 1);
    assert!(tris(&cw(), &s(Face::Back)).is_empty());
    assert!(tris(&ccw(), &s(Face::FrontAndBack)).is_empty());
    assert!(tris(&cw(), &s(Face::FrontAndBack)).is_empty());
    // Lines and points are never culled.
    let clip = ccw();
    let p = run(
        PrimitiveMode::LineLoop,
        &clip,
        &id_colors(3),
        None,
        &s(Face::FrontAndBack),
    );
    assert_eq!(p.len(), 3);
}

#[test]
fn lines_and_points_take_the_front_colour() {
    let clip = ccw();
    for mode in [
        PrimitiveMode::Lines,
        PrimitiveMode::LineStrip,
        PrimitiveMode::Points,
    ] {
        let p = run(mode, &clip, &id_colors(3), None, &PrimitiveState::default());
        assert!(!p.is_empty());
        for prim in &p {
            match prim {
                Prim::Line { v, .. } => assert!(v.iter().all(|v| !is_back(v))),
                Prim::Point { v, .. } => assert!(!is_back(v)),
                Prim::Tri { .. } => panic!(),
            }
        }
    }
}

#[test]
fn polygon_mode_line_draws_the_triangle_edges_in_mesa_order() {
    let s = PrimitiveState {
        line_width: 3.0,
        ..state(FrontFace::Ccw, None, [PolygonMode::Line, PolygonMode::Fill])
    };
    let p = tris(&ccw(), &s);
    // draw_pipe_unfilled: edge 2 (v2→v0), edge 0 (v0→v1), edge 1 (v1→v2).
    assert_eq!(ids(&p), vec![vec![2, 0], vec![0, 1], vec![1, 2]]);
    assert!(p.iter().all(|p| matches!(p, Prim::Line { width: 3.0, .. })));
    // The back face is still filled.
    assert!(matches!(tris(&cw(), &s)[0], Prim::Tri { .. }));
}

#[test]
fn polygon_mode_line_skips_quad_and_polygon_diagonals() {
    let s = state(FrontFace::Ccw, None, [PolygonMode::Line; 2]);
    let quad = [
        Vec4::new(-0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.5, 0.5, 0.0, 1.0),
        Vec4::new(-0.5, 0.5, 0.0, 1.0),
    ];
    let p = run(PrimitiveMode::Quads, &quad, &id_colors(4), None, &s);
    // (0,1,3): edge 2 = 3→0, edge 0 = 0→1; (1,2,3): edge 0 = 1→2, edge 1 = 2→3.
    assert_eq!(
        ids(&p),
        vec![vec![3, 0], vec![0, 1], vec![1, 2], vec![2, 3]]
    );
    let p = run(PrimitiveMode::Polygon, &quad, &id_colors(4), None, &s);
    // (1,2,0): edge 2 = 0→1, edge 0 = 1→2; (2,3,0): edge 0 = 2→3, edge 1 = 3→0.
    assert_eq!(
        ids(&p),
        vec![vec![0, 1], vec![1, 2], vec![2, 3], vec![3, 0]]
    );
    let strip = [quad[0], quad[1], quad[3], quad[2]];
    let p = run(PrimitiveMode::QuadStrip, &strip, &id_colors(4), None, &s);
    // (2,0,3): edge 2 = 3→2, edge 0 = 2→0; (0,1,3): edge 0 = 0→1, edge 1 = 1→3.
    assert_eq!(
        ids(&p),
        vec![vec![3, 2], vec![2, 0], vec![0, 1], vec![1, 3]]
    );
}

#[test]
fn edge_flags_hide_edges_that_start_at_a_flagged_vertex() {
    let s = state(FrontFace::Ccw, None, [PolygonMode::Line; 2]);
    let clip = ccw();
    let mut rec = Recorder::default();
    let flags = [true, false, true];
    draw(
        PrimitiveMode::Triangles,
        &clip,
        &id_colors(3),
        Some(&flags),
        None,
        &s,
        &viewport(),
        &FragmentState::default(),
        &mut rec,
    );
    // The edge 1→2 starts at vertex 1 (flag false): gone.
    assert_eq!(ids(&rec.prims), vec![vec![2, 0], vec![0, 1]]);
    let s = state(FrontFace::Ccw, None, [PolygonMode::Point; 2]);
    let mut rec = Recorder::default();
    draw(
        PrimitiveMode::Triangles,
        &clip,
        &id_colors(3),
        Some(&flags),
        None,
        &s,
        &viewport(),
        &FragmentState::default(),
        &mut rec,
    );
    assert_eq!(ids(&rec.prims), vec![vec![0], vec![2]]);
}

#[test]
fn polygon_mode_point_draws_each_polygon_vertex_once() {
    let s = PrimitiveState {
        point_size: 4.0,
        ..state(FrontFace::Ccw, None, [PolygonMode::Point; 2])
    };
    let quad = [
        Vec4::new(-0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.5, -0.5, 0.0, 1.0),
        Vec4::new(0.5, 0.5, 0.0, 1.0),
        Vec4::new(-0.5, 0.5, 0.0, 1.0),
    ];
    let p = run(PrimitiveMode::Quads, &quad, &id_colors(4), None, &s);
    // (0,1,3) owns edges 0 and 2 → points 0 and 3; (1,2,3) owns edges 0 and 1 → points 1 and 2.
    assert_eq!(ids(&p), vec![vec![0], vec![3], vec![1], vec![2]]);
    assert!(p.iter().all(|p| matches!(p, Prim::Point { size: 4.0, .. })));
}

#[test]
fn two_sided_colours_in_line_mode_follow_the_face() {
    let s = state(FrontFace::Ccw, None, [PolygonMode::Line; 2]);
    let p = tris(&cw(), &s);
    assert_eq!(p.len(), 3);
    for prim in &p {
        let Prim::Line { v, .. } = prim else { panic!() };
        assert!(v.iter().all(is_back));
    }
}

#[test]
fn zero_area_fill_draws_a_degenerate_triangle_or_nothing_visible() {
    // Filled, a zero-area triangle covers no pixel. Where its face matters (two-sided
    // lighting or culling), it is taken from the snapped outline, whose area is zero too: the
    // triangle is dropped, as llvmpipe's setup drops it. Where it does not, it is passed on
    // (and covers nothing).
    assert!(tris(&zero_area(), &state(FrontFace::Ccw, None, FILL)).is_empty());
    let one_sided = PrimitiveState { two_sided: false, ..state(FrontFace::Ccw, None, FILL) };
    assert_eq!(tris(&zero_area(), &one_sided).len(), 1);
    assert!(tris(&zero_area(), &state(FrontFace::Ccw, Some(Face::Back), FILL)).is_empty());
}

/// A sliver of a lit sphere's silhouette (from the conformance program random_scenes,
/// seed 25): its float area says clockwise, its snapped outline counter-clockwise.
/// Measured with OSMesa (sliver_facing.c): llvmpipe culls a filled triangle, and picks its
/// two-sided colours, by the snapped outline; when the draw also has a vertex outside the
/// view volume (Mesa's draw pipeline runs), the pipeline has culled it by the float area
/// first; drawn as lines, it is a back face throughout.
#[test]
fn slivers_take_the_face_of_their_snapped_outline_when_filled() {
    // Window positions (rasterizer orientation) in a 96×96 viewport, as clip coordinates
    // (x_w = 48·x + 48, y_w = 48 − 48·y with w = 1).
    let window = [[32.70205f32, 39.5963], [32.61805, 39.972076], [31.836903, 43.46183]];
    let clip = |x: f32, y: f32| Vec4::new(x / 48.0 - 1.0, 1.0 - y / 48.0, 0.0, 1.0);
    let sliver: Vec<Vec4> = window.iter().map(|p| clip(p[0], p[1])).collect();
    let run96 = |v: &[Vec4], s: &PrimitiveState| run_in(96, PrimitiveMode::Triangles, v, &id_colors(v.len()), None, s);
    // The two areas disagree (positions within an ulp of these; the clip coordinates are
    // not exact, the sign margin is 4·10⁻⁴ against products of 3).
    let w = |p: [f32; 2]| Vec4::new(p[0], p[1], 0.0, 1.0);
    assert!(glimmer_geometry::facing::signed_area2(w(window[0]), w(window[1]), w(window[2])) < 0.0);
    assert!(glimmer_raster::snapped_area2(window).unwrap() > 0);
    // Filled: front for culling and colours.
    let front = run96(&sliver, &state(FrontFace::Ccw, None, FILL));
    let Prim::Tri { v, .. } = &front[0] else { panic!("drawn") };
    assert!(v.iter().all(|v| !is_back(v)), "front colours");
    assert_eq!(run96(&sliver, &state(FrontFace::Ccw, Some(Face::Back), FILL)).len(), 1);
    assert!(run96(&sliver, &state(FrontFace::Ccw, Some(Face::Front), FILL)).is_empty());
    // With a vertex of the draw outside the view volume, culled under either face.
    let mut with_clipped = sliver.clone();
    with_clipped.extend([Vec4::new(10.0, 10.0, 0.0, 1.0), Vec4::new(10.5, 10.0, 0.0, 1.0), Vec4::new(10.0, 10.5, 0.0, 1.0)]);
    for cull in [Face::Back, Face::Front] {
        assert!(run96(&with_clipped, &state(FrontFace::Ccw, Some(cull), FILL)).is_empty(), "{cull:?}");
    }
    // Lines: the float face, back.
    let lines = [PolygonMode::Line; 2];
    assert!(run96(&sliver, &state(FrontFace::Ccw, Some(Face::Back), lines)).is_empty());
    assert_eq!(run96(&sliver, &state(FrontFace::Ccw, Some(Face::Front), lines)).len(), 3);
}

#[test]
fn zero_area_mode_colour_and_culling_follow_mesa() {
    // Measured with OSMesa (Mesa 22.3 llvmpipe), front LINE / back POINT:
    // CCW → drawn as 3 points (back mode); CW → 3 lines (front mode); colours are the front ones.
    let modes = [PolygonMode::Line, PolygonMode::Point];
    let p = tris(&zero_area(), &state(FrontFace::Ccw, None, modes));
    assert_eq!(p.len(), 3);
    assert!(
        p.iter()
            .all(|p| matches!(p, Prim::Point { v, .. } if !is_back(v)))
    );
    let p = tris(&zero_area(), &state(FrontFace::Cw, None, modes));
    assert_eq!(p.len(), 3);
    assert!(
        p.iter()
            .all(|p| matches!(p, Prim::Line { v, .. } if v.iter().all(|v| !is_back(v))))
    );
    // Culling sees a back face under both conventions: cull BACK removes it, cull FRONT keeps
    // it, and with FRONT culled the front mode is replaced by the back mode (POINT).
    for ff in [FrontFace::Ccw, FrontFace::Cw] {
        assert!(tris(&zero_area(), &state(ff, Some(Face::Back), modes)).is_empty());
        let p = tris(&zero_area(), &state(ff, Some(Face::Front), modes));
        assert_eq!(p.len(), 3);
        assert!(p.iter().all(|p| matches!(p, Prim::Point { .. })));
    }
}

#[test]
fn signed_area_is_positive_for_gl_counter_clockwise_from_y_down_positions() {
    // GL window (0,0), (4,0), (0,2) is counter-clockwise with doubled area 4·2 = 8. In a
    // 10-row framebuffer the rasterizer-orientation positions are (0,10), (4,10), (0,8):
    // Mesa's det there is e.x·f.y − e.y·f.x with e = v0 − v2 = (0, 2), f = v1 − v2 = (4, 2):
    // 0·2 − 2·4 = −8 (negative = counter-clockwise in its y-down window); we return +8.
    let p = |x: f32, y: f32| Vec4::new(x, y, 0.0, 1.0);
    let a = glimmer_geometry::facing::signed_area2(p(0.0, 10.0), p(4.0, 10.0), p(0.0, 8.0));
    assert_eq!(a, 8.0);
    let b = glimmer_geometry::facing::signed_area2(p(0.0, 10.0), p(0.0, 8.0), p(4.0, 10.0));
    assert_eq!(b, -8.0);
}
