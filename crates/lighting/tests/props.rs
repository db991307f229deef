//! Property tests: linearity in the light colours, batch path == scalar path, explain's terms
//! add up to the lit colour.

mod common;
use common::*;
use glimmer_lighting::{LightingSetup, explain, light_vertex, light_vertices};
use glimmer_state::{
    ColorControl, ColorMaterialMode, Face, Light, LightingState, Material, Vec3, Vec4, VertexColors,
};
use proptest::prelude::*;

fn color(lo: f32, hi: f32) -> impl Strategy<Value = Vec4> {
    (lo..hi, lo..hi, lo..hi, lo..hi).prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a))
}

fn unit_vec() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-zero", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

fn light(colors: (f32, f32)) -> impl Strategy<Value = Light> {
    let (lo, hi) = colors;
    (
        any::<bool>(),
        (color(lo, hi), color(lo, hi), color(lo, hi)),
        (
            -5.0f32..5.0,
            -5.0f32..5.0,
            -5.0f32..5.0,
            prop_oneof![Just(0.0f32), Just(1.0f32), 0.5f32..2.0],
        ),
        (unit_vec(), 0.2f32..3.0),
        (
            prop_oneof![Just(180.0f32), 0.0f32..=90.0, Just(90.0f32)],
            prop_oneof![Just(0.0f32), 0.0f32..=128.0],
        ),
        (
            prop_oneof![Just(1.0f32), 0.1f32..2.0],
            prop_oneof![Just(0.0f32), 0.0f32..1.0],
            prop_oneof![Just(0.0f32), 0.0f32..1.0],
        ),
    )
        .prop_map(
            |(
                enabled,
                (ambient, diffuse, specular),
                (x, y, z, w),
                (dir, len),
                (cutoff, exponent),
                (k0, k1, k2),
            )| Light {
                enabled,
                ambient,
                diffuse,
                specular,
                position: Vec4::new(x, y, z, w),
                spot_direction: dir * len,
                spot_exponent: exponent,
                spot_cutoff: cutoff,
                constant_attenuation: k0,
                linear_attenuation: k1,
                quadratic_attenuation: k2,
            },
        )
}

fn material(lo: f32, hi: f32) -> impl Strategy<Value = Material> {
    (
        color(lo, hi),
        color(lo, hi),
        color(lo, hi),
        color(lo, hi),
        prop_oneof![Just(0.0f32), 0.0f32..=128.0],
    )
        .prop_map(
            |(ambient, diffuse, specular, emission, shininess)| Material {
                ambient,
                diffuse,
                specular,
                emission,
                shininess,
                color_indexes: [0.0, 1.0, 1.0],
            },
        )
}

fn face() -> impl Strategy<Value = Face> {
    prop_oneof![
        Just(Face::Front),
        Just(Face::Back),
        Just(Face::FrontAndBack)
    ]
}

fn mode() -> impl Strategy<Value = ColorMaterialMode> {
    prop_oneof![
        Just(ColorMaterialMode::Emission),
        Just(ColorMaterialMode::Ambient),
        Just(ColorMaterialMode::Diffuse),
        Just(ColorMaterialMode::Specular),
        Just(ColorMaterialMode::AmbientAndDiffuse),
    ]
}

/// Random states. `light_colors` bounds the light colours, `material_colors` the materials
/// (scene ambient is bounded like the materials).
fn state(
    light_colors: (f32, f32),
    material_colors: (f32, f32),
) -> impl Strategy<Value = LightingState> {
    let (lo, hi) = material_colors;
    (
        proptest::array::uniform8(light(light_colors)),
        (material(lo, hi), material(lo, hi), color(lo, hi)),
        (any::<bool>(), any::<bool>(), any::<bool>()),
        (any::<bool>(), face(), mode()),
    )
        .prop_map(
            |(
                lights,
                (front, back, ambient),
                (local_viewer, two_side, separate),
                (cm, cm_face, cm_mode),
            )| {
                let mut s = LightingState {
                    enabled: true,
                    lights,
                    front,
                    back,
                    ..Default::default()
                };
                s.model.ambient = ambient;
                s.model.local_viewer = local_viewer;
                s.model.two_side = two_side;
                s.model.color_control = if separate {
                    ColorControl::SeparateSpecularColor
                } else {
                    ColorControl::SingleColor
                };
                s.color_material.enabled = cm;
                s.color_material.face = cm_face;
                s.color_material.mode = cm_mode;
                s
            },
        )
}

