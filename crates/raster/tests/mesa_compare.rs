//! glimmer-raster against Mesa llvmpipe (OSMesa), primitive by primitive.
//! Requires gcc and libosmesa6-dev; fails (does not skip) without them.

mod common;
use common::*;

/// Colour tolerance for interpolated colours and blending: 0, we match llvmpipe bit for bit
/// (interpolation uses its fused multiply-adds, blending its 8-bit arithmetic).
const TOL: u8 = 0;

/// Coverage of triangles whose edges pass exactly through pixel centres (half-integer
/// coordinates), through pixel corners (integers), and at 1/256 offsets, in both windings.
#[test]
fn triangle_edges_match_mesa() {
    let mut s = String::new();
    let tris: &[[f32; 6]] = &[
        // axis-aligned right triangles through pixel centres, four orientations
        [2.5, 2.5, 5.5, 2.5, 2.5, 5.5],
        [5.5, 5.5, 2.5, 5.5, 5.5, 2.5],
        [2.5, 2.5, 5.5, 5.5, 2.5, 5.5],
        [2.5, 2.5, 5.5, 2.5, 5.5, 5.5],
        // integer (pixel-corner) coordinates
        [1.0, 1.0, 7.0, 1.0, 1.0, 7.0],
        [7.0, 7.0, 1.0, 7.0, 7.0, 1.0],
        // shallow and steep edges through centres
        [0.5, 0.5, 15.5, 3.5, 2.5, 9.5],
        [1.5, 0.5, 3.5, 15.5, 9.5, 6.5],
        // sub-pixel positions around centres
        [2.5 + 1.0 / 256.0, 2.5, 5.5, 2.5 - 1.0 / 256.0, 2.5, 5.5 + 1.0 / 512.0],
        [3.25, 1.75, 12.75, 4.125, 6.0, 13.5],
        // thin slivers
        [1.5, 1.5, 14.5, 2.5, 14.5, 2.0],
        [4.5, 0.5, 4.75, 15.5, 5.0, 0.5],
        // tiny
        [3.4, 3.4, 3.6, 3.4, 3.5, 3.6],
        [3.5, 3.5, 4.5, 3.5, 3.5, 4.5],
    ];
    for t in tris {
        for flip in [false, true] {
            let (a, b) = if flip { (2, 1) } else { (1, 2) };
            s += "S 16 16\n";
            s += &format!(
                "T {} {} {}\nF\n",
                vw(t[0], t[1]),
                vw(t[2 * a], t[2 * a + 1]),
                vw(t[2 * b], t[2 * b + 1])
            );
        }
    }
    // A fan of triangles around a centre on a pixel centre: every pixel covered once.
    s += "S 32 32\nB 1 1\n";
    let c = (16.5f32, 15.5f32);
    let ring = [(2.5, 2.5), (30.5, 2.5), (30.5, 15.5), (30.5, 29.5), (16.5, 29.5), (2.5, 29.5), (2.5, 15.5)];
    for k in 0..ring.len() {
        let p = ring[k];
        let q = ring[(k + 1) % ring.len()];
        s += &format!(
            "T {} {} {}\n",
            v(c.0, c.1, 0.5, 1.0, [0.25; 4], [0.0; 3]),
            v(p.0, p.1, 0.5, 1.0, [0.25; 4], [0.0; 3]),
            v(q.0, q.1, 0.5, 1.0, [0.25; 4], [0.0; 3])
        );
    }
    s += "F\n";
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, 0) {
        panic!("{e}");
    }
}

