//! Attribute plane equations, built the way llvmpipe's setup code builds them
//! (lp_state_setup.c, lp_setup_line.c, lp_setup_point.c).
//!
//! Each attribute is `a(x, y) = a0 + dadx·x + dady·y` at pixel (x, y) in rasterizer
//! coordinates, the pixel centre offset folded into `a0`. Colours are perspective-correct:
//! their planes interpolate `colour·w` (w = 1/w_clip) and the fragment divides by the
//! interpolated w. Depth is linear in window space.

/// Attribute slots of [`Interp`]: window z, w, primary RGBA.
pub(crate) const Z: usize = 0;
pub(crate) const W: usize = 1;
pub(crate) const COLOR: usize = 2;
pub(crate) const N_ATTRS: usize = 6;

/// `N` attribute planes: attribute k at pixel (x, y) is `a0[k] + dadx[k]·x + dady[k]·y`
/// (evaluated with [`Planes::at`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Planes<const N: usize> {
    pub a0: [f32; N],
    pub dadx: [f32; N],
    pub dady: [f32; N],
}

/// The planes every primitive carries: z, w and the primary colour (premultiplied by w).
pub(crate) type Interp = Planes<N_ATTRS>;

/// Planes of the secondary colour's RGB (premultiplied by w), kept only for primitives
/// drawn with colour sum whose vertices have a non-zero secondary colour.
pub(crate) type SecondaryPlanes = Planes<4>;

/// The values of one vertex in [`Interp`] slot order, colours not yet multiplied by w.
#[inline(always)]
pub(crate) fn vertex_attrs(v: &crate::command::SetupVertex) -> [f32; N_ATTRS] {
    let (p, c) = (v.position, v.primary);
    [p.z, p.w, c.x, c.y, c.z, c.w]
}

