//! Perspective division and the viewport transformation (§2.11.1).

use glam::Vec4;

/// glViewport(x, y, width, height) and glDepthRange(near, far).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

impl Viewport {
    /// A viewport covering a `width`×`height` window with the default depth range [0,1].
    pub fn new(width: i32, height: i32) -> Self {
        Viewport {
            x: 0,
            y: 0,
            width,
            height,
            near: 0.0,
            far: 1.0,
        }
    }

    /// Scale and translation per axis: window = ndc·scale + translate.
    ///
    /// Mesa (_mesa_get_viewport_xform) computes these once in float:
    /// scale = (w/2, h/2, (f−n)/2), translate = (x + w/2, y + h/2, (n+f)/2), the depth terms in
    /// double and rounded to float.
    pub fn scale_translate(&self) -> ([f32; 3], [f32; 3]) {
        let hw = self.width as f32 * 0.5;
        let hh = self.height as f32 * 0.5;
        let sz = ((self.far - self.near) / 2.0) as f32;
        let tz = ((self.near + self.far) / 2.0) as f32;
        ([hw, hh, sz], [hw + self.x as f32, hh + self.y as f32, tz])
    }

    /// The window position of a clip-space position: (x_w, y_w, z_w, 1/w_c).
    #[inline]
    pub fn to_window(&self, clip: Vec4) -> Vec4 {
        let (s, t) = self.scale_translate();
        window_position(clip, s, t)
    }
}

/// Divide by w and map to the window the way Mesa's draw module does: oow = 1/w, then
/// (x·oow)·scale + translate for each axis, w replaced by oow (draw_llvm generate_viewport,
/// draw_pipe_clip interp).
#[inline]
pub fn window_position(clip: Vec4, scale: [f32; 3], translate: [f32; 3]) -> Vec4 {
    let oow = 1.0 / clip.w;
    Vec4::new(
        clip.x * oow * scale[0] + translate[0],
        clip.y * oow * scale[1] + translate[1],
        clip.z * oow * scale[2] + translate[2],
        oow,
    )
}
