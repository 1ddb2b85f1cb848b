//! Least-squares Fourier fits of gait samples, in the study's period convention or the exact one.
//!
//! N equispaced samples x_n at t_n = n/N over one period give, by the forward DFT (rustfft),
//!
//! ```text
//! c_k = (2/N) DFT_k(x),  DFT_k(x) = sum_{n=0}^{N-1} x_n e^{-2 pi i k n / N}
//! mean = Re(c_0)/2,  a_k = Re(c_k),  b_k = -Im(c_k)
//! ```
//!
//! On equispaced samples the functions 1, cos(2 pi k t), sin(2 pi k t) for 0 < k < N/2 are orthogonal, so
//! the least-squares fit with *any* subset of those harmonics has exactly these coefficients: dropping a
//! harmonic does not change the others. Harmonics at or above N/2 alias onto lower ones and are refused.
//!
//! Two period conventions (brief section 2): the study's ([`PeriodConvention::Thesis`]) takes all N samples
//! of a table that runs from 0 % to 100 % of a stride as one period, which stretches the period by one
//! sample because the last sample repeats the first; [`PeriodConvention::Exact`] (the default) drops that
//! last sample.

use std::fmt;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use serde::{Deserialize, Serialize};

use super::error::{check_samples, GaitError};
use super::series::{FourierSeries, Harmonic};
use crate::core::tolerance::NEGLIGIBLE_AMPLITUDE;

/// Fewest samples in one period that a fit accepts: three resolve harmonic 1 (1 < 3/2).
pub const MIN_PERIOD_SAMPLES: usize = 3;

/// Which samples of a 0 %..100 % table make up one period.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PeriodConvention {
    /// The study's: all N samples are one period, sample n at t = n/N (N = 51 for Winter).
    Thesis,
    /// The exact one: the last sample (a repeat of the first) is dropped, N - 1 samples at t = n/(N - 1).
    #[default]
    Exact,
}

impl fmt::Display for PeriodConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Thesis => "thesis",
            Self::Exact => "exact",
        })
    }
}

impl PeriodConvention {
    /// The samples that make up one period under this convention (a prefix of `samples`).
    pub fn period<'a>(&self, samples: &'a [f64]) -> &'a [f64] {
        match self {
            Self::Thesis => samples,
            Self::Exact => &samples[..samples.len().saturating_sub(1)],
        }
    }
}

/// Which harmonics a fit keeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HarmonicSelection {
    /// Exactly these harmonics (each >= 1, distinct, below N/2), in any order.
    Explicit(Vec<u32>),
    /// Automatic: the fewest harmonics, taken largest amplitude first, whose fit has a max error over the
    /// samples of at most this target (data units).
    MaxError(f64),
}

impl HarmonicSelection {
    /// Harmonics 1, 2, ..., `max_k`.
    pub fn up_to(max_k: u32) -> Self {
        Self::Explicit((1..=max_k).collect())
    }
}

/// How a series was fitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FitMethod {
    /// Least squares (the DFT coefficients).
    LeastSquares,
    /// Minimax (Chebyshev): smallest largest error over the samples.
    Minimax,
}

/// Errors of a fitted series at the samples it was fitted to, data units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// sqrt( (1/N) sum_n (theta(t_n) - x_n)^2 ).
    pub rms_error: f64,
    /// max_n |theta(t_n) - x_n|.
    pub max_error: f64,
    /// Stride fraction t_n = n/N where the max error occurs (the first such sample).
    pub max_error_at: f64,
}

impl FitReport {
    /// Evaluates `series` against one period of samples, sample n at t = n/N.
    pub fn evaluate(series: &FourierSeries, period: &[f64]) -> Self {
        let n = period.len() as f64;
        let mut report = Self {
            rms_error: 0.0,
            max_error: 0.0,
            max_error_at: 0.0,
        };
        let mut sum_sq = 0.0;
        for (i, &x) in period.iter().enumerate() {
            let t = i as f64 / n;
            let e = (series.value(t) - x).abs();
            sum_sq += e * e;
            if e > report.max_error {
                report.max_error = e;
                report.max_error_at = t;
            }
        }
        report.rms_error = (sum_sq / n).sqrt();
        report
    }
}