/// Whether a primitive with these vertices needs its secondary-colour planes stored: with
/// colour sum, smooth shading and a secondary colour that is not zero (or not a number) at
/// some vertex. Exactly zero secondary colours give planes that are ±0 everywhere (or NaN
/// everywhere when setup divides by a non-finite area), which the span shader reproduces
/// without planes (see `SumTerm`).
#[inline(always)]
pub(crate) fn needs_secondary_planes(v: &[crate::RasterVertex]) -> bool {
    // One 16-byte compare per vertex, and one branch for all: each secondary colour is read
    // as the 16-byte value geometry stored (a load spanning two vertices' stores cannot be
    // forwarded from them, and waited on the store buffer: spheres_8lights 1.14× the time).
    // The w (the fog coordinate) is not a colour.
    v.iter().fold(0, |any, q| any | (q.secondary.cmpne(glam::Vec4::ZERO).bitmask() & 0b111)) != 0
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

impl<const N: usize> Planes<N> {
    /// Attribute `k` at pixel (x, y): llvmpipe's fragment interpolation
    /// (lp_bld_interp.c): `fmuladd(dady, y, fmuladd(dadx, x, a0))`. With that fused
    /// arithmetic our colours match OSMesa bit for bit (tests/mesa_compare.rs, tolerance 0).
    #[inline(always)]
    pub(crate) fn at<A: MulAdd>(&self, k: usize, x: f32, y: f32) -> f32 {
        A::fmuladd(self.dady[k], y, A::fmuladd(self.dadx[k], x, self.a0[k]))
    }

    /// Every attribute constant (points; llvmpipe's constant_coef).
    pub(crate) fn constant(a: [f32; N]) -> Self {
        Planes { a0: a, dadx: [0.0; N], dady: [0.0; N] }
    }

    /// Whether some coefficient is NaN (then every value of some plane is NaN).
    #[inline(always)]
    pub(crate) fn has_nan(&self) -> bool {
        (0..N).any(|k| self.a0[k].is_nan() || self.dadx[k].is_nan() || self.dady[k].is_nan())
    }

    /// Triangle planes with values `val[i]` (colours already multiplied by w) at the
    /// vertices of `basis`, in llvmpipe's arithmetic (lp_state_setup.c):
    /// `dadx = da01·dy20·ooa − da20·dy01·ooa`, `dady = da20·dx01·ooa − da01·dx20·ooa`,
    /// `a0 = a_0 − (dadx·(x0−½) + dady·(y0−½))`.
    #[inline(always)]
    pub(crate) fn triangle(basis: &TriangleBasis, val: [[f32; N]; 3]) -> Self {
        let b = basis;
        let mut out = Planes::constant([0.0; N]);
        for k in 0..N {
            let da01 = val[0][k] - val[1][k];
            let da20 = val[2][k] - val[0][k];
            let dadx = da01 * b.dy20o - da20 * b.dy01o;
            let dady = da20 * b.dx01o - da01 * b.dx20o;
            out.dadx[k] = dadx;
            out.dady[k] = dady;
            out.a0[k] = val[0][k] - (dadx * b.x0c + dady * b.y0c);
        }
        out
    }
}

impl Interp {
    /// [`Planes::triangle`] of the z, w and primary colour (premultiplied by w) of the
    /// vertices `v` (in the basis' order), computed in two 4-lane vectors, (z, w, r·w, g·w)
    /// and (b·w, a·w, 0, 0): each lane does the scalar arithmetic, so the planes are the same.
    #[inline(always)]
    pub(crate) fn triangle_of(basis: &TriangleBasis, v: [&crate::command::SetupVertex; 3]) -> Interp {
        use glam::Vec4;
        let b = basis;
        let split = |v: &crate::command::SetupVertex| {
            let (p, c) = (v.position, v.primary);
            let cw = c * p.w;
            // (z, w, r·w, g·w) and (b·w, a·w, 0, 0) by shuffling the two vectors: written as
            // `Vec4::new(p.z, p.w, …)`, LLVM loads z, w, r, g with one unaligned load across
            // the vertex's two 16-byte stores, which cannot be forwarded (a stall per vertex).
            #[cfg(target_arch = "x86_64")]
            {
                use core::arch::x86_64::{__m128, _mm_movehl_ps, _mm_setzero_ps, _mm_shuffle_ps};
                let (p, cw): (__m128, __m128) = (p.into(), cw.into());
                // SAFETY: SSE is part of the x86-64 baseline; register-only operations.
                unsafe { (Vec4::from(_mm_shuffle_ps::<0b01_00_11_10>(p, cw)), Vec4::from(_mm_movehl_ps(_mm_setzero_ps(), cw))) }
            }
            #[cfg(not(target_arch = "x86_64"))]
            (Vec4::new(p.z, p.w, cw.x, cw.y), Vec4::new(cw.z, cw.w, 0.0, 0.0))
        };
        // (Called one by one, not `map`ped: LLVM has left such closures out of line here.)
        let [(lo0, hi0), (lo1, hi1), (lo2, hi2)] = [split(v[0]), split(v[1]), split(v[2])];
        let planes = |v0: Vec4, v1: Vec4, v2: Vec4| {
            let da01 = v0 - v1;
            let da20 = v2 - v0;
            let dadx = da01 * b.dy20o - da20 * b.dy01o;
            let dady = da20 * b.dx01o - da01 * b.dx20o;
            (v0 - (dadx * b.x0c + dady * b.y0c), dadx, dady)
        };
        let (a_lo, dx_lo, dy_lo) = planes(lo0, lo1, lo2);
        let (a_hi, dx_hi, dy_hi) = planes(hi0, hi1, hi2);
        let join = |lo: Vec4, hi: Vec4| [lo.x, lo.y, lo.z, lo.w, hi.x, hi.y];
        Planes { a0: join(a_lo, a_hi), dadx: join(dx_lo, dx_hi), dady: join(dy_lo, dy_hi) }
    }
}

/// What every attribute plane of a triangle shares: for vertices `p[i]` = (x, y) in
/// rasterizer coordinates, `ooa = 1/(dx01·dy20 − dy01·dx20)` and the vertex differences
/// scaled by it (lp_state_setup.c), and vertex 0's position relative to the pixel centre.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleBasis {
    x0c: f32,
    y0c: f32,
    dx01o: f32,
    dy01o: f32,
    dx20o: f32,
    dy20o: f32,
}

impl TriangleBasis {
    #[inline(always)]
    pub(crate) fn new(p: &[[f32; 2]; 3]) -> TriangleBasis {
        let dx01 = p[0][0] - p[1][0];
        let dy01 = p[0][1] - p[1][1];
        let dx20 = p[2][0] - p[0][0];
        let dy20 = p[2][1] - p[0][1];
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        TriangleBasis {
            x0c: p[0][0] - 0.5,
            y0c: p[0][1] - 0.5,
            dx01o: dx01 * ooa,
            dy01o: dy01 * ooa,
            dx20o: dx20 * ooa,
            dy20o: dy20 * ooa,
        }
    }

