//! Coverage and shading of the primitives binned to one tile: exact spans from the edge
//! functions, then the fragment pipeline on up to 16 pixels at a time (4, 8 or 16 lanes).
//!
//! The kernels are compiled twice ([`run_tile`]): for x86-64 with AVX2 and FMA, chosen at
//! run time when the CPU has them (with the AVX-512 kernels where it also has AVX-512, see
//! [`Kernels`]), and for the baseline target. Every per-pixel stage of the portable kernels is a
//! fixed 16-lane loop without branches (pixels past the end of a span are masked off), so
//! LLVM vectorizes it; per-primitive decisions (depth function, colour source, blending,
//! masks) are taken once per primitive or per span, never per pixel.

use crate::FragmentState;
use crate::fixed::{Plane, Rect, floor_div_by};
use crate::fragment::{clear_depth_to_unorm, color_to_unorm8_bits, combine, depth_to_unorm};
use crate::fragment_state::{Blend, Fog};
use crate::interp::{COLOR, HardFma, Interp, MulAdd, Planes, SecondaryPlanes, SoftFma, W, Z};
use crate::prim::{ClearOp, Op, PairRole, Prim, PrimColor, Shape, SumTerm};
use glimmer_state::{BlendFactor, DepthFunc};

/// The pixels of one band of rows (a row of tiles), in rasterizer row order.
pub(crate) struct BandTarget<'a> {
    /// Colour rows of the band, GL order (bottom row first) as stored in the framebuffer.
    pub color: &'a mut [[u8; 4]],
    /// Depth rows, same layout; empty without a depth buffer.
    pub depth: &'a mut [u32],
    pub width: usize,
    /// Framebuffer height and depth bits.
    pub height: i32,
    pub depth_bits: u32,
    /// GL row of the band's first stored row.
    pub gl_row0: i32,
}

impl BandTarget<'_> {
    /// Index of rasterizer pixel (x, y) in the band's slices.
    #[inline]
    pub(crate) fn index(&self, x: i32, y: i32) -> usize {
        let gl_row = self.height - 1 - y;
        (gl_row - self.gl_row0) as usize * self.width + x as usize
    }
}

/// What the tiles need of one fragment state, decided once per render.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StateShader {
    /// Whether a primitive drawn with this state can change any pixel (primitives that
    /// cannot are not binned).
    pub draws: bool,
    /// The pixels it may change: the framebuffer, or its part inside the scissor box
    /// (§4.1.2: the scissor test is this clipping, never a per-pixel test).
    pub clip: Rect,
    /// Depth function and depth write, when the depth test runs.
    depth: Option<(DepthFunc, bool)>,
    pub blend: Option<Blend>,
    pub fog: Option<Fog>,
    pub alpha_test: Option<(DepthFunc, u8)>,
    pub polygon_stipple: Option<[u32; 32]>,
    /// Whether the vector kernels draw primitives of this state (no alpha test or polygon
    /// stipple, no blend but
    /// glBlendFunc's under FUNC_ADD without the constant colour, and fog only with its 2^t
    /// fused, as it is where they run; the AVX-512 ones decline fog's secondary planes),
    /// decided once per state.
    pub vector: bool,
    /// The blend factors of the AVX2 kernel, when `vector` and blending.
    #[cfg(target_arch = "x86_64")]
    pub lane_blend: Option<(crate::avx2_fragment::LaneFactor, crate::avx2_fragment::LaneFactor)>,
    /// Packed-pixel bits the colour mask lets through.
    mask: u32,
}

impl StateShader {
    /// For a `width`×`height` framebuffer with `depth_bits` of depth (0: none).
    pub(crate) fn new(st: &FragmentState, width: i32, height: i32, depth_bits: u32) -> StateShader {
        let depth = (st.depth_test && depth_bits != 0).then_some((st.depth_func, st.depth_write));
        let mask = channel_bits(st.color_mask);
        let full = Rect { x0: 0, y0: 0, x1: width - 1, y1: height - 1 };
        let clip = match st.scissor {
            None => Some(full),
            Some(s) => s.raster_rect(width, height),
        };
        let never = depth.is_some_and(|(f, _)| f == DepthFunc::Never);
        let writes = mask != 0 || depth.is_some_and(|(_, w)| w);
        let func = st.blend.map(|b| b.as_func());
        #[cfg(target_arch = "x86_64")]
        let lane_blend = match func {
            Some(Some((sf, df))) => crate::avx2_fragment::LaneFactor::of(sf).zip(crate::avx2_fragment::LaneFactor::of(df)),
            _ => None,
        };
        StateShader {
            draws: clip.is_some() && !never && writes,
            clip: clip.unwrap_or(Rect { x0: 0, y0: 0, x1: -1, y1: -1 }),
            depth,
            blend: st.blend,
            fog: st.fog,
            alpha_test: st.alpha_test,
            polygon_stipple: st.polygon_stipple,
            vector: st.fog.is_none_or(|f| f.fused) && st.alpha_test.is_none() && st.polygon_stipple.is_none() && func.is_none_or(|f| f.is_some()),
            #[cfg(target_arch = "x86_64")]
            lane_blend,
            mask,
        }
    }
}

/// Execute the operations `list` (indices into `ops`) on tile `rect`, in order; `shaders`
/// has one entry per fragment state.
///
/// Mesa llvmpipe evaluates attribute planes with fused multiply-adds; the FMA instruction
/// gives them directly, and the baseline build computes them exactly in f64 (see
/// [`SoftFma`]), so both versions draw the same image.
pub(crate) fn run_tile(t: &mut BandTarget, rect: Rect, list: &[u32], ops: &[Op], shaders: &[StateShader]) {
    let kernels = Kernels::fastest();
    #[cfg(target_arch = "x86_64")]
    if let Some(token) = kernels.avx2() {
        return run_tile_fma(t, rect, list, ops, shaders, kernels, token);
    }
    run_tile_portable(t, rect, list, ops, shaders, kernels)
}

/// [`run_tile`] with the FMA arithmetic ([`HardFma`]), compiled for x86-64 with AVX2 and FMA
/// (the `Avx2Token` proves the CPU has them): the root of one copy of the kernels.
#[cfg(target_arch = "x86_64")]
#[inline(never)]
fn run_tile_fma(t: &mut BandTarget, rect: Rect, list: &[u32], ops: &[Op], shaders: &[StateShader], kernels: Kernels, _: Avx2Token) {
    #[target_feature(enable = "avx2,fma")]
    fn run(t: &mut BandTarget, rect: Rect, list: &[u32], ops: &[Op], shaders: &[StateShader], kernels: Kernels) {
        run_tile_with::<HardFma>(t, rect, list, ops, shaders, kernels)
    }
    // SAFETY: an Avx2Token exists only where the CPU has AVX2 and FMA.
    unsafe { run(t, rect, list, ops, shaders, kernels) }
}

/// [`run_tile`] with the baseline target's arithmetic ([`SoftFma`]): the root of the other
/// copy of the kernels (the tests draw through both roots, so that the test build compiles
/// the kernels no more often than the library).
#[inline(never)]
fn run_tile_portable(t: &mut BandTarget, rect: Rect, list: &[u32], ops: &[Op], shaders: &[StateShader], kernels: Kernels) {
    #[cfg(target_arch = "x86_64")]
    debug_assert!(kernels.avx2().is_none(), "the vector kernels are drawn from the FMA root");
    run_tile_with::<SoftFma>(t, rect, list, ops, shaders, kernels)
}

/// Which kernels draw: the portable ones (with or without the small-box path), or the AVX2
/// ones where they apply.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Kernels {
    /// Every box by the span walk, small ones too (tests compare the others with it).
    #[cfg_attr(not(test), allow(dead_code))]
    SpanWalkOnly,
    /// The portable kernels: boxes of up to [`SMALL_WIDTH`] pixels by [`draw_small`] (lane
    /// masks over aligned quads), larger ones by the span walk.
    Portable,
    /// The AVX2 fragment stage ([`crate::avx2_fragment`]): boxes of up to 16 pixels in 4×2
    /// blocks ([`crate::small_block`]), larger ones by the span walk in rows of 8; the
    /// portable kernels for what it does not handle. Only made by [`Kernels::fastest`], when
    /// the CPU has AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    Avx2(Avx2Token),
    /// As [`Kernels::Avx2`], with the AVX-512 fragment stage ([`crate::avx512_fragment`])
    /// where it handles the primitive: boxes of up to 16 pixels in 4×4 blocks
    /// ([`crate::avx512_block`]), larger ones by the span walk in rows of 16. Only made by
    /// [`Kernels::fastest`], when the CPU also has AVX-512 F, VL, DQ and BW.
    #[cfg(target_arch = "x86_64")]
    Avx512(Avx2Token, Avx512Token),
}

/// Proof that the CPU has AVX2 and FMA (only [`Kernels::fastest`] makes one).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Avx2Token(());

/// Proof that the CPU has AVX-512 F, VL, DQ and BW (only [`Kernels::fastest`] makes one).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Avx512Token(());

impl Kernels {
    /// The AVX-512 kernels where the CPU has AVX-512 (F, VL, DQ, BW) besides AVX2 and FMA,
    /// else the AVX2 kernels where it has AVX2 and FMA (cached feature tests), else the
    /// portable ones.
    #[inline]
    pub(crate) fn fastest() -> Kernels {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma_detected() {
            if avx512_detected() {
                return Kernels::Avx512(Avx2Token(()), Avx512Token(()));
            }
            return Kernels::Avx2(Avx2Token(()));
        }
        Kernels::Portable
    }

