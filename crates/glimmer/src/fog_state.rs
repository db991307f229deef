//! glFog (§3.10): the FOG_BIT group's values and how glFogf/fv/i/iv set them, with Mesa's
//! validation (measured by conformance/programs/fog.c).

use glimmer_state::int_conversion::int_to_float_color;
use glimmer_state::{gl, FogMode, GlError, GlResult, Vec4};

/// FOG_BIT (the enable is GL_FOG's inert-capability bit, saved with the group).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogGroup {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    /// Clamped to \[0, 1\] when specified.
    pub color: Vec4,
    pub index: f32,
    /// GL_FOG_COORD_SRC (GL 1.4): FRAGMENT_DEPTH, or FOG_COORD (the current fog coordinate,
    /// which stays 0: glFogCoord is not implemented).
    pub coord_src: u32,
}

impl Default for FogGroup {
    fn default() -> Self {
        // Table 6.9: EXP, density 1, start 0, end 1, colour (0, 0, 0, 0), index 0.
        FogGroup {
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            index: 0.0,
            coord_src: gl::FRAGMENT_DEPTH,
        }
    }
}

impl FogGroup {
    /// glFogfv (glFogf passes its value then zeros, as Mesa does: glFogf(GL_FOG_COLOR, r)
    /// sets (r, 0, 0, 0)). Nothing changes on an error.
    pub fn set_fv(&mut self, pname: u32, v: &[f32; 4]) -> GlResult {
        match pname {
            gl::FOG_MODE => self.mode = FogMode::from_gl(v[0] as u32).ok_or(GlError::InvalidEnum)?,
            gl::FOG_DENSITY => {
                // §3.10: a negative density is an error (0 is allowed).
                if v[0] < 0.0 || v[0].is_nan() {
                    return Err(GlError::InvalidValue);
                }
                self.density = v[0];
            }
            gl::FOG_START => self.start = v[0],
            gl::FOG_END => self.end = v[0],
            gl::FOG_INDEX => self.index = v[0],
            gl::FOG_COLOR => self.color = Vec4::from_array(*v).clamp(Vec4::ZERO, Vec4::ONE),
            gl::FOG_COORD_SRC => self.set_coord_src(v[0] as u32)?,
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// glFogiv: the colour's components converted as signed integers (Table 2.9), the other
    /// values directly.
    pub fn set_iv(&mut self, pname: u32, v: &[i32; 4]) -> GlResult {
        let floats = if pname == gl::FOG_COLOR { v.map(int_to_float_color) } else { v.map(|x| x as f32) };
        match pname {
            // Enums go through as integers (a float would round large values).
            gl::FOG_MODE => self.mode = FogMode::from_gl(v[0] as u32).ok_or(GlError::InvalidEnum)?,
            gl::FOG_COORD_SRC => self.set_coord_src(v[0] as u32)?,
            _ => self.set_fv(pname, &floats)?,
        }
        Ok(())
    }

    fn set_coord_src(&mut self, src: u32) -> GlResult {
        match src {
            gl::FRAGMENT_DEPTH | gl::FOG_COORD => {
                self.coord_src = src;
                Ok(())
            }
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// How many values glFogfv / glFogiv read for `pname` (None: not a fog parameter, an
/// INVALID_ENUM).
pub fn fog_param_count(pname: u32) -> Option<usize> {
    match pname {
        gl::FOG_COLOR => Some(4),
        gl::FOG_MODE | gl::FOG_DENSITY | gl::FOG_START | gl::FOG_END | gl::FOG_INDEX | gl::FOG_COORD_SRC => Some(1),
        _ => None,
    }
}
