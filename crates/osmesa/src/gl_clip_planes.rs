//! glClipPlane / glGetClipPlane (§2.12): user clip planes.

#![allow(non_snake_case)]

use crate::current::with_gl;
use crate::gl_immediate::read;
use crate::types::*;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    if let Some(eq) = unsafe { read::<_, 4>(equation) } {
        with_gl(|gl| gl.gl_clip_plane(plane, &eq));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    let Some(eq) = with_gl(|gl| gl.gl_get_clip_plane(plane)) else { return };
    if equation.is_null() {
        return;
    }
    for (i, v) in eq.iter().enumerate() {
        // SAFETY: GL contract: a non-NULL `equation` has room for four doubles.
        unsafe { std::ptr::write_unaligned(equation.add(i), *v) };
    }
}
