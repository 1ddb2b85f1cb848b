//! Gait figures from the samples of a run: contacts and their timing, ground forces, lengths, slip,
//! penetration, centre-of-mass excursion, joint moments and powers, balance torque, power and the power ratio.
//!
//! Definitions (docs/dynamics.md): a foot is in contact at a sample when its vertical force is positive.
//! Its contact intervals of at least [`MAIN_CONTACT_FRACTION`] of the stride are *main contacts* (stance):
//! heel strike is the onset of a main contact, toe-off its end; shorter intervals are *scuffs* and are
//! reported apart, never merged into stance. Only intervals wholly inside the steady window (the strides
//! after the first) count; figures are means over them and over both legs.

use super::inverse::Sample;
use super::model::WalkingModel;
use crate::core::legs::Leg;
use serde::Serialize;

/// A contact interval at least this fraction of the stride long is a main contact (stance lasts about 60 %
/// of the stride, scuffs a few per cent).
pub const MAIN_CONTACT_FRACTION: f64 = 0.25;
/// A contact cut by an end of the window counts as a stance when its peak load exceeds this share of body
/// weight (scuffs carry tens of newtons).
pub const EDGE_STANCE_LOAD_BW: f64 = 0.2;

/// One contact interval of one foot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Contact {
    /// The foot (serialised "right" or "left").
    pub leg: Leg,
    /// Start, s.
    pub start_s: f64,
    /// End, s.
    pub end_s: f64,
    /// Peak vertical force, N.
    pub peak_vertical_force_n: f64,
    /// Peak forward (propulsive) force, N.
    pub peak_propulsive_force_n: f64,
    /// Peak backward (braking) force, N, positive.
    pub peak_braking_force_n: f64,
    /// Force-weighted sliding distance of the sole, m.
    pub slip_m: f64,
    /// Start as a fraction of the leg's own gait cycle (0 = the data's heel strike).
    pub start_fraction: f64,
    /// False when the interval is cut by either end of the window.
    #[serde(skip)]
    pub complete: bool,
}

/// Moments and powers of one joint of one leg over the steady window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointFigures {
    /// The leg (serialised "right" or "left").
    pub leg: Leg,
    /// "hip", "knee" or "ankle" (the ankle is no cam's [`crate::core::legs::Joint`]).
    pub joint: &'static str,
    /// Largest |moment|, N*m.
    pub moment_peak_n_m: f64,
    /// Mean |moment|, N*m.
    pub moment_mean_abs_n_m: f64,
    /// Largest |power|, W.
    pub power_peak_w: f64,
    /// Mean power (net; negative when the joint absorbs), W.
    pub power_mean_w: f64,
    /// Mean |power|, W.
    pub power_mean_abs_w: f64,
}

