//! A run of the walking model: the model walked for the settings' strides and measured (`walk`), the
//! same walk under the other friction law for comparison (`walk_with_friction_runs`), and the outcome,
//! a walk or why it does not walk (`NotWalking`: an outcome, not an error).

use super::figures::{self, Contact, Figures, JointFigures};
use super::integrate::{integrate, Divergence};
use super::inverse::{sample, Sample};
use super::model::WalkingModel;
use super::settings::{DynamicsSettings, FrictionLaw, Integrator};
use crate::core::legs::Leg;
use serde::Serialize;

/// The study's window from rest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyWindow {
    /// Window length, s.
    pub duration_s: f64,
    /// Hip advance over the window, m.
    pub distance_m: f64,
    /// Mean of the sum of |joint power| over six joints, W.
    pub mean_power_w: f64,
    /// mean power / distance, W/m.
    pub power_ratio_w_per_m: f64,
}

/// Slip and forces of a run with another friction law, for comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrictionRun {
    /// The law's name.
    pub law: &'static str,
    /// The law and its coefficients.
    pub settings: FrictionLaw,
    /// Force-weighted sliding distance per stance, m.
    pub slip_per_stance_m: f64,
    /// Peak braking force, N.
    pub peak_braking_force_n: f64,
    /// Peak propulsive force, N.
    pub peak_propulsive_force_n: f64,
    /// Peak vertical force, N.
    pub peak_vertical_force_n: f64,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The model walked.
    pub model: WalkingModel,
    /// The settings.
    pub settings: DynamicsSettings,
    /// Gait figures over the steady window.
    pub figures: Figures,
    /// Every stance (main contact) in the steady window.
    pub stances: Vec<Contact>,
    /// Every scuff in the steady window.
    pub scuffs: Vec<Contact>,
    /// Joint moments and powers.
    pub joints: Vec<JointFigures>,
    /// The study's window from rest.
    pub study_window: StudyWindow,
    /// The same walk with each friction law.
    pub friction_runs: Vec<FrictionRun>,
    /// Every output sample of the run.
    pub samples: Vec<Sample>,
    /// Integration steps taken.
    pub steps: usize,
    /// The fixed step, s (`None` for the adaptive reference).
    pub step_s: Option<f64>,
    /// What an engineer should know about this run's inputs (conventions that distort the gait).
    pub notes: Vec<String>,
}

/// The outcome of a walk: it walked (every figure measured), or it does not walk (with why).
#[derive(Debug, Clone)]
pub enum Outcome {
    /// The run finished, with a stance of each foot in the steady window and finite figures.
    Walked(Box<Simulation>),
    /// The PGO does not walk: no loads, no figures.
    NotWalking(NotWalking),
}

/// Why a design's PGO does not walk: an outcome, not an error. No figure is measured and no check reads
/// its loads (docs/dynamics.md, "A walk that does not walk").
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum NotWalking {
    /// The integration stopped early: the state is no longer finite, the body fell through the floor or
    /// flew off.
    Diverged(Divergence),
    /// The run ended, but a foot made no stance (a ground contact of at least
    /// [`figures::MAIN_CONTACT_FRACTION`] of the stride wholly inside the steady window).
    NoStance {
        /// The foot without a stance (serialised "right" or "left").
        leg: Leg,
        /// The steady window, s.
        from_s: f64,
        /// Its end, s.
        to_s: f64,
        /// The foot's longest ground contact in the window, s (0 when it never touched).
        longest_contact_s: f64,
        /// The shortest stance, s.
        stance_min_s: f64,
        /// The foot never left the ground in the window (the body sank onto its soles).
        never_lifts: bool,
    },
    /// The run ended with stances, but a figure of the walk is not finite.
    NotFinite {
        /// The figure's `dynamics.json` name.
        figure: &'static str,
    },
}

impl std::fmt::Display for NotWalking {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NotWalking::Diverged(d) => write!(f, "{d}"),
            NotWalking::NoStance {
                leg,
                from_s,
                to_s,
                never_lifts: true,
                ..
            } => write!(
                f,
                "the walk yields no stance: the {leg} foot never leaves the ground from t = {from_s:.3} to {to_s:.3} s (the strides after the first); the body sinks onto its soles instead of walking (a sole too soft for the body's weight?)",
                leg = leg.name()
            ),
            NotWalking::NoStance {
                leg,
                from_s,
                to_s,
                longest_contact_s,
                stance_min_s,
                never_lifts: false,
            } => write!(
                f,
                "the walk yields no stance: the {leg} foot's longest ground contact from t = {from_s:.3} to {to_s:.3} s (the strides after the first) lasts {longest_contact_s:.3} s, less than a stance ({stance_min_s:.3} s, {:.0} % of the stride); the body bounces or slides instead of walking",
                100.0 * figures::MAIN_CONTACT_FRACTION,
                leg = leg.name()
            ),
            NotWalking::NotFinite { figure } => write!(
                f,
                "the walk cannot be measured: its {figure} is not finite"
            ),
        }
    }
}

