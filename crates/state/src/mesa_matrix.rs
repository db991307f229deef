//! A matrix that keeps its inverse the way Mesa 22.3.6 does (src/mesa/math/m_matrix.c).
//!
//! Mesa does not invert a matrix with one general routine: every matrix carries flags saying
//! which operations built it (rotation, translation, scale, perspective, a loaded or
//! multiplied general matrix), and when the matrix is next *analysed* (at a draw, at
//! glPushMatrix, at glClipPlane, ...) the flags and the values give it a type — identity, 2-D or
//! 3-D without rotation, 2-D, 3-D, perspective, general — and the inverse is computed by a
//! routine for that type (a transpose for a rotation, reciprocals for a scale, a 3×3 adjugate,
//! Gauss–Jordan elimination with partial pivoting). Each rounds differently, and the user clip
//! planes are transformed by these inverses (the eye plane by the modelview's at glClipPlane, the
//! clip-space plane by the projection's), so the planes llvmpipe clips against are only
//! reproduced bit for bit with the same routines and the same flag bookkeeping, written here
//! from Mesa's documented behaviour.

use glam::Mat4;

/// Operation flags (which kinds of transformation were multiplied in).
pub const FLAG_GENERAL: u32 = 0x1;
pub const FLAG_ROTATION: u32 = 0x2;
pub const FLAG_TRANSLATION: u32 = 0x4;
pub const FLAG_UNIFORM_SCALE: u32 = 0x8;
pub const FLAG_GENERAL_SCALE: u32 = 0x10;
pub const FLAG_GENERAL_3D: u32 = 0x20;
pub const FLAG_PERSPECTIVE: u32 = 0x40;
pub const FLAG_SINGULAR: u32 = 0x80;
/// The type must be recomputed from the flags (or from scratch with [`DIRTY_FLAGS`]).
pub const DIRTY_TYPE: u32 = 0x100;
/// The flags are unknown (a loaded or multiplied general matrix): recompute them from the values.
pub const DIRTY_FLAGS: u32 = 0x200;
pub const DIRTY_INVERSE: u32 = 0x400;

const GEOMETRY: u32 = FLAG_GENERAL
    | FLAG_ROTATION
    | FLAG_TRANSLATION
    | FLAG_UNIFORM_SCALE
    | FLAG_GENERAL_SCALE
    | FLAG_GENERAL_3D
    | FLAG_PERSPECTIVE
    | FLAG_SINGULAR;
const ANGLE_PRESERVING: u32 = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE;
const FLAGS_3D: u32 = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE | FLAG_GENERAL_3D;
const DIRTY: u32 = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE;

/// The matrix types that choose an inversion routine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixType {
    General,
    Identity,
    NoRot3d,
    Perspective,
    TwoD,
    NoRot2d,
    ThreeD,
}

/// A matrix with Mesa's flags, type and cached inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackedMatrix {
    m: Mat4,
    /// Column-major, as Mesa's `inv`: some routines write only some entries and keep the rest.
    inv: [f32; 16],
    flags: u32,
    ty: MatrixType,
}

impl Default for TrackedMatrix {
    fn default() -> Self {
        TrackedMatrix::IDENTITY
    }
}

const IDENTITY: [f32; 16] = [1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.];

/// Element (row r, column c) of a column-major array.
#[inline]
fn at(a: &[f32; 16], r: usize, c: usize) -> f32 {
    a[c * 4 + r]
}

#[inline]
fn set(a: &mut [f32; 16], r: usize, c: usize, v: f32) {
    a[c * 4 + r] = v;
}

impl TrackedMatrix {
    /// A new matrix: the identity, its own inverse, no flags.
    pub const IDENTITY: TrackedMatrix =
        TrackedMatrix { m: Mat4::IDENTITY, inv: IDENTITY, flags: 0, ty: MatrixType::Identity };

    pub fn matrix(&self) -> &Mat4 {
        &self.m
    }

    pub fn flags(&self) -> u32 {
        self.flags
    }

    pub fn matrix_type(&self) -> MatrixType {
        self.ty
    }

    /// Whether an analysis would change anything.
    pub fn is_dirty(&self) -> bool {
        self.flags & DIRTY != 0
    }

    /// glLoadIdentity: Mesa sets the values, the inverse and the type, clears the dirty bits
    /// and keeps the operation flags of what was there before.
    pub fn set_identity(&mut self) {
        self.m = Mat4::IDENTITY;
        self.inv = IDENTITY;
        self.ty = MatrixType::Identity;
        self.flags &= !DIRTY;
    }

