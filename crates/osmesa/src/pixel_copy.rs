//! Copying the context's RGBA8 colour buffer into the application's buffer, in the OSMesa
//! pixel format, as Mesa's OSMesa does at glFlush / glFinish.

use crate::types::*;

/// The OSMesa colour formats with GL_UNSIGNED_BYTE components.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OsFormat {
    /// Bytes R, G, B, A.
    Rgba,
    /// Bytes B, G, R, A.
    Bgra,
    /// Bytes A, R, G, B.
    Argb,
    /// Bytes R, G, B.
    Rgb,
    /// Bytes B, G, R. Mesa 22.3.6 (gallium OSMesa) has no such format: its OSMesaMakeCurrent
    /// fails for it. glimmer supports it, as classic Mesa did.
    Bgr,
}

impl OsFormat {
    pub fn from_gl(format: GLenum) -> Option<Self> {
        Some(match format {
            OSMESA_RGBA => OsFormat::Rgba,
            OSMESA_BGRA => OsFormat::Bgra,
            OSMESA_ARGB => OsFormat::Argb,
            OSMESA_RGB => OsFormat::Rgb,
            OSMESA_BGR => OsFormat::Bgr,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            OsFormat::Rgba => OSMESA_RGBA,
            OsFormat::Bgra => OSMESA_BGRA,
            OsFormat::Argb => OSMESA_ARGB,
            OsFormat::Rgb => OSMESA_RGB,
            OsFormat::Bgr => OSMESA_BGR,
        }
    }

    /// RGB and BGR buffers store no alpha.
    pub fn has_alpha(self) -> bool {
        self.bytes_per_pixel() == 4
    }

    pub fn bytes_per_pixel(self) -> usize {
        match self {
            OsFormat::Rgba | OsFormat::Bgra | OsFormat::Argb => 4,
            OsFormat::Rgb | OsFormat::Bgr => 3,
        }
    }
}

/// Where the rows of a `width`×`height` image go in the application's buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UserLayout {
    pub format: OsFormat,
    pub width: usize,
    pub height: usize,
    /// OSMESA_ROW_LENGTH in pixels; 0 means `width` (Mesa ignores it when 0).
    pub row_length: usize,
    /// OSMESA_Y_UP: the first row in memory is the bottom one (the default).
    pub y_up: bool,
}

impl UserLayout {
    /// Bytes from one row to the next.
    pub fn stride(&self) -> usize {
        let pixels = if self.row_length > 0 { self.row_length } else { self.width };
        pixels * self.format.bytes_per_pixel()
    }

    /// The bytes the copy touches: every row but the last is `stride` long, the last one
    /// only `width` pixels (padding beyond it is never written).
    pub fn byte_len(&self) -> usize {
        if self.width == 0 || self.height == 0 {
            return 0;
        }
        let row = self.width * self.format.bytes_per_pixel();
        // With ROW_LENGTH < width rows overlap; the furthest byte is still the last row's end.
        (self.height - 1) * self.stride() + row
    }
}

/// Copy `color` (RGBA8, rows bottom-up, `layout.width`×`layout.height`) into `dst`.
///
/// Mesa llvmpipe copies the image top row first and writes only `width` pixels of each row,
/// leaving ROW_LENGTH padding untouched; with overlapping rows (ROW_LENGTH < width) the later
/// (lower) rows win, so those are written in the same order. Rows that do not overlap go
/// through [`UserRows`], where the order does not matter.
pub fn copy_to_user(color: &[[u8; 4]], layout: &UserLayout, dst: &mut [u8]) {
    let (w, h) = (layout.width, layout.height);
    if w == 0 || h == 0 || color.len() < w * h || dst.len() < layout.byte_len() {
        return;
    }
    // SAFETY: `dst` is borrowed mutably for the whole call and is `dst.len()` bytes long.
    if let Some(rows) = unsafe { UserRows::new(dst.as_mut_ptr(), dst.len(), *layout) } {
        rows.copy(0, &color[..w * h]);
        return;
    }
    let (stride, bpp) = (layout.stride(), layout.format.bytes_per_pixel());
    for fb_row in (0..h).rev() {
        let dst_row = if layout.y_up { fb_row } else { h - 1 - fb_row };
        let src = &color[fb_row * w..(fb_row + 1) * w];
        let out = &mut dst[dst_row * stride..dst_row * stride + w * bpp];
        write_row(layout.format, src, out);
    }
}

