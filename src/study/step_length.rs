//! The step-length study (brief section 6): keep each leg's cam, change one link length or pivot
//! coordinate by a list of offsets, forward-solve both legs and report hip range, hip angles at heel
//! strike and toe-off, the curves raw and aligned, and the kinematic step length.
//!
//! **Events.** The data leg's heel strike (`[gait] data-leg`, the study's left) is t = 0; the other leg's
//! is half a stride later, exactly where its series is the data leg's series at heel strike
//! ([`crate::stages::trajectory::LegTrajectory::heel_strike_fraction`]): t_L = -dt mod 1 for a design whose left leg is
//! the right one shifted by dt (`phase-shift`), t_L = -s / N mod 1 for the study's circular shift of s of
//! N samples (`sample-shift`; 26/51 = 0.5098 for the thesis design). Toe-off is at t_HS + f_TO, with
//! f_TO the stance fraction (default `WINTER_TOE_OFF_FRACTION`).
//!
//! **Angles.** The forward solve gives the crank angle theta4; the hip flexion angle reported is theta4
//! less the design's crank offset (`hip-cam.crank-offset`, theta4 = hip + offset), and the design's hip
//! curve is its trajectory. Below, "hip(t)" is that hip angle.
//!
//! **Alignment.** Each leg's curve is aligned at its own heel strike: hip_al(t) = hip(t) - hip(t_HS) +
//! hip_design(t_HS). For the data leg this is hip(t) - hip(0) + hip_design(0).
//! (Aligning the other leg at t = 0 as well would pin both legs at the step-length instant and make the
//! aligned step length the design's for every variant.)
//!
//! **Step length** at the data leg's heel strike with the knee locked (brief section 6):
//! L (sin theta_lead - sin theta_trail), theta_lead the data leg's hip and theta_trail the other hip at t = 0,
//! L the leg length from hip joint to sole; from the raw and from the aligned curves.
//!
//! **Knees** (a design with a `[knee-cam]`, docs/theory.md section 4.4). The knee cams are forward-solved
//! on every variant by the same code as the hip cams (the knee linkage changed when
//! `StepLengthSettings::joint` is the knee, kept otherwise), knee figures as the hip's, and the step length
//! with the knees flexed is x_sole(lead) - x_sole(trail), x_sole = l_t sin(hip) + (L - l_t) sin(hip - knee),
//! l_t the walking model's thigh (`dynamics::body`); with straight knees it is the knee-locked one.

use std::fmt;
use std::str::FromStr;

use nalgebra::Vector2;
use serde::Serialize;

use super::forward::cam_leg_profile;
use super::StudyError;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::math::dynamics::body::{hanavan_body, Body};
use crate::math::kinematics::{
    design_crank_branch, CamGuide, CamProfile, CrankBranch, ForwardCurve, ForwardProblem,
    ForwardStop, NewtonSettings, SliderCrank,
};
use crate::stages::cam::{stride_fractions, CamLeg, CamSettings, CamStage};
use crate::stages::trajectory::{JointTrajectories, LegTrajectory};

/// Toe-off of natural-cadence walking at 62 % of the stride (stance phase about 60 to 62 %, Winter,
/// *The Biomechanics and Motor Control of Human Gait*, 1991). Default of `StepLengthSettings`.
pub const WINTER_TOE_OFF_FRACTION: f64 = 0.62;

/// The link length or pivot coordinate a study changes, by an offset in metres.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StudyVariable {
    /// r1 = |OH|: the hip pivot moved along the line from the cam centre.
    R1,
    /// r3 = |AB|: the coupler length.
    R3,
    /// r4 = |HB|: the crank length (the coupler-crank joint moved along the crank, as in the study).
    R4,
    /// The hip pivot's x coordinate (ground frame, cam centre at the origin); r1 and theta1 follow.
    HipX,
    /// The hip pivot's y coordinate; r1 and theta1 follow.
    HipY,
    /// The guide offset e from the cam centre, along the guide normal.
    GuideOffset,
}

