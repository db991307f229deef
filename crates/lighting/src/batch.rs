//! The batch path: light many vertices with one [`LightingSetup`].

use crate::lanes::{LANES, WIDE_LANES, light_block};
use crate::setup::LightingSetup;
use multiversion::multiversion;
use glimmer_state::{Vec3, Vec4, VertexColors};

/// Light a batch of vertices (§2.14.1) and clamp (§2.14.6).
///
/// `eye` are eye-space positions (w kept), `normals` eye-space normals (already transformed
/// and normalised by the caller), `colors` the current colours (used only where COLOR_MATERIAL
/// tracks them). Writes front primary/secondary and back primary/secondary colours to `out`
/// (back = front when TWO_SIDE is off). Assumes lighting is enabled.
///
/// Lights `n` vertices and returns `n`: the length of `out` and `normals`, further limited by
/// `eye` only if [`LightingSetup::needs_positions`] and by `colors` only if
/// [`LightingSetup::needs_colors`] (so unused inputs may be empty slices).
pub fn light_vertices(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) -> usize {
    let mut n = out.len().min(normals.len());
    if setup.needs_position {
        n = n.min(eye.len());
    }
    let track = setup.needs_colors();
    if track {
        n = n.min(colors.len());
    }
    let (eye, normals, colors, out) = (
        &eye[..n.min(eye.len())],
        &normals[..n],
        &colors[..n.min(colors.len())],
        &mut out[..n],
    );
    // Specialise the loop on the per-draw flags so the hot loop has no per-vertex mode tests.
    macro_rules! specialised {
        ($f:ident) => {
            match (setup.needs_position, track, setup.two_side) {
                (false, false, false) => $f::<false, false, false>(setup, eye, normals, colors, out),
                (false, false, true) => $f::<false, false, true>(setup, eye, normals, colors, out),
                (false, true, false) => $f::<false, true, false>(setup, eye, normals, colors, out),
                (false, true, true) => $f::<false, true, true>(setup, eye, normals, colors, out),
                (true, false, false) => $f::<true, false, false>(setup, eye, normals, colors, out),
                (true, false, true) => $f::<true, false, true>(setup, eye, normals, colors, out),
                (true, true, false) => $f::<true, true, false>(setup, eye, normals, colors, out),
                (true, true, true) => $f::<true, true, true>(setup, eye, normals, colors, out),
            }
        };
    }
    #[cfg(target_arch = "x86_64")]
    if crate::lanes_avx2::preferred() {
        use crate::lanes_avx2::run as avx2;
        // SAFETY: the CPU has AVX2 and FMA (`preferred` checked).
        unsafe { specialised!(avx2) };
        return n;
    }
    specialised!(run);
    n
}

/// Whether the CPU has what [`run_wide`] is compiled for: AVX-512 F, VL, DQ and BW (and FMA).
#[cfg(target_arch = "x86_64")]
pub(crate) fn avx512_detected() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("fma")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && std::arch::is_x86_feature_detected!("avx512dq")
        && std::arch::is_x86_feature_detected!("avx512bw")
}

// Compiled twice: for AVX2 (8 f32 / 4 f64 lanes per instruction, 16 ymm registers) and for the
// baseline (SSE2), chosen at run time; with AVX-512, [`run_wide`] instead. All do the same IEEE
// operations (Rust never fuses a·b + c; the pow's multiply-adds are fused or not as the
// LightingSetup says, whatever the build), so the colours are bit-identical whichever runs.
// (The AVX2 build with FMA makes the pow's fused multiply-adds instructions, not calls.)
#[multiversion(targets("x86_64+avx+avx2+fma", "x86_64+avx+avx2"))]
fn run<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    #[cfg(target_arch = "x86_64")]
    if avx512_detected() {
        // SAFETY: the CPU has the features `run_wide` is compiled for (just detected).
        return unsafe { run_wide::<POSITION, TRACK, TWO_SIDE>(setup, eye, normals, colors, out) };
    }
    run_blocks::<LANES, POSITION, TRACK, TWO_SIDE>(setup, eye, normals, colors, out);
}

