//! One leg's cam: its synthesized samples, its kinematic checks and flank defects, and the radii of its
//! groove and blank ([`synthesize_cam`]).

use super::{kinematic_checks, synthesize_points, CamPoint, CamSettings, FlankDefect, Infeasible};
use crate::core::check::Check;
use crate::core::legs::{Joint, Leg};
use crate::stages::trajectory::LegTrajectory;
use serde::Serialize;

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
