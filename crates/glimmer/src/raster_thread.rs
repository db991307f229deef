//! Rasterizing full chunks of the scene on a background thread while the application thread
//! keeps transforming and lighting the next ones.
//!
//! Chunks go to a [`BandPipeline`]: every band of the framebuffer draws them strictly in
//! submission order, so the image is the same as rendering everything at glFinish, whatever
//! the thread count. The raster thread draws bands as chunks arrive; the application thread
//! draws them too whenever it has to wait (to hand over another chunk while
//! [`MAX_IN_FLIGHT`] are pending, or to read pixels) instead of sleeping. Since bands do not
//! wait for each other, neither thread waits at the end of a chunk for the other's last band.
//!
//! From the first chunk handed over until the framebuffer is needed again, the pipeline holds
//! it and the context holds a 1×1 stand-in (size and depth bits are read from
//! `Context::format`); every path that reads or replaces the pixels goes through
//! [`Context::flush_scene`], which takes the framebuffer back first.
//!
//! The thread is started by the first chunk and lives as long as the context (a frame hands
//! over a chunk every 2048 commands, the first ones after glFinish sooner: starting a thread
//! for each would cost more than its setup saves).

use std::collections::VecDeque;
use std::sync::Arc;
use std::thread::JoinHandle;

use glimmer_framebuffer::Framebuffer;
use glimmer_raster::{BandPipeline, RowCopy, Scene};

use crate::Context;
use crate::pipeline::{CHUNK_COMMANDS, SCENE_CAPACITY};

/// Chunks handed over and not yet drawn, at most: while the threads draw one, the next ones
/// wait, so that they go on to them without waiting for the application thread (which sets
/// up another meanwhile). (2 chunks of 4 Ki commands: mid_lists and spheres_8lights ~8 %
/// slower than 3 of 2 Ki.)
const MAX_IN_FLIGHT: usize = 3;

/// Drawn scenes kept for reuse, at most; the oldest is reused first.
///
/// A scene's records are written by this thread and read by the raster threads: storing
/// into lines another core has read since costs each store a transfer of the line's
/// ownership, which on this 2-core virtual machine ranged from a few ns to ~60 ns a 128-byte
/// record (the application thread's stores backing up behind them; `bench/diag/
/// cross_core_stores.c`). Reusing the scene drawn longest ago (instead of the one just
/// drawn, still in the raster thread's cache) gives its lines the most time to leave that
/// cache: spheres_8lights 0.94–0.97× the time with 6 spares (two runs of 30–40 paired rounds;
/// 3 spares 0.98×, 9 0.97×), the other scenes 0.94–1.03×; peak RSS unchanged at 800×600
/// (the spares beyond the chunks in flight are rarely all there).
const SPARES: usize = 6;

pub(crate) struct RasterThread {
    pipeline: Arc<BandPipeline>,
    worker: Option<JoinHandle<()>>,
    /// Drawn (empty) scenes, kept for their allocations, the oldest first.
    spare_scenes: VecDeque<Scene>,
    /// Stands in (1×1) for the framebuffer while the pipeline holds it.
    placeholder: Option<Framebuffer>,
    /// Stored commands at which the scene is handed over next ([`RasterThread::chunk_limit`]).
    next_chunk: usize,
}

/// Commands of the first chunk after the framebuffer was taken back (at glFinish, say):
/// while this thread fills it, the raster thread has nothing to draw. Later chunks double
/// up to [`CHUNK_COMMANDS`] (fewer hand-overs). Against first chunks of 2048 (session 12,
/// paired rounds): the Red Book scenes 0.79–0.93× the time (a frame of a few hundred to
/// three thousand large triangles had been one chunk, drawn after the application thread
/// stored all of it), spheres_8lights 0.96×, the others 0.98–0.99×; 64 and 128 measured no
/// better than 256.
const FIRST_CHUNK: usize = 256;

impl Default for RasterThread {
    fn default() -> Self {
        RasterThread {
            pipeline: Arc::default(),
            worker: None,
            spare_scenes: VecDeque::new(),
            placeholder: None,
            next_chunk: FIRST_CHUNK,
        }
    }
}

impl RasterThread {
    /// Stored scene commands at which the scene is handed to the raster thread: [`FIRST_CHUNK`]
    /// after the framebuffer was taken back, doubling with each chunk up to [`CHUNK_COMMANDS`].
    pub(crate) fn chunk_limit(&self) -> usize {
        self.next_chunk
    }

