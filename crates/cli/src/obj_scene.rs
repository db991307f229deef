//! Rendering a bare OBJ model: the model's own MTL materials, a camera framed on its
//! bounds, a headlight (LIGHT0, attached to the camera) and a key light (LIGHT1, from the
//! upper left, attached to the world).

use std::path::Path;

use anyhow::Result;
use glimmer::Vec3;
use toml::Spanned;

use crate::render::{DrawPart, Prepared};
use crate::scene::{Camera, Image, LightSpec, ObjectSpec, Perspective, Rgba, Scene, ShapeKind};
use crate::shapes::load_obj_parts;

pub const OBJ_IMAGE_SIDE: u32 = 512;
const FOVY: f32 = 30.0;

/// The look-at and perspective that frame a bounding box (lo, hi).
pub fn framing_camera(lo: Vec3, hi: Vec3) -> Camera {
    let center = (lo + hi) * 0.5;
    let radius = ((hi - lo).length() * 0.5).max(1e-3);
    // The bounding sphere fits in the vertical field of view, with a 5 % margin.
    let distance = radius / (FOVY.to_radians() * 0.5).sin() * 1.05;
    let eye = center + Vec3::new(0.45, 0.35, 1.0).normalize() * distance;
    Camera {
        eye: Some(eye.to_array()),
        center: Some(center.to_array()),
        up: Some([0.0, 1.0, 0.0]),
        perspective: Some(Perspective {
            fovy: FOVY,
            near: (distance - radius * 1.1).max(distance * 0.01),
            far: distance + radius * 1.1,
            aspect: None,
        }),
        ortho: None,
    }
}

/// The scene used for `glimmer render MODEL.obj`, with the model already loaded.
pub fn prepare_obj(path: &Path) -> Result<Prepared> {
    let mut warnings = Vec::new();
    let parts = load_obj_parts(path, &mut warnings)?;
    let mut lo = Vec3::splat(f32::INFINITY);
    let mut hi = Vec3::splat(f32::NEG_INFINITY);
    for p in &parts {
        for v in &p.mesh.positions {
            let v = Vec3::from(*v);
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() || !hi.is_finite() {
        anyhow::bail!("{}: the model has no finite vertex positions", path.display());
    }
    let mut headlight = LightSpec::new();
    headlight.index = Some(0);
    headlight.attached = Some(Spanned::new(0..0, "camera".to_string()));
    headlight.position = Some([0.0, 0.0, 1.0, 0.0]);
    headlight.diffuse = Some(Rgba([0.55, 0.55, 0.55, 1.0]));
    headlight.specular = Some(Rgba([0.3, 0.3, 0.3, 1.0]));
    let mut key = LightSpec::new();
    key.index = Some(1);
    key.position = Some([-1.0, 1.5, 1.0, 0.0]);
    key.diffuse = Some(Rgba([0.6, 0.6, 0.6, 1.0]));
    key.specular = Some(Rgba([0.8, 0.8, 0.8, 1.0]));

    let mut object = ObjectSpec::new(ShapeKind::Obj);
    object.name = Some("model".to_string());
    object.path = Some(Spanned::new(0..0, path.to_string_lossy().into_owned()));
    let scene = Scene {
        image: Image { width: OBJ_IMAGE_SIDE, height: OBJ_IMAGE_SIDE, clear_color: Rgba([0.08, 0.08, 0.1, 1.0]) },
        camera: framing_camera(lo, hi),
        lights: vec![headlight, key],
        objects: vec![object],
        ..Scene::default()
    };
    let parts: Vec<DrawPart> = parts.iter().map(DrawPart::from_part).collect();
    Ok(Prepared { scene, objects: vec![std::rc::Rc::new(parts)], warnings })
}
