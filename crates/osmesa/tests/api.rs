//! The C API called directly from Rust: contexts, buffers, conversions, errors, threads.
//! Each test runs on its own thread, so each has its own current context.

#![allow(clippy::excessive_precision)] // expected values are Mesa's printed floats

use std::ffi::{c_void, CStr};
use std::ptr;

use glimmer::gl;
use OSMesa::gl_arrays::*;
use OSMesa::gl_immediate::*;
use OSMesa::gl_lists::*;
use OSMesa::gl_pixels::*;
use OSMesa::gl_query::*;
use OSMesa::gl_state::*;
use OSMesa::osmesa_api::*;
use OSMesa::types::*;

/// A context of `format` made current on a `w`×`h` buffer of `bpp` bytes per pixel, filled with `fill`.
fn make(format: GLenum, depth: i32, w: i32, h: i32, bpp: usize, fill: u8) -> (OSMesaContext, Vec<u8>) {
    let ctx = OSMesaCreateContextExt(format, depth, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![fill; w as usize * h as usize * bpp];
    let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as *mut c_void, gl::UNSIGNED_BYTE, w, h) };
    assert_eq!(ok, GL_TRUE);
    (ctx, buf)
}

fn destroy(ctx: OSMesaContext) {
    unsafe { OSMesaDestroyContext(ctx) };
}

fn get_floats(pname: GLenum) -> [f32; 4] {
    let mut v = [-9.0f32; 4];
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

fn get_ints(pname: GLenum) -> [i32; 4] {
    let mut v = [-9i32; 4];
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}

/// An orthographic projection where object (x, y) = window pixel centre (x + 0.5, y + 0.5) maps 1:1.
fn pixel_ortho(w: i32, h: i32) {
    glMatrixMode(gl::PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(gl::MODELVIEW);
    glLoadIdentity();
}

#[test]
fn without_a_context_calls_do_nothing_and_return_zero() {
    assert!(OSMesaGetCurrentContext().is_null());
    assert_eq!(glGetError(), 0);
    assert!(glGetString(gl::VENDOR).is_null());
    assert_eq!(glIsEnabled(gl::LIGHTING), GL_FALSE);
    assert_eq!(glGenLists(1), 0);
    glClear(gl::COLOR_BUFFER_BIT);
    glBegin(gl::TRIANGLES);
    glVertex3f(0.0, 0.0, 0.0);
    glEnd();
    glFinish();
    assert_eq!(get_ints(gl::VIEWPORT), [-9; 4], "nothing written");
    let mut v = -5;
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, &mut v) };
    assert_eq!(v, 0);
}

#[test]
fn make_current_sets_viewport_and_osmesa_queries() {
    let (ctx, _buf) = make(OSMESA_RGBA, 24, 5, 3, 4, 0);
    assert_eq!(OSMesaGetCurrentContext(), ctx);
    assert_eq!(get_ints(gl::VIEWPORT), [0, 0, 5, 3]);
    let q = |p| {
        let mut v = -1;
        unsafe { OSMesaGetIntegerv(p, &mut v) };
        v
    };
    assert_eq!((q(OSMESA_WIDTH), q(OSMESA_HEIGHT)), (5, 3));
    assert_eq!(q(OSMESA_FORMAT), OSMESA_RGBA as i32);
    assert_eq!(q(OSMESA_TYPE), gl::UNSIGNED_BYTE as i32);
    assert_eq!((q(OSMESA_ROW_LENGTH), q(OSMESA_Y_UP)), (0, 1));
    assert_eq!((q(OSMESA_MAX_WIDTH), q(OSMESA_MAX_HEIGHT)), (16384, 16384));
    assert_eq!(get_ints(gl::DEPTH_BITS)[0], 24);
    let s = unsafe { CStr::from_ptr(glGetString(gl::RENDERER) as *const _) };
    assert_eq!(s.to_str().unwrap(), "glimmer (CPU)");
    assert!(glGetString(0x1234).is_null());
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    destroy(ctx);
    assert!(OSMesaGetCurrentContext().is_null(), "destroying the current context unbinds it (as in Mesa)");
}

