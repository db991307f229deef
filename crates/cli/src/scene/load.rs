//! Reading a scene file: TOML syntax and type errors come back as `file:line:column: what
//! was expected`, followed by the offending line.

use std::ops::Range;
use std::path::{Path, PathBuf};

use super::Scene;

/// The text of a scene file and where it came from, to turn byte spans into line:column.
#[derive(Clone, Debug)]
pub struct SceneSource {
    pub path: PathBuf,
    pub text: String,
}

/// A scene that could not be read, parsed or validated. The message is complete
/// (it names the file and, where known, the line and column).
#[derive(Debug)]
pub struct SceneError(pub String);

impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

impl SceneSource {
    /// 1-based (line, column) of a byte offset; the column counts characters.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = &self.text[..floor_char_boundary(&self.text, offset)];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        (line, column)
    }

    /// "path:line:column" of the start of `span`.
    pub fn location(&self, span: Range<usize>) -> String {
        let (line, column) = self.line_column(span.start);
        format!("{}:{line}:{column}", self.path.display())
    }

    /// The source line containing `offset`, with a caret under its column.
    fn excerpt(&self, offset: usize) -> String {
        let (line, column) = self.line_column(offset);
        let text = self.text.lines().nth(line - 1).unwrap_or("");
        let pad: String = text.chars().take(column - 1).map(|c| if c == '\t' { '\t' } else { ' ' }).collect();
        format!("  {line:>4} | {text}\n       | {pad}^")
    }

    /// The directory relative paths in the scene are resolved against.
    pub fn dir(&self) -> PathBuf {
        match self.path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Parse scene text (no validation).
pub fn parse_scene(source: &SceneSource) -> Result<Scene, SceneError> {
    toml::from_str::<Scene>(&source.text).map_err(|e| {
        let message = e.message().trim_end();
        match e.span() {
            Some(span) => {
                SceneError(format!("{}: {message}\n{}", source.location(span.clone()), source.excerpt(span.start)))
            }
            None => SceneError(format!("{}: {message}", source.path.display())),
        }
    })
}

/// Read, parse and validate a scene file.
pub fn load_scene(path: &Path) -> Result<(Scene, SceneSource), SceneError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError(format!("{}: cannot read scene file: {e}", path.display())))?;
    let source = SceneSource { path: path.to_path_buf(), text };
    let scene = parse_scene(&source)?;
    super::validate(&scene, Some(&source))?;
    Ok((scene, source))
}