fn vertex() -> impl Strategy<Value = (Vec4, Vec3, Vec4)> {
    (
        (
            -3.0f32..3.0,
            -3.0f32..3.0,
            -10.0f32..-0.5,
            prop_oneof![Just(1.0f32), 0.5f32..2.0],
        ),
        unit_vec(),
        color(-0.2, 1.2),
    )
        .prop_map(|((x, y, z, w), n, c)| (Vec4::new(x * w, y * w, z * w, w), n, c))
}

fn max_diff(a: VertexColors, b: VertexColors) -> f32 {
    [
        a.front_primary - b.front_primary,
        a.front_secondary - b.front_secondary,
        a.back_primary - b.back_primary,
        a.back_secondary - b.back_secondary,
    ]
    .iter()
    .map(|d| d.abs().max_element())
    .fold(0.0, f32::max)
}

fn scale_lights(s: &LightingState, k: f32) -> LightingState {
    let mut t = *s;
    for l in &mut t.lights {
        l.ambient *= k;
        l.diffuse *= k;
        l.specular *= k;
    }
    t
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn batch_equals_scalar(s in state((-0.5, 1.5), (-0.5, 1.5)), verts in proptest::collection::vec(vertex(), 1..12)) {
        let eye: Vec<Vec4> = verts.iter().map(|v| v.0).collect();
        let normals: Vec<Vec3> = verts.iter().map(|v| v.1).collect();
        let colors: Vec<Vec4> = verts.iter().map(|v| v.2).collect();
        let setup = LightingSetup::new(&s);
        let mut out = vec![VertexColors::default(); verts.len()];
        prop_assert_eq!(light_vertices(&setup, &eye, &normals, &colors, &mut out), verts.len());
        for (i, v) in verts.iter().enumerate() {
            let r = light_vertex(&s, v.0, v.1, v.2);
            prop_assert!(max_diff(r, out[i]) <= 1e-6, "vertex {}: scalar {:?} batch {:?}", i, r, out[i]);
        }
    }

    /// Lighting is linear in the light colours: scaling every light colour by k scales
    /// (result − ecm − acm*acs) by k. Colours are small and non-negative so nothing clamps:
    /// base ≤ 0.1 + 0.1·1, each light ≤ 3 terms · 0.03, 8 lights → ≤ 0.92 < 1.
    #[test]
    fn linear_in_light_colours(s in state((0.0, 0.03), (0.0, 1.0)), v in vertex(), k in 0.05f32..1.0) {
        let mut s = s;
        s.model.ambient *= 0.1;
        for m in [&mut s.front, &mut s.back] { m.emission *= 0.1; }
        // k0 ≥ 1 keeps att ≤ 1 (so the bound above holds).
        for l in &mut s.lights { l.constant_attenuation = l.constant_attenuation.max(1.0); }
        // A tracked colour may become ecm: keep it ≤ 0.1 like the other emissions.
        let (eye, n, c) = (v.0, v.1, v.2.clamp(Vec4::ZERO, Vec4::ONE) * 0.1);
        let e1 = explain(&s, eye, n, c);
        let ek = explain(&scale_lights(&s, k), eye, n, c);
        for (f1, fk) in [(e1.front, ek.front)].into_iter().chain(e1.back.zip(ek.back)) {
            let base = f1.emission + f1.scene_ambient;
            let lit1 = f1.primary.truncate() + f1.secondary.truncate() - base;
            let litk = fk.primary.truncate() + fk.secondary.truncate() - base;
            prop_assert!(f1.primary_sum.max_element() < 1.0);
            prop_assert!((litk - lit1 * k).abs().max_element() <= 1e-5, "k={} lit1={:?} litk={:?}", k, lit1, litk);
        }
    }

    /// explain's terms add up to what the (independent) batch path produces.
    #[test]
    fn explain_terms_sum_to_the_lit_colour(s in state((-0.5, 1.5), (-0.5, 1.5)), v in vertex()) {
        let e = explain(&s, v.0, v.1, v.2);
        let setup = LightingSetup::new(&s);
        let mut out = [VertexColors::default()];
        light_vertices(&setup, &[v.0], &[v.1], &[v.2], &mut out);
        let separate = s.model.color_control == ColorControl::SeparateSpecularColor;
        let faces = [(e.front, true, out[0].front_primary, out[0].front_secondary)]
            .into_iter()
            .chain(e.back.map(|b| (b, false, out[0].back_primary, out[0].back_secondary)));
        for (fe, front, primary, secondary) in faces {
            let mut sum = fe.emission + fe.scene_ambient;
            let mut spec = Vec3::ZERO;
            for t in e.lights() {
                let ft = if front { t.front } else { t.back };
                sum += ft.ambient + ft.diffuse;
                spec += ft.specular;
            }
            let (p, q) = if separate { (sum, spec) } else { (sum + spec, Vec3::ZERO) };
            let p = p.extend(fe.material.diffuse.w).clamp(Vec4::ZERO, Vec4::ONE);
            let q = q.extend(1.0).clamp(Vec4::ZERO, Vec4::ONE);
            prop_assert!((p - primary).abs().max_element() <= 1e-5, "{:?} vs {:?}", p, primary);
            prop_assert!((q - secondary).abs().max_element() <= 1e-5, "{:?} vs {:?}", q, secondary);
        }
    }
}