#[test]
fn resize_keeps_the_viewport_like_mesa() {
    let (ctx, _a) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    let mut big = vec![0u8; 4 * 4 * 4];
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, big.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 4, 4) }, GL_TRUE);
    // Mesa 22.3.6: the viewport is set only the first time a context is made current.
    assert_eq!(get_ints(gl::VIEWPORT), [0, 0, 2, 2]);
    let mut w = 0;
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, &mut w) };
    assert_eq!(w, 4);
    destroy(ctx);
}

#[test]
fn bad_make_current_arguments_fail() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, ptr::null_mut());
    let mut buf = vec![0u8; 64];
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, ptr::null_mut(), gl::UNSIGNED_BYTE, 2, 2), GL_FALSE);
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 0, 2), GL_FALSE);
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as _, gl::FLOAT, 2, 2), GL_FALSE);
        assert_eq!(OSMesaMakeCurrent(ptr::null_mut(), buf.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 2, 2), GL_FALSE);
        assert_eq!(OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0), GL_TRUE, "release");
    }
    assert!(OSMesaGetCurrentContext().is_null());
    assert!(OSMesaCreateContextExt(0x1234, 16, 0, 0, ptr::null_mut()).is_null(), "unknown format");
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, ptr::null_mut()).is_null(), "negative depth");
    let core = [OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(core.as_ptr(), ptr::null_mut()) }.is_null());
    let v21 = [OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(v21.as_ptr(), ptr::null_mut()) }.is_null());
    let ok = [OSMESA_FORMAT_ATTRIB, OSMESA_BGRA as i32, OSMESA_DEPTH_BITS, 16, OSMESA_CONTEXT_MAJOR_VERSION, 1, 0];
    let c2 = unsafe { OSMesaCreateContextAttribs(ok.as_ptr(), ptr::null_mut()) };
    assert!(!c2.is_null());
    destroy(c2);
    destroy(ctx);
}

#[test]
fn clear_reaches_the_buffer_only_at_flush_or_finish() {
    let (ctx, buf) = make(OSMESA_RGBA, 24, 2, 2, 4, 0xaa);
    // 0.2·255 = 51 = 0x33, 0.4 → 0x66, 0.6 → 0x99, 0.8 → 0xcc.
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(gl::COLOR_BUFFER_BIT);
    assert!(buf.iter().all(|&b| b == 0xaa), "Mesa: no copy before glFlush/glFinish");
    glFlush();
    assert_eq!(buf, [0x33, 0x66, 0x99, 0xcc].repeat(4));
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(buf, [0, 255, 0, 255].repeat(4));
    destroy(ctx);
}

/// The bottom-left pixel gets colour (1, 0, 0, 0.5) = (ff, 00, 00, 80) on a (0.2, 0.4, 0.6, 0.8) clear;
/// expected bytes are Mesa 22.3.6's for the same calls (3×2 buffer, OSMESA_ROW_LENGTH 5, prefilled 0xee).
fn point_scene(format: GLenum, bpp: usize, y_up: bool) -> Vec<u8> {
    let ctx = OSMesaCreateContextExt(format, 16, 0, 0, ptr::null_mut());
    let mut buf = vec![0xeeu8; 5 * 2 * bpp + 8];
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 3, 2) }, GL_TRUE);
    OSMesaPixelStore(OSMESA_Y_UP, y_up as i32);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 5);
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(gl::COLOR_BUFFER_BIT);
    pixel_ortho(3, 2);
    glBegin(gl::POINTS);
    glColor4f(1.0, 0.0, 0.0, 0.5);
    glVertex2f(0.5, 0.5);
    glEnd();
    glFinish();
    destroy(ctx);
    buf
}

fn hex(s: &str) -> Vec<u8> {
    s.split_whitespace().map(|b| u8::from_str_radix(b, 16).unwrap()).collect()
}

