//! `gaitcam fit`: a Fourier series fitted to one joint's gait data (a CSV or OpenSim table, or Winter's
//! embedded), or to a designed key-point trajectory resampled (`stages::trajectory::run_fit`).

use crate::core::units::{parse_si, Dimension, UnitError};
use crate::design::{read_key_points, DesignError};
use crate::io::input::{read_text, ReadError};
use crate::io::output::{write_atomic, WriteError};
use crate::io::plot::{render_svg, PlotError};
use crate::math::gait::{
    joint_column, BezierCurve, FitMethod, GaitError, GaitTable, HarmonicSelection,
    PeriodConvention, StrideSampling, BEZIER_RESAMPLE_POINTS,
};
use crate::stages::trajectory::{
    fit_chart, key_point_series, run_fit, FitOutcome, FitRequest, FitSummary,
};
use std::path::PathBuf;

/// What to fit, as given (lengths and angles with their units).
#[derive(Debug, Clone, Default)]
pub struct FitJobRequest {
    /// Gait data (CSV or OpenSim); default Winter's natural-cadence table.
    pub data: Option<PathBuf>,
    /// A designed trajectory: a TOML file of Bezier key points.
    pub key_points: Option<PathBuf>,
    /// Joint (hip, knee, ankle) or column name.
    pub joint: String,
    /// The period convention, when given (else the data's sampling's).
    pub period: Option<PeriodConvention>,
    /// Harmonics to keep, when given.
    pub harmonics: Option<Vec<u32>>,
    /// The max error of the automatic selection, an angle with its unit, when given.
    pub max_error: Option<String>,
    /// Minimax (Chebyshev) fit instead of least squares.
    pub minimax: bool,
    /// Circular shift of the samples before fitting.
    pub shift_samples: isize,
    /// Phase shift of the fitted series, stride fraction in [0, 1).
    pub phase_shift: f64,
    /// Negate the data before fitting.
    pub negate: bool,
    /// Draw data and fit to this SVG file.
    pub plot: Option<PathBuf>,
}

