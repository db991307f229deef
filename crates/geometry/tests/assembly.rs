//! Each glBegin mode's decomposition (Mesa llvmpipe order) and its provoking vertex (Table 2.12).

mod common;
use common::*;
use glimmer_geometry::{Assembled, PrimitiveState, assemble};
use glimmer_state::PrimitiveMode::{self, *};

fn smooth() -> PrimitiveState {
    PrimitiveState::default()
}
fn flat() -> PrimitiveState {
    PrimitiveState {
        flat: true,
        ..PrimitiveState::default()
    }
}

/// (vertex ids by position, colour ids) with flat shading, for `n` vertices.
fn flat_run(mode: PrimitiveMode, n: usize, indexed: bool) -> (Vec<Vec<usize>>, Vec<Vec<usize>>) {
    let clip = circle(n);
    let idx: Vec<u32> = (0..n as u32).collect();
    let prims = run(
        mode,
        &clip,
        &id_colors(n),
        indexed.then_some(&idx[..]),
        &flat(),
    );
    (pos_ids(&prims, &clip), ids(&prims))
}

/// Every vertex of primitive k carries the colour of vertex `provoking[k]` (0-based).
fn assert_provoking(colors: &[Vec<usize>], provoking: &[usize]) {
    assert_eq!(colors.len(), provoking.len());
    for (c, &p) in colors.iter().zip(provoking) {
        assert!(c.iter().all(|&x| x == p), "colours {c:?}, expected all {p}");
    }
}

#[test]
fn points_each_vertex_once() {
    let (v, c) = flat_run(Points, 3, false);
    assert_eq!(v, vec![vec![0], vec![1], vec![2]]);
    assert_provoking(&c, &[0, 1, 2]);
}

#[test]
fn lines_pairs_and_trailing_vertex_ignored() {
    let (v, c) = flat_run(Lines, 5, false);
    assert_eq!(v, vec![vec![0, 1], vec![2, 3]]);
    // Table 2.12: independent line i (1-based) provokes with vertex 2i → 0-based 1, 3.
    assert_provoking(&c, &[1, 3]);
}

#[test]
fn line_strip_segments() {
    let (v, c) = flat_run(LineStrip, 4, false);
    assert_eq!(v, vec![vec![0, 1], vec![1, 2], vec![2, 3]]);
    // Segment i provokes with vertex i+1 (1-based) → 0-based i+1.
    assert_provoking(&c, &[1, 2, 3]);
}

#[test]
fn line_loop_closes_with_first_vertex_provoking() {
    let (v, c) = flat_run(LineLoop, 4, false);
    assert_eq!(v, vec![vec![0, 1], vec![1, 2], vec![2, 3], vec![3, 0]]);
    // The closing segment provokes with vertex 1 (1-based) → 0.
    assert_provoking(&c, &[1, 2, 3, 0]);
    assert!(flat_run(LineLoop, 1, false).0.is_empty());
}

#[test]
fn triangles_independent() {
    let (v, c) = flat_run(Triangles, 7, false);
    assert_eq!(v, vec![vec![0, 1, 2], vec![3, 4, 5]]);
    // Triangle i provokes with 3i (1-based) → 2, 5.
    assert_provoking(&c, &[2, 5]);
}

#[test]
fn triangle_strip_odd_triangles_swap_first_two() {
    let (v, c) = flat_run(TriangleStrip, 5, false);
    assert_eq!(v, vec![vec![0, 1, 2], vec![2, 1, 3], vec![2, 3, 4]]);
    // Strip triangle i provokes with i+2 (1-based) → 0-based i+2.
    assert_provoking(&c, &[2, 3, 4]);
}

#[test]
fn triangle_fan_around_first_vertex() {
    let (v, c) = flat_run(TriangleFan, 5, false);
    assert_eq!(v, vec![vec![0, 1, 2], vec![0, 2, 3], vec![0, 3, 4]]);
    assert_provoking(&c, &[2, 3, 4]);
}

#[test]
fn quads_split_along_second_fourth_diagonal() {
    // Mesa draw_decompose / lp_setup_draw_elements: (0,1,3), (1,2,3); 9th vertex ignored.
    for indexed in [false, true] {
        let (v, c) = flat_run(Quads, 9, indexed);
        assert_eq!(
            v,
            vec![vec![0, 1, 3], vec![1, 2, 3], vec![4, 5, 7], vec![5, 6, 7]]
        );
        // Quad i provokes with 4i (1-based) → 3, 7, in both halves.
        assert_provoking(&c, &[3, 3, 7, 7]);
    }
}

