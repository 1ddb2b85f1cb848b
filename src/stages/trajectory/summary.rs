//! Fit summaries: the JSON contract of `gaitcam fit` and the per-leg fit report of `gaitcam run`,
//! a CSV table of data against fit, and the chart of both.

use super::LegTrajectory;
use crate::io::plot::{Chart, Series};
use crate::math::gait::{Fit, FitMethod, PeriodConvention};
use serde::Serialize;

/// One harmonic term, degrees.
#[derive(Debug, Clone, Serialize)]
pub struct TermJson {
    /// Harmonic number k (cycles per stride).
    pub harmonic: u32,
    /// Coefficient of cos(2 pi k t), degrees.
    pub cos_deg: f64,
    /// Coefficient of sin(2 pi k t), degrees.
    pub sin_deg: f64,
    /// sqrt(cos^2 + sin^2), degrees.
    pub amplitude_deg: f64,
}

/// A fitted series, for JSON: theta(t) = mean + sum(cos_deg cos(2 pi k t) + sin_deg sin(2 pi k t)).
#[derive(Debug, Clone, Serialize)]
pub struct FitSummary {
    /// Joint or column name.
    pub joint: String,
    /// Period convention.
    pub period: PeriodConvention,
    /// Fit method.
    pub method: FitMethod,
    /// Samples in the fitted period, N.
    pub samples: usize,
    /// Constant term, degrees.
    pub mean_deg: f64,
    /// Harmonic terms, k ascending.
    pub terms: Vec<TermJson>,
    /// RMS error over the fitted samples, degrees.
    pub rms_error_deg: f64,
    /// Largest error over the fitted samples, degrees.
    pub max_error_deg: f64,
    /// Stride fraction of the largest error.
    pub max_error_at_fraction: f64,
    /// How the series was made.
    pub provenance: String,
}

impl FitSummary {
    /// Summarises a fit of the named joint.
    pub fn new(joint: &str, fit: &Fit, provenance: &str) -> Self {
        FitSummary {
            joint: joint.to_string(),
            period: fit.convention,
            method: fit.method,
            samples: fit.samples,
            mean_deg: fit.series.mean,
            terms: fit
                .series
                .terms
                .iter()
                .map(|h| TermJson {
                    harmonic: h.k,
                    cos_deg: h.cos,
                    sin_deg: h.sin,
                    amplitude_deg: h.amplitude(),
                })
                .collect(),
            rms_error_deg: fit.report.rms_error,
            max_error_deg: fit.report.max_error,
            max_error_at_fraction: fit.report.max_error_at,
            provenance: provenance.to_string(),
        }
    }

    /// The summary of one leg's hip fit.
    pub fn of_leg(leg: &LegTrajectory) -> Self {
        Self::new(
            &format!("hip ({} leg)", leg.leg.name()),
            &leg.fit,
            &leg.provenance,
        )
    }
}

/// CSV of data against fit at the fitted samples: `stride_fraction,data_deg,fit_deg,error_deg`.
pub fn fit_csv(fit: &Fit, samples_deg: &[f64]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(["stride_fraction", "data_deg", "fit_deg", "error_deg"]);
    let n = samples_deg.len() as f64;
    for (i, &x) in samples_deg.iter().enumerate() {
        let t = i as f64 / n;
        let y = fit.series.value(t);
        let _ = w.write_record([
            t.to_string(),
            x.to_string(),
            y.to_string(),
            (y - x).to_string(),
        ]);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// Chart of the data (points) and the fitted series (line, 400 points) against stride fraction in %.
pub fn fit_chart(title: &str, y_label: &str, fits: &[(&str, &Fit, &[f64])]) -> Chart {
    let mut series = Vec::new();
    for (name, fit, samples) in fits {
        let n = samples.len() as f64;
        let line: Vec<(f64, f64)> = (0..=400)
            .map(|i| i as f64 / 400.0)
            .map(|t| (100.0 * t, fit.series.value(t)))
            .collect();
        series.push(Series::line(
            format!(
                "{name} fit ({} harmonics, {})",
                fit.series.terms.len(),
                fit.convention
            ),
            line,
        ));
        if !samples.is_empty() {
            let pts = samples
                .iter()
                .enumerate()
                .map(|(i, &x)| (100.0 * i as f64 / n, x))
                .collect();
            series.push(Series::points(format!("{name} data"), pts));
        }
    }
    Chart {
        title: title.to_string(),
        x_label: "stride (%)".to_string(),
        y_label: y_label.to_string(),
        series,
        equal_aspect: false,
    }
}

/// The series of a key-point curve for a fit chart (x in % of the stride, y in degrees, times `sign`, the
/// fit's sign: -1 when the fit was of the negated curve): the control polygon (dashed), the points the
/// curve passes through (every third control point, points) and the Bezier curve itself (line, 400 points).
pub fn key_point_series(curve: &crate::math::gait::BezierCurve, sign: f64) -> Vec<Series> {
    let pct = |p: &[f64; 2]| (100.0 * p[0], sign * p[1]);
    let polygon: Vec<(f64, f64)> = curve.points().iter().map(pct).collect();
    let on_curve: Vec<(f64, f64)> = curve.points().iter().step_by(3).map(pct).collect();
    let line: Vec<(f64, f64)> = (0..=400)
        .map(|i| {
            let x = i as f64 / 400.0;
            // x = 1 is the end point itself (y_at takes x modulo 1, the start).
            let y = if i == 400 {
                curve.points()[curve.points().len() - 1][1]
            } else {
                curve.y_at(x)
            };
            (100.0 * x, sign * y)
        })
        .collect();
    vec![
        Series::dashed("control polygon", polygon),
        Series::points("key points (on the curve)", on_curve),
        Series::line(
            format!("Bezier curve ({} segments)", curve.segments()),
            line,
        ),
    ]
}

/// Chart of both legs' hip flexion angle theta4 (degrees, flexion positive) against stride, with the
/// data each was fitted to.
pub fn hip_chart(title: &str, traj: &super::HipTrajectories) -> Chart {
    let mut series = Vec::new();
    for leg in crate::core::legs::Leg::BOTH {
        let l = traj.leg(leg);
        let line = (0..=400)
            .map(|i| i as f64 / 400.0)
            .map(|t| (100.0 * t, l.hip_deg(t)))
            .collect();
        series.push(Series::line(
            format!(
                "{} leg, fit ({} harmonics)",
                leg.name(),
                l.fit.series.terms.len()
            ),
            line,
        ));
        let n = l.samples_deg.len() as f64;
        if n > 0.0 {
            let pts = l
                .samples_deg
                .iter()
                .enumerate()
                .map(|(i, &x)| (100.0 * i as f64 / n, l.sign * x))
                .collect();
            series.push(Series::points(format!("{} leg, data", leg.name()), pts));
        }
    }
    Chart {
        title: title.to_string(),
        x_label: format!("stride (%), {} convention", traj.given.fit.convention),
        y_label: "hip flexion angle (deg)".to_string(),
        series,
        equal_aspect: false,
    }
}
