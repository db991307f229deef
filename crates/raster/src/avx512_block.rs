//! Small boxes on x86-64 with AVX-512: coverage and fragments of 4×4 blocks, 16 pixels per
//! step, in one function.
//!
//! Where the CPU has AVX-512 (F, VL, DQ, BW), the boxes of up to 16 pixels across that the
//! AVX2 kernel ([`crate::small_block`]) covers in 4×2 blocks — small triangles from their
//! outline, pieces of larger triangles and lines from their 64-bit planes — are drawn here in
//! blocks of 4 columns by 4 rows from the box's first column and row (not from the aligned
//! quad the AVX2 kernel starts at): lane l is column l mod 4 of row l / 4. On
//! spheres_8lights' triangles (boxes of about 5×5 pixels) that is 1.78 blocks with pixels
//! per kernel call instead of 2.34, and 2.59 blocks tested instead of 5.2 (3.1 with blocks
//! from the aligned quad; counted on its frames). The fragments are shaded in the block loop
//! itself (its state fits the 32 vector registers), lane masks carry coverage and the depth
//! test, and masked stores write the pixels: where the colour mask lets every channel
//! through, the stored colours are not read.
//!
//! Pairs of small triangles (the scene pairs each with the next one drawn with the same
//! state when their boxes together are at most 16 pixels wide: the two halves of a strip's
//! quad) are drawn in one pass over their joint box, [`draw_pair_blocks`]: each block's
//! lanes are shaded once for both triangles, each lane with its own triangle's planes, where
//! drawn one by one most blocks were shaded twice, half of their lanes each time.
//!
//! The fragments are those of [`crate::avx512_fragment`] (identical to every other
//! kernel's). What it does not handle (what the fragment stage declines, a block reaching past
//! the framebuffer's right edge) it declines, and the caller takes the AVX2 kernel.

use core::arch::x86_64::*;

use crate::avx512_fragment::{OnePrimitive, TwoPrimitives, WideDepth, WideShader, shade_lanes};
use crate::fixed::Rect;
use crate::small_block::EdgeLanes;
use crate::span::{BandTarget, PrimShader};

/// Column (within the block) and row of each lane.
const LANE_COL: [i32; 16] = [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3];
const LANE_ROW: [i32; 16] = [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3];

/// The `DEPTH` parameter of [`blocks`]: the depth stage as the shader says (tested per
/// block), or known to be [`WideDepth::LESS`] / [`WideDepth::LEQUAL`] (compiled on their own).
const DEPTH_ANY: u8 = 0;
const DEPTH_LESS: u8 = 1;
const DEPTH_LEQUAL: u8 = 2;

/// Shade the covered blocks of `r` (at most [`crate::small_block::BLOCK_WIDTH`] wide; its
/// first `N` edges `edges`, as for the AVX2 kernel), or return false, drawing nothing, for
/// what the kernel does not handle (see the module's documentation).
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
pub(crate) fn draw_blocks<const N: usize>(t: &mut BandTarget, r: Rect, edges: &EdgeLanes, s: &PrimShader) -> bool {
    let Some(w) = WideShader::new(s) else { return false };
    // Blocks start at the box's first column (see `blocks`): the last one must end within
    // the framebuffer's width.
    if (r.x0 + 4 * blocks_across(r)) as usize > t.width {
        return false;
    }
    match w.depth {
        Some(WideDepth::LESS) => blocks::<N, DEPTH_LESS, false>(t, r, [edges, edges], [&w, &w]),
        Some(WideDepth::LEQUAL) => blocks::<N, DEPTH_LEQUAL, false>(t, r, [edges, edges], [&w, &w]),
        _ => blocks::<N, DEPTH_ANY, false>(t, r, [edges, edges], [&w, &w]),
    }
    true
}

/// [`draw_blocks`] for a pair of triangles drawn one after the other with one fragment
/// state (see [`crate::Scene`]'s pairing): `r` holds both (the tile ∩ both boxes' union ∩ the
/// state's clip), `edges[i]` and `s[i]` are triangle i's. A block where the two cover
/// different pixels (the usual case, two halves of a quad) is shaded once, each lane with
/// its triangle's planes; one where they overlap, the first's lanes and then the second's.
/// False, drawing nothing, for what [`draw_blocks`] declines or triangles that do not shade
/// alike.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
pub(crate) fn draw_pair_blocks(t: &mut BandTarget, r: Rect, edges: [&EdgeLanes; 2], s: [&PrimShader; 2]) -> bool {
    let (Some(first), Some(second)) = (WideShader::new(s[0]), WideShader::new(s[1])) else { return false };
    // (The width test and the depth dispatch are `draw_blocks`'; one helper for both took
    // spheres_8lights to 2× the time: LLVM then inlined the block loops into it and left the
    // colour stage's per-channel closures out of line.)
    if !first.shades_like(&second) || (r.x0 + 4 * blocks_across(r)) as usize > t.width {
        return false;
    }
    match first.depth {
        Some(WideDepth::LESS) => blocks::<3, DEPTH_LESS, true>(t, r, edges, [&first, &second]),
        Some(WideDepth::LEQUAL) => blocks::<3, DEPTH_LEQUAL, true>(t, r, edges, [&first, &second]),
        _ => blocks::<3, DEPTH_ANY, true>(t, r, edges, [&first, &second]),
    }
    true
}

