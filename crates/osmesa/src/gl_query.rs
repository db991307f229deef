//! State queries (§6.1): glGet*, glIsEnabled, glGetError, glGetString, glGetLight, glGetMaterial.

#![allow(non_snake_case)]

use std::ptr;

use glimmer::{gl, GlError, StateValue};

use crate::current::{with_current, with_gl};
use crate::os_context::OsContext;
use crate::types::*;

/// The value of `pname`: client state first (ours), then the Context's. Records
/// INVALID_OPERATION between Begin and End and INVALID_ENUM for an unknown pname.
fn query(os: &mut OsContext, pname: GLenum) -> Option<StateValue> {
    let gl = os.gl.as_mut()?;
    if let Some(v) = os.client.get(pname) {
        if gl.gl_inside_begin_end() {
            gl.gl_record_error(GlError::InvalidOperation);
            return None;
        }
        return Some(v);
    }
    // An OSMESA_RGB / BGR buffer has no alpha channel (Mesa llvmpipe reports 0 alpha bits).
    if pname == gl::ALPHA_BITS && !os.format.has_alpha() {
        return gl.get(pname).map(|_| StateValue::Integers(vec![0]));
    }
    gl.get(pname)
}

/// Write `values` to the caller's array (which GL requires to be large enough for `pname`).
unsafe fn write_out<T: Copy>(dst: *mut T, values: &[T]) {
    if dst.is_null() {
        return;
    }
    for (i, &v) in values.iter().enumerate() {
        // SAFETY: GL contract: `dst` has room for every value of the pname.
        unsafe { ptr::write_unaligned(dst.add(i), v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    if let Some(v) = with_current(|os| query(os, pname)) {
        let b: Vec<GLboolean> = v.as_booleans().into_iter().map(|b| b as GLboolean).collect();
        unsafe { write_out(params, &b) };
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(|os| query(os, pname)) {
        unsafe { write_out(params, &v.as_integers()) };
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current(|os| query(os, pname)) {
        unsafe { write_out(params, &v.as_floats()) };
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = with_current(|os| query(os, pname)) {
        unsafe { write_out(params, &v.as_doubles()) };
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_current(|os| {
        let Some(gl) = os.gl.as_mut() else { return GL_FALSE };
        if let Some(a) = os.client.arrays.by_cap(cap) {
            if gl.gl_inside_begin_end() {
                gl.gl_record_error(GlError::InvalidOperation);
                return GL_FALSE;
            }
            return a.enabled as GLboolean;
        }
        gl.gl_is_enabled(cap) as GLboolean
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_gl(|gl| gl.gl_get_error())
}

static VENDOR: &[u8] = b"glimmer\0";
static RENDERER: &[u8] = b"glimmer (CPU)\0";
static VERSION: &[u8] = concat!("1.3 glimmer ", env!("CARGO_PKG_VERSION"), "\0").as_bytes();
/// The extensions whose whole functionality glimmer implements (their entry points are
/// exported under both names; `tests/api.rs` checks each of them resolves).
static EXTENSIONS: &[u8] = b"GL_ARB_window_pos GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate \
GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_draw_range_elements GL_EXT_multi_draw_arrays \
GL_EXT_rescale_normal GL_EXT_secondary_color GL_EXT_separate_specular_color\0";

/// Static NUL-terminated strings; NULL (and INVALID_ENUM) for another name, or between
/// Begin and End (INVALID_OPERATION), as in Mesa.
#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    let s = with_gl(|gl| {
        if gl.gl_inside_begin_end() {
            gl.gl_record_error(GlError::InvalidOperation);
            return None;
        }
        let s = match name {
            gl::VENDOR => VENDOR,
            gl::RENDERER => RENDERER,
            gl::VERSION => VERSION,
            gl::EXTENSIONS => EXTENSIONS,
            _ => {
                gl.gl_record_error(GlError::InvalidEnum);
                return None;
            }
        };
        Some(s)
    });
    s.map_or(ptr::null(), <[u8]>::as_ptr)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    let mut out = [0f32; 4];
    let n = with_gl(|gl| gl.gl_get_lightfv(light, pname, &mut out));
    unsafe { write_out(params, &out[..n.min(4)]) };
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    let mut out = [0i32; 4];
    let n = with_gl(|gl| gl.gl_get_lightiv(light, pname, &mut out));
    unsafe { write_out(params, &out[..n.min(4)]) };
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    let mut out = [0f32; 4];
    let n = with_gl(|gl| gl.gl_get_materialfv(face, pname, &mut out));
    unsafe { write_out(params, &out[..n.min(4)]) };
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    let mut out = [0i32; 4];
    let n = with_gl(|gl| gl.gl_get_materialiv(face, pname, &mut out));
    unsafe { write_out(params, &out[..n.min(4)]) };
}
