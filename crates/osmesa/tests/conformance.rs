//! The conformance suite (conformance/run.sh) as part of `cargo test`: every C program is compiled once
//! against Mesa, run on Mesa llvmpipe and on this crate's libOSMesa.so.8 (the one cargo just built for
//! this test), and the images and state reports are compared; the harness prints its table.
//! It needs gcc, libosmesa6-dev and libglu1-mesa-dev, which .ci/run installs.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Our cdylib, built by cargo next to the test binary.
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")]
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| panic!("libOSMesa.so not found next to {}", exe.display()))
}

#[test]
fn conformance_suite_matches_mesa() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap();
    let dropin = std::env::temp_dir().join(format!("glimmer-conformance-dropin-{}", std::process::id()));
    std::fs::create_dir_all(&dropin).unwrap();
    std::fs::copy(cdylib(), dropin.join("libOSMesa.so.8")).unwrap();
    // As tools/build-dropin.sh does: libGLU's libOpenGL.so.0 resolves to glimmer too, so a GL function
    // glimmer lacks fails loudly instead of binding to a GLVND stub.
    let _ = std::fs::remove_file(dropin.join("libOpenGL.so.0"));
    std::os::unix::fs::symlink("libOSMesa.so.8", dropin.join("libOpenGL.so.0")).unwrap();
    let output = Command::new("bash")
        .arg(repo.join("conformance/run.sh"))
        .env("GLIMMER_DROPIN_DIR", &dropin)
        .output()
        .expect("run conformance/run.sh");
    let _ = std::fs::remove_dir_all(&dropin);
    // Written straight to the process's stdout, past the test harness's capture, so that the table
    // appears in every `cargo test` run.
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(&output.stdout);
    let _ = out.flush();
    if !output.status.success() {
        let _ = std::io::stderr().write_all(&output.stderr);
    }
    assert!(output.status.success(), "the conformance suite failed (table above)");
}
