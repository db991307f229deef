//! The recorded command list and its tiled, parallel execution.

use crate::bins::{Bins, TILE_HEIGHT};
use crate::fixed::Rect;
use crate::fragment::clear_color_to_unorm8;
use crate::command::{Command, SetupVertex, flat_color, needs_secondary, point_color};
use crate::prim::{ClearOp, DeferredTriangle, Op, PairRole, Prim};
use crate::span::{BandTarget, StateShader, run_tile};
use crate::{FragmentState, RasterVertex, ScissorBox};
use glimmer_framebuffer::Framebuffer;
use rayon::prelude::*;

/// A list of clears and primitives, executed in submission order by [`Scene::render`].
///
/// Commands are set up as they arrive, independently of the framebuffer: bounding boxes are
/// clipped only at the left and top (coordinates ≥ 0) and clipped to the framebuffer when
/// binned.
#[derive(Default, Debug)]
pub struct Scene {
    /// Distinct consecutive fragment states; commands refer to them by index.
    states: Vec<FragmentState>,
    /// The set-up form of every earlier command, in submission order.
    ops: Vec<Op>,
    /// Reused across renders: the tile bins that index `ops`.
    bins: Bins,
    /// Reused across renders: per fragment state, what the tiles need of it.
    shaders: Vec<StateShader>,
    /// Store plain triangles before setup ([`Scene::defer_setup`]).
    deferring: bool,
    /// Whether the CPU has AVX2 and FMA, for [`Scene::triangle`].
    avx2_fma: Avx2Fma,
    /// Whether small triangles set up one after the other are paired (see [`Pairing`]).
    pairing: Pairing,
}

/// Whether the scene pairs each small triangle with the one set up after it, when both are
/// drawn with one fragment state and fit one box at most 16 pixels wide (`Prim::pairs_with`):
/// the pair is binned once, visits each tile it touches once, and the AVX-512 block kernel
/// shades each of its 4×4 blocks once for both (the two halves of a quad of a strip fill
/// the same blocks). Only where the CPU has AVX-512 (elsewhere the two would be drawn one
/// after the other, the first within the pair's box).
#[derive(Debug, Clone, Copy)]
struct Pairing(bool);

impl Default for Pairing {
    fn default() -> Self {
        Pairing(crate::span::avx512_kernels_detected())
    }
}

/// Whether the CPU has AVX2 and FMA, detected when a scene is made: a field's test per
/// triangle instead of the standard library's two cached detections (~20 instructions).
#[derive(Debug, Clone, Copy)]
struct Avx2Fma(bool);

impl Default for Avx2Fma {
    fn default() -> Self {
        Avx2Fma(crate::span::avx2_fma_detected())
    }
}

/// A run of primitives drawn with one fragment state ([`Scene::draw_with`]): the state is
/// looked up in the scene once, when the run starts.
pub struct SceneDraw<'s> {
    scene: &'s mut Scene,
    state: FragmentState,
    /// `state`'s index among the scene's states.
    index: u32,
}