/// [`run`] with AVX-512: blocks of [`WIDE_LANES`] vertices, each lane array in one 512-bit
/// register (of 32). On AVX2, 16-lane blocks took 1.6 % more instructions on spheres_8lights
/// than 8-lane ones (two registers per array, and spills); with AVX-512 they cut the
/// lighting's share of spheres_8lights' samples from 16.6 % to 13–14 % (BENCHMARKS.md).
///
/// # Safety
/// The CPU must have AVX-512 F, VL, DQ and BW (and so AVX2 and FMA).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx,avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
unsafe fn run_wide<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    run_blocks::<WIDE_LANES, POSITION, TRACK, TWO_SIDE>(setup, eye, normals, colors, out);
}

/// The vertices in blocks of `L` (the last one shorter).
#[inline(always)]
fn run_blocks<const L: usize, const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    if !POSITION && !TRACK {
        return run_distinct_normals::<L>(normals, out, #[inline(always)] |n, o| light_block::<L, false, false, TWO_SIDE>(setup, &[], n, &[], o));
    }
    // (The closures always inlined: left to LLVM, the kernel inlined into a closure was
    // compiled without the multiversioned build's features, 2× slower.)
    run_blocks_with::<L, POSITION, TRACK>(eye, normals, colors, out, #[inline(always)] |e, n, c, o| {
        light_block::<L, POSITION, TRACK, TWO_SIDE>(setup, e, n, c, o)
    });
}

/// Blocks of `L` vertices given to `block` with their positions and colours (empty slices
/// where the loop does not read them).
#[inline(always)]
pub(crate) fn run_blocks_with<const L: usize, const POSITION: bool, const TRACK: bool>(
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
    mut block: impl FnMut(&[Vec4], &[Vec3], &[Vec4], &mut [VertexColors]),
) {
    for (index, (n, o)) in normals.chunks(L).zip(out.chunks_mut(L)).enumerate() {
        let range = index * L..index * L + n.len();
        let eye = if POSITION { &eye[range.clone()] } else { &[] };
        let colors = if TRACK { &colors[range] } else { &[] };
        block(eye, n, colors, o);
    }
}

/// Without positions or tracked colours a vertex's colours depend on its normal alone, so a
/// run of equal normals (flat faces, a constant current normal) is lit once (as Mesa does):
/// the first normal of each run goes into a block `block` lights, the result fills the run.
#[inline(always)]
pub(crate) fn run_distinct_normals<const L: usize>(
    normals: &[Vec3],
    out: &mut [VertexColors],
    mut block: impl FnMut(&[Vec3], &mut [VertexColors]),
) {
    let n = normals.len().min(out.len());
    let mut i = 0;
    while i < n {
        // Run r of the block covers starts[r]..starts[r + 1] (the last one ..j).
        let mut starts = [0usize; L];
        let mut distinct = [Vec3::Z; L];
        let mut k = 0;
        let mut j = i;
        while j < n && k < L {
            starts[k] = j;
            distinct[k] = normals[j];
            k += 1;
            j += 1;
            while j < n && normals[j] == normals[j - 1] {
                j += 1;
            }
        }
        let mut lit = [VertexColors::default(); L];
        block(&distinct[..k], &mut lit[..k]);
        for r in 0..k {
            let end = if r + 1 < k { starts[r + 1] } else { j };
            out[starts[r]..end].fill(lit[r]);
        }
        i = j;
    }
}

#[cfg(test)]
mod tests {
    use super::{light_vertices, run_blocks};
    use crate::test_util::{bits, xorshift};
    use crate::lanes::{LANES, WIDE_LANES};
    use crate::setup::LightingSetup;
    use glimmer_state::{ColorControl, LightingState, Vec3, Vec4, VertexColors};

