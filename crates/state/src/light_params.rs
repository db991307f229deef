//! glLight{if}\[v\] and glGetLight{if}v (§2.14.2, Table 2.10), and their typed form [`LightParam`].
//!
//! One validator serves both APIs: the GL-style calls decode `(pname, values)` into a
//! [`LightParam`] (INVALID_ENUM for an unknown pname) and hand it to [`Light::set`], which checks
//! the ranges (INVALID_VALUE) before changing anything.

use crate::int_conversion::{float_to_int_color, float_to_int_truncated, int_to_float_color, outside_like_mesa, put, take};
use crate::{gl, GlError, GlResult, Light, MAX_LIGHTS};
use glam::{Mat3, Mat4, Vec3, Vec4};

/// The largest SPOT_EXPONENT (§2.14.2; Mesa's MaxSpotExponent is also 128).
pub const MAX_SPOT_EXPONENT: f32 = 128.0;

/// The light index of a `LIGHTi` enum, or INVALID_ENUM outside LIGHT0..LIGHT0+MAX_LIGHTS−1.
pub fn light_index(light: u32) -> GlResult<usize> {
    match light.checked_sub(gl::LIGHT0) {
        Some(i) if (i as usize) < MAX_LIGHTS => Ok(i as usize),
        _ => Err(GlError::InvalidEnum),
    }
}

/// How many values a glLight pname takes: 4 for the colours and POSITION, 3 for
/// SPOT_DIRECTION, 1 for the scalars; None (INVALID_ENUM) for anything else.
pub fn light_param_count(pname: u32) -> Option<usize> {
    match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::POSITION => Some(4),
        gl::SPOT_DIRECTION => Some(3),
        gl::SPOT_EXPONENT
        | gl::SPOT_CUTOFF
        | gl::CONSTANT_ATTENUATION
        | gl::LINEAR_ATTENUATION
        | gl::QUADRATIC_ATTENUATION => Some(1),
        _ => None,
    }
}

/// One light-source parameter with its value, as glLight takes it.
///
/// POSITION and SPOT_DIRECTION are in *object* coordinates when passed to [`Light::set`]
/// (which transforms them) and in eye coordinates when returned by [`Light::get`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    Position(Vec4),
    SpotDirection(Vec3),
    SpotExponent(f32),
    SpotCutoff(f32),
    ConstantAttenuation(f32),
    LinearAttenuation(f32),
    QuadraticAttenuation(f32),
}

impl LightParam {
    /// The GLenum naming this parameter.
    pub fn pname(&self) -> u32 {
        match self {
            LightParam::Ambient(_) => gl::AMBIENT,
            LightParam::Diffuse(_) => gl::DIFFUSE,
            LightParam::Specular(_) => gl::SPECULAR,
            LightParam::Position(_) => gl::POSITION,
            LightParam::SpotDirection(_) => gl::SPOT_DIRECTION,
            LightParam::SpotExponent(_) => gl::SPOT_EXPONENT,
            LightParam::SpotCutoff(_) => gl::SPOT_CUTOFF,
            LightParam::ConstantAttenuation(_) => gl::CONSTANT_ATTENUATION,
            LightParam::LinearAttenuation(_) => gl::LINEAR_ATTENUATION,
            LightParam::QuadraticAttenuation(_) => gl::QUADRATIC_ATTENUATION,
        }
    }

    /// Decode glLightfv arguments: INVALID_ENUM for an unknown pname, INVALID_VALUE if `params`
    /// is shorter than [`light_param_count`]. Ranges are checked by [`LightParam::validate`].
    pub fn from_fv(pname: u32, params: &[f32]) -> GlResult<Self> {
        let count = light_param_count(pname).ok_or(GlError::InvalidEnum)?;
        if params.len() < count {
            return Err(GlError::InvalidValue);
        }
        let v4 = || take::<4, f32>(params).map(Vec4::from_array);
        Ok(match pname {
            gl::AMBIENT => LightParam::Ambient(v4()?),
            gl::DIFFUSE => LightParam::Diffuse(v4()?),
            gl::SPECULAR => LightParam::Specular(v4()?),
            gl::POSITION => LightParam::Position(v4()?),
            gl::SPOT_DIRECTION => LightParam::SpotDirection(Vec3::from_array(take::<3, f32>(params)?)),
            gl::SPOT_EXPONENT => LightParam::SpotExponent(params[0]),
            gl::SPOT_CUTOFF => LightParam::SpotCutoff(params[0]),
            gl::CONSTANT_ATTENUATION => LightParam::ConstantAttenuation(params[0]),
            gl::LINEAR_ATTENUATION => LightParam::LinearAttenuation(params[0]),
            _ => LightParam::QuadraticAttenuation(params[0]),
        })
    }