/// The 4-column blocks across box `r`, from its first column.
#[inline]
fn blocks_across(r: Rect) -> i32 {
    ((r.x1 - r.x0) >> 2) + 1
}

/// Lane `e` of `v` in all 16 lanes.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn lane_of(v: __m128i, e: usize) -> __m512i {
    _mm512_permutexvar_epi32(_mm512_set1_epi32(e as i32), _mm512_castsi128_si512(v))
}

/// Load 4 pixels (4-byte values) from each of the 4 rows `p`, row k in lanes 4k..4k + 4.
///
/// # Safety
/// Each pointer addresses 16 readable bytes.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
unsafe fn load_rows(p: [*const i32; 4]) -> __m512i {
    // SAFETY: the caller's promise; unaligned loads.
    unsafe {
        let v = _mm512_castsi128_si512(_mm_loadu_si128(p[0].cast()));
        let v = _mm512_inserti32x4::<1>(v, _mm_loadu_si128(p[1].cast()));
        let v = _mm512_inserti32x4::<2>(v, _mm_loadu_si128(p[2].cast()));
        _mm512_inserti32x4::<3>(v, _mm_loadu_si128(p[3].cast()))
    }
}

/// Store the lanes `k` of `v` into the 4 rows `p` (as [`load_rows`] reads them); nothing else
/// is written.
///
/// Row k is stored by a 16-lane store masked to its lanes 4k..4k + 4, from 4k values before
/// its pointer, so that those lanes land on it: no lane is moved, and the mask of each row
/// is one `and` (4-lane stores of the extracted rows took their masks' shifts, which LLVM
/// routed through vector registers).
///
/// # Safety
/// Each pointer of a row with lanes in `k` addresses 16 writable bytes of 4-byte values for
/// which every bit pattern is valid (u32 depths, [u8; 4] colours).
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
unsafe fn store_rows(p: [*mut i32; 4], v: __m512i, k: __mmask16) {
    for (row, p) in p.into_iter().enumerate() {
        // SAFETY: a masked store writes only its lanes (and faults on no other), here the
        // 16 bytes at `p` (the caller's promise); the pointer is formed with wrapping
        // arithmetic, as it may lie before the allocation.
        unsafe { _mm512_mask_storeu_epi32(p.wrapping_sub(4 * row), k & (0xf << (4 * row)), v) };
    }
}

