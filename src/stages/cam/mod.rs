//! The cams of the joints (hip, and knee for the knee-release variants): synthesis from the joint's
//! trajectory, groove geometry and every kinematic check, by one code path for either joint
//! ([`CamSettings`] says which joint, linkage, roller and drive phase).
//!
//! - `synthesis`: theta4(t) -> r2, theta3 at every sample (Newton, checked against the closed form), and
//!   from the analytic derivatives the pitch curve, flanks, pressure and transmission angles, SVAJ.
//! - `geometry`: the pitch curve in the cam frame, curvature, true offsets, pressure angle formula.
//! - `intersection`: self-intersection of a closed polyline (a groove flank).
//! - `checks`: the kinematic checks against the design's limits.
//! - `pair`: are the two legs' cams one profile turned by half a revolution?
//! - `summary`: the JSON contract (its text and SVG plots: `render::text::cam`, `render::charts::cam`).
//! - `cause`: why a cam cannot be made, in a few words ([`Infeasible::cause`]).
//!
//! Equations: `docs/theory.md`.

mod cause;
pub mod checks;
pub mod geometry;
pub mod intersection;
pub mod pair;
pub mod stage;
pub mod summary;
pub mod synthesis;

pub use checks::{kinematic_checks, FlankDefect};
pub use pair::{compare_legs, LegComparison};
pub use stage::{legs_synthesized_on_this_thread, points_csv, run_cam_stage, CamStage};
pub use summary::{
    infeasible_report, CamLegSummary, CamReport, InfeasibleReport, KneeCamReport, PointSummary,
};
pub use synthesis::{point_at, stride_fractions, synthesize_points, CamPoint, Infeasible};

use crate::core::check::Check;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::core::sampling::Sampling;
use crate::design::{CamGeometrySpec, Design, KinematicLimits};
use crate::math::kinematics::{NewtonSettings, SliderCrank, SynthesisGuess};
use crate::stages::trajectory::LegTrajectory;
use serde::Serialize;

/// Everything the cam synthesis needs, in SI.
#[derive(Debug, Clone, Serialize)]
pub struct CamSettings {
    /// The joint the cam drives.
    pub joint: Joint,
    /// The slider-crank linkage.
    pub linkage: SliderCrank,
    /// Angle by which the cam's shaft leads the hip cam's (`[knee-cam.drive] phase`; 0 for the hip cam),
    /// rad: the roller centre sits at cam angle phi = theta2 + phase + 2 pi t.
    pub cam_phase_rad: f64,
    /// Angle of the crank on the driven segment: theta4 = joint flexion + offset, rad.
    pub crank_offset_rad: f64,
    /// Roller radius, m.
    pub roller_radius_m: f64,
    /// Rim of material outside the outer flank, m.
    pub rim_width_m: f64,
    /// The links' bars and the follower's mass (the linkage's inertia at the hip).
    pub link_bars: crate::math::kinematics::LinkBars,
    /// Number of samples.
    pub samples: usize,
    /// Sampling rule.
    pub sampling: Sampling,
    /// Stride period (one cam revolution), s.
    pub stride_period_s: f64,
    /// Newton settings.
    pub newton: NewtonSettings,
    /// Newton's first guess at the first sample.
    pub first_guess: SynthesisGuess,
    /// Limits of the checks.
    pub limits: KinematicLimits,
}

impl CamSettings {
    /// The hip cam's settings of a checked design.
    pub fn from_design(d: &Design) -> Self {
        Self::of_joint(d, Joint::Hip, &d.hip_cam.geometry(), &d.limits, 0.0)
    }

    /// The knee cam's settings, when the design has a `[knee-cam]` section.
    pub fn knee(d: &Design) -> Option<Self> {
        let k = d.knee_cam.as_ref()?;
        Some(Self::of_joint(
            d,
            Joint::Knee,
            &k.geometry,
            &k.limits,
            k.drive.phase_rad,
        ))
    }

    /// The settings of the design's cam of `joint`: the hip cam's, or the knee cam's when the design has
    /// a `[knee-cam]` section (`None` without one).
    pub fn of_design(d: &Design, joint: Joint) -> Option<Self> {
        match joint {
            Joint::Hip => Some(Self::from_design(d)),
            Joint::Knee => Self::knee(d),
        }
    }

    /// The settings of one joint's cam from its section's fields, its limits and its drive phase; the
    /// stride period and Newton settings are the design's.
    pub fn of_joint(
        d: &Design,
        joint: Joint,
        c: &CamGeometrySpec,
        limits: &KinematicLimits,
        cam_phase_rad: f64,
    ) -> Self {
        CamSettings {
            joint,
            linkage: c.linkage.linkage(),
            cam_phase_rad,
            crank_offset_rad: c.linkage.crank_offset_rad,
            roller_radius_m: 0.5 * c.roller_diameter_m,
            rim_width_m: c.synthesis.rim_width_m,
            link_bars: c.synthesis.link_bars,
            samples: c.linkage.samples,
            sampling: c.synthesis.sampling,
            stride_period_s: d.gait.stride_period_s,
            newton: NewtonSettings {
                residual_tol_m: d.solver.residual_tolerance_m,
                max_iterations: d.solver.max_iterations,
            },
            first_guess: SynthesisGuess {
                r2_m: c.synthesis.first_guess_r2_m,
                theta3_rad: c.synthesis.first_guess_theta3_rad,
            },
            limits: limits.clone(),
        }
    }

