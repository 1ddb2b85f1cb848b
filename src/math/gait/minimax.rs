//! Minimax (Chebyshev) Fourier fits: the series with given harmonics whose largest absolute error over the
//! samples is smallest, as a linear program solved by Clarabel.
//!
//! With phi_n = [1, cos(2 pi k_1 t_n), sin(2 pi k_1 t_n), ...] and unknowns z = [mean, a_1, b_1, ...]:
//!
//! ```text
//! minimise  e   subject to   phi_n . z - e <= x_n,   -phi_n . z - e <= -x_n,   n = 0..N-1
//! ```
//!
//! i.e. Clarabel's `A [z; e] + s = b`, s >= 0 (`NonnegativeConeT`), P = 0, q = [0, ..., 0, 1]. Its optimum
//! e* is at most the least-squares fit's max error, because that fit is a feasible point.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

use super::error::{check_samples, GaitError};
use super::fit::{check_period, validate_harmonics, Fit, FitMethod, FitReport, PeriodConvention};
use super::series::{FourierSeries, Harmonic};
use crate::core::tolerance::MINIMAX_GAP;

/// The most samples a minimax fit takes: 100 000 need about 240 MB and 3 s (debug build).
pub const MINIMAX_MAX_SAMPLES: usize = 100_000;

/// Minimax fit of `samples` under `convention` with exactly the harmonics `harmonics` (each >= 1,
/// distinct, below N/2; output terms sorted by k).
///
/// The solver must end `Solved` or `AlmostSolved`; any other status is [`GaitError::SolverFailed`]. The
/// report is computed from the returned series, not taken from the solver's e.
pub fn fit_minimax(
    samples: &[f64],
    convention: PeriodConvention,
    harmonics: &[u32],
) -> Result<Fit, GaitError> {
    check_samples(samples)?;
    let period = convention.period(samples);
    check_period(period, convention)?;
    if period.len() > MINIMAX_MAX_SAMPLES {
        return Err(GaitError::InvalidParameter {
            name: "the number of samples of a minimax fit",
            requirement: "at most 100000 (its linear program takes about 2.4 KB a sample; a million passed 4 GB)",
            value: period.len() as f64,
        });
    }
    validate_harmonics(harmonics, period.len())?;
    let mut ks = harmonics.to_vec();
    ks.sort_unstable();

    let n = period.len();
    let unknowns = 2 * ks.len() + 2; // mean, (a_k, b_k) per harmonic, e
    let rows = 2 * n;
    // Columns of A: rows 0..n are +phi_n - e <= x_n, rows n..2n are -phi_n - e <= -x_n.
    let mut basis: Vec<Vec<f64>> = vec![vec![1.0; n]];
    for &k in &ks {
        let phase = |i: usize| std::f64::consts::TAU * f64::from(k) * i as f64 / n as f64;
        basis.push((0..n).map(|i| phase(i).cos()).collect());
        basis.push((0..n).map(|i| phase(i).sin()).collect());
    }
    let mut colptr = vec![0];
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    for column in &basis {
        for (sign, offset) in [(1.0, 0), (-1.0, n)] {
            for (i, &v) in column.iter().enumerate() {
                if v != 0.0 {
                    rowval.push(i + offset);
                    nzval.push(sign * v);
                }
            }
        }
        colptr.push(rowval.len());
    }
    rowval.extend(0..rows);
    nzval.extend(std::iter::repeat_n(-1.0, rows));
    colptr.push(rowval.len());
    let a = CscMatrix::new(rows, unknowns, colptr, rowval, nzval);
    let p = CscMatrix::zeros((unknowns, unknowns));
    let mut q = vec![0.0; unknowns];
    q[unknowns - 1] = 1.0;
    let b: Vec<f64> = period
        .iter()
        .copied()
        .chain(period.iter().map(|x| -x))
        .collect();

    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(MINIMAX_GAP)
        .tol_gap_rel(MINIMAX_GAP)
        .build()
        .map_err(|e| GaitError::SolverSetup {
            message: e.to_string(),
        })?;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &[NonnegativeConeT(rows)], settings)
        .map_err(|e| GaitError::SolverSetup {
            message: e.to_string(),
        })?;
    solver.solve();
    let solution = &solver.solution;
    if !matches!(
        solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    ) {
        return Err(GaitError::SolverFailed {
            status: solution.status.to_string(),
            iterations: solution.iterations,
        });
    }
    let z = &solution.x;
    let series = FourierSeries {
        mean: z[0],
        terms: ks
            .iter()
            .enumerate()
            .map(|(j, &k)| Harmonic {
                k,
                cos: z[1 + 2 * j],
                sin: z[2 + 2 * j],
            })
            .collect(),
    };
    let report = FitReport::evaluate(&series, period);
    Ok(Fit {
        series,
        convention,
        method: FitMethod::Minimax,
        samples: n,
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::gait::fit::tests::{winter_hip, HIP_HARMONICS};
    use crate::math::gait::fit::{fit_least_squares, HarmonicSelection};

    #[test]
    fn minimax_beats_least_squares_on_winter_hip_and_alternates() {
        let hip = winter_hip();
        for convention in [PeriodConvention::Thesis, PeriodConvention::Exact] {
            let lsq = fit_least_squares(
                &hip,
                convention,
                &HarmonicSelection::Explicit(HIP_HARMONICS.to_vec()),
            )
            .unwrap();
            let mm = fit_minimax(&hip, convention, &HIP_HARMONICS).unwrap();
            assert_eq!(mm.series.harmonics(), HIP_HARMONICS);
            assert!(
                mm.report.max_error <= lsq.report.max_error,
                "{convention}: minimax {} vs least squares {}",
                mm.report.max_error,
                lsq.report.max_error
            );
            if convention == PeriodConvention::Exact {
                // For N = 50 the optimum is not unique: the interior-point solution (centre of the optimal
                // face) has only 8 samples at the max error, fewer than the 14 unknowns, so no alternation.
                continue;
            }
            // Chebyshev alternation (N = 51): at least (number of unknowns) = 2 m + 2 samples at the max
            // error; the unique optimum is a vertex of the LP.
            let period = convention.period(&hip);
            let n = period.len() as f64;
            let at_max = period
                .iter()
                .enumerate()
                .filter(|(i, &x)| {
                    let e = (mm.series.value(*i as f64 / n) - x).abs();
                    e >= mm.report.max_error - 1e-6
                })
                .count();
            assert!(
                at_max >= 2 * HIP_HARMONICS.len() + 2,
                "{convention}: only {at_max} samples at the max error {}",
                mm.report.max_error
            );
        }
    }

    #[test]
    fn minimax_reproduces_an_exact_series() {
        let truth = FourierSeries {
            mean: -3.0,
            terms: vec![Harmonic {
                k: 2,
                cos: 1.0,
                sin: -4.0,
            }],
        };
        let samples: Vec<f64> = (0..40).map(|i| truth.value(i as f64 / 40.0)).collect();
        let fit = fit_minimax(&samples, PeriodConvention::Thesis, &[2]).unwrap();
        assert!(fit.report.max_error < 1e-6, "{}", fit.report.max_error);
        assert!((fit.series.terms[0].sin + 4.0).abs() < 1e-6);
    }

    #[test]
    fn minimax_rejects_bad_harmonics() {
        let hip = winter_hip();
        let e = fit_minimax(&hip, PeriodConvention::Exact, &[1, 25]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "harmonic 25 is at or above N/2 = 25 for 50 samples"
        );
    }

    /// A million rows passed 4 GB; refused before the linear program is built.
    #[test]
    fn minimax_refuses_more_samples_than_its_budget() {
        let samples = vec![1.0; MINIMAX_MAX_SAMPLES + 1];
        let e = fit_minimax(&samples, PeriodConvention::Thesis, &[1]).unwrap_err();
        assert!(e.to_string().contains("at most 100000"), "{e}");
    }
}
