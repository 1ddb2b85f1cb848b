//! The checked design, in SI units. Field names carry their unit.

use crate::core::legs::Leg;
use crate::core::sampling::Sampling;
use crate::io::catalog::motors::{Gearmotor, MotorCatalog};
use crate::io::catalog::rollers::FollowerCatalog;
use crate::io::catalog::worm_sets::WormSetCatalog;
use crate::math::gait::FitMethod;
use crate::math::gait::{GaitTable, HarmonicSelection, PeriodConvention};
use crate::math::kinematics::{Branch, SliderCrank};
use crate::math::strength::{
    FootReleaseGeometry, Material, Motor, ShaftSpec, StepMotor, WormGeometry,
};
use serde::Serialize;

/// A checked design: every value present, finite, in range and in SI units.
#[derive(Debug, Clone, Serialize)]
pub struct Design {
    /// Design name (file stem unless `name` is given); names the output folder.
    pub name: String,
    /// Free text.
    pub description: String,
    /// Gait data and trajectory fitting.
    pub gait: GaitSpec,
    /// The body the orthosis fits.
    pub body: BodySpec,
    /// The hip cam's slider-crank linkage.
    pub hip_cam: HipCamSpec,
    /// The knee cam's slider-crank linkage (`[knee-cam]`), for the knee-release variants; left out of the
    /// resolved design's JSON (and its hash) when the file has none, so hip-only designs are unchanged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knee_cam: Option<KneeCamSpec>,
    /// Limits of the kinematic checks.
    pub limits: KinematicLimits,
    /// Newton iteration settings.
    pub solver: SolverSpec,
    /// The loads the design file states (`[load-case]`), if it gives any: an override of the walking
    /// dynamics' loads, or figures to compare them with.
    pub load_case: Option<LoadCase>,
    /// The foot-release drive, if the design has one.
    pub foot_release: Option<FootRelease>,
    /// Optimizer settings.
    pub optimize: OptimizeSettings,
    /// Manufacturing tolerances (`[tolerances]`, `gaitcam study tolerance`); left out of the resolved
    /// design's JSON (and its hash) when the file writes none, so designs without them are unchanged.
    #[serde(skip_serializing_if = "super::ManufacturingTolerances::all_assumed")]
    pub tolerances: super::ManufacturingTolerances,
    /// The walking model (`[dynamics]`).
    pub dynamics: crate::math::dynamics::settings::DynamicsSettings,
    /// Where the roller catalog came from.
    pub catalog_source: String,
    /// The roller follower catalog.
    #[serde(skip)]
    pub catalog: FollowerCatalog,
    /// Where the motor catalog came from.
    pub motor_catalog_source: String,
    /// Where the worm-set catalog came from.
    pub worm_catalog_source: String,
    /// The motor catalog (step motors, gearmotors).
    #[serde(skip)]
    pub motor_catalog: MotorCatalog,
    /// The worm-set catalog.
    #[serde(skip)]
    pub worm_catalog: WormSetCatalog,
    /// SHA-256 of the resolved design (hex, first 16 digits), for drawings and reports.
    pub content_hash: String,
}

/// Where gait data come from.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "kebab-case", tag = "kind", content = "path")]
pub enum DataSource {
    /// Winter's natural-cadence table, embedded in gaitcam.
    Winter,
    /// A CSV file (path resolved against the design file's folder).
    Csv(String),
    /// An OpenSim Storage file, `.mot` or `.sto` (path resolved against the design file's folder).
    Storage(String),
}

/// How the opposite leg's series is made.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "method")]
pub enum OppositeLeg {
    /// The study's way: circularly shift the samples by `shift_samples` before fitting.
    SampleShift {
        /// x'_n = x_{(n + shift) mod N}.
        shift_samples: usize,
    },
    /// The exact way: shift the fitted series by a stride fraction.
    PhaseShift {
        /// Stride fraction (0.5 = half a stride).
        phase_shift: f64,
    },
}

