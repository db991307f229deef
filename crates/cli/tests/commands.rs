//! The commands, run as a user would: the default run, render, validate, materials,
//! animate, and every bad-input case.

mod common;
use common::*;

#[test]
fn no_arguments_writes_the_teapot_gallery_png() {
    let dir = temp_dir("default");
    let out = expect_success(glimmer().current_dir(&dir));
    let png = dir.join("glimmer.png");
    assert!(out.contains("glimmer.png"), "should say where it wrote: {out}");
    let img = read_png(&png);
    assert_eq!((img.width, img.height), (500, 600));
    // Background: clear colour (0, 0, 0, 1).
    assert_eq!(img.pixel(0, 0), [0, 0, 0, 255]);
    assert_eq!(img.pixel(499, 599), [0, 0, 0, 255]);
    // Each teapot's centre, teapots.c's (x, y) in the ortho (0..16, 0..19.2) box:
    // image x = x/16·500, image y = 600 − y/19.2·600. Every one is lit, not background.
    for i in 0..24 {
        let (x, y) = glimmer_cli::default_scene::gallery_position(i);
        let px = (x / 16.0 * 500.0) as u32;
        let py = (600.0 - y / 19.2 * 600.0) as u32;
        let p = img.pixel(px, py);
        assert_ne!(&p[..3], &[0, 0, 0], "teapot {i} at image ({px}, {py}) is background");
    }
    // The emerald teapot (top left) is green: g dominates r and b.
    let p = img.pixel(62, 69);
    assert!(p[1] > p[0] && p[1] > p[2], "{p:?}");
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let dir = temp_dir("render");
    let out = dir.join("spot.png");
    let msg = expect_success(
        glimmer().args(["render", "--size", "64x48", "-o"]).arg(&out).arg(examples_dir().join("spot.toml")),
    );
    assert!(msg.contains("spot.png"), "{msg}");
    let img = read_png(&out);
    assert_eq!((img.width, img.height), (64, 48));
}

#[test]
fn render_default_output_is_named_after_the_input() {
    let dir = temp_dir("render-default-name");
    expect_success(glimmer().current_dir(&dir).args(["render", "--size", "32x32"]).arg(examples_dir().join("flat-vs-smooth.toml")));
    assert!(dir.join("flat-vs-smooth.png").exists());
}

#[test]
fn render_a_bare_obj_model() {
    let dir = temp_dir("obj");
    let out = dir.join("ship.png");
    let ship = examples_dir().join("../crates/mesh/data/ship.obj");
    expect_success(glimmer().args(["render", "--size", "96x96", "-o"]).arg(&out).arg(&ship));
    let img = read_png(&out);
    let background = img.pixel(0, 0);
    let covered = img.pixels().filter(|p| *p != background).count();
    // The framed model fills a good part of the image.
    assert!(covered > 96 * 96 / 10, "only {covered} model pixels");
}

#[test]
fn validate_and_materials() {
    let out = expect_success(glimmer().arg("validate").arg(examples_dir().join("sun.toml")));
    assert!(out.contains("ok"), "{out}");
    let out = expect_success(glimmer().arg("materials"));
    for name in ["emerald", "yellow rubber", "polished silver", "pewter"] {
        assert!(out.contains(name), "missing {name}:\n{out}");
    }
    // emerald: shine 0.6 → 0.6·128 = 76.8
    let emerald = out.lines().find(|l| l.starts_with("emerald")).unwrap();
    assert!(emerald.contains("76.8"), "{emerald}");
}

