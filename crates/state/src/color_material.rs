//! glColorMaterial state (§2.14.3).

use crate::{ColorMaterialMode, Face, Material};
use glam::Vec4;

/// Which material parameters of which faces track the current colour while COLOR_MATERIAL is enabled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorMaterial {
    pub enabled: bool,
    pub face: Face,
    pub mode: ColorMaterialMode,
}

impl Default for ColorMaterial {
    /// Initially (FRONT_AND_BACK, AMBIENT_AND_DIFFUSE), disabled.
    fn default() -> Self {
        ColorMaterial { enabled: false, face: Face::FrontAndBack, mode: ColorMaterialMode::AmbientAndDiffuse }
    }
}

impl ColorMaterial {
    /// Copy `color` into the tracked parameters of `material` if that face is tracked.
    /// Does nothing when COLOR_MATERIAL is disabled.
    pub fn apply(&self, color: Vec4, material: &mut Material, is_front: bool) {
        if !self.enabled {
            return;
        }
        let tracked = if is_front { self.face.includes_front() } else { self.face.includes_back() };
        if !tracked {
            return;
        }
        match self.mode {
            ColorMaterialMode::Emission => material.emission = color,
            ColorMaterialMode::Ambient => material.ambient = color,
            ColorMaterialMode::Diffuse => material.diffuse = color,
            ColorMaterialMode::Specular => material.specular = color,
            ColorMaterialMode::AmbientAndDiffuse => {
                material.ambient = color;
                material.diffuse = color;
            }
        }
    }
}
