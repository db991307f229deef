//! Display lists (§5.4).

#![allow(non_snake_case)]

use glimmer::{gl, GlError};

use crate::current::with_gl;
use crate::types::*;

#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_gl(|gl| gl.gl_gen_lists(range))
}
#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_gl(|gl| gl.gl_new_list(list, mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    with_gl(|gl| gl.gl_end_list());
}
#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    with_gl(|gl| gl.gl_call_list(list));
}
#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_gl(|gl| gl.gl_delete_lists(list, range));
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_gl(|gl| gl.gl_is_list(list) as GLboolean)
}
#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    with_gl(|gl| gl.gl_list_base(base));
}

/// The list offsets of glCallLists, decoded from `type_` (§5.4: signed types are signed
/// offsets, added to LIST_BASE with wrap-around; 2/3/4_BYTES are big-endian byte groups).
///
/// # Safety
/// `lists` must hold `n` values of `type_`.
pub unsafe fn decode_list_offsets(n: usize, type_: GLenum, lists: *const GLvoid) -> Option<Vec<u32>> {
    let b = lists as *const u8;
    // SAFETY (all reads): guaranteed by the caller.
    let read = |i: usize| unsafe { *b.add(i) } as u32;
    macro_rules! each {
        ($t:ty, $f:expr) => {{
            let p = lists as *const $t;
            (0..n).map(|i| $f(unsafe { std::ptr::read_unaligned(p.add(i)) })).collect()
        }};
    }
    Some(match type_ {
        gl::BYTE => each!(i8, |v: i8| v as i32 as u32),
        gl::UNSIGNED_BYTE => each!(u8, |v: u8| v as u32),
        gl::SHORT => each!(i16, |v: i16| v as i32 as u32),
        gl::UNSIGNED_SHORT => each!(u16, |v: u16| v as u32),
        gl::INT => each!(i32, |v: i32| v as u32),
        gl::UNSIGNED_INT => each!(u32, |v: u32| v),
        gl::FLOAT => each!(f32, |v: f32| v as i32 as u32),
        gl::_2_BYTES => (0..n).map(|i| (read(2 * i) << 8) | read(2 * i + 1)).collect(),
        gl::_3_BYTES => (0..n).map(|i| (read(3 * i) << 16) | (read(3 * i + 1) << 8) | read(3 * i + 2)).collect(),
        gl::_4_BYTES => (0..n)
            .map(|i| (read(4 * i) << 24) | (read(4 * i + 1) << 16) | (read(4 * i + 2) << 8) | read(4 * i + 3))
            .collect(),
        _ => return None,
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    with_gl(|gl| {
        if n < 0 {
            return gl.gl_record_error(GlError::InvalidValue);
        }
        if n == 0 || lists.is_null() {
            // Mesa checks the type before anything else.
            if !matches!(type_, gl::BYTE..=gl::FLOAT | gl::_2_BYTES..=gl::_4_BYTES) {
                gl.gl_record_error(GlError::InvalidEnum);
            }
            return;
        }
        // SAFETY: GL contract: `lists` holds `n` values of `type_`.
        match unsafe { decode_list_offsets(n as usize, type_, lists) } {
            Some(offsets) => gl.gl_call_lists(&offsets),
            None => gl.gl_record_error(GlError::InvalidEnum),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multi_byte_offsets_are_big_endian() {
        let bytes = [0x01u8, 0x02, 0x03, 0x04, 0x05, 0x06];
        let p = bytes.as_ptr() as *const GLvoid;
        unsafe {
            assert_eq!(decode_list_offsets(3, gl::_2_BYTES, p), Some(vec![0x0102, 0x0304, 0x0506]));
            assert_eq!(decode_list_offsets(2, gl::_3_BYTES, p), Some(vec![0x010203, 0x040506]));
            assert_eq!(decode_list_offsets(1, gl::_4_BYTES, p), Some(vec![0x01020304]));
            let signed = [-1i8, 2];
            assert_eq!(decode_list_offsets(2, gl::BYTE, signed.as_ptr() as _), Some(vec![u32::MAX, 2]));
            let f = [3.7f32];
            assert_eq!(decode_list_offsets(1, gl::FLOAT, f.as_ptr() as _), Some(vec![3]));
            assert_eq!(decode_list_offsets(1, gl::DOUBLE, p), None);
        }
    }
}
