//! Each term of the lighting equation (§2.14.1), checked against hand-computed values.

mod common;
use common::*;
use glimmer_lighting::{explain, light_vertex_index};
use glimmer_state::{ColorControl, ColorMaterialMode, Face, Vec4};

const N_Z: glam::Vec3 = glam::Vec3::Z;

#[test]
fn emission_only() {
    let mut s = dark_state();
    s.front.emission = rgba(0.3, 0.2, 0.1, 0.5);
    s.front.diffuse = rgba(0.0, 0.0, 0.0, 0.7);
    // c = ecm = (0.3, 0.2, 0.1); alpha = dcm.a = 0.7 (the emission alpha is not used).
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.3, 0.2, 0.1, 0.7), 1e-6);
}

#[test]
fn scene_ambient_only() {
    let mut s = dark_state();
    s.model.ambient = rgba(0.2, 0.4, 0.6, 1.0);
    s.front.ambient = rgba(0.5, 0.5, 1.0, 1.0);
    // LIGHT0 has ambient (0,0,0): only acm*acs = (0.5·0.2, 0.5·0.4, 1·0.6) = (0.1, 0.2, 0.6).
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.1, 0.2, 0.6, 1.0), 1e-6);
}

#[test]
fn light_ambient_is_attenuated_and_spotted() {
    let mut s = dark_state();
    s.front.ambient = Vec4::ONE;
    let l = &mut s.lights[0];
    l.ambient = rgba(0.9, 0.6, 0.3, 1.0);
    l.position = rgba(0.0, 0.0, 0.0, 1.0);
    l.spot_direction = v3(0.0, 0.0, -1.0);
    l.spot_cutoff = 45.0;
    l.spot_exponent = 2.0;
    l.linear_attenuation = 0.5;
    l.quadratic_attenuation = 0.25;
    // V = (0, 1.2, -1.6): VP = P − V = (0, −1.2, 1.6), d = √(1.44 + 2.56) = 2, VP̂ = (0, −0.6, 0.8).
    // att = 1/(1 + 0.5·2 + 0.25·4) = 1/3.
    // x = −VP̂·ŝ = (0, 0.6, −0.8)·(0, 0, −1) = 0.8 > cos 45° = 0.7071, spot = 0.8² = 0.64.
    // ambient = att·spot·acli = (0.9, 0.6, 0.3)·0.64/3 = (0.192, 0.128, 0.064).
    let e = explain(&s, point(0.0, 1.2, -1.6), N_Z, Vec4::ONE);
    let t = e.lights()[0];
    assert_eq!(t.distance.map(|d| (d - 2.0).abs() < 1e-6), Some(true));
    assert!((t.attenuation - 1.0 / 3.0).abs() < 1e-6);
    assert!((t.spot - 0.64).abs() < 1e-6);
    let c = lit(&s, point(0.0, 1.2, -1.6), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.192, 0.128, 0.064, 1.0), 1e-6);
}

#[test]
fn diffuse_at_known_angle() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.5, 1.0, 1.0, 1.0);
    s.lights[0].diffuse = rgba(1.0, 0.5, 0.25, 1.0);
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    // VP̂ = (0, 3, 4)/5 = (0, 0.6, 0.8); n·VP̂ = 0.8.
    // diffuse = 0.8·dcm*dcli = 0.8·(0.5, 0.5, 0.25) = (0.4, 0.4, 0.2).
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.4, 0.4, 0.2, 1.0), 1e-6);
}

#[test]
fn specular_with_known_half_vector() {
    let mut s = dark_state();
    s.front.specular = rgba(1.0, 0.5, 0.25, 1.0);
    s.front.shininess = 10.0;
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    // Non-local viewer: h = VP̂ + (0,0,1) = (0, 0.6, 1.8), |h|² = 0.36 + 3.24 = 3.6,
    // n·ĥ = 1.8/√3.6, (n·ĥ)² = 3.24/3.6 = 0.9, so (n·ĥ)^10 = 0.9^5 = 0.59049.
    // specular = 0.59049·(1, 0.5, 0.25) = (0.59049, 0.295245, 0.1476225).
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(
        c.front_primary,
        rgba(0.59049, 0.295245, 0.147_622_5, 1.0),
        2e-6,
    );
    // SINGLE_COLOR: the secondary colour is (0,0,0,1).
    assert_eq!(c.front_secondary, rgba(0.0, 0.0, 0.0, 1.0));
}

