//! The four reference scenes of the engine issue, drawn through the Rust API and compared with
//! the same scenes rendered by C programs (conformance/scenes/*.c) through Mesa's OSMesa (llvmpipe).
//! Each test rebuilds and reruns its C program, so the reference is regenerated on every run.

mod support;

use glimmer::{Capability, ClearMask, Context, Face, Light, LightModel, Material, MatrixMode, PrimitiveMode, Vec3, Vec4};
use support::{assert_matches_mesa, glimmer_image, glu_sphere};

fn rgba(r: f32, g: f32, b: f32, a: f32) -> Vec4 {
    Vec4::new(r, g, b, a)
}

#[test]
fn lit_sphere_with_specular() {
    let mut c = Context::new(128, 128).unwrap();
    c.clear_color(0.0, 0.0, 0.0, 1.0);
    c.clear_depth(1.0);
    c.clear(ClearMask::COLOR_AND_DEPTH);
    c.enable(Capability::DepthTest);
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.perspective(30.0, 1.0, 1.0, 10.0);
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    c.light(0, Light::Ambient(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.light(0, Light::Diffuse(Vec4::ONE)).unwrap();
    c.light(0, Light::Specular(Vec4::ONE)).unwrap();
    c.light(0, Light::Position(rgba(1.0, 1.0, 2.0, 0.0))).unwrap();
    c.enable(Capability::Light(0));
    c.enable(Capability::Lighting);
    let both = Face::FrontAndBack;
    c.material(both, Material::Ambient(rgba(0.1, 0.1, 0.1, 1.0))).unwrap();
    c.material(both, Material::Diffuse(rgba(0.8, 0.3, 0.2, 1.0))).unwrap();
    c.material(both, Material::Specular(rgba(0.9, 0.9, 0.9, 1.0))).unwrap();
    c.material(both, Material::Emission(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.material(both, Material::Shininess(40.0)).unwrap();
    c.translate(0.0, 0.0, -4.0);
    glu_sphere(&mut c, 1.0, 32, 24);
    let image = glimmer_image(&mut c);
    // The highlight is there: some pixel is near white (specular 0.9 · white light on top of the diffuse).
    assert!(image.rgba.chunks_exact(4).any(|p| p[0] > 240 && p[1] > 220 && p[2] > 220));
    assert_matches_mesa("lit_sphere", &image);
}

#[test]
fn red_surface_under_blue_light_is_black() {
    let mut c = Context::new(96, 96).unwrap();
    c.clear_color(0.25, 0.25, 0.25, 1.0);
    c.clear(ClearMask::COLOR_AND_DEPTH);
    c.enable(Capability::DepthTest);
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0).unwrap();
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    let blue = rgba(0.0, 0.0, 1.0, 1.0);
    c.light(0, Light::Ambient(blue)).unwrap();
    c.light(0, Light::Diffuse(blue)).unwrap();
    c.light(0, Light::Specular(blue)).unwrap();
    c.light(0, Light::Position(rgba(0.3, 0.5, 1.0, 0.0))).unwrap();
    c.enable(Capability::Light(0));
    c.light_model(LightModel::Ambient(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.enable(Capability::Lighting);
    let red = rgba(1.0, 0.0, 0.0, 1.0);
    let both = Face::FrontAndBack;
    c.material(both, Material::Ambient(red)).unwrap();
    c.material(both, Material::Diffuse(red)).unwrap();
    c.material(both, Material::Specular(red)).unwrap();
    c.material(both, Material::Shininess(10.0)).unwrap();
    c.material(both, Material::Emission(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.begin(PrimitiveMode::Quads);
    c.normal(0.0, 0.0, 1.0);
    for (x, y) in [(-0.9, -0.9), (0.1, -0.9), (0.1, 0.1), (-0.9, 0.1)] {
        c.vertex(x, y, 0.0);
    }
    c.end();
    c.translate(0.45, 0.45, 0.0);
    glu_sphere(&mut c, 0.45, 16, 12);
    let image = glimmer_image(&mut c);
    // Every term multiplies a red material by a blue light: (1,0,0)·(0,0,1) = 0, so lit pixels are black.
    let black = image.rgba.chunks_exact(4).filter(|p| p[..3] == [0, 0, 0]).count();
    let grey = image.rgba.chunks_exact(4).filter(|p| p[..3] == [64, 64, 64]).count();
    assert_eq!(black + grey, 96 * 96, "only black surfaces and the grey (0.25·255 = 63.75 → 64) background");
    assert!(black > 96 * 96 / 5);
    assert_matches_mesa("red_in_blue", &image);
}

#[test]
fn emissive_surfaces_without_any_light() {
    let mut c = Context::new(128, 96).unwrap();
    c.clear_color(0.0, 0.0, 0.05, 1.0);
    c.clear(ClearMask::COLOR_AND_DEPTH);
    c.enable(Capability::DepthTest);
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.ortho(-4.0, 4.0, -3.0, 3.0, -5.0, 5.0).unwrap();
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    c.enable(Capability::Lighting);
    let both = Face::FrontAndBack;
    let sphere = |c: &mut Context, at: Vec3| {
        c.push_matrix().unwrap();
        c.translate(at.x, at.y, at.z);
        glu_sphere(c, 1.0, 20, 14);
        c.pop_matrix().unwrap();
    };
    c.material(both, Material::Emission(rgba(0.9, 0.1, 0.1, 1.0))).unwrap();
    c.material(both, Material::Ambient(rgba(0.5, 0.5, 0.5, 1.0))).unwrap();
    sphere(&mut c, Vec3::new(-2.5, 1.0, 0.0));
    c.material(both, Material::Emission(rgba(0.1, 0.8, 0.2, 1.0))).unwrap();
    c.material(both, Material::Ambient(rgba(1.0, 0.0, 1.0, 1.0))).unwrap();
    sphere(&mut c, Vec3::new(0.0, 1.0, 0.0));
    c.material(both, Material::Emission(rgba(0.2, 0.3, 0.9, 1.0))).unwrap();
    c.material(both, Material::Ambient(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.material(both, Material::Specular(Vec4::ONE)).unwrap();
    c.material(both, Material::Shininess(50.0)).unwrap();
    sphere(&mut c, Vec3::new(2.5, 1.0, 0.0));
    c.material(both, Material::Emission(rgba(0.6, 0.5, 0.0, 1.0))).unwrap();
    c.material(both, Material::Ambient(rgba(0.2, 0.2, 0.2, 1.0))).unwrap();
    c.material(both, Material::Diffuse(rgba(0.8, 0.8, 0.8, 0.5))).unwrap();
    c.push_matrix().unwrap();
    c.translate(0.0, -1.8, 0.0);
    c.begin(PrimitiveMode::Quads);
    c.normal(0.0, 0.0, 1.0);
    for (x, y) in [(-3.5, -0.8), (3.5, -0.8), (3.5, 0.8), (-3.5, 0.8)] {
        c.vertex(x, y, 0.0);
    }
    c.end();
    c.pop_matrix().unwrap();
    let image = glimmer_image(&mut c);
    // With no light, colour = emission + ambient·scene ambient (0.2), alpha = diffuse alpha:
    // the left sphere is (0.9 + 0.5·0.2, 0.1 + 0.5·0.2, 0.1 + 0.5·0.2) = (1.0, 0.2, 0.2), alpha from the
    // default diffuse (…, 1.0): 0.2·255 = 51 → (255, 51, 51, 255).
    let centre_left = ((96 - 1 - 72) * 128 + 24) * 4; // window (24, 72): the left sphere's centre
    assert_eq!(&image.rgba[centre_left..centre_left + 4], &[255, 51, 51, 255]);
    assert_matches_mesa("emissive_night", &image);
}

#[test]
fn spot_light_on_a_tessellated_floor() {
    let mut c = Context::new(160, 120).unwrap();
    c.clear_color(0.05, 0.05, 0.1, 1.0);
    c.clear(ClearMask::COLOR_AND_DEPTH);
    c.enable(Capability::DepthTest);
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.perspective(45.0, 160.0 / 120.0, 0.5, 20.0);
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    c.look_at(Vec3::new(0.0, 3.0, 5.0), Vec3::ZERO, Vec3::Y);
    c.light(0, Light::Ambient(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.light(0, Light::Diffuse(rgba(1.0, 0.95, 0.8, 1.0))).unwrap();
    c.light(0, Light::Specular(Vec4::ONE)).unwrap();
    c.light(0, Light::Position(rgba(0.5, 2.5, 0.5, 1.0))).unwrap();
    c.light(0, Light::SpotDirection(Vec3::new(-0.2, -1.0, -0.1))).unwrap();
    c.light(0, Light::SpotExponent(8.0)).unwrap();
    c.light(0, Light::SpotCutoff(35.0)).unwrap();
    c.light(0, Light::ConstantAttenuation(1.0)).unwrap();
    c.light(0, Light::LinearAttenuation(0.1)).unwrap();
    c.light(0, Light::QuadraticAttenuation(0.02)).unwrap();
    c.enable(Capability::Light(0));
    c.enable(Capability::Lighting);
    c.light_model(LightModel::Ambient(rgba(0.1, 0.1, 0.1, 1.0))).unwrap();
    let both = Face::FrontAndBack;
    c.material(both, Material::Ambient(rgba(0.3, 0.3, 0.3, 1.0))).unwrap();
    c.material(both, Material::Diffuse(rgba(0.6, 0.7, 0.6, 1.0))).unwrap();
    c.material(both, Material::Specular(rgba(0.4, 0.4, 0.4, 1.0))).unwrap();
    c.material(both, Material::Emission(rgba(0.0, 0.0, 0.0, 1.0))).unwrap();
    c.material(both, Material::Shininess(20.0)).unwrap();
    c.normal(0.0, 1.0, 0.0);
    c.begin(PrimitiveMode::Quads);
    let n = 32;
    for j in 0..n {
        for i in 0..n {
            let xa = -3.0 + 6.0 * i as f32 / n as f32;
            let xb = -3.0 + 6.0 * (i + 1) as f32 / n as f32;
            let za = -3.0 + 6.0 * j as f32 / n as f32;
            let zb = -3.0 + 6.0 * (j + 1) as f32 / n as f32;
            for (x, z) in [(xa, za), (xa, zb), (xb, zb), (xb, za)] {
                c.vertex(x, 0.0, z);
            }
        }
    }
    c.end();
    let image = glimmer_image(&mut c);
    assert_matches_mesa("spot_floor", &image);
}