    /// Whether the planes of values that are ±0 at every vertex are ±0 (true) or NaN:
    /// their coefficients are products of ±0 with the scaled differences, NaN exactly when
    /// one of those is not finite (vertex 0's position is finite).
    #[inline(always)]
    pub(crate) fn zero_planes_are_zero(&self) -> bool {
        self.dx01o.is_finite() && self.dy01o.is_finite() && self.dx20o.is_finite() && self.dy20o.is_finite()
    }
}

/// The values `a` of `v` in [`Interp`] slots with the colours multiplied by w (= 1/w_clip)
/// for perspective correction (z and w by 1, exact).
#[inline(always)]
pub(crate) fn premultiplied(a: [f32; N_ATTRS]) -> [f32; N_ATTRS] {
    let mut out = a;
    for k in COLOR..N_ATTRS {
        out[k] = a[k] * a[W];
    }
    out
}

/// Secondary RGB and fog coordinate `s` of a vertex with w = `w`, multiplied by w.
#[inline(always)]
pub(crate) fn premultiplied_secondary(s: [f32; 4], w: f32) -> [f32; 4] {
    s.map(|c| c * w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vector form of the triangle planes gives the scalar form's values bit for bit,
    /// on ordinary, tiny, huge and degenerate triangles.
    #[test]
    fn vector_triangle_planes_match_scalar_ones() {
        use crate::command::SetupVertex;
        use glam::Vec4;
        let mut rnd = crate::test_rng::xorshift(0x9e37_79b9);
        let mut checked = 0;
        for case in 0..4000 {
            let scale = [1.0, 1e-12, 1e6, 0.0][case % 4];
            let v: [SetupVertex; 3] = std::array::from_fn(|_| SetupVertex {
                position: Vec4::new(rnd() * 800.0 * scale + 3.0, rnd() * 600.0 * scale + 5.0, rnd(), 0.05 + rnd() * 3.0),
                primary: Vec4::new(rnd(), rnd() * 2.0 - 0.5, rnd(), rnd()),
            });
            let basis = TriangleBasis::new(&v.map(|q| [q.position.x, q.position.y]));
            let scalar = Interp::triangle(&basis, v.each_ref().map(|q| premultiplied(vertex_attrs(q))));
            let vector = Interp::triangle_of(&basis, v.each_ref());
            let bits = |p: &Interp| [p.a0, p.dadx, p.dady].map(|a| a.map(f32::to_bits));
            assert_eq!(bits(&vector), bits(&scalar), "case {case}");
            checked += 1;
        }
        assert_eq!(checked, 4000);
    }

    /// The shortcut for zero secondary colours agrees with building their planes: ±0
    /// planes for ordinary triangles, NaN ones when the area in f32 is 0 or tiny enough
    /// to overflow the scaled differences.
    #[test]
    fn zero_planes_shortcut_matches_planes() {
        let tris: [[[f32; 2]; 3]; 5] = [
            [[0.5, 0.5], [10.25, 1.0], [3.0, 7.75]],
            // collinear in f32: ooa = inf
            [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]],
            // area ~1e-30: scaled differences overflow
            [[0.0, 0.0], [1e-15, 0.0], [0.0, 1e-15]],
            [[1000.0, 2.0], [1000.5, 2.0], [1000.0, 2.5]],
            [[-3.0, 4.0], [5.0, -6.0], [7.0, 8.0]],
        ];
        let mut seen = [false; 2];
        for p in tris {
            let basis = TriangleBasis::new(&p);
            for signs in [[0.0f32, 0.0, 0.0], [-0.0, 0.0, -0.0]] {
                let planes = Planes::<1>::triangle(&basis, signs.map(|s| [s]));
                assert_eq!(basis.zero_planes_are_zero(), !planes.has_nan(), "{p:?}");
                if !planes.has_nan() {
                    assert!(planes.a0[0] == 0.0 && planes.dadx[0] == 0.0 && planes.dady[0] == 0.0);
                }
                seen[planes.has_nan() as usize] = true;
            }
        }
        assert_eq!(seen, [true, true]);
    }
}
