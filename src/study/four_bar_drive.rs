//! The older prototype's hip drive, a four-bar linkage (brief section 1), compared with the target hip
//! trajectory of a design.
//!
//! The crank turns at constant speed, one revolution per stride: theta2(t) = phi_0 + d 2 pi t, with the
//! phase phi_0 and the direction d = +1 (counter-clockwise) or -1. The rocker angle theta4(t) comes from
//! Freudenstein's closed form on the four-bar's branch (`FourBar::closed_form`), and the hip angle is
//! hip(t) = s (theta4(t) - beta), with the rocker offset beta and s = -1 when the rocker turns against the
//! hip. The error against the target is e_i = wrap(hip(t_i) - target(t_i)).
//!
//! **Fit.** For given links, d and s, the least-squares phase and offset: for a phase phi_0 the offset
//! that minimizes sum e_i^2 is the mean of d_i = theta4_i - s target_i (taken within half a turn of d_0),
//! so only phi_0 is searched: a scan of `PHASE_SCAN_STEPS` phases over a revolution, then golden-section
//! search in the best scan interval down to `tolerance::CRANK_ANGLE_RAD`.

use std::f64::consts::TAU;

use serde::Serialize;

use super::StudyError;
use crate::core::tolerance;
use crate::math::kinematics::{
    golden_section_min, wrap_angle_rad, AssemblyFailure, FourBar, FourBarPose, GrashofClass,
};
use crate::stages::trajectory::LegTrajectory;

/// Phases tried by the fit's scan over one revolution (0.5 deg apart): fine enough that the best scan
/// interval holds the global least-squares phase of any drive whose error is smooth in the phase.
pub const PHASE_SCAN_STEPS: usize = 720;

/// Sense of the crank's rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CrankDirection {
    /// Counter-clockwise, d = +1.
    Ccw,
    /// Clockwise, d = -1.
    Cw,
}

impl CrankDirection {
    /// d = +1 or -1.
    pub fn sign(self) -> f64 {
        match self {
            Self::Ccw => 1.0,
            Self::Cw => -1.0,
        }
    }
}

/// A four-bar hip drive: the linkage and how its crank and rocker map to the stride and the hip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBarDrive {
    /// The four-bar (links a1..a4, branch).
    pub four_bar: FourBar,
    /// Crank angle phi_0 at t = 0 (heel strike), in radians.
    pub crank_phase_rad: f64,
    /// Sense of the crank's rotation (one revolution per stride).
    pub crank_direction: CrankDirection,
    /// Rocker angle beta at which the hip angle is zero, in radians.
    pub rocker_offset_rad: f64,
    /// hip = -(theta4 - beta) instead of theta4 - beta.
    pub negate_rocker: bool,
}

/// The target hip curve: samples of a design's theta4(t).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FourBarTarget {
    /// Stride fractions.
    pub stride_fractions: Vec<f64>,
    /// Target hip angles, in radians.
    pub hip_rad: Vec<f64>,
}

impl FourBarTarget {
    /// A target from samples: at least one, same lengths, all finite.
    pub fn new(stride_fractions: Vec<f64>, hip_rad: Vec<f64>) -> Result<Self, StudyError> {
        if stride_fractions.is_empty() || stride_fractions.len() != hip_rad.len() {
            return Err(StudyError::Target(format!(
                "{} stride fractions and {} hip angles (need the same number, at least one)",
                stride_fractions.len(),
                hip_rad.len()
            )));
        }
        if stride_fractions
            .iter()
            .chain(&hip_rad)
            .any(|v| !v.is_finite())
        {
            return Err(StudyError::Target(
                "a stride fraction or hip angle is not finite".into(),
            ));
        }
        Ok(FourBarTarget {
            stride_fractions,
            hip_rad,
        })
    }

