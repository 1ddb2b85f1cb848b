//! The design file: parse (TOML), validate (every problem at once, by field path), resolve (SI units).
//!
//! A design file describes one PGO drive: where its gait data come from and how they are fitted, the hip
//! cam's linkage, the limits its checks apply, the body it fits, the load case and the foot-release drive.
//! [`load_design`] turns the text into a checked [`Design`] in SI units or a [`DesignError`] listing every
//! problem with its field path and offending value. Later stages accept only the checked type.
//!
//! The field reference is `docs/design-file.md`.

mod builtin;
mod cam_fields;
mod drive_fields;
mod dynamics_fields;
mod inputs;
mod key_points;
mod overrides;
mod problems;
mod ranges;
mod reader;
mod strength_fields;
mod text;
mod tolerances;
mod types;
mod validate;

pub use builtin::{builtin_design_text, BUILTIN_NAME};
pub use drive_fields::{BUILTIN_MOTORS, BUILTIN_WORM_SETS};
pub use key_points::read_key_points;
pub use overrides::{apply_overrides, Override, OverrideError};
pub use problems::{DesignError, Problem};
pub use strength_fields::BUILTIN_CATALOG;
pub use text::design_text;
pub use tolerances::{ManufacturingTolerances, MAX_TOLERANCE_M, TOLERANCE_KEYS};
pub use types::*;

use std::path::{Path, PathBuf};

/// The schema version this gaitcam reads.
pub const SCHEMA_VERSION: i64 = 1;

/// Where a design's text came from; relative data paths resolve against `base_dir`.
#[derive(Debug, Clone)]
pub struct DesignSource {
    /// A name for messages: the path, or `built-in`.
    pub name: String,
    /// Folder against which relative paths in the file resolve.
    pub base_dir: PathBuf,
    /// The file's text.
    pub text: String,
}

impl DesignSource {
    /// Reads a design file from disk.
    pub fn from_path(path: &Path) -> Result<Self, DesignError> {
        let text = crate::io::input::read_text(path).map_err(|e| DesignError {
            source_name: path.display().to_string(),
            problems: vec![Problem {
                path: String::new(),
                message: format!("cannot read the design file: {e}"),
                line: None,
                column: None,
            }],
        })?;
        Ok(DesignSource {
            name: path.display().to_string(),
            base_dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
            text,
        })
    }

    /// The built-in reference design (`designs/thesis_foot_release.toml`, embedded).
    pub fn builtin() -> Self {
        DesignSource {
            name: BUILTIN_NAME.to_string(),
            base_dir: PathBuf::from("."),
            text: builtin_design_text().to_string(),
        }
    }
}

/// Parses, applies `--set` overrides, validates and resolves a design.
pub fn load_design(source: &DesignSource, overrides: &[Override]) -> Result<Design, DesignError> {
    let mut table: toml::Table = toml::from_str(&source.text).map_err(|e| {
        let (line, column) = e
            .span()
            .map(|s| problems::line_column(&source.text, s.start))
            .unzip();
        DesignError {
            source_name: source.name.clone(),
            problems: vec![Problem {
                path: String::new(),
                message: format!("malformed TOML: {}", e.message()),
                line,
                column,
            }],
        }
    })?;
    apply_overrides(&mut table, overrides).map_err(|problems| DesignError {
        source_name: source.name.clone(),
        problems,
    })?;
    validate::validate(&table, source).map_err(|mut e| {
        overrides::blame_overrides(&mut e.problems, overrides);
        e
    })
}
