//! A matrix stack (§2.11.2): the top is the current matrix.

use crate::matrix_builders::{post_frustum, post_ortho, post_rotate, post_scale, post_translate};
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
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    /// A stack holding just the identity, that can grow to `max_depth` matrices.
    pub fn new(max_depth: usize) -> Self {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(Mat4::IDENTITY);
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
        self.stack.last().expect("a matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("a matrix stack is never empty")
    }

    /// The number of matrices on the stack (GL_*_STACK_DEPTH).
    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    /// glPushMatrix: STACK_OVERFLOW when full.
    pub fn push(&mut self) -> GlResult {
        if self.stack.len() >= self.max_depth {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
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

    /// Replace the top (glLoadMatrix, glLoadIdentity).
    pub fn load(&mut self, m: Mat4) {
        *self.top_mut() = m;
    }

    /// Post-multiply the top: top = top · m (glMultMatrix and the helpers built on it).
    pub fn multiply(&mut self, m: Mat4) {
        let top = self.top_mut();
        *top *= m;
    }

    /// glTranslatef on the top, with Mesa's in-place arithmetic.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        post_translate(self.top_mut(), x, y, z);
    }

    /// glScalef on the top, with Mesa's in-place arithmetic.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        post_scale(self.top_mut(), x, y, z);
    }

    /// glRotatef on the top (see [`crate::matrix_builders::rotate`]).
    pub fn rotate(&mut self, angle_deg: f32, x: f32, y: f32, z: f32) {
        post_rotate(self.top_mut(), angle_deg, x, y, z);
    }

    /// glFrustum on the top; INVALID_VALUE leaves it unchanged.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        post_frustum(self.top_mut(), l, r, b, t, n, f)
    }

    /// glOrtho on the top; INVALID_VALUE leaves it unchanged.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        post_ortho(self.top_mut(), l, r, b, t, n, f)
    }
}
