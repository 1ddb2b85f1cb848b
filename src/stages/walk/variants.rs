//! The study's PGO variants walked side by side (brief section 1 and 7): power ratio, ground forces, timing,
//! step and stride, hip loads, swing clearance, the standing posture each variant's gait allows, and the
//! walking energy.

use super::{simulate, walking_model};
use crate::design::Design;
use crate::math::dynamics::figures::{min_swing_clearance_m, JointFigures};
use crate::math::dynamics::model::WalkingModel;
use crate::math::dynamics::settings::Variant;
use crate::math::dynamics::{DynamicsError, Outcome};
use serde::Serialize;

/// A phase counts as a standing posture when every joint is within this angle of zero, deg (the study's
/// foot-release gait has one at about 7.8 deg, where both hip curves cross).
pub const STANDING_POSTURE_MAX_DEG: f64 = 10.0;

/// The phase of the gait closest to standing: every joint angle near zero at once.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StandingPosture {
    /// Stride fraction (right leg's cycle) where the largest |joint angle| is least.
    pub stride_fraction: f64,
    /// That largest |joint angle|, deg.
    pub largest_angle_deg: f64,
    /// Whether it is within [`STANDING_POSTURE_MAX_DEG`].
    pub exists: bool,
}

/// One variant's figures. A figure of a variant that did not walk is absent from the JSON (never null):
/// `diverged` says why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantRow {
    /// The variant's name.
    pub variant: &'static str,
    /// Why it did not walk, if it did not.
    pub diverged: Option<String>,
    /// The study's power ratio (0 to 2 s from rest), W/m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub power_ratio_w_per_m: f64,
    /// Distance walked in the study's window, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub study_window_distance_m: f64,
    /// Mean of the sum of |joint power| in steady walking, W.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub mean_mechanical_power_w: f64,
    /// Peak vertical ground force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub peak_vertical_force_n: f64,
    /// Stance, % of the stride.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub stance_percent: f64,
    /// Step length at heel strike, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub step_length_m: f64,
    /// Stride length, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub stride_length_m: f64,
    /// Walking speed, m/s.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub walking_speed_m_per_s: f64,
    /// Largest |hip moment|, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub hip_moment_peak_n_m: f64,
    /// Mean |hip moment| (both legs), N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub hip_moment_mean_abs_n_m: f64,
    /// Largest |hip power|, W.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub hip_power_peak_w: f64,
    /// Mean |hip power| (both legs), W.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub hip_power_mean_abs_w: f64,
    /// Least height of the swing sole's lowest point over the middle 80 % of each swing, m (negative: it
    /// touches the ground).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub min_swing_clearance_m: f64,
    /// Scuffs in swing.
    pub scuffs: usize,
    /// Largest scuff force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub scuff_peak_force_n: f64,
    /// Mechanical cost of transport: mean power / (body mass x speed), J/(kg*m).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub mechanical_cost_of_transport_j_per_kg_m: f64,
    /// The phase closest to standing.
    pub standing_posture: StandingPosture,
}

/// Natural walking's metabolic rate at `speed_m_per_s` (brief section 9, E_w = E0 / (1 - V/Vu)^2 with
/// E0 = 28 cal/min/kg and Vu = 240 m/min), W/kg.
pub fn walking_energy_w_per_kg(speed_m_per_s: f64) -> f64 {
    let v = 60.0 * speed_m_per_s;
    let cal_per_min_kg = 28.0 / (1.0 - v / 240.0).powi(2);
    cal_per_min_kg * 4.184 / 60.0
}

/// Every variant of the design walked (the design's own settings, each variant in turn).
pub fn compare(design: &Design) -> Result<Vec<VariantRow>, DynamicsError> {
    let mut rows = Vec::new();
    for v in Variant::ALL {
        let mut d = design.clone();
        d.dynamics.variant = v;
        let model = walking_model(&d)?;
        let standing = standing_posture(&model);
        let nan = f64::NAN;
        let row = match simulate(&d)? {
            Outcome::NotWalking(div) => VariantRow {
                variant: v.name(),
                diverged: Some(div.to_string()),
                power_ratio_w_per_m: nan,
                study_window_distance_m: nan,
                mean_mechanical_power_w: nan,
                peak_vertical_force_n: nan,
                stance_percent: nan,
                step_length_m: nan,
                stride_length_m: nan,
                walking_speed_m_per_s: nan,
                hip_moment_peak_n_m: nan,
                hip_moment_mean_abs_n_m: nan,
                hip_power_peak_w: nan,
                hip_power_mean_abs_w: nan,
                min_swing_clearance_m: nan,
                scuffs: 0,
                scuff_peak_force_n: nan,
                mechanical_cost_of_transport_j_per_kg_m: nan,
                standing_posture: standing,
            },
            Outcome::Walked(sim) => {
                let f = &sim.figures;
                let hips: Vec<_> = sim.joints.iter().filter(|j| j.joint == "hip").collect();
                let mean = |g: &dyn Fn(&JointFigures) -> f64| {
                    hips.iter().map(|j| g(j)).sum::<f64>() / hips.len().max(1) as f64
                };
                VariantRow {
                    variant: v.name(),
                    diverged: None,
                    power_ratio_w_per_m: sim.study_window.power_ratio_w_per_m,
                    study_window_distance_m: sim.study_window.distance_m,
                    mean_mechanical_power_w: f.mean_mechanical_power_w,
                    peak_vertical_force_n: f.peak_vertical_force_n,
                    stance_percent: f.stance_percent,
                    step_length_m: f.step_length_m,
                    stride_length_m: f.stride_length_m.unwrap_or(f64::NAN),
                    walking_speed_m_per_s: f.walking_speed_m_per_s,
                    hip_moment_peak_n_m: f.hip_moment_peak_n_m,
                    hip_moment_mean_abs_n_m: mean(&|j| j.moment_mean_abs_n_m),
                    hip_power_peak_w: hips.iter().map(|j| j.power_peak_w).fold(0.0, f64::max),
                    hip_power_mean_abs_w: mean(&|j| j.power_mean_abs_w),
                    min_swing_clearance_m: min_swing_clearance_m(&sim),
                    scuffs: f.scuffs,
                    scuff_peak_force_n: f.scuff_peak_force_n,
                    mechanical_cost_of_transport_j_per_kg_m: f.mean_mechanical_power_w
                        / (sim.model.mass_kg() * f.walking_speed_m_per_s),
                    standing_posture: standing,
                }
            }
        };
        rows.push(row);
    }
    Ok(rows)
}