#[test]
fn formats_y_up_and_row_length_match_mesa_bytes() {
    let e = "ee ee ee ee ee ee ee ee";
    assert_eq!(
        point_scene(OSMESA_RGBA, 4, false),
        hex(&format!("33 66 99 cc 33 66 99 cc 33 66 99 cc {e} ff 00 00 80 33 66 99 cc 33 66 99 cc {e} {e}"))
    );
    assert_eq!(
        point_scene(OSMESA_RGBA, 4, true),
        hex(&format!("ff 00 00 80 33 66 99 cc 33 66 99 cc {e} 33 66 99 cc 33 66 99 cc 33 66 99 cc {e} {e}"))
    );
    assert_eq!(
        point_scene(OSMESA_BGRA, 4, true),
        hex(&format!("00 00 ff 80 99 66 33 cc 99 66 33 cc {e} 99 66 33 cc 99 66 33 cc 99 66 33 cc {e} {e}"))
    );
    assert_eq!(
        point_scene(OSMESA_ARGB, 4, false),
        hex(&format!("cc 33 66 99 cc 33 66 99 cc 33 66 99 {e} 80 ff 00 00 cc 33 66 99 cc 33 66 99 {e} {e}"))
    );
    assert_eq!(
        point_scene(OSMESA_RGB, 3, true),
        hex("ff 00 00 33 66 99 33 66 99 ee ee ee ee ee ee 33 66 99 33 66 99 33 66 99 ee ee ee ee ee ee ee ee ee ee ee ee ee ee")
    );
}

#[test]
fn rgb_context_has_no_alpha() {
    let (ctx, _buf) = make(OSMESA_RGB, 16, 2, 2, 3, 0);
    assert_eq!(get_ints(gl::ALPHA_BITS)[0], 0, "Mesa llvmpipe reports 0 for OSMESA_RGB");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(gl::COLOR_BUFFER_BIT);
    let mut px = [7u8; 4];
    unsafe { glReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    assert_eq!(px, [0, 0, 0, 255], "no alpha channel: alpha reads as 1");
    destroy(ctx);
}

#[test]
fn integer_colours_and_normals_convert_like_mesa() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    glColor4ub(255, 128, 0, 255);
    assert_eq!(get_floats(gl::CURRENT_COLOR), [1.0, 128.0 / 255.0, 0.0, 1.0]);
    // Table 2.9 as Mesa's BYTE_TO_FLOAT: (2c + 1)/255 — byte 1 → 3/255, 0 → 1/255, −128 → −1.
    glColor3b(1, 0, -128);
    // Mesa printed 0.011764707 0.00392156886 -1 1 (f32 arithmetic of (2c + 1)·(1/255)).
    assert_eq!(get_floats(gl::CURRENT_COLOR), [0.011764707, 0.003921569, -1.0, 1.0]);
    glColor4us(65535, 0, 65535, 0);
    assert_eq!(get_floats(gl::CURRENT_COLOR), [1.0, 0.0, 1.0, 0.0]);
    glColor4d(2.0, -1.0, 0.5, 1.0);
    assert_eq!(get_floats(gl::CURRENT_COLOR), [2.0, -1.0, 0.5, 1.0], "current colour is not clamped");
    glNormal3b(1, 0, -128);
    assert_eq!(&get_floats(gl::CURRENT_NORMAL)[..3], &[0.011764707, 0.003921569, -1.0]);
    glNormal3s(32767, 0, -32768);
    // Mesa printed 1.52590219e-05 for short 0: (2·0 + 1)/65535.
    assert_eq!(&get_floats(gl::CURRENT_NORMAL)[..3], &[1.0, 1.52590219e-05, -1.0]);
    let v = [0.5f64, 0.25, -2.0];
    unsafe { glNormal3dv(v.as_ptr()) };
    assert_eq!(&get_floats(gl::CURRENT_NORMAL)[..3], &[0.5, 0.25, -2.0]);
    destroy(ctx);
}

#[test]
fn null_pointers_do_not_crash() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    unsafe {
        glVertex3fv(ptr::null());
        glColor4ubv(ptr::null());
        glLightfv(gl::LIGHT0, gl::AMBIENT, ptr::null());
        glMaterialfv(gl::FRONT, gl::DIFFUSE, ptr::null());
        glLoadMatrixf(ptr::null());
        glGetFloatv(gl::CURRENT_COLOR, ptr::null_mut());
        glGetLightfv(gl::LIGHT0, gl::AMBIENT, ptr::null_mut());
        glReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, ptr::null_mut());
        glDrawElements(gl::TRIANGLES, 3, gl::UNSIGNED_INT, ptr::null());
        glCallLists(2, gl::UNSIGNED_BYTE, ptr::null());
        OSMesaGetIntegerv(OSMESA_WIDTH, ptr::null_mut());
        assert_eq!(OSMesaGetDepthBuffer(ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), ptr::null_mut()), GL_FALSE);
        assert!(OSMesaGetProcAddress(ptr::null()).is_none());
    }
    glEnableClientState(gl::VERTEX_ARRAY);
    glDrawArrays(gl::TRIANGLES, 0, 3); // vertex pointer still NULL: nothing drawn
    assert_eq!(glGetError(), 0);
    destroy(ctx);
}

