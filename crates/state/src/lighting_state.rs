//! Everything the lighting equation reads, gathered in one value.

use crate::{ColorMaterial, Light, LightModel, Material, MAX_LIGHTS};

/// The state that §2.14 lighting depends on. Lights are in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightingState {
    /// GL_LIGHTING
    pub enabled: bool,
    pub lights: [Light; MAX_LIGHTS],
    pub model: LightModel,
    pub front: Material,
    pub back: Material,
    pub color_material: ColorMaterial,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            lights: Light::initial_set(),
            model: LightModel::default(),
            front: Material::default(),
            back: Material::default(),
            color_material: ColorMaterial::default(),
        }
    }
}

impl LightingState {
    /// The material of one face.
    pub fn material(&self, front: bool) -> &Material {
        if front { &self.front } else { &self.back }
    }

    /// Indices of the enabled lights, in order.
    pub fn enabled_lights(&self) -> impl Iterator<Item = (usize, &Light)> {
        self.lights.iter().enumerate().filter(|(_, l)| l.enabled)
    }
}
