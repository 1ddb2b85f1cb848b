//! Both legs' trajectories of one joint from a checked design: the data leg's fit, and the other leg's by
//! the design's opposite-leg rule (a circular shift of the samples before fitting, or a phase shift of
//! the fitted series).

use super::{HipTrajectories, JointTrajectories, LegTrajectory};
use crate::design::{Design, OppositeLeg};
use crate::math::gait::FitMethod;
use crate::math::gait::{
    circular_shift, fit_least_squares, fit_minimax, Fit, FitReport, FourierSeries, GaitError,
    GaitTable, HarmonicSelection, PeriodConvention, BEZIER_RESAMPLE_POINTS,
};

/// Stride fraction of the opposite leg's own heel strike: its series is the data leg's `rule` later in
/// its own cycle, so its cycle starts at t = -shift mod 1 (s / N of the `n` samples for a sample shift).
pub fn opposite_heel_strike_fraction(rule: OppositeLeg, n: usize) -> f64 {
    let shift = match rule {
        OppositeLeg::PhaseShift { phase_shift } => phase_shift,
        OppositeLeg::SampleShift { shift_samples } => shift_samples as f64 / n.max(1) as f64,
    };
    (-shift).rem_euclid(1.0)
}

/// Circularly shifts a 0 %..100 % table by `shift` samples *within its period* under `convention`:
/// the thesis convention shifts all N samples (the study's x'_n = x_{(n + s) mod N}); the exact one
/// shifts the N - 1 samples of the true period and repeats the new first sample at the end, so the
/// result is again a closed 0 %..100 % table.
pub fn shift_in_period(data: &[f64], convention: PeriodConvention, shift: isize) -> Vec<f64> {
    let mut shifted = circular_shift(convention.period(data), shift);
    if convention == PeriodConvention::Exact {
        if let Some(&first) = shifted.first() {
            shifted.push(first);
        }
    }
    shifted
}

/// Fits a 0 %..100 % table's samples by `method` in the period convention `period`.
pub fn fit_joint_samples(
    samples: &[f64],
    period: PeriodConvention,
    method: FitMethod,
    selection: &HarmonicSelection,
) -> Result<Fit, GaitError> {
    match method {
        FitMethod::LeastSquares => fit_least_squares(samples, period, selection),
        FitMethod::Minimax => {
            // Minimax needs a harmonic set: for automatic selection use the least-squares choice.
            let ks = match selection {
                HarmonicSelection::Explicit(ks) => ks.clone(),
                HarmonicSelection::MaxError(_) => fit_least_squares(samples, period, selection)?
                    .series
                    .harmonics(),
            };
            fit_minimax(samples, period, &ks)
        }
    }
}

/// Builds both legs' hip trajectories from a checked design.
pub fn hip_trajectories(design: &Design) -> Result<HipTrajectories, GaitError> {
    joint_trajectories(design, &design.gait.hip)
}

/// Builds both legs' knee trajectories from a checked design (`[gait.knee]`, the knee cam's source):
/// theta4 is the knee flexion angle in radians, flexion positive, the straight knee at zero.
pub fn knee_trajectories(design: &Design) -> Result<JointTrajectories, GaitError> {
    joint_trajectories(design, &design.gait.knee)
}