    /// The AVX2 kernels' proof, with either AVX kernels.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn avx2(self) -> Option<Avx2Token> {
        match self {
            Kernels::Avx2(token) | Kernels::Avx512(token, _) => Some(token),
            Kernels::SpanWalkOnly | Kernels::Portable => None,
        }
    }

    /// These kernels without the AVX-512 ones (tests draw with each).
    #[cfg(test)]
    fn without_avx512(self) -> Kernels {
        match self {
            #[cfg(target_arch = "x86_64")]
            Kernels::Avx512(token, _) => Kernels::Avx2(token),
            k => k,
        }
    }
}

/// Whether the CPU has AVX-512 F, VL, DQ and BW, what the AVX-512 kernel needs (besides
/// AVX2 and FMA; the standard library caches the test).
#[cfg(target_arch = "x86_64")]
#[inline]
fn avx512_detected() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && std::arch::is_x86_feature_detected!("avx512dq")
        && std::arch::is_x86_feature_detected!("avx512bw")
}

/// Whether [`Kernels::fastest`] are the AVX-512 ones.
pub(crate) fn avx512_kernels_detected() -> bool {
    #[cfg(target_arch = "x86_64")]
    return matches!(Kernels::fastest(), Kernels::Avx512(..));
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Whether the CPU has AVX2 and FMA, what every AVX2 build in this crate needs (the standard
/// library caches the test).
#[inline]
pub(crate) fn avx2_fma_detected() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// `kernels`: which kernels draw.
#[inline(always)]
fn run_tile_with<A: SpanArith>(t: &mut BandTarget, rect: Rect, list: &[u32], ops: &[Op], shaders: &[StateShader], kernels: Kernels) {
    for &i in list {
        let i = i as usize;
        match &ops[i] {
            Op::Clear(c) => {
                if let Some(r) = intersect(rect, c.rect) {
                    clear_rect(t, r, c)
                }
            }
            Op::Prim(p) => {
                let sh = &shaders[p.state as usize];
                let Some(r) = intersect(rect, p.bbox).and_then(|r| intersect(r, sh.clip)) else { continue };
                debug_assert!(p.pair != PairRole::Second, "the second of a pair is not binned");
                if p.pair == PairRole::First
                    && let Some(Op::Prim(q)) = ops.get(i + 1)
                {
                    draw_pair::<A>(t, rect, r, [p, q], sh, kernels);
                    continue;
                }
                let secondary = match (p.color(), ops.get(i + 1)) {
                    (PrimColor::Smooth(SumTerm::Planes), Some(Op::Secondary(s))) => Some(s),
                    _ => None,
                };
                draw_prim::<A>(t, r, p, sh, secondary, kernels)
            }
            // (Deferred triangles are set up when binned: none is left here.)
            Op::Secondary(_) | Op::Deferred(_) | Op::Nothing => {}
        }
    }
}

/// Packed RGBA8 pixel (R in the low byte, as `[u8; 4]` read little-endian).
#[inline(always)]
fn pack(px: [u8; 4]) -> u32 {
    u32::from_le_bytes(px)
}

/// The packed-pixel bits glColorMask lets through.
fn channel_bits(mask: [bool; 4]) -> u32 {
    (0..4).filter(|&ch| mask[ch]).fold(0, |m, ch| m | 0xff << (8 * ch))
}

/// Apply a glClear to the tile `rect`: whole rows filled with the packed value.
#[inline(always)]
fn clear_rect(t: &mut BandTarget, rect: Rect, op: &ClearOp) {
    let n = (rect.x1 - rect.x0 + 1) as usize;
    let bits = channel_bits(op.color_mask);
    let color = op.color.filter(|_| bits != 0).map(pack);
    let depth = op.depth.filter(|_| !t.depth.is_empty()).map(|d| clear_depth_to_unorm(d, t.depth_bits));
    for y in rect.y0..=rect.y1 {
        let start = t.index(rect.x0, y);
        if let Some(c) = color {
            let row = &mut t.color[start..start + n];
            if bits == u32::MAX {
                row.fill(c.to_le_bytes());
            } else {
                for px in row {
                    *px = ((pack(*px) & !bits) | (c & bits)).to_le_bytes();
                }
            }
        }
        if let Some(d) = depth {
            t.depth[start..start + n].fill(d);
        }
    }
}

/// Pixels shaded per batch (longer spans are split).
const LANES: usize = 16;

/// Where a primitive's fragment colours come from.
#[derive(Clone, Copy)]
pub(crate) enum SpanColor<'p> {
    /// Flat shading and points: one packed colour for the whole primitive.
    Constant(u32),
    /// Perspective-correct planes, plus the colour-sum term.
    Perspective(Sum<'p>),
}

/// The colour-sum term (§3.9) of smooth colours, see [`SumTerm`].
#[derive(Clone, Copy)]
pub(crate) enum Sum<'p> {
    None,
    /// `bias·(1/w)` added to each RGB channel.
    Bias(f32),
    /// The secondary colour's planes.
    Planes(&'p SecondaryPlanes),
}

/// Everything the span shader needs, decided once per primitive.
pub(crate) struct PrimShader<'p> {
    pub ip: &'p Interp,
    /// Depth function and depth write, when the depth test runs.
    pub depth: Option<(DepthFunc, bool)>,
    pub depth_bits: u32,
    pub color: SpanColor<'p>,
    /// The state's blend, fog and what the vector kernels make of them.
    pub state: &'p StateShader,
    /// Packed-pixel bits the colour mask lets through.
    pub mask: u32,
    /// Added to each fragment's interpolated depth (the primitive's polygon offset).
    pub z_offset: f32,
    /// The state's polygon stipple, for triangles (filled polygons; not lines and points).
    pub stipple: Option<&'p [u32; 32]>,
}

/// Widest box (in pixels) drawn by [`draw_small`].
const SMALL_WIDTH: i32 = 8;

/// The span shader of `prim` drawn with `sh` into `t`.
#[inline(always)]
fn prim_shader<'p>(t: &BandTarget, prim: &'p Prim, sh: &'p StateShader, secondary: Option<&'p SecondaryPlanes>) -> PrimShader<'p> {
    let color = match prim.color() {
        PrimColor::Constant(c) => SpanColor::Constant(c),
        PrimColor::Smooth(SumTerm::None) => SpanColor::Perspective(Sum::None),
        PrimColor::Smooth(SumTerm::Zero { bias }) => SpanColor::Perspective(Sum::Bias(bias)),
        PrimColor::Smooth(SumTerm::Planes) => SpanColor::Perspective(secondary.map_or(Sum::None, Sum::Planes)),
    };
    let depth = sh.depth.filter(|_| !t.depth.is_empty());
    let stipple = sh.polygon_stipple.as_ref().filter(|_| prim.shape == Shape::Triangle);
    PrimShader { ip: &prim.interp, depth, depth_bits: t.depth_bits, color, state: sh, mask: sh.mask, z_offset: prim.z_offset, stipple }
}

/// Rasterize a pair of triangles (`pair[0]` the first, whose box is both boxes' union; see
/// [`crate::Scene`]'s pairing) within `r` (the tile `tile` ∩ that box ∩ the state's clip):
/// together by the AVX-512 pair kernel where it applies, else one after the other.
#[inline(always)]
fn draw_pair<A: SpanArith>(t: &mut BandTarget, tile: Rect, r: Rect, pair: [&Prim; 2], sh: &StateShader, kernels: Kernels) {
    #[cfg(target_arch = "x86_64")]
    if let Kernels::Avx512(Avx2Token(()), Avx512Token(())) = kernels
        // SAFETY: both tokens exist only where the CPU has AVX2, FMA and AVX-512 F, VL, DQ
        // and BW.
        && let Some(first) = unsafe { crate::small_block::small_triangle_edges(r, &pair[0].xy) }
        && let Some(second) = unsafe { crate::small_block::small_triangle_edges(r, &pair[1].xy) }
        && unsafe {
            crate::avx512_block::draw_pair_blocks(t, r, [&first, &second], [&prim_shader(t, pair[0], sh, None), &prim_shader(t, pair[1], sh, None)])
        }
    {
        return;
    }
    // The first within the union (its own pixels all lie there), the second within its box.
    draw_prim::<A>(t, r, pair[0], sh, None, kernels);
    if let Some(r) = intersect(tile, pair[1].bbox).and_then(|r| intersect(r, sh.clip)) {
        draw_prim::<A>(t, r, pair[1], sh, None, kernels);
    }
}

