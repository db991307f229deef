//! Hand-computed rasterization results (no Mesa needed).

use glam::Vec4;
use glimmer_raster::{FragmentState, Framebuffer, RasterVertex, Scene, ScissorBox, color_to_unorm8, depth_to_unorm};
use glimmer_state::{BlendFactor, DepthFunc};

/// A vertex at GL window position (x, y) (y up; [`GlScene`] converts it to rasterizer
/// orientation when it is submitted).
fn vert(x: f32, y: f32, z: f32, w_clip: f32, c: [f32; 4]) -> RasterVertex {
    RasterVertex { position: Vec4::new(x, y, z, 1.0 / w_clip), primary: Vec4::from_array(c), secondary: Vec4::ZERO }
}

/// A [`Scene`] fed with vertices in GL window coordinates of a framebuffer `height` rows
/// high: the hand-computed expectations below are in GL terms (`Framebuffer::pixel` rows
/// count up from the bottom), the conversion happens here.
struct GlScene {
    scene: Scene,
    height: u32,
}

impl GlScene {
    fn new(height: u32) -> Self {
        GlScene { scene: Scene::new(), height }
    }
    fn gl(&self, v: RasterVertex) -> RasterVertex {
        RasterVertex::from_gl_window(v.position, v.primary, v.secondary, self.height)
    }
    fn triangle(&mut self, st: &FragmentState, v: [RasterVertex; 3]) {
        let v = v.map(|q| self.gl(q));
        self.scene.triangle(st, v);
    }
    fn line(&mut self, st: &FragmentState, v: [RasterVertex; 2], width: f32) {
        let v = v.map(|q| self.gl(q));
        self.scene.line(st, v, width);
    }
    fn point(&mut self, st: &FragmentState, v: RasterVertex, size: f32) {
        let v = self.gl(v);
        self.scene.point(st, v, size);
    }
    fn clear(&mut self, color: Option<[f32; 4]>, depth: Option<f64>, mask: [bool; 4], scissor: Option<ScissorBox>) {
        self.scene.clear(color, depth, mask, scissor);
    }
    fn is_empty(&self) -> bool {
        self.scene.is_empty()
    }
    fn render(&mut self, fb: &mut Framebuffer) {
        assert_eq!(fb.height(), self.height);
        self.scene.render(fb);
    }
    fn render_with_threads(&mut self, fb: &mut Framebuffer, threads: usize) {
        assert_eq!(fb.height(), self.height);
        self.scene.render_with_threads(fb, threads);
    }
}

#[test]
fn gl_window_conversion() {
    // y_rast = H − y_gl: in an 8-row framebuffer GL y = 1.5 (centre of the second row from the
    // bottom) is rasterizer y = 6.5 (centre of the second row from the top); x, z, w stay.
    let c = Vec4::new(0.2, 0.4, 0.6, 0.8);
    let v = RasterVertex::from_gl_window(Vec4::new(2.5, 1.5, 0.25, 0.5), c, Vec4::ZERO, 8);
    assert_eq!(v.position, Vec4::new(2.5, 6.5, 0.25, 0.5));
    assert_eq!((v.primary, v.secondary), (c, Vec4::ZERO));
    assert_eq!(v.gl_window_position(8), Vec4::new(2.5, 1.5, 0.25, 0.5));
    // A size-1 point at GL (2.5, 1.5) lights pixel (2, 1) counted from the bottom.
    let mut f = fb(4, 8);
    let mut s = Scene::new();
    s.point(&FragmentState::default(), v, 1.0);
    s.render(&mut f);
    // 0.2, 0.4, 0.6, 0.8 → round(c·255) = 51, 102, 153, 204.
    assert_eq!(f.pixel(2, 1), [51, 102, 153, 204]);
    assert_eq!(f.color().iter().filter(|p| **p != [0; 4]).count(), 1);
}

fn fb(w: u32, h: u32) -> Framebuffer {
    Framebuffer::new(w, h, 24).unwrap()
}

/// A full-framebuffer rectangle (two triangles) of one colour and depth.
fn quad(scene: &mut GlScene, st: &FragmentState, w: f32, h: f32, z: f32, c: [f32; 4]) {
    let (a, b, cc, d) = (vert(0.0, 0.0, z, 1.0, c), vert(w, 0.0, z, 1.0, c), vert(w, h, z, 1.0, c), vert(0.0, h, z, 1.0, c));
    scene.triangle(st, [a, b, cc]);
    scene.triangle(st, [a, cc, d]);
}

#[test]
fn unorm_conversions() {
    // round(x·255): 0.8 → 204, 0.2 → 51; 0.5 → 127.5, a tie that llvmpipe's f32 trick
    // (x·255/256 + 32768) rounds to even: 128.
    assert_eq!(color_to_unorm8(0.8), 204);
    assert_eq!(color_to_unorm8(0.2), 51);
    assert_eq!(color_to_unorm8(0.5), 128);
    assert_eq!(color_to_unorm8(1.0), 255);
    assert_eq!(color_to_unorm8(0.0), 0);
    assert_eq!(color_to_unorm8(-3.0), 0);
    assert_eq!(color_to_unorm8(7.0), 255);
    assert_eq!(color_to_unorm8(f32::NAN), 0);
    // 24-bit depth rounds z·(2^24 − 1) in f32, ties to even (Mesa probe): 0.5 → 8388607.5 → 8388608.
    assert_eq!(depth_to_unorm(0.5, 24), 8_388_608);
    assert_eq!(depth_to_unorm(1.0, 24), 0xff_ffff);
    // 16-bit rounds: 0.5·65535 = 32767.5 → tie to even 32768; 0.25·65535 = 16383.75 → 16384.
    assert_eq!(depth_to_unorm(0.5, 16), 32768);
    assert_eq!(depth_to_unorm(0.25, 16), 16384);
    assert_eq!(depth_to_unorm(1.0, 16), 0xffff);
    assert_eq!(depth_to_unorm(1.0, 32), u32::MAX);
    assert_eq!(depth_to_unorm(0.0, 32), 0);
}

