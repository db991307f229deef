//! End-to-end comparisons with Mesa llvmpipe: geometry + raster against reference images made
//! by tests/mesa/gen_reference.c (OSMesa, Mesa 22.3.6). Vertices are in clip coordinates with
//! identity matrices on both sides. These also depend on the raster crate being right, so a
//! failure here is a cue to look at both.

use glam::Vec4;
use glimmer_geometry::{PrimitiveState, Viewport, draw};
use glimmer_raster::{FragmentState, Framebuffer, Scene};
use glimmer_state::{PolygonMode, PrimitiveMode, VertexColors};

const QUAD: [[f32; 4]; 4] = [
    [-0.9, -0.8, 0.0, 1.0],
    [0.85, -0.9, 0.0, 1.0],
    [0.9, 0.9, 0.0, 1.0],
    [-0.8, 0.85, 0.0, 1.0],
];
const COL: [[f32; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
];
const NEAR_TRI: [[f32; 4]; 3] = [
    [-0.5, -0.7, -2.0, 1.0],
    [1.6, -1.2, 1.0, 2.0],
    [0.1, 1.5, 0.5, 1.8],
];
const SIDE_QUAD: [[f32; 4]; 4] = [
    [-0.9, -0.8, 0.0, 1.0],
    [1.4, -0.9, 0.0, 1.0],
    [0.9, 0.9, 0.0, 1.0],
    [-0.8, 0.85, 0.0, 1.0],
];
const STRIP: [[f32; 4]; 8] = [
    [-0.9, -0.9, 0.0, 1.0],
    [-0.9, 0.9, 0.0, 1.0],
    [-0.3, -0.8, 0.0, 1.0],
    [-0.35, 0.85, 0.0, 1.0],
    [0.3, -0.9, 0.0, 1.0],
    [0.25, 0.9, 0.0, 1.0],
    [0.9, -0.85, 0.0, 1.0],
    [0.95, 0.8, 0.0, 1.0],
];
const SCOL: [[f32; 3]; 8] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.5, 0.5, 0.5],
    [1.0, 1.0, 1.0],
];

fn verts(p: &[[f32; 4]], c: &[[f32; 3]]) -> (Vec<Vec4>, Vec<VertexColors>) {
    let clip = p.iter().map(|v| Vec4::from_array(*v)).collect();
    let colors = c
        .iter()
        .map(|c| {
            VertexColors::both(
                Vec4::new(c[0], c[1], c[2], 1.0),
                Vec4::new(0.0, 0.0, 0.0, 1.0),
            )
        })
        .collect();
    (clip, colors)
}

fn render(
    mode: PrimitiveMode,
    p: &[[f32; 4]],
    c: &[[f32; 3]],
    indices: Option<&[u32]>,
    prim: PrimitiveState,
) -> Framebuffer {
    let (clip, colors) = verts(p, c);
    let mut scene = Scene::new();
    draw(
        mode,
        &clip,
        &colors,
        None,
        indices,
        &prim,
        &Viewport::new(64, 64),
        &FragmentState::default(),
        &mut scene,
    );
    let mut fb = Framebuffer::new(64, 64, 24).expect("framebuffer");
    scene.render_with_threads(&mut fb, 1);
    fb
}

/// Pixels (of 4096) that differ from Mesa by more than 1 in some channel.
fn mismatches(name: &str, fb: &Framebuffer) -> usize {
    let path = format!("{}/tests/mesa/{name}.rgba", env!("CARGO_MANIFEST_DIR"));
    let want = std::fs::read(&path).expect("reference image");
    let mut bad = 0;
    let mut inexact = 0;
    for (i, px) in fb.color().iter().enumerate() {
        let w = &want[i * 4..i * 4 + 4];
        inexact += usize::from(px[..] != w[..]);
        if px.iter().zip(w).any(|(a, b)| a.abs_diff(*b) > 1) {
            if bad < 5 {
                eprintln!(
                    "{name}: pixel ({}, {}) ours {:?} mesa {:?}",
                    i % 64,
                    i / 64,
                    px,
                    w
                );
            }
            bad += 1;
        }
    }
    eprintln!("{name}: {inexact} pixels not bit-exact, {bad} off by more than 1");
    bad
}

