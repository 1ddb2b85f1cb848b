//! The strength report: every check, every check not evaluated and why, and the numbers behind them.
//!
//! The JSON form is a contract: field names are stable and unit-suffixed. `worm_gears.<name>` (for example
//! `worm_gears.foot_release`) holds `lead_angle_deg`, `self_locking`, `momentary_overload_capacity_n_m`,
//! `demand_n_m` and `safety_factor` among others.

use std::collections::BTreeMap;

use serde::Serialize;

use super::check::{Check, NotEvaluated};
use super::contact::ContactReport;
pub use super::follower::FollowerReport;
use super::foot_release::{FootReleaseGeometry, ReleaseMotion, StrokePoint};
pub use super::hip_drive::{HipDriveReport, Peak};
use super::operating::OperatingCases;
use super::shaft::ShaftReport;
use super::step_motor::{StepDemand, StepMotor};
use super::worm::AgmaRating;

/// One worm set: `worm_gears.<name>` in the JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WormGearReport {
    /// Catalog designation.
    pub designation: String,
    /// Speed ratio N_wheel / N_starts.
    pub ratio: f64,
    /// Axial pitch p, in m.
    pub axial_pitch_m: f64,
    /// Lead angle lambda, in degrees.
    pub lead_angle_deg: f64,
    /// tan(lambda).
    pub tan_lead_angle: f64,
    /// Friction coefficient used.
    pub friction_coefficient: f64,
    /// tan(lambda) < f.
    pub self_locking: bool,
    /// Whether this drive needs to be self-locking (the foot release does).
    pub self_locking_required: bool,
    /// Forward efficiency (worm driving).
    pub forward_efficiency: f64,
    /// Back-driving efficiency (wheel driving); <= 0 when self-locking.
    pub back_driving_efficiency: f64,
    /// Momentary overload capacity of the wheel (Stokes 1992), in N*m; `None` when S_bw is unknown.
    pub momentary_overload_capacity_n_m: Option<f64>,
    /// The same, in lbf*in.
    pub momentary_overload_capacity_lbf_in: Option<f64>,
    /// The wheel torque demanded (held while self-locked, or the peak carried), in N*m.
    pub demand_n_m: f64,
    /// The same, in lbf*in.
    pub demand_lbf_in: f64,
    /// What the demand is.
    pub demand_basis: String,
    /// Capacity / demand.
    pub safety_factor: Option<f64>,
    /// Peak running wheel torque, in N*m.
    pub running_torque_n_m: f64,
    /// Peak worm speed, in rad/s.
    pub worm_speed_peak_rad_s: f64,
    /// The AGMA 6034-B92 rating at the peak worm speed, where the method applies.
    pub agma: Option<AgmaRating>,
    /// Why the AGMA method does not apply (empty when it does).
    pub agma_outside_range: Vec<String>,
}

/// The foot-release drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FootReleaseReport {
    /// The crank-slider used.
    pub geometry: FootReleaseGeometry,
    /// Crank angle at full retraction, in rad (`None` if the stroke is out of reach).
    pub retracted_crank_angle_rad: Option<f64>,
    /// Test ground force, in N.
    pub test_ground_force_n: f64,
    /// Largest wheel torque over the stroke under the test force, in N*m.
    pub wheel_torque_peak_n_m: Option<Peak>,
    /// Wheel torque at every position of the stroke.
    pub wheel_torque_curve: Vec<StrokePoint>,
    /// The release motion.
    pub release: Option<ReleaseMotion>,
    /// Peak worm speed during the release, in rad/s.
    pub worm_speed_peak_rad_s: Option<f64>,
    /// Worm torque in the running case, T_run / (i eta_f(f(V_s))), in N*m (module `operating`).
    pub worm_torque_running_n_m: Option<f64>,
    /// Upper bound of the worm power: running worm torque at peak speed, in W.
    pub worm_power_envelope_w: Option<f64>,
    /// Worm torque needed to hold the test load: 0 when self-locking, else T eta_b / i, in N*m.
    pub holding_worm_torque_n_m: Option<f64>,
    /// The running, starting and holding cases, each with its own friction.
    pub operating: Option<OperatingCases>,
    /// What the release asks of the step motor: steps, step rate, acceleration.
    pub step: Option<StepDemand>,
    /// The step motor checked.
    pub motor: StepMotor,
}

/// Everything the strength and drive checks found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StrengthReport {
    /// True when every evaluated check passes.
    pub all_pass: bool,
    /// Every check evaluated.
    pub checks: Vec<Check>,
    /// Every check not evaluated, with the reason.
    pub not_evaluated: Vec<NotEvaluated>,
    /// The hip drive's load path.
    pub hip_drive: HipDriveReport,
    /// The roller follower.
    pub follower: FollowerReport,
    /// Roller-on-flank contact stresses.
    pub contact: ContactReport,
    /// The cam shaft and the r2 lower bound.
    pub shaft: ShaftReport,
    /// The worm sets by name (`hip`, `foot_release`).
    pub worm_gears: BTreeMap<String, WormGearReport>,
    /// The foot-release drive, if the design has one.
    pub foot_release: Option<FootReleaseReport>,
}

/// The parts of a cam that its drawing answers for, as the first word of their check ids: the roller
/// follower running in its groove (`follower.*`), the roller-on-flank contact (`contact.*`) and the cam
/// shaft in its bore (`shaft.*`). The hip drive's motor and worm and the foot release are other parts.
pub const CAM_PART_CHECKS: [&str; 3] = ["follower", "contact", "shaft"];

/// True when the check `id` is one of the cam part's own ([`CAM_PART_CHECKS`]).
pub fn is_cam_part_check(id: &str) -> bool {
    id.split('.')
        .next()
        .is_some_and(|part| CAM_PART_CHECKS.contains(&part))
}

impl StrengthReport {
    /// The checks that fail.
    pub fn failures(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| !c.pass)
    }

    /// The check with this id.
    pub fn check(&self, id: &str) -> Option<&Check> {
        self.checks.iter().find(|c| c.id == id)
    }

    /// The exit code under `--strict`: 0 when every check passes, 1 when any fails (style rule 4).
    pub fn strict_exit_code(&self) -> i32 {
        if self.all_pass {
            0
        } else {
            1
        }
    }

    /// The lower bound on r2 (cam centre to roller centre) for the optimizer, in m.
    pub fn r2_lower_bound_m(&self) -> f64 {
        self.shaft.r2_lower_bound_m
    }
}
