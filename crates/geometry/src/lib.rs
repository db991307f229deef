//! Geometry: the stage between lighting and rasterization.
//!
//! Vertex transform (§2.11), primitive assembly (§2.6.1), clipping (§2.12, §2.14.8),
//! perspective division and the viewport transform (§2.11.1), facing (§2.14.1, eq. 2.6),
//! culling (§3.5.1), polygon mode (§3.5.4) and flat shading (§2.14.7). It emits
//! window-space points, lines and triangles into a [`PrimitiveSink`].
//!
//! Where the spec leaves a choice, this crate follows Mesa llvmpipe (Gallium draw module,
//! Mesa 22.3): the triangle decomposition of every mode, the order of the vertices inside
//! each emitted triangle (it decides rounding in interpolation), the clipper's interpolation
//! parameter, and what happens to zero-area triangles.
//!
//! Notes for callers:
//! - `indices: None` means a non-indexed draw (glBegin/glEnd, glDrawArrays). Mesa splits
//!   smooth non-indexed GL_QUADS differently from indexed ones (see `draw`), and it replays
//!   display lists as indexed draws: pass identity indices when replaying a display list.
//! - Reuse a [`DrawScratch`] with [`draw_with_scratch`] to avoid two allocations per call.
//! - Window positions handed to the sink are in rasterizer orientation: y measured down
//!   from the top of the framebuffer (`Viewport::framebuffer_height`), computed with Mesa
//!   llvmpipe's flipped viewport transform (see `Viewport::scale_translate`). Facing is still
//!   defined in GL terms (counter-clockwise in GL window coordinates is positive area).
//! - Zero-area triangles reach the sink in FILL mode (they must rasterize to nothing).

pub mod assembly;
pub mod clip;
pub mod draw;
pub mod facing;
pub mod line_stipple;
pub mod primitive_state;
pub mod sink;
pub mod transform;
pub mod viewport;

pub use assembly::{Assembled, assemble, assemble_quad_strip_unclipped, assemble_quads_split_02};
pub use draw::{DrawScratch, draw, draw_prepared, draw_with_scratch};
pub use line_stipple::LineStipple;
pub use primitive_state::PrimitiveState;
pub use sink::{DrawSink, PrimitiveSink};
pub use transform::{NormalTransform, transform_positions};
pub use viewport::Viewport;
