//! Rasterization with Mesa llvmpipe's rules: triangles, lines and points, depth test,
//! colour sum, blending and colour mask, into a [`Framebuffer`].
//!
//! Everything runs in llvmpipe's rasterizer space, whose y axis points down:
//! `y_rast = height − y_gl`. Mesa renders OSMesa's (window-system) framebuffer Y-flipped
//! like this and sets the gallium rasterizer's `bottom_edge_rule`; see [`fixed`].
//!
//! Commands are recorded into a [`Scene`], set up once each, binned into 64×64 tiles and
//! rasterized tile-parallel; every tile runs its commands in submission order, so the
//! image does not depend on the thread count.

// Index loops over the structure-of-arrays span buffers read more clearly than zipped
// iterators; the line setup keeps llvmpipe's decision ladder (some branches coincide).
#![allow(clippy::needless_range_loop, clippy::if_same_then_else, clippy::manual_range_contains)]
// Ops live in one Vec; boxing the large variant would allocate per primitive.
#![allow(clippy::large_enum_variant)]

mod bins;
mod fixed;
mod fragment;
pub mod fragment_state;
mod interp;
mod prim;
mod scene;
mod setup_line;
mod setup_point;
mod setup_tri;
mod span;
pub mod vertex;

pub use fragment::{color_to_unorm8, depth_to_unorm};
pub use fragment_state::FragmentState;
pub use glimmer_framebuffer::Framebuffer;
pub use scene::Scene;
pub use vertex::RasterVertex;