impl From<Divergence> for NotWalking {
    fn from(d: Divergence) -> Self {
        NotWalking::Diverged(d)
    }
}

/// The reason a finished run does not walk: a foot without a stance in the steady window, or a figure
/// that is not finite. `None` for a walk.
fn not_walking(model: &WalkingModel, sim: &Simulation, duration_s: f64) -> Option<NotWalking> {
    let stance_min_s = figures::MAIN_CONTACT_FRACTION * model.stride_s;
    let from = sim
        .samples
        .iter()
        .position(|s| s.t_s >= model.stride_s - 1e-12)
        .unwrap_or(sim.samples.len());
    for (l, leg) in model.leg_order.into_iter().enumerate() {
        if sim.stances.iter().any(|c| c.leg == leg) {
            continue;
        }
        // Every contact of the window, those cut by its ends included.
        let contacts = figures::contacts(model, &sim.samples, from, l);
        let longest_contact_s = contacts
            .iter()
            .map(|c| c.end_s - c.start_s)
            .fold(0.0, f64::max);
        let never_lifts = contacts.len() == 1 && !contacts[0].complete && {
            let c = &contacts[0];
            c.start_s <= model.stride_s + 1e-9
                && sim.samples.last().is_some_and(|s| c.end_s >= s.t_s)
        };
        return Some(NotWalking::NoStance {
            leg,
            from_s: model.stride_s,
            to_s: duration_s,
            longest_contact_s,
            stance_min_s,
            never_lifts,
        });
    }
    sim.figures
        .first_non_finite()
        .map(|figure| NotWalking::NotFinite { figure })
}

/// Walks `model` for the settings' strides and measures it: a walk, or why it does not walk (the
/// integration stopped, a foot made no stance, a figure is not finite).
pub fn walk(model: &WalkingModel, settings: &DynamicsSettings) -> Result<Simulation, NotWalking> {
    let duration = settings.strides as f64 * model.stride_s;
    let history = integrate(model, settings, model.start(false), duration)?;
    let samples: Vec<Sample> = history
        .times_s
        .iter()
        .zip(&history.states)
        .map(|(t, s)| sample(model, *t, s))
        .collect();
    let (mut figures, stances, scuffs, joints) = figures::figures(model, &samples);
    let window = integrate(model, settings, model.start(true), settings.study_window_s)?;
    let window_samples: Vec<Sample> = window
        .times_s
        .iter()
        .zip(&window.states)
        .map(|(t, s)| sample(model, *t, s))
        .collect();
    let distance = window_samples.last().map(|s| s.hip.x_m).unwrap_or(0.0);
    let study_window = StudyWindow {
        duration_s: settings.study_window_s,
        distance_m: distance,
        mean_power_w: window_samples
            .iter()
            .map(figures::absolute_power_w)
            .sum::<f64>()
            / window_samples.len().max(1) as f64,
        power_ratio_w_per_m: figures::power_ratio_w_per_m(&window_samples),
    };
    figures.power_ratio_w_per_m = study_window.power_ratio_w_per_m;
    let sim = Simulation {
        model: model.clone(),
        settings: settings.clone(),
        figures,
        stances,
        scuffs,
        joints,
        study_window,
        friction_runs: Vec::new(),
        samples,
        steps: history.steps,
        step_s: history.step_s,
        notes: Vec::new(),
    };
    match not_walking(model, &sim, duration) {
        Some(why) => Err(why),
        None => Ok(sim),
    }
}

/// Walks `model` with the settings' friction law, then (for comparison) with the other law at its
/// defaults and the semi-implicit integrator: the walk with its `friction_runs`, or why it does not walk.
pub fn walk_with_friction_runs(model: &WalkingModel, settings: &DynamicsSettings) -> Outcome {
    let mut sim = match walk(model, settings) {
        Ok(s) => s,
        Err(why) => return Outcome::NotWalking(why),
    };
    let other = match settings.friction {
        FrictionLaw::PseudoCoulomb { .. } => FrictionLaw::LUGRE,
        FrictionLaw::LuGre { .. } => FrictionLaw::STUDY,
    };
    let mut runs = vec![friction_run(settings.friction, &sim.figures)];
    let quick = DynamicsSettings {
        friction: other,
        integrator: Integrator::SemiImplicit,
        ..settings.clone()
    };
    let other_model = WalkingModel {
        friction: other,
        ..model.clone()
    };
    if let Ok(o) = walk(&other_model, &quick) {
        runs.push(friction_run(other, &o.figures));
    }
    sim.friction_runs = runs;
    Outcome::Walked(Box::new(sim))
}

fn friction_run(law: FrictionLaw, f: &Figures) -> FrictionRun {
    FrictionRun {
        law: law.name(),
        settings: law,
        slip_per_stance_m: f.slip_per_stance_m,
        peak_braking_force_n: f.peak_braking_force_n,
        peak_propulsive_force_n: f.peak_propulsive_force_n,
        peak_vertical_force_n: f.peak_vertical_force_n,
    }
}
