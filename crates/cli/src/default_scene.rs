//! The built-in default scene: the Red Book's teapots.c gallery of 24 materials.
//!
//! teapots.c: 500×600 window; LIGHT0 ambient (0,0,0,1), diffuse (1,1,1,1), position
//! (0,3,3,0) set while the modelview is the identity (so the light is fixed to the eye);
//! LIGHT_MODEL_AMBIENT (0.2,0.2,0.2,1), LOCAL_VIEWER 0; glFrontFace(GL_CW); NORMALIZE;
//! glOrtho(0, 16, 0, 16·h/w, −10, 10); one glutSolidTeapot(1.0) per material, translated
//! to (x, y, 0) with x ∈ {2, 6, 10, 14} (gems, metals, plastics, rubbers) and
//! y ∈ {17, 14, …, 2} top to bottom. GL_SHININESS is the table's shine·128.

use toml::Spanned;

use crate::scene::{
    Camera, Image, LightModelSpec, LightSpec, MaterialSpec, ObjectSpec, Ortho, Rgba, Scene, ShapeKind, Transform,
};

pub const GALLERY_WIDTH: u32 = 500;
pub const GALLERY_HEIGHT: u32 = 600;

/// The (x, y) of teapot `i` in teapots.c's order (column by column, top to bottom).
pub fn gallery_position(i: usize) -> (f32, f32) {
    let column = (i / 6) as f32;
    let row = (i % 6) as f32;
    (2.0 + 4.0 * column, 17.0 - 3.0 * row)
}

pub fn teapot_gallery() -> Scene {
    let objects = glimmer_mesh::TEAPOT_MATERIALS
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let (x, y) = gallery_position(i);
            let mut o = ObjectSpec::new(ShapeKind::Teapot);
            o.name = Some(m.name.to_string());
            o.size = Some(1.0);
            o.transform = Transform { translate: Some([x, y, 0.0]), rotate: None, scale: None };
            o.material = Some(Spanned::new(0..0, MaterialSpec::Preset(m.name.to_string())));
            o
        })
        .collect();
    let mut light = LightSpec::new();
    light.index = Some(0);
    light.attached = Some(Spanned::new(0..0, "camera".to_string()));
    light.ambient = Some(Rgba([0.0, 0.0, 0.0, 1.0]));
    light.diffuse = Some(Rgba([1.0, 1.0, 1.0, 1.0]));
    light.position = Some([0.0, 3.0, 3.0, 0.0]);
    Scene {
        image: Image { width: GALLERY_WIDTH, height: GALLERY_HEIGHT, clear_color: Rgba([0.0, 0.0, 0.0, 1.0]) },
        camera: Camera {
            ortho: Some(Ortho { left: 0.0, right: 16.0, bottom: 0.0, top: None, near: -10.0, far: 10.0 }),
            ..Camera::default()
        },
        normalize: true,
        light_model: LightModelSpec {
            ambient: Some(Rgba([0.2, 0.2, 0.2, 1.0])),
            local_viewer: Some(false),
            two_side: None,
            color_control: None,
        },
        lights: vec![light],
        objects,
        ..Scene::default()
    }
}