/// The application's buffer, written part by part from any thread: each call of
/// [`UserRows::copy`] writes the rows it is given, as [`copy_to_user`] writes them. Only for
/// layouts whose rows do not overlap (then the order of the writes does not matter).
pub struct UserRows {
    dst: *mut u8,
    layout: UserLayout,
}

// SAFETY: the rows of a layout without overlap occupy disjoint bytes, and each call writes
// only the rows it was given: calls for disjoint rows (as `Context::finish_copying_rows`
// makes them) touch disjoint bytes.
unsafe impl Sync for UserRows {}

impl UserRows {
    /// The buffer at `dst`, `len` bytes long, for an image in `layout`; None if its rows
    /// overlap (ROW_LENGTH < width) or `len` is short of the layout.
    ///
    /// # Safety
    /// `dst` is valid for writes of `len` bytes, and nothing else reads or writes them while
    /// the value lives.
    pub unsafe fn new(dst: *mut u8, len: usize, layout: UserLayout) -> Option<Self> {
        let row = layout.width * layout.format.bytes_per_pixel();
        (layout.stride() >= row && len >= layout.byte_len()).then_some(UserRows { dst, layout })
    }

    /// Write the image rows `first_row..` (bottom-up, as stored) given as `rows` (whole rows
    /// of `width` pixels; rows past the image are ignored).
    pub fn copy(&self, first_row: usize, rows: &[[u8; 4]]) {
        let UserLayout { width: w, height: h, .. } = self.layout;
        if w == 0 {
            return;
        }
        let stride = self.layout.stride();
        let bpp = self.layout.format.bytes_per_pixel();
        let count = (rows.len() / w).min(h.saturating_sub(first_row));
        if self.layout.format == OsFormat::Rgba && self.layout.y_up && stride == w * 4 {
            // Rows stored as glimmer stores them: one copy of the part.
            // SAFETY: rows first_row.. first_row + count lie within the buffer (`new`'s
            // length check) and are this call's alone (the type's contract).
            let out = unsafe { std::slice::from_raw_parts_mut(self.dst.add(first_row * stride), count * stride) };
            out.copy_from_slice(rows[..count * w].as_flattened());
            return;
        }
        for i in 0..count {
            let fb_row = first_row + i;
            let dst_row = if self.layout.y_up { fb_row } else { h - 1 - fb_row };
            // SAFETY: as above, for one row of `w` pixels.
            let out = unsafe { std::slice::from_raw_parts_mut(self.dst.add(dst_row * stride), w * bpp) };
            write_row(self.layout.format, &rows[i * w..(i + 1) * w], out);
        }
    }
}

fn write_row(format: OsFormat, src: &[[u8; 4]], out: &mut [u8]) {
    match format {
        OsFormat::Rgba => {
            for (o, &[r, g, b, a]) in out.chunks_exact_mut(4).zip(src) {
                o.copy_from_slice(&[r, g, b, a]);
            }
        }
        OsFormat::Bgra => {
            for (o, &[r, g, b, a]) in out.chunks_exact_mut(4).zip(src) {
                o.copy_from_slice(&[b, g, r, a]);
            }
        }
        OsFormat::Argb => {
            for (o, &[r, g, b, a]) in out.chunks_exact_mut(4).zip(src) {
                o.copy_from_slice(&[a, r, g, b]);
            }
        }
        OsFormat::Rgb => {
            for (o, &[r, g, b, _]) in out.chunks_exact_mut(3).zip(src) {
                o.copy_from_slice(&[r, g, b]);
            }
        }
        OsFormat::Bgr => {
            for (o, &[r, g, b, _]) in out.chunks_exact_mut(3).zip(src) {
                o.copy_from_slice(&[b, g, r]);
            }
        }
    }
}