impl StudyVariable {
    /// Every variable.
    pub const ALL: [StudyVariable; 6] = [
        Self::R1,
        Self::R3,
        Self::R4,
        Self::HipX,
        Self::HipY,
        Self::GuideOffset,
    ];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::R1 => "r1",
            Self::R3 => "r3",
            Self::R4 => "r4",
            Self::HipX => "hip-x",
            Self::HipY => "hip-y",
            Self::GuideOffset => "guide-offset",
        }
    }

    /// What it is, in words.
    pub fn description(self) -> &'static str {
        match self {
            Self::R1 => "distance cam centre to hip pivot",
            Self::R3 => "coupler length",
            Self::R4 => "crank length",
            Self::HipX => "hip pivot x",
            Self::HipY => "hip pivot y",
            Self::GuideOffset => "guide offset e",
        }
    }

    /// What it is in the linkage of `joint`: the hip's words, or for the knee's linkage "knee ..." with
    /// its pivot named the knee pivot.
    pub fn description_for(self, joint: Joint) -> String {
        match (joint, self) {
            (Joint::Hip, _) => self.description().to_string(),
            (Joint::Knee, Self::HipX) => "knee pivot x".to_string(),
            (Joint::Knee, Self::HipY) => "knee pivot y".to_string(),
            (Joint::Knee, _) => format!("knee {}", self.description()),
        }
    }

    /// The variable's value in a linkage, in metres.
    pub fn value_m(self, l: &SliderCrank) -> f64 {
        match self {
            Self::R1 => l.r1_m,
            Self::R3 => l.r3_m,
            Self::R4 => l.r4_m,
            Self::HipX => l.hip_pivot_m()[0],
            Self::HipY => l.hip_pivot_m()[1],
            Self::GuideOffset => l.guide_offset_m,
        }
    }

    /// The linkage with the variable changed by `offset_m`.
    pub fn apply(self, l: &SliderCrank, offset_m: f64) -> SliderCrank {
        let moved = |d: Vector2<f64>| {
            let h = l.hip_pivot_m() + d;
            SliderCrank {
                r1_m: h.norm(),
                theta1_rad: h[1].atan2(h[0]),
                ..*l
            }
        };
        match self {
            Self::R1 => SliderCrank {
                r1_m: l.r1_m + offset_m,
                ..*l
            },
            Self::R3 => SliderCrank {
                r3_m: l.r3_m + offset_m,
                ..*l
            },
            Self::R4 => SliderCrank {
                r4_m: l.r4_m + offset_m,
                ..*l
            },
            Self::HipX if offset_m == 0.0 => *l,
            Self::HipY if offset_m == 0.0 => *l,
            Self::HipX => moved(Vector2::new(offset_m, 0.0)),
            Self::HipY => moved(Vector2::new(0.0, offset_m)),
            Self::GuideOffset => SliderCrank {
                guide_offset_m: l.guide_offset_m + offset_m,
                ..*l
            },
        }
    }
}

impl fmt::Display for StudyVariable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A study variable's name that is not one (bad input: exit 2).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown study variable \"{name}\"; one of {} (or e)", StudyVariable::ALL.map(StudyVariable::name).join(", "))]
pub struct UnknownVariable {
    /// The name given, trimmed and in lower case.
    pub name: String,
}

impl FromStr for StudyVariable {
    type Err = UnknownVariable;
    fn from_str(s: &str) -> Result<Self, UnknownVariable> {
        let s = s.trim().to_ascii_lowercase();
        if s == "e" {
            return Ok(Self::GuideOffset);
        }
        Self::ALL
            .into_iter()
            .find(|v| v.name() == s)
            .ok_or(UnknownVariable { name: s })
    }
}

/// What a step-length study changes and reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepLengthSettings {
    /// The variable changed.
    pub variable: StudyVariable,
    /// Offsets added to the design's value, in metres (0 reproduces the design).
    pub offsets_m: Vec<f64>,
    /// Toe-off as a fraction of the stride after the leg's heel strike, in (0, 1).
    /// Default `WINTER_TOE_OFF_FRACTION` (0.62).
    pub toe_off_fraction: f64,
    /// The joint whose linkage the variable belongs to (the other joint's linkage is kept). Default hip;
    /// the knee needs a design with a `[knee-cam]`.
    pub joint: Joint,
}

impl StepLengthSettings {
    /// Settings with the default toe-off fraction.
    pub fn new(variable: StudyVariable, offsets_m: Vec<f64>) -> Self {
        StepLengthSettings {
            variable,
            offsets_m,
            toe_off_fraction: WINTER_TOE_OFF_FRACTION,
            joint: Joint::Hip,
        }
    }