impl SceneDraw<'_> {
    #[inline]
    pub fn triangle(&mut self, v: [RasterVertex; 3]) {
        #[cfg(target_arch = "x86_64")]
        if self.scene.avx2_fma.0 {
            // SAFETY: the CPU has the features `triangle_avx2` is compiled for (detected).
            return unsafe { self.scene.triangle_avx2(&self.state, self.index, &v) };
        }
        self.scene.triangle_baseline(&self.state, self.index, &v);
    }

    pub fn line(&mut self, v: [RasterVertex; 2], width: f32) {
        if !needs_secondary(&self.state, &v) {
            // The usual line, set up without a `Command` (as the usual triangle); one that
            // covers nothing stores nothing.
            let color = flat_color(&self.state, &v);
            let sv = [SetupVertex::from(&v[0]), SetupVertex::from(&v[1])];
            let states = &self.scene.states;
            if let Some(prim) = crate::setup_line::setup_line(&sv, width, &states[self.index as usize], UNCLIPPED, UNCLIPPED, self.index, color, false) {
                self.scene.ops.push(Op::Prim(prim));
            }
            return;
        }
        let (cmd, secondary) = Command::line(&self.state, self.index, &v, width);
        self.scene.push(cmd, secondary);
    }

    /// The fragments of pixels `x0..=x1` of rasterizer row `y` (y down from the top), each
    /// with `v`'s colour (and colour sum and fog, as a point's), depth and fog coordinate:
    /// a run of set bits of a glBitmap (§3.7), drawn as a box, as points are.
    pub fn pixel_run(&mut self, v: RasterVertex, x0: i32, x1: i32, y: i32) {
        let color = point_color(&v, self.state.color_sum, true, self.state.fog.as_ref());
        if let Some(prim) = crate::setup_point::setup_pixel_run(&SetupVertex::from(&v), x0, x1, y, color, UNCLIPPED, UNCLIPPED, self.index) {
            self.scene.ops.push(Op::Prim(prim));
        }
    }

    /// The fragments of the pixels of rasterizer row `y` from column `x0` on whose bit of
    /// `mask` is set (bit i: column x0 + i), with `v`'s colour, depth and fog coordinate as
    /// [`SceneDraw::pixel_run`]'s: 64 pixels of a glBitmap image in one primitive.
    pub fn pixel_mask(&mut self, v: RasterVertex, x0: i32, y: i32, mask: u64) {
        let color = point_color(&v, self.state.color_sum, true, self.state.fog.as_ref());
        if let Some(prim) = crate::setup_point::setup_pixel_mask(&SetupVertex::from(&v), x0, y, mask, color, UNCLIPPED, UNCLIPPED, self.index) {
            self.scene.ops.push(Op::Prim(prim));
        }
    }

    pub fn point(&mut self, v: RasterVertex, size: f32) {
        // Set up without a `Command` (as the usual triangle); one that covers nothing stores
        // nothing.
        let color = point_color(&v, self.state.color_sum, self.state.flat, self.state.fog.as_ref());
        if let Some(prim) = crate::setup_point::setup_point(&SetupVertex::from(&v), size, color, UNCLIPPED, UNCLIPPED, self.index) {
            self.scene.ops.push(Op::Prim(prim));
        }
    }
}

/// Setup's framebuffer size: beyond every coordinate setup accepts (`MAX_COORD`), so bounding
/// boxes are not clipped on the right and bottom until binning.
const UNCLIPPED: i32 = 1 << 22;

impl Scene {
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty scene with room for `commands` stored commands before its memory grows
    /// (a scene that is rendered in chunks of a known size).
    pub fn with_capacity(commands: usize) -> Self {
        Scene { ops: Vec::with_capacity(commands), ..Self::default() }
    }

    /// glClear: `color` (clamped to \[0, 1\]) through `color_mask`, and/or `depth` (clamped
    /// to \[0, 1\]), of the whole framebuffer or, with the scissor test enabled, of the part
    /// inside `scissor` (§4.2.3).
    pub fn clear(&mut self, color: Option<[f32; 4]>, depth: Option<f64>, color_mask: [bool; 4], scissor: Option<ScissorBox>) {
        self.push(Command::Clear { color, depth, color_mask, scissor }, None);
    }

