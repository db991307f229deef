//! What rasterization receives: vertices already in window coordinates.

use glam::Vec4;

/// A vertex after clipping, perspective division and the viewport transform, with the
/// colours of the face it belongs to already chosen (front or back, §2.14.1).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RasterVertex {
    /// Window x and y in pixels (pixel centres at half-integers), window z in \[0, 1\]
    /// after glDepthRange, and w = 1/w_clip for perspective-correct interpolation (§3.5.1).
    pub position: Vec4,
    /// Primary colour, clamped to \[0, 1\].
    pub primary: Vec4,
    /// Secondary colour, clamped to \[0, 1\]; added to the primary by colour sum when enabled.
    pub secondary: Vec4,
}