    /// At least one offset, all finite; toe-off fraction in (0, 1).
    pub fn validate(&self) -> Result<(), StudyError> {
        if self.offsets_m.is_empty() {
            return Err(StudyError::NoOffsets);
        }
        if let Some(&o) = self.offsets_m.iter().find(|o| !o.is_finite()) {
            return Err(StudyError::NonFiniteOffset(o));
        }
        if !(self.toe_off_fraction > 0.0 && self.toe_off_fraction < 1.0) {
            return Err(StudyError::ToeOff(self.toe_off_fraction));
        }
        Ok(())
    }
}

/// Hip figures of one leg's curve (raw, or the design's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HipFigures {
    /// Smallest hip angle over the samples, in degrees.
    pub hip_min_deg: f64,
    /// Largest hip angle over the samples, in degrees.
    pub hip_max_deg: f64,
    /// hip_max - hip_min, in degrees.
    pub hip_range_deg: f64,
    /// Hip angle at the leg's heel strike, in degrees.
    pub hip_at_heel_strike_deg: f64,
    /// Hip angle at the leg's toe-off, in degrees.
    pub hip_at_toe_off_deg: f64,
}

/// One sample of a leg's curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvePoint {
    /// Stride fraction t (0 = right heel strike).
    pub stride_fraction: f64,
    /// Hip angle of the variant, in degrees.
    pub hip_deg: f64,
    /// Hip angle of the variant aligned at the leg's heel strike, in degrees.
    pub hip_aligned_deg: f64,
    /// Hip angle of the design, in degrees.
    pub hip_design_deg: f64,
}

/// The design's own figures for one leg.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignLeg {
    /// The leg.
    pub leg: Leg,
    /// Stride fraction of the leg's heel strike.
    pub heel_strike_fraction: f64,
    /// Stride fraction of the leg's toe-off.
    pub toe_off_fraction: f64,
    /// The crank branch the leg's cam runs on.
    pub crank_branch: CrankBranch,
    /// Hip figures of the design curve.
    #[serde(flatten)]
    pub figures: HipFigures,
}

/// One leg of one variant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegResult {
    /// The leg.
    pub leg: Leg,
    /// Hip figures of the raw curve.
    #[serde(flatten)]
    pub figures: HipFigures,
    /// Added to the raw curve to align it at heel strike: hip_design(t_HS) - hip(t_HS), in degrees.
    pub alignment_shift_deg: f64,
    /// Hip angle of the aligned curve at toe-off, in degrees.
    pub aligned_hip_at_toe_off_deg: f64,
    /// Largest |hip - hip_design| over the samples (raw), in radians.
    pub max_deviation_from_design_rad: f64,
    /// Most Newton steps at a sample.
    pub newton_iterations_max: u32,
    /// The curves at the design's samples.
    pub curve: Vec<CurvePoint>,
}

/// A leg of a variant that could not be solved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantFailure {
    /// The leg.
    pub leg: Leg,
    /// Where the solve stopped.
    pub stride_fraction: f64,
    /// The diagnostic in words.
    pub reason: String,
    /// The diagnostic.
    pub diagnostic: ForwardStop,
}

/// One variant of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepLengthVariant {
    /// Offset from the design's value, in metres.
    pub offset_m: f64,
    /// The variable's value, in metres.
    pub value_m: f64,
    /// The changed linkage.
    pub linkage: SliderCrank,
    /// Both legs solved.
    pub solved: bool,
    /// Legs that could not be solved.
    pub failures: Vec<VariantFailure>,
    /// Kinematic step length from the raw curves, in metres (both legs solved).
    pub step_length_raw_m: Option<f64>,
    /// Kinematic step length from the aligned curves, in metres (both legs solved).
    pub step_length_aligned_m: Option<f64>,
    /// The legs solved, right first.
    pub legs: Vec<LegResult>,
    /// The knees of a design with a `[knee-cam]` (absent for a hip-only design).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knee: Option<KneeVariant>,
}

impl StepLengthVariant {
    /// The result of one leg, if solved.
    pub fn leg(&self, leg: Leg) -> Option<&LegResult> {
        self.legs.iter().find(|l| l.leg == leg)
    }
}

