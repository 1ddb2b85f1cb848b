//! Where an analysis takes its loads from: the walking dynamics of the design's PGO (`[pgo] variant`),
//! one history per leg, unless the design's `[load-case]` overrides them (`use = "override"`, the
//! default for a stated load case). A load case given `use = "compare"` is reported beside the simulated
//! loads and checked for consistency, but no check reads it.

use crate::core::check::Check;
use crate::core::legs::{Joint, Leg};
use crate::core::loads::{LegLoads, LoadHistory};
use crate::design::{Design, LoadCase};
use crate::math::dynamics::{DynamicsError, NotWalking, Outcome, Simulation};
use crate::stages::trajectory::HipTrajectories;
use crate::stages::walk::simulate;

/// The loads of an analysis, and the walk they came from.
#[derive(Debug, Clone)]
pub enum LoadStage {
    /// Not computed: the scope runs no strength checks.
    NotRun,
    /// The design's load case, as an override (both legs; a curve shifted to each leg's heel strike).
    Stated(LegLoads),
    /// The walk of the design's PGO and the loads of both legs.
    Simulated {
        /// The walk.
        walk: Box<Simulation>,
        /// Its loads, per leg.
        loads: LegLoads,
    },
    /// The design's PGO does not walk (the integration stopped, a foot made no stance, a figure is not
    /// finite): no loads to size the parts from, and no check reads its walk.
    NotWalking {
        /// The PGO variant.
        variant: &'static str,
        /// Why it does not walk.
        divergence: NotWalking,
        /// The simulated time the walk should have lasted, s.
        duration_s: f64,
    },
}

impl LoadStage {
    /// Runs the loads of `design`: its load-case override, or the walk of its PGO.
    pub fn of(design: &Design, trajectories: &HipTrajectories) -> Result<Self, DynamicsError> {
        if let Some(lc) = design.load_override() {
            return Ok(LoadStage::Stated(stated_loads(lc, trajectories)));
        }
        let mut d = design.clone();
        d.dynamics.variant = d.dynamics.pgo_variant;
        let variant = d.dynamics.variant.name();
        Ok(match simulate(&d)? {
            Outcome::Walked(walk) => {
                let histories = crate::stages::walk::loads::load_histories(&walk);
                LoadStage::Simulated {
                    loads: walk_loads(&walk, histories),
                    walk,
                }
            }
            Outcome::NotWalking(divergence) => LoadStage::NotWalking {
                variant,
                divergence,
                duration_s: d.dynamics.strides as f64 * d.gait.stride_period_s,
            },
        })
    }

    /// The knee moments of both legs for a design's knee cams: the walk's knee joint moments, or, when
    /// the load case overrides the walk, its `knee-moment-peak` at every phase (validation requires one
    /// with a `[knee-cam]`). `None` where there are no loads.
    pub fn knee_loads(&self, design: &Design) -> Option<LegLoads> {
        match self {
            LoadStage::Stated(_) => {
                let h = design.load_override()?.knee_load_history()?;
                Some(LegLoads::of_first_and_other(Leg::Right, [h.clone(), h]))
            }
            LoadStage::Simulated { walk, .. } => {
                let histories = crate::stages::walk::loads::joint_load_histories(walk, Joint::Knee);
                Some(walk_loads(walk, histories))
            }
            _ => None,
        }
    }

    /// The loads, when there are any.
    pub fn loads(&self) -> Option<&LegLoads> {
        match self {
            LoadStage::Stated(l) | LoadStage::Simulated { loads: l, .. } => Some(l),
            _ => None,
        }
    }

    /// The walk the loads came from, when they came from one.
    pub fn walk(&self) -> Option<&Simulation> {
        match self {
            LoadStage::Simulated { walk, .. } => Some(walk),
            _ => None,
        }
    }