    /// A spheres_8lights-like state: directional, positional, attenuated and spot lights (one
    /// spot with exponent 0), with the model's variants switched by `variant`'s bits: local
    /// viewer, two-sided, COLOR_MATERIAL, separate specular.
    fn state(variant: u32) -> LightingState {
        let mut s = LightingState { enabled: true, ..Default::default() };
        for (i, l) in s.lights.iter_mut().enumerate() {
            let f = i as f32;
            l.enabled = true;
            l.diffuse = Vec4::new(0.1 + 0.1 * f, 0.6 - 0.05 * f, 0.3, 1.0);
            l.specular = Vec4::new(0.5, 0.4 + 0.05 * f, 0.3, 1.0);
            l.ambient = Vec4::new(0.02 * f, 0.01, 0.03, 1.0);
            l.position = if i < 2 { Vec4::new(0.3 - f, 0.5, 1.0, 0.0) } else { Vec4::new(4.0 - f, 3.0 - 0.5 * f, -8.0 + f, 1.0) };
            if (4..7).contains(&i) {
                l.spot_direction = Vec3::new(0.1 * f - 0.5, -0.3, -1.0);
                l.spot_cutoff = 20.0 + 10.0 * f;
                l.spot_exponent = [0.0, 20.0, 5.0][i - 4];
            }
            l.constant_attenuation = if i == 3 { 1.0 } else { 0.5 };
            l.linear_attenuation = 0.02 * f;
            l.quadratic_attenuation = if i % 2 == 0 { 0.01 } else { 0.0 };
        }
        s.front.shininess = 37.5;
        s.back.shininess = 3.0;
        s.back.diffuse = Vec4::new(0.2, 0.7, 0.1, 0.5);
        s.model.local_viewer = variant & 1 != 0;
        s.model.two_side = variant & 2 != 0;
        s.color_material.enabled = variant & 4 != 0;
        if variant & 8 != 0 {
            s.model.color_control = ColorControl::SeparateSpecularColor;
        }
        s
    }

