//! Errors from loading mesh files.

use std::path::PathBuf;

/// What went wrong loading an OBJ (or its MTL) file. Every message names the file;
/// parse errors also name the line where it could be located.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be opened or read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file that failed.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// The file's contents are not valid OBJ.
    #[error("{}{}: {message}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        /// The file that failed.
        path: PathBuf,
        /// 1-based line of the offending statement, when it could be located.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
}