#[test]
fn smooth_colour_at_pixel_centres() {
    // Red at (0,0), green at (8,0), blue at (0,8), all w = 1. At pixel centre (x, y) the
    // weights are green = x/8, blue = y/8, red = 1 − x/8 − y/8.
    let mut f = fb(8, 8);
    let mut s = GlScene::new(8);
    let st = FragmentState::default();
    s.triangle(
        &st,
        [vert(0.0, 0.0, 0.5, 1.0, [1.0, 0.0, 0.0, 1.0]), vert(8.0, 0.0, 0.5, 1.0, [0.0, 1.0, 0.0, 1.0]), vert(0.0, 8.0, 0.5, 1.0, [0.0, 0.0, 1.0, 1.0])],
    );
    s.render(&mut f);
    // Pixel (1,1), centre (1.5,1.5): r = 0.625 → 159.375 → 159; g = b = 0.1875 → 47.8125 → 48.
    assert_eq!(f.pixel(1, 1), [159, 48, 48, 255]);
    // Pixel (3,2), centre (3.5,2.5): r = 0.25 → 63.75 → 64; g = 0.4375 → 111.5625 → 112;
    // b = 0.3125 → 79.6875 → 80.
    assert_eq!(f.pixel(3, 2), [64, 112, 80, 255]);
    // Pixel (4,3): centre (4.5,3.5) lies on the hypotenuse x + y = 8, a right/top edge: not drawn.
    assert_eq!(f.pixel(4, 3), [0, 0, 0, 0]);
}

#[test]
fn perspective_correct_colour() {
    // Same triangle, clip w = 1, 2, 4 at red, green, blue. At pixel (3,2) the screen weights
    // are (0.25, 0.4375, 0.3125); perspective-correct colour = Σ bᵢcᵢ/wᵢ / Σ bᵢ/wᵢ with
    // Σ bᵢ/wᵢ = 0.25 + 0.21875 + 0.078125 = 0.546875:
    // r = 0.25/0.546875 = 0.457143 → 116.57 → 117; g = 0.21875/0.546875 = 0.4 → 102;
    // b = 0.078125/0.546875 = 0.142857 → 36.43 → 36.
    let mut f = fb(8, 8);
    let mut s = GlScene::new(8);
    s.triangle(
        &FragmentState::default(),
        [vert(0.0, 0.0, 0.5, 1.0, [1.0, 0.0, 0.0, 1.0]), vert(8.0, 0.0, 0.5, 2.0, [0.0, 1.0, 0.0, 1.0]), vert(0.0, 8.0, 0.5, 4.0, [0.0, 0.0, 1.0, 1.0])],
    );
    s.render(&mut f);
    assert_eq!(f.pixel(3, 2), [117, 102, 36, 255]);
}

#[test]
fn flat_shading_and_colour_sum() {
    let mut f = fb(8, 8);
    let mut s = GlScene::new(8);
    let st = FragmentState { flat: true, color_sum: true, ..Default::default() };
    let mut v = [vert(0.0, 0.0, 0.5, 1.0, [0.5; 4]), vert(8.0, 0.0, 0.5, 2.0, [0.5; 4]), vert(0.0, 8.0, 0.5, 4.0, [0.5; 4])];
    for q in &mut v {
        q.primary = Vec4::new(0.2, 0.4, 0.6, 0.8);
        q.secondary = Vec4::new(0.3, 0.7, 0.1, 0.9);
    }
    s.triangle(&st, v);
    s.render(&mut f);
    // rgb = primary + secondary = (0.5, 1.1 → 1, 0.7), alpha from primary (0.8):
    // 0.5 → 127.5 → 128 (tie to even), 255, 0.6f32 + 0.1f32 = 0.70000005 → 178.50001 → 179,
    // 0.8·255 = 204.
    assert_eq!(f.pixel(1, 1), [128, 255, 179, 204]);
    assert_eq!(f.pixel(5, 1), [128, 255, 179, 204]);
}

#[test]
fn depth_functions() {
    // Stored depth 0.5 (cleared); fragments at z = 0.25, 0.5 and 0.75 (three horizontal bands).
    let expected: [(DepthFunc, [bool; 3]); 8] = [
        (DepthFunc::Never, [false, false, false]),
        (DepthFunc::Less, [true, false, false]),
        (DepthFunc::Equal, [false, true, false]),
        (DepthFunc::Lequal, [true, true, false]),
        (DepthFunc::Greater, [false, false, true]),
        (DepthFunc::Notequal, [true, false, true]),
        (DepthFunc::Gequal, [false, true, true]),
        (DepthFunc::Always, [true, true, true]),
    ];
    for (func, pass) in expected {
        for write in [true, false] {
            let mut f = fb(4, 6);
            let mut s = GlScene::new(6);
            s.clear(Some([0.0; 4]), Some(0.5), [true; 4], None);
            let st = FragmentState { depth_test: true, depth_func: func, depth_write: write, ..Default::default() };
            for (band, z) in [0.25f32, 0.5, 0.75].into_iter().enumerate() {
                let y0 = band as f32 * 2.0;
                let c = [1.0; 4];
                let (a, b, cc, d) = (vert(0.0, y0, z, 1.0, c), vert(4.0, y0, z, 1.0, c), vert(4.0, y0 + 2.0, z, 1.0, c), vert(0.0, y0 + 2.0, z, 1.0, c));
                s.triangle(&st, [a, b, cc]);
                s.triangle(&st, [a, cc, d]);
            }
            s.render(&mut f);
            for band in 0..3 {
                let y = band as u32 * 2;
                let drawn = f.pixel(1, y) == [255; 4];
                assert_eq!(drawn, pass[band], "{func:?} band {band}");
                let stored = f.depth()[(y * 4 + 1) as usize];
                // z = 0.25 → round(4194303.75) = 4194304; 0.5 → round(8388607.5) = 8388608 (tie to
                // even); 0.75 → round(12582911.25) = 12582911 (Mesa probe).
                let zs = [4_194_304u32, 8_388_608, 12_582_911][band];
                let clear = 8_388_608; // round(0.5 · 16777215), tie to even
                let want = if pass[band] && write { zs } else { clear };
                assert_eq!(stored, want, "{func:?} write {write} band {band}");
            }
        }
    }
}

