//! The current context of each thread, and the guard every exported function runs in.
//!
//! OSMesa binds one context per thread (OSMesaMakeCurrent); a context is owned by the
//! application (a `Box` leaked at creation, freed by OSMesaDestroyContext).

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use glimmer::{Context, GlError};

use crate::os_context::OsContext;

thread_local! {
    static CURRENT: Cell<*mut OsContext> = const { Cell::new(ptr::null_mut()) };
}

pub fn current_ptr() -> *mut OsContext {
    CURRENT.with(Cell::get)
}

pub fn set_current(ctx: *mut OsContext) {
    CURRENT.with(|c| c.set(ctx));
}

/// Run `f` on the calling thread's current context. Without one (or before it has a buffer),
/// GL calls do nothing and return `R::default()` (0 / NULL / FALSE), as no-context GL calls do in
/// Mesa. A panic never crosses the C boundary: it is caught and recorded as GL_OUT_OF_MEMORY
/// (the only error GL allows for an internal failure), and the call returns the default.
#[inline]
pub fn with_current<R: Default>(f: impl FnOnce(&mut OsContext) -> R) -> R {
    let p = current_ptr();
    if p.is_null() {
        return R::default();
    }
    // SAFETY: `p` was made current by OSMesaMakeCurrent from a live context created by us;
    // OSMesaDestroyContext clears it from this thread before freeing. Calls on one thread do
    // not nest (we never call back into the application), so this is the only reference.
    let ctx = unsafe { &mut *p };
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(_) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the closure that panicked no longer holds its reference.
                if let Some(gl) = unsafe { &mut *p }.gl.as_mut() {
                    gl.gl_record_error(GlError::OutOfMemory);
                }
            }));
            R::default()
        }
    }
}

/// [`with_current`] for calls that only need the glimmer [`Context`].
#[inline]
pub fn with_gl<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    with_current(|os| match os.gl.as_mut() {
        Some(gl) => f(gl),
        None => R::default(),
    })
}

/// Run an OSMesa entry point (which may have no current context) without letting a panic out.
pub fn guarded<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}
