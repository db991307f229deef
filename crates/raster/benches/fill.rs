//! Fill rate: large triangles and many small triangles, smooth-shaded, with and without
//! depth test and blending. Throughput is reported in filled pixels per second.

use divan::counter::ItemsCount;
use divan::{Bencher, black_box};
use glam::Vec4;
use glimmer_raster::{FragmentState, Framebuffer, RasterVertex, Scene};
use glimmer_state::{BlendFactor, DepthFunc};

fn main() {
    divan::main();
}

const W: u32 = 1024;
const H: u32 = 768;

/// A vertex at GL window position (x, y) of the W×H framebuffer.
fn vert(x: f32, y: f32, z: f32, c: [f32; 4]) -> RasterVertex {
    RasterVertex::from_gl_window(Vec4::new(x, y, z, 1.0), Vec4::from_array(c), Vec4::ZERO, H)
}

fn state(kind: &str) -> FragmentState {
    match kind {
        "depth" => FragmentState { depth_test: true, depth_func: DepthFunc::Lequal, ..Default::default() },
        "blend" => FragmentState { blend: Some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)), ..Default::default() },
        _ => FragmentState::default(),
    }
}

/// Two triangles covering the whole framebuffer, `layers` times.
fn large(scene: &mut Scene, st: &FragmentState, layers: usize) -> usize {
    let (w, h) = (W as f32, H as f32);
    for i in 0..layers {
        let z = 0.9 - i as f32 * 0.01;
        let a = vert(0.0, 0.0, z, [1.0, 0.0, 0.0, 0.5]);
        let b = vert(w, 0.0, z, [0.0, 1.0, 0.0, 0.5]);
        let c = vert(w, h, z, [0.0, 0.0, 1.0, 0.5]);
        let d = vert(0.0, h, z, [1.0, 1.0, 1.0, 0.5]);
        scene.triangle(st, [a, b, c]);
        scene.triangle(st, [a, c, d]);
    }
    layers * (W * H) as usize
}

/// A grid of small right triangles with legs of `leg` pixels, covering the framebuffer.
/// With `chunked`, the scene is rendered into it whenever [`Scene::wants_render`].
fn small(scene: &mut Scene, st: &FragmentState, leg: f32, mut chunked: Option<&mut Framebuffer>) -> usize {
    let mut n = 0;
    let mut y = 0.0;
    while y + leg <= H as f32 {
        let mut x = 0.0;
        while x + leg <= W as f32 {
            let c = [x / W as f32, y / H as f32, 0.5, 0.7];
            let (a, b, cc, d) = (vert(x, y, 0.5, c), vert(x + leg, y, 0.5, c), vert(x + leg, y + leg, 0.5, c), vert(x, y + leg, 0.5, c));
            scene.triangle(st, [a, b, cc]);
            scene.triangle(st, [a, cc, d]);
            if let Some(fb) = chunked.as_deref_mut()
                && scene.wants_render()
            {
                scene.render(fb);
            }
            n += (leg * leg) as usize;
            x += leg;
        }
        y += leg;
    }
    n
}

#[divan::bench(args = ["plain", "depth", "blend"])]
fn large_triangles(bencher: Bencher, kind: &str) {
    let st = state(kind);
    let mut fb = Framebuffer::new(W, H, 24).unwrap();
    let mut scene = Scene::new();
    let pixels = large(&mut scene, &st, 4);
    scene = Scene::new();
    bencher.counter(ItemsCount::new(pixels)).bench_local(|| {
        large(&mut scene, &st, 4);
        scene.render(black_box(&mut fb));
    });
}

#[divan::bench(args = [2.0, 4.0, 8.0, 16.0])]
fn small_triangles(bencher: Bencher, leg: f32) {
    let st = state("depth");
    let mut fb = Framebuffer::new(W, H, 24).unwrap();
    let mut scene = Scene::new();
    let pixels = small(&mut scene, &st, leg, None);
    scene = Scene::new();
    bencher.counter(ItemsCount::new(pixels)).bench_local(|| {
        small(&mut scene, &st, leg, None);
        scene.render(black_box(&mut fb));
    });
}

/// As `small_triangles`, rendering every `Scene::RENDER_THRESHOLD` triangles (bounded memory).
#[divan::bench(args = [2.0, 4.0, 8.0, 16.0])]
fn small_triangles_chunked(bencher: Bencher, leg: f32) {
    let st = state("depth");
    let mut fb = Framebuffer::new(W, H, 24).unwrap();
    let mut scene = Scene::new();
    let pixels = small(&mut scene, &st, leg, None);
    scene = Scene::new();
    bencher.counter(ItemsCount::new(pixels)).bench_local(|| {
        small(&mut scene, &st, leg, Some(&mut fb));
        scene.render(black_box(&mut fb));
    });
}

/// The vertex-bound sphere scene's raster load: 36 patches of 2304 smooth, perspective,
/// colour-summed (zero secondary, as lighting without separate specular gives) triangles of
/// ~5 pixels in an 800×600 framebuffer, depth-tested; each patch draws a near layer, then a
/// far one over the same pixels that fails the depth test (a sphere's back half, no culling).
/// Rendered in chunks like the drop-in library does.
#[divan::bench]
fn sphere_like(bencher: Bencher) {
    const SW: u32 = 800;
    const SH: u32 = 600;
    let st = FragmentState { depth_test: true, depth_func: DepthFunc::Less, color_sum: true, ..Default::default() };
    let mut fb = Framebuffer::new(SW, SH, 24).unwrap();
    let v = |x: f32, y: f32, z: f32, w: f32| {
        let c = [x / SW as f32, y / SH as f32, 0.5 + 0.3 * w, 1.0];
        RasterVertex::from_gl_window(Vec4::new(x, y, z, w), Vec4::from_array(c), Vec4::ZERO, SH)
    };
    let mut scene = Scene::new();
    let leg = 3.2f32;
    bencher.counter(ItemsCount::new(36 * 2304usize)).bench_local(|| {
        for patch in 0..36 {
            // 6×6 patches of 24×24 cells (a quarter of the triangles per layer and cell).
            let (px, py) = (40.0 + (patch % 6) as f32 * 120.0, 20.0 + (patch / 6) as f32 * 95.0);
            for layer in 0..2 {
                let z = if layer == 0 { 0.3 } else { 0.6 };
                for j in 0..24 {
                    for i in 0..24 {
                        let (x, y) = (px + i as f32 * leg + 0.37 * (j as f32 * 0.61).sin(), py + j as f32 * leg);
                        let w = 0.5 + 0.01 * (i + j) as f32;
                        let (a, b, c, d) = (v(x, y, z, w), v(x + leg, y, z, w), v(x + leg, y + leg, z, w), v(x, y + leg, z, w));
                        scene.triangle(&st, [a, b, c]);
                        scene.triangle(&st, [a, c, d]);
                        if scene.wants_render() {
                            scene.render(&mut fb);
                        }
                    }
                }
            }
        }
        scene.render(black_box(&mut fb));
    });
}
