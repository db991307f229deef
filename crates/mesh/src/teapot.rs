//! `glutSolidTeapot` (freeglut 3.4 `fghTeaset`), built from the public-domain Newell
//! patches in `data/teapot.bpt`.
//!
//! freeglut keeps only 10 of the 32 patches (one quadrant of rim, upper body, lower body,
//! lid top, lid, bottom; one half of the handle and spout) and makes the rest by rotating
//! the evaluated vertices about the y axis (three more copies) or mirroring them in z (one
//! more copy, rows reversed so the winding is kept). The `.bpt` file holds all 32; we
//! evaluate the same 10 and copy them the same way, so vertex order, triangle order and
//! the bits of every value match freeglut. (The 10 were found by matching the corners of
//! freeglut's output patches against the `.bpt` patches: `tests/freeglut.rs`.)

use std::sync::OnceLock;

use crate::mesh::{Mesh, MeshPrimitive};

const BPT: &str = include_str!("../data/teapot.bpt");

/// Samples per patch side (`GLUT_SOLID_N_SUBDIV`): 8 × 8 vertices, 7 × 7 quads.
const N: usize = 8;

/// freeglut's vertical offset (GLUT 3.7 used 1.5): it centres the teapot on y = 0,
/// the lid knob top (z = 3.15) and bottom (z = 0) mapping to y = ±0.7875·size.
const Z_OFFSET: f32 = 1.575;

#[derive(Clone, Copy)]
enum Copies {
    /// Four copies: as is, then rotated 90°, 180°, 270° about +y.
    Rotate4,
    /// Two copies: as is, then mirrored z → −z with the rows reversed.
    Mirror2,
}

/// Which degenerate row of a patch gets a forced normal (freeglut's `normalFix`).
#[derive(Clone, Copy, PartialEq)]
enum NormalFix {
    None,
    /// Row u = 0 collapses onto the lid knob top: normal (0, 1, 0).
    Up,
    /// Row u = 0 collapses onto the bottom centre: normal (0, −1, 0).
    Down,
}

/// freeglut's 10 input patches as `.bpt` patch numbers, in freeglut's order.
const BASE_PATCHES: [(usize, Copies, NormalFix); 10] = [
    (0, Copies::Rotate4, NormalFix::None),  // rim
    (4, Copies::Rotate4, NormalFix::None),  // upper body
    (8, Copies::Rotate4, NormalFix::None),  // lower body
    (20, Copies::Rotate4, NormalFix::Up),   // lid knob
    (24, Copies::Rotate4, NormalFix::None), // lid
    (31, Copies::Rotate4, NormalFix::Down), // bottom
    (12, Copies::Mirror2, NormalFix::None), // handle, upper
    (14, Copies::Mirror2, NormalFix::None), // handle, lower
    (16, Copies::Mirror2, NormalFix::None), // spout, lower
    (18, Copies::Mirror2, NormalFix::None), // spout, tip
];

type Patch = [[f32; 3]; 16];

/// freeglut's lid knob differs from Newell's in one detail: its data come from the
/// Schneider/Kouhia "teasetorig" set, where the knob's top row is not collapsed onto a
/// single point: control points 1 and 2 of that row sit 0.002 off the axis, at
/// (0, −0.002, 3.15) and (0.002, 0, 3.15). This moves lid-knob vertices by up to 4e-4·size
/// and tilts their normals by up to 0.002, so we apply it to `.bpt` patch 20.
const KNOB_TOP_ROW_OFFSETS: [(usize, [f32; 3]); 2] =
    [(1, [0.0, -0.002, 3.15]), (2, [0.002, 0.0, 3.15])];

/// The `.bpt` patch whose top row gets [`KNOB_TOP_ROW_OFFSETS`].
const KNOB_PATCH: usize = 20;

/// The 32 patches of `data/teapot.bpt` ("N", then per patch "3 3" and 16 points).
fn bpt_patches() -> Option<&'static [Patch]> {
    static PATCHES: OnceLock<Option<Vec<Patch>>> = OnceLock::new();
    PATCHES.get_or_init(|| parse_bpt(BPT)).as_deref()
}