    /// A leg's theta4 at the stride fractions `ts`.
    pub fn from_trajectory(traj: &LegTrajectory, ts: &[f64]) -> Result<Self, StudyError> {
        Self::new(ts.to_vec(), ts.iter().map(|&t| traj.theta4(t)[0]).collect())
    }
}

/// Why a drive could not be evaluated: the four-bar does not assemble somewhere on the cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum DriveStop {
    /// No assembly at a crank angle the cycle needs.
    #[error("no assembly at stride fraction {stride_fraction:.4} (crank angle {:.2} deg): {failure}", .crank_angle_rad.to_degrees())]
    NoAssembly {
        /// Where.
        stride_fraction: f64,
        /// The crank angle there, in radians.
        crank_angle_rad: f64,
        /// The failed condition.
        failure: AssemblyFailure,
    },
}

impl DriveStop {
    /// The stride fraction where the drive stopped.
    pub fn stride_fraction(&self) -> f64 {
        match self {
            Self::NoAssembly {
                stride_fraction, ..
            } => *stride_fraction,
        }
    }
}

/// One sample of a drive against its target.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveSample {
    /// Stride fraction t.
    pub stride_fraction: f64,
    /// Crank angle theta2, in degrees.
    pub crank_angle_deg: f64,
    /// Rocker angle theta4, in (-180, 180] degrees.
    pub rocker_angle_deg: f64,
    /// Hip angle of the drive, in degrees (within half a turn of the target).
    pub hip_deg: f64,
    /// Target hip angle, in degrees.
    pub target_deg: f64,
    /// hip - target, in degrees.
    pub error_deg: f64,
    /// Transmission angle between coupler and rocker, in [0, 180] degrees.
    pub transmission_angle_deg: f64,
}

/// A four-bar drive compared with a target hip curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriveComparison {
    /// The drive.
    pub drive: FourBarDrive,
    /// Grashof class of the links.
    pub grashof: GrashofClass,
    /// Smallest transmission angle over the samples, in degrees.
    pub transmission_angle_min_deg: f64,
    /// Largest transmission angle over the samples, in degrees.
    pub transmission_angle_max_deg: f64,
    /// Range of the drive's hip angle, in degrees.
    pub hip_range_deg: f64,
    /// Range of the target, in degrees.
    pub target_range_deg: f64,
    /// Mean error (bias), in degrees.
    pub mean_error_deg: f64,
    /// Root-mean-square error, in degrees.
    pub rms_error_deg: f64,
    /// Largest |error|, in degrees.
    pub max_abs_error_deg: f64,
    /// Stride fraction of the largest |error|.
    pub max_error_at_stride_fraction: f64,
    /// The samples.
    pub samples: Vec<DriveSample>,
}

impl FourBarDrive {
    /// Crank angle theta2(t) = phi_0 + d 2 pi t, in radians.
    pub fn crank_angle_rad(&self, t: f64) -> f64 {
        self.crank_phase_rad + self.crank_direction.sign() * TAU * t
    }

    /// s = -1 when the rocker is negated, else +1.
    pub fn hip_sign(&self) -> f64 {
        if self.negate_rocker {
            -1.0
        } else {
            1.0
        }
    }

    /// The pose at stride fraction t and the hip angle s (theta4 - beta) in radians (not unwrapped).
    pub fn pose(&self, t: f64) -> Result<(FourBarPose, f64), DriveStop> {
        let theta2 = self.crank_angle_rad(t);
        let pose = self
            .four_bar
            .closed_form(theta2)
            .map_err(|failure| DriveStop::NoAssembly {
                stride_fraction: t,
                crank_angle_rad: theta2,
                failure,
            })?;
        Ok((
            pose,
            self.hip_sign() * (pose.theta4_rad - self.rocker_offset_rad),
        ))
    }

