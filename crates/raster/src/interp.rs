//! Attribute plane equations, built the way llvmpipe's setup code builds them
//! (lp_state_setup.c, lp_setup_line.c, lp_setup_point.c).
//!
//! Each attribute is `a(x, y) = a0 + dadx·x + dady·y` at pixel (x, y) in rasterizer
//! coordinates, the pixel centre offset folded into `a0`. Colours are perspective-correct:
//! their planes interpolate `colour·w` (w = 1/w_clip) and the fragment divides by the
//! interpolated w. Depth is linear in window space.

/// Attribute slots.
pub(crate) const Z: usize = 0;
pub(crate) const W: usize = 1;
/// Primary RGBA at 2..6, secondary RGB at 6..9.
pub(crate) const COLOR: usize = 2;
pub(crate) const N_ATTRS: usize = 9;

/// How the colour attributes vary across the primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ColorInterp {
    /// Flat shading, points: the planes are constant.
    Constant,
    /// Smooth: planes of colour·w, divided by the interpolated w per fragment.
    Perspective,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Interp {
    pub a0: [f32; N_ATTRS],
    pub dadx: [f32; N_ATTRS],
    pub dady: [f32; N_ATTRS],
    pub color: ColorInterp,
}

/// The attribute values of one vertex in slot order: z, w, primary rgba, secondary rgb.
pub(crate) fn vertex_attrs(v: &crate::RasterVertex) -> [f32; N_ATTRS] {
    let (p, c, s) = (v.position, v.primary, v.secondary);
    [p.z, p.w, c.x, c.y, c.z, c.w, s.x, s.y, s.z]
}

/// `a·b + c` with a single rounding, as LLVM's `llvm.fmuladd` becomes an FMA instruction on
/// the CPUs llvmpipe runs on. The span kernels are compiled once per implementation:
/// [`HardFma`] where the CPU has FMA (chosen at run time), [`SoftFma`] otherwise.
pub(crate) trait MulAdd {
    fn fmuladd(a: f32, b: f32, c: f32) -> f32;
}

/// The FMA instruction: only used in code compiled with the `fma` target feature (elsewhere
/// `mul_add` would be a slow libm call, still exact).
pub(crate) struct HardFma;

impl MulAdd for HardFma {
    #[inline(always)]
    fn fmuladd(a: f32, b: f32, c: f32) -> f32 {
        a.mul_add(b, c)
    }
}

/// Without FMA: the exact product in f64 (24 + 24 bits fit in 53) plus c, rounded to f32
/// (a double rounding that can differ from a true FMA only in vanishingly rare ties).
pub(crate) struct SoftFma;

impl MulAdd for SoftFma {
    #[inline(always)]
    fn fmuladd(a: f32, b: f32, c: f32) -> f32 {
        #[cfg(target_feature = "fma")]
        {
            a.mul_add(b, c)
        }
        #[cfg(not(target_feature = "fma"))]
        {
            (a as f64 * b as f64 + c as f64) as f32
        }
    }
}

impl Interp {
    /// Attribute `k` at pixel (x, y): llvmpipe's fragment interpolation
    /// (lp_bld_interp.c): `fmuladd(dady, y, fmuladd(dadx, x, a0))`. With that fused
    /// arithmetic our colours match OSMesa bit for bit (tests/mesa_compare.rs, tolerance 0).
    #[inline(always)]
    pub(crate) fn at<A: MulAdd>(&self, k: usize, x: f32, y: f32) -> f32 {
        A::fmuladd(self.dady[k], y, A::fmuladd(self.dadx[k], x, self.a0[k]))
    }

    /// Every attribute constant (points; llvmpipe's constant_coef).
    pub(crate) fn constant(a: [f32; N_ATTRS]) -> Interp {
        Interp { a0: a, dadx: [0.0; N_ATTRS], dady: [0.0; N_ATTRS], color: ColorInterp::Constant }
    }

    /// Triangle planes through the vertices `p[i]` = (x, y) in rasterizer coordinates with
    /// attributes `a[i]`, in llvmpipe's arithmetic (lp_state_setup.c):
    /// `ooa = 1/(dx01·dy20 − dy01·dx20)`, `dadx = da01·dy20·ooa − da20·dy01·ooa`,
    /// `dady = da20·dx01·ooa − da01·dx20·ooa`, `a0 = a_0 − (dadx·(x0−½) + dady·(y0−½))`.
    /// With `flat`, the colour planes are the constant colour of `flat_color`.
    pub(crate) fn triangle(p: [[f32; 2]; 3], a: [[f32; N_ATTRS]; 3], flat_color: Option<[f32; N_ATTRS]>) -> Interp {
        let x0c = p[0][0] - 0.5;
        let y0c = p[0][1] - 0.5;
        let dx01 = p[0][0] - p[1][0];
        let dy01 = p[0][1] - p[1][1];
        let dx20 = p[2][0] - p[0][0];
        let dy20 = p[2][1] - p[0][1];
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        let (dx01o, dy01o, dx20o, dy20o) = (dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa);

        // Elementwise over the attribute slots, without branches (the compiler vectorizes
        // it): colours are premultiplied by w (= 1/w_clip) for perspective correction, z and w
        // are multiplied by 1 (exact).
        let mut val = [[0.0f32; N_ATTRS]; 3];
        for i in 0..3 {
            for k in 0..N_ATTRS {
                let m = if k >= COLOR { a[i][W] } else { 1.0 };
                val[i][k] = a[i][k] * m;
            }
        }
        let mut out = Interp::constant([0.0; N_ATTRS]);
        for k in 0..N_ATTRS {
            let da01 = val[0][k] - val[1][k];
            let da20 = val[2][k] - val[0][k];
            let dadx = da01 * dy20o - da20 * dy01o;
            let dady = da20 * dx01o - da01 * dx20o;
            out.dadx[k] = dadx;
            out.dady[k] = dady;
            out.a0[k] = val[0][k] - (dadx * x0c + dady * y0c);
        }
        out.color = ColorInterp::Perspective;
        if let Some(fc) = flat_color {
            out.color = ColorInterp::Constant;
            for k in COLOR..N_ATTRS {
                out.a0[k] = fc[k];
                out.dadx[k] = 0.0;
                out.dady[k] = 0.0;
            }
        }
        out
    }
}
