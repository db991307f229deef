//! Texture units as far as glimmer has them (§2.7, §3.8.17): no texturing, only the state the
//! GL 1.3 calls set and glGet reads back — the current texture coordinates of each unit and
//! glActiveTexture's unit. With texturing off (glimmer has no texture images, so TEXTURE_2D
//! acts as disabled, see `capability`) none of it changes an image, in Mesa llvmpipe either.
//!
//! Mesa llvmpipe (22.3.6, measured): 8 texture-coordinate units (GL_MAX_TEXTURE_UNITS,
//! GL_MAX_TEXTURE_COORDS); glActiveTexture takes any of its 192 combined image units;
//! glMultiTexCoord never raises an error: it uses the low three bits of the target as the
//! unit (GL_TEXTURE0 + 8 sets unit 0). The texture matrix stack is shared by all units here.

use glimmer_state::{gl, GlError, GlResult};

/// GL_MAX_TEXTURE_UNITS / GL_MAX_TEXTURE_COORDS.
pub const MAX_TEXTURE_COORD_UNITS: usize = 8;

/// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS of llvmpipe: the bound of glActiveTexture.
pub const MAX_COMBINED_TEXTURE_IMAGE_UNITS: u32 = 192;

/// The unit glMultiTexCoord's `target` names, as Mesa computes it (never an error).
pub fn multi_tex_coord_unit(target: u32) -> usize {
    (target & 7) as usize
}

/// glActiveTexture's unit index, or INVALID_ENUM.
pub fn active_texture_unit(texture: u32) -> GlResult<u32> {
    let unit = texture.wrapping_sub(gl::TEXTURE0);
    if unit < MAX_COMBINED_TEXTURE_IMAGE_UNITS { Ok(unit) } else { Err(GlError::InvalidEnum) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_follow_mesa() {
        // Mesa: glMultiTexCoord2f(GL_TEXTURE0 + 8, …) and (0x1234, …) raise nothing and set
        // units 0 and 4 (0x1234 & 7 = 4).
        assert_eq!(multi_tex_coord_unit(gl::TEXTURE0 + 1), 1);
        assert_eq!(multi_tex_coord_unit(gl::TEXTURE0 + 8), 0);
        assert_eq!(multi_tex_coord_unit(0x1234), 4);
        // Mesa: glActiveTexture(GL_TEXTURE0 + 191) is accepted, + 192 and 0x1234 are INVALID_ENUM.
        assert_eq!(active_texture_unit(gl::TEXTURE0 + 191), Ok(191));
        assert_eq!(active_texture_unit(gl::TEXTURE0 + 192), Err(GlError::InvalidEnum));
        assert_eq!(active_texture_unit(0x1234), Err(GlError::InvalidEnum));
    }
}
