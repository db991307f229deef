//! The batch kernel of [`crate::lanes`] written with explicit AVX2 vectors, for 8 vertices a
//! block, on CPUs with AVX2 and FMA but no AVX-512.
//!
//! The portable kernel, compiled for AVX2, left parts of the block scalar or 4 lanes wide (the
//! pow's masks built byte by byte, the accumulation lane by lane). This one does the same
//! IEEE operations in the same order, lane for lane, so the colours are bit-identical to the
//! portable kernel's (`batch.rs`'s tests compare the two on every specialisation, and
//! `avx2_kernel_matches_the_portable_one` below on NaN, infinities, zero and unnormalised
//! normals, homogeneous positions and every block length): products summed as
//! `glimmer_state::dp3` sums them, no multiply-add fused but the pow's (as `pow_fused` says),
//! `x < 1 ? x : 1` as `min`, `x > 0 ? x : 0` as `max` (both return their second operand for
//! NaN, as the portable selects do).
//!
//! Signed zeros may differ from the portable kernel's before the final clamp (its
//! `max(n·VP, 0)` may keep −0); the clamp makes both +0, so the stored colours agree.

#![cfg(target_arch = "x86_64")]

use core::arch::x86_64::*;

use crate::pow::UNIT_MAX;
use crate::setup::{FaceSetup, LightingSetup, PreparedLight};
use glimmer_state::{Vec3, Vec4, VertexColors};

/// Vertices per block (as the portable kernel's baseline and AVX2 builds).
pub(crate) use crate::lanes::LANES;

/// Three coordinates of 8 lanes.
#[derive(Clone, Copy)]
struct V3 {
    x: __m256,
    y: __m256,
    z: __m256,
}

#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn splat3(v: Vec3) -> V3 {
    V3 { x: _mm256_set1_ps(v.x), y: _mm256_set1_ps(v.y), z: _mm256_set1_ps(v.z) }
}

/// a·b as `glimmer_state::dp3`: x·x' + (y·y' + z·z').
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn dot(a: &V3, b: &V3) -> __m256 {
    _mm256_add_ps(_mm256_mul_ps(a.x, b.x), _mm256_add_ps(_mm256_mul_ps(a.y, b.y), _mm256_mul_ps(a.z, b.z)))
}

#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn gt(a: __m256, b: __m256) -> __m256 {
    _mm256_cmp_ps::<_CMP_GT_OQ>(a, b)
}

#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn any(m: __m256) -> bool {
    _mm256_movemask_ps(m) != 0
}

/// `x` where `m`, else +0.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn keep(x: __m256, m: __m256) -> __m256 {
    _mm256_and_ps(x, m)
}

/// 0 < x < ∞ (false for NaN) on the bits, as `lanes::positive_finite`.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn positive_finite(x: __m256) -> __m256 {
    let b = _mm256_castps_si256(x);
    let m = _mm256_and_si256(_mm256_cmpgt_epi32(b, _mm256_setzero_si256()), _mm256_cmpgt_epi32(_mm256_set1_epi32(0x7f80_0000), b));
    _mm256_castsi256_ps(m)
}

/// `lanes::normalize_dp3`: v·(1/√(v·v)) where that factor is positive and finite, else 0.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn normalize(v: &mut V3) {
    let len2 = _mm256_add_ps(_mm256_mul_ps(v.x, v.x), _mm256_add_ps(_mm256_mul_ps(v.y, v.y), _mm256_mul_ps(v.z, v.z)));
    let rcp = _mm256_div_ps(_mm256_set1_ps(1.0), _mm256_sqrt_ps(len2));
    let ok = positive_finite(rcp);
    v.x = keep(_mm256_mul_ps(v.x, rcp), ok);
    v.y = keep(_mm256_mul_ps(v.y, rcp), ok);
    v.z = keep(_mm256_mul_ps(v.z, rcp), ok);
}

/// a·b + c, fused or not (`pow::mad`).
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn mad<const FUSED: bool>(a: __m256, b: __m256, c: __m256) -> __m256 {
    if FUSED { _mm256_fmadd_ps(a, b, c) } else { _mm256_add_ps(_mm256_mul_ps(a, b), c) }
}

