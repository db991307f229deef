//! The per-fragment state a primitive is drawn with (§4.1).

use glimmer_state::{BlendEquation, BlendFactor, DepthFunc, FogMode};

use crate::fixed::Rect;

/// Everything after coverage and interpolation: colour sum, depth test, blending, masks.
/// A `Scene` keeps one of these per batch of primitives that share it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentState {
    /// GL_DEPTH_TEST
    pub depth_test: bool,
    pub depth_func: DepthFunc,
    /// glDepthMask
    pub depth_write: bool,
    /// GL_BLEND with its functions; None while blending is disabled.
    pub blend: Option<Blend>,
    /// glColorMask (r, g, b, a).
    pub color_mask: [bool; 4],
    /// Add the secondary colour to the primary (§3.9). Always on while lighting is enabled.
    pub color_sum: bool,
    /// Flat shading: the colours of the provoking vertex (already copied into every vertex
    /// by geometry) are used as they are, without interpolation.
    pub flat: bool,
    /// GL_SCISSOR_TEST with glScissor's box (§4.1.2); None when the test is disabled.
    pub scissor: Option<ScissorBox>,
    /// GL_POLYGON_OFFSET_FILL (§3.5.5): glPolygonOffset's factor, and its units already
    /// scaled to window depth (see [`polygon_offset_units`]), for filled triangles; None
    /// when disabled.
    pub polygon_offset: Option<[f32; 2]>,
    /// GL_ALPHA_TEST (§4.1.4): glAlphaFunc's function and its reference value in unorm8, as
    /// llvmpipe tests RGBA8 targets (the fragment's alpha and the reference both converted to
    /// 8 bits, then compared); None while the test is disabled.
    pub alpha_test: Option<(DepthFunc, u8)>,
    /// GL_FOG (§3.10) with its parameters; None while fog is disabled. The fragments' fog
    /// coordinate is interpolated from the vertices' (`RasterVertex::secondary`'s w).
    pub fog: Option<Fog>,
    /// GL_POLYGON_STIPPLE (§3.5.2) with glPolygonStipple's pattern; None while disabled. Row
    /// `y mod 32` of GL window row y, its bit `x mod 32` (bit 0 the leftmost column) set where
    /// the fragments of filled polygons at column x are kept.
    pub polygon_stipple: Option<[u32; 32]>,
}

/// The blend functions (§4.1.8; glBlendFuncSeparate and glBlendEquationSeparate of GL 2.0):
/// source and destination factors and the equation for RGB and for alpha, and the constant
/// blend colour as the 8-bit blend stage reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub equation_rgb: BlendEquation,
    pub equation_alpha: BlendEquation,
    /// glBlendColor in unorm8, converted as llvmpipe converts it for RGBA8 targets (its
    /// setup stores the colour with float_to_ubyte, the arithmetic of [`crate::color_to_unorm8`]).
    pub color: [u8; 4],
}

impl Blend {
    /// glBlendFunc(src, dst) with FUNC_ADD (the constant colour unused).
    pub fn func(src: BlendFactor, dst: BlendFactor) -> Blend {
        Blend {
            src_rgb: src,
            dst_rgb: dst,
            src_alpha: src,
            dst_alpha: dst,
            equation_rgb: BlendEquation::Add,
            equation_alpha: BlendEquation::Add,
            color: [0; 4],
        }
    }

    /// The functions with the constant colour `color` (glBlendColor's, clamped to \[0, 1\]).
    pub fn with_color(self, color: [f32; 4]) -> Blend {
        Blend { color: color.map(crate::color_to_unorm8), ..self }
    }

    /// `(src, dst)` when the functions are one glBlendFunc without the constant colour,
    /// under FUNC_ADD: the blends the vector kernels do (the others go to the portable one).
    pub fn as_func(&self) -> Option<(BlendFactor, BlendFactor)> {
        let one_pair = self.src_rgb == self.src_alpha && self.dst_rgb == self.dst_alpha;
        let add = self.equation_rgb == BlendEquation::Add && self.equation_alpha == BlendEquation::Add;
        let constant = self.src_rgb.uses_constant() || self.dst_rgb.uses_constant();
        (one_pair && add && !constant).then_some((self.src_rgb, self.dst_rgb))
    }
}

/// Fog (§3.10) as llvmpipe's fixed-function fragment shader applies it (Mesa 22.3: the fog
/// code of its texenv program; measured with OSMesa float buffers, 1,000 of 1,000 random
/// cases per mode): the factor f from the fragment's fog coordinate c and Mesa's
/// precomputed parameters, clamped to \[0, 1\], then each RGB channel fog·(1 − f) + colour·f,
/// every product and sum rounded on its own (no fused multiply-add; the alpha is kept).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub mode: FogMode,
    /// Mesa's STATE_FOG_PARAMS_OPTIMIZED: −1/(end − start) (1 when end = start),
    /// end·(1/(end − start)), density/ln 2 and density/√(ln 2), in f32.
    pub params: [f32; 4],
    /// GL_FOG_COLOR's RGB (clamped to \[0, 1\] when specified).
    pub color: [f32; 3],
    /// The CPU's FMA use in llvmpipe's 2^x polynomial ([`glimmer_state::gallivm::fuses`]).
    pub fused: bool,
}

