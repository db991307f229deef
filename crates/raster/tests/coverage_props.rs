//! Properties of coverage: shared edges are drawn exactly once, nothing is written outside
//! a primitive's bounds, and everything stays inside the framebuffer.

use glam::Vec4;
use glimmer_raster::{FragmentState, Framebuffer, RasterVertex, Scene};
use glimmer_state::BlendFactor;
use proptest::prelude::*;

const W: u32 = 48;
const H: u32 = 40;

/// A vertex at GL window position (x, y) of the W×H framebuffer (y up; the expectations
/// below are in GL terms, like `Framebuffer::pixel`), converted to rasterizer orientation.
fn vert(x: f32, y: f32, c: f32) -> RasterVertex {
    RasterVertex::from_gl_window(Vec4::new(x, y, 0.5, 1.0), Vec4::new(c, 0.0, 0.0, 0.0), Vec4::ZERO, H)
}

/// Additive blending of 1/255 per triangle: the red channel counts how often a pixel was drawn.
fn counting_state() -> FragmentState {
    FragmentState { blend: Some(glimmer_raster::Blend::func(BlendFactor::One, BlendFactor::One)), ..Default::default() }
}

/// Twice the signed area of (a, b, p) in exact integer arithmetic on the 1/256 grid.
fn orient(a: (i64, i64), b: (i64, i64), p: (i64, i64)) -> i64 {
    (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
}

/// A coordinate on the 1/256-pixel grid (so llvmpipe's snapping is exact), in 1/256 units.
fn grid(lo: i64, hi: i64) -> impl Strategy<Value = i64> {
    (lo * 256)..=(hi * 256)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Two triangles on either side of a shared edge (p, q): every pixel is drawn at most once,
    /// and every pixel whose centre is strictly inside either triangle, or on the open shared
    /// edge between them, is drawn.
    #[test]
    fn shared_edge_pixels_drawn_exactly_once(
        px in grid(-4, W as i64 + 4), py in grid(-4, H as i64 + 4),
        qx in grid(-4, W as i64 + 4), qy in grid(-4, H as i64 + 4),
        rx in grid(-4, W as i64 + 4), ry in grid(-4, H as i64 + 4),
        sx in grid(-4, W as i64 + 4), sy in grid(-4, H as i64 + 4),
        flip1: bool, flip2: bool,
    ) {
        let (mut p, mut q, r, mut s) = ((px, py), (qx, qy), (rx, ry), (sx, sy));
        prop_assume!(orient(p, q, r) != 0 && orient(p, q, s) != 0);
        // Make r lie left of p→q and s right of it (reflecting s through the midpoint of pq).
        if orient(p, q, r) < 0 {
            std::mem::swap(&mut p, &mut q);
        }
        if orient(p, q, s) > 0 {
            s = (p.0 + q.0 - s.0, p.1 + q.1 - s.1);
        }
        let f = |g: (i64, i64)| vert(g.0 as f32 / 256.0, g.1 as f32 / 256.0, 1.0 / 255.0);
        let mut fb = Framebuffer::new(W, H, 0).unwrap();
        let mut scene = Scene::new();
        let st = counting_state();
        let t1 = if flip1 { [f(p), f(r), f(q)] } else { [f(p), f(q), f(r)] };
        let t2 = if flip2 { [f(q), f(s), f(p)] } else { [f(q), f(p), f(s)] };
        scene.triangle(&st, t1);
        scene.triangle(&st, t2);
        scene.render(&mut fb);
        for y in 0..H {
            for x in 0..W {
                let n = fb.pixel(x, y)[0];
                prop_assert!(n <= 1, "pixel ({x},{y}) drawn {n} times");
                let c = (x as i64 * 256 + 128, y as i64 * 256 + 128);
                let in1 = orient(p, q, c) > 0 && orient(q, r, c) > 0 && orient(r, p, c) > 0;
                let in2 = orient(q, p, c) > 0 && orient(p, s, c) > 0 && orient(s, q, c) > 0;
                // On the shared edge, strictly between p and q, and not on the other edges.
                let on_shared = orient(p, q, c) == 0
                    && orient(q, r, c) > 0 && orient(r, p, c) > 0
                    && orient(p, s, c) > 0 && orient(s, q, c) > 0;
                if in1 || in2 || on_shared {
                    prop_assert_eq!(n, 1, "pixel ({},{}) inside the pair but not drawn", x, y);
                }
            }
        }
    }

    /// Random triangles, lines and points, partly or wholly outside the framebuffer: drawn
    /// pixels lie within one pixel of the primitive's bounding box, and nothing panics.
    #[test]
    fn nothing_drawn_outside_the_primitive(
        pts in prop::collection::vec((-60.0f32..110.0, -60.0f32..100.0), 3),
        kind in 0u8..3, size in 0.5f32..6.0,
    ) {
        let mut fb = Framebuffer::new(W, H, 24).unwrap();
        let mut scene = Scene::new();
        let st = FragmentState::default();
        let v: Vec<RasterVertex> = pts.iter().map(|&(x, y)| vert(x, y, 1.0)).collect();
        let (mut x0, mut y0, mut x1, mut y1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
        let used = match kind { 0 => 3, 1 => 2, _ => 1 };
        for q in &v[..used] {
            let p = q.gl_window_position(H);
            x0 = x0.min(p.x); x1 = x1.max(p.x);
            y0 = y0.min(p.y); y1 = y1.max(p.y);
        }
        let pad = match kind { 0 => 0.0, _ => size / 2.0 + 1.0 };
        match kind {
            0 => scene.triangle(&st, [v[0], v[1], v[2]]),
            1 => scene.line(&st, [v[0], v[1]], size),
            _ => scene.point(&st, v[0], size),
        }
        scene.render(&mut fb);
        for y in 0..H {
            for x in 0..W {
                if fb.pixel(x, y) != [0; 4] {
                    let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                    prop_assert!(
                        cx >= x0 - pad - 1.0 && cx <= x1 + pad + 1.0 && cy >= y0 - pad - 1.0 && cy <= y1 + pad + 1.0,
                        "pixel ({x},{y}) outside the primitive's bounds"
                    );
                }
            }
        }
    }
}