/// `pow::pow_positive` (llvmpipe's log2, multiply, exp2) in 8 lanes.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn pow_positive<const FUSED: bool>(x: __m256, y: f32) -> __m256 {
    let c = |v: f32| _mm256_set1_ps(v);
    let [l0, l1, l2, l3, l4] = crate::pow::LOG2_POLY;
    let [e0, e1, e2, e3, e4, e5] = crate::pow::EXP2_POLY;
    // log2: exponent and mantissa from the bits, then the odd polynomial in (m − 1)/(m + 1).
    let bits = _mm256_castps_si256(x);
    let e = _mm256_cvtepi32_ps(_mm256_sub_epi32(
        _mm256_srli_epi32::<23>(_mm256_and_si256(bits, _mm256_set1_epi32(0x7f80_0000))),
        _mm256_set1_epi32(127),
    ));
    let m = _mm256_castsi256_ps(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi32(0x007f_ffff)),
        _mm256_set1_epi32(1.0f32.to_bits() as i32),
    ));
    let r = _mm256_div_ps(_mm256_sub_ps(m, c(1.0)), _mm256_add_ps(m, c(1.0)));
    let r2 = _mm256_mul_ps(r, r);
    let r4 = _mm256_mul_ps(r2, r2);
    let even = mad::<FUSED>(r4, mad::<FUSED>(r4, c(l4), c(l2)), c(l0));
    let odd = mad::<FUSED>(r4, c(l3), c(l1));
    let poly = mad::<FUSED>(odd, r2, even);
    let log2 = mad::<FUSED>(r, poly, e);
    // exp2 of the product, clamped to [−126.99999, 128] (min/max return the bound for NaN,
    // as the portable selects do).
    let t = _mm256_mul_ps(log2, c(y));
    let t = _mm256_min_ps(t, c(128.0));
    let t = _mm256_max_ps(t, c(-126.99999_f64 as f32));
    let whole = _mm256_floor_ps(t);
    let biased = _mm256_sub_epi32(_mm256_castps_si256(_mm256_add_ps(whole, c(127.0 + 8_388_608.0))), _mm256_set1_epi32(0x4b00_0000));
    let scale = _mm256_castsi256_ps(_mm256_slli_epi32::<23>(biased));
    let f = _mm256_sub_ps(t, whole);
    let f2 = _mm256_mul_ps(f, f);
    let even = mad::<FUSED>(f2, mad::<FUSED>(f2, c(e4), c(e2)), c(e0));
    let odd = mad::<FUSED>(f2, mad::<FUSED>(f2, c(e5), c(e3)), c(e1));
    _mm256_mul_ps(scale, mad::<FUSED>(odd, f, even))
}

/// `lanes::pow_lanes`: x^y in the lanes `wanted` with x > 0, +0 in the others; no pow at all
/// when there is no such lane.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn pow_lanes(x: __m256, y: f32, wanted: __m256, fused: bool) -> __m256 {
    let needed = _mm256_and_ps(gt(x, _mm256_setzero_ps()), wanted);
    if !any(needed) {
        return _mm256_setzero_ps();
    }
    let safe = _mm256_blendv_ps(_mm256_set1_ps(1.0), x, needed);
    let p = if fused { pow_positive::<true>(safe, y) } else { pow_positive::<false>(safe, y) };
    keep(p, needed)
}

/// The running sums of one face.
struct Sums {
    color: V3,
    specular: V3,
}

/// One face's material under COLOR_MATERIAL, per lane (`lanes::FaceLanes` loaded).
struct TrackedLanes {
    base: [__m256; 3],
    alpha: __m256,
    ambient: [__m256; 3],
    diffuse: [__m256; 3],
    specular: [__m256; 3],
}

impl TrackedLanes {
    /// The face's material with the tracked parameter replaced by each lane's colour (the
    /// portable kernel's `FaceLanes::tracked`, then loaded).
    #[inline]
    #[target_feature(enable = "avx,avx2,fma")]
    fn new(setup: &LightingSetup, face: &FaceSetup, colors: &[Vec4; LANES]) -> Self {
        let f = crate::lanes::FaceLanes::<LANES>::tracked(setup, face, colors);
        // SAFETY: each lane array is 32 readable bytes; unaligned loads.
        let load = |a: &[f32; LANES]| unsafe { _mm256_loadu_ps(a.as_ptr()) };
        let load3 = |a: &[[f32; LANES]; 3]| [load(&a[0]), load(&a[1]), load(&a[2])];
        TrackedLanes { base: load3(&f.base), alpha: load(&f.alpha), ambient: load3(&f.ambient), diffuse: load3(&f.diffuse), specular: load3(&f.specular) }
    }
}

