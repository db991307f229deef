//! Coverage of small boxes (at most [`BLOCK_WIDTH`] pixels wide) on x86-64 with AVX2 and FMA,
//! in blocks of 4×2 pixels.
//!
//! The portable small-box path ([`crate::span`]'s `draw_small`) covers one row at a time and
//! shades 4 pixels per step; written as plain loops over arrays, LLVM keeps part of its
//! coverage in scalar registers and spills the rest. This kernel does the same arithmetic
//! with explicit 256-bit vectors, 8 pixels per step: 4 columns on two rows (lanes 0–3 on row
//! y, 4–7 on row y + 1), in blocks from the box's first column and row, shaded by
//! [`crate::avx2_fragment`]. Both draw identical pixels (tested in span.rs against the span
//! walk).
//!
//! What it does not handle (the fragment stage's declines, a quad reaching past the
//! framebuffer's right edge) it declines, and the caller takes the portable path.

use core::arch::x86_64::*;

use crate::avx2_fragment::{DEPTH_ANY, DEPTH_LEQUAL, DEPTH_LESS, LaneShader, shade_block};
use crate::fixed::{BOTTOM_EDGE_RULE, FIXED_ORDER, Plane, Rect};
use crate::span::{BandTarget, PrimShader};

/// Widest box (in pixels) the kernel draws.
pub(crate) const BLOCK_WIDTH: i32 = 16;

/// Column (within the quad) and row (within the pair) of each lane.
const LANE_COL: [i32; 8] = [0, 1, 2, 3, 0, 1, 2, 3];
const LANE_ROW: [i32; 8] = [0, 0, 0, 0, 1, 1, 1, 1];

/// The first `N` (at most 4) edges `planes` in i32 at the start of box `r`'s first aligned
/// quad and first row (exact where `small_fits_i32` says they fit).
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn plane_edges<const N: usize>(r: Rect, planes: &[Plane; N]) -> EdgeLanes {
    const { assert!(N <= 4) };
    let xq = r.x0 & !3;
    let (mut at_origin, mut dcdx, mut dcdy) = ([0i32; 4], [0i32; 4], [0i32; 4]);
    for e in 0..N {
        let p = &planes[e];
        at_origin[e] = (p.at_row(r.y0) - p.dcdx * xq as i64) as i32;
        (dcdx[e], dcdy[e]) = (p.dcdx as i32, p.dcdy as i32);
    }
    // SAFETY: each array is 16 readable bytes; unaligned loads.
    unsafe {
        EdgeLanes {
            at_origin: _mm_loadu_si128(at_origin.as_ptr().cast()),
            dcdx: _mm_loadu_si128(dcdx.as_ptr().cast()),
            dcdy: _mm_loadu_si128(dcdy.as_ptr().cast()),
        }
    }
}

/// Most pixels a triangle whose edges [`small_triangle_edges`] gives spans, in x and in y:
/// every edge value it needs is then far within i32 (the products below stay under 2^28).
const SMALL_TRIANGLE_EXTENT: i32 = 32;