pub(crate) fn parse_bpt(text: &str) -> Option<Vec<Patch>> {
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let count: usize = lines.next()?.parse().ok()?;
    let mut patches = Vec::with_capacity(count);
    for _ in 0..count {
        let degrees: Vec<&str> = lines.next()?.split_whitespace().collect();
        if degrees != ["3", "3"] {
            return None;
        }
        let mut patch = [[0.0f32; 3]; 16];
        for point in &mut patch {
            let mut it = lines.next()?.split_whitespace().map(str::parse::<f32>);
            for c in point.iter_mut() {
                *c = it.next()?.ok()?;
            }
        }
        patches.push(patch);
    }
    Some(patches)
}

/// Cubic Bernstein weights and their derivatives at the N sample points s/(N−1),
/// written with freeglut's single-precision operation order.
fn bernstein() -> ([[f32; 4]; N], [[f32; 4]; N]) {
    let mut b0 = [[0.0f32; 4]; N];
    let mut b1 = [[0.0f32; 4]; N];
    for s in 0..N {
        let x = s as f32 / (N as f32 - 1.0);
        let inv = 1.0 - x;
        let inv2 = inv * inv;
        let x2 = x * x;
        b0[s] = [inv * inv2, 3.0 * x * inv2, 3.0 * x2 * inv, x * x2];
        b1[s] = [
            -3.0 * inv2,
            3.0 * inv2 - 6.0 * x * inv,
            6.0 * x * inv - 3.0 * x2,
            3.0 * x2,
        ];
    }
    (b0, b1)
}

fn mul_add(acc: &mut [f32; 3], w: f32, v: &[f32; 3]) {
    for k in 0..3 {
        acc[k] += w * v[k];
    }
}

/// Evaluates one patch (control points already in GL space) on the N × N grid:
/// vertex (u, v) at u·N + v, u running over the control rows. Normal = ∂P/∂v × ∂P/∂u,
/// normalised; at the collapsed rows it is NaN until [`NormalFix`] replaces it.
fn eval_patch(
    cp: &[[[f32; 3]; 4]; 4],
    b0: &[[f32; 4]; N],
    b1: &[[f32; 4]; N],
    verts: &mut Vec<[f32; 3]>,
    norms: &mut Vec<[f32; 3]>,
) {
    for u in 0..N {
        for v in 0..N {
            let mut pos = [0.0f32; 3];
            let mut dv = [0.0f32; 3];
            let mut du = [0.0f32; 3];
            for i in 0..4 {
                let mut row = [0.0f32; 3];
                let mut row_dv = [0.0f32; 3];
                for j in 0..4 {
                    mul_add(&mut row, b0[v][j], &cp[i][j]);
                    mul_add(&mut row_dv, b1[v][j], &cp[i][j]);
                }
                mul_add(&mut pos, b0[u][i], &row);
                mul_add(&mut dv, b0[u][i], &row_dv);
                mul_add(&mut du, b1[u][i], &row);
            }
            let mut n = [
                dv[1] * du[2] - dv[2] * du[1],
                dv[2] * du[0] - dv[0] * du[2],
                dv[0] * du[1] - dv[1] * du[0],
            ];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            for c in &mut n {
                *c /= len;
            }
            verts.push(pos);
            norms.push(n);
        }
    }
}

/// Appends the extra copies of the patch that starts at `first` (N·N values).
fn copy_patch(values: &mut Vec<[f32; 3]>, first: usize, copies: Copies) {
    let base: Vec<[f32; 3]> = values[first..first + N * N].to_vec();
    match copies {
        Copies::Rotate4 => {
            values.extend(base.iter().map(|&[x, y, z]| [z, y, -x])); // 90°
            values.extend(base.iter().map(|&[x, y, z]| [-x, y, -z])); // 180°
            values.extend(base.iter().map(|&[x, y, z]| [-z, y, x])); // 270°
        }
        Copies::Mirror2 => {
            for u in (0..N).rev() {
                values.extend(base[u * N..(u + 1) * N].iter().map(|&[x, y, z]| [x, y, -z]));
            }
        }
    }
}

