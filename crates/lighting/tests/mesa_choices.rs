//! Mesa llvmpipe's answers where the spec leaves a choice (or where we checked our reading of
//! the spec against it). Every expected value here was measured with OSMesa (Mesa 22.3.6
//! llvmpipe, Debian 12) into a GL_FLOAT colour buffer, by drawing a flat-shaded triangle whose
//! provoking vertex is the vertex under test (programs: see the lighting crate report).

mod common;
use common::*;
use glimmer_lighting::{explain, light_vertex};
use glimmer_state::{ColorControl, ColorMaterialMode, Face, LightingState, Vec3, Vec4};

#[test]
fn mesa_spot_cutoff_equality_is_outside() {
    // Directional light (0,0,1,0), spot direction (0,0,−1), cutoff 0: x = 1 = cos 0.
    // Spec (x ≥ cos): spot = 1 → 0.8. Mesa llvmpipe (x > cos): 0. OSMesa: 0.000000.
    let mut s = dark_state();
    s.front.diffuse = rgba(0.8, 0.8, 0.8, 1.0);
    s.lights[0].spot_cutoff = 0.0;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_eq!(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0));
    // Cutoff 1°: inside. OSMesa: 0.800000.
    s.lights[0].spot_cutoff = 1.0;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.8, 0.8, 0.8, 1.0), 1e-6);
}

#[test]
fn mesa_separate_specular_values() {
    // Directional (0,3,4,0), scm = (1, 0.5, 0.25), shininess 10, dcm = 0 with alpha 0.5.
    // OSMesa (SEPARATE_SPECULAR_COLOR, primary black): 0.590490 0.295245 0.147623 0.5.
    let mut s = dark_state();
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    s.front.diffuse = rgba(0.0, 0.0, 0.0, 0.5);
    s.front.specular = rgba(1.0, 0.5, 0.25, 0.3);
    s.front.shininess = 10.0;
    s.model.color_control = ColorControl::SeparateSpecularColor;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 0.5), 0.0);
    assert_close(
        c.front_secondary,
        rgba(0.590490, 0.295245, 0.147623, 1.0),
        2e-6,
    );
}

#[test]
fn mesa_local_viewer_values() {
    // Positional light (1, 0.5, 0.5, 1), vertex (0.5, 0.5, −0.5), n = +z, white specular, srm 20.
    // Non-local: VP̂ = (0.5, 0, 1)/√1.25, ĥ ∝ VP̂ + z, n·ĥ = 0.97325, ^20 = 0.58141.
    // Local: ĥ ∝ VP̂ + normalize(−V), n·ĥ = 0.92780, ^20 = 0.22338.
    // OSMesa: 0.581407 and 0.223383.
    let mut s = dark_state();
    s.lights[0].position = rgba(1.0, 0.5, 0.5, 1.0);
    s.front.specular = Vec4::ONE;
    s.front.shininess = 20.0;
    let v = point(0.5, 0.5, -0.5);
    assert_close(
        lit(&s, v, Vec3::Z, Vec4::ONE).front_primary,
        rgba(0.581407, 0.581407, 0.581407, 1.0),
        3e-6,
    );
    s.model.local_viewer = true;
    assert_close(
        lit(&s, v, Vec3::Z, Vec4::ONE).front_primary,
        rgba(0.223383, 0.223383, 0.223383, 1.0),
        3e-6,
    );
}

#[test]
fn mesa_one_sided_back_lit_keeps_only_the_ambient_term() {
    // n = −z, light from +z, light ambient 0.5, acm 1, white specular with srm 0:
    // one-sided → 0.5 (no diffuse, no specular). OSMesa: 0.500000.
    let mut s = dark_state();
    s.lights[0].ambient = rgba(0.5, 0.5, 0.5, 1.0);
    s.front.ambient = Vec4::ONE;
    s.front.specular = Vec4::ONE;
    let c = lit(&s, point(0.0, 0.5, -0.5), -Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.5, 0.5, 0.5, 1.0), 1e-6);
}

#[test]
fn mesa_color_material_emission_keeps_material_alpha() {
    // COLOR_MATERIAL(FRONT, EMISSION), colour (0.5, 0.7, 0.9, 0.4), dcm = (0,0,0,1):
    // OSMesa: 0.5 0.7 0.9 1.0.
    let mut s = dark_state();
    s.color_material.enabled = true;
    s.color_material.face = Face::Front;
    s.color_material.mode = ColorMaterialMode::Emission;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, rgba(0.5, 0.7, 0.9, 0.4));
    assert_close(c.front_primary, rgba(0.5, 0.7, 0.9, 1.0), 1e-6);
}