/// Gait data and how they become trajectories.
#[derive(Debug, Clone, Serialize)]
pub struct GaitSpec {
    /// The data set.
    pub data: DataSource,
    /// The data, read and checked.
    #[serde(skip)]
    pub table: GaitTable,
    /// Period convention of the Fourier fit.
    pub period: PeriodConvention,
    /// Duration of one stride.
    pub stride_period_s: f64,
    /// Toe-off (end of stance) as a stride fraction after heel strike.
    pub toe_off_fraction: f64,
    /// The hip trajectory.
    pub hip: JointFit,
    /// The knee trajectory (the walking model's; default: Winter's knee, harmonics 1-6 and 8).
    pub knee: JointFit,
    /// The ankle trajectory (the walking model's; default: Winter's ankle, harmonics 1-5, 7 and 9).
    pub ankle: JointFit,
    /// The leg whose data are the table as given (`data-leg`); the other leg follows the opposite-leg rule.
    pub data_leg: Leg,
    /// How the opposite leg's hip series is made.
    pub opposite_leg: OppositeLeg,
}

/// The fit of one joint's data.
#[derive(Debug, Clone, Serialize)]
pub struct JointFit {
    /// Column of the data (degrees).
    pub column: String,
    /// Harmonics to keep, or a max error for automatic selection.
    pub selection: HarmonicSelection,
    /// Least squares or minimax.
    pub method: FitMethod,
    /// Fit the negated data, as the study did for the hip (theta4 = -series).
    pub negate: bool,
    /// A designed trajectory (`key-points`, degrees) fitted instead of the data column: resampled on
    /// [`crate::math::gait::BEZIER_RESAMPLE_POINTS`] points over the stride (closed convention).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub key_points: Option<crate::math::gait::BezierCurve>,
}

/// The body the orthosis fits.
#[derive(Debug, Clone, Serialize)]
pub struct BodySpec {
    /// Leg length from hip joint to sole, for the kinematic step length.
    pub leg_length_m: f64,
}

/// The hip cam's cam-modulated slider crank (brief section 3): the fields every cam has (`linkage`,
/// `roller_diameter_m`, `synthesis`, as [`CamGeometrySpec`]) and the hip drive's strength fields. The
/// groups are flattened so that the resolved design's JSON (and its hash) keeps its field order.
#[derive(Debug, Clone, Serialize)]
pub struct HipCamSpec {
    /// Samples and linkage.
    #[serde(flatten)]
    pub linkage: CamLinkageSpec,
    /// Catalog designation of the roller follower (`follower`); `None`: the catalog entry of the diameter.
    pub follower: Option<String>,
    /// Roller follower diameter (the named follower's when `follower` is given).
    pub roller_diameter_m: f64,
    /// Roller width (contact length); `None`: the catalog entry's.
    pub roller_width_m: Option<f64>,
    /// Safety factor of the follower selection.
    pub follower_safety_factor: f64,
    /// Cam material.
    pub cam_material: Material,
    /// Roller material.
    pub roller_material: Material,
    /// Cam shaft.
    pub shaft: ShaftSpec,
    /// Hip worm reducer, if given.
    pub reducer: Option<WormGeometry>,
    /// Hip motor behind the reducer, if given as a table (`[hip-cam.motor]`).
    pub motor: Option<Motor>,
    /// Hip gearmotor named from the motor catalog (`[hip-cam] motor = "<model>"`), on the cam shaft.
    pub gearmotor: Option<Gearmotor>,
    /// Rim, link bars, sampling rule and Newton's first guess.
    #[serde(flatten)]
    pub synthesis: CamSynthesisSpec,
}

