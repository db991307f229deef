//! The indexed mesh every generator returns.

/// How the index list of a [`Mesh`] is assembled into triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshPrimitive {
    /// `GL_TRIANGLES`: every three indices form one triangle.
    Triangles,
    /// A run of `GL_TRIANGLE_STRIP`s, each exactly `strip_len` indices long, drawn one
    /// after the other (freeglut issues one `glDrawElements` call per strip). The index
    /// list length is a multiple of `strip_len`.
    TriangleStrips {
        /// Indices per strip.
        strip_len: usize,
    },
}

/// An indexed mesh ready for `glDrawElements`-style drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// Object-space vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// One normal per position (not necessarily unit length: freeglut's polyhedra
    /// carry unnormalised face normals, see [`crate::icosahedron`]).
    pub normals: Vec<[f32; 3]>,
    /// Indices into `positions`/`normals`, assembled according to `primitive`.
    pub indices: Vec<u32>,
    /// How `indices` form triangles.
    pub primitive: MeshPrimitive,
    /// True when the front faces wind clockwise in window space (the GLUT teapot:
    /// draw it with `glFrontFace(GL_CW)`); false for the usual counter-clockwise.
    pub front_face_clockwise: bool,
}

/// Whether a generator's output fits 32-bit indices. Generators return an empty mesh
/// instead of overflowing (freeglut itself uses 16-bit indices and silently wraps past
/// 65535 vertices; we do not reproduce that).
pub(crate) fn fits_u32(vertex_count: u64, index_count: u64) -> bool {
    vertex_count <= u64::from(u32::MAX) && index_count <= u64::from(u32::MAX)
}

impl Mesh {
    /// A mesh with nothing in it (what freeglut draws for degenerate parameters).
    pub fn empty(primitive: MeshPrimitive) -> Mesh {
        Mesh {
            positions: Vec::new(),
            normals: Vec::new(),
            indices: Vec::new(),
            primitive,
            front_face_clockwise: false,
        }
    }

    /// The number of triangles GL assembles from this mesh, degenerate ones included
    /// (a strip of n indices gives n − 2 triangles; the pole strips of the sphere, cone
    /// and cylinder contain zero-area triangles that produce no fragments).
    pub fn triangle_count(&self) -> usize {
        match self.primitive {
            MeshPrimitive::Triangles => self.indices.len() / 3,
            MeshPrimitive::TriangleStrips { strip_len } => {
                if strip_len < 3 {
                    return 0;
                }
                (self.indices.len() / strip_len) * (strip_len - 2)
            }
        }
    }

    /// Every triangle GL assembles, in drawing order, with the vertex order GL uses
    /// for facing (GL 1.5 §2.6.1: strip triangle i uses vertices i, i+1, i+2 when i is
    /// even and i+1, i, i+2 when i is odd, so all triangles of a strip wind alike).
    pub fn to_triangles(&self) -> Vec<[u32; 3]> {
        let mut out = Vec::with_capacity(self.triangle_count());
        match self.primitive {
            MeshPrimitive::Triangles => {
                for t in self.indices.chunks_exact(3) {
                    out.push([t[0], t[1], t[2]]);
                }
            }
            MeshPrimitive::TriangleStrips { strip_len } => {
                if strip_len < 3 {
                    return out;
                }
                for strip in self.indices.chunks_exact(strip_len) {
                    for i in 0..strip_len - 2 {
                        if i % 2 == 0 {
                            out.push([strip[i], strip[i + 1], strip[i + 2]]);
                        } else {
                            out.push([strip[i + 1], strip[i], strip[i + 2]]);
                        }
                    }
                }
            }
        }
        out
    }

    /// Axis-aligned bounds (min, max) of the positions; all zeros for an empty mesh.
    pub fn bounds(&self) -> ([f32; 3], [f32; 3]) {
        let Some(first) = self.positions.first() else {
            return ([0.0; 3], [0.0; 3]);
        };
        let mut lo = *first;
        let mut hi = *first;
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (lo, hi)
    }
}