#[test]
fn local_viewer_changes_the_half_vector() {
    let mut s = dark_state();
    s.front.specular = Vec4::ONE;
    s.front.shininess = 10.0;
    // Directional light along +z, vertex at (3, 0, −4), n = +z.
    let v = point(3.0, 0.0, -4.0);
    // Non-local: h = (0,0,1) + (0,0,1), ĥ = n, (n·ĥ)^10 = 1.
    let c = lit(&s, v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(1.0, 1.0, 1.0, 1.0), 1e-6);
    // Local: VP̂e = normalize(−V) = (−0.6, 0, 0.8); h = (−0.6, 0, 1.8); (n·ĥ)² = 3.24/3.6 = 0.9;
    // (n·ĥ)^10 = 0.9^5 = 0.59049.
    s.model.local_viewer = true;
    let c = lit(&s, v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.59049, 0.59049, 0.59049, 1.0), 2e-6);
}

#[test]
fn positional_light_with_all_three_attenuation_factors() {
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    let l = &mut s.lights[0];
    l.position = rgba(0.0, 0.0, 2.0, 1.0);
    l.constant_attenuation = 1.0;
    l.linear_attenuation = 0.5;
    l.quadratic_attenuation = 0.25;
    // d = 2: att = 1/(1 + 0.5·2 + 0.25·2²) = 1/(1 + 1 + 1) = 1/3; n·VP̂ = 1; diffuse = 1/3.
    let c = lit(&s, point(0.0, 0.0, 0.0), N_Z, Vec4::ONE);
    let third = 1.0 / 3.0;
    assert_close(c.front_primary, rgba(third, third, third, 1.0), 1e-6);
}

fn spot_state(cutoff: f32, exponent: f32) -> glimmer_state::LightingState {
    let mut s = dark_state();
    s.front.ambient = Vec4::ONE;
    let l = &mut s.lights[0];
    l.ambient = Vec4::ONE;
    l.position = rgba(0.0, 0.0, 0.0, 1.0);
    l.spot_direction = v3(0.0, 0.0, -1.0);
    l.spot_cutoff = cutoff;
    l.spot_exponent = exponent;
    s
}

#[test]
fn spot_inside_outside_and_on_the_cone() {
    // Vertex (0, 0.6, −0.8) at distance 1: x = −VP̂·ŝ = 0.8.
    let v = point(0.0, 0.6, -0.8);
    // Inside a 45° cone (cos = 0.7071), exponent 1: spot = 0.8.
    let c = lit(&spot_state(45.0, 1.0), v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.8, 0.8, 0.8, 1.0), 1e-6);
    // Outside a 30° cone (cos = 0.866 > 0.8): spot = 0, the ambient term vanishes too.
    let c = lit(&spot_state(30.0, 1.0), v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 0.0);
    // On the cone: cutoff 0 (cos = 1) with the vertex on the axis, x = 1 exactly.
    // The spec (x ≥ cos) gives 1; Mesa llvmpipe tests x > cos and gives 0. We follow Mesa.
    let c = lit(&spot_state(0.0, 0.0), point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 0.0);
}

#[test]
fn spot_exponent() {
    let v = point(0.0, 0.6, -0.8); // x = 0.8 as above
    // exponent 0: 0.8⁰ = 1.
    let c = lit(&spot_state(45.0, 0.0), v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, Vec4::ONE, 1e-6);
    // exponent 3: 0.8³ = 0.512.
    let c = lit(&spot_state(45.0, 3.0), v, N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.512, 0.512, 0.512, 1.0), 1e-6);
    // exponent 128: 0.8^128 = e^(128·ln 0.8) = e^(−28.56) ≈ 3.9e-13, i.e. 0.
    let c = lit(&spot_state(45.0, 128.0), v, N_Z, Vec4::ONE);
    assert!(c.front_primary.x < 1e-12 && c.front_primary.x > 0.0);
}

#[test]
fn separate_specular_goes_to_the_secondary_colour() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.5, 0.5, 0.5, 1.0);
    s.front.specular = rgba(1.0, 0.5, 0.25, 1.0);
    s.front.shininess = 10.0;
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    s.model.color_control = ColorControl::SeparateSpecularColor;
    // primary = 0.8·0.5 = 0.4 (diffuse only); secondary = 0.59049·(1, 0.5, 0.25), alpha 1.
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.4, 0.4, 0.4, 1.0), 1e-6);
    assert_close(
        c.front_secondary,
        rgba(0.59049, 0.295245, 0.147_622_5, 1.0),
        2e-6,
    );
}