/// A fitted series with what it was fitted to and how well.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fit {
    /// The series, terms sorted by k ascending.
    pub series: FourierSeries,
    /// Period convention used.
    pub convention: PeriodConvention,
    /// Fit method used.
    pub method: FitMethod,
    /// Samples in the fitted period, N.
    pub samples: usize,
    /// Errors at the fitted samples.
    pub report: FitReport,
}

/// Least-squares fit of `samples` (one stride, 0 %..100 % for the Winter table) under `convention`.
///
/// The coefficients are the DFT ones of the module docs. With [`HarmonicSelection::MaxError`] harmonics
/// 1..N/2 are added in order of decreasing amplitude (ties: lower k first; amplitudes below
/// `tolerance::NEGLIGIBLE_AMPLITUDE` are never added) until the max error is at most the target; that is the
/// fewest harmonics *in that order* (a different, non-prefix subset could in principle do with fewer).
pub fn fit_least_squares(
    samples: &[f64],
    convention: PeriodConvention,
    selection: &HarmonicSelection,
) -> Result<Fit, GaitError> {
    check_samples(samples)?;
    fit_period(convention.period(samples), convention, selection)
}

/// Least-squares fit of samples that are already exactly one period (no sample dropped); `convention` is
/// only recorded in the result.
pub(crate) fn fit_period(
    period: &[f64],
    convention: PeriodConvention,
    selection: &HarmonicSelection,
) -> Result<Fit, GaitError> {
    check_period(period, convention)?;
    let (mean, all) = dft_coefficients(period);
    let terms = match selection {
        HarmonicSelection::Explicit(ks) => {
            validate_harmonics(ks, period.len())?;
            let mut ks = ks.clone();
            ks.sort_unstable();
            ks.iter().map(|&k| all[k as usize - 1]).collect()
        }
        HarmonicSelection::MaxError(target) => select_by_max_error(period, mean, &all, *target)?,
    };
    let series = FourierSeries { mean, terms };
    let report = FitReport::evaluate(&series, period);
    Ok(Fit {
        series,
        convention,
        method: FitMethod::LeastSquares,
        samples: period.len(),
        report,
    })
}

/// Rejects periods shorter than [`MIN_PERIOD_SAMPLES`].
pub(crate) fn check_period(period: &[f64], convention: PeriodConvention) -> Result<(), GaitError> {
    if period.len() < MIN_PERIOD_SAMPLES {
        return Err(GaitError::TooFewSamples {
            got: period.len(),
            min: MIN_PERIOD_SAMPLES,
            convention: convention.to_string(),
        });
    }
    Ok(())
}

/// Checks a harmonic list against N samples: every k >= 1, distinct, and 2k < N.
pub(crate) fn validate_harmonics(ks: &[u32], samples: usize) -> Result<(), GaitError> {
    for (i, &k) in ks.iter().enumerate() {
        if k == 0 {
            return Err(GaitError::HarmonicZero);
        }
        if 2 * k as usize >= samples {
            return Err(GaitError::HarmonicTooHigh { k, samples });
        }
        if ks[..i].contains(&k) {
            return Err(GaitError::DuplicateHarmonic { k });
        }
    }
    Ok(())
}

