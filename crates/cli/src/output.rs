//! Writing images: PNG stills, APNG and GIF animations, numbered PNG sequences. Files are
//! written to a temporary name in the same directory and renamed over the target, so an
//! existing file is only replaced by a complete new one.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};

/// A hidden temporary file next to `path`, removed on drop unless committed.
pub struct AtomicFile {
    tmp: PathBuf,
    target: PathBuf,
    file: Option<BufWriter<File>>,
}

impl AtomicFile {
    pub fn create(target: &Path) -> Result<AtomicFile> {
        let dir = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = target.file_name().with_context(|| format!("{}: not a file name", target.display()))?;
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".{}.tmp", std::process::id()));
        let tmp = dir.join(tmp_name);
        let file = File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
        Ok(AtomicFile { tmp, target: target.to_path_buf(), file: Some(BufWriter::new(file)) })
    }

    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.file.as_mut().expect("AtomicFile used after commit")
    }

    /// Flush, then rename over the target.
    pub fn commit(mut self) -> Result<()> {
        let file = self.file.take().expect("AtomicFile committed twice");
        let file = file.into_inner().map_err(|e| e.into_error()).with_context(|| format!("cannot write {}", self.tmp.display()))?;
        file.sync_all().with_context(|| format!("cannot write {}", self.tmp.display()))?;
        drop(file);
        std::fs::rename(&self.tmp, &self.target)
            .with_context(|| format!("cannot rename {} to {}", self.tmp.display(), self.target.display()))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

fn png_encoder<W: Write>(w: W, width: u32, height: u32) -> png::Encoder<'static, W> {
    let mut e = png::Encoder::new(w, width, height);
    e.set_color(png::ColorType::Rgba);
    e.set_depth(png::BitDepth::Eight);
    e.set_compression(png::Compression::Fast);
    e
}

/// Write one RGBA8 image (top row first) as a PNG.
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> Result<()> {
    let mut out = AtomicFile::create(path)?;
    {
        let mut writer = png_encoder(out.writer(), width, height).write_header()?;
        writer.write_image_data(rgba)?;
        writer.finish()?;
    }
    out.commit()
}

/// The frame delay as a fraction of a second for `fps` frames per second.
pub fn frame_delay(fps: f32) -> (u16, u16) {
    let f = fps as f64;
    if (f - f.round()).abs() < 1e-6 && f >= 1.0 && f <= u16::MAX as f64 {
        (1, f.round() as u16)
    } else {
        (((1000.0 / f).round().clamp(1.0, u16::MAX as f64)) as u16, 1000)
    }
}

/// How an animation is written.
pub enum AnimationSink {
    Apng { file: Option<AtomicFile>, writer: Option<png::Writer<BufWriter<File>>> },
    Gif { file: AtomicFile, encoder: Option<gif::Encoder<Vec<u8>>>, delay_cs: u16 },
    Directory { dir: PathBuf },
}

/// The animation outputs: a `.png` (APNG), a `.gif`, or a directory (ends in '/' or exists as one).
pub fn open_animation(target: &Path, width: u32, height: u32, frames: u32, fps: f32) -> Result<AnimationSink> {
    let s = target.to_string_lossy();
    let is_dir = s.ends_with('/') || target.is_dir();
    if is_dir {
        std::fs::create_dir_all(target).with_context(|| format!("cannot create directory {}", target.display()))?;
        return Ok(AnimationSink::Directory { dir: target.to_path_buf() });
    }
    let ext = target.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("png") | Some("apng") => {
            let mut file = AtomicFile::create(target)?;
            let inner = file.writer().get_ref().try_clone().context("cannot duplicate the output file handle")?;
            let mut e = png_encoder(BufWriter::new(inner), width, height);
            e.set_animated(frames, 0)?;
            let (num, den) = frame_delay(fps);
            e.set_frame_delay(num, den)?;
            let writer = e.write_header()?;
            Ok(AnimationSink::Apng { file: Some(file), writer: Some(writer) })
        }
        Some("gif") => {
            let (w, h) = (u16::try_from(width), u16::try_from(height));
            let (Ok(w), Ok(h)) = (w, h) else {
                anyhow::bail!("GIF images are at most 65535 pixels on a side");
            };
            let mut encoder = gif::Encoder::new(Vec::new(), w, h, &[])?;
            encoder.set_repeat(gif::Repeat::Infinite)?;
            let delay_cs = (100.0 / fps as f64).round().clamp(1.0, u16::MAX as f64) as u16;
            Ok(AnimationSink::Gif { file: AtomicFile::create(target)?, encoder: Some(encoder), delay_cs })
        }
        _ => anyhow::bail!(
            "{}: the animation output must end in .png (APNG), .gif, or '/' (a directory of numbered PNGs)",
            target.display()
        ),
    }
}

impl AnimationSink {
    /// Add frame number `index` (used for the file name of a PNG sequence).
    pub fn add_frame(&mut self, index: u32, width: u32, height: u32, rgba: &mut [u8]) -> Result<()> {
        match self {
            AnimationSink::Apng { writer, .. } => {
                writer.as_mut().expect("frames after finish").write_image_data(rgba)?;
            }
            AnimationSink::Gif { encoder, delay_cs, .. } => {
                let mut frame = gif::Frame::from_rgba_speed(width as u16, height as u16, rgba, 10);
                frame.delay = *delay_cs;
                encoder.as_mut().expect("frames after finish").write_frame(&frame)?;
            }
            AnimationSink::Directory { dir } => {
                write_png(&dir.join(format!("frame_{index:05}.png")), width, height, rgba)?;
            }
        }
        Ok(())
    }

    pub fn finish(self) -> Result<()> {
        match self {
            AnimationSink::Apng { mut file, mut writer } => {
                writer.take().expect("finished twice").finish()?;
                file.take().expect("finished twice").commit()
            }
            AnimationSink::Gif { mut file, mut encoder, .. } => {
                let bytes = encoder.take().expect("finished twice").into_inner()?;
                file.writer().write_all(&bytes)?;
                file.commit()
            }
            AnimationSink::Directory { .. } => Ok(()),
        }
    }
}
