//! The batch kernel: the lighting equation for `L` vertices at a time ([`LANES`], or
//! [`WIDE_LANES`] with AVX-512), structure of arrays, so that every step is a loop over lanes
//! that the compiler vectorises (pow included, see [`pow_lanes`]). On CPUs with AVX2 and FMA
//! but no AVX-512, the blocks go to the same arithmetic in explicit vectors (`lanes_avx2`),
//! which the compiler's AVX2 build of this one left partly scalar.
//!
//! Every lane does exactly the f32 operations of the one-vertex formulation, in the same order
//! (products as `glimmer_state::dp3` sums them, x·x' + (y·y' + z·z'), normalisations as
//! `normalize_dp3` makes them, …),
//! x^y included ([`crate::pow`]), and no multiply-add is fused (Rust never contracts a·b + c)
//! but those of the pow where the CPU has FMA (as llvmpipe's), so the result does not depend
//! on the lane count or the instruction set.

// Index loops over fixed-size lane arrays are the form the vectoriser handles best, and
// `!(x > 0.0)` is meant: it is true for NaN.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use crate::clamp::clamp_lit;
use crate::color_material::replace_tracked;
use crate::explain::vertex_point;
use crate::attenuation::attenuation_of;
use crate::pow::UNIT_MAX;
use crate::setup::{FaceSetup, LightingSetup, PreparedLight};
use glimmer_state::{Vec3, Vec4, VertexColors};

/// Vertices per block (baseline and AVX2 builds).
pub(crate) const LANES: usize = 8;
/// Vertices per block with AVX-512 (see `batch::run_wide`).
pub(crate) const WIDE_LANES: usize = 16;
type Lanes<const L: usize> = [f32; L];
type Lanes3<const L: usize> = [Lanes<L>; 3];
/// Per-lane masks: all ones or zero.
type Mask<const L: usize> = [u32; L];

#[inline(always)]
fn splat<const L: usize>(v: f32) -> Lanes<L> {
    [v; L]
}

#[inline(always)]
fn splat3<const L: usize>(v: Vec3) -> Lanes3<L> {
    [splat(v.x), splat(v.y), splat(v.z)]
}

/// [`glimmer_state::dp3`] lane by lane.
#[inline(always)]
fn dot<const L: usize>(a: &Lanes3<L>, b: &Lanes3<L>, out: &mut Lanes<L>) {
    for j in 0..L {
        out[j] = (a[0][j] * b[0][j]) + ((a[1][j] * b[1][j]) + (a[2][j] * b[2][j]));
    }
}

/// One lane of a mask: all ones where `b`, else zero.
#[inline(always)]
fn mask(b: bool) -> u32 {
    (b as u32).wrapping_neg()
}

/// `x` where the mask lane is set, else +0 (a bit AND: stays vectorised where a select on a
/// float would not).
#[inline(always)]
fn keep(x: f32, m: u32) -> f32 {
    f32::from_bits(x.to_bits() & m)
}

/// Is any lane of the mask set?
#[inline(always)]
fn any<const L: usize>(m: &Mask<L>) -> bool {
    m.iter().fold(0, |a, &b| a | b) != 0
}

/// Mask<L> of 0 < x < ∞ (false for NaN), as two integer compares on the bits: written on floats,
/// LLVM turns the pair of compares into a floating-point class test that it then evaluates
/// lane by lane in scalar code.
#[inline(always)]
fn positive_finite(x: f32) -> u32 {
    let b = x.to_bits() as i32;
    mask((b > 0) & (b < 0x7f80_0000))
}

/// [`glimmer_state::normalize_dp3`] lane by lane (`rcp.is_finite() && rcp > 0` as
/// [`positive_finite`]).
#[inline(always)]
fn normalize_dp3<const L: usize>(v: &mut Lanes3<L>) {
    for j in 0..L {
        let (x, y, z) = (v[0][j], v[1][j], v[2][j]);
        let rcp = 1.0 / ((x * x) + ((y * y) + (z * z))).sqrt();
        let ok = positive_finite(rcp);
        v[0][j] = keep(x * rcp, ok);
        v[1][j] = keep(y * rcp, ok);
        v[2][j] = keep(z * rcp, ok);
    }
}

