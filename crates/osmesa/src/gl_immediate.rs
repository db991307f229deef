//! Immediate-mode vertex attributes (§2.7): glVertex, glNormal, glColor, glIndex, glEdgeFlag
//! and glRect in every type, converted to the float calls of the glimmer [`Context`](glimmer::Context).
//!
//! Pointer forms with a NULL pointer do nothing (Mesa would crash; we don't).

#![allow(non_snake_case)]

use crate::convert::*;
use crate::current::with_gl;
use crate::types::*;

/// Read `N` values from a C array; None for NULL.
#[inline]
pub(crate) unsafe fn read<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the GL contract: a non-NULL `p` points to at least N values.
    Some(std::array::from_fn(|i| unsafe { std::ptr::read_unaligned(p.add(i)) }))
}


#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glVertex2s(x, y);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glVertex2i(x, y);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    with_gl(|gl| gl.gl_vertex4f(x, y, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glVertex2f(x, y);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, 0.0, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    if let Some([x, y]) = unsafe { read::<_, 2>(v) } {
        glVertex2d(x, y);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glVertex3s(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glVertex3i(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_vertex4f(x, y, z, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glVertex3f(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glVertex3d(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glVertex4s(x, y, z, w);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glVertex4i(x, y, z, w);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    with_gl(|gl| gl.gl_vertex4f(x, y, z, w));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glVertex4f(x, y, z, w);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    with_gl(|gl| gl.gl_vertex4f(x as f32, y as f32, z as f32, w as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    if let Some([x, y, z, w]) = unsafe { read::<_, 4>(v) } {
        glVertex4d(x, y, z, w);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    with_gl(|gl| gl.gl_normal3f(byte_to_float(nx), byte_to_float(ny), byte_to_float(nz)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glNormal3b(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    with_gl(|gl| gl.gl_normal3f(short_to_float(nx), short_to_float(ny), short_to_float(nz)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glNormal3s(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    with_gl(|gl| gl.gl_normal3f(int_to_float(nx), int_to_float(ny), int_to_float(nz)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glNormal3i(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    with_gl(|gl| gl.gl_normal3f(nx, ny, nz));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glNormal3f(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    with_gl(|gl| gl.gl_normal3f(nx as f32, ny as f32, nz as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    if let Some([x, y, z]) = unsafe { read::<_, 3>(v) } {
        glNormal3d(x, y, z);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    with_gl(|gl| gl.gl_color4f(byte_to_float(red), byte_to_float(green), byte_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3b(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    with_gl(|gl| gl.gl_color4f(short_to_float(red), short_to_float(green), short_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3s(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) {
    with_gl(|gl| gl.gl_color4f(int_to_float(red), int_to_float(green), int_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3i(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    with_gl(|gl| gl.gl_color4f(red, green, blue, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3f(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    with_gl(|gl| gl.gl_color4f(red as f32, green as f32, blue as f32, 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3d(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    with_gl(|gl| gl.gl_color4f(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3ub(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    with_gl(|gl| gl.gl_color4f(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3us(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    with_gl(|gl| gl.gl_color4f(uint_to_float(red), uint_to_float(green), uint_to_float(blue), 1.0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    if let Some([red, green, blue]) = unsafe { read::<_, 3>(v) } {
        glColor3ui(red, green, blue);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) {
    with_gl(|gl| gl.gl_color4f(byte_to_float(red), byte_to_float(green), byte_to_float(blue), byte_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4b(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) {
    with_gl(|gl| gl.gl_color4f(short_to_float(red), short_to_float(green), short_to_float(blue), short_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4s(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) {
    with_gl(|gl| gl.gl_color4f(int_to_float(red), int_to_float(green), int_to_float(blue), int_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4i(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    with_gl(|gl| gl.gl_color4f(red, green, blue, alpha));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4f(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) {
    with_gl(|gl| gl.gl_color4f(red as f32, green as f32, blue as f32, alpha as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4d(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) {
    with_gl(|gl| gl.gl_color4f(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), ubyte_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4ub(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) {
    with_gl(|gl| gl.gl_color4f(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), ushort_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4us(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) {
    with_gl(|gl| gl.gl_color4f(uint_to_float(red), uint_to_float(green), uint_to_float(blue), uint_to_float(alpha)));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    if let Some([red, green, blue, alpha]) = unsafe { read::<_, 4>(v) } {
        glColor4ui(red, green, blue, alpha);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexs(c: GLshort) {
    with_gl(|gl| gl.gl_indexf(c as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexsv(c: *const GLshort) {
    if let Some([c]) = unsafe { read::<_, 1>(c) } {
        glIndexs(c);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexi(c: GLint) {
    with_gl(|gl| gl.gl_indexf(c as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexiv(c: *const GLint) {
    if let Some([c]) = unsafe { read::<_, 1>(c) } {
        glIndexi(c);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexf(c: GLfloat) {
    with_gl(|gl| gl.gl_indexf(c));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexfv(c: *const GLfloat) {
    if let Some([c]) = unsafe { read::<_, 1>(c) } {
        glIndexf(c);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexd(c: GLdouble) {
    with_gl(|gl| gl.gl_indexf(c as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexdv(c: *const GLdouble) {
    if let Some([c]) = unsafe { read::<_, 1>(c) } {
        glIndexd(c);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexub(c: GLubyte) {
    with_gl(|gl| gl.gl_indexf(c as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexubv(c: *const GLubyte) {
    if let Some([c]) = unsafe { read::<_, 1>(c) } {
        glIndexub(c);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    with_gl(|gl| gl.gl_edge_flag(flag != 0));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if let Some([f]) = unsafe { read::<_, 1>(flag) } {
        glEdgeFlag(f);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    with_gl(|gl| gl.gl_rectf(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    if let (Some([x1, y1]), Some([x2, y2])) = unsafe { (read::<_, 2>(v1), read::<_, 2>(v2)) } {
        glRects(x1, y1, x2, y2);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    with_gl(|gl| gl.gl_rectf(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    if let (Some([x1, y1]), Some([x2, y2])) = unsafe { (read::<_, 2>(v1), read::<_, 2>(v2)) } {
        glRecti(x1, y1, x2, y2);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    with_gl(|gl| gl.gl_rectf(x1, y1, x2, y2));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    if let (Some([x1, y1]), Some([x2, y2])) = unsafe { (read::<_, 2>(v1), read::<_, 2>(v2)) } {
        glRectf(x1, y1, x2, y2);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    with_gl(|gl| gl.gl_rectf(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    if let (Some([x1, y1]), Some([x2, y2])) = unsafe { (read::<_, 2>(v1), read::<_, 2>(v2)) } {
        glRectd(x1, y1, x2, y2);
    }
}
