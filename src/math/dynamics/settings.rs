//! Settings of the walking model: body, sole, contact, friction, integration and windows. Every field has
//! its unit in its name and a documented default (`Default`), which the design reader reads.

use serde::Serialize;

/// The friction law at each contact point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "law")]
pub enum FrictionLaw {
    /// The study's law, F_x = -gamma F_n v / (|v| + eps): no stick phase, the foot always slides.
    PseudoCoulomb {
        /// gamma, dimensionless (default 0.3).
        coefficient: f64,
        /// eps, m/s (default 1e-5).
        regularization_speed_m_per_s: f64,
    },
    /// LuGre bristle law per point (Canudas de Wit et al. 1995), normalised by the normal force:
    /// z' = v - sigma0 |v| z / g(v), g(v) = mu_k + (mu_s - mu_k) exp(-(v/v_s)^2),
    /// F_x = -F_n (sigma0 z + sigma1 z' + sigma2 v). A true stick phase: while |F_x| < mu_s F_n the
    /// bristle deflects elastically instead of sliding.
    #[serde(rename = "lugre")]
    LuGre {
        /// mu_s, static coefficient (default 0.4).
        static_coefficient: f64,
        /// mu_k, kinetic coefficient (default 0.3).
        kinetic_coefficient: f64,
        /// v_s, Stribeck speed, m/s (default 0.01).
        stribeck_speed_m_per_s: f64,
        /// sigma0, bristle stiffness per newton of normal force, 1/m (default 1000).
        bristle_stiffness_per_m: f64,
        /// sigma1, bristle damping per newton of normal force, s/m (default 0.5).
        bristle_damping_s_per_m: f64,
        /// sigma2, viscous friction per newton of normal force, s/m (default 0).
        viscous_s_per_m: f64,
    },
}

impl FrictionLaw {
    /// The study's law with its coefficients (brief section 7).
    pub const STUDY: FrictionLaw = FrictionLaw::PseudoCoulomb {
        coefficient: 0.3,
        regularization_speed_m_per_s: 1e-5,
    };
    /// The stick law with its defaults.
    pub const LUGRE: FrictionLaw = FrictionLaw::LuGre {
        static_coefficient: 0.4,
        kinetic_coefficient: 0.3,
        stribeck_speed_m_per_s: 0.01,
        bristle_stiffness_per_m: 1000.0,
        bristle_damping_s_per_m: 0.5,
        viscous_s_per_m: 0.0,
    };

    /// "pseudo-coulomb" or "lugre".
    pub fn name(&self) -> &'static str {
        match self {
            FrictionLaw::PseudoCoulomb { .. } => "pseudo-coulomb",
            FrictionLaw::LuGre { .. } => "lugre",
        }
    }
}

/// One contact point of the sole.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactPoint {
    /// Position along the sole line from the point below the ankle, forward positive, m.
    pub along_sole_m: f64,
    /// k, N/m^e (N/m for e = 1).
    pub stiffness_n_per_m: f64,
    /// c_max, N*s/m.
    pub damping_n_s_per_m: f64,
    /// e, the exponent of the penetration (1 linear, 1.5 Hunt-Crossley).
    pub exponent: f64,
    /// d, the depth over which damping fades in, m.
    pub damping_depth_m: f64,
}

/// The sole: contact points and their line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sole {
    /// Inclination of the sole line to the foot axis, toe up positive, rad. `None`: chosen so that the
    /// foot is flat at mid-stance (see [`crate::math::dynamics::motion::flat_foot_inclination`]).
    pub inclination_rad: Option<f64>,
    /// The contact points, heel first.
    pub points: Vec<ContactPoint>,
}

/// Default number of contact points per sole.
pub const DEFAULT_POINTS: usize = 6;
/// Default stiffness per point, N/m: 6 x 25 000 = 1.5e5 N/m a foot (brief section 7: what matters is the
/// total, about 1.5e5 N/m; the brief's per-point range is 1e4 to 2.5e4 N/m).
pub const DEFAULT_STIFFNESS_N_PER_M: f64 = 25_000.0;
/// Default c_max per point, N*s/m (the brief's range is 10 to 1500; its top doubles the peak force).
pub const DEFAULT_DAMPING_N_S_PER_M: f64 = 200.0;
/// Default damping depth d, m.
pub const DEFAULT_DAMPING_DEPTH_M: f64 = 0.005;