/// Why a fit could not be made (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum FitJobError {
    /// The key-point file could not be read.
    #[error("--key-points: {0}")]
    KeyPointsRead(#[source] ReadError),
    /// The key-point file is not a trajectory.
    #[error(transparent)]
    KeyPoints(#[from] DesignError),
    /// The gait data could not be read.
    #[error("--data: {0}")]
    Data(#[source] GaitError),
    /// `--joint` names no joint or column of the data.
    #[error("--joint: unknown joint \"{joint}\"{nearest} (the data has: {names})")]
    UnknownJoint {
        /// The name given.
        joint: String,
        /// ", did you mean ...?" or nothing.
        nearest: String,
        /// The names the data has, comma-separated.
        names: String,
    },
    /// `--period exact` on open data.
    #[error("--period exact drops the last row as a repeat of the first, but the data's cycle_percent shows {}: give --period open, or leave it out", StrideSampling::Open)]
    ExactOnOpenData,
    /// `--max-error` is not an angle.
    #[error("--max-error: {0}")]
    MaxError(#[source] UnitError),
    /// `--max-error` is not above zero.
    #[error("--max-error: must be > 0, got \"{0}\"")]
    MaxErrorNotPositive(String),
    /// No harmonics given for a column without a default set.
    #[error("--joint {0}: no default harmonic set; give --harmonics or --max-error")]
    NoHarmonics(String),
    /// `--phase-shift` outside [0, 1).
    #[error("--phase-shift: must be a stride fraction in [0, 1), got {0}")]
    PhaseShift(f64),
    /// The fit failed.
    #[error(transparent)]
    Gait(#[from] GaitError),
    /// The chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// The chart could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// A fit made.
#[derive(Debug)]
pub struct Fitted {
    /// The fit and its samples.
    pub outcome: FitOutcome,
    /// Its summary (`--format json` prints it).
    pub summary: FitSummary,
    /// Where the chart was drawn, if asked.
    pub plot: Option<PathBuf>,
}

/// The study's harmonic sets (brief section 2).
pub fn study_harmonics(joint: &str) -> Option<Vec<u32>> {
    match joint {
        "hip" | "hip_deg" => Some(vec![1, 2, 3, 5, 8, 10]),
        "knee" | "knee_deg" => Some(vec![1, 2, 3, 4, 5, 6, 8]),
        "ankle" | "ankle_deg" => Some(vec![1, 2, 3, 4, 5, 7, 9]),
        _ => None,
    }
}

/// `joint` must name a joint or a column of the data before anything else is said about it: a mistyped
/// `hipp` is an unknown joint, with the nearest name when one is near enough to be what was meant.
fn known_joint(table: &GaitTable, joint: &str) -> Result<(), FitJobError> {
    if table.joint(joint).is_ok() {
        return Ok(());
    }
    let mut names: Vec<&str> = ["hip", "knee", "ankle"]
        .into_iter()
        .filter(|j| table.joint(j).is_ok())
        .collect();
    names.extend(table.columns().iter().map(String::as_str));
    let nearest = names
        .iter()
        .map(|n| (strsim::damerau_levenshtein(joint, n), *n))
        .filter(|&(d, _)| d <= 2 && 2 * d < joint.chars().count())
        .min_by_key(|&(d, _)| d)
        .map(|(_, n)| format!(", did you mean \"{n}\"?"))
        .unwrap_or_default();
    Err(FitJobError::UnknownJoint {
        joint: joint.to_string(),
        nearest,
        names: names.join(", "),
    })
}

/// The period convention: as given, else the one the data's sampling calls for; exact (closed) on open
/// data would drop a real sample and is refused.
fn period_of(
    given: Option<PeriodConvention>,
    table: &GaitTable,
) -> Result<PeriodConvention, FitJobError> {
    let sampling = table.sampling().map_err(FitJobError::Data)?;
    Ok(match (given, sampling) {
        (Some(PeriodConvention::Thesis), _) => PeriodConvention::Thesis,
        (Some(PeriodConvention::Exact), Some(StrideSampling::Open)) => {
            return Err(FitJobError::ExactOnOpenData)
        }
        (Some(PeriodConvention::Exact), _) | (None, None) => PeriodConvention::Exact,
        (None, Some(s)) => s.convention(),
    })
}

/// The fit `request` asks for.
pub fn fit(request: &FitJobRequest) -> Result<Fitted, FitJobError> {
    let joint = &request.joint;
    let curve: Option<BezierCurve> = match &request.key_points {
        Some(p) => {
            let text = read_text(p).map_err(FitJobError::KeyPointsRead)?;
            Some(read_key_points(&p.display().to_string(), &text)?)
        }
        None => None,
    };
    let table = match (&request.data, &curve) {
        (_, Some(c)) => GaitTable::from_bezier(c, BEZIER_RESAMPLE_POINTS, joint_column(joint)),
        (Some(p), None) => GaitTable::from_path(p).map_err(FitJobError::Data)?,
        (None, None) => GaitTable::winter(),
    };
    known_joint(&table, joint)?;
    let selection = match (&request.harmonics, &request.max_error) {
        (Some(ks), _) => HarmonicSelection::Explicit(ks.clone()),
        (None, Some(e)) => {
            let rad = parse_si(e, Dimension::Angle).map_err(FitJobError::MaxError)?;
            if rad <= 0.0 {
                return Err(FitJobError::MaxErrorNotPositive(e.clone()));
            }
            HarmonicSelection::MaxError(rad.to_degrees())
        }
        (None, None) => HarmonicSelection::Explicit(
            study_harmonics(joint).ok_or_else(|| FitJobError::NoHarmonics(joint.clone()))?,
        ),
    };
    // The same range as the design file's gait.opposite-leg.phase-shift.
    if !(0.0..1.0).contains(&request.phase_shift) {
        return Err(FitJobError::PhaseShift(request.phase_shift));
    }
    let req = FitRequest {
        joint: joint.clone(),
        period: period_of(request.period, &table)?,
        selection,
        method: if request.minimax {
            FitMethod::Minimax
        } else {
            FitMethod::LeastSquares
        },
        negate: request.negate,
        shift_samples: request.shift_samples,
        phase_shift: request.phase_shift,
    };
    let outcome = run_fit(&table, &req)?;
    let summary = FitSummary::new(joint, &outcome.fit, &outcome.provenance);
    if let Some(path) = &request.plot {
        let title = match &curve {
            Some(c) => format!(
                "{joint} fit of Bezier key points ({} segments, resampled on {BEZIER_RESAMPLE_POINTS} points)",
                c.segments()
            ),
            None => format!("{joint} fit ({})", outcome.provenance),
        };
        let mut chart = fit_chart(
            &title,
            &format!("{joint} angle (deg)"),
            &[(joint, &outcome.fit, &outcome.samples_deg)],
        );
        if let Some(c) = &curve {
            let sign = if request.negate { -1.0 } else { 1.0 };
            chart.series.extend(key_point_series(c, sign));
        }
        write_atomic(path, render_svg(&chart)?.as_bytes(), true)?;
    }
    Ok(Fitted {
        outcome,
        summary,
        plot: request.plot.clone(),
    })
}
