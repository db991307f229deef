//! `glutSolidSphere` (freeglut 3.4 `fghGenerateSphere` + `fghSphere`).

use crate::circle::CircleTable;
use crate::mesh::{Mesh, MeshPrimitive, fits_u32};

/// A sphere of `radius` around the origin with its poles on the z axis, exactly as
/// freeglut 3.4's `glutSolidSphere(radius, slices, stacks)` draws it.
///
/// Vertices: the +z pole, then `stacks − 1` rings from top to bottom (ring i at polar
/// angle πi/stacks, slices walking clockwise seen from +z, i.e. angle −2πj/slices), then
/// the −z pole: `slices·(stacks − 1) + 2` in all. Normals are the unit directions.
/// Drawn as `stacks` triangle strips of `2·(slices + 1)` indices; the two pole strips
/// repeat the pole vertex, so every other triangle in them has zero area.
/// `slices == 0` or `stacks < 2` gives an empty mesh (freeglut draws nothing), as do
/// counts too large for 32-bit indices.
pub fn sphere(radius: f32, slices: u32, stacks: u32) -> Mesh {
    let strip_len = (slices as usize + 1) * 2;
    let primitive = MeshPrimitive::TriangleStrips { strip_len };
    let (sl, st) = (u64::from(slices), u64::from(stacks));
    if slices == 0 || stacks < 2 || !fits_u32(sl * (st - 1) + 2, (sl + 1) * 2 * st) {
        return Mesh::empty(primitive);
    }
    let (slices_n, stacks_n) = (slices as usize, stacks as usize);
    let vertex_count = slices_n * (stacks_n - 1) + 2;
    let around = CircleTable::new(-i64::from(slices), false);
    let polar = CircleTable::new(i64::from(stacks), true);

    let mut positions = Vec::with_capacity(vertex_count);
    let mut normals = Vec::with_capacity(vertex_count);
    positions.push([0.0, 0.0, radius]);
    normals.push([0.0, 0.0, 1.0]);
    for i in 1..stacks_n {
        for j in 0..slices_n {
            let x = around.cos[j] * polar.sin[i];
            let y = around.sin[j] * polar.sin[i];
            let z = polar.cos[i];
            positions.push([x * radius, y * radius, z * radius]);
            normals.push([x, y, z]);
        }
    }
    positions.push([0.0, 0.0, -radius]);
    normals.push([0.0, 0.0, -1.0]);

    let slices = slices_n as u32;
    let bottom = (vertex_count - 1) as u32;
    let mut indices = Vec::with_capacity(strip_len * stacks_n);
    // Top cap: ring vertex, pole, ring vertex, pole, ... closing on the first slice.
    for j in 0..slices {
        indices.extend_from_slice(&[j + 1, 0]);
    }
    indices.extend_from_slice(&[1, 0]);
    // Middle bands: lower ring vertex first, then the upper one.
    for i in 0..stacks - 2 {
        let upper = 1 + i * slices;
        for j in 0..slices {
            indices.extend_from_slice(&[upper + j + slices, upper + j]);
        }
        indices.extend_from_slice(&[upper + slices, upper]);
    }
    // Bottom cap: pole, ring vertex, ...
    let last_ring = 1 + (stacks - 2) * slices;
    for j in 0..slices {
        indices.extend_from_slice(&[bottom, last_ring + j]);
    }
    indices.extend_from_slice(&[bottom, last_ring]);

    Mesh {
        positions,
        normals,
        indices,
        primitive,
        front_face_clockwise: false,
    }
}
