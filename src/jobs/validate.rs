//! `gaitcam validate`: a design file checked (every problem by field path) and, when valid, resolved to
//! SI units.

use crate::design::{load_design, Design, DesignError, DesignSource, Override};
use serde::Serialize;
use std::path::Path;

/// A design file checked, as `--format json` prints it: `valid` with the resolved design, or not with
/// the error listing every problem.
#[derive(Debug, Serialize)]
pub struct Validation {
    /// The design resolved to SI units, when valid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<Design>,
    /// Every problem, when not valid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<DesignError>,
    /// The file is a valid design.
    pub valid: bool,
}

/// The design file at `path` with `overrides`, checked.
pub fn validate(path: &Path, overrides: &[Override]) -> Validation {
    let loaded = DesignSource::from_path(path).and_then(|s| load_design(&s, overrides));
    match loaded {
        Ok(design) => Validation {
            design: Some(design),
            error: None,
            valid: true,
        },
        Err(e) => Validation {
            design: None,
            error: Some(e),
            valid: false,
        },
    }
}
