//! The default scene against Mesa: teapots.c's calls on OSMesa (llvmpipe), drawing the same
//! teapot mesh, must match `glimmer`'s gallery within 1/255 on at least 99.99 % of pixels.
//! Skipped (with a note) where a C compiler or OSMesa is missing.

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use glimmer_cli::default_scene::{gallery_position, teapot_gallery};
use glimmer_cli::render::{prepare, render_frame};

#[test]
fn gallery_matches_mesa_llvmpipe() {
    if !Path::new("/usr/include/GL/osmesa.h").exists() {
        assert!(std::env::var_os("CI").is_none(), "OSMesa headers missing in CI (see .ci/run)");
        println!("note: skipped: OSMesa headers missing (apt-get install libosmesa6-dev)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("glimmer-cli-mesa-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join("teapots_osmesa");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/teapots_osmesa.c");
    let built = Command::new("cc").arg("-O1").arg("-o").arg(&exe).arg(&src).args(["-lOSMesa", "-lm"]).status();
    if !built.is_ok_and(|s| s.success()) {
        assert!(std::env::var_os("CI").is_none(), "could not build {} against OSMesa in CI", src.display());
        println!("note: skipped: could not build {} against OSMesa", src.display());
        return;
    }

    let mesh = glimmer_mesh::teapot(1.0);
    assert_eq!(mesh.primitive, glimmer_mesh::MeshPrimitive::Triangles);
    let mut data = format!("{} {}\n", mesh.positions.len(), mesh.indices.len());
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        // {:e} with 9 significant digits round-trips every f32 exactly.
        let _ = writeln!(data, "{:.8e} {:.8e} {:.8e} {:.8e} {:.8e} {:.8e}", p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    for i in &mesh.indices {
        let _ = write!(data, "{i} ");
    }
    let _ = writeln!(data, "\n{}", glimmer_mesh::TEAPOT_MATERIALS.len());
    for (i, m) in glimmer_mesh::TEAPOT_MATERIALS.iter().enumerate() {
        let (x, y) = gallery_position(i);
        let mut values = vec![x, y];
        values.extend(&m.ambient[..3]);
        values.extend(&m.diffuse[..3]);
        values.extend(&m.specular[..3]);
        values.push(m.shininess);
        let line: Vec<String> = values.iter().map(|v| format!("{v:.8e}")).collect();
        let _ = writeln!(data, "{}", line.join(" "));
    }
    let data_path = dir.join("teapot.txt");
    std::fs::write(&data_path, data).unwrap();
    let out = dir.join("mesa.rgba");
    let status = Command::new(&exe).arg(&data_path).arg(&out).args(["500", "600"]).status().unwrap();
    assert!(status.success(), "the OSMesa program failed: {status}");
    let mesa = std::fs::read(&out).unwrap();

    let prepared = prepare(teapot_gallery(), Path::new(".")).unwrap();
    let ours = render_frame(&prepared, 0.0, None).unwrap();
    assert_eq!(mesa.len(), ours.rgba.len());
    let total = mesa.len() / 4;
    let mut off = 0;
    let mut worst = 0;
    for (a, b) in mesa.chunks_exact(4).zip(ours.rgba.chunks_exact(4)) {
        // RGBA: the clear alpha and every material's diffuse alpha are 1.
        let d = (0..4).map(|c| (a[c] as i32 - b[c] as i32).abs()).max().unwrap();
        worst = worst.max(d);
        if d > 1 {
            off += 1;
        }
    }
    println!("gallery vs Mesa: {off} of {total} pixels differ by more than 1/255 (largest {worst}/255)");
    assert!(off as f64 <= total as f64 * 1e-4, "{off} of {total} pixels differ by more than 1/255 (largest {worst})");
}