fn smooth() -> PrimitiveState {
    PrimitiveState::default()
}
fn flat() -> PrimitiveState {
    PrimitiveState {
        flat: true,
        ..PrimitiveState::default()
    }
}

#[test]
fn smooth_quad_non_indexed_matches_mesa() {
    let fb = render(PrimitiveMode::Quads, &QUAD, &COL, None, smooth());
    assert_eq!(mismatches("quad_smooth_arrays", &fb), 0);
}

#[test]
fn smooth_quad_display_list_matches_mesa_when_indexed() {
    let fb = render(
        PrimitiveMode::Quads,
        &QUAD,
        &COL,
        Some(&[0, 1, 2, 3]),
        smooth(),
    );
    assert_eq!(mismatches("quad_smooth_indexed", &fb), 0);
    // And the two Mesa paths really differ: the non-indexed split is visibly different.
    let other = render(PrimitiveMode::Quads, &QUAD, &COL, None, smooth());
    assert!(mismatches("quad_smooth_indexed", &other) > 100);
}

#[test]
fn near_clipped_triangle_matches_mesa() {
    let fb = render(
        PrimitiveMode::Triangles,
        &NEAR_TRI,
        &COL[..3],
        None,
        smooth(),
    );
    assert_eq!(mismatches("near_clipped_triangle", &fb), 0);
}

#[test]
fn near_clipped_triangle_in_line_mode_matches_mesa() {
    let prim = PrimitiveState {
        polygon_mode: [PolygonMode::Line; 2],
        ..smooth()
    };
    let fb = render(PrimitiveMode::Triangles, &NEAR_TRI, &COL[..3], None, prim);
    assert_eq!(mismatches("near_clipped_triangle_lines", &fb), 0);
}

#[test]
fn side_clipped_quad_matches_mesa() {
    let fb = render(PrimitiveMode::Quads, &SIDE_QUAD, &COL, None, smooth());
    assert_eq!(mismatches("side_clipped_quad", &fb), 0);
}

#[test]
fn flat_quad_strip_matches_mesa() {
    let fb = render(PrimitiveMode::QuadStrip, &STRIP, &SCOL, None, flat());
    assert_eq!(mismatches("quad_strip_flat", &fb), 0);
}

#[test]
fn flat_polygon_matches_mesa() {
    let fb = render(PrimitiveMode::Polygon, &QUAD, &COL, None, flat());
    assert_eq!(mismatches("polygon_flat", &fb), 0);
}

#[test]
fn smooth_triangle_strip_matches_mesa() {
    let fb = render(PrimitiveMode::TriangleStrip, &STRIP, &SCOL, None, smooth());
    assert_eq!(mismatches("triangle_strip_smooth", &fb), 0);
}

const TWO_SIDED: [[f32; 4]; 9] = [
    [-0.9, -0.9, 0.0, 1.0],
    [-0.1, -0.9, 0.0, 1.0],
    [-0.5, -0.1, 0.0, 1.0],
    [0.1, -0.9, -1.5, 1.0],
    [0.5, 0.2, 0.5, 1.0],
    [0.9, -0.9, 0.0, 1.0],
    [-0.9, 0.1, 0.0, 1.0],
    [-0.5, 0.5, 0.0, 1.0],
    [-0.1, 0.9, 0.0, 1.0],
];

