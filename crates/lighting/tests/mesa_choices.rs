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

/// The f32 with these bits (the probe prints its inputs and Mesa's results exactly).
fn f(bits: u32) -> f32 {
    f32::from_bits(bits)
}

fn vec3_of(bits: [u32; 3]) -> Vec3 {
    Vec3::new(f(bits[0]), f(bits[1]), f(bits[2]))
}

/// Lighting of the probe t9.c: white diffuse material and light 0 (otherwise dark), light 0
/// at `p` (eye space), the vertex at `v` with normal `n`.
fn white_diffuse(p: Vec4, v: Vec3, n: Vec3) -> (LightingState, Vec4, Vec3) {
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    s.lights[0].position = p;
    (s, v.extend(1.0), n)
}

/// llvmpipe's vertex program sums a DP3's products from the last one down, x + (y + z), and
/// scales VP by 1/‖VP‖ rather than dividing by it: the lit colour, stored exactly in an OSMesa
/// float buffer, is n·VP̂ so computed in all 2,000 random cases of tests/osmesa/t9.c section A
/// (glam's (x + y) + z with a division: 1,052). Two cases where the two differ, bit for bit.
#[test]
fn mesa_positional_light_direction_and_dot_products() {
    let cases = [
        ([0x41a6e7a9, 0x424efb16, 0x4083359e], [0x40ab9210, 0x424e52b7, 0x422233fb], [0xbdc4716d, 0xbdc605a3, 0x3f666666], 0x3f5dbbdf),
        ([0x4190fae4, 0x428746c3, 0x409dfa20], [0x41c55d3d, 0x42811baa, 0x421fbcf3], [0xbca999fa, 0x3dbc384b, 0x3f666666], 0x3f5e9fb3),
    ];
    for (v, p, n, mesa) in cases {
        let (s, eye, n) = white_diffuse(vec3_of(p).extend(1.0), vec3_of(v), vec3_of(n));
        let c = lit(&s, eye, n, Vec4::ONE);
        assert_eq!(c.front_primary.x.to_bits(), mesa, "{}", explain(&s, eye, n, Vec4::ONE));
    }
}

/// Distance attenuation as llvmpipe evaluates it: 1/DP3((k0, k1, k2), (d·(1/d), d, d²)),
/// times n·VP̂ (t9.c section C: 1,967 of 1,967 cases; 1/((k0 + k1·d) + k2·d·d): 1,383).
#[test]
fn mesa_distance_attenuation_arithmetic() {
    let cases = [
        (
            [0x419ff5b2, 0x41d9fb57, 0x3fb2a18c],
            [0x418ecc5f, 0x4172d44a, 0x41ad9c3f],
            [0x3da972d0, 0xbc86a1ad, 0x3f666666],
            [0x3f207ad6, 0x3d068109, 0x3a3f166f],
            0x3ed97b1e,
        ),
        (
            [0x41c389ca, 0x41b79732, 0xc02e7a8e],
            [0x40b51fd0, 0x42261a5a, 0x423bf34c],
            [0xbb7496cd, 0x3cc6bbed, 0x3f666666],
            [0x3f2f8d23, 0x3cf6a0d3, 0x3a87d5d0],
            0x3e115426,
        ),
    ];
    for (v, p, n, k, mesa) in cases {
        let (mut s, eye, n) = white_diffuse(vec3_of(p).extend(1.0), vec3_of(v), vec3_of(n));
        let k = vec3_of(k);
        (s.lights[0].constant_attenuation, s.lights[0].linear_attenuation, s.lights[0].quadratic_attenuation) = (k.x, k.y, k.z);
        let c = lit(&s, eye, n, Vec4::ONE);
        assert_eq!(c.front_primary.x.to_bits(), mesa, "{}", explain(&s, eye, n, Vec4::ONE));
    }
}