/// Pseudo-random triangles with arbitrary sub-pixel positions and colours. Vertices stay
/// inside the viewport: Mesa's draw module clips anything outside the view volume (no guard
/// band), which moves edges by tiny amounts; clipping is the geometry crate's job.
#[test]
fn random_triangles_match_mesa() {
    let mut rng = 0x1234_5678u32;
    let mut rnd = move || {
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        rng as f32 / u32::MAX as f32
    };
    let mut s = String::new();
    for _ in 0..60 {
        s += "S 64 64\n";
        for _ in 0..3 {
            let mut vs = Vec::new();
            for _ in 0..3 {
                // Quantize to 1/1024 so both sides see exactly the same float.
                let q = |x: f32| (x * 1024.0).round() / 1024.0;
                let c = [rnd(), rnd(), rnd(), 1.0].map(q);
                vs.push(v(q(rnd() * 64.0), q(rnd() * 64.0), 0.5, 1.0, c, [0.0; 3]));
            }
            s += &format!("T {} {} {}\n", vs[0], vs[1], vs[2]);
        }
        s += "F\n";
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}


fn xorshift(seed: u32) -> impl FnMut() -> f32 {
    let mut rng = seed;
    move || {
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        rng as f32 / u32::MAX as f32
    }
}

/// Width-1 lines: horizontal, vertical, diagonal, shallow and steep, in both directions,
/// with endpoints on pixel centres, pixel corners and in between.
#[test]
fn lines_match_mesa() {
    let mut s = String::new();
    let base: &[[f32; 4]] = &[
        [2.5, 3.5, 12.5, 3.5],
        [2.0, 3.0, 12.0, 3.0],
        [3.5, 2.5, 3.5, 12.5],
        [3.0, 2.0, 3.0, 12.0],
        [2.5, 2.5, 12.5, 12.5],
        [2.0, 2.0, 12.0, 12.0],
        [1.5, 2.5, 14.5, 6.5],
        [2.5, 1.5, 6.5, 14.5],
        // 1/256 multiples, so Mesa's f32 ortho + viewport transform reproduces them exactly
        [308.0 / 256.0, 691.0 / 256.0, 3558.0 / 256.0, 1357.0 / 256.0],
        [691.0 / 256.0, 308.0 / 256.0, 1357.0 / 256.0, 3558.0 / 256.0],
        [2.25, 7.75, 13.75, 2.25],
        [7.75, 2.25, 2.25, 13.75],
        [4.0, 4.5, 5.0, 4.5],
        [4.5, 4.5, 5.5, 5.5],
        [0.5, 8.0, 15.5, 8.0],
        [8.0, 0.5, 8.0, 15.5],
    ];
    for l in base {
        for rev in [false, true] {
            let (a, b) = if rev { ((l[2], l[3]), (l[0], l[1])) } else { ((l[0], l[1]), (l[2], l[3])) };
            s += &format!("S 16 16\nL 1 {} {}\nF\n", vw(a.0, a.1), vw(b.0, b.1));
        }
    }
    let mut rnd = xorshift(99);
    for _ in 0..80 {
        let q = |x: f32| (x * 256.0).round() / 256.0;
        let c1 = [rnd(), rnd(), rnd(), 1.0];
        let c2 = [rnd(), rnd(), rnd(), 1.0];
        let p = [q(rnd() * 32.0), q(rnd() * 32.0), q(rnd() * 32.0), q(rnd() * 32.0)];
        s += &format!(
            "S 32 32\nL 1 {} {}\nF\n",
            v(p[0], p[1], 0.5, 1.0, c1, [0.0; 3]),
            v(p[2], p[3], 0.5, 1.0, c2, [0.0; 3])
        );
    }
    // Depth-tested lines and points over a sloped triangle: interpolated line depth.
    s += &format!(
        "S 32 32\nZ 513 1\nT {} {} {}\nL 1 {} {}\nL 1 {} {}\nP 2 {}\nP 1 {}\nF\n",
        v(0.0, 0.0, 0.0, 1.0, [0.5; 4], [0.0; 3]),
        v(32.0, 0.0, 1.0, 1.0, [0.5; 4], [0.0; 3]),
        v(0.0, 32.0, 0.5, 1.0, [0.5; 4], [0.0; 3]),
        v(1.5, 2.5, 1.0, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0; 3]),
        v(30.5, 20.5, 0.0, 2.0, [0.0, 1.0, 0.0, 1.0], [0.0; 3]),
        v(2.5, 28.5, 0.0, 1.0, [1.0, 0.0, 1.0, 1.0], [0.0; 3]),
        v(27.5, 3.5, 0.9, 1.0, [0.0, 1.0, 1.0, 1.0], [0.0; 3]),
        v(10.5, 10.5, 0.2, 1.0, [1.0; 4], [0.0; 3]),
        v(25.5, 5.5, 0.9, 1.0, [1.0; 4], [0.0; 3])
    );
    // Wide lines.
    for w in [2.0, 3.0, 4.0, 2.6] {
        s += &format!("S 32 32\nL {w} {} {}\nF\n", vw(3.5, 4.25), vw(28.5, 11.5));
        s += &format!("S 32 32\nL {w} {} {}\nF\n", vw(4.25, 3.5), vw(11.5, 28.5));
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}

/// Points of sizes 1 to 4 (and fractional) at centres, corners and in between.
/// Width-1 lines from a pixel centre in 16 directions (x- and y-major, every octant, both
/// orders), each end on a pixel centre or ½ or ¼ pixel off it along x or y. An end exactly
/// on a pixel centre row or column is the case where Mesa 22.3's "already drawing the end?"
/// test (`|| x2diff == 0`, `|| y2diff == 0`) decides whether the end is shifted by half a
/// pixel, which moves the snapped parallelogram by a fraction of 1/256 and flips the
/// coverage of the pixel centres the line's long edges pass through exactly.
#[test]
fn lines_ending_on_pixel_centres_match_mesa() {
    let mut s = String::from("S 64 64\n");
    let ends = [(0.0f32, 0.0f32), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5), (0.25, 0.0), (0.0, 0.25)];
    let dirs = [
        (20.0f32, 3.0f32), (3.0, 20.0), (-20.0, 3.0), (-3.0, 20.0), (20.0, -3.0), (3.0, -20.0),
        (-20.0, -3.0), (-3.0, -20.0), (10.0, 10.0), (-10.0, 10.0), (10.0, -10.0), (-10.0, -10.0),
        (20.0, 1.0), (1.0, 20.0), (-20.0, 2.0), (2.0, -20.0),
    ];
    for &(dx, dy) in &dirs {
        for &(ox, oy) in &ends {
            for &(ex, ey) in &ends {
                let (x0, y0) = (32.5 + ox, 32.5 + oy);
                s += &format!("C 0 0 0 0\nL 1 {} {}\nF\n", vw(x0, y0), vw(x0 + dx + ex, y0 + dy + ey));
            }
        }
    }
    let ours = run_ours(&s, None);
    let mesa = run_mesa(&s);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}

