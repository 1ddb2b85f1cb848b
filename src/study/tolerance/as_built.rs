//! The as-built machine: the design's linkage with every toleranced dimension off nominal, driven by
//! the machined cam (docs/tolerance.md, "The as-built machine").
//!
//! **Links and pivots.** r1, r3, r4, the hip pivot's x and y and the guide offset e take their deviations
//! as `StudyVariable::apply` does for the step-length study (r1 along OH, the pivot moved in the ground
//! frame). The guide direction theta2 is not toleranced.
//!
//! **Cam and roller.** A flank machined delta_p off along its normal, driving a roller of diameter
//! d + delta_d, puts the roller centre on the pitch curve displaced along its outward normal N by
//! d_n = delta_p + delta_d / 2 (contact on the inner flank: the cam pushes the roller outward). Offset
//! curves share their normals, and with s = psi the cam angle and kappa the pitch curve's curvature the
//! displaced curve P~ = P + d_n N has P~' = (1 + d_n kappa) P'.
//!
//! **Contact.** At stride fraction t the as-built guide (direction theta2, offset e') meets P~ where,
//! in the guide's frame turning with the cam, q(psi) = R(psi - 2 pi t) p~(psi) has q_y = e'
//! (p~ = (r2, e_d) + d_n N in the frame of the cam angle psi, e_d the offset the cam was made for).
//! Newton on psi from psi = 2 pi t, with dq_y/dpsi = (1 + d_n kappa) [R(psi - 2 pi t) (r2' - e_d, r2)]_y;
//! one step more once |q_y - e'| is below the design's residual tolerance; then r2' = q_x. With no deviation the first residual is e_d - e' = 0 exactly and r2' = r2(2 pi t).
//! The pressure angle is the angle between N (turned into the guide's frame) and the guide,
//! alpha = atan2(-N_y, N_x): tan alpha = (r2' - e) / r2 with no deviation (`cam::geometry`).
//!
//! **Loop.** The as-built linkage is closed in closed form (`SliderCrank::forward_closed_form`) on the
//! design's crank branch: theta4 at every stride fraction.

use std::f64::consts::TAU;

use serde::Serialize;

use crate::design::ManufacturingTolerances;
use crate::math::kinematics::{
    AssemblyFailure, CamProfile, CrankBranch, NewtonSettings, SliderCrank,
};
use crate::study::step_length::StudyVariable;

/// A manufactured dimension the study varies (the guide clearance is a play, see `backlash`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Feature {
    /// r1 = |OH|.
    R1,
    /// r3 = |AB|, the coupler.
    R3,
    /// r4 = |HB|, the crank.
    R4,
    /// The hip pivot's x coordinate.
    HipPivotX,
    /// The hip pivot's y coordinate.
    HipPivotY,
    /// The guide offset e.
    GuideOffset,
    /// The flank's normal error.
    ProfileNormal,
    /// The roller's diameter.
    RollerDiameter,
}

/// Number of features.
pub const FEATURES: usize = 8;

/// Deviations of one machine from nominal, in metres, in the order of `Feature::ALL`.
pub type Deviations = [f64; FEATURES];

impl Feature {
    /// Every feature, in the order of `Deviations`.
    pub const ALL: [Feature; FEATURES] = [
        Self::R1,
        Self::R3,
        Self::R4,
        Self::HipPivotX,
        Self::HipPivotY,
        Self::GuideOffset,
        Self::ProfileNormal,
        Self::RollerDiameter,
    ];

