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