impl Fog {
    /// The fog of glFog's `mode`, `density`, `start`, `end` and `color`.
    #[allow(clippy::excessive_precision)]
    pub fn new(mode: FogMode, density: f32, start: f32, end: f32, color: [f32; 3]) -> Fog {
        let slope = if end == start { 1.0 } else { -1.0 / (end - start) };
        let params = [
            slope,
            end * -slope,
            (density as f64 * std::f64::consts::LOG2_E) as f32,
            // 1/√(ln 2), as Mesa's constant.
            (density as f64 * 1.201_122_408_786_449_815) as f32,
        ];
        Fog { mode, params, color, fused: glimmer_state::gallivm::fuses() }
    }

    /// The fog factor of fog coordinate `c`: (end − c)/(end − start) as c·p0 + p1 (GL_LINEAR),
    /// 2^(−c·p2) (GL_EXP) or 2^(−(c·p3)²) (GL_EXP2), with gallivm's 2^x; clamped to \[0, 1\].
    #[inline(always)]
    pub fn factor(&self, c: f32) -> f32 {
        let [p0, p1, p2, p3] = self.params;
        let exp2 = |t: f32| if self.fused { glimmer_state::gallivm::exp2::<true>(t) } else { glimmer_state::gallivm::exp2::<false>(t) };
        let f = match self.mode {
            FogMode::Linear => c * p0 + p1,
            FogMode::Exp => exp2(-(c * p2)),
            FogMode::Exp2 => {
                let t = c * p3;
                exp2(-(t * t))
            }
        };
        // Not `clamp`: NaN becomes 0.
        #[allow(clippy::manual_clamp)]
        f.max(0.0).min(1.0)
    }

    /// RGB channel `ch` of colour value `c` fogged with factor `f`.
    #[inline(always)]
    pub fn blend(&self, f: f32, ch: usize, c: f32) -> f32 {
        self.color[ch] * (1.0 - f) + c * f
    }
}

/// glPolygonOffset's `units` in window depth for a depth buffer of `depth_bits` (16, 24 or
/// 32), as Mesa llvmpipe scales them: twice the units times the buffer's resolution
/// 1/(2^bits − 1), in double, rounded to float. Measured with OSMesa (16 and 24 bits): with
/// 1/2^24 instead, 11 of 884,736 offset depths differed by one unit, with 5.96046·10⁻⁸ 488
/// (see conformance/programs/polygon_offset.c); 32 bits follows by analogy, unmeasured.
pub fn polygon_offset_units(units: f32, depth_bits: u32) -> f32 {
    let resolution = 1.0 / ((1u64 << depth_bits.clamp(1, 32)) - 1) as f64;
    (units as f64 * resolution * 2.0) as f32
}

impl Default for FragmentState {
    fn default() -> Self {
        FragmentState {
            depth_test: false,
            depth_func: DepthFunc::Less,
            depth_write: true,
            blend: None,
            color_mask: [true; 4],
            color_sum: false,
            flat: false,
            scissor: None,
            polygon_offset: None,
            alpha_test: None,
            fog: None,
            polygon_stipple: None,
        }
    }
}

/// glScissor's box in GL window coordinates (§4.1.2): the pixels with
/// x ≤ x_w < x + width and y ≤ y_w < y + height, y measured up from the bottom row.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ScissorBox {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

impl ScissorBox {
    /// The box in rasterizer coordinates (inclusive, y down: GL row y is rasterizer row
    /// H − 1 − y) clipped to a `width`×`height` framebuffer; None when no pixel is left.
    pub(crate) fn raster_rect(&self, width: i32, height: i32) -> Option<Rect> {
        // i64: x + width may exceed i32 (glScissor takes any non-negative size).
        let x0 = (self.x as i64).max(0);
        let x1 = (self.x as i64 + self.width.max(0) as i64).min(width as i64) - 1;
        let gl_y0 = (self.y as i64).max(0);
        let gl_y1 = (self.y as i64 + self.height.max(0) as i64).min(height as i64) - 1;
        if x0 > x1 || gl_y0 > gl_y1 {
            return None;
        }
        let h = height as i64;
        Some(Rect { x0: x0 as i32, x1: x1 as i32, y0: (h - 1 - gl_y1) as i32, y1: (h - 1 - gl_y0) as i32 })
    }
}