/// Rasterize `prim` within `r` (the tile ∩ its box ∩ the state's clip rectangle).
#[inline(always)]
fn draw_prim<A: SpanArith>(
    t: &mut BandTarget,
    r: Rect,
    prim: &Prim,
    sh: &StateShader,
    secondary: Option<&SecondaryPlanes>,
    kernels: Kernels,
) {
    let shader = prim_shader(t, prim, sh, secondary);
    // Triangles have 3 edges, lines 4, points none (their box is the coverage): a fixed
    // count keeps the edges in registers.
    match prim.shape {
        Shape::Triangle => {
            // Small triangles (most of them) straight from their outline, with no 64-bit
            // planes and fit checks.
            #[cfg(target_arch = "x86_64")]
            if let Some(avx2) = kernels.avx2()
                // SAFETY: an Avx2Token exists only where the CPU has AVX2 and FMA.
                && let Some(edges) = unsafe { crate::small_block::small_triangle_edges(r, &prim.xy) }
                && draw_blocks::<3>(t, r, edges, &shader, avx2, kernels)
            {
                return;
            }
            draw_edges::<A, 3>(t, r, &prim.edges::<3>(), &shader, kernels)
        }
        Shape::LineXMajor | Shape::LineYMajor => draw_edges::<A, 4>(t, r, &prim.edges::<4>(), &shader, kernels),
        Shape::Box => draw_rows::<A, 0>(t, r, &[], &shader, kernels),
        Shape::RowMask => draw_row_mask::<A>(t, r, prim, &shader),
    }
}

/// The pixels of `r` (one row, within the tile) that `prim`'s 64-bit mask sets
/// ([`Shape::RowMask`]), shaded 16 at a time by the span shader.
#[inline(always)]
fn draw_row_mask<A: SpanArith>(t: &mut BandTarget, r: Rect, prim: &Prim, shader: &PrimShader) {
    let [lo, hi] = prim.xy[0];
    let mask = (lo as u32 as u64) | ((hi as u32 as u64) << 32);
    let x0 = prim.xy[1][0];
    let y = r.y0;
    let mut x = r.x0;
    while x <= r.x1 {
        let mut live = [0u32; LANES];
        let mut any = 0;
        for (i, lane) in live.iter_mut().enumerate() {
            let c = x + i as i32;
            let on = c <= r.x1 && (mask >> (c - x0)) & 1 != 0;
            *lane = if on { u32::MAX } else { 0 };
            any |= *lane;
        }
        if any != 0 {
            A::shade_span::<LANES>(t, shader, t.index(x, y), live, x as f32, y as f32);
        }
        x += LANES as i32;
    }
}

/// Shade the covered blocks of box `r` (at most [`crate::small_block::BLOCK_WIDTH`] wide, its
/// first `N` edges `edges`) with the AVX-512 block kernel, or where it declines the
/// primitive, or without an [`Avx512Token`], the AVX2 one (whose token the caller has); false,
/// drawing nothing, if that declines too.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn draw_blocks<const N: usize>(t: &mut BandTarget, r: Rect, edges: crate::small_block::EdgeLanes, shader: &PrimShader, _: Avx2Token, kernels: Kernels) -> bool {
    if let Kernels::Avx512(Avx2Token(()), Avx512Token(())) = kernels
        // SAFETY: both tokens exist only where the CPU has AVX2, FMA and AVX-512 F, VL, DQ
        // and BW.
        && unsafe { crate::avx512_block::draw_blocks::<N>(t, r, &edges, shader) }
    {
        return true;
    }
    // SAFETY: an Avx2Token (the argument) exists only where the CPU has AVX2 and FMA.
    unsafe { crate::small_block::draw_blocks::<N>(t, r, &edges, shader) }
}

/// Boxes of up to [`SMALL_WIDTH`] pixels (most tiles of small triangles) are drawn by
/// [`draw_small`], larger ones by [`draw_rows`]; both cover exactly the pixels where every
/// edge function is positive.
#[inline(always)]
fn draw_edges<A: SpanArith, const N: usize>(t: &mut BandTarget, r: Rect, planes: &[Plane; N], shader: &PrimShader, kernels: Kernels) {
    let width = r.x1 - r.x0 + 1;
    // Columns from the aligned quad holding r.x0.
    let quads = ((r.x0 & 3) + width + 3) >> 2;
    #[cfg(target_arch = "x86_64")]
    if let Some(avx2) = kernels.avx2()
        && width <= crate::small_block::BLOCK_WIDTH
        && small_fits_i32(planes, r, 4 * quads)
        // SAFETY: an Avx2Token exists only where the CPU has AVX2 and FMA.
        && draw_blocks::<N>(t, r, unsafe { crate::small_block::plane_edges(r, planes) }, shader, avx2, kernels)
    {
        return;
    }
    if kernels != Kernels::SpanWalkOnly && width <= SMALL_WIDTH && small_fits_i32(planes, r, 4 * quads) {
        match quads {
            1 => draw_small::<A, N, 1, 4>(t, r, planes, shader),
            2 => draw_small::<A, N, 2, 8>(t, r, planes, shader),
            _ => draw_small::<A, N, 3, 12>(t, r, planes, shader),
        }
    } else {
        draw_rows::<A, N>(t, r, planes, shader, kernels)
    }
}

/// Whether every edge value [`draw_small`] forms over `r` (from the aligned quad holding
/// r.x0, `lanes` columns, and one row past `r`) stays within ±2^31: |E| at the first of
/// them, |dcdx|·lanes and |dcdy|·rows each below 2^29.
#[inline(always)]
fn small_fits_i32<const N: usize>(planes: &[Plane; N], r: Rect, lanes: i32) -> bool {
    const LIMIT: i64 = 1 << 29;
    let rows = (r.y1 - r.y0 + 1) as i64;
    let x = (r.x0 & !3) as i64;
    // `&`, not `&&`: one branch for all the comparisons.
    planes.iter().fold(true, |fits, p| {
        let e0 = p.at_row(r.y0) - p.dcdx * x;
        fits & (e0.abs() < LIMIT) & (p.dcdx.abs() * (lanes as i64) < LIMIT) & (p.dcdy.abs() * rows < LIMIT)
    })
}

/// Coverage of a box at most [`SMALL_WIDTH`] pixels wide, in Q aligned quads of columns
/// (L = 4·Q lanes, from the multiple of 4 at or left of r.x0): per row, the L values of
/// every edge (32-bit, exact by [`small_fits_i32`]) compared with 0 at once, no divisions;
/// then every quad holding covered pixels is shaded in 4 lanes. Aligned quads keep the
/// pixel loads of neighbouring small primitives from straddling each other's stores (a
/// partly overlapping load waits for the store to complete).
#[inline(always)]
fn draw_small<A: SpanArith, const N: usize, const Q: usize, const L: usize>(
    t: &mut BandTarget,
    r: Rect,
    planes: &[Plane; N],
    shader: &PrimShader,
) {
    let xq = r.x0 & !3;
    let mut row = [0i32; N];
    let mut step = [0i32; N];
    let mut off = [[0i32; L]; N];
    for e in 0..N {
        let p = &planes[e];
        row[e] = (p.at_row(r.y0) - p.dcdx * xq as i64) as i32;
        step[e] = p.dcdy as i32;
        let dcdx = p.dcdx as i32;
        for i in 0..L {
            off[e][i] = dcdx * i as i32;
        }
    }
    // Bit i set where column xq + i is inside the box.
    let (lo, hi) = (r.x0 - xq, r.x1 - xq);
    let inside = (((1u64 << (hi + 1)) - 1) as u32) & !((1u32 << lo) - 1);
    for y in r.y0..=r.y1 {
        // Lane i negative where every E = row − off > 0 (the and of the negative values
        // off − row; no overflow, by small_fits_i32): vector subtractions and ands, then
        // one sign-bit mask.
        let mut neg = [-1i32; L];
        for e in 0..N {
            for i in 0..L {
                neg[i] &= off[e][i] - row[e];
            }
            row[e] += step[e];
        }
        let mut bits = 0u32;
        for i in 0..L {
            bits |= (neg[i] as u32 >> 31) << i;
        }
        let bits = bits & inside;
        if bits == 0 {
            continue;
        }
        let start = t.index(xq, y);
        for q in 0..Q {
            let quad = bits >> (4 * q) & 0xf;
            if quad != 0 {
                let mut live = [0u32; 4];
                for i in 0..4 {
                    live[i] = if quad >> i & 1 != 0 { u32::MAX } else { 0 };
                }
                let x = xq + 4 * q as i32;
                A::shade_span::<4>(t, shader, start + 4 * q, live, x as f32, y as f32);
            }
        }
    }
}

/// The rows of `r` covered by the `N` edges `planes`, as spans; with an [`Avx2Token`],
/// shaded by the AVX2 fragment stage when it handles the primitive.
#[inline(always)]
fn draw_rows<A: SpanArith, const N: usize>(t: &mut BandTarget, r: Rect, planes: &[Plane; N], shader: &PrimShader, kernels: Kernels) {
    #[cfg(target_arch = "x86_64")]
    if let Kernels::Avx512(Avx2Token(()), Avx512Token(())) = kernels
        && let Some(wide) = crate::avx512_fragment::WideShader::new(shader)
    {
        return rows_avx512(t, r, planes, &wide);
    }
    #[cfg(target_arch = "x86_64")]
    if let Some(Avx2Token(())) = kernels.avx2()
        // SAFETY: an Avx2Token exists only where the CPU has AVX2 and FMA.
        && let Some(lanes) = unsafe { crate::avx2_fragment::LaneShader::new(shader) }
    {
        return match lanes.variant() {
            (false, false) => rows_avx2::<A, N, false, false>(t, r, planes, shader, &lanes),
            (true, false) => rows_avx2::<A, N, true, false>(t, r, planes, shader, &lanes),
            (false, true) => rows_avx2::<A, N, false, true>(t, r, planes, shader, &lanes),
            (true, true) => rows_avx2::<A, N, true, true>(t, r, planes, shader, &lanes),
        };
    }
    let _ = kernels;
    // (A loop, not `walk_rows` with a closure: see `RowSpans`.)
    let mut spans = RowSpans::new(r, planes);
    while let Some((start, xa, n, y)) = spans.next(t) {
        let mut done = 0;
        while done < n {
            let len = (n - done).min(LANES);
            let (start, x0, fy) = (start + done, (xa + done as i32) as f32, y as f32);
            // Short spans (small triangles, triangle tips) in fewer lanes: one vector register
            // of f32 (4 baseline, 8 with AVX2) or two.
            match len {
                0..=4 => A::shade_span::<4>(t, shader, start, first_lanes(len), x0, fy),
                5..=8 => A::shade_span::<8>(t, shader, start, first_lanes(len), x0, fy),
                _ => A::shade_span::<LANES>(t, shader, start, first_lanes(len), x0, fy),
            }
            done += len;
        }
    }
}

