//! The edge cases of the reference notes §1.15, one named test each. Cases 8, 9, 10 and 13 are
//! mostly decided outside lighting (state, raster, Context); their tests check the part that
//! lighting is responsible for.

mod common;
use common::*;
use glimmer_lighting::{LightingSetup, explain, light_vertices};
use glimmer_state::{ColorMaterialMode, LightingState, Vec3, Vec4, VertexColors};

#[test]
fn edge_01_n_dot_vp_exactly_zero_gives_no_specular() {
    let mut s = dark_state();
    s.front.specular = Vec4::ONE;
    s.front.shininess = 10.0;
    s.lights[0].position = rgba(1.0, 0.0, 0.0, 0.0);
    // n = +z, VP̂ = +x: n·VP̂ = 0 → f = 0 (eq. 2.2), although n·ĥ = 1/√2 > 0.
    // (Mesa llvmpipe: 0.000000, OSMesa float buffer.)
    let e = explain(&s, point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_eq!(e.lights()[0].front.f, 0.0);
    assert!(e.lights()[0].front.n_dot_h > 0.7);
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_eq!(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0));
}

/// Light direction normalize(0.1, 0, −1) and n = normalize(−0.3, 0, −0.95):
/// n·VP̂ ≈ (−0.03 + 0.95)/(1.005·0.9962) ≈ 0.92 > 0, and ĥ ≈ normalize(0.0995, 0, 0.005),
/// n·ĥ ≈ −0.25 < 0. Specular white, diffuse black.
fn zero_to_the_zero_state() -> (LightingState, Vec3) {
    let mut s = dark_state();
    s.lights[0].position = rgba(0.1, 0.0, -1.0, 0.0);
    s.front.specular = Vec4::ONE;
    s.back.specular = Vec4::ONE;
    s.front.shininess = 0.0;
    (s, v3(-0.3, 0.0, -0.95).normalize())
}

#[test]
fn edge_02_zero_shininess_with_n_dot_h_negative_all_shininess_zero() {
    // srm = 0 everywhere: Mesa llvmpipe's degenerate LIT gives factor 1 whenever n·VP > 0.
    // (OSMesa: 1.000000.)
    let (s, n) = zero_to_the_zero_state();
    let e = explain(&s, point(0.0, 0.5, -0.5), n, Vec4::ONE);
    let h = (v3(0.1, 0.0, -1.0).normalize() + Vec3::Z).normalize();
    assert!(e.lights()[0].front.n_dot_vp > 0.0 && n.dot(h) < 0.0);
    // ĥ is not even computed in this case.
    assert_eq!(e.lights()[0].half, None);
    let c = lit(&s, point(0.0, 0.5, -0.5), n, Vec4::ONE);
    assert_close(c.front_primary, Vec4::ONE, 0.0);
}

#[test]
fn edge_02_zero_shininess_with_n_dot_h_negative_other_face_shiny() {
    // Two-sided with back shininess 5: Mesa llvmpipe uses the full LIT, whose pow(0, 0) is 0,
    // so the front (srm = 0, n·ĥ < 0) gets no specular. (OSMesa: 0.000000.)
    let (mut s, n) = zero_to_the_zero_state();
    s.model.two_side = true;
    s.back.shininess = 5.0;
    let c = lit(&s, point(0.0, 0.5, -0.5), n, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 0.0);
}

#[test]
fn edge_03_cutoff_90_exponent_0_vertex_behind_or_beside_the_light() {
    let mut s = dark_state();
    s.front.ambient = rgba(0.5, 0.5, 0.5, 1.0);
    let l = &mut s.lights[0];
    l.ambient = Vec4::ONE;
    l.position = rgba(0.0, 0.0, 0.0, 1.0);
    l.spot_direction = v3(1.0, 0.0, 0.0);
    l.spot_cutoff = 90.0;
    // In front of the light (x = 1/√2·… > 0): spot = x⁰ = 1 → ambient 0.5.
    let c = lit(&s, point(0.5, 0.0, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(
        c.front_primary.truncate().extend(0.0),
        rgba(0.5, 0.5, 0.5, 0.0),
        1e-6,
    );
    // Behind (x < 0): 0. Exactly beside (x = 0; cos 90° is taken as exactly 0): the spec's
    // clamped dot gives 0 ≥ 0 → 0⁰ = 1, but Mesa llvmpipe's strict test gives 0. (OSMesa: 0, 0.)
    for v in [point(-0.5, 0.0, -0.5), point(0.0, 0.5, -0.5)] {
        let c = lit(&s, v, Vec3::Z, Vec4::ONE);
        assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 0.0);
    }
}

#[test]
fn edge_04_directional_spotlight_factor_applies() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.8, 0.8, 0.8, 1.0);
    let l = &mut s.lights[0];
    l.position = rgba(0.0, 0.0, 1.0, 0.0);
    l.spot_direction = v3(0.0, 0.01, -1.0);
    l.spot_cutoff = 1.0;
    l.spot_exponent = 2.0;
    // x = −VP̂·ŝ = 1/√1.0001; spot = x² = 1/1.0001 = 0.99990; diffuse = 0.8·0.99990 = 0.79992.
    // (OSMesa: 0.799920.)
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.79992, 0.79992, 0.79992, 1.0), 1e-6);
    // Tilting the spot by more than 1° puts every vertex outside the cone.
    s.lights[0].spot_direction = v3(0.0, 0.1, -1.0); // 5.7°
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 0.0);
}