/// The figures of a normal-walking run. A figure that is not a number (a walk too short for a stride
/// length) is left out of the JSON, never written as null.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figures {
    /// Mean over stances of the peak vertical ground force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub peak_vertical_force_n: f64,
    /// Mean over stances of the peak propulsive force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub peak_propulsive_force_n: f64,
    /// Mean over stances of the peak braking force, N.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub peak_braking_force_n: f64,
    /// Mean stance duration, % of the stride.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub stance_percent: f64,
    /// Share of the steady window with both feet in stance, %.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub double_support_percent: f64,
    /// Heel strike as a fraction of each leg's gait cycle (mean), 0 = the data's heel strike.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub heel_strike_fraction: f64,
    /// Toe-off as a fraction of each leg's gait cycle (mean).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub toe_off_fraction: f64,
    /// Heel to heel at heel strike, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub step_length_m: f64,
    /// Between successive heel strikes of one foot, m; `None` when no foot made two stances in the steady
    /// window (the reason in [`Figures::not_evaluated`]), and then left out of the JSON.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stride_length_m: Option<f64>,
    /// Hip advance over the steady window / its duration, m/s.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub walking_speed_m_per_s: f64,
    /// Force-weighted sliding distance per stance, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub slip_per_stance_m: f64,
    /// Deepest penetration of any sole point, m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub max_penetration_m: f64,
    /// Centre-of-mass rise and fall per stride (max - min height), m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub com_rise_and_fall_m: f64,
    /// Largest |balance torque|, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub balance_torque_peak_n_m: f64,
    /// Mean |balance torque|, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub balance_torque_mean_abs_n_m: f64,
    /// Mean of the sum of |joint power| over six joints, W.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub mean_mechanical_power_w: f64,
    /// The study's power ratio over its window from rest (see [`super::StudyWindow`]), W/m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub power_ratio_w_per_m: f64,
    /// Mean of the sum of positive joint power over six joints, W.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub mean_positive_power_w: f64,
    /// Largest |hip moment| of either leg, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub hip_moment_peak_n_m: f64,
    /// Largest |knee moment| of either leg, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub knee_moment_peak_n_m: f64,
    /// Largest |ankle moment| of either leg, N*m.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub ankle_moment_peak_n_m: f64,
    /// RMS difference of the vertical force from Winter's measured curve, body weights.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub vertical_force_rms_vs_winter_bw: f64,
    /// Number of scuffs (contacts shorter than a stance) in the steady window.
    pub scuffs: usize,
    /// Largest vertical force of any scuff, N (0 when none).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub scuff_peak_force_n: f64,
    /// The figures this walk could not give, each with the reason (empty for a full walk).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub not_evaluated: Vec<NotEvaluated>,
}

/// A figure a walk could not give, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NotEvaluated {
    /// The figure's field name in `dynamics.json` (`stride_length_m`).
    pub figure: &'static str,
    /// Why it was not evaluated.
    pub reason: String,
}

impl Figures {
    /// Every number of the figures that must be finite in a measured walk, by its `dynamics.json` name
    /// (the optional ones, `None` when not evaluated, are not listed).
    pub fn required(&self) -> [(&'static str, f64); 22] {
        [
            ("peak_vertical_force_n", self.peak_vertical_force_n),
            ("peak_propulsive_force_n", self.peak_propulsive_force_n),
            ("peak_braking_force_n", self.peak_braking_force_n),
            ("stance_percent", self.stance_percent),
            ("double_support_percent", self.double_support_percent),
            ("heel_strike_fraction", self.heel_strike_fraction),
            ("toe_off_fraction", self.toe_off_fraction),
            ("step_length_m", self.step_length_m),
            ("walking_speed_m_per_s", self.walking_speed_m_per_s),
            ("slip_per_stance_m", self.slip_per_stance_m),
            ("max_penetration_m", self.max_penetration_m),
            ("com_rise_and_fall_m", self.com_rise_and_fall_m),
            ("balance_torque_peak_n_m", self.balance_torque_peak_n_m),
            (
                "balance_torque_mean_abs_n_m",
                self.balance_torque_mean_abs_n_m,
            ),
            ("mean_mechanical_power_w", self.mean_mechanical_power_w),
            ("power_ratio_w_per_m", self.power_ratio_w_per_m),
            ("mean_positive_power_w", self.mean_positive_power_w),
            ("hip_moment_peak_n_m", self.hip_moment_peak_n_m),
            ("knee_moment_peak_n_m", self.knee_moment_peak_n_m),
            ("ankle_moment_peak_n_m", self.ankle_moment_peak_n_m),
            (
                "vertical_force_rms_vs_winter_bw",
                self.vertical_force_rms_vs_winter_bw,
            ),
            ("scuff_peak_force_n", self.scuff_peak_force_n),
        ]
    }

    /// The first figure of [`Figures::required`] that is not finite, if any.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        self.required()
            .into_iter()
            .find(|(_, v)| !v.is_finite())
            .map(|(name, _)| name)
    }
}

/// Winter's measured vertical and fore-aft ground force over the stride, in body weights (embedded).
pub const WINTER_GRF_CSV: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/data/winter_normal_grf.csv"
));

/// Winter's curve: (stride fraction, fore-aft, vertical) in body weights.
pub fn winter_grf() -> Vec<(f64, f64, f64)> {
    WINTER_GRF_CSV
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("cycle"))
        .filter_map(|l| {
            let c: Vec<f64> = l.split(',').filter_map(|x| x.trim().parse().ok()).collect();
            (c.len() == 6).then(|| (c[0] / 100.0, c[4], c[5]))
        })
        .collect()
}

