//! Small triangles on x86-64 with AVX-512: coverage and fragments of 4×4 blocks, 16 pixels
//! per step, in one function.
//!
//! Where the CPU has AVX-512 (F, VL, DQ, BW), the small triangles that the AVX2 kernel
//! ([`crate::small_block`]) covers in 4×2 blocks are drawn here in blocks of 4 columns by 4
//! rows: lane l is column l mod 4 of row l / 4. On spheres_8lights' triangles (about 5
//! pixels each) that is 1.78 blocks with pixels per triangle instead of 2.34, and 3.1 blocks
//! tested instead of 5.2 (counted on its frames). The fragments are shaded in the block loop
//! itself (its state fits the 32 vector registers), lane masks carry coverage and the depth
//! test, and masked stores write the pixels: where the colour mask lets every channel
//! through, the stored colours are not read.
//!
//! Every value is computed by the operations of [`crate::avx2_fragment`] in the same order
//! (which are the portable span shader's), so all kernels draw identical pixels (tested in
//! span.rs against the portable span walk). What it does not handle (blending,
//! secondary-colour planes, 32-bit depth, a quad reaching past the framebuffer's right edge)
//! it declines, and the caller takes the AVX2 kernel.

use core::arch::x86_64::*;

use crate::fixed::Rect;
use crate::interp::{COLOR, W, Z};
use crate::small_block::{EdgeLanes, small_triangle_edges};
use crate::span::{BandTarget, PrimShader, SpanColor, Sum};
use glimmer_state::DepthFunc;

/// Column (within the block) and row of each lane.
const LANE_COL: [i32; 16] = [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3];
const LANE_ROW: [i32; 16] = [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3];

/// Where the fragments' colours come from (the cases this kernel handles).
#[derive(Clone, Copy)]
enum BlockColor {
    Constant(u32),
    /// Perspective-correct planes, with `bias·(1/w)` added to each RGB channel when some.
    Perspective(Option<f32>),
}

/// The depth stage: test, write, and whether the buffer has 24 bits (else 16).
type BlockDepth = Option<(DepthFunc, bool, bool)>;

/// The `DEPTH` parameter of [`blocks`]: the depth stage as [`BlockDepth`] says (tested per
/// block), or known to be GL_LESS / GL_LEQUAL with writes on a 24-bit buffer (GL's default
/// test and OSMesa's usual buffer, compiled on their own).
const DEPTH_ANY: u8 = 0;
const DEPTH_LESS: u8 = 1;
const DEPTH_LEQUAL: u8 = 2;

/// Draw the pixels of `r` (the tile ∩ the triangle's box ∩ the clip rectangle) covered by
/// the triangle with fixed-point outline `xy`, or return false, drawing nothing, for what the
/// kernel does not handle (see the module's documentation) or what
/// [`small_triangle_edges`] declines.
///
/// # Safety
/// The CPU must have AVX2, FMA and AVX-512 F, VL, DQ and BW.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
pub(crate) unsafe fn draw_small_triangle(t: &mut BandTarget, r: Rect, xy: &[[i32; 2]; 3], s: &PrimShader) -> bool {
    if s.blend.is_some() {
        return false;
    }
    let color = match s.color {
        SpanColor::Constant(c) => BlockColor::Constant(c),
        SpanColor::Perspective(Sum::None) => BlockColor::Perspective(None),
        SpanColor::Perspective(Sum::Bias(b)) => BlockColor::Perspective(Some(b)),
        SpanColor::Perspective(Sum::Planes(_)) => return false,
    };
    let depth = match s.depth {
        None => None,
        Some((func, write)) => match s.depth_bits {
            16 => Some((func, write, false)),
            24 => Some((func, write, true)),
            _ => return false,
        },
    };
    let xq = r.x0 & !3;
    let quads = ((r.x1 - xq) >> 2) + 1;
    if (xq + 4 * quads) as usize > t.width {
        return false;
    }
    let Some(edges) = small_triangle_edges(r, xy) else { return false };
    match depth {
        Some((DepthFunc::Less, true, true)) => blocks::<DEPTH_LESS>(t, r, edges, s, color, depth),
        Some((DepthFunc::Lequal, true, true)) => blocks::<DEPTH_LEQUAL>(t, r, edges, s, color, depth),
        _ => blocks::<DEPTH_ANY>(t, r, edges, s, color, depth),
    }
    true
}

/// Lane `e` of `v` in all 16 lanes.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn lane_of(v: __m128i, e: usize) -> __m512i {
    _mm512_permutexvar_epi32(_mm512_set1_epi32(e as i32), _mm512_castsi128_si512(v))
}

