//! Meshes and material tables for glimmer.
//!
//! Plain data out: every function returns a [`Mesh`] (positions, normals, indices and
//! the primitive type to draw them with). Nothing here depends on the rendering engine.
//!
//! The GLUT solids reproduce freeglut 3.4 (`src/fg_geometry.c`, `src/fg_teapot.c`, the
//! version Debian 12 ships) vertex for vertex: same positions, normals, vertex order,
//! index order and primitive (triangles or triangle strips), computed with the same
//! single-precision operations in the same order. A program that calls `glutSolidSphere`
//! on Mesa and one that draws [`sphere`] through glimmer therefore rasterise the same
//! triangles. `tests/freeglut.rs` checks this against what the real freeglut hands to GL.

mod circle;
mod cone;
mod cube;
mod cylinder;
mod error;
mod icosahedron;
pub mod materials;
mod mesh;
mod obj;
mod plane;
mod sphere;
mod teapot;
mod torus;

pub use cone::cone;
pub use cube::cube;
pub use cylinder::cylinder;
pub use error::MeshError;
pub use icosahedron::icosahedron;
pub use materials::{
    NamedMaterial, TEAPOT_MATERIALS, all_materials, extra_materials, find_material,
};
pub use mesh::{Mesh, MeshPrimitive};
pub use obj::{ObjMaterial, ObjModel, load_obj, ns_to_gl_shininess};
pub use plane::plane;
pub use sphere::sphere;
pub use teapot::{teapot, teapot_with_normal_size};
pub use torus::torus;
