//! Command-line parsing and the commands.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, Result};
use clap::{Parser, Subcommand};

use crate::render::{prepare, render_frame, Prepared};
use crate::scene::{check_size, load_scene, MAX_FRAMES};

#[derive(Parser, Debug)]
#[command(
    name = "glimmer",
    version,
    about = "OpenGL 1.x fixed-function lighting on the CPU: scene files and OBJ models to PNG.",
    long_about = "OpenGL 1.x fixed-function lighting on the CPU: scene files and OBJ models to PNG.\n\n\
                  With no command, renders the Red Book's 24-teapot material gallery to ./glimmer.png."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render a scene file (.toml) or an OBJ model (.obj) to a PNG.
    Render {
        /// The scene (TOML) or model (OBJ) file.
        input: PathBuf,
        /// Output PNG (default: the input's name with .png, in the current directory).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Image size WxH, e.g. 800x600 (default: the scene's).
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Time in seconds at which animated scenes are rendered.
        #[arg(long, default_value_t = 0.0)]
        time: f32,
    },
    /// Check a scene file (syntax, values, materials, OBJ files) without rendering.
    Validate { scene: PathBuf },
    /// List the built-in materials with their values.
    Materials,
    /// Render an animation: APNG (.png), GIF (.gif) or numbered PNGs (a directory, ending in /).
    Animate {
        scene: PathBuf,
        /// Number of frames (default: the scene's `[animation]` frames).
        #[arg(long)]
        frames: Option<u32>,
        /// Frames per second (default: the scene's, else 25). Frame i is at time i/fps.
        #[arg(long)]
        fps: Option<f32>,
        #[arg(short, long)]
        output: PathBuf,
        /// Render only frames A..B (A included, B excluded), e.g. to split the work across machines.
        #[arg(long, value_parser = parse_range)]
        range: Option<(u32, u32)>,
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
    },
    /// Explain one pixel: the triangle, its vertices, every lighting term, the interpolation
    /// and the final colour, compared with what render writes there.
    Explain {
        scene: PathBuf,
        /// X,Y in image coordinates: x to the right, y down, (0,0) the top-left pixel of the PNG.
        #[arg(long, value_parser = parse_pixel)]
        pixel: (u32, u32),
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        #[arg(long, default_value_t = 0.0)]
        time: f32,
    },
}

/// "WxH" → (W, H), refused unless within the size limits (checked before any allocation).
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("{s:?}: expected WIDTHxHEIGHT, e.g. 800x600"))?;
    let parse = |v: &str| v.trim().parse::<u32>().map_err(|_| format!("{s:?}: {v:?} is not a whole number of pixels"));
    let (w, h) = (parse(w)?, parse(h)?);
    check_size(w, h)?;
    Ok((w, h))
}

fn parse_pixel(s: &str) -> Result<(u32, u32), String> {
    let (x, y) = s.split_once(',').ok_or_else(|| format!("{s:?}: expected X,Y, e.g. 250,300"))?;
    let parse = |v: &str| v.trim().parse::<u32>().map_err(|_| format!("{s:?}: {v:?} is not a pixel coordinate"));
    Ok((parse(x)?, parse(y)?))
}

fn parse_range(s: &str) -> Result<(u32, u32), String> {
    let (a, b) = s.split_once("..").ok_or_else(|| format!("{s:?}: expected A..B, e.g. 0..50"))?;
    let parse = |v: &str| v.trim().parse::<u32>().map_err(|_| format!("{s:?}: {v:?} is not a frame number"));
    let (a, b) = (parse(a)?, parse(b)?);
    if a >= b {
        return Err(format!("{s:?}: the range is empty (A must be less than B)"));
    }
    Ok((a, b))
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn is_obj(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("obj"))
}

/// Load a scene file or an OBJ model, with every mesh built.
pub fn load_input(path: &Path) -> Result<Prepared> {
    let prepared = if is_obj(path) {
        crate::obj_scene::prepare_obj(path)?
    } else {
        let (scene, source) = load_scene(path)?;
        prepare(scene, &source.dir()).with_context(|| path.display().to_string())?
    };
    for w in &prepared.warnings {
        eprintln!("{w}");
    }
    Ok(prepared)
}

