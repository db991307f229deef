//! The matrix builders against matrices worked out by hand from §2.11.2 and the GLU man pages.
//! (tests/mesa_probes.rs compares the same builders with Mesa and GLU bit for bit.)

use glimmer_state::matrix_builders::*;
use glimmer_state::*;

/// Rows of a matrix, for writing expectations the way the spec prints them.
fn rows(m: &Mat4) -> [[f32; 4]; 4] {
    std::array::from_fn(|r| m.row(r).to_array())
}

fn assert_close(actual: &Mat4, expected: [[f32; 4]; 4], tol: f32) {
    for (r, expected_row) in expected.iter().enumerate() {
        for (c, &e) in expected_row.iter().enumerate() {
            let a = rows(actual)[r][c];
            assert!((a - e).abs() <= tol, "entry ({r},{c}): {a} vs {e}\nactual rows: {:?}", rows(actual));
        }
    }
}

#[test]
fn frustum_matches_equation_2_7() {
    // l=−1 r=1 b=−1 t=1 n=1 f=10: 2n/(r−l) = 1, (r+l)/(r−l) = 0, −(f+n)/(f−n) = −11/9,
    // −2fn/(f−n) = −20/9.
    let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    assert_eq!(
        rows(&m),
        [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -11.0 / 9.0, -20.0 / 9.0], [0.0, 0.0, -1.0, 0.0]]
    );
    // An off-centre frustum: l=0 r=2 b=−1 t=3 n=2 f=6: 2n/(r−l) = 2, (r+l)/(r−l) = 1,
    // 2n/(t−b) = 1, (t+b)/(t−b) = 0.5, −(f+n)/(f−n) = −2, −2fn/(f−n) = −6.
    let m = frustum(0.0, 2.0, -1.0, 3.0, 2.0, 6.0).unwrap();
    assert_eq!(
        rows(&m),
        [[2.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.5, 0.0], [0.0, 0.0, -2.0, -6.0], [0.0, 0.0, -1.0, 0.0]]
    );
}

