//! OpenGL 1.x fixed-function state with the defaults of GL 2.1 Table 2.10.
//!
//! This crate is the shared vocabulary of the glimmer pipeline: every later stage
//! (lighting, geometry, raster) reads these plain value types, none of them writes back.
//! The types here hold *validated* state; the `*_params` modules turn GL-style
//! `(pname, &[values])` calls into state changes or [`GlError`]s exactly as GL does (and, where
//! the spec leaves room or Mesa llvmpipe differs on an error, as Mesa 22.3.6 does — each such
//! place says so), and `matrix_builders` builds the glFrustum/glOrtho/glRotate/... and
//! gluPerspective/gluLookAt matrices with Mesa's and GLU's arithmetic.

pub mod clip_planes;
pub mod color;
pub mod color_material;
pub mod color_material_params;
pub mod dp3;
pub mod enums;
pub mod gallivm;
pub mod error;
pub mod gl;
pub mod int_conversion;
pub mod light;
pub mod light_model;
pub mod light_model_params;
pub mod light_params;
pub mod lighting_state;
pub mod material;
pub mod material_params;
pub mod matrix_builders;
pub mod matrix_stack;
pub mod mesa_matrix;
pub mod mesa_transform;

pub use clip_planes::{plane_times_matrix, MAX_CLIP_PLANES, UserClipPlanes};
pub use color::VertexColors;
pub use color_material::ColorMaterial;
pub use dp3::{dp3, normalize_dp3};
pub use enums::*;
pub use error::{GlError, GlResult};
pub use glam::{DVec3, Mat3, Mat4, Vec3, Vec4};
pub use light::{Light, MAX_LIGHTS};
pub use light_model::LightModel;
pub use light_model_params::{light_model_param_count, LightModelParam};
pub use light_params::{light_index, light_param_count, LightParam, MAX_SPOT_EXPONENT};
pub use lighting_state::LightingState;
pub use material::Material;
pub use material_params::{
    get_material_fv, get_material_iv, material_param_count, set_material, set_material_f, set_material_f_like_mesa,
    set_material_fv, set_material_fv_except_tracked, set_material_iv_except_tracked, set_material_i, set_material_i_like_mesa, set_material_iv,
    MaterialParam, MAX_SHININESS,
};
pub use matrix_stack::MatrixStack;
