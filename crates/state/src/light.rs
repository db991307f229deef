//! One light source's parameters (Table 2.10).

use glam::{Vec3, Vec4};

/// GL_MAX_LIGHTS: the number of light sources (§2.14.1 requires at least 8).
pub const MAX_LIGHTS: usize = 8;

/// A light source, with its position and spot direction already in eye coordinates:
/// §2.14.2 transforms them by the modelview current when glLight is called.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    /// acli
    pub ambient: Vec4,
    /// dcli
    pub diffuse: Vec4,
    /// scli
    pub specular: Vec4,
    /// Ppli in eye coordinates; w = 0 means a directional light.
    pub position: Vec4,
    /// sdli in eye coordinates, stored unnormalised (normalised when used).
    pub spot_direction: Vec3,
    /// srli, in \[0,128\].
    pub spot_exponent: f32,
    /// crli in degrees, in \[0,90\] or exactly 180.
    pub spot_cutoff: f32,
    /// k0, k1, k2 ≥ 0.
    pub constant_attenuation: f32,
    pub linear_attenuation: f32,
    pub quadratic_attenuation: f32,
}

impl Light {
    /// The initial state of light `index` (Table 2.10): only LIGHT0 has white diffuse and specular.
    pub fn initial(index: usize) -> Self {
        let white_for_light0 = if index == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Light {
            enabled: false,
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white_for_light0,
            specular: white_for_light0,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }

    /// w ≠ 0: a point light at a position (attenuation applies); w = 0: a directional light.
    pub fn is_positional(&self) -> bool {
        self.position.w != 0.0
    }

    /// A cutoff other than 180 makes the light a spotlight (§2.14.1, eq. 2.5).
    pub fn is_spot(&self) -> bool {
        self.spot_cutoff != 180.0
    }

    /// The initial state of all eight lights.
    pub fn initial_set() -> [Light; MAX_LIGHTS] {
        std::array::from_fn(Light::initial)
    }
}