#[test]
fn edge_05_non_unit_spot_direction_is_normalised() {
    let mut s = dark_state();
    s.front.ambient = Vec4::ONE;
    let l = &mut s.lights[0];
    l.ambient = Vec4::ONE;
    l.position = rgba(0.0, 0.0, 0.0, 1.0);
    l.spot_cutoff = 45.0;
    l.spot_exponent = 1.0;
    // Vertex (0, 0.6, −0.8): x = 0.8 with ŝ = (0,0,−1), whatever the length of sdli.
    for len in [1.0, 0.2, 5.0] {
        s.lights[0].spot_direction = v3(0.0, 0.0, -len);
        let c = lit(&s, point(0.0, 0.6, -0.8), Vec3::Z, Vec4::ONE);
        assert_close(c.front_primary, rgba(0.8, 0.8, 0.8, 1.0), 1e-6);
    }
}

#[test]
fn edge_06_light_position_w_not_one() {
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    let l = &mut s.lights[0];
    l.linear_attenuation = 0.5;
    l.quadratic_attenuation = 0.25;
    // (0, 1, 3, 2) is the point (0, 0.5, 1.5); from V = (0, 0.5, −0.5): d = 2, n·VP̂ = 1,
    // att = 1/(1 + 1 + 1) = 1/3. (OSMesa: 0.333333.)
    l.position = rgba(0.0, 1.0, 3.0, 2.0);
    let c = lit(&s, point(0.0, 0.5, -0.5), Vec3::Z, Vec4::ONE);
    let third = 1.0 / 3.0;
    assert_close(c.front_primary, rgba(third, third, third, 1.0), 1e-6);
}

#[test]
fn edge_07_no_input_clamp_only_output_clamp() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.25, 0.25, -0.5, 1.0);
    s.lights[0].diffuse = rgba(2.0, 3.0, -1.0, 1.0);
    s.front.emission = rgba(0.0, -0.5, 0.0, 1.0);
    // Unclamped inputs: (0.25·2, −0.5 + 0.25·3, (−0.5)(−1)) = (0.5, 0.25, 0.5).
    // (Clamping the inputs first would give (0.25, 0.25, 0).)
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.5, 0.25, 0.5, 1.0), 1e-6);
}

#[test]
fn edge_08_light_position_is_taken_as_stored_eye_coordinates() {
    // The Context freezes POSITION in eye coordinates at glLight time; lighting must use the
    // stored value as is, in the same space as the vertex, with no further transform.
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    s.lights[0].position = rgba(2.0, 0.0, -3.0, 1.0);
    // V = (0, 0, −3): VP̂ = +x. n = +x → 1; n = +z → 0.
    let c = lit(&s, point(0.0, 0.0, -3.0), Vec3::X, Vec4::ONE);
    assert_close(c.front_primary, Vec4::ONE, 1e-6);
    let c = lit(&s, point(0.0, 0.0, -3.0), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
}

#[test]
fn edge_09_two_sided_lighting_provides_the_back_colour_for_back_facing_polygons() {
    // The rasteriser picks the back colour for a ≤ 0 (zero-area or CW under CCW); lighting must
    // provide a back colour lit with −n and the back material.
    let mut s = dark_state();
    s.model.two_side = true;
    s.front.diffuse = rgba(1.0, 0.0, 0.0, 1.0);
    s.back.diffuse = rgba(0.0, 0.0, 1.0, 1.0);
    s.lights[0].position = rgba(0.0, 0.0, 1.0, 0.0);
    // n = −z (a polygon facing away): front unlit, back (−n = +z) fully lit in blue.
    let c = lit(&s, point(0.0, 0.0, -1.0), -Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
    assert_close(c.back_primary, rgba(0.0, 0.0, 1.0, 1.0), 1e-6);
}

#[test]
fn edge_10_each_vertex_is_lit_independently() {
    // Flat shading picks the provoking vertex's colours after lighting; that is only right if
    // each vertex's colours depend on that vertex alone. Reversing the batch reverses the output.
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    s.lights[0].position = rgba(1.0, 1.0, 1.0, 1.0);
    s.lights[0].linear_attenuation = 0.3;
    let eye = [
        point(0.0, 0.0, -1.0),
        point(1.0, 0.0, -2.0),
        point(0.0, 1.0, -3.0),
        point(-1.0, -1.0, -1.0),
    ];
    let normals = [Vec3::Z, Vec3::X, Vec3::Y, v3(0.6, 0.0, 0.8)];
    let setup = LightingSetup::new(&s);
    let mut out = [VertexColors::default(); 4];
    light_vertices(&setup, &eye, &normals, &[], &mut out);
    let (mut er, mut nr) = (eye, normals);
    er.reverse();
    nr.reverse();
    let mut out_r = [VertexColors::default(); 4];
    light_vertices(&setup, &er, &nr, &[], &mut out_r);
    out_r.reverse();
    assert_eq!(out, out_r);
    // And the four vertices really differ.
    assert_ne!(out[0].front_primary, out[1].front_primary);
}

#[test]
fn edge_11_color_material_diffuse_alpha() {
    let mut s = dark_state();
    s.front.diffuse = rgba(0.5, 0.5, 0.5, 1.0);
    s.color_material.enabled = true;
    s.color_material.mode = ColorMaterialMode::Diffuse;
    // dcm = colour (0.4, 0.6, 0.8, 0.3); n·VP̂ = 1 → (0.4, 0.6, 0.8), alpha 0.3.
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, rgba(0.4, 0.6, 0.8, 0.3));
    assert_close(c.front_primary, rgba(0.4, 0.6, 0.8, 0.3), 1e-6);
    // AMBIENT only: the alpha stays dcm.a = 1.
    s.color_material.mode = ColorMaterialMode::Ambient;
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, rgba(0.4, 0.6, 0.8, 0.3));
    assert_eq!(c.front_primary.w, 1.0);
}