#[test]
fn points_match_mesa() {
    let mut s = String::new();
    for size in [1.0f32, 2.0, 3.0, 4.0, 1.5, 2.5] {
        for (x, y) in [(4.5f32, 4.5f32), (4.0, 4.0), (4.25, 4.75), (4.75, 4.25), (4.5, 4.0), (4.0, 4.5), (0.0, 0.0), (7.9, 7.9)] {
            s += &format!("S 8 8\nP {size} {}\nF\n", v(x, y, 0.5, 1.0, [0.5, 0.25, 1.0, 1.0], [0.0; 3]));
        }
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, 0) {
        panic!("{e}");
    }
}

/// Two overlapping triangles with interpolated depth, for each depth function, with and
/// without depth writes, after clearing depth to 1 and to 0.25, with 16- and 24-bit depth.
#[test]
fn depth_functions_match_mesa() {
    let mut s = String::new();
    for (bits, func) in [16u32, 24].into_iter().flat_map(|b| (0x200..=0x207u32).map(move |f| (b, f))) {
        s += &format!("Y {bits}\n");
        for write in [1, 0] {
            for clear in ["1", "0.25"] {
                s += &format!("S 32 32\nK {clear}\nZ {func} {write}\n");
                s += &format!(
                    "T {} {} {}\n",
                    v(1.0, 1.0, 0.1, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0; 3]),
                    v(31.0, 4.0, 0.9, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0; 3]),
                    v(8.0, 30.0, 0.5, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0; 3])
                );
                s += &format!(
                    "T {} {} {}\n",
                    v(2.0, 28.0, 0.2, 1.0, [0.0, 1.0, 0.0, 1.0], [0.0; 3]),
                    v(30.0, 30.0, 0.8, 1.0, [0.0, 1.0, 0.0, 1.0], [0.0; 3]),
                    v(20.0, 2.0, 0.4, 1.0, [0.0, 1.0, 0.0, 1.0], [0.0; 3])
                );
                // The same triangle again: EQUAL/LEQUAL/GEQUAL pass only where z is bit-identical.
                s += &format!(
                    "T {} {} {}\n",
                    v(2.0, 28.0, 0.2, 1.0, [0.0, 0.0, 1.0, 1.0], [0.0; 3]),
                    v(30.0, 30.0, 0.8, 1.0, [0.0, 0.0, 1.0, 1.0], [0.0; 3]),
                    v(20.0, 2.0, 0.4, 1.0, [0.0, 0.0, 1.0, 1.0], [0.0; 3])
                );
                s += "F\n";
            }
        }
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, 0) {
        panic!("{e}");
    }
}