    /// The colours do not depend on the block width or on the instruction set: 8- and 16-lane
    /// blocks in the portable build, and `light_vertices` (the AVX-512 16-lane build where the
    /// CPU has it, else the AVX2 or baseline 8-lane one) give the same bits for 53 vertices
    /// (blocks of 8 and 16 and a short last one; runs of equal normals for the path that
    /// lights each distinct normal once), in every specialisation of the loop.
    #[test]
    fn block_width_does_not_change_a_bit() {
        let mut rnd = xorshift(0x2545_f491);
        let n = 53;
        let eye: Vec<Vec4> = (0..n).map(|_| Vec4::new(rnd() * 4.0 - 2.0, rnd() * 4.0 - 2.0, -6.0 - rnd() * 8.0, 1.0)).collect();
        let normals: Vec<Vec3> = (0..n)
            .map(|i| if i % 5 == 1 { Vec3::new(0.0, 0.6, 0.8) } else { Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd()).normalize() })
            .collect();
        let colors: Vec<Vec4> = (0..n).map(|_| Vec4::new(rnd(), rnd(), rnd(), rnd())).collect();
        for variant in 0..16 {
            for positional in [true, false] {
                let mut s = state(variant);
                if !positional {
                    // Directional lights only: without local viewer or COLOR_MATERIAL the
                    // colours depend on the normal alone (the distinct-normals path).
                    for l in &mut s.lights {
                        l.position.w = 0.0;
                    }
                }
                let setup = LightingSetup::new(&s);
                let (pos, track, two) = (setup.needs_position, setup.needs_colors(), setup.two_side);
                let mut narrow = vec![VertexColors::default(); n];
                let mut wide = narrow.clone();
                let mut dispatched = narrow.clone();
                macro_rules! blocks {
                    ($l:expr, $out:expr) => {
                        match (pos, track, two) {
                            (false, false, false) => run_blocks::<{ $l }, false, false, false>(&setup, &eye, &normals, &colors, $out),
                            (false, false, true) => run_blocks::<{ $l }, false, false, true>(&setup, &eye, &normals, &colors, $out),
                            (false, true, false) => run_blocks::<{ $l }, false, true, false>(&setup, &eye, &normals, &colors, $out),
                            (false, true, true) => run_blocks::<{ $l }, false, true, true>(&setup, &eye, &normals, &colors, $out),
                            (true, false, false) => run_blocks::<{ $l }, true, false, false>(&setup, &eye, &normals, &colors, $out),
                            (true, false, true) => run_blocks::<{ $l }, true, false, true>(&setup, &eye, &normals, &colors, $out),
                            (true, true, false) => run_blocks::<{ $l }, true, true, false>(&setup, &eye, &normals, &colors, $out),
                            (true, true, true) => run_blocks::<{ $l }, true, true, true>(&setup, &eye, &normals, &colors, $out),
                        }
                    };
                }
                blocks!(LANES, &mut narrow);
                blocks!(WIDE_LANES, &mut wide);
                assert_eq!(light_vertices(&setup, &eye, &normals, &colors, &mut dispatched), n);
                for i in 0..n {
                    let what = format!("variant {variant:04b}, positional {positional}, vertex {i}");
                    assert_eq!(bits(&narrow[i]), bits(&wide[i]), "{what}: 8 vs 16 lanes");
                    assert_eq!(bits(&narrow[i]), bits(&dispatched[i]), "{what}: portable vs dispatched");
                }
                // Not a vacuous comparison: the lights light something.
                assert!(narrow.iter().any(|c| c.front_primary.x > 0.05 && c.front_primary.x < 1.0), "variant {variant}: nothing lit");
            }
        }
    }

    /// Eye positions with w ∉ {0, 1} are lit as the points V/w (§2.14.1), scattered among
    /// ordinary ones in blocks of both widths: the same bits as the batch of the divided
    /// positions with w = 1 (and not those of V.xyz taken as is: the test is not vacuous).
    #[test]
    fn homogeneous_positions_are_lit_as_points() {
        let s = state(1);
        let setup = LightingSetup::new(&s);
        assert!(setup.needs_position);
        let n = 37;
        let ws = [1.0, 2.0, 1.0, 0.5, 0.0, 1.0, -1.5, 1.0, 1.0, 4.0];
        let eye: Vec<Vec4> = (0..n)
            .map(|i| {
                let f = i as f32;
                let w = ws[i % ws.len()];
                let p = Vec3::new(0.1 * f - 2.0, 1.0 - 0.05 * f, -6.0 - 0.1 * f);
                // w = 0 (undefined) is taken as the point V.xyz.
                if w == 0.0 { p.extend(0.0) } else { (p * w).extend(w) }
            })
            .collect();
        let points: Vec<Vec4> = eye.iter().map(|e| if e.w == 0.0 { e.truncate().extend(1.0) } else { (e.truncate() / e.w).extend(1.0) }).collect();
        let taken_as_is: Vec<Vec4> = eye.iter().map(|e| e.truncate().extend(1.0)).collect();
        let normals: Vec<Vec3> = (0..n).map(|i| Vec3::new(0.3 - 0.02 * i as f32, 0.5, 0.8).normalize()).collect();
        let colors = vec![Vec4::ONE; n];
        let light = |eye: &[Vec4], l: usize| {
            let mut out = vec![VertexColors::default(); n];
            match l {
                LANES => run_blocks::<LANES, true, false, false>(&setup, eye, &normals, &colors, &mut out),
                _ => run_blocks::<WIDE_LANES, true, false, false>(&setup, eye, &normals, &colors, &mut out),
            }
            out
        };
        for l in [LANES, WIDE_LANES] {
            let (got, want, wrong) = (light(&eye, l), light(&points, l), light(&taken_as_is, l));
            for i in 0..n {
                assert_eq!(bits(&got[i]), bits(&want[i]), "{l} lanes, vertex {i} (w = {})", eye[i].w);
            }
            assert!((0..n).any(|i| bits(&got[i]) != bits(&wrong[i])), "{l} lanes: w made no difference");
        }
    }
}