#[test]
fn degenerate_inputs_give_finite_colours() {
    // Zero normal, vertex exactly at the light, vertex w = 0, all-zero attenuation,
    // zero spot direction, light position (0,0,0,0): no panic, no NaN.
    let mut s = dark_state();
    s.front.ambient = Vec4::ONE;
    s.front.diffuse = Vec4::ONE;
    s.front.specular = Vec4::ONE;
    s.front.shininess = 5.0;
    s.model.local_viewer = true;
    s.lights[0].position = rgba(1.0, 1.0, -1.0, 1.0);
    s.lights[1].enabled = true;
    s.lights[1].position = rgba(0.0, 0.0, 0.0, 0.0);
    s.lights[1].spot_direction = Vec3::ZERO;
    s.lights[1].spot_cutoff = 45.0;
    s.lights[2].enabled = true;
    s.lights[2].position = rgba(0.0, 0.0, -1.0, 1.0);
    s.lights[2].constant_attenuation = 0.0;
    for (eye, n) in [
        (rgba(1.0, 1.0, -1.0, 1.0), Vec3::Z),
        (rgba(0.0, 0.0, 0.0, 1.0), Vec3::ZERO),
        (rgba(1.0, 2.0, 3.0, 0.0), Vec3::X),
        (rgba(0.0, 0.0, -1.0, 1.0), Vec3::Z),
    ] {
        let c = lit(&s, eye, n, Vec4::ONE);
        for v in [
            c.front_primary,
            c.front_secondary,
            c.back_primary,
            c.back_secondary,
        ] {
            assert!(
                v.is_finite() && v.min_element() >= 0.0 && v.max_element() <= 1.0,
                "{v:?}"
            );
        }
    }
}