    /// Start the raster thread if it is not running; false if it cannot be started.
    fn ensure_worker(&mut self) -> bool {
        if self.worker.is_none() {
            let pipeline = Arc::clone(&self.pipeline);
            match std::thread::Builder::new().name("glimmer-raster".into()).spawn(move || pipeline.work()) {
                Ok(handle) => self.worker = Some(handle),
                Err(_) => return false,
            }
        }
        true
    }

    fn keep_finished(&mut self) {
        for scene in self.pipeline.take_finished() {
            // Enough spares that no chunk's memory is freed and faulted in again (one spare:
            // small_triangles took ~420 page faults per frame).
            if self.spare_scenes.len() < SPARES {
                self.spare_scenes.push_back(scene);
            }
        }
    }
}

impl Drop for RasterThread {
    fn drop(&mut self) {
        if let Some(worker) = self.worker.take() {
            // The thread returns once its current band is drawn; bands left undrawn are
            // dropped with the pipeline (and the framebuffer with them).
            self.pipeline.stop();
            let _ = worker.join();
        }
    }
}

impl Context {
    /// Hand everything stored so far to the raster thread, after the chunks already handed
    /// over (drawing bands first while [`MAX_IN_FLIGHT`] are pending).
    pub(crate) fn render_scene_in_background(&mut self) {
        if self.scene.is_empty() {
            return;
        }
        let rt = &mut self.raster_thread;
        if !rt.pipeline.is_attached() && !rt.ensure_worker() {
            // No thread: render here instead.
            return self.scene.render(&mut self.framebuffer);
        }
        rt.next_chunk = (rt.next_chunk * 2).min(CHUNK_COMMANDS);
        let pending = rt.pipeline.wait_until_pending_at_most(MAX_IN_FLIGHT - 1);
        rt.keep_finished();
        if !self.submit_scene() {
            self.scene.render(&mut self.framebuffer);
        }
        // If the raster thread had drawn every chunk before this one, this thread is the
        // bound: the next chunk's triangles' setup is left to the thread that bins it (see
        // `Scene::defer_setup`). (Records written with non-temporal stores in the same case
        // were 0.95× the time on spheres_8lights in session 5 but 1.00× in 90 paired rounds
        // of session 7; they were dropped in session 12, see BENCHMARKS.md, history 19.)
        let app_bound = pending == 0;
        self.scene.defer_setup(app_bound);
    }

    /// Queue the stored scene as the pipeline's next chunk (attaching the framebuffer first if
    /// the pipeline does not hold it), or return false, doing nothing, if no stand-in
    /// framebuffer can be made (then nothing is attached: the caller renders here).
    fn submit_scene(&mut self) -> bool {
        let rt = &mut self.raster_thread;
        if !rt.pipeline.is_attached() {
            let placeholder = match rt.placeholder.take() {
                Some(p) => p,
                None => match Framebuffer::new(1, 1, 0) {
                    Ok(p) => p,
                    Err(_) => return false,
                },
            };
            rt.pipeline.attach(std::mem::replace(&mut self.framebuffer, placeholder));
        }
        let spare = rt.spare_scenes.pop_front().unwrap_or_else(|| Scene::with_capacity(SCENE_CAPACITY));
        rt.pipeline.submit(std::mem::replace(&mut self.scene, spare));
        true
    }

    /// Rasterize everything drawn so far into the framebuffer, the chunks handed over first,
    /// and take the framebuffer back: the rest as one more chunk, drawn by both threads, when
    /// the raster thread runs (no thread pool to wake, whose spinning workers would then
    /// compete with the raster thread), else on rayon's pool.
    pub(crate) fn flush_scene(&mut self) {
        self.flush_bitmap_cache();
        self.submit_rest();
        self.wait_for_raster_thread();
        if !self.scene.is_empty() {
            self.scene.render(&mut self.framebuffer);
        }
    }

    /// [`Context::flush_scene`], handing the colour rows to `copy` (see
    /// [`Context::finish_copying_rows`]): band by band as each draws its last chunk when the
    /// pipeline holds the framebuffer, else all at once at the end.
    pub(crate) fn flush_scene_copying(&mut self, copy: &RowCopy<'_>) {
        self.flush_bitmap_cache();
        self.submit_rest();
        if self.scene.is_empty() {
            let fb = self.raster_thread.pipeline.detach_copying(copy);
            if fb.is_some() {
                return self.take_back(fb);
            }
        }
        // Nothing handed over (or the scene could not be): drawn here, copied after.
        self.flush_scene();
        copy(0, self.framebuffer.color());
    }

    /// Wait for the chunks handed over, if any (drawing bands meanwhile), and take the
    /// framebuffer back.
    pub(crate) fn wait_for_raster_thread(&mut self) {
        let fb = self.raster_thread.pipeline.detach();
        self.take_back(fb);
    }