/// The contact intervals of leg `l` over the samples from index `from`.
pub fn contacts(model: &WalkingModel, samples: &[Sample], from: usize, l: usize) -> Vec<Contact> {
    let mut out = Vec::new();
    let mut i = from;
    let dt = samples
        .get(1)
        .map(|s| s.t_s - samples[0].t_s)
        .unwrap_or(0.0);
    while i < samples.len() {
        if samples[i].legs[l].ground_force_n.y <= 0.0 {
            i += 1;
            continue;
        }
        let start = i;
        while i < samples.len() && samples[i].legs[l].ground_force_n.y > 0.0 {
            i += 1;
        }
        // Intervals touching either end of the window are incomplete.
        let complete = start != from && i != samples.len();
        let run = &samples[start..i];
        let f = |s: &Sample| s.legs[l].ground_force_n;
        out.push(Contact {
            leg: model.leg_order[l],
            start_s: samples[start].t_s,
            end_s: samples[i.min(samples.len() - 1)].t_s,
            peak_vertical_force_n: run.iter().map(|s| f(s).y).fold(0.0, f64::max),
            peak_propulsive_force_n: run.iter().map(|s| f(s).x).fold(0.0, f64::max),
            peak_braking_force_n: run.iter().map(|s| -f(s).x).fold(0.0, f64::max),
            slip_m: run.iter().map(|s| s.legs[l].slip_speed_m_per_s * dt).sum(),
            start_fraction: (samples[start].t_s / model.stride_s - model.leg_phase[l])
                .rem_euclid(1.0),
            complete,
        });
    }
    out
}