    /// Start a run of primitives all drawn with fragment state `state`, looked up once for
    /// the run instead of once per primitive (geometry hands over each draw as one).
    #[inline]
    pub fn draw_with(&mut self, state: &FragmentState) -> SceneDraw<'_> {
        let index = self.state_index(state);
        SceneDraw { scene: self, state: *state, index }
    }

    pub fn triangle(&mut self, state: &FragmentState, v: [RasterVertex; 3]) {
        self.draw_with(state).triangle(v);
    }

    pub fn line(&mut self, state: &FragmentState, v: [RasterVertex; 2], width: f32) {
        self.draw_with(state).line(v, width);
    }

    pub fn point(&mut self, state: &FragmentState, v: RasterVertex, size: f32) {
        self.draw_with(state).point(v, size);
    }

    /// [`SceneDraw::triangle`] compiled for AVX2 and FMA: the same IEEE operations (Rust
    /// never fuses a·b + c), in three-operand instructions.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn triangle_avx2(&mut self, state: &FragmentState, index: u32, v: &[RasterVertex; 3]) {
        self.triangle_inline(state, index, v);
    }

    /// [`SceneDraw::triangle`] for CPUs without AVX2 (out of line, so that the dispatch
    /// stays a test and a call).
    #[inline(never)]
    fn triangle_baseline(&mut self, state: &FragmentState, index: u32, v: &[RasterVertex; 3]) {
        self.triangle_inline(state, index, v);
    }

    /// Store triangle `v` drawn with `state` (index `index` of the scene's states).
    #[inline(always)]
    fn triangle_inline(&mut self, state: &FragmentState, index: u32, v: &[RasterVertex; 3]) {
        if !needs_secondary(state, v) {
            // The usual triangle, on a path of its own that builds no `Command`: merged with
            // the other commands' setup, its record went through the stack (written field by
            // field, read back in 16-byte loads that cannot be forwarded from those stores),
            // and with a `Command` built first, setup waited on its stores to the stack.
            let color = flat_color(state, v);
            if self.deferring {
                // (The vertices made on this path alone: made once for both paths, they went
                // through the stack, and the record's copy from there waited on the stores.)
                let v = [SetupVertex::from(&v[0]), SetupVertex::from(&v[1]), SetupVertex::from(&v[2])];
                self.ops.push(Op::Deferred(DeferredTriangle { state: index, color, v }));
                return;
            }
            let v = [SetupVertex::from(&v[0]), SetupVertex::from(&v[1]), SetupVertex::from(&v[2])];
            // A triangle that covers nothing stores nothing (nothing reads its place).
            if let Some(prim) = setup_plain_triangle(&v, &self.states, index, color) {
                self.ops.push(Op::Prim(prim));
                if self.pairing.0 {
                    pair_last_two(&mut self.ops);
                }
            }
            return;
        }
        let (cmd, secondary) = Command::triangle(state, index, v);
        self.push(cmd, secondary);
    }

    /// Set up `cmd`, and after it its `secondary` colours (whose setup reads `cmd`), and
    /// store them.
    ///
    /// Setup runs as commands arrive, on the caller's thread, while the vertices are in cache:
    /// that thread (the application's, in the context) keeps one core busy while the other
    /// rasterizes (Mesa llvmpipe likewise sets up on the thread that draws). Plain triangles
    /// may instead be set up when binned ([`Scene::defer_setup`]).
    #[inline]
    fn push(&mut self, cmd: Command, secondary: Option<Command>) {
        let op = setup_one(&cmd, None, &self.states);
        self.ops.push(op);
        if let Some(s) = secondary {
            let op = setup_one(&s, Some(&cmd), &self.states);
            self.ops.push(op);
        }
    }

    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// Store the plain triangles that follow (those without secondary-colour planes) as
    /// they arrive, and set them up when the scene is binned (`on`), or set each up as it
    /// arrives.
    ///
    /// Setup is then done by the thread that bins the scene (whichever raster thread is free,
    /// see [`crate::BandPipeline`]) instead of the thread that stores it, and the set-up record
    /// is written in the cache of the thread that draws it. The context turns it on for a
    /// chunk when the thread storing it (the application's) was the bound: when the raster
    /// thread had drawn every chunk before it. The image is the same either way: the same
    /// setup runs on the same values, in submission order.
    pub fn defer_setup(&mut self, on: bool) {
        self.deferring = on;
    }

    /// Number of stored commands (clears and primitives).
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// Commands the scene has room for before its memory grows.
    pub fn capacity(&self) -> usize {
        self.ops.capacity()
    }

    /// Whether the caller should [`Scene::render`] now, before storing more: true once
    /// [`Scene::RENDER_THRESHOLD`] commands are stored. Rendering in chunks gives the same
    /// image (every tile still runs its commands in submission order, and clears are
    /// commands too) and bounds the scene's memory, about 0.13 kB per stored triangle
    /// (Mesa llvmpipe likewise flushes its binned scene when it fills up).
    pub fn wants_render(&self) -> bool {
        self.len() >= Self::RENDER_THRESHOLD
    }

    /// Stored commands after which [`Scene::wants_render`] is true: ~2 MB of set-up
    /// primitives and bins, small enough to stay in the last-level cache in part.
    pub const RENDER_THRESHOLD: usize = 16 * 1024;

    /// Execute every command on `fb` in submission order (tiles in parallel on rayon's
    /// global pool), then empty the scene.
    pub fn render(&mut self, fb: &mut Framebuffer) {
        self.prepare(fb);
        self.execute(fb);
        self.finish();
    }

    /// As [`Scene::render`], on a dedicated pool of `threads` threads (at least 1).
    /// The image is identical for every thread count.
    pub fn render_with_threads(&mut self, fb: &mut Framebuffer, threads: usize) {
        match rayon::ThreadPoolBuilder::new().num_threads(threads.max(1)).build() {
            Ok(pool) => pool.install(|| self.render(fb)),
            // Could not spawn threads: run on the current one.
            Err(_) => {
                self.prepare(fb);
                self.execute_serial(fb);
                self.finish();
            }
        }
    }

    #[inline(always)]
    fn state_index(&mut self, state: &FragmentState) -> u32 {
        if self.states.last() != Some(state) {
            self.states.push(*state);
        }
        (self.states.len() - 1) as u32
    }

    /// Bin everything in submission order, clipped to `fb` and to each operation's scissor
    /// box. The scissor test (§4.1.2) is this clipping of the rectangles rasterized, never a
    /// per-pixel test.
    pub(crate) fn prepare(&mut self, fb: &Framebuffer) {
        self.prepare_for(&Geometry::of(fb));
    }

    /// [`Scene::prepare`] for a framebuffer of `geom`'s size and depth bits.
    pub(crate) fn prepare_for(&mut self, geom: &Geometry) {
        #[cfg(target_arch = "x86_64")]
        if self.avx2_fma.0 {
            // SAFETY: the CPU has the features `prepare_for_avx2` is compiled for (detected).
            return unsafe { self.prepare_for_avx2(geom) };
        }
        self.prepare_for_inline(geom);
    }

    /// [`Scene::prepare_for`] compiled for AVX2 and FMA (binning, and the deferred triangles'
    /// setup: the same operations as [`Scene::triangle_avx2`]'s).
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn prepare_for_avx2(&mut self, geom: &Geometry) {
        self.prepare_for_inline(geom);
    }

    #[inline(always)]
    fn prepare_for_inline(&mut self, geom: &Geometry) {
        let (w, h) = (geom.width as i32, geom.height);
        self.bins.reset(w, h);
        self.shaders.clear();
        self.shaders.extend(self.states.iter().map(|st| StateShader::new(st, w, h, geom.depth_bits)));
        let full = Rect { x0: 0, y0: 0, x1: w - 1, y1: h - 1 };
        let pairing = self.pairing.0;
        let (ops, bins, shaders, states) = (&mut self.ops, &mut self.bins, &self.shaders[..], &self.states[..]);
        // A deferred triangle just set up and not binned yet, which the next one may pair
        // with (as triangles set up as they arrive pair, see `Pairing`).
        let mut held: Option<usize> = None;
        for index in 0..ops.len() {
            if let Op::Deferred(d) = ops[index] {
                let Some(p) = setup_plain_triangle(&d.v, states, d.state, d.color) else {
                    ops[index] = Op::Nothing;
                    if let Some(h) = held.take() {
                        bin_op(bins, shaders, h, &ops[h]);
                    }
                    continue;
                };
                ops[index] = Op::Prim(p);
                match held.take() {
                    Some(h) => {
                        if pairing {
                            pair_last_two(&mut ops[..=index]);
                        }
                        bin_op(bins, shaders, h, &ops[h]);
                        if !matches!(&ops[index], Op::Prim(p) if p.pair == PairRole::Second) {
                            held = Some(index);
                        }
                    }
                    None => held = Some(index),
                }
                continue;
            }
            if let Some(h) = held.take() {
                bin_op(bins, shaders, h, &ops[h]);
            }
            match &mut ops[index] {
                Op::Clear(c) => {
                    let rect = match c.scissor {
                        None => Some(full),
                        Some(s) => s.raster_rect(w, h),
                    };
                    if let Some(rect) = rect {
                        c.rect = rect;
                        bins.add(index as u32, rect);
                    }
                }
                op => bin_op(bins, shaders, index, op),
            }
        }
        if let Some(h) = held {
            bin_op(bins, shaders, h, &ops[h]);
        }
    }

    pub(crate) fn finish(&mut self) {
        self.states.clear();
        self.ops.clear();
    }

    /// Rasterize: one task per band of 64 rasterizer rows (a row of tiles); within a band,
    /// tiles left to right, each running its list in order.
    fn execute(&self, fb: &mut Framebuffer) {
        let geom = Geometry::of(fb);
        let (color, depth) = fb.color_and_depth_mut();
        let band_len = TILE_HEIGHT as usize * geom.width;
        // Rasterizer row 0 is the top (last stored) row, so bands are taken from the end.
        if depth.is_empty() {
            color
                .par_rchunks_mut(band_len)
                .enumerate()
                .for_each(|(ty, c)| self.run_band(&geom, ty, c, &mut []));
        } else {
            color
                .par_rchunks_mut(band_len)
                .zip(depth.par_rchunks_mut(band_len))
                .enumerate()
                .for_each(|(ty, (c, d))| self.run_band(&geom, ty, c, d));
        }
    }

    fn execute_serial(&self, fb: &mut Framebuffer) {
        let geom = Geometry::of(fb);
        let (color, depth) = fb.color_and_depth_mut();
        let band_len = TILE_HEIGHT as usize * geom.width;
        if depth.is_empty() {
            for (ty, c) in color.rchunks_mut(band_len).enumerate() {
                self.run_band(&geom, ty, c, &mut []);
            }
        } else {
            for (ty, (c, d)) in color.rchunks_mut(band_len).zip(depth.rchunks_mut(band_len)).enumerate() {
                self.run_band(&geom, ty, c, d);
            }
        }
    }

    pub(crate) fn run_band(&self, geom: &Geometry, ty: usize, color: &mut [[u8; 4]], depth: &mut [u32]) {
        let rows = (color.len() / geom.width) as i32;
        let y0 = ty as i32 * TILE_HEIGHT;
        let mut target = BandTarget {
            color,
            depth,
            width: geom.width,
            height: geom.height,
            depth_bits: geom.depth_bits,
            gl_row0: geom.height - y0 - rows,
        };
        for tx in 0..self.bins.tiles_x {
            let tile_width = self.bins.tile_width();
            let x0 = tx as i32 * tile_width;
            let rect = Rect { x0, y0, x1: (x0 + tile_width).min(geom.width as i32) - 1, y1: y0 + rows - 1 };
            run_tile(&mut target, rect, &self.bins.lists[ty * self.bins.tiles_x + tx], &self.ops, &self.shaders);
        }
    }
}

