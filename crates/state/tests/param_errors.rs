//! Every error case of the parameter calls (§2.14.2, Table 2.10; reference §1.7): the error
//! code, and that the call changed nothing.

use glimmer_state::gl;
use glimmer_state::*;

const MV: Mat4 = Mat4::IDENTITY;

/// Run `f` on a copy of `before` and require `err` with the copy unchanged.
fn rejects<T: Clone + PartialEq + std::fmt::Debug>(before: &T, err: GlError, f: impl FnOnce(&mut T) -> GlResult) {
    let mut after = before.clone();
    assert_eq!(f(&mut after), Err(err));
    assert_eq!(&after, before, "a call that raises {err} must not change the state");
}

#[test]
fn light_enum_out_of_range_is_invalid_enum() {
    for i in 0..8 {
        assert_eq!(light_index(gl::LIGHT0 + i), Ok(i as usize));
    }
    for bad in [gl::LIGHT0 + 8, gl::LIGHT0 - 1, 0, gl::LIGHTING, u32::MAX] {
        assert_eq!(light_index(bad), Err(GlError::InvalidEnum), "0x{bad:x}");
    }
}

#[test]
fn light_bad_pname_is_invalid_enum() {
    let light = Light::initial(0);
    for pname in [gl::SHININESS, gl::EMISSION, gl::AMBIENT_AND_DIFFUSE, gl::COLOR_INDEXES, 0, gl::LIGHT0] {
        assert_eq!(light_param_count(pname), None);
        rejects(&light, GlError::InvalidEnum, |l| l.set_fv(pname, &[1.0; 4], &MV));
        rejects(&light, GlError::InvalidEnum, |l| l.set_iv(pname, &[1; 4], &MV));
        rejects(&light, GlError::InvalidEnum, |l| l.set_f(pname, 1.0, &MV));
        rejects(&light, GlError::InvalidEnum, |l| l.set_f_like_mesa(pname, 1.0, &MV));
        let mut out = [7.0f32; 4];
        assert_eq!(light.get_fv(pname, &mut out), Err(GlError::InvalidEnum));
        assert_eq!(out, [7.0; 4], "a failed query writes nothing");
        let mut out = [7i32; 4];
        assert_eq!(light.get_iv(pname, &mut out), Err(GlError::InvalidEnum));
        assert_eq!(out, [7; 4]);
    }
}

#[test]
fn light_ranges_are_invalid_value() {
    let light = Light::initial(3);
    for e in [-1.0, -1e-30, 128.00001, 129.0, f32::INFINITY, f32::NEG_INFINITY] {
        rejects(&light, GlError::InvalidValue, |l| l.set_fv(gl::SPOT_EXPONENT, &[e], &MV));
        rejects(&light, GlError::InvalidValue, |l| l.set(LightParam::SpotExponent(e), &MV));
    }
    for c in [-1.0, -0.001, 90.00001, 91.0, 179.99998, 180.00002, f32::INFINITY] {
        rejects(&light, GlError::InvalidValue, |l| l.set_fv(gl::SPOT_CUTOFF, &[c], &MV));
        rejects(&light, GlError::InvalidValue, |l| l.set(LightParam::SpotCutoff(c), &MV));
    }
    for k in [-1.0, -1e-30, f32::NEG_INFINITY] {
        for pname in [gl::CONSTANT_ATTENUATION, gl::LINEAR_ATTENUATION, gl::QUADRATIC_ATTENUATION] {
            rejects(&light, GlError::InvalidValue, |l| l.set_fv(pname, &[k], &MV));
        }
        rejects(&light, GlError::InvalidValue, |l| l.set(LightParam::LinearAttenuation(k), &MV));
    }
    // Integer forms go through the same check.
    rejects(&light, GlError::InvalidValue, |l| l.set_iv(gl::SPOT_EXPONENT, &[129], &MV));
    rejects(&light, GlError::InvalidValue, |l| l.set_iv(gl::SPOT_CUTOFF, &[91], &MV));
    rejects(&light, GlError::InvalidValue, |l| l.set_iv(gl::QUADRATIC_ATTENUATION, &[-1], &MV));
}

