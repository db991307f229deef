//! glimmer: the OpenGL 1.x fixed-function lighting and shading pipeline on the CPU.
//!
//! ```no_run
//! use glimmer::{Capability, ClearMask, Context, Light, Material, PrimitiveMode};
//! use glimmer::{Face, Vec4};
//!
//! let mut ctx = Context::new(256, 256).unwrap();
//! ctx.enable(Capability::Lighting);
//! ctx.enable(Capability::Light(0));
//! ctx.light(0, Light::Position(Vec4::new(1.0, 1.0, 1.0, 0.0))).unwrap();
//! ctx.material(Face::Front, Material::Diffuse(Vec4::new(0.8, 0.2, 0.2, 1.0))).unwrap();
//! ctx.clear(ClearMask::COLOR_AND_DEPTH);
//! ctx.begin(PrimitiveMode::Triangles);
//! ctx.normal(0.0, 0.0, 1.0);
//! ctx.vertex(-0.5, -0.5, 0.0);
//! ctx.vertex(0.5, -0.5, 0.0);
//! ctx.vertex(0.0, 0.5, 0.0);
//! ctx.end();
//! ctx.write_png("triangle.png".as_ref()).unwrap();
//! ```
//!
//! The pipeline's stages are separate crates, re-exported here: `glimmer_state` (the values),
//! `glimmer_lighting` (§2.14 as pure functions), `glimmer_geometry` (transform, assembly,
//! clipping, facing), `glimmer_raster` (coverage, interpolation, depth, blending) and
//! `glimmer_framebuffer` (buffers and PNG output). [`Context`] ties them together.

mod attrib_stack;
mod capability;
mod clip_planes;
mod color_buffers;
mod command;
mod context;
mod display_lists;
mod enables;
mod execute;
mod fog_state;
mod bitmap_cache;
mod polygon_stipple;
mod raster_pos;
mod get;
mod gl_api;
mod material_flush;
mod pipeline;
mod raster_thread;
mod recent_vertices;
mod vertex_run;
mod server_state;
mod texture_units;
mod typed_api;
mod vertex_batch;
mod vertex_cache;

pub use capability::Capability;
pub use command::ArrayData;
pub use context::Context;
pub use fog_state::fog_param_count;
pub use get::StateValue;
pub use typed_api::{ClearMask, Fog, Light, LightModel, Material, VertexArrays};

pub use glimmer_framebuffer::{Framebuffer, FramebufferError};
pub use glimmer_state::{
    gl, BlendEquation, BlendFactor, ColorControl, ColorMaterialMode, DepthFunc, FogMode, Face, FrontFace, GlError, GlResult, Mat4,
    MatrixMode, PolygonMode, PrimitiveMode, ShadeModel, Vec3, Vec4,
};

pub use glimmer_framebuffer as framebuffer;
pub use glimmer_geometry as geometry;
pub use glimmer_lighting as lighting;
pub use glimmer_raster as raster;
pub use glimmer_state as state;
