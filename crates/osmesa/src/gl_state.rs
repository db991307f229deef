//! Server-state calls: lighting and materials, rasterization modes, enables, matrices,
//! viewport, clears, per-fragment state, attribute stack, glFlush / glFinish.

#![allow(non_snake_case)]

use glimmer::state::{light_model_param_count, light_param_count, material_param_count};

use crate::current::{with_current, with_gl};
use crate::gl_immediate::read;
use crate::types::*;

/// Read the `count` values a parameter takes (0 for an unknown pname, which the Context then
/// rejects with INVALID_ENUM).
unsafe fn read_params<T: Copy + Default>(p: *const T, count: Option<usize>) -> Option<([T; 4], usize)> {
    let n = count.unwrap_or(0).min(4);
    if p.is_null() {
        return None;
    }
    let mut v = [T::default(); 4];
    for (i, out) in v[..n].iter_mut().enumerate() {
        // SAFETY: GL contract: `p` holds the values `pname` takes.
        *out = unsafe { std::ptr::read_unaligned(p.add(i)) };
    }
    Some((v, n))
}

// --- Materials and lights (§2.14). The scalar forms pad to four values and take the vector
// path, as Mesa 22.3.6 does (so a vector pname gets (v, 0, 0, 0) with no error). ---

#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|gl| gl.gl_materialfv(face, pname, &[param, 0.0, 0.0, 0.0][..material_param_count(pname).unwrap_or(1)]));
}
/// Mesa converts the integer directly to float here, even for colours.
#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    glMaterialf(face, pname, param as f32);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some((v, n)) = unsafe { read_params(params, material_param_count(pname)) } {
        with_gl(|gl| gl.gl_materialfv(face, pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    if let Some((v, n)) = unsafe { read_params(params, material_param_count(pname)) } {
        with_gl(|gl| gl.gl_materialiv(face, pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|gl| gl.gl_lightfv(light, pname, &[param, 0.0, 0.0, 0.0][..light_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    with_gl(|gl| gl.gl_lightiv(light, pname, &[param, 0, 0, 0][..light_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some((v, n)) = unsafe { read_params(params, light_param_count(pname)) } {
        with_gl(|gl| gl.gl_lightfv(light, pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    if let Some((v, n)) = unsafe { read_params(params, light_param_count(pname)) } {
        with_gl(|gl| gl.gl_lightiv(light, pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    with_gl(|gl| gl.gl_light_modelfv(pname, &[param, 0.0, 0.0, 0.0][..light_model_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    with_gl(|gl| gl.gl_light_modeliv(pname, &[param, 0, 0, 0][..light_model_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    if let Some((v, n)) = unsafe { read_params(params, light_model_param_count(pname)) } {
        with_gl(|gl| gl.gl_light_modelfv(pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    if let Some((v, n)) = unsafe { read_params(params, light_model_param_count(pname)) } {
        with_gl(|gl| gl.gl_light_modeliv(pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    with_gl(|gl| gl.gl_color_material(face, mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_gl(|gl| gl.gl_shade_model(mode));
}

// --- Polygons and rasterization ---

#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_gl(|gl| gl.gl_front_face(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_gl(|gl| gl.gl_cull_face(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    with_gl(|gl| gl.gl_polygon_mode(face, mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_gl(|gl| gl.gl_point_size(size));
}
#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    with_gl(|gl| gl.gl_line_stipple(factor, pattern));
}
#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_gl(|gl| gl.gl_line_width(width));
}
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    with_gl(|gl| gl.gl_polygon_offset(factor, units));
}
#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_gl(|gl| gl.gl_hint(target, mode));
}

// --- Enables. Mesa's compatibility profile also accepts the client arrays here
// (glEnable(GL_VERTEX_ARRAY) = glEnableClientState), so we do too. ---

#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    with_current(|os| {
        let inside = os.gl.as_ref().is_some_and(|gl| gl.gl_inside_begin_end());
        match os.client.arrays.by_cap(cap) {
            Some(a) if !inside => a.enabled = true,
            _ => {
                if let Some(gl) = os.gl.as_mut() {
                    gl.gl_enable(cap)
                }
            }
        }
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    with_current(|os| {
        let inside = os.gl.as_ref().is_some_and(|gl| gl.gl_inside_begin_end());
        match os.client.arrays.by_cap(cap) {
            Some(a) if !inside => a.enabled = false,
            _ => {
                if let Some(gl) = os.gl.as_mut() {
                    gl.gl_disable(cap)
                }
            }
        }
    })
}

// --- Matrices (§2.11) ---

fn to_f32(m: [f64; 16]) -> [f32; 16] {
    m.map(|x| x as f32)
}

#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    with_gl(|gl| gl.gl_matrix_mode(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    with_gl(|gl| gl.gl_load_identity());
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_load_matrixf(&m));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_load_matrixf(&to_f32(m)));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_mult_matrixf(&m));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_mult_matrixf(&to_f32(m)));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_load_transpose_matrixf(&m));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_load_transpose_matrixf(&to_f32(m)));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_mult_transpose_matrixf(&m));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<_, 16>(m) } {
        with_gl(|gl| gl.gl_mult_transpose_matrixf(&to_f32(m)));
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    with_gl(|gl| gl.gl_push_matrix());
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    with_gl(|gl| gl.gl_pop_matrix());
}
#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_translatef(x, y, z));
}
#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32);
}
#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_rotatef(angle, x, y, z));
}
#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    glRotatef(angle as f32, x as f32, y as f32, z as f32);
}
#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|gl| gl.gl_scalef(x, y, z));
}
#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32);
}
#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    with_gl(|gl| gl.gl_frustum(left, right, bottom, top, zNear, zFar));
}
#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    with_gl(|gl| gl.gl_ortho(left, right, bottom, top, zNear, zFar));
}
#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_gl(|gl| gl.gl_viewport(x, y, width, height));
}
#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_gl(|gl| gl.gl_scissor(x, y, width, height));
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    with_gl(|gl| gl.gl_depth_range(near_val, far_val));
}

// --- Buffers and per-fragment state (§4) ---

#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_gl(|gl| gl.gl_clear(mask));
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_gl(|gl| gl.gl_clear_color(red, green, blue, alpha));
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    with_gl(|gl| gl.gl_clear_depth(depth));
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearIndex(c: GLfloat) {
    with_gl(|gl| gl.gl_clear_index(c));
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_gl(|gl| gl.gl_depth_func(func));
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_gl(|gl| gl.gl_depth_mask(flag != 0));
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    with_gl(|gl| gl.gl_blend_func(sfactor, dfactor));
}
/// glAlphaFunc (§4.1.4).
#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    with_gl(|gl| gl.gl_alpha_func(func, reference));
}

// --- Fog (§3.10). glFogf / glFogi pass their value then zeros, as Mesa does. ---

#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    with_gl(|gl| gl.gl_fogfv(pname, &[param, 0.0, 0.0, 0.0][..glimmer::fog_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    with_gl(|gl| gl.gl_fogiv(pname, &[param, 0, 0, 0][..glimmer::fog_param_count(pname).unwrap_or(1)]));
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    if let Some((v, n)) = unsafe { read_params(params, glimmer::fog_param_count(pname)) } {
        with_gl(|gl| gl.gl_fogfv(pname, &v[..n]));
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    if let Some((v, n)) = unsafe { read_params(params, glimmer::fog_param_count(pname)) } {
        with_gl(|gl| gl.gl_fogiv(pname, &v[..n]));
    }
}

/// glBlendFuncSeparate (GL 1.4) and its EXT_blend_func_separate name.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    with_gl(|gl| gl.gl_blend_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha));
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparateEXT(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha);
}
/// glBlendEquation (GL 1.2 imaging subset, core in 1.4) and its EXT_blend_minmax name.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_gl(|gl| gl.gl_blend_equation(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode);
}
/// glBlendEquationSeparate (GL 2.0) and its EXT_blend_equation_separate name.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) {
    with_gl(|gl| gl.gl_blend_equation_separate(mode_rgb, mode_alpha));
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparateEXT(mode_rgb: GLenum, mode_alpha: GLenum) {
    glBlendEquationSeparate(mode_rgb, mode_alpha);
}
/// glBlendColor (GL 1.2 imaging subset, core in 1.4) and its EXT_blend_color name.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_gl(|gl| gl.gl_blend_color(red, green, blue, alpha));
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendColorEXT(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    glBlendColor(red, green, blue, alpha);
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    with_gl(|gl| gl.gl_color_mask(red != 0, green != 0, blue != 0, alpha != 0));
}
/// glDrawBuffer / glReadBuffer: the names Mesa's single-buffered OSMesa framebuffer accepts
/// (glimmer's `color_buffers`); compiled into display lists.
#[unsafe(no_mangle)]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    with_gl(|gl| gl.gl_draw_buffer(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    with_gl(|gl| gl.gl_read_buffer(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    with_gl(|gl| gl.gl_push_attrib(mask));
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    with_gl(|gl| gl.gl_pop_attrib());
}

// --- Begin / End ---

#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    with_gl(|gl| gl.gl_begin(mode));
}
#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    with_gl(|gl| gl.gl_end());
}

/// glFinish and glFlush: complete the drawing and copy the image into the application's
/// buffer. Mesa llvmpipe copies at both (and only then, or when the context stops being
/// current): before either call the buffer still holds its old contents.
fn finish_and_copy() {
    with_current(|os| {
        let Some(gl) = os.gl.as_mut() else { return };
        if gl.gl_inside_begin_end() {
            // GL_INVALID_OPERATION, and no copy.
            gl.gl_finish();
        } else {
            os.finish_to_user();
        }
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    finish_and_copy();
}
#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    finish_and_copy();
}