/// The order of the sums: from ecm + acm·acs, each light's ambient, diffuse and specular
/// terms are added one after the other to one running sum (t9.c section D, two lights with
/// every colour set and shininess 0: 2,000 of 2,000 cases; each light's ambient + diffuse
/// added as one term and the specular terms summed apart: 470).
#[test]
fn mesa_lighting_sum_order() {
    let rgb = |b: [u32; 3]| vec3_of(b).extend(1.0);
    let colours = [
        [0x3e027e0e, 0x3d54fa0f, 0x3deb51ba],
        [0x3e83eaf3, 0x3e897268, 0x3ec08287],
        [0x3e9e337a, 0x3f388d59, 0x3eb8a663],
        [0x3e2e3742, 0x3e79c65e, 0x3eb2ac4b],
        [0x3d17a813, 0x3d057a7f, 0x3d951411],
        [0x3d574fd3, 0x3db44832, 0x3e496367],
        [0x3e4060e4, 0x3e9b9c28, 0x3e0f87d6],
        [0x3e92cf50, 0x3e594eee, 0x3daf10d8],
        [0x3da19708, 0x3dff8e02, 0x3e263e82],
        [0x3e2a1f1a, 0x3e9102c0, 0x3e74052e],
    ]
    .map(rgb);
    let mut s = dark_state();
    s.model.ambient = colours[0];
    (s.front.ambient, s.front.diffuse, s.front.specular, s.front.emission) = (colours[1], colours[2], colours[3], colours[4]);
    s.front.shininess = 0.0;
    let l0 = &mut s.lights[0];
    l0.position = Vec4::new(f(0xbe17d1ec), f(0x3e59be73), 1.0, 0.0);
    (l0.ambient, l0.diffuse, l0.specular) = (colours[5], colours[6], colours[7]);
    let l1 = &mut s.lights[1];
    l1.enabled = true;
    l1.position = vec3_of([0x419fe1c8, 0x423268f6, 0x423f05ce]).extend(1.0);
    (l1.ambient, l1.diffuse, l1.specular) = (colours[8], colours[9], rgba(0.0, 0.0, 0.0, 1.0));
    l1.linear_attenuation = 0.02;
    let eye = vec3_of([0x41ef4c46, 0x4246665c, 0x3fd5f160]).extend(1.0);
    let n = vec3_of([0x3cc8ecba, 0xbcdc45e7, 0x3f666666]);
    let c = lit(&s, eye, n, Vec4::ONE);
    let mesa = [0x3e5cd69f, 0x3ed6c7b3, 0x3eaa970c];
    assert_eq!(c.front_primary.truncate().to_array().map(f32::to_bits), mesa, "{}", explain(&s, eye, n, Vec4::ONE));
}

/// The spot direction as Mesa prepares it on the CPU, normalised twice (in C's order): the
/// spot cosine −VP̂·ŝ then matches llvmpipe's in all 3,000 random cases of tests/osmesa/t11.c
/// (normalised once: 1,999). A positional spot light (cutoff 80°, random exponent), white
/// diffuse: the stored colour is n·VP̂ · cos^e (gallivm's pow, fused on this CPU: the values
/// were measured on one with FMA, so the test only runs where the pow fuses).
#[test]
fn mesa_spot_direction_is_normalised_twice() {
    if !glimmer_lighting::pow_fuses() {
        return;
    }
    let cases = [
        (
            [0x41a5f38e, 0x42671418, 0x40583b34],
            [0x418f6b02, 0x423b9db4, 0x4224b14e],
            [0xbd450483, 0xbaeee533, 0x3f666666],
            [0x40b38da4, 0x4100ef26, 0xc2172d9b],
            0x4123f22f,
            0x3f52a89c,
        ),
        (
            [0x4156c1aa, 0x428889f1, 0xc02c839d],
            [0x417873ce, 0x429563c2, 0x4210c6a0],
            [0x3d2b219a, 0x3d699cad, 0x3f666666],
            [0x40006600, 0xc0bce9ed, 0xc21b8eda],
            0x41cf805c,
            0x3f472b97,
        ),
    ];
    for (v, p, n, sd, e, mesa) in cases {
        let (mut s, eye, n) = white_diffuse(vec3_of(p).extend(1.0), vec3_of(v), vec3_of(n));
        s.lights[0].spot_direction = vec3_of(sd);
        s.lights[0].spot_cutoff = 80.0;
        s.lights[0].spot_exponent = f(e);
        let c = lit(&s, eye, n, Vec4::ONE);
        assert_eq!(c.front_primary.x.to_bits(), mesa, "{}", explain(&s, eye, n, Vec4::ONE));
    }
}