/// Every pair of blend factors over a smooth-shaded background.
#[test]
fn blend_factors_match_mesa() {
    let factors = [0u32, 1, 0x300, 0x301, 0x302, 0x303, 0x304, 0x305, 0x306, 0x307, 0x308];
    let mut s = String::new();
    for &sf in &factors {
        for &df in &factors {
            s += "S 16 16\n";
            s += &format!(
                "T {} {} {}\n",
                v(0.0, 0.0, 0.5, 1.0, [0.9, 0.1, 0.3, 0.2], [0.0; 3]),
                v(16.0, 0.0, 0.5, 1.0, [0.2, 0.7, 0.5, 0.9], [0.0; 3]),
                v(0.0, 16.0, 0.5, 1.0, [0.4, 0.3, 1.0, 0.6], [0.0; 3])
            );
            s += &format!(
                "T {} {} {}\n",
                v(16.0, 16.0, 0.5, 1.0, [0.0, 0.5, 0.8, 1.0], [0.0; 3]),
                v(0.0, 16.0, 0.5, 1.0, [0.6, 0.2, 0.1, 0.3], [0.0; 3]),
                v(16.0, 0.0, 0.5, 1.0, [1.0, 1.0, 0.0, 0.5], [0.0; 3])
            );
            s += &format!("B {sf} {df}\n");
            s += &format!(
                "T {} {} {}\n",
                v(0.0, 0.0, 0.5, 1.0, [0.3, 0.8, 0.6, 0.7], [0.0; 3]),
                v(16.0, 3.0, 0.5, 1.0, [0.9, 0.4, 0.2, 0.1], [0.0; 3]),
                v(5.0, 16.0, 0.5, 1.0, [0.1, 0.6, 0.9, 0.45], [0.0; 3])
            );
            s += "F\n";
        }
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}

/// Colour mask on primitives and clears, flat shading, colour sum, and perspective-correct
/// colours (clip w from 0.25 to 4).
#[test]
fn shading_and_masks_match_mesa() {
    let mut s = String::new();
    let tri = |w: [f32; 3], sec: [f32; 3]| {
        format!(
            "T {} {} {}\n",
            v(1.0, 1.0, 0.5, w[0], [1.0, 0.0, 0.0, 1.0], sec),
            v(31.0, 6.0, 0.5, w[1], [0.0, 1.0, 0.0, 0.5], [0.0; 3]),
            v(6.0, 31.0, 0.5, w[2], [0.0, 0.0, 1.0, 0.0], sec)
        )
    };
    // Perspective-correct colours with different w.
    for w in [[1.0, 1.0, 1.0], [0.25, 1.0, 4.0], [4.0, 2.0, 0.5], [1.0, 8.0, 1.0]] {
        s += &format!("S 32 32\n{}F\n", tri(w, [0.0; 3]));
    }
    // Colour sum with a secondary colour, smooth and flat.
    for (flat, sum) in [(0, 1), (1, 0), (1, 1), (0, 0)] {
        s += &format!("S 32 32\nH {flat} {sum}\n{}F\n", tri([1.0, 2.0, 0.5], [0.2, 0.5, 0.9]));
    }
    // Colour masks on a clear and on a triangle.
    for m in ["1 0 1 0", "0 1 0 1", "0 0 0 0", "1 1 1 0"] {
        s += &format!("S 32 32\nC 0.2 0.4 0.6 0.8\nM {m}\nC 0.9 0.7 0.5 0.3\n{}F\n", tri([1.0; 3], [0.0; 3]));
    }
    // Flat-shaded lines and points, colour sum on lines.
    s += &format!(
        "S 32 32\nH 1 0\nL 1 {} {}\nH 0 1\nL 1 {} {}\nP 3 {}\nF\n",
        v(2.5, 3.5, 0.5, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0; 3]),
        v(28.5, 9.5, 0.5, 1.0, [0.0, 1.0, 0.0, 1.0], [0.0; 3]),
        v(2.5, 13.5, 0.5, 1.0, [1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.5]),
        v(28.5, 20.5, 0.5, 2.0, [0.0, 1.0, 0.0, 1.0], [0.5, 0.0, 0.0]),
        v(16.0, 26.0, 0.5, 1.0, [0.3, 0.3, 0.3, 1.0], [0.5, 0.5, 0.5])
    );
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}