/// Set up command `i` of `commands`: the operation to store.
#[cfg(test)]
pub(crate) fn setup_command(commands: &[Command], i: usize, states: &[FragmentState]) -> Op {
    setup_one(&commands[i], i.checked_sub(1).map(|j| &commands[j]), states)
}

/// Pair the last two operations of `ops` if both are triangles [`Prim::pairs_with`] says
/// may be drawn as a pair (see [`Pairing`]).
///
/// (On the stored records: deciding before the second is stored made setup build it on the
/// stack and copy it, the copy's wide loads waiting on the narrow stores that built it.)
#[inline(always)]
fn pair_last_two(ops: &mut [Op]) {
    if let [.., Op::Prim(first), Op::Prim(second)] = ops
        && first.pairs_with(second)
    {
        first.pair_first(second.bbox);
        second.pair = PairRole::Second;
    }
}

/// Bin operation `index`, `op`, a primitive (or nothing to bin; clears are binned by the
/// caller). The tiles clip the box again (the op stays unwritten); the second triangle of a
/// pair is drawn with the first, which is binned for both.
#[inline(always)]
fn bin_op(bins: &mut Bins, shaders: &[StateShader], index: usize, op: &Op) {
    match op {
        Op::Prim(p) if p.pair != PairRole::Second => bin_prim(bins, shaders, index, p),
        _ => {}
    }
}