#[test]
fn light_range_limits_are_accepted() {
    let mut l = Light::initial(1);
    for e in [0.0, -0.0, 64.0, 128.0] {
        assert_eq!(l.set_fv(gl::SPOT_EXPONENT, &[e], &MV), Ok(()));
    }
    for c in [0.0, 45.0, 90.0, 180.0] {
        assert_eq!(l.set_fv(gl::SPOT_CUTOFF, &[c], &MV), Ok(()));
        assert_eq!(l.spot_cutoff, c);
    }
    for k in [0.0, -0.0, 2.5, f32::INFINITY] {
        assert_eq!(l.set_fv(gl::CONSTANT_ATTENUATION, &[k], &MV), Ok(()));
    }
    // Mesa llvmpipe accepts NaN for all of them (its checks compare false); so do we.
    for pname in [gl::SPOT_EXPONENT, gl::SPOT_CUTOFF, gl::LINEAR_ATTENUATION] {
        assert_eq!(l.set_fv(pname, &[f32::NAN], &MV), Ok(()));
    }
    assert!(l.spot_exponent.is_nan() && l.spot_cutoff.is_nan() && l.linear_attenuation.is_nan());
}

#[test]
fn scalar_light_calls_with_vector_pnames() {
    let light = Light::initial(0);
    // §2.14.2: a non-vector call with a multi-valued pname is INVALID_ENUM.
    for pname in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::POSITION, gl::SPOT_DIRECTION] {
        rejects(&light, GlError::InvalidEnum, |l| l.set_f(pname, 1.0, &MV));
        rejects(&light, GlError::InvalidEnum, |l| l.set_i(pname, 1, &MV));
    }
    // Mesa 22.3.6 instead pads to (v, 0, 0, 0) without an error (tests/mesa/light_params.c).
    let mut l = light;
    assert_eq!(l.set_f_like_mesa(gl::POSITION, 3.0, &MV), Ok(()));
    assert_eq!(l.position, Vec4::new(3.0, 0.0, 0.0, 0.0));
    // glLighti pads with integer zeros, which Table 2.9 maps to 1/(2^32 − 2) → 2^-32 as f32.
    assert_eq!(l.set_i_like_mesa(gl::AMBIENT, i32::MAX, &MV), Ok(()));
    assert_eq!(l.ambient, Vec4::new(1.0, 2f32.powi(-32), 2f32.powi(-32), 2f32.powi(-32)));
    // The scalar pnames work in both forms; their ranges still apply.
    assert_eq!(l.set_f(gl::SPOT_CUTOFF, 12.0, &MV), Ok(()));
    assert_eq!(l.set_i(gl::SPOT_EXPONENT, 100, &MV), Ok(()));
    assert_eq!((l.spot_cutoff, l.spot_exponent), (12.0, 100.0));
    let before = l;
    rejects(&before, GlError::InvalidValue, |l| l.set_f(gl::SPOT_CUTOFF, 100.0, &MV));
}

#[test]
fn short_slices_are_invalid_value_not_a_panic() {
    let light = Light::initial(0);
    rejects(&light, GlError::InvalidValue, |l| l.set_fv(gl::AMBIENT, &[1.0, 1.0, 1.0], &MV));
    rejects(&light, GlError::InvalidValue, |l| l.set_fv(gl::SPOT_DIRECTION, &[1.0, 1.0], &MV));
    rejects(&light, GlError::InvalidValue, |l| l.set_fv(gl::SPOT_CUTOFF, &[], &MV));
    rejects(&light, GlError::InvalidValue, |l| l.set_iv(gl::POSITION, &[1, 2], &MV));
    let mut out = [9.0f32; 3];
    assert_eq!(light.get_fv(gl::POSITION, &mut out), Err(GlError::InvalidValue));
    assert_eq!(out, [9.0; 3]);
    assert_eq!(light.get_fv(gl::SPOT_DIRECTION, &mut out), Ok(3));

    let model = LightModel::default();
    rejects(&model, GlError::InvalidValue, |m| m.set_fv(gl::LIGHT_MODEL_AMBIENT, &[0.5; 2]));
    let (f, b) = (Material::default(), Material::default());
    rejects(&(f, b), GlError::InvalidValue, |(f, b)| set_material_fv(f, b, gl::FRONT, gl::COLOR_INDEXES, &[1.0]));
}

