//! glLightModel{if}\[v\] and the glGet queries of the light-model state (§2.14.2, Table 2.10),
//! and their typed form [`LightModelParam`].

use crate::int_conversion::{bool_to_f32, float_to_int_color, int_to_float_color, put, take};
use crate::{gl, ColorControl, GlError, GlResult, LightModel};
use glam::Vec4;

/// How many values a glLightModel pname takes: 4 for LIGHT_MODEL_AMBIENT, 1 for
/// LOCAL_VIEWER, TWO_SIDE and COLOR_CONTROL; None (INVALID_ENUM) otherwise.
pub fn light_model_param_count(pname: u32) -> Option<usize> {
    match pname {
        gl::LIGHT_MODEL_AMBIENT => Some(4),
        gl::LIGHT_MODEL_LOCAL_VIEWER | gl::LIGHT_MODEL_TWO_SIDE | gl::LIGHT_MODEL_COLOR_CONTROL => Some(1),
        _ => None,
    }
}

/// One light-model parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightModelParam {
    Ambient(Vec4),
    LocalViewer(bool),
    TwoSide(bool),
    ColorControl(ColorControl),
}

impl LightModelParam {
    /// The GLenum naming this parameter.
    pub fn pname(&self) -> u32 {
        match self {
            LightModelParam::Ambient(_) => gl::LIGHT_MODEL_AMBIENT,
            LightModelParam::LocalViewer(_) => gl::LIGHT_MODEL_LOCAL_VIEWER,
            LightModelParam::TwoSide(_) => gl::LIGHT_MODEL_TWO_SIDE,
            LightModelParam::ColorControl(_) => gl::LIGHT_MODEL_COLOR_CONTROL,
        }
    }

    /// Decode glLightModelfv arguments. Booleans are FALSE iff the value is 0 (so −0 is FALSE
    /// and NaN TRUE); a COLOR_CONTROL value other than SINGLE_COLOR or SEPARATE_SPECULAR_COLOR
    /// is INVALID_ENUM (as in Mesa llvmpipe). A short `params` is INVALID_VALUE.
    pub fn from_fv(pname: u32, params: &[f32]) -> GlResult<Self> {
        let count = light_model_param_count(pname).ok_or(GlError::InvalidEnum)?;
        if params.len() < count {
            return Err(GlError::InvalidValue);
        }
        Ok(match pname {
            gl::LIGHT_MODEL_AMBIENT => LightModelParam::Ambient(Vec4::from_array(take::<4, f32>(params)?)),
            gl::LIGHT_MODEL_LOCAL_VIEWER => LightModelParam::LocalViewer(params[0] != 0.0),
            gl::LIGHT_MODEL_TWO_SIDE => LightModelParam::TwoSide(params[0] != 0.0),
            _ => {
                let v = params[0];
                let control = if v == gl::SINGLE_COLOR as f32 {
                    ColorControl::SingleColor
                } else if v == gl::SEPARATE_SPECULAR_COLOR as f32 {
                    ColorControl::SeparateSpecularColor
                } else {
                    return Err(GlError::InvalidEnum);
                };
                LightModelParam::ColorControl(control)
            }
        })
    }

    /// Decode glLightModeliv arguments: LIGHT_MODEL_AMBIENT as signed-integer colours
    /// (Table 2.9), the rest as plain numbers.
    pub fn from_iv(pname: u32, params: &[i32]) -> GlResult<Self> {
        let count = light_model_param_count(pname).ok_or(GlError::InvalidEnum)?;
        let ints = params.get(..count).ok_or(GlError::InvalidValue)?;
        let is_color = pname == gl::LIGHT_MODEL_AMBIENT;
        let mut floats = [0.0f32; 4];
        for (f, &i) in floats.iter_mut().zip(ints) {
            *f = if is_color { int_to_float_color(i) } else { i as f32 };
        }
        Self::from_fv(pname, &floats[..count])
    }

    /// glGetFloatv of this parameter: booleans as 1.0 / 0.0, COLOR_CONTROL as its enum value.
    pub fn write_fv(&self, out: &mut [f32]) -> GlResult<usize> {
        match *self {
            LightModelParam::Ambient(v) => put(&v.to_array(), out),
            LightModelParam::LocalViewer(b) | LightModelParam::TwoSide(b) => put(&[bool_to_f32(b)], out),
            LightModelParam::ColorControl(c) => put(&[c.to_gl() as f32], out),
        }
    }