/// `lanes::accumulate`: one light's terms added to one face.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
#[allow(clippy::too_many_arguments)]
fn accumulate(
    setup: &LightingSetup,
    face: &FaceSetup,
    tracked: Option<&TrackedLanes>,
    light_index: usize,
    light: &PreparedLight,
    scale: __m256,
    n_dot_vp: __m256,
    n_dot_h: __m256,
    sums: &mut Sums,
) {
    let zero = _mm256_setzero_ps();
    let lit = gt(n_dot_vp, zero);
    let sf = if setup.all_shininess_zero {
        _mm256_set1_ps(1.0)
    } else if face.shininess == 0.0 {
        keep(_mm256_set1_ps(1.0), gt(n_dot_h, zero))
    } else if tracked.is_some() || !face.specular_zero[light_index] || any(_mm256_and_ps(lit, gt(n_dot_h, _mm256_set1_ps(UNIT_MAX)))) {
        pow_lanes(n_dot_h, face.shininess, lit, setup.pow_fused)
    } else {
        zero
    };
    let sf = keep(sf, lit);
    let p = &face.products[light_index];
    let diffuse_scale = _mm256_mul_ps(scale, _mm256_max_ps(n_dot_vp, zero));
    let specular_scale = _mm256_mul_ps(scale, sf);
    let term = |sum: __m256, pa: __m256, pd: __m256, ps: __m256| {
        let color = _mm256_add_ps(sum, _mm256_mul_ps(pa, scale));
        let color = _mm256_add_ps(color, _mm256_mul_ps(pd, diffuse_scale));
        (color, _mm256_mul_ps(ps, specular_scale))
    };
    // The light × material products: per lane under COLOR_MATERIAL (light colour times the
    // lane's material), else the setup's.
    let products = |c: usize| match tracked {
        Some(t) => (
            _mm256_mul_ps(_mm256_set1_ps(light.ambient[c]), t.ambient[c]),
            _mm256_mul_ps(_mm256_set1_ps(light.diffuse[c]), t.diffuse[c]),
            _mm256_mul_ps(_mm256_set1_ps(light.specular[c]), t.specular[c]),
        ),
        None => (_mm256_set1_ps(p.ambient[c]), _mm256_set1_ps(p.diffuse[c]), _mm256_set1_ps(p.specular[c])),
    };
    let ((ax, dx, spx), (ay, dy, spy), (az, dz, spz)) = (products(0), products(1), products(2));
    let (cx, sx) = term(sums.color.x, ax, dx, spx);
    let (cy, sy) = term(sums.color.y, ay, dy, spy);
    let (cz, sz) = term(sums.color.z, az, dz, spz);
    if setup.separate_specular {
        sums.color = V3 { x: cx, y: cy, z: cz };
        let s = &mut sums.specular;
        (s.x, s.y, s.z) = (_mm256_add_ps(s.x, sx), _mm256_add_ps(s.y, sy), _mm256_add_ps(s.z, sz));
    } else {
        sums.color = V3 { x: _mm256_add_ps(cx, sx), y: _mm256_add_ps(cy, sy), z: _mm256_add_ps(cz, sz) };
    }
}

/// `clamp::clamp_lit` in 8 lanes: min with 1 (1 for NaN), then max with 0.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn clamp_lit(v: __m256) -> __m256 {
    _mm256_max_ps(_mm256_min_ps(v, _mm256_set1_ps(1.0)), _mm256_setzero_ps())
}