/// The edge values of the triangle with fixed-point outline `xy` (positively wound, as set
/// up) in i32, at the start of box `r`'s first aligned quad and first row: None for a
/// triangle spanning more than [`SMALL_TRIANGLE_EXTENT`] pixels or a box wider than
/// [`BLOCK_WIDTH`].
///
/// The values are the 64-bit planes' exactly: for the edge from vertex (x₀, y₀) to (x₁, y₁),
/// `Plane::edge` gives E(x, y) = c + dcdy·y − dcdx·x with dcdx = (y₀ − y₁)·256,
/// dcdy = (x₀ − x₁)·256 and c = (y₀ − y₁)·x₀ − (x₀ − x₁)·y₀ + bias, so at the box origin
/// (X, Y) E = (y₀ − y₁)·(x₀ − 256·X) − (x₀ − x₁)·(y₀ − 256·Y) + bias. Within the extent,
/// |y₀ − y₁|, |x₀ − x₁| ≤ 2^13 and the origin lies within 4 pixels of the triangle's box, so
/// each product is below 2^27.
///
/// The three edges are computed at once, one per lane of 128-bit vectors (lane 3 repeats
/// vertex 2 and is unused).
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn small_triangle_edges(r: Rect, xy: &[[i32; 2]; 3]) -> Option<EdgeLanes> {
    const LIMIT: i32 = SMALL_TRIANGLE_EXTENT << FIXED_ORDER;
    if r.x1 - r.x0 >= BLOCK_WIDTH {
        return None;
    }
    // SAFETY: `xy` is 24 readable bytes: 16 from its start, 8 from its third vertex.
    let (v01, v22) = unsafe { (_mm_loadu_si128(xy.as_ptr().cast()), _mm_loadl_epi64(xy[2].as_ptr().cast())) };
    // v01 = (x₀, y₀, x₁, y₁), v22 = (x₂, y₂, x₂, y₂).
    let v22 = _mm_unpacklo_epi64(v22, v22);
    // Lanes 0, 1 of the max (min) of every vertex: the box's (max x, max y) and (min x, min y).
    let hi = _mm_max_epi32(v01, v22);
    let lo = _mm_min_epi32(v01, v22);
    let extent = _mm_sub_epi32(_mm_max_epi32(hi, _mm_shuffle_epi32::<0b01_00_11_10>(hi)), _mm_min_epi32(lo, _mm_shuffle_epi32::<0b01_00_11_10>(lo)));
    if _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(extent, _mm_set1_epi32(LIMIT)))) & 0b11 != 0 {
        return None;
    }
    // x = (x₀, x₁, x₂, x₂) and y likewise; xn, yn: the next vertex's (x₁, x₂, x₀, x₀).
    let x = _mm_castps_si128(_mm_shuffle_ps::<0b10_10_10_00>(_mm_castsi128_ps(v01), _mm_castsi128_ps(v22)));
    let y = _mm_castps_si128(_mm_shuffle_ps::<0b11_11_11_01>(_mm_castsi128_ps(v01), _mm_castsi128_ps(v22)));
    let xn = _mm_shuffle_epi32::<0b00_00_10_01>(x);
    let yn = _mm_shuffle_epi32::<0b00_00_10_01>(y);
    let (dx, dy) = (_mm_sub_epi32(y, yn), _mm_sub_epi32(x, xn));
    // Plane::edge's fill-convention bias: 1 where dx < 0, or dx = 0 and dy < 0 (> 0 without
    // the bottom-edge rule); the mask is −1 there, subtracted below.
    let zero = _mm_setzero_si128();
    let dy_side = if BOTTOM_EDGE_RULE { _mm_cmpgt_epi32(zero, dy) } else { _mm_cmpgt_epi32(dy, zero) };
    let bias = _mm_or_si128(_mm_cmpgt_epi32(zero, dx), _mm_and_si128(_mm_cmpeq_epi32(dx, zero), dy_side));
    let (ox, oy) = (_mm_set1_epi32((r.x0 & !3) << FIXED_ORDER), _mm_set1_epi32(r.y0 << FIXED_ORDER));
    let at = _mm_sub_epi32(_mm_mullo_epi32(dx, _mm_sub_epi32(x, ox)), _mm_mullo_epi32(dy, _mm_sub_epi32(y, oy)));
    Some(EdgeLanes {
        at_origin: _mm_sub_epi32(at, bias),
        dcdx: _mm_slli_epi32::<{ FIXED_ORDER as i32 }>(dx),
        dcdy: _mm_slli_epi32::<{ FIXED_ORDER as i32 }>(dy),
    })
}

/// Up to 4 edge functions in i32 for the block loop, one per lane: their values at the start
/// of the box's first aligned quad and first row, and their changes per pixel in x (−dcdx)
/// and in y (+dcdy).
#[derive(Clone, Copy)]
pub(crate) struct EdgeLanes {
    pub(crate) at_origin: __m128i,
    pub(crate) dcdx: __m128i,
    pub(crate) dcdy: __m128i,
}

/// The 4-column blocks across box `r`, from its first column.
#[inline(always)]
fn quads_across(r: Rect) -> i32 {
    ((r.x1 - r.x0) >> 2) + 1
}

/// Whether the blocks of box `r` end within the framebuffer's width (the block kernel loads
/// whole blocks; boxes whose last block reaches past it are declined).
#[inline(always)]
pub(crate) fn quads_fit(t: &BandTarget, r: Rect) -> bool {
    (r.x0 + 4 * quads_across(r)) as usize <= t.width
}

/// Shade the covered blocks of `r` (at most [`BLOCK_WIDTH`] wide; its first `N` edges
/// `edges`, from [`small_triangle_edges`] or [`plane_edges`]), or return false, drawing
/// nothing, for what the kernel does not handle.
#[target_feature(enable = "avx2,fma")]
pub(crate) fn draw_blocks<const N: usize>(t: &mut BandTarget, r: Rect, edges: &EdgeLanes, s: &PrimShader) -> bool {
    if !quads_fit(t, r) {
        return false;
    }
    let Some(shader) = LaneShader::new(s) else { return false };
    // The common depth tests compiled on their own for the common (opaque) colour stage.
    match (shader.variant(), shader.depth_variant()) {
        ((false, false), DEPTH_LESS) => blocks::<N, false, false, DEPTH_LESS>(t, r, edges, &shader),
        ((false, false), DEPTH_LEQUAL) => blocks::<N, false, false, DEPTH_LEQUAL>(t, r, edges, &shader),
        ((false, false), _) => blocks::<N, false, false, DEPTH_ANY>(t, r, edges, &shader),
        ((true, false), _) => blocks::<N, true, false, DEPTH_ANY>(t, r, edges, &shader),
        ((false, true), _) => blocks::<N, false, true, DEPTH_ANY>(t, r, edges, &shader),
        ((true, true), _) => blocks::<N, true, true, DEPTH_ANY>(t, r, edges, &shader),
    }
    true
}

