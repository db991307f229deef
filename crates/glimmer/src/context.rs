//! The rendering context: all GL state, a framebuffer and the pipeline that draws into it.

use glimmer_framebuffer::{Framebuffer, FramebufferError};
use glimmer_raster::Scene;
use glimmer_state::matrix_stack::{MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH};
use glimmer_state::{GlError, GlResult, MatrixMode, MatrixStack, PrimitiveMode};

use crate::attrib_stack::AttribStack;
use crate::command::Command;
use crate::display_lists::DisplayLists;
use crate::material_flush::{MaterialFlush, MesaFlush};
use crate::pipeline::PipelineCache;
use crate::raster_thread::RasterThread;
use crate::server_state::ServerState;
use crate::vertex_batch::VertexBatch;

/// The framebuffer's size and depth bits (also known while the framebuffer is on the raster thread).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct FramebufferFormat {
    pub width: u32,
    pub height: u32,
    pub depth_bits: u32,
}

/// Buffers of a finished array draw, kept for the next one (see
/// [`Context::reusable_array_buffers`]).
#[derive(Default)]
pub(crate) struct ArrayBuffers {
    pub data: Option<crate::command::ArrayData>,
    pub indices: Option<Vec<u32>>,
}

/// A GL 1.x rendering context with its own framebuffer. No global state: create as many as you like.
///
/// Calls follow the GL functions one to one (see the `gl_*`-style methods in `gl_api` and the typed
/// methods in `typed_api`). As in GL, a failing call has no effect and records the first error
/// until [`Context::get_error`] reads it; the typed methods also return it.
pub struct Context {
    pub(crate) state: ServerState,
    pub(crate) modelview: MatrixStack,
    pub(crate) projection: MatrixStack,
    pub(crate) texture: MatrixStack,
    pub(crate) attrib_stack: AttribStack,
    pub(crate) error: Option<GlError>,
    /// The primitive being specified between Begin and End.
    pub(crate) begin_mode: Option<PrimitiveMode>,
    pub(crate) batch: VertexBatch,
    /// Indices into the batch for the next End, set by a display-list run whose vertices
    /// were deduplicated (see `vertex_run`).
    pub(crate) end_indices: Option<std::sync::Arc<[u32]>>,
    pub(crate) lists: DisplayLists,
    /// The pixels; while a chunk is rasterized in the background, a 1×1 stand-in (see
    /// `raster_thread`): read the size and depth bits from `format`, the pixels only after
    /// [`Context::flush_scene`].
    pub(crate) framebuffer: Framebuffer,
    pub(crate) format: FramebufferFormat,
    pub(crate) scene: Scene,
    pub(crate) cache: PipelineCache,
    /// The array buffers of the last glDrawArrays / glDrawElements, for the next one.
    pub(crate) array_buffers: ArrayBuffers,
    /// The chunk of the scene being rasterized in the background (see `raster_thread`).
    pub(crate) raster_thread: RasterThread,
    /// glBitmap images not drawn yet (see `bitmap_cache`).
    pub(crate) bitmap_cache: crate::bitmap_cache::BitmapCache,
    /// Mesa's pending glMaterial/glColor values (see `material_flush`).
    pub(crate) material_flush: MaterialFlush,
    /// The materials are what [`MaterialFlush::settle`] gives for the current flush state
    /// and some earlier colour: set by a settling glColor between Begin and End, cleared by
    /// every command (see [`Context::set_current_color`]).
    pub(crate) colors_settled: bool,
    /// The colours the vertices being drawn carry themselves, while
    /// [`Context::draw_like_mesa`] runs a draw (see `fragment_state`).
    pub(crate) draw_colors: crate::material_flush::DrawColors,
    /// Inert capabilities (bits as in `MiscEnables::inert`) already warned about.
    pub(crate) warned_inert: u32,
}

impl Context {
    /// A context with an RGBA8 colour buffer and a 24-bit depth buffer.
    pub fn new(width: u32, height: u32) -> Result<Context, FramebufferError> {
        Context::with_depth_bits(width, height, 24)
    }

