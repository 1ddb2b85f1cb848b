//! The loop solved the other way (brief section 6): for a given cam and a possibly changed linkage, the
//! crank angle theta4(t) that results (the hip flexion angle plus the design's crank offset).
//!
//! The cam turns at constant speed, one revolution per stride, so at stride fraction t the roller on the
//! new guide (direction theta2', offset e') touches the groove where the cam-frame angle psi satisfies
//! (the roller centre lies on the pitch curve, both written in the cam frame, see `cam::geometry`)
//!
//! ```text
//!     R(theta2_d + psi) (r2(psi), e_d) = R(theta2' + 2 pi t) (r2', e'),
//! ```
//!
//! theta2_d, e_d the guide the cam was made for. With delta = psi - (2 pi t + theta2' - theta2_d):
//! r2' = r2(psi) cos delta - e_d sin delta and r2(psi) sin delta + e_d cos delta = e'. For an unchanged
//! offset (e' = e_d) delta = 0: the roller simply sees psi = 2 pi t + (theta2' - theta2_d). Otherwise delta
//! is found by Newton from delta = 0. Then the forward loop (r2' known: theta3, theta4) is solved by
//! `SliderCrank::forward_cycle`, warm-started from the closed form at the first sample on the design's
//! `CrankBranch` (the side of the line roller -> hip pivot on which the crank pin lies at heel strike).

use std::f64::consts::TAU;

use serde::Serialize;

use super::cam_profile::CamProfile;
use super::{
    wrap_angle_rad, AssemblyFailure, CrankBranch, ForwardFailure, ForwardGuess, GeometryError,
    LoopFailure, NewtonSettings, SliderCrank,
};
use crate::core::tolerance;

/// The guide a cam was made for: where its heel-strike mark is and along which line r2 is measured.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CamGuide {
    /// Guide direction theta2 of the design, in radians.
    pub theta2_rad: f64,
    /// Guide offset e of the design, in metres.
    pub guide_offset_m: f64,
}

impl CamGuide {
    /// The guide of a linkage.
    pub fn of(linkage: &SliderCrank) -> Self {
        CamGuide {
            theta2_rad: linkage.theta2_rad,
            guide_offset_m: linkage.guide_offset_m,
        }
    }
}

/// The crank branch of a design at heel strike: `SliderCrank::crank_branch` of its synthesis pose at
/// theta4(0).
pub fn design_crank_branch(
    linkage: &SliderCrank,
    theta4_start_rad: f64,
) -> Result<CrankBranch, AssemblyFailure> {
    let pose = linkage.closed_form(theta4_start_rad)?;
    Ok(linkage.crank_branch(&pose))
}

/// One forward-solved sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardSample {
    /// Stride fraction t.
    pub stride_fraction: f64,
    /// Cam-frame angle psi where the roller touches the groove, in radians (from the heel-strike mark).
    pub cam_angle_rad: f64,
    /// Follower position r2 along the (new) guide, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Hip (crank) angle theta4, in radians (continuous along the cycle).
    pub theta4_rad: f64,
    /// Newton steps taken (0 for a closed-form pose).
    pub newton_iterations: u32,
    /// Largest loop residual component, in metres.
    pub newton_residual_m: f64,
}

/// The hip curve a cam produces with a linkage.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ForwardCurve {
    /// The crank branch solved on.
    pub branch: CrankBranch,
    /// The samples.
    pub samples: Vec<ForwardSample>,
}

impl ForwardCurve {
    /// theta4 at the samples, in radians.
    pub fn theta4_rad(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.theta4_rad).collect()
    }

    /// (min, max) of theta4 over the samples, in radians.
    pub fn theta4_bounds_rad(&self) -> (f64, f64) {
        self.samples
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.theta4_rad), hi.max(s.theta4_rad))
            })
    }

    /// theta4 of the sample nearest to stride fraction t (periodically), in radians; NaN without samples.
    pub fn nearest_theta4_rad(&self, t: f64) -> f64 {
        let dist = |s: &ForwardSample| {
            let d = (s.stride_fraction - t).rem_euclid(1.0);
            d.min(1.0 - d)
        };
        self.samples
            .iter()
            .min_by(|a, b| dist(a).total_cmp(&dist(b)))
            .map_or(f64::NAN, |s| s.theta4_rad)
    }
}

