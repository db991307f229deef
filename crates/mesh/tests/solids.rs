//! Counts, geometry and winding of the generated solids (values worked out by hand from
//! freeglut's construction; `freeglut.rs` compares against freeglut itself).

use glimmer_mesh::{
    Mesh, MeshPrimitive, cone, cube, cylinder, icosahedron, plane, sphere, teapot, torus,
};

fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
    [
        (a[0] - b[0]) as f64,
        (a[1] - b[1]) as f64,
        (a[2] - b[2]) as f64,
    ]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn len(a: [f32; 3]) -> f64 {
    let a = a.map(f64::from);
    dot(a, a).sqrt()
}

/// (counter-clockwise, clockwise) counts of non-degenerate triangles, judged by the
/// sign of (b − a) × (c − a) against the mean of the three vertex normals.
fn winding(mesh: &Mesh) -> (usize, usize) {
    let (mut ccw, mut cw) = (0, 0);
    for [a, b, c] in mesh.to_triangles() {
        let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i as usize]);
        let g = cross(sub(pb, pa), sub(pc, pa));
        let area2 = dot(g, g).sqrt();
        if area2 < 1e-9 {
            continue;
        }
        let n: [f64; 3] = std::array::from_fn(|k| {
            [a, b, c]
                .iter()
                .map(|&i| mesh.normals[i as usize][k] as f64)
                .sum::<f64>()
        });
        if dot(g, n) > 0.0 { ccw += 1 } else { cw += 1 }
    }
    (ccw, cw)
}

fn strips(mesh: &Mesh) -> (usize, usize) {
    match mesh.primitive {
        MeshPrimitive::TriangleStrips { strip_len } => (mesh.indices.len() / strip_len, strip_len),
        MeshPrimitive::Triangles => panic!("expected strips"),
    }
}

#[test]
fn teapot_counts_match_freeglut() {
    // 32 patches × 8×8 vertices; 32 × 7×7 quads × 2 triangles.
    let t = teapot(1.0);
    assert_eq!(t.positions.len(), 32 * 64);
    assert_eq!(t.positions.len(), 2048);
    assert_eq!(t.normals.len(), 2048);
    assert_eq!(t.triangle_count(), 32 * 49 * 2);
    assert_eq!(t.triangle_count(), 3136);
    assert_eq!(t.primitive, MeshPrimitive::Triangles);
    assert!(t.front_face_clockwise);
}

#[test]
fn teapot_first_quad_is_abc_acd() {
    // Vertex (u, v) of patch 0 is u·8 + v; B and C are on the next row.
    let t = teapot(1.0);
    assert_eq!(&t.indices[..6], &[0, 8, 9, 0, 9, 1]);
    // Patch 1 starts at vertex 64.
    assert_eq!(&t.indices[7 * 7 * 6..7 * 7 * 6 + 3], &[64, 72, 73]);
}

#[test]
fn teapot_bounds_from_control_points() {
    let s = 2.0f32;
    let (lo, hi) = teapot(s).bounds();
    // y: bottom centre z = 0 and knob top z = 3.15 are patch corners, hence vertices:
    // (0 − 1.575)·s/2 = −0.7875·s and (3.15 − 1.575)·s/2 = 0.7875·s.
    assert!((lo[1] - -0.7875 * s).abs() < 1e-6, "{lo:?}");
    assert!((hi[1] - 0.7875 * s).abs() < 1e-6, "{hi:?}");
    // z = −y_newell·s/2: |y_newell| ≤ 2 on every control point and 2 is reached at the
    // body corners (0, ±2, 0.9).
    assert!(
        (lo[2] - -s).abs() < 1e-6 && (hi[2] - s).abs() < 1e-6,
        "{lo:?} {hi:?}"
    );
    // x minimum: the handle corner (−3.0, 0, 1.8); no control point has x < −3.
    assert!((lo[0] - -1.5 * s).abs() < 1e-6, "{lo:?}");
    // x maximum: the spout lip bulges past its corner 3.3. Along its y = 0 edge the
    // x control values are 3.3, 3.525, 3.45, 3.2; sampled at u = k/7:
    let x = |u: f64| {
        let w = 1.0 - u;
        3.3 * w * w * w + 3.0 * 3.525 * u * w * w + 3.0 * 3.45 * u * u * w + 3.2 * u * u * u
    };
    let lip = (0..8).map(|k| x(k as f64 / 7.0)).fold(f64::MIN, f64::max);
    assert!(lip > 3.4 && lip < 3.45, "{lip}");
    assert!(
        (hi[0] as f64 - lip * s as f64 / 2.0).abs() < 1e-5,
        "{hi:?} vs {lip}"
    );
}

