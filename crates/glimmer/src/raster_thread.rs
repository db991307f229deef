//! Rasterizing full chunks of the scene on a background thread while the application thread
//! keeps transforming and lighting the next ones.
//!
//! Chunks are rendered strictly one after the other, in submission order (a chunk starts only
//! after the previous one has finished), so the image is the same as rendering everything at
//! glFinish, whatever the thread count. Up to [`MAX_IN_FLIGHT`] chunks are handed over at a
//! time, so that the raster thread goes from one to the next without waiting for the
//! application thread. From the first chunk handed over until the framebuffer is needed again,
//! the raster thread holds it and the context holds a 1×1 stand-in (size and depth bits are
//! read from `Context::format`); every path that reads or replaces the pixels goes through
//! [`Context::flush_scene`], which takes the framebuffer back first.
//!
//! The thread is started by the first chunk and lives as long as the context (a frame hands
//! over a chunk every 4096 primitives: starting a thread for each would cost more than its
//! setup saves).
//!
//! A chunk is drawn as a [`RenderJob`]: the raster thread claims its bands one at a time, and
//! so does the application thread when it has to wait (to hand over another chunk, or to read
//! pixels) — instead of sleeping. Two threads for two cores, and no thread pool to wake per
//! chunk. The frame's last chunk, drawn at glFinish while nothing else runs, is binned on the
//! application thread and drawn on rayon's pool (`Scene::render`).

use std::collections::VecDeque;
use std::panic::AssertUnwindSafe;
use std::sync::mpsc::{Sender, channel};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

use glimmer_framebuffer::Framebuffer;
use glimmer_raster::{RenderJob, Scene};

use crate::Context;

/// Chunks handed over and not yet drawn, at most: while the raster thread draws one, the next
/// waits in its queue, so that it goes on to it without waiting for the application thread
/// (and the application thread sets up a third meanwhile).
const MAX_IN_FLIGHT: usize = 2;

/// To the raster thread.
enum ToWorker {
    /// Draw this chunk, into the framebuffer given with it or, with None, the one it holds.
    Chunk(Scene, Option<Framebuffer>),
    /// Give the framebuffer back (once the chunks sent before are drawn).
    GiveBack,
}

/// From the raster thread, in the order of the messages answered.
enum FromWorker {
    /// A chunk is drawn: its (emptied) scene, kept for its allocations.
    Drawn(Scene),
    Framebuffer(Framebuffer),
}

/// An answer, or the panic that came instead (a bug; the framebuffer is lost with it).
type Reply = std::thread::Result<FromWorker>;

#[derive(Default)]
pub(crate) struct RasterThread {
    worker: Option<Worker>,
    /// Chunks sent and not yet reported drawn.
    in_flight: usize,
    /// Whether the worker holds the framebuffer (from the first chunk sent until it is
    /// given back).
    holds_framebuffer: bool,
    /// Drawn (empty) scenes, kept for their allocations.
    spare_scenes: Vec<Scene>,
    /// Stands in (1×1) for the framebuffer while it is on the background thread.
    placeholder: Option<Framebuffer>,
}

/// What the raster thread shares with the application thread, under one lock: the chunk it
/// draws (once binned), its answers, and whether it has stopped. The condition variable is
/// signalled when any of them changes, so a waiting application thread wakes both to help
/// with a new chunk and to take an answer.
#[derive(Default)]
struct Shared {
    state: Mutex<SharedState>,
    changed: Condvar,
}

#[derive(Default)]
struct SharedState {
    current: Option<Arc<RenderJob>>,
    replies: VecDeque<Reply>,
    stopped: bool,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, SharedState> {
        // A poisoned lock only means a panic elsewhere while holding it: the value is still usable.
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn update(&self, f: impl FnOnce(&mut SharedState)) {
        f(&mut self.lock());
        self.changed.notify_all();
    }
}

/// Marks the shared state stopped when the raster thread ends, however it ends.
struct StopGuard(Arc<Shared>);

impl Drop for StopGuard {
    fn drop(&mut self) {
        self.0.update(|s| s.stopped = true);
    }
}

struct Worker {
    chunks: Sender<ToWorker>,
    shared: Arc<Shared>,
    handle: JoinHandle<()>,
}

impl Worker {
    fn start() -> std::io::Result<Worker> {
        let (chunks, todo) = channel::<ToWorker>();
        let shared = Arc::new(Shared::default());
        let guard = StopGuard(Arc::clone(&shared));
        let handle = std::thread::Builder::new().name("glimmer-raster".into()).spawn(move || {
            let shared = Arc::clone(&guard.0);
            let mut held: Option<Framebuffer> = None;
            while let Ok(message) = todo.recv() {
                let reply = std::panic::catch_unwind(AssertUnwindSafe(|| match message {
                    ToWorker::Chunk(scene, given) => {
                        let fb = given.or_else(|| held.take()).expect("a chunk comes with the framebuffer or after one that did");
                        let job = Arc::new(scene.into_job(fb));
                        shared.update(|s| s.current = Some(Arc::clone(&job)));
                        job.help();
                        // (No signal: the job has no band left to claim.)
                        shared.lock().current = None;
                        let (scene, fb) = RenderJob::finish(job);
                        held = Some(fb);
                        FromWorker::Drawn(scene)
                    }
                    ToWorker::GiveBack => FromWorker::Framebuffer(held.take().expect("the framebuffer is held")),
                }));
                shared.update(|s| s.replies.push_back(reply));
            }
            drop(guard);
        })?;
        Ok(Worker { chunks, shared, handle })
    }