    /// The failing check of a PGO that does not walk (the time walked against the time asked).
    pub fn walking_check(&self) -> Option<Check> {
        let LoadStage::NotWalking {
            variant,
            divergence,
            duration_s,
        } = self
        else {
            return None;
        };
        let check = match divergence {
            NotWalking::Diverged(d) => {
                Check::at_least("dynamics.walks", d.time_s, *duration_s, "s").describe(format!(
                    "the {variant} PGO walks for the simulated strides (its walk gives the loads)"
                ))
            }
            NotWalking::NoStance { .. } => Check::at_least("dynamics.walks", 0.0, 1.0, "stances")
                .describe(format!(
                    "the {variant} PGO walks: each foot makes a stance in the steady window (its walk gives the loads)"
                )),
            NotWalking::NotFinite { .. } => Check::at_most("dynamics.walks", 1.0, 0.0, "figures")
                .describe(format!(
                    "the {variant} PGO's walk is measured: every figure finite (its walk gives the loads)"
                )),
        };
        Some(
            check
                .method("walking dynamics (docs/dynamics.md); the strength checks need its loads")
                .note(format!(
                    "{divergence}: no loads, so no strength or drive check was run"
                )),
        )
    }
}

/// A walk's histories by leg: they come in the order of its model's `leg_order`, the first its data leg.
fn walk_loads(walk: &Simulation, histories: [LoadHistory; 2]) -> LegLoads {
    LegLoads::of_first_and_other(walk.model.leg_order[0], histories)
}

/// The load case's history for both legs. A curve is given in the data leg's cycle (0 at its heel
/// strike); the opposite leg reads it shifted to its own heel strike.
fn stated_loads(lc: &LoadCase, trajectories: &HipTrajectories) -> LegLoads {
    let given = lc.load_history();
    let mut opposite: LoadHistory = given.clone();
    opposite.moment = given
        .moment
        .shifted(trajectories.opposite.heel_strike_fraction);
    let order = trajectories.data_order();
    LegLoads::of_first_and_other(order[0], [given, opposite])
}

/// The checks and notes of a design's load case beside the loads the checks read. A stated peak power
/// is checked against what its moment can deliver on the design's trajectory (the largest |M| |theta4'|
/// over the stride): a check when the load case overrides the simulated loads (the parts are sized
/// from it), a note when it is there to compare; with simulated loads, the stated figures against them.
pub fn load_case_checks(
    lc: &LoadCase,
    trajectories: &HipTrajectories,
    stride_period_s: f64,
    simulated: Option<&LegLoads>,
) -> (Vec<Check>, Vec<String>) {
    let mut notes = Vec::new();
    let mut checks = Vec::new();
    if let Some(check) = power_consistency(lc, trajectories, stride_period_s) {
        if lc.use_ == crate::design::LoadCaseUse::Override {
            checks.push(check);
        } else if !check.pass {
            notes.push(format!(
                "the load case's hip power ({:.1} W) cannot come from its hip moment ({:.1} N*m peak) on this trajectory: |M| |dtheta4/dt| reaches at most {:.1} W",
                check.value, lc.hip_moment_peak_n_m, check.limit
            ));
        }
    }
    if let Some(sim) = simulated {
        let peak =
            |f: &dyn Fn(&LoadHistory) -> f64| sim.iter().map(|(_, h)| f(h)).fold(0.0, f64::max);
        notes.push(format!(
            "stated against simulated: peak hip moment {:.1} vs {:.1} N*m, ground force {:.0} vs {:.0} N{}",
            lc.hip_moment_peak_n_m,
            peak(&|h| h.moment.peak_n_m()),
            lc.ground_force_peak_n,
            peak(&|h| h.ground_force_peak_n),
            lc.hip_power_peak_w.map_or(String::new(), |p| format!(
                ", hip power {p:.1} vs {:.1} W",
                peak(&|h| h.power_peak_w.unwrap_or(0.0))
            ))
        ));
    }
    (checks, notes)
}

/// The note of a load case kept to compare (`use = "compare"`) that states a knee moment: its
/// `knee-moment-peak` against the walk's peak knee moment (no check reads it).
pub fn knee_compare_note(
    design: &Design,
    loads: &LoadStage,
    knee_loads: Option<&LegLoads>,
) -> Option<String> {
    let lc = design.load_case.as_ref()?;
    let stated = lc.knee_moment_peak_n_m?;
    let simulated = knee_loads?;
    loads.walk()?;
    let peak = simulated
        .iter()
        .map(|(_, h)| h.moment.peak_n_m())
        .fold(0.0, f64::max);
    Some(format!(
        "stated against simulated: peak knee moment {stated:.1} vs {peak:.1} N*m"
    ))
}

/// Samples of the stride at which the power a load case can deliver is evaluated.
const POWER_SAMPLES: usize = 2000;

