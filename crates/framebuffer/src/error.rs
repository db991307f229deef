//! Why a framebuffer could not be created.

/// An invalid framebuffer size or depth format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum FramebufferError {
    #[error("framebuffer {width}x{height} is too large: each side must be at most {max} (GL_MAX_VIEWPORT_DIMS)", max = crate::MAX_DIMENSION)]
    TooLarge { width: u32, height: u32 },
    #[error("framebuffer width and height must both be at least 1")]
    ZeroSize,
    #[error("unsupported depth buffer size {0} bits: use 0, 16, 24 or 32")]
    BadDepthBits(u32),
}
