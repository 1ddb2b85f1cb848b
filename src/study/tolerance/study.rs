//! The tolerance study of a design: the nominal machine, the Monte Carlo, the corners and the
//! sensitivities, summarised (docs/tolerance.md). The hip error is theta4 of the as-built machine less
//! theta4 of the nominal one (the same cam, the same code, no deviation), so zero tolerances give zero
//! error exactly.

use rayon::prelude::*;
use serde::Serialize;

use super::as_built::{AsBuilt, AsBuiltStop, Feature, LegCam, Pose, FEATURES};
use super::corners::{corner_curves, heel_strike_extremes, Corner};
use super::monte_carlo::{curve_error, heel_strike_error, Draws};
use super::sensitivity::{
    linear_worst_case_rad, loop_sensitivities, rank_sensitivities, Sensitivity,
};
use super::statistics::{quantile_sorted, Histogram, Quantiles};
use crate::core::legs::Leg;
use crate::design::{Design, TOLERANCE_KEYS};
use crate::math::kinematics::{design_crank_branch, wrap_angle_rad};
use crate::stages::cam::{stride_fractions, CamLeg, CamSettings};
use crate::stages::trajectory::HipTrajectories;
use crate::study::forward::cam_leg_profile;
use crate::study::step_length::kinematic_step_length_m;
use crate::study::StudyError;

/// The most Monte Carlo samples (`--samples`): the band keeps every sample's error at every stride
/// fraction, 8 bytes x samples x stride fractions (100 000 x 360: 290 MB).
pub const MAX_TOLERANCE_SAMPLES: usize = 100_000;

/// Bins of the histogram of the peak hip error.
pub const HISTOGRAM_BINS: usize = 40;

/// What the study samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceSettings {
    /// Monte Carlo samples, 1 to `MAX_TOLERANCE_SAMPLES`. The CLI's default is 10 000.
    pub samples: usize,
    /// Seed of the generators (reported).
    pub seed: u64,
    /// The leg whose hip curve, pressure angle and backlash are studied (both legs give the step length).
    pub leg: Leg,
}

impl ToleranceSettings {
    /// Samples within 1 ..= `MAX_TOLERANCE_SAMPLES`.
    pub fn validate(&self) -> Result<(), StudyError> {
        if !(1..=MAX_TOLERANCE_SAMPLES).contains(&self.samples) {
            return Err(StudyError::ToleranceSamples(self.samples));
        }
        Ok(())
    }
}

/// One tolerance as the study used it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceRow {
    /// Its `[tolerances]` key.
    pub key: String,
    /// Half-width of the band (the largest value for the guide clearance), in metres.
    pub tolerance_m: f64,
    /// The assumed default (not written in the design).
    pub assumed: bool,
}

/// The nominal machine's figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NominalFigures {
    /// Smallest hip angle over the stride, in degrees.
    pub hip_min_deg: f64,
    /// Largest hip angle, in degrees.
    pub hip_max_deg: f64,
    /// Largest |pressure angle|, in degrees.
    pub pressure_angle_peak_deg: f64,
    /// Kinematic step length, in metres.
    pub step_length_m: f64,
    /// Largest |nominal forward solve - design trajectory| (cam interpolation and round-off), in degrees.
    pub deviation_from_design_deg: f64,
}

/// One stride fraction of the hip-curve band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandPoint {
    /// Stride fraction.
    pub stride_fraction: f64,
    /// The nominal machine's hip angle, in degrees.
    pub hip_nominal_deg: f64,
    /// Smallest sample, in degrees.
    pub hip_min_deg: f64,
    /// 5 % quantile of the samples, in degrees.
    pub hip_p5_deg: f64,
    /// 95 % quantile, in degrees.
    pub hip_p95_deg: f64,
    /// Largest sample, in degrees.
    pub hip_max_deg: f64,
    /// Smallest over the worst-case corners, in degrees.
    pub hip_corner_min_deg: f64,
    /// Largest over the corners, in degrees.
    pub hip_corner_max_deg: f64,
}

/// The worst-case corners' figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorstCase {
    /// Corners run per leg (2^k, k the toleranced features).
    pub corners: usize,
    /// Corners whose machine does not run (both legs).
    pub failed_corners: usize,
    /// Largest peak |hip error| over the corners, in degrees.
    pub hip_error_peak_deg: f64,
    /// The corner of that peak.
    pub worst_corner: Corner,
    /// The first-order worst case, max over the stride of sum |d hip / d x_i| T_i, in degrees.
    pub linear_hip_error_peak_deg: f64,
    /// Largest peak |pressure angle|, in degrees.
    pub pressure_angle_peak_deg: f64,
    /// Shortest step length (leading leg's corner of least hip angle, trailing leg's of most), in m.
    pub step_length_min_m: f64,
    /// Longest step length, in metres.
    pub step_length_max_m: f64,
    /// Backlash at the largest guide clearance, in degrees.
    pub backlash_deg: f64,
}