#[test]
fn mesa_vertex_w_is_divided_out_unlike_mesa() {
    // Light (0, 0.5, 1.5, 1) with k = (1, 0.5, 0.25), vertex (0, 1, −1, 2) ≡ (0, 0.5, −0.5).
    // §2.14.1 (homogeneous points): d = 2, att = 1/3, n·VP̂ = 1 → 1/3. We follow the spec.
    // Mesa llvmpipe ignores the vertex w (it uses V.xyz = (0, 1, −1)): OSMesa gives 0.251447.
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    s.lights[0].position = rgba(0.0, 0.5, 1.5, 1.0);
    s.lights[0].linear_attenuation = 0.5;
    s.lights[0].quadratic_attenuation = 0.25;
    let c = light_vertex(&s, rgba(0.0, 1.0, -1.0, 2.0), Vec3::Z, Vec4::ONE);
    let third = 1.0 / 3.0;
    assert_close(c.front_primary, rgba(third, third, third, 1.0), 1e-6);
}

#[test]
fn mesa_back_color_material_is_per_spec_not_mesa_bug() {
    // Two-sided, COLOR_MATERIAL(BACK, DIFFUSE), colour (0.5, 0.7, 0.9, 0.4), back face lit
    // head-on by a white light: the spec gives (0.5, 0.7, 0.9, 0.4). Mesa 22.3.6 llvmpipe gives
    // (0.5, 1.0, 1.0, 0.4): its vertex program computes only the red channel of a back-face
    // per-vertex light product (a write-mask bug) and the rest is garbage. We follow the spec.
    let mut s = dark_state();
    s.model.two_side = true;
    s.color_material.enabled = true;
    s.color_material.face = Face::Back;
    s.color_material.mode = ColorMaterialMode::Diffuse;
    let c = lit(
        &s,
        point(0.0, 0.5, -0.5),
        -Vec3::Z,
        rgba(0.5, 0.7, 0.9, 0.4),
    );
    assert_close(c.back_primary, rgba(0.5, 0.7, 0.9, 0.4), 1e-6);
}

/// Three lights (a directional spot, an attenuated positional spot, a plain positional light),
/// two-sided, distinct front/back materials.
fn mesa_scene(local_viewer: bool, separate: bool) -> LightingState {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.model.ambient = rgba(0.1, 0.15, 0.2, 1.0);
    s.model.two_side = true;
    s.model.local_viewer = local_viewer;
    s.model.color_control = if separate {
        ColorControl::SeparateSpecularColor
    } else {
        ColorControl::SingleColor
    };
    let l = &mut s.lights[0];
    l.enabled = true;
    l.position = rgba(0.2, 0.3, 1.0, 0.0);
    l.diffuse = rgba(0.6, 0.5, 0.4, 1.0);
    l.specular = rgba(0.5, 0.5, 0.5, 1.0);
    l.ambient = rgba(0.05, 0.02, 0.01, 1.0);
    l.spot_direction = v3(-0.2, -0.3, -1.05);
    l.spot_cutoff = 20.0;
    l.spot_exponent = 3.0;
    let l = &mut s.lights[2];
    l.enabled = true;
    l.position = rgba(1.0, 2.0, 1.0, 1.0);
    l.diffuse = rgba(0.3, 0.6, 0.9, 1.0);
    l.specular = rgba(0.8, 0.7, 0.6, 1.0);
    l.ambient = rgba(0.1, 0.1, 0.1, 1.0);
    l.spot_direction = v3(-1.0, -2.0, -2.0);
    l.spot_cutoff = 60.0;
    l.spot_exponent = 5.0;
    l.constant_attenuation = 0.5;
    l.linear_attenuation = 0.2;
    l.quadratic_attenuation = 0.1;
    let l = &mut s.lights[5];
    l.enabled = true;
    l.position = rgba(-2.0, -1.0, 0.5, 1.0);
    l.diffuse = rgba(0.4, 0.2, 0.2, 1.0);
    l.specular = rgba(0.3, 0.3, 0.9, 1.0);
    s.front.ambient = rgba(0.3, 0.2, 0.1, 1.0);
    s.front.diffuse = rgba(0.7, 0.6, 0.5, 0.8);
    s.front.specular = rgba(0.9, 0.9, 0.9, 1.0);
    s.front.emission = rgba(0.02, 0.01, 0.0, 1.0);
    s.front.shininess = 24.0;
    s.back.ambient = rgba(0.1, 0.3, 0.2, 1.0);
    s.back.diffuse = rgba(0.2, 0.7, 0.3, 0.6);
    s.back.specular = rgba(0.4, 0.4, 0.4, 1.0);
    s.back.shininess = 7.0;
    s
}

