//! Shared by the image tests: render a C scene through Mesa (OSMesa, llvmpipe), compare images,
//! and GLU's sphere tessellation for drawing the same mesh through glimmer.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

use glimmer::{Context, PrimitiveMode};

/// An RGBA8 image, rows top-down.
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgba: Vec<u8>,
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("repo root")
}

/// Compile `conformance/scenes/<name>.c` against Mesa, run it, and read the image it writes.
/// Fails loudly when gcc or OSMesa is missing: CI installs them (see .ci/run).
pub fn mesa_reference(name: &str) -> Image {
    let root = repo_root();
    let out = std::env::temp_dir().join(format!("glimmer-mesa-ref-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let exe = out.join(name);
    let status = Command::new("gcc")
        .args(["-O1", "-o"])
        .arg(&exe)
        .arg(root.join(format!("conformance/scenes/{name}.c")))
        .arg(root.join("conformance/common.c"))
        .args(["-lOSMesa", "-lGLU", "-lm"])
        .status()
        .expect("gcc is needed to build the Mesa reference programs (apt-get install gcc libosmesa6-dev libglu1-mesa-dev)");
    assert!(status.success(), "compiling the Mesa reference {name}.c failed (is libosmesa6-dev installed?)");
    let run = Command::new(&exe).arg(&out).env("LP_NUM_THREADS", "1").output().expect("run the Mesa reference");
    assert!(run.status.success(), "{name} failed on Mesa: {}", String::from_utf8_lossy(&run.stderr));
    let image = read_pam(&out.join(format!("{name}.pam")));
    let _ = std::fs::remove_dir_all(&out);
    image
}

/// Read a PAM (P7, RGB_ALPHA, maxval 255) file.
pub fn read_pam(path: &Path) -> Image {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header_end = bytes.windows(7).position(|w| w == b"ENDHDR\n").expect("PAM header") + 7;
    let header = std::str::from_utf8(&bytes[..header_end]).unwrap();
    let field = |key: &str| -> usize {
        header
            .lines()
            .find_map(|l| l.strip_prefix(key).map(|v| v.trim().parse().unwrap()))
            .unwrap_or_else(|| panic!("PAM {key}"))
    };
    let (width, height) = (field("WIDTH"), field("HEIGHT"));
    assert_eq!(field("DEPTH"), 4, "RGBA PAM expected");
    Image { width, height, rgba: bytes[header_end..header_end + width * height * 4].to_vec() }
}

/// glimmer's framebuffer as an image.
pub fn glimmer_image(ctx: &mut Context) -> Image {
    let fb = ctx.framebuffer();
    Image { width: fb.width() as usize, height: fb.height() as usize, rgba: fb.to_rgba8_top_down() }
}

pub struct Comparison {
    pub within_one: f64,
    pub max_diff: u8,
    pub mean_diff: f64,
}

/// Share of pixels whose four channels are all within 1/255, the largest channel difference
/// and the mean channel difference.
pub fn compare(ours: &Image, mesa: &Image) -> Comparison {
    assert_eq!((ours.width, ours.height), (mesa.width, mesa.height), "image sizes differ");
    let mut within = 0usize;
    let mut max_diff = 0u8;
    let mut sum = 0u64;
    for (a, b) in ours.rgba.chunks_exact(4).zip(mesa.rgba.chunks_exact(4)) {
        let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        sum += a.iter().zip(b).map(|(x, y)| x.abs_diff(*y) as u64).sum::<u64>();
        max_diff = max_diff.max(d);
        if d <= 1 {
            within += 1;
        }
    }
    let pixels = ours.width * ours.height;
    Comparison { within_one: within as f64 / pixels as f64, max_diff, mean_diff: sum as f64 / (pixels * 4) as f64 }
}

/// Compare with Mesa, print the numbers, and require ≥ 99.9 % of pixels within 1/255.
pub fn assert_matches_mesa(name: &str, ours: &Image) {
    let mesa = mesa_reference(name);
    let c = compare(ours, &mesa);
    // Written past the test harness's capture so every `cargo test` run shows the numbers.
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "{name}: {:.3} % of pixels within 1/255 of Mesa llvmpipe, max channel diff {}, mean {:.4}",
        c.within_one * 100.0,
        c.max_diff,
        c.mean_diff
    );
    if c.within_one < 0.999 {
        let dir = std::env::temp_dir();
        let path = dir.join(format!("glimmer-{name}-ours.png"));
        write_png(ours, &path);
        write_png(&mesa, &dir.join(format!("glimmer-{name}-mesa.png")));
        panic!("{name}: only {:.3} % within 1/255 (images in {})", c.within_one * 100.0, dir.display());
    }
}

pub fn write_png(image: &Image, path: &Path) {
    let file = std::fs::File::create(path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), image.width as u32, image.height as u32);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header().unwrap().write_image_data(&image.rgba).unwrap();
}