#[test]
fn light_model_errors() {
    let model = LightModel::default();
    for pname in [gl::POSITION, gl::LIGHTING, gl::AMBIENT, 0] {
        assert_eq!(light_model_param_count(pname), None);
        rejects(&model, GlError::InvalidEnum, |m| m.set_fv(pname, &[1.0; 4]));
        rejects(&model, GlError::InvalidEnum, |m| m.set_iv(pname, &[1; 4]));
        let mut out = [3.0f32; 4];
        assert_eq!(model.get_fv(pname, &mut out), Err(GlError::InvalidEnum));
        assert_eq!(out, [3.0; 4]);
    }
    // COLOR_CONTROL values other than the two enums: INVALID_ENUM (Mesa; the spec's table lists
    // only the two values).
    for v in [0.0, 3.0, gl::SEPARATE_SPECULAR_COLOR as f32 + 0.5, gl::AMBIENT as f32, f32::NAN] {
        rejects(&model, GlError::InvalidEnum, |m| m.set_fv(gl::LIGHT_MODEL_COLOR_CONTROL, &[v]));
    }
    rejects(&model, GlError::InvalidEnum, |m| m.set_iv(gl::LIGHT_MODEL_COLOR_CONTROL, &[gl::AMBIENT as i32]));
    // Spec: glLightModelf(LIGHT_MODEL_AMBIENT) is INVALID_ENUM; Mesa pads it (tested in mesa_probes.rs).
    rejects(&model, GlError::InvalidEnum, |m| m.set_f(gl::LIGHT_MODEL_AMBIENT, 0.5));
    rejects(&model, GlError::InvalidEnum, |m| m.set_i(gl::LIGHT_MODEL_AMBIENT, 5));
    let mut m = model;
    assert_eq!(m.set_f_like_mesa(gl::LIGHT_MODEL_AMBIENT, 0.5), Ok(()));
    assert_eq!(m.ambient, Vec4::new(0.5, 0.0, 0.0, 0.0));
}

#[test]
fn light_model_booleans_are_false_iff_zero() {
    let mut m = LightModel::default();
    for (v, expected) in [(0.5, true), (-3.0, true), (f32::NAN, true), (0.0, false), (-0.0, false), (1.0, true)] {
        m.set_fv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[v]).unwrap();
        m.set_fv(gl::LIGHT_MODEL_TWO_SIDE, &[v]).unwrap();
        assert_eq!((m.local_viewer, m.two_side), (expected, expected), "value {v}");
    }
    m.set_iv(gl::LIGHT_MODEL_TWO_SIDE, &[7]).unwrap();
    assert!(m.two_side);
    m.set_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 0).unwrap();
    assert!(!m.local_viewer);
    m.set(LightModelParam::ColorControl(ColorControl::SeparateSpecularColor));
    assert_eq!(m.color_control, ColorControl::SeparateSpecularColor);
    m.set_fv(gl::LIGHT_MODEL_COLOR_CONTROL, &[gl::SINGLE_COLOR as f32]).unwrap();
    assert_eq!(m.color_control, ColorControl::SingleColor);
}

/// glMaterialfv as a step for [`rejects`].
fn set(face: u32, pname: u32, v: &[f32]) -> impl FnOnce(&mut (Material, Material)) -> GlResult + '_ {
    move |(f, b)| set_material_fv(f, b, face, pname, v)
}