/// [`draw_rows`] with the AVX2 fragment stage in rows of 8 (the portable stage for the last
/// pixels of a band), compiled per fragment-stage variant.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn rows_avx2<A: SpanArith, const N: usize, const BLEND: bool, const SECONDARY: bool>(
    t: &mut BandTarget,
    r: Rect,
    planes: &[Plane; N],
    shader: &PrimShader,
    lanes: &crate::avx2_fragment::LaneShader,
) {
    walk_rows(t, r, planes, |t, start, xa, n, y| {
        let mut done = 0;
        while done < n {
            let len = (n - done).min(8);
            let (i, x) = (start + done, xa + done as i32);
            if i + 8 <= t.color.len() {
                // SAFETY: `lanes` comes with an Avx2Token (draw_rows), which exists only where
                // the CPU has AVX2 and FMA.
                unsafe { crate::avx2_fragment::shade_row8::<BLEND, SECONDARY>(t, lanes, i, x, y, (1u32 << len) - 1) };
            } else {
                A::shade_span::<8>(t, shader, i, first_lanes(len), x as f32, y as f32);
            }
            done += len;
        }
    });
}

/// [`draw_rows`] with the AVX-512 fragment stage, 16 pixels per step (its masked loads and
/// stores let a span end anywhere in the band).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn rows_avx512<const N: usize>(t: &mut BandTarget, r: Rect, planes: &[Plane; N], wide: &crate::avx512_fragment::WideShader) {
    walk_rows(t, r, planes, |t, start, xa, n, y| {
        let mut done = 0;
        while done < n {
            let len = (n - done).min(16);
            // SAFETY: this runs only with an Avx512Token (draw_rows), which exists
            // only where the CPU has AVX2, FMA and AVX-512 F, VL, DQ and BW; the span is
            // inside the band's row.
            unsafe { crate::avx512_fragment::shade_row16(t, wide, start + done, xa + done as i32, y, len) };
            done += len;
        }
    });
}

/// The spans of `r` covered by the `N` edges `planes`: `span(t, start, xa, n, y)` for the `n`
/// pixels from `xa` on row `y`, band index `start`.
#[inline(always)]
fn walk_rows<const N: usize>(
    t: &mut BandTarget,
    r: Rect,
    planes: &[Plane; N],
    mut span: impl FnMut(&mut BandTarget, usize, i32, usize, i32),
) {
    let mut spans = RowSpans::new(r, planes);
    while let Some((start, xa, n, y)) = spans.next(t) {
        span(t, start, xa, n, y);
    }
}

/// The spans [`walk_rows`] visits, row after row, for a loop without a closure: a closure is
/// compiled on its own, without the target features of the function around it (the portable
/// kernel's row loop, one, ran as baseline x86-64 code, its fused multiply-adds libm calls).
struct RowSpans<const N: usize> {
    walks: [EdgeWalk; N],
    r: Rect,
    y: i32,
}

impl<const N: usize> RowSpans<N> {
    #[inline(always)]
    fn new(r: Rect, planes: &[Plane; N]) -> Self {
        let mut walks = [EdgeWalk::default(); N];
        for i in 0..N {
            walks[i] = EdgeWalk::new(&planes[i], r.y0, r.y1 - r.y0 + 1);
        }
        RowSpans { walks, r, y: r.y0 }
    }

    /// The next covered span `(start, xa, n, y)` (its next row's lines asked for in wide
    /// framebuffers), or None after the last row.
    #[inline(always)]
    fn next(&mut self, t: &BandTarget) -> Option<(usize, i32, usize, i32)> {
        while self.y <= self.r.y1 {
            let y = self.y;
            self.y += 1;
            // Span of x where every edge function is positive.
            let (mut xa, mut xb) = (self.r.x0 as i64, self.r.x1 as i64);
            for w in self.walks.iter_mut() {
                match w.kind {
                    EdgeKind::Right => xb = xb.min(w.q),
                    EdgeKind::Left => xa = xa.max(w.q + 1),
                    EdgeKind::Horizontal if w.q < 0 => xb = xa - 1,
                    EdgeKind::Horizontal => {}
                }
                w.next_row();
            }
            if xa > xb {
                continue;
            }
            let (xa, xb) = (xa as i32, xb as i32);
            let start = t.index(xa, y);
            let n = (xb - xa + 1) as usize;
            if t.width >= PREFETCH_FROM_WIDTH
                && let Some(next) = start.checked_sub(t.width)
            {
                // The next row (rasterizer y + 1) is the stored row below.
                prefetch_span(t, next, n);
            }
            return Some((start, xa, n, y));
        }
        None
    }
}

/// Framebuffer width from which [`walk_rows`] fetches each span's next row ahead. A tile
/// 1024 columns wide is 64 rows × 1024 × 8 bytes of colour and depth = 512 KB, all of a Zen 3
/// core's L2: its rows come back from L3 when a large primitive reaches them, and the row
/// shader waited on its first load of each row's depth. Fetched a row ahead: fill_large
/// (1920×1080) 0.935× the time; in narrower framebuffers, whose tiles stay in L2, the same
/// prefetches cost more than they saved (redbook_light 1.04×, BENCHMARKS.md history 23;
/// mid_immediate 1.006× from 640 columns on, history 25).
const PREFETCH_FROM_WIDTH: usize = 1024;

