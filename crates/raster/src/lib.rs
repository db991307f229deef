//! Rasterization with Mesa llvmpipe's rules: triangles, lines and points, depth test,
//! colour sum, blending and colour mask, into a [`Framebuffer`].
//!
//! Everything runs in llvmpipe's rasterizer space, whose y axis points down from the top
//! row. Mesa renders OSMesa's (window-system) framebuffer Y-flipped like this and sets the
//! gallium rasterizer's `bottom_edge_rule`; see fixed.rs. [`RasterVertex`] positions arrive
//! already in this orientation (geometry's viewport transform produces them the way Mesa's
//! does; [`RasterVertex::from_gl_window`] converts GL window coordinates).
//!
//! Commands are recorded into a [`Scene`], set up once each (in chunks, as they arrive),
//! binned into tiles (64 rows by up to 1024 columns) and rasterized by bands of tiles in
//! parallel — on rayon's pool ([`Scene::render`]), or chunk after chunk by whichever threads
//! are free ([`BandPipeline`]); every tile runs its commands in submission order, so the image
//! does not depend on the thread count.
//! On x86-64 with AVX2 and FMA the fragment stage runs 8 pixels at a time (avx2_fragment.rs),
//! and 16 at a time with AVX-512 (avx512_fragment.rs, small triangles in avx512_block.rs), with
//! the same arithmetic as the portable one.
//!
//! Mesa llvmpipe (22.3) rules reproduced here, each checked bit for bit against OSMesa in
//! tests/mesa_compare.rs:
//! - Coverage (fixed.rs, setup_tri.rs): x, y snapped to 1/256 pixel after −½, 64-bit edge
//!   functions; in GL window coordinates pixel centres on left and bottom edges are inside,
//!   on right and top edges outside.
//! - Lines (setup_line.rs): llvmpipe's diamond-exit parallelogram, width rounded to an integer.
//! - Points (setup_point.rs): GL legacy squares of round(size) pixels; size 1 covers pixel
//!   (floor x, floor y).
//! - Attributes (interp.rs): plane equations relative to vertex 0 in f32, colours
//!   perspective-correct (c·w planes divided by interpolated w), depth linear; evaluated at
//!   pixel centres with fused multiply-adds `fma(dady, y, fma(dadx, x, a0))`.
//! - Fragments (fragment.rs): colour → unorm8 by round-to-nearest-even of c·255, Z24 =
//!   trunc(z·(2^24−1)), Z16 = round(z·65535); blending in 8-bit with round(a·b/255) products
//!   and saturating adds; clears like util_pack_z (Z24 truncates, Z16 rounds).

// Index loops over the structure-of-arrays span buffers read more clearly than zipped
// iterators; the line setup keeps llvmpipe's decision ladder (some branches coincide).
#![allow(clippy::needless_range_loop, clippy::if_same_then_else, clippy::manual_range_contains)]
// Ops live in one Vec; boxing the large variant would allocate per primitive.
#![allow(clippy::large_enum_variant)]

#[cfg(target_arch = "x86_64")]
mod avx2_fragment;
#[cfg(target_arch = "x86_64")]
mod avx512_block;
#[cfg(target_arch = "x86_64")]
mod avx512_fragment;
mod band_pipeline;
mod bins;
mod command;
mod fixed;
mod fragment;
pub mod fragment_state;
mod interp;
mod prim;
mod scene;
mod setup_line;
mod setup_point;
mod setup_tri;
#[cfg(target_arch = "x86_64")]
mod small_block;
mod span;
#[cfg(test)]
mod test_rng;
pub mod vertex;

pub use fragment::{color_to_unorm8, depth_to_unorm};
pub use fragment_state::{Blend, Fog, FragmentState, ScissorBox, polygon_offset_units};
pub use glimmer_framebuffer::Framebuffer;
pub use scene::{Scene, SceneDraw};
pub use setup_tri::snapped_area2;
pub use band_pipeline::{BandPipeline, RowCopy};
pub use vertex::RasterVertex;
