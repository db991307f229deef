//! The `glimmer` command: scene files and OBJ models to PNG images and animations, the
//! teapot gallery, and `explain`, which shows the lighting equation behind one pixel.
//!
//! The library half exists so the tests can reach the scene format and the CPU re-run of
//! `explain`; the binary is `src/main.rs`.

pub mod animation;
pub mod cli;
pub mod default_scene;
pub mod explain;
pub mod gl_trace;
pub mod material;
pub mod obj_scene;
pub mod output;
pub mod render;
pub mod scene;
pub mod shapes;
