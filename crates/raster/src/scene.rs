//! The recorded command list and its tiled, parallel execution.

use crate::bins::{Bins, TILE_SIZE};
use crate::fixed::Rect;
use crate::fragment::clear_color_to_unorm8;
use crate::prim::{ClearOp, Op};
use crate::span::{BandTarget, run_tile};
use crate::{FragmentState, RasterVertex, ScissorBox};
use glimmer_framebuffer::Framebuffer;
use rayon::prelude::*;

#[derive(Clone, Copy, Debug)]
enum Command {
    Clear { color: Option<[f32; 4]>, depth: Option<f64>, color_mask: [bool; 4], scissor: Option<ScissorBox> },
    Triangle { state: u32, v: [RasterVertex; 3] },
    Line { state: u32, v: [RasterVertex; 2], width: f32 },
    Point { state: u32, v: RasterVertex, size: f32 },
}

/// A list of clears and primitives, executed in submission order by [`Scene::render`].
///
/// Commands are set up in chunks of [`SETUP_CHUNK`] as they arrive (in parallel, while the
/// chunk is still in cache), independently of the framebuffer: bounding boxes are clipped
/// only at the left and top (coordinates ≥ 0) and clipped to the framebuffer when binned.
#[derive(Default, Debug)]
pub struct Scene {
    /// Commands not set up yet (fewer than [`SETUP_CHUNK`]).
    commands: Vec<Command>,
    /// Distinct consecutive fragment states; commands refer to them by index.
    states: Vec<FragmentState>,
    /// The set-up form of every earlier command, in submission order (None: draws nothing).
    ops: Vec<Option<Op>>,
    /// Reused across renders: the tile bins that index `ops`.
    bins: Bins,
}

/// Commands set up together: large enough for the parallel setup to pay off, small enough
/// (~600 kB) to still be in cache.
const SETUP_CHUNK: usize = 4096;

/// Setup's framebuffer size: beyond every coordinate setup accepts (`MAX_COORD`), so bounding
/// boxes are not clipped on the right and bottom until binning.
const UNCLIPPED: i32 = 1 << 22;

impl Scene {
    pub fn new() -> Self {
        Self::default()
    }

    /// glClear: `color` (clamped to \[0, 1\]) through `color_mask`, and/or `depth` (clamped
    /// to \[0, 1\]), of the whole framebuffer or, with the scissor test enabled, of the part
    /// inside `scissor` (§4.2.3).
    pub fn clear(&mut self, color: Option<[f32; 4]>, depth: Option<f64>, color_mask: [bool; 4], scissor: Option<ScissorBox>) {
        self.push(Command::Clear { color, depth, color_mask, scissor });
    }

    pub fn triangle(&mut self, state: &FragmentState, v: [RasterVertex; 3]) {
        let state = self.state_index(state);
        self.push(Command::Triangle { state, v });
    }

    pub fn line(&mut self, state: &FragmentState, v: [RasterVertex; 2], width: f32) {
        let state = self.state_index(state);
        self.push(Command::Line { state, v, width });
    }

    pub fn point(&mut self, state: &FragmentState, v: RasterVertex, size: f32) {
        let state = self.state_index(state);
        self.push(Command::Point { state, v, size });
    }

    #[inline]
    fn push(&mut self, cmd: Command) {
        self.commands.push(cmd);
        if self.commands.len() >= SETUP_CHUNK {
            self.setup_pending();
        }
    }

    /// Set up the pending commands (in parallel: setup is independent per primitive), appending
    /// to `ops` in submission order.
    fn setup_pending(&mut self) {
        let states = &self.states;
        self.ops.par_extend(self.commands.par_iter().with_min_len(256).map(|cmd| setup_command(cmd, states)));
        self.commands.clear();
    }

    pub fn is_empty(&self) -> bool {
        self.commands.is_empty() && self.ops.is_empty()
    }

    /// Number of stored commands (clears and primitives).
    pub fn len(&self) -> usize {
        self.commands.len() + self.ops.len()
    }

    /// Whether the caller should [`Scene::render`] now, before storing more: true once
    /// [`Scene::RENDER_THRESHOLD`] commands are stored. Rendering in chunks gives the same
    /// image (every tile still runs its commands in submission order, and clears are
    /// commands too) and bounds the scene's memory, about 0.25 kB per stored triangle
    /// (Mesa llvmpipe likewise flushes its binned scene when it fills up).
    pub fn wants_render(&self) -> bool {
        self.len() >= Self::RENDER_THRESHOLD
    }

