//! `glutSolidTorus` (freeglut 3.4 `fghGenerateTorus` + `fghTorus`).

use crate::circle::CircleTable;
use crate::mesh::{Mesh, MeshPrimitive, fits_u32};

/// A torus around the z axis with tube radius `inner` and centre-line radius `outer`,
/// exactly as freeglut 3.4's `glutSolidTorus(inner, outer, sides, rings)`.
///
/// Vertex `ring·sides + side` sits at ring angle ψ = 2π·ring/rings (counter-clockwise
/// about +z) and tube angle φ = −2π·side/sides:
/// (cos ψ·(outer + cos φ·inner), sin ψ·(outer + cos φ·inner), sin φ·inner), normal
/// (cos ψ cos φ, sin ψ cos φ, sin φ); `sides·rings` vertices. Drawn as `sides` triangle
/// strips (one per tube side, running once around the ring direction) of
/// `2·(rings + 1)` indices. `sides < 2` or `rings < 2` gives an empty mesh, as do
/// counts too large for 32-bit indices.
pub fn torus(inner: f32, outer: f32, sides: u32, rings: u32) -> Mesh {
    let strip_len = (rings as usize + 1) * 2;
    let primitive = MeshPrimitive::TriangleStrips { strip_len };
    let (si, ri) = (u64::from(sides), u64::from(rings));
    if sides < 2 || rings < 2 || !fits_u32(si * ri, (ri + 1) * 2 * si) {
        return Mesh::empty(primitive);
    }
    let (sides_n, rings_n) = (sides as usize, rings as usize);
    let ring_circle = CircleTable::new(i64::from(rings), false);
    let tube_circle = CircleTable::new(-i64::from(sides), false);

    let mut positions = Vec::with_capacity(sides_n * rings_n);
    let mut normals = Vec::with_capacity(sides_n * rings_n);
    for j in 0..rings_n {
        let (sin_psi, cos_psi) = (ring_circle.sin[j], ring_circle.cos[j]);
        for i in 0..sides_n {
            let (sin_phi, cos_phi) = (tube_circle.sin[i], tube_circle.cos[i]);
            let dist = outer + cos_phi * inner;
            positions.push([cos_psi * dist, sin_psi * dist, sin_phi * inner]);
            normals.push([cos_psi * cos_phi, sin_psi * cos_phi, sin_phi]);
        }
    }

    let mut indices = Vec::with_capacity(strip_len * sides_n);
    for i in 0..sides {
        // The neighbour side, wrapping from the last side back to side 0.
        let next = if i == sides - 1 { 0 } else { i + 1 };
        for j in 0..rings {
            indices.extend_from_slice(&[j * sides + i, j * sides + next]);
        }
        indices.extend_from_slice(&[i, next]);
    }

    Mesh {
        positions,
        normals,
        indices,
        primitive,
        front_face_clockwise: false,
    }
}
