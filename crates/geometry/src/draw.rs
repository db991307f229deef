//! The entry point: one lit batch of vertices in clip space → window-space primitives.

use glam::Vec4;
use glimmer_raster::{FragmentState, RasterVertex};
use glimmer_state::{Face, MAX_CLIP_PLANES, PolygonMode, PrimitiveMode, UserClipPlanes, VertexColors};

use crate::assembly::{
    Assembled, assemble, assemble_quad_strip_unclipped, assemble_quads_split_02,
};
use crate::clip::{
    ClipVertex, ClippedPolygon, clip_code, clip_line_with_user_planes, clip_triangle_with_user_planes, user_clip_code,
};
use crate::facing::{ZeroArea, facing, is_culled, signed_area2};
use crate::primitive_state::PrimitiveState;
use crate::sink::{DrawSink, PrimitiveSink};
use crate::viewport::Viewport;
#[cfg(target_arch = "x86_64")]
use crate::viewport::vertex_window_position;

/// Per-batch buffers (window positions and clip codes of every vertex), kept between draws
/// to avoid reallocating, and the user clip planes (clip coordinates) the codes were made with.
#[derive(Clone, Debug, Default)]
pub struct DrawScratch {
    window: Vec<Vec4>,
    /// Bits 0..6: the view-volume planes; bits 6..14: the user planes (see `clip`).
    codes: Vec<u16>,
    user_planes: [Vec4; MAX_CLIP_PLANES],
}

/// Draws one batch: assembles `mode` from the vertices (in order, or through `indices`),
/// clips, divides, maps to the viewport, decides facing, culls, applies the polygon mode and
/// flat shading, and hands the primitives to `sink`.
///
/// `clip` and `colors` are per vertex (already lit and clamped); `edge_flags` (None = all
/// true) too. Primitives that use an index past the vertex arrays are skipped.
#[allow(clippy::too_many_arguments)]
pub fn draw<S: PrimitiveSink>(
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    edge_flags: Option<&[bool]>,
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
    viewport: &Viewport,
    fragment: &FragmentState,
    sink: &mut S,
) {
    let mut scratch = DrawScratch::default();
    draw_with_scratch(
        &mut scratch,
        mode,
        clip,
        colors,
        edge_flags,
        indices,
        prim,
        viewport,
        fragment,
        sink,
    );
}

/// [`draw`] reusing the buffers of `scratch`.
#[allow(clippy::too_many_arguments)]
pub fn draw_with_scratch<S: PrimitiveSink>(
    scratch: &mut DrawScratch,
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    edge_flags: Option<&[bool]>,
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
    viewport: &Viewport,
    fragment: &FragmentState,
    sink: &mut S,
) {
    scratch.prepare(clip, viewport);
    draw_prepared(scratch, mode, clip, colors, edge_flags, indices, prim, viewport, fragment, sink);
}

impl DrawScratch {
    /// Compute the window positions and clip codes of `clip` under `viewport`, for one or
    /// more [`draw_prepared`] calls on (parts of the indices of) the same vertices.
    pub fn prepare(&mut self, clip: &[Vec4], viewport: &Viewport) {
        self.prepare_with_user_planes(clip, viewport, &UserClipPlanes::NONE);
    }

    /// [`DrawScratch::prepare`] that also clips against the enabled user planes of `user`,
    /// given in clip coordinates (§2.12; see `UserClipPlanes::to_clip_space`). With none
    /// enabled this is exactly `prepare`.
    pub fn prepare_with_user_planes(&mut self, clip: &[Vec4], viewport: &Viewport, user: &UserClipPlanes) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has the features `prepare_avx2` is compiled for (just detected).
            return unsafe { self.prepare_avx2(clip, viewport, user) };
        }
        self.prepare_inline(clip, viewport, user);
    }

    /// [`DrawScratch::prepare_with_user_planes`] compiled for AVX2 and FMA: the same IEEE
    /// operations (Rust fuses only the explicit `mul_add`, in every build), in three-operand
    /// instructions.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn prepare_avx2(&mut self, clip: &[Vec4], viewport: &Viewport, user: &UserClipPlanes) {
        if user.enabled != 0 {
            return self.prepare_inline(clip, viewport, user);
        }
        let whole = clip.len() / 8 * 8;
        self.window.clear();
        self.window.resize(whole, Vec4::ZERO);
        self.codes.clear();
        self.codes.resize(whole, 0);
        let (s, t) = viewport.scale_translate();
        for ((c, w), k) in clip.chunks_exact(8).zip(self.window.chunks_exact_mut(8)).zip(self.codes.chunks_exact_mut(8)) {
            // SAFETY: the CPU has AVX2 and FMA (the caller's promise); each chunk is 8 values.
            unsafe { prepare_eight(c.try_into().unwrap(), w.try_into().unwrap(), k.try_into().unwrap(), s, t) };
        }
        // The last (fewer than 8) vertices one by one.
        self.window.extend(clip[whole..].iter().map(|&c| vertex_window_position(c, s, t)));
        self.codes.extend(clip[whole..].iter().map(|&c| clip_code(c) as u16));
        self.user_planes = user.planes;
    }

    #[inline(always)]
    fn prepare_inline(&mut self, clip: &[Vec4], viewport: &Viewport, user: &UserClipPlanes) {
        let (s, t) = viewport.scale_translate();
        // `vertex_window_position` in vector form: the same roundings in the same order per
        // lane (x·oow, then one fused ·scale + translate), w replaced by oow.
        let (scale, translate) = (Vec4::new(s[0], s[1], s[2], 0.0), Vec4::new(t[0], t[1], t[2], 0.0));
        self.window.clear();
        self.window.extend(clip.iter().map(|&c| {
            let oow = 1.0 / c.w;
            let p = (c * oow).mul_add(scale, translate);
            Vec4::new(p.x, p.y, p.z, oow)
        }));
        self.codes.clear();
        if user.enabled == 0 {
            self.codes.extend(clip.iter().map(|&c| clip_code(c) as u16));
        } else {
            self.codes.extend(clip.iter().map(|&c| clip_code(c) as u16 | user_clip_code(c, user)));
        }
        self.user_planes = user.planes;
    }
}