/// The samples and linkage of one cam-modulated slider crank (`[hip-cam]`, `[knee-cam]`).
#[derive(Debug, Clone, Serialize)]
pub struct CamLinkageSpec {
    /// Samples per stride for synthesis.
    pub samples: usize,
    /// Distance cam centre O to the joint's pivot H, m.
    pub r1_m: f64,
    /// Coupler length AB, m.
    pub r3_m: f64,
    /// Crank length HB (fixed to the driven segment), m.
    pub r4_m: f64,
    /// Direction of O->H, rad.
    pub theta1_rad: f64,
    /// Direction of the follower guide, rad.
    pub theta2_rad: f64,
    /// Signed offset of the guide from O along its normal, m.
    pub guide_offset_m: f64,
    /// Assembly branch.
    pub branch: Branch,
    /// Angle of the crank on the driven segment: theta4 = joint flexion + offset, rad.
    pub crank_offset_rad: f64,
}

/// The rim, link bars, sampling and Newton's first guess of one cam-modulated slider crank.
#[derive(Debug, Clone, Serialize)]
pub struct CamSynthesisSpec {
    /// Rim of cam material outside the groove's outer flank, m.
    pub rim_width_m: f64,
    /// The coupler and crank bars and the follower's moving mass (`[<cam>.links]`), for the linkage's
    /// inertia at the joint.
    pub link_bars: crate::math::kinematics::LinkBars,
    /// Sampling rule: periodic t = i/N or the study's closed t = i/(N-1).
    pub sampling: Sampling,
    /// Newton's first guess for r2 at the first sample, m.
    pub first_guess_r2_m: f64,
    /// Newton's first guess for theta3 at the first sample, rad.
    pub first_guess_theta3_rad: f64,
}

/// The fields every cam-modulated slider crank has, read by one reader for `[hip-cam]` and `[knee-cam]`
/// (`design::cam_fields::cam_geometry`).
#[derive(Debug, Clone, Serialize)]
pub struct CamGeometrySpec {
    /// Samples and linkage.
    #[serde(flatten)]
    pub linkage: CamLinkageSpec,
    /// Roller follower diameter, m.
    pub roller_diameter_m: f64,
    /// Rim, link bars, sampling rule and Newton's first guess.
    #[serde(flatten)]
    pub synthesis: CamSynthesisSpec,
}

impl CamLinkageSpec {
    /// The slider-crank linkage.
    pub fn linkage(&self) -> SliderCrank {
        SliderCrank {
            r1_m: self.r1_m,
            r3_m: self.r3_m,
            r4_m: self.r4_m,
            theta1_rad: self.theta1_rad,
            theta2_rad: self.theta2_rad,
            guide_offset_m: self.guide_offset_m,
            branch: self.branch,
        }
    }
}

/// How the knee cam is driven from the hip cam's shaft (`[knee-cam.drive]`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CamDrive {
    /// Knee cam revolutions per hip cam revolution (one revolution a stride); only 1 is accepted.
    pub ratio: f64,
    /// Angle by which the knee cam's shaft leads the hip cam's in their sense of rotation, rad: the knee
    /// cam's frame is turned by it, so its profile and its t = 0 mark are drawn at theta2 + phase.
    pub phase_rad: f64,
}

/// The knee cam (`[knee-cam]`): its linkage, roller and sampling, its limits and its drive.
#[derive(Debug, Clone, Serialize)]
pub struct KneeCamSpec {
    /// Linkage, roller, sampling (the same fields as `[hip-cam]`).
    pub geometry: CamGeometrySpec,
    /// Limits of its kinematic checks (`[knee-cam.limits]`, default the design's `[limits]`).
    pub limits: KinematicLimits,
    /// Its drive from the hip cam's shaft.
    pub drive: CamDrive,
}

/// Limits of the kinematic checks.
#[derive(Debug, Clone, Serialize)]
pub struct KinematicLimits {
    /// Largest allowed |pressure angle|.
    pub pressure_angle_max_rad: f64,
    /// Smallest allowed flank radius of curvature, as a multiple of the roller radius.
    pub flank_curvature_ratio_min: f64,
    /// Smallest allowed transmission angle.
    pub transmission_angle_min_rad: f64,
    /// Largest allowed transmission angle.
    pub transmission_angle_max_rad: f64,
}

