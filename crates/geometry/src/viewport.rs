//! Perspective division and the viewport transformation (§2.11.1), producing window
//! positions in rasterizer orientation (y measured down from the top of the framebuffer).

use glam::Vec4;

/// glViewport(x, y, width, height) and glDepthRange(near, far), plus the height of the
/// framebuffer they apply to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
    /// Height in pixels of the framebuffer drawn into. Mesa llvmpipe renders window-system
    /// (OSMesa) framebuffers Y-flipped, with y measured down from the top row, and folds the
    /// flip into its viewport transform; we need the height to do the same.
    pub framebuffer_height: i32,
}

impl Viewport {
    /// A viewport covering a whole `width`×`height` framebuffer with the default depth
    /// range `[0, 1]`.
    pub fn new(width: i32, height: i32) -> Self {
        Viewport {
            x: 0,
            y: 0,
            width,
            height,
            near: 0.0,
            far: 1.0,
            framebuffer_height: height,
        }
    }

    /// Scale and translation per axis: window = ndc·scale + translate, y in rasterizer
    /// orientation (down from the top row of the framebuffer).
    ///
    /// Mesa (_mesa_get_viewport_xform) computes these once in float:
    /// scale = (w/2, h/2, (f−n)/2), translate = (x + w/2, y + h/2, (n+f)/2), the depth terms
    /// from the depth range as it stores it, in float (measured: the depth of 3,000 random
    /// points under glDepthRange(0.1, 0.7) is llvmpipe's with these, 62 % of it with the
    /// range's double values). Its state tracker then flips y for a window-system
    /// framebuffer of height H (st_atom_viewport.c): scale_y = −h/2, translate_y =
    /// H − (y + h/2), both in float. We compute the same, in the same order, so that the
    /// rasterizer gets Mesa's y bit for bit (H − y_gl can differ from it by an ulp).
    pub fn scale_translate(&self) -> ([f32; 3], [f32; 3]) {
        let ([hw, hh, sz], [tx, gl_ty, tz]) = self.gl_scale_translate();
        ([hw, -hh, sz], [tx, self.framebuffer_height as f32 - gl_ty, tz])
    }

    /// Scale and translation per axis in GL orientation (y up from the bottom row), as Mesa's
    /// `_mesa_get_viewport_xform` computes them in float: scale = (w/2, h/2, (f−n)/2),
    /// translate = (x + w/2, y + h/2, (n+f)/2) (the raster position's window coordinates).
    pub fn gl_scale_translate(&self) -> ([f32; 3], [f32; 3]) {
        let hw = self.width as f32 * 0.5;
        let hh = self.height as f32 * 0.5;
        // Mesa keeps the depth range in float: (f−n)/2 and (n+f)/2 of the float values.
        let (n, f) = (self.near as f32, self.far as f32);
        ([hw, hh, 0.5 * (f - n)], [hw + self.x as f32, hh + self.y as f32, 0.5 * (n + f)])
    }

    /// The window position of a clip-space position in rasterizer orientation:
    /// (x_w, y down from the top, z_w, 1/w_c), as the clipper makes it for the vertices it
    /// creates ([`window_position`]).
    #[inline]
    pub fn to_window(&self, clip: Vec4) -> Vec4 {
        let (s, t) = self.scale_translate();
        window_position(clip, s, t)
    }

    /// The window position of a vertex of the draw, as Mesa's vertex stage makes it
    /// ([`vertex_window_position`]).
    #[inline]
    pub fn vertex_to_window(&self, clip: Vec4) -> Vec4 {
        let (s, t) = self.scale_translate();
        vertex_window_position(clip, s, t)
    }
}

/// The window position of a vertex the draw sends, as llvmpipe's vertex stage computes it:
/// oow = 1/w, then (x·oow)·scale + translate fused in one multiply-add per axis, w replaced
/// by oow (draw_llvm's generated viewport transform; LLVM fuses its multiply-adds on a CPU
/// with FMA, as the reference machine has).
///
/// Measured with OSMesa against the unfused form: the interpolated depths of random
/// triangles match llvmpipe's at every pixel instead of differing by one unit (of 2^24) at
/// 0–67 % of them (a quarter on average), and a point's depth under a non-default depth range
/// too (conformance/programs/depth_values.c). Colours rarely show it (an ulp of a window
/// coordinate seldom moves a colour by 1/255: on the bench scenes 3–18 more pixels of each
/// image are identical to llvmpipe's, of the 8–94 that were one unit off).
#[inline]
pub fn vertex_window_position(clip: Vec4, scale: [f32; 3], translate: [f32; 3]) -> Vec4 {
    let oow = 1.0 / clip.w;
    Vec4::new(
        (clip.x * oow).mul_add(scale[0], translate[0]),
        (clip.y * oow).mul_add(scale[1], translate[1]),
        (clip.z * oow).mul_add(scale[2], translate[2]),
        oow,
    )
}

/// The window position of a vertex made by clipping, as Mesa's clipper computes it (C code,
/// draw_pipe_clip's interp, not fused): (x·oow)·scale + translate.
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
