#![allow(dead_code)]
use glimmer_state::{LightingState, Vec3, Vec4, VertexColors};

pub const BLACK: Vec4 = Vec4::new(0.0, 0.0, 0.0, 1.0);

/// Lighting on, every colour source black (scene ambient, material ambient/diffuse), light 0
/// enabled with its defaults: tests switch on exactly the term they check.
pub fn dark_state() -> LightingState {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.model.ambient = BLACK;
    for m in [&mut s.front, &mut s.back] {
        m.ambient = BLACK;
        m.diffuse = BLACK;
        m.specular = BLACK;
        m.emission = BLACK;
    }
    s.lights[0].enabled = true;
    s
}

pub fn rgba(r: f32, g: f32, b: f32, a: f32) -> Vec4 {
    Vec4::new(r, g, b, a)
}

pub fn v3(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

pub fn point(x: f32, y: f32, z: f32) -> Vec4 {
    Vec4::new(x, y, z, 1.0)
}

pub fn assert_close(actual: Vec4, expected: Vec4, tol: f32) {
    assert!(
        (actual - expected).abs().max_element() <= tol,
        "got {actual:?}, expected {expected:?} (tol {tol})"
    );
}

pub fn assert_close3(actual: Vec3, expected: Vec3, tol: f32) {
    assert!(
        (actual - expected).abs().max_element() <= tol,
        "got {actual:?}, expected {expected:?} (tol {tol})"
    );
}

/// Light one vertex through both paths (scalar reference and batch) and check they agree.
pub fn lit(state: &LightingState, eye: Vec4, n: Vec3, color: Vec4) -> VertexColors {
    let scalar = glimmer_lighting::light_vertex(state, eye, n, color);
    let setup = glimmer_lighting::LightingSetup::new(state);
    let mut out = [VertexColors::default()];
    assert_eq!(
        glimmer_lighting::light_vertices(&setup, &[eye], &[n], &[color], &mut out),
        1
    );
    for (a, b) in [
        (scalar.front_primary, out[0].front_primary),
        (scalar.front_secondary, out[0].front_secondary),
        (scalar.back_primary, out[0].back_primary),
        (scalar.back_secondary, out[0].back_secondary),
    ] {
        assert_close(b, a, 1e-6);
    }
    scalar
}