#[test]
fn two_sided_uses_back_material_and_negated_normal() {
    let mut s = dark_state();
    s.front.diffuse = rgba(1.0, 0.0, 0.0, 0.3);
    s.back.diffuse = rgba(0.0, 1.0, 0.0, 0.6);
    s.back.emission = rgba(0.0, 0.0, 0.25, 1.0);
    s.lights[0].position = rgba(0.0, 3.0, -4.0, 0.0); // VP̂ = (0, 0.6, −0.8)
    let n = N_Z;
    // One-sided: front n·VP̂ = −0.8 → no diffuse; back = front.
    let c = lit(&s, point(0.0, 0.0, -1.0), n, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 0.3), 1e-6);
    assert_eq!(c.back_primary, c.front_primary);
    // Two-sided: back uses −n: (−n)·VP̂ = 0.8; back = ecm + 0.8·(0,1,0) = (0, 0.8, 0.25), alpha 0.6.
    s.model.two_side = true;
    let c = lit(&s, point(0.0, 0.0, -1.0), n, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 0.3), 1e-6);
    assert_close(c.back_primary, rgba(0.0, 0.8, 0.25, 0.6), 1e-6);
}

/// State for colour-material tests: scene ambient 0.5, LIGHT0 ambient 0.25, diffuse 1 from +z,
/// specular 1 with shininess 1 along n (so n·ĥ = 1).
fn cm_state(face: Face, mode: ColorMaterialMode) -> glimmer_state::LightingState {
    let mut s = dark_state();
    s.model.ambient = rgba(0.5, 0.5, 0.5, 1.0);
    s.lights[0].ambient = rgba(0.25, 0.25, 0.25, 1.0);
    s.front.shininess = 1.0;
    s.back.shininess = 1.0;
    s.color_material.enabled = true;
    s.color_material.face = face;
    s.color_material.mode = mode;
    s
}

#[test]
fn color_material_all_modes() {
    let col = rgba(0.2, 0.4, 0.6, 0.5);
    let v = point(0.0, 0.0, -1.0);
    // n·VP̂ = 1, n·ĥ = 1, att = spot = 1.
    // EMISSION: c = ecm = col RGB; alpha is dcm.a = 1 (dcm = (0,0,0,1)) → (0.2, 0.4, 0.6, 1).
    let c = lit(
        &cm_state(Face::FrontAndBack, ColorMaterialMode::Emission),
        v,
        N_Z,
        col,
    );
    assert_close(c.front_primary, rgba(0.2, 0.4, 0.6, 1.0), 1e-6);
    // AMBIENT: acm·acs + acm·acl = col·(0.5 + 0.25) = (0.15, 0.3, 0.45), alpha dcm.a = 1.
    let c = lit(
        &cm_state(Face::FrontAndBack, ColorMaterialMode::Ambient),
        v,
        N_Z,
        col,
    );
    assert_close(c.front_primary, rgba(0.15, 0.3, 0.45, 1.0), 1e-6);
    // DIFFUSE: 1·dcm·dcl = col, and the alpha is the colour's: (0.2, 0.4, 0.6, 0.5).
    let c = lit(
        &cm_state(Face::FrontAndBack, ColorMaterialMode::Diffuse),
        v,
        N_Z,
        col,
    );
    assert_close(c.front_primary, col, 1e-6);
    // SPECULAR: 1^1·scm·scl = col; alpha dcm.a = 1.
    let c = lit(
        &cm_state(Face::FrontAndBack, ColorMaterialMode::Specular),
        v,
        N_Z,
        col,
    );
    assert_close(c.front_primary, rgba(0.2, 0.4, 0.6, 1.0), 1e-6);
    // AMBIENT_AND_DIFFUSE: col·0.75 + col = col·1.75 = (0.35, 0.7, 1.05 → 1), alpha 0.5.
    let c = lit(
        &cm_state(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse),
        v,
        N_Z,
        col,
    );
    assert_close(c.front_primary, rgba(0.35, 0.7, 1.0, 0.5), 1e-6);
}

