//! Writing result files safely.
//!
//! One file ([`write_atomic`]): a temporary file created exclusively in the target's folder, then renamed
//! over the target, so that a reader never sees a half-written file; a target that is not a regular file
//! (a symbolic link, a device, a FIFO, a folder) is refused, never replaced.
//!
//! One run's folder ([`replace_folder`]): every file written into a fresh temporary folder beside the
//! target, then swapped in whole under a lock, so that the folder always holds one complete run; a
//! folder is replaced only while it holds exactly what its manifest ([`MARKER_FILE`]) says gaitcam
//! wrote, so that no file of the user's is ever deleted.
//!
//! Every JSON document and CSV table ([`finite`]): refused when a number in it is NaN or infinite.

mod error;
mod file;
pub mod finite;
mod folder;
mod manifest;

pub use error::{Foreign, WriteError};
pub use file::{check_target, write_atomic};
pub use finite::{check_csv, check_json, json_document, JsonError, NonFinite};
pub use folder::{
    check_folder_target, check_replaceable, refuse_inputs_inside, replace_folder, OutputFile,
    DRAWINGS_FOLDER_SUFFIX, FOLDER_NAME_EXTRA_BYTES, MARKER_FILE,
};
pub use manifest::{LineProblem, ManifestError};

#[cfg(test)]
mod folder_tests;