/// Why a forward solve stopped: an outcome with where it happened, not an error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum ForwardStop {
    /// The loop did not close or Newton failed (no assembly, Newton, off branch).
    #[error("{} at stride fraction {stride_fraction:.4}: {failure}", loop_kind(&failure.condition))]
    Loop {
        /// Where.
        stride_fraction: f64,
        /// The kinematic diagnostic (with the sample index).
        failure: ForwardFailure,
    },
    /// The changed guide (other offset e) finds no point of the groove near the designed one.
    #[error(
        "no groove contact at stride fraction {stride_fraction:.4}: the changed guide meets the pitch curve \
         nowhere near the designed contact (Newton on the contact angle: {iterations} iterations, residual \
         {residual_m:.3e} m)"
    )]
    GuideContact {
        /// Where.
        stride_fraction: f64,
        /// Newton steps taken.
        iterations: u32,
        /// Last residual of the contact equation, in metres.
        residual_m: f64,
    },
}

impl ForwardStop {
    /// The stride fraction where the solve stopped.
    pub fn stride_fraction(&self) -> f64 {
        match self {
            Self::Loop {
                stride_fraction, ..
            }
            | Self::GuideContact {
                stride_fraction, ..
            } => *stride_fraction,
        }
    }
}

fn loop_kind(c: &LoopFailure<CrankBranch>) -> &'static str {
    match c {
        LoopFailure::NoAssembly(_) => "no assembly",
        LoopFailure::Newton(_) => "Newton failed",
        LoopFailure::OffBranch { .. } => "off branch",
    }
}

/// A forward-solve problem: a cam, the guide it was made for, the linkage it now drives.
#[derive(Debug, Clone)]
pub struct ForwardProblem<'a> {
    /// The cam.
    pub profile: &'a CamProfile,
    /// The guide the cam was made for.
    pub cam_guide: CamGuide,
    /// The linkage now driven (possibly changed links, pivots or guide).
    pub linkage: SliderCrank,
    /// The crank branch to solve on (`design_crank_branch` of the design).
    pub branch: CrankBranch,
    /// Newton settings of the loop and of the groove contact.
    pub newton: NewtonSettings,
}

impl<'a> ForwardProblem<'a> {
    /// A problem, with the linkage checked (bad link data are an error).
    pub fn new(
        profile: &'a CamProfile,
        cam_guide: CamGuide,
        linkage: SliderCrank,
        branch: CrankBranch,
        newton: NewtonSettings,
    ) -> Result<Self, GeometryError> {
        linkage.validate()?;
        Ok(ForwardProblem {
            profile,
            cam_guide,
            linkage,
            branch,
            newton,
        })
    }

    /// Where the roller touches the groove at stride fraction t: (psi in rad, r2 along the new guide in m).
    pub fn roller(&self, t: f64) -> Result<(f64, f64), ForwardStop> {
        let psi0 = TAU * t + (self.linkage.theta2_rad - self.cam_guide.theta2_rad);
        let (e_d, e_new) = (self.cam_guide.guide_offset_m, self.linkage.guide_offset_m);
        if (e_new - e_d).abs() <= tolerance::LENGTH_M {
            return Ok((psi0, self.profile.r2_m(psi0)));
        }
        // Newton on f(delta) = r2(psi0 + delta) sin delta + e_d cos delta - e'.
        let mut delta = 0.0;
        let mut iterations = 0;
        let mut converged = false;
        let residual = loop {
            let [r2, dr2, _] = self.profile.jet(psi0 + delta);
            let (s, c) = delta.sin_cos();
            let residual = r2 * s + e_d * c - e_new;
            let slope = dr2 * s + r2 * c - e_d * s;
            let step_ok = slope.is_finite() && slope.abs() > tolerance::LENGTH_M;
            if converged || (residual.abs() <= self.newton.residual_tol_m && !step_ok) {
                return Ok((psi0 + delta, r2 * c - e_d * s));
            }
            if !step_ok || iterations == self.newton.max_iterations {
                break residual;
            }
            // As the loop solver does: one polishing step after the tolerance is met.
            converged = residual.abs() <= self.newton.residual_tol_m;
            delta -= residual / slope;
            iterations += 1;
        };
        Err(ForwardStop::GuideContact {
            stride_fraction: t,
            iterations,
            residual_m: residual.abs(),
        })
    }

