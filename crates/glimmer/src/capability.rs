//! The capabilities of glEnable / glDisable / glIsEnabled that glimmer implements.

use glimmer_state::{gl, MAX_LIGHTS};

/// A server-side capability (§2.x, Table 6.x "enable" rows).
///
/// Only capabilities whose effect glimmer implements are accepted. `Dither`, `AutoNormal` and
/// `Texture2D` are accepted because, in glimmer, they have no visible effect in Mesa either:
/// llvmpipe does not dither 8-bit buffers, AUTO_NORMAL only affects evaluators (not exported),
/// and without any texture image the 2D texture is incomplete, so texturing acts as disabled.
/// Anything else (fog, stencil, …) is INVALID_ENUM rather than a silently wrong image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    Lighting,
    Light(u8),
    Normalize,
    RescaleNormal,
    ColorMaterial,
    CullFace,
    DepthTest,
    Blend,
    ColorSum,
    Dither,
    AutoNormal,
    Texture2D,
}

impl Capability {
    pub fn from_gl(cap: u32) -> Option<Self> {
        if (gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&cap) {
            return Some(Capability::Light((cap - gl::LIGHT0) as u8));
        }
        Some(match cap {
            gl::LIGHTING => Capability::Lighting,
            gl::NORMALIZE => Capability::Normalize,
            gl::RESCALE_NORMAL => Capability::RescaleNormal,
            gl::COLOR_MATERIAL => Capability::ColorMaterial,
            gl::CULL_FACE => Capability::CullFace,
            gl::DEPTH_TEST => Capability::DepthTest,
            gl::BLEND => Capability::Blend,
            gl::COLOR_SUM => Capability::ColorSum,
            gl::DITHER => Capability::Dither,
            gl::AUTO_NORMAL => Capability::AutoNormal,
            gl::TEXTURE_2D => Capability::Texture2D,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            Capability::Lighting => gl::LIGHTING,
            Capability::Light(i) => gl::LIGHT0 + i as u32,
            Capability::Normalize => gl::NORMALIZE,
            Capability::RescaleNormal => gl::RESCALE_NORMAL,
            Capability::ColorMaterial => gl::COLOR_MATERIAL,
            Capability::CullFace => gl::CULL_FACE,
            Capability::DepthTest => gl::DEPTH_TEST,
            Capability::Blend => gl::BLEND,
            Capability::ColorSum => gl::COLOR_SUM,
            Capability::Dither => gl::DITHER,
            Capability::AutoNormal => gl::AUTO_NORMAL,
            Capability::Texture2D => gl::TEXTURE_2D,
        }
    }
}
