//! The later draw calls built on glDrawArrays / glDrawElements: glDrawRangeElements (GL 1.2,
//! §2.8) and glMultiDrawArrays / glMultiDrawElements (GL 1.4, §2.8).
//!
//! Errors and their order are Mesa 22.3.6's (measured with OSMesa): Begin/End first
//! (INVALID_OPERATION), then the INVALID_VALUE checks, then mode and index type (INVALID_ENUM).
//! A call with an error draws nothing at all.

#![allow(non_snake_case)]

use glimmer::{GlError, GlResult};

use crate::gl_arrays::{
    check_draw, check_index_type, check_mode, check_outside_begin_end, client_call, draw_arrays_checked,
    draw_elements_checked,
};
use crate::types::*;

/// glDrawRangeElements: glDrawElements with the promise that every index lies in
/// [start, end]. Mesa checks `end < start` (INVALID_VALUE) before the glDrawElements checks.
/// The hint is not needed: the indices are read anyway, and only the range they use is
/// fetched, so indices outside [start, end] (undefined in GL; Mesa may crash) draw as
/// glDrawElements would.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        if end < start {
            return Err(GlError::InvalidValue);
        }
        check_draw(os, mode, count)?;
        check_index_type(type_)?;
        // SAFETY: the application promises `indices` holds `count` values of `type_`.
        unsafe { draw_elements_checked(os, mode, count, type_, indices) };
        Ok(())
    })
}

/// The `primcount` values of a C array (empty for 0 or NULL).
///
/// # Safety
/// A non-NULL `p` must hold `primcount` values.
unsafe fn slice_of<'a, T>(p: *const T, primcount: GLsizei) -> &'a [T] {
    if p.is_null() || primcount <= 0 {
        return &[];
    }
    // SAFETY: the caller's promise.
    unsafe { std::slice::from_raw_parts(p, primcount as usize) }
}

/// Mesa: a negative primcount is INVALID_VALUE (before the mode); any negative count is
/// INVALID_VALUE after the mode and type checks.
fn check_counts(counts: &[GLsizei]) -> GlResult {
    if counts.iter().any(|&c| c < 0) { Err(GlError::InvalidValue) } else { Ok(()) }
}

/// glMultiDrawArrays: glDrawArrays(mode, first[i], count[i]) for each i (§2.8), each its own
/// draw (quads and strips do not join across them).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        if primcount < 0 {
            return Err(GlError::InvalidValue);
        }
        check_mode(mode)?;
        // SAFETY: the application promises both arrays hold `primcount` values.
        let (firsts, counts) = unsafe { (slice_of(first, primcount), slice_of(count, primcount)) };
        check_counts(counts)?;
        for (&f, &c) in firsts.iter().zip(counts) {
            draw_arrays_checked(os, mode, f, c);
        }
        Ok(())
    })
}

/// glMultiDrawElements: glDrawElements(mode, count[i], type, indices[i]) for each i (§2.8).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    client_call(|os| {
        check_outside_begin_end(os)?;
        if primcount < 0 {
            return Err(GlError::InvalidValue);
        }
        check_mode(mode)?;
        check_index_type(type_)?;
        // SAFETY: the application promises both arrays hold `primcount` values.
        let (counts, lists) = unsafe { (slice_of(count, primcount), slice_of(indices, primcount)) };
        check_counts(counts)?;
        for (&c, &idx) in counts.iter().zip(lists) {
            // SAFETY: each `indices[i]` holds `count[i]` values of `type_`.
            unsafe { draw_elements_checked(os, mode, c, type_, idx) };
        }
        Ok(())
    })
}
