//! glDrawBuffer / glReadBuffer (§4.2.1, §4.3.2) on the context's one colour buffer.
//!
//! An OSMesa framebuffer is single-buffered (DOUBLEBUFFER false, no AUX buffers, no right
//! buffers), yet Mesa llvmpipe (22.3.6, measured) accepts every name that includes the front-left
//! buffer *and* the back names: NONE, FRONT_LEFT, BACK_LEFT, FRONT, BACK, LEFT, FRONT_AND_BACK.
//! glGet returns the name as given, and drawing / reading with any of them but NONE uses the one
//! colour buffer. Names of buffers the framebuffer lacks (FRONT_RIGHT, BACK_RIGHT, RIGHT,
//! AUX0..AUX3, COLOR_ATTACHMENT0..31) are INVALID_OPERATION; anything else is INVALID_ENUM. Both
//! start as FRONT. Drawing with NONE writes no colour (depth is still tested and written), and
//! glReadPixels of colour with READ_BUFFER NONE is INVALID_OPERATION (osmesa's gl_pixels).

use glimmer_state::{gl, GlError, GlResult};

/// GL_COLOR_ATTACHMENT0 .. GL_COLOR_ATTACHMENT31 (framebuffer-object names).
const COLOR_ATTACHMENTS: std::ops::RangeInclusive<u32> = 0x8CE0..=0x8CFF;

/// Ok for a name Mesa accepts for glDrawBuffer / glReadBuffer on an OSMesa framebuffer.
pub fn check_color_buffer_name(mode: u32) -> GlResult {
    match mode {
        gl::NONE | gl::FRONT_LEFT | gl::BACK_LEFT | gl::FRONT | gl::BACK | gl::LEFT | gl::FRONT_AND_BACK => Ok(()),
        gl::FRONT_RIGHT | gl::BACK_RIGHT | gl::RIGHT => Err(GlError::InvalidOperation),
        m if (gl::AUX0..gl::AUX0 + 4).contains(&m) || COLOR_ATTACHMENTS.contains(&m) => Err(GlError::InvalidOperation),
        _ => Err(GlError::InvalidEnum),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_classified_as_mesa_does() {
        // Mesa 22.3.6 OSMesa: accepted, INVALID_OPERATION (a buffer that does not exist), INVALID_ENUM.
        for ok in [0, 0x400, 0x402, 0x404, 0x405, 0x406, 0x408] {
            assert_eq!(check_color_buffer_name(ok), Ok(()), "{ok:#x}");
        }
        for op in [0x401, 0x403, 0x407, 0x409, 0x40A, 0x40B, 0x40C, 0x8CE0, 0x8CFF] {
            assert_eq!(check_color_buffer_name(op), Err(GlError::InvalidOperation), "{op:#x}");
        }
        for bad in [0x3FF, 0x40D, 0x420, 0x8D00, gl::TEXTURE_2D, 0x1234] {
            assert_eq!(check_color_buffer_name(bad), Err(GlError::InvalidEnum), "{bad:#x}");
        }
    }
}