#[test]
fn teapot_faces_wind_clockwise() {
    let t = teapot(1.0);
    // freeglut documents clockwise front faces. The only exceptions are slivers in the
    // first quad row of the knob and bottom patches (12..16, 20..24), around the pole
    // where the normal is forced to (0, ±1, 0); freeglut's own output has the same ones.
    let in_pole_row = |tri: [u32; 3]| {
        let (patch, row) = (tri[0] / 64, (tri[0] % 64) / 8);
        row == 0 && ((12..16).contains(&patch) || (20..24).contains(&patch))
    };
    let mut rest = t.clone();
    rest.indices = t
        .to_triangles()
        .into_iter()
        .filter(|tri| !in_pole_row(*tri))
        .flatten()
        .collect();
    assert_eq!(rest.triangle_count(), 3136 - 8 * 14);
    assert_eq!(
        winding(&rest),
        (0, 3136 - 8 * 14),
        "every other triangle is clockwise"
    );
    let (ccw, cw) = winding(&t);
    assert!(ccw <= 8 * 14 && cw >= 3136 - 8 * 14, "cw {cw} ccw {ccw}");
}

#[test]
fn teapot_normals_unit_and_forced_rows() {
    let t = teapot(1.0);
    for n in &t.normals {
        assert!((len(*n) - 1.0).abs() < 1e-5, "{n:?}");
    }
    // Patch group 3 (patches 12..16) is the knob, row u = 0 on its axis: normal (0,1,0).
    // Patch group 5 (patches 20..24) is the bottom: (0,−1,0).
    for p in 12..16 {
        for v in 0..8 {
            assert_eq!(t.normals[p * 64 + v], [0.0, 1.0, 0.0]);
        }
    }
    for p in 20..24 {
        for v in 0..8 {
            assert_eq!(t.normals[p * 64 + v], [0.0, -1.0, 0.0]);
        }
    }
}

#[test]
fn sphere_counts_and_radius() {
    let s = sphere(1.5, 16, 16);
    // slices·(stacks − 1) + 2 vertices; stacks strips of 2·(slices + 1) indices.
    assert_eq!(s.positions.len(), 16 * 15 + 2);
    assert_eq!(strips(&s), (16, 34));
    assert_eq!(s.triangle_count(), 16 * 32);
    for (p, n) in s.positions.iter().zip(&s.normals) {
        assert!((len(*p) - 1.5).abs() < 1e-6, "{p:?}");
        assert!((len(*n) - 1.0).abs() < 1e-6);
        for k in 0..3 {
            assert!((p[k] / 1.5 - n[k]).abs() < 1e-6);
        }
    }
    // Poles on z; the first ring at polar angle π/16, slice 0 on +x.
    assert_eq!(s.positions[0], [0.0, 0.0, 1.5]);
    assert_eq!(s.positions[s.positions.len() - 1], [0.0, 0.0, -1.5]);
    let a = std::f64::consts::PI / 16.0;
    let p1 = s.positions[1].map(f64::from);
    assert!(
        (p1[0] - 1.5 * a.sin()).abs() < 1e-6
            && p1[1].abs() < 1e-7
            && (p1[2] - 1.5 * a.cos()).abs() < 1e-6
    );
    // Slice 1 is at −2π/16 (freeglut walks the slices clockwise seen from +z).
    assert!(s.positions[2][1] < 0.0);
    let (ccw, cw) = winding(&s);
    assert_eq!(cw, 0);
    assert_eq!(
        ccw,
        16 * 32 - 2 * 16,
        "the pole strips hold one zero-area triangle per slice"
    );
}