#[test]
fn depth_test_disabled_neither_tests_nor_writes() {
    let mut f = fb(4, 4);
    let mut s = GlScene::new(4);
    s.clear(None, Some(0.0), [true; 4], None);
    // Depth test off: drawn although z = 0.9 > 0, and depth stays 0 (GL: no depth writes).
    let st = FragmentState { depth_test: false, ..Default::default() };
    quad(&mut s, &st, 4.0, 4.0, 0.9, [1.0; 4]);
    s.render(&mut f);
    assert_eq!(f.pixel(2, 2), [255; 4]);
    assert!(f.depth().iter().all(|&d| d == 0));
}

#[test]
fn blend_factors_in_8_bit() {
    // dst = clear (0.2, 0.6, 1, 1) = (51, 153, 255, 255); src = (0.8, 0.4, 0.2, 0.5) =
    // (204, 102, 51, 128). Each product is round(a·b/255); the sum saturates.
    let cases: [((BlendFactor, BlendFactor), [u8; 4]); 5] = [
        // r: 204·128/255 = 102.4 → 102, + 51·127/255 = 25.4 → 25: 127
        // g: 102·128/255 = 51.2 → 51, + 153·127/255 = 76.2 → 76: 127
        // b: 51·128/255 = 25.6 → 26, + 255·127/255 = 127: 153
        // a: 128·128/255 = 64.25 → 64, + 127: 191
        ((BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha), [127, 127, 153, 191]),
        // saturating add: (255, 255, 255, 255)
        ((BlendFactor::One, BlendFactor::One), [255, 255, 255, 255]),
        // r: 204·51/255 = 40.8 → 41; g: 102·153/255 = 61.2 → 61; b: 51; a: 128
        ((BlendFactor::DstColor, BlendFactor::Zero), [41, 61, 51, 128]),
        // SRC_ALPHA_SATURATE: rgb factor min(As, 1 − Ad) = min(128, 0) = 0, alpha factor 1:
        // rgb = dst, a = 128 + 255 → 255
        ((BlendFactor::SrcAlphaSaturate, BlendFactor::One), [51, 153, 255, 255]),
        // ZERO, ONE_MINUS_SRC_COLOR: r: 51·(255−204)/255 = 10.2 → 10; g: 153·153/255 = 91.8 → 92;
        // b: 255·204/255 = 204; a: 255·127/255 = 127
        ((BlendFactor::Zero, BlendFactor::OneMinusSrcColor), [10, 92, 204, 127]),
    ];
    for ((sf, df), want) in cases {
        let mut f = fb(4, 4);
        let mut s = GlScene::new(4);
        s.clear(Some([0.2, 0.6, 1.0, 1.0]), None, [true; 4], None);
        let st = FragmentState { blend: Some(glimmer_raster::Blend::func(sf, df)), ..Default::default() };
        quad(&mut s, &st, 4.0, 4.0, 0.5, [0.8, 0.4, 0.2, 0.5]);
        s.render(&mut f);
        assert_eq!(f.pixel(1, 2), want, "{sf:?} {df:?}");
    }
}

#[test]
fn colour_mask_on_clear_and_draw() {
    let mut f = fb(4, 4);
    let mut s = GlScene::new(4);
    s.clear(Some([0.2, 0.6, 1.0, 1.0]), None, [true; 4], None);
    // Masked clear: only green and alpha change.
    s.clear(Some([1.0, 0.0, 0.0, 0.0]), None, [false, true, false, true], None);
    let st = FragmentState { color_mask: [true, false, false, false], ..Default::default() };
    quad(&mut s, &st, 4.0, 2.0, 0.5, [0.8, 0.4, 0.2, 0.5]);
    s.render(&mut f);
    assert_eq!(f.pixel(0, 3), [51, 0, 255, 0]); // after the masked clear
    assert_eq!(f.pixel(0, 0), [204, 0, 255, 0]); // red from the quad
}

#[test]
fn shared_diagonal_covers_square_once() {
    // Square with corners on pixel corners (2,2)–(6,6), split along a diagonal through
    // pixel centres? No: corners are integers, so the diagonal y = x passes through pixel
    // corners only... plus pixel centres (k+½, k+½). Each of the 16 pixels is drawn once.
    let mut f = fb(8, 8);
    let mut s = GlScene::new(8);
    let st = FragmentState { blend: Some(glimmer_raster::Blend::func(BlendFactor::One, BlendFactor::One)), ..Default::default() };
    let c = [1.0 / 255.0, 0.0, 0.0, 0.0];
    let (a, b, cc, d) = (vert(2.0, 2.0, 0.5, 1.0, c), vert(6.0, 2.0, 0.5, 1.0, c), vert(6.0, 6.0, 0.5, 1.0, c), vert(2.0, 6.0, 0.5, 1.0, c));
    s.triangle(&st, [a, b, cc]);
    s.triangle(&st, [cc, d, a]);
    s.render(&mut f);
    for y in 0..8 {
        for x in 0..8 {
            let inside = (2..6).contains(&x) && (2..6).contains(&y);
            assert_eq!(f.pixel(x, y)[0], inside as u8, "pixel ({x},{y})");
        }
    }
}

