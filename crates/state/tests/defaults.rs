//! Every initial value of Table 2.10 (GL 2.1) for the lighting state, read through the fields and
//! through the glGet-style queries.

use glimmer_state::gl;
use glimmer_state::*;

const BLACK: Vec4 = Vec4::new(0.0, 0.0, 0.0, 1.0);

/// FLOAT_TO_INT of the default colour components, worked out by hand:
/// 1.0 → 2147483647·1 = 2147483647;
/// 0.2f32 = 0.20000000298023224 → 2147483647·0.20000000298023224 = 429496735.8… → 429496735;
/// 0.8f32 = 0.800000011920929 → 2147483647·0.800000011920929 = 1717986943.2… → 1717986943.
const I_ONE: i32 = 2147483647;
const I_02: i32 = 429496735;
const I_08: i32 = 1717986943;

fn fv(light: &Light, pname: u32) -> Vec<f32> {
    let mut out = [f32::NAN; 4];
    let n = light.get_fv(pname, &mut out).expect("valid pname");
    out[..n].to_vec()
}

fn iv(light: &Light, pname: u32) -> Vec<i32> {
    let mut out = [i32::MIN; 4];
    let n = light.get_iv(pname, &mut out).expect("valid pname");
    out[..n].to_vec()
}

#[test]
fn light0_defaults() {
    let l = Light::initial(0);
    assert!(!l.enabled);
    assert_eq!(l.ambient, BLACK);
    assert_eq!(l.diffuse, Vec4::ONE, "only LIGHT0 has white diffuse");
    assert_eq!(l.specular, Vec4::ONE, "only LIGHT0 has white specular");
    assert_eq!(l.position, Vec4::new(0.0, 0.0, 1.0, 0.0));
    assert_eq!(l.spot_direction, Vec3::new(0.0, 0.0, -1.0));
    assert_eq!((l.spot_exponent, l.spot_cutoff), (0.0, 180.0));
    assert_eq!((l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation), (1.0, 0.0, 0.0));
    assert!(!l.is_positional() && !l.is_spot());

    assert_eq!(fv(&l, gl::AMBIENT), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(fv(&l, gl::DIFFUSE), [1.0; 4]);
    assert_eq!(fv(&l, gl::SPECULAR), [1.0; 4]);
    assert_eq!(fv(&l, gl::POSITION), [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(fv(&l, gl::SPOT_DIRECTION), [0.0, 0.0, -1.0]);
    assert_eq!(fv(&l, gl::SPOT_EXPONENT), [0.0]);
    assert_eq!(fv(&l, gl::SPOT_CUTOFF), [180.0]);
    assert_eq!(fv(&l, gl::CONSTANT_ATTENUATION), [1.0]);
    assert_eq!(fv(&l, gl::LINEAR_ATTENUATION), [0.0]);
    assert_eq!(fv(&l, gl::QUADRATIC_ATTENUATION), [0.0]);

    assert_eq!(iv(&l, gl::AMBIENT), [0, 0, 0, I_ONE]);
    assert_eq!(iv(&l, gl::DIFFUSE), [I_ONE; 4]);
    assert_eq!(iv(&l, gl::SPECULAR), [I_ONE; 4]);
    assert_eq!(iv(&l, gl::POSITION), [0, 0, 1, 0]);
    assert_eq!(iv(&l, gl::SPOT_DIRECTION), [0, 0, -1]);
    assert_eq!(iv(&l, gl::SPOT_EXPONENT), [0]);
    assert_eq!(iv(&l, gl::SPOT_CUTOFF), [180]);
    assert_eq!(iv(&l, gl::CONSTANT_ATTENUATION), [1]);
    assert_eq!(iv(&l, gl::LINEAR_ATTENUATION), [0]);
    assert_eq!(iv(&l, gl::QUADRATIC_ATTENUATION), [0]);
}

#[test]
fn lights_1_to_7_defaults() {
    let all = Light::initial_set();
    assert_eq!(all.len(), 8, "GL_MAX_LIGHTS is 8");
    assert_eq!(all[0], Light::initial(0));
    for (i, l) in all.iter().enumerate().skip(1) {
        assert!(!l.enabled, "light {i}");
        assert_eq!(l.ambient, BLACK, "light {i}");
        assert_eq!(l.diffuse, BLACK, "light {i}: diffuse is black for i > 0");
        assert_eq!(l.specular, BLACK, "light {i}: specular is black for i > 0");
        assert_eq!(l.position, Vec4::new(0.0, 0.0, 1.0, 0.0), "light {i}");
        assert_eq!(l.spot_direction, Vec3::new(0.0, 0.0, -1.0), "light {i}");
        assert_eq!((l.spot_exponent, l.spot_cutoff), (0.0, 180.0), "light {i}");
        assert_eq!((l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation), (1.0, 0.0, 0.0));
        assert_eq!(fv(l, gl::DIFFUSE), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(iv(l, gl::SPECULAR), [0, 0, 0, I_ONE]);
    }
}

#[test]
fn light_model_defaults() {
    let m = LightModel::default();
    assert_eq!(m.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    assert!(!m.local_viewer);
    assert!(!m.two_side);
    assert_eq!(m.color_control, ColorControl::SingleColor);

    let mut f = [0.0f32; 4];
    assert_eq!(m.get_fv(gl::LIGHT_MODEL_AMBIENT, &mut f), Ok(4));
    assert_eq!(f, [0.2, 0.2, 0.2, 1.0]);
    let mut i = [0i32; 4];
    assert_eq!(m.get_iv(gl::LIGHT_MODEL_AMBIENT, &mut i), Ok(4));
    assert_eq!(i, [I_02, I_02, I_02, I_ONE]);
    assert_eq!(m.get_iv(gl::LIGHT_MODEL_LOCAL_VIEWER, &mut i), Ok(1));
    assert_eq!(i[0], 0);
    assert_eq!(m.get_iv(gl::LIGHT_MODEL_TWO_SIDE, &mut i), Ok(1));
    assert_eq!(i[0], 0);
    assert_eq!(m.get_iv(gl::LIGHT_MODEL_COLOR_CONTROL, &mut i), Ok(1));
    assert_eq!(i[0], gl::SINGLE_COLOR as i32);
    assert_eq!(m.get_fv(gl::LIGHT_MODEL_COLOR_CONTROL, &mut f), Ok(1));
    assert_eq!(f[0], 33273.0, "SINGLE_COLOR = 0x81F9 = 33273");
}

#[test]
fn material_defaults_front_and_back() {
    let front = Material::default();
    let back = Material::default();
    for (face, m) in [(gl::FRONT, &front), (gl::BACK, &back)] {
        assert_eq!(m.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
        assert_eq!(m.diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
        assert_eq!(m.specular, BLACK);
        assert_eq!(m.emission, BLACK);
        assert_eq!(m.shininess, 0.0);
        assert_eq!(m.color_indexes, [0.0, 1.0, 1.0]);

        let mut f = [f32::NAN; 4];
        let mut i = [i32::MIN; 4];
        let q = |pname, f: &mut [f32; 4]| get_material_fv(&front, &back, face, pname, f);
        assert_eq!(q(gl::AMBIENT, &mut f), Ok(4));
        assert_eq!(f, [0.2, 0.2, 0.2, 1.0]);
        assert_eq!(q(gl::DIFFUSE, &mut f), Ok(4));
        assert_eq!(f, [0.8, 0.8, 0.8, 1.0]);
        assert_eq!(q(gl::SPECULAR, &mut f), Ok(4));
        assert_eq!(f, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(q(gl::EMISSION, &mut f), Ok(4));
        assert_eq!(f, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(q(gl::SHININESS, &mut f), Ok(1));
        assert_eq!(f[0], 0.0);
        assert_eq!(q(gl::COLOR_INDEXES, &mut f), Ok(3));
        assert_eq!(f[..3], [0.0, 1.0, 1.0]);

        assert_eq!(get_material_iv(&front, &back, face, gl::AMBIENT, &mut i), Ok(4));
        assert_eq!(i, [I_02, I_02, I_02, I_ONE]);
        assert_eq!(get_material_iv(&front, &back, face, gl::DIFFUSE, &mut i), Ok(4));
        assert_eq!(i, [I_08, I_08, I_08, I_ONE]);
        assert_eq!(get_material_iv(&front, &back, face, gl::COLOR_INDEXES, &mut i), Ok(3));
        assert_eq!(i[..3], [0, 1, 1]);
    }
}

#[test]
fn color_material_and_lighting_state_defaults() {
    let cm = ColorMaterial::default();
    assert!(!cm.enabled, "COLOR_MATERIAL is disabled");
    assert_eq!(cm.face, Face::FrontAndBack);
    assert_eq!(cm.mode, ColorMaterialMode::AmbientAndDiffuse);

    let s = LightingState::default();
    assert!(!s.enabled, "LIGHTING is disabled");
    assert_eq!(s.lights, Light::initial_set());
    assert_eq!(s.model, LightModel::default());
    assert_eq!((s.front, s.back), (Material::default(), Material::default()));
    assert_eq!(s.color_material, cm);
    assert_eq!(s.enabled_lights().count(), 0);
}

#[test]
fn matrix_stack_defaults() {
    for mode in [MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture] {
        let s = MatrixStack::for_mode(mode);
        assert_eq!(s.depth(), 1, "{mode:?}: one matrix initially");
        assert_eq!(*s.top(), Mat4::IDENTITY, "{mode:?}: the identity");
    }
    assert_eq!(MatrixStack::for_mode(MatrixMode::Modelview).max_depth(), 32);
    assert_eq!(MatrixStack::for_mode(MatrixMode::Projection).max_depth(), 32);
    assert_eq!(MatrixStack::for_mode(MatrixMode::Texture).max_depth(), 10);
}