/// Two-sided lighting with ambient-only materials gives front (1,0,0,1) and back (0,0,1,1).
fn two_sided(mode: PolygonMode) -> Framebuffer {
    let clip: Vec<Vec4> = TWO_SIDED.iter().map(|v| Vec4::from_array(*v)).collect();
    let c = VertexColors {
        front_primary: Vec4::new(1.0, 0.0, 0.0, 1.0),
        back_primary: Vec4::new(0.0, 0.0, 1.0, 1.0),
        front_secondary: Vec4::new(0.0, 0.0, 0.0, 1.0),
        back_secondary: Vec4::new(0.0, 0.0, 0.0, 1.0),
    };
    let colors = vec![c; clip.len()];
    let prim = PrimitiveState {
        polygon_mode: [mode; 2],
        two_sided: true,
        ..smooth()
    };
    // Lighting on: colour sum is on (the secondary is black here).
    let fragment = FragmentState {
        color_sum: true,
        ..FragmentState::default()
    };
    let mut scene = Scene::new();
    draw(
        PrimitiveMode::Triangles,
        &clip,
        &colors,
        None,
        None,
        &prim,
        &Viewport::new(64, 64),
        &fragment,
        &mut scene,
    );
    let mut fb = Framebuffer::new(64, 64, 24).expect("framebuffer");
    scene.render_with_threads(&mut fb, 1);
    fb
}

#[test]
fn two_sided_fill_matches_mesa() {
    assert_eq!(
        mismatches("two_sided_fill", &two_sided(PolygonMode::Fill)),
        0
    );
}

#[test]
fn two_sided_lines_with_a_zero_area_triangle_match_mesa() {
    assert_eq!(
        mismatches("two_sided_lines", &two_sided(PolygonMode::Line)),
        0
    );
}

const LINES: [[f32; 4]; 6] = [
    [-1.6, -0.5, 0.0, 1.0],
    [0.6, 0.3, 0.0, 1.0],
    [0.2, -0.8, -1.8, 1.0],
    [-0.3, 0.6, 0.4, 1.5],
    [0.5, -0.2, 0.3, 1.2],
    [0.9, 2.3, 0.1, 1.7],
];
const POINTS: [[f32; 4]; 6] = [
    [-0.98, 0.0, 0.0, 1.0],
    [-1.01, 0.5, 0.0, 1.0],
    [0.97, -0.97, 0.0, 1.0],
    [0.0, 0.99, 0.0, 1.0],
    [0.3, 0.3, 1.2, 1.0],
    [0.5, -0.5, 0.9, 1.0],
];

#[test]
fn clipped_lines_match_mesa() {
    let fb = render(PrimitiveMode::Lines, &LINES, &SCOL[..6], None, smooth());
    assert_eq!(mismatches("clipped_lines", &fb), 0);
    let wide = PrimitiveState {
        line_width: 3.0,
        ..smooth()
    };
    let fb = render(PrimitiveMode::Lines, &LINES, &SCOL[..6], None, wide);
    assert_eq!(mismatches("clipped_lines_wide", &fb), 0);
}

#[test]
fn points_near_the_edges_match_mesa() {
    let prim = PrimitiveState {
        point_size: 5.0,
        ..smooth()
    };
    let fb = render(PrimitiveMode::Points, &POINTS, &SCOL[..6], None, prim);
    assert_eq!(mismatches("points_near_edges", &fb), 0);
}

#[test]
fn flat_quad_non_indexed_matches_mesa() {
    let fb = render(PrimitiveMode::Quads, &QUAD, &COL, None, flat());
    assert_eq!(mismatches("quad_flat_arrays", &fb), 0);
}

/// Several draws into one framebuffer.
/// One draw call: mode, clip positions, colours, state.
type Draw<'a> = (
    PrimitiveMode,
    &'a [[f32; 4]],
    &'a [[f32; 3]],
    PrimitiveState,
);

fn render_many(draws: &[Draw]) -> Framebuffer {
    let mut scene = Scene::new();
    for (mode, p, c, prim) in draws {
        let (clip, colors) = verts(p, c);
        draw(
            *mode,
            &clip,
            &colors,
            None,
            None,
            prim,
            &Viewport::new(64, 64),
            &FragmentState::default(),
            &mut scene,
        );
    }
    let mut fb = Framebuffer::new(64, 64, 24).expect("framebuffer");
    scene.render_with_threads(&mut fb, 1);
    fb
}

#[test]
fn front_line_back_point_matches_mesa() {
    let prim = PrimitiveState {
        polygon_mode: [PolygonMode::Line, PolygonMode::Point],
        point_size: 3.0,
        ..smooth()
    };
    let fb = render_many(&[
        (PrimitiveMode::Quads, &SIDE_QUAD, &COL, prim),
        (PrimitiveMode::TriangleStrip, &STRIP, &SCOL, prim),
    ]);
    assert_eq!(mismatches("front_line_back_point", &fb), 0);
}

