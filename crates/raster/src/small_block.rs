//! Coverage of small boxes (at most [`BLOCK_WIDTH`] pixels wide) on x86-64 with AVX2 and FMA,
//! in blocks of 4×2 pixels.
//!
//! The portable small-box path ([`crate::span`]'s `draw_small`) covers one row at a time and
//! shades 4 pixels per step; written as plain loops over arrays, LLVM keeps part of its
//! coverage in scalar registers and spills the rest. This kernel does the same arithmetic
//! with explicit 256-bit vectors, 8 pixels per step: an aligned quad of 4 columns on two
//! rows (lanes 0–3 on row y, 4–7 on row y + 1), shaded by [`crate::avx2_fragment`]. Both
//! draw identical pixels (tested in span.rs against the span walk).
//!
//! What it does not handle (the fragment stage's declines, a quad reaching past the
//! framebuffer's right edge) it declines, and the caller takes the portable path.

use core::arch::x86_64::*;

use crate::avx2_fragment::{LaneShader, shade_block};
use crate::fixed::{Plane, Rect};
use crate::span::{BandTarget, PrimShader};

/// Widest box (in pixels) the kernel draws.
pub(crate) const BLOCK_WIDTH: i32 = 16;

/// Column (within the quad) and row (within the pair) of each lane.
const LANE_COL: [i32; 8] = [0, 1, 2, 3, 0, 1, 2, 3];
const LANE_ROW: [i32; 8] = [0, 0, 0, 0, 1, 1, 1, 1];

/// Draw the pixels of `r` (at most [`BLOCK_WIDTH`] wide; every edge value within i32, as
/// `small_fits_i32` checks) covered by `planes`, or return false, drawing nothing, for what
/// this kernel does not handle.
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[target_feature(enable = "avx2,fma")]
pub(crate) unsafe fn draw_small_blocks<const N: usize>(t: &mut BandTarget, r: Rect, planes: &[Plane; N], s: &PrimShader) -> bool {
    let xq = r.x0 & !3;
    let quads = ((r.x1 - xq) >> 2) + 1;
    if (xq + 4 * quads) as usize > t.width {
        return false;
    }
    let Some(shader) = LaneShader::new(s) else { return false };
    match shader.variant() {
        (false, false) => blocks::<N, false, false>(t, r, planes, &shader),
        (true, false) => blocks::<N, true, false>(t, r, planes, &shader),
        (false, true) => blocks::<N, false, true>(t, r, planes, &shader),
        (true, true) => blocks::<N, true, true>(t, r, planes, &shader),
    }
    true
}

/// The block loop of [`draw_small_blocks`], compiled per fragment-stage variant.
#[target_feature(enable = "avx2,fma")]
fn blocks<const N: usize, const BLEND: bool, const SECONDARY: bool>(t: &mut BandTarget, r: Rect, planes: &[Plane; N], shader: &LaneShader) {
    let xq = r.x0 & !3;
    let quads = ((r.x1 - xq) >> 2) + 1;
    // Edge e of lane (i, j) of the block at column x, row y: E = row_e(y) + dcdy·j − dcdx·i
    // with row_e(y) = c + dcdy·y − dcdx·x; inside where E > 0, i.e. where
    // off − row < 0 with off = dcdx·i − dcdy·j (the sign test of draw_small).
    let [c0, c1, c2, c3, c4, c5, c6, c7] = LANE_COL;
    let col = _mm256_setr_epi32(c0, c1, c2, c3, c4, c5, c6, c7);
    let [r0, r1, r2, r3, r4, r5, r6, r7] = LANE_ROW;
    let row = _mm256_setr_epi32(r0, r1, r2, r3, r4, r5, r6, r7);
    let mut off = [_mm256_setzero_si256(); N];
    let mut row_at = [0i32; N];
    let mut step_x = [0i32; N];
    let mut step_y = [0i32; N];
    for e in 0..N {
        let p = &planes[e];
        let (dcdx, dcdy) = (p.dcdx as i32, p.dcdy as i32);
        off[e] = _mm256_sub_epi32(_mm256_mullo_epi32(_mm256_set1_epi32(dcdx), col), _mm256_mullo_epi32(_mm256_set1_epi32(dcdy), row));
        row_at[e] = (p.at_row(r.y0) - p.dcdx * xq as i64) as i32;
        step_x[e] = dcdx.wrapping_mul(4);
        step_y[e] = dcdy.wrapping_mul(2);
    }
    // Lanes inside the box: bit i + 4j for column i of row j; all of them but in the first
    // and the last quad.
    let first = (0xfu32 << (r.x0 - xq)) & 0xf;
    let last = 0xfu32 >> (3 - ((r.x1 - xq) & 3));
    let cols = |q: i32| {
        let m = (if q == 0 { first } else { 0xf }) & (if q == quads - 1 { last } else { 0xf });
        m | m << 4
    };
    let mut y = r.y0;
    while y <= r.y1 {
        let two_rows = y < r.y1;
        let rows_mask = if two_rows { 0xff } else { 0x0f };
        let mut base = row_at;
        for q in 0..quads {
            let mut neg = _mm256_set1_epi32(-1);
            for e in 0..N {
                neg = _mm256_and_si256(neg, _mm256_sub_epi32(off[e], _mm256_set1_epi32(base[e])));
                base[e] = base[e].wrapping_sub(step_x[e]);
            }
            let bits = _mm256_movemask_ps(_mm256_castsi256_ps(neg)) as u32 & cols(q) & rows_mask;
            if bits != 0 {
                shade_block::<BLEND, SECONDARY>(t, shader, xq + 4 * q, y, bits, two_rows);
            }
        }
        for e in 0..N {
            row_at[e] = row_at[e].wrapping_add(step_y[e]);
        }
        y += 2;
    }
}