fn default_output(input: &Path) -> PathBuf {
    let stem = input.file_stem().map_or_else(|| "glimmer".into(), |s| s.to_os_string());
    let mut name = stem;
    name.push(".png");
    PathBuf::from(name)
}

fn shown(path: &Path) -> String {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()).display().to_string()
}

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        None => {
            let prepared = prepare(crate::default_scene::teapot_gallery(), Path::new("."))?;
            let frame = render_frame(&prepared, 0.0, None)?;
            let out = Path::new("glimmer.png");
            crate::output::write_png(out, frame.width, frame.height, &frame.rgba)?;
            println!(
                "wrote {} ({}x{}): the Red Book's 24-teapot material gallery (see `glimmer --help`)",
                shown(out),
                frame.width,
                frame.height
            );
            Ok(())
        }
        Some(Command::Render { input, output, size, time }) => {
            let prepared = load_input(&input)?;
            let frame = render_frame(&prepared, time, size)?;
            let out = output.unwrap_or_else(|| default_output(&input));
            crate::output::write_png(&out, frame.width, frame.height, &frame.rgba)?;
            println!("wrote {} ({}x{})", shown(&out), frame.width, frame.height);
            Ok(())
        }
        Some(Command::Validate { scene }) => {
            let prepared = load_input(&scene)?;
            let s = &prepared.scene;
            println!(
                "{}: ok ({}x{}, {} light(s), {} object(s))",
                scene.display(),
                s.image.width,
                s.image.height,
                s.lights.len(),
                s.objects.len()
            );
            Ok(())
        }
        Some(Command::Materials) => {
            print!("{}", crate::material::materials_table());
            Ok(())
        }
        Some(Command::Animate { scene, frames, fps, output, range, size }) => {
            animate(&scene, frames, fps, &output, range, size)
        }
        Some(Command::Explain { scene, pixel, size, time }) => {
            let prepared = load_input(&scene)?;
            let frame = render_frame(&prepared, time, size)?;
            let (x, y) = pixel;
            if x >= frame.width || y >= frame.height {
                anyhow::bail!(
                    "pixel {x},{y} is outside the {}x{} image (x in 0..{}, y in 0..{}, top-left origin)",
                    frame.width,
                    frame.height,
                    frame.width,
                    frame.height
                );
            }
            let e = crate::explain::explain_pixel(&prepared, &frame, x, y);
            print!("{}", e.text);
            Ok(())
        }
    }
}

fn animate(
    scene: &Path,
    frames: Option<u32>,
    fps: Option<f32>,
    output: &Path,
    range: Option<(u32, u32)>,
    size: Option<(u32, u32)>,
) -> Result<()> {
    let prepared = load_input(scene)?;
    let settings = &prepared.scene.animation;
    let frames = frames.or(settings.frames).context("give --frames N (the scene has no [animation] frames)")?;
    if frames == 0 || frames > MAX_FRAMES {
        anyhow::bail!("--frames {frames}: must be in 1..={MAX_FRAMES}");
    }
    let fps = fps.or(settings.fps).unwrap_or(25.0);
    if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
        anyhow::bail!("--fps {fps}: must be in (0, 1000]");
    }
    let (start, end) = range.unwrap_or((0, frames));
    if end > frames {
        anyhow::bail!("--range {start}..{end} goes past the last frame ({} of {frames})", frames - 1);
    }
    let (width, height) = size.unwrap_or((prepared.scene.image.width, prepared.scene.image.height));
    let mut sink = crate::output::open_animation(output, width, height, end - start, fps)?;
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new((end - start) as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    for i in start..end {
        // Deterministic: frame i is always rendered at t = i/fps, whatever the range.
        let t = (i as f64 / fps as f64) as f32;
        let mut frame = render_frame(&prepared, t, Some((width, height)))?;
        sink.add_frame(i, width, height, &mut frame.rgba)?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    sink.finish()?;
    println!("wrote {} ({} frame(s) {start}..{end} of {frames}, {width}x{height}, {fps} fps)", shown(output), end - start);
    Ok(())
}