/// The step-length study of a design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepLengthStudy {
    /// Design name.
    pub design: String,
    /// The variable changed.
    pub variable: StudyVariable,
    /// The variable in words ("knee ..." when it is the knee linkage's).
    pub variable_description: String,
    /// The design's value of the variable, in metres.
    pub design_value_m: f64,
    /// Leg length hip joint to sole, in metres.
    pub leg_length_m: f64,
    /// Toe-off fraction of the stride after heel strike.
    pub toe_off_fraction: f64,
    /// The design's figures, right leg first.
    pub design_legs: Vec<DesignLeg>,
    /// The design's kinematic step length, in metres.
    pub design_step_length_m: f64,
    /// The knee of a design with a `[knee-cam]`: its lengths, the design's knee figures and the
    /// knee-flexed step length (absent for a hip-only design).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knee: Option<KneeStepLength>,
    /// The variants, in the order of the offsets.
    pub variants: Vec<StepLengthVariant>,
}

impl StepLengthStudy {
    /// True when every variant solved.
    pub fn all_solved(&self) -> bool {
        self.variants.iter().all(|v| v.solved)
    }
}

/// The knee of a step-length study (a design with a `[knee-cam]`). Figures of the knee curves are the
/// hip's types holding knee flexion angles; their JSON names say `knee` (`study::joint_named`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KneeStepLength {
    /// The joint whose linkage the study changes.
    pub changed_joint: Joint,
    /// Hip joint to knee joint, in metres: the walking model's thigh (`dynamics::body`, the Hanavan table
    /// scaled to `dynamics.body.stature`).
    pub thigh_length_m: f64,
    /// Knee joint to sole, in metres: the leg length less the thigh (the shank, the locked ankle and
    /// whatever stands under it).
    pub below_knee_length_m: f64,
    /// The walking model's shank, knee to ankle, in metres (for comparison: not used by the formula).
    pub body_shank_length_m: f64,
    /// The walking model's ankle above the sole, in metres (for comparison: not used by the formula).
    pub body_ankle_height_m: f64,
    /// The design's knee figures, the data leg first.
    #[serde(serialize_with = "knee_named")]
    pub design_legs: Vec<DesignLeg>,
    /// The design's step length at the data leg's heel strike with both knees at their design angles,
    /// in metres.
    pub design_step_length_knee_flexed_m: f64,
}

/// The knee of one variant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KneeVariant {
    /// The knee linkage solved (changed when the study changes the knee's).
    pub linkage: SliderCrank,
    /// Both knees solved.
    pub solved: bool,
    /// Knees that could not be solved.
    #[serde(serialize_with = "knee_named")]
    pub failures: Vec<VariantFailure>,
    /// Step length with the knees flexed, from the raw hip and knee curves, in metres (all solved).
    pub step_length_knee_flexed_raw_m: Option<f64>,
    /// Step length with the knees flexed, from the aligned hip and knee curves, in metres (all solved).
    pub step_length_knee_flexed_aligned_m: Option<f64>,
    /// The knees solved, in the order of the study's legs.
    #[serde(serialize_with = "knee_named")]
    pub legs: Vec<LegResult>,
}

impl KneeVariant {
    /// The knee of one leg, if solved.
    pub fn leg(&self, leg: Leg) -> Option<&LegResult> {
        self.legs.iter().find(|l| l.leg == leg)
    }
}

fn knee_named<T: Serialize, S: serde::Serializer>(v: &T, s: S) -> Result<S::Ok, S::Error> {
    let value = serde_json::to_value(v).map_err(serde::ser::Error::custom)?;
    super::joint_named(value, Joint::Knee).serialize(s)
}

/// Kinematic step length L (sin theta_lead - sin theta_trail), in metres (brief section 6).
pub fn kinematic_step_length_m(leg_length_m: f64, lead_rad: f64, trail_rad: f64) -> f64 {
    leg_length_m * (lead_rad.sin() - trail_rad.sin())
}

/// Forward position of a leg's sole point under the ankle, from the hip joint, in metres (docs/theory.md
/// section 5): x = l_t sin(hip) + (L - l_t) sin(hip - knee), the thigh at the hip angle and the shank
/// with the locked ankle and what stands under it at hip - knee (segment angles of the walking model,
/// zero pointing down, knee flexion positive).
pub fn sole_point_x_m(leg_length_m: f64, thigh_length_m: f64, hip_rad: f64, knee_rad: f64) -> f64 {
    thigh_length_m * hip_rad.sin() + (leg_length_m - thigh_length_m) * (hip_rad - knee_rad).sin()
}