#[test]
fn material_errors() {
    let start = (Material::default(), Material::default());
    // Bad face.
    for face in [gl::LEFT, gl::FRONT_LEFT, 0] {
        rejects(&start, GlError::InvalidEnum, set(face, gl::AMBIENT, &[1.0; 4]));
        // The face is checked first: a bad face with an out-of-range shininess is INVALID_ENUM.
        rejects(&start, GlError::InvalidEnum, set(face, gl::SHININESS, &[500.0]));
    }
    // Bad pname.
    for pname in [gl::POSITION, gl::SPOT_EXPONENT, gl::FRONT, 0] {
        assert_eq!(material_param_count(pname), None);
        rejects(&start, GlError::InvalidEnum, set(gl::FRONT_AND_BACK, pname, &[1.0; 4]));
    }
    // Shininess range.
    for s in [-1.0, -1e-30, 128.00002, 500.0, f32::INFINITY] {
        rejects(&start, GlError::InvalidValue, set(gl::FRONT_AND_BACK, gl::SHININESS, &[s]));
        let mut m = Material::default();
        assert_eq!(m.set(MaterialParam::Shininess(s)), Err(GlError::InvalidValue));
        assert_eq!(m, Material::default());
    }
    rejects(&start, GlError::InvalidValue, |(f, b)| set_material_iv(f, b, gl::FRONT, gl::SHININESS, &[129]));
    // Spec: glMaterialf of a vector pname is INVALID_ENUM.
    for pname in [gl::AMBIENT, gl::EMISSION, gl::AMBIENT_AND_DIFFUSE, gl::COLOR_INDEXES] {
        rejects(&start, GlError::InvalidEnum, |(f, b)| set_material_f(f, b, gl::FRONT, pname, 0.5));
        rejects(&start, GlError::InvalidEnum, |(f, b)| set_material_i(f, b, gl::FRONT, pname, 1));
    }
    rejects(&start, GlError::InvalidEnum, |(f, b)| set_material_f(f, b, gl::LEFT, gl::SHININESS, 1.0));
}

#[test]
fn material_limits_and_faces() {
    let (mut f, mut b) = (Material::default(), Material::default());
    assert_eq!(set_material_fv(&mut f, &mut b, gl::BACK, gl::SHININESS, &[128.0]), Ok(()));
    assert_eq!((f.shininess, b.shininess), (0.0, 128.0));
    assert_eq!(set_material_fv(&mut f, &mut b, gl::FRONT, gl::SHININESS, &[0.0]), Ok(()));
    let c = [0.3, 0.35, 0.4, 0.45];
    assert_eq!(set_material_fv(&mut f, &mut b, gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &c), Ok(()));
    for m in [&f, &b] {
        assert_eq!(m.ambient, Vec4::from_array(c));
        assert_eq!(m.diffuse, Vec4::from_array(c));
    }
    assert_eq!(set_material(&mut f, &mut b, Face::Front, MaterialParam::ColorIndexes([1.5, 2.5, -3.5])), Ok(()));
    assert_eq!((f.color_indexes, b.color_indexes), ([1.5, 2.5, -3.5], [0.0, 1.0, 1.0]));
}

#[test]
fn get_material_errors() {
    let (f, b) = (Material::default(), Material::default());
    let mut out = [5.0f32; 4];
    // glGetMaterial takes FRONT or BACK only.
    for face in [gl::FRONT_AND_BACK, gl::LEFT, 0] {
        assert_eq!(get_material_fv(&f, &b, face, gl::AMBIENT, &mut out), Err(GlError::InvalidEnum));
        let mut iout = [5i32; 4];
        assert_eq!(get_material_iv(&f, &b, face, gl::AMBIENT, &mut iout), Err(GlError::InvalidEnum));
        assert_eq!(iout, [5; 4]);
    }
    // AMBIENT_AND_DIFFUSE is settable but not a query pname.
    assert_eq!(get_material_fv(&f, &b, gl::FRONT, gl::AMBIENT_AND_DIFFUSE, &mut out), Err(GlError::InvalidEnum));
    assert_eq!(f.get_fv(gl::POSITION, &mut out), Err(GlError::InvalidEnum));
    assert_eq!(out, [5.0; 4]);
}

#[test]
fn color_material_errors() {
    let cm = ColorMaterial::default();
    for (face, mode) in [
        (gl::FRONT, gl::SHININESS),
        (gl::FRONT, gl::COLOR_INDEXES),
        (gl::FRONT, gl::POSITION),
        (gl::LEFT, gl::AMBIENT),
        (0, gl::DIFFUSE),
    ] {
        rejects(&cm, GlError::InvalidEnum, |c| c.set(face, mode));
    }
    let mut c = cm;
    assert_eq!(c.set(gl::BACK, gl::EMISSION), Ok(()));
    assert_eq!((c.face, c.mode, c.enabled), (Face::Back, ColorMaterialMode::Emission, false));
    assert_eq!(c.set(gl::FRONT_AND_BACK, gl::SPECULAR), Ok(()));
    assert_eq!((c.face, c.mode), (Face::FrontAndBack, ColorMaterialMode::Specular));
}