#[test]
fn point_sizes() {
    // Mesa's legacy points: size 1 at (4.0, 4.0) covers pixel (floor x, floor y) = (4,4);
    // size 2 at (4.0, 4.0) covers x, y in 3..=4; size 3 at (4.5, 4.5) covers 3..=5.
    for (size, (x, y), range) in [(1.0, (4.0, 4.0), 4..=4), (2.0, (4.0, 4.0), 3..=4), (3.0, (4.5, 4.5), 3..=5), (1.0, (4.9, 4.1), 4..=4)] {
        let mut f = fb(8, 8);
        let mut s = GlScene::new(8);
        s.point(&FragmentState::default(), vert(x, y, 0.5, 1.0, [1.0; 4]), size);
        s.render(&mut f);
        for py in 0..8 {
            for px in 0..8 {
                let want = range.contains(&px) && range.contains(&py);
                assert_eq!(f.pixel(px, py) == [255; 4], want, "size {size} at ({x},{y}) pixel ({px},{py})");
            }
        }
    }
}

#[test]
fn horizontal_line_diamond_exit() {
    // From (2.5, 3.5) to (6.5, 3.5): starts at the centre of pixel (2,3) (drawn) and ends at the
    // centre of (6,3), inside its diamond, so the last pixel is not drawn: x = 2..=5.
    let mut f = fb(8, 8);
    let mut s = GlScene::new(8);
    s.line(&FragmentState::default(), [vert(2.5, 3.5, 0.5, 1.0, [1.0; 4]), vert(6.5, 3.5, 0.5, 1.0, [1.0; 4])], 1.0);
    s.render(&mut f);
    for y in 0..8 {
        for x in 0..8 {
            assert_eq!(f.pixel(x, y) == [255; 4], y == 3 && (2..=5).contains(&x), "({x},{y})");
        }
    }
}

#[test]
fn bad_coordinates_are_dropped() {
    let mut f = fb(16, 16);
    let mut s = GlScene::new(16);
    let st = FragmentState::default();
    let c = [1.0; 4];
    for bad in [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e12] {
        s.triangle(&st, [vert(bad, 1.0, 0.5, 1.0, c), vert(8.0, 1.0, 0.5, 1.0, c), vert(1.0, 8.0, 0.5, 1.0, c)]);
        if !bad.is_finite() {
            s.triangle(&st, [vert(1.0, 1.0, bad, 1.0, c), vert(8.0, 1.0, 0.5, 1.0, c), vert(1.0, 8.0, 0.5, 1.0, c)]);
            // 1/w_clip itself non-finite.
            let mut v0 = vert(1.0, 1.0, 0.5, 1.0, c);
            v0.position.w = bad;
            s.triangle(&st, [v0, vert(8.0, 1.0, 0.5, 1.0, c), vert(1.0, 8.0, 0.5, 1.0, c)]);
        }
        s.line(&st, [vert(1.0, bad, 0.5, 1.0, c), vert(8.0, 1.0, 0.5, 1.0, c)], 1.0);
        s.point(&st, vert(bad, bad, 0.5, 1.0, c), 4.0);
    }
    // Degenerate: zero area, zero length; entirely outside the framebuffer.
    s.triangle(&st, [vert(1.0, 1.0, 0.5, 1.0, c), vert(5.0, 5.0, 0.5, 1.0, c), vert(9.0, 9.0, 0.5, 1.0, c)]);
    s.line(&st, [vert(3.0, 3.0, 0.5, 1.0, c), vert(3.0, 3.0, 0.5, 1.0, c)], 1.0);
    s.triangle(&st, [vert(-100.0, -100.0, 0.5, 1.0, c), vert(-50.0, -100.0, 0.5, 1.0, c), vert(-100.0, -50.0, 0.5, 1.0, c)]);
    s.render(&mut f);
    assert!(f.color().iter().all(|p| *p == [0; 4]), "nothing drawn");

    // Bad sizes do not panic: NaN → 1, infinite → llvmpipe's maximum 255 (covers everything).
    let mut s = GlScene::new(16);
    s.point(&st, vert(3.5, 3.5, 0.5, 1.0, c), f32::NAN);
    s.render(&mut f);
    assert_eq!(f.color().iter().filter(|p| **p == [255; 4]).count(), 1);
    s.point(&st, vert(3.5, 3.5, 0.5, 1.0, c), f32::INFINITY);
    s.line(&st, [vert(1.0, 1.0, 0.5, 1.0, c), vert(8.0, 9.0, 0.5, 1.0, c)], f32::NAN);
    s.render(&mut f);
    assert!(f.color().iter().all(|p| *p == [255; 4]));
}

#[test]
fn scene_reuse_and_is_empty() {
    let mut f = fb(4, 4);
    let mut s = GlScene::new(4);
    assert!(s.is_empty());
    s.clear(Some([1.0, 0.0, 0.0, 1.0]), None, [true; 4], None);
    assert!(!s.is_empty());
    s.render(&mut f);
    assert!(s.is_empty());
    assert_eq!(f.pixel(3, 3), [255, 0, 0, 255]);
    // A second render with nothing recorded changes nothing.
    s.render(&mut f);
    assert_eq!(f.pixel(3, 3), [255, 0, 0, 255]);
}

/// Xorshift32 from `seed` (non-zero): values in [0, 1].
fn xorshift(mut rng: u32) -> impl FnMut() -> f32 {
    move || {
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        rng as f32 / u32::MAX as f32
    }
}

