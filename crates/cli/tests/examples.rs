//! Every example renders (at a small size) and shows the fact it is there to teach.

mod common;
use common::*;

use std::path::Path;

fn render(name: &str, size: Option<(u32, u32)>) -> Image {
    let dir = temp_dir(&format!("example-{name}"));
    let out = dir.join("out.png");
    let mut cmd = glimmer();
    cmd.arg("render").arg(examples_dir().join(name)).arg("-o").arg(&out);
    if let Some((w, h)) = size {
        cmd.args(["--size", &format!("{w}x{h}")]);
    }
    expect_success(&mut cmd);
    read_png(&out)
}

fn brightest(img: &Image, x0: u32, x1: u32) -> u32 {
    let mut best = 0;
    for y in 0..img.height {
        for x in x0..x1 {
            let p = img.pixel(x, y);
            best = best.max(p[0] as u32 + p[1] as u32 + p[2] as u32);
        }
    }
    best
}

#[test]
fn every_example_renders_and_validates() {
    let mut n = 0;
    for entry in std::fs::read_dir(examples_dir()).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        expect_success(glimmer().arg("validate").arg(&path));
        let img = render(&name, Some((64, 48)));
        assert_eq!((img.width, img.height), (64, 48));
        let background = img.pixel(0, 0);
        assert!(img.pixels().any(|p| p != background), "{name}: nothing drawn");
        n += 1;
    }
    assert!(n >= 12, "only {n} examples");
}

#[test]
fn teapots_example_is_the_default_scene() {
    let dir = temp_dir("teapots-default");
    expect_success(glimmer().current_dir(&dir));
    let default = read_png(&dir.join("glimmer.png"));
    let example = render("teapots.toml", None);
    assert_eq!((example.width, example.height), (500, 600));
    assert!(default.rgba == example.rgba, "examples/teapots.toml renders differently from `glimmer`");
}

#[test]
fn red_in_blue_is_black() {
    let img = render("red-in-blue.toml", None);
    let background = [76, 76, 76, 255]; // clear colour 0.3: 76.5 in f32, ties to even
    assert_eq!(img.pixel(0, 0), background);
    // Red material × blue light = 0 in every term, and the scene ambient is black:
    // every object pixel is exactly black.
    let object: Vec<[u8; 4]> = img.pixels().filter(|p| *p != background).collect();
    assert!(object.len() > 320 * 320 / 5, "only {} object pixels", object.len());
    assert!(object.iter().all(|p| *p == [0, 0, 0, 255]), "non-black object pixel");
    assert_eq!(img.pixel(160, 160), [0, 0, 0, 255]);
}

#[test]
fn emissive_night_pixels_are_the_emission_colours() {
    let img = render("emissive-night.toml", None);
    // 255·(1, 0.8, 0.2) = (255, 204, 51); 255·(0.2, 1, 0.6) = (51, 255, 153); 255·(1, 0.2, 0) = (255, 51, 0).
    let lamp = [255, 204, 51, 255];
    let neon = [51, 255, 153, 255];
    let ember = [255, 51, 0, 255];
    let background = [0, 0, 20, 255]; // 0.08·255 = 20.4
    let mut seen = [0usize; 3];
    for p in img.pixels() {
        match p {
            p if p == lamp => seen[0] += 1,
            p if p == neon => seen[1] += 1,
            p if p == ember => seen[2] += 1,
            p if p == background => {}
            p => panic!("pixel {p:?} is neither an emission colour nor the background"),
        }
    }
    assert!(seen.iter().all(|&n| n > 500), "{seen:?}");
}

#[test]
fn attenuation_dims_with_distance() {
    let img = render("attenuation.toml", None);
    let third = img.width / 3;
    let near = brightest(&img, 0, third);
    let middle = brightest(&img, third, 2 * third);
    let far = brightest(&img, 2 * third, img.width);
    assert!(near > middle && middle > far && far > 0, "{near} {middle} {far}");
}

#[test]
fn two_sided_lights_the_back_face_with_the_back_material() {
    let img = render("two-sided.toml", None);
    let left = img.pixel(146, 120);
    let right = img.pixel(340, 120);
    // One-sided: only ambient terms on the back face (emerald ambient·(0.2 + light 0)): dark.
    assert!(left[0] < 20 && left[1] < 30 && left[2] < 20, "{left:?}");
    // Two-sided: lit ruby.
    assert!(right[0] > 100 && right[0] > 4 * right[1], "{right:?}");
}

