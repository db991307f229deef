//! Colour and depth buffers, readback and PNG output: the last stage of the glimmer pipeline.
//!
//! Rows are stored bottom-up like GL window coordinates: row 0 is window y = 0.

mod buffer;
mod error;
mod png;
mod readback;

pub use buffer::{Framebuffer, MAX_DIMENSION};
pub use error::FramebufferError;