/// Lanes (x, y, z, w) of 8 vertices as 8 `Vec4`s (a 4×8 transposition).
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn transpose_out(x: __m256, y: __m256, z: __m256, w: __m256) -> [Vec4; 8] {
    let xy_lo = _mm256_unpacklo_ps(x, y); // x0 y0 x1 y1 | x4 y4 x5 y5
    let xy_hi = _mm256_unpackhi_ps(x, y); // x2 y2 x3 y3 | x6 y6 x7 y7
    let zw_lo = _mm256_unpacklo_ps(z, w);
    let zw_hi = _mm256_unpackhi_ps(z, w);
    let v0 = _mm256_shuffle_ps::<0b01_00_01_00>(xy_lo, zw_lo); // vertex 0 | vertex 4
    let v1 = _mm256_shuffle_ps::<0b11_10_11_10>(xy_lo, zw_lo); // 1 | 5
    let v2 = _mm256_shuffle_ps::<0b01_00_01_00>(xy_hi, zw_hi); // 2 | 6
    let v3 = _mm256_shuffle_ps::<0b11_10_11_10>(xy_hi, zw_hi); // 3 | 7
    let mut out = [Vec4::ZERO; 8];
    for (j, v) in [v0, v1, v2, v3].into_iter().enumerate() {
        let (lo, hi) = (_mm256_castps256_ps128(v), _mm256_extractf128_ps::<1>(v));
        let mut a = [0.0f32; 4];
        let mut b = [0.0f32; 4];
        // SAFETY: each array is 16 writable bytes; unaligned stores.
        unsafe {
            _mm_storeu_ps(a.as_mut_ptr(), lo);
            _mm_storeu_ps(b.as_mut_ptr(), hi);
        }
        out[j] = Vec4::from_array(a);
        out[j + 4] = Vec4::from_array(b);
    }
    out
}

/// The block's normals as lanes: 8 normals (96 bytes) from three loads and a stride-3
/// deinterleave, fewer through an array (padding (0, 0, 1)).
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn load_normals(normals: &[Vec3]) -> V3 {
    if normals.len() == LANES {
        let p = normals.as_ptr().cast::<f32>();
        // SAFETY: 8 `Vec3`s are 24 contiguous f32 (glam's Vec3 is repr(C) x, y, z).
        let (a, b, c) = unsafe { (_mm256_loadu_ps(p), _mm256_loadu_ps(p.add(8)), _mm256_loadu_ps(p.add(16))) };
        // Coordinate k of vertex j is float 3j + k: lane (3j + k) % 8 of load (3j + k) / 8.
        // Each coordinate's 8 floats lie in distinct lanes of the three loads: blend them
        // together, then permute into vertex order.
        let x = _mm256_blend_ps::<0b0010_0100>(_mm256_blend_ps::<0b1001_0010>(a, b), c);
        let y = _mm256_blend_ps::<0b0100_1001>(_mm256_blend_ps::<0b0010_0100>(a, b), c);
        let z = _mm256_blend_ps::<0b1001_0010>(_mm256_blend_ps::<0b0100_1001>(a, b), c);
        V3 {
            x: _mm256_permutevar8x32_ps(x, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5)),
            y: _mm256_permutevar8x32_ps(y, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6)),
            z: _mm256_permutevar8x32_ps(z, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7)),
        }
    } else {
        let (mut x, mut y, mut z) = ([0.0f32; LANES], [0.0f32; LANES], [1.0f32; LANES]);
        for (j, n) in normals.iter().take(LANES).enumerate() {
            (x[j], y[j], z[j]) = (n.x, n.y, n.z);
        }
        // SAFETY: each array is 32 readable bytes; unaligned loads.
        unsafe { V3 { x: _mm256_loadu_ps(x.as_ptr()), y: _mm256_loadu_ps(y.as_ptr()), z: _mm256_loadu_ps(z.as_ptr()) } }
    }
}