/// Builds both legs' trajectories of one joint (hip, knee or ankle fit of the design) by the design's
/// period convention and opposite-leg rule. The result's `sign` maps the series back to the data's sign
/// convention (flexion, or dorsiflexion, positive).
pub fn joint_trajectories(
    design: &Design,
    hip: &crate::design::JointFit,
) -> Result<HipTrajectories, GaitError> {
    // A designed trajectory: its key-point curve resampled as a closed table (the study's 100 points).
    let designed = hip
        .key_points
        .as_ref()
        .map(|c| GaitTable::from_bezier(c, BEZIER_RESAMPLE_POINTS, "key_points"));
    let (raw, period, source) = match &designed {
        Some(table) => (
            table.column("key_points")?,
            PeriodConvention::Exact,
            format!("Bezier key points resampled on {BEZIER_RESAMPLE_POINTS} points"),
        ),
        None => (
            design.gait.table.column(&hip.column)?,
            design.gait.period,
            hip.column.clone(),
        ),
    };
    let sign = if hip.negate { -1.0 } else { 1.0 };
    let data: Vec<f64> = raw.iter().map(|x| sign * x).collect();
    let given_fit = fit_joint_samples(&data, period, hip.method, &hip.selection)?;
    let negated = if hip.negate { "negated " } else { "" };
    let data_leg = design.gait.data_leg;
    let given = LegTrajectory {
        leg: data_leg,
        heel_strike_fraction: 0.0,
        samples_deg: period.period(&data).to_vec(),
        fit: given_fit,
        provenance: format!(
            "{} fit of {negated}{source} ({period} convention)",
            method_name(hip.method),
        ),
        sign: if hip.negate { -1.0 } else { 1.0 },
    };
    let heel_strike_fraction =
        opposite_heel_strike_fraction(design.gait.opposite_leg, given.samples_deg.len());
    let opposite = match design.gait.opposite_leg {
        OppositeLeg::SampleShift { shift_samples } => {
            let shifted = shift_in_period(&data, period, shift_samples as isize);
            let fit = fit_joint_samples(&shifted, period, hip.method, &hip.selection)?;
            LegTrajectory {
                leg: data_leg.other(),
                heel_strike_fraction,
                samples_deg: period.period(&shifted).to_vec(),
                fit,
                provenance: format!("{}; samples circularly shifted by {shift_samples} before fitting (the study's way)", given.provenance),
                sign: given.sign,
            }
        }
        OppositeLeg::PhaseShift { phase_shift } => {
            let series: FourierSeries = given.fit.series.phase_shifted(phase_shift);
            // The data shifted by the same fraction, where that is a whole number of samples.
            let n = given.samples_deg.len();
            let whole = phase_shift * n as f64;
            let samples_deg =
                if (whole - whole.round()).abs() < crate::core::tolerance::SAMPLE_FRACTION {
                    circular_shift(&given.samples_deg, whole.round() as isize)
                } else {
                    Vec::new()
                };
            let report = if samples_deg.is_empty() {
                given.fit.report
            } else {
                FitReport::evaluate(&series, &samples_deg)
            };
            LegTrajectory {
                leg: data_leg.other(),
                heel_strike_fraction,
                samples_deg,
                fit: Fit {
                    series,
                    report,
                    ..given.fit.clone()
                },
                provenance: format!(
                    "{}; series shifted by {phase_shift} of a stride",
                    given.provenance
                ),
                sign: given.sign,
            }
        }
    };
    Ok(HipTrajectories {
        data_leg,
        given,
        opposite,
    })
}

