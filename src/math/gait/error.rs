//! Errors of the gait stage: bad gait data, bad harmonic sets, bad Bezier key points, and fits that cannot
//! be done (an unreachable error target, a failed linear program).
//!
//! Every message names the offending value so that the command line can print it as is.

use std::path::PathBuf;

/// A number for a message: as Rust writes it when moderate, else in 4 significant digits with an exponent
/// (never 300 digits).
fn short(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:.3e}")
    } else {
        format!("{v}")
    }
}

/// Everything that can go wrong while reading gait data or fitting a Fourier series to it.
#[derive(Debug, thiserror::Error)]
pub enum GaitError {
    /// A gait data file could not be read.
    #[error("cannot read gait data file {}: {source}", path.display())]
    Io {
        /// The file that was asked for.
        path: PathBuf,
        /// Why it could not be read (the operating system, not a regular file, too large).
        source: crate::io::input::ReadError,
    },

    /// The CSV reader itself failed (invalid UTF-8, broken quoting).
    #[error("gait data line {line}: {message}")]
    Csv {
        /// 1-based line in the text.
        line: u64,
        /// The CSV reader's message.
        message: String,
    },

    /// An OpenSim Storage (`.mot`, `.sto`) file that does not follow the format or lacks a joint column.
    #[error("OpenSim storage{}: {reason}", if *line > 0 { format!(" line {line}") } else { String::new() })]
    Storage {
        /// 1-based line, 0 when the problem is not on one line.
        line: usize,
        /// What is wrong.
        reason: String,
    },

    /// No header, or a header without data rows, or an empty sample array.
    #[error("empty gait data: {what}")]
    EmptyData {
        /// What was empty.
        what: String,
    },

    /// A data row with a different number of cells than the header.
    #[error("gait data line {line}: expected {expected} columns (as in the header), got {got}")]
    RaggedRow {
        /// 1-based line in the text.
        line: u64,
        /// Number of header columns.
        expected: usize,
        /// Number of cells on this line.
        got: usize,
    },

    /// A cell that is not a number.
    #[error("gait data line {line}, column {column}: {text:?} is not a number")]
    NonNumeric {
        /// 1-based line in the text.
        line: u64,
        /// Header name of the cell's column.
        column: String,
        /// The cell as written.
        text: String,
    },

    /// A cell that parses as NaN or infinity.
    #[error("gait data line {line}, column {column}: {value} is not a finite number")]
    NonFiniteCell {
        /// 1-based line in the text.
        line: u64,
        /// Header name of the cell's column.
        column: String,
        /// The value read.
        value: f64,
    },

    /// A finite cell outside its column's plausible range (`data::cell_limit`).
    #[error("gait data line {line}, column {column}: {} is outside the plausible range -{limit} .. {limit}{}", short(*value), if column.ends_with("_deg") { " deg of a joint angle" } else { "" })]
    CellOutOfRange {
        /// 1-based line in the text (0 when the value is not on one line, as a resampled one).
        line: u64,
        /// Header name of the cell's column.
        column: String,
        /// The value read.
        value: f64,
        /// The largest magnitude allowed.
        limit: f64,
    },

    /// A header with more columns than a gait table may have (`data::MAX_COLUMNS`).
    #[error("gait data header has {columns} columns; at most {limit} are read")]
    TooManyColumns {
        /// Columns in the header.
        columns: usize,
        /// The limit.
        limit: usize,
    },

    /// Two header columns with the same name.
    #[error("gait data header names column {name:?} twice")]
    DuplicateColumn {
        /// The repeated name.
        name: String,
    },

    /// A column that the table does not have.
    #[error("unknown gait data column {name:?}; available: {}", available.join(", "))]
    UnknownColumn {
        /// The name asked for.
        name: String,
        /// The header names of the table.
        available: Vec<String>,
    },

    /// A sample array that contains NaN or infinity.
    #[error("sample {index} is {value}, not a finite number")]
    NonFiniteSample {
        /// 0-based index in the sample array.
        index: usize,
        /// The offending value.
        value: f64,
    },

    /// A scalar argument that is NaN, infinite or out of its range.
    #[error("{name} must be {requirement}, got {value}")]
    InvalidParameter {
        /// Argument name.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The value given.
        value: f64,
    },

    /// The `cycle_percent` column does not describe one stride in equal steps.
    #[error("gait data column cycle_percent: {reason}")]
    CycleColumn {
        /// What is wrong with it.
        reason: String,
    },

    /// Fewer samples in one period than a fit needs.
    #[error("too few samples: {got} in one period ({convention} convention), need at least {min}")]
    TooFewSamples {
        /// Samples in one period after the convention was applied.
        got: usize,
        /// The minimum.
        min: usize,
        /// The period convention, as displayed (`thesis` or `exact`).
        convention: String,
    },

