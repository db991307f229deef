//! glRasterPos, glWindowPos and glBitmap (§2.13, §3.7), and glPolygonStipple (§3.5.2, whose
//! pattern is unpacked as a bitmap): the raster position's 40 entry points
//! over [`Context::gl_raster_pos4f`](glimmer::Context::gl_raster_pos4f) and
//! [`Context::gl_window_pos4f`](glimmer::Context::gl_window_pos4f), each converting its
//! arguments to float as Mesa does, and glBitmap, whose image is unpacked here with the
//! client's GL_UNPACK_* modes ([`unpack_bitmap`]).

use crate::client_state::PixelModes;
use crate::current::{with_current, with_gl};
use crate::gl_immediate::read;
use crate::types::*;
use glimmer::GlError;

/// The bytes of a glBitmap image that the call reads, unpacked into glimmer's layout
/// (`height` rows, bottom first, each ⌈width/8⌉ bytes, the leftmost pixel in the high bit)
/// from the application's, laid out by the GL_UNPACK_* modes `modes` (see `for_each_bit`);
/// `byte(index)` reads the application's image.
pub fn unpack_bitmap(modes: &PixelModes, width: usize, height: usize, byte: impl Fn(usize) -> u8) -> Vec<u8> {
    let stride = width.div_ceil(8);
    let mut out = vec![0u8; stride * height];
    for_each_bit(modes, width, height, |i, j, at, mask| {
        if byte(at) & mask != 0 {
            out[j * stride + i / 8] |= 0x80 >> (i % 8);
        }
    });
    out
}

/// `f(i, j, byte_index, mask)` for each pixel (i, j) of a `width`×`height` bitmap in the
/// application's memory laid out by `modes` (GL_BITMAP data, §3.6.4): rows of
/// GL_*_ROW_LENGTH pixels (the width when 0) padded to GL_*_ALIGNMENT bytes, SKIP_ROWS rows
/// and SKIP_PIXELS pixels skipped, a byte's first pixel in its high bit or, with LSB_FIRST,
/// its low bit.
fn for_each_bit(modes: &PixelModes, width: usize, height: usize, mut f: impl FnMut(usize, usize, usize, u8)) {
    let row_pixels = if modes.row_length > 0 { modes.row_length as usize } else { width };
    let align = modes.alignment.max(1) as usize;
    let row_bytes = row_pixels.div_ceil(8).div_ceil(align) * align;
    for j in 0..height {
        let row = (modes.skip_rows as usize + j) * row_bytes;
        for i in 0..width {
            let b = modes.skip_pixels as usize + i;
            let bit = if modes.lsb_first { b % 8 } else { 7 - b % 8 };
            f(i, j, row + b / 8, 1 << bit);
        }
    }
}

/// Write a `width`×`height` image in glimmer's layout (see [`unpack_bitmap`]) with the
/// GL_PACK_* modes `modes`: each pixel's bit set or cleared through `put(byte_index, mask,
/// set)`, the bits of the application's bytes outside the image left as they are.
pub fn pack_bitmap(modes: &PixelModes, width: usize, height: usize, rows: &[u8], mut put: impl FnMut(usize, u8, bool)) {
    let stride = width.div_ceil(8);
    for_each_bit(modes, width, height, |i, j, at, mask| put(at, mask, rows[j * stride + i / 8] & (0x80 >> (i % 8)) != 0));
}

/// glPolygonStipple: the 32×32 pattern unpacked with the GL_UNPACK_* modes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    with_current(|os| {
        let modes = os.client.pixels.unpack;
        let Some(gl) = os.gl.as_mut() else { return };
        if mask.is_null() {
            return; // (no unpack buffer in GL 1.x: nothing to read)
        }
        // SAFETY: the GL contract: the image holds every byte the unpack modes address.
        let rows = unpack_bitmap(&modes, 32, 32, |i| unsafe { *mask.add(i) });
        let rows: [u8; 128] = rows.try_into().expect("32 rows of 4 bytes");
        gl.gl_polygon_stipple(&rows);
    })
}