fn method_name(m: FitMethod) -> &'static str {
    match m {
        FitMethod::LeastSquares => "least-squares",
        FitMethod::Minimax => "minimax",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::legs::Leg;
    use crate::design::{load_design, DesignSource};

    fn design(overrides: &[&str]) -> Design {
        let src = DesignSource {
            name: "t.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/reference_exact.toml"
            ))
            .into(),
        };
        let o: Vec<_> = overrides.iter().map(|s| s.parse().unwrap()).collect();
        load_design(&src, &o).unwrap()
    }

    /// In the exact convention (N = 50) a 25-sample shift is exactly half a stride, so the study's way and
    /// the exact way must give the same left-leg series.
    #[test]
    fn exact_sample_shift_of_half_the_period_equals_the_half_stride_phase_shift() {
        let by_phase = hip_trajectories(&design(&[])).unwrap();
        let by_shift = hip_trajectories(&design(&[
            "gait.opposite-leg={method = \"sample-shift\", shift-samples = 25}",
        ]))
        .unwrap();
        let (a, b) = (&by_phase.opposite.fit.series, &by_shift.opposite.fit.series);
        assert!((a.mean - b.mean).abs() < 1e-12);
        for (x, y) in a.terms.iter().zip(&b.terms) {
            assert_eq!(x.k, y.k);
            assert!(
                (x.cos - y.cos).abs() < 1e-12 && (x.sin - y.sin).abs() < 1e-12,
                "{x:?} {y:?}"
            );
        }
        assert_eq!(by_phase.opposite.samples_deg, by_shift.opposite.samples_deg);
    }

    /// theta4 = sign * series in radians: with a negated fit the crank angle is still hip flexion.
    #[test]
    fn theta4_is_hip_flexion_whatever_the_sign_convention() {
        let plain = hip_trajectories(&design(&[])).unwrap();
        let negated = hip_trajectories(&design(&["gait.hip.negate=true"])).unwrap();
        for i in 0..20 {
            let t = i as f64 / 20.0;
            let (a, b) = (plain.given.theta4(t), negated.given.theta4(t));
            for j in 0..4 {
                assert!((a[j] - b[j]).abs() < 1e-12, "t = {t}, derivative {j}");
            }
        }
        // Winter's hip is flexed about 19 deg at heel strike.
        assert!((plain.given.hip_deg(0.0) - 19.3).abs() < 0.5);
    }

    /// Issue 11 item 12: the study calls the unshifted series its left hip, so the built-in designs name the
    /// data leg left; `data-leg = "right"` swaps the names, not the series.
    #[test]
    fn legs_are_named_from_the_data_and_the_design() {
        let study = hip_trajectories(&design(&[])).unwrap();
        assert_eq!(study.data_leg, Leg::Left);
        assert_eq!(study.leg(Leg::Left).leg, Leg::Left);
        assert_eq!(study.leg(Leg::Left).heel_strike_fraction, 0.0);
        assert_eq!(study.leg(Leg::Right).leg, Leg::Right);
        let swapped = hip_trajectories(&design(&["gait.data-leg=\"right\""])).unwrap();
        assert_eq!(swapped.data_order(), [Leg::Right, Leg::Left]);
        assert_eq!(
            swapped.leg(Leg::Right).fit.series.mean,
            study.leg(Leg::Left).fit.series.mean
        );
        assert_eq!(
            swapped.leg(Leg::Left).samples_deg,
            study.leg(Leg::Right).samples_deg
        );
    }

    /// Each leg's own heel strike: the other leg's series at t is the data's at t + shift, so its cycle
    /// starts at -shift mod 1: half a stride for the phase shift, 26/51 for the study's 25-of-51 samples.
    #[test]
    fn the_other_legs_heel_strike_is_where_its_series_is_the_datas_at_heel_strike() {
        let half = hip_trajectories(&design(&["gait.opposite-leg.phase-shift=0.3"])).unwrap();
        assert!((half.opposite.heel_strike_fraction - 0.7).abs() < 1e-12);
        let t = half.opposite.heel_strike_fraction;
        assert!((half.opposite.hip_deg(t) - half.given.hip_deg(0.0)).abs() < 1e-9);
        let thesis = DesignSource {
            name: "t.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/thesis_foot_release.toml"
            ))
            .into(),
        };
        let thesis = hip_trajectories(&load_design(&thesis, &[]).unwrap()).unwrap();
        assert!((thesis.opposite.heel_strike_fraction - 26.0 / 51.0).abs() < 1e-12);
    }

    #[test]
    fn a_data_leg_that_is_neither_is_refused_by_its_field_path() {
        let src = DesignSource {
            name: "t.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/reference_exact.toml"
            ))
            .into(),
        };
        let o = vec!["gait.data-leg=\"middle\"".parse().unwrap()];
        let e = load_design(&src, &o).unwrap_err().to_string();
        assert!(e.contains("gait.data-leg"), "{e}");
    }
}