    /// Decode glLightiv arguments: colours are converted as signed integers (Table 2.9), the
    /// other parameters directly to float (§2.14.2), then decoded as by [`LightParam::from_fv`].
    pub fn from_iv(pname: u32, params: &[i32]) -> GlResult<Self> {
        let count = light_param_count(pname).ok_or(GlError::InvalidEnum)?;
        let ints = params.get(..count).ok_or(GlError::InvalidValue)?;
        let is_color = matches!(pname, gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR);
        let mut floats = [0.0f32; 4];
        for (f, &i) in floats.iter_mut().zip(ints) {
            *f = if is_color { int_to_float_color(i) } else { i as f32 };
        }
        Self::from_fv(pname, &floats[..count])
    }

    /// §2.14.2 ranges: SPOT_EXPONENT in \[0,128\], SPOT_CUTOFF in \[0,90\] or exactly 180,
    /// attenuations ≥ 0; INVALID_VALUE otherwise. Colours, positions and directions have no
    /// range.
    ///
    /// NaN passes, as in Mesa llvmpipe, whose checks are `x < lo || x > hi` (a NaN compares
    /// false). The spec's ranges would exclude NaN; we follow Mesa because we are compared
    /// with it.
    pub fn validate(&self) -> GlResult {
        let ok = match *self {
            LightParam::SpotExponent(e) => !outside_like_mesa(e, 0.0, MAX_SPOT_EXPONENT),
            LightParam::SpotCutoff(c) => !outside_like_mesa(c, 0.0, 90.0) || c == 180.0,
            LightParam::ConstantAttenuation(k)
            | LightParam::LinearAttenuation(k)
            | LightParam::QuadraticAttenuation(k) => !outside_like_mesa(k, 0.0, f32::INFINITY),
            _ => true,
        };
        if ok { Ok(()) } else { Err(GlError::InvalidValue) }
    }

    /// The values as glGetLightfv returns them; the count written is returned.
    pub fn write_fv(&self, out: &mut [f32]) -> GlResult<usize> {
        match *self {
            LightParam::Ambient(v) | LightParam::Diffuse(v) | LightParam::Specular(v) | LightParam::Position(v) => {
                put(&v.to_array(), out)
            }
            LightParam::SpotDirection(d) => put(&d.to_array(), out),
            LightParam::SpotExponent(x)
            | LightParam::SpotCutoff(x)
            | LightParam::ConstantAttenuation(x)
            | LightParam::LinearAttenuation(x)
            | LightParam::QuadraticAttenuation(x) => put(&[x], out),
        }
    }

    /// The values as glGetLightiv returns them: colours through Mesa's `FLOAT_TO_INT`, all
    /// other values truncated toward zero (Mesa llvmpipe casts; 1.7 → 1, −2.5 → −2).
    pub fn write_iv(&self, out: &mut [i32]) -> GlResult<usize> {
        let color = |v: Vec4| v.to_array().map(float_to_int_color);
        match *self {
            LightParam::Ambient(v) | LightParam::Diffuse(v) | LightParam::Specular(v) => put(&color(v), out),
            LightParam::Position(v) => put(&v.to_array().map(float_to_int_truncated), out),
            LightParam::SpotDirection(d) => put(&d.to_array().map(float_to_int_truncated), out),
            LightParam::SpotExponent(x)
            | LightParam::SpotCutoff(x)
            | LightParam::ConstantAttenuation(x)
            | LightParam::LinearAttenuation(x)
            | LightParam::QuadraticAttenuation(x) => put(&[float_to_int_truncated(x)], out),
        }
    }
}

/// Mesa llvmpipe skips a glLight / glLightModel value equal (by `==`) to the stored one, so
/// setting −0 over +0 keeps +0; we do the same so the stored bits agree.
pub(crate) fn store<T: PartialEq>(slot: &mut T, value: T) {
    if *slot != value {
        *slot = value;
    }
}

impl Light {
    /// Set one parameter (the typed glLight). Checks [`LightParam::validate`] first; on error
    /// nothing changes.
    ///
    /// §2.14.2: POSITION is transformed by `modelview` (the matrix current at the call) and
    /// stored in eye coordinates, w kept; SPOT_DIRECTION by its upper-left 3×3 (not the
    /// inverse transpose), stored unnormalised. A value equal to the stored one is not
    /// written (Mesa's early-out, visible only in the sign of a zero). Both are computed in the same order as
    /// Mesa's TRANSFORM_POINT / TRANSFORM_DIRECTION, so the stored floats match Mesa's.
    pub fn set(&mut self, p: LightParam, modelview: &Mat4) -> GlResult {
        p.validate()?;
        match p {
            LightParam::Ambient(v) => store(&mut self.ambient, v),
            LightParam::Diffuse(v) => store(&mut self.diffuse, v),
            LightParam::Specular(v) => store(&mut self.specular, v),
            LightParam::Position(v) => store(&mut self.position, *modelview * v),
            LightParam::SpotDirection(d) => store(&mut self.spot_direction, Mat3::from_mat4(*modelview) * d),
            LightParam::SpotExponent(x) => store(&mut self.spot_exponent, x),
            LightParam::SpotCutoff(x) => store(&mut self.spot_cutoff, x),
            LightParam::ConstantAttenuation(x) => store(&mut self.constant_attenuation, x),
            LightParam::LinearAttenuation(x) => store(&mut self.linear_attenuation, x),
            LightParam::QuadraticAttenuation(x) => store(&mut self.quadratic_attenuation, x),
        }
        Ok(())
    }