/// Step length with flexed knees, x_sole(lead) - x_sole(trail) of [`sole_point_x_m`], in metres, written
/// as the knee-locked step length plus what the knees change:
///
/// ```text
/// L (sin h_l - sin h_t) + (L - l_t) [(sin(h_l - k_l) - sin h_l) - (sin(h_t - k_t) - sin h_t)]
/// ```
///
/// so that with both knees at zero it is [`kinematic_step_length_m`] to the last bit. `lead` and `trail`
/// are (hip, knee) flexion angles in radians.
pub fn knee_flexed_step_length_m(
    leg_length_m: f64,
    thigh_length_m: f64,
    lead: (f64, f64),
    trail: (f64, f64),
) -> f64 {
    let bend = |(hip, knee): (f64, f64)| (hip - knee).sin() - hip.sin();
    kinematic_step_length_m(leg_length_m, lead.0, trail.0)
        + (leg_length_m - thigh_length_m) * (bend(lead) - bend(trail))
}

/// One joint's design cams as the study needs them.
#[derive(Debug, Clone, Copy)]
pub struct JointCams<'a> {
    /// The joint's cam settings (its linkage, crank offset, samples and Newton settings).
    pub settings: &'a CamSettings,
    /// Both legs' trajectories of the joint.
    pub trajectories: &'a JointTrajectories,
    /// The data leg's synthesized cam (`trajectories.data_leg`).
    pub given: &'a CamLeg,
    /// The other leg's.
    pub opposite: &'a CamLeg,
}

impl<'a> JointCams<'a> {
    /// The cams of both legs from a cam stage, or `None` when the stage lacks a leg.
    pub fn of(
        settings: &'a CamSettings,
        trajectories: &'a JointTrajectories,
        stage: &'a CamStage,
    ) -> Option<Self> {
        let [data_leg, other_leg] = trajectories.data_order();
        Some(JointCams {
            settings,
            trajectories,
            given: stage.leg(data_leg)?,
            opposite: stage.leg(other_leg)?,
        })
    }
}

/// One leg's fixed data in the study.
struct LegContext<'a> {
    leg: Leg,
    traj: &'a LegTrajectory,
    profile: CamProfile,
    branch: CrankBranch,
    heel_strike: f64,
    toe_off: f64,
    /// Crank angle minus joint angle (`<joint>-cam.crank-offset`), in radians.
    crank_offset_rad: f64,
    /// The design's joint angle at the samples, in radians.
    design_curve_rad: Vec<f64>,
}

impl LegContext<'_> {
    /// The design's joint angle at t, in radians.
    fn design_rad(&self, t: f64) -> f64 {
        self.traj.theta4(t)[0]
    }

    fn design_figures(&self) -> HipFigures {
        let (lo, hi) = bounds(&self.design_curve_rad);
        figures(
            lo,
            hi,
            self.design_rad(self.heel_strike),
            self.design_rad(self.toe_off),
        )
    }

    fn design_leg(&self) -> DesignLeg {
        DesignLeg {
            leg: self.leg,
            heel_strike_fraction: self.heel_strike,
            toe_off_fraction: self.toe_off,
            crank_branch: self.branch,
            figures: self.design_figures(),
        }
    }
}

fn bounds(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        })
}

fn figures(lo: f64, hi: f64, heel_strike_rad: f64, toe_off_rad: f64) -> HipFigures {
    HipFigures {
        hip_min_deg: lo.to_degrees(),
        hip_max_deg: hi.to_degrees(),
        hip_range_deg: (hi - lo).to_degrees(),
        hip_at_heel_strike_deg: heel_strike_rad.to_degrees(),
        hip_at_toe_off_deg: toe_off_rad.to_degrees(),
    }
}

/// One joint in the study: its legs (the data leg first), base linkage, samples and Newton settings.
struct JointContext<'a> {
    legs: Vec<LegContext<'a>>,
    data_leg: Leg,
    base: SliderCrank,
    ts: Vec<f64>,
    newton: NewtonSettings,
}