/// [local_viewer, separate, vertex, back, R, G, B, A] as measured with OSMesa. The float colour
/// buffer is not clamped after the colour sum, so R,G,B = clamp(primary) + clamp(secondary).
const MESA_SCENE: [[f32; 8]; 32] = [
    [0.0, 0.0, 0.0, 0.0, 1.000000, 0.884992, 0.791565, 0.800000],
    [0.0, 0.0, 0.0, 1.0, 0.021416, 0.070252, 0.054836, 0.600000],
    [0.0, 0.0, 1.0, 0.0, 0.720185, 0.638308, 0.544588, 0.800000],
    [0.0, 0.0, 1.0, 1.0, 0.021044, 0.067717, 0.052673, 0.600000],
    [0.0, 0.0, 2.0, 0.0, 0.565941, 0.362936, 0.302396, 0.800000],
    [0.0, 0.0, 2.0, 1.0, 0.020228, 0.066688, 0.052459, 0.600000],
    [0.0, 0.0, 3.0, 0.0, 0.073429, 0.049621, 0.023811, 0.800000],
    [0.0, 0.0, 3.0, 1.0, 0.279690, 0.635542, 0.354340, 0.600000],
    [1.0, 0.0, 0.0, 0.0, 0.991872, 0.835904, 0.724109, 0.800000],
    [1.0, 0.0, 0.0, 1.0, 0.021416, 0.070252, 0.054836, 0.600000],
    [1.0, 0.0, 1.0, 0.0, 0.611799, 0.540398, 0.457154, 0.800000],
    [1.0, 0.0, 1.0, 1.0, 0.021044, 0.067717, 0.052673, 0.600000],
    [1.0, 0.0, 2.0, 0.0, 0.545202, 0.342197, 0.240663, 0.800000],
    [1.0, 0.0, 2.0, 1.0, 0.020228, 0.066688, 0.052459, 0.600000],
    [1.0, 0.0, 3.0, 0.0, 0.073429, 0.049621, 0.023811, 0.800000],
    [1.0, 0.0, 3.0, 1.0, 0.204229, 0.563002, 0.280614, 0.600000],
    [0.0, 1.0, 0.0, 0.0, 1.028423, 0.884992, 0.791565, 0.800000],
    [0.0, 1.0, 0.0, 1.0, 0.021416, 0.070252, 0.054836, 0.600000],
    [0.0, 1.0, 1.0, 0.0, 0.720185, 0.638308, 0.544588, 0.800000],
    [0.0, 1.0, 1.0, 1.0, 0.021044, 0.067717, 0.052673, 0.600000],
    [0.0, 1.0, 2.0, 0.0, 0.565941, 0.362936, 0.302396, 0.800000],
    [0.0, 1.0, 2.0, 1.0, 0.020228, 0.066688, 0.052459, 0.600000],
    [0.0, 1.0, 3.0, 0.0, 0.073429, 0.049621, 0.023811, 0.800000],
    [0.0, 1.0, 3.0, 1.0, 0.279690, 0.635542, 0.354340, 0.600000],
    [1.0, 1.0, 0.0, 0.0, 0.991872, 0.835905, 0.724109, 0.800000],
    [1.0, 1.0, 0.0, 1.0, 0.021416, 0.070252, 0.054836, 0.600000],
    [1.0, 1.0, 1.0, 0.0, 0.611799, 0.540398, 0.457154, 0.800000],
    [1.0, 1.0, 1.0, 1.0, 0.021044, 0.067717, 0.052673, 0.600000],
    [1.0, 1.0, 2.0, 0.0, 0.545202, 0.342197, 0.240663, 0.800000],
    [1.0, 1.0, 2.0, 1.0, 0.020228, 0.066688, 0.052459, 0.600000],
    [1.0, 1.0, 3.0, 0.0, 0.073429, 0.049621, 0.023811, 0.800000],
    [1.0, 1.0, 3.0, 1.0, 0.204229, 0.563002, 0.280614, 0.600000],
];

#[test]
fn mesa_three_light_scene_matches_llvmpipe() {
    let vertices = [
        point(0.0, 0.5, -0.5),
        point(0.3, 0.2, -1.2),
        point(-0.4, 0.6, -0.3),
        point(0.1, 0.9, -2.0),
    ];
    let normals = [
        v3(0.0, 0.0, 1.0),
        v3(0.36, 0.48, 0.8),
        v3(-0.6, 0.0, 0.8),
        v3(0.0, -0.6, -0.8),
    ];
    for row in MESA_SCENE {
        let s = mesa_scene(row[0] != 0.0, row[1] != 0.0);
        let i = row[2] as usize;
        let c = lit(&s, vertices[i], normals[i], Vec4::ONE);
        let (p, q) = if row[3] != 0.0 {
            (c.back_primary, c.back_secondary)
        } else {
            (c.front_primary, c.front_secondary)
        };
        let ours = (p.truncate() + q.truncate()).extend(p.w);
        let mesa = Vec4::new(row[4], row[5], row[6], row[7]);
        assert!(
            (ours - mesa).abs().max_element() < 5e-6,
            "row {row:?}: ours {ours:?}\n{}",
            explain(&s, vertices[i], normals[i], Vec4::ONE)
        );
    }
}