    /// `depth_bits` is 0 (no depth buffer), 16, 24 or 32.
    pub fn with_depth_bits(width: u32, height: u32, depth_bits: u32) -> Result<Context, FramebufferError> {
        let framebuffer = Framebuffer::new(width, height, depth_bits)?;
        Ok(Context {
            state: ServerState::new(width, height),
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture: MatrixStack::new(MAX_TEXTURE_STACK_DEPTH),
            attrib_stack: AttribStack::default(),
            error: None,
            begin_mode: None,
            batch: VertexBatch::default(),
            end_indices: None,
            lists: DisplayLists::default(),
            framebuffer,
            format: FramebufferFormat { width, height, depth_bits },
            scene: Scene::with_capacity(crate::pipeline::SCENE_CAPACITY),
            cache: PipelineCache::default(),
            array_buffers: ArrayBuffers::default(),
            raster_thread: RasterThread::default(),
            bitmap_cache: Default::default(),
            material_flush: MaterialFlush::default(),
            colors_settled: false,
            draw_colors: crate::material_flush::DrawColors::PER_VERTEX,
            warned_inert: 0,
        })
    }

    /// Replace the framebuffer by one of a new size (its contents are undefined, as after
    /// OSMesaMakeCurrent with a new buffer). Pending drawing is finished first. The viewport is
    /// not changed, as in GL.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), FramebufferError> {
        if width == self.format.width && height == self.format.height {
            return Ok(());
        }
        self.flush_scene();
        self.framebuffer = Framebuffer::new(width, height, self.format.depth_bits)?;
        self.format = FramebufferFormat { width, height, depth_bits: self.format.depth_bits };
        Ok(())
    }

    pub fn width(&self) -> u32 {
        self.format.width
    }

    pub fn height(&self) -> u32 {
        self.format.height
    }

    /// glGetError: the first error since the last call, or None; clears it.
    pub fn get_error(&mut self) -> Option<GlError> {
        if self.begin_mode.is_some() {
            // §2.6.3: glGetError between Begin and End is itself an error, and returns 0.
            self.record_error(GlError::InvalidOperation);
            return None;
        }
        self.error.take()
    }

    /// The GLenum glGetError returns (0 = NO_ERROR).
    pub fn get_error_code(&mut self) -> u32 {
        self.get_error().map_or(0, GlError::code)
    }

    /// §2.5: only the first error is kept until it is read.
    pub(crate) fn record_error(&mut self, e: GlError) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// Run a call: record it in the display list being compiled, execute it unless compiling
    /// only, and record its error.
    pub(crate) fn submit(&mut self, cmd: Command) -> GlResult {
        if self.lists.is_compiling() {
            self.lists.record(cmd.clone());
            if !self.lists.executes_while_compiling() {
                return Ok(());
            }
        }
        self.execute_recording_error(cmd)
    }

    pub(crate) fn execute_recording_error(&mut self, cmd: Command) -> GlResult {
        let result = self.execute(cmd);
        if let Err(e) = result {
            self.record_error(e);
        }
        result
    }

    /// Calls that are not compiled into display lists (queries, glFinish, list management)
    /// still may not appear between Begin and End.
    pub(crate) fn outside_begin_end(&mut self) -> GlResult {
        if self.begin_mode.is_some() {
            self.record_error(GlError::InvalidOperation);
            return Err(GlError::InvalidOperation);
        }
        Ok(())
    }

    /// The matrix stack glMatrixMode selects.
    pub(crate) fn current_stack(&mut self) -> &mut MatrixStack {
        match self.state.transform.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture,
        }
    }

    /// glFinish / glFlush: all drawing is complete in the framebuffer when this returns.
    pub fn finish(&mut self) {
        if self.outside_begin_end().is_ok() {
            self.mesa_flush(MesaFlush::Vertices);
            self.flush_scene();
        }
    }

    /// [`Context::finish`], handing the colour rows to `copy` as the drawing of each part of
    /// the framebuffer completes (the drop-in library copies them into the application's
    /// buffer this way at glFinish, on both threads, while other parts still draw).
    /// `copy(first_row, rows)` gets whole rows (`width` pixels each, bottom-up as stored)
    /// from row `first_row` on; every row is handed over once, in any order, possibly from
    /// another thread. Inside glBegin/glEnd it records GL_INVALID_OPERATION and copies
    /// nothing.
    pub fn finish_copying_rows(&mut self, copy: &glimmer_raster::RowCopy<'_>) {
        if self.outside_begin_end().is_ok() {
            self.mesa_flush(MesaFlush::Vertices);
            self.flush_scene_copying(copy);
        }
    }

    /// The framebuffer with all drawing so far completed.
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.flush_scene();
        &self.framebuffer
    }

    /// Write the framebuffer as a PNG (replacing `path` only once the image is complete).
    pub fn write_png(&mut self, path: &std::path::Path) -> std::io::Result<()> {
        self.framebuffer().write_png(path)
    }
}