/// Attribute plane `k` of `s` at the lanes' pixel centres: `fma(dady, y, fma(dadx, x, a0))`.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn plane(s: &PrimShader, k: usize, xs: __m512, ys: __m512) -> __m512 {
    let ip = s.ip;
    _mm512_fmadd_ps(_mm512_set1_ps(ip.dady[k]), ys, _mm512_fmadd_ps(_mm512_set1_ps(ip.dadx[k]), xs, _mm512_set1_ps(ip.a0[k])))
}

/// `avx2_fragment`'s `color_to_unorm8` in 16 lanes: clamp (NaN → 0), `x·(255/256) + 2^15`,
/// the low 8 bits.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn color_to_unorm8(x: __m512) -> __m512i {
    // max(x, 0) returns the second operand, 0, when x is NaN.
    let x = _mm512_min_ps(_mm512_max_ps(x, _mm512_setzero_ps()), _mm512_set1_ps(1.0));
    let t = _mm512_add_ps(_mm512_mul_ps(x, _mm512_set1_ps(255.0 / 256.0)), _mm512_set1_ps(32768.0));
    _mm512_and_si512(_mm512_castps_si512(t), _mm512_set1_epi32(0xff))
}

/// `avx2_fragment`'s `depth_to_unorm` in 16 lanes, for 24 bits (`z24`) or 16.
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn depth_to_unorm(z: __m512, z24: bool) -> __m512i {
    let z = _mm512_min_ps(_mm512_max_ps(z, _mm512_setzero_ps()), _mm512_set1_ps(1.0));
    if z24 {
        // Round to nearest in the current rounding mode, as the AVX2 stage does (exact:
        // the product is below 2^24).
        _mm512_cvtps_epi32(_mm512_mul_ps(z, _mm512_set1_ps(16_777_215.0)))
    } else {
        let t = _mm512_add_ps(_mm512_mul_ps(z, _mm512_set1_ps(65535.0 / 65536.0)), _mm512_set1_ps(128.0));
        _mm512_and_si512(_mm512_castps_si512(t), _mm512_set1_epi32(0xffff))
    }
}

/// The lanes of `live` where depth `z` passes `func` against `old` (both below 2^24: signed
/// compares order them as unsigned ones would; each the AVX2 stage's test).
#[inline]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn depth_pass(func: DepthFunc, live: __mmask16, z: __m512i, old: __m512i) -> __mmask16 {
    match func {
        DepthFunc::Never => 0,
        DepthFunc::Less => _mm512_mask_cmpgt_epi32_mask(live, old, z),
        DepthFunc::Equal => _mm512_mask_cmpeq_epi32_mask(live, z, old),
        DepthFunc::Lequal => _mm512_mask_cmple_epi32_mask(live, z, old),
        DepthFunc::Greater => _mm512_mask_cmpgt_epi32_mask(live, z, old),
        DepthFunc::Notequal => _mm512_mask_cmpneq_epi32_mask(live, z, old),
        DepthFunc::Gequal => _mm512_mask_cmpge_epi32_mask(live, z, old),
        DepthFunc::Always => live,
    }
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

