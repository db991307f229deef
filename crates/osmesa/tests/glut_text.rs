//! Text drawn with freeglut's glutBitmapCharacter (glRasterPos, glBitmap, the unpack modes) is
//! the same image on this crate's libOSMesa.so.8 as on Mesa llvmpipe: `tests/c/glut_text.c`,
//! built once against the system's libOSMesa and libglut and run on both. It needs a C
//! compiler, freeglut (`freeglut3-dev`) and an X server for glutInit (`xvfb-run`), which
//! .ci/run installs; elsewhere the comparison is skipped with a message.

use std::path::PathBuf;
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

/// The program's output line, run with `dropin` first on the library path (None: Mesa).
fn run(exe: &PathBuf, dropin: Option<&PathBuf>) -> Option<String> {
    let mut cmd = Command::new("xvfb-run");
    cmd.arg("-a").arg(exe);
    if let Some(dir) = dropin {
        cmd.env("LD_LIBRARY_PATH", dir);
    }
    let out = cmd.output().ok()?;
    if !out.status.success() {
        eprintln!("glut_text failed: {}", String::from_utf8_lossy(&out.stderr));
        return None;
    }
    Some(String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

#[test]
fn glut_bitmap_text_matches_mesa() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("glut_text");
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join("glut_text");
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/c/glut_text.c");
    let built = Command::new("cc").arg(&src).args(["-o"]).arg(&exe).args(["-lOSMesa", "-lglut", "-lGL"]).output();
    let ready = matches!(&built, Ok(o) if o.status.success()) && Command::new("xvfb-run").arg("--help").output().is_ok();
    if !ready {
        // CI installs everything (see .ci/run): there a missing tool is a failure, not a skip.
        assert!(std::env::var_os("CI").is_none(), "glut_text could not be built (needs cc, freeglut3-dev, libosmesa6-dev, xvfb-run)");
        eprintln!("skipping: glut_text needs cc, freeglut3-dev, libosmesa6-dev and xvfb-run");
        return;
    }
    let dropin = dir.join("dropin");
    std::fs::create_dir_all(&dropin).unwrap();
    std::fs::copy(cdylib(), dropin.join("libOSMesa.so.8")).unwrap();
    let mesa = run(&exe, None).expect("glut_text on Mesa");
    let ours = run(&exe, Some(&dropin)).expect("glut_text on glimmer");
    let lit: usize = mesa.split_whitespace().nth(3).and_then(|n| n.parse().ok()).unwrap_or(0);
    assert!(lit > 500, "Mesa drew too little text: {mesa}");
    assert!(mesa.ends_with("error 0x0"), "{mesa}");
    assert_eq!(ours, mesa, "the text differs from Mesa's");
}
