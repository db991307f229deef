//! GL_FOG (§3.10) through the Rust API: the fog factor and blend worked by hand on quads at a
//! known eye distance, and glFog's state. Lit, unlit, flat, line, point, blended and list
//! cases under a perspective projection are pinned against Mesa bit for bit by
//! conformance/programs/fog.c (tile hashes).

use glimmer::{gl, Capability, Context, Fog, FogMode, StateValue, Vec4};

/// A red quad covering the viewport at eye z = −2 (orthographic: the fog coordinate |z_e| = 2
/// at every fragment), blue fog; the pixel at (2, 2).
fn fogged_red(setup: impl FnOnce(&mut Context)) -> [u8; 4] {
    let mut c = Context::new(4, 4).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_ortho(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.enable(Capability::FOG);
    c.fog(Fog::Color(Vec4::new(0.0, 0.0, 1.0, 1.0))).unwrap();
    setup(&mut c);
    c.gl_color4f(1.0, 0.0, 0.0, 1.0);
    c.gl_begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        c.gl_vertex4f(x, y, -2.0, 1.0);
    }
    c.gl_end();
    assert_eq!(c.gl_get_error(), 0);
    let p = c.framebuffer().read_rgba8(2, 2, 1, 1);
    [p[0], p[1], p[2], p[3]]
}

#[test]
fn linear_fog_by_hand() {
    // start 1, end 5: f = (5 − 2)/(5 − 1) = 0.75, as Mesa computes it 2·(−1/4) + 5/4.
    // red = 1·0.75 + 0·0.25 = 0.75 → 191.25 → 191; blue = 0·0.75 + 1·0.25 → 63.75 → 64.
    let px = fogged_red(|c| {
        c.fog(Fog::Mode(FogMode::Linear)).unwrap();
        c.fog(Fog::Start(1.0)).unwrap();
        c.fog(Fog::End(5.0)).unwrap();
    });
    assert_eq!(px, [191, 0, 64, 255], "the alpha is not fogged");
    // Beyond the end the factor is clamped to 0: all fog colour.
    let px = fogged_red(|c| {
        c.fog(Fog::Mode(FogMode::Linear)).unwrap();
        c.fog(Fog::End(1.5)).unwrap();
    });
    assert_eq!(px, [0, 0, 255, 255]);
}

#[test]
fn exponential_fogs_by_hand() {
    // GL_EXP, density 0.5: f = e^(−0.5·2) = 0.367879; red 93.81 → 94, blue 161.19 → 161.
    let px = fogged_red(|c| {
        c.fog(Fog::Mode(FogMode::Exp)).unwrap();
        c.fog(Fog::Density(0.5)).unwrap();
    });
    assert_eq!(px, [94, 0, 161, 255]);
    // GL_EXP2, density 0.4: f = e^(−(0.4·2)²) = e^−0.64 = 0.527292; red 134.46 → 134, blue 120.54 → 121.
    let px = fogged_red(|c| {
        c.fog(Fog::Mode(FogMode::Exp2)).unwrap();
        c.fog(Fog::Density(0.4)).unwrap();
    });
    assert_eq!(px, [134, 0, 121, 255]);
    // Density 0: f = 2^0 = 1, no fog.
    let px = fogged_red(|c| c.fog(Fog::Density(0.0)).unwrap());
    assert_eq!(px, [255, 0, 0, 255]);
}

/// GL_FOG_COORD_SRC = GL_FOG_COORD takes the current fog coordinate, which stays 0 (glFogCoord
/// is not implemented): linear fog with start 0, end 1 gives f = 1 whatever the depth.
#[test]
fn the_fog_coordinate_source() {
    let px = fogged_red(|c| {
        c.fog(Fog::Mode(FogMode::Linear)).unwrap();
        c.gl_fogi(gl::FOG_COORD_SRC, gl::FOG_COORD as i32);
    });
    assert_eq!(px, [255, 0, 0, 255]);
}

fn floats(c: &mut Context, pname: u32) -> Vec<f64> {
    match c.get_state(pname) {
        Ok(StateValue::Floats(v) | StateValue::Normalized(v)) => v,
        other => panic!("{pname:#x}: {other:?}"),
    }
}

#[test]
fn fog_state_is_validated_queried_and_pushed() {
    let mut c = Context::new(4, 4).unwrap();
    // Table 6.9's defaults.
    assert_eq!(c.get_state(gl::FOG_MODE), Ok(StateValue::Enums(vec![gl::EXP])));
    assert_eq!(floats(&mut c, gl::FOG_DENSITY), [1.0]);
    assert_eq!(floats(&mut c, gl::FOG_END), [1.0]);
    assert_eq!(floats(&mut c, gl::FOG_COLOR), [0.0; 4]);
    assert!(!c.gl_is_enabled(gl::FOG));
    // Errors change nothing.
    c.gl_fogf(gl::FOG_DENSITY, -0.5);
    assert_eq!(c.gl_get_error(), gl::INVALID_VALUE);
    c.gl_fogi(gl::FOG_MODE, gl::ZERO as i32);
    assert_eq!(c.gl_get_error(), gl::INVALID_ENUM);
    c.gl_fogf(0x1234, 1.0);
    assert_eq!(c.gl_get_error(), gl::INVALID_ENUM);
    assert_eq!(floats(&mut c, gl::FOG_DENSITY), [1.0]);
    // The colour is clamped; glFogf pads with zeros (Mesa); glFogiv converts colours as signed
    // integers (i32::MAX → 1, 2^30 → 0.5).
    c.gl_fogfv(gl::FOG_COLOR, &[2.0, -1.0, 0.5, 0.25]);
    assert_eq!(floats(&mut c, gl::FOG_COLOR), [1.0, 0.0, 0.5, 0.25]);
    c.gl_fogf(gl::FOG_COLOR, 0.5);
    assert_eq!(floats(&mut c, gl::FOG_COLOR), [0.5, 0.0, 0.0, 0.0]);
    c.gl_fogiv(gl::FOG_COLOR, &[i32::MAX, 0, 1 << 30, -(1 << 30)]);
    let fc = floats(&mut c, gl::FOG_COLOR);
    assert_eq!((fc[0], fc[2], fc[3]), (1.0, 0.5, 0.0));
    // FOG_BIT holds the values and the enable.
    c.gl_enable(gl::FOG);
    c.gl_fogi(gl::FOG_MODE, gl::LINEAR as i32);
    c.gl_push_attrib(gl::FOG_BIT);
    c.gl_fogi(gl::FOG_MODE, gl::EXP2 as i32);
    c.gl_fogf(gl::FOG_START, 7.0);
    c.gl_disable(gl::FOG);
    c.gl_pop_attrib();
    assert_eq!(c.get_state(gl::FOG_MODE), Ok(StateValue::Enums(vec![gl::LINEAR])));
    assert_eq!(floats(&mut c, gl::FOG_START), [0.0]);
    assert!(c.gl_is_enabled(gl::FOG));
    assert_eq!(c.gl_get_error(), 0);
}
