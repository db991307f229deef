//! The per-vertex colours that lighting hands on to clipping and rasterization.

use glam::Vec4;

/// Front and back, primary and secondary colours of one vertex (§2.14.6: clamped to \[0,1\]).
///
/// With lighting disabled, front and back are both the current colour and the
/// secondary colour is the current secondary colour (black by default).
/// With lighting enabled and SINGLE_COLOR, the secondary colour is (0,0,0,1).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct VertexColors {
    pub front_primary: Vec4,
    pub front_secondary: Vec4,
    pub back_primary: Vec4,
    pub back_secondary: Vec4,
}

impl VertexColors {
    /// The same colours for both faces (unlit vertices, or one-sided lighting).
    pub fn both(primary: Vec4, secondary: Vec4) -> Self {
        Self { front_primary: primary, front_secondary: secondary, back_primary: primary, back_secondary: secondary }
    }

    /// Component-wise clamp of all four colours to \[0,1\] (§2.14.6).
    pub fn clamped(self) -> Self {
        let c = |v: Vec4| v.clamp(Vec4::ZERO, Vec4::ONE);
        Self {
            front_primary: c(self.front_primary),
            front_secondary: c(self.front_secondary),
            back_primary: c(self.back_primary),
            back_secondary: c(self.back_secondary),
        }
    }

    /// Linear blend `self + t·(other − self)` of all colours, used when clipping makes a new vertex (§2.14.8).
    pub fn lerp(self, other: Self, t: f32) -> Self {
        Self {
            front_primary: self.front_primary.lerp(other.front_primary, t),
            front_secondary: self.front_secondary.lerp(other.front_secondary, t),
            back_primary: self.back_primary.lerp(other.back_primary, t),
            back_secondary: self.back_secondary.lerp(other.back_secondary, t),
        }
    }
}