#[test]
fn culling_matches_mesa() {
    // The strip is clockwise, the quad counter-clockwise: only the quad survives.
    let back = PrimitiveState {
        cull: Some(glimmer_state::Face::Back),
        ..smooth()
    };
    let front_cw = PrimitiveState {
        cull: Some(glimmer_state::Face::Front),
        front_face: glimmer_state::FrontFace::Cw,
        ..smooth()
    };
    let fb = render_many(&[
        (PrimitiveMode::TriangleStrip, &STRIP, &SCOL, back),
        (PrimitiveMode::Quads, &QUAD, &COL, back),
        (PrimitiveMode::TriangleStrip, &STRIP, &SCOL, front_cw),
    ]);
    assert!(fb.color().iter().filter(|p| p[..3] != [0, 0, 0]).count() > 1000);
    assert_eq!(mismatches("cull_back", &fb), 0);
}

#[test]
fn self_overlapping_quad_strip_blends_in_mesa_order() {
    let clip = [
        Vec4::new(0.0, 0.0, 0.0, 1.0),
        Vec4::new(0.9, 0.0, 0.0, 1.0),
        Vec4::new(0.0, 0.9, 0.0, 1.0),
        Vec4::new(-0.5, 0.5, 0.0, 1.0),
    ];
    let c = [
        [1.0, 0.0, 0.0, 0.5],
        [1.0, 0.0, 0.0, 0.5],
        [0.0, 0.0, 1.0, 0.5],
        [0.0, 1.0, 0.0, 0.5f32],
    ];
    let colors: Vec<VertexColors> = c
        .iter()
        .map(|c| VertexColors::both(Vec4::from_array(*c), Vec4::new(0.0, 0.0, 0.0, 1.0)))
        .collect();
    let fragment = FragmentState {
        blend: Some(glimmer_raster::Blend::func(
            glimmer_state::BlendFactor::SrcAlpha,
            glimmer_state::BlendFactor::OneMinusSrcAlpha,
        )),
        ..FragmentState::default()
    };
    let mut scene = Scene::new();
    draw(
        PrimitiveMode::QuadStrip,
        &clip,
        &colors,
        None,
        None,
        &smooth(),
        &Viewport::new(64, 64),
        &fragment,
        &mut scene,
    );
    let mut fb = Framebuffer::new(64, 64, 24).expect("framebuffer");
    scene.render_with_threads(&mut fb, 1);
    assert_eq!(mismatches("quad_strip_overlap_blend", &fb), 0);
}

#[test]
fn edge_flags_match_mesa() {
    let prim = PrimitiveState {
        polygon_mode: [PolygonMode::Line, PolygonMode::Point],
        point_size: 3.0,
        ..smooth()
    };
    let mut scene = Scene::new();
    let (clip, colors) = verts(&SIDE_QUAD, &COL);
    let flags = [true, false, true, true];
    draw(
        PrimitiveMode::Quads,
        &clip,
        &colors,
        Some(&flags),
        None,
        &prim,
        &Viewport::new(64, 64),
        &FragmentState::default(),
        &mut scene,
    );
    let poly: Vec<[f32; 4]> = STRIP.iter().step_by(2).copied().collect();
    let pcol: Vec<[f32; 3]> = SCOL.iter().step_by(2).copied().collect();
    let (clip, colors) = verts(&poly, &pcol);
    let flags = [true, true, false, true];
    draw(
        PrimitiveMode::Polygon,
        &clip,
        &colors,
        Some(&flags),
        None,
        &prim,
        &Viewport::new(64, 64),
        &FragmentState::default(),
        &mut scene,
    );
    let mut fb = Framebuffer::new(64, 64, 24).expect("framebuffer");
    scene.render_with_threads(&mut fb, 1);
    assert_eq!(mismatches("edge_flags", &fb), 0);
}