/// A larger framebuffer (not a multiple of the 64-pixel tile) with many overlapping
/// depth-tested, partly blended, perspective-shaded triangles crossing tile boundaries.
#[test]
fn large_scene_matches_mesa() {
    let mut rnd = xorshift(4242);
    let q = |x: f32| (x * 64.0).round() / 64.0;
    let mut s = String::from("S 200 150\nC 0.1 0.2 0.3 1\nZ 513 1\n");
    for i in 0..150 {
        if i == 100 {
            s += "B 770 771\n"; // SRC_ALPHA, ONE_MINUS_SRC_ALPHA
        }
        let mut vs = Vec::new();
        for _ in 0..3 {
            let w = [1.0f32, 2.0, 0.5, 4.0][(rnd() * 3.99) as usize];
            let c = [q(rnd()), q(rnd()), q(rnd()), q(rnd())];
            vs.push(v(q(rnd() * 200.0), q(rnd() * 150.0), q(rnd()), w, c, [0.0; 3]));
        }
        s += &format!("T {} {} {}\n", vs[0], vs[1], vs[2]);
    }
    s += "F\n";
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, TOL) {
        panic!("{e}");
    }
}

/// glClearDepth conversion: a fragment at exactly the clear depth passes GL_EQUAL, for
/// 16- and 24-bit depth buffers and several dyadic depths (exact through Mesa's transform).
#[test]
fn clear_depth_equal_matches_mesa() {
    let mut s = String::new();
    for bits in [16, 24] {
        for z in [0.25f32, 0.75, 0.125, 0.5, 0.0625, 0.9375, 1.0, 0.0] {
            s += &format!("Y {bits}\nS 4 4\nK {z}\nZ 514 1\nT {} {} {}\nF\n", v(0.0, 0.0, z, 1.0, [1.0; 4], [0.0; 3]), v(4.0, 0.0, z, 1.0, [1.0; 4], [0.0; 3]), v(4.0, 4.0, z, 1.0, [1.0; 4], [0.0; 3]));
        }
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, 0) {
        panic!("{e}");
    }
}