/// The block loop of the `N` edges `edges[0]` (and with `PAIR`, of the second triangle's
/// `edges[1]`), compiled per depth variant (`DEPTH`): every 4×4 block from the box's first
/// column and first row, its covered lanes shaded (`w[i]`: triangle i's shader; without
/// `PAIR` both entries are the one triangle's).
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn blocks<const N: usize, const DEPTH: u8, const PAIR: bool>(t: &mut BandTarget, r: Rect, edges: [&EdgeLanes; 2], w: [&WideShader; 2]) {
    let depth = match DEPTH {
        DEPTH_LESS => Some(WideDepth::LESS),
        DEPTH_LEQUAL => Some(WideDepth::LEQUAL),
        _ => w[0].depth,
    };
    // Blocks of 4 columns from the box's first column, not from the aligned quad holding it
    // (the edges' origin): a box up to 4 pixels wide is one block across, where aligned
    // quads took 1.5 on average for 3 pixels and 1.75 for 4 (spheres_8lights 0.96× the
    // time). Unaligned loads cost nothing more here: the rows are loaded and stored 16 bytes
    // at a time either way.
    let shift = r.x0 & 3;
    let quads = blocks_across(r);
    // SAFETY: 16 readable i32 each.
    let (col, row) = unsafe { (_mm512_loadu_epi32(LANE_COL.as_ptr()), _mm512_loadu_epi32(LANE_ROW.as_ptr())) };
    // Edge e at lane (i, j) of the block at column x, row y: inside where, for every edge,
    // d = dcdx·i − dcdy·j − row_e(y, x) < 0 (`small_block`'s form); d is stepped by 4·dcdx
    // per block to the right and by −4·dcdy per block down (i32 wrapping arithmetic).
    // (Index [i][e]: triangle i's edge e; only i = 0 without `PAIR`.)
    let mut d_row = [[_mm512_setzero_si512(); N]; 2];
    let mut step_x = [[_mm512_setzero_si512(); N]; 2];
    let mut step_y = [[_mm512_setzero_si512(); N]; 2];
    for i in 0..1 + PAIR as usize {
        for e in 0..N {
            let (dcdx, dcdy) = (lane_of(edges[i].dcdx, e), lane_of(edges[i].dcdy, e));
            let off = _mm512_sub_epi32(_mm512_mullo_epi32(dcdx, col), _mm512_mullo_epi32(dcdy, row));
            // At `shift` columns right of the aligned origin, d grows by shift·dcdx.
            let at = _mm512_sub_epi32(lane_of(edges[i].at_origin, e), _mm512_mullo_epi32(dcdx, _mm512_set1_epi32(shift)));
            d_row[i][e] = _mm512_sub_epi32(off, at);
            step_x[i][e] = _mm512_slli_epi32::<2>(dcdx);
            step_y[i][e] = _mm512_slli_epi32::<2>(dcdy);
        }
    }
    let (colf, rowf) = (_mm512_cvtepi32_ps(col), _mm512_cvtepi32_ps(row));
    // The box's columns in the last block across, as lane bits of one row.
    let last = 0xfu32 >> (3 - ((r.x1 - r.x0) & 3));
    let width = t.width;
    let mut y = r.y0;
    while y <= r.y1 {
        // Rows y..y + 4 inside the box; the others' lanes are off, and their row pointers
        // repeat row y's (read, never written).
        let rows = (r.y1 - y + 1).min(4) as usize;
        let rows_bits = (0xffffu32 >> (16 - 4 * rows)) as u16;
        let i_row = t.index(r.x0, y);
        // Offsets of the block's rows from row y's (the next rasterizer row is the previous
        // stored one).
        let back_of = |k: usize| if k < rows { k * width } else { 0 };
        let back = [back_of(0), back_of(1), back_of(2), back_of(3)];
        let ys = _mm512_add_ps(_mm512_set1_ps(y as f32), rowf);
        let mut d = d_row;
        for q in 0..quads {
            let mut inside = [0; 2];
            for i in 0..1 + PAIR as usize {
                let mut neg = _mm512_set1_epi32(-1);
                for e in 0..N {
                    neg = _mm512_and_si512(neg, d[i][e]);
                    d[i][e] = _mm512_add_epi32(d[i][e], step_x[i][e]);
                }
                inside[i] = _mm512_movepi32_mask(neg);
            }
            let cols = if q == quads - 1 { last } else { 0xf };
            let in_box = rows_bits & (cols * 0x1111) as u16;
            let (first, second) = (inside[0] & in_box, inside[1] & in_box);
            let live = if PAIR { first | second } else { first };
            if live == 0 {
                continue;
            }
            let x = r.x0 + 4 * q;
            let i = i_row + 4 * q as usize;
            let xs = _mm512_add_ps(_mm512_set1_ps(x as f32), colf);
            // Row k of the block at i − back[k] of either slice.
            // (Arrays written out, not `map`ped: LLVM has left such closures out of line, calls
            // in every block.)
            let rows_of = |base: *mut i32| {
                [base.wrapping_add(i - back[0]), base.wrapping_add(i - back[1]), base.wrapping_add(i - back[2]), base.wrapping_add(i - back[3])]
            };
            // SAFETY: rows y..y + rows of the box are in the band, row k at i − k·width (the
            // others repeat row y), and the block ends within the framebuffer's width
            // (`draw_blocks` checked): 16 bytes from each row's pointer are inside the depth
            // and colour slices; only the lanes of a store's mask are written.
            unsafe {
                let load = |base: *mut i32, _| {
                    let [r0, r1, r2, r3] = rows_of(base);
                    load_rows([r0.cast_const(), r1.cast_const(), r2.cast_const(), r3.cast_const()])
                };
                let store = |base: *mut i32, v, k| store_rows(rows_of(base), v, k);
                if !PAIR {
                    shade_lanes(t, w[0], &OnePrimitive(w[0].s.ip), depth, xs, ys, live, load, store);
                } else if first & second == 0 {
                    // Each pixel is one triangle's (or neither's): shaded at once, each lane with
                    // its own triangle's planes.
                    let lanes = TwoPrimitives {
                        first: w[0].s.ip,
                        second: w[1].s.ip,
                        constants: (w[0].constant_color(), w[1].constant_color()),
                        second_lanes: second,
                    };
                    shade_lanes(t, w[0], &lanes, depth, xs, ys, live, load, store);
                } else {
                    // Both cover some pixel: the first triangle, then the second over it.
                    shade_lanes(t, w[0], &OnePrimitive(w[0].s.ip), depth, xs, ys, first, load, store);
                    shade_lanes(t, w[1], &OnePrimitive(w[1].s.ip), depth, xs, ys, second, load, store);
                }
            }
        }
        for i in 0..1 + PAIR as usize {
            for e in 0..N {
                d_row[i][e] = _mm512_sub_epi32(d_row[i][e], step_y[i][e]);
            }
        }
        y += 4;
    }
}
