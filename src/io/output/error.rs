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
    /// The output folder holds something that gaitcam did not write, or changed since: the folder is
    /// never replaced, and nothing in it is deleted.
    #[error("refusing to replace {}: {} {why}; nothing was deleted: move it out, or choose another output folder", path.display(), path.join(entry).display())]
    NotOurs {
        /// The folder.
        path: PathBuf,
        /// The first such entry, relative to the folder (`/` separates a subfolder).
        entry: String,
        /// What shows that it is not gaitcam's.
        why: Foreign,
    },
    /// An input of the run (the design file, or a file it reads) lies inside the output folder that the
    /// run would replace.
    #[error("refusing to write {}: it holds {}, an input of this run, which replacing the folder would delete; move the input out, or choose another output folder", folder.display(), input.display())]
    InputInside {
        /// The output folder.
        folder: PathBuf,
        /// The input file.
        input: PathBuf,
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

/// Why an entry of an output folder shows that the folder is not gaitcam's to replace.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Foreign {
    /// The folder has no marker: only an empty folder without one is replaced.
    #[error(
        "is not gaitcam's: the folder has no {} marker, so it is not a gaitcam run folder",
        super::MARKER_FILE
    )]
    NoMarker,
    /// The marker is not a manifest this gaitcam can check.
    #[error("is not a manifest this gaitcam can check ({0})")]
    BadManifest(super::ManifestError),
    /// A file that the folder's manifest does not list.
    #[error("was not written by gaitcam (the folder's manifest does not list it)")]
    Unlisted,
    /// A file of the manifest whose size or SHA-256 differs from what gaitcam wrote.
    #[error("has changed since gaitcam wrote it")]
    Changed,
    /// A folder that holds no file of the manifest.
    #[error("is a folder that gaitcam did not write")]
    Folder,
    /// A symbolic link, a FIFO, a device or a socket.
    #[error("is {0}, which gaitcam never writes")]
    NotRegular(&'static str),
}

impl WriteError {
    pub(super) fn io(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> WriteError + '_ {
        move |source| WriteError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