/// Window positions and view-volume clip codes of 8 vertices (`DrawScratch::prepare`
/// without user planes), 8 lanes at a time: the vertices transposed into x, y, z, w vectors,
/// one division for the 8 1/w, the lane operations of `vertex_window_position` (x·oow, then
/// one fused ·scale + translate) and of `clip_code_scalar` (`!(x <= w)` true for NaN: the
/// unordered predicates), and transposed back. Per vertex the loop of `prepare_inline` took
/// a scalar division and, for glam's `mul_add` without SSE's FMA, three scalar multiply-adds
/// and the shuffles around them.
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn prepare_eight(clip: &[Vec4; 8], window: &mut [Vec4; 8], codes: &mut [u16; 8], s: [f32; 3], t: [f32; 3]) {
    use core::arch::x86_64::*;
    // SAFETY: unaligned loads and stores of the 32 floats of `clip` and `window`, and of the
    // 16 bytes of `codes`.
    unsafe {
        let src = clip.as_ptr().cast::<f32>();
        let a = [0, 8, 16, 24].map(|i| _mm256_loadu_ps(src.add(i)));
        // Lanes in vertex order 0, 2, 4, 6 | 1, 3, 5, 7.
        let (t0, t1) = (_mm256_unpacklo_ps(a[0], a[1]), _mm256_unpackhi_ps(a[0], a[1]));
        let (t2, t3) = (_mm256_unpacklo_ps(a[2], a[3]), _mm256_unpackhi_ps(a[2], a[3]));
        let x = _mm256_shuffle_ps::<0x44>(t0, t2);
        let y = _mm256_shuffle_ps::<0xee>(t0, t2);
        let z = _mm256_shuffle_ps::<0x44>(t1, t3);
        let w = _mm256_shuffle_ps::<0xee>(t1, t3);
        let oow = _mm256_div_ps(_mm256_set1_ps(1.0), w);
        let map = |v: __m256, k: usize| _mm256_fmadd_ps(_mm256_mul_ps(v, oow), _mm256_set1_ps(s[k]), _mm256_set1_ps(t[k]));
        let (wx, wy, wz) = (map(x, 0), map(y, 1), map(z, 2));
        let (u0, u1) = (_mm256_unpacklo_ps(wx, wy), _mm256_unpackhi_ps(wx, wy));
        let (u2, u3) = (_mm256_unpacklo_ps(wz, oow), _mm256_unpackhi_ps(wz, oow));
        let dst = window.as_mut_ptr().cast::<f32>();
        _mm256_storeu_ps(dst, _mm256_shuffle_ps::<0x44>(u0, u2));
        _mm256_storeu_ps(dst.add(8), _mm256_shuffle_ps::<0xee>(u0, u2));
        _mm256_storeu_ps(dst.add(16), _mm256_shuffle_ps::<0x44>(u1, u3));
        _mm256_storeu_ps(dst.add(24), _mm256_shuffle_ps::<0xee>(u1, u3));
        // clip_code_scalar's bits: 0 x > w, 1 x + w < 0, 2 y > w, 3 y + w < 0, 4 z + w < 0,
        // 5 z > w (each also set for NaN).
        let zero = _mm256_setzero_ps();
        let bit = |m: __m256, b: i32| _mm256_and_si256(_mm256_castps_si256(m), _mm256_set1_epi32(1 << b));
        let beyond = |v: __m256| _mm256_cmp_ps::<_CMP_NLE_UQ>(v, w);
        let behind = |v: __m256| _mm256_cmp_ps::<_CMP_NGE_UQ>(_mm256_add_ps(v, w), zero);
        let code = _mm256_or_si256(
            _mm256_or_si256(_mm256_or_si256(bit(beyond(x), 0), bit(behind(x), 1)), _mm256_or_si256(bit(beyond(y), 2), bit(behind(y), 3))),
            _mm256_or_si256(bit(behind(z), 4), bit(beyond(z), 5)),
        );
        // Back to vertex order, then 16 bits each.
        let code = _mm256_permutevar8x32_epi32(code, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
        let packed = _mm_packus_epi32(_mm256_castsi256_si128(code), _mm256_extracti128_si256::<1>(code));
        _mm_storeu_si128(codes.as_mut_ptr().cast(), packed);
    }
}

/// [`draw_with_scratch`] after [`DrawScratch::prepare`] of the same `clip` and `viewport`: a
/// large indexed draw handed over in parts computes its vertices' window positions once.
#[allow(clippy::too_many_arguments)]
pub fn draw_prepared<S: PrimitiveSink>(
    scratch: &DrawScratch,
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    edge_flags: Option<&[bool]>,
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
    viewport: &Viewport,
    fragment: &FragmentState,
    sink: &mut S,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has the features `draw_prepared_avx2` is compiled for (just detected).
        return unsafe { draw_prepared_avx2(scratch, mode, clip, colors, edge_flags, indices, prim, viewport, fragment, sink) };
    }
    draw_prepared_inline(scratch, mode, clip, colors, edge_flags, indices, prim, viewport, fragment, sink);
}

