//! glLightModel state (Table 2.10).

use crate::ColorControl;
use glam::Vec4;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// acs: the scene ambient colour.
    pub ambient: Vec4,
    /// vbs: the half vector uses the true eye direction instead of (0,0,1).
    pub local_viewer: bool,
    /// tbs: back faces get their own colour, from the back material and −n.
    pub two_side: bool,
    /// ces: SEPARATE_SPECULAR_COLOR moves the specular term into the secondary colour.
    pub color_control: ColorControl,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}
