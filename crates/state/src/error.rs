//! GL error codes (§2.5).

use crate::gl;

/// An error a GL call can raise. The call that raises it has no other effect (§2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
}

pub type GlResult<T = ()> = Result<T, GlError>;

impl GlError {
    /// The GLenum value glGetError returns for this error.
    pub fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => gl::INVALID_ENUM,
            GlError::InvalidValue => gl::INVALID_VALUE,
            GlError::InvalidOperation => gl::INVALID_OPERATION,
            GlError::StackOverflow => gl::STACK_OVERFLOW,
            GlError::StackUnderflow => gl::STACK_UNDERFLOW,
            GlError::OutOfMemory => gl::OUT_OF_MEMORY,
        }
    }

    pub fn from_code(code: u32) -> Option<Self> {
        Some(match code {
            gl::INVALID_ENUM => GlError::InvalidEnum,
            gl::INVALID_VALUE => GlError::InvalidValue,
            gl::INVALID_OPERATION => GlError::InvalidOperation,
            gl::STACK_OVERFLOW => GlError::StackOverflow,
            gl::STACK_UNDERFLOW => GlError::StackUnderflow,
            gl::OUT_OF_MEMORY => GlError::OutOfMemory,
            _ => return None,
        })
    }
}

impl std::fmt::Display for GlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = match self {
            GlError::InvalidEnum => "GL_INVALID_ENUM",
            GlError::InvalidValue => "GL_INVALID_VALUE",
            GlError::InvalidOperation => "GL_INVALID_OPERATION",
            GlError::StackOverflow => "GL_STACK_OVERFLOW",
            GlError::StackUnderflow => "GL_STACK_UNDERFLOW",
            GlError::OutOfMemory => "GL_OUT_OF_MEMORY",
        };
        f.write_str(name)
    }
}

impl std::error::Error for GlError {}
