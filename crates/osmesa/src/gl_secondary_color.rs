//! GL 1.4 secondary colour (§2.7): glSecondaryColor3* in every type, converted like glColor
//! (Table 2.9, Mesa's rules in `convert`), and glSecondaryColorPointer (§2.8).
//!
//! The current secondary colour is what unlit vertices carry into the colour sum (COLOR_SUM,
//! §3.9); Mesa llvmpipe keeps its alpha at 1. Calls are allowed between Begin and End and are
//! compiled into display lists.

#![allow(non_snake_case)]

use glimmer::GlError;

use crate::convert::*;
use crate::current::with_gl;
use crate::gl_arrays::{check, check_outside_begin_end, client_call, is_color_type, set_pointer};
use crate::gl_immediate::read;
use crate::types::*;

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    with_gl(|gl| gl.gl_secondary_color3f(byte_to_float(red), byte_to_float(green), byte_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3bv(v: *const GLbyte) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3b(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    with_gl(|gl| gl.gl_secondary_color3f(short_to_float(red), short_to_float(green), short_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3sv(v: *const GLshort) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3s(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3i(red: GLint, green: GLint, blue: GLint) {
    with_gl(|gl| gl.gl_secondary_color3f(int_to_float(red), int_to_float(green), int_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3iv(v: *const GLint) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3i(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    with_gl(|gl| gl.gl_secondary_color3f(red, green, blue));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3fv(v: *const GLfloat) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3f(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    with_gl(|gl| gl.gl_secondary_color3f(red as f32, green as f32, blue as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3dv(v: *const GLdouble) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3d(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    with_gl(|gl| gl.gl_secondary_color3f(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ubv(v: *const GLubyte) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3ub(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    with_gl(|gl| gl.gl_secondary_color3f(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3usv(v: *const GLushort) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3us(red, green, blue);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    with_gl(|gl| gl.gl_secondary_color3f(uint_to_float(red), uint_to_float(green), uint_to_float(blue)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3uiv(v: *const GLuint) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glSecondaryColor3ui(red, green, blue);
    }
}
/// Mesa 22.3.6: INVALID_OPERATION between Begin and End; size 3 or 4 (else INVALID_VALUE);
/// the eight component types (else INVALID_ENUM); stride >= 0 (else INVALID_VALUE).
/// (Mesa also takes HALF_FLOAT and size GL_BGRA, which glimmer's colour arrays do not.)
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check((3..=4).contains(&size), is_color_type(type_), stride)?;
        set_pointer(&mut os.client.arrays.secondary_color, size, type_, stride, ptr);
        Ok::<(), GlError>(())
    })
}

// EXT_secondary_color names (Mesa exports them too).
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3bEXT(red: GLbyte, green: GLbyte, blue: GLbyte) {
    glSecondaryColor3b(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3bvEXT(v: *const GLbyte) {
    unsafe { glSecondaryColor3bv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3sEXT(red: GLshort, green: GLshort, blue: GLshort) {
    glSecondaryColor3s(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3svEXT(v: *const GLshort) {
    unsafe { glSecondaryColor3sv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3iEXT(red: GLint, green: GLint, blue: GLint) {
    glSecondaryColor3i(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ivEXT(v: *const GLint) {
    unsafe { glSecondaryColor3iv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3fEXT(red: GLfloat, green: GLfloat, blue: GLfloat) {
    glSecondaryColor3f(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3fvEXT(v: *const GLfloat) {
    unsafe { glSecondaryColor3fv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3dEXT(red: GLdouble, green: GLdouble, blue: GLdouble) {
    glSecondaryColor3d(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3dvEXT(v: *const GLdouble) {
    unsafe { glSecondaryColor3dv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ubEXT(red: GLubyte, green: GLubyte, blue: GLubyte) {
    glSecondaryColor3ub(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ubvEXT(v: *const GLubyte) {
    unsafe { glSecondaryColor3ubv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3usEXT(red: GLushort, green: GLushort, blue: GLushort) {
    glSecondaryColor3us(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3usvEXT(v: *const GLushort) {
    unsafe { glSecondaryColor3usv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3uiEXT(red: GLuint, green: GLuint, blue: GLuint) {
    glSecondaryColor3ui(red, green, blue);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3uivEXT(v: *const GLuint) {
    unsafe { glSecondaryColor3uiv(v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    glSecondaryColorPointer(size, type_, stride, ptr);
}