impl Sole {
    /// `n` points evenly from `heel_m` behind to `metatarsals_m` ahead of the ankle, all alike.
    pub fn evenly(n: usize, heel_m: f64, metatarsals_m: f64, point: ContactPoint) -> Sole {
        let points = (0..n)
            .map(|i| {
                let f = if n > 1 {
                    i as f64 / (n - 1) as f64
                } else {
                    0.5
                };
                ContactPoint {
                    along_sole_m: -heel_m + f * (heel_m + metatarsals_m),
                    ..point
                }
            })
            .collect();
        Sole {
            inclination_rad: None,
            points,
        }
    }

    /// The default point law (linear spring, fading damping).
    pub fn default_point() -> ContactPoint {
        ContactPoint {
            along_sole_m: 0.0,
            stiffness_n_per_m: DEFAULT_STIFFNESS_N_PER_M,
            damping_n_s_per_m: DEFAULT_DAMPING_N_S_PER_M,
            exponent: 1.0,
            damping_depth_m: DEFAULT_DAMPING_DEPTH_M,
        }
    }
}

/// How the equations of motion are integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Integrator {
    /// Fixed-step semi-implicit Euler, implicit in velocity through the 2 x 2 Jacobian of the contact forces.
    SemiImplicit,
    /// Adaptive Radau IIA (order 5) of the `differential-equations` crate: the reference.
    Radau,
}

/// What walks: the person alone, or the person in one of the study's PGO variants (brief section 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// Normal walking, no orthosis: every joint follows its series.
    Normal,
    /// The reference PGO: knee locked straight, ankle fixed on the footplate, hip by the hip cam, the swing
    /// leg's lower plate retracted by the release stroke.
    FootRelease,
    /// Hip and knee cams, ankle fixed on the footplate, no release.
    KneeRelease,
    /// Hip and knee cams, ankle fixed on the footplate, foot release.
    FootKneeRelease,
    /// The older prototype: hip by a crank-rocker four-bar, knee by the knee cam, ankle fixed on the
    /// footplate, no release, one leg moved at a time (`dynamics::current_pgo`).
    CurrentPgo,
}

impl Variant {
    /// Every variant, normal walking first.
    pub const ALL: [Variant; 5] = [
        Variant::Normal,
        Variant::FootRelease,
        Variant::KneeRelease,
        Variant::FootKneeRelease,
        Variant::CurrentPgo,
    ];

    /// The variant's name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Normal => "normal",
            Variant::FootRelease => "foot-release",
            Variant::KneeRelease => "knee-release",
            Variant::FootKneeRelease => "foot-knee-release",
            Variant::CurrentPgo => "current-pgo",
        }
    }

    /// True when the person wears the orthosis.
    pub fn orthosis(self) -> bool {
        self != Variant::Normal
    }

    /// True when the knee follows its series (else it is locked straight).
    pub fn knee_driven(self) -> bool {
        matches!(
            self,
            Variant::Normal | Variant::KneeRelease | Variant::FootKneeRelease | Variant::CurrentPgo
        )
    }

    /// True when the swing leg's footplate retracts.
    pub fn releases(self) -> bool {
        matches!(self, Variant::FootRelease | Variant::FootKneeRelease)
    }

    /// True when the hip is driven by the hip cam (the study's variants; the current PGO's hip is driven
    /// by a four-bar): the variants whose walk can load a hip-cam design.
    pub fn hip_cam(self) -> bool {
        matches!(
            self,
            Variant::FootRelease | Variant::KneeRelease | Variant::FootKneeRelease
        )
    }
}

/// The orthosis: added masses (at the segments' centres of mass: an assumption), the footplate stack and
/// the release motion. The study gives no masses: every default is an assumption, reported as such.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Orthosis {
    /// Thigh cuff and upright, per leg, kg (assumed 1.5).
    pub thigh_mass_kg: f64,
    /// Shank upright and knee lock, per leg, kg (assumed 1.0).
    pub shank_mass_kg: f64,
    /// Footplate stack and its release drive, per leg, kg (assumed 1.5).
    pub footplate_mass_kg: f64,
    /// Hip drives (motors, worm reducers, cams) and pelvic frame, kg, on the upper body (assumed 5.0).
    pub drive_mass_kg: f64,
    /// Footplate stack under the shoe, m (brief: 100 mm).
    pub plate_stack_m: f64,
    /// Retraction stroke of the lower plate, m (brief: about 30 mm).
    pub stroke_m: f64,
    /// Where the release starts in the leg's own cycle, stride fraction (default 0.45: before the other
    /// leg's heel strike at 0.5, the only starts of a 0.05 sweep from 0.40 to 0.65 at which the reference
    /// design's swing foot does not scuff; docs/dynamics.md).
    pub release_start_fraction: f64,
    /// How long the release (retract and extend) lasts, stride fraction (brief: 36 %).
    pub release_fraction: f64,
    /// The current PGO's hip four-bar; `None` (the default, assumed: the brief gives no dimensions): the
    /// synthesis for the design's hip fit (`current_pgo::synthesize`); not serialised when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub four_bar_hip: Option<crate::math::dynamics::current_pgo::FourBarHip>,
}

