//! Texture coordinates (§2.7) and texture units (GL 1.3): glTexCoord{1,2,3,4}{s,i,f,d}\[v\],
//! glMultiTexCoord* (and their ARB_multitexture names, which Mesa's gl.h declares and Mesa
//! exports), glTexCoordPointer, glClientActiveTexture, glActiveTexture.
//!
//! glimmer has no texturing; with texturing disabled these calls have no visible effect in
//! Mesa llvmpipe either, so they only set the state glGet reads back (GL_CURRENT_TEXTURE_COORDS
//! of the active unit, the arrays of each unit). Missing components default to t = 0, r = 0,
//! q = 1; integers are taken as they are (no normalization). Allowed between Begin and End and
//! compiled into display lists, as in GL.

#![allow(non_snake_case)]

use glimmer::{gl, GlError};

use crate::client_state::MAX_TEXTURE_COORD_UNITS;
use crate::current::with_gl;
use crate::gl_arrays::{check, check_outside_begin_end, client_call, set_pointer};
use crate::gl_immediate::read;
use crate::types::*;

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1s(s: GLshort) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glTexCoord1s(s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1i(s: GLint) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glTexCoord1i(s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1f(s: GLfloat) {
    with_gl(|gl| gl.gl_tex_coord4f(s, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glTexCoord1f(s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1d(s: GLdouble) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glTexCoord1d(s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glTexCoord2s(s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glTexCoord2i(s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) {
    with_gl(|gl| gl.gl_tex_coord4f(s, t, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glTexCoord2f(s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glTexCoord2d(s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glTexCoord3s(s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glTexCoord3i(s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) {
    with_gl(|gl| gl.gl_tex_coord4f(s, t, r, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glTexCoord3f(s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glTexCoord3d(s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glTexCoord4s(s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glTexCoord4i(s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    with_gl(|gl| gl.gl_tex_coord4f(s, t, r, q));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glTexCoord4f(s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    with_gl(|gl| gl.gl_tex_coord4f(s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glTexCoord4d(s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, s: GLshort) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glMultiTexCoord1s(target, s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1sARB(target: GLenum, s: GLshort) {
    glMultiTexCoord1s(target, s);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) {
    unsafe { glMultiTexCoord1sv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, s: GLint) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glMultiTexCoord1i(target, s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1iARB(target: GLenum, s: GLint) {
    glMultiTexCoord1i(target, s);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) {
    unsafe { glMultiTexCoord1iv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, s: GLfloat) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glMultiTexCoord1f(target, s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1fARB(target: GLenum, s: GLfloat) {
    glMultiTexCoord1f(target, s);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) {
    unsafe { glMultiTexCoord1fv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, s: GLdouble) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    if let Some([s]) = unsafe { read::<_, 1>(v) } {
        glMultiTexCoord1d(target, s);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1dARB(target: GLenum, s: GLdouble) {
    glMultiTexCoord1d(target, s);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) {
    unsafe { glMultiTexCoord1dv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glMultiTexCoord2s(target, s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2sARB(target: GLenum, s: GLshort, t: GLshort) {
    glMultiTexCoord2s(target, s, t);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) {
    unsafe { glMultiTexCoord2sv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glMultiTexCoord2i(target, s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2iARB(target: GLenum, s: GLint, t: GLint) {
    glMultiTexCoord2i(target, s, t);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) {
    unsafe { glMultiTexCoord2iv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s, t, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glMultiTexCoord2f(target, s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2fARB(target: GLenum, s: GLfloat, t: GLfloat) {
    glMultiTexCoord2f(target, s, t);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) {
    unsafe { glMultiTexCoord2fv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    if let Some([s, t]) = unsafe { read::<_, 2>(v) } {
        glMultiTexCoord2d(target, s, t);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2dARB(target: GLenum, s: GLdouble, t: GLdouble) {
    glMultiTexCoord2d(target, s, t);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) {
    unsafe { glMultiTexCoord2dv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glMultiTexCoord3s(target, s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    glMultiTexCoord3s(target, s, t, r);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) {
    unsafe { glMultiTexCoord3sv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glMultiTexCoord3i(target, s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3iARB(target: GLenum, s: GLint, t: GLint, r: GLint) {
    glMultiTexCoord3i(target, s, t, r);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) {
    unsafe { glMultiTexCoord3iv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s, t, r, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glMultiTexCoord3f(target, s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    glMultiTexCoord3f(target, s, t, r);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) {
    unsafe { glMultiTexCoord3fv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    if let Some([s, t, r]) = unsafe { read::<_, 3>(v) } {
        glMultiTexCoord3d(target, s, t, r);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    glMultiTexCoord3d(target, s, t, r);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) {
    unsafe { glMultiTexCoord3dv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glMultiTexCoord4s(target, s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    glMultiTexCoord4s(target, s, t, r, q);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) {
    unsafe { glMultiTexCoord4sv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glMultiTexCoord4i(target, s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4iARB(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    glMultiTexCoord4i(target, s, t, r, q);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) {
    unsafe { glMultiTexCoord4iv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s, t, r, q));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glMultiTexCoord4f(target, s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    glMultiTexCoord4f(target, s, t, r, q);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) {
    unsafe { glMultiTexCoord4fv(target, v) };
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    with_gl(|gl| gl.gl_multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    if let Some([s, t, r, q]) = unsafe { read::<_, 4>(v) } {
        glMultiTexCoord4d(target, s, t, r, q);
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    glMultiTexCoord4d(target, s, t, r, q);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) {
    unsafe { glMultiTexCoord4dv(target, v) };
}
/// Mesa 22.3.6: INVALID_OPERATION between Begin and End; size 1..=4 (INVALID_VALUE); SHORT, INT,
/// FLOAT or DOUBLE (INVALID_ENUM; Mesa also takes HALF_FLOAT); stride >= 0 (INVALID_VALUE).
/// Sets the client-active unit's array.
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        check((1..=4).contains(&size), matches!(type_, gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE), stride)?;
        set_pointer(os.client.arrays.tex_coord_mut(), size, type_, stride, ptr);
        Ok(())
    })
}

/// glClientActiveTexture: GL_TEXTURE0..GL_TEXTURE7, else INVALID_ENUM (Mesa); not in lists.
#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        let unit = texture.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_COORD_UNITS {
            return Err(GlError::InvalidEnum);
        }
        os.client.arrays.client_active_texture = unit;
        Ok(())
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture);
}

/// glActiveTexture: selects the unit GL_CURRENT_TEXTURE_COORDS reports (glimmer's
/// `texture_units`); compiled into display lists.
#[unsafe(no_mangle)]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    with_gl(|gl| gl.gl_active_texture(texture));
}
#[unsafe(no_mangle)]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    glActiveTexture(texture);
}