#[test]
fn edge_12_light1_defaults_give_ambient_only() {
    let mut s = dark_state();
    s.lights[0].enabled = false;
    s.lights[1].enabled = true;
    s.lights[1].ambient = rgba(0.25, 0.5, 0.75, 1.0);
    s.front.ambient = Vec4::ONE;
    s.front.diffuse = Vec4::ONE;
    s.front.specular = Vec4::ONE;
    // LIGHT1's diffuse and specular are (0,0,0,1): only acm*acli = (0.25, 0.5, 0.75) remains,
    // although n points straight at it. (OSMesa: 0.25 0.5 0.75.)
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.25, 0.5, 0.75, 1.0), 1e-6);
}

#[test]
fn edge_13_rejected_scalar_position_leaves_the_default_light_from_plus_z() {
    // glLightf(GL_POSITION, x) must raise INVALID_ENUM and change nothing (the Context's job;
    // Mesa instead accepts it as (x,0,0,0)). Lighting's part: the untouched default position
    // (0,0,1,0) lights +z fully and +x not at all.
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.lights[0].enabled = true;
    s.model.ambient = BLACK;
    s.front.ambient = BLACK;
    // dcm = 0.8: n = +z → 0.8; n = +x → 0.
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.8, 0.8, 0.8, 1.0), 1e-6);
    let c = lit(&s, point(0.0, 0.0, -1.0), Vec3::X, Vec4::ONE);
    assert_close(c.front_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
}

#[test]
fn edge_02_zero_shininess_with_a_spot_or_an_attenuated_light() {
    // srm = 0 everywhere and n·VP > 0: §2.14.1 gives the specular factor (n⊙ĥ)^0 = 1 for a
    // spot light and an attenuated positional light as for any other. Mesa 22.3.6 takes
    // (n·VP)^(n·VP) for those two (its shininess-zero vertex program feeds n·VP to every input
    // of LIT): a documented difference, conformance/programs/quirk_zero_shininess_spot.c.
    // Light at (0, 0, 2), vertex at the origin with n = (0.6, 0, 0.8): VP̂ = +z, n·VP = 0.8,
    // ĥ = +z, n·ĥ = 0.8 > 0. White specular light and material, everything else black.
    let mut s = dark_state();
    s.lights[0].position = rgba(0.0, 0.0, 2.0, 1.0);
    s.front.specular = Vec4::ONE;
    s.front.shininess = 0.0;
    let n = v3(0.6, 0.0, 0.8);
    // Attenuation 1/(k0 + k1·d) = 1/(0.5 + 0.25·2) = 1: specular = 1·1·1.
    s.lights[0].constant_attenuation = 0.5;
    s.lights[0].linear_attenuation = 0.25;
    let c = lit(&s, point(0.0, 0.0, 0.0), n, Vec4::ONE);
    assert_close(c.front_primary, Vec4::ONE, 1e-6);
    // A spot light aimed at the vertex (exponent 0, cutoff 30): spot = 1, specular 1 again
    // (Mesa: 0.8^0.8 = 0.8365).
    s.lights[0].constant_attenuation = 1.0;
    s.lights[0].linear_attenuation = 0.0;
    s.lights[0].spot_direction = v3(0.0, 0.0, -1.0);
    s.lights[0].spot_cutoff = 30.0;
    let c = lit(&s, point(0.0, 0.0, 0.0), n, Vec4::ONE);
    assert_close(c.front_primary, Vec4::ONE, 1e-6);
}