/// gluSphere(radius, slices, stacks) with GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture, issuing the
/// same immediate-mode calls as Mesa's libGLU 9.0: a fan for each cap and a quad strip per stack.
/// Angles are computed in double and stored as float, sines and cosines in double, stored as float.
pub fn glu_sphere(ctx: &mut Context, radius: f32, slices: usize, stacks: usize) {
    use std::f64::consts::PI;
    let mut sin_slice = vec![0f32; slices + 1];
    let mut cos_slice = vec![0f32; slices + 1];
    for i in 0..slices {
        let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
        sin_slice[i] = (angle as f64).sin() as f32;
        cos_slice[i] = (angle as f64).cos() as f32;
    }
    sin_slice[slices] = sin_slice[0];
    cos_slice[slices] = cos_slice[0];
    let mut sin_stack = vec![0f32; stacks + 1];
    let mut cos_stack = vec![0f32; stacks + 1];
    let mut r_sin_stack = vec![0f32; stacks + 1];
    let mut r_cos_stack = vec![0f32; stacks + 1];
    for j in 0..=stacks {
        let angle = (PI * j as f64 / stacks as f64) as f32;
        sin_stack[j] = (angle as f64).sin() as f32;
        cos_stack[j] = (angle as f64).cos() as f32;
        r_sin_stack[j] = radius * (angle as f64).sin() as f32;
        r_cos_stack[j] = radius * (angle as f64).cos() as f32;
    }
    // The poles come to a point.
    r_sin_stack[0] = 0.0;
    r_sin_stack[stacks] = 0.0;

    // Top cap: a fan around (0,0,r), slices in decreasing order.
    ctx.begin(PrimitiveMode::TriangleFan);
    ctx.normal(0.0, 0.0, 1.0);
    ctx.vertex(0.0, 0.0, radius);
    for i in (0..=slices).rev() {
        ctx.normal(sin_slice[i] * sin_stack[1], cos_slice[i] * sin_stack[1], cos_stack[1]);
        ctx.vertex(r_sin_stack[1] * sin_slice[i], r_sin_stack[1] * cos_slice[i], r_cos_stack[1]);
    }
    ctx.end();
    // Bottom cap: a fan around (0,0,−r), slices in increasing order.
    ctx.begin(PrimitiveMode::TriangleFan);
    ctx.normal(0.0, 0.0, -1.0);
    ctx.vertex(0.0, 0.0, -radius);
    let j = stacks - 1;
    for i in 0..=slices {
        ctx.normal(sin_slice[i] * sin_stack[j], cos_slice[i] * sin_stack[j], cos_stack[j]);
        ctx.vertex(r_sin_stack[j] * sin_slice[i], r_sin_stack[j] * cos_slice[i], r_cos_stack[j]);
    }
    ctx.end();
    // The stacks between: one quad strip each.
    for j in 1..stacks - 1 {
        ctx.begin(PrimitiveMode::QuadStrip);
        for i in 0..=slices {
            ctx.normal(sin_slice[i] * sin_stack[j + 1], cos_slice[i] * sin_stack[j + 1], cos_stack[j + 1]);
            ctx.vertex(r_sin_stack[j + 1] * sin_slice[i], r_sin_stack[j + 1] * cos_slice[i], r_cos_stack[j + 1]);
            ctx.normal(sin_slice[i] * sin_stack[j], cos_slice[i] * sin_stack[j], cos_stack[j]);
            ctx.vertex(r_sin_stack[j] * sin_slice[i], r_sin_stack[j] * cos_slice[i], r_cos_stack[j]);
        }
        ctx.end();
    }
}
