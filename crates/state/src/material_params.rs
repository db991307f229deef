//! glMaterial{if}\[v\] and glGetMaterial{if}v (§2.14.2, Table 2.10), and their typed form
//! [`MaterialParam`].

use crate::int_conversion::{float_to_int_color, float_to_int_rounded, int_to_float_color, outside_like_mesa, put, take};
use crate::{gl, ColorMaterial, ColorMaterialMode, Face, GlError, GlResult, Material};
use glam::Vec4;

/// The largest SHININESS (§2.14.2; Mesa's MaxShininess is also 128).
pub const MAX_SHININESS: f32 = 128.0;

/// How many values a glMaterial pname takes: 4 for the colours and AMBIENT_AND_DIFFUSE,
/// 1 for SHININESS, 3 for COLOR_INDEXES; None (INVALID_ENUM) otherwise.
pub fn material_param_count(pname: u32) -> Option<usize> {
    match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::AMBIENT_AND_DIFFUSE | gl::SPECULAR | gl::EMISSION => Some(4),
        gl::SHININESS => Some(1),
        gl::COLOR_INDEXES => Some(3),
        _ => None,
    }
}

/// One material parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    /// Sets both the ambient and the diffuse colour (not a glGetMaterial pname).
    AmbientAndDiffuse(Vec4),
    Specular(Vec4),
    Emission(Vec4),
    Shininess(f32),
    /// am, dm, sm (§2.14.5).
    ColorIndexes([f32; 3]),
}

impl MaterialParam {
    /// The GLenum naming this parameter.
    pub fn pname(&self) -> u32 {
        match self {
            MaterialParam::Ambient(_) => gl::AMBIENT,
            MaterialParam::Diffuse(_) => gl::DIFFUSE,
            MaterialParam::AmbientAndDiffuse(_) => gl::AMBIENT_AND_DIFFUSE,
            MaterialParam::Specular(_) => gl::SPECULAR,
            MaterialParam::Emission(_) => gl::EMISSION,
            MaterialParam::Shininess(_) => gl::SHININESS,
            MaterialParam::ColorIndexes(_) => gl::COLOR_INDEXES,
        }
    }

    /// Decode glMaterialfv arguments (INVALID_ENUM for a bad pname, INVALID_VALUE if `params`
    /// is short). Ranges are checked by [`MaterialParam::validate`].
    pub fn from_fv(pname: u32, params: &[f32]) -> GlResult<Self> {
        let count = material_param_count(pname).ok_or(GlError::InvalidEnum)?;
        if params.len() < count {
            return Err(GlError::InvalidValue);
        }
        let v4 = || take::<4, f32>(params).map(Vec4::from_array);
        Ok(match pname {
            gl::AMBIENT => MaterialParam::Ambient(v4()?),
            gl::DIFFUSE => MaterialParam::Diffuse(v4()?),
            gl::AMBIENT_AND_DIFFUSE => MaterialParam::AmbientAndDiffuse(v4()?),
            gl::SPECULAR => MaterialParam::Specular(v4()?),
            gl::EMISSION => MaterialParam::Emission(v4()?),
            gl::SHININESS => MaterialParam::Shininess(params[0]),
            _ => MaterialParam::ColorIndexes(take::<3, f32>(params)?),
        })
    }

    /// Decode glMaterialiv arguments: colours as signed integers (Table 2.9), SHININESS and
    /// COLOR_INDEXES as plain numbers.
    pub fn from_iv(pname: u32, params: &[i32]) -> GlResult<Self> {
        let count = material_param_count(pname).ok_or(GlError::InvalidEnum)?;
        let ints = params.get(..count).ok_or(GlError::InvalidValue)?;
        let is_color = count == 4;
        let mut floats = [0.0f32; 4];
        for (f, &i) in floats.iter_mut().zip(ints) {
            *f = if is_color { int_to_float_color(i) } else { i as f32 };
        }
        Self::from_fv(pname, &floats[..count])
    }

    /// §2.14.2: SHININESS must be in \[0,128\], else INVALID_VALUE. NaN passes, as in Mesa
    /// llvmpipe (its check is `s < 0 || s > 128`); the spec's range would exclude it.
    pub fn validate(&self) -> GlResult {
        match *self {
            MaterialParam::Shininess(s) if outside_like_mesa(s, 0.0, MAX_SHININESS) => Err(GlError::InvalidValue),
            _ => Ok(()),
        }
    }

    /// The values as glGetMaterialfv returns them.
    pub fn write_fv(&self, out: &mut [f32]) -> GlResult<usize> {
        match *self {
            MaterialParam::Ambient(v)
            | MaterialParam::Diffuse(v)
            | MaterialParam::AmbientAndDiffuse(v)
            | MaterialParam::Specular(v)
            | MaterialParam::Emission(v) => put(&v.to_array(), out),
            MaterialParam::Shininess(s) => put(&[s], out),
            MaterialParam::ColorIndexes(i) => put(&i, out),
        }
    }

