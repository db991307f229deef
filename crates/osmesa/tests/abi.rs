//! ABI check of the drop-in library against Mesa's own headers and libraries.
//!
//! 1. Every exported function's signature, read from our sources, is checked by gcc against the
//!    prototype in `GL/gl.h` / `GL/osmesa.h` (`__builtin_types_compatible_p`), and a C program that
//!    takes every function's address links against ONLY our `libOSMesa.so.8` and runs.
//! 2. `nm -D --defined-only` lists exactly the functions we claim (the OSMesaGetProcAddress table).
//! 3. Unmodified OSMesa programs run on Mesa and on glimmer: tests/abi/quadrics.c (GLU quadrics,
//!    images within 1/255) and tests/abi/entry_points.c (every entry-point family: attribute
//!    conversions, vertex/colour array types, interleaved formats, glCallLists types, glReadPixels
//!    formats × types; its text output must be identical).
//!
//! The tests skip (with a message) when gcc or the Mesa development files are missing.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Our cdylib, built by cargo next to the test binary (target/<profile>/deps/libOSMesa.so).
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    for p in [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")] {
        if p.exists() {
            return p;
        }
    }
    panic!("libOSMesa.so not found next to {}", exe.display());
}

/// A temporary directory holding our library as libOSMesa.so.8 (and libOSMesa.so for -lOSMesa).
fn dropin_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("glimmer-osmesa-abi-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(cdylib(), dir.join("libOSMesa.so.8")).unwrap();
    let link = dir.join("libOSMesa.so");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink("libOSMesa.so.8", &link).unwrap();
    dir
}

fn have_toolchain() -> bool {
    let gcc = Command::new("gcc").arg("--version").output().is_ok_and(|o| o.status.success());
    let headers = Path::new("/usr/include/GL/gl.h").exists() && Path::new("/usr/include/GL/osmesa.h").exists();
    if !(gcc && headers) {
        assert!(std::env::var_os("CI").is_none(), "gcc or the Mesa headers are missing in CI (see .ci/run)");
        eprintln!("skipping: needs gcc and /usr/include/GL/{{gl.h,osmesa.h}}");
    }
    gcc && headers
}

/// One exported function as written in our source: name, parameter types, return type (Rust).
struct Export {
    name: String,
    params: Vec<String>,
    ret: Option<String>,
}

/// Every `#[unsafe(no_mangle)]` function of src/*.rs.
fn exports_in_source() -> Vec<Export> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(&src).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let mut rest = text.as_str();
        while let Some(i) = rest.find("#[unsafe(no_mangle)]") {
            rest = &rest[i..];
            let fn_at = rest.find("fn ").unwrap();
            let open = fn_at + rest[fn_at..].find('(').unwrap();
            let name = rest[fn_at + 3..open].trim().to_string();
            let close = open + rest[open..].find(')').unwrap();
            let params = rest[open + 1..close]
                .split(',')
                .map(str::trim)
                .filter(|p| !p.is_empty())
                .map(|p| p.split_once(':').unwrap().1.trim().to_string())
                .collect();
            let brace = close + rest[close..].find('{').unwrap();
            let tail = rest[close + 1..brace].trim();
            let ret = tail.strip_prefix("->").map(|r| r.trim().to_string());
            out.push(Export { name, params, ret });
            rest = &rest[brace..];
        }
    }
    out
}

/// Our type aliases carry the C names; pointers and `core::ffi` types translate directly.
fn c_type(rust: &str) -> String {
    let t = rust.trim();
    if let Some(inner) = t.strip_prefix("*const ") {
        // Postfix `const` so nested pointers read right: `*const *const c_void` is `void const * const *`.
        return format!("{} const *", c_type(inner));
    }
    if let Some(inner) = t.strip_prefix("*mut ") {
        return format!("{} *", c_type(inner));
    }
    match t {
        "c_void" => "void".into(),
        "c_char" => "char".into(),
        "c_uint" => "unsigned int".into(),
        other => other.into(),
    }
}