/// Mesa lights in object space when every light is directional, the viewer at infinity and
/// the modelview only rotates and translates: the normal stays as given and the light moves
/// into object space on the CPU (`LightingFrame`). tests/osmesa/t12.c: small_triangles' state
/// (light (0.5, 0.8, 1, 0), white specular on 0.4 with shininess 20, modelview T·Rx(−35°)·
/// Rz(20°)), 24 normals, colours as bits (measured on a CPU with FMA, so only run where the
/// pow fuses). In eye space the same normals give other bits for most of them.
#[test]
fn mesa_lights_directional_lights_in_object_space() {
    use glimmer_lighting::{LightingFrame, LightingSetup, light_vertices};
    use glimmer_state::{MatrixStack, VertexColors};
    if !glimmer_lighting::pow_fuses() {
        return;
    }
    const MEASURED: [[u32; 6]; 24] = [
        [0xbe66fa58, 0xbe779008, 0x3f579e6c, 0x3e7fd09f, 0x3ee32548, 0x3f12a6f7],
        [0xbe2b8880, 0xbe0b0580, 0x3f5baab2, 0x3e8172c8, 0x3ee89ed6, 0x3f16b370],
        [0xbef79b74, 0xbe24ae50, 0x3f72bf3c, 0x3e916aaf, 0x3ef496f2, 0x3f1b5a3a],
        [0xbe6c5744, 0x3e5cbcfc, 0x3f504750, 0x3e5f08ca, 0x3eca7a0b, 0x3f038ee7],
        [0xbe352784, 0xbec516c6, 0x3f582cf9, 0x3e974eca, 0x3efe9dfe, 0x3f21bebb],
        [0x3e21f964, 0x3ebd70a0, 0x3f6d35d2, 0x3e90efa2, 0x3f0636b6, 0x3f2f60a3],
        [0x3ee34108, 0xbd8321f0, 0x3f7a1bcc, 0x3f187228, 0x3f62a275, 0x3f800000],
        [0xbe73f520, 0x3e81b6f2, 0x3f3d125d, 0x3e4a2575, 0x3eb5a92a, 0x3eeb62c9],
        [0x3e0a06d8, 0xbefd93a6, 0x3f3a0dcd, 0x3e86d257, 0x3eefa863, 0x3f1ac635],
        [0x3d57c6c0, 0x3e03a150, 0x3f32f1ac, 0x3e5f7c4d, 0x3ecafdaf, 0x3f03e95a],
        [0x3c820140, 0xbdf74650, 0x3f653ff8, 0x3e9aaa9d, 0x3f07d7dd, 0x3f2ed990],
        [0xbdb8ee38, 0xbe2cd0c4, 0x3f7db0f7, 0x3f0c1418, 0x3f4a4b1f, 0x3f73c522],
        [0xbdb78db0, 0x3d4ec190, 0x3f78191a, 0x3e9ecdb6, 0x3f0b30fe, 0x3f330d14],
        [0xbedc1b34, 0x3e78b228, 0x3f29d653, 0x3e23d5ff, 0x3e8f5b0e, 0x3eb8506b],
        [0x3efd0e26, 0x3ed4ffa8, 0x3f72d799, 0x3ea595bf, 0x3f1a2527, 0x3f49b6aa],
        [0xbed8fcc4, 0xbdd29e20, 0x3f743170, 0x3e903cce, 0x3ef694ae, 0x3f1d67a2],
        [0x3e90ea6e, 0x3d944068, 0x3f2bd45f, 0x3e707bb3, 0x3edbfb34, 0x3f0f3cb8],
        [0xbe5f14b8, 0x3ec9cc1a, 0x3f6eb98c, 0x3e7c1933, 0x3ee73fda, 0x3f16b102],
        [0x3ca62380, 0xbe3a345c, 0x3f7cfe3b, 0x3f20a694, 0x3f61851a, 0x3f800000],
        [0xbe03dfb0, 0xbe5bf810, 0x3f3e0bcd, 0x3e6082f7, 0x3ecb3ef4, 0x3f03f3f7],
        [0xbe9189cc, 0xbeae2416, 0x3f244a67, 0x3e382220, 0x3ea3883d, 0x3ed32d05],
        [0x3eab38f8, 0x3dd7a9c8, 0x3f46d39c, 0x3e885f63, 0x3efbecbe, 0x3f247ad2],
        [0xbe8b8a42, 0x3b8f0000, 0x3f6b571c, 0x3e8313e4, 0x3eeb8883, 0x3f1895cd],
        [0x3d2d7060, 0x3d9e3c58, 0x3f72802e, 0x3e9c2c61, 0x3f0ba5c0, 0x3f34b01f],
    ];
    let mut s = LightingState { enabled: true, ..Default::default() };
    s.lights[0].enabled = true;
    s.lights[0].position = Vec4::new(0.5, 0.8, 1.0, 0.0);
    s.lights[0].diffuse = rgba(0.9, 0.9, 0.8, 1.0);
    s.front.diffuse = rgba(0.3, 0.6, 0.9, 1.0);
    s.front.specular = rgba(0.4, 0.4, 0.4, 1.0);
    s.front.shininess = 20.0;
    let mut mv = MatrixStack::new(32);
    mv.translate(0.0, 0.0, -2.6);
    mv.rotate(-35.0, 1.0, 0.0, 0.0);
    mv.rotate(20.0, 0.0, 0.0, 1.0);
    let inverse = mv.analysed_inverse();
    let modelview = *mv.top();
    let frame = LightingFrame::for_state(&s, &modelview, &inverse, mv.tracked().is_length_preserving());
    assert!(matches!(frame, LightingFrame::Object { .. }));
    let object = LightingSetup::in_frame(&s, frame);
    let eye = LightingSetup::new(&s);
    let mut eye_differs = 0;
    for [nx, ny, nz, r, g, b] in MEASURED {
        let n = vec3_of([nx, ny, nz]);
        let mut out = [VertexColors::default()];
        light_vertices(&object, &[Vec4::W], &[n], &[Vec4::ONE], &mut out);
        let rgb = out[0].front_primary.truncate().to_array().map(f32::to_bits);
        assert_eq!(rgb, [r, g, b], "normal {n}");
        // The same normal taken to eye space.
        light_vertices(&eye, &[Vec4::W], &[rotated_normal(&modelview, n)], &[Vec4::ONE], &mut out);
        eye_differs += (out[0].front_primary.truncate().to_array().map(f32::to_bits) != [r, g, b]) as u32;
    }
    assert!(eye_differs > 6, "eye space differs in {eye_differs} of 24");
}