/// Pseudo-random overlapping blended triangles over several tiles: the image must not depend
/// on the number of threads.
#[test]
fn thread_count_does_not_change_the_image() {
    let mut rnd = xorshift(7);
    let mut scene_data = Vec::new();
    for _ in 0..400 {
        let v: [RasterVertex; 3] = std::array::from_fn(|_| {
            vert(rnd() * 300.0 - 20.0, rnd() * 200.0 - 20.0, rnd(), 0.5 + rnd() * 3.0, [rnd(), rnd(), rnd(), rnd()])
        });
        scene_data.push(v);
    }
    let render = |threads: usize| {
        let mut f = Framebuffer::new(257, 190, 24).unwrap();
        let mut s = GlScene::new(190);
        s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
        for (i, v) in scene_data.iter().enumerate() {
            let st = FragmentState {
                depth_test: i % 3 == 0,
                blend: (i % 2 == 0).then_some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                ..Default::default()
            };
            s.triangle(&st, *v);
        }
        s.render_with_threads(&mut f, threads);
        f
    };
    let one = render(1);
    assert!(one.color().iter().filter(|p| **p != one.color()[0]).count() > 10_000, "the scene draws something");
    for t in [2, 4] {
        let other = render(t);
        assert!(one == other, "{t} threads differ from 1");
    }
}

/// Scenes submitted to a [`BandPipeline`] as successive chunks — drawn by the submitting
/// thread alone or helped by 1 to 3 raster threads, with and without a depth buffer, and
/// across a detach and a new attach — give the image of rendering each chunk in turn with
/// `Scene::render`, and come back empty for reuse.
#[test]
fn band_pipeline_draws_what_render_draws_chunk_after_chunk() {
    use glimmer_raster::BandPipeline;
    use std::sync::Arc;
    let mut rnd = xorshift(0x1234_5678);
    let tris: Vec<[RasterVertex; 3]> = (0..900)
        .map(|_| {
            let (cx, cy, size) = (rnd() * 300.0 - 20.0, rnd() * 400.0 - 20.0, 2.0 + rnd() * 60.0);
            std::array::from_fn(|_| {
                vert(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 0.5 + rnd() * 3.0, [rnd(), rnd(), rnd(), rnd()])
            })
        })
        .collect();
    // Chunks of 0..7 × 60 triangles (order-dependent: blending, depth tests), the first with
    // a clear. 385 rows: six full bands and a partial one.
    let chunk = |c: usize| {
        let mut s = GlScene::new(385);
        if c == 0 {
            s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
        }
        for (i, v) in tris.iter().enumerate().skip(c * 60).take(60 + 60 * (c % 7)) {
            let st = FragmentState {
                depth_test: i % 4 != 0,
                blend: (i % 3 == 0).then_some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                ..Default::default()
            };
            s.triangle(&st, *v);
        }
        s.scene
    };
    const CHUNKS: usize = 9;
    for depth_bits in [24, 0] {
        let mut expected = Framebuffer::new(261, 385, depth_bits).unwrap();
        for c in 0..CHUNKS {
            chunk(c).render(&mut expected);
        }
        assert!(expected.color().iter().filter(|p| **p != expected.color()[0]).count() > 20_000, "the scene draws something");
        for helpers in 0..4 {
            let pipeline = Arc::new(BandPipeline::new());
            let threads: Vec<_> = (0..helpers)
                .map(|_| {
                    let p = Arc::clone(&pipeline);
                    std::thread::spawn(move || p.work())
                })
                .collect();
            let mut fb = Framebuffer::new(261, 385, depth_bits).unwrap();
            let mut reused = 0;
            for c in 0..CHUNKS {
                if !pipeline.is_attached() {
                    pipeline.attach(fb);
                    fb = Framebuffer::new(1, 1, 0).unwrap();
                }
                pipeline.wait_until_pending_at_most(1);
                for scene in pipeline.take_finished() {
                    assert!(scene.is_empty());
                    reused += 1;
                }
                pipeline.submit(chunk(c));
                if c == 4 {
                    // Take the pixels back in mid-frame, as a glReadPixels would.
                    fb = pipeline.detach().expect("attached");
                }
            }
            // The last detach hands the rows out as the bands finish: each row exactly once,
            // with its final pixels.
            let copied = std::sync::Mutex::new((vec![[0u8; 4]; 261 * 385], vec![0u32; 385]));
            let fb = pipeline
                .detach_copying(&|first_row, rows| {
                    assert_eq!(rows.len() % 261, 0, "whole rows");
                    let mut c = copied.lock().unwrap();
                    c.0[first_row * 261..first_row * 261 + rows.len()].copy_from_slice(rows);
                    for n in &mut c.1[first_row..first_row + rows.len() / 261] {
                        *n += 1;
                    }
                })
                .expect("attached");
            assert!(!pipeline.is_attached());
            let (copy, times) = copied.into_inner().unwrap();
            assert!(times.iter().all(|&n| n == 1), "{helpers} helpers: every row copied once");
            assert!(copy == expected.color(), "{helpers} helpers, {depth_bits}-bit depth: the copied rows differ");
            assert!(pipeline.detach_copying(&|_, _| panic!("nothing is attached")).is_none());
            pipeline.stop();
            for t in threads {
                t.join().unwrap();
            }
            assert!(reused + pipeline.take_finished().len() > 0, "finished scenes are given back");
            assert!(fb == expected, "{helpers} helpers, {depth_bits}-bit depth: the image differs");
        }
    }
}