/// Ask for the colour and depth lines of the `n` pixels from band index `start` (a span of
/// the next row) to be brought into the cache.
#[inline(always)]
fn prefetch_span(t: &BandTarget, start: usize, n: usize) {
    #[cfg(target_arch = "x86_64")]
    if start + n <= t.color.len() {
        use core::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        let c = t.color[start..].as_ptr() as *const i8;
        let d = t.depth.get(start..).map(|d| d.as_ptr() as *const i8);
        // One prefetch per 64-byte line (16 pixels) of each buffer.
        let mut off = 0;
        while off < 4 * n {
            // SAFETY: the addresses lie within the band's rows (`start + n` is within them);
            // a prefetch reads nothing and never faults.
            unsafe {
                _mm_prefetch::<_MM_HINT_T0>(c.add(off));
                if let Some(d) = d {
                    _mm_prefetch::<_MM_HINT_T0>(d.add(off));
                }
            }
            off += 64;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (t, start, n);
}

/// The lane mask of the first `n` lanes.
#[inline(always)]
fn first_lanes<const L: usize>(n: usize) -> [u32; L] {
    let mut live = [0u32; L];
    for i in 0..L {
        live[i] = if i < n { u32::MAX } else { 0 };
    }
    live
}

#[derive(Clone, Copy, Default)]
enum EdgeKind {
    /// dcdx > 0: covered x ≤ q.
    Right,
    /// dcdx < 0: covered x ≥ q + 1.
    Left,
    /// dcdx = 0: the whole row is outside when q < 0.
    #[default]
    Horizontal,
}

/// One edge's limit on the covered x of successive `rows`, walked exactly in integers: two
/// floor divisions per primitive and tile (one for a single row), then additions per row (instead of a division
/// per edge per row).
///
/// With `E(x, y) = e_y − dcdx·x`, `e_y = c + dcdy·y`, the pixel is inside when `E > 0`:
/// - dcdx > 0: x ≤ floor((e_y − 1) / dcdx);
/// - dcdx < 0 (k = −dcdx): x ≥ floor(−e_y / k) + 1;
/// - dcdx = 0: e_y − 1 ≥ 0.
///
/// Each is `q = floor(num / d)` with `num` growing by `step` per row, kept as `q·d + rem`
/// with 0 ≤ rem < d; one row on, `num + step = (q + sq)·d + (rem + sr)` where
/// `step = sq·d + sr`, and `rem + sr < 2d` needs at most one carry.
#[derive(Clone, Copy, Default)]
struct EdgeWalk {
    kind: EdgeKind,
    q: i64,
    rem: i64,
    d: i64,
    sq: i64,
    sr: i64,
}

impl EdgeWalk {
    #[inline(always)]
    fn new(p: &crate::fixed::Plane, y0: i32, rows: i32) -> EdgeWalk {
        let e = p.at_row(y0);
        let (kind, num, d, step) = if p.dcdx > 0 {
            (EdgeKind::Right, e - 1, p.dcdx, p.dcdy)
        } else if p.dcdx < 0 {
            (EdgeKind::Left, -e, -p.dcdx, -p.dcdy)
        } else {
            (EdgeKind::Horizontal, e - 1, 1, p.dcdy)
        };
        let inv_d = 1.0 / d as f64;
        let q = floor_div_by(num, d, inv_d);
        // One-row spans (most rows of tiny triangles in a tile) never step.
        let sq = if rows > 1 { floor_div_by(step, d, inv_d) } else { 0 };
        let sr = if rows > 1 { step - sq * d } else { 0 };
        EdgeWalk { kind, q, rem: num - q * d, d, sq, sr }
    }

    #[inline(always)]
    fn next_row(&mut self) {
        self.q += self.sq;
        self.rem += self.sr;
        if self.rem >= self.d {
            self.rem -= self.d;
            self.q += 1;
        }
    }
}

/// The first `s.len()` (≤ L) values of `s`, the other lanes zero; a vector load when
/// `s` has L values.
#[inline(always)]
fn load_lanes<const L: usize>(s: &[u32]) -> [u32; L] {
    if let Ok(full) = <&[u32; L]>::try_from(s) {
        return *full;
    }
    let mut a = [0u32; L];
    a[..s.len()].copy_from_slice(s);
    a
}

#[inline(always)]
fn store_lanes<const L: usize>(s: &mut [u32], a: &[u32; L]) {
    if let Ok(full) = <&mut [u32; L]>::try_from(&mut *s) {
        *full = *a;
        return;
    }
    let n = s.len();
    s.copy_from_slice(&a[..n]);
}

#[inline(always)]
fn load_pixels<const L: usize>(s: &[[u8; 4]]) -> [u32; L] {
    if let Ok(full) = <&[[u8; 4]; L]>::try_from(s) {
        return full.map(pack);
    }
    let mut a = [0u32; L];
    for (o, &px) in a.iter_mut().zip(s) {
        *o = pack(px);
    }
    a
}

#[inline(always)]
fn store_pixels<const L: usize>(s: &mut [[u8; 4]], a: &[u32; L]) {
    if let Ok(full) = <&mut [[u8; 4]; L]>::try_from(&mut *s) {
        *full = a.map(u32::to_le_bytes);
        return;
    }
    for (px, &v) in s.iter_mut().zip(a) {
        *px = v.to_le_bytes();
    }
}

/// Attribute `k` at the L pixel centres `xs` of row `fy`.
#[inline(always)]
fn plane<A: MulAdd, const L: usize, const N: usize>(ip: &Planes<N>, k: usize, xs: &[f32; L], fy: f32) -> [f32; L] {
    let mut v = [0.0f32; L];
    for i in 0..L {
        v[i] = ip.at::<A>(k, xs[i], fy);
    }
    v
}

/// The span shader of one arithmetic ([`HardFma`] or [`SoftFma`]), compiled once per lane
/// count and called, not inlined, from every coverage path: inlined, its stages (colours,
/// fog, the alpha test, the depth test, every blend) were copied into each of some 30
/// coverage variants per arithmetic, and the test build of this crate took 15 minutes. A
/// call per span of up to 16 pixels costs nothing measurable.
pub(crate) trait SpanArith: MulAdd + Sized {
    fn shade_span<const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, live: [u32; L], x0: f32, fy: f32);
}

impl SpanArith for HardFma {
    #[inline(always)]
    fn shade_span<const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, live: [u32; L], x0: f32, fy: f32) {
        #[cfg(target_arch = "x86_64")]
        {
            #[inline(never)]
            #[target_feature(enable = "avx2,fma")]
            fn shade_fma<const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, live: [u32; L], x0: f32, fy: f32) {
                shade_span::<HardFma, L>(t, s, start, live, x0, fy)
            }
            // SAFETY: the HardFma kernels run only under `run_tile_fma`, whose Avx2Token
            // proves that the CPU has AVX2 and FMA.
            unsafe { shade_fma::<L>(t, s, start, live, x0, fy) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        shade_span::<HardFma, L>(t, s, start, live, x0, fy)
    }
}

impl SpanArith for SoftFma {
    #[inline(always)]
    fn shade_span<const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, live: [u32; L], x0: f32, fy: f32) {
        #[inline(never)]
        fn shade_portable<const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, live: [u32; L], x0: f32, fy: f32) {
            shade_span::<SoftFma, L>(t, s, start, live, x0, fy)
        }
        shade_portable::<L>(t, s, start, live, x0, fy)
    }
}

/// Shade the `live` ones of the L pixels from `start` (rasterizer x = `x0`, row `fy`).
#[inline(always)]
fn shade_span<A: MulAdd, const L: usize>(t: &mut BandTarget, s: &PrimShader, start: usize, mut live: [u32; L], x0: f32, fy: f32) {
    let mut xs = [0.0f32; L];
    for i in 0..L {
        xs[i] = x0 + i as f32;
    }
    // §3.5.2: the polygon stipple discards fragments at rasterization, before every test.
    if let Some(pattern) = s.stipple {
        let gl_row = t.height - 1 - fy as i32;
        let bits = pattern[(gl_row & 31) as usize];
        for i in 0..L {
            let x = x0 as i32 + i as i32;
            live[i] &= if bits >> (x & 31) & 1 != 0 { u32::MAX } else { 0 };
        }
        if live.iter().fold(0, |a, &m| a | m) == 0 {
            return;
        }
    }
    // §4.1.4: the alpha test comes before the depth test, so its fragments' colours first.
    let mut tested = None;
    if let Some((func, reference)) = s.state.alpha_test {
        let src = fragment_colors::<A, L>(s, &xs, fy);
        let mut alpha = [0u32; L];
        for i in 0..L {
            alpha[i] = src[i] >> 24;
        }
        compare(&mut live, &alpha, &[reference as u32; L], func);
        if live.iter().fold(0, |a, &m| a | m) == 0 {
            return;
        }
        tested = Some(src);
    }
    if let Some((func, write)) = s.depth {
        // All L lanes are read and written back when the band has them (lanes past the span
        // keep their values: the band belongs to this thread alone), so that the loads and
        // stores are fixed-size vector moves, not memcpy calls.
        let end = (start + L).min(t.depth.len());
        let stored = &mut t.depth[start..end];
        let old = load_lanes(stored);
        let mut zf = plane::<A, L, 6>(s.ip, Z, &xs, fy);
        // The polygon offset after interpolation, as llvmpipe's fragment shader adds it.
        if s.z_offset != 0.0 {
            for v in &mut zf {
                *v += s.z_offset;
            }
        }
        let mut z = [0u32; L];
        // One loop per depth format and per function: no dispatch inside the pixel loop.
        match s.depth_bits {
            16 => (0..L).for_each(|i| z[i] = depth_to_unorm(zf[i], 16)),
            24 => (0..L).for_each(|i| z[i] = depth_to_unorm(zf[i], 24)),
            bits => (0..L).for_each(|i| z[i] = depth_to_unorm(zf[i], bits)),
        }
        compare(&mut live, &z, &old, func);
        if write {
            let mut new = [0u32; L];
            for i in 0..L {
                new[i] = (z[i] & live[i]) | (old[i] & !live[i]);
            }
            store_lanes(stored, &new);
        }
        if live.iter().fold(0, |a, &m| a | m) == 0 || s.mask == 0 {
            return;
        }
    }
    let mut src = match tested {
        Some(src) => src,
        None => fragment_colors::<A, L>(s, &xs, fy),
    };
    let end = (start + L).min(t.color.len());
    let dst = &mut t.color[start..end];
    let old = load_pixels(dst);
    if let Some(b) = &s.state.blend {
        src = blend_span(&src, &old, b);
    }
    let mut out = [0u32; L];
    for i in 0..L {
        let m = live[i] & s.mask;
        out[i] = (src[i] & m) | (old[i] & !m);
    }
    store_pixels(dst, &out);
}

/// `live` kept where `value func reference` holds, lane by lane (the depth and alpha tests).
#[inline(always)]
fn compare<const L: usize>(live: &mut [u32; L], value: &[u32; L], reference: &[u32; L], func: DepthFunc) {
    // One loop per function: no dispatch inside the pixel loop.
    match func {
        DepthFunc::Never => *live = [0; L],
        DepthFunc::Less => depth_pass(live, value, reference, |a, b| a < b),
        DepthFunc::Equal => depth_pass(live, value, reference, |a, b| a == b),
        DepthFunc::Lequal => depth_pass(live, value, reference, |a, b| a <= b),
        DepthFunc::Greater => depth_pass(live, value, reference, |a, b| a > b),
        DepthFunc::Notequal => depth_pass(live, value, reference, |a, b| a != b),
        DepthFunc::Gequal => depth_pass(live, value, reference, |a, b| a >= b),
        DepthFunc::Always => {}
    }
}

