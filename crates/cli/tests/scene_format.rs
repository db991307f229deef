//! The scene format: parsing, defaults, round trips, and the built-in gallery.

use std::path::{Path, PathBuf};

use glimmer_cli::default_scene::{gallery_position, teapot_gallery};
use glimmer_cli::material::MaterialValues;
use glimmer_cli::scene::{parse_scene, validate, MaterialSpec, Rgba, Scene, SceneSource};

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn parse_text(text: &str) -> Result<Scene, String> {
    let source = SceneSource { path: PathBuf::from("test.toml"), text: text.to_string() };
    let scene = parse_scene(&source).map_err(|e| e.to_string())?;
    validate(&scene, Some(&source)).map_err(|e| e.to_string())?;
    Ok(scene)
}

fn example_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(examples_dir())
        .expect("examples/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_example_round_trips_through_toml() {
    let files = example_files();
    assert!(files.len() >= 12, "expected the 12 examples, found {files:?}");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let scene = parse_text(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let written = toml::to_string(&scene).unwrap();
        let again = parse_text(&written).unwrap_or_else(|e| panic!("{} re-parse: {e}\n{written}", path.display()));
        assert_eq!(scene, again, "{}", path.display());
    }
}

#[test]
fn the_gallery_round_trips_and_equals_examples_teapots() {
    let gallery = teapot_gallery();
    let written = toml::to_string(&gallery).unwrap();
    assert_eq!(parse_text(&written).unwrap(), gallery);
    let text = std::fs::read_to_string(examples_dir().join("teapots.toml")).unwrap();
    assert_eq!(parse_text(&text).unwrap(), gallery, "examples/teapots.toml must be the built-in default scene");
}

#[test]
fn gallery_layout_is_teapots_c() {
    let g = teapot_gallery();
    assert_eq!((g.image.width, g.image.height), (500, 600));
    assert_eq!(g.objects.len(), 24);
    // teapots.c: emerald at (2, 17), turquoise (the 6th) at (2, 2), brass (7th) at (6, 17),
    // yellow rubber (last) at (14, 2).
    assert_eq!(gallery_position(0), (2.0, 17.0));
    assert_eq!(gallery_position(5), (2.0, 2.0));
    assert_eq!(gallery_position(6), (6.0, 17.0));
    assert_eq!(gallery_position(23), (14.0, 2.0));
    let brass = g.objects[6].material.as_ref().unwrap().get_ref();
    let values = MaterialValues::from_spec(brass);
    // brass shine 0.21794872 → GL_SHININESS 0.21794872·128 = 27.8974...
    assert!((values.shininess - 27.897436).abs() < 1e-4, "{}", values.shininess);
    assert_eq!(g.lights[0].position, Some([0.0, 3.0, 3.0, 0.0]));
}

#[test]
fn left_out_values_keep_gl_defaults() {
    let s = parse_text("[[lights]]\n[[lights]]\n[[objects]]\nshape = \"sphere\"\n").unwrap();
    assert_eq!((s.image.width, s.image.height), (400, 400));
    assert!(s.normalize);
    // Nothing is set: the renderer then keeps GL's per-light defaults (LIGHT0 white, others black).
    assert_eq!(s.lights[1].diffuse, None);
    assert_eq!(s.lights[1].position, None);
    assert!(s.lights[0].enabled);
    assert_eq!(s.objects[0].material, None);
    assert!(s.objects[0].lit);
}

#[test]
fn colours_take_three_or_four_components() {
    let s = parse_text("[image]\nclear_color = [0.5, 0.25, 0]\n").unwrap();
    assert_eq!(s.image.clear_color, Rgba([0.5, 0.25, 0.0, 1.0]));
    let s = parse_text("[image]\nclear_color = [0.5, 0.25, 0, 0.5]\n").unwrap();
    assert_eq!(s.image.clear_color, Rgba([0.5, 0.25, 0.0, 0.5]));
    let e = parse_text("[image]\nclear_color = [0.5, 0.25]\n").unwrap_err();
    assert!(e.contains("test.toml:2:15") && e.contains("3 (r, g, b"), "{e}");
}

#[test]
fn material_values_build_on_a_preset_or_on_gl_defaults() {
    let s = parse_text(
        "[[objects]]\nshape = \"cube\"\nmaterial = { preset = \"ruby\", shininess = 10 }\n\
         [[objects]]\nshape = \"cube\"\nmaterial = { diffuse = [1, 0, 0] }\n",
    )
    .unwrap();
    let ruby = MaterialValues::from_spec(s.objects[0].material.as_ref().unwrap().get_ref());
    assert_eq!(ruby.diffuse, [0.61424, 0.04136, 0.04136, 1.0]);
    assert_eq!(ruby.shininess, 10.0);
    let red = MaterialValues::from_spec(s.objects[1].material.as_ref().unwrap().get_ref());
    assert_eq!(red.diffuse, [1.0, 0.0, 0.0, 1.0]);
    // Table 2.10 ambient (0.2, 0.2, 0.2, 1) for what is left out.
    assert_eq!(red.ambient, [0.2, 0.2, 0.2, 1.0]);
    assert!(matches!(
        s.objects[0].material.as_ref().unwrap().get_ref(),
        MaterialSpec::Values(v) if v.preset.as_deref() == Some("ruby")
    ));
}

#[test]
fn gl_ranges_are_checked() {
    let cases = [
        ("[[lights]]\nspot_cutoff = 120\n", "spot_cutoff: 120 must be in [0, 90] or exactly 180"),
        ("[[lights]]\nspot_exponent = 129\n", "spot_exponent: 129 is out of range"),
        ("[[lights]]\nlinear_attenuation = -1\n", "linear_attenuation: -1 is out of range"),
        ("[[objects]]\nshape = \"cube\"\nmaterial = { shininess = 200 }\n", "shininess: 200 is out of range"),
        ("[[lights]]\nindex = 8\n", "index 8: GL has lights 0..7"),
        ("[[lights]]\nattached = \"pot\"\n", "test.toml:2:12: lights[0].attached: \"pot\" is neither"),
        ("[[objects]]\nshape = \"sphere\"\nsize = 2\n", "a sphere does not take `size`; it takes radius, slices, stacks"),
        ("[[objects]]\nshape = \"sphere\"\nslices = 100000\n", "slices: 100000 must be in 1..=1024"),
        ("[[objects]]\nshape = \"obj\"\n", "an obj shape needs `path`"),
        ("[camera]\nperspective = { fovy = 40, near = 0, far = 10 }\n", "need 0 < near < far"),
        ("[[objects]]\nshape = \"cube\"\ntransform = { translate = [nan, 0, 0] }\n", "must be finite"),
        ("[[objects]]\nname = \"a\"\nshape = \"cube\"\n[[objects]]\nname = \"a\"\nshape = \"cube\"\n", "names must be unique"),
    ];
    for (text, expected) in cases {
        let e = parse_text(text).expect_err(text);
        assert!(e.contains(expected), "for {text:?}: expected {expected:?} in:\n{e}");
    }
    let nine_lights = "[[lights]]\n".repeat(9);
    assert!(parse_text(&nine_lights).unwrap_err().contains("GL has 8"));
}

#[test]
fn the_readme_overview_is_a_valid_scene() {
    let readme = std::fs::read_to_string(examples_dir().join("README.md")).unwrap();
    let start = readme.find("```toml\n").expect("a toml block") + "```toml\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let scene = parse_text(&readme[start..end]).unwrap_or_else(|e| panic!("README scene: {e}"));
    assert_eq!(scene.objects[0].name.as_deref(), Some("pot"));
    assert_eq!(scene.lights.len(), 1);
}
