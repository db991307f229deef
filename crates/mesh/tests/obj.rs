//! OBJ/MTL loading: given and computed normals, material mapping, error reporting and
//! robustness against broken files.

use std::path::{Path, PathBuf};

use glimmer_mesh::{MeshError, load_obj, ns_to_gl_shininess};
use proptest::prelude::*;

/// A fresh directory per test under cargo's scratch space.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("obj_tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, file: &str, text: &str) -> PathBuf {
    let p = dir.join(file);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn quad_with_normals_is_triangulated_and_keeps_them() {
    let dir = scratch("with_normals");
    let p = write(
        &dir,
        "quad.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0.6 0.8\nf 1//1 2//1 3//2 4//1\n",
    );
    let model = load_obj(&p).unwrap();
    assert_eq!(model.meshes.len(), 1);
    let (mesh, material) = &model.meshes[0];
    assert!(material.is_none());
    assert_eq!(mesh.triangle_count(), 2, "a quad fans into two triangles");
    assert_eq!(mesh.positions.len(), 4);
    // Vertex 3 (1,1,0) carries the second normal as written, the others the first.
    let i = mesh
        .positions
        .iter()
        .position(|p| *p == [1.0, 1.0, 0.0])
        .unwrap();
    assert_eq!(mesh.normals[i], [0.0, 0.6, 0.8]);
    let j = mesh
        .positions
        .iter()
        .position(|p| *p == [0.0, 0.0, 0.0])
        .unwrap();
    assert_eq!(mesh.normals[j], [0.0, 0.0, 1.0]);
    assert!(!mesh.front_face_clockwise);
}