    /// The hip curve at the stride fractions `ts`: Newton along the cycle from the closed form at `ts[0]`.
    pub fn solve(&self, ts: &[f64]) -> Result<ForwardCurve, ForwardStop> {
        let mut rollers = Vec::with_capacity(ts.len());
        for &t in ts {
            rollers.push(self.roller(t)?);
        }
        let r2: Vec<f64> = rollers.iter().map(|r| r.1).collect();
        let Some(&r2_first) = r2.first() else {
            return Ok(ForwardCurve {
                branch: self.branch,
                samples: Vec::new(),
            });
        };
        let first = self
            .linkage
            .forward_closed_form(r2_first, self.branch)
            .map_err(|a| ForwardStop::Loop {
                stride_fraction: ts[0],
                failure: ForwardFailure {
                    sample_index: 0,
                    r2_m: r2_first,
                    iterations: 0,
                    residual_m: f64::NAN,
                    condition: LoopFailure::NoAssembly(a),
                },
            })?;
        let guess = ForwardGuess {
            theta3_rad: first.theta3_rad,
            theta4_rad: first.theta4_rad,
        };
        let solutions = self
            .linkage
            .forward_cycle(&r2, guess, self.branch, &self.newton)
            .map_err(|failure| ForwardStop::Loop {
                stride_fraction: ts[failure.sample_index],
                failure,
            })?;
        let samples = ts
            .iter()
            .zip(&rollers)
            .zip(&solutions)
            .map(|((&t, &(psi, r2)), s)| ForwardSample {
                stride_fraction: t,
                cam_angle_rad: psi,
                r2_m: r2,
                theta3_rad: s.theta3_rad,
                theta4_rad: s.theta4_rad,
                newton_iterations: s.iterations,
                newton_residual_m: s.residual_m,
            })
            .collect();
        Ok(ForwardCurve {
            branch: self.branch,
            samples,
        })
    }

