//! A recording sink and vertex helpers shared by the tests.
#![allow(dead_code)]

use glam::Vec4;
use glimmer_geometry::{DrawSink, PrimitiveSink, PrimitiveState, Viewport, draw};
use glimmer_raster::{FragmentState, RasterVertex};
use glimmer_state::{PrimitiveMode, VertexColors};

#[derive(Clone, Debug, PartialEq)]
pub enum Prim {
    Tri {
        flat: bool,
        v: [RasterVertex; 3],
    },
    Line {
        flat: bool,
        v: [RasterVertex; 2],
        width: f32,
    },
    Point {
        flat: bool,
        v: RasterVertex,
        size: f32,
    },
}

#[derive(Default, Debug)]
pub struct Recorder {
    pub prims: Vec<Prim>,
}

/// One draw's primitives, recorded with its state's flat flag.
pub struct RecorderDraw<'a> {
    rec: &'a mut Recorder,
    flat: bool,
}

impl PrimitiveSink for Recorder {
    type Draw<'s> = RecorderDraw<'s>;
    fn begin_draw(&mut self, state: &FragmentState) -> RecorderDraw<'_> {
        RecorderDraw { rec: self, flat: state.flat }
    }
}

impl DrawSink for RecorderDraw<'_> {
    fn triangle(&mut self, v: [RasterVertex; 3]) {
        self.rec.prims.push(Prim::Tri { flat: self.flat, v });
    }
    fn line(&mut self, v: [RasterVertex; 2], width: f32) {
        self.rec.prims.push(Prim::Line { flat: self.flat, v, width });
    }
    fn point(&mut self, v: RasterVertex, size: f32) {
        self.rec.prims.push(Prim::Point { flat: self.flat, v, size });
    }
}

/// Colours that name their vertex: front primary = i, front secondary = 200 + i,
/// back primary = 100 + i, back secondary = 300 + i (in the red channel).
pub fn id_colors(n: usize) -> Vec<VertexColors> {
    (0..n)
        .map(|i| {
            let c = |base: f32| Vec4::new(base + i as f32, 0.0, 0.0, 1.0);
            VertexColors {
                front_primary: c(0.0),
                front_secondary: c(200.0),
                back_primary: c(100.0),
                back_secondary: c(300.0),
            }
        })
        .collect()
}

/// The vertex a raster vertex's colour names (front or back).
pub fn id(v: &RasterVertex) -> usize {
    (v.primary.x.round() as usize) % 100
}

/// Was the back colour chosen?
pub fn is_back(v: &RasterVertex) -> bool {
    v.primary.x >= 100.0
}

/// n distinct points on a circle inside the view volume: any three are a proper triangle.
pub fn circle(n: usize) -> Vec<Vec4> {
    (0..n)
        .map(|i| {
            let a = 0.3 + i as f32 * 5.9 / n as f32;
            Vec4::new(0.8 * a.cos(), 0.8 * a.sin(), 0.0, 1.0)
        })
        .collect()
}

pub fn viewport() -> Viewport {
    Viewport::new(100, 100)
}

pub fn run(
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
) -> Vec<Prim> {
    run_in(100, mode, clip, colors, indices, prim)
}

/// [`run`] in a `size`×`size` viewport.
pub fn run_in(
    size: i32,
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
) -> Vec<Prim> {
    let mut rec = Recorder::default();
    draw(
        mode,
        clip,
        colors,
        None,
        indices,
        prim,
        &Viewport::new(size, size),
        &FragmentState::default(),
        &mut rec,
    );
    rec.prims
}

/// The vertex ids of each primitive, in emitted order.
pub fn ids(prims: &[Prim]) -> Vec<Vec<usize>> {
    prims
        .iter()
        .map(|p| match p {
            Prim::Tri { v, .. } => v.iter().map(id).collect(),
            Prim::Line { v, .. } => v.iter().map(id).collect(),
            Prim::Point { v, .. } => vec![id(v)],
        })
        .collect()
}

/// Window position (rasterizer orientation, y down) of a vertex of the draw at clip position
/// `p` in the test viewport.
pub fn window(p: Vec4) -> Vec4 {
    viewport().vertex_to_window(p)
}

/// A window position in rasterizer orientation as GL window coordinates (y up) of the test
/// viewport's 100-row framebuffer: y_gl = 100 − y_rast (exact for the values tested).
pub fn gl(p: Vec4) -> Vec4 {
    Vec4::new(p.x, viewport().framebuffer_height as f32 - p.y, p.z, p.w)
}

/// The vertex ids of each primitive found by window position (works under flat shading).
pub fn pos_ids(prims: &[Prim], clip: &[Vec4]) -> Vec<Vec<usize>> {
    let find = |v: &RasterVertex| {
        clip.iter()
            .position(|&c| window(c) == v.position)
            .expect("vertex not from the input")
    };
    prims
        .iter()
        .map(|p| match p {
            Prim::Tri { v, .. } => v.iter().map(find).collect(),
            Prim::Line { v, .. } => v.iter().map(find).collect(),
            Prim::Point { v, .. } => vec![find(v)],
        })
        .collect()
}