/// x^y ([`crate::pow::pow_llvmpipe`], fused as `fused` says) in the lanes that are `wanted`
/// and have x > 0, 0 in the others (x ≤ 0 or NaN included), for the whole block; when no
/// lane is `wanted` with x > 0 (a light behind the whole block, a block outside a spot cone)
/// no pow is computed.
#[inline(always)]
fn pow_lanes<const L: usize>(x: &Lanes<L>, y: f32, wanted: &Mask<L>, fused: bool, out: &mut Lanes<L>) {
    let positive: Mask<L> = core::array::from_fn(|j| mask(x[j] > 0.0));
    let needed: Mask<L> = core::array::from_fn(|j| positive[j] & wanted[j]);
    if !any(&needed) {
        *out = [0.0; L];
        return;
    }
    // Lanes<L> whose power is not needed get x = 1 (any value in the domain would do).
    let safe: Lanes<L> = core::array::from_fn(|j| if needed[j] != 0 { x[j] } else { 1.0 });
    let mut p = [0.0; L];
    if fused {
        crate::pow::pow_lanes::<L, true>(&safe, y, &mut p);
    } else {
        crate::pow::pow_lanes::<L, false>(&safe, y, &mut p);
    }
    // Zero the other lanes with a bit mask: a select here would make the compiler move the
    // pow under a per-lane branch and give up vectorising it.
    for j in 0..L {
        out[j] = keep(p[j], needed[j]);
    }
}

/// One face's material-derived values for the block: constant (from the setup) or, under
/// COLOR_MATERIAL, with the tracked parameter taken from each vertex's colour.
pub(crate) struct FaceLanes<const L: usize> {
    pub(crate) base: Lanes3<L>,
    pub(crate) alpha: Lanes<L>,
    pub(crate) ambient: Lanes3<L>,
    pub(crate) diffuse: Lanes3<L>,
    pub(crate) specular: Lanes3<L>,
}

impl<const L: usize> FaceLanes<L> {
    pub(crate) fn tracked(setup: &LightingSetup, face: &FaceSetup, colors: &[Vec4; L]) -> Self {
        let mut f = FaceLanes {
            base: [[0.0; L]; 3],
            alpha: [0.0; L],
            ambient: [[0.0; L]; 3],
            diffuse: [[0.0; L]; 3],
            specular: [[0.0; L]; 3],
        };
        for (j, &color) in colors.iter().enumerate() {
            let mut m = face.material;
            if let Some(mode) = face.tracked {
                // COLOR_MATERIAL (§2.14.3): the tracked parameters are this vertex's colour.
                replace_tracked(mode, color, &mut m);
            }
            let base = crate::setup::base_color(&m, setup.scene_ambient);
            for c in 0..3 {
                f.base[c][j] = base[c];
                f.ambient[c][j] = m.ambient[c];
                f.diffuse[c][j] = m.diffuse[c];
                f.specular[c][j] = m.specular[c];
            }
            f.alpha[j] = m.diffuse.w;
        }
        f
    }
}

/// Per-light geometry for the block: VP̂, ĥ, att·spot.
struct GeometryLanes<const L: usize> {
    vp: Lanes3<L>,
    half: Lanes3<L>,
    scale: Lanes<L>,
}

/// The running sums of one face.
struct Sums<const L: usize> {
    color: Lanes3<L>,
    specular: Lanes3<L>,
}