/// The depth buffer as OSMesaGetDepthBuffer exposes it in Mesa llvmpipe: rows bottom-up,
/// `bytes_per_value` (2 for a 16-bit buffer, 4 for 24 bits: the value in the low 24 bits,
/// the top byte 0 — PIPE_FORMAT_Z24X8_UNORM / Z24_UNORM_S8_UINT with stencil 0), little endian.
pub fn copy_depth(depth: &[u32], bytes_per_value: usize, dst: &mut [u8]) {
    match bytes_per_value {
        2 => {
            for (o, &d) in dst.chunks_exact_mut(2).zip(depth) {
                o.copy_from_slice(&(d as u16).to_le_bytes());
            }
        }
        4 => {
            for (o, &d) in dst.chunks_exact_mut(4).zip(depth) {
                o.copy_from_slice(&(d & 0x00ff_ffff).to_le_bytes());
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // A 3×2 image: bottom row (fb row 0) = P, Q, Q; top row = Q, Q, Q. These are the values of
    // our Mesa probe: clear (0.2, 0.4, 0.6, 0.8) → (0x33, 0x66, 0x99, 0xcc) and a point of
    // colour (1, 0, 0, 0.5) → (0xff, 0, 0, 0x80) at window pixel (0, 0).
    const P: [u8; 4] = [0xff, 0x00, 0x00, 0x80];
    const Q: [u8; 4] = [0x33, 0x66, 0x99, 0xcc];

    fn image() -> Vec<[u8; 4]> {
        vec![P, Q, Q, Q, Q, Q]
    }

    fn copy(format: OsFormat, y_up: bool, row_length: usize) -> Vec<u8> {
        let layout = UserLayout { format, width: 3, height: 2, row_length, y_up };
        let mut dst = vec![0xee; 48];
        copy_to_user(&image(), &layout, &mut dst);
        dst
    }

    fn hex(s: &str) -> Vec<u8> {
        s.split_whitespace().map(|b| u8::from_str_radix(b, 16).unwrap()).collect()
    }

    /// Every layout without overlapping rows, copied in parts of 2 rows and 1 row in reverse
    /// order through `UserRows`: the bytes `copy_to_user` writes, padding untouched.
    #[test]
    fn user_rows_in_parts_write_what_copy_to_user_writes() {
        // A 3×3 image of distinct bytes.
        let image: Vec<[u8; 4]> = (0..9u8).map(|i| [10 * i, 10 * i + 1, 10 * i + 2, 10 * i + 3]).collect();
        for format in [OsFormat::Rgba, OsFormat::Bgra, OsFormat::Argb, OsFormat::Rgb, OsFormat::Bgr] {
            for y_up in [true, false] {
                for row_length in [0, 3, 5] {
                    let layout = UserLayout { format, width: 3, height: 3, row_length, y_up };
                    let mut whole = vec![0xeeu8; layout.byte_len() + 7];
                    copy_to_user(&image, &layout, &mut whole);
                    let mut parts = vec![0xeeu8; layout.byte_len() + 7];
                    {
                        // SAFETY: `parts` holds the layout's bytes and is not touched while
                        // `rows` lives.
                        let rows = unsafe { UserRows::new(parts.as_mut_ptr(), layout.byte_len(), layout) }.expect("rows do not overlap");
                        rows.copy(2, &image[6..9]);
                        rows.copy(0, &image[0..6]);
                    }
                    assert_eq!(parts, whole, "{format:?} y_up={y_up} row_length={row_length}");
                }
            }
        }
        // Overlapping rows (ROW_LENGTH < width) and a short buffer are refused.
        let overlapping = UserLayout { format: OsFormat::Rgba, width: 3, height: 3, row_length: 2, y_up: true };
        let mut buf = vec![0u8; 64];
        assert!(unsafe { UserRows::new(buf.as_mut_ptr(), 64, overlapping) }.is_none());
        let layout = UserLayout { row_length: 0, ..overlapping };
        assert!(unsafe { UserRows::new(buf.as_mut_ptr(), layout.byte_len() - 1, layout) }.is_none());
    }

    // Expected bytes are Mesa 22.3.6 llvmpipe's output for the same scene (3×2 buffer,
    // OSMESA_ROW_LENGTH 5, buffer prefilled with 0xee).
    #[test]
    fn rgba_row_length_y_down_matches_mesa() {
        let want = hex("33 66 99 cc 33 66 99 cc 33 66 99 cc ee ee ee ee ee ee ee ee ff 00 00 80 33 66 99 cc 33 66 99 cc ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee");
        assert_eq!(copy(OsFormat::Rgba, false, 5), want);
    }

    #[test]
    fn rgba_row_length_y_up_matches_mesa() {
        let want = hex("ff 00 00 80 33 66 99 cc 33 66 99 cc ee ee ee ee ee ee ee ee 33 66 99 cc 33 66 99 cc 33 66 99 cc ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee");
        assert_eq!(copy(OsFormat::Rgba, true, 5), want);
    }

    #[test]
    fn bgra_and_argb_match_mesa() {
        let bgra = hex("00 00 ff 80 99 66 33 cc 99 66 33 cc ee ee ee ee ee ee ee ee 99 66 33 cc 99 66 33 cc 99 66 33 cc ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee");
        assert_eq!(copy(OsFormat::Bgra, true, 5), bgra);
        let argb = hex("cc 33 66 99 cc 33 66 99 cc 33 66 99 ee ee ee ee ee ee ee ee 80 ff 00 00 cc 33 66 99 cc 33 66 99 ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee");
        assert_eq!(copy(OsFormat::Argb, false, 5), argb);
    }

    #[test]
    fn rgb_stride_is_three_bytes_per_row_pixel_like_mesa() {
        let want = hex("ff 00 00 33 66 99 33 66 99 ee ee ee ee ee ee 33 66 99 33 66 99 33 66 99 ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee ee");
        assert_eq!(copy(OsFormat::Rgb, true, 5), want);
    }

    /// The default layout (RGBA, Y up, no padding, ROW_LENGTH 0 or the width) is one copy:
    /// bottom row first, exactly the image's bytes, nothing past them.
    #[test]
    fn default_layout_is_the_image_bytes() {
        let want = hex("ff 00 00 80 33 66 99 cc 33 66 99 cc 33 66 99 cc 33 66 99 cc 33 66 99 cc");
        for row_length in [0, 3] {
            let out = copy(OsFormat::Rgba, true, row_length);
            assert_eq!(&out[..24], &want[..]);
            assert!(out[24..].iter().all(|&b| b == 0xee));
        }
    }

    #[test]
    fn bgr_swaps_red_and_blue() {
        let out = copy(OsFormat::Bgr, true, 0);
        assert_eq!(&out[..9], &[0x00, 0x00, 0xff, 0x99, 0x66, 0x33, 0x99, 0x66, 0x33]);
        assert_eq!(out[18], 0xee, "2 rows × 9 bytes, nothing beyond");
    }

    #[test]
    fn short_destination_is_not_written() {
        let layout = UserLayout { format: OsFormat::Rgba, width: 3, height: 2, row_length: 0, y_up: true };
        assert_eq!(layout.byte_len(), 24);
        let mut dst = vec![0u8; 23];
        copy_to_user(&image(), &layout, &mut dst);
        assert!(dst.iter().all(|&b| b == 0));
    }

    #[test]
    fn depth_layouts_match_mesa() {
        // Mesa probe: clear depth 0.5 → 16-bit 0x8000, 24-bit 0x800000 (bytes 00 00 80 00).
        let mut d2 = [0u8; 4];
        copy_depth(&[0x8000, 0x4000], 2, &mut d2);
        assert_eq!(d2, [0x00, 0x80, 0x00, 0x40]);
        let mut d4 = [0u8; 8];
        copy_depth(&[0x80_0000, 0xff_ffff], 4, &mut d4);
        assert_eq!(d4, [0x00, 0x00, 0x80, 0x00, 0xff, 0xff, 0xff, 0x00]);
    }
}