/// The fragments' colours, packed RGBA8: the constant one, or the perspective-correct planes
/// with the colour sum and fog.
#[inline(always)]
fn fragment_colors<A: MulAdd, const L: usize>(s: &PrimShader, xs: &[f32; L], fy: f32) -> [u32; L] {
    let mut src = [0u32; L];
    match s.color {
        SpanColor::Constant(c) => src = [c; L],
        SpanColor::Perspective(sum) => {
            let w = plane::<A, L, 6>(s.ip, W, xs, fy);
            let mut oow = [0.0f32; L];
            for i in 0..L {
                oow[i] = 1.0 / w[i];
            }
            // §3.10: the fog factor of each fragment's perspective-correct fog coordinate.
            let fog = match (&s.state.fog, sum) {
                (Some(fog), Sum::Planes(sp)) => {
                    let c = plane::<A, L, 4>(sp, 3, xs, fy);
                    let mut f = [0.0f32; L];
                    for i in 0..L {
                        f[i] = fog.factor(c[i] * oow[i]);
                    }
                    Some((fog, f))
                }
                _ => None,
            };
            let fog = fog.as_ref().map(|(fog, f)| (*fog, f));
            let r = shade_channel::<A, L>(s.ip, 0, xs, fy, &oow, sum, fog);
            let g = shade_channel::<A, L>(s.ip, 1, xs, fy, &oow, sum, fog);
            let b = shade_channel::<A, L>(s.ip, 2, xs, fy, &oow, sum, fog);
            let a = shade_channel::<A, L>(s.ip, 3, xs, fy, &oow, Sum::None, None);
            for i in 0..L {
                src[i] = r[i] | g[i] << 8 | b[i] << 16 | a[i] << 24;
            }
        }
    }
    src
}

/// Colour channel `ch` (0..4) of the span as unorm8 in 32-bit lanes: the perspective-correct
/// primary colour, plus the secondary one's term `sum` (colour sum, §3.9), then fogged with
/// the lanes' factors when `fog` (§3.10).
#[inline(always)]
fn shade_channel<A: MulAdd, const L: usize>(
    ip: &Interp,
    ch: usize,
    xs: &[f32; L],
    fy: f32,
    oow: &[f32; L],
    sum: Sum,
    fog: Option<(&Fog, &[f32; L])>,
) -> [u32; L] {
    let c = plane::<A, L, 6>(ip, COLOR + ch, xs, fy);
    let mut v = [0.0f32; L];
    for i in 0..L {
        v[i] = c[i] * oow[i];
    }
    match sum {
        Sum::None => {}
        Sum::Bias(bias) => {
            for i in 0..L {
                v[i] += bias * oow[i];
            }
        }
        Sum::Planes(sp) => {
            let c2 = plane::<A, L, 4>(sp, ch, xs, fy);
            for i in 0..L {
                v[i] += c2[i] * oow[i];
            }
        }
    }
    if let Some((fog, f)) = fog {
        for i in 0..L {
            v[i] = fog.blend(f[i], ch, v[i]);
        }
    }
    v.map(color_to_unorm8_bits)
}

#[inline(always)]
fn depth_pass<const L: usize>(live: &mut [u32; L], z: &[u32; L], stored: &[u32; L], pass: impl Fn(u32, u32) -> bool) {
    for i in 0..L {
        live[i] &= if pass(z[i], stored[i]) { u32::MAX } else { 0 };
    }
}

/// Channel `ch` of L packed pixels.
#[inline(always)]
fn channel<const L: usize>(p: &[u32; L], ch: usize) -> [u32; L] {
    let mut c = [0u32; L];
    for i in 0..L {
        c[i] = (p[i] >> (8 * ch)) & 0xff;
    }
    c
}

/// a·b/255 rounded to nearest for 8-bit a, b: the arithmetic of
/// [`crate::fragment::mul_norm8`] (llvmpipe's lp_build_mul_norm) in 32-bit lanes.
#[inline(always)]
fn mul_norm(a: u32, b: u32) -> u32 {
    let t = a * b;
    (t + (t >> 8) + 0x80) >> 8
}

/// Blend L packed source colours with `dst`: the 8-bit arithmetic of
/// [`crate::fragment::blend`], one channel at a time.
#[inline(always)]
pub(crate) fn blend_span<const L: usize>(src: &[u32; L], dst: &[u32; L], b: &Blend) -> [u32; L] {
    let (sa, da) = (channel(src, 3), channel(dst, 3));
    let mut out = [0u32; L];
    for ch in 0..4 {
        let (sf, df, eq) = if ch == 3 { (b.src_alpha, b.dst_alpha, b.equation_alpha) } else { (b.src_rgb, b.dst_rgb, b.equation_rgb) };
        let (s, d) = (channel(src, ch), channel(dst, ch));
        let constants = (b.color[ch] as u32, b.color[3] as u32);
        let fs = blend_factor(sf, &s, &d, &sa, &da, ch == 3, constants);
        let fd = blend_factor(df, &s, &d, &sa, &da, ch == 3, constants);
        for i in 0..L {
            let v = combine(eq, mul_norm(s[i], fs[i]), mul_norm(d[i], fd[i]), s[i], d[i]);
            out[i] |= v << (8 * ch);
        }
    }
    out
}

/// The 8-bit blend factor of one channel for L pixels; `(constant, constant_alpha)`: the
/// channel's and the alpha of the blend colour.
#[inline(always)]
fn blend_factor<const L: usize>(
    f: BlendFactor,
    s: &[u32; L],
    d: &[u32; L],
    sa: &[u32; L],
    da: &[u32; L],
    alpha: bool,
    (constant, constant_alpha): (u32, u32),
) -> [u32; L] {
    let inv = |x: &[u32; L]| x.map(|v| 255 - v);
    match f {
        BlendFactor::Zero => [0; L],
        BlendFactor::One => [255; L],
        BlendFactor::SrcColor => *s,
        BlendFactor::OneMinusSrcColor => inv(s),
        BlendFactor::DstColor => *d,
        BlendFactor::OneMinusDstColor => inv(d),
        BlendFactor::SrcAlpha => *sa,
        BlendFactor::OneMinusSrcAlpha => inv(sa),
        BlendFactor::DstAlpha => *da,
        BlendFactor::OneMinusDstAlpha => inv(da),
        // §4.1.8: min(As, 1 − Ad) for RGB, 1 for alpha.
        BlendFactor::SrcAlphaSaturate if alpha => [255; L],
        BlendFactor::SrcAlphaSaturate => {
            let mut out = [0u32; L];
            for i in 0..L {
                out[i] = sa[i].min(255 - da[i]);
            }
            out
        }
        BlendFactor::ConstantColor => [constant; L],
        BlendFactor::OneMinusConstantColor => [255 - constant; L],
        BlendFactor::ConstantAlpha => [constant_alpha; L],
        BlendFactor::OneMinusConstantAlpha => [255 - constant_alpha; L],
    }
}

