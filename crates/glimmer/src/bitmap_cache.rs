//! Mesa's bitmap cache, whose timing decides what some glBitmap calls draw.
//!
//! Mesa 22.3's state tracker (st_cb_bitmap.c) does not draw a bitmap of at most 512×32 pixels
//! when it is called: it ORs the bits into a 512×32 image placed at the first such bitmap
//! (that bitmap centred vertically in it), and draws the image as one quad when a bitmap does
//! not fit in it, or has another raster colour or a window z more than 10⁻⁶ away, and before
//! the next draw call, clear, glFinish/glFlush or read of the framebuffer. The quad is drawn
//! with the fragment state Mesa last validated, which is the state at the latest glBitmap
//! call (each validates before it caches or draws; draws and clears flush the cache before
//! they validate), except for the scissor test, whose enable and box are those of the
//! moment the image was started. So a cached bitmap followed by glDepthFunc and another
//! bitmap is depth-tested with the new function but not scissored by a scissor enabled in
//! between, and bits set twice in the image are drawn once. Measured with OSMesa: the
//! conformance program `bitmap.c` (tiles 5 and 12) and 17 probes of which state a cached
//! bitmap is drawn with (depth function, alpha test, blending, colour mask, scissor enable
//! and box, each changed before another bitmap, a large bitmap, a draw and glFinish).
//! glimmer keeps the same image and draws it at the same moments, so its pixels are Mesa's.

use glam::Vec4;
use glimmer_raster::{FragmentState, RasterVertex};

use crate::Context;
use crate::raster_pos::Bitmap;

/// The cache image's size (BITMAP_CACHE_WIDTH × BITMAP_CACHE_HEIGHT).
pub const CACHE_WIDTH: i32 = 512;
pub const CACHE_HEIGHT: i32 = 32;
/// 64-bit words per row of the cache image.
const WORDS: usize = CACHE_WIDTH as usize / 64;
/// The largest difference of window z within which a bitmap joins the cache.
const Z_EPSILON: f32 = 1.0e-6;

/// The cached bitmaps: their pixels, where the image lies and what it is drawn with.
#[derive(Clone, Debug)]
pub struct BitmapCache {
    /// The image's rows, bottom first, bit k of word w the pixel in column 64·w + k; empty
    /// when nothing is cached.
    rows: Vec<[u64; WORDS]>,
    /// GL window position of the image's lower left pixel.
    x: i32,
    y: i32,
    /// Window z and colour of the first cached bitmap.
    z: f32,
    color: Vec4,
    /// The fragment state of the latest glBitmap call.
    state: FragmentState,
    /// The scissor box (None: the test disabled) when the image was started.
    scissor: Option<glimmer_raster::ScissorBox>,
}

impl Default for BitmapCache {
    fn default() -> Self {
        BitmapCache { rows: Vec::new(), x: 0, y: 0, z: 0.0, color: Vec4::ZERO, state: FragmentState::default(), scissor: None }
    }
}

impl BitmapCache {
    fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// OR row `j` of `b` (its bytes, leftmost pixel in the high bit) into image row `py + j`
    /// from column `px` on: a byte at a time, bit-reversed so that its first pixel is bit 0.
    fn add_row(&mut self, b: &Bitmap, j: usize, px: usize, py: usize) {
        let stride = Bitmap::stride(b.width);
        let bytes = &b.rows[j * stride..(j + 1) * stride];
        let row = &mut self.rows[py + j];
        for (k, &byte) in bytes.iter().enumerate() {
            let mut v = byte.reverse_bits() as u64;
            let last = b.width as usize - 8 * k;
            if last < 8 {
                v &= (1 << last) - 1;
            }
            let col = px + 8 * k;
            let (w, shift) = (col / 64, col % 64);
            row[w] |= v << shift;
            // (Past the last word only bits beyond the image's width, which are clear.)
            if shift > 56 && w + 1 < WORDS {
                row[w + 1] |= v >> (64 - shift);
            }
        }
    }
}

