//! Everything one joint's cam synthesis needs, in SI, from a checked design: the joint's linkage,
//! roller, rim, sampling, drive phase, Newton settings and the limits of its checks.

use crate::core::legs::Joint;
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
