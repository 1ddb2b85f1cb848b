//! Problems found while reading a design file: each names its field path and offending value.

use std::fmt;

/// One problem with a design file.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Problem {
    /// Dotted path of the field, e.g. `hip-cam.r3`; empty for the whole file.
    pub path: String,
    /// What is wrong, including the offending value.
    pub message: String,
    /// 1-based line and column, where known (syntax errors).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    /// 1-based column, where known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let (Some(l), Some(c)) = (self.line, self.column) {
            write!(f, "line {l}, column {c}: ")?;
        }
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// Every problem found in one design file, reported together.
#[derive(Debug, Clone, PartialEq, thiserror::Error, serde::Serialize)]
pub struct DesignError {
    /// Where the design came from (a path, or `built-in`).
    pub source_name: String,
    /// The problems, in the order they were found.
    pub problems: Vec<Problem>,
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.problems.len();
        write!(
            f,
            "{}: {} problem{} in the design",
            self.source_name,
            n,
            if n == 1 { "" } else { "s" }
        )?;
        for p in &self.problems {
            write!(f, "\n  - {p}")?;
        }
        Ok(())
    }
}

/// A growing list of problems, passed by `&mut` through validation.
#[derive(Debug, Default)]
pub struct Problems(pub Vec<Problem>);

impl Problems {
    /// Records a problem at `path`.
    pub fn push(&mut self, path: impl Into<String>, message: impl Into<String>) {
        let message: String = message.into();
        self.0.push(Problem {
            path: path.into(),
            // No 300-digit echo of a value (`{}` of 1e300): a handful of significant digits.
            message: crate::core::units::shorten_long_numbers(&message).into_owned(),
            line: None,
            column: None,
        });
    }

    /// True when nothing was found.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// 1-based line and column of a byte offset in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |s| s.chars().count()) + 1;
    (line, column)
}