    /// glLightfv: INVALID_ENUM for a bad pname, INVALID_VALUE for an out-of-range value
    /// (see [`LightParam::validate`]); on error nothing changes.
    pub fn set_fv(&mut self, pname: u32, params: &[f32], modelview: &Mat4) -> GlResult {
        self.set(LightParam::from_fv(pname, params)?, modelview)
    }

    /// glLightiv: colours converted as signed integers (Table 2.9), others as plain numbers.
    pub fn set_iv(&mut self, pname: u32, params: &[i32], modelview: &Mat4) -> GlResult {
        self.set(LightParam::from_iv(pname, params)?, modelview)
    }

    /// glLightf as the spec defines it: a pname that takes more than one value is
    /// INVALID_ENUM (§2.14.2).
    ///
    /// Mesa llvmpipe differs: it accepts any pname and pads the value to (v, 0, 0, 0) — see
    /// [`Light::set_f_like_mesa`].
    pub fn set_f(&mut self, pname: u32, param: f32, modelview: &Mat4) -> GlResult {
        match light_param_count(pname) {
            Some(1) => self.set_fv(pname, &[param], modelview),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glLighti as the spec defines it (see [`Light::set_f`]).
    pub fn set_i(&mut self, pname: u32, param: i32, modelview: &Mat4) -> GlResult {
        match light_param_count(pname) {
            Some(1) => self.set_iv(pname, &[param], modelview),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glLightf as Mesa 22.3.6 (llvmpipe) runs it: the value is padded to (v, 0, 0, 0) and passed
    /// to glLightfv, so `glLightf(LIGHT0, POSITION, 3)` sets the position to M·(3,0,0,0) with no
    /// error, where the spec says INVALID_ENUM.
    pub fn set_f_like_mesa(&mut self, pname: u32, param: f32, modelview: &Mat4) -> GlResult {
        self.set_fv(pname, &[param, 0.0, 0.0, 0.0], modelview)
    }

    /// glLighti as Mesa 22.3.6 runs it: padded to (i, 0, 0, 0) and passed to glLightiv, so a
    /// colour becomes (c, 2⁻³², 2⁻³², 2⁻³²) — Table 2.9 maps the integer 0 to 2⁻³², not 0.
    pub fn set_i_like_mesa(&mut self, pname: u32, param: i32, modelview: &Mat4) -> GlResult {
        self.set_iv(pname, &[param, 0, 0, 0], modelview)
    }

    /// The stored value of one parameter (glGetLight): POSITION and SPOT_DIRECTION in eye
    /// coordinates. INVALID_ENUM for a bad pname.
    pub fn get(&self, pname: u32) -> GlResult<LightParam> {
        Ok(match pname {
            gl::AMBIENT => LightParam::Ambient(self.ambient),
            gl::DIFFUSE => LightParam::Diffuse(self.diffuse),
            gl::SPECULAR => LightParam::Specular(self.specular),
            gl::POSITION => LightParam::Position(self.position),
            gl::SPOT_DIRECTION => LightParam::SpotDirection(self.spot_direction),
            gl::SPOT_EXPONENT => LightParam::SpotExponent(self.spot_exponent),
            gl::SPOT_CUTOFF => LightParam::SpotCutoff(self.spot_cutoff),
            gl::CONSTANT_ATTENUATION => LightParam::ConstantAttenuation(self.constant_attenuation),
            gl::LINEAR_ATTENUATION => LightParam::LinearAttenuation(self.linear_attenuation),
            gl::QUADRATIC_ATTENUATION => LightParam::QuadraticAttenuation(self.quadratic_attenuation),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// glGetLightfv: writes the stored values, returns how many. On error `out` is untouched.
    pub fn get_fv(&self, pname: u32, out: &mut [f32]) -> GlResult<usize> {
        self.get(pname)?.write_fv(out)
    }

    /// glGetLightiv: colours via Mesa's `FLOAT_TO_INT`, other values truncated (see
    /// [`LightParam::write_iv`]). On error `out` is untouched.
    pub fn get_iv(&self, pname: u32, out: &mut [i32]) -> GlResult<usize> {
        self.get(pname)?.write_iv(out)
    }
}