#[test]
fn flat_shading_has_one_colour_per_triangle() {
    let img = render("flat-vs-smooth.toml", None);
    let distinct = |x0: u32, x1: u32| {
        let mut set = std::collections::HashSet::new();
        for y in 0..img.height {
            for x in x0..x1 {
                set.insert(img.pixel(x, y));
            }
        }
        set.len()
    };
    let flat = distinct(0, img.width / 2);
    let smooth = distinct(img.width / 2, img.width);
    // 12×8 sphere: at most 12·8·2 triangle colours (+ background) on the flat side.
    assert!(flat <= 12 * 8 * 2 + 1, "{flat}");
    assert!(smooth > 3 * flat, "smooth {smooth} vs flat {flat}");
}

#[test]
fn spot_lights_the_floor_under_it_only() {
    let img = render("spot.toml", None);
    // Floor right in front of the teapot, inside the cone, vs a floor corner far outside it.
    let inside = img.pixel(240, 250);
    let outside = img.pixel(20, 340);
    assert!(inside[0] > 60, "{inside:?}");
    // Outside the cone only the scene ambient 0.05 × diffuse-material ambient (0.2) remains.
    assert!(outside[0] < 10, "{outside:?}");
}

#[test]
fn local_viewer_moves_the_highlights() {
    let img = render("local-viewer.toml", None);
    let (w, h) = (img.width, img.height);
    let mirrored = (0..h).all(|y| (0..w / 2).all(|x| img.pixel(x, y) == img.pixel(w - 1 - x, y)));
    assert!(!mirrored, "left (infinite viewer) and right (local viewer) rows should differ");
}

#[test]
fn separate_specular_is_at_least_as_bright() {
    // The example with both spheres set alike, once SINGLE_COLOR and once SEPARATE_SPECULAR_COLOR.
    let text = std::fs::read_to_string(examples_dir().join("separate-specular.toml")).unwrap();
    let dir = temp_dir("separate-specular");
    let mut images = Vec::new();
    for mode in ["single_color", "separate_specular_color"] {
        let variant = text
            .replace("color_control = \"single_color\"", &format!("color_control = \"{mode}\""))
            .replace("color_control = \"separate_specular_color\"", &format!("color_control = \"{mode}\""));
        let scene = dir.join(format!("{mode}.toml"));
        std::fs::write(&scene, variant).unwrap();
        let out = dir.join(format!("{mode}.png"));
        expect_success(glimmer().arg("render").arg(&scene).arg("-o").arg(&out));
        images.push(read_png(&out));
    }
    // Per channel, interpolated min(a + b, 1) ≤ min(interpolated min(a, 1) + interpolated min(b, 1), 1):
    // no pixel gets darker, and where the diffuse part saturates next to a highlight some get brighter.
    let (single, separate) = (&images[0], &images[1]);
    let mut brighter = 0;
    for (a, b) in single.pixels().zip(separate.pixels()) {
        for c in 0..3 {
            assert!(b[c] as i32 + 1 >= a[c] as i32, "separate {b:?} darker than single {a:?}");
        }
        if (0..3).any(|c| b[c] as i32 > a[c] as i32 + 1) {
            brighter += 1;
        }
    }
    assert!(brighter > 50, "only {brighter} pixels brighter with separate specular");
}

#[test]
fn movelight_light_moves_with_time() {
    let dir = temp_dir("movelight");
    let a = dir.join("a.png");
    let b = dir.join("b.png");
    let scene = examples_dir().join("movelight.toml");
    expect_success(glimmer().arg("render").arg(&scene).args(["--size", "100x100", "--time", "0", "-o"]).arg(&a));
    expect_success(glimmer().arg("render").arg(&scene).args(["--size", "100x100", "--time", "4", "-o"]).arg(&b));
    assert_ne!(read_png(&a).rgba, read_png(&b).rgba);
}

#[test]
fn every_assimp_test_obj_loads_or_fails_clearly() {
    let dir = Path::new("/usr/share/assimp/models/OBJ");
    if !dir.is_dir() {
        assert!(std::env::var_os("CI").is_none(), "assimp-testmodels missing in CI (see .ci/run)");
        println!("note: skipped: Debian's assimp-testmodels is not installed (apt-get install assimp-testmodels)");
        return;
    }
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    let out_dir = temp_dir("assimp");
    let (mut ok, mut failed) = (0, 0);
    for f in &files {
        let o = run(glimmer().arg("render").arg(f).args(["--size", "48x48", "-o"]).arg(out_dir.join("m.png")));
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{}: panicked:\n{err}", f.display());
        if o.status.success() {
            ok += 1;
        } else {
            failed += 1;
            let name = f.file_name().unwrap().to_str().unwrap();
            assert!(err.starts_with("error: ") && err.contains(name), "{}: unclear error:\n{err}", f.display());
        }
    }
    println!("assimp-testmodels: {ok} OBJ files rendered, {failed} refused with an error");
    assert!(ok > files.len() / 2, "{ok} of {} rendered", files.len());
}
