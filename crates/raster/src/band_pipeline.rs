//! Scenes drawn one after the other into one framebuffer by whichever threads are free:
//! [`BandPipeline`].
//!
//! The framebuffer is split in bands of 64 rows (a row of tiles). Each band draws the
//! submitted scenes ("chunks") strictly in submission order, and no two threads draw the same
//! band at once, so the image is the one drawing every chunk with [`Scene::render`] in turn
//! gives, whoever draws what. But bands are independent of each other: band 3 may draw chunk
//! 5 while band 7 still draws chunk 4. A thread that runs out of bands in one chunk goes on
//! with the next one instead of waiting for the slowest band, and no thread waits while a
//! chunk is handed over.
//!
//! A chunk is binned by the first free thread (the raster thread, or the application thread
//! when it waits), and given back for reuse once every band has drawn it.
//!
//! [`BandPipeline::detach_copying`] also hands each band's pixels to a copy (into the
//! application's buffer, at glFinish) as soon as the band has drawn the last chunk: bands are
//! copied by both threads, while others still draw, instead of the whole image by one thread
//! after all.

use std::any::Any;
use std::collections::VecDeque;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, OnceLock};

use crate::Scene;
use crate::bins::TILE_HEIGHT;
use crate::scene::Geometry;
use glimmer_framebuffer::Framebuffer;

/// A submitted chunk: its scene, binned once by one thread, and how many bands have still to
/// draw it.
struct Chunk {
    unbinned: Mutex<Option<Scene>>,
    binned: OnceLock<Scene>,
    bands_left: AtomicUsize,
}

/// One band's progress: the next chunk (by submission count) it draws, whether a thread
/// is drawing it, and whether [`BandPipeline::detach_copying`]'s copy has had its pixels.
struct Band {
    next: AtomicUsize,
    busy: AtomicBool,
    copied: AtomicBool,
}

/// What [`BandPipeline::detach_copying`] hands each band's pixels to: the index of the band's
/// first row in the framebuffer's colour buffer (rows bottom-up, as stored), and the band's
/// rows (`width` pixels each). Called from any helping thread, for disjoint rows.
pub type RowCopy<'a> = dyn Fn(usize, &[[u8; 4]]) + Sync + 'a;

