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
    // Mesa converts through `c · (1/255)` in f32 (0.2 reads as 0x3e4cccce, not 0x3e4ccccd).
    let f = c8 as f32 * (1.0 / 255.0);
    match ty {
        gl::UNSIGNED_BYTE => out[0] = c8,
        gl::BYTE => out[0] = (f * 127.0).round() as i8 as u8,
        gl::UNSIGNED_SHORT => out.copy_from_slice(&(c8 as u16 * 257).to_ne_bytes()),
        gl::SHORT => out.copy_from_slice(&((f * 32767.0).round() as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => out.copy_from_slice(&(c8 as u32 * 0x0101_0101).to_ne_bytes()),
        gl::INT => out.copy_from_slice(&((c8 as f64 / 255.0 * 2147483647.0).round() as i32).to_ne_bytes()),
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

/// Packed pixel types: valid GL types Mesa also reads into, which glimmer does not pack.
fn is_packed_type(ty: GLenum) -> bool {
    matches!(
        ty,
        gl::UNSIGNED_BYTE_3_3_2
            | gl::UNSIGNED_BYTE_2_3_3_REV
            | gl::UNSIGNED_SHORT_5_6_5
            | gl::UNSIGNED_SHORT_5_6_5_REV
            | gl::UNSIGNED_SHORT_4_4_4_4
            | gl::UNSIGNED_SHORT_4_4_4_4_REV
            | gl::UNSIGNED_SHORT_5_5_5_1
            | gl::UNSIGNED_SHORT_1_5_5_5_REV
            | gl::UNSIGNED_INT_8_8_8_8
            | gl::UNSIGNED_INT_8_8_8_8_REV
            | gl::UNSIGNED_INT_10_10_10_2
            | gl::UNSIGNED_INT_2_10_10_10_REV
    )
}

/// One depth value (`d` of `bits` bits) in the destination type.
fn encode_depth(ty: GLenum, d: u32, bits: u32, out: &mut [u8]) {
    let max = if bits == 32 { u32::MAX } else { (1u32 << bits) - 1 };
    // (A closure: the division only for the types that need it.)
    let f = || (d as f64 / max as f64) as f32;
    // The value widened to 32 bits by bit replication (Mesa: 0x800000 of 24 bits → 0x80000080).
    let u32v = match bits {
        16 => (d << 16) | d,
        24 => (d << 8) | (d >> 16),
        _ => d,
    };
    match ty {
        gl::UNSIGNED_BYTE => out[0] = (u32v >> 24) as u8,
        gl::BYTE => out[0] = (f() * 127.0).round() as i8 as u8,
        gl::UNSIGNED_SHORT => out.copy_from_slice(&((u32v >> 16) as u16).to_ne_bytes()),
        gl::SHORT => out.copy_from_slice(&((f() * 32767.0).round() as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => out.copy_from_slice(&u32v.to_ne_bytes()),
        gl::INT => out.copy_from_slice(&((d as f64 / max as f64 * 2147483647.0).round() as i32).to_ne_bytes()),
        gl::FLOAT => out.copy_from_slice(&f().to_ne_bytes()),
        _ => {}
    }
}

/// glReadPixels of the colour buffer (and DEPTH_COMPONENT). Pixels outside the framebuffer are
/// not written (Mesa clips the rectangle the same way). Errors in Mesa 22.3.6's order: Begin/End,
/// negative size (INVALID_VALUE), a format that is unknown or cannot be read here
/// (INVALID_OPERATION — Mesa reports a bad format as a bad format/type combination, even with
/// a bad type too), then a type that is no pixel type (INVALID_ENUM), then a colour read while
/// GL_READ_BUFFER is NONE (INVALID_OPERATION). Packed types, which Mesa reads, are INVALID_OPERATION here.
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
        if gl.gl_inside_begin_end() {
            return gl.gl_record_error(GlError::InvalidOperation);
        }
        if width < 0 || height < 0 {
            return gl.gl_record_error(GlError::InvalidValue);
        }
        let depth = format == gl::DEPTH_COMPONENT;
        let comps: &[usize] = match format_components(format) {
            Some(c) => c,
            None if depth && gl.framebuffer().depth_bits() > 0 => &[0],
            None => return gl.gl_record_error(GlError::InvalidOperation),
        };
        let Some(tb) = type_bytes(type_) else {
            let e = if is_packed_type(type_) { GlError::InvalidOperation } else { GlError::InvalidEnum };
            return gl.gl_record_error(e);
        };
        // Mesa: reading colour (not depth) with GL_READ_BUFFER NONE is INVALID_OPERATION, after the
        // format and type checks, even for an empty rectangle.
        if !depth && gl.gl_read_buffer_name() == gl::NONE {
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
        let source = ReadSource { width: fb.width() as usize, height: fb.height() as usize, color: fb.color(), depth: fb.depth(), depth_bits: fb.depth_bits() };
        let total = start + (height as usize - 1) * row + width as usize * pixel;
        // SAFETY: GL contract: `pixels` holds the packed image the pack state describes.
        let dst = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, total) };
        let request = ReadRequest { x, y, width, height, comps, depth, type_, type_bytes: tb, swap_bytes: modes.swap_bytes, has_alpha, pixel, row, start };
        read_pixels_into(&source, &request, dst);
    })
}

/// The framebuffer glReadPixels reads: rows bottom-up, as GL numbers them.
struct ReadSource<'a> {
    width: usize,
    height: usize,
    color: &'a [[u8; 4]],
    depth: &'a [u32],
    depth_bits: u32,
}