#[test]
fn degenerate_parameters_give_empty_meshes() {
    assert!(sphere(1.0, 0, 8).positions.is_empty());
    assert!(sphere(1.0, 8, 1).positions.is_empty());
    assert!(torus(0.2, 1.0, 1, 8).positions.is_empty());
    assert!(cone(1.0, 1.0, 8, 0).positions.is_empty());
    assert!(cylinder(1.0, 1.0, 0, 3).positions.is_empty());
    assert_eq!(sphere(1.0, 0, 8).triangle_count(), 0);
    assert!(sphere(1.0, 0, 8).to_triangles().is_empty());
}

#[test]
fn torus_counts_and_shape() {
    let (inner, outer) = (0.275f32, 0.85f32);
    let t = torus(inner, outer, 10, 15);
    assert_eq!(t.positions.len(), 10 * 15);
    assert_eq!(strips(&t), (10, 32));
    for (p, n) in t.positions.iter().zip(&t.normals) {
        // Distance from the centre-line circle of radius `outer` in the xy-plane.
        let rho = ((p[0] * p[0] + p[1] * p[1]) as f64).sqrt();
        let d = ((rho - outer as f64).powi(2) + (p[2] as f64).powi(2)).sqrt();
        assert!((d - inner as f64).abs() < 1e-6, "{p:?}");
        assert!((len(*n) - 1.0).abs() < 1e-6);
    }
    // Vertex 0: ring 0, side 0, on the outer equator.
    assert_eq!(t.positions[0], [outer + inner, 0.0, 0.0]);
    let (ccw, cw) = winding(&t);
    assert_eq!((ccw, cw), (10 * 30, 0));
}

#[test]
fn cone_counts_and_normals() {
    let c = cone(1.0, 2.0, 12, 4);
    // slices·(stacks + 2) + 1 vertices; stacks + 1 strips (the base cap first).
    assert_eq!(c.positions.len(), 12 * 6 + 1);
    assert_eq!(strips(&c), (5, 26));
    assert_eq!(c.positions[0], [0.0, 0.0, 0.0]);
    assert_eq!(c.normals[0], [0.0, 0.0, -1.0]);
    // Side normal of slice 0: (h, 0, r)/√(h² + r²) = (2, 0, 1)/√5.
    let side = c.normals[13].map(f64::from);
    let r5 = 5f64.sqrt();
    assert!(
        (side[0] - 2.0 / r5).abs() < 1e-6
            && side[1].abs() < 1e-9
            && (side[2] - 1.0 / r5).abs() < 1e-6
    );
    // The last ring collapses onto the apex (0, 0, 2), up to float accumulation.
    for p in &c.positions[c.positions.len() - 12..] {
        assert!(
            len([p[0], p[1], 0.0]) < 1e-6 && (p[2] - 2.0).abs() < 1e-6,
            "{p:?}"
        );
    }
    let (_, cw) = winding(&c);
    assert_eq!(cw, 0);
}

#[test]
fn cylinder_counts_and_caps() {
    let c = cylinder(0.5, 2.0, 8, 3);
    // slices·(stacks + 3) + 2 vertices; stacks + 2 strips (bottom cap, sides, top cap).
    assert_eq!(c.positions.len(), 8 * 6 + 2);
    assert_eq!(strips(&c), (5, 18));
    assert_eq!(*c.positions.last().unwrap(), [0.0, 0.0, 2.0]);
    assert_eq!(*c.normals.last().unwrap(), [0.0, 0.0, 1.0]);
    for p in &c.positions[1..c.positions.len() - 1] {
        assert!((len([p[0], p[1], 0.0]) - 0.5).abs() < 1e-6);
    }
    let (_, cw) = winding(&c);
    assert_eq!(cw, 0);
}

