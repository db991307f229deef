//! Scene objects to meshes: the built-in shapes with their default parameters, and OBJ
//! files (resolved relative to the scene file, each part with its MTL material).

use std::path::Path;

use anyhow::{Context as _, Result};
use glimmer_mesh::{Mesh, ObjMaterial};

use crate::scene::{ObjectSpec, ShapeKind};

/// Largest slices / stacks / sides / rings / subdivisions accepted.
pub const MAX_TESSELLATION: u32 = 1024;

/// Default shape parameters (GLUT-like sizes that fit a unit-ish view).
pub mod defaults {
    pub const TEAPOT_SIZE: f32 = 1.0;
    pub const CUBE_SIZE: f32 = 1.0;
    pub const PLANE_SIZE: f32 = 2.0;
    pub const PLANE_SUBDIVISIONS: u32 = 16;
    pub const RADIUS: f32 = 1.0;
    pub const SLICES: u32 = 32;
    pub const STACKS: u32 = 16;
    pub const TORUS_INNER: f32 = 0.25;
    pub const TORUS_OUTER: f32 = 0.75;
    pub const TORUS_SIDES: u32 = 16;
    pub const TORUS_RINGS: u32 = 32;
    pub const CONE_BASE: f32 = 1.0;
    pub const HEIGHT: f32 = 2.0;
    pub const CONE_STACKS: u32 = 8;
    pub const CYLINDER_STACKS: u32 = 4;
}

/// One drawable part of an object: its mesh and, for OBJ parts, the MTL material.
pub struct Part {
    pub mesh: Mesh,
    pub material: Option<ObjMaterial>,
}

/// The meshes of one object. Warnings (e.g. a missing MTL file) go to `warnings`.
pub fn build_parts(o: &ObjectSpec, scene_dir: &Path, warnings: &mut Vec<String>) -> Result<Vec<Part>> {
    use defaults::*;
    let mesh = match o.shape {
        ShapeKind::Teapot => glimmer_mesh::teapot(o.size.unwrap_or(TEAPOT_SIZE)),
        ShapeKind::Cube => glimmer_mesh::cube(o.size.unwrap_or(CUBE_SIZE)),
        ShapeKind::Plane => {
            glimmer_mesh::plane(o.size.unwrap_or(PLANE_SIZE), o.subdivisions.unwrap_or(PLANE_SUBDIVISIONS))
        }
        ShapeKind::Sphere => glimmer_mesh::sphere(
            o.radius.unwrap_or(RADIUS),
            o.slices.unwrap_or(SLICES),
            o.stacks.unwrap_or(STACKS).max(2),
        ),
        ShapeKind::Torus => glimmer_mesh::torus(
            o.inner_radius.unwrap_or(TORUS_INNER),
            o.outer_radius.unwrap_or(TORUS_OUTER),
            o.sides.unwrap_or(TORUS_SIDES).max(2),
            o.rings.unwrap_or(TORUS_RINGS).max(2),
        ),
        ShapeKind::Cone => glimmer_mesh::cone(
            o.base.unwrap_or(CONE_BASE),
            o.height.unwrap_or(HEIGHT),
            o.slices.unwrap_or(SLICES),
            o.stacks.unwrap_or(CONE_STACKS),
        ),
        ShapeKind::Cylinder => glimmer_mesh::cylinder(
            o.radius.unwrap_or(RADIUS),
            o.height.unwrap_or(HEIGHT),
            o.slices.unwrap_or(SLICES),
            o.stacks.unwrap_or(CYLINDER_STACKS),
        ),
        ShapeKind::Icosahedron => glimmer_mesh::icosahedron(),
        ShapeKind::Obj => {
            let rel = o.path.as_ref().map(|p| p.get_ref().as_str()).unwrap_or_default();
            return load_obj_parts(&scene_dir.join(rel), warnings);
        }
    };
    Ok(vec![Part { mesh, material: None }])
}

/// Load an OBJ file; a missing file names its path, a broken one its line.
pub fn load_obj_parts(path: &Path, warnings: &mut Vec<String>) -> Result<Vec<Part>> {
    if !path.exists() {
        anyhow::bail!("OBJ file not found: {}", path.display());
    }
    let model = glimmer_mesh::load_obj(path).with_context(|| format!("cannot load OBJ model {}", path.display()))?;
    warnings.extend(model.warnings.iter().map(|w| format!("warning: {w}")));
    let parts: Vec<Part> = model.meshes.into_iter().map(|(mesh, material)| Part { mesh, material }).collect();
    if parts.iter().all(|p| p.mesh.indices.is_empty()) {
        anyhow::bail!("{}: the OBJ file has no faces to draw", path.display());
    }
    Ok(parts)
}