/// Bin primitive `p`, operation `index`, in the tiles its box covers within its state's
/// clip rectangle (if its state draws at all).
#[inline(always)]
fn bin_prim(bins: &mut Bins, shaders: &[StateShader], index: usize, p: &Prim) {
    let sh = &shaders[p.state as usize];
    if sh.draws
        && let Some(bbox) = intersect(sh.clip, p.bbox)
    {
        bins.add(index as u32, bbox);
    }
}

/// Set up a triangle without secondary-colour planes (drawn with fragment state `state`
/// of `states`; `color`: its packed colour when flat-shaded), as it arrives or when binned.
#[inline(always)]
fn setup_plain_triangle(v: &[SetupVertex; 3], states: &[FragmentState], state: u32, color: u32) -> Option<Prim> {
    crate::setup_tri::setup_triangle(v, &states[state as usize], UNCLIPPED, UNCLIPPED, state, color, false)
}

/// Set up `cmd` (`before`: the command stored before it, whose vertices a secondary-colour
/// command reads): the operation to store.
#[inline(always)]
fn setup_one(cmd: &Command, before: Option<&Command>, states: &[FragmentState]) -> Op {
    let (w, h) = (UNCLIPPED, UNCLIPPED);
    let prim = match *cmd {
        Command::Clear { color, depth, color_mask, scissor } => {
            let rect = Rect { x0: 0, y0: 0, x1: -1, y1: -1 };
            let op = ClearOp { color: color.map(clear_color_to_unorm8), color_mask, depth, scissor, rect };
            if op.depth.is_none() && (op.color.is_none() || color_mask == [false; 4]) {
                return Op::Nothing;
            }
            return Op::Clear(op);
        }
        Command::Triangle { state, v, color, secondary } => {
            crate::setup_tri::setup_triangle(&v, &states[state as usize], w, h, state, color, secondary)
        }
        Command::Line { state, v, width, color, secondary } => {
            crate::setup_line::setup_line(&v, width, &states[state as usize], w, h, state, color, secondary)
        }
        Command::Secondary { s } => {
            let planes = match before {
                Some(Command::Triangle { v, .. }) => crate::setup_tri::setup_triangle_secondary(v, &s, w, h),
                Some(Command::Line { v, width, .. }) => crate::setup_line::setup_line_secondary(v, &s, *width, w, h),
                _ => None,
            };
            return planes.map_or(Op::Nothing, Op::Secondary);
        }
    };
    prim.map_or(Op::Nothing, Op::Prim)
}