/// The block's eye positions as the points the lighting uses (`explain::vertex_point`: V/w
/// for w ∉ {0, 1}, else V.xyz); padding lanes 0.
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn load_points(eye: &[Vec4]) -> V3 {
    let mut rows = [_mm_setzero_ps(); LANES];
    for (r, e) in rows.iter_mut().zip(eye) {
        // SAFETY: a Vec4 is 16 readable bytes (4 f32); unaligned load.
        *r = unsafe { _mm_loadu_ps((e as *const Vec4).cast::<f32>()) };
    }
    let pair = |a: __m128, b: __m128| _mm256_insertf128_ps::<1>(_mm256_castps128_ps256(a), b);
    let (r0, r1, r2, r3) = (pair(rows[0], rows[4]), pair(rows[1], rows[5]), pair(rows[2], rows[6]), pair(rows[3], rows[7]));
    let lo01 = _mm256_unpacklo_ps(r0, r1); // x0 x1 y0 y1 | x4 x5 y4 y5
    let hi01 = _mm256_unpackhi_ps(r0, r1); // z0 z1 w0 w1 | ...
    let lo23 = _mm256_unpacklo_ps(r2, r3);
    let hi23 = _mm256_unpackhi_ps(r2, r3);
    let x = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(lo01), _mm256_castps_pd(lo23)));
    let y = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(lo01), _mm256_castps_pd(lo23)));
    let z = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(hi01), _mm256_castps_pd(hi23)));
    let w = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(hi01), _mm256_castps_pd(hi23)));
    let mut v = V3 { x, y, z };
    // w ∉ {0, 1} (NaN included: it is ≠ both) ⇒ V/w; padding lanes have w = 0.
    let divide = _mm256_and_ps(_mm256_cmp_ps::<_CMP_NEQ_UQ>(w, _mm256_setzero_ps()), _mm256_cmp_ps::<_CMP_NEQ_UQ>(w, _mm256_set1_ps(1.0)));
    if any(divide) {
        v.x = _mm256_blendv_ps(v.x, _mm256_div_ps(v.x, w), divide);
        v.y = _mm256_blendv_ps(v.y, _mm256_div_ps(v.y, w), divide);
        v.z = _mm256_blendv_ps(v.z, _mm256_div_ps(v.z, w), divide);
    }
    v
}

/// One positional light's VP̂ and att·spot for the block (`lanes::light_block`).
#[inline]
#[target_feature(enable = "avx,avx2,fma")]
fn positional(light: &PreparedLight, v: &V3, fused: bool) -> (V3, __m256) {
    let one = _mm256_set1_ps(1.0);
    let t = V3 {
        x: _mm256_sub_ps(_mm256_set1_ps(light.position.x), v.x),
        y: _mm256_sub_ps(_mm256_set1_ps(light.position.y), v.y),
        z: _mm256_sub_ps(_mm256_set1_ps(light.position.z), v.z),
    };
    let d2 = dot(&t, &t);
    let d = _mm256_sqrt_ps(d2);
    let rcp = _mm256_div_ps(one, d);
    let ok = gt(d, _mm256_setzero_ps());
    let vp = V3 {
        x: keep(_mm256_mul_ps(t.x, rcp), ok),
        y: keep(_mm256_mul_ps(t.y, rcp), ok),
        z: keep(_mm256_mul_ps(t.z, rcp), ok),
    };
    let att = if light.attenuated {
        // attenuation::attenuation_of: 1/(k0·(rcp·d) + (k1·d + k2·d²)).
        let [k0, k1, k2] = light.attenuation.map(|k| _mm256_set1_ps(k));
        let sum = _mm256_add_ps(_mm256_mul_ps(k0, _mm256_mul_ps(rcp, d)), _mm256_add_ps(_mm256_mul_ps(k1, d), _mm256_mul_ps(k2, d2)));
        _mm256_div_ps(one, sum)
    } else {
        one
    };
    let spot = if light.spot {
        // spot_factor: x > cos(cutoff) ⇒ x^e (x^0 = 1), else 0; x = −VP̂·ŝ.
        let sd = splat3(light.spot_direction);
        let neg = _mm256_set1_ps(-0.0);
        let (nx, ny, nz) = (_mm256_xor_ps(vp.x, neg), _mm256_xor_ps(vp.y, neg), _mm256_xor_ps(vp.z, neg));
        let x = _mm256_add_ps(_mm256_mul_ps(nx, sd.x), _mm256_add_ps(_mm256_mul_ps(ny, sd.y), _mm256_mul_ps(nz, sd.z)));
        let inside = gt(x, _mm256_set1_ps(light.cos_cutoff));
        let s = if light.spot_exponent != 0.0 { pow_lanes(x, light.spot_exponent, inside, fused) } else { one };
        keep(s, inside)
    } else {
        one
    };
    (vp, _mm256_mul_ps(att, spot))
}

