//! The batch path: light many vertices with one [`LightingSetup`].

use crate::lanes::{LANES, light_block};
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
    match (setup.needs_position, track, setup.two_side) {
        (false, false, false) => run::<false, false, false>(setup, eye, normals, colors, out),
        (false, false, true) => run::<false, false, true>(setup, eye, normals, colors, out),
        (false, true, false) => run::<false, true, false>(setup, eye, normals, colors, out),
        (false, true, true) => run::<false, true, true>(setup, eye, normals, colors, out),
        (true, false, false) => run::<true, false, false>(setup, eye, normals, colors, out),
        (true, false, true) => run::<true, false, true>(setup, eye, normals, colors, out),
        (true, true, false) => run::<true, true, false>(setup, eye, normals, colors, out),
        (true, true, true) => run::<true, true, true>(setup, eye, normals, colors, out),
    }
    n
}

// Compiled twice: for AVX2 (8 f32 / 4 f64 lanes per instruction, 16 ymm registers) and for the
// baseline (SSE2), chosen at run time. Both do the same IEEE operations (no FMA: Rust never
// fuses a·b + c), so the colours are bit-identical whichever runs.
#[multiversion(targets("x86_64+avx+avx2"))]
fn run<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    if !POSITION && !TRACK {
        return run_distinct_normals::<TWO_SIDE>(setup, normals, out);
    }
    for (block, (n, o)) in normals
        .chunks(LANES)
        .zip(out.chunks_mut(LANES))
        .enumerate()
    {
        let range = block * LANES..block * LANES + n.len();
        let eye = if POSITION { &eye[range.clone()] } else { &[] };
        let colors = if TRACK { &colors[range] } else { &[] };
        light_block::<POSITION, TRACK, TWO_SIDE>(setup, eye, n, colors, o);
    }
}

/// Without positions or tracked colours a vertex's colours depend on its normal alone, so a
/// run of equal normals (flat faces, a constant current normal) is lit once (as Mesa does):
/// the first normal of each run goes into a block, the result fills the run.
fn run_distinct_normals<const TWO_SIDE: bool>(
    setup: &LightingSetup,
    normals: &[Vec3],
    out: &mut [VertexColors],
) {
    let n = normals.len().min(out.len());
    let mut i = 0;
    while i < n {
        let mut starts = [0usize; LANES + 1];
        let mut distinct = [Vec3::Z; LANES];
        let mut k = 0;
        let mut j = i;
        while j < n && k < LANES {
            starts[k] = j;
            distinct[k] = normals[j];
            k += 1;
            j += 1;
            while j < n && normals[j] == normals[j - 1] {
                j += 1;
            }
        }
        starts[k] = j;
        let mut lit = [VertexColors::default(); LANES];
        light_block::<false, false, TWO_SIDE>(setup, &[], &distinct[..k], &[], &mut lit[..k]);
        for r in 0..k {
            out[starts[r]..starts[r + 1]].fill(lit[r]);
        }
        i = j;
    }
}