    /// The pose at any stride fraction t by the closed form on the problem's branch, with theta4 taken
    /// within half a turn of `near_theta4_rad` (a neighbouring sample of a solved curve; theta3 in (-pi, pi]).
    pub fn pose_at(&self, t: f64, near_theta4_rad: f64) -> Result<ForwardSample, ForwardStop> {
        let (psi, r2) = self.roller(t)?;
        let pose = self
            .linkage
            .forward_closed_form(r2, self.branch)
            .map_err(|a| ForwardStop::Loop {
                stride_fraction: t,
                failure: ForwardFailure {
                    sample_index: 0,
                    r2_m: r2,
                    iterations: 0,
                    residual_m: f64::NAN,
                    condition: LoopFailure::NoAssembly(a),
                },
            })?;
        let residual = self
            .linkage
            .loop_residual_m(r2, pose.theta3_rad, pose.theta4_rad)
            .amax();
        Ok(ForwardSample {
            stride_fraction: t,
            cam_angle_rad: psi,
            r2_m: r2,
            theta3_rad: pose.theta3_rad,
            theta4_rad: near_theta4_rad + wrap_angle_rad(pose.theta4_rad - near_theta4_rad),
            newton_iterations: 0,
            newton_residual_m: residual,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::Branch;
    use std::f64::consts::PI;

    const IN: f64 = crate::core::units::INCH_M;

    fn reference() -> SliderCrank {
        SliderCrank {
            r1_m: 5.0 * IN,
            r3_m: 3.7 * IN,
            r4_m: 2.6 * IN,
            theta1_rad: -PI / 2.0,
            theta2_rad: -PI / 2.0,
            guide_offset_m: 0.0,
            branch: Branch::Outward,
        }
    }

    fn theta4(t: f64) -> f64 {
        0.1 + 0.35 * (TAU * t).sin() + 0.05 * (3.0 * TAU * t).cos()
    }

    /// A cam synthesized in closed form at n samples, and its design branch.
    fn cam(link: &SliderCrank, n: usize) -> (CamProfile, CrankBranch) {
        let r2 = (0..n)
            .map(|k| link.closed_form(theta4(k as f64 / n as f64)).unwrap().r2_m)
            .collect();
        (
            CamProfile::from_uniform(0.0, r2).unwrap(),
            design_crank_branch(link, theta4(0.0)).unwrap(),
        )
    }

    #[test]
    fn same_linkage_returns_the_design_curve() {
        let link = reference();
        let n = 64;
        let (profile, branch) = cam(&link, n);
        let p = ForwardProblem::new(
            &profile,
            CamGuide::of(&link),
            link,
            branch,
            NewtonSettings::default(),
        )
        .unwrap();
        let ts: Vec<f64> = (0..n).map(|k| k as f64 / n as f64).collect();
        let curve = p.solve(&ts).unwrap();
        for s in &curve.samples {
            assert!(
                (s.theta4_rad - theta4(s.stride_fraction)).abs() < 1e-12,
                "{s:?}"
            );
        }
        let mid = p.pose_at(0.37, curve.nearest_theta4_rad(0.37)).unwrap();
        // Between samples the interpolated cam is spectrally close to the design's.
        assert!((mid.theta4_rad - theta4(0.37)).abs() < 1e-6, "{mid:?}");
    }

    #[test]
    fn changed_offset_moves_the_contact_on_the_pitch_curve() {
        let link = reference();
        let (profile, branch) = cam(&link, 64);
        let moved = SliderCrank {
            guide_offset_m: 0.002,
            ..link
        };
        let p = ForwardProblem::new(
            &profile,
            CamGuide::of(&link),
            moved,
            branch,
            NewtonSettings::default(),
        )
        .unwrap();
        let (psi, r2) = p.roller(0.2).unwrap();
        // The contact point, in the cam frame, lies on the pitch curve: R(theta2 + psi) (r2(psi), 0).
        let contact = |a: f64, x: f64, y: f64| {
            let (s, c) = a.sin_cos();
            (c * x - s * y, s * x + c * y)
        };
        let on_curve = contact(link.theta2_rad + psi, profile.r2_m(psi), 0.0);
        let roller = contact(moved.theta2_rad + TAU * 0.2, r2, 0.002);
        assert!((on_curve.0 - roller.0).abs() < 1e-12 && (on_curve.1 - roller.1).abs() < 1e-12);
    }

    #[test]
    fn impossible_linkage_stops_with_no_assembly_at_the_first_sample() {
        let link = reference();
        let (profile, branch) = cam(&link, 32);
        let long = SliderCrank {
            r4_m: link.r4_m + 0.2,
            ..link
        };
        let p = ForwardProblem::new(
            &profile,
            CamGuide::of(&link),
            long,
            branch,
            NewtonSettings::default(),
        )
        .unwrap();
        let stop = p.solve(&[0.0, 0.5]).unwrap_err();
        assert_eq!(stop.stride_fraction(), 0.0);
        assert!(
            stop.to_string()
                .starts_with("no assembly at stride fraction 0.0000"),
            "{stop}"
        );
        let bad = SliderCrank { r3_m: -1.0, ..link };
        assert!(ForwardProblem::new(
            &profile,
            CamGuide::of(&link),
            bad,
            branch,
            NewtonSettings::default()
        )
        .is_err());
    }
}