fn check_program(exports: &[Export]) -> String {
    let mut c = String::from("#define GL_GLEXT_PROTOTYPES\n#include <GL/gl.h>\n#include <GL/osmesa.h>\n#include <stdio.h>\n#include <string.h>\n\n");
    for e in exports {
        let ret = e.ret.as_deref().map_or("void".to_string(), c_type);
        let params = if e.params.is_empty() { "void".to_string() } else { e.params.iter().map(|p| c_type(p)).collect::<Vec<_>>().join(", ") };
        c += &format!(
            "_Static_assert(__builtin_types_compatible_p(__typeof__(&{n}), {ret} (*)({params})), \"{n}: our signature differs from Mesa's header\");\n",
            n = e.name
        );
    }
    c += "\nstatic const struct { const char *name; void (*addr)(void); } table[] = {\n";
    for e in exports {
        c += &format!("    {{\"{n}\", (void (*)(void)){n}}},\n", n = e.name);
    }
    c += "};\n\nint main(void)\n{\n    int bad = 0;\n";
    c += "    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {\n";
    c += "        if ((void (*)(void))OSMesaGetProcAddress(table[i].name) != table[i].addr) { printf(\"proc %s\\n\", table[i].name); bad++; }\n";
    c += "    }\n    if (OSMesaGetProcAddress(\"glNoSuchFunction\")) bad++;\n";
    c += "    printf(\"checked %zu\\n\", sizeof table / sizeof table[0]);\n    return bad;\n}\n";
    c
}

