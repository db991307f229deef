//! Primitive assembly: how each glBegin mode becomes points, lines and triangles (§2.6.1).
//!
//! Mesa llvmpipe (Gallium draw module, draw_decompose_tmp.h with last_vertex_last, and the
//! same order in lp_setup_vbuf.c) emits, with 0-based vertex numbers:
//!
//! | mode           | primitive k                                  | edges drawn in LINE mode |
//! |----------------|----------------------------------------------|--------------------------|
//! | TRIANGLES      | (3k, 3k+1, 3k+2)                             | all                      |
//! | TRIANGLE_STRIP | k even: (k, k+1, k+2); k odd: (k+1, k, k+2)  | all                      |
//! | TRIANGLE_FAN   | (0, k+1, k+2)                                | all                      |
//! | QUADS          | (4k, 4k+1, 4k+3), (4k+1, 4k+2, 4k+3)         | e0,e2 / e0,e1            |
//! | QUAD_STRIP     | (2k+2, 2k, 2k+3), (2k, 2k+1, 2k+3)           | e0,e2 / e0,e1            |
//! | POLYGON        | (k+1, k+2, 0)                                | outer edges only         |
//! | LINES          | (2k, 2k+1)                                   |                          |
//! | LINE_STRIP     | (k, k+1)                                     |                          |
//! | LINE_LOOP      | (k, k+1), then (n−1, 0)                       |                          |
//!
//! The last vertex of every emitted primitive is its provoking vertex, which is exactly
//! Table 2.12 (GL_POLYGON's first vertex is placed last). Quads are split along the
//! diagonal from their 2nd to their 4th vertex (1–3 for QUADS, 2k–2k+3 for QUAD_STRIP).
//! Incomplete trailing primitives are ignored.

use glimmer_state::PrimitiveMode;

/// Edge k of a triangle runs from its vertex k to vertex (k+1) mod 3.
pub const EDGE_0: u8 = 1;
pub const EDGE_1: u8 = 2;
pub const EDGE_2: u8 = 4;
pub const EDGE_ALL: u8 = EDGE_0 | EDGE_1 | EDGE_2;

/// One assembled primitive, as positions within the batch (before index lookup).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assembled {
    Point(usize),
    /// `v[1]` is the provoking vertex.
    Line([usize; 2]),
    /// `v[2]` is the provoking vertex; `edges` says which edges belong to the original
    /// polygon's boundary (bit k = edge from `v[k]` to `v[k+1]`).
    Triangle {
        v: [usize; 3],
        edges: u8,
    },
}

impl Assembled {
    /// The same primitive with every vertex position moved by `by`.
    #[inline]
    pub fn offset(self, by: usize) -> Self {
        match self {
            Assembled::Point(a) => Assembled::Point(a + by),
            Assembled::Line([a, b]) => Assembled::Line([a + by, b + by]),
            Assembled::Triangle {
                v: [a, b, c],
                edges,
            } => Assembled::Triangle {
                v: [a + by, b + by, c + by],
                edges,
            },
        }
    }
}

/// QUADS split along the 1st–3rd vertex diagonal: (4k, 4k+1, 4k+2), (4k, 4k+2, 4k+3).
///
/// Mesa llvmpipe uses this split, instead of the one of [`assemble`], for smooth-shaded
/// non-indexed quads that reach its rasterizer without the draw pipeline
/// (lp_setup_draw_arrays tries to draw each quad as a rectangle); see `draw`. The provoking
/// vertex is not kept (it only happens without flat shading).
#[inline(always)]
pub fn assemble_quads_split_02(count: usize, mut emit: impl FnMut(Assembled)) {
    let mut i = 0;
    while i + 3 < count {
        emit(Assembled::Triangle {
            v: [i, i + 1, i + 2],
            edges: EDGE_0 | EDGE_1,
        });
        emit(Assembled::Triangle {
            v: [i, i + 2, i + 3],
            edges: EDGE_1 | EDGE_2,
        });
        i += 4;
    }
}

