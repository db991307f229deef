//! Material parameters of one face (Table 2.10).

use glam::Vec4;

/// The material of one face: front or back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// acm
    pub ambient: Vec4,
    /// dcm (its alpha is the lit alpha, §2.14.1)
    pub diffuse: Vec4,
    /// scm
    pub specular: Vec4,
    /// ecm
    pub emission: Vec4,
    /// srm, in \[0,128\]
    pub shininess: f32,
    /// am, dm, sm: the ambient, diffuse and specular colour indexes (§2.14.5).
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    /// Table 2.10: ambient 0.2, diffuse 0.8, specular and emission black, shininess 0, indexes (0,1,1).
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}