    /// The drive against a target: per-sample error e_i = wrap(hip_i - target_i), its mean, rms and
    /// largest value, the transmission angle range and the Grashof class.
    pub fn compare(&self, target: &FourBarTarget) -> Result<DriveComparison, DriveStop> {
        let mut samples = Vec::with_capacity(target.hip_rad.len());
        for (&t, &goal) in target.stride_fractions.iter().zip(&target.hip_rad) {
            let (pose, hip) = self.pose(t)?;
            let error = wrap_angle_rad(hip - goal);
            samples.push(DriveSample {
                stride_fraction: t,
                crank_angle_deg: pose.theta2_rad.to_degrees(),
                rocker_angle_deg: pose.theta4_rad.to_degrees(),
                hip_deg: (goal + error).to_degrees(),
                target_deg: goal.to_degrees(),
                error_deg: error.to_degrees(),
                transmission_angle_deg: pose.transmission_angle_rad().to_degrees(),
            });
        }
        let n = samples.len() as f64;
        let range = |f: fn(&DriveSample) -> f64| {
            let (lo, hi) = samples
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                });
            (lo, hi)
        };
        let (mu_lo, mu_hi) = range(|s| s.transmission_angle_deg);
        let (h_lo, h_hi) = range(|s| s.hip_deg);
        let (g_lo, g_hi) = range(|s| s.target_deg);
        let worst = samples
            .iter()
            .max_by(|a, b| a.error_deg.abs().total_cmp(&b.error_deg.abs()));
        Ok(DriveComparison {
            drive: *self,
            grashof: self.four_bar.grashof(),
            transmission_angle_min_deg: mu_lo,
            transmission_angle_max_deg: mu_hi,
            hip_range_deg: h_hi - h_lo,
            target_range_deg: g_hi - g_lo,
            mean_error_deg: samples.iter().map(|s| s.error_deg).sum::<f64>() / n,
            rms_error_deg: (samples
                .iter()
                .map(|s| s.error_deg * s.error_deg)
                .sum::<f64>()
                / n)
                .sqrt(),
            max_abs_error_deg: worst.map_or(0.0, |s| s.error_deg.abs()),
            max_error_at_stride_fraction: worst.map_or(0.0, |s| s.stride_fraction),
            samples,
        })
    }
}

/// For a phase: the least-squares offset beta and the sum of squared errors, or where it fails.
fn offset_and_cost(drive: &FourBarDrive, target: &FourBarTarget) -> Result<(f64, f64), DriveStop> {
    let s = drive.hip_sign();
    let mut d = Vec::with_capacity(target.hip_rad.len());
    for (&t, &goal) in target.stride_fractions.iter().zip(&target.hip_rad) {
        let theta2 = drive.crank_angle_rad(t);
        let pose = drive
            .four_bar
            .closed_form(theta2)
            .map_err(|failure| DriveStop::NoAssembly {
                stride_fraction: t,
                crank_angle_rad: theta2,
                failure,
            })?;
        d.push(pose.theta4_rad - s * goal);
    }
    let d0 = d[0];
    let beta = d0 + d.iter().map(|&x| wrap_angle_rad(x - d0)).sum::<f64>() / d.len() as f64;
    let cost = d.iter().map(|&x| wrap_angle_rad(x - beta).powi(2)).sum();
    Ok((beta, cost))
}