impl<'a> JointContext<'a> {
    fn new(cams: JointCams<'a>, toe_off_fraction: f64) -> Result<Self, StudyError> {
        let s = cams.settings;
        let traj = cams.trajectories;
        let ts = stride_fractions(s);
        let mut legs = Vec::new();
        for (leg, cam) in traj
            .data_order()
            .into_iter()
            .zip([cams.given, cams.opposite])
        {
            if cam.leg != leg {
                return Err(StudyError::WrongLeg {
                    expected: leg,
                    found: cam.leg,
                });
            }
            let leg_traj = traj.leg(leg);
            let profile = cam_leg_profile(cam).map_err(|e| StudyError::Profile(leg, e))?;
            let branch = design_crank_branch(&s.linkage, s.theta4_jet(leg_traj, 0.0)[0])
                .map_err(|e| StudyError::DesignPose(leg, e))?;
            let heel_strike = leg_traj.heel_strike_fraction;
            legs.push(LegContext {
                leg,
                traj: leg_traj,
                profile,
                branch,
                heel_strike,
                toe_off: (heel_strike + toe_off_fraction).rem_euclid(1.0),
                crank_offset_rad: s.crank_offset_rad,
                design_curve_rad: ts.iter().map(|&t| leg_traj.theta4(t)[0]).collect(),
            });
        }
        Ok(JointContext {
            legs,
            data_leg: traj.data_leg,
            base: s.linkage,
            ts,
            newton: s.newton,
        })
    }

    /// The design's (lead, trail) joint angles at the data leg's heel strike, in radians.
    fn design_at_zero_rad(&self) -> (f64, f64) {
        (self.legs[0].design_rad(0.0), self.legs[1].design_rad(0.0))
    }

    /// Both legs forward-solved on `linkage` (the cams made for the base linkage).
    fn solve(
        &self,
        linkage: SliderCrank,
        variable: StudyVariable,
        offset_m: f64,
    ) -> Result<JointSolve, StudyError> {
        let mut legs = Vec::new();
        let mut failures = Vec::new();
        let mut trail_at_zero = None;
        for ctx in &self.legs {
            let problem = ForwardProblem::new(
                &ctx.profile,
                CamGuide::of(&self.base),
                linkage,
                ctx.branch,
                self.newton,
            )
            .map_err(|source| StudyError::Variant {
                variable,
                offset_m,
                source,
            })?;
            match solve_leg(ctx, &problem, &self.ts) {
                Ok((result, at_zero)) => {
                    if ctx.leg != self.data_leg {
                        trail_at_zero = Some(at_zero);
                    }
                    legs.push(result);
                }
                Err(stop) => failures.push(VariantFailure {
                    leg: ctx.leg,
                    stride_fraction: stop.stride_fraction(),
                    reason: stop.to_string(),
                    diagnostic: stop,
                }),
            }
        }
        // (lead, trail) joint angles at t = 0, raw and aligned, when both legs solved. The lead's raw angle
        // is its heel-strike figure, its aligned one the design's (aligned at its own heel strike).
        let at_zero = match (failures.is_empty(), trail_at_zero) {
            (true, Some((trail_raw, trail_aligned))) => Some(AtZero {
                raw: (
                    legs[0].figures.hip_at_heel_strike_deg.to_radians(),
                    trail_raw,
                ),
                aligned: (self.legs[0].design_rad(0.0), trail_aligned),
            }),
            _ => None,
        };
        Ok(JointSolve {
            legs,
            failures,
            at_zero,
        })
    }
}

/// Both legs of one joint in one variant.
struct JointSolve {
    legs: Vec<LegResult>,
    failures: Vec<VariantFailure>,
    /// The joint angles at t = 0; `None` unless both legs solved.
    at_zero: Option<AtZero>,
}

/// (lead, trail) joint angles of one joint at the data leg's heel strike (t = 0), in radians.
struct AtZero {
    /// From the raw curves.
    raw: (f64, f64),
    /// From the curves aligned at each leg's heel strike.
    aligned: (f64, f64),
}

/// The walking model's body of a design (`dynamics::body`, the one source of segment lengths).
fn design_body(design: &Design) -> Result<Body, StudyError> {
    let s = &design.dynamics;
    hanavan_body(s.body_mass_kg, s.stature_m).map_err(StudyError::Body)
}