#[test]
fn cube_faces() {
    let c = cube(2.0);
    assert_eq!(c.positions.len(), 24);
    assert_eq!(c.triangle_count(), 12);
    // First face +z: corners (1,1,1), (−1,1,1), (−1,−1,1), (1,−1,1); split 0,1,2 / 0,2,3.
    assert_eq!(c.positions[0], [1.0, 1.0, 1.0]);
    assert_eq!(c.positions[2], [-1.0, -1.0, 1.0]);
    assert_eq!(c.normals[0], [0.0, 0.0, 1.0]);
    assert_eq!(&c.indices[..6], &[0, 1, 2, 0, 2, 3]);
    assert_eq!(c.bounds(), ([-1.0; 3], [1.0; 3]));
    assert_eq!(winding(&c), (12, 0));
}

#[test]
fn icosahedron_faces_and_unnormalised_normals() {
    let m = icosahedron();
    assert_eq!(m.positions.len(), 60);
    assert_eq!(m.triangle_count(), 20);
    for p in &m.positions {
        assert!((len(*p) - 1.0).abs() < 1e-6);
    }
    // Edge of the unit-circumradius icosahedron: a = 4/√(10 + 2√5); freeglut's normal is
    // the raw cross product, |n| = 2·area = (√3/2)·a².
    let a = 4.0 / (10.0 + 2.0 * 5f64.sqrt()).sqrt();
    let expected = 3f64.sqrt() / 2.0 * a * a;
    assert!((expected - 0.957_454).abs() < 1e-5);
    for n in &m.normals {
        assert!((len(*n) - expected).abs() < 1e-6, "{n:?}");
    }
    assert_eq!(winding(&m), (20, 0));
}

#[test]
fn plane_grid() {
    let p = plane(4.0, 4);
    assert_eq!(p.positions.len(), 25);
    assert_eq!(p.triangle_count(), 32);
    assert_eq!(p.bounds(), ([-2.0, -2.0, 0.0], [2.0, 2.0, 0.0]));
    // Vertex (i, j) = j·5 + i at (−2 + i, −2 + j).
    assert_eq!(p.positions[7], [0.0, -1.0, 0.0]);
    assert!(p.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
    assert_eq!(winding(&p), (32, 0));
    assert_eq!(
        plane(1.0, 0).triangle_count(),
        2,
        "0 subdivisions means one cell"
    );
}

#[test]
fn strip_triangles_alternate_like_gl() {
    let m = Mesh {
        positions: vec![[0.0; 3]; 5],
        normals: vec![[0.0; 3]; 5],
        indices: vec![0, 1, 2, 3, 4, 0, 1, 2, 3, 4],
        primitive: MeshPrimitive::TriangleStrips { strip_len: 5 },
        front_face_clockwise: false,
    };
    // GL 1.5 §2.6.1: triangle i of a strip is (i, i+1, i+2) for even i, (i+1, i, i+2) odd.
    assert_eq!(
        m.to_triangles(),
        vec![
            [0, 1, 2],
            [2, 1, 3],
            [2, 3, 4],
            [0, 1, 2],
            [2, 1, 3],
            [2, 3, 4]
        ]
    );
    assert_eq!(m.triangle_count(), 6);
}

#[test]
fn oversized_parameters_give_empty_meshes_instead_of_overflowing() {
    // 65536 · 65536 ring vertices exceed u32 indices.
    assert!(sphere(1.0, 65536, 65537).positions.is_empty());
    assert!(torus(0.1, 1.0, 65536, 65536).positions.is_empty());
    assert!(cone(1.0, 1.0, u32::MAX, 2).positions.is_empty());
    assert!(cylinder(1.0, 1.0, 2, u32::MAX).positions.is_empty());
    assert!(plane(1.0, u32::MAX).positions.is_empty());
}