#[test]
fn malformed_scene_names_file_line_column_and_the_expectation() {
    let dir = temp_dir("malformed");
    let f = dir.join("bad.toml");
    std::fs::write(&f, "[image]\nwidth = \"big\"\n").unwrap();
    let err = expect_failure(glimmer().arg("render").arg(&f));
    assert!(err.contains("bad.toml:2:9: invalid type: string \"big\", expected u32"), "{err}");

    std::fs::write(&f, "[[objects]]\nshape = \"sphere\"\nmaterial = { difuse = [1, 0, 0] }\n").unwrap();
    let err = expect_failure(glimmer().arg("validate").arg(&f));
    assert!(err.contains("bad.toml:3:14: unknown field `difuse`, expected one of"), "{err}");

    std::fs::write(&f, "[image\nwidth = 3\n").unwrap();
    let err = expect_failure(glimmer().arg("validate").arg(&f));
    assert!(err.contains("bad.toml:1:7:"), "{err}");

    std::fs::write(&f, "[[objects]]\nshape = \"teapt\"\n").unwrap();
    let err = expect_failure(glimmer().arg("validate").arg(&f));
    assert!(err.contains("bad.toml:2:9: unknown variant `teapt`, expected one of `teapot`"), "{err}");
}

#[test]
fn unknown_material_lists_the_known_ones() {
    let dir = temp_dir("material");
    let f = dir.join("m.toml");
    std::fs::write(&f, "[[objects]]\nshape = \"sphere\"\nmaterial = \"rubyy\"\n").unwrap();
    let err = expect_failure(glimmer().arg("render").arg(&f));
    assert!(err.contains("m.toml:3:12:") && err.contains("unknown material \"rubyy\""), "{err}");
    for name in glimmer_mesh::all_materials().map(|m| m.name) {
        assert!(err.contains(name), "{name} not listed:\n{err}");
    }
}

#[test]
fn missing_obj_names_the_path() {
    let dir = temp_dir("missing-obj");
    let f = dir.join("s.toml");
    std::fs::write(&f, "[[objects]]\nshape = \"obj\"\npath = \"models/nothere.obj\"\n").unwrap();
    let err = expect_failure(glimmer().arg("validate").arg(&f));
    assert!(err.contains("nothere.obj") && err.contains("not found"), "{err}");
    let err = expect_failure(glimmer().arg("render").arg(dir.join("gone.obj")));
    assert!(err.contains("gone.obj") && err.contains("not found"), "{err}");
}

#[test]
fn broken_obj_gives_its_line() {
    let dir = temp_dir("broken-obj");
    let f = dir.join("broken.obj");
    std::fs::write(&f, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n").unwrap();
    let err = expect_failure(glimmer().arg("render").arg(&f));
    assert!(err.contains("broken.obj:4"), "{err}");
    // An index past the vertices, reported on the face's line.
    std::fs::write(&f, "v 0 0 0\nv 1 0 0\nf 1 2 7\n").unwrap();
    let err = expect_failure(glimmer().arg("render").arg(&f));
    assert!(err.contains("broken.obj:3"), "{err}");
}

#[test]
fn absurd_sizes_are_refused_before_rendering() {
    let scene = examples_dir().join("spot.toml");
    for size in ["100000x100000", "0x5", "5x0", "16385x1", "12x", "axb"] {
        let start = std::time::Instant::now();
        let err = expect_failure(glimmer().args(["render", "--size", size]).arg(&scene));
        assert!(err.contains(size), "{err}");
        assert!(start.elapsed().as_secs() < 5, "{size} took long: allocated?");
    }
    // 16384x16384 fits each side but is 256 Mpx, over the 64 Mpx limit.
    let err = expect_failure(glimmer().args(["render", "--size", "16384x16384"]).arg(&scene));
    assert!(err.contains("too large"), "{err}");
    let dir = temp_dir("sizes");
    let f = dir.join("big.toml");
    std::fs::write(&f, "[image]\nwidth = 100000\nheight = 100000\n").unwrap();
    let err = expect_failure(glimmer().arg("render").arg(&f));
    assert!(err.contains("100000x100000 is too large"), "{err}");
}

#[test]
fn an_existing_output_is_kept_when_rendering_fails() {
    let dir = temp_dir("keep-output");
    let out = dir.join("out.png");
    std::fs::write(&out, b"previous image").unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[[objects]]\nshape = \"sphere\"\nmaterial = \"nope\"\n").unwrap();
    expect_failure(glimmer().arg("render").arg(&bad).arg("-o").arg(&out));
    assert_eq!(std::fs::read(&out).unwrap(), b"previous image");
    // A failing animation neither replaces the file nor leaves a temporary one behind.
    let gif = dir.join("anim.gif");
    std::fs::write(&gif, b"previous gif").unwrap();
    expect_failure(glimmer().arg("animate").arg(&bad).args(["--frames", "2", "-o"]).arg(&gif));
    assert_eq!(std::fs::read(&gif).unwrap(), b"previous gif");
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(leftovers.len(), 3, "{leftovers:?}");
    // A successful render does replace it.
    expect_success(glimmer().args(["render", "--size", "16x16"]).arg(examples_dir().join("spot.toml")).arg("-o").arg(&out));
    assert_eq!(read_png(&out).width, 16);
}