    /// Its key in `[tolerances]`.
    pub fn key(self) -> &'static str {
        match self {
            Self::R1 => "r1",
            Self::R3 => "r3",
            Self::R4 => "r4",
            Self::HipPivotX => "hip-pivot-x",
            Self::HipPivotY => "hip-pivot-y",
            Self::GuideOffset => "guide-offset",
            Self::ProfileNormal => "profile-normal",
            Self::RollerDiameter => "roller-diameter",
        }
    }

    /// What it is, in words.
    pub fn description(self) -> &'static str {
        match self {
            Self::R1 => "cam centre to hip pivot",
            Self::R3 => "coupler length",
            Self::R4 => "crank length",
            Self::HipPivotX => "hip pivot x",
            Self::HipPivotY => "hip pivot y",
            Self::GuideOffset => "guide offset e",
            Self::ProfileNormal => "cam flank normal error",
            Self::RollerDiameter => "roller diameter",
        }
    }

    /// Its tolerance (half-width of the band), in metres.
    pub fn tolerance_m(self, t: &ManufacturingTolerances) -> f64 {
        t.values_m()[self as usize]
    }

    /// The step-length study's variable of a link or pivot feature.
    fn study_variable(self) -> Option<StudyVariable> {
        match self {
            Self::R1 => Some(StudyVariable::R1),
            Self::R3 => Some(StudyVariable::R3),
            Self::R4 => Some(StudyVariable::R4),
            Self::HipPivotX => Some(StudyVariable::HipX),
            Self::HipPivotY => Some(StudyVariable::HipY),
            Self::GuideOffset => Some(StudyVariable::GuideOffset),
            Self::ProfileNormal | Self::RollerDiameter => None,
        }
    }
}

/// One as-built machine: its linkage and the normal displacement of its roller centre's path.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AsBuilt {
    /// The linkage with the link and pivot deviations applied.
    pub linkage: SliderCrank,
    /// d_n = delta_p + delta_d / 2, the roller centre's path off the pitch curve along its outward
    /// normal, in metres.
    pub pitch_offset_m: f64,
}

impl AsBuilt {
    /// The machine with `deviations` from the nominal linkage (all zero: the nominal, bit for bit).
    pub fn new(nominal: &SliderCrank, deviations: &Deviations) -> Self {
        let mut linkage = *nominal;
        for (f, &d) in Feature::ALL.iter().zip(deviations) {
            if let Some(v) = f.study_variable() {
                linkage = v.apply(&linkage, d);
            }
        }
        let [.., profile, roller] = *deviations;
        AsBuilt {
            linkage,
            pitch_offset_m: profile + 0.5 * roller,
        }
    }
}

/// One as-built pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Crank angle theta4, in (-pi, pi], in radians.
    pub theta4_rad: f64,
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Pressure angle at the contact, in radians.
    pub pressure_angle_rad: f64,
}

/// Why an as-built machine cannot run (an outcome of the sample, not an error).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum AsBuiltStop {
    /// The guide does not meet the displaced pitch curve near the designed contact.
    #[error("no groove contact at stride fraction {stride_fraction:.4} (Newton: residual {residual_m:.3e} m after {iterations} iterations)")]
    Contact {
        /// Where.
        stride_fraction: f64,
        /// Newton steps taken.
        iterations: u32,
        /// Last residual, in metres.
        residual_m: f64,
    },
    /// The linkage does not close.
    #[error("no assembly at stride fraction {stride_fraction:.4}: {failure}")]
    Assembly {
        /// Where.
        stride_fraction: f64,
        /// The kinematic diagnostic.
        failure: AssemblyFailure,
    },
}

/// One leg's machined cam: its profile, the guide offset it was made for, the crank branch.
#[derive(Debug, Clone)]
pub struct LegCam {
    /// The cam, r2(psi) with psi from the heel-strike mark.
    pub profile: CamProfile,
    /// The guide offset e_d the cam was made for, in metres.
    pub design_offset_m: f64,
    /// The crank branch of the design at heel strike.
    pub branch: CrankBranch,
    /// Newton settings of the contact.
    pub newton: NewtonSettings,
}

impl LegCam {
    /// The as-built pose at stride fraction t (module doc: contact, then the loop).
    pub fn pose(&self, built: &AsBuilt, t: f64) -> Result<Pose, AsBuiltStop> {
        let (r2, normal) = self.contact(built, t)?;
        let pose = built
            .linkage
            .forward_closed_form(r2, self.branch)
            .map_err(|failure| AsBuiltStop::Assembly {
                stride_fraction: t,
                failure,
            })?;
        Ok(Pose {
            theta4_rad: pose.theta4_rad,
            theta3_rad: pose.theta3_rad,
            pressure_angle_rad: (-normal.1).atan2(normal.0),
        })
    }