/// A validated glReadPixels: the rectangle, what each destination pixel holds (the
/// components `comps` of `type_`, or the depth with `depth`) and where it goes
/// ([`pack_layout`]'s bytes per pixel, row stride and start).
struct ReadRequest<'a> {
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    comps: &'a [usize],
    depth: bool,
    type_: GLenum,
    type_bytes: usize,
    swap_bytes: bool,
    has_alpha: bool,
    pixel: usize,
    row: usize,
    start: usize,
}

/// Write the pixels of `r` inside the framebuffer into `dst`; the others are not written
/// (Mesa clips the rectangle the same way). The rectangle is clipped once, then each row is
/// converted at once: RGBA bytes are copied, other colour reads go through a table of the
/// 256 encoded values of the type (luminance clamps its sum to 255 first, as [`encode`]).
fn read_pixels_into(src: &ReadSource, r: &ReadRequest, dst: &mut [u8]) {
    let (fw, fh) = (src.width as i64, src.height as i64);
    // Columns i of the rectangle with 0 ≤ x + i < fw, rows j with 0 ≤ y + j < fh.
    let i0 = (-(r.x as i64)).clamp(0, r.width as i64);
    let i1 = (fw - r.x as i64).clamp(i0, r.width as i64);
    let j0 = (-(r.y as i64)).clamp(0, r.height as i64);
    let j1 = (fh - r.y as i64).clamp(j0, r.height as i64);
    if i0 == i1 {
        return;
    }
    let n = (i1 - i0) as usize;
    let table = (!r.depth).then(|| encoded_values(r.type_, r.type_bytes, r.swap_bytes));
    let rgba_bytes = !r.depth && r.type_ == gl::UNSIGNED_BYTE && r.comps == [0, 1, 2, 3];
    for j in j0..j1 {
        let first = ((r.y as i64 + j) * fw + r.x as i64 + i0) as usize;
        let at = r.start + j as usize * r.row + i0 as usize * r.pixel;
        let out = &mut dst[at..at + n * r.pixel];
        if r.depth {
            for (o, &d) in out.chunks_exact_mut(r.pixel).zip(&src.depth[first..first + n]) {
                encode_depth(r.type_, d, src.depth_bits, o);
                if r.swap_bytes {
                    o.reverse();
                }
            }
            continue;
        }
        let colors = &src.color[first..first + n];
        if rgba_bytes {
            out.copy_from_slice(colors.as_flattened());
            if !r.has_alpha {
                out.chunks_exact_mut(4).for_each(|o| o[3] = 255);
            }
            continue;
        }
        if r.type_ == gl::UNSIGNED_BYTE && byte_row(colors, r.comps, r.has_alpha, out) {
            continue;
        }
        let table = table.as_ref().expect("colour reads have a table");
        match r.type_bytes {
            1 => encode_row_of::<1>(colors, r, table, out),
            2 => encode_row_of::<2>(colors, r, table, out),
            _ => encode_row_of::<4>(colors, r, table, out),
        }
    }
}

/// One row of GL_UNSIGNED_BYTE reads in the usual orders (RGB, BGR, BGRA), the stored bytes
/// moved without the table (whose values for this type are the bytes themselves); false,
/// writing nothing, for the other formats.
fn byte_row(colors: &[[u8; 4]], comps: &[usize], has_alpha: bool, out: &mut [u8]) -> bool {
    match *comps {
        [0, 1, 2] => out.chunks_exact_mut(3).zip(colors).for_each(|(o, px)| o.copy_from_slice(&px[..3])),
        [2, 1, 0] => out.chunks_exact_mut(3).zip(colors).for_each(|(o, px)| o.copy_from_slice(&[px[2], px[1], px[0]])),
        [2, 1, 0, 3] => {
            let alpha = |a: u8| if has_alpha { a } else { 255 };
            out.chunks_exact_mut(4).zip(colors).for_each(|(o, px)| o.copy_from_slice(&[px[2], px[1], px[0], alpha(px[3])]));
        }
        _ => return false,
    }
    true
}