impl Default for Orthosis {
    fn default() -> Self {
        Orthosis {
            thigh_mass_kg: 1.5,
            shank_mass_kg: 1.0,
            footplate_mass_kg: 1.5,
            drive_mass_kg: 5.0,
            plate_stack_m: 0.1,
            stroke_m: 0.03,
            release_start_fraction: 0.45,
            release_fraction: 0.36,
            four_bar_hip: None,
        }
    }
}

impl Orthosis {
    /// Retraction of the lower plate at stride fraction `f` of the leg's cycle and its first two
    /// derivatives with respect to the fraction: the cosine law r = s (1 - cos 2 pi u) / 2,
    /// u = (f - start) / duration on [0, 1] (retract, then extend; peak speed pi s / duration, the study's
    /// 0.24 m/s for 31 mm over 36 % of a 1.1 s stride), zero outside.
    pub fn retraction(&self, f: f64) -> [f64; 3] {
        let u = (f - self.release_start_fraction).rem_euclid(1.0) / self.release_fraction;
        if !(0.0..=1.0).contains(&u) {
            return [0.0; 3];
        }
        let w = std::f64::consts::TAU / self.release_fraction;
        let (s, c) = (std::f64::consts::TAU * u).sin_cos();
        [
            0.5 * self.stroke_m * (1.0 - c),
            0.5 * self.stroke_m * w * s,
            0.5 * self.stroke_m * w * w * c,
        ]
    }
}

/// Everything the walking model needs besides the gait.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DynamicsSettings {
    /// Body mass, kg (default 73.5).
    pub body_mass_kg: f64,
    /// Stature, m (default 1.755).
    pub stature_m: f64,
    /// The sole (default: 6 points, heel to metatarsal heads, flat at mid-stance).
    pub sole: Sole,
    /// The friction law (default: the study's).
    pub friction: FrictionLaw,
    /// The integrator (default: semi-implicit).
    pub integrator: Integrator,
    /// Step of the semi-implicit scheme, s (default 2e-4; rounded to a whole number of steps a stride).
    pub step_s: f64,
    /// Relative tolerance of the adaptive reference (default 1e-8).
    pub relative_tolerance: f64,
    /// Absolute tolerance of the adaptive reference, in state units (default 1e-10).
    pub absolute_tolerance: f64,
    /// Output sample interval, s (default 0.002; rounded to a whole number of steps).
    pub output_interval_s: f64,
    /// Strides simulated (default 5, at least 3; the first is discarded).
    pub strides: usize,
    /// The study's window from rest for the power ratio, s (default 2).
    pub study_window_s: f64,
    /// What walks in `gaitcam simulate` (default: normal walking).
    pub variant: Variant,
    /// The PGO the design is (`[pgo] variant`): its walk gives the loads of the strength checks and the
    /// optimizer (default: foot release with a `[foot-release]` section, else knee release).
    pub pgo_variant: Variant,
    /// The orthosis of the PGO variants.
    pub orthosis: Orthosis,
}

impl Default for DynamicsSettings {
    fn default() -> Self {
        DynamicsSettings {
            body_mass_kg: 73.5,
            stature_m: 1.755,
            sole: Sole::evenly(
                DEFAULT_POINTS,
                crate::math::dynamics::body::HEEL_BEHIND_ANKLE_M,
                crate::math::dynamics::body::METATARSALS_AHEAD_OF_ANKLE_M,
                Sole::default_point(),
            ),
            friction: FrictionLaw::STUDY,
            integrator: Integrator::SemiImplicit,
            step_s: 2e-4,
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-10,
            output_interval_s: 0.002,
            strides: 5,
            study_window_s: 2.0,
            variant: Variant::Normal,
            pgo_variant: Variant::FootRelease,
            orthosis: Orthosis::default(),
        }
    }
}