/// Add one light's terms to one face (`sign` −1 for the back face: n → −n, which negates
/// both dot products exactly).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn accumulate<const L: usize, const TRACK: bool>(
    setup: &LightingSetup,
    face: &FaceSetup,
    lanes: Option<&FaceLanes<L>>,
    light_index: usize,
    light: &PreparedLight,
    geo: &GeometryLanes<L>,
    n_dot_vp: &Lanes<L>,
    n_dot_h: &Lanes<L>,
    sums: &mut Sums<L>,
) {
    // The specular factor (specular_factor): 0 unless n·VP > 0; 1 if every shininess is 0;
    // otherwise max(n·ĥ, 0)^srm with 0^y = 0 and x^0 = 1 for x > 0.
    let mut sf = [0.0; L];
    if setup.all_shininess_zero {
        sf = splat(1.0);
    } else if face.shininess == 0.0 {
        for j in 0..L {
            sf[j] = if n_dot_h[j] > 0.0 { 1.0 } else { 0.0 };
        }
    } else {
        let lit: Mask<L> = core::array::from_fn(|j| mask(n_dot_vp[j] > 0.0));
        // With a zero specular product (GL's default specular is black for lights 1–7) the
        // power only matters through 0·(att·spot·x^y), which is 0 like 0·(att·spot·0) as long
        // as x^y is finite: so no pow, unless some base is above UNIT_MAX (x^y may overflow).
        if TRACK || !face.specular_zero[light_index] || {
            let beyond: Mask<L> = core::array::from_fn(|j| lit[j] & mask(n_dot_h[j] > UNIT_MAX));
            any(&beyond)
        } {
            pow_lanes(n_dot_h, face.shininess, &lit, setup.pow_fused, &mut sf);
        }
    }
    for j in 0..L {
        if !(n_dot_vp[j] > 0.0) {
            sf[j] = 0.0;
        }
    }
    let p = &face.products[light_index];
    for c in 0..3 {
        let (pa, pd, ps) = match (TRACK, lanes) {
            (true, Some(l)) => (
                core::array::from_fn::<f32, L, _>(|j| light.ambient[c] * l.ambient[c][j]),
                core::array::from_fn::<f32, L, _>(|j| light.diffuse[c] * l.diffuse[c][j]),
                core::array::from_fn::<f32, L, _>(|j| light.specular[c] * l.specular[c][j]),
            ),
            _ => (splat(p.ambient[c]), splat(p.diffuse[c]), splat(p.specular[c])),
        };
        // Mesa llvmpipe's order (face_sums): ambient, diffuse, then specular added to the
        // running sum, the specular to a sum of its own only with separate specular. (The
        // test outside the lane loops: inside, the AVX2 build made the loop scalar.)
        let term = |j: usize| {
            let s = geo.scale[j];
            let color = sums.color[c][j] + pa[j] * s;
            let color = color + pd[j] * (s * n_dot_vp[j].max(0.0));
            (color, ps[j] * (s * sf[j]))
        };
        let (mut color, mut specular) = ([0.0; L], [0.0; L]);
        for j in 0..L {
            (color[j], specular[j]) = term(j);
        }
        if setup.separate_specular {
            sums.color[c] = color;
            for j in 0..L {
                sums.specular[c][j] += specular[j];
            }
        } else {
            for j in 0..L {
                sums.color[c][j] = color[j] + specular[j];
            }
        }
    }
}

