//! The OSMesa entry points of `GL/osmesa.h`, with Mesa 22.3.6's (gallium OSMesa) behaviour
//! where the header leaves it open; each such place says what Mesa does.

#![allow(non_snake_case)]

use std::ffi::{c_char, c_uint, c_void, CStr};
use std::ptr;

use glimmer::gl;

use crate::current::{current_ptr, guarded, set_current};
use crate::os_context::{mesa_depth_bits, OsContext};
use crate::pixel_copy::OsFormat;
use crate::types::*;

/// GL_MAX_VIEWPORT_DIMS / OSMESA_MAX_WIDTH (Mesa llvmpipe: 16384, its max texture size).
const MAX_SIZE: GLint = glimmer::framebuffer::MAX_DIMENSION as GLint;

/// Mesa's OSMesaCreateContext: depth 24, stencil 8, no accumulation buffer.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    let attribs = [
        OSMESA_FORMAT_ATTRIB,
        format as i32,
        OSMESA_DEPTH_BITS,
        depthBits,
        OSMESA_STENCIL_BITS,
        stencilBits,
        OSMESA_ACCUM_BITS,
        accumBits,
        0,
    ];
    // SAFETY: a 0-terminated list. (Display lists are not shared, so the share list is unused.)
    unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), ptr::null_mut()) }
}

/// Parses the attribute list as Mesa does (defaults: RGBA, no depth, stencil or accum;
/// compatibility profile 1.0; NULL for a negative size, an unknown attribute or format).
/// glimmer is a GL 1.3 compatibility context, so a core profile or a version above 1.3 gets
/// NULL. Display-list sharing (`sharelist`) is not supported: each context has its own lists.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribList: *const GLint, _sharelist: OSMesaContext) -> OSMesaContext {
    guarded(ptr::null_mut(), || {
        let mut format = OSMESA_RGBA;
        let (mut depth, mut stencil, mut accum) = (0, 0, 0);
        let (mut profile, mut major, mut minor) = (OSMESA_COMPAT_PROFILE, 1, 0);
        if !attribList.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: the list is 0-terminated, in (name, value) pairs.
                let name = unsafe { *attribList.add(i) };
                if name == 0 {
                    break;
                }
                // SAFETY: a non-zero name is followed by its value.
                let value = unsafe { *attribList.add(i + 1) };
                match name {
                    OSMESA_FORMAT_ATTRIB => format = value as GLenum,
                    OSMESA_DEPTH_BITS => depth = value,
                    OSMESA_STENCIL_BITS => stencil = value,
                    OSMESA_ACCUM_BITS => accum = value,
                    OSMESA_PROFILE => profile = value,
                    OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = value,
                    _ => {
                        eprintln!("Bad attribute in OSMesaCreateContextAttribs()");
                        return ptr::null_mut();
                    }
                }
                i += 2;
            }
        }
        if depth < 0 || stencil < 0 || accum < 0 || major < 1 || minor < 0 {
            return ptr::null_mut();
        }
        if profile != OSMESA_COMPAT_PROFILE || (major, minor) > (1, 3) {
            return ptr::null_mut();
        }
        let Some(format) = OsFormat::from_gl(format) else { return ptr::null_mut() };
        Box::into_raw(Box::new(OsContext::new(format, mesa_depth_bits(depth, stencil))))
    })
}

/// Frees the context. Mesa does not copy pending drawing to the buffer here; if the context
/// is current on this thread, no context is current afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guarded((), || {
        if ctx.is_null() {
            return;
        }
        if current_ptr() == ctx {
            set_current(ptr::null_mut());
        }
        // SAFETY: `ctx` came from Box::into_raw in OSMesaCreateContextAttribs and is destroyed once.
        drop(unsafe { Box::from_raw(ctx) });
    })
}

/// Binds `ctx` to `buffer` on this thread. `(NULL, NULL)` releases the current context.
/// When another context stops being current (released, or replaced by a different one),
/// Mesa flushes it, which copies its image into its buffer; rebinding the same context to
/// another buffer does not.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guarded(GL_FALSE, || {
        let previous = current_ptr();
        let release_previous = |previous: *mut OsContext| {
            if !previous.is_null() && previous != ctx {
                // SAFETY: `previous` is this thread's live current context.
                let prev = unsafe { &mut *previous };
                if prev.gl.as_ref().is_some_and(|gl| !gl.gl_inside_begin_end()) {
                    prev.flush_to_user();
                }
            }
        };
        if ctx.is_null() && buffer.is_null() {
            release_previous(previous);
            set_current(ptr::null_mut());
            return GL_TRUE;
        }
        if ctx.is_null() || buffer.is_null() || width < 1 || height < 1 {
            return GL_FALSE;
        }
        if type_ != gl::UNSIGNED_BYTE {
            eprintln!("OSMesaMakeCurrent(unsupported format/type)");
            return GL_FALSE;
        }
        // SAFETY: `ctx` is a live context of ours (the application's promise).
        let os = unsafe { &mut *ctx };
        release_previous(previous);
        if !os.bind(buffer, type_, width, height) {
            return GL_FALSE;
        }
        set_current(ctx);
        GL_TRUE
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    current_ptr()
}

