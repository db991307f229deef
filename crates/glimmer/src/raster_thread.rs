//! Rasterizing a full chunk of the scene on a background thread while the application thread
//! keeps transforming and lighting the next one.
//!
//! Chunks are rendered strictly one after the other, in submission order (a new chunk starts
//! only after the previous one has finished), so the image is the same as rendering
//! everything at glFinish, whatever the thread count. While a chunk is in flight the context
//! holds a 1×1 stand-in framebuffer (size and depth bits are read from `Context::format`);
//! every path that reads or replaces the pixels goes through [`Context::flush_scene`], which
//! waits for the chunk first.
//!
//! The thread is started by the first chunk and lives as long as the context (a frame hands
//! over a chunk every 4096 primitives: starting a thread for each would cost more than its
//! setup saves).
//!
//! A chunk is drawn as a [`RenderJob`]: the raster thread claims its bands one at a time, and
//! so does the application thread when it has to wait for the chunk (to hand over the next one,
//! or to read pixels) — instead of sleeping. Two threads for two cores, and no thread pool to
//! wake per chunk. The frame's last chunk, drawn at glFinish while nothing else runs, is
//! binned on the application thread and drawn on rayon's pool (`Scene::render`).

use std::panic::AssertUnwindSafe;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use glimmer_framebuffer::Framebuffer;
use glimmer_raster::{RenderJob, Scene};

use crate::Context;

/// A chunk to render, or a rendered one (with the panic, if rendering panicked).
type Chunk = (Scene, Framebuffer);
type Rendered = std::thread::Result<Chunk>;

#[derive(Default)]
pub(crate) struct RasterThread {
    worker: Option<Worker>,
    /// Whether the worker holds a chunk (and the real framebuffer).
    in_flight: bool,
    /// A rendered (empty) scene, kept for its allocations.
    spare_scene: Option<Scene>,
    /// Stands in (1×1) for the framebuffer while it is on the background thread.
    placeholder: Option<Framebuffer>,
}

struct Worker {
    chunks: Sender<Chunk>,
    rendered: Receiver<Rendered>,
    /// The chunk being drawn, once set up: the application thread draws some of its bands
    /// when it has to wait for it anyway.
    current: Arc<Mutex<Option<Arc<RenderJob>>>>,
    handle: JoinHandle<()>,
}

impl Worker {
    fn start() -> std::io::Result<Worker> {
        let (chunks, todo) = channel::<Chunk>();
        let (done, rendered) = channel::<Rendered>();
        let current = Arc::new(Mutex::new(None));
        let published = Arc::clone(&current);
        let handle = std::thread::Builder::new().name("glimmer-raster".into()).spawn(move || {
            while let Ok((scene, fb)) = todo.recv() {
                let result = std::panic::catch_unwind(AssertUnwindSafe(|| {
                    let job = Arc::new(scene.into_job(fb));
                    set_current(&published, Some(Arc::clone(&job)));
                    job.help();
                    set_current(&published, None);
                    RenderJob::finish(job)
                }));
                if done.send(result).is_err() {
                    break;
                }
            }
        })?;
        Ok(Worker { chunks, rendered, current, handle })
    }

    /// Draw bands of the chunk being drawn, if it is set up and has bands left.
    fn help(&self) {
        let job = self.current.lock().ok().and_then(|c| c.clone());
        if let Some(job) = job {
            job.help();
        }
    }
}

fn set_current(slot: &Mutex<Option<Arc<RenderJob>>>, job: Option<Arc<RenderJob>>) {
    // A poisoned lock only means a panic elsewhere while holding it: the value is still usable.
    let mut guard = slot.lock().unwrap_or_else(|p| p.into_inner());
    *guard = job;
}

impl Drop for RasterThread {
    fn drop(&mut self) {
        if let Some(worker) = self.worker.take() {
            // Closing the channel ends the thread's loop once the chunk in flight is done.
            drop(worker.chunks);
            let _ = worker.handle.join();
        }
    }
}

impl Context {
    /// Start rendering everything stored so far in the background (after the previous chunk).
    pub(crate) fn render_scene_in_background(&mut self) {
        self.wait_for_raster_thread();
        if self.scene.is_empty() {
            return;
        }
        if self.raster_thread.worker.is_none() {
            match Worker::start() {
                Ok(w) => self.raster_thread.worker = Some(w),
                // No thread: render here instead.
                Err(_) => return self.scene.render(&mut self.framebuffer),
            }
        }
        let placeholder = match self.raster_thread.placeholder.take() {
            Some(p) => p,
            None => match Framebuffer::new(1, 1, 0) {
                Ok(p) => p,
                Err(_) => return self.scene.render(&mut self.framebuffer),
            },
        };
        let spare = self.raster_thread.spare_scene.take().unwrap_or_default();
        let scene = std::mem::replace(&mut self.scene, spare);
        let fb = std::mem::replace(&mut self.framebuffer, placeholder);
        let worker = self.raster_thread.worker.as_ref().expect("started above");
        match worker.chunks.send((scene, fb)) {
            Ok(()) => self.raster_thread.in_flight = true,
            // The thread is gone (it cannot be: it only stops when the channel closes); take
            // the chunk back and render it here.
            Err(std::sync::mpsc::SendError((mut scene, fb))) => {
                self.raster_thread.placeholder = Some(std::mem::replace(&mut self.framebuffer, fb));
                scene.render(&mut self.framebuffer);
                self.raster_thread.spare_scene = Some(scene);
                self.raster_thread.worker = None;
            }
        }
    }

    /// Wait for the background chunk, if any, and take the framebuffer back.
    pub(crate) fn wait_for_raster_thread(&mut self) {
        if !std::mem::take(&mut self.raster_thread.in_flight) {
            return;
        }
        let worker = self.raster_thread.worker.as_ref().expect("a chunk in flight has a worker");
        // Rather than sleep until the chunk is drawn, draw some of its bands.
        worker.help();
        match worker.rendered.recv() {
            Ok(Ok((scene, fb))) => {
                let placeholder = std::mem::replace(&mut self.framebuffer, fb);
                self.raster_thread.placeholder = Some(placeholder);
                self.raster_thread.spare_scene = Some(scene);
            }
            // Rendering panicked (a bug): the framebuffer is lost with it; re-raise here, as
            // rendering on this thread would have.
            Ok(Err(panic)) => {
                self.raster_thread.worker = None;
                std::panic::resume_unwind(panic)
            }
            // The thread vanished without answering (it cannot, short of being killed): the
            // drawing so far is lost; go on with a cleared framebuffer rather than crash.
            Err(_) => {
                self.raster_thread.worker = None;
                let f = self.format;
                if let Ok(fb) = Framebuffer::new(f.width, f.height, f.depth_bits) {
                    self.framebuffer = fb;
                }
            }
        }
    }
}
