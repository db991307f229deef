//! Property tests of the parameter calls: set/get round trips for random valid values, and the
//! typed and GL-style forms agreeing.

use glimmer_state::gl;
use glimmer_state::*;
use proptest::prelude::*;

fn color() -> impl Strategy<Value = Vec4> {
    prop::array::uniform4(-4.0f32..4.0).prop_map(Vec4::from_array)
}

/// A valid light parameter (ranges of §2.14.2).
fn light_param() -> impl Strategy<Value = LightParam> {
    prop_oneof![
        color().prop_map(LightParam::Ambient),
        color().prop_map(LightParam::Diffuse),
        color().prop_map(LightParam::Specular),
        prop::array::uniform4(-100.0f32..100.0).prop_map(|v| LightParam::Position(Vec4::from_array(v))),
        prop::array::uniform3(-10.0f32..10.0).prop_map(|v| LightParam::SpotDirection(Vec3::from_array(v))),
        (0.0f32..=128.0).prop_map(LightParam::SpotExponent),
        prop_oneof![(0.0f32..=90.0), Just(180.0f32)].prop_map(LightParam::SpotCutoff),
        (0.0f32..100.0).prop_map(LightParam::ConstantAttenuation),
        (0.0f32..100.0).prop_map(LightParam::LinearAttenuation),
        (0.0f32..100.0).prop_map(LightParam::QuadraticAttenuation),
    ]
}

fn values(p: &LightParam) -> Vec<f32> {
    let mut out = [0.0f32; 4];
    let n = p.write_fv(&mut out).unwrap();
    out[..n].to_vec()
}

proptest! {
    /// With the identity modelview, glLightfv then glGetLightfv returns exactly the values set,
    /// and only that parameter changes.
    #[test]
    fn light_set_get_round_trip(index in 0usize..8, p in light_param()) {
        let mut light = Light::initial(index);
        let before = light;
        let v = values(&p);
        prop_assert_eq!(light.set_fv(p.pname(), &v, &Mat4::IDENTITY), Ok(()));
        let mut out = [f32::NAN; 4];
        let n = light.get_fv(p.pname(), &mut out).unwrap();
        prop_assert_eq!(&out[..n], &v[..]);
        prop_assert_eq!(light.get(p.pname()), Ok(p));
        // Every other parameter is as before.
        for other in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::POSITION, gl::SPOT_DIRECTION, gl::SPOT_EXPONENT,
                      gl::SPOT_CUTOFF, gl::CONSTANT_ATTENUATION, gl::LINEAR_ATTENUATION, gl::QUADRATIC_ATTENUATION] {
            if other != p.pname() {
                prop_assert_eq!(light.get(other), before.get(other));
            }
        }
    }

    /// The typed call and the GL-style call store the same bits, under any modelview.
    #[test]
    fn typed_and_gl_forms_agree(p in light_param(), m in prop::array::uniform16(-3.0f32..3.0)) {
        let mv = Mat4::from_cols_array(&m);
        let (mut a, mut b) = (Light::initial(1), Light::initial(1));
        prop_assert_eq!(a.set(p, &mv), b.set_fv(p.pname(), &values(&p), &mv));
        prop_assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }

    /// POSITION is M·p and SPOT_DIRECTION is M₃·d, for any modelview.
    #[test]
    fn position_and_direction_transform(v in prop::array::uniform4(-10.0f32..10.0), m in prop::array::uniform16(-3.0f32..3.0)) {
        let mv = Mat4::from_cols_array(&m);
        let mut l = Light::initial(0);
        l.set_fv(gl::POSITION, &v, &mv).unwrap();
        let p = Vec4::from_array(v);
        // Written out: row r of M dotted with p, in Mesa's order.
        let expected: [f32; 4] = std::array::from_fn(|r| m[r] * p.x + m[4 + r] * p.y + m[8 + r] * p.z + m[12 + r] * p.w);
        prop_assert_eq!(l.position.to_array(), expected);
        l.set_fv(gl::SPOT_DIRECTION, &v[..3], &mv).unwrap();
        let expected: [f32; 3] = std::array::from_fn(|r| p.x * m[r] + p.y * m[4 + r] + p.z * m[8 + r]);
        prop_assert_eq!(l.spot_direction.to_array(), expected);
    }

    /// Integer colours survive glLightiv → glGetLightiv to within the conversions' rounding
    /// (f32 has 24 bits, so about 2^8 units near 2^31).
    #[test]
    fn integer_color_round_trip(c in prop::array::uniform4(any::<i32>())) {
        let mut l = Light::initial(0);
        l.set_iv(gl::DIFFUSE, &c, &Mat4::IDENTITY).unwrap();
        let mut out = [0i32; 4];
        l.get_iv(gl::DIFFUSE, &mut out).unwrap();
        for k in 0..4 {
            let diff = (out[k] as i64 - c[k] as i64).abs();
            prop_assert!(diff <= 256, "{} came back as {}", c[k], out[k]);
        }
    }

    /// Material set/get round trips for valid values, on the selected faces only.
    #[test]
    fn material_set_get_round_trip(v in prop::array::uniform4(-4.0f32..4.0), s in 0.0f32..=128.0, face in 0usize..3) {
        let face_enum = [gl::FRONT, gl::BACK, gl::FRONT_AND_BACK][face];
        let (mut f, mut b) = (Material::default(), Material::default());
        set_material_fv(&mut f, &mut b, face_enum, gl::SPECULAR, &v).unwrap();
        set_material_fv(&mut f, &mut b, face_enum, gl::SHININESS, &[s]).unwrap();
        let face = Face::from_gl(face_enum).unwrap();
        for (m, on) in [(&f, face.includes_front()), (&b, face.includes_back())] {
            let expect = if on { (Vec4::from_array(v), s) } else { (Material::default().specular, 0.0) };
            prop_assert_eq!((m.specular, m.shininess), expect);
        }
        let mut out = [0.0f32; 4];
        if face.includes_front() {
            get_material_fv(&f, &b, gl::FRONT, gl::SPECULAR, &mut out).unwrap();
            prop_assert_eq!(out, v);
        }
    }

    /// Light-model set/get round trip.
    #[test]
    fn light_model_round_trip(v in prop::array::uniform4(-4.0f32..4.0), local in any::<bool>(), two in any::<bool>()) {
        let mut m = LightModel::default();
        m.set_fv(gl::LIGHT_MODEL_AMBIENT, &v).unwrap();
        m.set_iv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[local as i32]).unwrap();
        m.set_fv(gl::LIGHT_MODEL_TWO_SIDE, &[two as i32 as f32]).unwrap();
        let mut out = [0.0f32; 4];
        m.get_fv(gl::LIGHT_MODEL_AMBIENT, &mut out).unwrap();
        prop_assert_eq!(out, v);
        prop_assert_eq!(m.get(gl::LIGHT_MODEL_LOCAL_VIEWER), Ok(LightModelParam::LocalViewer(local)));
        prop_assert_eq!(m.get(gl::LIGHT_MODEL_TWO_SIDE), Ok(LightModelParam::TwoSide(two)));
    }
}