/// The least-squares crank phase and rocker offset of `drive`'s links, direction and sign for `target`
/// (the phase and offset given in `drive` are ignored). Fails when no phase assembles over the cycle.
pub fn fit_phase(drive: &FourBarDrive, target: &FourBarTarget) -> Result<FourBarDrive, DriveStop> {
    let at = |phase: f64| FourBarDrive {
        crank_phase_rad: phase,
        ..*drive
    };
    let cost = |phase: f64| offset_and_cost(&at(phase), target).map_or(f64::INFINITY, |(_, c)| c);
    let step = TAU / PHASE_SCAN_STEPS as f64;
    let mut best: Option<(f64, f64)> = None;
    let mut first_stop = None;
    for i in 0..PHASE_SCAN_STEPS {
        let phase = step * i as f64;
        match offset_and_cost(&at(phase), target) {
            Ok((_, c)) if best.is_none_or(|(_, b)| c < b) => best = Some((phase, c)),
            Ok(_) => {}
            Err(stop) => {
                first_stop.get_or_insert(stop);
            }
        }
    }
    let Some((center, _)) = best else {
        return Err(first_stop.expect("every phase failed"));
    };
    // Golden-section search on [center - step, center + step].
    let mut phase = golden_section_min(
        &cost,
        center - step,
        center + step,
        tolerance::CRANK_ANGLE_RAD,
    );
    if cost(phase) > cost(center) {
        phase = center;
    }
    let (beta, _) = offset_and_cost(&at(phase), target)?;
    Ok(FourBarDrive {
        crank_phase_rad: wrap_angle_rad(phase),
        rocker_offset_rad: wrap_angle_rad(beta),
        ..*drive
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::FourBarBranch;

    /// A crank-rocker (Grashof, crank shortest): 100, 25, 90, 60 mm.
    fn drive() -> FourBarDrive {
        FourBarDrive {
            four_bar: FourBar {
                a1_m: 0.100,
                a2_m: 0.025,
                a3_m: 0.090,
                a4_m: 0.060,
                branch: FourBarBranch::Open,
            },
            crank_phase_rad: 1.1,
            crank_direction: CrankDirection::Cw,
            rocker_offset_rad: 1.4,
            negate_rocker: true,
        }
    }

    fn own_target(d: &FourBarDrive, n: usize) -> FourBarTarget {
        let ts: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
        let hip = ts.iter().map(|&t| d.pose(t).unwrap().1).collect();
        FourBarTarget::new(ts, hip).unwrap()
    }

    #[test]
    fn a_drive_against_its_own_curve_has_no_error() {
        let d = drive();
        let c = d.compare(&own_target(&d, 100)).unwrap();
        assert_eq!(c.grashof, GrashofClass::CrankRocker);
        assert!(
            c.max_abs_error_deg < 1e-12 && c.rms_error_deg < 1e-12,
            "{c:?}"
        );
        assert!(c.transmission_angle_min_deg > 0.0 && c.transmission_angle_max_deg < 180.0);
        assert!((c.hip_range_deg - c.target_range_deg).abs() < 1e-12);
    }

    #[test]
    fn fit_recovers_phase_and_offset() {
        let d = drive();
        let target = own_target(&d, 90);
        let start = FourBarDrive {
            crank_phase_rad: 0.0,
            rocker_offset_rad: 0.0,
            ..d
        };
        let fitted = fit_phase(&start, &target).unwrap();
        assert!(
            wrap_angle_rad(fitted.crank_phase_rad - d.crank_phase_rad).abs() < 1e-6,
            "{fitted:?}"
        );
        assert!(
            wrap_angle_rad(fitted.rocker_offset_rad - d.rocker_offset_rad).abs() < 1e-6,
            "{fitted:?}"
        );
        assert!(fitted.compare(&target).unwrap().max_abs_error_deg < 1e-4);
    }

    #[test]
    fn a_crank_that_cannot_turn_reports_where() {
        // Non-Grashof: 100 + 80 > 60 + 70, the input link cannot make a full turn.
        let d = FourBarDrive {
            four_bar: FourBar {
                a1_m: 0.100,
                a2_m: 0.080,
                a3_m: 0.060,
                a4_m: 0.070,
                branch: FourBarBranch::Open,
            },
            ..drive()
        };
        let target = own_target(&drive(), 36);
        let stop = d.compare(&target).unwrap_err();
        assert!(
            stop.to_string()
                .starts_with("no assembly at stride fraction"),
            "{stop}"
        );
        assert!(fit_phase(&d, &target).is_err());
        assert!(FourBarTarget::new(vec![0.0], vec![]).is_err());
    }
}