#[test]
fn errors_are_recorded() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    glDrawArrays(gl::TRIANGLES, 0, -1);
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glDrawArrays(0x20, 0, 3);
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    glDrawArrays(gl::POINTS, -1, 1);
    assert_eq!(glGetError(), 0, "Mesa 22.3.6: no error for a negative first");
    glBegin(gl::POINTS);
    glDrawArrays(gl::POINTS, 0, 1);
    glEnd();
    assert_eq!(glGetError(), gl::INVALID_OPERATION, "even with the vertex array disabled (Mesa)");
    unsafe { glDrawElements(gl::TRIANGLES, 3, gl::FLOAT, [0u32; 3].as_ptr() as _) };
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    glVertexPointer(5, gl::FLOAT, 0, ptr::null());
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glColorPointer(4, gl::FLOAT, -4, ptr::null());
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glNormalPointer(gl::UNSIGNED_BYTE, 0, ptr::null());
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    // glReadPixels errors as Mesa 22.3.6 reports them.
    let mut px = [0u8; 4];
    let mut read = |format, ty, w| {
        unsafe { glReadPixels(0, 0, w, 1, format, ty, px.as_mut_ptr() as _) };
        glGetError()
    };
    assert_eq!(read(0x1234, gl::UNSIGNED_BYTE, 1), gl::INVALID_OPERATION, "bad format");
    assert_eq!(read(gl::RGBA, 0x1234, 1), gl::INVALID_ENUM, "bad type");
    assert_eq!(read(gl::RGBA, gl::DOUBLE, 1), gl::INVALID_ENUM);
    assert_eq!(read(0x1234, 0x1234, 1), gl::INVALID_OPERATION);
    assert_eq!(read(0x1234, gl::UNSIGNED_BYTE, -1), gl::INVALID_VALUE, "size is checked first");
    assert_eq!(read(gl::COLOR_INDEX, gl::UNSIGNED_BYTE, 1), gl::INVALID_OPERATION);
    assert_eq!(read(gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, 1), gl::INVALID_OPERATION);
    assert_eq!(read(gl::DEPTH_COMPONENT, gl::FLOAT, 1), 0);
    glPixelStorei(gl::PACK_ALIGNMENT, 3);
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glBegin(gl::TRIANGLES);
    let mut v = [0i32; 4];
    unsafe { glGetIntegerv(gl::VERTEX_ARRAY_SIZE, v.as_mut_ptr()) };
    glEnd();
    assert_eq!(glGetError(), gl::INVALID_OPERATION, "client glGet between Begin and End");
    glPopClientAttrib();
    assert_eq!(glGetError(), gl::STACK_UNDERFLOW);
    destroy(ctx);
}

