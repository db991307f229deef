//! OpenGL 1.x fixed-function state with the defaults of GL 2.1 Table 2.10.
//!
//! This crate is the shared vocabulary of the glimmer pipeline: every later stage
//! (lighting, geometry, raster) reads these plain value types, none of them writes back.
//! The types here hold *validated* state; the `params` modules turn GL-style
//! `(pname, &[values])` calls into state changes or [`GlError`]s exactly as GL does.

pub mod color;
pub mod color_material;
pub mod enums;
pub mod error;
pub mod gl;
pub mod light;
pub mod light_model;
pub mod lighting_state;
pub mod material;
pub mod matrix_stack;

pub use color::VertexColors;
pub use color_material::ColorMaterial;
pub use enums::*;
pub use error::{GlError, GlResult};
pub use glam::{Mat3, Mat4, Vec3, Vec4};
pub use light::{Light, MAX_LIGHTS};
pub use light_model::LightModel;
pub use lighting_state::LightingState;
pub use material::Material;
pub use matrix_stack::MatrixStack;