#[test]
fn batch_tolerates_short_or_unused_inputs() {
    // Directional light, no COLOR_MATERIAL: positions and colours are not read and may be empty.
    let mut s = dark_state();
    s.front.diffuse = Vec4::ONE;
    let setup = LightingSetup::new(&s);
    assert!(!setup.needs_positions() && !setup.needs_colors());
    let mut out = [VertexColors::default(); 3];
    assert_eq!(
        light_vertices(&setup, &[], &[Vec3::Z, Vec3::X], &[], &mut out),
        2
    );
    assert_close(out[0].front_primary, Vec4::ONE, 1e-6);
    assert_close(out[1].front_primary, rgba(0.0, 0.0, 0.0, 1.0), 1e-6);
    assert_eq!(out[2], VertexColors::default());
    // A positional light needs positions: the count is limited by `eye`.
    s.lights[0].position = rgba(0.0, 0.0, 1.0, 1.0);
    let setup = LightingSetup::new(&s);
    assert!(setup.needs_positions());
    assert_eq!(
        light_vertices(
            &setup,
            &[point(0.0, 0.0, -1.0)],
            &[Vec3::Z, Vec3::Z],
            &[],
            &mut out
        ),
        1
    );
}

proptest! {
    /// Runs of repeated normals (which the batch path lights once) give the scalar results.
    #[test]
    fn repeated_normals_equal_scalar(s in state((-0.5, 1.5), (-0.5, 1.5)), verts in proptest::collection::vec((vertex(), 1usize..4), 1..6)) {
        let mut eye = Vec::new();
        let mut normals = Vec::new();
        let mut colors = Vec::new();
        for (v, repeat) in &verts {
            for _ in 0..*repeat {
                eye.push(v.0);
                normals.push(v.1);
                colors.push(v.2);
            }
        }
        let setup = LightingSetup::new(&s);
        let mut out = vec![VertexColors::default(); eye.len()];
        light_vertices(&setup, &eye, &normals, &colors, &mut out);
        for i in 0..eye.len() {
            let r = light_vertex(&s, eye[i], normals[i], colors[i]);
            prop_assert!(max_diff(r, out[i]) <= 1e-6, "vertex {}: scalar {:?} batch {:?}", i, r, out[i]);
        }
    }
}

/// How far the batch path is from the scalar reference, over many more random states than
/// `batch_equals_scalar` (run: `cargo test --release -p glimmer-lighting --test props --
/// --ignored --nocapture`; `BATCH_ERROR_CASES` sets the count, default 100,000). The only
/// operation the two paths do differently is x^y (`powf` vs the batch pow), so this is the pow
/// error scaled by att·spot·scm*scli and by the spot factor's use in all three terms.
/// Measured 2026-12-14 04:07 UTC, 3 × 100,000 states (≈ 1.8 M vertices, seeds 7, 8, 9): worst 2.4e-7,
/// 2.4e-7, 4.8e-7; 15 % of the vertices differ at all. (With the f64 pow, before the f32 one:
/// worst 1.2e-7 for seed 7, 0.25 % differing.)
#[test]
#[ignore]
fn batch_vs_scalar_error_distribution() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let cases: usize = std::env::var("BATCH_ERROR_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let seed: u8 = std::env::var("BATCH_ERROR_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    let strategy = (
        state((-0.5, 1.5), (-0.5, 1.5)),
        proptest::collection::vec(vertex(), 1..12),
    );
    let (mut worst, mut differing, mut vertices) = (0.0f32, 0usize, 0usize);
    for _ in 0..cases {
        let (s, verts) = strategy.new_tree(&mut runner).unwrap().current();
        let eye: Vec<Vec4> = verts.iter().map(|v| v.0).collect();
        let normals: Vec<Vec3> = verts.iter().map(|v| v.1).collect();
        let colors: Vec<Vec4> = verts.iter().map(|v| v.2).collect();
        let setup = LightingSetup::new(&s);
        let mut out = vec![VertexColors::default(); verts.len()];
        light_vertices(&setup, &eye, &normals, &colors, &mut out);
        for (i, v) in verts.iter().enumerate() {
            let d = max_diff(light_vertex(&s, v.0, v.1, v.2), out[i]);
            worst = worst.max(d);
            differing += usize::from(d > 0.0);
            vertices += 1;
        }
    }
    println!("{vertices} vertices: worst difference {worst:e}, {differing} differ");
    assert!(worst <= 1e-6, "worst difference {worst:e}");
}