    /// The raster thread's next answer, drawing bands of its chunks while waiting for it (None
    /// if the thread stopped without answering).
    fn next_reply(&self) -> Option<Reply> {
        let mut state = self.shared.lock();
        loop {
            if let Some(reply) = state.replies.pop_front() {
                return Some(reply);
            }
            if let Some(job) = state.current.as_ref().filter(|j| j.has_unclaimed_bands()).cloned() {
                drop(state);
                job.help();
                state = self.shared.lock();
                continue;
            }
            if state.stopped {
                return None;
            }
            state = self.shared.changed.wait(state).unwrap_or_else(|p| p.into_inner());
        }
    }
}

impl Drop for RasterThread {
    fn drop(&mut self) {
        if let Some(worker) = self.worker.take() {
            // Closing the channel ends the thread's loop once the chunks sent are drawn.
            drop(worker.chunks);
            let _ = worker.handle.join();
        }
    }
}

impl Context {
    /// Start rendering everything stored so far in the background, after the chunks already
    /// handed over (waiting for one of them first if [`MAX_IN_FLIGHT`] are).
    pub(crate) fn render_scene_in_background(&mut self) {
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
        while self.raster_thread.in_flight >= MAX_IN_FLIGHT {
            self.receive_from_raster_thread();
        }
        // (A panic or a vanished thread while waiting leaves no worker: render here.)
        if self.raster_thread.worker.is_none() {
            return self.scene.render(&mut self.framebuffer);
        }
        let fb = if self.raster_thread.holds_framebuffer {
            None
        } else {
            let placeholder = match self.raster_thread.placeholder.take() {
                Some(p) => p,
                None => match Framebuffer::new(1, 1, 0) {
                    Ok(p) => p,
                    Err(_) => return self.scene.render(&mut self.framebuffer),
                },
            };
            Some(std::mem::replace(&mut self.framebuffer, placeholder))
        };
        let spare = self.raster_thread.spare_scenes.pop().unwrap_or_default();
        let scene = std::mem::replace(&mut self.scene, spare);
        let worker = self.raster_thread.worker.as_ref().expect("started above");
        match worker.chunks.send(ToWorker::Chunk(scene, fb)) {
            Ok(()) => {
                self.raster_thread.in_flight += 1;
                self.raster_thread.holds_framebuffer = true;
            }
            // The thread is gone (it cannot be: it only stops when the channel closes).
            Err(std::sync::mpsc::SendError(message)) => {
                if let ToWorker::Chunk(mut scene, fb) = message {
                    match fb {
                        Some(fb) => self.raster_thread.placeholder = Some(std::mem::replace(&mut self.framebuffer, fb)),
                        None => self.raster_thread_vanished(),
                    }
                    scene.render(&mut self.framebuffer);
                    self.raster_thread.spare_scenes.push(scene);
                }
                self.raster_thread.worker = None;
            }
        }
    }

    /// Wait for the chunks handed over, if any, and take the framebuffer back.
    pub(crate) fn wait_for_raster_thread(&mut self) {
        if !self.raster_thread.holds_framebuffer {
            return;
        }
        let worker = self.raster_thread.worker.as_ref().expect("a held framebuffer has a worker");
        if worker.chunks.send(ToWorker::GiveBack).is_err() {
            self.raster_thread_vanished();
            return;
        }
        while self.raster_thread.holds_framebuffer {
            self.receive_from_raster_thread();
        }
    }

    /// Wait for the raster thread's next answer (drawing bands of its chunks meanwhile, rather
    /// than sleeping) and take it in.
    fn receive_from_raster_thread(&mut self) {
        let worker = self.raster_thread.worker.as_ref().expect("answers come from a worker");
        match worker.next_reply() {
            Some(Ok(FromWorker::Drawn(scene))) => {
                self.raster_thread.in_flight -= 1;
                if self.raster_thread.spare_scenes.len() < MAX_IN_FLIGHT {
                    self.raster_thread.spare_scenes.push(scene);
                }
            }
            Some(Ok(FromWorker::Framebuffer(fb))) => {
                let placeholder = std::mem::replace(&mut self.framebuffer, fb);
                self.raster_thread.placeholder = Some(placeholder);
                self.raster_thread.holds_framebuffer = false;
            }
            // Rendering panicked (a bug): the framebuffer is lost with it; re-raise here, as
            // rendering on this thread would have.
            Some(Err(panic)) => {
                self.raster_thread_lost();
                std::panic::resume_unwind(panic)
            }
            // The thread stopped without answering (it cannot, short of being killed).
            None => self.raster_thread_vanished(),
        }
    }

    /// Forget the worker and what it held.
    fn raster_thread_lost(&mut self) {
        self.raster_thread.worker = None;
        self.raster_thread.in_flight = 0;
        self.raster_thread.holds_framebuffer = false;
    }

    /// The worker is gone with the framebuffer: the drawing so far is lost; go on with a
    /// cleared framebuffer rather than crash.
    fn raster_thread_vanished(&mut self) {
        self.raster_thread_lost();
        let f = self.format;
        if let Ok(fb) = Framebuffer::new(f.width, f.height, f.depth_bits) {
            self.framebuffer = fb;
        }
    }
}
