//! Viewport/depth-range mapping and vertex/normal transforms.

use glam::{Mat4, Vec3, Vec4};
use glimmer_geometry::{NormalTransform, Viewport, transform_positions};

/// GL window coordinates (y up) of a window position in rasterizer orientation.
fn gl(vp: &Viewport, p: Vec4) -> Vec4 {
    Vec4::new(p.x, vp.framebuffer_height as f32 - p.y, p.z, p.w)
}

#[test]
fn viewport_and_depth_range() {
    let vp = Viewport {
        x: 10,
        y: 20,
        width: 200,
        height: 100,
        near: 0.25,
        far: 0.75,
        framebuffer_height: 150,
    };
    // ndc = (0.5, −0.5, 0.5)/2 = (0.25, −0.25, 0.25)
    // x_w = 0.25·100 + (10 + 100) = 135; y_w = −0.25·50 + (20 + 50) = 57.5;
    // z_w = 0.25·(0.75 − 0.25)/2 + (0.25 + 0.75)/2 = 0.0625 + 0.5 = 0.5625; w = 1/2.
    let p = vp.to_window(Vec4::new(0.5, -0.5, 0.5, 2.0));
    assert_eq!(gl(&vp, p), Vec4::new(135.0, 57.5, 0.5625, 0.5));
    // In rasterizer orientation (Mesa's flipped viewport): y = −0.25·(−50) + (150 − 70) = 92.5.
    assert_eq!(p.y, 92.5);
    // The corners of the view volume land on the viewport's edges and the depth range ends.
    assert_eq!(
        gl(&vp, vp.to_window(Vec4::new(-1.0, -1.0, -1.0, 1.0))),
        Vec4::new(10.0, 20.0, 0.25, 1.0)
    );
    assert_eq!(
        gl(&vp, vp.to_window(Vec4::new(1.0, 1.0, 1.0, 1.0))),
        Vec4::new(210.0, 120.0, 0.75, 1.0)
    );
    // A reversed depth range maps near to 1.
    let rev = Viewport {
        near: 1.0,
        far: 0.0,
        ..Viewport::new(4, 4)
    };
    assert_eq!(rev.to_window(Vec4::new(0.0, 0.0, -1.0, 1.0)).z, 1.0);
}

#[test]
fn flipped_y_uses_mesas_operation_order() {
    // Mesa's state tracker flips y for a window-system framebuffer of height H:
    // y_rast = y_ndc·(−h/2) + (H − (y_vp + h/2)) in f32. Viewport (0, 48, 48, 48), H = 96:
    // y_rast = y_ndc·(−24) + 24, scale and translate exact.
    let vp = Viewport {
        x: 0,
        y: 48,
        width: 48,
        height: 48,
        near: 0.0,
        far: 1.0,
        framebuffer_height: 96,
    };
    let (s, t) = vp.scale_translate();
    assert_eq!((s[1], t[1]), (-24.0, 24.0));
    // The order matters: for y_ndc = −1 + 667·0.001 = −0.33299994… (f32), Mesa's order gives
    // −0.33299994·(−24) + 24 = 31.991998672… while GL-then-flip gives
    // 96 − (−0.33299994·24 + 72) = 31.991996765… (one f32 ulp, 2^−19, apart).
    let y_ndc = -1.0 + 667.0f32 * 0.001;
    let p = vp.to_window(Vec4::new(0.0, y_ndc, 0.0, 1.0));
    assert_eq!(p.y, 31.991_999); // the f32 31.991998672…
    assert_ne!(p.y, 96.0 - (y_ndc * 24.0 + 72.0));
    assert_eq!(96.0 - (y_ndc * 24.0 + 72.0), 31.991_997_f32); // the f32 31.991996765…
    for k in 0..2000 {
        let y_ndc = -1.0 + k as f32 * 0.001;
        let p = vp.to_window(Vec4::new(0.0, y_ndc, 0.0, 1.0));
        assert_eq!(p.y, y_ndc * -24.0 + 24.0, "y_ndc {y_ndc}");
    }
}

#[test]
fn positions_use_the_mvp_product() {
    let mv = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0));
    let p = Mat4::from_scale(Vec3::new(0.25, 0.25, -0.1)); // glOrtho(-4,4,-4,4,-10,10);
    let obj = [Vec4::new(1.0, 1.0, 1.0, 1.0)];
    let (mut eye, mut clip) = ([Vec4::ZERO], [Vec4::ZERO]);
    transform_positions(&mv, &p, &obj, &mut eye, &mut clip);
    // eye = 2·(1,1,1) + (1,2,3) = (3,4,5); clip = (3/4, 4/4, −5/10, 1).
    assert_eq!(eye[0], Vec4::new(3.0, 4.0, 5.0, 1.0));
    assert!(
        (clip[0] - Vec4::new(0.75, 1.0, -0.5, 1.0))
            .abs()
            .max_element()
            < 1e-6
    );
}

