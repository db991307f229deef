//! Work the batch path leaves out must not change a colour: a light whose specular product is
//! zero (GL's default specular is black for lights 1–7) gets no pow, except where the power
//! could overflow and turn 0·∞ into NaN as in the scalar reference.

mod common;
use common::*;
use glimmer_lighting::{LightingSetup, light_vertex, light_vertices};
use glimmer_state::{LightingState, Vec3, Vec4, VertexColors};

/// Light 0 at +z with a black specular, light 1 at (1, 0, 1) with a black diffuse and a white
/// specular; diffuse material 0.5, specular material white, shininess 20.
fn black_specular_state() -> LightingState {
    let mut s = dark_state();
    s.lights[0].specular = rgba(0.0, 0.0, 0.0, 1.0);
    s.lights[1].enabled = true;
    s.lights[1].position = rgba(1.0, 0.0, 1.0, 0.0);
    s.lights[1].diffuse = rgba(0.0, 0.0, 0.0, 1.0);
    s.lights[1].specular = Vec4::ONE;
    s.front.diffuse = rgba(0.5, 0.5, 0.5, 1.0);
    s.front.specular = Vec4::ONE;
    s.front.shininess = 20.0;
    s
}

#[test]
fn a_black_specular_light_leaves_the_other_highlights_alone() {
    // n = +z: light 0 adds 0.5·1·(n·VP̂ = 1) = 0.5 and no specular; light 1 adds no diffuse and
    // (n·ĥ)^20 with ĥ halfway between (1,0,1)/√2 and +z, so n·ĥ = cos 22.5°:
    // cos(22.5°)^20 = 0.923880^20 = 0.205236. Total 0.705236.
    let highlight = 22.5f64.to_radians().cos().powi(20) as f32;
    let expected = 0.5 + highlight;
    let c = lit(&black_specular_state(), point(0.0, 0.0, -1.0), Vec3::Z, Vec4::ONE);
    assert_close(c.front_primary, rgba(expected, expected, expected, 1.0), 1e-6);
}

#[test]
fn black_specular_blocks_equal_the_scalar_path() {
    // Two full blocks and a partial one of normals around the highlight and beyond 90°.
    let s = black_specular_state();
    let normals: Vec<Vec3> = (0..19)
        .map(|i| {
            let a = (i as f32 - 9.0) * 0.2;
            Vec3::new(a.sin(), 0.3 * a.cos(), a.cos()).normalize()
        })
        .collect();
    let eye = vec![point(0.0, 0.0, -1.0); normals.len()];
    let setup = LightingSetup::new(&s);
    let mut out = vec![VertexColors::default(); normals.len()];
    light_vertices(&setup, &eye, &normals, &[], &mut out);
    for (i, n) in normals.iter().enumerate() {
        let r = light_vertex(&s, eye[i], *n, Vec4::ONE);
        assert_close(out[i].front_primary, r.front_primary, 1e-6);
    }
}

#[test]
fn an_overflowing_power_still_gives_the_scalar_nan() {
    // GL_NORMALIZE off and n = (0, 0, 3): n·ĥ = 3 and 3^128 ≈ 1.2e61 overflows f32 to ∞, so the
    // black specular term is 0·(1·∞) = NaN in the reference, which the output clamp makes 1 as
    // Mesa llvmpipe does (tests/osmesa/t8.c): the primary colour is 1, not the diffuse
    // 0.25·3 = 0.75. The batch path must not skip that pow.
    let mut s = dark_state();
    s.lights[0].specular = rgba(0.0, 0.0, 0.0, 1.0);
    s.front.diffuse = rgba(0.25, 0.25, 0.25, 1.0);
    s.front.specular = Vec4::ONE;
    s.front.shininess = 128.0;
    let c = lit(&s, point(0.0, 0.0, -1.0), v3(0.0, 0.0, 3.0), Vec4::ONE);
    assert_eq!(c.front_primary, Vec4::ONE);
    // With shininess 1 the power is finite (3): 0·3 = 0 and the colour is the diffuse 0.75.
    s.front.shininess = 1.0;
    let c = lit(&s, point(0.0, 0.0, -1.0), v3(0.0, 0.0, 3.0), Vec4::ONE);
    assert_eq!(c.front_primary, rgba(0.75, 0.75, 0.75, 1.0));
}