/// Light `normals.len()` ≤ 8 vertices: `lanes::light_block` in explicit vectors (`colors`:
/// the vertices' colours, read only with `TRACK`, COLOR_MATERIAL).
#[target_feature(enable = "avx,avx2,fma")]
pub(crate) fn light_block<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    let len = normals.len().min(out.len()).min(LANES);
    let n = load_normals(&normals[..len]);
    let v = if POSITION { load_points(&eye[..len]) } else { splat3(Vec3::ZERO) };
    let [front, back] = &setup.faces;
    let (front_tracked, back_tracked) = if TRACK {
        let mut col = [Vec4::ZERO; LANES];
        col[..len].copy_from_slice(&colors[..len]);
        (Some(TrackedLanes::new(setup, front, &col)), TWO_SIDE.then(|| TrackedLanes::new(setup, back, &col)))
    } else {
        (None, None)
    };
    let zero3 = splat3(Vec3::ZERO);
    let base = |face: &FaceSetup, t: &Option<TrackedLanes>| match t {
        Some(t) => V3 { x: t.base[0], y: t.base[1], z: t.base[2] },
        None => splat3(face.base),
    };
    let mut sums_f = Sums { color: base(front, &front_tracked), specular: zero3 };
    let mut sums_b = Sums { color: base(back, &back_tracked), specular: zero3 };

    // The direction to the eye: (0, 0, 1), or −V̂ for a local viewer when ĥ is needed.
    let local_eye = POSITION && setup.local_viewer && setup.need_half;
    let mut eye_dir = splat3(Vec3::Z);
    if local_eye {
        let neg = _mm256_set1_ps(-0.0);
        eye_dir = V3 { x: _mm256_xor_ps(v.x, neg), y: _mm256_xor_ps(v.y, neg), z: _mm256_xor_ps(v.z, neg) };
        normalize(&mut eye_dir);
    }
    let half_of = |vp: &V3| {
        let mut h = V3 { x: _mm256_add_ps(vp.x, eye_dir.x), y: _mm256_add_ps(vp.y, eye_dir.y), z: _mm256_add_ps(vp.z, eye_dir.z) };
        normalize(&mut h);
        h
    };
    let neg = _mm256_set1_ps(-0.0);
    for (i, light) in setup.lights[..setup.light_count].iter().enumerate() {
        let (vp, half, scale) = if !POSITION || !light.positional {
            let constant = &setup.constant_geometry[i];
            let vp = splat3(constant.vp);
            let half = if local_eye { half_of(&vp) } else { splat3(constant.half) };
            (vp, half, _mm256_set1_ps(constant.scale))
        } else {
            let (vp, scale) = positional(light, &v, setup.pow_fused);
            let half = if setup.need_half { half_of(&vp) } else { zero3 };
            (vp, half, scale)
        };
        let n_dot_vp = dot(&n, &vp);
        let n_dot_h = dot(&n, &half);
        accumulate(setup, front, front_tracked.as_ref(), i, light, scale, n_dot_vp, n_dot_h, &mut sums_f);
        if TWO_SIDE {
            // §2.14.1: the back colour uses the back material and −n.
            let (nv, nh) = (_mm256_xor_ps(n_dot_vp, neg), _mm256_xor_ps(n_dot_h, neg));
            accumulate(setup, back, back_tracked.as_ref(), i, light, scale, nv, nh, &mut sums_b);
        }
    }

    let finish = |sums: &Sums, face: &FaceSetup, t: &Option<TrackedLanes>| {
        let c = &sums.color;
        let alpha = match t {
            Some(t) => t.alpha,
            None => _mm256_set1_ps(face.alpha),
        };
        let primary = transpose_out(clamp_lit(c.x), clamp_lit(c.y), clamp_lit(c.z), clamp_lit(alpha));
        let secondary = if setup.separate_specular {
            let s = &sums.specular;
            transpose_out(clamp_lit(s.x), clamp_lit(s.y), clamp_lit(s.z), _mm256_set1_ps(1.0))
        } else {
            [Vec4::new(0.0, 0.0, 0.0, 1.0); LANES]
        };
        (primary, secondary)
    };
    let (fp, fs) = finish(&sums_f, front, &front_tracked);
    if TWO_SIDE {
        let (bp, bs) = finish(&sums_b, back, &back_tracked);
        for j in 0..len {
            out[j] = VertexColors { front_primary: fp[j], front_secondary: fs[j], back_primary: bp[j], back_secondary: bs[j] };
        }
    } else {
        for j in 0..len {
            out[j] = VertexColors::both(fp[j], fs[j]);
        }
    }
}

/// Whether [`run`] is the kernel to use: AVX2 and FMA, and no AVX-512 (where the portable
/// kernel's 16-lane build runs, `batch::run_wide`).
pub(crate) fn preferred() -> bool {
    is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") && !crate::batch::avx512_detected()
}

