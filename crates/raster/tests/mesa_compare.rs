//! glimmer-raster against Mesa llvmpipe (OSMesa), primitive by primitive.
//! Requires gcc and libosmesa6-dev; fails (does not skip) without them.

mod common;
use common::*;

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
                let c = [rnd(), rnd(), rnd(), 1.0].map(|x| q(x));
                vs.push(v(q(rnd() * 64.0), q(rnd() * 64.0), 0.5, 1.0, c, [0.0; 3]));
            }
            s += &format!("T {} {} {}\n", vs[0], vs[1], vs[2]);
        }
        s += "F\n";
    }
    let mesa = run_mesa(&s);
    let ours = run_ours(&s, None);
    if let Err(e) = compare(&ours, &mesa, 1) {
        panic!("{e}");
    }
}

