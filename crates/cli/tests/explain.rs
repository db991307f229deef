//! `explain` derives each pixel again on the CPU, term by term: its final colour must equal
//! what `render` wrote there within 1/255.

mod common;
use common::*;

use glimmer_cli::explain::{explain_pixel, find_hit};
use glimmer_cli::render::{prepare, render_frame};
use glimmer_cli::scene::load_scene;

/// Explain a grid of pixels of an example at a small size; returns (pixels checked, covered).
fn check_example(name: &str, size: (u32, u32), step: u32) -> (usize, usize) {
    let (scene, source) = load_scene(&examples_dir().join(name)).unwrap();
    let prepared = prepare(scene, &source.dir()).unwrap();
    let frame = render_frame(&prepared, 0.0, Some(size)).unwrap();
    let (mut checked, mut covered) = (0, 0);
    let mut bad = Vec::new();
    for y in (step / 2..size.1).step_by(step as usize) {
        for x in (step / 2..size.0).step_by(step as usize) {
            let e = explain_pixel(&prepared, &frame, x, y);
            let computed = e.computed.expect("a colour");
            checked += 1;
            if find_hit(&prepared, &frame, x, y).is_some() {
                covered += 1;
            }
            let diff = (0..4).map(|i| (computed[i] as i32 - e.rendered[i] as i32).abs()).max().unwrap();
            if diff > 1 {
                bad.push(format!("({x}, {y}): explain {computed:?}, render {:?}", e.rendered));
            }
        }
    }
    assert!(bad.is_empty(), "{name}: {} of {checked} pixels disagree:\n{}", bad.len(), bad.join("\n"));
    (checked, covered)
}

#[test]
fn explain_agrees_with_render_on_the_gallery() {
    let (checked, covered) = check_example("teapots.toml", (250, 300), 7);
    assert!(covered > checked / 10, "only {covered} of {checked} pixels hit a teapot");
}

#[test]
fn explain_agrees_with_render_on_lighting_examples() {
    for name in [
        "material-spheres.toml",
        "spot.toml",
        "attenuation.toml",
        "two-sided.toml",
        "local-viewer.toml",
        "separate-specular.toml",
        "movelight.toml",
        "emissive-night.toml",
        "sun.toml",
        "flat-vs-smooth.toml",
        "red-in-blue.toml",
    ] {
        let (checked, covered) = check_example(name, (120, 90), 5);
        assert!(covered > 0 && covered < checked, "{name}: {covered} of {checked} covered");
    }
}

#[test]
fn explain_prints_every_term_and_the_verdict() {
    // The emerald teapot of the gallery: front-facing, one light, smooth.
    let out = expect_success(glimmer().args(["explain", "--pixel", "62,69"]).arg(examples_dir().join("teapots.toml")));
    for needle in [
        "pixel (62, 69) in image coordinates (top-left origin) = GL window (62, 530)",
        "objects[0] (\"emerald\")",
        "facing: front",
        "--- vertex 0",
        "--- vertex 2",
        "eye (",
        "emission ecm",
        "scene ambient acm*acs",
        "primary (clamped)",
        "weights (perspective-correct)",
        "final colour",
        "agree within 1/255",
    ] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
    // Scene ambient for emerald: acm·acs = 0.0215·0.2 = 0.0043, 0.1745·0.2 = 0.0349.
    assert!(out.contains("(  0.0043   0.0349   0.0043)"), "{out}");
}

#[test]
fn explain_reports_back_faces_with_two_sided_lighting() {
    // two-sided.toml at 480x240: the right square shows its back face, lit two-sided.
    let out = expect_success(glimmer().args(["explain", "--pixel", "340,120"]).arg(examples_dir().join("two-sided.toml")));
    assert!(out.contains("facing: back") && out.contains("back (two-sided lighting)"), "{out}");
    assert!(out.contains("back face (normal"), "{out}");
    assert!(out.contains("agree within 1/255"), "{out}");
}

#[test]
fn explain_on_the_background_reports_the_clear_colour() {
    let out = expect_success(glimmer().args(["explain", "--pixel", "0,0"]).arg(examples_dir().join("red-in-blue.toml")));
    assert!(out.contains("no triangle covers this pixel"), "{out}");
    // clear colour 0.3: 0.3f32·255 rounds to 76.5 in f32, and llvmpipe rounds ties to even: 76.
    assert!(out.contains("clear colour as RGBA8 [76, 76, 76, 255]; render wrote [76, 76, 76, 255]"), "{out}");
}