#[test]
fn tracked_material_parameters_ignore_gl_material() {
    // Mesa llvmpipe: while COLOR_MATERIAL is enabled, glMaterial of a tracked parameter does nothing.
    let tracking = ColorMaterial { enabled: true, face: Face::Front, mode: ColorMaterialMode::AmbientAndDiffuse };
    let (mut f, mut b) = (Material::default(), Material::default());
    let v = [0.6; 4];
    set_material_fv_except_tracked(&mut f, &mut b, gl::FRONT_AND_BACK, gl::AMBIENT, &v, &tracking).unwrap();
    assert_eq!(f.ambient, Material::default().ambient, "front ambient is tracked");
    assert_eq!(b.ambient, Vec4::splat(0.6), "back is not tracked");
    set_material_fv_except_tracked(&mut f, &mut b, gl::FRONT, gl::SPECULAR, &v, &tracking).unwrap();
    assert_eq!(f.specular, Vec4::splat(0.6), "specular is not tracked");
    let off = ColorMaterial { enabled: false, ..tracking };
    set_material_fv_except_tracked(&mut f, &mut b, gl::FRONT, gl::DIFFUSE, &v, &off).unwrap();
    assert_eq!(f.diffuse, Vec4::splat(0.6), "no tracking while disabled");
    let before = (f, b);
    rejects(&before, GlError::InvalidValue, |(f, b)| {
        set_material_fv_except_tracked(f, b, gl::FRONT, gl::SHININESS, &[-1.0], &tracking)
    });
}

#[test]
fn frustum_and_ortho_errors() {
    use glimmer_state::matrix_builders::{frustum, ortho, post_frustum, post_ortho};
    let bad_frustums = [
        [-1.0, 1.0, -1.0, 1.0, 0.0, 10.0],    // n = 0
        [-1.0, 1.0, -1.0, 1.0, -1.0, 10.0],   // n < 0
        [-1.0, 1.0, -1.0, 1.0, 1.0, 0.0],     // f = 0
        [-1.0, 1.0, -1.0, 1.0, 1.0, -5.0],    // f < 0
        [1.0, 1.0, -1.0, 1.0, 1.0, 10.0],     // l = r
        [-1.0, 1.0, 2.0, 2.0, 1.0, 10.0],     // b = t
        [-1.0, 1.0, -1.0, 1.0, 3.0, 3.0],     // n = f
        [-1.0, 1.0, -1.0, 1.0, 1e-50, 10.0],  // n = 0 as f32 (Mesa converts first)
        [1.0, 1.0 + 1e-12, -1.0, 1.0, 1.0, 10.0], // l = r as f32
    ];
    for [l, r, b, t, n, f] in bad_frustums {
        assert_eq!(frustum(l, r, b, t, n, f), Err(GlError::InvalidValue), "{l} {r} {b} {t} {n} {f}");
        let mut m = Mat4::from_scale(Vec3::splat(2.0));
        assert_eq!(post_frustum(&mut m, l, r, b, t, n, f), Err(GlError::InvalidValue));
        assert_eq!(m, Mat4::from_scale(Vec3::splat(2.0)), "unchanged on error");
    }
    let bad_orthos = [
        [2.0, 2.0, -1.0, 1.0, -1.0, 1.0],
        [-1.0, 1.0, 0.0, 0.0, -1.0, 1.0],
        [-1.0, 1.0, -1.0, 1.0, 1.0, 1.0],
        [-1.0, 1.0, 0.5, 0.5 + 1e-12, -1.0, 1.0],
    ];
    for [l, r, b, t, n, f] in bad_orthos {
        assert_eq!(ortho(l, r, b, t, n, f), Err(GlError::InvalidValue));
        let mut m = Mat4::IDENTITY;
        assert_eq!(post_ortho(&mut m, l, r, b, t, n, f), Err(GlError::InvalidValue));
        assert_eq!(m, Mat4::IDENTITY);
    }
    // Ortho allows negative and reversed near/far, frustum allows reversed sides.
    assert!(ortho(-1.0, 1.0, -1.0, 1.0, -5.0, -10.0).is_ok());
    assert!(frustum(1.0, -1.0, 1.0, -1.0, 2.0, 1.0).is_ok());
}
