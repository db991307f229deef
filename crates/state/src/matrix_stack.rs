//! A matrix stack (§2.11.2): the top is the current matrix.

use crate::{GlError, GlResult};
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
}
