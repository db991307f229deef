//! Every example against Mesa llvmpipe: the GL calls `render` makes are traced and replayed
//! by `tests/c/replay_osmesa.c` on OSMesa; the two images must agree within 1/255 on at least
//! 99.99 % of pixels. Skipped (with a note) where a C compiler, OSMesa or GLU is missing.

mod common;
use common::*;

use std::path::{Path, PathBuf};
use std::process::Command;

use glimmer_cli::render::{prepare, render_frame_traced};
use glimmer_cli::scene::load_scene;

fn build_replayer() -> Option<PathBuf> {
    if !Path::new("/usr/include/GL/osmesa.h").exists() || !Path::new("/usr/include/GL/glu.h").exists() {
        assert!(std::env::var_os("CI").is_none(), "OSMesa or GLU headers missing in CI (see .ci/run)");
        println!("note: skipped: OSMesa or GLU headers missing (apt-get install libosmesa6-dev libglu1-mesa-dev)");
        return None;
    }
    let dir = temp_dir("mesa-replay");
    let exe = dir.join("replay_osmesa");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/replay_osmesa.c");
    let ok = Command::new("cc")
        .arg("-O1")
        .arg("-o")
        .arg(&exe)
        .arg(&src)
        .args(["-lOSMesa", "-lGLU", "-lm"])
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        assert!(std::env::var_os("CI").is_none(), "could not build {} against OSMesa and GLU in CI", src.display());
        println!("note: skipped: could not build {} against OSMesa and GLU", src.display());
        return None;
    }
    Some(exe)
}

/// (pixels differing by more than 1/255, total, largest difference); prints the worst pixel.
fn compare_with_mesa(replayer: &Path, name: &str, size: (u32, u32), t: f32) -> (usize, usize, i32) {
    let (scene, source) = load_scene(&examples_dir().join(name)).unwrap();
    let prepared = prepare(scene, &source.dir()).unwrap();
    let (frame, trace) = render_frame_traced(&prepared, t, Some(size), true).unwrap();
    let dir = temp_dir(&format!("mesa-{name}"));
    let trace_path = dir.join("trace.txt");
    std::fs::write(&trace_path, trace.unwrap()).unwrap();
    let out = dir.join("mesa.rgba");
    let o = Command::new(replayer).arg(&trace_path).arg(&out).output().unwrap();
    assert!(o.status.success(), "{name}: replay failed: {}", String::from_utf8_lossy(&o.stderr));
    let mesa = std::fs::read(&out).unwrap();
    assert_eq!(mesa.len(), frame.rgba.len());
    let (mut off, mut worst) = (0, 0);
    for (i, (a, b)) in mesa.chunks_exact(4).zip(frame.rgba.chunks_exact(4)).enumerate() {
        let d = (0..4).map(|c| (a[c] as i32 - b[c] as i32).abs()).max().unwrap();
        if d > worst && d > 1 {
            let (x, y) = (i as u32 % size.0, i as u32 / size.0);
            println!("  {name} t={t}: image pixel ({x}, {y}): Mesa {a:?}, glimmer {b:?}");
        }
        worst = worst.max(d);
        if d > 1 {
            off += 1;
        }
    }
    (off, mesa.len() / 4, worst)
}

#[test]
fn every_example_matches_mesa_llvmpipe() {
    let Some(replayer) = build_replayer() else { return };
    let mut failures = Vec::new();
    let mut names: Vec<String> = std::fs::read_dir(examples_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    for name in &names {
        // Each at its own size and at a time where the animated ones have moved.
        let (scene, _) = load_scene(&examples_dir().join(name)).unwrap();
        let size = (scene.image.width, scene.image.height);
        for t in [0.0, 1.3] {
            let (off, total, worst) = compare_with_mesa(&replayer, name, size, t);
            println!("{name} t={t}: {off} of {total} pixels differ by more than 1/255 (largest {worst}/255)");
            if off as f64 > total as f64 * 1e-4 {
                failures.push(format!("{name} t={t}: {off} of {total} (largest {worst})"));
            }
        }
    }
    assert!(failures.is_empty(), "differ from Mesa:\n{}", failures.join("\n"));
}