    /// The cam's rotation (sin, cos) at s = 2 pi t from (sin 2 pi t, cos 2 pi t): turned by the drive
    /// phase, so that the roller centre sits at cam angle theta2 + phase + 2 pi t. With no phase (every
    /// hip cam) the rotation is returned as given, bit for bit.
    pub fn phased_rotation(&self, (sin_s, cos_s): (f64, f64)) -> (f64, f64) {
        if self.cam_phase_rad == 0.0 {
            return (sin_s, cos_s);
        }
        let (sp, cp) = self.cam_phase_rad.sin_cos();
        (sin_s * cp + cos_s * sp, cos_s * cp - sin_s * sp)
    }

    /// Cam angle of the t = 0 mark in the cam frame: theta2 + phase, rad.
    pub fn zero_mark_cam_angle_rad(&self) -> f64 {
        self.linkage.theta2_rad + self.cam_phase_rad
    }
}

impl CamSettings {
    /// The crank angle theta4 = joint flexion + crank offset, with its first three derivatives with
    /// respect to the stride fraction, rad.
    pub fn theta4_jet(&self, traj: &LegTrajectory, t: f64) -> [f64; 4] {
        let mut j = traj.theta4(t);
        j[0] += self.crank_offset_rad;
        j
    }
}

/// One leg's synthesized cam with its checks.
#[derive(Debug, Clone, Serialize)]
pub struct CamLeg {
    /// The joint the cam drives.
    pub joint: Joint,
    /// The leg.
    pub leg: Leg,
    /// Stride fraction of this leg's own heel strike (its trajectory's).
    pub heel_strike_fraction: f64,
    /// The samples.
    pub points: Vec<CamPoint>,
    /// Kinematic checks.
    pub checks: Vec<Check>,
    /// Cusps, undercuts and self-intersections found on either flank.
    pub flank_defects: Vec<FlankDefect>,
    /// Smallest r2 (prime circle radius), m.
    pub r2_min_m: f64,
    /// Largest r2, m.
    pub r2_max_m: f64,
    /// Base circle radius: the smallest distance of the inner flank from the cam centre, m.
    pub base_circle_radius_m: f64,
    /// Largest distance of the outer flank from the cam centre, m.
    pub groove_outer_radius_m: f64,
    /// Cam blank radius: groove outer radius + rim width, m.
    pub cam_outer_radius_m: f64,
}

impl CamLeg {
    /// True when every check passes.
    pub fn all_pass(&self) -> bool {
        self.checks.iter().all(|c| c.pass)
    }

    /// The sample nearest this leg's own heel strike (stride fractions compared round the cycle).
    pub fn heel_strike_point(&self) -> Option<&CamPoint> {
        let gap = |p: &CamPoint| {
            let d = (p.stride_fraction - self.heel_strike_fraction).rem_euclid(1.0);
            d.min(1.0 - d)
        };
        self.points.iter().min_by(|a, b| gap(a).total_cmp(&gap(b)))
    }
}

/// Synthesizes and checks one leg's cam.
pub fn synthesize_cam(settings: &CamSettings, traj: &LegTrajectory) -> Result<CamLeg, Infeasible> {
    let points = synthesize_points(settings, traj)?;
    let (checks, flank_defects) = kinematic_checks(settings, &points);
    let fold = |f: fn(&CamPoint) -> f64, init: f64, pick: fn(f64, f64) -> f64| {
        points.iter().map(f).fold(init, pick)
    };
    let r2_min_m = fold(|p| p.r2_m, f64::INFINITY, f64::min);
    let r2_max_m = fold(|p| p.r2_m, f64::NEG_INFINITY, f64::max);
    let base_circle_radius_m = fold(
        |p| p.inner_flank_m[0].hypot(p.inner_flank_m[1]),
        f64::INFINITY,
        f64::min,
    );
    let groove_outer_radius_m = fold(
        |p| p.outer_flank_m[0].hypot(p.outer_flank_m[1]),
        f64::NEG_INFINITY,
        f64::max,
    );
    Ok(CamLeg {
        joint: settings.joint,
        leg: traj.leg,
        heel_strike_fraction: traj.heel_strike_fraction,
        points,
        checks,
        flank_defects,
        r2_min_m,
        r2_max_m,
        base_circle_radius_m,
        groove_outer_radius_m,
        cam_outer_radius_m: groove_outer_radius_m + settings.rim_width_m,
    })
}

#[cfg(test)]
pub(crate) mod knee_tests;
#[cfg(test)]
mod tests;