/// Runs the study: `hip` holds the design's synthesized hip cams, `knee` the knee cams of a design with
/// a `[knee-cam]` (needed when `settings.joint` is the knee).
pub fn step_length_study(
    design: &Design,
    hip: JointCams,
    knee: Option<JointCams>,
    settings: &StepLengthSettings,
) -> Result<StepLengthStudy, StudyError> {
    settings.validate()?;
    let hip_joint = JointContext::new(hip, settings.toe_off_fraction)?;
    let knee_joint = knee
        .map(|k| JointContext::new(k, settings.toe_off_fraction))
        .transpose()?;
    let changed = match (settings.joint, &knee_joint) {
        (Joint::Hip, _) => &hip_joint,
        (Joint::Knee, Some(k)) => k,
        (Joint::Knee, None) => return Err(StudyError::NoKneeCam),
    };
    let leg_length_m = design.body.leg_length_m;
    let (lead, trail) = hip_joint.design_at_zero_rad();
    let design_step_length_m = kinematic_step_length_m(leg_length_m, lead, trail);
    let knee_study = match &knee_joint {
        Some(k) => {
            let body = design_body(design)?;
            let thigh_length_m = body.thigh.length_m;
            let (knee_lead, knee_trail) = k.design_at_zero_rad();
            Some(KneeStepLength {
                changed_joint: settings.joint,
                thigh_length_m,
                below_knee_length_m: leg_length_m - thigh_length_m,
                body_shank_length_m: body.shank.length_m,
                body_ankle_height_m: body.ankle_height_m,
                design_legs: k.legs.iter().map(LegContext::design_leg).collect(),
                design_step_length_knee_flexed_m: knee_flexed_step_length_m(
                    leg_length_m,
                    thigh_length_m,
                    (lead, knee_lead),
                    (trail, knee_trail),
                ),
            })
        }
        None => None,
    };
    let mut variants = Vec::with_capacity(settings.offsets_m.len());
    for &offset_m in &settings.offsets_m {
        let linkage_of = |joint: &JointContext| {
            if std::ptr::eq(joint, changed) {
                settings.variable.apply(&joint.base, offset_m)
            } else {
                joint.base
            }
        };
        let changed_linkage = linkage_of(changed);
        changed_linkage
            .validate()
            .map_err(|source| StudyError::Variant {
                variable: settings.variable,
                offset_m,
                source,
            })?;
        let hips = hip_joint.solve(linkage_of(&hip_joint), settings.variable, offset_m)?;
        let (raw, aligned) = match hips.at_zero {
            Some(AtZero {
                raw: (lead_raw, trail_raw),
                aligned: (lead_aligned, trail_aligned),
            }) => (
                Some(kinematic_step_length_m(leg_length_m, lead_raw, trail_raw)),
                Some(kinematic_step_length_m(
                    leg_length_m,
                    lead_aligned,
                    trail_aligned,
                )),
            ),
            None => (None, None),
        };
        let knee_variant = match (&knee_joint, &knee_study) {
            (Some(k), Some(ks)) => {
                let linkage = linkage_of(k);
                let knees = k.solve(linkage, settings.variable, offset_m)?;
                let flexed = |pick: fn(&AtZero) -> (f64, f64)| {
                    let (h, n) = (pick(hips.at_zero.as_ref()?), pick(knees.at_zero.as_ref()?));
                    Some(knee_flexed_step_length_m(
                        leg_length_m,
                        ks.thigh_length_m,
                        (h.0, n.0),
                        (h.1, n.1),
                    ))
                };
                Some(KneeVariant {
                    linkage,
                    solved: knees.failures.is_empty(),
                    step_length_knee_flexed_raw_m: flexed(|z| z.raw),
                    step_length_knee_flexed_aligned_m: flexed(|z| z.aligned),
                    failures: knees.failures,
                    legs: knees.legs,
                })
            }
            _ => None,
        };
        variants.push(StepLengthVariant {
            offset_m,
            value_m: settings.variable.value_m(&changed_linkage),
            linkage: linkage_of(&hip_joint),
            solved: hips.failures.is_empty() && knee_variant.as_ref().is_none_or(|k| k.solved),
            failures: hips.failures,
            step_length_raw_m: raw,
            step_length_aligned_m: aligned,
            legs: hips.legs,
            knee: knee_variant,
        });
    }
    Ok(StepLengthStudy {
        design: design.name.clone(),
        variable: settings.variable,
        variable_description: settings.variable.description_for(settings.joint),
        design_value_m: settings.variable.value_m(&changed.base),
        leg_length_m,
        toe_off_fraction: settings.toe_off_fraction,
        design_legs: hip_joint.legs.iter().map(LegContext::design_leg).collect(),
        design_step_length_m,
        knee: knee_study,
        variants,
    })
}

