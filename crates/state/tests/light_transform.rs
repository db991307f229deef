//! §2.14.2: POSITION is transformed by the modelview current at the glLight call, SPOT_DIRECTION
//! by its upper-left 3×3 only. Expected values are worked out by hand.

use glimmer_state::gl;
use glimmer_state::matrix_builders::translate;
use glimmer_state::*;

#[test]
fn position_is_translated() {
    let mut l = Light::initial(0);
    let mv = translate(10.0, 20.0, 30.0);
    // (1,2,3,1) + w·(10,20,30) = (11,22,33,1).
    l.set_fv(gl::POSITION, &[1.0, 2.0, 3.0, 1.0], &mv).unwrap();
    assert_eq!(l.position, Vec4::new(11.0, 22.0, 33.0, 1.0));
    // w = 2: the translation is applied twice: (1+20, 2+40, 3+60, 2); w is kept.
    l.set_fv(gl::POSITION, &[1.0, 2.0, 3.0, 2.0], &mv).unwrap();
    assert_eq!(l.position, Vec4::new(21.0, 42.0, 63.0, 2.0));
    // A directional light (w = 0) ignores the translation.
    l.set(LightParam::Position(Vec4::new(1.0, 2.0, 3.0, 0.0)), &mv).unwrap();
    assert_eq!(l.position, Vec4::new(1.0, 2.0, 3.0, 0.0));
    assert!(!l.is_positional());
    // The query returns the stored eye-space value, not what was passed.
    let mut out = [0.0; 4];
    l.get_fv(gl::POSITION, &mut out).unwrap();
    assert_eq!(out, [1.0, 2.0, 3.0, 0.0]);
}

#[test]
fn position_is_rotated() {
    let mut l = Light::initial(0);
    // Rotation by 90° about z maps x → y and y → −x. glRotatef computes sin/cos of 90° in f32,
    // so cos is −4.37e-8 rather than 0: build the exact matrix by hand instead.
    let rot90z = Mat4::from_cols(Vec4::Y, -Vec4::X, Vec4::Z, Vec4::W);
    l.set_fv(gl::POSITION, &[1.0, 2.0, 3.0, 1.0], &rot90z).unwrap();
    assert_eq!(l.position, Vec4::new(-2.0, 1.0, 3.0, 1.0));
    // Rotate then translate (modelview = T(5,0,0)·R): (−2+5, 1, 3).
    let mv = translate(5.0, 0.0, 0.0) * rot90z;
    l.set_fv(gl::POSITION, &[1.0, 2.0, 3.0, 1.0], &mv).unwrap();
    assert_eq!(l.position, Vec4::new(3.0, 1.0, 3.0, 1.0));
}

#[test]
fn spot_direction_uses_only_the_upper_left_3x3() {
    let mut l = Light::initial(0);
    // A translation must not move a direction.
    l.set_fv(gl::SPOT_DIRECTION, &[0.0, 1.0, -1.0], &translate(10.0, 20.0, 30.0)).unwrap();
    assert_eq!(l.spot_direction, Vec3::new(0.0, 1.0, -1.0));
    // Rotation by 90° about z: (1,2,3) → (−2,1,3); the translation part is ignored.
    let mv = Mat4::from_cols(Vec4::Y, -Vec4::X, Vec4::Z, Vec4::new(7.0, 8.0, 9.0, 1.0));
    l.set_fv(gl::SPOT_DIRECTION, &[1.0, 2.0, 3.0], &mv).unwrap();
    assert_eq!(l.spot_direction, Vec3::new(-2.0, 1.0, 3.0));
    // Non-uniform scale diag(2,3,4): the direction is scaled by M (the inverse transpose would
    // divide instead) and not renormalised: (1,1,1) → (2,3,4).
    let scale = Mat4::from_scale(Vec3::new(2.0, 3.0, 4.0));
    l.set(LightParam::SpotDirection(Vec3::ONE), &scale).unwrap();
    assert_eq!(l.spot_direction, Vec3::new(2.0, 3.0, 4.0));
    // A projective bottom row does not matter either.
    let mut projective = Mat4::IDENTITY;
    projective.x_axis.w = 0.5;
    projective.w_axis = Vec4::new(1.0, 1.0, 1.0, 3.0);
    l.set_fv(gl::SPOT_DIRECTION, &[0.0, 0.0, -1.0], &projective).unwrap();
    assert_eq!(l.spot_direction, Vec3::new(0.0, 0.0, -1.0));
}

#[test]
fn integer_positions_and_directions_are_plain_numbers() {
    let mut l = Light::initial(0);
    l.set_iv(gl::POSITION, &[1, -2, 3, 1], &translate(1.0, 1.0, 1.0)).unwrap();
    assert_eq!(l.position, Vec4::new(2.0, -1.0, 4.0, 1.0));
    l.set_iv(gl::SPOT_DIRECTION, &[5, -7, 0], &Mat4::IDENTITY).unwrap();
    assert_eq!(l.spot_direction, Vec3::new(5.0, -7.0, 0.0));
}