#[test]
fn normals_use_the_inverse_transpose_under_non_uniform_scale() {
    // M = scale(2, 4, 1): (M⁻¹)ᵀ = scale(1/2, 1/4, 1); n = (1,1,1) → (0.5, 0.25, 1).
    let t = NormalTransform::new(&Mat4::from_scale(Vec3::new(2.0, 4.0, 1.0)), false, false);
    assert_eq!(t.apply(Vec3::ONE), Vec3::new(0.5, 0.25, 1.0));
    // Shear x' = x + y: M⁻¹ = [[1,−1,0],[0,1,0],[0,0,1]] (rows), so n' = n·M⁻¹ and
    // (1,0,0) → (1,−1,0): the plane x = 0 becomes x' = y'.
    let shear = Mat4::from_cols(Vec4::X, Vec4::new(1.0, 1.0, 0.0, 0.0), Vec4::Z, Vec4::W);
    let t = NormalTransform::new(&shear, false, false);
    assert!(
        (t.apply(Vec3::X) - Vec3::new(1.0, -1.0, 0.0))
            .abs()
            .max_element()
            < 1e-6
    );
    // NORMALIZE: (1,−1,0)/√2.
    let t = NormalTransform::new(&shear, true, false);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert!(
        (t.apply(Vec3::X) - Vec3::new(h, -h, 0.0))
            .abs()
            .max_element()
            < 1e-6
    );
}

#[test]
fn rescale_under_uniform_scale_equals_normalize() {
    // M = 3·R: M⁻¹'s third row has length 1/3, so f = 3 and f·(1/3)·R·n = R·n.
    let m = Mat4::from_rotation_y(0.7) * Mat4::from_scale(Vec3::splat(3.0));
    let rescale = NormalTransform::new(&m, false, true);
    let normalize = NormalTransform::new(&m, true, false);
    let plain = NormalTransform::new(&m, false, false);
    let n = Vec3::new(0.6, 0.0, 0.8);
    assert!((rescale.apply(n) - normalize.apply(n)).abs().max_element() < 1e-6);
    assert!((plain.apply(n).length() - 1.0 / 3.0).abs() < 1e-6);
    let mut out = [Vec3::ZERO; 2];
    rescale.apply_all(&[n, Vec3::Y], &mut out);
    assert!((out[1] - Vec3::Y).abs().max_element() < 1e-6);
}

#[test]
fn singular_modelview_does_not_panic() {
    // Mesa keeps the identity as the inverse of a singular matrix.
    let t = NormalTransform::new(&Mat4::from_scale(Vec3::new(0.0, 1.0, 1.0)), true, true);
    assert_eq!(t.apply(Vec3::new(0.0, 0.0, 2.0)), Vec3::new(0.0, 0.0, 1.0));
    let t = NormalTransform::new(&Mat4::ZERO, false, true);
    assert!(t.apply(Vec3::ONE).is_finite());
    // A zero normal stays zero under NORMALIZE.
    let t = NormalTransform::new(&Mat4::IDENTITY, true, false);
    assert_eq!(t.apply(Vec3::ZERO), Vec3::ZERO);
}

/// The eye-space normal as llvmpipe's vertex program makes it: each component the DP3 of a
/// row of (M⁻¹)ᵀ with n, summed x + (y + z), then NORMALIZE's n'·(1/√(n'·n')). Measured with
/// OSMesa float buffers (crates/lighting/tests/osmesa/t9.c section B): M = [[1,1,0],[1,0,1],
/// [0,1,1]], whose inverse is exact, a directional light (p.x, p.y, 1, 0) and a white diffuse
/// term, so the stored colour is n'·VP̂ (VP̂ normalised on the CPU, in C's order) — the
/// vertex program's order gave it in 2,000 of 2,000 cases, glam's (x + y) + z in 1,165. Two
/// cases where the orders differ, bit for bit.
#[test]
fn normals_transform_and_normalise_as_mesa_does() {
    use glimmer_state::dp3;
    let m = Mat4::from_cols_array(&[1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    let t = NormalTransform::new(&m, true, false);
    let f = f32::from_bits;
    let cases = [
        ([0xbdc3acb1, 0xbe3b66ac], [0xbe9d497d, 0x3fba44f5, 0x3fb0f0ed], 0x3f7f7b1d),
        ([0x3e816c4a, 0xbe5b66c5], [0xbc2148d9, 0x3f6e1285, 0x3f6a5a1d], 0x3f73d2c9),
    ];
    for (p, n, mesa) in cases {
        let vp = Vec3::new(f(p[0]), f(p[1]), 1.0).normalize_or_zero();
        let n = Vec3::new(f(n[0]), f(n[1]), f(n[2]));
        assert_eq!(dp3(t.apply(n), vp).to_bits(), mesa, "n {n}");
    }
}