#[derive(Clone, Copy)]
pub(crate) struct Geometry {
    pub width: usize,
    pub height: i32,
    depth_bits: u32,
}

impl Geometry {
    pub(crate) fn of(fb: &Framebuffer) -> Geometry {
        Geometry { width: fb.width() as usize, height: fb.height() as i32, depth_bits: fb.depth_bits() }
    }
}

/// The pixels in both rectangles, if any.
fn intersect(a: Rect, b: Rect) -> Option<Rect> {
    let r = Rect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::bins::TILE_WIDTH_LOG2;
    use crate::test_rng::xorshift;
    use glam::Vec4;
    use crate::ScissorBox;
    use glimmer_state::{BlendFactor, DepthFunc};
    use crate::fragment_state::Blend;

    /// The AVX2 builds of setup (`triangle_avx2`, and `prepare_for_avx2` for deferred
    /// triangles) draw what the baseline builds draw: random triangles from under a pixel to
    /// past the framebuffer, flat, blended and depth-tested, set up as they arrive and when
    /// binned.
    #[test]
    fn avx2_setup_draws_what_baseline_setup_draws() {
        if !Avx2Fma::default().0 {
            eprintln!("no AVX2 and FMA: only the baseline build runs here");
            return;
        }
        let mut rnd = xorshift(0x0a27_5e70);
        let tris: Vec<[RasterVertex; 3]> = (0..3000)
            .map(|i| {
                let (cx, cy) = (rnd() * 220.0 - 10.0, rnd() * 170.0 - 10.0);
                let size = if i % 50 == 0 { 400.0 } else { 0.5 + rnd() * 30.0 };
                std::array::from_fn(|_| {
                    let position = Vec4::new(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 0.3 + rnd() * 2.0);
                    RasterVertex { position, primary: Vec4::new(rnd(), rnd(), rnd(), rnd()), secondary: Vec4::ZERO }
                })
            })
            .collect();
        let draw = |avx2: bool, defer: bool| {
            let mut s = Scene::new();
            s.avx2_fma = Avx2Fma(avx2);
            s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
            for (i, v) in tris.iter().enumerate() {
                s.defer_setup(defer && (i / 100) % 2 == 0);
                let st = FragmentState {
                    depth_test: i % 5 != 0,
                    blend: (i % 3 == 0).then_some(Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                    flat: i % 7 == 0,
                    ..Default::default()
                };
                s.triangle(&st, *v);
            }
            let mut fb = Framebuffer::new(200, 150, 24).unwrap();
            s.render(&mut fb);
            fb
        };
        for defer in [false, true] {
            let baseline = draw(false, defer);
            assert!(baseline.color().iter().filter(|p| **p != baseline.color()[0]).count() > 10_000, "the scene draws something");
            assert!(draw(true, defer) == baseline, "deferred {defer}: the AVX2 setup's image differs");
        }
    }

    /// Triangles drawn in pairs (see `Pairing`) give the pixels they give drawn one by one:
    /// strips of small quads (two triangles sharing an edge, the usual pair), triangles
    /// drawn twice and bow-ties (pairs whose triangles overlap), quads across tile edges,
    /// at the framebuffer's right edge and through a scissor box, flat (different constant
    /// colours) and smooth, with colour sum of zero secondary colours, depth functions
    /// compiled on their own and not, depth writes off, colour masks and blending (the
    /// kernel declines, the pair is drawn one triangle after the other), set up as they
    /// arrive and when binned.
    #[test]
    fn pairs_draw_what_single_triangles_draw() {
        let mut rnd = xorshift(0x9a17_e5c3);
        let (w, h) = (150, 140);
        let vertex = |rnd: &mut dyn FnMut() -> f32, x: f32, y: f32| RasterVertex {
            position: Vec4::new(x, y, rnd(), 0.5 + rnd()),
            primary: Vec4::new(rnd(), rnd(), rnd(), rnd()),
            secondary: Vec4::ZERO,
        };
        let mut tris: Vec<[RasterVertex; 3]> = Vec::new();
        for k in 0..2500 {
            // A quad of 2–12 pixels somewhere (some at the right edge, some across the tile
            // edge at x = 32 and y = 64), split along a diagonal as a quad strip's is.
            let size = 2.0 + 10.0 * rnd();
            let (x, y) = match k % 10 {
                0 => (w as f32 - size * rnd(), rnd() * h as f32),
                1 => (32.0 - size * rnd(), 64.0 - size * rnd()),
                _ => (rnd() * w as f32, rnd() * h as f32),
            };
            let mut corner = |dx: f32, dy: f32| {
                let (jx, jy) = (rnd() - 0.5, rnd() - 0.5);
                vertex(&mut rnd, x + dx * size + jx, y + dy * size + jy)
            };
            let (a, b, c, d) = (corner(0.0, 0.0), corner(1.0, 0.0), corner(0.0, 1.0), corner(1.0, 1.0));
            match k % 7 {
                // The same triangle twice, and a bow-tie: the pair's triangles overlap.
                0 => tris.extend([[a, b, d], [a, b, d]]),
                1 => tris.extend([[a, b, c], [a, d, b]]),
                _ => tris.extend([[a, b, d], [a, d, c]]),
            }
        }
        let states: Vec<FragmentState> = (0..8)
            .map(|i| FragmentState {
                depth_test: i != 3,
                depth_func: [DepthFunc::Less, DepthFunc::Lequal, DepthFunc::Gequal, DepthFunc::Less][i % 4],
                depth_write: i != 5,
                blend: (i == 6).then_some(Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                color_mask: if i == 4 { [true, false, true, true] } else { [true; 4] },
                color_sum: i == 2,
                flat: i == 1 || i == 7,
                scissor: (i == 7).then_some(ScissorBox { x: 10, y: 20, width: 100, height: 90 }),
                polygon_offset: (i == 0 || i == 5).then_some([1.5, 3.0e-6]),
                fog: (i == 6).then(|| crate::Fog::new(glimmer_state::FogMode::Exp2, 0.004, 0.0, 1.0, [0.3, 0.5, 0.7])),
                alpha_test: (i == 2).then_some((DepthFunc::Gequal, 100)),
                polygon_stipple: (i == 4).then(|| std::array::from_fn(|r| 0x5a5a_f00f_u32.rotate_left(r as u32))),
            })
            .collect();
        let draw = |pairing: bool, defer: bool| {
            let mut s = Scene::new();
            s.pairing = Pairing(pairing);
            s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
            for (i, v) in tris.iter().enumerate() {
                // Runs of one state (pairs form within a run), deferred or not by turns.
                if i % 200 == 0 {
                    s.defer_setup(defer && (i / 200) % 2 == 0);
                }
                s.triangle(&states[(i / 50) % states.len()], *v);
            }
            let mut fb = Framebuffer::new(w, h, 24).unwrap();
            s.prepare(&fb);
            let pairs = s.ops.iter().filter(|op| matches!(op, Op::Prim(p) if p.pair == PairRole::Second)).count();
            s.execute(&mut fb);
            s.finish();
            (fb, pairs)
        };
        let mut counts = Vec::new();
        for defer in [false, true] {
            let (single, none) = draw(false, defer);
            assert_eq!(none, 0);
            assert!(single.color().iter().filter(|p| **p != single.color()[0]).count() > 10_000, "the scene draws something");
            let (paired, pairs) = draw(true, defer);
            assert!(paired == single, "deferred {defer}: pairs draw other pixels");
            counts.push(pairs);
        }
        // (Of the 5,000 triangles, those whose quad is at most 16 pixels wide pair, set up
        // as they arrive or when binned alike.)
        if crate::span::avx512_kernels_detected() {
            assert!(counts[0] > 1500 && counts[1] == counts[0], "pairs {counts:?}");
        }
    }

    /// The image does not depend on the tiles' width: a scene of small, mid-size and large
    /// triangles (many crossing tile edges, and the 1024-column edge of the default tiles)
    /// drawn in tiles of 32, 64, 1024 and 2048 columns gives the same pixels.
    #[test]
    fn tile_width_does_not_change_the_image() {
        let mut rnd = xorshift(0x51ed_270b);
        let (w, h) = (1300.0, 140.0);
        let tris: Vec<[RasterVertex; 3]> = (0..3000)
            .map(|i| {
                let (cx, cy) = (rnd() * w, rnd() * h);
                let size = [3.0, 12.0, 40.0, 500.0][i % 4] * (0.2 + rnd());
                std::array::from_fn(|_| {
                    let position = Vec4::new(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 0.3 + rnd() * 2.0);
                    RasterVertex { position, primary: Vec4::new(rnd(), rnd(), rnd(), rnd()), secondary: Vec4::ZERO }
                })
            })
            .collect();
        let draw = |width_log2: u32| {
            let mut s = Scene::new();
            s.bins.width_log2 = width_log2;
            s.clear(Some([0.1, 0.2, 0.3, 0.4]), Some(1.0), [true; 4], None);
            for (i, v) in tris.iter().enumerate() {
                let st = FragmentState {
                    depth_test: i % 5 != 0,
                    blend: (i % 3 == 0).then_some(Blend::func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)),
                    ..Default::default()
                };
                s.triangle(&st, *v);
            }
            let mut fb = Framebuffer::new(w as u32, h as u32, 24).unwrap();
            s.render(&mut fb);
            fb
        };
        let default = draw(TILE_WIDTH_LOG2);
        assert_eq!(TILE_WIDTH_LOG2, 10);
        assert!(default.color().iter().filter(|p| **p != default.color()[0]).count() > 100_000, "the scene draws something");
        for width_log2 in [5, 6, 11] {
            assert!(draw(width_log2) == default, "tiles of {} columns", 1 << width_log2);
        }
    }
}