/// One leg of a variant; also returns its joint angle at t = 0, raw and aligned, in radians. Joint
/// angles are the crank angles theta4 less the crank offset.
fn solve_leg(
    ctx: &LegContext,
    problem: &ForwardProblem,
    ts: &[f64],
) -> Result<(LegResult, (f64, f64)), ForwardStop> {
    let curve: ForwardCurve = problem.solve(ts)?;
    let at = |t: f64| {
        problem
            .pose_at(t, curve.nearest_theta4_rad(t))
            .map(|s| s.theta4_rad - ctx.crank_offset_rad)
    };
    let heel_strike = at(ctx.heel_strike)?;
    let toe_off = at(ctx.toe_off)?;
    let shift = ctx.design_rad(ctx.heel_strike) - heel_strike;
    let hip: Vec<f64> = curve
        .theta4_rad()
        .iter()
        .map(|x| x - ctx.crank_offset_rad)
        .collect();
    let (lo, hi) = bounds(&hip);
    let max_dev = hip
        .iter()
        .zip(&ctx.design_curve_rad)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let points = curve
        .samples
        .iter()
        .zip(&hip)
        .zip(&ctx.design_curve_rad)
        .map(|((s, h), d)| CurvePoint {
            stride_fraction: s.stride_fraction,
            hip_deg: h.to_degrees(),
            hip_aligned_deg: (h + shift).to_degrees(),
            hip_design_deg: d.to_degrees(),
        })
        .collect();
    let at_zero = hip.first().copied().unwrap_or(f64::NAN);
    let result = LegResult {
        leg: ctx.leg,
        figures: figures(lo, hi, heel_strike, toe_off),
        alignment_shift_deg: shift.to_degrees(),
        aligned_hip_at_toe_off_deg: (toe_off + shift).to_degrees(),
        max_deviation_from_design_rad: max_dev,
        newton_iterations_max: curve
            .samples
            .iter()
            .map(|s| s.newton_iterations)
            .max()
            .unwrap_or(0),
        curve: points,
    };
    Ok((result, (at_zero, at_zero + shift)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::Branch;

    fn link() -> SliderCrank {
        SliderCrank {
            r1_m: 0.127,
            r3_m: 0.094,
            r4_m: 0.066,
            theta1_rad: -1.2,
            theta2_rad: -1.5,
            guide_offset_m: 0.001,
            branch: Branch::Outward,
        }
    }

    #[test]
    fn variables_change_what_they_name() {
        let l = link();
        for v in StudyVariable::ALL {
            let changed = v.apply(&l, 0.003);
            assert!(
                (v.value_m(&changed) - v.value_m(&l) - 0.003).abs() < 1e-15,
                "{v}"
            );
            assert_eq!(v.apply(&l, 0.0), l, "{v}");
            assert_eq!(v.name().parse::<StudyVariable>().unwrap(), v);
        }
        let moved = StudyVariable::HipX.apply(&l, 0.003);
        assert!((moved.hip_pivot_m()[1] - l.hip_pivot_m()[1]).abs() < 1e-15);
        assert_eq!(
            "e".parse::<StudyVariable>().unwrap(),
            StudyVariable::GuideOffset
        );
        let e = " R2 ".parse::<StudyVariable>().unwrap_err();
        assert_eq!(e, UnknownVariable { name: "r2".into() });
        assert!(
            e.to_string()
                .starts_with("unknown study variable \"r2\"; one of "),
            "{e}"
        );
        assert!(
            e.to_string().contains("hip-x") && e.to_string().ends_with(" (or e)"),
            "{e}"
        );
    }

    #[test]
    fn step_length_of_symmetric_legs() {
        // 20 deg flexion ahead, 10 deg extension behind, L = 0.93 m.
        let s = kinematic_step_length_m(0.93, 20f64.to_radians(), (-10f64).to_radians());
        assert!((s - 0.93 * (0.3420201433256687 + 0.17364817766693033)).abs() < 1e-15);
    }

    #[test]
    fn settings_are_validated() {
        let mut s = StepLengthSettings::new(StudyVariable::R4, vec![0.0]);
        assert!(s.validate().is_ok());
        s.toe_off_fraction = 1.0;
        assert!(matches!(s.validate(), Err(StudyError::ToeOff(_))));
        s.toe_off_fraction = 0.6;
        s.offsets_m = vec![f64::NAN];
        assert!(matches!(s.validate(), Err(StudyError::NonFiniteOffset(_))));
        s.offsets_m.clear();
        assert!(matches!(s.validate(), Err(StudyError::NoOffsets)));
    }
}

#[cfg(test)]
#[path = "step_length_knee_tests.rs"]
mod knee_tests;
