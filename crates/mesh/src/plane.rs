//! A subdivided square, for floors under spot lights.

use crate::mesh::{Mesh, MeshPrimitive, fits_u32};

/// A square of side `size` in the z = 0 plane centred on the origin, facing +z (all
/// normals (0, 0, 1), triangles counter-clockwise seen from +z), split into
/// `subdivisions × subdivisions` cells (0 is treated as 1) of two triangles each.
///
/// Per-vertex lighting only samples at vertices, so a spot light's cone shows up on a
/// floor only if the floor has enough vertices: subdivide generously.
///
/// Vertex (i, j) — column i along x, row j along y, both 0..=n — has index j·(n + 1) + i
/// and position (−size/2 + size·i/n, −size/2 + size·j/n, 0). Cell (i, j) gives triangles
/// (a, b, c) and (a, c, d) with a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1).
/// To lay it on the floor (y up), rotate by −90° about x. Grids too large for 32-bit
/// indices give an empty mesh.
pub fn plane(size: f32, subdivisions: u32) -> Mesh {
    let n = subdivisions.max(1);
    let side = u64::from(n) + 1;
    if !fits_u32(
        side.saturating_mul(side),
        u64::from(n).saturating_mul(u64::from(n) * 6),
    ) {
        return Mesh::empty(MeshPrimitive::Triangles);
    }
    let side = n as usize + 1;
    let mut positions = Vec::with_capacity(side * side);
    for j in 0..=n {
        for i in 0..=n {
            let x = -0.5 * size + size * (i as f32 / n as f32);
            let y = -0.5 * size + size * (j as f32 / n as f32);
            positions.push([x, y, 0.0]);
        }
    }
    let normals = vec![[0.0, 0.0, 1.0]; positions.len()];
    let mut indices = Vec::with_capacity(n as usize * n as usize * 6);
    let row = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            let (b, c, d) = (a + 1, a + row + 1, a + row);
            indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    Mesh {
        positions,
        normals,
        indices,
        primitive: MeshPrimitive::Triangles,
        front_face_clockwise: false,
    }
}
