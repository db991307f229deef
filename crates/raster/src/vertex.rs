//! What rasterization receives: vertices already in window coordinates, y pointing down.

use glam::Vec4;

/// A vertex after clipping, perspective division and the viewport transform, with the
/// colours of the face it belongs to already chosen (front or back, §2.14.1).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RasterVertex {
    /// Window position in rasterizer orientation: x in pixels as in GL, y in pixels measured
    /// down from the top of the framebuffer (pixel centres at half-integers on both axes),
    /// window z in \[0, 1\] after glDepthRange, and w = 1/w_clip for perspective-correct
    /// interpolation (§3.5.1).
    ///
    /// Mesa llvmpipe renders window-system (OSMesa) framebuffers Y-flipped and produces this
    /// y directly in its viewport transform, y_ndc·(−h/2) + (H − (y_vp + h/2)) in f32, which is
    /// not always bit-equal to H − y_gl; geometry computes it Mesa's way. Use
    /// [`RasterVertex::from_gl_window`] to build one from GL window coordinates.
    pub position: Vec4,
    /// Primary colour, clamped to \[0, 1\].
    pub primary: Vec4,
    /// Secondary colour, clamped to \[0, 1\]; added to the primary by colour sum when enabled.
    pub secondary: Vec4,
}

impl RasterVertex {
    /// A vertex from a GL window position (x, y up from the bottom, z, 1/w_clip) in a
    /// framebuffer `framebuffer_height` pixels high: y becomes `framebuffer_height − y`
    /// (exact for the pixel and sub-pixel positions tests use).
    #[inline]
    pub fn from_gl_window(gl_position: Vec4, primary: Vec4, secondary: Vec4, framebuffer_height: u32) -> Self {
        let mut position = gl_position;
        position.y = gl_to_raster_y(gl_position.y, framebuffer_height);
        RasterVertex { position, primary, secondary }
    }

    /// The GL window position (y up from the bottom) of this vertex in a framebuffer
    /// `framebuffer_height` pixels high: the inverse of [`RasterVertex::from_gl_window`].
    #[inline]
    pub fn gl_window_position(&self, framebuffer_height: u32) -> Vec4 {
        let mut p = self.position;
        p.y = gl_to_raster_y(p.y, framebuffer_height);
        p
    }
}

/// H − y: the flip between GL window y and rasterizer y (its own inverse).
#[inline]
fn gl_to_raster_y(y: f32, framebuffer_height: u32) -> f32 {
    framebuffer_height as f32 - y
}
