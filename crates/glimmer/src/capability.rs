//! The capabilities of glEnable / glDisable / glIsEnabled that glimmer implements.

use glimmer_state::{gl, MAX_CLIP_PLANES, MAX_LIGHTS};

/// A server-side capability (§2.x, Table 6.x "enable" rows).
///
/// Only capabilities whose effect glimmer implements are accepted. `Dither`, `AutoNormal` and
/// `Texture2D` are accepted because, in glimmer, they have no visible effect in Mesa either:
/// llvmpipe does not dither 8-bit buffers, AUTO_NORMAL only affects evaluators (not exported),
/// and without any texture image the 2D texture is incomplete, so texturing acts as disabled.
///
/// The `INERT` capabilities are valid GL enables whose feature glimmer does not implement
/// (but GL_ALPHA_TEST, GL_FOG, GL_POLYGON_OFFSET_FILL and the stipples, stored among them and implemented:
/// the pipeline reads their bits). They are stored and queried like the others. With the entry
/// points glimmer exports they keep their initial parameters (alpha func ALWAYS, no stencil
/// buffer, no texture images, no evaluators), under which enabling them
/// changes nothing in Mesa either — except the smooth (antialiasing) modes and the
/// polygon offset of unfilled polygons (GL_POLYGON_OFFSET_LINE, _POINT), for which the
/// context prints a warning once. Any other value is INVALID_ENUM.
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
    /// GL_SCISSOR_TEST (§4.1.2).
    ScissorTest,
    /// GL_CLIP_PLANE0 + i (§2.12), i < MAX_CLIP_PLANES.
    ClipPlane(u8),
    /// One of the `INERT` capabilities, by its index there.
    Inert(u8),
}

/// Valid capabilities that are stored but have no implementation (see [`Capability`]).
pub const INERT: [u32; 25] = [
    gl::ALPHA_TEST,
    gl::STENCIL_TEST,
    gl::FOG,
    gl::POLYGON_OFFSET_FILL,
    gl::POLYGON_OFFSET_LINE,
    gl::POLYGON_OFFSET_POINT,
    gl::LINE_SMOOTH,
    gl::POINT_SMOOTH,
    gl::POLYGON_SMOOTH,
    gl::LINE_STIPPLE,
    gl::POLYGON_STIPPLE,
    gl::TEXTURE_1D,
    gl::TEXTURE_GEN_S,
    gl::TEXTURE_GEN_T,
    gl::TEXTURE_GEN_R,
    gl::TEXTURE_GEN_Q,
    gl::COLOR_LOGIC_OP,
    gl::INDEX_LOGIC_OP,
    gl::MULTISAMPLE,
    gl::MAP1_VERTEX_3,
    gl::MAP2_VERTEX_3,
    gl::TEXTURE_CUBE_MAP,
    gl::SAMPLE_ALPHA_TO_COVERAGE,
    gl::SAMPLE_COVERAGE,
    gl::SAMPLE_ALPHA_TO_ONE,
];

/// Inert capabilities that do change Mesa's image when enabled: glimmer warns about them.
/// (GL_POLYGON_OFFSET_LINE and _POINT move the depths of polygons drawn in those modes.)
pub fn has_visible_effect(cap: u32) -> bool {
    matches!(cap, gl::LINE_SMOOTH | gl::POINT_SMOOTH | gl::POLYGON_SMOOTH | gl::POLYGON_OFFSET_LINE | gl::POLYGON_OFFSET_POINT)
}

/// GL_ALPHA_TEST's bit in `MiscEnables::inert`: stored as an inert capability, but
/// implemented (the pipeline reads it; COLOR_BUFFER_BIT saves it with the group).
pub const ALPHA_TEST_BIT: u32 = 1 << inert_index(gl::ALPHA_TEST);

/// GL_FOG's bit in `MiscEnables::inert`: stored as an inert capability, but implemented
/// (the pipeline reads it, see `Context::fragment_state`; FOG_BIT saves it with the group).
pub const FOG_BIT: u32 = 1 << inert_index(gl::FOG);

/// GL_POLYGON_OFFSET_FILL's bit in `MiscEnables::inert`: stored as an inert capability, but
/// implemented (the pipeline reads it, see `Context::fragment_state`).
pub const POLYGON_OFFSET_FILL_BIT: u32 = 1 << inert_index(gl::POLYGON_OFFSET_FILL);

/// GL_LINE_STIPPLE's bit in `MiscEnables::inert`: stored as an inert capability, but
/// implemented (see `Context::primitive_state`; LINE_BIT saves it with the group).
pub const LINE_STIPPLE_BIT: u32 = 1 << inert_index(gl::LINE_STIPPLE);

/// GL_POLYGON_STIPPLE's bit in `MiscEnables::inert`: stored as an inert capability, but
/// implemented (see `Context::fragment_state`; POLYGON_BIT saves it with the group).
pub const POLYGON_STIPPLE_BIT: u32 = 1 << inert_index(gl::POLYGON_STIPPLE);

/// The three polygon-offset enables' bits in `MiscEnables::inert` (saved with POLYGON_BIT too).
pub const POLYGON_OFFSET_BITS: u32 =
    POLYGON_OFFSET_FILL_BIT | 1 << inert_index(gl::POLYGON_OFFSET_LINE) | 1 << inert_index(gl::POLYGON_OFFSET_POINT);

/// GL_MULTISAMPLE is the one inert capability that starts enabled (§3.2.1): its bit in
/// `MiscEnables::inert`, found from its index in [`INERT`].
pub const INITIALLY_ENABLED_INERT: u32 = 1 << inert_index(gl::MULTISAMPLE);

/// The index of `cap` in [`INERT`] (a compile-time error if it is not there).
const fn inert_index(cap: u32) -> u32 {
    let mut i = 0;
    while i < INERT.len() {
        if INERT[i] == cap {
            return i as u32;
        }
        i += 1;
    }
    panic!("not an inert capability")
}

impl Capability {
    /// GL_ALPHA_TEST (§4.1.4).
    pub const ALPHA_TEST: Capability = Capability::Inert(inert_index(gl::ALPHA_TEST) as u8);
    /// GL_FOG (§3.10).
    pub const FOG: Capability = Capability::Inert(inert_index(gl::FOG) as u8);

    pub fn from_gl(cap: u32) -> Option<Self> {
        if (gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&cap) {
            return Some(Capability::Light((cap - gl::LIGHT0) as u8));
        }
        if (gl::CLIP_PLANE0..gl::CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&cap) {
            return Some(Capability::ClipPlane((cap - gl::CLIP_PLANE0) as u8));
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
            gl::SCISSOR_TEST => Capability::ScissorTest,
            _ => Capability::Inert(INERT.iter().position(|&c| c == cap)? as u8),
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
            Capability::ScissorTest => gl::SCISSOR_TEST,
            Capability::ClipPlane(i) => gl::CLIP_PLANE0 + i as u32,
            Capability::Inert(i) => INERT[i as usize],
        }
    }
}