    /// Stored commands after which [`Scene::wants_render`] is true: ~4 MB of set-up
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

    fn state_index(&mut self, state: &FragmentState) -> u32 {
        if self.states.last() != Some(state) {
            self.states.push(*state);
        }
        (self.states.len() - 1) as u32
    }

    /// Set up the remaining commands, then bin everything in submission order, clipped to `fb`
    /// and to each operation's scissor box. The scissor test (§4.1.2) is this clipping of
    /// the rectangles rasterized, never a per-pixel test.
    fn prepare(&mut self, fb: &Framebuffer) {
        let (w, h) = (fb.width() as i32, fb.height() as i32);
        self.setup_pending();
        self.bins.reset(w, h);
        let full = Rect { x0: 0, y0: 0, x1: w - 1, y1: h - 1 };
        let within = |scissor: Option<ScissorBox>, r: Rect| match scissor {
            None => Some(r),
            Some(s) => s.raster_rect(w, h).and_then(|s| intersect(s, r)),
        };
        for (index, op) in self.ops.iter_mut().enumerate() {
            match op {
                Some(Op::Clear(c)) => {
                    if let Some(rect) = within(c.scissor, full) {
                        c.rect = rect;
                        self.bins.add(index as u32, rect);
                    }
                }
                Some(Op::Prim(p)) => {
                    let scissor = self.states[p.state as usize].scissor;
                    if let Some(bbox) = p.bbox.clip_to(w, h).and_then(|b| within(scissor, b)) {
                        p.bbox = bbox;
                        self.bins.add(index as u32, bbox);
                    }
                }
                None => {}
            }
        }
    }

    fn finish(&mut self) {
        self.commands.clear();
        self.states.clear();
        self.ops.clear();
    }

    /// Rasterize: one task per band of 64 rasterizer rows (a row of tiles); within a band,
    /// tiles left to right, each running its list in order.
    fn execute(&self, fb: &mut Framebuffer) {
        let geom = Geometry::of(fb);
        let (color, depth) = fb.color_and_depth_mut();
        let band_len = TILE_SIZE as usize * geom.width;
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
        let band_len = TILE_SIZE as usize * geom.width;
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

    fn run_band(&self, geom: &Geometry, ty: usize, color: &mut [[u8; 4]], depth: &mut [u32]) {
        let rows = (color.len() / geom.width) as i32;
        let y0 = ty as i32 * TILE_SIZE;
        let mut target = BandTarget {
            color,
            depth,
            width: geom.width,
            height: geom.height,
            depth_bits: geom.depth_bits,
            gl_row0: geom.height - y0 - rows,
        };
        for tx in 0..self.bins.tiles_x {
            let x0 = tx as i32 * TILE_SIZE;
            let rect = Rect { x0, y0, x1: (x0 + TILE_SIZE).min(geom.width as i32) - 1, y1: y0 + rows - 1 };
            run_tile(&mut target, rect, &self.bins.lists[ty * self.bins.tiles_x + tx], &self.ops, &self.states);
        }
    }
}

/// Set up one command: the operation to bin, or None when it draws nothing.
fn setup_command(cmd: &Command, states: &[FragmentState]) -> Option<Op> {
    let (w, h) = (UNCLIPPED, UNCLIPPED);
    let prim = match *cmd {
        Command::Clear { color, depth, color_mask, scissor } => {
            let rect = Rect { x0: 0, y0: 0, x1: -1, y1: -1 };
            let op = ClearOp { color: color.map(clear_color_to_unorm8), color_mask, depth, scissor, rect };
            if op.depth.is_none() && (op.color.is_none() || color_mask == [false; 4]) {
                return None;
            }
            return Some(Op::Clear(op));
        }
        Command::Triangle { state, v } => {
            crate::setup_tri::setup_triangle(&v, states[state as usize].flat, w, h, state)
        }
        Command::Line { state, v, width } => {
            crate::setup_line::setup_line(&v, width, states[state as usize].flat, w, h, state)
        }
        Command::Point { state, v, size } => crate::setup_point::setup_point(&v, size, w, h, state),
    }?;
    Some(Op::Prim(prim))
}

struct Geometry {
    width: usize,
    height: i32,
    depth_bits: u32,
}

impl Geometry {
    fn of(fb: &Framebuffer) -> Geometry {
        Geometry { width: fb.width() as usize, height: fb.height() as i32, depth_bits: fb.depth_bits() }
    }
}

/// The pixels in both rectangles, if any.
fn intersect(a: Rect, b: Rect) -> Option<Rect> {
    let r = Rect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
}
