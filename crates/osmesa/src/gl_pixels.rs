//! Pixel storage modes (§3.6.1 / §4.3.2) and glReadPixels.

#![allow(non_snake_case)]


use glimmer::{gl, GlError};

use crate::client_state::PixelModes;
use crate::current::with_current;
use crate::types::*;

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_current(|os| {
        let Some(gl) = os.gl.as_mut() else { return };
        if gl.gl_inside_begin_end() {
            return gl.gl_record_error(GlError::InvalidOperation);
        }
        if let Err(e) = os.client.pixel_store(pname, param) {
            gl.gl_record_error(e);
        }
    })
}

/// Mesa rounds the value to the nearest integer (booleans: non-zero is TRUE).
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    let value = match pname {
        gl::PACK_SWAP_BYTES | gl::PACK_LSB_FIRST | gl::UNPACK_SWAP_BYTES | gl::UNPACK_LSB_FIRST => (param != 0.0) as i32,
        _ => param.round() as i32,
    };
    glPixelStorei(pname, value);
}

/// Components of a glReadPixels format, as indexes into RGBA (4 = luminance R+G+B).
fn format_components(format: GLenum) -> Option<&'static [usize]> {
    Some(match format {
        gl::RGBA => &[0, 1, 2, 3],
        gl::RGB => &[0, 1, 2],
        gl::BGRA => &[2, 1, 0, 3],
        gl::BGR => &[2, 1, 0],
        gl::RED => &[0],
        gl::GREEN => &[1],
        gl::BLUE => &[2],
        gl::ALPHA => &[3],
        gl::LUMINANCE => &[4],
        gl::LUMINANCE_ALPHA => &[4, 3],
        _ => return None,
    })
}

/// Bytes per component of a glReadPixels type.
fn type_bytes(ty: GLenum) -> Option<usize> {
    Some(match ty {
        gl::UNSIGNED_BYTE | gl::BYTE => 1,
        gl::UNSIGNED_SHORT | gl::SHORT => 2,
        gl::UNSIGNED_INT | gl::INT | gl::FLOAT => 4,
        _ => return None,
    })
}

/// One component (an RGBA8 value, or luminance 0..=765) in the destination type (Table 4.7).
fn encode(ty: GLenum, value: u32, luminance: bool, out: &mut [u8]) {
    // §4.3.2: luminance is R + G + B, clamped to [0, 1].
    let c8 = if luminance { value.min(255) } else { value } as u8;
    let f = c8 as f32 / 255.0;
    match ty {
        gl::UNSIGNED_BYTE => out[0] = c8,
        gl::BYTE => out[0] = (f * 127.0).round() as i8 as u8,
        gl::UNSIGNED_SHORT => out.copy_from_slice(&(c8 as u16 * 257).to_ne_bytes()),
        gl::SHORT => out.copy_from_slice(&((f * 32767.0).round() as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => out.copy_from_slice(&(c8 as u32 * 0x0101_0101).to_ne_bytes()),
        gl::INT => out.copy_from_slice(&((f as f64 * 2147483647.0).round() as i32).to_ne_bytes()),
        gl::FLOAT => out.copy_from_slice(&f.to_ne_bytes()),
        _ => {}
    }
}

/// Byte offsets of the packed image (§4.3.2 with §3.6.1's row rule): bytes per pixel, row
/// stride and the offset of the first pixel after PACK_SKIP_*.
pub fn pack_layout(modes: &PixelModes, width: usize, components: usize, type_bytes: usize) -> (usize, usize, usize) {
    let pixel = components * type_bytes;
    let row_pixels = if modes.row_length > 0 { modes.row_length as usize } else { width };
    let a = modes.alignment.max(1) as usize;
    let row = if type_bytes >= a { row_pixels * pixel } else { (row_pixels * pixel).div_ceil(a) * a };
    let start = modes.skip_rows.max(0) as usize * row + modes.skip_pixels.max(0) as usize * pixel;
    (pixel, row, start)
}

/// glReadPixels of the colour buffer. Pixels outside the framebuffer are not written (Mesa
/// clips the rectangle the same way).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    with_current(|os| {
        let Some(gl) = os.gl.as_mut() else { return };
        let (Some(comps), Some(tb)) = (format_components(format), type_bytes(type_)) else {
            return gl.gl_record_error(GlError::InvalidEnum);
        };
        if width < 0 || height < 0 {
            return gl.gl_record_error(GlError::InvalidValue);
        }
        if gl.gl_inside_begin_end() {
            return gl.gl_record_error(GlError::InvalidOperation);
        }
        if pixels.is_null() || width == 0 || height == 0 {
            return;
        }
        let modes = os.client.pixels.pack;
        // Without an alpha channel (OSMESA_RGB / BGR) alpha reads as 1 (§4.3.2).
        let has_alpha = os.format.has_alpha();
        let (pixel, row, start) = pack_layout(&modes, width as usize, comps.len(), tb);
        let fb = gl.framebuffer();
        let (fw, fh) = (fb.width() as i64, fb.height() as i64);
        let color = fb.color();
        let total = start + (height as usize - 1) * row + width as usize * pixel;
        // SAFETY: GL contract: `pixels` holds the packed image the pack state describes.
        let dst = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, total) };
        for j in 0..height as i64 {
            let sy = y as i64 + j;
            if sy < 0 || sy >= fh {
                continue;
            }
            for i in 0..width as i64 {
                let sx = x as i64 + i;
                if sx < 0 || sx >= fw {
                    continue;
                }
                let mut px = color[(sy * fw + sx) as usize];
                if !has_alpha {
                    px[3] = 255;
                }
                let at = start + j as usize * row + i as usize * pixel;
                for (k, &c) in comps.iter().enumerate() {
                    let (value, lum) = if c == 4 { (px[0] as u32 + px[1] as u32 + px[2] as u32, true) } else { (px[c] as u32, false) };
                    let out = &mut dst[at + k * tb..at + (k + 1) * tb];
                    encode(type_, value, lum, out);
                    if modes.swap_bytes {
                        out.reverse();
                    }
                }
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_padded_to_the_alignment() {
        // RGB UNSIGNED_BYTE, width 5: 15 bytes a row, padded to 16 with alignment 4 (§3.6.1).
        let m = PixelModes::default();
        assert_eq!(pack_layout(&m, 5, 3, 1), (3, 16, 0));
        let m1 = PixelModes { alignment: 1, ..m };
        assert_eq!(pack_layout(&m1, 5, 3, 1), (3, 15, 0));
        // FLOAT components (4 bytes ≥ alignment 4): no padding; ROW_LENGTH 7 and skips.
        let m2 = PixelModes { row_length: 7, skip_rows: 2, skip_pixels: 1, alignment: 8, ..m };
        assert_eq!(pack_layout(&m2, 5, 4, 4), (16, 7 * 16, 2 * 112 + 16));
    }

    #[test]
    fn luminance_is_clamped_sum() {
        let mut b = [0u8; 4];
        encode(gl::UNSIGNED_BYTE, 100 + 100 + 100, true, &mut b[..1]);
        assert_eq!(b[0], 255);
        encode(gl::FLOAT, 51, false, &mut b);
        assert_eq!(f32::from_ne_bytes(b), 0.2);
    }
}