    /// Harmonic 0 in a harmonic list (the mean is always fitted).
    #[error("harmonic 0 is not allowed in a harmonic list (the mean is always fitted)")]
    HarmonicZero,

    /// A harmonic listed twice.
    #[error("harmonic {k} is listed twice")]
    DuplicateHarmonic {
        /// The repeated harmonic.
        k: u32,
    },

    /// A harmonic that N equispaced samples cannot resolve (k >= N/2).
    #[error("harmonic {k} is at or above N/2 = {} for {samples} samples", *samples as f64 / 2.0)]
    HarmonicTooHigh {
        /// The harmonic.
        k: u32,
        /// Samples in one period, N.
        samples: usize,
    },

    /// Automatic harmonic selection could not bring the max error down to the target.
    #[error(
        "max-error target {target} is not reachable: all {available} harmonics below N/2 = {} \
         for {samples} samples give a max error of {best}",
        *samples as f64 / 2.0
    )]
    MaxErrorUnreachable {
        /// The requested max error (data units).
        target: f64,
        /// The max error with every usable harmonic (data units).
        best: f64,
        /// Number of usable harmonics (those below N/2 with non-negligible amplitude).
        available: usize,
        /// Samples in one period, N.
        samples: usize,
    },

    /// Bezier control point count is not 3m + 1 (m >= 1).
    #[error("a cubic Bezier curve needs 3m+1 control points (4, 7, 10, ...), got {got}")]
    BezierPointCount {
        /// Number of control points given.
        got: usize,
    },

    /// A Bezier control point with a NaN or infinite coordinate.
    #[error("Bezier control point {index} is ({x}, {y}), not finite")]
    BezierNonFinite {
        /// 0-based control point index.
        index: usize,
        /// Its x (stride fraction).
        x: f64,
        /// Its y (angle).
        y: f64,
    },

    /// The curve does not start at x = 0 and end at x = 1.
    #[error("Bezier curve must run from x = 0 to x = 1, got x = {first} to x = {last}")]
    BezierEnds {
        /// x of the first control point.
        first: f64,
        /// x of the last control point.
        last: f64,
    },

    /// Segment end points whose x does not increase strictly.
    #[error(
        "Bezier segment end points must have strictly increasing x: point {index} has x = {x} \
         after x = {previous}"
    )]
    BezierNotIncreasing {
        /// 0-based control point index of the later end point.
        index: usize,
        /// Its x.
        x: f64,
        /// x of the previous end point.
        previous: f64,
    },

    /// A segment whose x(u) is not monotone, so y is not a function of x on it.
    #[error(
        "Bezier segment {segment} (control points {first}..={last}) is not monotone in x: \
         inner control x must not overshoot (x = {xs:?})",
        first = 3 * segment,
        last = 3 * segment + 3
    )]
    BezierNotMonotone {
        /// 0-based segment index.
        segment: usize,
        /// The segment's four control x values.
        xs: [f64; 4],
    },

    /// The minimax linear program could not be set up.
    #[error("minimax linear program could not be set up: {message}")]
    SolverSetup {
        /// Clarabel's message.
        message: String,
    },

    /// The minimax linear program did not end Solved or AlmostSolved.
    #[error(
        "minimax linear program failed with solver status {status} after {iterations} iterations"
    )]
    SolverFailed {
        /// Clarabel's status, as displayed.
        status: String,
        /// Interior-point iterations done.
        iterations: u32,
    },
}

/// Rejects an empty sample array or one that contains NaN or infinity.
pub(crate) fn check_samples(samples: &[f64]) -> Result<(), GaitError> {
    if samples.is_empty() {
        return Err(GaitError::EmptyData {
            what: "no samples".to_string(),
        });
    }
    match samples.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(GaitError::NonFiniteSample {
            index,
            value: samples[index],
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solver_and_sample_messages_name_the_value() {
        let failed = GaitError::SolverFailed {
            status: "MaxIterations".to_string(),
            iterations: 200,
        };
        assert_eq!(
            failed.to_string(),
            "minimax linear program failed with solver status MaxIterations after 200 iterations"
        );
        let setup = GaitError::SolverSetup {
            message: "bad dimensions".to_string(),
        };
        assert!(setup.to_string().contains("bad dimensions"));
        let e = check_samples(&[0.0, 1.0, f64::INFINITY]).unwrap_err();
        assert_eq!(e.to_string(), "sample 2 is inf, not a finite number");
        assert!(check_samples(&[])
            .unwrap_err()
            .to_string()
            .contains("empty"));
    }
}
