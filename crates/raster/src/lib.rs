//! Rasterization with Mesa llvmpipe's rules.

pub mod fragment_state;
pub mod vertex;

pub use fragment_state::FragmentState;
pub use vertex::RasterVertex;
