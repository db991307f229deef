//! Mesa llvmpipe's two decomposition paths for non-indexed smooth quads.

mod common;
use common::*;
use glam::Vec4;
use glimmer_geometry::PrimitiveState;
use glimmer_state::{PolygonMode, PrimitiveMode};

/// `n` vertices: quad 0 on the circle, the rest tiny quads inside the view.
fn quads(n: usize) -> Vec<Vec4> {
    let mut v = circle(4);
    for i in 4..n {
        let (dx, dy) = ([0.0, 0.01, 0.01, 0.0][i % 4], [0.0, 0.0, 0.01, 0.01][i % 4]);
        v.push(Vec4::new(0.5 + dx, 0.5 + dy, 0.0, 1.0));
    }
    v
}

fn first_quad(clip: &[Vec4], prim: &PrimitiveState) -> Vec<Vec<usize>> {
    let p = run(
        PrimitiveMode::Quads,
        clip,
        &id_colors(clip.len()),
        None,
        prim,
    );
    ids(&p[..2])
}

const SPLIT_02: [[usize; 3]; 2] = [[0, 1, 2], [0, 2, 3]];
const SPLIT_13: [[usize; 3]; 2] = [[0, 1, 3], [1, 2, 3]];

#[test]
fn a_clipped_vertex_in_the_same_4096_segment_switches_to_the_pipeline_split() {
    // Measured with OSMesa: a vertex outside the view at index 4093 (quad 1023) gives quad 0
    // the 1–3 split; at index 4097 (quad 1024, next segment) it keeps the 0–2 split.
    let prim = PrimitiveState::default();
    let mut v = quads(4100);
    assert_eq!(first_quad(&v, &prim), SPLIT_02);
    v[4093].x = 2.0;
    assert_eq!(first_quad(&v, &prim), SPLIT_13);
    v[4093].x = 0.5;
    v[4097].x = 2.0;
    assert_eq!(first_quad(&v, &prim), SPLIT_02);
    // The clipped quad itself is decomposed 1–3 (here: 4096, 4097, 4099 and 4097, 4098, 4099).
    let p = run(PrimitiveMode::Quads, &v, &id_colors(v.len()), None, &prim);
    assert!(p.len() >= 2048);
}

#[test]
fn non_fill_polygon_modes_use_the_pipeline_split() {
    let v = quads(4);
    // Only a mode actually in use counts: with FRONT culled, the front LINE mode is replaced
    // by the back FILL mode and the quad stays on the fast path.
    let culled = PrimitiveState {
        polygon_mode: [PolygonMode::Line, PolygonMode::Fill],
        cull: Some(glimmer_state::Face::Front),
        ..PrimitiveState::default()
    };
    // circle(4) is counter-clockwise → front → culled; reverse it to see the triangles.
    let rev: Vec<Vec4> = v.iter().rev().copied().collect();
    let p = run(PrimitiveMode::Quads, &rev, &id_colors(4), None, &culled);
    assert_eq!(ids(&p), vec![vec![0, 1, 2], vec![0, 2, 3]]);
    let line = PrimitiveState {
        polygon_mode: [PolygonMode::Fill, PolygonMode::Line],
        ..PrimitiveState::default()
    };
    let p = run(PrimitiveMode::Quads, &v, &id_colors(4), None, &line);
    assert_eq!(ids(&p), vec![vec![0, 1, 3], vec![1, 2, 3]]);
}

#[test]
fn a_vertex_left_over_after_the_last_quad_does_not_switch_the_split() {
    // Measured with OSMesa (immediate mode, 2 quads of a random scene): a 9th GL_QUADS vertex,
    // or a 9th GL_QUAD_STRIP vertex, outside the view leaves the quads on the 0–2 split / the
    // fast path's strip order: Mesa trims the draw to whole primitives before it looks at the
    // vertices. An outside vertex that belongs to a quad does switch it.
    let prim = PrimitiveState::default();
    let mut v = quads(9);
    v[8].x = 2.0;
    assert_eq!(first_quad(&v, &prim), SPLIT_02);
    v[8].x = 0.5;
    v[7].x = 2.0;
    assert_eq!(first_quad(&v, &prim), SPLIT_13);
    // QUAD_STRIP: quad 0 of the fast path is (0, 1, 3), (2, 0, 3); of the pipeline (0, 1, 2),
    // (1, 3, 2) as `assemble` emits it. A 7th, odd vertex outside: still the fast path.
    let strip = |v: &[Vec4]| ids(&run(PrimitiveMode::QuadStrip, v, &id_colors(v.len()), None, &prim)[..2]);
    let mut s = quads(7);
    let fast = strip(&s);
    s[6].x = 2.0;
    assert_eq!(strip(&s), fast);
    s[6].x = 0.5;
    s[5].x = 2.0;
    assert_ne!(strip(&s), fast);
}
