//! Why a file or a folder could not be written.

use std::path::PathBuf;

/// Why a file or a folder could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// An I/O failure, with the path.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file exists and overwriting was not allowed.
    #[error("{path} exists; pass --force to overwrite it")]
    Exists {
        /// The file.
        path: PathBuf,
    },
    /// The target exists and is not a regular file (or, for a run's folder, not a folder): it is never
    /// replaced.
    #[error("{path} is {kind}, not a regular file: refusing to replace it")]
    NotRegular {
        /// The target.
        path: PathBuf,
        /// What it is, in words ("a symbolic link", "a device", ...).
        kind: &'static str,
    },
    /// The output folder exists and holds files that gaitcam did not write.
    #[error("{path} exists and is not a gaitcam run folder (no {marker}; it holds {foreign}): refusing to replace it; remove it or choose another --out")]
    NotOurs {
        /// The folder.
        path: PathBuf,
        /// The marker file a gaitcam run folder holds.
        marker: &'static str,
        /// The first entry that no gaitcam run writes.
        foreign: String,
    },
    /// The output folder's path does not end in a folder name (`.`, `..`, `/`), or the name is too long
    /// for the temporary folders beside it.
    #[error("{path}: {reason}")]
    BadFolder {
        /// The folder.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// A file name of the run is not a plain relative name inside the folder (a bug upstream).
    #[error("internal error: output file name {name:?} is not a relative name inside the folder")]
    BadName {
        /// The name.
        name: String,
    },
}

impl WriteError {
    pub(super) fn io(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> WriteError + '_ {
        move |source| WriteError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