/// The Newell teapot as freeglut 3.4's `glutSolidTeapot(size)` draws it: 32 patches of
/// 8 × 8 vertices (2048) and 7 × 7 × 2 triangles each (3136), as `GL_TRIANGLES`,
/// with **clockwise** front faces (`front_face_clockwise`; freeglut documents this and
/// the Red Book programs call `glFrontFace(GL_CW)`).
///
/// Newell's (x, y, z), z up, becomes (x, z − 1.575, −y)·size/2: spout along +x, lid up
/// +y, centred so y ∈ [−0.7875, 0.7875]·size. Normals are the normalised cross product of
/// the analytic partial derivatives; the rows collapsed onto the lid knob top and the
/// bottom centre get (0, 1, 0) and (0, −1, 0). Each grid quad (r, c) becomes the
/// triangles (A, B, C) and (A, C, D) with A = (r, c), B = (r+1, c), C = (r+1, c+1),
/// D = (r, c+1).
pub fn teapot(size: f32) -> Mesh {
    teapot_with_normal_size(size, size)
}

/// [`teapot`] with the normals evaluated at another size.
///
/// freeglut computes the teapot's normals once, on the first `glutSolidTeapot` call of
/// the program, and reuses them for every later size; only the positions are redone.
/// The directions are the same at any size, but the rounding differs in the last bit. To
/// match a program that draws several sizes bit for bit, pass the size of its first call
/// as `normal_size`.
pub fn teapot_with_normal_size(size: f32, normal_size: f32) -> Mesh {
    let mut mesh = build(size);
    if normal_size != size {
        mesh.normals = build(normal_size).normals;
    }
    mesh
}

fn build(size: f32) -> Mesh {
    let primitive = MeshPrimitive::Triangles;
    // The embedded data is checked by a test; should it ever fail to parse, draw nothing.
    let Some(patches) = bpt_patches() else {
        return Mesh::empty(primitive);
    };
    if patches.len() != 32 {
        return Mesh::empty(primitive);
    }
    let (b0, b1) = bernstein();
    let mut positions = Vec::with_capacity(32 * N * N);
    let mut normals = Vec::with_capacity(32 * N * N);

    for &(index, copies, fix) in &BASE_PATCHES {
        let mut points = patches[index];
        if index == KNOB_PATCH {
            for (k, p) in KNOB_TOP_ROW_OFFSETS {
                points[k] = p;
            }
        }
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (k, p) in points.iter().enumerate() {
            // freeglut folds glRotate(270°, x)·glScale(size/2)·glTranslate(0, 0, −1.575)
            // into the control points, in this operation order.
            cp[k / 4][k % 4] = [
                p[0] * size / 2.0,
                (p[2] - Z_OFFSET) * size / 2.0,
                -p[1] * size / 2.0,
            ];
        }
        let first = positions.len();
        eval_patch(&cp, &b0, &b1, &mut positions, &mut normals);
        let forced = match fix {
            NormalFix::None => None,
            NormalFix::Up => Some([0.0, 1.0, 0.0]),
            NormalFix::Down => Some([0.0, -1.0, 0.0]),
        };
        if let Some(n) = forced {
            normals[first..first + N].fill(n);
        }
        copy_patch(&mut positions, first, copies);
        copy_patch(&mut normals, first, copies);
    }

    let mut indices = Vec::with_capacity(32 * (N - 1) * (N - 1) * 6);
    for p in 0..32u32 {
        let base = p * (N * N) as u32;
        for r in 0..N as u32 - 1 {
            for c in 0..N as u32 - 1 {
                let a = base + r * N as u32 + c;
                let b = a + N as u32;
                indices.extend_from_slice(&[a, b, b + 1, a, b + 1, a + 1]);
            }
        }
    }

    Mesh {
        positions,
        normals,
        indices,
        primitive,
        front_face_clockwise: true,
    }
}