/// Light `normals.len()` ≤ `L` vertices (the other lanes are padding).
#[inline(always)]
pub(crate) fn light_block<const L: usize, const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    let len = normals.len().min(out.len()).min(L);
    let mut n: Lanes3<L> = [[0.0; L], [0.0; L], splat(1.0)];
    let mut v: Lanes3<L> = [[0.0; L]; 3];
    let mut col = [Vec4::ZERO; L];
    for j in 0..len {
        let nj = normals[j];
        (n[0][j], n[1][j], n[2][j]) = (nj.x, nj.y, nj.z);
        if POSITION {
            let e = eye[j];
            (v[0][j], v[1][j], v[2][j]) = (e.x, e.y, e.z);
        }
        if TRACK {
            col[j] = colors[j];
        }
    }
    // Positions with w ∉ {0, 1} (rare) as points, V/w: a loop of its own, behind one test
    // per block (with the division in the loop above, the compiler made it for every vertex
    // and selected the result: three scalar divisions a vertex, ~10 % of the block's time).
    if POSITION && eye[..len].iter().any(|e| e.w != 0.0 && e.w != 1.0) {
        for j in 0..len {
            let p = vertex_point(eye[j]);
            (v[0][j], v[1][j], v[2][j]) = (p.x, p.y, p.z);
        }
    }
    let [front, back] = &setup.faces;
    let front_lanes = TRACK.then(|| FaceLanes::tracked(setup, front, &col));
    let back_lanes = (TRACK && TWO_SIDE).then(|| FaceLanes::tracked(setup, back, &col));
    let base = |face: &FaceSetup, lanes: &Option<FaceLanes<L>>| match lanes {
        Some(l) => l.base,
        None => splat3(face.base),
    };
    let mut sums_f = Sums {
        color: base(front, &front_lanes),
        specular: [[0.0; L]; 3],
    };
    let mut sums_b = Sums {
        color: base(back, &back_lanes),
        specular: [[0.0; L]; 3],
    };

    // The direction to the eye: (0,0,1), or −V̂ for a local viewer when ĥ is needed.
    let local_eye = POSITION && setup.local_viewer && setup.need_half;
    let mut eye_dir: Lanes3<L> = [[0.0; L], [0.0; L], splat(1.0)];
    if local_eye {
        for c in 0..3 {
            for j in 0..L {
                eye_dir[c][j] = -v[c][j];
            }
        }
        normalize_dp3(&mut eye_dir);
    }

    let count = setup.light_count;
    let mut geo = GeometryLanes {
        vp: [[0.0; L]; 3],
        half: [[0.0; L]; 3],
        scale: [0.0; L],
    };
    let mut n_dot_vp = [0.0; L];
    let mut n_dot_h = [0.0; L];
    for (i, light) in setup.lights[..count].iter().enumerate() {
        let constant = &setup.constant_geometry[i];
        if !POSITION || !light.positional {
            geo.vp = splat3(constant.vp);
            geo.scale = splat(constant.scale);
            if local_eye {
                for c in 0..3 {
                    for j in 0..L {
                        geo.half[c][j] = geo.vp[c][j] + eye_dir[c][j];
                    }
                }
                normalize_dp3(&mut geo.half);
            } else {
                geo.half = splat3(constant.half);
            }
        } else {
            // Positional light: VP̂ = (P − V)·(1/‖P − V‖), att, spot, ĥ (explain.rs, per lane).
            let (mut d, mut d2, mut rcp) = ([0.0; L], [0.0; L], [0.0; L]);
            for j in 0..L {
                let tx = light.position.x - v[0][j];
                let ty = light.position.y - v[1][j];
                let tz = light.position.z - v[2][j];
                d2[j] = (tx * tx) + ((ty * ty) + (tz * tz));
                d[j] = d2[j].sqrt();
                rcp[j] = 1.0 / d[j];
                let ok = d[j] > 0.0;
                geo.vp[0][j] = if ok { tx * rcp[j] } else { 0.0 };
                geo.vp[1][j] = if ok { ty * rcp[j] } else { 0.0 };
                geo.vp[2][j] = if ok { tz * rcp[j] } else { 0.0 };
            }
            let mut att: Lanes<L> = splat(1.0);
            if light.attenuated {
                for j in 0..L {
                    att[j] = attenuation_of(light.attenuation, d2[j], d[j], rcp[j]);
                }
            }
            let mut spot: Lanes<L> = splat(1.0);
            if light.spot {
                // spot_factor: x > cos(cutoff) ⇒ x^e (x^0 = 1), else 0; x = −VP̂·ŝ.
                let sd = light.spot_direction;
                let mut x = [0.0; L];
                for j in 0..L {
                    x[j] = ((-geo.vp[0][j]) * sd.x)
                        + (((-geo.vp[1][j]) * sd.y)
                        + ((-geo.vp[2][j]) * sd.z));
                }
                if light.spot_exponent != 0.0 {
                    let inside: Mask<L> = core::array::from_fn(|j| mask(x[j] > light.cos_cutoff));
                    pow_lanes(&x, light.spot_exponent, &inside, setup.pow_fused, &mut spot);
                }
                for j in 0..L {
                    if !(x[j] > light.cos_cutoff) {
                        spot[j] = 0.0;
                    }
                }
            }
            for j in 0..L {
                geo.scale[j] = att[j] * spot[j];
            }
            if setup.need_half {
                for c in 0..3 {
                    for j in 0..L {
                        geo.half[c][j] = geo.vp[c][j] + eye_dir[c][j];
                    }
                }
                normalize_dp3(&mut geo.half);
            } else {
                geo.half = [[0.0; L]; 3];
            }
        }
        dot(&n, &geo.vp, &mut n_dot_vp);
        dot(&n, &geo.half, &mut n_dot_h);
        accumulate::<L, TRACK>(
            setup,
            front,
            front_lanes.as_ref(),
            i,
            light,
            &geo,
            &n_dot_vp,
            &n_dot_h,
            &mut sums_f,
        );
        if TWO_SIDE {
            // §2.14.1: the back colour uses the back material and −n.
            for j in 0..L {
                n_dot_vp[j] = -n_dot_vp[j];
                n_dot_h[j] = -n_dot_h[j];
            }
            let lanes = if TRACK { back_lanes.as_ref() } else { None };
            accumulate::<L, TRACK>(
                setup,
                back,
                lanes,
                i,
                light,
                &geo,
                &n_dot_vp,
                &n_dot_h,
                &mut sums_b,
            );
        }
    }

    let front_colors = finish::<L>(setup, &sums_f, front, &front_lanes);
    if TWO_SIDE {
        let back_colors = finish::<L>(setup, &sums_b, back, &back_lanes);
        for j in 0..len {
            let (fp, fs) = front_colors.lane(j);
            let (bp, bs) = back_colors.lane(j);
            out[j] = VertexColors {
                front_primary: fp,
                front_secondary: fs,
                back_primary: bp,
                back_secondary: bs,
            };
        }
    } else {
        for j in 0..len {
            let (fp, fs) = front_colors.lane(j);
            out[j] = VertexColors::both(fp, fs);
        }
    }
}