/// Large triangles draw the same pixels in a framebuffer 1100 pixels wide (two tiles across,
/// each span's next row fetched ahead) as in one 1000 wide (one tile, no fetching ahead),
/// where both have them: every row of the narrow image equals the first 1000 pixels of the
/// wide one's, down to the band's last row (whose next row is in the band below).
#[test]
fn wide_framebuffers_draw_what_narrow_ones_draw() {
    let mut rnd = xorshift(0x5eed_1100);
    let tris: Vec<[RasterVertex; 3]> = (0..60)
        .map(|_| {
            let (cx, cy, size) = (rnd() * 900.0 + 50.0, rnd() * 200.0, 40.0 + rnd() * 400.0);
            std::array::from_fn(|_| {
                let x = (cx + (rnd() - 0.5) * size).clamp(0.0, 999.0);
                vert(x, cy + (rnd() - 0.5) * size, rnd(), 0.5 + rnd() * 2.0, [rnd(), rnd(), rnd(), rnd()])
            })
        })
        .collect();
    for depth_bits in [24, 0] {
        let draw = |width: u32| {
            let mut fb = Framebuffer::new(width, 200, depth_bits).unwrap();
            let mut s = GlScene::new(200);
            s.clear(Some([0.2, 0.1, 0.3, 1.0]), Some(1.0), [true; 4], None);
            for (i, v) in tris.iter().enumerate() {
                let st = FragmentState {
                    depth_test: i % 3 != 0,
                    blend: (i % 4 == 0).then_some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                    ..Default::default()
                };
                s.triangle(&st, *v);
            }
            s.render(&mut fb);
            fb
        };
        let (wide, narrow) = (draw(1100), draw(1000));
        assert!(narrow.color().iter().filter(|p| **p != narrow.color()[0]).count() > 50_000, "the triangles cover much");
        for y in 0..200 {
            let w = &wide.color()[y * 1100..y * 1100 + 1000];
            let n = &narrow.color()[y * 1000..(y + 1) * 1000];
            assert!(w == n, "{depth_bits}-bit depth: row {y} differs");
        }
    }
}

#[test]
fn depth_test_without_depth_buffer_always_passes() {
    // GL: with no depth buffer the depth test passes unconditionally.
    let mut f = Framebuffer::new(4, 4, 0).unwrap();
    let mut s = GlScene::new(4);
    s.clear(Some([0.0; 4]), Some(0.0), [true; 4], None);
    let st = FragmentState { depth_test: true, depth_func: DepthFunc::Never, ..Default::default() };
    quad(&mut s, &st, 4.0, 4.0, 0.5, [1.0; 4]);
    s.render(&mut f);
    assert_eq!(f.pixel(1, 1), [255; 4]);
}

#[test]
fn sixteen_bit_depth() {
    let mut f = Framebuffer::new(4, 4, 16).unwrap();
    let mut s = GlScene::new(4);
    // Clear to 0.25: round(0.25·65535) = round(16383.75) = 16384.
    s.clear(None, Some(0.25), [true; 4], None);
    let st = FragmentState { depth_test: true, depth_func: DepthFunc::Less, ..Default::default() };
    quad(&mut s, &st, 4.0, 2.0, 0.125, [1.0; 4]); // passes: 0.125 → round(8191.875) = 8192
    quad(&mut s, &st, 4.0, 4.0, 0.5, [0.0, 1.0, 0.0, 1.0]); // fails everywhere
    s.render(&mut f);
    assert_eq!(f.depth()[0], 8192);
    assert_eq!(f.depth()[15], 16384);
    assert_eq!(f.pixel(0, 0), [255; 4]);
    assert_eq!(f.pixel(0, 3), [0; 4]);
}

/// Rendering a scene in chunks (whenever `wants_render`) gives exactly the image of one
/// render: tiles run their commands in submission order either way. Overlapping smooth
/// triangles with depth test and blending make the order visible.
#[test]
fn chunked_rendering_matches_one_render() {
    let (w, h) = (96u32, 80u32);
    let depth = FragmentState { depth_test: true, depth_func: DepthFunc::Lequal, ..Default::default() };
    let blend = FragmentState { blend: Some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)), ..depth };
    let n = Scene::RENDER_THRESHOLD * 2 + 123;
    let tri = |i: usize| {
        // Deterministic pseudo-random triangles of a few pixels up to the whole frame.
        let f = |k: usize| ((i * 7919 + k * 104_729) % 1000) as f32 / 1000.0;
        let size = if i.is_multiple_of(97) { w as f32 } else { 6.0 };
        let (cx, cy) = (f(1) * w as f32, f(2) * h as f32);
        let c = [f(3), f(4), f(5), 0.25 + 0.5 * f(6)];
        [
            vert(cx, cy, f(7), 1.0, c),
            vert(cx + size, cy + f(8) * size, f(9), 2.0, [c[1], c[2], c[0], c[3]]),
            vert(cx + f(10) * size, cy + size, f(11), 1.5, [c[2], c[0], c[1], 1.0]),
        ]
    };
    let mut one = Framebuffer::new(w, h, 24).unwrap();
    let mut chunked = Framebuffer::new(w, h, 24).unwrap();
    let mut s1 = Scene::new();
    let mut s2 = Scene::new();
    let mut renders = 0;
    for i in 0..n {
        let st = if i % 3 == 0 { &blend } else { &depth };
        if i == n / 2 {
            // A clear in the middle of a chunk.
            s1.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(0.75), [true, false, true, true], None);
            s2.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(0.75), [true, false, true, true], None);
        }
        s1.triangle(st, tri(i));
        s2.triangle(st, tri(i));
        if s2.wants_render() {
            s2.render(&mut chunked);
            renders += 1;
        }
    }
    s1.render(&mut one);
    s2.render(&mut chunked);
    assert_eq!(renders, 2, "the scene was rendered in three chunks");
    assert!(one.color().iter().any(|&p| p != [0; 4]));
    assert!(one == chunked, "chunked rendering changed the image");
}