impl Default for KinematicLimits {
    /// The limits of `[limits]` when the file gives none: |pressure angle| <= 30 deg, flank radius
    /// >= 1.5 roller radii, transmission angle 40 .. 140 deg (Norton, Design of Machinery, sec. 4.10, 8.8).
    fn default() -> Self {
        KinematicLimits {
            pressure_angle_max_rad: 30f64.to_radians(),
            flank_curvature_ratio_min: 1.5,
            transmission_angle_min_rad: 40f64.to_radians(),
            transmission_angle_max_rad: 140f64.to_radians(),
        }
    }
}

/// Newton iteration settings for the vector loop.
#[derive(Debug, Clone, Serialize)]
pub struct SolverSpec {
    /// Both residual components below this ends the iteration.
    pub residual_tolerance_m: f64,
    /// Iteration cap per solve.
    pub max_iterations: u32,
}

/// What a design's `[load-case]` is for (`use`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoadCaseUse {
    /// The strength checks and the optimizer read the stated loads instead of the walking dynamics'.
    Override,
    /// The stated figures are reported beside the simulated loads (and checked for consistency); the
    /// checks read the simulated loads.
    Compare,
}

/// Loads on the hip drive stated by the design file (brief section 4).
#[derive(Debug, Clone, Serialize)]
pub struct LoadCase {
    /// What the stated loads are for.
    #[serde(rename = "use")]
    pub use_: LoadCaseUse,
    /// Peak hip moment (applied at every phase as an envelope when no curve is given).
    pub hip_moment_peak_n_m: f64,
    /// Optional CSV of the hip moment over the stride (`stride_fraction,hip_moment_n_m`).
    pub hip_moment_curve: Option<String>,
    /// The curve's samples (empty without a curve).
    pub hip_moment_samples: Vec<crate::core::loads::MomentSample>,
    /// Peak hip power.
    pub hip_power_peak_w: Option<f64>,
    /// Peak cam-follower contact force from the study's simulation.
    pub follower_force_peak_n: f64,
    /// Peak vertical ground force on one foot.
    pub ground_force_peak_n: f64,
    /// Peak knee moment (`knee-moment-peak`), applied at every phase of a knee cam as an envelope, N*m:
    /// the design's own figure (the study states no knee moment). Left out of the resolved design's JSON
    /// (and its hash) when the file has none, so hip-only designs are unchanged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knee_moment_peak_n_m: Option<f64>,
}

impl LoadCase {
    /// The load case as the load history the strength checks and the optimizer read.
    pub fn load_history(&self) -> crate::core::loads::LoadHistory {
        use crate::core::loads::{JointMoment, LoadHistory, LoadSource};
        let (source, hip_moment) =
            match (&self.hip_moment_curve, self.hip_moment_samples.is_empty()) {
                (Some(file), false) => (
                    LoadSource::LoadCaseCurve { file: file.clone() },
                    JointMoment::Curve {
                        samples: self.hip_moment_samples.clone(),
                    },
                ),
                _ => (
                    LoadSource::LoadCaseEnvelope,
                    JointMoment::Envelope {
                        peak_n_m: self.hip_moment_peak_n_m,
                    },
                ),
            };
        LoadHistory {
            source,
            moment: hip_moment,
            follower_force_peak_n: Some(self.follower_force_peak_n),
            power_peak_w: self.hip_power_peak_w,
            ground_force_peak_n: self.ground_force_peak_n,
        }
    }
}

