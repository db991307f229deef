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

fn state(front_face: FrontFace, cull: Option<Face>, modes: [PolygonMode; 2]) -> PrimitiveState {
    PrimitiveState {
        front_face,
        cull,
        polygon_mode: modes,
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
    // Filled, a zero-area triangle covers no pixel; Mesa passes it on (it is not culled
    // unless BACK is culled).
    let p = tris(&zero_area(), &state(FrontFace::Ccw, None, FILL));
    assert_eq!(p.len(), 1);
    assert!(tris(&zero_area(), &state(FrontFace::Ccw, Some(Face::Back), FILL)).is_empty());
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