#[test]
fn smooth_indexed_quads_keep_the_second_fourth_diagonal() {
    let clip = circle(8);
    let idx: Vec<u32> = (0..8).collect();
    let prims = run(Quads, &clip, &id_colors(8), Some(&idx), &smooth());
    assert_eq!(
        ids(&prims),
        vec![vec![0, 1, 3], vec![1, 2, 3], vec![4, 5, 7], vec![5, 6, 7]]
    );
}

#[test]
fn smooth_non_indexed_quads_split_along_first_third_diagonal() {
    // Mesa lp_setup_draw_arrays: smooth quads are tried as rectangles, (0,1,2), (0,2,3).
    // Measured with OSMesa on a dart-shaped quad (see the report).
    let clip = circle(8);
    let prims = run(Quads, &clip, &id_colors(8), None, &smooth());
    assert_eq!(
        ids(&prims),
        vec![vec![0, 1, 2], vec![0, 2, 3], vec![4, 5, 6], vec![4, 6, 7]]
    );
}

#[test]
fn quad_strip_split_along_2k_2k3_diagonal() {
    // Through Mesa's rasterizer front end (nothing clipped): (2k, 2k+1, 2k+3), (2k+2, 2k, 2k+3).
    let (v, c) = flat_run(QuadStrip, 7, false);
    assert_eq!(
        v,
        vec![vec![0, 1, 3], vec![2, 0, 3], vec![2, 3, 5], vec![4, 2, 5]]
    );
    // Quad-strip quad i provokes with 2i+2 (1-based) → 3, 5.
    assert_provoking(&c, &[3, 3, 5, 5]);
    assert!(flat_run(QuadStrip, 3, false).0.is_empty());
}

#[test]
fn quad_strip_through_the_pipeline_emits_the_halves_the_other_way() {
    // With a vertex outside the view (here far beyond x = w, so its quad is just clipped
    // away), Mesa's draw pipeline decomposes: (2k+2, 2k, 2k+3), (2k, 2k+1, 2k+3).
    let mut clip = circle(8);
    clip.push(glam::Vec4::new(9.0, 0.0, 0.0, 1.0));
    clip.push(glam::Vec4::new(9.0, 0.1, 0.0, 1.0));
    let prims = run(QuadStrip, &clip, &id_colors(10), None, &flat());
    let v = pos_ids(&prims[..4], &clip);
    assert_eq!(
        &v[..4],
        &[vec![2, 0, 3], vec![0, 1, 3], vec![4, 2, 5], vec![2, 3, 5]]
    );
    let mut order = Vec::new();
    assemble(QuadStrip, 4, |p| order.push(p));
    assert_eq!(
        order[0],
        Assembled::Triangle {
            v: [2, 0, 3],
            edges: 0b101
        }
    );
}

#[test]
fn polygon_fan_with_first_vertex_last() {
    let (v, c) = flat_run(Polygon, 5, false);
    assert_eq!(v, vec![vec![1, 2, 0], vec![2, 3, 0], vec![3, 4, 0]]);
    // A polygon provokes with its vertex 1 (1-based) → 0.
    assert_provoking(&c, &[0, 0, 0]);
    assert!(flat_run(Polygon, 2, false).0.is_empty());
}

#[test]
fn flat_sets_the_fragment_flag_only_when_flat() {
    let clip = circle(3);
    let f = run(Triangles, &clip, &id_colors(3), None, &flat());
    let s = run(Triangles, &clip, &id_colors(3), None, &smooth());
    assert!(matches!(f[0], Prim::Tri { flat: true, .. }));
    assert!(matches!(s[0], Prim::Tri { flat: false, .. }));
    // Smooth: each vertex keeps its own colour.
    assert_eq!(ids(&s), vec![vec![0, 1, 2]]);
}

#[test]
fn indices_select_vertices_and_bad_indices_skip_the_primitive() {
    let clip = circle(4);
    let prims = run(
        Triangles,
        &clip,
        &id_colors(4),
        Some(&[3, 1, 0, 0, 9, 1]),
        &smooth(),
    );
    assert_eq!(ids(&prims), vec![vec![3, 1, 0]]);
}