#[test]
fn mesa_zero_shininess_face_beside_a_shiny_back_face() {
    // Two-sided, front srm 0, back srm 5, scm = 0.5 both, light (0,3,4,0): ĥ·z = √0.9.
    // Front, n = +z: full LIT path, pow(n·ĥ > 0, 0) = 1 → 0.5. OSMesa: 0.500000.
    // Back face with n = −z (−n = +z): 0.5·(√0.9)^5 = 0.5·0.9^2.5 = 0.384217. OSMesa: 0.384217.
    let mut s = dark_state();
    s.model.two_side = true;
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    s.front.specular = rgba(0.5, 0.5, 0.5, 1.0);
    s.back.specular = rgba(0.5, 0.5, 0.5, 1.0);
    s.back.shininess = 5.0;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.5, 0.5, 0.5, 1.0), 1e-6);
    let c = lit(&s, point(0.0, 0.5, -0.5), -Vec3::Z, Vec4::ONE);
    assert_close(
        c.back_primary,
        rgba(0.384217, 0.384217, 0.384217, 1.0),
        2e-6,
    );
}

#[test]
fn mesa_has_no_small_attenuation_cutoff() {
    // k0 = 2000 (att = 0.0005 < 1e-3), light ambient 1, acm 1: the old tnl path would drop the
    // light; Mesa llvmpipe (ffvertex_prog) keeps it: OSMesa gives 0.000500.
    let mut s = dark_state();
    s.front.ambient = Vec4::ONE;
    s.lights[0].ambient = Vec4::ONE;
    s.lights[0].position = rgba(0.0, 0.5, 1.5, 1.0);
    s.lights[0].constant_attenuation = 2000.0;
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0005, 0.0005, 0.0005, 1.0), 1e-7);
}

#[test]
fn mesa_nan_lit_colours_clamp_to_one() {
    // tests/osmesa/t8.c. Directional light (0,0,1,0), NORMALIZE off, n = (0,0,3): n·ĥ = 3 and
    // 3^124.5 overflows to +∞. Light specular (0, 1, −1), material specular 1: the specular
    // term is (0·∞, ∞, −∞) = (NaN, ∞, −∞). The spec leaves NaN undefined; Mesa llvmpipe's
    // clamp takes the minimum with 1 first, so NaN → 1. OSMesa: 1.000000 1.000000 0.000000 1.
    let mut s = dark_state();
    s.lights[0].specular = rgba(0.0, 1.0, -1.0, 1.0);
    s.front.specular = Vec4::ONE;
    s.front.shininess = 124.5;
    let v = point(0.0, 0.5, -0.5);
    let c = lit(&s, v, Vec3::new(0.0, 0.0, 3.0), Vec4::ONE);
    assert_eq!(c.front_primary, rgba(1.0, 1.0, 0.0, 1.0));
    // SEPARATE_SPECULAR_COLOR: the same in the secondary colour (primary 0, its alpha 1 from
    // the black diffuse). OSMesa with COLOR_SUM, primary + secondary: 1 1 0 1.
    s.model.color_control = ColorControl::SeparateSpecularColor;
    let c = lit(&s, v, Vec3::new(0.0, 0.0, 3.0), Vec4::ONE);
    assert_eq!(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0));
    assert_eq!(c.front_secondary, rgba(1.0, 1.0, 0.0, 1.0));
    // NaN inputs: emission (NaN, 0.5, +∞) and diffuse alpha NaN, no specular.
    // OSMesa: 1.000000 0.500000 1.000000 1.000000.
    s.model.color_control = ColorControl::SingleColor;
    s.lights[0].specular = rgba(0.0, 0.0, 0.0, 1.0);
    s.front.emission = rgba(f32::NAN, 0.5, f32::INFINITY, 1.0);
    s.front.diffuse = rgba(0.0, 0.0, 0.0, f32::NAN);
    let c = lit(&s, v, Vec3::Z, Vec4::ONE);
    assert_eq!(c.front_primary, rgba(1.0, 0.5, 1.0, 1.0));
}