/// A face's clamped colours for the block (§2.14.6), channel by channel.
struct FinishedLanes<const L: usize> {
    primary: [Lanes<L>; 4],
    /// The secondary RGB (alpha 1); None without separate specular: (0, 0, 0, 1).
    secondary: Option<Lanes3<L>>,
}

impl<const L: usize> FinishedLanes<L> {
    /// Lane `j`'s (primary, secondary).
    #[inline(always)]
    fn lane(&self, j: usize) -> (Vec4, Vec4) {
        let p = &self.primary;
        let primary = Vec4::new(p[0][j], p[1][j], p[2][j], p[3][j]);
        let secondary = match &self.secondary {
            Some(s) => Vec4::new(s[0][j], s[1][j], s[2][j], 1.0),
            None => Vec4::new(0.0, 0.0, 0.0, 1.0),
        };
        (primary, secondary)
    }
}

/// The face's sums clamped (a loop over the lanes per channel: lane by lane after the
/// transposition, the clamps were a fifth of the block's time).
#[inline(always)]
fn finish<const L: usize>(setup: &LightingSetup, sums: &Sums<L>, face: &FaceSetup, lanes: &Option<FaceLanes<L>>) -> FinishedLanes<L> {
    let mut primary = [[0.0; L]; 4];
    for c in 0..3 {
        for j in 0..L {
            primary[c][j] = clamp_lit(sums.color[c][j]);
        }
    }
    for j in 0..L {
        primary[3][j] = clamp_lit(match lanes {
            Some(l) => l.alpha[j],
            None => face.alpha,
        });
    }
    // (Without separate specular the specular terms are in the primary sum already.)
    let secondary = setup.separate_specular.then(|| {
        let mut s = [[0.0; L]; 3];
        for c in 0..3 {
            for j in 0..L {
                s[c][j] = clamp_lit(sums.specular[c][j]);
            }
        }
        s
    });
    FinishedLanes { primary, secondary }
}

#[cfg(test)]
mod tests {
    use super::{LANES, mask, pow_lanes};

    type Mask = super::Mask<LANES>;
    const ZERO: [f32; LANES] = [0.0; LANES];

    const ALL: Mask = [u32::MAX; LANES];

    #[test]
    fn pow_lanes_zero_where_not_wanted_or_not_positive() {
        for fused in [true, false] {
            let x = [0.5, 0.0, -0.5, f32::NAN, 0.5, 0.25, 0.5, 1.0];
            let wanted: Mask = core::array::from_fn(|j| mask(j != 4));
            let mut out = [9.0; LANES];
            pow_lanes(&x, 2.0, &wanted, fused, &mut out);
            // 0.5² = 0.25, 0.25² = 1/16, 1² = 1: exact (a power of two's log2 is exact).
            assert_eq!(out, [0.25, 0.0, 0.0, 0.0, 0.0, 0.0625, 0.25, 1.0]);
            // No lane wanted with x > 0: no pow, all 0.
            let mut out = [9.0; LANES];
            let x = [0.0, -1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0];
            pow_lanes(&x, 2.0, &[0, 0, 0, 0, 0, 0, 0, u32::MAX], fused, &mut out);
            assert_eq!(out, ZERO);
        }
    }

    /// Every wanted lane, bases above one included (an unnormalised n·ĥ), is the scalar
    /// llvmpipe pow of its base.
    #[test]
    fn pow_lanes_are_the_scalar_pow_lane_by_lane() {
        let x = [3.0, 0.9, 0.5, 0.99, 0.1, 0.7, 0.3, 0.999];
        for fused in [true, false] {
            let mut out = ZERO;
            pow_lanes(&x, 40.0, &ALL, fused, &mut out);
            for j in 0..LANES {
                let scalar = if fused {
                    crate::pow::pow_llvmpipe::<true>(x[j], 40.0)
                } else {
                    crate::pow::pow_llvmpipe::<false>(x[j], 40.0)
                };
                assert_eq!(out[j].to_bits(), scalar.to_bits(), "{}^40", x[j]);
            }
        }
    }
}