/// A spotlight keeps Mesa's lighting in eye space even when every light is directional under a
/// rigid modelview (tests/osmesa/t12.c, second part: 2,000 of 2,000 cases in eye space). A
/// directional spotlight (cutoff 60°), modelview Rx(−35°)·Rz(20°), white diffuse, normal
/// (0.1, −0.2, 0.95); bits of (p.x, p.y), (ŝ.x, ŝ.y) with ŝ.z = −1, the exponent and the colour.
#[test]
fn mesa_keeps_spotlights_in_eye_space() {
    use glimmer_lighting::{LightingFrame, LightingSetup, light_vertices};
    use glimmer_state::{MatrixStack, VertexColors};
    if !glimmer_lighting::pow_fuses() {
        return;
    }
    let cases = [
        ([0xbdf573d3, 0xbe08666a], [0x3e3d4a2d, 0x3e8b93e0], 0x3e44c570, 0x3f46f281),
        ([0x3e3b104d, 0x3d92faba], [0xbd86ecda, 0xbe008dd8], 0x40cc9750, 0x3f5d02c6),
    ];
    let mut mv = MatrixStack::new(32);
    mv.rotate(-35.0, 1.0, 0.0, 0.0);
    mv.rotate(20.0, 0.0, 0.0, 1.0);
    let inverse = mv.analysed_inverse();
    let modelview = *mv.top();
    let n_eye = rotated_normal(&modelview, v3(0.1, -0.2, 0.95));
    for (p, sd, e, mesa) in cases {
        let mut s = dark_state();
        s.front.diffuse = Vec4::ONE;
        s.lights[0].position = Vec4::new(f(p[0]), f(p[1]), 1.0, 0.0);
        s.lights[0].spot_direction = Vec3::new(f(sd[0]), f(sd[1]), -1.0);
        s.lights[0].spot_cutoff = 60.0;
        s.lights[0].spot_exponent = f(e);
        let frame = LightingFrame::for_state(&s, &modelview, &inverse, mv.tracked().is_length_preserving());
        assert_eq!(frame, LightingFrame::Eye);
        let mut out = [VertexColors::default()];
        light_vertices(&LightingSetup::new(&s), &[Vec4::W], &[n_eye], &[Vec4::ONE], &mut out);
        assert_eq!(out[0].front_primary.x.to_bits(), mesa);
    }
}