#[test]
fn client_state_queries_and_push_pop() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    assert_eq!(get_ints(gl::VERTEX_ARRAY_SIZE)[0], 4);
    assert_eq!(get_ints(gl::PACK_ALIGNMENT)[0], 4);
    let data = [0i16; 8];
    glVertexPointer(2, gl::SHORT, 6, data.as_ptr() as _);
    glEnable(gl::VERTEX_ARRAY); // Mesa's compatibility profile accepts this as glEnableClientState
    assert_eq!(glIsEnabled(gl::VERTEX_ARRAY), GL_TRUE);
    glPushClientAttrib(gl::CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(gl::VERTEX_ARRAY);
    glVertexPointer(3, gl::FLOAT, 0, ptr::null());
    glPixelStorei(gl::PACK_ALIGNMENT, 1);
    assert_eq!(get_ints(gl::CLIENT_ATTRIB_STACK_DEPTH)[0], 1);
    glPopClientAttrib();
    assert_eq!(glIsEnabled(gl::VERTEX_ARRAY), GL_TRUE);
    assert_eq!([get_ints(gl::VERTEX_ARRAY_SIZE)[0], get_ints(gl::VERTEX_ARRAY_STRIDE)[0]], [2, 6]);
    assert_eq!(get_ints(gl::VERTEX_ARRAY_TYPE)[0], gl::SHORT as i32);
    assert_eq!(get_ints(gl::PACK_ALIGNMENT)[0], 1, "pixel store was not pushed");
    let mut p: *mut c_void = ptr::null_mut();
    unsafe { glGetPointerv(gl::VERTEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as *const i16, data.as_ptr());
    assert_eq!(glGetError(), 0);
    destroy(ctx);
}

#[test]
fn read_pixels_honours_pack_state() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 3, 2, 4, 0);
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(gl::COLOR_BUFFER_BIT);
    pixel_ortho(3, 2);
    glBegin(gl::POINTS);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(2.5, 1.5); // top-right pixel (2, 1)
    glEnd();
    // RGB bytes, alignment 4: each 3-pixel row is 9 bytes padded to 12.
    let mut out = [0u8; 24];
    unsafe { glReadPixels(0, 0, 3, 2, gl::RGB, gl::UNSIGNED_BYTE, out.as_mut_ptr() as _) };
    assert_eq!(&out[..9], &[0x33, 0x66, 0x99].repeat(3)[..]);
    assert_eq!(&out[9..12], &[0, 0, 0], "padding untouched");
    assert_eq!(&out[12..24], &[0x33, 0x66, 0x99, 0x33, 0x66, 0x99, 255, 0, 0, 0, 0, 0]);
    // BGRA floats of pixel (2, 1) with PACK_SKIP_PIXELS 1 and ROW_LENGTH 2.
    glPixelStorei(gl::PACK_SKIP_PIXELS, 1);
    let mut f = [9.0f32; 8];
    unsafe { glReadPixels(2, 1, 1, 1, gl::BGRA, gl::FLOAT, f.as_mut_ptr() as _) };
    assert_eq!(f, [9.0, 9.0, 9.0, 9.0, 0.0, 0.0, 1.0, 1.0]);
    // Outside the framebuffer nothing is written.
    glPixelStorei(gl::PACK_SKIP_PIXELS, 0);
    let mut g = [7u8; 8];
    unsafe { glReadPixels(-1, 0, 2, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, g.as_mut_ptr() as _) };
    // L = R + G + B = (51 + 102 + 153)/255 > 1 → clamped to 255.
    assert_eq!(&g[..2], &[7, 255]);
    assert_eq!(glGetError(), 0);
    destroy(ctx);
}