impl LoadCase {
    /// The load case's knee moment as the load history a knee cam's strength checks read: its
    /// `knee-moment-peak` at every phase (an envelope), when it states one. No follower force or power:
    /// the study's figures are the hip's.
    pub fn knee_load_history(&self) -> Option<crate::core::loads::LoadHistory> {
        use crate::core::loads::{JointMoment, LoadHistory, LoadSource};
        Some(LoadHistory {
            source: LoadSource::LoadCaseKneeEnvelope,
            moment: JointMoment::Envelope {
                peak_n_m: self.knee_moment_peak_n_m?,
            },
            follower_force_peak_n: None,
            power_peak_w: None,
            ground_force_peak_n: self.ground_force_peak_n,
        })
    }
}

impl Design {
    /// The design's load case when it overrides the walking dynamics' loads.
    pub fn load_override(&self) -> Option<&LoadCase> {
        self.load_case
            .as_ref()
            .filter(|l| l.use_ == LoadCaseUse::Override)
    }
}

/// The foot-release drive (brief section 5).
#[derive(Debug, Clone, Serialize)]
pub struct FootRelease {
    /// Retraction stroke of the lower plate.
    pub stroke_m: f64,
    /// Height of the plate stack.
    pub plate_stack_m: f64,
    /// Fraction of the stride the release motion takes.
    pub release_fraction: f64,
    /// Ground force applied in every position for the self-locked strength check.
    pub test_ground_force_n: f64,
    /// Peak running torque on the worm wheel (simulation).
    pub wheel_running_torque_peak_n_m: f64,
    /// The crank-slider geometry.
    pub geometry: FootReleaseGeometry,
    /// The worm set.
    pub worm: WormGeometry,
    /// The worm set's catalog designation when the design names one (`worm = "<designation>"`).
    pub worm_from_catalog: Option<String>,
    /// The step motor.
    pub motor: StepMotor,
    /// The step motor's catalog model when the design names one (`motor = "<model>"`).
    pub motor_from_catalog: Option<String>,
    /// Safety factor on the step motor's torques.
    pub motor_safety_factor: f64,
    /// Required safety factor of the worm wheel's momentary overload capacity.
    pub worm_overload_safety_factor: f64,
}

impl HipCamSpec {
    /// The linkage of this design.
    pub fn linkage(&self) -> SliderCrank {
        self.linkage.linkage()
    }

    /// The fields the hip cam shares with every cam-modulated slider crank.
    pub fn geometry(&self) -> CamGeometrySpec {
        CamGeometrySpec {
            linkage: self.linkage.clone(),
            roller_diameter_m: self.roller_diameter_m,
            synthesis: self.synthesis.clone(),
        }
    }
}

/// A variable the optimizer may change (a `[hip-cam]` field).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DesignVariable {
    /// `r1`, m.
    R1,
    /// `r3`, m.
    R3,
    /// `r4`, m.
    R4,
    /// `guide-offset`, m.
    GuideOffset,
    /// `crank-offset`, rad.
    CrankOffset,
}

impl DesignVariable {
    /// Every variable.
    pub const ALL: [DesignVariable; 5] = [
        DesignVariable::R1,
        DesignVariable::R3,
        DesignVariable::R4,
        DesignVariable::GuideOffset,
        DesignVariable::CrankOffset,
    ];

    /// The `[hip-cam]` key.
    pub fn key(self) -> &'static str {
        match self {
            DesignVariable::R1 => "r1",
            DesignVariable::R3 => "r3",
            DesignVariable::R4 => "r4",
            DesignVariable::GuideOffset => "guide-offset",
            DesignVariable::CrankOffset => "crank-offset",
        }
    }

    /// True for lengths (m), false for angles (rad).
    pub fn is_length(self) -> bool {
        !matches!(self, DesignVariable::CrankOffset)
    }

    /// The bounds of `[optimize.bounds]` when the file gives none, about the variable's value in the cam
    /// being optimized, SI: a link length 0.6 to 1.6 times its value, the guide offset +-25 mm, the crank
    /// offset +-30 deg. The same rule for the hip cam's and the knee cam's variables.
    pub fn default_bounds(self, current: f64) -> (f64, f64) {
        match self {
            DesignVariable::GuideOffset => (current - 0.025, current + 0.025),
            DesignVariable::CrankOffset => {
                (current - 30f64.to_radians(), current + 30f64.to_radians())
            }
            _ => (0.6 * current, 1.6 * current),
        }
    }
}