#[test]
fn ortho_matches_equation_2_8() {
    // glOrtho(0, 640, 0, 480, −1, 1): 2/640, −1 ; 2/480, −1 ; −2/2 = −1, 0.
    let m = ortho(0.0, 640.0, 0.0, 480.0, -1.0, 1.0).unwrap();
    assert_eq!(
        rows(&m),
        [[2.0 / 640.0, 0.0, 0.0, -1.0], [0.0, 2.0 / 480.0, 0.0, -1.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    );
    // glOrtho(−2, 2, −1, 3, 1, 5): 0.5, 0 ; 0.5, −0.5 ; −0.5, −1.5.
    let m = ortho(-2.0, 2.0, -1.0, 3.0, 1.0, 5.0).unwrap();
    assert_eq!(
        rows(&m),
        [[0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, -0.5], [0.0, 0.0, -0.5, -1.5], [0.0, 0.0, 0.0, 1.0]]
    );
}

#[test]
fn translate_and_scale() {
    assert_eq!(
        rows(&translate(1.5, -2.0, 3.0)),
        [[1.0, 0.0, 0.0, 1.5], [0.0, 1.0, 0.0, -2.0], [0.0, 0.0, 1.0, 3.0], [0.0, 0.0, 0.0, 1.0]]
    );
    assert_eq!(
        rows(&scale(2.0, 3.0, -4.0)),
        [[2.0, 0.0, 0.0, 0.0], [0.0, 3.0, 0.0, 0.0], [0.0, 0.0, -4.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    );
    // In place, as Mesa does: T(1,2,3) then S(2,2,2) = rows [2 0 0 1; 0 2 0 2; 0 0 2 3; 0 0 0 1].
    let mut m = Mat4::IDENTITY;
    post_translate(&mut m, 1.0, 2.0, 3.0);
    post_scale(&mut m, 2.0, 2.0, 2.0);
    assert_eq!(
        rows(&m),
        [[2.0, 0.0, 0.0, 1.0], [0.0, 2.0, 0.0, 2.0], [0.0, 0.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0]]
    );
    // S then T: the translation is scaled: rows [2 0 0 2; 0 2 0 4; 0 0 2 6; 0 0 0 1].
    let mut m = Mat4::IDENTITY;
    post_scale(&mut m, 2.0, 2.0, 2.0);
    post_translate(&mut m, 1.0, 2.0, 3.0);
    assert_eq!(rows(&m)[0][3], 2.0);
    assert_eq!(rows(&m)[1][3], 4.0);
    assert_eq!(rows(&m)[2][3], 6.0);
}

#[test]
fn rotation_matches_equation_2_6() {
    // 90° about +z: x → y, y → −x (cos 90° is −4.37e-8 in f32, hence the tolerance).
    assert_close(
        &rotate(90.0, 0.0, 0.0, 1.0),
        [[0.0, -1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        1e-7,
    );
    // 90° about +x: y → z, z → −y.
    assert_close(
        &rotate(90.0, 1.0, 0.0, 0.0),
        [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        1e-7,
    );
    // 90° about +y: z → x, x → −z.
    assert_close(
        &rotate(90.0, 0.0, 1.0, 0.0),
        [[0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        1e-7,
    );
    // A negative axis rotates the other way; a non-unit axis is normalised: (0,0,−2) ≡ −90° about z.
    assert_close(
        &rotate(90.0, 0.0, 0.0, -2.0),
        [[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        1e-7,
    );
    // 120° about (1,1,1) permutes the axes: x → y → z → x.
    assert_close(
        &rotate(120.0, 1.0, 1.0, 1.0),
        [[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        1e-6,
    );
    // The same with a scaled axis (normalised first).
    assert_close(&rotate(120.0, 3.0, 3.0, 3.0), rows(&rotate(120.0, 1.0, 1.0, 1.0)), 1e-6);
}

#[test]
fn degenerate_rotations_do_nothing() {
    // Mesa: angle 0, the zero axis and an axis shorter than 1e-4 leave the matrix alone.
    assert_eq!(rotate(0.0, 1.0, 2.0, 3.0), Mat4::IDENTITY);
    assert_eq!(rotate(10.0, 0.0, 0.0, 0.0), Mat4::IDENTITY);
    // |(5e-5, 0, 5e-5)| = 7.07e-5 ≤ 1e-4.
    assert_eq!(rotate(10.0, 0.00005, 0.0, 0.00005), Mat4::IDENTITY);
    // |(1e-4, 0, 1e-4)| = 1.41e-4 > 1e-4: a real rotation.
    assert_ne!(rotate(10.0, 0.0001, 0.0, 0.0001), Mat4::IDENTITY);
    let base = Mat4::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0]);
    let mut m = base;
    post_rotate(&mut m, 10.0, 0.0, 0.0, 0.0);
    post_rotate(&mut m, 0.0, 0.0, 1.0, 0.0);
    assert_eq!(m, base, "no multiplication at all");
}

#[test]
fn perspective_matches_glu() {
    // gluPerspective(90, 2, 1, 3): f = cot(45°) = 1; f/aspect = 0.5; (far+near)/(near−far) = −2;
    // 2·far·near/(near−far) = −3.
    assert_close(
        &perspective(90.0, 2.0, 1.0, 3.0),
        [[0.5, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -2.0, -3.0], [0.0, 0.0, -1.0, 0.0]],
        1e-7,
    );
    // gluPerspective(60, 1, 1, 10): cot(30°) = √3 = 1.7320508; −11/9; −20/9.
    assert_close(
        &perspective(60.0, 1.0, 1.0, 10.0),
        [[1.7320508, 0.0, 0.0, 0.0], [0.0, 1.7320508, 0.0, 0.0], [0.0, 0.0, -11.0 / 9.0, -20.0 / 9.0], [0.0, 0.0, -1.0, 0.0]],
        1e-6,
    );
    // Where GLU returns early: no change.
    assert_eq!(perspective(30.0, 1.6, 2.0, 2.0), Mat4::IDENTITY);
    assert_eq!(perspective(0.0, 1.0, 1.0, 10.0), Mat4::IDENTITY);
    assert_eq!(perspective(45.0, 0.0, 1.0, 10.0), Mat4::IDENTITY);
}

#[test]
fn look_at_matches_glu() {
    // Eye (0,0,5) looking at the origin with +y up: no rotation, a translation by −5 in z.
    let m = look_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y);
    assert_eq!(
        rows(&m),
        [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -5.0], [0.0, 0.0, 0.0, 1.0]]
    );
    // Eye (5,0,0) looking at the origin, +y up: forward = −x, side = forward × up = −z,
    // up' = side × forward = +y. Rows: side (0,0,−1), up (0,1,0), −forward (1,0,0); then
    // the translation −R·eye = (0, 0, −5).
    let m = look_at(Vec3::new(5.0, 0.0, 0.0), Vec3::ZERO, Vec3::Y);
    assert_eq!(
        rows(&m),
        [[0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, -5.0], [0.0, 0.0, 0.0, 1.0]]
    );
    // The eye maps to the origin and the centre onto the −z axis.
    let (eye, center) = (DVec3::new(1.0, 2.0, 3.0), DVec3::new(-1.0, 0.5, 2.0));
    let m = look_at(eye, center, DVec3::Z);
    let e = m * eye.as_vec3().extend(1.0);
    assert!(e.truncate().length() < 1e-6, "{e}");
    let c = m * center.as_vec3().extend(1.0);
    let dist = (center - eye).length() as f32;
    assert!((c.x.abs() < 1e-6) && (c.y.abs() < 1e-6) && (c.z + dist).abs() < 1e-5, "{c}");
}

#[test]
fn post_forms_multiply_on_the_right() {
    let base = translate(1.0, 2.0, 3.0);
    let f = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    let mut m = base;
    post_frustum(&mut m, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    assert_eq!(m, base * f);
    let mut m = base;
    post_perspective(&mut m, 60.0, 1.0, 1.0, 10.0);
    assert_eq!(m, base * perspective(60.0, 1.0, 1.0, 10.0));
    let mut stack = MatrixStack::for_mode(MatrixMode::Projection);
    stack.load(base);
    stack.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    assert_eq!(*stack.top(), base * ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap());
    assert_eq!(stack.frustum(0.0, 0.0, -1.0, 1.0, 1.0, 2.0), Err(GlError::InvalidValue));
}