#[test]
fn draw_arrays_converts_like_llvmpipe_vertex_fetch() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 4, 4, 4, 0);
    pixel_ortho(4, 4);
    glClear(gl::COLOR_BUFFER_BIT);
    let pos = [0.5f32, 0.5, 2.5, 3.5];
    let colors: [i8; 8] = [1, 0, 100, -1, 127, 127, 0, 127];
    glVertexPointer(2, gl::FLOAT, 0, pos.as_ptr() as _);
    glColorPointer(4, gl::BYTE, 0, colors.as_ptr() as _);
    glEnableClientState(gl::VERTEX_ARRAY);
    glEnableClientState(gl::COLOR_ARRAY);
    glDrawArrays(gl::POINTS, 0, 2);
    let mut px = [0u8; 4];
    unsafe { glReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    // Mesa 22.3.6 drew (2, 0, 201, 0): bytes as SNORM c/127 (1/127·255 = 2.01, 100/127·255 = 200.8, −1 → 0).
    assert_eq!(px, [2, 0, 201, 0]);
    unsafe { glReadPixels(2, 3, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    assert_eq!(px, [255, 255, 0, 255]);
    // glDrawElements draws only the named vertex; indices are rebased onto the fetched range.
    glClear(gl::COLOR_BUFFER_BIT);
    let idx = [1u16];
    unsafe { glDrawElements(gl::POINTS, 1, gl::UNSIGNED_SHORT, idx.as_ptr() as _) };
    unsafe { glReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    assert_eq!(px, [0, 0, 0, 0]);
    unsafe { glReadPixels(2, 3, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    assert_eq!(px, [255, 255, 0, 255]);
    // glArrayElement uses the immediate-mode rule, not the vertex-fetch one.
    glBegin(gl::POINTS);
    glArrayElement(0);
    glEnd();
    // Mesa printed 0.011764707 0.00392156886 0.788235366 -0.00392156886: (2c + 1)·(1/255) in f32.
    let c = get_floats(gl::CURRENT_COLOR);
    assert_eq!(c, [0.011764707, 0.003921569, 0.788235366, -0.003921569]);
    assert_eq!(glGetError(), 0);
    destroy(ctx);
}

#[test]
fn interleaved_arrays_set_up_all_pointers() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 4, 4, 4, 0);
    pixel_ortho(4, 4);
    glClear(gl::COLOR_BUFFER_BIT);
    // T2F_C4UB_V3F: 2 floats, 4 bytes, 3 floats = 24 bytes a vertex.
    let mut data = [0u8; 24];
    data[8..12].copy_from_slice(&[10, 20, 30, 255]);
    for (i, v) in [1.5f32, 2.5, 0.0].iter().enumerate() {
        data[12 + 4 * i..16 + 4 * i].copy_from_slice(&v.to_ne_bytes());
    }
    glInterleavedArrays(gl::T2F_C4UB_V3F, 0, data.as_ptr() as _);
    assert_eq!(glIsEnabled(gl::TEXTURE_COORD_ARRAY), GL_TRUE);
    assert_eq!(glIsEnabled(gl::NORMAL_ARRAY), GL_FALSE);
    assert_eq!(get_ints(gl::VERTEX_ARRAY_STRIDE)[0], 24);
    glDrawArrays(gl::POINTS, 0, 1);
    let mut px = [0u8; 4];
    unsafe { glReadPixels(1, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr() as _) };
    assert_eq!(px, [10, 20, 30, 255]);
    glInterleavedArrays(0x1234, 0, data.as_ptr() as _);
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    destroy(ctx);
}

#[test]
fn call_lists_decodes_every_type() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    let base = glGenLists(3);
    assert!(base > 0);
    for i in 0..3 {
        glNewList(base + i, gl::COMPILE);
        glColor3f(i as f32 * 0.25, 0.0, 0.0);
        glEndList();
    }
    assert_eq!(glIsList(base + 2), GL_TRUE);
    glListBase(base);
    let two = [0u8, 2]; // GL_2_BYTES: 0x0002 → base + 2
    unsafe { glCallLists(1, gl::_2_BYTES, two.as_ptr() as _) };
    assert_eq!(get_floats(gl::CURRENT_COLOR)[0], 0.5);
    let shorts = [1i16];
    unsafe { glCallLists(1, gl::SHORT, shorts.as_ptr() as _) };
    assert_eq!(get_floats(gl::CURRENT_COLOR)[0], 0.25);
    unsafe { glCallLists(1, gl::DOUBLE, shorts.as_ptr() as _) };
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    unsafe { glCallLists(-1, gl::SHORT, shorts.as_ptr() as _) };
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    destroy(ctx);
}

/// Make a 3×2 context with the requested depth/stencil bits, clear depth to `clear`, and return
/// the OSMesaGetDepthBuffer snapshot's (bytes per value, first value) and the context.
fn depth_after_clear(depth: i32, stencil: i32, clear: f64) -> (OSMesaContext, Vec<u8>, i32, *const u8) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, ptr::null_mut());
    let mut buf = vec![0u8; 3 * 2 * 4];
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 3, 2) };
    glClearDepth(clear);
    glClear(gl::DEPTH_BUFFER_BIT);
    let (mut w, mut h, mut b) = (0, 0, 0);
    let mut p: *mut c_void = ptr::null_mut();
    assert_eq!(unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut b, &mut p) }, GL_TRUE);
    assert_eq!((w, h), (3, 2));
    (ctx, buf, b, p as *const u8)
}

fn first_value(p: *const u8, bpv: i32) -> u32 {
    let bytes = unsafe { std::slice::from_raw_parts(p, bpv as usize) };
    if bpv == 2 { u16::from_le_bytes([bytes[0], bytes[1]]) as u32 } else { u32::from_le_bytes(bytes.try_into().unwrap()) }
}

