//! The matrices of glFrustum, glOrtho, glRotate, glTranslate, glScale (§2.11.2) and of GLU's
//! gluPerspective / gluLookAt, computed with Mesa's arithmetic so they match it to the bit.
//!
//! Mesa 22.3.6 converts the arguments to f32 and works in f32 (`_math_matrix_*`); libGLU 9.0.2
//! builds gluPerspective in f64 and gluLookAt in f32. Each builder comes in two forms:
//! `frustum(..) -> Mat4` (the matrix alone) and `post_frustum(&mut m, ..)`, which applies it
//! to `m` the way Mesa applies it to the current matrix (`m = m · F`, or in place for translate
//! and scale). Use the `post_` forms to reproduce Mesa's current matrix exactly: they agree to
//! the bit in tests/mesa_probes.rs. (Mesa multiplies two affine matrices with a 3×4 routine
//! that skips terms known to be zero; that can differ from the 4×4 product only in the sign of
//! a zero entry, or with infinite entries.)

use crate::{GlError, GlResult};
use glam::{DVec3, Mat4};

/// A matrix from its entries by (row, column), like the spec's notation.
struct Entries([f32; 16]);

impl Entries {
    fn identity() -> Self {
        Entries(Mat4::IDENTITY.to_cols_array())
    }
    fn set(&mut self, row: usize, col: usize, value: f32) {
        self.0[col * 4 + row] = value;
    }
    fn matrix(&self) -> Mat4 {
        Mat4::from_cols_array(&self.0)
    }
}

/// glFrustum (§2.11.2, eq. 2.7). INVALID_VALUE if n ≤ 0, f ≤ 0, l = r, b = t or n = f.
///
/// Mesa 22.3.6 converts the six values to f32 *before* checking them, so arguments distinct
/// as doubles but equal as floats (or a near of 1e-50, which becomes 0) are INVALID_VALUE too.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<Mat4> {
    let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
    if n <= 0.0 || f <= 0.0 || n == f || l == r || t == b {
        return Err(GlError::InvalidValue);
    }
    let mut m = Entries([0.0; 16]);
    m.set(0, 0, (2.0 * n) / (r - l));
    m.set(1, 1, (2.0 * n) / (t - b));
    m.set(0, 2, (r + l) / (r - l));
    m.set(1, 2, (t + b) / (t - b));
    m.set(2, 2, -(f + n) / (f - n));
    m.set(2, 3, -(2.0 * f * n) / (f - n));
    m.set(3, 2, -1.0);
    Ok(m.matrix())
}

/// glOrtho (§2.11.2, eq. 2.8). INVALID_VALUE if l = r, b = t or n = f (compared as f32, as
/// Mesa 22.3.6 does).
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<Mat4> {
    let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
    if l == r || b == t || n == f {
        return Err(GlError::InvalidValue);
    }
    let mut m = Entries::identity();
    m.set(0, 0, 2.0 / (r - l));
    m.set(0, 3, -(r + l) / (r - l));
    m.set(1, 1, 2.0 / (t - b));
    m.set(1, 3, -(t + b) / (t - b));
    m.set(2, 2, -2.0 / (f - n));
    m.set(2, 3, -(f + n) / (f - n));
    Ok(m.matrix())
}

/// glRotatef: a rotation of `angle_deg` degrees about the axis (x, y, z), counter-clockwise
/// looking down the axis toward the origin (§2.11.2, eq. 2.6); the axis is normalised.
///
/// Mesa's special cases, which we keep: an angle of 0 is no rotation; an axis along x, y or z
/// uses only the axis' sign (no normalisation); an axis shorter than 1e-4 (including the zero
/// axis) is no rotation — the identity, with no error.
pub fn rotate(angle_deg: f32, x: f32, y: f32, z: f32) -> Mat4 {
    rotation(angle_deg, x, y, z).unwrap_or(Mat4::IDENTITY)
}

