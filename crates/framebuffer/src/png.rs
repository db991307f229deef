//! PNG encoding of the colour buffer.

use crate::Framebuffer;
use std::io::Write;
use std::path::Path;

impl Framebuffer {
    /// The colour buffer as an RGBA8 PNG, top row first.
    pub fn encode_png(&self) -> Vec<u8> {
        let mut bytes = Vec::new();
        // Writing into a Vec cannot fail for I/O reasons, and the header matches the data length.
        let _ = encode_into(self, &mut bytes);
        bytes
    }

    /// Write the colour buffer as a PNG. The image goes to a temporary file in the same
    /// directory first and is renamed over `path`, so an existing file is only replaced by a
    /// complete image.
    pub fn write_png(&self, path: &Path) -> std::io::Result<()> {
        let bytes = self.encode_png();
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => std::path::PathBuf::from("."),
        };
        let name = path
            .file_name()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::InvalidInput, "PNG path has no file name"))?;
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".{}.tmp", std::process::id()));
        let tmp = dir.join(tmp_name);
        let result = (|| {
            let mut f = std::fs::File::create(&tmp)?;
            f.write_all(&bytes)?;
            f.sync_all()?;
            drop(f);
            std::fs::rename(&tmp, path)
        })();
        if result.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        result
    }
}

fn encode_into(fb: &Framebuffer, out: &mut Vec<u8>) -> Result<(), png::EncodingError> {
    let mut encoder = png::Encoder::new(out, fb.width(), fb.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&fb.to_rgba8_top_down())?;
    writer.finish()
}