    /// The rest of the stored scene as one more chunk, when the raster thread runs (if it
    /// cannot be handed over, the scene stays, for the caller to render).
    fn submit_rest(&mut self) {
        if self.raster_thread.worker.is_some() && !self.scene.is_empty() {
            let _ = self.submit_scene();
        }
    }

    /// Put the framebuffer the pipeline gave back (if any) in place of the stand-in, and keep
    /// the drawn scenes for reuse.
    fn take_back(&mut self, fb: Option<Framebuffer>) {
        let rt = &mut self.raster_thread;
        if let Some(fb) = fb {
            rt.placeholder = Some(std::mem::replace(&mut self.framebuffer, fb));
            rt.next_chunk = FIRST_CHUNK;
        }
        rt.keep_finished();
    }
}

#[cfg(test)]
mod tests {
    use crate::Context;
    use glimmer_state::gl;

    /// The first chunk after the framebuffer comes back is `FIRST_CHUNK` commands, and each
    /// chunk after it twice the one before, up to `CHUNK_COMMANDS`.
    #[test]
    fn chunks_start_small_after_the_framebuffer_comes_back() {
        let mut ctx = Context::new(16, 16).unwrap();
        let mut limits = vec![ctx.raster_thread.chunk_limit()];
        for _ in 0..6000 {
            ctx.gl_begin(gl::TRIANGLES);
            for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
                ctx.gl_vertex4f(x, y, 0.0, 1.0);
            }
            ctx.gl_end();
            let limit = ctx.raster_thread.chunk_limit();
            if limits.last() != Some(&limit) {
                limits.push(limit);
            }
        }
        assert_eq!(limits, [256, 512, 1024, 2048]);
        ctx.finish();
        assert_eq!(ctx.raster_thread.chunk_limit(), 256);
    }

    /// Large draws go to the scene in parts that fill it up to its chunk limit, so no scene
    /// grows past the room it was made with: sphere-sized immediate-mode draws (1,600
    /// triangles, as mid_spheres sends them) and one draw of 20,000, in order and as
    /// vertex arrays. (Drawn whole, two 1,600-triangle draws made a scene of 3,200 commands
    /// and doubled its memory; the image is the same either way, see
    /// `tests/chunked_raster.rs`.)
    #[test]
    fn draws_are_split_at_the_chunk_limit() {
        use crate::pipeline::SCENE_CAPACITY;
        let mut ctx = Context::new(64, 64).unwrap();
        let triangle = |ctx: &mut Context, t: usize| {
            let x = (t % 97) as f32 / 50.0 - 1.0;
            for (dx, dy) in [(0.0, 0.0), (0.1, 0.0), (0.0, 0.1)] {
                ctx.gl_vertex4f(x + dx, dy - 0.5, 0.0, 1.0);
            }
        };
        let mut max_len = 0;
        for draw in 0..12 {
            ctx.gl_begin(gl::TRIANGLES);
            for t in 0..(if draw == 11 { 20_000 } else { 1600 }) {
                triangle(&mut ctx, t);
            }
            ctx.gl_end();
            max_len = max_len.max(ctx.scene.len());
            assert!(ctx.scene.len() < ctx.raster_thread.chunk_limit(), "draw {draw}: the full chunk was handed over");
        }
        ctx.finish();
        let spares = &ctx.raster_thread.spare_scenes;
        assert!(spares.len() >= 2, "chunks were handed over");
        for scene in spares.iter().chain([&ctx.scene]) {
            assert_eq!(scene.capacity(), SCENE_CAPACITY, "a scene grew");
        }
        // The lower bound on a part (64 triangles) applies only near the limit.
        assert!(max_len > 1000);
    }

    /// With culling, a draw's parts are 8192 primitives whatever the chunk limit (whether a
    /// part takes Mesa's draw pipeline, which decides slivers' faces, depends on all of its
    /// vertices); without, as many as the scene has room for, 64 to 8192.
    #[test]
    fn parts_follow_the_chunk_limit_without_culling() {
        let mut ctx = Context::new(16, 16).unwrap();
        assert_eq!(ctx.part_primitives(), 256, "an empty scene: room for the first chunk");
        ctx.gl_begin(gl::TRIANGLES);
        for _ in 0..250 {
            for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
                ctx.gl_vertex4f(x, y, 0.0, 1.0);
            }
        }
        ctx.gl_end();
        assert_eq!(ctx.scene.len(), 250);
        assert_eq!(ctx.part_primitives(), 64, "6 left, raised to the least part");
        ctx.gl_enable(gl::CULL_FACE);
        assert_eq!(ctx.part_primitives(), 8192);
        ctx.finish();
    }
}