/// Two-sided lighting's back colours, and COLOR_MATERIAL (AMBIENT_AND_DIFFUSE on both faces),
/// bit for bit (tests/osmesa/t13.c: a directional and an attenuated positional light, random
/// materials; the back face seen through a clockwise triangle, lit with −n and the back
/// material). Rows: vertex, light 0 (x, y), light 1, normal, current colour, the stored colour,
/// then the front and back materials and shininesses, as bits; two cases without and two with
/// COLOR_MATERIAL. (Measured on an FMA CPU: run only where the pow fuses.)
#[test]
fn mesa_back_colours_and_color_material() {
    use glimmer_lighting::{LightingSetup, light_vertices};
    use glimmer_state::VertexColors;
    if !glimmer_lighting::pow_fuses() {
        return;
    }
    const PLAIN: [[u32; 39]; 2] = [
        [0x41357bce, 0x420c6e26, 0x3fed30b0, 0xbddb9373, 0xbd1efe93, 0x4094eaa8, 0x41b3e1cc, 0x423abf32, 0x3df704d8, 0xbcac840d, 0x3f666666, 0x3e48ea94, 0x3e95347a, 0x3f00a29d, 0x3d11cdef, 0x3bb648a4, 0x3d0af598, 0x3df00e30, 0x3e07a410, 0x3e14a0b7, 0x3f052e70, 0x3ee5fe00, 0x3f3ef182, 0x3f333333, 0x3ee39f3a, 0x3ee7b847, 0x3e6762dc, 0x3e36416a, 0x3ce3dacd, 0x3e2db2fe, 0x3f1f7176, 0x3de1b968, 0x3dca16d8, 0x3ecccccd, 0x3e8cf8a5, 0x3e9c559c, 0x3e97b036, 0x420f846e, 0x40cf6ce4],
        [0x41cd4312, 0x42888f68, 0xbe50db40, 0xbda57e8a, 0xbc56eecd, 0x42330b2d, 0x4255c514, 0x4218135c, 0xbdc9ca19, 0xbd974b2f, 0x3f666666, 0x3dfba780, 0x3f64896f, 0x3eecfc36, 0x3d106826, 0x3c81ab5d, 0x3d232d3b, 0x3e4e2d72, 0x3e0c1a55, 0x3d31e992, 0x3eaa235a, 0x3f12ff0c, 0x3f172b04, 0x3f333333, 0x3e6af496, 0x3e1d3aba, 0x3d0a1888, 0x3e34822f, 0x3da21634, 0x3e4bf889, 0x3f61960c, 0x3f2967e9, 0x3c66c700, 0x3ecccccd, 0x3ccdf6f0, 0x3ed6eeaf, 0x3e4cb8dc, 0x412a1db2, 0x4138dc91],
    ];
    const TRACKED: [[u32; 39]; 2] = [
        [0x41357bce, 0x420c6e26, 0x3fed30b0, 0xbddb9373, 0xbd1efe93, 0x4094eaa8, 0x41b3e1cc, 0x423abf32, 0x3df704d8, 0xbcac840d, 0x3f666666, 0x3e48ea94, 0x3e95347a, 0x3f00a29d, 0x3d20bbaa, 0x3d6eba5d, 0x3dcdd0fb, 0x3df00e30, 0x3e07a410, 0x3e14a0b7, 0x3f052e70, 0x3ee5fe00, 0x3f3ef182, 0x3f333333, 0x3ee39f3a, 0x3ee7b847, 0x3e6762dc, 0x3e36416a, 0x3ce3dacd, 0x3e2db2fe, 0x3f1f7176, 0x3de1b968, 0x3dca16d8, 0x3ecccccd, 0x3e8cf8a5, 0x3e9c559c, 0x3e97b036, 0x420f846e, 0x40cf6ce4],
        [0x41cd4312, 0x42888f68, 0xbe50db40, 0xbda57e8a, 0xbc56eecd, 0x42330b2d, 0x4255c514, 0x4218135c, 0xbdc9ca19, 0xbd974b2f, 0x3f666666, 0x3dfba780, 0x3f64896f, 0x3eecfc36, 0x3cc952cd, 0x3e36d459, 0x3dbd9692, 0x3e4e2d72, 0x3e0c1a55, 0x3d31e992, 0x3eaa235a, 0x3f12ff0c, 0x3f172b04, 0x3f333333, 0x3e6af496, 0x3e1d3aba, 0x3d0a1888, 0x3e34822f, 0x3da21634, 0x3e4bf889, 0x3f61960c, 0x3f2967e9, 0x3c66c700, 0x3ecccccd, 0x3ccdf6f0, 0x3ed6eeaf, 0x3e4cb8dc, 0x412a1db2, 0x4138dc91],
    ];
    for (row, tracked) in PLAIN.iter().map(|r| (r, false)).chain(TRACKED.iter().map(|r| (r, true))) {
        let g = |i: usize| f(row[i]);
        let m = |i: usize| f(row[17 + i]);
        let mut s = LightingState { enabled: true, ..Default::default() };
        s.model.two_side = true;
        s.lights[0].enabled = true;
        s.lights[0].position = Vec4::new(g(3), g(4), 1.0, 0.0);
        let l1 = &mut s.lights[1];
        l1.enabled = true;
        l1.position = Vec4::new(g(5), g(6), g(7), 1.0);
        (l1.diffuse, l1.specular) = (rgba(0.6, 0.5, 0.4, 1.0), rgba(0.6, 0.5, 0.4, 1.0));
        l1.linear_attenuation = 0.01;
        (s.front.ambient, s.front.diffuse, s.front.specular) =
            (rgba(m(0), m(1), m(2), 1.0), rgba(m(3), m(4), m(5), m(6)), rgba(m(7), m(8), m(9), 1.0));
        (s.back.ambient, s.back.diffuse, s.back.specular) =
            (rgba(m(10), m(11), m(12), 1.0), rgba(m(13), m(14), m(15), m(16)), rgba(m(17), m(18), m(19), 1.0));
        (s.front.shininess, s.back.shininess) = (m(20), m(21));
        if tracked {
            s.color_material.enabled = true;
            s.color_material.face = Face::FrontAndBack;
            s.color_material.mode = ColorMaterialMode::AmbientAndDiffuse;
        }
        let eye = Vec4::new(g(0), g(1), g(2), 1.0);
        let (n, colour) = (vec3_of([row[8], row[9], row[10]]), Vec4::new(g(11), g(12), g(13), 1.0));
        let mut out = [VertexColors::default()];
        light_vertices(&LightingSetup::new(&s), &[eye], &[n], &[colour], &mut out);
        assert_eq!(out[0].back_primary.truncate().to_array().map(f32::to_bits), [row[14], row[15], row[16]], "tracked {tracked}");
    }
}

/// A normal in eye space under a rotation (with any translation) `modelview`, as the vertex
/// program makes it: each component the DP3 of a row of the rotation (its own inverse
/// transpose) with n.
fn rotated_normal(modelview: &glimmer_state::Mat4, n: Vec3) -> Vec3 {
    let m3 = glimmer_state::Mat3::from_mat4(*modelview);
    Vec3::new(glimmer_state::dp3(m3.row(0), n), glimmer_state::dp3(m3.row(1), n), glimmer_state::dp3(m3.row(2), n))
}
