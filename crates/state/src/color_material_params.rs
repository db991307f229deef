//! glColorMaterial (§2.14.3).

use crate::{ColorMaterial, ColorMaterialMode, Face, GlError, GlResult, Material};
use glam::Vec4;

impl ColorMaterial {
    /// glColorMaterial(face, mode): mode EMISSION, AMBIENT, DIFFUSE, SPECULAR or
    /// AMBIENT_AND_DIFFUSE, face FRONT, BACK or FRONT_AND_BACK; INVALID_ENUM otherwise (also for
    /// SHININESS and COLOR_INDEXES). On error nothing changes. Does not touch `enabled`.
    ///
    /// §2.14.3 (and Mesa): if COLOR_MATERIAL is enabled, the current colour must then be copied
    /// into the newly tracked parameters at once — the caller holds the current colour, so it
    /// calls [`ColorMaterial::apply_both`] after a successful `set`.
    pub fn set(&mut self, face: u32, mode: u32) -> GlResult {
        // Mesa checks the mode before the face; both are INVALID_ENUM.
        let mode = ColorMaterialMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        let face = Face::from_gl(face).ok_or(GlError::InvalidEnum)?;
        self.face = face;
        self.mode = mode;
        Ok(())
    }

    /// [`ColorMaterial::apply`] to both faces' materials.
    pub fn apply_both(&self, color: Vec4, front: &mut Material, back: &mut Material) {
        self.apply(color, front, true);
        self.apply(color, back, false);
    }
}
