//! `glutSolidIcosahedron` (freeglut 3.4 `fghIcosahedron`).

use crate::mesh::{Mesh, MeshPrimitive};

/// Faces as vertex numbers (see [`vertex`]), counter-clockwise from outside, in
/// freeglut's order: five around vertex 0, ten in the band, five around vertex 11.
const FACES: [[usize; 3]; 20] = [
    [0, 1, 2],
    [0, 2, 3],
    [0, 3, 4],
    [0, 4, 5],
    [0, 5, 1],
    [1, 8, 2],
    [2, 7, 3],
    [3, 6, 4],
    [4, 10, 5],
    [5, 9, 1],
    [1, 9, 8],
    [2, 8, 7],
    [3, 7, 6],
    [4, 6, 10],
    [5, 10, 9],
    [11, 9, 10],
    [11, 8, 9],
    [11, 7, 8],
    [11, 6, 7],
    [11, 10, 6],
];

/// Rounding noise of the trigonometry (sin 180° = 1.2e-16) to exact zero, as in
/// freeglut's tables.
fn snap(v: f64) -> f64 {
    if v.abs() < 1e-12 { 0.0 } else { v }
}

/// Vertex `k` of the unit-circumradius icosahedron with two vertices on the x axis:
/// 0 = (1, 0, 0), 11 = (−1, 0, 0); 1..=5 on the ring x = 1/√5, radius 2/√5 at angles
/// 0°, 72°, 144°, 216°, 288° in the yz-plane (y = r cos θ, z = r sin θ); 6..=10 on the ring
/// x = −1/√5 at 180°, 108°, 36°, −36°, −108°.
fn vertex(k: usize) -> [f64; 3] {
    let x = 1.0 / 5f64.sqrt();
    let r = 2.0 / 5f64.sqrt();
    let ring = |x: f64, degrees: f64| {
        let t = degrees.to_radians();
        [x, snap(r * t.cos()), snap(r * t.sin())]
    };
    match k {
        0 => [1.0, 0.0, 0.0],
        1..=5 => ring(x, 72.0 * (k - 1) as f64),
        6..=10 => ring(-x, [180.0, 108.0, 36.0, -36.0, -108.0][k - 6]),
        _ => [-1.0, 0.0, 0.0],
    }
}

/// The regular icosahedron of circumradius 1 centred on the origin, exactly as freeglut
/// 3.4's `glutSolidIcosahedron()`: 60 unshared vertices (3 per face) drawn as
/// `GL_TRIANGLES` (freeglut uses `glDrawArrays`; the indices here are simply 0..60).
///
/// The normals are freeglut's: the face cross product (v1 − v0) × (v2 − v0) *without*
/// normalisation, length 2·area = 0.9575 (lightlab.c enables `GL_NORMALIZE` for it).
pub fn icosahedron() -> Mesh {
    let mut positions = Vec::with_capacity(60);
    let mut normals = Vec::with_capacity(60);
    for face in FACES {
        let [a, b, c] = face.map(vertex);
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ]
        .map(snap);
        for v in [a, b, c] {
            positions.push(v.map(|c| c as f32));
            normals.push(n.map(|c| c as f32));
        }
    }
    let indices = (0..60).collect();
    Mesh {
        positions,
        normals,
        indices,
        primitive: MeshPrimitive::Triangles,
        front_face_clockwise: false,
    }
}
