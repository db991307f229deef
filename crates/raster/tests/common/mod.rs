//! Shared test support: running a command script through Mesa (OSMesa/llvmpipe, via the C
//! program tests/mesa/render.c) and through glimmer-raster, and comparing frames.
//! The script format is documented at the top of render.c.
#![allow(dead_code)]

use glam::Vec4;
use glimmer_raster::{FragmentState, Framebuffer, RasterVertex, Scene};
use glimmer_state::{BlendFactor, DepthFunc};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::OnceLock;

/// Compile render.c against OSMesa once per test binary. Panics (fails the test) with a
/// clear message when gcc or libOSMesa is missing: CI installs libosmesa6-dev.
pub fn mesa_renderer() -> &'static PathBuf {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/mesa/render.c");
        let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("mesa-render-{}", std::process::id()));
        let result = Command::new("cc").arg("-O1").arg("-o").arg(&out).arg(&src).args(["-lOSMesa", "-lm"]).output();
        match result {
            Err(e) => panic!(
                "cannot run the C compiler `cc` ({e}). The Mesa comparison tests need gcc and \
                 libOSMesa: apt-get install gcc libosmesa6-dev"
            ),
            Ok(o) if !o.status.success() => panic!(
                "compiling {} against OSMesa failed (is libosmesa6-dev installed? apt-get install \
                 libosmesa6-dev):\n{}",
                src.display(),
                String::from_utf8_lossy(&o.stderr)
            ),
            Ok(_) => out,
        }
    })
}

/// One frame: width, height, RGBA8 rows bottom-up.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Frame {
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2], self.rgba[i + 3]]
    }

    /// ASCII picture of the coverage (any non-zero channel), top row first.
    pub fn coverage_art(&self) -> String {
        let mut s = String::new();
        for y in (0..self.height).rev() {
            for x in 0..self.width {
                s.push(if self.pixel(x, y) != [0; 4] { '#' } else { '.' });
            }
            s.push('\n');
        }
        s
    }
}

/// Frame sizes of a script, in order of its F commands.
fn frame_sizes(script: &str) -> Vec<(u32, u32)> {
    let mut sizes = Vec::new();
    let mut cur = (0, 0);
    let toks: Vec<&str> = script.split_whitespace().collect();
    let mut i = 0;
    while i < toks.len() {
        match toks[i] {
            "S" => {
                cur = (toks[i + 1].parse().unwrap(), toks[i + 2].parse().unwrap());
                i += 3;
            }
            "F" => {
                sizes.push(cur);
                i += 1;
            }
            _ => i += 1,
        }
    }
    sizes
}

pub fn run_mesa(script: &str) -> Vec<Frame> {
    let bin = mesa_renderer();
    let mut child = Command::new(bin)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run the OSMesa renderer");
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        stdin.write_all(script.as_bytes()).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "OSMesa renderer failed: {}", String::from_utf8_lossy(&out.stderr));
    let mut frames = Vec::new();
    let mut off = 0;
    for (w, h) in frame_sizes(script) {
        let n = (w * h * 4) as usize;
        frames.push(Frame { width: w, height: h, rgba: out.stdout[off..off + n].to_vec() });
        off += n;
    }
    assert_eq!(off, out.stdout.len(), "frame sizes");
    frames
}

fn blend_factor(v: u32) -> BlendFactor {
    BlendFactor::from_gl(v).expect("blend factor")
}