/// Every pixel of `f` is `inside` within the GL-window box [x0, x1) × [y0, y1) and `outside`
/// elsewhere.
fn assert_box(f: &Framebuffer, (x0, y0, x1, y1): (u32, u32, u32, u32), inside: [u8; 4], outside: [u8; 4]) {
    for y in 0..f.height() {
        for x in 0..f.width() {
            let want = if (x0..x1).contains(&x) && (y0..y1).contains(&y) { inside } else { outside };
            assert_eq!(f.pixel(x, y), want, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn scissored_clear_touches_exactly_the_box() {
    // §4.2.3: glClear honours the scissor test. Box x 37..37+70 = 107, y 20..20+50 = 70 (GL,
    // y up) in a 150×100 framebuffer: it straddles the 64-pixel tile edges at x = 64 and at
    // rasterizer row 64 (GL y = 100 − 64 = 36). Colour 0.2 → 51, 0.6 → 153, 1.0 → 255.
    let mut f = fb(150, 100);
    let mut s = GlScene::new(100);
    s.clear(Some([0.0, 0.0, 0.0, 1.0]), Some(1.0), [true; 4], None);
    let scissor = ScissorBox { x: 37, y: 20, width: 70, height: 50 };
    s.clear(Some([0.2, 0.6, 1.0, 1.0]), Some(0.25), [true; 4], Some(scissor));
    s.render(&mut f);
    assert_box(&f, (37, 20, 107, 70), [51, 153, 255, 255], [0, 0, 0, 255]);
    // Depth cleared in the same box only: round(0.25·(2^24−1)) = 4194304 inside (Mesa probe).
    assert_eq!(f.depth()[20 * 150 + 37], 4194304);
    assert_eq!(f.depth()[69 * 150 + 106], 4194304);
    assert_eq!(f.depth()[20 * 150 + 36], 0xFF_FFFF);
    assert_eq!(f.depth()[70 * 150 + 37], 0xFF_FFFF);
}

#[test]
fn scissored_clear_partly_outside_and_empty() {
    // A box from (−5, 90) of 20×1000 keeps x 0..15 and y 90..100 of a 40×100 framebuffer;
    // a zero-width box clears nothing.
    let mut f = fb(40, 100);
    let mut s = GlScene::new(100);
    s.clear(Some([0.0; 4]), None, [true; 4], None);
    s.clear(Some([1.0; 4]), None, [true; 4], Some(ScissorBox { x: -5, y: 90, width: 20, height: 1000 }));
    s.clear(Some([1.0, 0.0, 0.0, 1.0]), None, [true; 4], Some(ScissorBox { x: 3, y: 3, width: 0, height: 10 }));
    s.clear(Some([1.0, 0.0, 0.0, 1.0]), None, [true; 4], Some(ScissorBox { x: 50, y: 3, width: 10, height: 10 }));
    s.render(&mut f);
    assert_box(&f, (0, 90, 15, 100), [255; 4], [0; 4]);
}

#[test]
fn scissored_triangle_line_and_point_stay_in_the_box() {
    // A full-window quad (covers every pixel) drawn with the scissor box 37, 20, 70×50 covers
    // exactly the box.
    let white = [1.0; 4];
    let scissor = Some(ScissorBox { x: 37, y: 20, width: 70, height: 50 });
    let st = FragmentState { scissor, ..Default::default() };
    let mut f = fb(150, 100);
    let mut s = GlScene::new(100);
    s.clear(Some([0.0; 4]), None, [true; 4], None);
    quad(&mut s, &st, 150.0, 100.0, 0.5, white);
    s.render(&mut f);
    assert_box(&f, (37, 20, 107, 70), [255; 4], [0; 4]);

    // A horizontal line along GL row 30 (y = 30.5, pixel centres) from x = 0.5 to 149.5 covers
    // pixels x 0..149 of row 30 unscissored (the last one is excluded by the diamond rule),
    // so scissored exactly x 37..106. A line along row 10 (below the box) draws nothing.
    let mut f = fb(150, 100);
    let mut s = GlScene::new(100);
    s.clear(Some([0.0; 4]), None, [true; 4], None);
    s.line(&st, [vert(0.5, 30.5, 0.5, 1.0, white), vert(149.5, 30.5, 0.5, 1.0, white)], 1.0);
    s.line(&st, [vert(0.5, 10.5, 0.5, 1.0, white), vert(149.5, 10.5, 0.5, 1.0, white)], 1.0);
    s.render(&mut f);
    assert_box(&f, (37, 30, 107, 31), [255; 4], [0; 4]);

    // A point of size 9 centred on pixel (38, 21) covers x 34..42, y 17..25; the box keeps
    // x 37..42, y 20..25.
    let mut f = fb(150, 100);
    let mut s = GlScene::new(100);
    s.clear(Some([0.0; 4]), None, [true; 4], None);
    s.point(&st, vert(38.5, 21.5, 0.5, 1.0, white), 9.0);
    s.render(&mut f);
    assert_box(&f, (37, 20, 43, 26), [255; 4], [0; 4]);
}

/// §4.1.6: GL_LESS passes where the fragment's depth is below the stored one, GL_LEQUAL also
/// where it is equal. The same triangle drawn twice has equal depths at every pixel: red then
/// green leaves it red with GL_LESS and makes it green with GL_LEQUAL, for a small triangle
/// (the 4×2-block path), a large one (the span path) and with 16- and 24-bit depth.
#[test]
fn less_rejects_and_lequal_accepts_an_equal_depth() {
    let (red, green) = ([1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]);
    for depth_bits in [16, 24] {
        for (size, center) in [(5.0f32, (10.3f32, 12.6f32)), (50.0, (30.2, 30.7))] {
            for (func, expect) in [(DepthFunc::Less, [255, 0, 0, 255]), (DepthFunc::Lequal, [0, 255, 0, 255])] {
                let mut f = Framebuffer::new(64, 64, depth_bits).unwrap();
                let mut s = GlScene::new(64);
                s.clear(Some([0.0; 4]), Some(1.0), [true; 4], None);
                let st = FragmentState { depth_test: true, depth_func: func, ..Default::default() };
                let tri = |c| {
                    let (cx, cy) = center;
                    [vert(cx - size, cy - size * 0.6, 0.3, 1.0, c), vert(cx + size, cy - size * 0.4, 0.5, 1.0, c), vert(cx + 0.2, cy + size, 0.7, 1.0, c)]
                };
                s.triangle(&st, tri(red));
                s.triangle(&st, tri(green));
                s.render(&mut f);
                let drawn: Vec<_> = f.color().iter().filter(|p| **p != [0; 4]).collect();
                assert!(drawn.len() > 20, "{size}: the triangle covers pixels");
                assert!(drawn.iter().all(|p| **p == expect), "{func:?}, {depth_bits}-bit, size {size}: {:?}", drawn[0]);
            }
        }
    }
}

/// `count` random triangles over a 200×150 framebuffer (seed `seed`): each within a square of
/// side `min_size` + up to `size_span` pixels, random depths, 1/w and colours.
fn random_triangles(seed: u32, count: usize, min_size: f32, size_span: f32) -> Vec<[RasterVertex; 3]> {
    let mut rnd = xorshift(seed);
    (0..count)
        .map(|_| {
            let (cx, cy, size) = (rnd() * 200.0, rnd() * 150.0, min_size + rnd() * size_span);
            std::array::from_fn(|_| vert(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 0.5 + rnd() * 3.0, [rnd(), rnd(), rnd(), rnd()]))
        })
        .collect()
}

/// A triangle that covers no pixel (zero area after snapping, beyond the coordinate range,
/// NaN) stores nothing; one that covers pixels stores one operation, and the scene's image is
/// that triangle's alone.
#[test]
fn triangles_that_cover_nothing_store_nothing() {
    let white = [1.0; 4];
    let st = FragmentState::default();
    let mut s = GlScene::new(32);
    // Collinear, all three within 1/512 pixel of each other, a NaN, and one far off-range.
    s.triangle(&st, [vert(1.0, 1.0, 0.5, 1.0, white), vert(5.0, 5.0, 0.5, 1.0, white), vert(9.0, 9.0, 0.5, 1.0, white)]);
    s.triangle(&st, [vert(4.0, 4.0, 0.5, 1.0, white), vert(4.001, 4.0, 0.5, 1.0, white), vert(4.0, 4.001, 0.5, 1.0, white)]);
    s.triangle(&st, [vert(f32::NAN, 4.0, 0.5, 1.0, white), vert(20.0, 4.0, 0.5, 1.0, white), vert(4.0, 20.0, 0.5, 1.0, white)]);
    s.triangle(&st, [vert(4.0, 4.0, 0.5, 1.0, white), vert(3.0e6, 4.0, 0.5, 1.0, white), vert(4.0, 20.0, 0.5, 1.0, white)]);
    assert_eq!(s.scene.len(), 0);
    s.triangle(&st, [vert(4.0, 4.0, 0.5, 1.0, white), vert(20.0, 4.0, 0.5, 1.0, white), vert(4.0, 20.0, 0.5, 1.0, white)]);
    assert_eq!(s.scene.len(), 1);
    let mut f = Framebuffer::new(32, 32, 0).unwrap();
    s.render(&mut f);
    // The right triangle (4,4)–(20,4)–(4,20): centres (i+½, j+½) with i, j ≥ 4 and
    // i + j ≤ 22 strictly inside, 15·16/2 = 120; the 16 centres on the hypotenuse
    // (i + j = 23) lie on a bottom-right edge in the rasterizer's y-down frame (excluded).
    let lit = f.color().iter().filter(|p| **p == [255; 4]).count();
    assert_eq!(lit, 120);
}

/// Triangles stored before setup (`Scene::defer_setup`) and set up when binned draw what
/// triangles set up as they arrive draw: mixed with lines, points, clears and flat, blended
/// and depth-tested triangles, with deferral switched on and off in mid-scene, in a new and
/// a reused scene, and rendered on one thread or a pool.
#[test]
fn deferred_setup_draws_what_immediate_setup_draws() {
    let tris = random_triangles(0xdefe_44ed, 2500, 1.0, 25.0);
    let record = |s: &mut GlScene, defer: &dyn Fn(usize) -> bool| {
        s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
        for (i, v) in tris.iter().enumerate() {
            s.scene.defer_setup(defer(i));
            let st = FragmentState {
                depth_test: i % 5 != 0,
                blend: (i % 3 == 0).then_some(glimmer_raster::Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                flat: i % 7 == 0,
                ..Default::default()
            };
            s.triangle(&st, *v);
            match i % 97 {
                0 => s.line(&st, [v[0], v[1]], 1.5),
                1 => s.point(&st, v[2], 3.0),
                2 => s.clear(None, Some(0.7), [true; 4], None),
                _ => {}
            }
        }
    };
    let mut expected = Framebuffer::new(200, 150, 24).unwrap();
    let mut plain = GlScene::new(150);
    record(&mut plain, &|_| false);
    plain.render(&mut expected);
    assert!(expected.color().iter().filter(|p| **p != expected.color()[0]).count() > 10_000, "the scene draws something");
    let mut deferred = GlScene::new(150);
    let patterns: [&dyn Fn(usize) -> bool; 2] = [&|_| true, &|i| (i / 300) % 2 == 0];
    for (round, defer) in patterns.iter().cycle().take(4).enumerate() {
        // Round 0: a new scene; then the same scene reused (its storage kept).
        let mut fb = Framebuffer::new(200, 150, 24).unwrap();
        record(&mut deferred, defer);
        if round == 3 {
            deferred.render_with_threads(&mut fb, 2);
        } else {
            deferred.render(&mut fb);
        }
        assert!(fb == expected, "round {round}: the deferred scene's image differs");
    }
}