/// [`encode_row`] for the request's number of components.
#[inline(always)]
fn encode_row_of<const TB: usize>(colors: &[[u8; 4]], r: &ReadRequest, table: &[[u8; 4]; 256], out: &mut [u8]) {
    match *r.comps {
        [a] => encode_row::<TB, 1>(colors, [a], r.has_alpha, table, out),
        [a, b] => encode_row::<TB, 2>(colors, [a, b], r.has_alpha, table, out),
        [a, b, c] => encode_row::<TB, 3>(colors, [a, b, c], r.has_alpha, table, out),
        [a, b, c, d] => encode_row::<TB, 4>(colors, [a, b, c, d], r.has_alpha, table, out),
        _ => unreachable!("formats have 1 to 4 components"),
    }
}

/// One row of colour reads of the `N` components `comps` (indexes into RGBA, 4 for
/// luminance) of `TB` bytes each, from `table`.
#[inline(always)]
fn encode_row<const TB: usize, const N: usize>(colors: &[[u8; 4]], comps: [usize; N], has_alpha: bool, table: &[[u8; 4]; 256], out: &mut [u8]) {
    for (o, px) in out.chunks_exact_mut(TB * N).zip(colors) {
        // R, G, B, A and the luminance (§4.3.2: R + G + B, clamped), without a branch.
        let [red, green, blue, alpha] = px.map(usize::from);
        let values = [red, green, blue, if has_alpha { alpha } else { 255 }, (red + green + blue).min(255)];
        for (k, &c) in comps.iter().enumerate() {
            let bytes: &[u8; TB] = table[values[c]][..TB].try_into().expect("TB ≤ 4");
            o[k * TB..(k + 1) * TB].copy_from_slice(bytes);
        }
    }
}