#[test]
fn depth_buffer_snapshot_matches_mesa_layout() {
    // Mesa 22.3.6: 16 bits → 2 bytes a value; 24, 32 (!) and 16 + stencil 8 → Z24X8 / Z24S8: 4 bytes,
    // depth in the low 24 bits, top byte 0.
    for (depth, stencil, bpv, max) in [(16, 0, 2, 0xffffu32), (24, 0, 4, 0xff_ffff), (32, 0, 4, 0xff_ffff), (16, 8, 4, 0xff_ffff)] {
        let (ctx, _buf, b, p) = depth_after_clear(depth, stencil, 0.0);
        assert_eq!(b, bpv, "depth {depth} stencil {stencil}");
        assert_eq!(get_ints(gl::DEPTH_BITS)[0], if bpv == 2 { 16 } else { 24 });
        assert_eq!(first_value(p, b), 0, "the first call snapshots the drawing so far");
        glClearDepth(1.0);
        glClear(gl::DEPTH_BUFFER_BIT);
        assert_eq!(first_value(p, b), 0, "refreshed only at glFlush / glFinish, as in Mesa");
        glFinish();
        assert_eq!(first_value(p, b), max);
        destroy(ctx);
    }
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 8, 0, 0, ptr::null_mut());
    let mut buf = vec![0u8; 16];
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 2, 2) };
    assert_eq!(get_ints(gl::DEPTH_BITS)[0], 0, "Mesa: fewer than 16 depth bits gives no depth buffer");
    let (mut w, mut h, mut b) = (1, 1, 1);
    let mut p: *mut c_void = 1 as _;
    assert_eq!(unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut b, &mut p) }, GL_FALSE);
    assert_eq!((w, h, b, p.is_null()), (0, 0, 0, true));
    destroy(ctx);
}

/// Mesa rounds the clear depth to nearest: 0.25 → 16384 / 4194304, 0.5 → 32768 / 8388608,
/// 0.1 → 6554 / 1677722 (probe of Mesa 22.3.6 llvmpipe).
#[test]
fn clear_depth_rounds_like_mesa() {
    for (bits, clear, want) in [(16, 0.25, 16384u32), (16, 0.5, 32768), (16, 0.1, 6554), (24, 0.25, 4194304), (24, 0.5, 8388608), (24, 0.1, 1677722)] {
        let (ctx, _buf, b, p) = depth_after_clear(bits, 0, clear);
        assert_eq!(first_value(p, b) & 0xff_ffff, want, "{bits} bits, clear {clear}");
        destroy(ctx);
    }
}