/// Interpret the script with glimmer-raster (same semantics as render.c).
pub fn run_ours(script: &str, threads: Option<usize>) -> Vec<Frame> {
    let mut toks = script.split_whitespace().peekable();
    let mut frames = Vec::new();
    let mut fb: Option<Framebuffer> = None;
    let mut scene = Scene::new();
    let mut st = FragmentState::default();
    let mut clear_color = [0.0f32; 4];
    let mut depth_bits = 24;
    while let Some(cmd) = toks.next() {
        let mut next = || toks.next().expect("truncated script");
        match cmd {
            "S" => {
                let w: u32 = next().parse().unwrap();
                let h: u32 = next().parse().unwrap();
                fb = Some(Framebuffer::new(w, h, depth_bits).unwrap());
                st = FragmentState::default();
                clear_color = [0.0; 4];
            }
            "Y" => depth_bits = next().parse().unwrap(),
            "C" => {
                for c in &mut clear_color {
                    *c = next().parse().unwrap();
                }
                scene.clear(Some(clear_color), None, st.color_mask, None);
            }
            "K" => {
                let z: f64 = next().parse().unwrap();
                scene.clear(None, Some(z), st.color_mask, None);
            }
            "T" | "L" | "P" => {
                let size: f32 = if cmd == "T" { 0.0 } else { next().parse().unwrap() };
                let n = match cmd {
                    "T" => 3,
                    "L" => 2,
                    _ => 1,
                };
                let mut vs = [RasterVertex::default(); 3];
                for v in vs.iter_mut().take(n) {
                    let mut vals = [0.0f32; 11];
                    for x in &mut vals {
                        *x = next().parse().unwrap();
                    }
                    // Script positions are GL window coordinates; render.c's glOrtho maps
                    // them exactly, and Mesa's flipped viewport gives H − y for them.
                    let height = fb.as_ref().expect("S before primitives").height();
                    *v = RasterVertex::from_gl_window(
                        Vec4::new(vals[0], vals[1], vals[2], 1.0 / vals[3]),
                        Vec4::new(vals[4], vals[5], vals[6], vals[7]),
                        Vec4::new(vals[8], vals[9], vals[10], 1.0),
                        height,
                    );
                }
                match cmd {
                    "T" => scene.triangle(&st, vs),
                    "L" => scene.line(&st, [vs[0], vs[1]], size),
                    _ => scene.point(&st, vs[0], size),
                }
            }
            "B" => {
                let s: u32 = next().parse().unwrap();
                let d: u32 = next().parse().unwrap();
                st.blend = if s == 0 && d == 0 { None } else { Some(glimmer_raster::Blend::func(blend_factor(s), blend_factor(d))) };
            }
            "Z" => {
                let func: u32 = next().parse().unwrap();
                let m: u32 = next().parse().unwrap();
                st.depth_test = func != 0;
                if func != 0 {
                    st.depth_func = DepthFunc::from_gl(func).unwrap();
                }
                st.depth_write = m != 0;
            }
            "M" => {
                for c in &mut st.color_mask {
                    *c = next() != "0";
                }
            }
            "H" => {
                st.flat = next() != "0";
                st.color_sum = next() != "0";
            }
            "F" => {
                let fbm = fb.as_mut().unwrap();
                match threads {
                    Some(t) => scene.render_with_threads(fbm, t),
                    None => scene.render(fbm),
                }
                frames.push(Frame { width: fbm.width(), height: fbm.height(), rgba: fbm.read_rgba8(0, 0, fbm.width(), fbm.height()) });
            }
            other => panic!("unknown script command {other}"),
        }
    }
    frames
}

/// A vertex in script syntax.
pub fn v(x: f32, y: f32, z: f32, w: f32, c: [f32; 4], s: [f32; 3]) -> String {
    format!("{x} {y} {z} {w} {} {} {} {} {} {} {}", c[0], c[1], c[2], c[3], s[0], s[1], s[2])
}

/// A white vertex at window (x, y), depth 0.5.
pub fn vw(x: f32, y: f32) -> String {
    v(x, y, 0.5, 1.0, [1.0; 4], [0.0; 3])
}

/// Compare frames: coverage must be identical; channels within `tol`.
/// Returns a description of the first differences.
pub fn compare(ours: &[Frame], mesa: &[Frame], tol: u8) -> Result<(), String> {
    assert_eq!(ours.len(), mesa.len());
    let mut report = String::new();
    let mut bad_frames = 0;
    for (k, (a, b)) in ours.iter().zip(mesa).enumerate() {
        let mut bad = 0;
        let mut first = String::new();
        for y in 0..a.height {
            for x in 0..a.width {
                let (pa, pb) = (a.pixel(x, y), b.pixel(x, y));
                let diff = pa.iter().zip(&pb).map(|(p, q)| p.abs_diff(*q)).max().unwrap();
                if diff > tol {
                    if bad < 5 {
                        first += &format!("  ({x},{y}): ours {pa:?} mesa {pb:?}\n");
                    }
                    bad += 1;
                }
            }
        }
        if bad > 0 {
            bad_frames += 1;
            if bad_frames <= 4 {
                report += &format!(
                    "frame {k}: {bad} pixels differ\n{first}ours:\n{}mesa:\n{}",
                    a.coverage_art(),
                    b.coverage_art()
                );
            }
        }
    }
    if bad_frames == 0 { Ok(()) } else { Err(format!("{bad_frames} frames differ\n{report}")) }
}
