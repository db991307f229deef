//! GL functions Mesa's libGLU.so.1 links against that glimmer does not implement
//! (evaluators, texture images). They are exported so that libGLU and the programs using its
//! quadrics load; calling one records GL_INVALID_OPERATION (so the program can tell nothing
//! happened) and prints one warning to stderr per function. (glTexCoord2f, which libGLU also
//! needs, is a real entry point in gl_tex_coords.rs.)

#![allow(non_snake_case)]

use std::sync::Mutex;

use glimmer::GlError;

use crate::current::with_gl;
use crate::types::*;

static WARNED: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());

fn unsupported(name: &'static str) {
    if let Ok(mut warned) = WARNED.lock()
        && !warned.contains(&name)
    {
        warned.push(name);
        eprintln!("glimmer: {name} is not implemented (GL_INVALID_OPERATION)");
    }
    with_gl(|gl| gl.gl_record_error(GlError::InvalidOperation));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(_u: GLfloat) {
    unsupported("glEvalCoord1f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(_u: GLfloat, _v: GLfloat) {
    unsupported("glEvalCoord2f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(_mode: GLenum, _i1: GLint, _i2: GLint) {
    unsupported("glEvalMesh1");
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(_mode: GLenum, _i1: GLint, _i2: GLint, _j1: GLint, _j2: GLint) {
    unsupported("glEvalMesh2");
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(_i: GLint) {
    unsupported("glEvalPoint1");
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(_i: GLint, _j: GLint) {
    unsupported("glEvalPoint2");
}
#[unsafe(no_mangle)]
pub extern "C" fn glMap1f(_target: GLenum, _u1: GLfloat, _u2: GLfloat, _stride: GLint, _order: GLint, _points: *const GLfloat) {
    unsupported("glMap1f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glMap2f(
    _target: GLenum,
    _u1: GLfloat,
    _u2: GLfloat,
    _ustride: GLint,
    _uorder: GLint,
    _v1: GLfloat,
    _v2: GLfloat,
    _vstride: GLint,
    _vorder: GLint,
    _points: *const GLfloat,
) {
    unsupported("glMap2f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(_un: GLint, _u1: GLfloat, _u2: GLfloat) {
    unsupported("glMapGrid1f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(_un: GLint, _u1: GLfloat, _u2: GLfloat, _vn: GLint, _v1: GLfloat, _v2: GLfloat) {
    unsupported("glMapGrid2f");
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(_un: GLint, _u1: GLdouble, _u2: GLdouble, _vn: GLint, _v1: GLdouble, _v2: GLdouble) {
    unsupported("glMapGrid2d");
}
/// Writes 0 (no texture level exists) besides the error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameteriv(_target: GLenum, _level: GLint, _pname: GLenum, params: *mut GLint) {
    if !params.is_null() {
        // SAFETY: GL contract: `params` has room for one value.
        unsafe { params.write_unaligned(0) };
    }
    unsupported("glGetTexLevelParameteriv");
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexImage1D(
    _target: GLenum,
    _level: GLint,
    _internal_format: GLint,
    _width: GLsizei,
    _border: GLint,
    _format: GLenum,
    _type: GLenum,
    _pixels: *const GLvoid,
) {
    unsupported("glTexImage1D");
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexImage2D(
    _target: GLenum,
    _level: GLint,
    _internal_format: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _border: GLint,
    _format: GLenum,
    _type: GLenum,
    _pixels: *const GLvoid,
) {
    unsupported("glTexImage2D");
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexImage3D(
    _target: GLenum,
    _level: GLint,
    _internal_format: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _border: GLint,
    _format: GLenum,
    _type: GLenum,
    _pixels: *const GLvoid,
) {
    unsupported("glTexImage3D");
}
