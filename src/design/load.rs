//! Loading a design: [`DesignSource`] (the text and the folder its relative paths resolve against) and
//! [`load_design`]: parse the TOML, apply `--set` overrides, validate and resolve to a checked `Design`.

use std::path::{Path, PathBuf};

use super::builtin::{builtin_design_text, BUILTIN_NAME};
use super::overrides::{self, apply_overrides, Override};
use super::problems::{self, DesignError, Problem};
use super::types::Design;
use super::validate;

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