    /// The values as glGetMaterialiv returns them: colours via Mesa's `FLOAT_TO_INT`,
    /// SHININESS and COLOR_INDEXES rounded half away from zero (Mesa uses `lroundf`).
    pub fn write_iv(&self, out: &mut [i32]) -> GlResult<usize> {
        match *self {
            MaterialParam::Ambient(v)
            | MaterialParam::Diffuse(v)
            | MaterialParam::AmbientAndDiffuse(v)
            | MaterialParam::Specular(v)
            | MaterialParam::Emission(v) => put(&v.to_array().map(float_to_int_color), out),
            MaterialParam::Shininess(s) => put(&[float_to_int_rounded(s)], out),
            MaterialParam::ColorIndexes(i) => put(&i.map(float_to_int_rounded), out),
        }
    }
}

impl Material {
    /// Set one parameter of this face (the typed glMaterial). INVALID_VALUE for a shininess
    /// outside \[0,128\]; on error nothing changes.
    pub fn set(&mut self, p: MaterialParam) -> GlResult {
        p.validate()?;
        match p {
            MaterialParam::Ambient(v) => self.ambient = v,
            MaterialParam::Diffuse(v) => self.diffuse = v,
            MaterialParam::AmbientAndDiffuse(v) => {
                self.ambient = v;
                self.diffuse = v;
            }
            MaterialParam::Specular(v) => self.specular = v,
            MaterialParam::Emission(v) => self.emission = v,
            MaterialParam::Shininess(s) => self.shininess = s,
            MaterialParam::ColorIndexes(i) => self.color_indexes = i,
        }
        Ok(())
    }

