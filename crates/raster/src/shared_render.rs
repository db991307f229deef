//! A scene rendered by whichever threads are free: [`RenderJob`].
//!
//! [`Scene::render`] forks rayon tasks over the bands of rows. A caller with its own thread
//! structure (the context's raster thread, helped by the application thread while that one
//! would otherwise wait) instead prepares the scene into a job and lets each thread claim
//! bands one at a time from a counter. Every band still runs its tiles' commands in
//! submission order, and no two threads draw the same band, so the image is the one
//! [`Scene::render`] gives, whoever draws which band.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use crate::Scene;
use crate::bins::TILE_SIZE;
use crate::scene::Geometry;
use glimmer_framebuffer::Framebuffer;

/// A prepared scene and the framebuffer it draws into, split in bands of 64 rows (a row of
/// tiles) that threads claim with [`RenderJob::help`]; [`RenderJob::finish`] waits for the
/// last band and gives both back.
pub struct RenderJob {
    scene: Scene,
    /// Not touched while bands are drawn (only through `color` and `depth`), until `finish`.
    fb: Framebuffer,
    color: *mut [u8; 4],
    color_len: usize,
    depth: *mut u32,
    depth_len: usize,
    geom: Geometry,
    bands: usize,
    /// The bands in the order they are claimed: most operations first, so that the last
    /// bands claimed are short ones and neither thread waits long for the other at the end.
    order: Vec<usize>,
    /// The next band to claim (an index into `order`), and how many are drawn.
    next: AtomicUsize,
    done: AtomicUsize,
    /// The first panic while drawing a band (a bug): `finish` raises it again.
    panic: Mutex<Option<Box<dyn Any + Send>>>,
}

// SAFETY: the raw pointers address the framebuffer the job owns; each band's pixels are
// reached only by the one thread that claimed the band (the counter hands every index out
// once), and the framebuffer itself only after every band is done (`finish`). The scene is
// only read while bands are drawn.
unsafe impl Send for RenderJob {}
unsafe impl Sync for RenderJob {}

impl Scene {
    /// Set up and bin everything stored, for `fb`, as a job that threads draw band by band.
    pub fn into_job(mut self, mut fb: Framebuffer) -> RenderJob {
        self.prepare(&fb);
        let geom = Geometry::of(&fb);
        let bands = (geom.height as usize).div_ceil(TILE_SIZE as usize);
        let order = self.bins.bands_by_work(bands);
        let (color, depth) = fb.color_and_depth_mut();
        let (color_len, depth_len) = (color.len(), depth.len());
        let (color, depth) = (color.as_mut_ptr(), depth.as_mut_ptr());
        RenderJob {
            scene: self,
            fb,
            color,
            color_len,
            depth,
            depth_len,
            geom,
            bands,
            order,
            next: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            panic: Mutex::new(None),
        }
    }
}

impl RenderJob {
    /// Whether some band is not claimed yet (a thread calling [`RenderJob::help`] would draw).
    pub fn has_unclaimed_bands(&self) -> bool {
        self.next.load(Ordering::Relaxed) < self.order.len()
    }

    /// Draw bands not yet claimed by another thread until none is left.
    pub fn help(&self) {
        let band_len = TILE_SIZE as usize * self.geom.width;
        loop {
            let Some(&ty) = self.order.get(self.next.fetch_add(1, Ordering::Relaxed)) else {
                return;
            };
            // Band `ty` counts from the end of the buffers (rasterizer row 0 is the last
            // stored row), as `Scene::execute` takes them with `rchunks`.
            let band = |len: usize| {
                let end = len.saturating_sub(ty * band_len);
                (end.saturating_sub(band_len), end)
            };
            let (c0, c1) = band(self.color_len);
            let (d0, d1) = if self.depth_len == 0 { (0, 0) } else { band(self.depth_len) };
            // SAFETY: band `ty` is claimed by this thread alone (see `unsafe impl Sync`), and
            // its ranges lie inside the buffers and are disjoint from every other band's.
            let (color, depth) = unsafe {
                (
                    std::slice::from_raw_parts_mut(self.color.add(c0), c1 - c0),
                    std::slice::from_raw_parts_mut(self.depth.add(d0), d1 - d0),
                )
            };
            let drawn = catch_unwind(AssertUnwindSafe(|| self.scene.run_band(&self.geom, ty, color, depth)));
            if let Err(payload) = drawn {
                self.panic.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(payload);
            }
            self.done.fetch_add(1, Ordering::Release);
        }
    }

    /// Draw what is left, wait until every band is drawn and every other handle to the job
    /// is dropped, and give back the (emptied) scene and the framebuffer. A panic while
    /// drawing a band is raised again here.
    pub fn finish(mut job: Arc<RenderJob>) -> (Scene, Framebuffer) {
        job.help();
        let mut spins = 0u32;
        let mut job = loop {
            if job.done.load(Ordering::Acquire) == job.bands {
                match Arc::try_unwrap(job) {
                    Ok(j) => break j,
                    Err(shared) => job = shared,
                }
            }
            // Another thread is finishing a band (a fraction of a millisecond).
            spins += 1;
            if spins < 64 {
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        };
        if let Some(payload) = job.panic.get_mut().unwrap_or_else(|p| p.into_inner()).take() {
            resume_unwind(payload);
        }
        job.scene.finish();
        (job.scene, job.fb)
    }
}