/// glGetPolygonStipple: the pattern packed with the GL_PACK_* modes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_current(|os| {
        let modes = os.client.pixels.pack;
        let Some(gl) = os.gl.as_mut() else { return };
        let Some(rows) = gl.polygon_stipple() else { return };
        if mask.is_null() {
            return;
        }
        // SAFETY: the GL contract: `mask` holds every byte the pack modes address.
        pack_bitmap(&modes, 32, 32, &rows, |i, bit, set| unsafe {
            let p = mask.add(i);
            *p = if set { *p | bit } else { *p & !bit };
        });
    })
}

/// The most image bytes a glBitmap unpacks (a larger one records GL_OUT_OF_MEMORY, as an
/// allocation failure would in Mesa): 64 MB, a 23,000-pixel square.
const MAX_BITMAP_BYTES: usize = 64 << 20;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    with_current(|os| {
        let modes = os.client.pixels.unpack;
        let Some(gl) = os.gl.as_mut() else { return };
        // A negative size reads nothing; the context raises GL_INVALID_VALUE when the call
        // executes (in a display list: when the list is called, as in Mesa).
        let (w, h) = (width.max(0) as usize, height.max(0) as usize);
        if w.div_ceil(8).saturating_mul(h) > MAX_BITMAP_BYTES {
            gl.gl_record_error(GlError::OutOfMemory);
            return;
        }
        let rows = if bitmap.is_null() {
            // No image (and no unpack buffer in GL 1.x): nothing drawn, the position still moves.
            vec![0u8; w.div_ceil(8) * h]
        } else {
            // SAFETY: the GL contract: the image holds every byte the unpack modes address.
            unpack_bitmap(&modes, w, h, |i| unsafe { *bitmap.add(i) })
        };
        gl.gl_bitmap(width, height, xorig, yorig, xmove, ymove, &rows);
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glRasterPos2s(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glRasterPos2i(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    with_gl(|gl| gl.gl_raster_pos4f(x, y, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glRasterPos2f(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glRasterPos2d(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glRasterPos3s(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glRasterPos3i(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_raster_pos4f(x, y, z, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glRasterPos3f(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glRasterPos3d(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glRasterPos4s(x, y, z, w);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glRasterPos4i(x, y, z, w);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    with_gl(|gl| gl.gl_raster_pos4f(x, y, z, w));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glRasterPos4f(x, y, z, w);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    with_gl(|gl| gl.gl_raster_pos4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glRasterPos4d(x, y, z, w);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2s(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sARB(x: GLshort, y: GLshort) {
    glWindowPos2s(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svARB(v: *const GLshort) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2sARB(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sMESA(x: GLshort, y: GLshort) {
    glWindowPos2s(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svMESA(v: *const GLshort) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2sMESA(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2i(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iARB(x: GLint, y: GLint) {
    glWindowPos2i(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivARB(v: *const GLint) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2iARB(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iMESA(x: GLint, y: GLint) {
    glWindowPos2i(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivMESA(v: *const GLint) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2iMESA(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    with_gl(|gl| gl.gl_window_pos4f(x, y, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2f(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fARB(x: GLfloat, y: GLfloat) {
    glWindowPos2f(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvARB(v: *const GLfloat) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2fARB(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fMESA(x: GLfloat, y: GLfloat) {
    glWindowPos2f(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvMESA(v: *const GLfloat) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2fMESA(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2d(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dARB(x: GLdouble, y: GLdouble) {
    glWindowPos2d(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvARB(v: *const GLdouble) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2dARB(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dMESA(x: GLdouble, y: GLdouble) {
    glWindowPos2d(x, y);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvMESA(v: *const GLdouble) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glWindowPos2dMESA(x, y);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3s(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) {
    glWindowPos3s(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svARB(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3sARB(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sMESA(x: GLshort, y: GLshort, z: GLshort) {
    glWindowPos3s(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svMESA(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3sMESA(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3i(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) {
    glWindowPos3i(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivARB(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3iARB(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iMESA(x: GLint, y: GLint, z: GLint) {
    glWindowPos3i(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivMESA(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3iMESA(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_window_pos4f(x, y, z, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3f(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) {
    glWindowPos3f(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvARB(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3fARB(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fMESA(x: GLfloat, y: GLfloat, z: GLfloat) {
    glWindowPos3f(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvMESA(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3fMESA(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_gl(|gl| gl.gl_window_pos4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3d(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) {
    glWindowPos3d(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvARB(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3dARB(x, y, z);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dMESA(x: GLdouble, y: GLdouble, z: GLdouble) {
    glWindowPos3d(x, y, z);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvMESA(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glWindowPos3dMESA(x, y, z);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3×2 image in rows of 4-byte alignment (the default): row 0 at byte 0, row 1 at
    /// byte 4. Bits 101 (0xA0) and 011 (0x60) come out as the same bytes, packed.
    #[test]
    fn default_modes_read_rows_at_the_alignment() {
        let src = [0xA0u8, 0xFF, 0xFF, 0xFF, 0x60, 0, 0, 0];
        let out = unpack_bitmap(&PixelModes::default(), 3, 2, |i| src[i]);
        // Only the 3 leftmost bits of each row are read; the rest of the bytes are ignored.
        assert_eq!(out, vec![0xA0, 0x60]);
    }

    /// LSB first: pixel 0 is bit 0. 0b0000_0101 is pixels 0 and 2, which glimmer's layout
    /// (high bit first) writes as 0b1010_0000.
    /// Packing undoes unpacking, with every mode at once; bits outside the image stay.
    #[test]
    fn pack_is_unpack_reversed() {
        let modes = PixelModes { lsb_first: true, row_length: 21, skip_rows: 1, skip_pixels: 3, alignment: 2, ..PixelModes::default() };
        let src: Vec<u8> = (0..64u32).map(|i| (i * 97 + 13) as u8).collect();
        let image = unpack_bitmap(&modes, 13, 5, |i| src[i]);
        let mut out = src.clone();
        pack_bitmap(&modes, 13, 5, &image, |i, bit, set| out[i] = if set { out[i] | bit } else { out[i] & !bit });
        assert_eq!(out, src);
        // A zero image clears exactly the image's bits: 13·5 of them.
        let mut cleared = src.clone();
        pack_bitmap(&modes, 13, 5, &[0; 10], |i, bit, _| cleared[i] &= !bit);
        let lost: u32 = src.iter().zip(&cleared).map(|(a, b)| (a ^ b).count_ones()).sum();
        let set_in_image: u32 = image.iter().map(|b| b.count_ones()).sum();
        assert_eq!(lost, set_in_image);
    }

    #[test]
    fn lsb_first_reverses_the_bits() {
        let modes = PixelModes { lsb_first: true, alignment: 1, ..PixelModes::default() };
        assert_eq!(unpack_bitmap(&modes, 3, 1, |_| 0b0000_0101), vec![0b1010_0000]);
    }

    /// Row length 20 (3 bytes a row at alignment 1), skip 2 rows and 9 pixels: row j of the
    /// image starts at bit 9 of row 2 + j, byte (2 + j)·3 + 1, bit 1 (from the top).
    #[test]
    fn row_length_and_skips() {
        let modes = PixelModes { row_length: 20, skip_rows: 2, skip_pixels: 9, alignment: 1, ..PixelModes::default() };
        let mut src = [0u8; 12];
        src[2 * 3 + 1] = 0b0100_0000; // row 2, pixel 9: image pixel (0, 0)
        src[3 * 3 + 1] = 0b0010_0000; // row 3, pixel 10: image pixel (1, 1)
        assert_eq!(unpack_bitmap(&modes, 2, 2, |i| src[i]), vec![0b1000_0000, 0b0100_0000]);
    }
}
