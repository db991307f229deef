//! Rasterizing a full chunk of the scene on a background thread while the application thread
//! keeps transforming and lighting the next one.
//!
//! Chunks are rendered strictly one after the other, in submission order (a new chunk starts
//! only after the previous one has finished), so the image is the same as rendering
//! everything at glFinish, whatever the thread count. While a chunk is in flight the context
//! holds a 1×1 stand-in framebuffer (size and depth bits are read from `Context::format`);
//! every path that reads or replaces the pixels goes through [`Context::flush_scene`], which
//! waits for the chunk first.

use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use glimmer_framebuffer::Framebuffer;
use glimmer_raster::Scene;

use crate::Context;

#[derive(Default)]
pub(crate) struct RasterThread {
    /// The chunk being rendered, with the real framebuffer.
    in_flight: Option<JoinHandle<(Scene, Framebuffer)>>,
    /// A rendered (empty) scene, kept for its allocations.
    spare_scene: Option<Scene>,
    /// Stands in (1×1) for the framebuffer while it is on the background thread.
    placeholder: Option<Framebuffer>,
}

impl Context {
    /// Start rendering everything stored so far in the background (after the previous chunk).
    pub(crate) fn render_scene_in_background(&mut self) {
        self.wait_for_raster_thread();
        if self.scene.is_empty() {
            return;
        }
        let placeholder = match self.raster_thread.placeholder.take() {
            Some(p) => p,
            _ => match Framebuffer::new(1, 1, 0) {
                Ok(p) => p,
                // No memory for the stand-in: render here instead.
                Err(_) => return self.scene.render(&mut self.framebuffer),
            },
        };
        let spare = self.raster_thread.spare_scene.take().unwrap_or_default();
        let scene = std::mem::replace(&mut self.scene, spare);
        let fb = std::mem::replace(&mut self.framebuffer, placeholder);
        // Handed over through a slot, so that if the thread cannot be started the work is
        // taken back and done here.
        let slot = Arc::new(Mutex::new(Some((scene, fb))));
        let theirs = Arc::clone(&slot);
        let spawned = std::thread::Builder::new().name("glimmer-raster".into()).spawn(move || {
            let (mut scene, mut fb) = take(&theirs).expect("filled before the thread starts");
            scene.render(&mut fb);
            (scene, fb)
        });
        match spawned {
            Ok(handle) => self.raster_thread.in_flight = Some(handle),
            Err(_) => {
                if let Some((mut scene, mut fb)) = take(&slot) {
                    scene.render(&mut fb);
                    self.raster_thread.placeholder = Some(std::mem::replace(&mut self.framebuffer, fb));
                    self.raster_thread.spare_scene = Some(scene);
                }
            }
        }
    }

    /// Wait for the background chunk, if any, and take the framebuffer back.
    pub(crate) fn wait_for_raster_thread(&mut self) {
        if let Some(handle) = self.raster_thread.in_flight.take() {
            match handle.join() {
                Ok((scene, fb)) => {
                    let placeholder = std::mem::replace(&mut self.framebuffer, fb);
                    self.raster_thread.placeholder = Some(placeholder);
                    self.raster_thread.spare_scene = Some(scene);
                }
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    }
}

fn take(slot: &Mutex<Option<(Scene, Framebuffer)>>) -> Option<(Scene, Framebuffer)> {
    match slot.lock() {
        Ok(mut guard) => guard.take(),
        Err(poisoned) => poisoned.into_inner().take(),
    }
}
