//! The later draw calls built on glDrawArrays / glDrawElements: glDrawRangeElements (GL 1.2,
//! §2.8) and glMultiDrawArrays / glMultiDrawElements (GL 1.4, §2.8).
//!
//! Errors and their order are Mesa 22.3.6's (measured with OSMesa): Begin/End first
//! (INVALID_OPERATION), then the INVALID_VALUE checks, then mode and index type (INVALID_ENUM).
//! A call with an error draws nothing at all. While a display list is compiled, Mesa checks
//! differently and stores the error in the list (see `gl_arrays::draw_call`).

#![allow(non_snake_case)]

use glimmer::{GlError, GlResult};

use crate::gl_arrays::{
    check_draw, check_draw_elements_in_list, check_draw_in_list, check_index_type, check_mode, check_outside_begin_end,
    draw_arrays_checked, draw_call, draw_elements_checked,
};
use crate::types::*;

/// glDrawRangeElements: glDrawElements with the promise that every index lies in
/// [start, end]. Mesa checks `end < start` (INVALID_VALUE) before the glDrawElements checks
/// (in a list being compiled: after mode, count and type). The hint is not needed: the indices
/// are read anyway, and only the range they use is fetched, so indices outside [start, end]
/// (undefined in GL; Mesa may crash) draw as glDrawElements would.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    let range = || if end < start { Err(GlError::InvalidValue) } else { Ok(()) };
    draw_call(
        |os| {
            check_outside_begin_end(os)?;
            range()?;
            check_draw(os, mode, count)?;
            check_index_type(type_)
        },
        |os| {
            check_draw_in_list(os, mode, count)?;
            check_index_type(type_)?;
            range()
        },
        // SAFETY: the application promises `indices` holds `count` values of `type_`.
        |os| unsafe { draw_elements_checked(os, mode, count, type_, indices) },
    )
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

/// Any negative count is INVALID_VALUE (after the mode and type checks, in Mesa).
fn check_counts(counts: &[GLsizei]) -> GlResult {
    if counts.iter().any(|&c| c < 0) { Err(GlError::InvalidValue) } else { Ok(()) }
}

/// glMultiDrawArrays: glDrawArrays(mode, `first[i]`, `count[i]`) for each i (§2.8), each its own
/// draw (quads and strips do not join across them). Mesa checks a negative primcount
/// (INVALID_VALUE) before the mode, except in a list being compiled (mode first).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    // SAFETY: the application promises both arrays hold `primcount` values.
    let (firsts, counts) = unsafe { (slice_of(first, primcount), slice_of(count, primcount)) };
    let primcount_ok = || if primcount < 0 { Err(GlError::InvalidValue) } else { Ok(()) };
    draw_call(
        |os| {
            check_outside_begin_end(os)?;
            primcount_ok()?;
            check_mode(mode)?;
            check_counts(counts)
        },
        |os| {
            check_outside_begin_end(os)?;
            check_mode(mode)?;
            primcount_ok()?;
            check_counts(counts)
        },
        |os| {
            for (&f, &c) in firsts.iter().zip(counts) {
                draw_arrays_checked(os, mode, f, c);
            }
        },
    )
}

/// glMultiDrawElements: glDrawElements(mode, `count[i]`, type, `indices[i]`) for each i (§2.8).
/// Mesa: a negative primcount is INVALID_VALUE, then mode and type (INVALID_ENUM), then the
/// counts. In a list being compiled Mesa checks nothing itself and compiles a glDrawElements
/// for each positive count, so negative counts and primcount are no error there, and a bad
/// mode or type is the glDrawElements list error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    // SAFETY: the application promises both arrays hold `primcount` values.
    let (counts, lists) = unsafe { (slice_of(count, primcount), slice_of(indices, primcount)) };
    draw_call(
        |os| {
            check_outside_begin_end(os)?;
            if primcount < 0 {
                return Err(GlError::InvalidValue);
            }
            check_mode(mode)?;
            check_index_type(type_)?;
            check_counts(counts)
        },
        |os| match counts.iter().find(|&&c| c > 0) {
            Some(&c) => check_draw_elements_in_list(os, mode, c, type_),
            None => Ok(()),
        },
        |os| {
            for (&c, &idx) in counts.iter().zip(lists) {
                // SAFETY: each `indices[i]` holds `count[i]` values of `type_`.
                unsafe { draw_elements_checked(os, mode, c, type_, idx) };
            }
        },
    )
}

// EXT_draw_range_elements / EXT_multi_draw_arrays names (Mesa exports them too).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElementsEXT(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    unsafe { glDrawRangeElements(mode, start, end, count, type_, indices) };
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArraysEXT(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    unsafe { glMultiDrawArrays(mode, first, count, primcount) };
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElementsEXT(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    unsafe { glMultiDrawElements(mode, count, type_, indices, primcount) };
}