/// One Monte Carlo sample: its draws and figures (the CSV's rows).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleRow {
    /// Sample index (its generator's key with the seed).
    pub index: usize,
    /// The draws.
    pub draws: Draws,
    /// The figures, or why the machine does not run.
    pub figures: Result<SampleFigures, AsBuiltStop>,
}

/// A sample's figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SampleFigures {
    /// Largest |hip error| over the stride, in radians.
    pub hip_error_peak_rad: f64,
    /// Its stride fraction.
    pub hip_error_peak_at: f64,
    /// Largest |pressure angle|, in radians.
    pub pressure_angle_peak_rad: f64,
    /// Kinematic step length, in metres.
    pub step_length_m: f64,
    /// Hip-angle play from the guide clearance, in radians.
    pub backlash_rad: f64,
}

/// The tolerance study (the JSON contract of `gaitcam study tolerance`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceStudy {
    /// Design name.
    pub design: String,
    /// The leg studied.
    pub leg: Leg,
    /// The data leg (the leading leg of the step length).
    pub data_leg: Leg,
    /// Samples drawn.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// How deviations are drawn.
    pub distribution: String,
    /// How quantiles are computed.
    pub quantile_method: String,
    /// How the sensitivities are computed.
    pub sensitivity_method: String,
    /// Stride fractions of the hip curve.
    pub stride_points: usize,
    /// The tolerances used.
    pub tolerances: Vec<ToleranceRow>,
    /// The nominal machine.
    pub nominal: NominalFigures,
    /// Samples whose machine runs over the whole stride (both legs at heel strike).
    pub solved_samples: usize,
    /// Samples whose machine does not run.
    pub failed_samples: usize,
    /// The first failing sample's reason.
    pub first_failure: Option<String>,
    /// Peak |hip error| over the stride, per sample, in degrees.
    pub hip_error_peak_deg: Quantiles,
    /// Peak |pressure angle| over the stride, per sample, in degrees.
    pub pressure_angle_peak_deg: Quantiles,
    /// The design's pressure-angle limit, in degrees.
    pub pressure_angle_limit_deg: f64,
    /// Samples whose peak pressure angle exceeds the limit.
    pub samples_over_pressure_angle_limit: usize,
    /// Kinematic step length, in metres.
    pub step_length_m: Quantiles,
    /// Step length less the nominal's, in metres.
    pub step_length_error_m: Quantiles,
    /// Hip-angle play from the guide clearance, in degrees.
    pub backlash_deg: Quantiles,
    /// Backlash per unit clearance, max over the stride of |d hip / d e|, in degrees per millimetre.
    pub backlash_per_clearance_deg_per_mm: f64,
    /// Histogram of the peak |hip error|, bin width in degrees.
    pub hip_error_peak_histogram_deg: Histogram,
    /// The worst-case corners.
    pub worst_case: WorstCase,
    /// The sensitivities, ranked.
    pub sensitivity: Vec<Sensitivity>,
    /// The hip-curve band over the stride.
    pub band: Vec<BandPoint>,
    /// Every sample (the CSV; not in the JSON).
    #[serde(skip)]
    pub sample_rows: Vec<SampleRow>,
}

impl ToleranceStudy {
    /// True when every sample and every corner runs.
    pub fn all_solved(&self) -> bool {
        self.failed_samples == 0 && self.worst_case.failed_corners == 0
    }
}

/// One leg's machined cam and its nominal machine.
struct LegMachine {
    cam: LegCam,
    /// Crank offset, theta4 = hip + offset, in radians.
    crank_offset_rad: f64,
}