/// QUAD_STRIP with each quad's two triangles in the other order: (2k, 2k+1, 2k+3), then
/// (2k+2, 2k, 2k+3). Mesa llvmpipe's rasterizer front end (lp_setup_vbuf.c) emits this
/// order when the draw pipeline is not needed; it only shows where the halves of a
/// self-overlapping quad overlap (blending, depth ties). Measured with OSMesa.
#[inline(always)]
pub fn assemble_quad_strip_unclipped(count: usize, mut emit: impl FnMut(Assembled)) {
    let mut i = 0;
    while i + 3 < count {
        emit(Assembled::Triangle {
            v: [i, i + 1, i + 3],
            edges: EDGE_0 | EDGE_1,
        });
        emit(Assembled::Triangle {
            v: [i + 2, i, i + 3],
            edges: EDGE_0 | EDGE_2,
        });
        i += 2;
    }
}

/// Calls `emit` for every primitive that `count` vertices of `mode` make, in Mesa's order.
#[inline(always)]
pub fn assemble(mode: PrimitiveMode, count: usize, mut emit: impl FnMut(Assembled)) {
    use Assembled::*;
    match mode {
        PrimitiveMode::Points => (0..count).for_each(|i| emit(Point(i))),
        PrimitiveMode::Lines => {
            let mut i = 0;
            while i + 1 < count {
                emit(Line([i, i + 1]));
                i += 2;
            }
        }
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            if count >= 2 {
                for i in 1..count {
                    emit(Line([i - 1, i]));
                }
                // §2.6.1: the loop closes with (last, first); its provoking vertex is the first.
                if mode == PrimitiveMode::LineLoop {
                    emit(Line([count - 1, 0]));
                }
            }
        }
        PrimitiveMode::Triangles => {
            let mut i = 0;
            while i + 2 < count {
                emit(Triangle {
                    v: [i, i + 1, i + 2],
                    edges: EDGE_ALL,
                });
                i += 3;
            }
        }
        PrimitiveMode::TriangleStrip => {
            for i in 0..count.saturating_sub(2) {
                // Odd triangles swap their first two vertices, keeping the winding and the
                // last (provoking) vertex i+2.
                let v = if i & 1 == 1 {
                    [i + 1, i, i + 2]
                } else {
                    [i, i + 1, i + 2]
                };
                emit(Triangle { v, edges: EDGE_ALL });
            }
        }
        PrimitiveMode::TriangleFan => {
            for i in 0..count.saturating_sub(2) {
                emit(Triangle {
                    v: [0, i + 1, i + 2],
                    edges: EDGE_ALL,
                });
            }
        }
        PrimitiveMode::Quads => {
            let mut i = 0;
            while i + 3 < count {
                emit(Triangle {
                    v: [i, i + 1, i + 3],
                    edges: EDGE_0 | EDGE_2,
                });
                emit(Triangle {
                    v: [i + 1, i + 2, i + 3],
                    edges: EDGE_0 | EDGE_1,
                });
                i += 4;
            }
        }
        PrimitiveMode::QuadStrip => {
            let mut i = 0;
            while i + 3 < count {
                emit(Triangle {
                    v: [i + 2, i, i + 3],
                    edges: EDGE_0 | EDGE_2,
                });
                emit(Triangle {
                    v: [i, i + 1, i + 3],
                    edges: EDGE_0 | EDGE_1,
                });
                i += 2;
            }
        }
        PrimitiveMode::Polygon => {
            if count >= 3 {
                for i in 0..count - 2 {
                    // Edge 0 (k+1 → k+2) is always a polygon edge; the first triangle also
                    // owns 0 → 1 (its edge 2), the last one n−1 → 0 (its edge 1).
                    let mut edges = EDGE_0;
                    if i == 0 {
                        edges |= EDGE_2;
                    }
                    if i + 3 == count {
                        edges |= EDGE_1;
                    }
                    emit(Triangle {
                        v: [i + 1, i + 2, 0],
                        edges,
                    });
                }
            }
        }
    }
}
