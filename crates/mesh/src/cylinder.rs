//! `glutSolidCylinder` (freeglut 3.4 `fghGenerateCylinder` + `fghCylinder`).

use crate::circle::CircleTable;
use crate::mesh::{Mesh, MeshPrimitive, fits_u32};

/// A capped cylinder around the z axis from z = 0 to z = `height`, exactly as freeglut
/// 3.4's `glutSolidCylinder(radius, height, slices, stacks)`.
///
/// Vertices: the z = 0 cap centre and ring (normal −z), `stacks + 1` side rings (z stepped
/// by height/stacks in single precision, normals radial), the top ring again with normal
/// +z (at the accumulated z of the last side ring) and the top centre at exactly `height`:
/// `slices·(stacks + 3) + 2` in all. Drawn as `stacks + 2` triangle strips of
/// `2·(slices + 1)` indices: bottom cap, side bands, top cap.
/// `slices == 0` or `stacks == 0` gives an empty mesh, as do counts too large for
/// 32-bit indices.
pub fn cylinder(radius: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    let strip_len = (slices as usize + 1) * 2;
    let primitive = MeshPrimitive::TriangleStrips { strip_len };
    let (sl, st) = (u64::from(slices), u64::from(stacks));
    if slices == 0 || stacks == 0 || !fits_u32(sl * (st + 3) + 2, (sl + 1) * 2 * (st + 2)) {
        return Mesh::empty(primitive);
    }
    let (slices_n, stacks_n) = (slices as usize, stacks as usize);
    let vertex_count = slices_n * (stacks_n + 3) + 2;
    let circle = CircleTable::new(-i64::from(slices), false);
    let z_step = height / stacks as f32;

    let mut positions = Vec::with_capacity(vertex_count);
    let mut normals = Vec::with_capacity(vertex_count);
    let mut z = 0.0f32;
    positions.push([0.0, 0.0, 0.0]);
    normals.push([0.0, 0.0, -1.0]);
    for j in 0..slices_n {
        positions.push([circle.cos[j] * radius, circle.sin[j] * radius, z]);
        normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks_n {
        for j in 0..slices_n {
            positions.push([circle.cos[j] * radius, circle.sin[j] * radius, z]);
            normals.push([circle.cos[j], circle.sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices_n {
        positions.push([circle.cos[j] * radius, circle.sin[j] * radius, z]);
        normals.push([0.0, 0.0, 1.0]);
    }
    positions.push([0.0, 0.0, height]);
    normals.push([0.0, 0.0, 1.0]);

    let top_centre = (vertex_count - 1) as u32;
    let mut indices = Vec::with_capacity(strip_len * (stacks_n + 2));
    for j in 0..slices {
        indices.extend_from_slice(&[0, j + 1]);
    }
    indices.extend_from_slice(&[0, 1]);
    for i in 0..stacks {
        let lower = 1 + (i + 1) * slices;
        for j in 0..slices {
            indices.extend_from_slice(&[lower + j, lower + j + slices]);
        }
        indices.extend_from_slice(&[lower, lower + slices]);
    }
    let top_ring = 1 + (stacks + 2) * slices;
    for j in 0..slices {
        indices.extend_from_slice(&[top_ring + j, top_centre]);
    }
    indices.extend_from_slice(&[top_ring, top_centre]);

    Mesh {
        positions,
        normals,
        indices,
        primitive,
        front_face_clockwise: false,
    }
}
