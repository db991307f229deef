//! Compiling and running the OSMesa C probes of tests/mesa/, and the matching Rust log.

use glimmer_state::{GlError, GlResult};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The values a probe puts in an output array before a query (see tests/mesa/probe.h).
pub const SENTINEL_F: f32 = 12345.0;
pub const SENTINEL_I: i32 = -12345;

/// Compile `tests/mesa/<name>.c` against OSMesa and GLU, run it, and return its stdout lines.
/// Fails the test (never skips) when gcc, the OSMesa/GLU headers and libraries, or the run fail.
pub fn run_mesa_probe(name: &str) -> Vec<String> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let source = manifest.join("tests/mesa").join(format!("{name}.c"));
    let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("mesa_probes");
    std::fs::create_dir_all(&out_dir).expect("create the probe output directory");
    let exe = out_dir.join(name);
    let compile = Command::new("gcc")
        .arg("-O1")
        .arg("-std=gnu11")
        .arg(&source)
        .arg("-o")
        .arg(&exe)
        .args(["-lOSMesa", "-lGLU", "-lm"])
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run gcc to build the Mesa probe {}: {e}.\n\
                 These tests compare glimmer-state with Mesa llvmpipe and need gcc plus \
                 libosmesa6-dev and libglu1-mesa-dev (Debian 12: Mesa 22.3.6).",
                source.display()
            )
        });
    assert!(
        compile.status.success(),
        "gcc failed to build the Mesa probe {} (are libosmesa6-dev and libglu1-mesa-dev installed?):\n{}",
        source.display(),
        String::from_utf8_lossy(&compile.stderr)
    );
    let run = Command::new(&exe).output().unwrap_or_else(|e| panic!("cannot run {}: {e}", exe.display()));
    assert!(
        run.status.success(),
        "the Mesa probe {} failed ({}):\n{}",
        exe.display(),
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    String::from_utf8(run.stdout).expect("probe output is ASCII").lines().map(str::to_owned).collect()
}

/// The GL error code of a result, 0 (GL_NO_ERROR) for Ok.
pub fn code<T>(r: &Result<T, GlError>) -> u32 {
    r.as_ref().err().map_or(0, |e| e.code())
}

/// The Rust side of a probe: the same lines as probe.h prints.
#[derive(Default)]
pub struct Log {
    pub lines: Vec<String>,
}

impl Log {
    pub fn step(&mut self, label: &str, r: GlResult) {
        self.lines.push(format!("{label} err=0x{:04x}", code(&r)));
    }

    pub fn floats<T>(&mut self, label: &str, r: &Result<T, GlError>, values: &[f32]) {
        let mut line = format!("{label} err=0x{:04x} f", code(r));
        for v in values {
            line.push_str(&format!(" {:08x}", v.to_bits()));
        }
        self.lines.push(line);
    }

    pub fn ints<T>(&mut self, label: &str, r: &Result<T, GlError>, values: &[i32]) {
        let mut line = format!("{label} err=0x{:04x} i", code(r));
        for v in values {
            line.push_str(&format!(" {v}"));
        }
        self.lines.push(line);
    }
}

/// Turn the float bit patterns of a line into readable numbers, for failure messages.
fn readable(line: &str) -> String {
    let Some((head, tail)) = line.split_once(" f ") else { return line.to_owned() };
    let values: Vec<String> = tail
        .split(' ')
        .map(|w| u32::from_str_radix(w, 16).map_or(w.to_owned(), |b| format!("{:e}", f32::from_bits(b))))
        .collect();
    format!("{line}\n      = {head} f {}", values.join(" "))
}

/// Assert that our lines equal Mesa's, reporting the first differences readably.
pub fn assert_same(probe: &str, mesa: &[String], ours: &[String]) {
    let mut report = String::new();
    let mut shown = 0;
    for (k, (m, o)) in mesa.iter().zip(ours).enumerate() {
        if m != o && shown < 8 {
            report.push_str(&format!("line {}:\n  mesa: {}\n  ours: {}\n", k + 1, readable(m), readable(o)));
            shown += 1;
        }
    }
    if mesa.len() != ours.len() {
        report.push_str(&format!("mesa printed {} lines, we printed {}\n", mesa.len(), ours.len()));
        let k = mesa.len().min(ours.len());
        if let Some(m) = mesa.get(k) {
            report.push_str(&format!("  first extra mesa line: {m}\n"));
        }
        if let Some(o) = ours.get(k) {
            report.push_str(&format!("  first extra line of ours: {o}\n"));
        }
    }
    assert!(report.is_empty(), "glimmer-state differs from Mesa llvmpipe in probe {probe}:\n{report}");
}