#[test]
fn explain_pixel_outside_the_image_is_an_error() {
    let err = expect_failure(glimmer().args(["explain", "--pixel", "400,10"]).arg(examples_dir().join("red-in-blue.toml")));
    assert!(err.contains("outside the 320x320 image"), "{err}");
    let err = expect_failure(glimmer().args(["explain", "--pixel", "4"]).arg(examples_dir().join("red-in-blue.toml")));
    assert!(err.contains("X,Y"), "{err}");
}

fn apng_frame_count(path: &std::path::Path) -> u32 {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let reader = decoder.read_info().unwrap();
    reader.info().animation_control.expect("an APNG").num_frames
}

fn gif_frame_count(path: &std::path::Path) -> usize {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(std::fs::File::open(path).unwrap()).unwrap();
    let mut n = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        n += 1;
    }
    n
}

#[test]
fn animate_writes_apng_gif_and_png_sequences_deterministically() {
    let dir = temp_dir("animate");
    let scene = examples_dir().join("sun.toml");
    let apng = dir.join("sun.png");
    expect_success(glimmer().arg("animate").arg(&scene).args(["--frames", "4", "--size", "48x32", "-o"]).arg(&apng));
    assert_eq!(apng_frame_count(&apng), 4);
    let gif = dir.join("sun.gif");
    expect_success(glimmer().arg("animate").arg(&scene).args(["--frames", "3", "--size", "48x32", "-o"]).arg(&gif));
    assert_eq!(gif_frame_count(&gif), 3);

    // The whole sequence, then frames 2..4 alone: the same files, byte for byte.
    let all = dir.join("all/");
    expect_success(glimmer().arg("animate").arg(&scene).args(["--frames", "5", "--size", "48x32", "-o"]).arg(&all));
    let part = dir.join("part/");
    expect_success(
        glimmer().arg("animate").arg(&scene).args(["--frames", "5", "--range", "2..4", "--size", "48x32", "-o"]).arg(&part),
    );
    let mut names: Vec<String> =
        std::fs::read_dir(&part).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["frame_00002.png", "frame_00003.png"]);
    for n in &names {
        assert_eq!(std::fs::read(all.join(n)).unwrap(), std::fs::read(part.join(n)).unwrap(), "{n}");
    }
    // The light moves: frame 0 (t = 0) and frame 2 (t = 2/12 s, 15° of orbit later) differ.
    assert_ne!(std::fs::read(all.join("frame_00000.png")).unwrap(), std::fs::read(all.join("frame_00002.png")).unwrap());

    let err = expect_failure(glimmer().arg("animate").arg(&scene).args(["--frames", "5", "--range", "3..9", "-o"]).arg(&part));
    assert!(err.contains("past the last frame"), "{err}");
    let err = expect_failure(glimmer().arg("animate").arg(&scene).args(["--frames", "5", "-o"]).arg(dir.join("x.bmp")));
    assert!(err.contains(".png (APNG), .gif"), "{err}");
}