/// The rotation matrix, or None where Mesa leaves the current matrix alone.
fn rotation(angle_deg: f32, x: f32, y: f32, z: f32) -> Option<Mat4> {
    if angle_deg == 0.0 {
        return None;
    }
    // Mesa: sinf(angle * M_PI / 180.0), the product taken in double.
    let radians = (angle_deg as f64 * std::f64::consts::PI / 180.0) as f32;
    let (s, c) = (radians.sin(), radians.cos());
    let mut m = Entries::identity();
    if x == 0.0 && y == 0.0 && z != 0.0 {
        let s = if z < 0.0 { -s } else { s };
        m.set(0, 0, c);
        m.set(1, 1, c);
        m.set(0, 1, -s);
        m.set(1, 0, s);
    } else if x == 0.0 && y != 0.0 && z == 0.0 {
        let s = if y < 0.0 { -s } else { s };
        m.set(0, 0, c);
        m.set(2, 2, c);
        m.set(0, 2, s);
        m.set(2, 0, -s);
    } else if x != 0.0 && y == 0.0 && z == 0.0 {
        let s = if x < 0.0 { -s } else { s };
        m.set(1, 1, c);
        m.set(2, 2, c);
        m.set(1, 2, -s);
        m.set(2, 1, s);
    } else {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag <= 1.0e-4 {
            return None;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, yz, zx) = (x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let one_c = 1.0 - c;
        m.set(0, 0, (one_c * xx) + c);
        m.set(0, 1, (one_c * xy) - zs);
        m.set(0, 2, (one_c * zx) + ys);
        m.set(1, 0, (one_c * xy) + zs);
        m.set(1, 1, (one_c * yy) + c);
        m.set(1, 2, (one_c * yz) - xs);
        m.set(2, 0, (one_c * zx) - ys);
        m.set(2, 1, (one_c * yz) + xs);
        m.set(2, 2, (one_c * zz) + c);
    }
    Some(m.matrix())
}

/// glTranslatef: the identity with (x, y, z) in the last column.
pub fn translate(x: f32, y: f32, z: f32) -> Mat4 {
    let mut m = Mat4::IDENTITY;
    post_translate(&mut m, x, y, z);
    m
}

/// glScalef: diag(x, y, z, 1).
pub fn scale(x: f32, y: f32, z: f32) -> Mat4 {
    let mut m = Mat4::IDENTITY;
    post_scale(&mut m, x, y, z);
    m
}

/// gluPerspective (libGLU 9.0.2): built in f64, converted to f32. Where GLU does nothing
/// (far = near, a field of view whose sine is 0, or aspect 0) this is the identity.
pub fn perspective(fovy_deg: f64, aspect: f64, near: f64, far: f64) -> Mat4 {
    perspective_matrix(fovy_deg, aspect, near, far).unwrap_or(Mat4::IDENTITY)
}

fn perspective_matrix(fovy_deg: f64, aspect: f64, near: f64, far: f64) -> Option<Mat4> {
    let radians = fovy_deg / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = far - near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = Entries([0.0; 16]);
    m.set(0, 0, (cotangent / aspect) as f32);
    m.set(1, 1, cotangent as f32);
    m.set(2, 2, (-(far + near) / delta_z) as f32);
    m.set(3, 2, -1.0);
    m.set(2, 3, (-2.0 * near * far / delta_z) as f32);
    Some(m.matrix())
}

/// gluLookAt (libGLU 9.0.2): the viewing matrix with the eye at `eye` looking at `center`,
/// `up` giving the vertical. GLU computes the frame in f32; with eye = center or `up`
/// parallel to the view direction the frame degenerates to zeros, as in GLU.
///
/// GLU takes doubles: pass `DVec3` to reproduce a C program's gluLookAt exactly (`Vec3` works
/// too and is widened losslessly).
pub fn look_at(eye: impl Into<DVec3>, center: impl Into<DVec3>, up: impl Into<DVec3>) -> Mat4 {
    let mut m = Mat4::IDENTITY;
    post_look_at(&mut m, eye, center, up);
    m
}

/// The rotation part of gluLookAt (rows: side, up, −forward), computed as libGLU does.
fn look_at_rotation(eye: DVec3, center: DVec3, up: DVec3) -> Mat4 {
    let mut forward = [(center.x - eye.x) as f32, (center.y - eye.y) as f32, (center.z - eye.z) as f32];
    let up = [up.x as f32, up.y as f32, up.z as f32];
    normalize_like_glu(&mut forward);
    let mut side = cross_like_glu(&forward, &up);
    normalize_like_glu(&mut side);
    let up = cross_like_glu(&side, &forward);
    let mut m = Entries::identity();
    for col in 0..3 {
        m.set(0, col, side[col]);
        m.set(1, col, up[col]);
        m.set(2, col, -forward[col]);
    }
    m.matrix()
}

/// GLU's normalize: leaves a zero vector alone.
fn normalize_like_glu(v: &mut [f32; 3]) {
    let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if r == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= r;
    }
}

