//! glimmer-osmesa: a drop-in `libOSMesa.so.8` — the OSMesa API and the OpenGL 1.x entry
//! points of `GL/gl.h` over the glimmer [`Context`](glimmer::Context), so an unmodified C
//! program built with `-lOSMesa -lGLU` runs on glimmer (`LD_LIBRARY_PATH=target/dropin`).
//!
//! Every exported function is a plain Rust function too (the unit tests call them directly).
//! Without a current context GL calls do nothing and return 0 / NULL; no panic crosses the C
//! boundary (see [`current::with_current`]). The image reaches the application's buffer at
//! glFlush / glFinish, as with Mesa llvmpipe.
//!
//! Build the drop-in with `tools/build-dropin.sh` (→ `target/dropin/libOSMesa.so.8`).

//! # Safety
//!
//! The pointer-taking entry points are `unsafe extern "C"`: like any GL, they trust the
//! application that a non-NULL pointer holds the values the call reads or writes. NULL is
//! always checked.

#![allow(non_snake_case)] // the library is named OSMesa, like Mesa's
#![allow(clippy::missing_safety_doc)] // see "Safety" above: the GL contract, for every entry point

pub mod array_fetch;
pub mod client_state;
pub mod convert;
pub mod current;
pub mod gl_arrays;
pub mod gl_clip_planes;
pub mod gl_draw_multi;
pub mod gl_immediate;
pub mod gl_lists;
pub mod gl_pixels;
pub mod gl_query;
pub mod gl_raster_pos;
pub mod gl_secondary_color;
pub mod gl_state;
pub mod gl_tex_coords;
pub mod gl_unsupported;
pub mod os_context;
pub mod osmesa_api;
pub mod pixel_copy;
pub mod proc_table;
pub mod types;