#[test]
fn missing_normals_are_area_weighted_smooth() {
    let dir = scratch("smooth");
    // Triangle A: (0,0,0) (1,0,0) (0,1,0): cross product (0,0,1), |·| = 2·area = 1.
    // Triangle B: (0,0,0) (0,0,−2) (−2,0,0): (b−a)×(c−a) =
    //   (0,0,−2)×(−2,0,0) = (0·0 − (−2)·0, (−2)·(−2) − 0·0, 0·0 − 0·(−2)) = (0, 4, 0).
    // The shared vertex 1 gets normalize((0,0,1) + (0,4,0)) = (0, 4, 1)/√17.
    let p = write(
        &dir,
        "two.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -2\nv -2 0 0\nf 1 2 3\nf 1 4 5\n",
    );
    let model = load_obj(&p).unwrap();
    let (mesh, _) = &model.meshes[0];
    assert_eq!(mesh.triangle_count(), 2);
    let at = |q: [f32; 3]| mesh.normals[mesh.positions.iter().position(|p| *p == q).unwrap()];
    let s = 17f32.sqrt();
    let n0 = at([0.0, 0.0, 0.0]);
    assert!(
        (n0[0]).abs() < 1e-7 && (n0[1] - 4.0 / s).abs() < 1e-6 && (n0[2] - 1.0 / s).abs() < 1e-6,
        "{n0:?}"
    );
    assert_eq!(at([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
    assert_eq!(at([-2.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
}

#[test]
fn mtl_values_are_mapped() {
    let dir = scratch("mtl");
    write(
        &dir,
        "m.mtl",
        "newmtl shiny\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nKe 0.05 0.06 0.07\nd 0.5\nNs 500\n\
         newmtl blunt\nKd 1 0 0\nNs 2000\n",
    );
    let p = write(
        &dir,
        "m.obj",
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\no a\nusemtl shiny\nf 1 2 3\no b\nusemtl blunt\nf 1 2 4\n",
    );
    let model = load_obj(&p).unwrap();
    assert!(model.warnings.is_empty(), "{:?}", model.warnings);
    assert_eq!(model.meshes.len(), 2);
    let shiny = model.meshes[0].1.as_ref().unwrap();
    assert_eq!(shiny.name, "shiny");
    assert_eq!(shiny.ambient, [0.1, 0.2, 0.3, 1.0]);
    assert_eq!(
        shiny.diffuse,
        [0.4, 0.5, 0.6, 0.5],
        "d is the diffuse alpha"
    );
    assert_eq!(shiny.specular, [0.7, 0.8, 0.9, 1.0]);
    assert_eq!(shiny.emission, [0.05, 0.06, 0.07, 1.0]);
    assert_eq!(shiny.shininess, 64.0, "Ns 500 → 500·128/1000 = 64");
    let blunt = model.meshes[1].1.as_ref().unwrap();
    assert_eq!(blunt.shininess, 128.0, "Ns 2000 → 256, clamped to 128");
    // Unspecified values take the GL defaults (Table 2.10).
    assert_eq!(blunt.ambient, [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(blunt.diffuse, [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(blunt.specular, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(ns_to_gl_shininess(-5.0), 0.0);
    assert_eq!(ns_to_gl_shininess(f32::NAN), 0.0);
    assert_eq!(ns_to_gl_shininess(250.0), 32.0);
}

#[test]
fn missing_mtl_is_a_warning() {
    let dir = scratch("missing_mtl");
    let p = write(
        &dir,
        "a.obj",
        "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n",
    );
    let model = load_obj(&p).unwrap();
    assert_eq!(model.meshes.len(), 1);
    assert!(model.meshes[0].1.is_none());
    assert_eq!(model.warnings.len(), 1);
    assert!(
        model.warnings[0].contains("nowhere.mtl"),
        "{:?}",
        model.warnings
    );
}

#[test]
fn missing_file_names_the_path() {
    let p = scratch("missing").join("no_such_model.obj");
    let err = load_obj(&p).unwrap_err();
    assert!(matches!(err, MeshError::Io { .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.contains("no_such_model.obj"), "{msg}");
}

#[test]
fn bad_vertex_reports_the_line() {
    let dir = scratch("bad_vertex");
    let p = write(
        &dir,
        "bad.obj",
        "# comment\nv 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n",
    );
    match load_obj(&p).unwrap_err() {
        MeshError::Parse {
            path,
            line,
            message,
        } => {
            assert_eq!(path, p);
            assert_eq!(line, Some(3));
            assert!(message.contains("position"), "{message}");
        }
        e => panic!("{e:?}"),
    }
    let msg = load_obj(&p).unwrap_err().to_string();
    assert!(msg.contains("bad.obj:3"), "{msg}");
}

#[test]
fn bad_vertex_on_last_line_without_newline() {
    let dir = scratch("bad_last");
    let p = write(&dir, "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 x 0");
    match load_obj(&p).unwrap_err() {
        MeshError::Parse { line, .. } => assert_eq!(line, Some(3)),
        e => panic!("{e:?}"),
    }
}

#[test]
fn out_of_range_face_reports_the_line() {
    let dir = scratch("oob");
    let p = write(
        &dir,
        "oob.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\nv 5 5 5\n",
    );
    match load_obj(&p).unwrap_err() {
        MeshError::Parse { line, message, .. } => {
            assert_eq!(line, Some(5), "{message}");
        }
        e => panic!("{e:?}"),
    }
}

#[test]
fn example_models_load() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data");
    let ship = load_obj(&data.join("ship.obj")).unwrap();
    assert!(ship.warnings.is_empty(), "{:?}", ship.warnings);
    let tris: usize = ship.meshes.iter().map(|(m, _)| m.triangle_count()).sum();
    assert!((200..=600).contains(&tris), "{tris}");
    assert!(
        ship.meshes.iter().all(|(_, m)| m.is_some()),
        "every part has a material"
    );
    let exhaust = ship
        .meshes
        .iter()
        .find_map(|(_, m)| m.as_ref().filter(|m| m.name == "exhaust"))
        .unwrap();
    assert_eq!(exhaust.emission, [1.0, 0.55, 0.1, 1.0]);
    // Closed parts wound counter-clockwise from outside: positive signed volume
    // Σ a·(b×c)/6 over all triangles (the parts are closed, so the origin cancels).
    let mut volume = 0.0f64;
    for (m, _) in &ship.meshes {
        for [a, b, c] in m.to_triangles() {
            let [a, b, c] = [a, b, c].map(|i| m.positions[i as usize].map(f64::from));
            volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0;
        }
    }
    assert!(volume > 1.0, "{volume}");

    let vase = load_obj(&data.join("vase.obj")).unwrap();
    let (m, mat) = &vase.meshes[0];
    assert_eq!(m.triangle_count(), 16 * 7 * 2 + 16);
    assert_eq!(mat.as_ref().unwrap().shininess, 700.0 * 128.0 / 1000.0);
    for n in &m.normals {
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        assert!((l - 1.0).abs() < 1e-4);
    }
}

#[test]
fn truncated_files_never_panic() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/ship.obj");
    let text = std::fs::read(&data).unwrap();
    let dir = scratch("truncated");
    // Every prefix cut (in steps, to keep it quick), including mid-number and mid-face.
    for cut in (0..text.len()).step_by(37) {
        let p = dir.join("t.obj");
        std::fs::write(&p, &text[..cut]).unwrap();
        let _ = load_obj(&p);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("obj_fuzz");
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(format!("f{}.obj", std::process::id()));
        std::fs::write(&p, &bytes).unwrap();
        let _ = load_obj(&p);
    }

    #[test]
    fn random_obj_statements_never_panic(lines in proptest::collection::vec(
        prop_oneof![
            "v( -?[0-9]{1,2}(\\.[0-9])?){0,4}",
            "vn( -?[0-9](\\.[0-9])?){0,4}",
            "vt( [0-9]){0,3}",
            "f( -?[0-9]{1,2}(/-?[0-9]{0,2}){0,2}){0,5}",
            "(o|g|usemtl|mtllib|s) [a-z]{0,4}",
            "[a-z#/ ]{0,8}",
        ], 0..30)) {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("obj_fuzz");
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(format!("s{}.obj", std::process::id()));
        std::fs::write(&p, lines.join("\n")).unwrap();
        if let Ok(model) = load_obj(&p) {
            for (m, _) in &model.meshes {
                prop_assert_eq!(m.positions.len(), m.normals.len());
                prop_assert!(m.indices.iter().all(|&i| (i as usize) < m.positions.len()));
            }
        }
    }
}
