//! One OSMesa context: a glimmer [`Context`], the application's colour buffer it is bound to,
//! and the client-side state (vertex arrays, pixel store) that the C API owns.

use std::ffi::c_void;

use glimmer::Context;

use crate::client_state::ClientState;
use crate::pixel_copy::{copy_depth, copy_to_user, OsFormat, UserLayout, UserRows};
use crate::types::*;

/// The depth buffer size Mesa 22.3.6 (gallium OSMesa) picks for the requested bits: with a
/// stencil request and depth > 0, Z24S8; stencil without depth, none; depth ≥ 24 (32
/// included), 24 bits; 16..23, 16 bits; anything below 16, no depth buffer.
pub fn mesa_depth_bits(depth_bits: i32, stencil_bits: i32) -> u32 {
    match (depth_bits, stencil_bits) {
        (d, s) if d > 0 && s > 0 => 24,
        (_, s) if s > 0 => 0,
        (d, _) if d >= 24 => 24,
        (d, _) if d >= 16 => 16,
        _ => 0,
    }
}

pub struct OsContext {
    pub format: OsFormat,
    /// Depth buffer bits (0, 16 or 24), fixed at creation.
    pub depth_bits: u32,
    /// Created by the first OSMesaMakeCurrent, which knows the size.
    pub gl: Option<Context>,
    /// The application's buffer (null until made current).
    pub buffer: *mut c_void,
    pub width: i32,
    pub height: i32,
    /// OSMESA_TYPE of the last MakeCurrent (GL_UNSIGNED_BYTE).
    pub buffer_type: GLenum,
    /// OSMESA_ROW_LENGTH (0 = width) and OSMESA_Y_UP (TRUE initially).
    pub row_length: i32,
    pub y_up: bool,
    /// The copy of the depth buffer OSMesaGetDepthBuffer hands out: created by its first call,
    /// refreshed at every glFlush / glFinish (Mesa llvmpipe keeps exactly such a snapshot).
    pub depth_snapshot: Option<Vec<u8>>,
    pub client: ClientState,
}

impl OsContext {
    pub fn new(format: OsFormat, depth_bits: u32) -> Self {
        OsContext {
            format,
            depth_bits,
            gl: None,
            buffer: std::ptr::null_mut(),
            width: 0,
            height: 0,
            buffer_type: 0,
            row_length: 0,
            y_up: true,
            depth_snapshot: None,
            client: ClientState::default(),
        }
    }

    /// Bind to a new buffer. The first binding creates the glimmer context (whose viewport is
    /// then the buffer size, as Mesa sets it the first time a context is made current); a later
    /// one with a new size replaces the framebuffer (contents cleared, viewport unchanged, as in
    /// Mesa llvmpipe), and one with the same size keeps the rendered image.
    pub fn bind(&mut self, buffer: *mut c_void, buffer_type: GLenum, width: i32, height: i32) -> bool {
        let (w, h) = (width as u32, height as u32);
        match self.gl.as_mut() {
            None => match Context::with_depth_bits(w, h, self.depth_bits) {
                Ok(gl) => self.gl = Some(gl),
                Err(_) => return false,
            },
            Some(gl) => {
                if gl.resize(w, h).is_err() {
                    return false;
                }
                if (width, height) != (self.width, self.height) {
                    self.depth_snapshot = None;
                }
            }
        }
        self.buffer = buffer;
        self.buffer_type = buffer_type;
        self.width = width;
        self.height = height;
        true
    }

    pub fn layout(&self) -> UserLayout {
        UserLayout {
            format: self.format,
            width: self.width.max(0) as usize,
            height: self.height.max(0) as usize,
            row_length: self.row_length.max(0) as usize,
            y_up: self.y_up,
        }
    }

    pub fn bytes_per_depth_value(&self) -> usize {
        match self.depth_bits {
            0 => 0,
            16 => 2,
            _ => 4,
        }
    }

    /// Finish drawing and copy the image into the application's buffer (and refresh the depth
    /// snapshot if one was handed out): what Mesa does at glFlush and glFinish, and when the
    /// context stops being current.
    pub fn flush_to_user(&mut self) {
        let layout = self.layout();
        let bpv = self.bytes_per_depth_value();
        let Some(gl) = self.gl.as_mut() else { return };
        if self.buffer.is_null() {
            return;
        }
        let fb = gl.framebuffer();
        // SAFETY: OSMesaMakeCurrent's contract: `buffer` holds at least the rows the layout
        // describes (Mesa writes exactly these bytes too).
        let dst = unsafe { std::slice::from_raw_parts_mut(self.buffer as *mut u8, layout.byte_len()) };
        copy_to_user(fb.color(), &layout, dst);
        if let Some(snapshot) = self.depth_snapshot.as_mut() {
            copy_depth(fb.depth(), bpv, snapshot);
        }
    }

    /// glFinish / glFlush outside glBegin/glEnd: complete the drawing and copy the image into
    /// the application's buffer ([`OsContext::flush_to_user`]), the rows of each part of the
    /// framebuffer as soon as it is drawn, on every thread that draws.
    pub fn finish_to_user(&mut self) {
        let layout = self.layout();
        let bpv = self.bytes_per_depth_value();
        let Some(gl) = self.gl.as_mut() else { return };
        let same_size = (gl.width() as usize, gl.height() as usize) == (layout.width, layout.height);
        let rows = if self.buffer.is_null() || !same_size {
            None
        } else {
            // SAFETY: OSMesaMakeCurrent's contract: `buffer` holds at least the rows the
            // layout describes (Mesa writes exactly these bytes too), and the application
            // does not touch them during glFinish.
            unsafe { UserRows::new(self.buffer as *mut u8, layout.byte_len(), layout) }
        };
        match rows {
            Some(rows) => {
                gl.finish_copying_rows(&|first_row, pixels| rows.copy(first_row, pixels));
                if let Some(snapshot) = self.depth_snapshot.as_mut() {
                    copy_depth(gl.framebuffer().depth(), bpv, snapshot);
                }
            }
            // No buffer, a framebuffer of another size (MakeCurrent keeps them equal), or rows
            // that overlap (their order of writes matters): all at once.
            None => {
                gl.finish();
                self.flush_to_user();
            }
        }
    }

    /// The depth snapshot for OSMesaGetDepthBuffer (created and filled on first use).
    pub fn depth_buffer(&mut self) -> Option<(&mut Vec<u8>, usize)> {
        let bpv = self.bytes_per_depth_value();
        if bpv == 0 {
            return None;
        }
        let gl = self.gl.as_mut()?;
        if self.depth_snapshot.is_none() {
            let fb = gl.framebuffer();
            let mut snapshot = vec![0u8; fb.depth().len() * bpv];
            copy_depth(fb.depth(), bpv, &mut snapshot);
            self.depth_snapshot = Some(snapshot);
        }
        Some((self.depth_snapshot.as_mut()?, bpv))
    }
}