/// `batch::run` in blocks of 8 lit by [`light_block`] (runs of equal normals lit once where
/// the colours depend on the normal alone).
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[target_feature(enable = "avx,avx2,fma")]
pub(crate) unsafe fn run<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    if POSITION || TRACK {
        crate::batch::run_blocks_with::<LANES, POSITION, TRACK>(eye, normals, colors, out, #[inline(always)] |e, n, c, o| {
            light_block::<POSITION, TRACK, TWO_SIDE>(setup, e, n, c, o)
        });
    } else {
        crate::batch::run_distinct_normals::<LANES>(normals, out, #[inline(always)] |n, o| light_block::<false, false, TWO_SIDE>(setup, &[], n, &[], o));
    }
}

#[cfg(test)]
mod tests {
    use super::{LANES, light_block};
    use crate::test_util::{bits, xorshift};
    use crate::setup::LightingSetup;
    use glimmer_state::{ColorControl, ColorMaterialMode, Face, LightingState, Vec3, Vec4, VertexColors};

    /// Eight lights of every kind; `variant`'s bits: local viewer, two-sided, separate
    /// specular, front shininess 0, every shininess 0, no attenuation anywhere, COLOR_MATERIAL
    /// (its mode and face cycling with the variant).
    fn state(variant: u32) -> LightingState {
        let mut s = LightingState { enabled: true, ..Default::default() };
        for (i, l) in s.lights.iter_mut().enumerate() {
            let f = i as f32;
            l.enabled = true;
            l.diffuse = Vec4::new(0.1 + 0.1 * f, 0.6 - 0.05 * f, 0.3, 1.0);
            // Lights 6 and 7 have a black specular colour (the pow is skipped unless n·ĥ > 1).
            l.specular = if i >= 6 { Vec4::new(0.0, 0.0, 0.0, 1.0) } else { Vec4::new(0.5, 0.4 + 0.05 * f, 0.3, 1.0) };
            l.ambient = Vec4::new(0.02 * f, 0.01, 0.03, 1.0);
            // Light 7 sits at a vertex of the block (d = 0: VP̂ = 0, att = 1/k0).
            l.position = match i {
                0 | 1 => Vec4::new(0.3 - f, 0.5, 1.0, 0.0),
                7 => Vec4::new(0.5, -0.25, -4.0, 1.0),
                _ => Vec4::new(4.0 - f, 3.0 - 0.5 * f, -8.0 + f, 1.0),
            };
            if (3..7).contains(&i) {
                l.spot_direction = Vec3::new(0.1 * f - 0.5, -0.3, -1.0);
                l.spot_cutoff = 20.0 + 10.0 * f;
                l.spot_exponent = [0.0, 20.0, 5.0, 128.0][i - 3];
            }
            if variant & 32 == 0 {
                l.constant_attenuation = if i == 3 { 1.0 } else { 0.5 };
                l.linear_attenuation = 0.02 * f;
                l.quadratic_attenuation = if i % 2 == 0 { 0.01 } else { 0.0 };
            }
        }
        s.front.shininess = if variant & 8 != 0 { 0.0 } else { 37.5 };
        s.back.shininess = 3.0;
        if variant & 16 != 0 {
            (s.front.shininess, s.back.shininess) = (0.0, 0.0);
        }
        s.front.diffuse = Vec4::new(0.8, 0.6, 0.4, 0.75);
        s.back.diffuse = Vec4::new(0.2, 0.7, 0.1, 0.5);
        s.model.local_viewer = variant & 1 != 0;
        s.model.two_side = variant & 2 != 0;
        if variant & 4 != 0 {
            s.model.color_control = ColorControl::SeparateSpecularColor;
        }
        if variant & 64 != 0 {
            s.color_material.enabled = true;
            s.color_material.mode = [
                ColorMaterialMode::AmbientAndDiffuse,
                ColorMaterialMode::Emission,
                ColorMaterialMode::Specular,
                ColorMaterialMode::Ambient,
                ColorMaterialMode::Diffuse,
            ][variant as usize % 5];
            s.color_material.face = [Face::FrontAndBack, Face::Front, Face::Back][variant as usize % 3];
        }
        s
    }

