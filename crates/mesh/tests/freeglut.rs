//! Compares our solids with what the real freeglut 3.4 hands to OpenGL.
//!
//! `tests/c/dump.c` interposes the GL vertex-array entry points and prints every draw
//! call freeglut's glutSolid* functions make. It needs a C compiler, freeglut
//! (`libglut-dev`) and an X server (`xvfb-run`, package `xvfb`); when any is missing the
//! comparison is skipped with a message. On the reference machine all are installed.

use std::path::PathBuf;
use std::process::Command;

use glimmer_mesh::{Mesh, MeshPrimitive};

/// One glDrawElements/glDrawArrays call: mode and (index, position, normal) per element.
struct Draw {
    mode: u32,
    vertices: Vec<(u32, [f32; 3], [f32; 3])>,
}

struct Shape {
    name: String,
    draws: Vec<Draw>,
}

fn run_dump() -> Option<Vec<Shape>> {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("freeglut_dump");
    std::fs::create_dir_all(&dir).ok()?;
    let exe = dir.join("dump");
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/c/dump.c");
    let cc = Command::new("cc")
        .arg(&src)
        .args(["-rdynamic", "-lglut", "-lGL", "-lm", "-o"])
        .arg(&exe)
        .output()
        .ok()?;
    if !cc.status.success() {
        eprintln!(
            "skipping: cannot build dump.c: {}",
            String::from_utf8_lossy(&cc.stderr)
        );
        return None;
    }
    let out = Command::new("xvfb-run").arg("-a").arg(&exe).output().ok()?;
    if !out.status.success() {
        eprintln!(
            "skipping: dump failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    let text = String::from_utf8(out.stdout).ok()?;
    let mut shapes: Vec<Shape> = Vec::new();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("SHAPE") => shapes.push(Shape {
                name: w.collect::<Vec<_>>().join(" "),
                draws: Vec::new(),
            }),
            Some("DRAW") => {
                let mode = w.next()?.parse().ok()?;
                shapes.last_mut()?.draws.push(Draw {
                    mode,
                    vertices: Vec::new(),
                });
            }
            Some("V") => {
                let idx: u32 = w.next()?.parse().ok()?;
                let f: Vec<f32> = w.map(|t| t.parse().unwrap()).collect();
                let draw = shapes.last_mut()?.draws.last_mut()?;
                draw.vertices
                    .push((idx, [f[0], f[1], f[2]], [f[3], f[4], f[5]]));
            }
            _ => {}
        }
    }
    Some(shapes)
}

/// Our mesh as the sequence of draw calls freeglut would make.
fn as_draws(mesh: &Mesh) -> Vec<Draw> {
    let resolve = |i: &u32| (*i, mesh.positions[*i as usize], mesh.normals[*i as usize]);
    match mesh.primitive {
        MeshPrimitive::Triangles => vec![Draw {
            mode: 4,
            vertices: mesh.indices.iter().map(resolve).collect(),
        }],
        MeshPrimitive::TriangleStrips { strip_len } => mesh
            .indices
            .chunks(strip_len)
            .map(|s| Draw {
                mode: 5,
                vertices: s.iter().map(resolve).collect(),
            })
            .collect(),
    }
}

fn ours(name: &str) -> Mesh {
    let a: Vec<&str> = name.split_whitespace().collect();
    let f = |i: usize| a[i].parse::<f32>().unwrap();
    let u = |i: usize| a[i].parse::<u32>().unwrap();
    match a[0] {
        "teapot" => glimmer_mesh::teapot_with_normal_size(f(1), 1.0), // dump.c's first teapot has size 1
        "sphere" => glimmer_mesh::sphere(f(1), u(2), u(3)),
        "torus" => glimmer_mesh::torus(f(1), f(2), u(3), u(4)),
        "cone" => glimmer_mesh::cone(f(1), f(2), u(3), u(4)),
        "cube" => glimmer_mesh::cube(f(1)),
        "cylinder" => glimmer_mesh::cylinder(f(1), f(2), u(3), u(4)),
        "icosahedron" => glimmer_mesh::icosahedron(),
        other => panic!("unknown shape {other}"),
    }
}

#[test]
fn solids_match_freeglut_bit_for_bit() {
    let Some(shapes) = run_dump() else {
        // CI installs everything (see .ci/run): there a missing tool is a failure, not a skip.
        assert!(std::env::var_os("CI").is_none(), "freeglut comparison could not run (needs cc, libglut-dev, xvfb-run)");
        eprintln!("skipping freeglut comparison (needs cc, libglut-dev, xvfb-run)");
        return;
    };
    assert_eq!(shapes.len(), 13, "dump.c draws 13 shapes");
    let mut failures = Vec::new();
    for shape in &shapes {
        let mine = as_draws(&ours(&shape.name));
        if mine.len() != shape.draws.len() {
            failures.push(format!(
                "{}: {} draws, freeglut {}",
                shape.name,
                mine.len(),
                shape.draws.len()
            ));
            continue;
        }
        let mut bad = 0;
        let mut first = None;
        for (d, (m, g)) in mine.iter().zip(&shape.draws).enumerate() {
            if m.mode != g.mode || m.vertices.len() != g.vertices.len() {
                failures.push(format!("{} draw {d}: mode/count differ", shape.name));
                continue;
            }
            for (k, (mv, gv)) in m.vertices.iter().zip(&g.vertices).enumerate() {
                // == treats -0.0 and 0.0 alike; freeglut's mirroring produces -0.0.
                if mv.0 != gv.0 || mv.1 != gv.1 || mv.2 != gv.2 {
                    bad += 1;
                    first.get_or_insert(format!(
                        "draw {d} element {k}: ours {mv:?} freeglut {gv:?}"
                    ));
                }
            }
        }
        if bad > 0 {
            failures.push(format!(
                "{}: {bad} elements differ, first {}",
                shape.name,
                first.unwrap()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