/// [`draw_prepared`] compiled for AVX2 and FMA: the same IEEE operations (Rust never fuses
/// a·b + c), in three-operand instructions.
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
unsafe fn draw_prepared_avx2<S: PrimitiveSink>(
    scratch: &DrawScratch,
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    edge_flags: Option<&[bool]>,
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
    viewport: &Viewport,
    fragment: &FragmentState,
    sink: &mut S,
) {
    draw_prepared_inline(scratch, mode, clip, colors, edge_flags, indices, prim, viewport, fragment, sink);
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn draw_prepared_inline<S: PrimitiveSink>(
    scratch: &DrawScratch,
    mode: PrimitiveMode,
    clip: &[Vec4],
    colors: &[VertexColors],
    edge_flags: Option<&[bool]>,
    indices: Option<&[u32]>,
    prim: &PrimitiveState,
    viewport: &Viewport,
    fragment: &FragmentState,
    sink: &mut S,
) {
    let n = clip.len().min(colors.len()).min(scratch.window.len());
    let clip = &clip[..n];
    let (scale, translate) = viewport.scale_translate();

    // §2.14.7: flat shading; the rasterizer must not interpolate the copied colours.
    let flat_state = FragmentState {
        flat: true,
        ..*fragment
    };
    let state = if prim.flat { &flat_state } else { fragment };
    let mut sink = sink.begin_draw(state);
    let sink = &mut sink;

    // The line stipple's counter, from 0 at the draw's start (see `line_stipple`).
    let stipple_counter = std::cell::Cell::new(0);
    let batch = Batch {
        clip,
        colors: &colors[..n],
        edge_flags,
        window: &scratch.window[..n],
        codes: &scratch.codes[..n],
        user_planes: &scratch.user_planes,
        prim,
        scale,
        translate,
        modes: prim.effective_polygon_modes(),
        pipeline: false,
        fog: fragment.fog.is_some(),
        stipple_counter: &stipple_counter,
        mode,
    };
    let unfilled = batch.modes != [PolygonMode::Fill; 2];
    let count = indices.map_or(n, <[u32]>::len);
    // Whether a vertex Mesa fetches for primitives `start..start + len` of the draw is outside
    // the view volume (for an indexed draw it fetches the whole index range [min, max]).
    let fetches_clipped = |start: usize, len: usize| match indices {
        None => batch.codes[start..(start + len).min(n)].iter().any(|&c| c != 0),
        Some(ix) => {
            let seg = &ix[start..start + len];
            let lo = seg.iter().copied().min().unwrap_or(0) as usize;
            let hi = (seg.iter().copied().max().unwrap_or(0) as usize).min(n.saturating_sub(1));
            lo <= hi && batch.codes[lo..=hi].iter().any(|&c| c != 0)
        }
    };
    // Each primitive's step is inlined into the assembly loops (the closures are marked
    // `inline(always)`), so that it is compiled with the caller's target features and
    // sees that every array of the batch has `n` elements. Out of line, it was a call per
    // triangle, baseline code, and a bounds check per array (~150 instructions a triangle).
    // Mesa llvmpipe runs a draw in segments of 4096 vertices. A segment goes through its draw
    // pipeline (clipping, polygon modes) only if it needs to; otherwise its primitives go
    // straight to the rasterizer's front end (lp_setup_vbuf.c), which decomposes two modes
    // differently (measured with OSMesa):
    // - smooth non-indexed QUADS are split along 0–2 instead of 1–3 (it tries rectangles);
    // - QUAD_STRIP quads emit their two triangles in the other order.
    // A segment needs the pipeline when a vertex it fetches is outside the view volume, a
    // polygon mode is not FILL, or polygons are stippled (its pstipple stage). A clipped vertex at index 4092 changes the split of quad 0,
    // one at 4096 does not. Display lists are indexed in Mesa (pass `indices` for them).
    let fast_path_differs = match mode {
        PrimitiveMode::Quads => indices.is_none() && !prim.flat,
        PrimitiveMode::QuadStrip => true,
        _ => false,
    };
    if fast_path_differs && batch.modes == [PolygonMode::Fill; 2] && !prim.polygon_stipple {
        const SEGMENT: usize = 4096;
        // Mesa trims the draw to whole primitives first (draw_pt's trim): a vertex left over
        // after the last quad is not fetched, so its being outside the view does not switch
        // the segment to the pipeline (measured with OSMesa, see tests/mesa_paths.rs).
        let count = match mode {
            PrimitiveMode::Quads => count & !3,
            _ if count < 4 => 0,
            _ => count & !1,
        };
        let mut start = 0;
        while start < count {
            // Whole primitives stay in a segment: 4096 is a multiple of 4 and of 2.
            let len = (count - start).min(SEGMENT);
            let clipped = fetches_clipped(start, len);
            let batch = Batch { pipeline: clipped, ..batch };
            match (clipped, mode) {
                (true, _) => assemble(mode, len, #[inline(always)] |p| batch.primitive(p.offset(start), indices, sink)),
                (false, PrimitiveMode::Quads) => {
                    assemble_quads_split_02(len, #[inline(always)] |p| batch.primitive(p.offset(start), indices, sink))
                }
                (false, _) => {
                    assemble_quad_strip_unclipped(len, #[inline(always)] |p| batch.primitive(p.offset(start), indices, sink))
                }
            }
            start += len;
        }
    } else {
        // (Mesa splits longer draws into segments of its own, each with its own path; taken
        // here as one: only the face of slivers in long draws with clipped vertices depends
        // on it.)
        let batch = Batch { pipeline: unfilled || prim.polygon_stipple || (prim.cull.is_some() && fetches_clipped(0, count)), ..batch };
        assemble(mode, count, #[inline(always)] |p| batch.primitive(p, indices, sink));
    }
}

/// Everything the per-primitive steps read.
#[derive(Clone, Copy)]
struct Batch<'a> {
    clip: &'a [Vec4],
    colors: &'a [VertexColors],
    edge_flags: Option<&'a [bool]>,
    window: &'a [Vec4],
    codes: &'a [u16],
    user_planes: &'a [Vec4; MAX_CLIP_PLANES],
    prim: &'a PrimitiveState,
    scale: [f32; 3],
    translate: [f32; 3],
    /// Polygon modes [front, back] after Mesa's culled-face simplification.
    modes: [PolygonMode; 2],
    /// Whether Mesa sends these primitives through its draw module's pipeline (a polygon
    /// mode other than FILL, or a vertex it fetches outside the view volume), whose cull
    /// stage culls by the float area before llvmpipe's setup culls by the snapped one (see
    /// `Batch::emit_triangle`).
    pipeline: bool,
    /// Fog is on: the secondary colours' w are the vertices' fog coordinates, which flat
    /// shading must not copy (see `Batch::flat_colors`).
    fog: bool,
    /// The line stipple's position in its pattern (while GL_LINE_STIPPLE is enabled).
    stipple_counter: &'a std::cell::Cell<i32>,
    /// The draw's primitive mode (which primitives restart the line stipple).
    mode: PrimitiveMode,
}

#[inline]
fn raster(window: Vec4, c: &VertexColors, face: Face) -> RasterVertex {
    let (primary, secondary) = match face {
        Face::Back => (c.back_primary, c.back_secondary),
        _ => (c.front_primary, c.front_secondary),
    };
    RasterVertex {
        position: window,
        primary,
        secondary,
    }
}

impl Batch<'_> {
    /// Draw assembled primitive `p`, whose vertex positions index the batch's arrays or,
    /// with `indices`, `indices` (a primitive using an index past the arrays is skipped).
    #[inline(always)]
    fn primitive<D: DrawSink>(&self, p: Assembled, indices: Option<&[u32]>, sink: &mut D) {
        let n = self.clip.len();
        let vertex = |k: usize| -> Option<usize> {
            match indices {
                None => Some(k),
                Some(ix) => {
                    let i = ix[k] as usize;
                    (i < n).then_some(i)
                }
            }
        };
        match p {
            Assembled::Point(a) => {
                if let Some(a) = vertex(a) {
                    self.point(a, sink);
                }
            }
            Assembled::Line([a, b]) => {
                if let (Some(a), Some(b)) = (vertex(a), vertex(b)) {
                    self.line([a, b], sink);
                }
            }
            Assembled::Triangle { v: [a, b, c], edges } => {
                // The line stipple of unfilled polygons starts again with each triangle of
                // triangles, strips and fans and with each quad (Mesa's decomposition flags
                // their first triangle), and once per polygon.
                if self.prim.line_stipple.is_some() {
                    let restart = match self.mode {
                        PrimitiveMode::Triangles | PrimitiveMode::TriangleStrip | PrimitiveMode::TriangleFan => true,
                        PrimitiveMode::Quads => a % 4 == 0,
                        PrimitiveMode::QuadStrip => a == b + 2,
                        _ => false,
                    };
                    if restart {
                        self.stipple_counter.set(0);
                    }
                }
                if let (Some(a), Some(b), Some(c)) = (vertex(a), vertex(b), vertex(c)) {
                    self.triangle([a, b, c], edges, sink);
                }
            }
        }
    }

    #[inline]
    fn edge_flag(&self, i: usize) -> bool {
        self.edge_flags
            .is_none_or(|f| f.get(i).copied().unwrap_or(true))
    }

    #[inline]
    fn vertex(&self, i: usize, colors: VertexColors) -> ClipVertex {
        ClipVertex {
            clip: self.clip[i],
            window: self.window[i],
            colors,
        }
    }

    fn point<D: DrawSink>(&self, i: usize, sink: &mut D) {
        // §2.12: a point whose vertex is outside the view volume is dropped. Mesa llvmpipe
        // has a guard band for points in its source (no depth buffer), but measured with
        // OSMesa, a size-8 point centred at x = −1 draws nothing with or without depth buffer.
        if self.codes[i] != 0 {
            return;
        }
        // §2.14.1: points take the front colour.
        let v = self.vertex(i, self.colors[i]);
        sink.point(raster(v.window, &v.colors, Face::Front), self.prim.point_size);
    }

    fn line<D: DrawSink>(&self, v: [usize; 2], sink: &mut D) {
        let codes = [self.codes[v[0]], self.codes[v[1]]];
        if codes[0] & codes[1] != 0 {
            return;
        }
        // §2.14.7: a flat line takes its second vertex's colours (before clipping).
        let colors = |i: usize| {
            if self.prim.flat {
                self.flat_colors(v[1], i)
            } else {
                self.colors[i]
            }
        };
        let mut ends = [
            self.vertex(v[0], colors(v[0])),
            self.vertex(v[1], colors(v[1])),
        ];
        let mask = codes[0] | codes[1];
        if mask != 0 {
            match clip_line_with_user_planes(ends, codes, mask, self.user_planes, self.scale, self.translate) {
                Some(e) => ends = e,
                None => return,
            }
        }
        // §2.14.1: lines take the front colour.
        let v = [raster(ends[0].window, &ends[0].colors, Face::Front), raster(ends[1].window, &ends[1].colors, Face::Front)];
        match self.prim.line_stipple {
            None => sink.line(v, self.prim.line_width),
            Some(stipple) => {
                // §3.4.2: each segment of GL_LINES starts the pattern again (strips and loops
                // once, at the draw's start).
                if self.mode == PrimitiveMode::Lines {
                    self.stipple_counter.set(0);
                }
                stipple.line(v, self.prim.line_width, self.stipple_counter, sink);
            }
        }
    }

    /// The colours of vertex `i` of a flat-shaded primitive whose provoking vertex is
    /// `provoking`: §2.14.7, the provoking vertex's colours, copied before clipping (so that
    /// vertices made by clipping carry them too); but `i`'s own fog coordinate (the secondary
    /// colours' w, see the raster's `RasterVertex`), which flat shading does not touch.
    #[inline(always)]
    fn flat_colors(&self, provoking: usize, i: usize) -> VertexColors {
        let mut c = self.colors[provoking];
        if self.fog {
            c.front_secondary.w = self.colors[i].front_secondary.w;
            c.back_secondary.w = self.colors[i].back_secondary.w;
        }
        c
    }

    /// A triangle: inside the view volume (most of them) here, else clipped out of line.
    #[inline(always)]
    fn triangle<D: DrawSink>(&self, v: [usize; 3], edges: u8, sink: &mut D) {
        let codes = [self.codes[v[0]], self.codes[v[1]], self.codes[v[2]]];
        if codes[0] & codes[1] & codes[2] != 0 {
            return;
        }
        // An edge is drawn in LINE/POINT mode when it is a boundary edge of the original
        // polygon and its starting vertex's edge flag is set (§2.6.2, Mesa draw_pipe_unfilled).
        // A filled triangle inside the view volume does not read them.
        let mask = codes[0] | codes[1] | codes[2];
        let flags = if mask == 0 && self.modes == [PolygonMode::Fill; 2] {
            [false; 3]
        } else {
            [
                edges & 1 != 0 && self.edge_flag(v[0]),
                edges & 2 != 0 && self.edge_flag(v[1]),
                edges & 4 != 0 && self.edge_flag(v[2]),
            ]
        };
        if mask == 0 {
            // Inside the view volume (most triangles): straight from the batch's arrays.
            let window = [self.window[v[0]], self.window[v[1]], self.window[v[2]]];
            if self.prim.flat && self.fog {
                let c = [self.flat_colors(v[2], v[0]), self.flat_colors(v[2], v[1]), self.flat_colors(v[2], v[2])];
                self.emit_triangle(window, [&c[0], &c[1], &c[2]], flags, sink);
            } else if self.prim.flat {
                let c = &self.colors[v[2]];
                self.emit_triangle(window, [c, c, c], flags, sink);
            } else {
                self.emit_triangle(window, [&self.colors[v[0]], &self.colors[v[1]], &self.colors[v[2]]], flags, sink);
            }
            return;
        }
        self.triangle_clipped(v, flags, mask, sink);
    }

    /// The triangle `v` (its vertices' clip codes or-ed in `mask`, not 0) clipped to the view
    /// volume and the user planes, then drawn as a fan.
    #[inline(never)]
    fn triangle_clipped<D: DrawSink>(&self, v: [usize; 3], flags: [bool; 3], mask: u16, sink: &mut D) {
        let colors = |i: usize| if self.prim.flat { self.flat_colors(v[2], i) } else { self.colors[i] };
        let verts = [self.vertex(v[0], colors(v[0])), self.vertex(v[1], colors(v[1])), self.vertex(v[2], colors(v[2]))];
        let mut poly = ClippedPolygon::default();
        if !clip_triangle_with_user_planes(verts, flags, mask, self.user_planes, self.scale, self.translate, &mut poly) {
            return;
        }
        // Mesa (emit_poly): a fan around the polygon's first vertex, which goes last so that
        // it stays the provoking vertex; the fan's inner edges are not polygon edges.
        let p = poly.vertices();
        let n = p.len();
        for i in 2..n {
            let f = [
                poly.edges[i - 1],
                i == n - 1 && poly.edges[i],
                i == 2 && poly.edges[0],
            ];
            let (a, b, c) = (&p[i - 1], &p[i], &p[0]);
            self.emit_triangle([a.window, b.window, c.window], [&a.colors, &b.colors, &c.colors], f, sink);
        }
    }

    /// Facing, culling, face colours and polygon mode for one window-space triangle.
    #[inline(always)]
    fn emit_triangle<D: DrawSink>(
        &self,
        window: [Vec4; 3],
        colors: [&VertexColors; 3],
        edges: [bool; 3],
        sink: &mut D,
    ) {
        let area2 = signed_area2(window[0], window[1], window[2]);
        if area2.is_nan() {
            return;
        }
        let (cull_face, color_face, mode_face) = match facing(area2, self.prim.front_face) {
            Some(face) => (face, face, face),
            None => (
                ZeroArea::CULL_FACE,
                ZeroArea::COLOR_FACE,
                ZeroArea::mode_face(self.prim.front_face),
            ),
        };
        let culled = is_culled(cull_face, self.prim.cull);
        let mode = self.modes[if mode_face == Face::Front { 0 } else { 1 }];
        if mode == PolygonMode::Fill {
            if self.prim.cull.is_none() && !self.prim.two_sided {
                // Neither culled nor coloured by its face (both faces' colours are equal).
                sink.triangle([raster(window[0], colors[0], Face::Front), raster(window[1], colors[1], Face::Front), raster(window[2], colors[2], Face::Front)]);
                return;
            }
            // A filled triangle reaches llvmpipe's setup, which takes its face, for culling
            // and for two-sided lighting's colours, from the area of its snapped outline;
            // Mesa's draw pipeline, when it runs, has culled by the float area before
            // (measured with OSMesa on a sliver whose two areas disagree).
            let Some(face) = self.snapped_face(window, area2) else { return };
            if is_culled(face, self.prim.cull) || (self.pipeline && culled) {
                return;
            }
            // §2.14.1: a back-facing polygon takes the back colours (equal to the front ones
            // unless two-sided lighting computed them).
            sink.triangle([raster(window[0], colors[0], face), raster(window[1], colors[1], face), raster(window[2], colors[2], face)]);
            return;
        }
        if culled {
            return;
        }
        // Edges and vertices: the draw pipeline's unfilled stage, by the float area.
        let r = [
            raster(window[0], colors[0], color_face),
            raster(window[1], colors[1], color_face),
            raster(window[2], colors[2], color_face),
        ];
        self.emit_unfilled(mode, r, edges, sink);
    }

    /// The face of a filled triangle with window positions `window` and float doubled area
    /// `area2` as llvmpipe's setup sees it, from the sign of its snapped area
    /// ([`glimmer_raster::snapped_area2`]); None where that area is zero (setup draws
    /// nothing).
    ///
    /// Snapping (p − ½ rounded, then to 1/256 pixel) moves each coordinate by at most
    /// δ = 1/512 + ulp(max |p|)/2, so each edge component e.x, e.y, f.x, f.y by at most 2δ
    /// and the area e.x·f.y − e.y·f.x by at most 2δ·S + 8δ², S the sum of the components'
    /// magnitudes. Where the float area exceeds twice that plus its own rounding, its sign is
    /// the snapped one, and the snapped area is not computed (most triangles).
    #[inline(always)]
    fn snapped_face(&self, window: [Vec4; 3], area2: f32) -> Option<Face> {
        let (ex, ey) = (window[0].x - window[2].x, window[0].y - window[2].y);
        let (fx, fy) = (window[1].x - window[2].x, window[1].y - window[2].y);
        let m = window.iter().fold(0.0f32, |m, w| m.max(w.x.abs()).max(w.y.abs()));
        let delta = 1.0 / 512.0 + m * (1.0 / 8_388_608.0);
        let sum = ex.abs() + ey.abs() + fx.abs() + fy.abs();
        let rounding = ((ex * fy).abs() + (ey * fx).abs()) * (1.0 / 1_048_576.0);
        if area2.abs() > 4.0 * delta * sum + 16.0 * delta * delta + rounding {
            return facing(area2, self.prim.front_face);
        }
        let p = window.map(|w| [w.x, w.y]);
        match glimmer_raster::snapped_area2(p) {
            Some(a) => facing(a as f32, self.prim.front_face),
            // Beyond setup's range (setup drops it): the float face.
            None => facing(area2, self.prim.front_face).or(Some(ZeroArea::COLOR_FACE)),
        }
    }

    /// A triangle drawn as its edges (GL_LINE) or its vertices (GL_POINT), per edge flag.
    #[inline(never)]
    fn emit_unfilled<D: DrawSink>(&self, mode: PolygonMode, r: [RasterVertex; 3], edges: [bool; 3], sink: &mut D) {
        match mode {
            PolygonMode::Fill => sink.triangle(r),
            PolygonMode::Line => {
                // Mesa draw_pipe_unfilled order: edge 2, edge 0, edge 1.
                let w = self.prim.line_width;
                let mut edge = |a: RasterVertex, b: RasterVertex| match self.prim.line_stipple {
                    None => sink.line([a, b], w),
                    Some(stipple) => stipple.line([a, b], w, self.stipple_counter, sink),
                };
                if edges[2] {
                    edge(r[2], r[0]);
                }
                if edges[0] {
                    edge(r[0], r[1]);
                }
                if edges[1] {
                    edge(r[1], r[2]);
                }
            }
            PolygonMode::Point => {
                let s = self.prim.point_size;
                for k in 0..3 {
                    if edges[k] {
                        sink.point(r[k], s);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod prepare_tests {
    use super::*;
    use crate::viewport::vertex_window_position;

    /// Xorshift values uniform in [−2, 2).
    fn uniform(mut seed: u32) -> impl FnMut() -> f32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed >> 8) as f32 / (1u32 << 24) as f32 * 4.0 - 2.0
        }
    }

    /// The AVX2 build of `DrawScratch::prepare_with_user_planes` gives the baseline build's
    /// window positions and clip codes bit for bit: random clip coordinates inside and outside
    /// the view volume (w of either sign, zero, tiny, NaN), with and without user planes.
    #[test]
    fn avx2_prepare_matches_the_baseline_prepare() {
        #[cfg(target_arch = "x86_64")]
        {
            if !(std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")) {
                eprintln!("no AVX2 and FMA: only the baseline build runs here");
                return;
            }
            let viewport = Viewport { x: 3, y: -7, width: 801, height: 599, near: 0.1, far: 0.9, framebuffer_height: 600 };
            let mut rnd = uniform(0x9e37_79b9);
            let specials = [0.0, -0.0, 1e-30, -1e-30, f32::NAN, f32::INFINITY];
            let clip: Vec<Vec4> = (0..4_000)
                .map(|i| {
                    let w = if i % 16 == 0 { specials[(i / 16) % specials.len()] } else { rnd() * 2.0 };
                    Vec4::new(rnd() * 3.0, rnd() * 3.0, rnd() * 3.0, w)
                })
                .collect();
            let mut user = UserClipPlanes::NONE;
            for (i, plane) in [(0, Vec4::new(1.0, 0.0, 0.0, 0.5)), (3, Vec4::new(-0.3, 1.0, 0.2, 0.0)), (5, Vec4::new(0.0, 0.0, -1.0, 1.0))] {
                user.planes[i] = plane;
                user.set_enabled(i, true);
            }
            for planes in [UserClipPlanes::NONE, user] {
                let (mut base, mut avx2) = (DrawScratch::default(), DrawScratch::default());
                base.prepare_inline(&clip, &viewport, &planes);
                // SAFETY: the CPU has AVX2 and FMA (checked above).
                unsafe { avx2.prepare_avx2(&clip, &viewport, &planes) };
                let bits = |s: &DrawScratch| s.window.iter().flat_map(|w| w.to_array().map(f32::to_bits)).collect::<Vec<_>>();
                assert_eq!(bits(&avx2), bits(&base), "window positions");
                assert_eq!(avx2.codes, base.codes, "clip codes");
                assert!(base.codes.iter().any(|&c| c >> crate::clip::USER_PLANE_SHIFT != 0) == (planes.enabled != 0));
            }
        }
    }

    /// The vector form in `DrawScratch::prepare` gives `vertex_window_position`'s bits exactly.
    #[test]
    fn prepare_matches_window_position() {
        let viewport = Viewport { x: 3, y: -7, width: 801, height: 599, near: 0.1, far: 0.9, framebuffer_height: 600 };
        let (scale, translate) = viewport.scale_translate();
        let mut rnd = uniform(0x1234_5678);
        let clip: Vec<Vec4> = (0..10_000).map(|_| Vec4::new(rnd() * 3.0, rnd() * 3.0, rnd(), rnd() + 2.5)).collect();
        let mut scratch = DrawScratch::default();
        scratch.prepare(&clip, &viewport);
        for (c, w) in clip.iter().zip(&scratch.window) {
            let expected = vertex_window_position(*c, scale, translate);
            assert_eq!(w.to_array().map(f32::to_bits), expected.to_array().map(f32::to_bits), "clip {c}");
        }
    }

    /// The 8-lane form of `prepare` (AVX2 builds) gives `vertex_window_position`'s bits and
    /// `clip_code_scalar`'s codes for every vertex, in whole eights and the tail alike: on
    /// points inside, outside and exactly on each plane, with w = 0, negative w, infinities
    /// and NaN in each component.
    #[test]
    fn prepare_in_eights_matches_the_scalar_forms() {
        let viewport = Viewport { x: 0, y: 0, width: 640, height: 480, near: 0.0, far: 1.0, framebuffer_height: 480 };
        let (scale, translate) = viewport.scale_translate();
        let special = [0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1e-30, 3.0e38];
        let mut rnd = uniform(0x0bad_cafe);
        let mut clip = Vec::new();
        for i in 0..2000 {
            let pick = |r: f32| special[(r * special.len() as f32) as usize % special.len()];
            let w = if i % 3 == 0 { pick(rnd()) } else { rnd() * 4.0 - 1.0 };
            let c = |r: f32, k: f32| if k < 0.3 { pick(r) } else if k < 0.5 { w } else if k < 0.6 { -w } else { r * 6.0 - 3.0 };
            clip.push(Vec4::new(c(rnd(), rnd()), c(rnd(), rnd()), c(rnd(), rnd()), w));
        }
        for n in [2000, 1999, 7, 0] {
            let mut scratch = DrawScratch::default();
            scratch.prepare(&clip[..n], &viewport);
            assert_eq!((scratch.window.len(), scratch.codes.len()), (n, n));
            for (i, c) in clip[..n].iter().enumerate() {
                let expected = vertex_window_position(*c, scale, translate);
                assert_eq!(scratch.window[i].to_array().map(f32::to_bits), expected.to_array().map(f32::to_bits), "vertex {i}: clip {c}");
                assert_eq!(scratch.codes[i], crate::clip::clip_code_scalar(*c) as u16, "vertex {i}: clip {c}");
            }
        }
        // Not vacuous: every plane's bit is set somewhere, and some vertices are inside.
        let mut scratch = DrawScratch::default();
        scratch.prepare(&clip, &viewport);
        assert_eq!(scratch.codes.iter().fold(0, |a, &c| a | c), 0x3f);
        assert!(scratch.codes.contains(&0));
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use glimmer_state::FrontFace;

    /// Every primitive geometry emits, as the bits of its vertices.
    #[derive(Default)]
    struct Bits(Vec<(u8, bool, Vec<u32>)>);

    fn vertex_bits(v: &RasterVertex) -> impl Iterator<Item = u32> {
        [v.position, v.primary, v.secondary].into_iter().flat_map(|q| q.to_array().map(f32::to_bits))
    }

    struct BitsDraw<'a>(&'a mut Bits, bool);

    impl PrimitiveSink for Bits {
        type Draw<'s> = BitsDraw<'s>;
        fn begin_draw(&mut self, state: &FragmentState) -> BitsDraw<'_> {
            BitsDraw(self, state.flat)
        }
    }

    impl DrawSink for BitsDraw<'_> {
        fn triangle(&mut self, v: [RasterVertex; 3]) {
            self.0.0.push((3, self.1, v.iter().flat_map(vertex_bits).collect()));
        }
        fn line(&mut self, v: [RasterVertex; 2], width: f32) {
            let mut bits: Vec<u32> = v.iter().flat_map(vertex_bits).collect();
            bits.push(width.to_bits());
            self.0.0.push((2, self.1, bits));
        }
        fn point(&mut self, v: RasterVertex, size: f32) {
            let mut bits: Vec<u32> = vertex_bits(&v).collect();
            bits.push(size.to_bits());
            self.0.0.push((1, self.1, bits));
        }
    }

    /// The AVX2 build of the draw (`draw_prepared_avx2`) emits what the baseline build emits,
    /// bit for bit: random clip-space vertices (some outside the view volume, so clipped), in
    /// every mode, indexed and not, filled, as lines and points, culled, flat.
    #[test]
    fn avx2_draw_emits_what_the_baseline_draw_emits() {
        if !(std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")) {
            eprintln!("no AVX2 and FMA: only the baseline build runs here");
            return;
        }
        let mut seed = 0x9e0_3e7u32;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        let n = 300;
        let clip: Vec<Vec4> = (0..n)
            .map(|_| {
                let w = 0.5 + 2.0 * rnd();
                Vec4::new((rnd() * 2.4 - 1.2) * w, (rnd() * 2.4 - 1.2) * w, (rnd() * 2.2 - 1.1) * w, w)
            })
            .collect();
        let colors: Vec<VertexColors> = (0..n)
            .map(|_| {
                let c = |r: &mut dyn FnMut() -> f32| Vec4::new(r(), r(), r(), r());
                VertexColors { front_primary: c(&mut rnd), front_secondary: c(&mut rnd), back_primary: c(&mut rnd), back_secondary: c(&mut rnd) }
            })
            .collect();
        let edges: Vec<bool> = (0..n).map(|i| i % 5 != 0).collect();
        let indices: Vec<u32> = (0..n as u32).map(|i| (i * 7) % n as u32).collect();
        let viewport = Viewport { x: 0, y: 0, width: 200, height: 150, near: 0.0, far: 1.0, framebuffer_height: 150 };
        let mut scratch = DrawScratch::default();
        scratch.prepare(&clip, &viewport);
        let fragment = FragmentState::default();
        let modes = [
            PrimitiveMode::Points,
            PrimitiveMode::Lines,
            PrimitiveMode::LineLoop,
            PrimitiveMode::LineStrip,
            PrimitiveMode::Triangles,
            PrimitiveMode::TriangleStrip,
            PrimitiveMode::TriangleFan,
            PrimitiveMode::Quads,
            PrimitiveMode::QuadStrip,
            PrimitiveMode::Polygon,
        ];
        let mut emitted = 0;
        for (k, &mode) in modes.iter().enumerate() {
            for variant in 0..4 {
                let prim = PrimitiveState {
                    front_face: if variant == 1 { FrontFace::Cw } else { FrontFace::Ccw },
                    cull: (variant == 1).then_some(Face::Back),
                    polygon_mode: match variant {
                        2 => [PolygonMode::Line, PolygonMode::Point],
                        _ => [PolygonMode::Fill; 2],
                    },
                    flat: variant == 3,
                    point_size: 2.0,
                    line_width: 1.5,
                    two_sided: variant == 2,
                    polygon_stipple: false,
                    line_stipple: None,
                };
                let index = (k % 2 == 1).then_some(&indices[..]);
                let (mut baseline, mut vector) = (Bits::default(), Bits::default());
                draw_prepared_inline(&scratch, mode, &clip, &colors, Some(&edges), index, &prim, &viewport, &fragment, &mut baseline);
                // SAFETY: the CPU has AVX2 and FMA (detected above).
                unsafe { draw_prepared_avx2(&scratch, mode, &clip, &colors, Some(&edges), index, &prim, &viewport, &fragment, &mut vector) };
                assert!(baseline.0 == vector.0, "{mode:?}, variant {variant}: the builds emit different primitives");
                emitted += baseline.0.len();
            }
        }
        assert!(emitted > 1000, "only {emitted} primitives emitted");
    }
}