/// The copy of a [`BandPipeline::detach_copying`] in progress, its lifetime erased: it is
/// called only with its band held and not yet copied, and `detach_copying` returns only once
/// every band is copied and none is held.
#[derive(Clone, Copy)]
struct CopyOut(*const RowCopy<'static>);

/// The framebuffer while the pipeline draws into it, and raw pointers to its buffers (each
/// band's pixels reached only by the thread holding the band).
struct Target {
    fb: Framebuffer,
    color: *mut [u8; 4],
    color_len: usize,
    depth: *mut u32,
    depth_len: usize,
    geom: Geometry,
}

/// What drawing band `ty` of chunk `k` came to.
enum Drawn {
    Yes,
    /// The chunk is not binned yet.
    NotReady,
    /// These bands are not the attached framebuffer's any more.
    Stale,
}

#[derive(Default)]
struct State {
    target: Option<Target>,
    /// One per band of the attached framebuffer (replaced at each attach: a thread still
    /// holding the previous ones draws nothing with them, see `draw_band`).
    bands: Arc<[Band]>,
    /// Chunks submitted and not yet given back, oldest first; `first` is the submission
    /// count of the oldest.
    chunks: VecDeque<Arc<Chunk>>,
    first: usize,
    /// Whether the raster threads should return from [`BandPipeline::work`].
    stopping: bool,
    /// The first panic while drawing a band (a bug): raised again on the application thread.
    panic: Option<Box<dyn Any + Send>>,
    /// The band copy of a `detach_copying` in progress.
    copy: Option<CopyOut>,
    /// Threads asleep on `changed`: a change with none is signalled without a system call.
    sleepers: usize,
}

impl State {
    fn chunk(&self, k: usize) -> Option<&Arc<Chunk>> {
        k.checked_sub(self.first).and_then(|i| self.chunks.get(i))
    }
}

/// Chunks of a scene drawn band by band, in order per band, by every thread that helps; see
/// the module documentation.
pub struct BandPipeline {
    state: Mutex<State>,
    /// Signalled (with `state` locked) when a chunk is submitted, binned or finished, and on
    /// stop.
    changed: Condvar,
    /// Chunks submitted so far.
    submitted: AtomicUsize,
    /// Changes signalled so far: a thread about to sleep watches it for a moment first.
    changes: AtomicUsize,
}

// SAFETY: the raw pointers in `Target` address the framebuffer the pipeline owns; a band's
// pixels are reached only by the thread that set the band's `busy` flag, and the framebuffer
// itself only once every band has drawn every chunk (`detach`).
unsafe impl Send for BandPipeline {}
unsafe impl Sync for BandPipeline {}

impl Default for BandPipeline {
    fn default() -> Self {
        Self::new()
    }
}

impl BandPipeline {
    pub fn new() -> Self {
        BandPipeline { state: Mutex::default(), changed: Condvar::new(), submitted: AtomicUsize::new(0), changes: AtomicUsize::new(0) }
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        // A poisoned lock only means a panic elsewhere while holding it: the value is usable.
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Signal a change made visible to waiters: taking the lock first, so that a thread
    /// between its check and its wait (it holds the lock) cannot miss it.
    fn signal(&self) {
        let state = self.lock();
        self.notify(state);
    }

    /// Make a change made under `state` known: to the watching threads by `changes`, to the
    /// sleeping ones by the condition variable (a system call, made only when one sleeps:
    /// std's condition variable makes one at every notification otherwise).
    fn notify(&self, state: MutexGuard<'_, State>) {
        self.changes.fetch_add(1, Ordering::Release);
        let sleepers = state.sleepers;
        drop(state);
        if sleepers > 0 {
            self.changed.notify_all();
        }
    }

    /// Wait for the next change after `seen` changes (read with the lock held, after finding
    /// nothing ready): watch `changes` for a moment (about 20 µs; a chunk usually comes
    /// soon, and waking a sleeping thread costs a system call on each side and the wake-up's
    /// latency), then sleep until one is signalled.
    fn wait_for_change(&self, seen: usize) {
        const SPINS: u32 = 2000;
        for _ in 0..SPINS {
            if self.changes.load(Ordering::Acquire) != seen {
                return;
            }
            std::hint::spin_loop();
        }
        let mut state = self.lock();
        // (`changes` only moves with the lock held: checked under it, no signal is missed.)
        if self.changes.load(Ordering::Acquire) == seen && !state.stopping {
            state.sleepers += 1;
            let mut state = self.changed.wait(state).unwrap_or_else(|p| p.into_inner());
            state.sleepers -= 1;
        }
    }

    /// Whether a framebuffer is attached (chunks may be in progress).
    pub fn is_attached(&self) -> bool {
        self.lock().target.is_some()
    }

    /// Draw the chunks submitted from now on into `fb` (none is attached).
    pub fn attach(&self, mut fb: Framebuffer) {
        let geom = Geometry::of(&fb);
        let bands = (geom.height as usize).div_ceil(TILE_HEIGHT as usize);
        let (color, depth) = fb.color_and_depth_mut();
        let (color_len, depth_len) = (color.len(), depth.len());
        let (color, depth) = (color.as_mut_ptr(), depth.as_mut_ptr());
        let mut state = self.lock();
        assert!(state.target.is_none(), "a framebuffer is attached already");
        let submitted = self.submitted.load(Ordering::Relaxed);
        // (Chunks of an earlier attachment still queued are all drawn, waiting to be taken
        // back: the new bands start after them.)
        state.bands = (0..bands).map(|_| Band { next: AtomicUsize::new(submitted), busy: AtomicBool::new(false), copied: AtomicBool::new(false) }).collect();
        state.target = Some(Target { fb, color, color_len, depth, depth_len, geom });
    }

    /// Queue `scene` after the chunks before (a framebuffer is attached).
    pub fn submit(&self, scene: Scene) {
        let mut state = self.lock();
        assert!(state.target.is_some(), "a framebuffer is attached");
        let bands = state.bands.len();
        state.chunks.push_back(Arc::new(Chunk {
            unbinned: Mutex::new(Some(scene)),
            binned: OnceLock::new(),
            bands_left: AtomicUsize::new(bands),
        }));
        self.submitted.fetch_add(1, Ordering::Release);
        self.notify(state);
    }

    /// The finished chunks' (emptied) scenes, oldest first, for reuse.
    pub fn take_finished(&self) -> Vec<Scene> {
        let mut state = self.lock();
        let mut out = Vec::new();
        while state.chunks.front().is_some_and(|c| c.bands_left.load(Ordering::Acquire) == 0) {
            let chunk = state.chunks.pop_front().expect("just looked at");
            state.first += 1;
            // Another thread may still hold it for a moment (it found the band done): then
            // its allocations are simply dropped.
            if let Some(mut scene) = Arc::into_inner(chunk).and_then(|c| c.binned.into_inner()) {
                scene.finish();
                out.push(scene);
            }
        }
        out
    }

    /// Bin the oldest chunk no thread has taken to bin yet, if any; true if one was binned.
    fn bin_one(&self) -> bool {
        let found = {
            let state = self.lock();
            let geom = state.target.as_ref().map(|t| t.geom);
            state.chunks.iter().find_map(|c| {
                let scene = c.unbinned.lock().unwrap_or_else(|p| p.into_inner()).take()?;
                Some((Arc::clone(c), scene, geom?))
            })
        };
        let Some((chunk, mut scene, geom)) = found else { return false };
        scene.prepare_for(&geom);
        // (Only this thread took the scene: the cell is empty.)
        let _ = chunk.binned.set(scene);
        self.signal();
        true
    }

    /// Bin and draw (band, chunk) pairs that are ready until none is, and copy the bands that
    /// are done during a `detach_copying`; true if any was drawn or copied.
    pub fn help(&self) -> bool {
        let mut drew = false;
        loop {
            let (bands, copying) = {
                let state = self.lock();
                (Arc::clone(&state.bands), state.copy.is_some())
            };
            let mut found = self.bin_one();
            let submitted = self.submitted.load(Ordering::Acquire);
            for (ty, band) in bands.iter().enumerate() {
                let to_copy = copying && !band.copied.load(Ordering::Acquire);
                if (band.next.load(Ordering::Acquire) >= submitted && !to_copy) || band.busy.swap(true, Ordering::Acquire) {
                    continue;
                }
                // Holding the band: draw every chunk it has not drawn yet that is binned.
                loop {
                    let k = band.next.load(Ordering::Relaxed);
                    if k >= self.submitted.load(Ordering::Acquire) {
                        break;
                    }
                    match self.draw_band(&bands, ty, k) {
                        Drawn::Yes => {
                            band.next.store(k + 1, Ordering::Release);
                            found = true;
                        }
                        Drawn::NotReady => break,
                        Drawn::Stale => {
                            band.busy.store(false, Ordering::Release);
                            return drew;
                        }
                    }
                }
                // Done with every chunk: copied out now, while its pixels are in this
                // thread's cache, if a copy is in progress.
                if band.next.load(Ordering::Relaxed) >= self.submitted.load(Ordering::Acquire)
                    && !band.copied.load(Ordering::Acquire)
                    && self.copy_band(&bands, ty)
                {
                    band.copied.store(true, Ordering::Release);
                    found = true;
                }
                // (A chunk submitted or binned after the last check is seen by the next pass.)
                band.busy.store(false, Ordering::Release);
            }
            if !found {
                return drew;
            }
            drew = true;
        }
    }

    /// Hand band `ty`'s pixels (held by this thread, in `bands`, done with every chunk) to the
    /// copy in progress; false if there is none (or these bands are stale).
    fn copy_band(&self, bands: &Arc<[Band]>, ty: usize) -> bool {
        let (copy, t) = {
            let state = self.lock();
            if !Arc::ptr_eq(bands, &state.bands) {
                return false;
            }
            let (Some(copy), Some(t)) = (state.copy, state.target.as_ref()) else { return false };
            (copy, (t.color, t.color_len, t.geom))
        };
        let (color_ptr, color_len, geom) = t;
        let band_len = TILE_HEIGHT as usize * geom.width;
        let end = color_len.saturating_sub(ty * band_len);
        let start = end.saturating_sub(band_len);
        // SAFETY: band `ty` is held by this thread alone and done drawing, its range lies
        // inside the attached colour buffer; the copy outlives this call (`CopyOut`).
        let (pixels, copy) = unsafe { (std::slice::from_raw_parts(color_ptr.add(start), end - start), &*copy.0) };
        let first_row = start.checked_div(geom.width).unwrap_or(0);
        if let Err(payload) = catch_unwind(AssertUnwindSafe(|| copy(first_row, pixels))) {
            self.lock().panic.get_or_insert(payload);
        }
        true
    }

    /// Draw band `ty` of chunk `k` (held by this thread, in `bands`).
    fn draw_band(&self, bands: &Arc<[Band]>, ty: usize, k: usize) -> Drawn {
        let (chunk, t) = {
            let state = self.lock();
            if !Arc::ptr_eq(bands, &state.bands) {
                return Drawn::Stale;
            }
            let (Some(chunk), Some(t)) = (state.chunk(k), state.target.as_ref()) else { return Drawn::Stale };
            (Arc::clone(chunk), (t.color, t.color_len, t.depth, t.depth_len, t.geom))
        };
        let Some(scene) = chunk.binned.get() else { return Drawn::NotReady };
        let (color_ptr, color_len, depth_ptr, depth_len, geom) = t;
        let band_len = TILE_HEIGHT as usize * geom.width;
        // Band `ty` counts from the end of the buffers (rasterizer row 0 is the last stored
        // row), as `Scene::execute` takes them with `rchunks`.
        let band = |len: usize| {
            let end = len.saturating_sub(ty * band_len);
            (end.saturating_sub(band_len), end)
        };
        let (c0, c1) = band(color_len);
        let (d0, d1) = if depth_len == 0 { (0, 0) } else { band(depth_len) };
        // SAFETY: band `ty` is held by this thread alone (its `busy` flag), its ranges lie
        // inside the attached buffers and are disjoint from every other band's, and the
        // framebuffer stays attached while a chunk has bands left (`detach` waits).
        let (color, depth) = unsafe {
            (std::slice::from_raw_parts_mut(color_ptr.add(c0), c1 - c0), std::slice::from_raw_parts_mut(depth_ptr.add(d0), d1 - d0))
        };
        let drawn = catch_unwind(AssertUnwindSafe(|| scene.run_band(&geom, ty, color, depth)));
        if let Err(payload) = drawn {
            self.lock().panic.get_or_insert(payload);
        }
        if chunk.bands_left.fetch_sub(1, Ordering::AcqRel) == 1 {
            self.signal();
        }
        Drawn::Yes
    }

    /// Whether some band is idle with a binned chunk to draw, or some chunk waits to be binned.
    fn ready(&self, state: &State) -> bool {
        let submitted = self.submitted.load(Ordering::Acquire);
        let unbinned = state.chunks.iter().any(|c| c.unbinned.lock().unwrap_or_else(|p| p.into_inner()).is_some());
        let copying = state.copy.is_some();
        unbinned
            || state.bands.iter().any(|b| {
                let k = b.next.load(Ordering::Acquire);
                !b.busy.load(Ordering::Acquire)
                    && ((k < submitted && state.chunk(k).is_some_and(|c| c.binned.get().is_some()))
                        || (copying && k >= submitted && !b.copied.load(Ordering::Acquire)))
            })
    }

    /// Chunks submitted that not every band has drawn yet.
    fn pending(state: &State) -> usize {
        state.chunks.iter().filter(|c| c.bands_left.load(Ordering::Acquire) > 0).count()
    }

    /// Help until at most `max` chunks are pending (sleeping only while nothing is ready to
    /// bin or draw), and return how many were pending when called. A panic while drawing a
    /// band is raised again here.
    pub fn wait_until_pending_at_most(&self, max: usize) -> usize {
        let mut at_call = None;
        loop {
            let mut state = self.lock();
            if let Some(payload) = state.panic.take() {
                drop(state);
                resume_unwind(payload);
            }
            let pending = Self::pending(&state);
            let first = *at_call.get_or_insert(pending);
            if pending <= max {
                return first;
            }
            if !self.ready(&state) {
                let seen = self.changes.load(Ordering::Acquire);
                drop(state);
                self.wait_for_change(seen);
            } else {
                drop(state);
            }
            self.help();
        }
    }

    /// Wait (helping) until every chunk is drawn, and give back the framebuffer, or None if
    /// none is attached. A panic while drawing a band is raised again here (the framebuffer
    /// stays attached).
    pub fn detach(&self) -> Option<Framebuffer> {
        if !self.is_attached() {
            return None;
        }
        self.wait_until_pending_at_most(0);
        self.release_bands();
        self.lock().target.take().map(|t| t.fb)
    }

    /// [`BandPipeline::detach`], handing each band's colour rows to `copy` as soon as the band
    /// has drawn every chunk (by whichever thread drew it last), or None, copying nothing, if
    /// no framebuffer is attached. `copy` has had every row when this returns. A panic while
    /// drawing or copying a band is raised again here.
    pub fn detach_copying(&self, copy: &RowCopy<'_>) -> Option<Framebuffer> {
        {
            let mut state = self.lock();
            state.target.as_ref()?;
            // SAFETY (lifetime erased): `copy` is called only until every band is copied,
            // which this function waits for before it clears `state.copy` and returns.
            let erased: *const RowCopy<'static> = unsafe { std::mem::transmute(copy as *const RowCopy<'_>) };
            state.copy = Some(CopyOut(erased));
        }
        self.signal();
        let finished = catch_unwind(AssertUnwindSafe(|| {
            self.wait_until_pending_at_most(0);
            // Bands the other threads have not copied: copied here (a band a thread holds
            // is copied by it, or left for the next pass).
            let bands = Arc::clone(&self.lock().bands);
            while !bands.iter().all(|b| b.copied.load(Ordering::Acquire)) {
                if !self.help() {
                    std::hint::spin_loop();
                }
            }
        }));
        // No thread takes up the copy once it is cleared (`copy_band` reads it under the lock,
        // holding its band); one that took it before holds its band until it is done.
        let payload = {
            let mut state = self.lock();
            state.copy = None;
            finished.err().or_else(|| state.panic.take())
        };
        self.release_bands();
        if let Some(payload) = payload {
            resume_unwind(payload);
        }
        self.lock().target.take().map(|t| t.fb)
    }

    /// Wait until no thread holds a band: every band has drawn every chunk, but a band may
    /// still be flagged busy by a thread that found nothing left.
    fn release_bands(&self) {
        let bands = Arc::clone(&self.lock().bands);
        while bands.iter().any(|b| b.busy.load(Ordering::Acquire)) {
            std::hint::spin_loop();
        }
    }

    /// The raster thread's loop: help while there is work, sleep while there is none, until
    /// [`BandPipeline::stop`].
    pub fn work(&self) {
        loop {
            if self.help() {
                continue;
            }
            let state = self.lock();
            if state.stopping {
                return;
            }
            if !self.ready(&state) {
                let seen = self.changes.load(Ordering::Acquire);
                drop(state);
                self.wait_for_change(seen);
            }
        }
    }

    /// Make [`BandPipeline::work`] return (once its current band is drawn).
    pub fn stop(&self) {
        let mut state = self.lock();
        state.stopping = true;
        self.notify(state);
    }
}