fn mean(v: impl IntoIterator<Item = f64>) -> f64 {
    let (s, n) = v
        .into_iter()
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

/// Joint names in the order of [`super::inverse::LegLoads::moments_n_m`].
pub const JOINTS: [&str; 3] = ["hip", "knee", "ankle"];

/// Moments and powers of every joint over `steady`, sample leg `l` being `leg_order[l]`.
pub fn joint_figures(leg_order: [Leg; 2], steady: &[Sample]) -> Vec<JointFigures> {
    let mut out = Vec::new();
    for (l, leg) in leg_order.into_iter().enumerate() {
        for (j, joint) in JOINTS.iter().enumerate() {
            let m = || steady.iter().map(|s| s.legs[l].moments_n_m[j]);
            let p = || steady.iter().map(|s| s.legs[l].powers_w[j]);
            out.push(JointFigures {
                leg,
                joint,
                moment_peak_n_m: m().map(f64::abs).fold(0.0, f64::max),
                moment_mean_abs_n_m: mean(m().map(f64::abs)),
                power_peak_w: p().map(f64::abs).fold(0.0, f64::max),
                power_mean_w: mean(p()),
                power_mean_abs_w: mean(p().map(f64::abs)),
            });
        }
    }
    out
}

/// Sum over six joints of |power|, W.
pub fn absolute_power_w(s: &Sample) -> f64 {
    s.legs.iter().flat_map(|l| l.powers_w).map(f64::abs).sum()
}

/// Mean absolute joint power over `window` divided by the hip's advance over it: the study's power ratio, W/m.
pub fn power_ratio_w_per_m(window: &[Sample]) -> f64 {
    match (window.first(), window.last()) {
        (Some(a), Some(b)) if b.hip.x_m > a.hip.x_m => {
            mean(window.iter().map(absolute_power_w)) / (b.hip.x_m - a.hip.x_m)
        }
        _ => f64::NAN,
    }
}

/// The figures of a run whose samples start at t = 0; strides after the first are the steady window.
pub fn figures(
    model: &WalkingModel,
    samples: &[Sample],
) -> (Figures, Vec<Contact>, Vec<Contact>, Vec<JointFigures>) {
    let t_steady = model.stride_s;
    let from = samples
        .iter()
        .position(|s| s.t_s >= t_steady - 1e-12)
        .unwrap_or(samples.len());
    let steady = &samples[from..];
    let all: Vec<Contact> = (0..2)
        .flat_map(|l| contacts(model, samples, from, l))
        .collect();
    let min_len = MAIN_CONTACT_FRACTION * model.stride_s;
    let weight = model.mass_kg() * crate::core::units::STANDARD_GRAVITY_M_PER_S2;
    // A contact cut by the window's ends is a stance when it is long, or carries a stance's load.
    let is_main = |c: &Contact| {
        c.end_s - c.start_s >= min_len
            || (!c.complete && c.peak_vertical_force_n > EDGE_STANCE_LOAD_BW * weight)
    };
    let main_any: Vec<Contact> = all.iter().filter(|c| is_main(c)).cloned().collect();
    let (stances, scuffs): (Vec<Contact>, Vec<Contact>) = all
        .into_iter()
        .filter(|c| c.complete)
        .partition(|c| c.end_s - c.start_s >= min_len);

    // Heel positions (the first sole point) at a sample.
    let heel_x = |s: &Sample, l: usize| s.points[l * model.points()].position.x;
    let dt = samples
        .get(1)
        .map(|s| s.t_s - samples[0].t_s)
        .unwrap_or(1.0);
    let at = |t: f64| {
        samples
            .get((t / dt).round().max(0.0) as usize)
            .filter(|s| s.t_s >= t_steady - 0.5 * dt)
    };
    let mut steps = Vec::new();
    let mut strides = Vec::new();
    for (l, leg) in model.leg_order.into_iter().enumerate() {
        let own: Vec<&Contact> = stances.iter().filter(|c| c.leg == leg).collect();
        for c in &own {
            if let Some(s) = at(c.start_s) {
                steps.push(heel_x(s, l) - heel_x(s, 1 - l));
            }
        }
        for w in own.windows(2) {
            if let (Some(a), Some(b)) = (at(w[0].start_s), at(w[1].start_s)) {
                strides.push(heel_x(b, l) - heel_x(a, l));
            }
        }
    }
    // Both double-support phases of a stride fall inside each stance (the other foot's terminal stance at
    // heel strike, its new stance at toe-off): double support = the time within a stance that the other
    // foot is in stance too.
    let in_main = |t: f64, l: usize| {
        main_any
            .iter()
            .any(|c| c.leg == model.leg_order[l] && c.start_s <= t && t <= c.end_s)
    };
    let double = 100.0
        * mean(stances.iter().map(|c| {
            let other = if c.leg == model.leg_order[0] { 1 } else { 0 };
            steady
                .iter()
                .filter(|s| s.t_s >= c.start_s && s.t_s < c.end_s && in_main(s.t_s, other))
                .count() as f64
                * dt
                / model.stride_s
        }));
    let duration =
        steady.last().map(|s| s.t_s).unwrap_or(0.0) - steady.first().map(|s| s.t_s).unwrap_or(0.0);
    let speed = (steady.last().map(|s| s.hip.x_m).unwrap_or(0.0)
        - steady.first().map(|s| s.hip.x_m).unwrap_or(0.0))
        / duration;

    // CoM excursion per steady stride.
    let n_strides = (duration / model.stride_s).round() as usize;
    let rise = mean((0..n_strides).map(|k| {
        let (a, b) = (
            t_steady + k as f64 * model.stride_s,
            t_steady + (k + 1) as f64 * model.stride_s,
        );
        let ys = steady
            .iter()
            .filter(|s| s.t_s >= a && s.t_s < b)
            .map(|s| s.com_m.y);
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
        hi - lo
    }));

    // Vertical force against Winter's curve, each leg at its own gait phase.
    let winter = winter_grf();
    let rms = mean((0..2).map(|l| {
        let sq = mean(winter.iter().map(|&(f, _, wy)| {
            let fy = mean((0..n_strides).filter_map(|k| {
                let t = (1 + k) as f64 * model.stride_s + (f + model.leg_phase[l]) * model.stride_s;
                at(t)
                    .filter(|s| (s.t_s - t).abs() < model.stride_s * 0.01)
                    .map(|s| s.legs[l].ground_force_n.y / weight)
            }));
            (fy - wy) * (fy - wy)
        }));
        sq.sqrt()
    }));

    let mut not_evaluated = Vec::new();
    if strides.is_empty() {
        let end = samples.last().map_or(t_steady, |s| s.t_s);
        not_evaluated.push(NotEvaluated {
            figure: "stride_length_m",
            reason: format!(
                "not evaluated, because no foot made two stances wholly inside the steady window (t = {t_steady:.3} to {end:.3} s, {} strides after the first): walk at least one stride more (dynamics.strides, simulate --strides)",
                ((end - t_steady) / model.stride_s).round()
            ),
        });
    }
    let joints = joint_figures(model.leg_order, steady);
    let peak = |j: &str| {
        joints
            .iter()
            .filter(|x| x.joint == j)
            .map(|x| x.moment_peak_n_m)
            .fold(0.0, f64::max)
    };
    let figures =
        Figures {
            peak_vertical_force_n: mean(stances.iter().map(|c| c.peak_vertical_force_n)),
            peak_propulsive_force_n: mean(stances.iter().map(|c| c.peak_propulsive_force_n)),
            peak_braking_force_n: mean(stances.iter().map(|c| c.peak_braking_force_n)),
            stance_percent: 100.0
                * mean(
                    stances
                        .iter()
                        .map(|c| (c.end_s - c.start_s) / model.stride_s),
                ),
            double_support_percent: double,
            heel_strike_fraction: mean(stances.iter().map(|c| c.start_fraction)),
            toe_off_fraction: mean(stances.iter().map(|c| {
                (c.start_fraction + (c.end_s - c.start_s) / model.stride_s).rem_euclid(1.0)
            })),
            step_length_m: mean(steps),
            stride_length_m: (!strides.is_empty()).then(|| mean(strides)),
            walking_speed_m_per_s: speed,
            slip_per_stance_m: mean(stances.iter().map(|c| c.slip_m)),
            max_penetration_m: steady
                .iter()
                .flat_map(|s| s.legs.iter().map(|l| l.penetration_m))
                .fold(0.0, f64::max),
            com_rise_and_fall_m: rise,
            balance_torque_peak_n_m: steady
                .iter()
                .map(|s| s.balance_torque_n_m.abs())
                .fold(0.0, f64::max),
            balance_torque_mean_abs_n_m: mean(steady.iter().map(|s| s.balance_torque_n_m.abs())),
            mean_mechanical_power_w: mean(steady.iter().map(absolute_power_w)),
            power_ratio_w_per_m: f64::NAN,
            mean_positive_power_w: mean(steady.iter().map(|s| {
                s.legs
                    .iter()
                    .flat_map(|l| l.powers_w)
                    .map(|p| p.max(0.0))
                    .sum()
            })),
            hip_moment_peak_n_m: peak("hip"),
            knee_moment_peak_n_m: peak("knee"),
            ankle_moment_peak_n_m: peak("ankle"),
            vertical_force_rms_vs_winter_bw: rms,
            scuffs: scuffs.len(),
            scuff_peak_force_n: scuffs
                .iter()
                .map(|c| c.peak_vertical_force_n)
                .fold(0.0, f64::max),
            not_evaluated,
        };
    (figures, stances, scuffs, joints)
}

/// Least height of a swing sole's lowest point, over the middle 80 % of every swing (the gaps between one
/// foot's stances) in the steady window, m; negative when the sole touches the ground there.
pub fn min_swing_clearance_m(sim: &super::Simulation) -> f64 {
    let mut least = f64::INFINITY;
    for (l, leg) in sim.model.leg_order.into_iter().enumerate() {
        let own: Vec<&Contact> = sim.stances.iter().filter(|c| c.leg == leg).collect();
        for w in own.windows(2) {
            let (a, b) = (w[0].end_s, w[1].start_s);
            let (a, b) = (a + 0.1 * (b - a), b - 0.1 * (b - a));
            for s in sim.samples.iter().filter(|s| s.t_s >= a && s.t_s <= b) {
                least = least.min(-s.legs[l].penetration_m);
            }
        }
    }
    least
}