impl Context {
    /// Cache or draw a glBitmap image at GL window pixel (x, y) (`bit(i, j)`: column i of row
    /// j set), drawn with the raster position's colour and z, as Mesa does.
    pub(crate) fn bitmap_to_cache(&mut self, b: &Bitmap, x: i32, y: i32) {
        let (width, height) = (b.width, b.height);
        let rp = self.state.raster_pos;
        let mut state = self.fragment_state();
        state.polygon_offset = None;
        if width > CACHE_WIDTH || height > CACHE_HEIGHT {
            // Drawn now; the cache stays, to be drawn with this call's state.
            self.bitmap_cache.state = state;
            let runs = pixel_runs(width, height, x, y, |i, j| b.bit(i, j));
            self.draw_pixel_runs(&state, runs, rp.window.z, rp.color);
            return;
        }
        let c = &self.bitmap_cache;
        if !c.is_empty() {
            let (px, py) = (x - c.x, y - c.y);
            let fits = px >= 0 && px + width <= CACHE_WIDTH && py >= 0 && py + height <= CACHE_HEIGHT;
            if !fits || rp.color != c.color || (rp.window.z - c.z).abs() > Z_EPSILON {
                self.flush_bitmap_cache_with(&state);
            }
        }
        let c = &mut self.bitmap_cache;
        if c.is_empty() {
            c.rows = vec![[0; WORDS]; CACHE_HEIGHT as usize];
            c.x = x;
            c.y = y - (CACHE_HEIGHT - height) / 2;
            (c.z, c.color) = (rp.window.z, rp.color);
            c.scissor = state.scissor;
        }
        c.state = state;
        let (px, py) = ((x - c.x) as usize, (y - c.y) as usize);
        for j in 0..height as usize {
            c.add_row(b, j, px, py);
        }
    }

    /// Draw the cached bitmaps (if any) with the state of the latest glBitmap call: before a
    /// draw, a clear, or the completion of the scene.
    pub(crate) fn flush_bitmap_cache(&mut self) {
        if !self.bitmap_cache.is_empty() {
            let state = self.bitmap_cache.state;
            self.flush_bitmap_cache_with(&state);
        }
    }

    fn flush_bitmap_cache_with(&mut self, state: &FragmentState) {
        let c = std::mem::take(&mut self.bitmap_cache);
        let state = &FragmentState { scissor: c.scissor, ..*state };
        // Each 64-pixel word of the image that has pixels set is one primitive.
        let height = self.format.height as i32;
        let v = bitmap_vertex(c.z, c.color);
        let mut draw = self.scene.draw_with(state);
        for (j, row) in c.rows.iter().enumerate() {
            let gl_row = c.y + j as i32;
            if !(0..height).contains(&gl_row) {
                continue;
            }
            for (w, &mask) in row.iter().enumerate() {
                if mask != 0 {
                    draw.pixel_mask(v, c.x + 64 * w as i32, height - 1 - gl_row, mask);
                }
            }
        }
        self.render_full_chunk();
        self.bitmap_cache.state = c.state;
    }

    /// Fragments of colour `color` and window z `z` for the runs `(x0, x1, gl_row)` of GL
    /// window pixels, into the scene with `state`.
    fn draw_pixel_runs(&mut self, state: &FragmentState, runs: Vec<(i32, i32, i32)>, z: f32, color: Vec4) {
        let height = self.format.height as i32;
        let v = bitmap_vertex(z, color);
        let mut draw = self.scene.draw_with(state);
        for (x0, x1, gl_row) in runs {
            if (0..height).contains(&gl_row) {
                draw.pixel_run(v, x0, x1, height - 1 - gl_row);
            }
        }
        self.render_full_chunk();
    }
}

/// The vertex whose attributes a bitmap's fragments take: Mesa's bitmap quad carries the
/// raster colour alone (no secondary colour for the colour sum) and a fog coordinate of 0 (not
/// the raster distance §3.10 asks for), so fog applies its factor at distance 0. Measured:
/// conformance `bitmap.c`, tiles 9 and 16.
fn bitmap_vertex(z: f32, color: Vec4) -> RasterVertex {
    RasterVertex { position: Vec4::new(0.0, 0.0, z, 1.0), primary: color, secondary: Vec4::ZERO }
}

/// The runs of set pixels of a `width`×`height` image whose lower left pixel is GL window
/// pixel (x, y): `(first column, last column, row)` in window coordinates.
fn pixel_runs(width: i32, height: i32, x: i32, y: i32, bit: impl Fn(usize, usize) -> bool) -> Vec<(i32, i32, i32)> {
    let mut runs = Vec::new();
    for j in 0..height as usize {
        let mut i = 0;
        while i < width as usize {
            if !bit(i, j) {
                i += 1;
                continue;
            }
            let start = i;
            while i < width as usize && bit(i, j) {
                i += 1;
            }
            // (In 64 bits, clamped: a huge image's far columns are off the framebuffer anyway.)
            let at = |v: usize, base: i32| (base as i64 + v as i64).clamp(-(1 << 30), 1 << 30) as i32;
            runs.push((at(start, x), at(i - 1, x), at(j, y)));
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::pixel_runs;

    /// Rows 0 and 1 of a 6×2 image: bits 0-1 and 4 set in the first, none in the second.
    #[test]
    fn runs_of_set_bits() {
        let image = [[true, true, false, false, true, false], [false; 6]];
        let runs = pixel_runs(6, 2, 10, 20, |i, j| image[j][i]);
        assert_eq!(runs, vec![(10, 11, 20), (14, 14, 20)]);
    }
}