    /// glLoadMatrix: a general matrix of unknown flags (nothing happens when the values are
    /// bitwise the ones already there, as in Mesa).
    pub fn load(&mut self, m: Mat4) {
        let same = m.to_cols_array().iter().zip(self.m.to_cols_array().iter()).all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            self.m = m;
            self.flags = FLAG_GENERAL | DIRTY;
        }
    }

    /// Records that the values were changed by an operation of kind `flags` (the caller
    /// changed them through [`TrackedMatrix::values_mut`]).
    pub fn mark(&mut self, flags: u32) {
        self.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// Records a glMultMatrix with a general matrix: its flags are recomputed at analysis.
    pub fn mark_general(&mut self) {
        self.flags |= FLAG_GENERAL | DIRTY;
    }

    /// The values, for an operation that then calls [`TrackedMatrix::mark`].
    pub fn values_mut(&mut self) -> &mut Mat4 {
        &mut self.m
    }

    /// The inverse as of the last analysis (the identity when the matrix was singular).
    pub fn inverse(&self) -> Mat4 {
        Mat4::from_cols_array(&self.inv)
    }

    /// Mesa's `_math_matrix_analyse`: the type (from the flags, or from the values when the
    /// flags are unknown) and, if stale, the inverse.
    pub fn analyse(&mut self) {
        if self.flags & DIRTY_TYPE != 0 {
            if self.flags & DIRTY_FLAGS != 0 {
                self.analyse_from_scratch();
            } else {
                self.analyse_from_flags();
            }
        }
        if self.flags & DIRTY_INVERSE != 0 {
            if self.invert() {
                self.flags &= !FLAG_SINGULAR;
            } else {
                self.flags |= FLAG_SINGULAR;
                self.inv = IDENTITY;
            }
            self.flags &= !DIRTY_INVERSE;
        }
        self.flags &= !(DIRTY_FLAGS | DIRTY_TYPE);
    }

    /// Analysed, then the inverse.
    pub fn analysed_inverse(&mut self) -> Mat4 {
        self.analyse();
        self.inverse()
    }

    /// Mesa's `_math_matrix_is_length_preserving`: the flags hold only rotations and
    /// translations (meaningful once analysed: a loaded matrix's flags come from its values).
    pub fn is_length_preserving(&self) -> bool {
        self.only_flags(FLAG_ROTATION | FLAG_TRANSLATION)
    }

    /// Every geometry flag set is among `allowed`.
    fn only_flags(&self, allowed: u32) -> bool {
        GEOMETRY & !allowed & self.flags == 0
    }

    fn analyse_from_scratch(&mut self) {
        let m = self.m.to_cols_array();
        let zero = |i: usize| m[i] == 0.0;
        let no_translation = zero(12) && zero(13) && zero(14);
        self.flags &= !GEOMETRY;
        if !no_translation {
            self.flags |= FLAG_TRANSLATION;
        }
        let sq = |x: f32| x * x;
        let eps2 = sq(1e-6);
        // The zero pattern (and ones on the diagonal) of each type, in Mesa's order of tests.
        let identity = (0..16).all(|i| if i % 5 == 0 { m[i] == 1.0 } else { zero(i) });
        let bottom_row_affine = zero(3) && zero(7) && zero(11) && m[15] == 1.0;
        let z_untouched = zero(2) && zero(6) && m[10] == 1.0 && zero(14);
        let no_rot_2d = zero(4) && zero(8) && zero(1) && zero(9) && z_untouched && bottom_row_affine;
        let is_2d = zero(8) && zero(9) && z_untouched && bottom_row_affine;
        let no_rot_3d = zero(4) && zero(8) && zero(1) && zero(9) && zero(2) && zero(6) && bottom_row_affine;
        let perspective = zero(4)
            && zero(12)
            && zero(1)
            && zero(13)
            && zero(2)
            && zero(6)
            && zero(3)
            && zero(7)
            && zero(15)
            && m[11] == -1.0;
        if identity {
            self.ty = MatrixType::Identity;
        } else if no_rot_2d {
            self.ty = MatrixType::NoRot2d;
            if !(m[0] == 1.0 && m[5] == 1.0) {
                self.flags |= FLAG_GENERAL_SCALE;
            }
        } else if is_2d {
            self.ty = MatrixType::TwoD;
            let mm = m[0] * m[0] + m[1] * m[1];
            let m4m4 = m[4] * m[4] + m[5] * m[5];
            let mm4 = m[0] * m[4] + m[1] * m[5];
            if sq(mm - 1.0) > eps2 || sq(m4m4 - 1.0) > eps2 {
                self.flags |= FLAG_GENERAL_SCALE;
            }
            self.flags |= if sq(mm4) > eps2 { FLAG_GENERAL_3D } else { FLAG_ROTATION };
        } else if no_rot_3d {
            self.ty = MatrixType::NoRot3d;
            if sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2 {
                if sq(m[0] - 1.0) > eps2 {
                    self.flags |= FLAG_UNIFORM_SCALE;
                }
            } else {
                self.flags |= FLAG_GENERAL_SCALE;
            }
        } else if bottom_row_affine {
            self.ty = MatrixType::ThreeD;
            let dot3 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1] + m[a + 2] * m[b + 2];
            let (c1, c2, c3, d1) = (dot3(0, 0), dot3(4, 4), dot3(8, 8), dot3(0, 4));
            if sq(c1 - c2) < eps2 && sq(c1 - c3) < eps2 {
                if sq(c1 - 1.0) > eps2 {
                    self.flags |= FLAG_UNIFORM_SCALE;
                }
            } else {
                self.flags |= FLAG_GENERAL_SCALE;
            }
            if sq(d1) < eps2 {
                // Is column 2 the cross product of columns 0 and 1?
                let cp = [
                    m[1] * m[6] - m[2] * m[5] - m[8],
                    m[2] * m[4] - m[0] * m[6] - m[9],
                    m[0] * m[5] - m[1] * m[4] - m[10],
                ];
                let len2 = cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2];
                self.flags |= if len2 < eps2 { FLAG_ROTATION } else { FLAG_GENERAL_3D };
            } else {
                self.flags |= FLAG_GENERAL_3D;
            }
        } else if perspective {
            self.ty = MatrixType::Perspective;
            self.flags |= FLAG_GENERAL;
        } else {
            self.ty = MatrixType::General;
            self.flags |= FLAG_GENERAL;
        }
    }

    fn analyse_from_flags(&mut self) {
        let m = self.m.to_cols_array();
        self.ty = if self.only_flags(0) {
            MatrixType::Identity
        } else if self.only_flags(FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE) {
            if m[10] == 1.0 && m[14] == 0.0 { MatrixType::NoRot2d } else { MatrixType::NoRot3d }
        } else if self.only_flags(FLAGS_3D) {
            if m[8] == 0.0 && m[9] == 0.0 && m[2] == 0.0 && m[6] == 0.0 && m[10] == 1.0 && m[14] == 0.0 {
                MatrixType::TwoD
            } else {
                MatrixType::ThreeD
            }
        } else if m[4] == 0.0
            && m[12] == 0.0
            && m[1] == 0.0
            && m[13] == 0.0
            && m[2] == 0.0
            && m[6] == 0.0
            && m[3] == 0.0
            && m[7] == 0.0
            && m[11] == -1.0
            && m[15] == 0.0
        {
            MatrixType::Perspective
        } else {
            MatrixType::General
        };
    }

    /// The inverse routine of the type (Mesa's table: a perspective matrix and a general one
    /// both take the general routine, a 2-D one the 3-D routine). False when singular.
    fn invert(&mut self) -> bool {
        let m = self.m.to_cols_array();
        match self.ty {
            MatrixType::General | MatrixType::Perspective => match invert_general(&m) {
                Some(inv) => {
                    self.inv = inv;
                    true
                }
                None => false,
            },
            MatrixType::Identity => {
                self.inv = IDENTITY;
                true
            }
            MatrixType::NoRot3d => self.invert_no_rot(&m, 3),
            MatrixType::NoRot2d => self.invert_no_rot(&m, 2),
            MatrixType::TwoD | MatrixType::ThreeD => self.invert_3d(&m),
        }
    }

    /// A scale (and translation) of the first `dims` axes: reciprocals on the diagonal.
    fn invert_no_rot(&mut self, m: &[f32; 16], dims: usize) -> bool {
        if (0..dims).any(|i| at(m, i, i) == 0.0) {
            return false;
        }
        let mut out = IDENTITY;
        for i in 0..dims {
            set(&mut out, i, i, 1.0 / at(m, i, i));
        }
        if self.flags & FLAG_TRANSLATION != 0 {
            for i in 0..dims {
                let v = -(at(m, i, 3) * at(&out, i, i));
                set(&mut out, i, 3, v);
            }
        }
        self.inv = out;
        true
    }

    /// An affine matrix: transpose (times 1/scale²) when only rotation, translation and a
    /// uniform scale built it, else the 3×3 adjugate over the determinant; then the translation.
    /// Row 3 of the inverse is left as it was, as in Mesa.
    fn invert_3d(&mut self, m: &[f32; 16]) -> bool {
        if !self.only_flags(ANGLE_PRESERVING) {
            return self.invert_3d_general(m);
        }
        let out = &mut self.inv;
        if self.flags & FLAG_UNIFORM_SCALE != 0 {
            let scale = at(m, 0, 0) * at(m, 0, 0) + at(m, 0, 1) * at(m, 0, 1) + at(m, 0, 2) * at(m, 0, 2);
            if scale == 0.0 {
                return false;
            }
            let scale = 1.0 / scale;
            for r in 0..3 {
                for c in 0..3 {
                    set(out, r, c, scale * at(m, c, r));
                }
            }
        } else if self.flags & FLAG_ROTATION != 0 {
            for r in 0..3 {
                for c in 0..3 {
                    set(out, r, c, at(m, c, r));
                }
            }
        } else {
            // Only a translation.
            *out = IDENTITY;
            for r in 0..3 {
                set(out, r, 3, -at(m, r, 3));
            }
            return true;
        }
        if self.flags & FLAG_TRANSLATION != 0 {
            inverse_translation(m, out);
        } else {
            for r in 0..3 {
                set(out, r, 3, 0.0);
            }
        }
        true
    }

    fn invert_3d_general(&mut self, m: &[f32; 16]) -> bool {
        // The determinant of the 3×3 part, its positive and negative terms summed apart.
        let terms = [
            at(m, 0, 0) * at(m, 1, 1) * at(m, 2, 2),
            at(m, 1, 0) * at(m, 2, 1) * at(m, 0, 2),
            at(m, 2, 0) * at(m, 0, 1) * at(m, 1, 2),
            -at(m, 2, 0) * at(m, 1, 1) * at(m, 0, 2),
            -at(m, 1, 0) * at(m, 0, 1) * at(m, 2, 2),
            -at(m, 0, 0) * at(m, 2, 1) * at(m, 1, 2),
        ];
        let (mut pos, mut neg) = (0.0f32, 0.0f32);
        for t in terms {
            if t >= 0.0 {
                pos += t;
            } else {
                neg += t;
            }
        }
        let det = pos + neg;
        if det.abs() < 1e-25 {
            return false;
        }
        let det = 1.0 / det;
        // Cofactor of (r, c) of the transpose: rows and columns other than c and r.
        let cof = |a: usize, b: usize, c: usize, d: usize| at(m, a, b) * at(m, c, d);
        let out = &mut self.inv;
        set(out, 0, 0, (cof(1, 1, 2, 2) - cof(2, 1, 1, 2)) * det);
        set(out, 0, 1, -(cof(0, 1, 2, 2) - cof(2, 1, 0, 2)) * det);
        set(out, 0, 2, (cof(0, 1, 1, 2) - cof(1, 1, 0, 2)) * det);
        set(out, 1, 0, -(cof(1, 0, 2, 2) - cof(2, 0, 1, 2)) * det);
        set(out, 1, 1, (cof(0, 0, 2, 2) - cof(2, 0, 0, 2)) * det);
        set(out, 1, 2, -(cof(0, 0, 1, 2) - cof(1, 0, 0, 2)) * det);
        set(out, 2, 0, (cof(1, 0, 2, 1) - cof(2, 0, 1, 1)) * det);
        set(out, 2, 1, -(cof(0, 0, 2, 1) - cof(2, 0, 0, 1)) * det);
        set(out, 2, 2, (cof(0, 0, 1, 1) - cof(1, 0, 0, 1)) * det);
        inverse_translation(m, out);
        true
    }
}