/// The block loop of [`draw_small_triangle`], compiled per depth variant (`DEPTH`): every
/// 4×4 block from the box's first aligned quad and first row, its covered lanes shaded.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")]
fn blocks<const DEPTH: u8>(t: &mut BandTarget, r: Rect, edges: EdgeLanes, s: &PrimShader, color: BlockColor, depth: BlockDepth) {
    let depth = match DEPTH {
        DEPTH_LESS => Some((DepthFunc::Less, true, true)),
        DEPTH_LEQUAL => Some((DepthFunc::Lequal, true, true)),
        _ => depth,
    };
    let xq = r.x0 & !3;
    let quads = ((r.x1 - xq) >> 2) + 1;
    // SAFETY: 16 readable i32 each.
    let (col, row) = unsafe { (_mm512_loadu_epi32(LANE_COL.as_ptr()), _mm512_loadu_epi32(LANE_ROW.as_ptr())) };
    // Edge e at lane (i, j) of the block at column x, row y: inside where
    // d = dcdx·i − dcdy·j − row_e(y, x) < 0 (`small_block`'s form); d is stepped by 4·dcdx
    // per block to the right and by −4·dcdy per block down (i32 wrapping arithmetic).
    let mut d_row = [_mm512_setzero_si512(); 3];
    let mut step_x = [_mm512_setzero_si512(); 3];
    let mut step_y = [_mm512_setzero_si512(); 3];
    for e in 0..3 {
        let (dcdx, dcdy) = (lane_of(edges.dcdx, e), lane_of(edges.dcdy, e));
        let off = _mm512_sub_epi32(_mm512_mullo_epi32(dcdx, col), _mm512_mullo_epi32(dcdy, row));
        d_row[e] = _mm512_sub_epi32(off, lane_of(edges.at_origin, e));
        step_x[e] = _mm512_slli_epi32::<2>(dcdx);
        step_y[e] = _mm512_slli_epi32::<2>(dcdy);
    }
    let (colf, rowf) = (_mm512_cvtepi32_ps(col), _mm512_cvtepi32_ps(row));
    // The box's columns in the first and the last quad, as lane bits of one row.
    let first = (0xfu32 << (r.x0 - xq)) & 0xf;
    let last = 0xfu32 >> (3 - ((r.x1 - xq) & 3));
    let full_mask = s.mask == u32::MAX;
    let mask = _mm512_set1_epi32(s.mask as i32);
    let width = t.width;
    let (color_base, depth_base) = (t.color.as_mut_ptr().cast::<i32>(), t.depth.as_mut_ptr().cast::<i32>());
    let mut y = r.y0;
    while y <= r.y1 {
        // Rows y..y + 4 inside the box; the others' lanes are off, and their row pointers
        // repeat row y's (read, never written).
        let rows = (r.y1 - y + 1).min(4) as usize;
        let rows_bits = (0xffffu32 >> (16 - 4 * rows)) as u16;
        let i_row = t.index(xq, y);
        // Offsets of the block's rows from row y's (the next rasterizer row is the previous
        // stored one).
        let back = [0, 1, 2, 3].map(|k| if k < rows { k * width } else { 0 });
        let ys = _mm512_add_ps(_mm512_set1_ps(y as f32), rowf);
        let mut d = d_row;
        for q in 0..quads {
            let inside = _mm512_movepi32_mask(_mm512_and_si512(_mm512_and_si512(d[0], d[1]), d[2]));
            for e in 0..3 {
                d[e] = _mm512_add_epi32(d[e], step_x[e]);
            }
            let cols = (if q == 0 { first } else { 0xf }) & (if q == quads - 1 { last } else { 0xf });
            let mut live = inside & rows_bits & (cols * 0x1111) as u16;
            if live == 0 {
                continue;
            }
            let x = xq + 4 * q;
            let i = i_row + 4 * q as usize;
            let xs = _mm512_add_ps(_mm512_set1_ps(x as f32), colf);
            if let Some((func, write, z24)) = depth {
                // SAFETY: rows y..y + rows of the box are in the band, row k at
                // i − k·width, and the block's quad ends within the framebuffer's width
                // (checked): 16 bytes from each pointer are inside the depth rows.
                let p = back.map(|b| unsafe { depth_base.add(i - b) });
                let old = unsafe { load_rows(p.map(|p| p.cast_const())) };
                let z = depth_to_unorm(plane(s, Z, xs, ys), z24);
                live = depth_pass(func, live, z, old);
                if write {
                    // SAFETY: as for the loads; only the passing lanes are written.
                    unsafe { store_rows(p, z, live) };
                }
                if live == 0 || s.mask == 0 {
                    continue;
                }
            }
            let src = match color {
                BlockColor::Constant(c) => _mm512_set1_epi32(c as i32),
                BlockColor::Perspective(bias) => {
                    let oow = _mm512_div_ps(_mm512_set1_ps(1.0), plane(s, W, xs, ys));
                    let mut c = [0, 1, 2, 3].map(|ch| _mm512_mul_ps(plane(s, COLOR + ch, xs, ys), oow));
                    if let Some(bias) = bias {
                        let term = _mm512_mul_ps(_mm512_set1_ps(bias), oow);
                        for v in &mut c[..3] {
                            *v = _mm512_add_ps(*v, term);
                        }
                    }
                    let [r, g, b, a] = c.map(|v| color_to_unorm8(v));
                    let rg = _mm512_or_si512(r, _mm512_slli_epi32::<8>(g));
                    let ba = _mm512_or_si512(_mm512_slli_epi32::<16>(b), _mm512_slli_epi32::<24>(a));
                    _mm512_or_si512(rg, ba)
                }
            };
            // SAFETY: as for the depth rows, in the colour rows (same layout).
            let p = back.map(|b| unsafe { color_base.add(i - b) });
            let new = if full_mask {
                src
            } else {
                // The colour mask: the channels it holds back keep their stored values.
                let old = unsafe { load_rows(p.map(|p| p.cast_const())) };
                _mm512_or_si512(_mm512_and_si512(src, mask), _mm512_andnot_si512(mask, old))
            };
            unsafe { store_rows(p, new, live) };
        }
        for e in 0..3 {
            d_row[e] = _mm512_sub_epi32(d_row[e], step_y[e]);
        }
        y += 4;
    }
}