#[test]
fn signatures_match_mesa_headers_and_link_against_only_our_library() {
    if !have_toolchain() {
        return;
    }
    let exports = exports_in_source();
    let dir = dropin_dir("sig");
    let c_path = dir.join("abi_check.c");
    std::fs::write(&c_path, check_program(&exports)).unwrap();
    let exe = dir.join("abi_check");
    let out = Command::new("gcc")
        .args(["-std=gnu11", "-Wall", "-Werror", "-o"])
        .arg(&exe)
        .arg(&c_path)
        .arg(format!("-L{}", dir.display()))
        .arg("-l:libOSMesa.so.8")
        .arg(format!("-Wl,-rpath,{}", dir.display()))
        .output()
        .unwrap();
    assert!(out.status.success(), "gcc failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&exe).output().unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "abi_check failed: {stdout}");
    assert_eq!(stdout.trim(), format!("checked {}", exports.len()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn exported_symbols_are_exactly_the_claimed_list() {
    let nm = match Command::new("nm").args(["-D", "--defined-only"]).arg(cdylib()).output() {
        Ok(o) if o.status.success() => o,
        _ => {
            assert!(std::env::var_os("CI").is_none(), "nm is missing in CI");
            return eprintln!("skipping: nm not available");
        }
    };
    let text = String::from_utf8_lossy(&nm.stdout);
    let symbols: BTreeSet<String> = text
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let (_addr, kind, name) = (f.next()?, f.next()?, f.next()?);
            (kind == "T").then(|| name.to_string())
        })
        .collect();
    let claimed: BTreeSet<String> = OSMesa::proc_table::EXPORTED_NAMES.iter().map(|s| s.to_string()).collect();
    let in_source: BTreeSet<String> = exports_in_source().into_iter().map(|e| e.name).collect();
    assert_eq!(symbols, claimed, "nm -D vs proc_table::EXPORTED_NAMES");
    assert_eq!(in_source, claimed, "#[unsafe(no_mangle)] functions vs proc_table::EXPORTED_NAMES");
    // libGLU.so.1 (Mesa's) must find every gl* function it imports in us.
    if let Ok(o) = Command::new("nm").args(["-D", "--undefined-only", "/usr/lib/x86_64-linux-gnu/libGLU.so.1"]).output() {
        for l in String::from_utf8_lossy(&o.stdout).lines() {
            if let Some(name) = l.split_whitespace().last().filter(|n| n.starts_with("gl")) {
                assert!(claimed.contains(name), "libGLU needs {name}");
            }
        }
    }
    let non_gl: Vec<_> = symbols.iter().filter(|s| !s.starts_with("gl") && !s.starts_with("OSMesa")).collect();
    assert!(non_gl.is_empty(), "unexpected exports: {non_gl:?}");
}

/// Build tests/abi/<program>.c against `-lOSMesa` found in `libdir` (None = the system's Mesa),
/// run it and return its stdout.
fn run_program(program: &str, libdir: Option<&Path>, tag: &str) -> Option<Vec<u8>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/abi/{program}.c"));
    let exe = std::env::temp_dir().join(format!("glimmer-{program}-{tag}-{}", std::process::id()));
    let mut cc = Command::new("gcc");
    cc.args(["-O1", "-Wall", "-o"]).arg(&exe).arg(&src);
    if let Some(d) = libdir {
        cc.arg(format!("-L{}", d.display()));
    }
    let build = cc.args(["-lOSMesa", "-lGLU", "-lm"]).output().ok()?;
    if !build.status.success() {
        assert!(std::env::var_os("CI").is_none(), "building {tag} failed in CI: {}", String::from_utf8_lossy(&build.stderr));
        eprintln!("skipping ({tag}): {}", String::from_utf8_lossy(&build.stderr));
        return None;
    }
    let mut run = Command::new(&exe);
    run.env("LP_NUM_THREADS", "1");
    if let Some(d) = libdir {
        run.env("LD_LIBRARY_PATH", d);
    }
    let out = run.output().unwrap();
    let _ = std::fs::remove_file(&exe);
    assert!(out.status.success(), "{program} ({tag}) exited with {:?}: {}", out.status, String::from_utf8_lossy(&out.stderr));
    Some(out.stdout)
}

#[test]
fn unmodified_glu_program_matches_mesa() {
    if !have_toolchain() {
        return;
    }
    let dir = dropin_dir("glu");
    let Some(ours) = run_program("quadrics", Some(&dir), "glimmer") else { return };
    let mesa = run_program("quadrics", None, "mesa");
    let _ = std::fs::remove_dir_all(&dir);
    let Some(mesa) = mesa else { return };
    assert_eq!(ours.len(), 160 * 120 * 4);
    assert_eq!(ours.len(), mesa.len());
    let close = ours.chunks(4).zip(mesa.chunks(4)).filter(|(a, b)| a.iter().zip(b.iter()).all(|(x, y)| x.abs_diff(*y) <= 1)).count();
    let pct = 100.0 * close as f64 / (160.0 * 120.0);
    eprintln!("quadrics: {pct:.3}% of pixels within 1/255 of Mesa");
    // Something is drawn (the background is (26, 38, 51)).
    assert!(ours.chunks(4).filter(|p| p[..3] != [26, 38, 51]).count() > 2000, "nothing drawn");
    assert!(pct >= 99.9, "only {pct:.3}% of pixels within 1/255 of Mesa");
}

#[test]
fn every_entry_point_family_matches_mesa_exactly() {
    if !have_toolchain() {
        return;
    }
    let dir = dropin_dir("entry");
    let ours = run_program("entry_points", Some(&dir), "glimmer");
    let mesa = run_program("entry_points", None, "mesa");
    let _ = std::fs::remove_dir_all(&dir);
    let (Some(ours), Some(mesa)) = (ours, mesa) else { return };
    let (ours, mesa) = (String::from_utf8_lossy(&ours), String::from_utf8_lossy(&mesa));
    assert!(mesa.lines().count() > 300, "Mesa run incomplete");
    for (i, (a, b)) in mesa.lines().zip(ours.lines()).enumerate() {
        assert_eq!(b, a, "line {}: glimmer vs Mesa", i + 1);
    }
    assert_eq!(ours.lines().count(), mesa.lines().count());
}