/// Column 3 of an affine inverse: −(R⁻¹ · t), each row summed as t0·a + t1·b + t2·c.
fn inverse_translation(m: &[f32; 16], out: &mut [f32; 16]) {
    for r in 0..3 {
        let v = -(at(m, 0, 3) * at(out, r, 0) + at(m, 1, 3) * at(out, r, 1) + at(m, 2, 3) * at(out, r, 2));
        set(out, r, 3, v);
    }
}

/// Gauss–Jordan elimination of [M | I] with partial pivoting, in Mesa's operation order
/// (`util_invert_mat4x4`): the pivot row found by comparing neighbours from the bottom up,
/// products subtracted one rounding at a time (no fused multiply-add), zero entries of the
/// right-hand side skipped in the first two eliminations. None when a pivot is zero.
#[allow(clippy::needless_range_loop)] // rows and columns by index, as the elimination is written
pub fn invert_general(m: &[f32; 16]) -> Option<[f32; 16]> {
    // rows[i] = row i of M, then row i of the identity.
    let mut rows = [[0.0f32; 8]; 4];
    for (i, row) in rows.iter_mut().enumerate() {
        for c in 0..4 {
            row[c] = at(m, i, c);
        }
        row[4 + i] = 1.0;
    }
    // `order[k]` is the row now in position k.
    let mut order = [0usize, 1, 2, 3];
    let bubble = |order: &mut [usize; 4], rows: &[[f32; 8]; 4], col: usize, from: usize| {
        for k in (from + 1..4).rev() {
            if rows[order[k]][col].abs() > rows[order[k - 1]][col].abs() {
                order.swap(k, k - 1);
            }
        }
    };
    for col in 0..3 {
        bubble(&mut order, &rows, col, col);
        let p = order[col];
        if rows[p][col] == 0.0 {
            return None;
        }
        let pivot = rows[p];
        let factors: Vec<(usize, f32)> = order[col + 1..].iter().map(|&r| (r, rows[r][col] / pivot[col])).collect();
        // The remaining columns of the left half.
        for j in col + 1..4 {
            for &(r, f) in &factors {
                rows[r][j] -= f * pivot[j];
            }
        }
        for j in 4..8 {
            if col < 2 && pivot[j] == 0.0 {
                continue;
            }
            for &(r, f) in &factors {
                rows[r][j] -= f * pivot[j];
            }
        }
    }
    let [r0, r1, r2, r3] = order;
    if rows[r3][3] == 0.0 {
        return None;
    }
    let s = 1.0 / rows[r3][3];
    for j in 4..8 {
        rows[r3][j] *= s;
    }
    // Back substitution, from row 2 up.
    let m2 = rows[r2][3];
    let s = 1.0 / rows[r2][2];
    for j in 4..8 {
        rows[r2][j] = s * (rows[r2][j] - rows[r3][j] * m2);
    }
    let m1 = rows[r1][3];
    for j in 4..8 {
        rows[r1][j] -= rows[r3][j] * m1;
    }
    let m0 = rows[r0][3];
    for j in 4..8 {
        rows[r0][j] -= rows[r3][j] * m0;
    }
    let m1 = rows[r1][2];
    let s = 1.0 / rows[r1][1];
    for j in 4..8 {
        rows[r1][j] = s * (rows[r1][j] - rows[r2][j] * m1);
    }
    let m0 = rows[r0][2];
    for j in 4..8 {
        rows[r0][j] -= rows[r2][j] * m0;
    }
    let m0 = rows[r0][1];
    let s = 1.0 / rows[r0][0];
    for j in 4..8 {
        rows[r0][j] = s * (rows[r0][j] - rows[r1][j] * m0);
    }
    let mut out = [0.0f32; 16];
    for (k, &r) in order.iter().enumerate() {
        for c in 0..4 {
            set(&mut out, k, c, rows[r][4 + c]);
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MatrixStack;
    use glam::{Mat3, Vec4};

    #[test]
    fn frustum_inverse_is_gauss_jordan_in_float() {
        // glFrustum(-1, 1, -1, 1, 1, 4): x = y = 1, c = -5/3, d = -8/3 (in float), m[11] = -1.
        let mut s = MatrixStack::new(2);
        s.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 4.0).unwrap();
        let (c, d) = (-5.0f32 / 3.0, -8.0f32 / 3.0);
        assert_eq!(s.top().z_axis.z, c);
        assert_eq!(s.top().w_axis.z, d);
        let inv = s.analysed_inverse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::Perspective);
        // Rows 2 (c, d | e2) and 3 (−1, 0 | e3): |c| > 1, no swap; m3 = −1/c, so row 3 becomes
        // (d/c | 1/c, 1) after one rounding per product and difference; then it is divided by its
        // pivot through a reciprocal, and row 2 is back-substituted: (e2 − d·row3) / c.
        let m3 = -1.0f32 / c;
        let r33 = 0.0 - m3 * d;
        let (r36, r37) = (0.0 - m3 * 1.0, 1.0 - m3 * 0.0);
        let s3 = 1.0 / r33;
        let (r36, r37) = (r36 * s3, r37 * s3);
        let s2 = 1.0 / c;
        let (r26, r27) = (s2 * (1.0 - r36 * d), s2 * (0.0 - r37 * d));
        let want = Mat4::from_cols_array(&[1., 0., 0., 0., 0., 1., 0., 0., 0., 0., r26, r36, 0., 0., r27, r37]);
        assert_eq!(inv, want);
        // Not the rounded closed form (1/d and c/d): the plane of a user clip plane changes.
        assert_ne!((r36, r37), (1.0 / d, c / d));
        // Eye plane (0.3, −0.5, 0.2, 0.1) in clip space: row vector times the inverse.
        let p = crate::plane_times_matrix(Vec4::new(0.3, -0.5, 0.2, 0.1), &inv);
        assert_eq!(p, Vec4::new(0.3, -0.5, 0.2 * r26 + 0.1 * r36, 0.2 * r27 + 0.1 * r37));
    }


    #[test]
    fn rotation_and_translation_invert_by_transpose() {
        // glRotatef(30, 0, 0, 1) then glTranslatef(1, 2, 0): flags ROTATION | TRANSLATION, a
        // 2-D matrix (z untouched), inverted as a 3-D one: its inverse is the transposed 3×3 and −(Rᵀ·t) summed t0·a + t1·b + t2·c.
        let mut s = MatrixStack::new(2);
        s.rotate(30.0, 0.0, 0.0, 1.0);
        s.translate(1.0, 2.0, 0.0);
        let m = *s.top();
        let inv = s.analysed_inverse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::TwoD);
        assert_eq!(s.tracked().flags() & !FLAG_SINGULAR, FLAG_ROTATION | FLAG_TRANSLATION);
        let rt = Mat3::from_mat4(m).transpose();
        assert_eq!(Mat3::from_mat4(inv), rt);
        let t = m.w_axis;
        for r in 0..3 {
            let row = rt.row(r);
            assert_eq!(inv.col(3)[r], -(t.x * row.x + t.y * row.y + t.z * row.z));
        }
        assert_eq!(inv.row(3), Vec4::new(0.0, 0.0, 0.0, 1.0));
    }


    #[test]
    fn flags_follow_mesa_bookkeeping() {
        let mut s = MatrixStack::new(4);
        // glLoadIdentity keeps the flags of a loaded matrix not yet analysed (GENERAL): a later
        // translation is then inverted as a general matrix.
        let scale2 = Mat4::from_cols_array(&[2., 0., 0., 0., 0., 2., 0., 0., 0., 0., 2., 0., 0., 0., 0., 1.]);
        s.load(scale2);
        s.load_identity();
        s.translate(1.0, 0.0, 0.0);
        s.analyse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::General);
        // Analysed first, the loaded matrix's flags are found from its values (a uniform scale),
        // and the translation after glLoadIdentity is a 2-D one without rotation.
        s.load(scale2);
        s.analyse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::NoRot3d);
        s.load_identity();
        s.translate(1.0, 0.0, 0.0);
        s.analyse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::NoRot2d);
        // glMultMatrix of the identity is ignored; of anything else, the type is found from the values.
        let mut s = MatrixStack::new(4);
        s.multiply(Mat4::IDENTITY);
        s.translate(0.0, 0.0, -2.0);
        s.analyse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::NoRot3d);
        s.multiply(Mat4::from_scale(glam::Vec3::new(1.0, 3.0, 1.0)));
        s.analyse();
        assert_eq!(s.tracked().matrix_type(), MatrixType::NoRot3d);
        assert_eq!(s.tracked().flags(), FLAG_TRANSLATION | FLAG_GENERAL_SCALE);
        // A singular matrix inverts to the identity.
        s.scale(0.0, 1.0, 1.0);
        assert_eq!(s.analysed_inverse(), Mat4::IDENTITY);
        assert_ne!(s.tracked().flags() & FLAG_SINGULAR, 0);
    }
}