fn intersect(a: Rect, b: Rect) -> Option<Rect> {
    let r = Rect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RasterVertex;
    use crate::test_rng::xorshift;
    use crate::fixed::floor_div;
    use crate::command::Command;
    use glam::Vec4;
    use glimmer_framebuffer::Framebuffer;

    /// Set-up primitives are small enough to be moved without memcpy calls.
    #[test]
    fn records_fit_128_bytes() {
        assert!(std::mem::size_of::<Op>() <= 128, "Op is {} bytes", std::mem::size_of::<Op>());
        assert!(std::mem::size_of::<Command>() <= 128, "Command is {} bytes", std::mem::size_of::<Command>());
    }

    /// What binning reads of a primitive (box, state, shape) lies in the first cache line
    /// of its 64-byte-aligned operation record.
    #[test]
    fn binning_fields_in_first_cache_line() {
        assert_eq!((std::mem::size_of::<Op>(), std::mem::align_of::<Op>()), (128, 64));
        let r = Rect { x0: 0, y0: 0, x1: 0, y1: 0 };
        let op = Op::Prim(Prim::new(Shape::Box, [[0; 2]; 3], r, Interp::constant([0.0; 6]), 0, PrimColor::Constant(0)));
        let Op::Prim(p) = &op else { panic!("not a primitive") };
        let base = &op as *const Op as usize;
        let field_end = |f: usize, size: usize| f - base + size;
        assert!(field_end(&p.bbox as *const Rect as usize, 16) <= 64);
        assert!(field_end(&p.state as *const u32 as usize, 4) <= 64);
        assert!(field_end(&p.shape as *const Shape as usize, 1) <= 64);
    }

    /// An operation record holds its primitive at offset 0, with no tag before it (the
    /// variant lives in the shape byte's unused values): setup's result is stored as it is.
    #[test]
    fn primitive_starts_its_record() {
        assert_eq!(std::mem::size_of::<Prim>(), 128);
        let r = Rect { x0: 1, y0: 2, x1: 3, y1: 4 };
        let op = Op::Prim(Prim::new(Shape::Triangle, [[0; 2]; 3], r, Interp::constant([0.0; 6]), 7, PrimColor::Constant(0)));
        let Op::Prim(p) = &op else { panic!("not a primitive") };
        assert_eq!(p as *const Prim as usize, &op as *const Op as usize);
    }

    proptest::proptest! {
        /// Walking an edge row by row gives the floor divisions of every row exactly.
        #[test]
        fn edge_walk_matches_division_per_row(c in -(1i64 << 50)..(1i64 << 50), dx in -(1i64 << 30)..(1i64 << 30), dy in -(1i64 << 30)..(1i64 << 30), y0 in 0i32..4000) {
            let p = crate::fixed::Plane { c, dcdx: dx, dcdy: dy };
            let mut w = EdgeWalk::new(&p, y0, 70);
            for y in y0..y0 + 70 {
                let e = p.at_row(y);
                let q = if dx > 0 { floor_div(e - 1, dx) } else if dx < 0 { floor_div(-e, -dx) } else { e - 1 };
                proptest::prop_assert_eq!(w.q, q);
                w.next_row();
            }
        }
    }

    /// The arithmetic a test draws with: the kernels' two roots.
    #[derive(Clone, Copy, PartialEq, Eq, Debug)]
    enum Root {
        /// [`run_tile_fma`] where the CPU has AVX2 and FMA, else [`run_tile_portable`] (whose
        /// f64 products round as FMA does).
        Fma,
        /// [`run_tile_portable`].
        Portable,
    }

    /// Draw `ops` into a fresh 64×64 framebuffer (one band) from `root` with `kernels`, as
    /// four 32×32 tiles (so that primitives straddle tile edges).
    fn draw(ops: &[Op], states: &[FragmentState], root: Root, kernels: Kernels) -> Framebuffer {
        draw_into(ops, states, root, kernels, 64, 24)
    }

    /// [`draw`] into a `width`×64 framebuffer with `depth_bits` of depth.
    fn draw_into(ops: &[Op], states: &[FragmentState], root: Root, kernels: Kernels, width: u32, depth_bits: u32) -> Framebuffer {
        let mut fb = Framebuffer::new(width, 64, depth_bits).unwrap();
        let shaders: Vec<StateShader> = states.iter().map(|st| StateShader::new(st, width as i32, 64, depth_bits)).collect();
        let (color, depth) = fb.color_and_depth_mut();
        let mut t = BandTarget { color, depth, width: width as usize, height: 64, depth_bits, gl_row0: 0 };
        let list: Vec<u32> = (0..ops.len() as u32).filter(|&i| matches!(ops[i as usize], Op::Prim(_))).collect();
        for (x0, y0) in [(0, 0), (32, 0), (0, 32), (32, 32)] {
            let tile = Rect { x0, y0, x1: (x0 + 31).min(width as i32 - 1), y1: y0 + 31 };
            #[cfg(target_arch = "x86_64")]
            if root == Root::Fma
                && let Some(token) = Kernels::fastest().avx2()
            {
                run_tile_fma(&mut t, tile, &list, ops, &shaders, kernels, token);
                continue;
            }
            let _ = root;
            run_tile_portable(&mut t, tile, &list, ops, &shaders, kernels);
        }
        fb
    }

    /// Set up `commands` as the scene does.
    fn set_up(commands: &[Command], states: &[FragmentState]) -> Vec<Op> {
        (0..commands.len()).map(|i| crate::scene::setup_command(commands, i, states)).collect()
    }

    /// A random vertex near (cx, cy) within `size` pixels, with a random secondary colour
    /// (zero with `zero_secondary`) and a random fog coordinate from 0 to 1.5.
    fn random_vertex(rnd: &mut impl FnMut() -> f32, cx: f32, cy: f32, size: f32, zero_secondary: bool) -> RasterVertex {
        let s = if zero_secondary { 0.0 } else { 0.3 };
        RasterVertex {
            position: Vec4::new(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 0.2 + rnd()),
            primary: Vec4::new(rnd(), rnd(), rnd(), rnd()),
            secondary: Vec4::new(rnd() * s, rnd() * s, rnd() * s, rnd() * 1.5),
        }
    }

    /// `n` random triangles (85 %) and lines anywhere in and around four 32×32 tiles, cycling
    /// through `states`, `size(rnd)` pixels across, a third with their vertices on the
    /// half-pixel grid, with zero secondary colours at a share of `zero_share`, some
    /// triangles drawn twice; each followed by its secondary-colour command when it needs
    /// one.
    fn random_commands(states: &[FragmentState], seed: u32, n: usize, size: impl Fn(&mut dyn FnMut() -> f32) -> f32, zero_share: f32) -> Vec<Command> {
        let mut rnd = xorshift(seed);
        let mut commands = Vec::new();
        for i in 0..n {
            let (state, st) = (i % states.len(), &states[i % states.len()]);
            let size = size(&mut rnd);
            let (cx, cy) = (rnd() * 72.0 - 4.0, rnd() * 72.0 - 4.0);
            let zero = rnd() < zero_share;
            // A third on the half-pixel grid: horizontal and vertical edges, vertices on pixel
            // centres and edges through them (the fill convention's cases).
            let on_grid = rnd() < 0.33;
            let grid = |mut v: RasterVertex| {
                if on_grid {
                    v.position.x = (v.position.x * 2.0).round() / 2.0;
                    v.position.y = (v.position.y * 2.0).round() / 2.0;
                }
                v
            };
            if rnd() < 0.85 {
                let v: [RasterVertex; 3] = std::array::from_fn(|_| grid(random_vertex(&mut rnd, cx, cy, size, zero)));
                let (c, s) = Command::triangle(st, state as u32, &v);
                commands.push(c);
                commands.extend(s);
                // Some drawn again in other colours: the same depths, which GL_LEQUAL and
                // GL_EQUAL let through and GL_LESS does not (a second pass).
                if rnd() < 0.15 {
                    let again = v.map(|mut v| {
                        v.primary = Vec4::ONE - v.primary;
                        v
                    });
                    let (c, s) = Command::triangle(st, state as u32, &again);
                    commands.push(c);
                    commands.extend(s);
                }
            } else {
                let v: [RasterVertex; 2] = std::array::from_fn(|_| grid(random_vertex(&mut rnd, cx, cy, size, zero)));
                let (c, s) = Command::line(st, state as u32, &v, 1.0 + (rnd() * 3.0).floor());
                commands.push(c);
                commands.extend(s);
            }
        }
        commands
    }

    /// Fragment states for the kernel tests: depth functions, colour sum, blending, flat,
    /// polygon offset.
    fn test_states() -> Vec<FragmentState> {
        vec![
            FragmentState { depth_test: true, depth_func: DepthFunc::Lequal, color_sum: true, ..Default::default() },
            FragmentState {
                depth_test: true,
                blend: Some(Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                ..Default::default()
            },
            FragmentState { depth_test: true, depth_func: DepthFunc::Greater, color_sum: true, flat: true, ..Default::default() },
            FragmentState {
                depth_test: true,
                depth_func: DepthFunc::Less,
                blend: Some(Blend::func(BlendFactor::One, BlendFactor::One)),
                color_sum: true,
                polygon_offset: Some([-1.5, 2.0e-5]),
                ..Default::default()
            },
            // No depth test (a pixel drawn twice shows) and a scissor box cutting
            // primitives (pixels outside it must stay untouched).
            FragmentState {
                blend: Some(Blend::func(BlendFactor::One, BlendFactor::One)),
                scissor: Some(crate::ScissorBox { x: 5, y: 7, width: 40, height: 50 }),
                ..Default::default()
            },
        ]
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 64, ..Default::default() })]

        /// The small-box path (lane masks over aligned quads) draws exactly what the span
        /// walk draws: random small triangles and lines (0.3 to 14 pixels) anywhere in and
        /// around four 32×32 tiles, with depth tests, blending, colour sum (zero and
        /// non-zero secondary colours) and flat shading.
        #[test]
        fn small_path_matches_span_walk(seed in 1u32.., n in 20usize..300) {
            let states = test_states();
            let commands = random_commands(&states, seed, n, |rnd| 0.3 + rnd() * 14.0, 0.5);
            let ops = set_up(&commands, &states);
            let small = draw(&ops, &states, Root::Fma, Kernels::Portable);
            let walk = draw(&ops, &states, Root::Fma, Kernels::SpanWalkOnly);
            proptest::prop_assert!(small.color().iter().any(|&p| p != [0; 4]));
            proptest::prop_assert!(small == walk, "the small-box path and the span walk differ");
        }
    }

    /// Fragment states for the AVX2 kernels: depth functions and writes, flat shading, colour
    /// masks, scissor, blend factors.
    fn block_states() -> Vec<FragmentState> {
        let depth = |depth_func, depth_write| FragmentState { depth_test: true, depth_func, depth_write, color_sum: true, ..Default::default() };
        let mut states: Vec<FragmentState> = [
            DepthFunc::Less,
            DepthFunc::Lequal,
            DepthFunc::Greater,
            DepthFunc::Gequal,
            DepthFunc::Equal,
            DepthFunc::Notequal,
            DepthFunc::Always,
        ]
        .into_iter()
        .map(|f| depth(f, true))
        .collect();
        states.push(depth(DepthFunc::Less, false));
        states.push(FragmentState { flat: true, ..depth(DepthFunc::Lequal, true) });
        states.push(FragmentState { color_mask: [true, false, true, false], ..depth(DepthFunc::Less, true) });
        states.push(FragmentState { color_mask: [false; 4], ..depth(DepthFunc::Less, true) });
        // Polygon offsets (added to every depth after interpolation, by every kernel).
        states.push(FragmentState { polygon_offset: Some([2.5, -3.0e-4]), ..depth(DepthFunc::Lequal, true) });
        states.push(FragmentState { polygon_offset: Some([-40.0, 1.0e-3]), ..depth(DepthFunc::Greater, true) });
        // No depth test, no colour sum, a scissor box.
        states.push(FragmentState { scissor: Some(crate::ScissorBox { x: 3, y: 9, width: 41, height: 44 }), ..Default::default() });
        // Blending, every factor on one side or the other.
        for (sf, df) in [
            (BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha),
            (BlendFactor::One, BlendFactor::One),
            (BlendFactor::DstColor, BlendFactor::Zero),
            (BlendFactor::SrcAlphaSaturate, BlendFactor::OneMinusSrcColor),
            (BlendFactor::OneMinusDstAlpha, BlendFactor::DstAlpha),
            (BlendFactor::SrcColor, BlendFactor::OneMinusDstColor),
        ] {
            states.push(FragmentState { blend: Some(Blend::func(sf, df)), ..depth(DepthFunc::Lequal, true) });
        }
        states.push(FragmentState { blend: Some(Blend::func(BlendFactor::One, BlendFactor::OneMinusSrcAlpha)), ..Default::default() });
        // The blends only the portable kernel does (the vector kernels decline them): other
        // equations, separate factors, the constant colour.
        use glimmer_state::BlendEquation;
        let constant = Blend::func(BlendFactor::ConstantColor, BlendFactor::OneMinusConstantAlpha).with_color([0.2, 0.5, 0.9, 0.35]);
        states.push(FragmentState { blend: Some(constant), ..depth(DepthFunc::Lequal, true) });
        let separate = Blend {
            src_alpha: BlendFactor::One,
            dst_alpha: BlendFactor::DstAlpha,
            equation_rgb: BlendEquation::ReverseSubtract,
            equation_alpha: BlendEquation::Max,
            ..Blend::func(BlendFactor::SrcAlpha, BlendFactor::One)
        };
        states.push(FragmentState { blend: Some(separate), ..depth(DepthFunc::Less, true) });
        let min = Blend { equation_rgb: BlendEquation::Min, equation_alpha: BlendEquation::Subtract, ..constant };
        states.push(FragmentState { blend: Some(min), ..Default::default() });
        // Fog (the AVX2 kernels' fog stage, the portable one where its 2^t is not fused),
        // smooth and flat, with and without colour sum, blended; densities and ranges that
        // take the factors through (0, 1) and past both ends of the clamp over the depths.
        use glimmer_state::FogMode;
        let fog = |mode, density| Some(Fog::new(mode, density, 0.1, 0.9, [0.6, 0.7, 0.8]));
        states.push(FragmentState { fog: fog(FogMode::Linear, 0.7), ..depth(DepthFunc::Lequal, true) });
        states.push(FragmentState { fog: fog(FogMode::Exp, 0.7), color_sum: true, ..depth(DepthFunc::Less, true) });
        states.push(FragmentState { fog: fog(FogMode::Exp2, 2.5), flat: true, ..Default::default() });
        let blended = Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
        states.push(FragmentState { fog: fog(FogMode::Exp2, 0.9), blend: Some(blended), ..depth(DepthFunc::Lequal, true) });
        let unfused = Fog { fused: false, ..Fog::new(FogMode::Exp, 1.3, 0.1, 0.9, [0.2, 0.9, 0.4]) };
        states.push(FragmentState { fog: Some(unfused), color_sum: true, ..depth(DepthFunc::Less, true) });
        // The polygon stipple (portable kernel only; triangles only, lines keep every
        // fragment), anchored at the window's bottom row.
        let pattern: [u32; 32] = std::array::from_fn(|r| 0x0ff0_3c3c_u32.rotate_left(3 * r as u32) ^ (r as u32 * 0x0101_0101));
        states.push(FragmentState { polygon_stipple: Some(pattern), ..depth(DepthFunc::Less, true) });
        states.push(FragmentState { polygon_stipple: Some(pattern), flat: true, blend: Some(Blend::func(BlendFactor::One, BlendFactor::One)), ..Default::default() });
        // The alpha test (portable kernel only), before the depth test.
        states.push(FragmentState { alpha_test: Some((DepthFunc::Greater, 128)), ..depth(DepthFunc::Less, true) });
        states.push(FragmentState { alpha_test: Some((DepthFunc::Lequal, 77)), flat: true, ..depth(DepthFunc::Lequal, true) });
        states
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 64, ..Default::default() })]

        /// The AVX2 kernels (4×2 blocks for small boxes, rows of 8 for the span walk) draw
        /// exactly what the portable span walk and lane-mask path draw: random triangles and
        /// lines (0.3 to 80 pixels) with every depth function, depth writes on and off, 16-
        /// and 24-bit depth, flat and smooth colours, colour sum with zero and non-zero
        /// secondary colours, colour masks, every blend factor, a scissor box, and a
        /// framebuffer 61 pixels wide (quads past its right edge declined).
        #[test]
        fn avx2_kernels_match_span_walk(seed in 1u32.., n in 80usize..300, depth_bits in proptest::sample::select(vec![16u32, 24]), width in proptest::sample::select(vec![61u32, 64])) {
            let avx2 = Kernels::fastest().without_avx512();
            if avx2 == Kernels::Portable {
                eprintln!("no AVX2 and FMA on this CPU: the AVX2 kernels are not used here");
                return Ok(());
            }
            let states = block_states();
            // Mostly small boxes (the block kernel), some long spans (the row kernel).
            let size = |rnd: &mut dyn FnMut() -> f32| if rnd() < 0.75 { 0.3 + rnd() * 24.0 } else { 20.0 + rnd() * 60.0 };
            let commands = random_commands(&states, seed, n, size, 0.7);
            let ops = set_up(&commands, &states);
            let blocks = draw_into(&ops, &states, Root::Fma, avx2, width, depth_bits);
            let lanes = draw_into(&ops, &states, Root::Fma, Kernels::Portable, width, depth_bits);
            let walk = draw_into(&ops, &states, Root::Fma, Kernels::SpanWalkOnly, width, depth_bits);
            proptest::prop_assert!(blocks.color().iter().filter(|&&p| p != [0; 4]).count() > 20);
            proptest::prop_assert!(lanes == walk, "the lane-mask path and the span walk differ");
            proptest::prop_assert!(blocks == walk, "the AVX2 kernels and the portable span walk differ");
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 64, ..Default::default() })]

        /// The AVX-512 kernels (4×4 blocks for small triangles, rows of 16 for the span walk)
        /// draw exactly what the portable span walk draws, and what the AVX2 kernels draw, on
        /// the AVX2 test's states (what they decline, blending and secondary colours, goes to
        /// the AVX2 kernels): random triangles, most of 0.3 to 16 pixels, so that boxes end
        /// in every row of a block and start in every column of a quad, the others up to 56
        /// pixels (spans of every length and start), on 16- and 24-bit depth and a
        /// framebuffer 61 pixels wide.
        #[cfg(target_arch = "x86_64")]
        #[test]
        fn avx512_kernels_match_span_walk(seed in 1u32.., n in 80usize..300, depth_bits in proptest::sample::select(vec![16u32, 24]), width in proptest::sample::select(vec![61u32, 64])) {
            let avx512 = Kernels::fastest();
            if !matches!(avx512, Kernels::Avx512(..)) {
                eprintln!("no AVX-512 on this CPU: the AVX-512 kernel is not used here");
                return Ok(());
            }
            let states = block_states();
            let size = |rnd: &mut dyn FnMut() -> f32| if rnd() < 0.7 { 0.3 + rnd() * 16.0 } else { 16.0 + rnd() * 40.0 };
            let commands = random_commands(&states, seed, n, size, 0.7);
            let ops = set_up(&commands, &states);
            let blocks16 = draw_into(&ops, &states, Root::Fma, avx512, width, depth_bits);
            let blocks8 = draw_into(&ops, &states, Root::Fma, avx512.without_avx512(), width, depth_bits);
            let walk = draw_into(&ops, &states, Root::Fma, Kernels::SpanWalkOnly, width, depth_bits);
            proptest::prop_assert!(blocks16.color().iter().filter(|&&p| p != [0; 4]).count() > 20);
            proptest::prop_assert!(blocks16 == walk, "the AVX-512 kernels and the portable span walk differ");
            proptest::prop_assert!(blocks16 == blocks8, "the AVX-512 and AVX2 kernels differ");
        }
    }

    /// The portable kernel (fused multiply-adds computed in f64) draws exactly what the FMA
    /// kernel draws, on smooth perspective triangles, large and small, with depth test,
    /// blending and colour sum.
    #[test]
    fn portable_kernel_matches_fma_kernel() {
        let states = test_states();
        let mut rnd = xorshift(0x2545_f491);
        let mut commands = Vec::new();
        for i in 0..600 {
            let state = i % states.len();
            let (cx, cy, size) = if i % 2 == 0 { (32.0, 32.0, 80.0) } else { (rnd() * 64.0, rnd() * 64.0, 8.0) };
            let zero = i % 3 == 0;
            let v: [RasterVertex; 3] = std::array::from_fn(|_| random_vertex(&mut rnd, cx, cy, size, zero));
            let (c, s) = Command::triangle(&states[state], state as u32, &v);
            commands.push(c);
            commands.extend(s);
        }
        let ops = set_up(&commands, &states);
        assert!(ops.iter().filter(|o| matches!(o, Op::Prim(_))).count() > 500);
        assert!(ops.iter().filter(|o| matches!(o, Op::Secondary(_))).count() > 120);
        let soft = draw(&ops, &states, Root::Portable, Kernels::Portable);
        let hard = draw(&ops, &states, Root::Fma, Kernels::fastest());
        assert!(soft.color().iter().filter(|&&p| p != [0; 4]).count() > 3000);
        assert!(soft == hard, "the portable and FMA kernels differ");
    }
}