/// An objective term of the optimizer: the peak over the cycle of a quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ObjectiveTerm {
    /// Cam outer radius, m.
    CamSize,
    /// Peak follower normal force under the envelope hip moment, N.
    FollowerForce,
    /// Peak |pressure angle|, rad.
    PressureAngle,
}

impl ObjectiveTerm {
    /// Every term.
    pub const ALL: [ObjectiveTerm; 3] = [
        ObjectiveTerm::CamSize,
        ObjectiveTerm::FollowerForce,
        ObjectiveTerm::PressureAngle,
    ];

    /// Design-file name.
    pub fn key(self) -> &'static str {
        match self {
            ObjectiveTerm::CamSize => "cam-size",
            ObjectiveTerm::FollowerForce => "follower-force",
            ObjectiveTerm::PressureAngle => "pressure-angle",
        }
    }

    /// Unit of its SI value.
    pub fn unit(self) -> &'static str {
        match self {
            ObjectiveTerm::CamSize => "m",
            ObjectiveTerm::FollowerForce => "N",
            ObjectiveTerm::PressureAngle => "rad",
        }
    }
}

/// A variable with its bounds, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VariableBounds {
    /// The variable.
    pub variable: DesignVariable,
    /// Lower bound, SI.
    pub lower: f64,
    /// Upper bound, SI.
    pub upper: f64,
    /// The file gives the bounds (`[optimize.bounds]`, absolute values for the hip cam's variable);
    /// false for the default rule ([`DesignVariable::default_bounds`]). Not part of the resolved design.
    #[serde(skip)]
    pub given: bool,
}

/// How the optimizer's global phase searches the box (`[optimize] global`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum GlobalMethod {
    /// The local SQP method from the starting design and from `starts` Halton points, in parallel,
    /// through phase one where a start does not assemble (`solve::multistart`).
    Multistart,
    /// argmin's particle swarm on an exact-penalty cost, then the SQP method from its best point
    /// (`solve::swarm`).
    Swarm,
    /// Not a design-file word: the local method from a neighbouring problem's optimum and the starting
    /// design (`optimize::continuation`), as the Pareto front's inner points and the roller choice's
    /// later rollers run.
    Neighbours,
}

impl GlobalMethod {
    /// The method's design-file word.
    pub fn key(self) -> &'static str {
        match self {
            GlobalMethod::Multistart => "multistart",
            GlobalMethod::Swarm => "swarm",
            GlobalMethod::Neighbours => "neighbours",
        }
    }
}

/// The `[optimize]` section.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizeSettings {
    /// Variables with bounds.
    pub variables: Vec<VariableBounds>,
    /// `"roller"` among the variables: the roller follower is chosen from the catalog.
    pub choose_roller: bool,
    /// `"foot-release-motor"` among the variables: the step motor is chosen from the motor catalog.
    pub choose_foot_release_motor: bool,
    /// `"worm-set"` among the variables: the foot release's worm set is chosen from its catalog.
    pub choose_worm_set: bool,
    /// `"hip-motor"` among the variables: the hip gearmotor is chosen from the motor catalog.
    pub choose_hip_motor: bool,
    /// Objective terms with weights.
    pub objective: Vec<(ObjectiveTerm, f64)>,
    /// Seed of the global phase.
    pub seed: u64,
    /// The global phase's method.
    pub global: GlobalMethod,
    /// Multi-start: low-discrepancy starts besides the starting design.
    pub starts: usize,
    /// Particles of the swarm.
    pub particles: usize,
    /// Iterations of the swarm.
    pub iterations: u64,
}