/// OSMESA_ROW_LENGTH (pixels; 0 = the buffer width) and OSMESA_Y_UP for the current context.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    // SAFETY: the current context is live.
    let os = unsafe { &mut *p };
    match pname {
        OSMESA_ROW_LENGTH => os.row_length = value,
        OSMESA_Y_UP => os.y_up = value != 0,
        _ => eprintln!("Invalid pname in OSMesaPixelStore()"),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let p = current_ptr();
    // SAFETY: the current context is live when non-null.
    let os = if p.is_null() { None } else { Some(unsafe { &*p }) };
    let v = match (pname, os) {
        (OSMESA_WIDTH, os) => os.map_or(0, |o| o.width),
        (OSMESA_HEIGHT, os) => os.map_or(0, |o| o.height),
        (OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT, _) => MAX_SIZE,
        (OSMESA_FORMAT, Some(o)) => o.format.to_gl() as GLint,
        (OSMESA_TYPE, Some(o)) => o.buffer_type as GLint,
        (OSMESA_ROW_LENGTH, Some(o)) => o.row_length,
        (OSMESA_Y_UP, Some(o)) => o.y_up as GLint,
        (OSMESA_FORMAT | OSMESA_TYPE | OSMESA_ROW_LENGTH | OSMESA_Y_UP, None) => return,
        _ => {
            eprintln!("Invalid pname in OSMesaGetIntegerv()");
            return;
        }
    };
    // SAFETY: checked non-null; the caller passes room for one value.
    unsafe { value.write_unaligned(v) };
}

unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: a non-null out-parameter of the OSMesa API.
        unsafe { p.write_unaligned(v) };
    }
}

/// A snapshot of the depth buffer, as Mesa llvmpipe gives it: taken at the first call (with
/// the drawing so far), refreshed by every glFlush / glFinish, rows bottom-up, 2 bytes per value
/// for a 16-bit buffer and 4 (depth in the low 24 bits) otherwise.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guarded(GL_FALSE, || {
        // SAFETY: `c` is NULL or a live context of ours.
        let found = if c.is_null() { None } else { unsafe { &mut *c }.depth_buffer().map(|(b, bpv)| (b.as_mut_ptr(), bpv)) };
        // SAFETY: out-parameters (NULL ones are skipped).
        unsafe {
            match found {
                Some((p, bpv)) => {
                    let os = &*c;
                    put(width, os.width);
                    put(height, os.height);
                    put(bytesPerValue, bpv as GLint);
                    put(buffer, p as *mut c_void);
                    GL_TRUE
                }
                None => {
                    put(width, 0);
                    put(height, 0);
                    put(bytesPerValue, 0);
                    put(buffer, ptr::null_mut());
                    GL_FALSE
                }
            }
        }
    })
}

/// The application's own buffer of the context's current binding.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    // SAFETY: `c` is NULL or a live context of ours; out-parameters may be NULL.
    unsafe {
        let os = if c.is_null() { None } else { Some(&*c) };
        match os {
            Some(os) if !os.buffer.is_null() => {
                put(width, os.width);
                put(height, os.height);
                put(format, os.format.to_gl() as GLint);
                put(buffer, os.buffer);
                GL_TRUE
            }
            _ => {
                put(width, 0);
                put(height, 0);
                put(format, 0);
                put(buffer, ptr::null_mut());
                GL_FALSE
            }
        }
    }
}

/// Every function this library exports, by name; NULL for anything else. (Mesa returns a
/// no-op stub for unknown gl* names; NULL tells the caller the truth.)
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated C string.
    let name = unsafe { CStr::from_ptr(funcName) };
    name.to_str().ok().and_then(crate::proc_table::lookup)
}

/// Mesa sets GL_CLAMP_FRAGMENT_COLOR; with 8-bit unsigned buffers colours are clamped either
/// way, so this has no visible effect.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// glimmer has no post-processing filters (Mesa ignores unknown filter names too).
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPostprocess(_osmesa: OSMesaContext, _filter: *const c_char, _enable_value: c_uint) {}