#[test]
fn color_material_faces() {
    let col = rgba(0.2, 0.4, 0.6, 0.5);
    let v = point(0.0, 0.0, -1.0);
    // Back faces see the light through −n: put the light behind (−z) so the back is lit.
    let with = |face| {
        let mut s = cm_state(face, ColorMaterialMode::Diffuse);
        s.model.two_side = true;
        s.front.diffuse = rgba(0.1, 0.1, 0.1, 1.0);
        s.back.diffuse = rgba(0.3, 0.3, 0.3, 1.0);
        s.lights[0].ambient = BLACK;
        s.model.ambient = BLACK;
        s
    };
    // Light along +z lights the front (n·VP̂ = 1) and not the back ((−n)·VP̂ = −1).
    // FRONT: front diffuse = col; back keeps 0.3 but is unlit → 0.
    let c = lit(&with(Face::Front), v, N_Z, col);
    assert_close(c.front_primary, col, 1e-6);
    assert_close(c.back_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
    // With n = −z the back is lit instead.
    let n = -N_Z;
    // BACK: back diffuse = col (lit, alpha 0.5); front keeps 0.1 (unlit, alpha 1).
    let c = lit(&with(Face::Back), v, n, col);
    assert_close(c.back_primary, col, 1e-6);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
    // FRONT: the back face keeps its own material 0.3.
    let c = lit(&with(Face::Front), v, n, col);
    assert_close(c.back_primary, rgba(0.3, 0.3, 0.3, 1.0), 1e-6);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 0.5), 1e-6);
    // FRONT_AND_BACK: both track.
    let c = lit(&with(Face::FrontAndBack), v, n, col);
    assert_close(c.back_primary, col, 1e-6);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 0.5), 1e-6);
}

#[test]
fn alpha_comes_from_the_diffuse_material() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.5, 0.5, 0.5, 0.25);
    s.front.ambient = rgba(0.0, 0.0, 0.0, 0.9);
    s.front.emission = rgba(0.0, 0.0, 0.0, 0.8);
    s.front.specular = rgba(0.0, 0.0, 0.0, 0.7);
    // Only dcm.a = 0.25 counts; RGB = 0.5 (n·VP̂ = 1).
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, rgba(1.0, 1.0, 1.0, 0.1));
    assert_close(c.front_primary, rgba(0.5, 0.5, 0.5, 0.25), 1e-6);
    // With COLOR_MATERIAL(DIFFUSE) the colour's alpha 0.1 is used.
    s.color_material.enabled = true;
    s.color_material.mode = ColorMaterialMode::Diffuse;
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, rgba(1.0, 1.0, 1.0, 0.1));
    assert_close(c.front_primary, rgba(1.0, 1.0, 1.0, 0.1), 1e-6);
}

#[test]
fn clamping_above_one_and_below_zero() {
    let mut s = dark_state();
    s.front.emission = rgba(0.5, 0.5, 0.5, 1.0);
    s.front.diffuse = rgba(0.8, 0.8, 0.8, 1.5);
    s.lights[0].diffuse = rgba(-1.0, 0.5, 2.0, 1.0);
    // 0.5 + 0.8·(−1, 0.5, 2) = (−0.3, 0.9, 2.1) → (0, 0.9, 1); alpha 1.5 → 1.
    // (Mesa llvmpipe, OSMesa float buffer: 0.000000 0.900000 1.000000 1.)
    let e = explain(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close3(e.front.primary_sum, v3(-0.3, 0.9, 2.1), 1e-6);
    let c = lit(&s, point(0.0, 0.0, -1.0), N_Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.9, 1.0, 1.0), 1e-6);
}

#[test]
fn color_index_lighting_example() {
    let mut s = dark_state();
    s.front.color_indexes = [10.0, 50.0, 100.0];
    s.front.shininess = 10.0;
    s.lights[0].position = rgba(0.0, 3.0, 4.0, 0.0);
    // LIGHT0: d_l = s_l = 0.30 + 0.59 + 0.11 = 1.
    // d = n⊙VP̂ = 0.8; s = (n·ĥ)^10 = 0.59049 (as in specular_with_known_half_vector); s' = s.
    // c = am + d(1−s')(dm−am) + s'(sm−am) = 10 + 0.8·0.40951·40 + 0.59049·90
    //   = 10 + 13.10432 + 53.1441 = 76.24842; min(c, sm) = 76.24842.
    let (front, back) = light_vertex_index(&s, point(0.0, 0.0, -1.0), N_Z);
    assert!((front - 76.24842).abs() < 1e-3, "{front}");
    assert_eq!(back, front);
    // Two-sided with back indexes (0, 20, 30): −n·VP̂ = −0.8 → d = 0, s = 0 → c = am = 0.
    s.model.two_side = true;
    s.back.color_indexes = [0.0, 20.0, 30.0];
    s.back.shininess = 10.0;
    let (_, back) = light_vertex_index(&s, point(0.0, 0.0, -1.0), N_Z);
    assert_eq!(back, 0.0);
    // A very bright specular saturates: s' = 1 → c = sm.
    s.lights[0].specular = rgba(10.0, 10.0, 10.0, 1.0);
    let (front, _) = light_vertex_index(&s, point(0.0, 0.0, -1.0), N_Z);
    assert_eq!(front, 100.0);
}