    /// The value of one parameter (glGetMaterial). AMBIENT_AND_DIFFUSE is not a query pname:
    /// INVALID_ENUM, like any other bad pname.
    pub fn get(&self, pname: u32) -> GlResult<MaterialParam> {
        Ok(match pname {
            gl::AMBIENT => MaterialParam::Ambient(self.ambient),
            gl::DIFFUSE => MaterialParam::Diffuse(self.diffuse),
            gl::SPECULAR => MaterialParam::Specular(self.specular),
            gl::EMISSION => MaterialParam::Emission(self.emission),
            gl::SHININESS => MaterialParam::Shininess(self.shininess),
            gl::COLOR_INDEXES => MaterialParam::ColorIndexes(self.color_indexes),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// glGetMaterialfv of this face. On error `out` is untouched.
    pub fn get_fv(&self, pname: u32, out: &mut [f32]) -> GlResult<usize> {
        self.get(pname)?.write_fv(out)
    }

    /// glGetMaterialiv of this face (see [`MaterialParam::write_iv`]). On error `out` is
    /// untouched.
    pub fn get_iv(&self, pname: u32, out: &mut [i32]) -> GlResult<usize> {
        self.get(pname)?.write_iv(out)
    }
}

/// The typed glMaterial for a face selection: validates once, then sets the face(s).
pub fn set_material(front: &mut Material, back: &mut Material, face: Face, p: MaterialParam) -> GlResult {
    p.validate()?;
    if face.includes_front() {
        front.set(p)?;
    }
    if face.includes_back() {
        back.set(p)?;
    }
    Ok(())
}

/// glMaterialfv: face FRONT, BACK or FRONT_AND_BACK (else INVALID_ENUM), then the pname
/// (INVALID_ENUM), then SHININESS ∈ \[0,128\] (INVALID_VALUE) — Mesa llvmpipe's order. On error
/// nothing changes.
pub fn set_material_fv(front: &mut Material, back: &mut Material, face: u32, pname: u32, params: &[f32]) -> GlResult {
    let face = Face::from_gl(face).ok_or(GlError::InvalidEnum)?;
    set_material(front, back, face, MaterialParam::from_fv(pname, params)?)
}

/// glMaterialiv: colours as signed integers (Table 2.9), otherwise as [`set_material_fv`].
pub fn set_material_iv(front: &mut Material, back: &mut Material, face: u32, pname: u32, params: &[i32]) -> GlResult {
    let face = Face::from_gl(face).ok_or(GlError::InvalidEnum)?;
    set_material(front, back, face, MaterialParam::from_iv(pname, params)?)
}

/// glMaterialf as the spec defines it: only SHININESS takes a single value; any other pname
/// is INVALID_ENUM (after the face check).
///
/// Mesa llvmpipe gives no error for a vector pname, but its remaining three components are
/// read from uninitialised memory (seen as garbage in our OSMesa probe) — no value can match
/// it. [`set_material_f_like_mesa`] keeps Mesa's error behaviour with zeros there.
pub fn set_material_f(front: &mut Material, back: &mut Material, face: u32, pname: u32, param: f32) -> GlResult {
    let face = Face::from_gl(face).ok_or(GlError::InvalidEnum)?;
    match material_param_count(pname) {
        Some(1) => set_material(front, back, face, MaterialParam::from_fv(pname, &[param])?),
        _ => Err(GlError::InvalidEnum),
    }
}

/// glMateriali as the spec defines it (see [`set_material_f`]).
pub fn set_material_i(front: &mut Material, back: &mut Material, face: u32, pname: u32, param: i32) -> GlResult {
    set_material_f(front, back, face, pname, param as f32)
}

/// glMaterialf as Mesa 22.3.6 runs it: no INVALID_ENUM for a vector pname; the value becomes
/// the first component and (our choice where Mesa reads undefined memory) 0 the others.
pub fn set_material_f_like_mesa(front: &mut Material, back: &mut Material, face: u32, pname: u32, param: f32) -> GlResult {
    set_material_fv(front, back, face, pname, &[param, 0.0, 0.0, 0.0])
}

/// glMateriali as Mesa 22.3.6 runs it: the integer is converted *directly* to float (even for a
/// colour pname — Mesa does not apply Table 2.9 here), then as [`set_material_f_like_mesa`].
pub fn set_material_i_like_mesa(front: &mut Material, back: &mut Material, face: u32, pname: u32, param: i32) -> GlResult {
    set_material_f_like_mesa(front, back, face, pname, param as f32)
}

/// glMaterialfv while COLOR_MATERIAL may be enabled: Mesa llvmpipe ignores the parts of the
/// call that set a parameter currently tracking the colour (`tracking.enabled` and the
/// parameter selected by glColorMaterial for that face); the rest is applied as
/// [`set_material_fv`], with the same errors.
pub fn set_material_fv_except_tracked(
    front: &mut Material,
    back: &mut Material,
    face: u32,
    pname: u32,
    params: &[f32],
    tracking: &ColorMaterial,
) -> GlResult {
    let (old_front, old_back) = (*front, *back);
    set_material_fv(front, back, face, pname, params)?;
    restore_tracked(tracking, true, &old_front, front);
    restore_tracked(tracking, false, &old_back, back);
    Ok(())
}

/// glMaterialiv with the same COLOR_MATERIAL rule as [`set_material_fv_except_tracked`].
pub fn set_material_iv_except_tracked(
    front: &mut Material,
    back: &mut Material,
    face: u32,
    pname: u32,
    params: &[i32],
    tracking: &ColorMaterial,
) -> GlResult {
    let (old_front, old_back) = (*front, *back);
    set_material_iv(front, back, face, pname, params)?;
    restore_tracked(tracking, true, &old_front, front);
    restore_tracked(tracking, false, &old_back, back);
    Ok(())
}

/// Put back the parameters of `material` that `tracking` keeps equal to the current colour.
fn restore_tracked(tracking: &ColorMaterial, is_front: bool, before: &Material, material: &mut Material) {
    let face_tracked = if is_front { tracking.face.includes_front() } else { tracking.face.includes_back() };
    if !tracking.enabled || !face_tracked {
        return;
    }
    match tracking.mode {
        ColorMaterialMode::Emission => material.emission = before.emission,
        ColorMaterialMode::Ambient => material.ambient = before.ambient,
        ColorMaterialMode::Diffuse => material.diffuse = before.diffuse,
        ColorMaterialMode::Specular => material.specular = before.specular,
        ColorMaterialMode::AmbientAndDiffuse => {
            material.ambient = before.ambient;
            material.diffuse = before.diffuse;
        }
    }
}

/// glGetMaterialfv: face FRONT or BACK only — FRONT_AND_BACK is INVALID_ENUM (checked before
/// the pname, as Mesa llvmpipe does). On error `out` is untouched.
pub fn get_material_fv(front: &Material, back: &Material, face: u32, pname: u32, out: &mut [f32]) -> GlResult<usize> {
    query_face(front, back, face)?.get_fv(pname, out)
}

/// glGetMaterialiv (see [`get_material_fv`] and [`Material::get_iv`]).
pub fn get_material_iv(front: &Material, back: &Material, face: u32, pname: u32, out: &mut [i32]) -> GlResult<usize> {
    query_face(front, back, face)?.get_iv(pname, out)
}

fn query_face<'a>(front: &'a Material, back: &'a Material, face: u32) -> GlResult<&'a Material> {
    match face {
        gl::FRONT => Ok(front),
        gl::BACK => Ok(back),
        _ => Err(GlError::InvalidEnum),
    }
}
