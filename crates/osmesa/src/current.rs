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

/// The calling thread's current context.
#[inline]
pub fn current_ptr() -> *mut OsContext {
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    if let Some(ctx) = first_thread::current() {
        return ctx;
    }
    CURRENT.with(Cell::get)
}

/// Make `ctx` (null: none) the calling thread's current context.
pub fn set_current(ctx: *mut OsContext) {
    CURRENT.with(|c| c.set(ctx));
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    first_thread::set(ctx);
}

/// The current context of one thread — the first to make a context current while no other
/// thread holds this slot, usually a program's only GL thread — found without the
/// thread-local lookup.
///
/// In a shared library, Rust's thread-locals are found through `__tls_get_addr` (the
/// general-dynamic model: no initial-exec model on stable Rust), which every GL call paid
/// (about 20 instructions; two calls per immediate-mode vertex). The slot is keyed by the
/// thread pointer (`%fs:0`, the thread's own control block, unique among live threads), which
/// one load gives. Only the owner thread writes the context, and it hands the slot back when
/// it exits (a thread-local destructor), before a new thread can reuse its control block's
/// address. Every other thread takes the thread-local lookup. A child of `fork` keeps the slot
/// only if the forking thread held it (the others do not exist in the child, and their
/// control blocks' addresses go back to the child's thread cache).
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
mod first_thread {
    use std::ptr;
    use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

    use crate::os_context::OsContext;

    /// The owner's thread pointer, 0 when no thread holds the slot.
    static OWNER: AtomicUsize = AtomicUsize::new(0);
    /// The owner's current context (written by the owner only).
    static CONTEXT: AtomicPtr<OsContext> = AtomicPtr::new(ptr::null_mut());

    /// Hands the slot back when its thread exits.
    struct Release;

    impl Drop for Release {
        fn drop(&mut self) {
            if OWNER.load(Ordering::Relaxed) == thread_pointer() {
                CONTEXT.store(ptr::null_mut(), Ordering::Relaxed);
                OWNER.store(0, Ordering::Release);
            }
        }
    }

    thread_local! {
        static RELEASE: Release = const { Release };
    }

    /// The calling thread's control-block address (glibc and musl keep it at `%fs:0`).
    #[inline(always)]
    fn thread_pointer() -> usize {
        let tp: usize;
        // SAFETY: on x86-64 Linux `%fs` is the thread's TLS segment, whose first word points
        // at itself; reading it has no side effect.
        unsafe { core::arch::asm!("mov {}, fs:0", out(reg) tp, options(nostack, readonly, preserves_flags, pure)) };
        tp
    }

    /// The calling thread's current context if it owns the slot.
    #[inline(always)]
    pub(super) fn current() -> Option<*mut OsContext> {
        (OWNER.load(Ordering::Relaxed) == thread_pointer()).then(|| CONTEXT.load(Ordering::Relaxed))
    }

    /// Record `ctx` as the calling thread's current context if it owns the slot, or claims it
    /// (free, and a context is made current).
    pub(super) fn set(ctx: *mut OsContext) {
        let tp = thread_pointer();
        let owner = OWNER.load(Ordering::Acquire);
        if owner == tp {
            CONTEXT.store(ctx, Ordering::Relaxed);
        } else if owner == 0 && !ctx.is_null() && at_fork_registered() {
            // The destructor first: a thread already past its thread-locals' destruction
            // cannot register one, and must not claim a slot it would never hand back.
            if RELEASE.try_with(|_| ()).is_ok() && OWNER.compare_exchange(0, tp, Ordering::AcqRel, Ordering::Relaxed).is_ok() {
                CONTEXT.store(ctx, Ordering::Relaxed);
            }
        }
    }

    unsafe extern "C" {
        fn pthread_atfork(prepare: Option<extern "C" fn()>, parent: Option<extern "C" fn()>, child: Option<extern "C" fn()>) -> i32;
    }

    /// In a child of `fork`: the slot stays only with the thread that forked.
    pub(super) extern "C" fn in_child() {
        if OWNER.load(Ordering::Relaxed) != thread_pointer() {
            CONTEXT.store(ptr::null_mut(), Ordering::Relaxed);
            OWNER.store(0, Ordering::Relaxed);
        }
    }

    /// Whether [`in_child`] runs in the children of `fork` (registered once; without it the
    /// slot is never claimed).
    fn at_fork_registered() -> bool {
        static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        // SAFETY: pthread_atfork takes plain C functions; `in_child` touches only atomics.
        *REGISTERED.get_or_init(|| unsafe { pthread_atfork(None, None, Some(in_child)) } == 0)
    }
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

#[cfg(all(test, target_arch = "x86_64", target_os = "linux"))]
mod tests {
    use super::*;

    /// A context pointer for the slot's bookkeeping (never dereferenced).
    fn fake(n: usize) -> *mut OsContext {
        ptr::without_provenance_mut(0x1000 * n)
    }

    /// The first thread to make a context current reads it from the slot; a thread started
    /// after it exits (glibc reuses the dead thread's stack and control block, so often at
    /// the same thread pointer) has no current context until it makes one, then holds the
    /// slot itself; a thread making a context current while the slot is held keeps it in its
    /// thread-local only; after a fork, only the forking thread keeps the slot. (The only
    /// test in this crate that makes contexts current.)
    #[test]
    fn the_first_thread_slot_follows_its_thread() {
        for round in 1..=8 {
            std::thread::spawn(move || {
                assert_eq!(current_ptr(), ptr::null_mut(), "round {round}: a new thread has no current context");
                assert_eq!(first_thread::current(), None, "round {round}: the slot was handed back");
                set_current(fake(round));
                assert_eq!(first_thread::current(), Some(fake(round)), "round {round}: the slot is claimed");
                assert_eq!(current_ptr(), fake(round));
                std::thread::spawn(move || {
                    set_current(fake(100 + round));
                    assert_eq!(first_thread::current(), None, "another thread does not take a held slot");
                    assert_eq!(current_ptr(), fake(100 + round));
                })
                .join()
                .unwrap();
                assert_eq!(current_ptr(), fake(round), "round {round}: the other thread's context is its own");
                if round % 2 == 0 {
                    set_current(ptr::null_mut());
                    assert_eq!((first_thread::current(), current_ptr()), (Some(ptr::null_mut()), ptr::null_mut()));
                }
                // Exits with its context still current on odd rounds.
            })
            .join()
            .unwrap();
        }
        // After a fork (its child handler called as the child's only thread would): the
        // forking thread keeps the slot, any other thread's is released.
        std::thread::spawn(|| {
            set_current(fake(50));
            first_thread::in_child();
            assert_eq!(first_thread::current(), Some(fake(50)), "the forking thread keeps its slot");
            std::thread::spawn(|| first_thread::in_child()).join().unwrap();
            assert_eq!(first_thread::current(), None, "a thread that did not fork loses the slot");
            assert_eq!(current_ptr(), fake(50), "and keeps its context in its thread-local");
        })
        .join()
        .unwrap();
    }
}