fn cross_like_glu(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// glMultMatrix as Mesa does it: `m = m · rhs`, skipped when `rhs` is the identity.
pub fn post_multiply(m: &mut Mat4, rhs: &Mat4) {
    if *rhs != Mat4::IDENTITY {
        *m *= *rhs;
    }
}

/// glFrustum applied to `m`; on error `m` is unchanged.
pub fn post_frustum(m: &mut Mat4, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
    *m *= frustum(l, r, b, t, n, f)?;
    Ok(())
}

/// glOrtho applied to `m`; on error `m` is unchanged.
pub fn post_ortho(m: &mut Mat4, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
    *m *= ortho(l, r, b, t, n, f)?;
    Ok(())
}

/// glRotatef applied to `m` (nothing happens where [`rotate`] is the identity).
pub fn post_rotate(m: &mut Mat4, angle_deg: f32, x: f32, y: f32, z: f32) {
    post_rotate_applied(m, angle_deg, x, y, z);
}

/// [`post_rotate`], telling whether a rotation was multiplied in.
pub(crate) fn post_rotate_applied(m: &mut Mat4, angle_deg: f32, x: f32, y: f32, z: f32) -> bool {
    match rotation(angle_deg, x, y, z) {
        Some(r) => {
            *m *= r;
            true
        }
        None => false,
    }
}

/// glTranslatef applied to `m` in place, as Mesa does: column 3 becomes
/// `col0·x + col1·y + col2·z + col3`.
pub fn post_translate(m: &mut Mat4, x: f32, y: f32, z: f32) {
    m.w_axis = m.x_axis * x + m.y_axis * y + m.z_axis * z + m.w_axis;
}

/// glScalef applied to `m` in place, as Mesa does: columns 0, 1, 2 scaled by x, y, z.
pub fn post_scale(m: &mut Mat4, x: f32, y: f32, z: f32) {
    m.x_axis *= x;
    m.y_axis *= y;
    m.z_axis *= z;
}

/// gluPerspective applied to `m` (GLU's glMultMatrixd; nothing happens where GLU returns early).
pub fn post_perspective(m: &mut Mat4, fovy_deg: f64, aspect: f64, near: f64, far: f64) {
    if let Some(p) = perspective_matrix(fovy_deg, aspect, near, far) {
        post_multiply(m, &p);
    }
}

/// gluLookAt applied to `m`: GLU's glMultMatrixf of the rotation, then glTranslated(−eye).
pub fn post_look_at(m: &mut Mat4, eye: impl Into<DVec3>, center: impl Into<DVec3>, up: impl Into<DVec3>) {
    let eye = eye.into();
    post_multiply(m, &look_at_rotation(eye, center.into(), up.into()));
    post_translate(m, -eye.x as f32, -eye.y as f32, -eye.z as f32);
}