/// Lane `e` of `v` in all 8 lanes.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn lane_of(v: __m128i, e: usize) -> __m256i {
    _mm256_permutevar8x32_epi32(_mm256_castsi128_si256(v), _mm256_set1_epi32(e as i32))
}

/// The block loop of [`draw_blocks`], compiled per fragment-stage variant.
#[target_feature(enable = "avx2,fma")]
fn blocks<const N: usize, const BLEND: bool, const SECONDARY: bool, const DEPTH: u8>(t: &mut BandTarget, r: Rect, edges: &EdgeLanes, shader: &LaneShader) {
    // Blocks of 4 columns from the box's first column, not from the aligned quad holding it
    // (the edges' origin, `shift` columns left of it): a box up to 4 pixels wide is one
    // block across, where aligned quads took 1.5 on average for 3 pixels and 1.75 for 4
    // (as the AVX-512 kernel's blocks). The rows are loaded and stored 16 bytes at a time,
    // unaligned, either way.
    let shift = r.x0 & 3;
    let quads = quads_across(r);
    // Edge e of lane (i, j) of the block at column x, row y: E = row_e(y) + dcdy·j − dcdx·i
    // with row_e(y) = c + dcdy·y − dcdx·x; inside where E > 0, i.e. where
    // d = off − row_e < 0 with off = dcdx·i − dcdy·j (the sign test of draw_small). d is kept
    // per lane and stepped: +4·dcdx per quad to the right, −2·dcdy per row pair down (i32
    // wrapping arithmetic, as the scalar form's).
    let [c0, c1, c2, c3, c4, c5, c6, c7] = LANE_COL;
    let col = _mm256_setr_epi32(c0, c1, c2, c3, c4, c5, c6, c7);
    // Row 1's lanes all ones: dcdy·j is dcdy & row.
    // (Negated lane by lane, not with `map`: a closure call LLVM has left out of line, eight
    // calls a primitive.)
    let [r0, r1, r2, r3, r4, r5, r6, r7] = LANE_ROW;
    let row = _mm256_setr_epi32(-r0, -r1, -r2, -r3, -r4, -r5, -r6, -r7);
    let mut d_row = [_mm256_setzero_si256(); N];
    let mut step_x = [_mm256_setzero_si256(); N];
    let mut step_y = [_mm256_setzero_si256(); N];
    for e in 0..N {
        let (dcdx, dcdy) = (lane_of(edges.dcdx, e), lane_of(edges.dcdy, e));
        let off = _mm256_sub_epi32(_mm256_mullo_epi32(dcdx, col), _mm256_and_si256(dcdy, row));
        // At `shift` columns right of the aligned origin, d grows by shift·dcdx.
        let at = _mm256_sub_epi32(lane_of(edges.at_origin, e), _mm256_mullo_epi32(dcdx, _mm256_set1_epi32(shift)));
        d_row[e] = _mm256_sub_epi32(off, at);
        step_x[e] = _mm256_slli_epi32::<2>(dcdx);
        step_y[e] = _mm256_slli_epi32::<1>(dcdy);
    }
    // Lanes inside the box: bit i + 4j for column i of row j; all of them but in the last
    // block across.
    let last = 0xfu32 >> (3 - ((r.x1 - r.x0) & 3));
    let cols = |q: i32| {
        let m = if q == quads - 1 { last } else { 0xf };
        m | m << 4
    };
    let mut y = r.y0;
    while y <= r.y1 {
        let two_rows = y < r.y1;
        let rows_mask = if two_rows { 0xff } else { 0x0f };
        let mut d = d_row;
        for q in 0..quads {
            let mut neg = _mm256_set1_epi32(-1);
            for e in 0..N {
                neg = _mm256_and_si256(neg, d[e]);
                d[e] = _mm256_add_epi32(d[e], step_x[e]);
            }
            let bits = _mm256_movemask_ps(_mm256_castsi256_ps(neg)) as u32 & cols(q) & rows_mask;
            if bits != 0 {
                // SAFETY: the box is inside the band (a tile's part) and its quads end within
                // the framebuffer's width (`draw_blocks` checked).
                unsafe { shade_block::<BLEND, SECONDARY, DEPTH>(t, shader, r.x0 + 4 * q, y, bits, two_rows) };
            }
        }
        for e in 0..N {
            d_row[e] = _mm256_sub_epi32(d_row[e], step_y[e]);
        }
        y += 2;
    }
}

