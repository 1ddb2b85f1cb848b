//! A stand-alone fit of one data column (the `gaitcam fit` command), in the study's order of
//! operations: negate the samples, circularly shift them, fit, then phase-shift the fitted series.

use crate::math::gait::{
    circular_shift, Fit, FitMethod, FitReport, GaitError, GaitTable, HarmonicSelection,
    PeriodConvention,
};
use crate::math::gait::{fit_least_squares, fit_minimax};

/// What to fit and how.
#[derive(Debug, Clone)]
pub struct FitRequest {
    /// Joint name (hip, knee, ankle) or column name.
    pub joint: String,
    /// Period convention.
    pub period: PeriodConvention,
    /// Harmonics, or a max error for automatic selection (degrees).
    pub selection: HarmonicSelection,
    /// Least squares or minimax.
    pub method: FitMethod,
    /// Negate the samples first.
    pub negate: bool,
    /// Circular shift of the samples before fitting: x'_n = x_{(n + s) mod N}.
    pub shift_samples: isize,
    /// Phase shift of the fitted series, stride fraction: s'(t) = s(t + dt).
    pub phase_shift: f64,
}

/// The fit and the samples (after negation and shifts) it is compared with.
#[derive(Debug, Clone)]
pub struct FitOutcome {
    /// Column name used.
    pub column: String,
    /// The fit (after the phase shift).
    pub fit: Fit,
    /// One period of samples, degrees, aligned with the fit; empty when the phase shift is not a whole
    /// number of samples (then the errors are those of the unshifted fit, which a phase shift keeps).
    pub samples_deg: Vec<f64>,
    /// What was done, in words.
    pub provenance: String,
}

/// Runs a fit request on a table.
pub fn run_fit(table: &GaitTable, req: &FitRequest) -> Result<FitOutcome, GaitError> {
    let column = table.joint_column(&req.joint).to_string();
    let sign = if req.negate { -1.0 } else { 1.0 };
    let data: Vec<f64> = table.column(&column)?.iter().map(|x| sign * x).collect();
    let shifted = if req.shift_samples != 0 {
        super::shift_in_period(&data, req.period, req.shift_samples)
    } else {
        data
    };
    let mut fit = match req.method {
        FitMethod::LeastSquares => fit_least_squares(&shifted, req.period, &req.selection)?,
        FitMethod::Minimax => {
            let ks = match &req.selection {
                HarmonicSelection::Explicit(ks) => ks.clone(),
                sel => fit_least_squares(&shifted, req.period, sel)?
                    .series
                    .harmonics(),
            };
            fit_minimax(&shifted, req.period, &ks)?
        }
    };
    let mut samples_deg = req.period.period(&shifted).to_vec();
    if req.phase_shift != 0.0 {
        fit.series = fit.series.phase_shifted(req.phase_shift);
        let whole = req.phase_shift * samples_deg.len() as f64;
        if (whole - whole.round()).abs() < crate::core::tolerance::SAMPLE_FRACTION {
            samples_deg = circular_shift(&samples_deg, whole.round() as isize);
            fit.report = FitReport::evaluate(&fit.series, &samples_deg);
        } else {
            samples_deg.clear();
        }
    }
    let mut steps = Vec::new();
    if req.negate {
        steps.push("negated".to_string());
    }
    if req.shift_samples != 0 {
        steps.push(format!(
            "samples circularly shifted by {}",
            req.shift_samples
        ));
    }
    if req.phase_shift != 0.0 {
        steps.push(format!(
            "series phase-shifted by {} stride",
            req.phase_shift
        ));
    }
    let provenance = if steps.is_empty() {
        format!("{column} as given")
    } else {
        format!("{column}, {}", steps.join(", "))
    };
    Ok(FitOutcome {
        column,
        fit,
        samples_deg,
        provenance,
    })
}
