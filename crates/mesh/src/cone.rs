//! `glutSolidCone` (freeglut 3.4 `fghGenerateCone` + `fghCone`).

use crate::circle::CircleTable;
use crate::mesh::{Mesh, MeshPrimitive, fits_u32};

/// A cone standing on the z = 0 plane with its apex at (0, 0, `height`), base radius
/// `base`, exactly as freeglut 3.4's `glutSolidCone(base, height, slices, stacks)`,
/// base cap included.
///
/// Vertices: the base centre, a base ring with normal −z (for the cap), then `stacks + 1`
/// side rings from z = 0 up to the apex (radius and z stepped by base/stacks and
/// height/stacks, accumulated in single precision; the last ring collapses onto the apex)
/// with side normals (cos·h, sin·h, r)/√(h² + r²): `slices·(stacks + 2) + 1` in all.
/// Drawn as `stacks + 1` triangle strips of `2·(slices + 1)` indices: the cap first.
/// `slices == 0` or `stacks == 0` gives an empty mesh, as do counts too large for
/// 32-bit indices.
pub fn cone(base: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    let strip_len = (slices as usize + 1) * 2;
    let primitive = MeshPrimitive::TriangleStrips { strip_len };
    let (sl, st) = (u64::from(slices), u64::from(stacks));
    if slices == 0 || stacks == 0 || !fits_u32(sl * (st + 2) + 1, (sl + 1) * 2 * (st + 1)) {
        return Mesh::empty(primitive);
    }
    let (slices_n, stacks_n) = (slices as usize, stacks as usize);
    let vertex_count = slices_n * (stacks_n + 2) + 1;
    let circle = CircleTable::new(-i64::from(slices), false);

    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    // freeglut: (GLfloat)(height / sqrt(height*height + base*base)), the sum in float,
    // the square root and division in double.
    let hyp = f64::from(height * height + base * base).sqrt();
    let cos_n = (f64::from(height) / hyp) as f32;
    let sin_n = (f64::from(base) / hyp) as f32;

    let mut positions = Vec::with_capacity(vertex_count);
    let mut normals = Vec::with_capacity(vertex_count);
    let mut z = 0.0f32;
    let mut r = base;
    positions.push([0.0, 0.0, z]);
    normals.push([0.0, 0.0, -1.0]);
    for j in 0..slices_n {
        positions.push([circle.cos[j] * r, circle.sin[j] * r, z]);
        normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks_n {
        for j in 0..slices_n {
            positions.push([circle.cos[j] * r, circle.sin[j] * r, z]);
            normals.push([circle.cos[j] * cos_n, circle.sin[j] * cos_n, sin_n]);
        }
        z += z_step;
        r -= r_step;
    }

    let mut indices = Vec::with_capacity(strip_len * (stacks_n + 1));
    // Base cap: centre, ring vertex, centre, ...
    for j in 0..slices {
        indices.extend_from_slice(&[0, j + 1]);
    }
    indices.extend_from_slice(&[0, 1]);
    // Side bands, bottom up: lower ring vertex first.
    for i in 0..stacks {
        let lower = 1 + (i + 1) * slices;
        for j in 0..slices {
            indices.extend_from_slice(&[lower + j, lower + j + slices]);
        }
        indices.extend_from_slice(&[lower, lower + slices]);
    }

    Mesh {
        positions,
        normals,
        indices,
        primitive,
        front_face_clockwise: false,
    }
}