/// Mean and harmonics k = 1..=(N-1)/2 (all below N/2) of one period, by rustfft (see the module docs).
fn dft_coefficients(period: &[f64]) -> (f64, Vec<Harmonic>) {
    let n = period.len();
    let mut buffer: Vec<Complex<f64>> = period.iter().map(|&x| Complex::new(x, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let scale = 2.0 / n as f64;
    let mean = buffer[0].re * scale / 2.0;
    let terms = (1..=(n - 1) / 2)
        .map(|k| Harmonic {
            k: k as u32,
            cos: buffer[k].re * scale,
            sin: -buffer[k].im * scale,
        })
        .collect();
    (mean, terms)
}

/// Greedy selection for [`HarmonicSelection::MaxError`]: adds harmonics largest amplitude first, updating
/// the residual at the samples, until its largest magnitude is at most `target`.
fn select_by_max_error(
    period: &[f64],
    mean: f64,
    all: &[Harmonic],
    target: f64,
) -> Result<Vec<Harmonic>, GaitError> {
    if !(target.is_finite() && target >= 0.0) {
        return Err(GaitError::InvalidParameter {
            name: "max-error target",
            requirement: "finite and >= 0",
            value: target,
        });
    }
    let n = period.len() as f64;
    let mut order: Vec<&Harmonic> = all
        .iter()
        .filter(|h| h.amplitude() >= NEGLIGIBLE_AMPLITUDE)
        .collect();
    order.sort_by(|p, q| q.amplitude().total_cmp(&p.amplitude()).then(p.k.cmp(&q.k)));
    let mut residual: Vec<f64> = period.iter().map(|&x| mean - x).collect();
    let max_abs = |r: &[f64]| r.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    let mut chosen = Vec::new();
    let mut worst = max_abs(&residual);
    for h in &order {
        if worst <= target {
            break;
        }
        let single = FourierSeries {
            mean: 0.0,
            terms: vec![**h],
        };
        for (i, r) in residual.iter_mut().enumerate() {
            *r += single.value(i as f64 / n);
        }
        chosen.push(**h);
        worst = max_abs(&residual);
    }
    if worst > target {
        return Err(GaitError::MaxErrorUnreachable {
            target,
            best: worst,
            available: order.len(),
            samples: period.len(),
        });
    }
    chosen.sort_by_key(|h| h.k);
    Ok(chosen)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::math::gait::data::GaitTable;
    use std::f64::consts::TAU;

    /// The study's hip harmonics (brief section 2).
    pub(crate) const HIP_HARMONICS: [u32; 6] = [1, 2, 3, 5, 8, 10];

    /// Independent reference: the DFT by plain cos/sin sums,
    /// mean = (1/N) sum x_n, a_k = (2/N) sum x_n cos(2 pi k n/N), b_k = (2/N) sum x_n sin(2 pi k n/N).
    pub(crate) fn direct_dft(x: &[f64], k: u32) -> (f64, f64) {
        let n = x.len() as f64;
        let (mut a, mut b) = (0.0, 0.0);
        for (i, &v) in x.iter().enumerate() {
            let phase = TAU * f64::from(k) * i as f64 / n;
            a += v * phase.cos();
            b += v * phase.sin();
        }
        (2.0 * a / n, 2.0 * b / n)
    }

    pub(crate) fn winter_hip() -> Vec<f64> {
        GaitTable::winter().joint("hip").unwrap().to_vec()
    }

    fn explicit(ks: &[u32]) -> HarmonicSelection {
        HarmonicSelection::Explicit(ks.to_vec())
    }

    #[test]
    fn thesis_fit_equals_direct_dft_on_winter_hip() {
        let hip = winter_hip();
        let fit =
            fit_least_squares(&hip, PeriodConvention::Thesis, &explicit(&HIP_HARMONICS)).unwrap();
        assert_eq!(fit.samples, 51);
        let mean: f64 = hip.iter().sum::<f64>() / 51.0;
        assert!((fit.series.mean - mean).abs() < 1e-12);
        assert_eq!(fit.series.harmonics(), HIP_HARMONICS);
        for h in &fit.series.terms {
            let (a, b) = direct_dft(&hip, h.k);
            assert!((h.cos - a).abs() < 1e-12, "k = {}: {} vs {a}", h.k, h.cos);
            assert!((h.sin - b).abs() < 1e-12, "k = {}: {} vs {b}", h.k, h.sin);
        }
    }

    /// Reference values computed outside gaitcam (plain Python direct-sum DFT over the 51 tabulated hip
    /// values, negated), thesis convention: mean and harmonics 1 and 2 of -hip, degrees.
    #[test]
    fn winter_negated_hip_thesis_reference_values() {
        let hip: Vec<f64> = winter_hip().iter().map(|v| -v).collect();
        let fit =
            fit_least_squares(&hip, PeriodConvention::Thesis, &explicit(&HIP_HARMONICS)).unwrap();
        let s = &fit.series;
        let pinned = [
            (s.mean, REF_NEG_MEAN),
            (s.terms[0].cos, REF_NEG_A1),
            (s.terms[0].sin, REF_NEG_B1),
            (s.terms[1].cos, REF_NEG_A2),
            (s.terms[1].sin, REF_NEG_B2),
        ];
        for (got, want) in pinned {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        assert_eq!(
            fit.series.negated(),
            fit_least_squares(
                &winter_hip(),
                PeriodConvention::Thesis,
                &explicit(&HIP_HARMONICS)
            )
            .unwrap()
            .series
        );
    }

    const REF_NEG_MEAN: f64 = -7.228823529411763;
    const REF_NEG_A1: f64 = -15.048519802576855;
    const REF_NEG_B1: f64 = 5.296483339301193;
    const REF_NEG_A2: f64 = 3.197478046875047;
    const REF_NEG_B2: f64 = 0.6820407212896856;

    #[test]
    fn exact_fit_recovers_synthetic_coefficients() {
        let truth = FourierSeries {
            mean: 7.5,
            terms: vec![
                Harmonic {
                    k: 1,
                    cos: -20.0,
                    sin: 3.25,
                },
                Harmonic {
                    k: 4,
                    cos: 1.5,
                    sin: -0.75,
                },
                Harmonic {
                    k: 9,
                    cos: 0.125,
                    sin: 0.5,
                },
            ],
        };
        // 50 samples over one period plus the repeated 100 % sample, as in a gait table.
        let samples: Vec<f64> = (0..=50).map(|i| truth.value(i as f64 / 50.0)).collect();
        let fit =
            fit_least_squares(&samples, PeriodConvention::Exact, &explicit(&[9, 1, 4])).unwrap();
        assert_eq!(fit.samples, 50);
        assert!((fit.series.mean - truth.mean).abs() < 1e-12);
        for (got, want) in fit.series.terms.iter().zip(&truth.terms) {
            assert_eq!(got.k, want.k);
            assert!((got.cos - want.cos).abs() < 1e-12, "{got:?} vs {want:?}");
            assert!((got.sin - want.sin).abs() < 1e-12, "{got:?} vs {want:?}");
        }
        assert!(fit.report.max_error < 1e-12);
    }

    #[test]
    fn parseval_with_all_harmonics_on_odd_n() {
        let hip = winter_hip();
        let fit = fit_least_squares(
            &hip,
            PeriodConvention::Thesis,
            &HarmonicSelection::up_to(25),
        )
        .unwrap();
        let power: f64 = hip.iter().map(|x| x * x).sum::<f64>() / 51.0;
        let series_power = fit.series.mean.powi(2)
            + 0.5
                * fit
                    .series
                    .terms
                    .iter()
                    .map(|h| h.cos * h.cos + h.sin * h.sin)
                    .sum::<f64>();
        assert!(
            (power - series_power).abs() < 1e-9 * power,
            "{power} vs {series_power}"
        );
        // All harmonics below N/2 for odd N interpolate the samples.
        assert!(fit.report.max_error < 1e-10);
    }

    #[test]
    fn automatic_selection_reaches_target_and_is_minimal() {
        let hip = winter_hip();
        let target = 0.3;
        let fit = fit_least_squares(
            &hip,
            PeriodConvention::Exact,
            &HarmonicSelection::MaxError(target),
        )
        .unwrap();
        assert!(fit.report.max_error <= target);
        let chosen = fit.series.harmonics();
        assert!(chosen.windows(2).all(|w| w[0] < w[1]));
        // The least important chosen harmonic (smallest amplitude) was the last one added; without it the
        // target is missed.
        let weakest = *chosen
            .iter()
            .min_by(|p, q| {
                fit.series
                    .amplitude(**p)
                    .total_cmp(&fit.series.amplitude(**q))
            })
            .unwrap();
        let fewer: Vec<u32> = chosen.iter().copied().filter(|&k| k != weakest).collect();
        let smaller = fit_least_squares(
            &hip,
            PeriodConvention::Exact,
            &HarmonicSelection::Explicit(fewer),
        )
        .unwrap();
        assert!(
            smaller.report.max_error > target,
            "{}",
            smaller.report.max_error
        );
        // Every harmonic not chosen is weaker than every chosen one.
        let all = fit_least_squares(&hip, PeriodConvention::Exact, &HarmonicSelection::up_to(24))
            .unwrap();
        for h in all.series.terms.iter().filter(|h| !chosen.contains(&h.k)) {
            assert!(h.amplitude() <= fit.series.amplitude(weakest));
        }
    }

    #[test]
    fn error_messages_name_the_offending_value() {
        let hip = winter_hip();
        let m = |sel: HarmonicSelection, conv| {
            fit_least_squares(&hip, conv, &sel).unwrap_err().to_string()
        };
        assert_eq!(
            m(explicit(&[1, 26]), PeriodConvention::Exact),
            "harmonic 26 is at or above N/2 = 25 for 50 samples"
        );
        assert!(m(explicit(&[26]), PeriodConvention::Thesis).contains("N/2 = 25.5 for 51 samples"));
        assert!(m(explicit(&[0, 1]), PeriodConvention::Exact).contains("harmonic 0"));
        assert!(
            m(explicit(&[3, 1, 3]), PeriodConvention::Exact).contains("harmonic 3 is listed twice")
        );
        // Even N: the Nyquist component is out of reach, so a zero target is unreachable.
        let unreachable = m(HarmonicSelection::MaxError(0.0), PeriodConvention::Exact);
        assert!(
            unreachable.contains("max-error target 0 is not reachable"),
            "{unreachable}"
        );
        assert!(unreachable.contains("for 50 samples"), "{unreachable}");
        assert!(m(HarmonicSelection::MaxError(-1.0), PeriodConvention::Exact).contains("got -1"));
        let few = fit_least_squares(&[1.0, 2.0, 1.0], PeriodConvention::Exact, &explicit(&[]))
            .unwrap_err();
        assert!(
            few.to_string()
                .contains("too few samples: 2 in one period (exact convention)"),
            "{few}"
        );
        let nan = fit_least_squares(
            &[1.0, f64::NAN, 2.0, 1.0],
            PeriodConvention::Thesis,
            &explicit(&[1]),
        );
        assert!(nan.unwrap_err().to_string().contains("sample 1 is NaN"));
        let empty = fit_least_squares(&[], PeriodConvention::Thesis, &explicit(&[1]));
        assert!(empty.unwrap_err().to_string().contains("empty"));
    }

    #[test]
    fn convention_display_and_serde() {
        assert_eq!(PeriodConvention::Thesis.to_string(), "thesis");
        assert_eq!(PeriodConvention::default().to_string(), "exact");
        assert_eq!(
            serde_json::to_string(&PeriodConvention::Exact).unwrap(),
            "\"exact\""
        );
        let c: PeriodConvention = serde_json::from_str("\"thesis\"").unwrap();
        assert_eq!(c, PeriodConvention::Thesis);
    }
}
