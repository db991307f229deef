//! `glutSolidCube` (freeglut 3.4 `fghCube`).

use crate::mesh::{Mesh, MeshPrimitive};

/// Corner sign patterns of the unit cube, numbered as freeglut numbers them.
const CORNERS: [[f32; 3]; 8] = [
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, -1.0],
];

/// The six faces in freeglut's order: outward normal and the four corners
/// counter-clockwise seen from outside.
const FACES: [([f32; 3], [usize; 4]); 6] = [
    ([0.0, 0.0, 1.0], [0, 1, 2, 3]),
    ([1.0, 0.0, 0.0], [0, 3, 4, 5]),
    ([0.0, 1.0, 0.0], [0, 5, 6, 1]),
    ([-1.0, 0.0, 0.0], [1, 6, 7, 2]),
    ([0.0, -1.0, 0.0], [7, 4, 3, 2]),
    ([0.0, 0.0, -1.0], [4, 7, 6, 5]),
];

/// An axis-aligned cube of edge `size` centred on the origin, exactly as freeglut 3.4's
/// `glutSolidCube(size)`: 24 vertices (4 per face, carrying the face normal), each face
/// split into the triangles (0, 1, 2) and (0, 2, 3), drawn as `GL_TRIANGLES`.
pub fn cube(size: f32) -> Mesh {
    let mut positions = Vec::with_capacity(24);
    let mut normals = Vec::with_capacity(24);
    let mut indices = Vec::with_capacity(36);
    for (face, (normal, corners)) in FACES.iter().enumerate() {
        for &c in corners {
            // freeglut scales its ±0.5 table by size.
            let p = CORNERS[c];
            positions.push([
                size * (0.5 * p[0]),
                size * (0.5 * p[1]),
                size * (0.5 * p[2]),
            ]);
            normals.push(*normal);
        }
        let first = face as u32 * 4;
        indices.extend_from_slice(&[first, first + 1, first + 2, first, first + 2, first + 3]);
    }
    Mesh {
        positions,
        normals,
        indices,
        primitive: MeshPrimitive::Triangles,
        front_face_clockwise: false,
    }
}