/// The bytes [`encode`] (then the byte swap) gives each colour value 0..=255 in `type_`.
fn encoded_values(type_: GLenum, type_bytes: usize, swap_bytes: bool) -> [[u8; 4]; 256] {
    let mut table = [[0u8; 4]; 256];
    for (v, out) in table.iter_mut().enumerate() {
        let bytes = &mut out[..type_bytes];
        encode(type_, v as u32, false, bytes);
        if swap_bytes {
            bytes.reverse();
        }
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    /// glReadPixels pixel by pixel, as it was written first: the reference for
    /// [`read_pixels_into`].
    fn read_pixels_reference(src: &ReadSource, r: &ReadRequest, dst: &mut [u8]) {
        let (fw, fh) = (src.width as i64, src.height as i64);
        for j in 0..r.height as i64 {
            let sy = r.y as i64 + j;
            if sy < 0 || sy >= fh {
                continue;
            }
            for i in 0..r.width as i64 {
                let sx = r.x as i64 + i;
                if sx < 0 || sx >= fw {
                    continue;
                }
                let s = (sy * fw + sx) as usize;
                let at = r.start + j as usize * r.row + i as usize * r.pixel;
                if r.depth {
                    let out = &mut dst[at..at + r.type_bytes];
                    encode_depth(r.type_, src.depth[s], src.depth_bits, out);
                    if r.swap_bytes {
                        out.reverse();
                    }
                    continue;
                }
                let mut px = src.color[s];
                if !r.has_alpha {
                    px[3] = 255;
                }
                for (k, &c) in r.comps.iter().enumerate() {
                    let (value, lum) = if c == 4 { (px[0] as u32 + px[1] as u32 + px[2] as u32, true) } else { (px[c] as u32, false) };
                    let out = &mut dst[at + k * r.type_bytes..at + (k + 1) * r.type_bytes];
                    encode(r.type_, value, lum, out);
                    if r.swap_bytes {
                        out.reverse();
                    }
                }
            }
        }
    }

    /// Row-wise reads write exactly the bytes of pixel-by-pixel ones (and no others), for
    /// every format and type, pack mode, alpha or none, and rectangles inside, across and
    /// outside a 7×5 framebuffer of random colours and depths.
    #[test]
    fn row_reads_are_pixel_reads() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move |n: u64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % n
        };
        let (fw, fh) = (7usize, 5usize);
        let formats = [gl::RGBA, gl::RGB, gl::BGRA, gl::BGR, gl::RED, gl::GREEN, gl::BLUE, gl::ALPHA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::DEPTH_COMPONENT];
        let types = [gl::UNSIGNED_BYTE, gl::BYTE, gl::UNSIGNED_SHORT, gl::SHORT, gl::UNSIGNED_INT, gl::INT, gl::FLOAT];
        for case in 0..4000 {
            let color: Vec<[u8; 4]> = (0..fw * fh).map(|_| [0; 4].map(|_: u8| next(256) as u8)).collect();
            let depth_bits = [16, 24, 32][case % 3];
            let depth: Vec<u32> = (0..fw * fh).map(|_| (next(1 << 32) as u32) >> (32 - depth_bits)).collect();
            let src = ReadSource { width: fw, height: fh, color: &color, depth: &depth, depth_bits };
            let format = formats[next(formats.len() as u64) as usize];
            let type_ = types[next(types.len() as u64) as usize];
            let depth_read = format == gl::DEPTH_COMPONENT;
            let comps = format_components(format).unwrap_or(&[0]);
            let tb = type_bytes(type_).unwrap();
            let modes = PixelModes {
                swap_bytes: next(2) == 1,
                row_length: [0, 0, 9, 12][next(4) as usize],
                skip_rows: next(3) as i32,
                skip_pixels: next(3) as i32,
                alignment: [1, 2, 4, 8][next(4) as usize],
                ..PixelModes::default()
            };
            let (x, y) = (next(14) as i32 - 4, next(12) as i32 - 4);
            let (width, height) = (next(12) as i32 + 1, next(9) as i32 + 1);
            let (pixel, row, start) = pack_layout(&modes, width as usize, comps.len(), tb);
            let r = ReadRequest { x, y, width, height, comps, depth: depth_read, type_, type_bytes: tb, swap_bytes: modes.swap_bytes, has_alpha: next(4) != 0, pixel, row, start };
            let total = start + (height as usize - 1) * row.max(width as usize * pixel) + width as usize * pixel + 16;
            let (mut fast, mut reference) = (vec![0xa5u8; total], vec![0xa5u8; total]);
            read_pixels_into(&src, &r, &mut fast);
            read_pixels_reference(&src, &r, &mut reference);
            assert_eq!(fast, reference, "case {case}: format {format:#x} type {type_:#x} at ({x}, {y}) {width}x{height} {modes:?}");
        }
    }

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
    fn depth_widens_like_mesa() {
        // Mesa 22.3.6: a 24-bit depth of 0.5 (0x800000) reads as UNSIGNED_INT 2147483776
        // (0x80000080) and FLOAT 0.50000006.
        let mut b = [0u8; 4];
        encode_depth(gl::UNSIGNED_INT, 0x80_0000, 24, &mut b);
        assert_eq!(u32::from_ne_bytes(b), 2147483776);
        encode_depth(gl::FLOAT, 0x80_0000, 24, &mut b);
        assert_eq!(f32::from_ne_bytes(b), 0.50000006);
        encode_depth(gl::UNSIGNED_SHORT, 0xffff, 16, &mut b[..2]);
        assert_eq!(u16::from_ne_bytes([b[0], b[1]]), 0xffff);
    }

    #[test]
    fn signed_types_match_mesa() {
        // Mesa read a (0.2, 0.4, 0.6, 0.8) clear as BYTE 25 51 76 102, SHORT 6553 13107 19660 26214,
        // INT 429496729 …, UNSIGNED_INT 858993459 … (= 51 · 0x01010101).
        let mut b = [0u8; 4];
        let bytes: Vec<i8> = [51u32, 102, 153, 204].iter().map(|&v| { encode(gl::BYTE, v, false, &mut b[..1]); b[0] as i8 }).collect();
        assert_eq!(bytes, [25, 51, 76, 102]);
        let shorts: Vec<i16> = [51u32, 102, 153, 204].iter().map(|&v| { encode(gl::SHORT, v, false, &mut b[..2]); i16::from_ne_bytes([b[0], b[1]]) }).collect();
        assert_eq!(shorts, [6553, 13107, 19660, 26214]);
        encode(gl::INT, 51, false, &mut b);
        assert_eq!(i32::from_ne_bytes(b), 429496729);
        encode(gl::UNSIGNED_INT, 51, false, &mut b);
        assert_eq!(u32::from_ne_bytes(b), 858993459);
        // Luminance sums the stored bytes: 26 + 26 + 26 = 78 (Mesa: 78 for a 0.1 grey).
        encode(gl::UNSIGNED_BYTE, 78, true, &mut b[..1]);
        assert_eq!(b[0], 78);
    }

    #[test]
    fn luminance_is_clamped_sum() {
        let mut b = [0u8; 4];
        encode(gl::UNSIGNED_BYTE, 100 + 100 + 100, true, &mut b[..1]);
        assert_eq!(b[0], 255);
        // Mesa read 51 as FLOAT bits 0x3e4cccce (51 · (1/255) in f32; 51/255 would be 0x3e4ccccd).
        encode(gl::FLOAT, 51, false, &mut b);
        assert_eq!(f32::from_ne_bytes(b).to_bits(), 0x3e4cccce);
    }
}