#[test]
fn switching_contexts_flushes_the_old_one_destroy_does_not() {
    let (a, buf_a) = make(OSMESA_RGBA, 16, 2, 1, 4, 0xaa);
    glClearColor(1.0, 1.0, 0.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    let (b, buf_b) = make(OSMESA_RGBA, 16, 2, 1, 4, 0xbb);
    assert_eq!(buf_a, [255, 255, 0, 255].repeat(2), "Mesa flushes a context when another becomes current");
    glClearColor(1.0, 0.0, 1.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    destroy(b);
    assert!(buf_b.iter().all(|&x| x == 0xbb), "Mesa does not copy at destroy");
    destroy(a);
}

#[test]
fn two_threads_render_independently() {
    let run = |rgb: [f32; 3]| {
        std::thread::spawn(move || {
            let (ctx, buf) = make(OSMESA_RGBA, 16, 8, 8, 4, 0);
            for _ in 0..20 {
                glClearColor(rgb[0], rgb[1], rgb[2], 1.0);
                glClear(gl::COLOR_BUFFER_BIT);
                glFinish();
            }
            destroy(ctx);
            buf
        })
    };
    let (t1, t2) = (run([1.0, 0.0, 0.0]), run([0.0, 0.0, 1.0]));
    assert_eq!(t1.join().unwrap(), [255, 0, 0, 255].repeat(64));
    assert_eq!(t2.join().unwrap(), [0, 0, 255, 255].repeat(64));
}

/// Each extension GL_EXTENSIONS names has its entry points (a program that checks the string
/// before calling them must find them).
#[test]
fn advertised_extensions_have_their_entry_points() {
    let (ctx, _buf) = make(OSMESA_RGBA, 16, 2, 2, 4, 0);
    let s = unsafe { CStr::from_ptr(glGetString(gl::EXTENSIONS) as *const _) }.to_str().unwrap().to_owned();
    destroy(ctx);
    let look = |n: &str| unsafe { OSMesaGetProcAddress(std::ffi::CString::new(n).unwrap().as_ptr()) };
    let names = s.split_whitespace().collect::<Vec<_>>();
    assert!(names.contains(&"GL_EXT_blend_minmax") && names.contains(&"GL_EXT_secondary_color"), "{s}");
    for ext in names {
        let entry_points: &[&str] = match ext {
            "GL_ARB_window_pos" => &[
                "glWindowPos2sARB", "glWindowPos2svARB", "glWindowPos2iARB", "glWindowPos2ivARB", "glWindowPos2fARB", "glWindowPos2fvARB",
                "glWindowPos2dARB", "glWindowPos2dvARB", "glWindowPos3sARB", "glWindowPos3svARB", "glWindowPos3iARB", "glWindowPos3ivARB",
                "glWindowPos3fARB", "glWindowPos3fvARB", "glWindowPos3dARB", "glWindowPos3dvARB",
            ],
            "GL_EXT_blend_color" => &["glBlendColorEXT"],
            "GL_EXT_blend_equation_separate" => &["glBlendEquationSeparateEXT"],
            "GL_EXT_blend_func_separate" => &["glBlendFuncSeparateEXT"],
            "GL_EXT_blend_minmax" | "GL_EXT_blend_subtract" => &["glBlendEquationEXT"],
            "GL_EXT_draw_range_elements" => &["glDrawRangeElementsEXT"],
            "GL_EXT_multi_draw_arrays" => &["glMultiDrawArraysEXT", "glMultiDrawElementsEXT"],
            "GL_EXT_secondary_color" => &["glSecondaryColor3fEXT", "glSecondaryColor3ubvEXT", "glSecondaryColorPointerEXT"],
            // Enums only.
            "GL_EXT_rescale_normal" | "GL_EXT_separate_specular_color" => &[],
            other => panic!("{other}: no entry points listed for it in this test"),
        };
        for name in entry_points {
            assert!(look(name).is_some(), "{ext}: {name}");
        }
    }
}

#[test]
fn proc_address_finds_every_export_and_nothing_else() {
    let look = |n: &str| unsafe { OSMesaGetProcAddress(std::ffi::CString::new(n).unwrap().as_ptr()) };
    let begin = look("glBegin").expect("glBegin");
    assert_eq!(begin as usize, glBegin as extern "C" fn(GLenum) as usize);
    assert!(look("OSMesaMakeCurrent").is_some());
    assert!(look("glNoSuchFunction").is_none());
    assert!(look("glTexParameteri").is_none());
    for name in OSMesa::proc_table::EXPORTED_NAMES {
        assert!(look(name).is_some(), "{name}");
    }
}

#[test]
fn rebinding_to_a_same_size_buffer_keeps_the_image_and_does_not_flush() {
    let (ctx, old) = make(OSMESA_RGBA, 16, 2, 1, 4, 0xaa);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    let mut new = vec![0xbbu8; 8];
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, new.as_mut_ptr() as _, gl::UNSIGNED_BYTE, 2, 1) }, GL_TRUE);
    // Mesa 22.3.6: the old buffer is not written; the new one gets the earlier drawing at glFinish.
    assert!(old.iter().all(|&b| b == 0xaa));
    assert!(new.iter().all(|&b| b == 0xbb));
    glFinish();
    assert_eq!(new, [0, 0, 255, 255].repeat(2));
    let (mut w, mut h, mut f) = (0, 0, 0);
    let mut p: *mut c_void = ptr::null_mut();
    assert_eq!(unsafe { OSMesaGetColorBuffer(ctx, &mut w, &mut h, &mut f, &mut p) }, GL_TRUE);
    assert_eq!((w, h, f, p as *const u8), (2, 1, OSMESA_RGBA as i32, new.as_ptr()));
    destroy(ctx);
}