/// The consistency check of a load case that states a peak hip power (`load_case.power`): the stated
/// power at most the largest |M(t)| |dtheta4/dt| its moment gives on both legs' trajectories.
pub fn power_consistency(
    lc: &LoadCase,
    trajectories: &HipTrajectories,
    stride_period_s: f64,
) -> Option<Check> {
    let stated = lc.hip_power_peak_w?;
    let reach = achievable_power_w(lc, trajectories, stride_period_s);
    Some(
        Check::at_most("load_case.power", stated, reach * (1.0 + crate::core::tolerance::RELATIVE), "W")
            .describe("the load case's peak hip power can come from its hip moment on this trajectory")
            .method(format!(
                "largest |M(t)| |dtheta4/dt| over the stride, {POWER_SAMPLES} phases, both legs (docs/dynamics.md, loads on the drive)"
            )),
    )
}

/// The largest |M(t)| |dtheta4/dt| of the load case over both legs' trajectories, W (an envelope's M is
/// its peak at every phase).
pub fn achievable_power_w(
    lc: &LoadCase,
    trajectories: &HipTrajectories,
    stride_period_s: f64,
) -> f64 {
    let n = POWER_SAMPLES;
    let legs = stated_loads(lc, trajectories);
    trajectories
        .data_order()
        .iter()
        .map(|&leg| {
            let traj = trajectories.leg(leg);
            let moment = &legs.of(leg).moment;
            let period = stride_period_s;
            (0..n)
                .map(|i| {
                    let t = i as f64 / n as f64;
                    moment.moment_at_n_m(t).abs() * (traj.theta4(t)[1] / period).abs()
                })
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

/// The foot release's self-locked checks load the footplate with the design's test ground force; the
/// walk's peak vertical ground force on a foot must not exceed it, or those checks do not cover walking
/// (`foot_release.test_force`, simulated loads only).
pub fn release_test_force_check(design: &Design, loads: &LoadStage) -> Option<Check> {
    let release = design.foot_release.as_ref()?;
    let walk = loads.walk()?;
    let simulated = loads.loads()?;
    let (leg, peak) = simulated
        .iter_in(Leg::BY_NAME)
        .map(|(leg, h)| (leg.name(), h.ground_force_peak_n))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(
        Check::at_most("foot_release.test_force", peak, release.test_ground_force_n, "N")
            .describe("the walk's peak vertical ground force on one foot is within the footplate's test load")
            .method(format!(
                "largest vertical ground force of the {} PGO's last stride ({leg} foot) against foot-release.test-ground-force, which the self-locked worm checks carry",
                walk.model.variant.name()
            )),
    )
}

/// "loads, <label>: <source>: peak <joint> moment M N*m[, peak <joint> power P W]".
fn moment_line(label: &str, h: &LoadHistory) -> String {
    let joint = h.source.joint().name();
    format!(
        "loads, {label}: {}: peak {joint} moment {:.1} N*m{}",
        h.source,
        h.moment.peak_n_m(),
        h.power_peak_w
            .map_or(String::new(), |p| format!(", peak {joint} power {p:.1} W")),
    )
}

/// One line per leg naming where its loads came from and their peaks, then the load case's notes; for a
/// PGO that does not walk, why (for `gaitcam run`'s summary and `gaitcam check`).
pub fn load_summary(analysis: &super::Analysis) -> Vec<String> {
    let mut lines = Vec::new();
    match &analysis.loads {
        LoadStage::NotRun => {}
        LoadStage::NotWalking {
            variant,
            divergence,
            ..
        } => lines.push(format!(
            "loads: NONE: the {variant} PGO does not walk ({divergence}); no strength or drive check was run"
        )),
        LoadStage::Stated(l) | LoadStage::Simulated { loads: l, .. } => {
            for (leg, h) in l.iter_in(Leg::BY_NAME) {
                lines.push(format!(
                    "{}, peak ground force {:.0} N{}",
                    moment_line(&format!("{} leg", leg.name()), h),
                    h.ground_force_peak_n,
                    h.follower_force_peak_n.map_or(String::new(), |f| format!(
                        ", stated follower force {f:.0} N"
                    )),
                ));
            }
        }
    }
    if let Some(l) = analysis.knee.as_ref().and_then(|k| k.loads.as_ref()) {
        for (leg, h) in l.iter_in(Leg::BY_NAME) {
            lines.push(moment_line(&format!("{} knee", leg.name()), h));
        }
    }
    lines.extend(analysis.load_notes.iter().map(|n| format!("loads: {n}")));
    lines
}