/// The phase where the largest |joint angle| of both legs is least (locked joints count as zero).
pub fn standing_posture(model: &WalkingModel) -> StandingPosture {
    let n = 1000;
    let (mut best_f, mut best) = (0.0, f64::INFINITY);
    for i in 0..n {
        let f = i as f64 / n as f64;
        let t = f * model.stride_s;
        let largest = model
            .legs
            .iter()
            .map(|leg| {
                let j = leg.angles(t, model.stride_s);
                [j.hip, j.knee, j.ankle]
                    .iter()
                    .map(|a| a.value_rad.abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
            .to_degrees();
        if largest < best {
            (best_f, best) = (f, largest);
        }
    }
    StandingPosture {
        stride_fraction: best_f,
        largest_angle_deg: best,
        exists: best <= STANDING_POSTURE_MAX_DEG,
    }
}

/// One release timing of a sweep. A figure of a timing that was not walked or did not walk is absent
/// from the JSON (never null): `outcome` says why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReleaseRow {
    /// Release start in the leg's own cycle, stride fraction.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub start_fraction: f64,
    /// Release duration, stride fraction.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub duration_fraction: f64,
    /// Why this timing was not walked or did not walk, if so.
    pub outcome: Option<String>,
    /// Least swing clearance, m (negative: the swing foot touches).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub min_swing_clearance_m: f64,
    /// Scuffs in swing.
    pub scuffs: usize,
    /// Largest scuff force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub scuff_peak_force_n: f64,
    /// Peak vertical ground force in stance, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub peak_vertical_force_n: f64,
    /// Step length at heel strike, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub step_length_m: f64,
    /// The study's power ratio, W/m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub power_ratio_w_per_m: f64,
}

/// Walks `variant` (one that releases) at every (start, duration): the timing decides whether the PGO walks.
/// A duration longer than the swing (`swing_fraction`) is reported, not walked.
pub fn release_sweep(
    design: &Design,
    variant: Variant,
    starts: &[f64],
    durations: &[f64],
    swing_fraction: f64,
) -> Result<Vec<ReleaseRow>, DynamicsError> {
    let mut rows = Vec::new();
    for &d in durations {
        for &s in starts {
            let nan = f64::NAN;
            let mut row = ReleaseRow {
                start_fraction: s,
                duration_fraction: d,
                outcome: None,
                min_swing_clearance_m: nan,
                scuffs: 0,
                scuff_peak_force_n: nan,
                peak_vertical_force_n: nan,
                step_length_m: nan,
                power_ratio_w_per_m: nan,
            };
            if d > swing_fraction {
                row.outcome = Some(format!(
                    "longer than the swing ({swing_fraction:.2} of the stride)"
                ));
                rows.push(row);
                continue;
            }
            let mut dd = design.clone();
            dd.dynamics.variant = variant;
            dd.dynamics.orthosis.release_start_fraction = s;
            dd.dynamics.orthosis.release_fraction = d;
            match simulate(&dd)? {
                Outcome::NotWalking(div) => row.outcome = Some(div.to_string()),
                Outcome::Walked(sim) => {
                    let f = &sim.figures;
                    row.min_swing_clearance_m = min_swing_clearance_m(&sim);
                    row.scuffs = f.scuffs;
                    row.scuff_peak_force_n = f.scuff_peak_force_n;
                    row.peak_vertical_force_n = f.peak_vertical_force_n;
                    row.step_length_m = f.step_length_m;
                    row.power_ratio_w_per_m = sim.study_window.power_ratio_w_per_m;
                }
            }
            rows.push(row);
        }
    }
    Ok(rows)
}