    /// glGetIntegerv of this parameter: the ambient colour through Mesa's `FLOAT_TO_INT`,
    /// booleans as 1 / 0, COLOR_CONTROL as its enum value.
    pub fn write_iv(&self, out: &mut [i32]) -> GlResult<usize> {
        match *self {
            LightModelParam::Ambient(v) => put(&v.to_array().map(float_to_int_color), out),
            LightModelParam::LocalViewer(b) | LightModelParam::TwoSide(b) => put(&[b as i32], out),
            LightModelParam::ColorControl(c) => put(&[c.to_gl() as i32], out),
        }
    }
}

impl LightModel {
    /// Set one parameter (the typed glLightModel); every typed value is valid.
    pub fn set(&mut self, p: LightModelParam) {
        match p {
            LightModelParam::Ambient(v) => crate::light_params::store(&mut self.ambient, v),
            LightModelParam::LocalViewer(b) => self.local_viewer = b,
            LightModelParam::TwoSide(b) => self.two_side = b,
            LightModelParam::ColorControl(c) => self.color_control = c,
        }
    }

    /// glLightModelfv. On error nothing changes.
    pub fn set_fv(&mut self, pname: u32, params: &[f32]) -> GlResult {
        self.set(LightModelParam::from_fv(pname, params)?);
        Ok(())
    }

    /// glLightModeliv. On error nothing changes.
    pub fn set_iv(&mut self, pname: u32, params: &[i32]) -> GlResult {
        self.set(LightModelParam::from_iv(pname, params)?);
        Ok(())
    }

    /// glLightModelf as the spec defines it: LIGHT_MODEL_AMBIENT (four values) is INVALID_ENUM.
    ///
    /// Mesa llvmpipe pads the value to (v, 0, 0, 0) instead — see
    /// [`LightModel::set_f_like_mesa`].
    pub fn set_f(&mut self, pname: u32, param: f32) -> GlResult {
        match light_model_param_count(pname) {
            Some(1) => self.set_fv(pname, &[param]),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glLightModeli as the spec defines it (see [`LightModel::set_f`]).
    pub fn set_i(&mut self, pname: u32, param: i32) -> GlResult {
        match light_model_param_count(pname) {
            Some(1) => self.set_iv(pname, &[param]),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glLightModelf as Mesa 22.3.6 runs it: `glLightModelf(LIGHT_MODEL_AMBIENT, 0.5)` sets the
    /// ambient to (0.5, 0, 0, 0) with no error.
    pub fn set_f_like_mesa(&mut self, pname: u32, param: f32) -> GlResult {
        self.set_fv(pname, &[param, 0.0, 0.0, 0.0])
    }

    /// glLightModeli as Mesa 22.3.6 runs it: padded to (i, 0, 0, 0) and passed to
    /// glLightModeliv, so the ambient becomes (c, 2⁻³², 2⁻³², 2⁻³²).
    pub fn set_i_like_mesa(&mut self, pname: u32, param: i32) -> GlResult {
        self.set_iv(pname, &[param, 0, 0, 0])
    }

    /// The value of one parameter; INVALID_ENUM for a bad pname.
    pub fn get(&self, pname: u32) -> GlResult<LightModelParam> {
        Ok(match pname {
            gl::LIGHT_MODEL_AMBIENT => LightModelParam::Ambient(self.ambient),
            gl::LIGHT_MODEL_LOCAL_VIEWER => LightModelParam::LocalViewer(self.local_viewer),
            gl::LIGHT_MODEL_TWO_SIDE => LightModelParam::TwoSide(self.two_side),
            gl::LIGHT_MODEL_COLOR_CONTROL => LightModelParam::ColorControl(self.color_control),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// glGetFloatv of a light-model pname. On error `out` is untouched.
    pub fn get_fv(&self, pname: u32, out: &mut [f32]) -> GlResult<usize> {
        self.get(pname)?.write_fv(out)
    }

    /// glGetIntegerv of a light-model pname. On error `out` is untouched.
    pub fn get_iv(&self, pname: u32, out: &mut [i32]) -> GlResult<usize> {
        self.get(pname)?.write_iv(out)
    }
}
