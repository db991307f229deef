//! A matrix stack (§2.11.2): the top is the current matrix.

use crate::matrix_builders::{post_frustum, post_ortho, post_rotate_applied, post_scale, post_translate};
use crate::mesa_matrix::{TrackedMatrix, FLAG_GENERAL_SCALE, FLAG_PERSPECTIVE, FLAG_ROTATION, FLAG_TRANSLATION, FLAG_UNIFORM_SCALE};
use crate::{GlError, GlResult, MatrixMode};
use glam::Mat4;

/// GL_MAX_MODELVIEW_STACK_DEPTH (the spec requires ≥ 32; Mesa has 32).
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;
/// GL_MAX_PROJECTION_STACK_DEPTH (the spec requires ≥ 2; Mesa has 32).
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;
/// GL_MAX_TEXTURE_STACK_DEPTH (the spec requires ≥ 2; Mesa has 10).
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;

#[derive(Clone, Debug, PartialEq)]
pub struct MatrixStack {
    /// Each matrix with Mesa's flags and inverse (see [`crate::mesa_matrix`]).
    stack: Vec<TrackedMatrix>,
    max_depth: usize,
}

impl MatrixStack {
    /// A stack holding just the identity, that can grow to `max_depth` matrices.
    pub fn new(max_depth: usize) -> Self {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(TrackedMatrix::IDENTITY);
        MatrixStack { stack, max_depth }
    }

    /// The stack of a matrix mode, with Mesa's depths (32, 32 and 10; see the constants).
    pub fn for_mode(mode: MatrixMode) -> Self {
        MatrixStack::new(match mode {
            MatrixMode::Modelview => MAX_MODELVIEW_STACK_DEPTH,
            MatrixMode::Projection => MAX_PROJECTION_STACK_DEPTH,
            MatrixMode::Texture => MAX_TEXTURE_STACK_DEPTH,
        })
    }

    pub fn top(&self) -> &Mat4 {
        self.tracked().matrix()
    }

    /// The top with its flags and inverse.
    pub fn tracked(&self) -> &TrackedMatrix {
        self.stack.last().expect("a matrix stack is never empty")
    }

    fn tracked_mut(&mut self) -> &mut TrackedMatrix {
        self.stack.last_mut().expect("a matrix stack is never empty")
    }

    /// Mesa's analysis of the top (type and inverse), as at a draw or a glClipPlane.
    pub fn analyse(&mut self) {
        self.tracked_mut().analyse();
    }

    /// The top's inverse as Mesa computes it (analysing the top first).
    pub fn analysed_inverse(&mut self) -> Mat4 {
        self.tracked_mut().analysed_inverse()
    }

    /// Applies `f` to the top's values and records an operation of kind `flags`.
    fn modify(&mut self, flags: u32, f: impl FnOnce(&mut Mat4)) {
        let top = self.tracked_mut();
        f(top.values_mut());
        top.mark(flags);
    }

    /// The number of matrices on the stack (GL_*_STACK_DEPTH).
    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    /// glPushMatrix: STACK_OVERFLOW when full. Mesa analyses the top before copying it.
    pub fn push(&mut self) -> GlResult {
        if self.stack.len() >= self.max_depth {
            return Err(GlError::StackOverflow);
        }
        self.analyse();
        let top = *self.tracked();
        self.stack.push(top);
        Ok(())
    }

    /// glPopMatrix: STACK_UNDERFLOW when only one matrix is left.
    pub fn pop(&mut self) -> GlResult {
        if self.stack.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.stack.pop();
        Ok(())
    }

    /// glLoadMatrix: replace the top (a general matrix to Mesa; nothing changes when the
    /// values are bitwise the same).
    pub fn load(&mut self, m: Mat4) {
        self.tracked_mut().load(m);
    }

    /// glLoadIdentity (Mesa keeps the operation flags of the matrix it replaces).
    pub fn load_identity(&mut self) {
        self.tracked_mut().set_identity();
    }

    /// Post-multiply the top: top = top · m (glMultMatrix). Mesa ignores an identity `m`.
    pub fn multiply(&mut self, m: Mat4) {
        if m == Mat4::IDENTITY {
            return;
        }
        let top = self.tracked_mut();
        *top.values_mut() *= m;
        top.mark_general();
    }

    /// glTranslatef on the top, with Mesa's in-place arithmetic.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.modify(FLAG_TRANSLATION, |m| post_translate(m, x, y, z));
    }

    /// glScalef on the top, with Mesa's in-place arithmetic (a uniform scale when the three
    /// factors are within 1e-8 of each other, as Mesa decides).
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        let uniform = (x - y).abs() < 1e-8 && (x - z).abs() < 1e-8;
        self.modify(if uniform { FLAG_UNIFORM_SCALE } else { FLAG_GENERAL_SCALE }, |m| post_scale(m, x, y, z));
    }

    /// glRotatef on the top (see [`crate::matrix_builders::rotate`]); no rotation (angle 0, a
    /// too short axis) leaves the top and its flags as they are.
    pub fn rotate(&mut self, angle_deg: f32, x: f32, y: f32, z: f32) {
        if post_rotate_applied(self.tracked_mut().values_mut(), angle_deg, x, y, z) {
            self.tracked_mut().mark(FLAG_ROTATION);
        }
    }

    /// glFrustum on the top; INVALID_VALUE leaves it unchanged.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        post_frustum(self.tracked_mut().values_mut(), l, r, b, t, n, f)?;
        self.tracked_mut().mark(FLAG_PERSPECTIVE);
        Ok(())
    }

    /// glOrtho on the top; INVALID_VALUE leaves it unchanged.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        post_ortho(self.tracked_mut().values_mut(), l, r, b, t, n, f)?;
        self.tracked_mut().mark(FLAG_GENERAL_SCALE | FLAG_TRANSLATION);
        Ok(())
    }
}