    /// The explicit kernel gives the portable kernel's bits, lane for lane, in every block
    /// length (1–8), every specialisation (positions, COLOR_MATERIAL, two-sided), fused and
    /// unfused pows, on normals
    /// that are NaN, infinite, zero, unnormalised (n·ĥ > 1, where even a black specular
    /// light's pow is made) or ordinary, and positions with w = 0, 1, 2, −1.5 and NaN.
    #[test]
    fn avx2_kernel_matches_the_portable_one() {
        if !(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")) {
            eprintln!("skipped: this CPU has no AVX2 + FMA");
            return;
        }
        let mut rnd = xorshift(0x9e37_79b9);
        let special = [
            Vec3::new(f32::NAN, 0.0, 1.0),
            Vec3::new(0.0, f32::INFINITY, 0.0),
            Vec3::ZERO,
            Vec3::new(0.3, 0.4, 2.5),
            Vec3::new(-0.6, 0.0, -0.8),
        ];
        let ws = [1.0, 1.0, 2.0, 1.0, 0.0, -1.5, 1.0, f32::NAN, 1.0, 1.0, 1.0];
        let n = 120;
        let normals: Vec<Vec3> = (0..n)
            .map(|i| if i % 7 == 3 { special[(i / 7) % special.len()] } else { Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd()).normalize() })
            .collect();
        let eye: Vec<Vec4> = (0..n)
            .map(|i| {
                let w = ws[i % ws.len()];
                let p = if i == 9 { Vec3::new(0.5, -0.25, -4.0) } else { Vec3::new(rnd() * 4.0 - 2.0, rnd() * 4.0 - 2.0, -3.0 - rnd() * 8.0) };
                if w == 0.0 || w.is_nan() { p.extend(w) } else { (p * w).extend(w) }
            })
            .collect();
        // Colours for COLOR_MATERIAL, some beyond [0, 1].
        let colors: Vec<Vec4> = (0..n).map(|i| Vec4::new(rnd() * 1.2 - 0.1, rnd(), rnd(), if i % 4 == 0 { 0.5 } else { rnd() })).collect();
        let (mut compared, mut tracked) = (0, 0);
        for variant in 0..128 {
            for fused in [true, false] {
                let mut setup = LightingSetup::new(&state(variant));
                setup.pow_fused = fused;
                let track = setup.needs_colors();
                // (COLOR_MATERIAL on the back face alone tracks nothing when one-sided.)
                assert!(!track || variant & 64 != 0);
                tracked += usize::from(track);
                for len in 1..=LANES {
                    for start in (0..n - LANES).step_by(LANES + 1) {
                        let (e, nm, c) = (&eye[start..start + len], &normals[start..start + len], &colors[start..start + len]);
                        for position in [true, false] {
                            let (mut want, mut got) = ([VertexColors::default(); LANES], [VertexColors::default(); LANES]);
                            let (p, two) = (position, setup.two_side);
                            macro_rules! both {
                                ($p:literal, $t:literal, $two:literal) => {{
                                    // SAFETY: the CPU has AVX2 and FMA (checked above).
                                    unsafe { light_block::<$p, $t, $two>(&setup, e, nm, c, &mut got) };
                                    crate::lanes::light_block::<LANES, $p, $t, $two>(&setup, e, nm, c, &mut want);
                                }};
                            }
                            match (p, track, two) {
                                (true, true, true) => both!(true, true, true),
                                (true, true, false) => both!(true, true, false),
                                (true, false, true) => both!(true, false, true),
                                (true, false, false) => both!(true, false, false),
                                (false, true, true) => both!(false, true, true),
                                (false, true, false) => both!(false, true, false),
                                (false, false, true) => both!(false, false, true),
                                (false, false, false) => both!(false, false, false),
                            }
                            for j in 0..len {
                                assert_eq!(
                                    bits(&got[j]),
                                    bits(&want[j]),
                                    "variant {variant:06b}, fused {fused}, position {p}, block {start}+{len}, lane {j}: {:?} vs {:?}",
                                    got[j],
                                    want[j]
                                );
                                compared += 1;
                            }
                            // Lanes past the block are not written.
                            assert!(got[len..].iter().all(|c| bits(c) == bits(&VertexColors::default())));
                        }
                    }
                }
            }
        }
        assert!(compared > 200_000 && tracked > 40, "{compared} lanes, {tracked} tracked setups");
    }
}