/// Runs the study; `cams` holds both legs' synthesized cams.
pub fn tolerance_study(
    design: &Design,
    traj: &HipTrajectories,
    cams: [&CamLeg; 2],
    settings: &ToleranceSettings,
) -> Result<ToleranceStudy, StudyError> {
    settings.validate()?;
    let cs = CamSettings::from_design(design);
    let linkage = cs.linkage;
    let tol = &design.tolerances;
    let ts = stride_fractions(&cs);
    let machine = |leg: Leg| -> Result<LegMachine, StudyError> {
        let cam = cams
            .iter()
            .find(|c| c.leg == leg)
            .ok_or(StudyError::WrongLeg {
                expected: leg,
                found: leg.other(),
            })?;
        let profile = cam_leg_profile(cam).map_err(|e| StudyError::Profile(leg, e))?;
        let branch = design_crank_branch(&linkage, cs.theta4_jet(traj.leg(leg), 0.0)[0])
            .map_err(|e| StudyError::DesignPose(leg, e))?;
        Ok(LegMachine {
            cam: LegCam {
                profile,
                design_offset_m: linkage.guide_offset_m,
                branch,
                newton: cs.newton,
            },
            crank_offset_rad: cs.crank_offset_rad,
        })
    };
    let (lead_leg, trail_leg) = (traj.data_leg, traj.data_leg.other());
    let (study, lead, trail) = (
        machine(settings.leg)?,
        machine(lead_leg)?,
        machine(trail_leg)?,
    );
    let nominal_built = AsBuilt::new(&linkage, &[0.0; FEATURES]);
    let nominal_stop = |leg: Leg, s: AsBuiltStop| StudyError::NominalMachine(leg, s.to_string());
    let nominal: Vec<Pose> = ts
        .iter()
        .map(|&t| study.cam.pose(&nominal_built, t))
        .collect::<Result<_, _>>()
        .map_err(|s| nominal_stop(settings.leg, s))?;
    let lead0 = lead
        .cam
        .pose(&nominal_built, 0.0)
        .map_err(|s| nominal_stop(lead_leg, s))?;
    let trail0 = trail
        .cam
        .pose(&nominal_built, 0.0)
        .map_err(|s| nominal_stop(trail_leg, s))?;
    let hip = |theta4: f64, m: &LegMachine| wrap_angle_rad(theta4 - m.crank_offset_rad);
    let leg_length = design.body.leg_length_m;
    let step = |lead_err: f64, trail_err: f64| {
        kinematic_step_length_m(
            leg_length,
            hip(lead0.theta4_rad + lead_err, &lead),
            hip(trail0.theta4_rad + trail_err, &trail),
        )
    };
    let nominal_step = step(0.0, 0.0);

    let loop_s = loop_sensitivities(&linkage, &nominal);
    let backlash_per_m = loop_s[Feature::GuideOffset as usize]
        .iter()
        .fold(0.0, |m: f64, s| m.max(s.abs()));

    // The Monte Carlo: every sample independent, collected in index order.
    let runs: Vec<(SampleRow, Option<Vec<f64>>)> = (0..settings.samples)
        .into_par_iter()
        .map(|index| {
            let draws = Draws::of(tol, settings.seed, index);
            let curve = curve_error(&study.cam, &linkage, &nominal, &ts, draws.leg(settings.leg));
            let lead_e = heel_strike_error(&lead.cam, &linkage, &lead0, draws.leg(lead_leg));
            let trail_e = heel_strike_error(&trail.cam, &linkage, &trail0, draws.leg(trail_leg));
            match (curve, lead_e, trail_e) {
                (Ok(c), Ok(l), Ok(tr)) => {
                    let (peak, at) = c.peak();
                    let figures = SampleFigures {
                        hip_error_peak_rad: peak,
                        hip_error_peak_at: ts.get(at).copied().unwrap_or(0.0),
                        pressure_angle_peak_rad: c.pressure_angle_peak_rad,
                        step_length_m: step(l, tr),
                        backlash_rad: draws.guide_clearance_m * backlash_per_m,
                    };
                    let row = SampleRow {
                        index,
                        draws,
                        figures: Ok(figures),
                    };
                    (row, Some(c.errors_rad))
                }
                (Err(s), _, _) | (_, Err(s), _) | (_, _, Err(s)) => (
                    SampleRow {
                        index,
                        draws,
                        figures: Err(s),
                    },
                    None,
                ),
            }
        })
        .collect();

    let ok: Vec<&SampleFigures> = runs
        .iter()
        .filter_map(|(r, _)| r.figures.as_ref().ok())
        .collect();
    let figure = |f: fn(&SampleFigures) -> f64| ok.iter().map(|s| f(s)).collect::<Vec<f64>>();
    let deg = 1f64.to_degrees();
    let peaks_deg = figure(|s| s.hip_error_peak_rad.to_degrees());
    let pressure_deg = figure(|s| s.pressure_angle_peak_rad.to_degrees());
    let limit_deg = design.limits.pressure_angle_max_rad.to_degrees();
    let steps = figure(|s| s.step_length_m);
    let step_errors: Vec<f64> = steps.iter().map(|s| s - nominal_step).collect();

    let curves: Vec<&Vec<f64>> = runs.iter().filter_map(|(_, c)| c.as_ref()).collect();
    let corners = corner_curves(&study.cam, &linkage, &nominal, &ts, tol);
    let band: Vec<BandPoint> = (0..ts.len())
        .into_par_iter()
        .map(|k| {
            let mut column: Vec<f64> = curves.iter().map(|c| c[k]).collect();
            column.sort_by(f64::total_cmp);
            let h = hip(nominal[k].theta4_rad, &study);
            let at = |p: f64| {
                let q = quantile_sorted(&column, p);
                (h + if q.is_nan() { 0.0 } else { q }).to_degrees()
            };
            BandPoint {
                stride_fraction: ts[k],
                hip_nominal_deg: h.to_degrees(),
                hip_min_deg: at(0.0),
                hip_p5_deg: at(0.05),
                hip_p95_deg: at(0.95),
                hip_max_deg: at(1.0),
                hip_corner_min_deg: (h + corners.error_min_rad[k]).to_degrees(),
                hip_corner_max_deg: (h + corners.error_max_rad[k]).to_degrees(),
            }
        })
        .collect();

    let ((lead_lo, lead_hi), lead_failed) = heel_strike_extremes(&lead.cam, &linkage, &lead0, tol);
    let ((trail_lo, trail_hi), trail_failed) =
        heel_strike_extremes(&trail.cam, &linkage, &trail0, tol);
    let worst_case = WorstCase {
        corners: corners.corners,
        failed_corners: corners.failed + lead_failed + trail_failed,
        hip_error_peak_deg: corners.peak_rad.to_degrees(),
        worst_corner: corners.worst.clone(),
        linear_hip_error_peak_deg: linear_worst_case_rad(&loop_s, tol).to_degrees(),
        pressure_angle_peak_deg: corners.pressure_angle_peak_rad.to_degrees(),
        step_length_min_m: step(lead_lo, trail_hi),
        step_length_max_m: step(lead_hi, trail_lo),
        backlash_deg: (tol.guide_clearance_m * backlash_per_m).to_degrees(),
    };

    let nominal_hip: Vec<f64> = nominal.iter().map(|p| hip(p.theta4_rad, &study)).collect();
    let design_dev = ts
        .iter()
        .zip(&nominal)
        .map(|(&t, p)| {
            wrap_angle_rad(p.theta4_rad - cs.theta4_jet(traj.leg(settings.leg), t)[0]).abs()
        })
        .fold(0.0, f64::max);
    let first_failure = runs
        .iter()
        .find_map(|(r, _)| r.figures.as_ref().err())
        .map(|s| s.to_string());
    Ok(ToleranceStudy {
        design: design.name.clone(),
        leg: settings.leg,
        data_leg: lead_leg,
        samples: settings.samples,
        seed: settings.seed,
        distribution: "uniform over each tolerance band (nominal +- tolerance), each leg drawn \
                       independently; guide clearance uniform in [0, largest]"
            .into(),
        quantile_method: "linear interpolation between order statistics (Hyndman-Fan type 7)"
            .into(),
        sensitivity_method: "linearized loop (implicit function theorem at the nominal poses); \
                             central difference of the exact model beside it"
            .into(),
        stride_points: ts.len(),
        tolerances: TOLERANCE_KEYS
            .iter()
            .zip(tol.values_m())
            .map(|((key, _), v)| ToleranceRow {
                key: key.to_string(),
                tolerance_m: v,
                assumed: tol.is_assumed(key),
            })
            .collect(),
        nominal: NominalFigures {
            hip_min_deg: nominal_hip.iter().fold(f64::INFINITY, |a, &b| a.min(b)) * deg,
            hip_max_deg: nominal_hip.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b)) * deg,
            pressure_angle_peak_deg: nominal
                .iter()
                .fold(0.0, |m: f64, p| m.max(p.pressure_angle_rad.abs()))
                * deg,
            step_length_m: nominal_step,
            deviation_from_design_deg: design_dev * deg,
        },
        solved_samples: ok.len(),
        failed_samples: runs.len() - ok.len(),
        first_failure,
        hip_error_peak_deg: Quantiles::of(&peaks_deg),
        samples_over_pressure_angle_limit: pressure_deg.iter().filter(|&&p| p > limit_deg).count(),
        pressure_angle_peak_deg: Quantiles::of(&pressure_deg),
        pressure_angle_limit_deg: limit_deg,
        step_length_m: Quantiles::of(&steps),
        step_length_error_m: Quantiles::of(&step_errors),
        backlash_deg: Quantiles::of(&figure(|s| s.backlash_rad.to_degrees())),
        backlash_per_clearance_deg_per_mm: (backlash_per_m * 1e-3).to_degrees(),
        hip_error_peak_histogram_deg: Histogram::of(&peaks_deg, HISTOGRAM_BINS),
        worst_case,
        sensitivity: rank_sensitivities(&study.cam, &linkage, &nominal, &ts, tol, &loop_s),
        band,
        sample_rows: runs.into_iter().map(|(r, _)| r).collect(),
    })
}