    /// The contact at t: r2 along the as-built guide and the curve's outward normal in the guide's
    /// frame, from Newton on the cam angle (module doc).
    fn contact(&self, built: &AsBuilt, t: f64) -> Result<(f64, (f64, f64)), AsBuiltStop> {
        let psi0 = TAU * t;
        let (e_d, e_b, d_n) = (
            self.design_offset_m,
            built.linkage.guide_offset_m,
            built.pitch_offset_m,
        );
        let mut delta = 0.0;
        let mut iterations = 0;
        let mut converged = false;
        loop {
            let [r2, dr2, ddr2] = self.profile.jet(psi0 + delta);
            // The pitch curve's derivatives in the frame of psi: p' = (r2' - e_d, r2),
            // p'' = (r2'' - r2, 2 r2' - e_d); outward normal N = (p'_y, -p'_x) / |p'|.
            let (tx, ty) = (dr2 - e_d, r2);
            let speed = tx.hypot(ty);
            let (nx, ny) = (ty / speed, -tx / speed);
            let (px, py) = (r2 + d_n * nx, e_d + d_n * ny);
            let (s, c) = delta.sin_cos();
            let residual = s * px + c * py - e_b;
            if residual == 0.0 || converged {
                return Ok((c * px - s * py, (c * nx - s * ny, s * nx + c * ny)));
            }
            // One polishing step after the tolerance is met (quadratic convergence: round-off), so
            // that differences of nearby machines are not differences of stopping points.
            converged = residual.abs() <= self.newton.residual_tol_m;
            let kappa = (tx * (2.0 * dr2 - e_d) - ty * (ddr2 - r2)) / speed.powi(3);
            let slope = (1.0 + d_n * kappa) * (s * tx + c * ty);
            let out_of_steps = !converged && iterations == self.newton.max_iterations;
            if !slope.is_finite() || slope == 0.0 || out_of_steps {
                return Err(AsBuiltStop::Contact {
                    stride_fraction: t,
                    iterations,
                    residual_m: residual.abs(),
                });
            }
            delta -= residual / slope;
            iterations += 1;
        }
    }
}

/// d theta4 / d x of the as-built loop at a nominal pose, by the implicit function theorem (the
/// linearized loop), in radians per metre.
///
/// Differentiating A + r3 w3 = H + r4 w4 (w = e^{i theta}) and dotting with w3 eliminates theta3:
/// d theta4 = [w3 . dA + dr3 - w3 . dH - cos(theta3 - theta4) dr4] / (r4 sin(theta3 - theta4)).
/// The roller centre A moves with the cam contact: along the guide u by dr2 = d_n / cos alpha for a
/// displaced pitch curve (the guide cuts the offset curve at the angle alpha), and for a guide moved by
/// de along its normal n by dA = n de + u tan(alpha) de (the contact slides along the tangent). So, with
/// D = r4 sin(theta3 - theta4): r1: -cos(theta3 - theta1) / D; r3: 1 / D; r4: -cos(theta3 - theta4) / D;
/// hip x: -cos theta3 / D; hip y: -sin theta3 / D; e: (sin(theta3 - theta2) + cos(theta3 - theta2)
/// tan alpha) / D; flank normal: cos(theta3 - theta2) / (cos alpha D); roller diameter: half of that.
pub fn loop_sensitivity_rad_per_m(linkage: &SliderCrank, pose: &Pose, feature: Feature) -> f64 {
    let (th3, th4) = (pose.theta3_rad, pose.theta4_rad);
    let d = linkage.r4_m * (th3 - th4).sin();
    let alpha = pose.pressure_angle_rad;
    let along_guide = (th3 - linkage.theta2_rad).cos();
    let numerator = match feature {
        Feature::R1 => -(th3 - linkage.theta1_rad).cos(),
        Feature::R3 => 1.0,
        Feature::R4 => -(th3 - th4).cos(),
        Feature::HipPivotX => -th3.cos(),
        Feature::HipPivotY => -th3.sin(),
        Feature::GuideOffset => (th3 - linkage.theta2_rad).sin() + along_guide * alpha.tan(),
        Feature::ProfileNormal => along_guide / alpha.cos(),
        Feature::RollerDiameter => 0.5 * along_guide / alpha.cos(),
    };
    numerator / d
}
