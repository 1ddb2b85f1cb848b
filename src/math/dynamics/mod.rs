//! Walking dynamics: the whole body walking with its prescribed gait, and the loads that follow from it
//! (brief section 7; equations in `docs/dynamics.md`).
//!
//! Every joint follows the design's Fourier series, the torso is held upright, and the body is free only
//! to translate: the hip's x and y, driven by the ground forces at points along each sole. From the run
//! come the ground forces, contact timing, step and stride, slip and penetration, the centre of mass path,
//! joint moments and powers (Newton-Euler), the balance torque and the study's power ratio.
//!
//! Layers: `settings` (every parameter and its default) -> `body` (Hanavan table, scaled) -> `motion`
//! (prescribed limb kinematics) -> `contact` (normal and friction laws) -> `model` (equations of motion)
//! -> `integrate` (semi-implicit fixed step; Radau reference) -> `inverse` (joint moments, balance torque,
//! energy) -> `figures` -> `report` (JSON, CSV, text) and `charts` (SVG). Nothing here prints.

pub mod body;
pub mod charts;
pub mod contact;
pub mod current_pgo;
pub mod figures;
pub mod integrate;
pub mod inverse;
pub mod loads;
pub mod model;
pub mod motion;
pub mod report;
pub mod settings;
pub mod variants;
pub mod variants_text;

use crate::design::{Design, OppositeLeg};
use crate::math::gait::{GaitError, PeriodConvention};
use crate::stages::trajectory::joint_trajectories;
use figures::{Contact, Figures, JointFigures};
use integrate::{integrate, Divergence};
use inverse::{sample, Sample};
use model::WalkingModel;
use motion::{flat_foot_inclination, LegSeries};
use serde::Serialize;
use settings::{DynamicsSettings, FrictionLaw};

/// Why the walking model could not be built (bad input).
#[derive(Debug, thiserror::Error)]
pub enum DynamicsError {
    /// A gait fit failed.
    #[error("gait: {0}")]
    Gait(#[from] GaitError),
    /// The body table or its scaling.
    #[error("{0}")]
    Body(#[from] body::BodyError),
    /// The current PGO's four-bar does not assemble (validation admits crank-rockers only).
    #[error("current PGO four-bar: {0}")]
    FourBar(#[from] crate::math::kinematics::AssemblyFailure),
    /// No four-bar could be synthesized for the design's hip (give `[pgo]`'s four-bar).
    #[error("current PGO four-bar for this hip fit (give pgo.four-bar-ground, -crank, -coupler, -rocker and -zero): {0}")]
    Synthesis(#[from] current_pgo::SynthesisError),
}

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
        /// The foot without a stance.
        leg: &'static str,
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
                "the walk yields no stance: the {leg} foot never leaves the ground from t = {from_s:.3} to {to_s:.3} s (the strides after the first); the body sinks onto its soles instead of walking (a sole too soft for the body's weight?)"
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
                100.0 * figures::MAIN_CONTACT_FRACTION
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
    for (l, leg) in model.leg_names.into_iter().enumerate() {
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

/// The walking model of a design: body, gait series of both legs, sole and friction.
pub fn walking_model(design: &Design) -> Result<WalkingModel, DynamicsError> {
    let s = &design.dynamics;
    let mut body = body::hanavan_body(s.body_mass_kg, s.stature_m)?;
    let variant = s.variant;
    let orthosis = variant.orthosis().then_some(s.orthosis);
    if let Some(o) = &orthosis {
        // The orthosis' parts ride on the segments they are strapped to, at the segments' centres of mass.
        body.thigh.mass_kg += o.thigh_mass_kg;
        body.shank.mass_kg += o.shank_mass_kg;
        body.foot.mass_kg += o.footplate_mass_kg;
        body.upper_body.mass_kg += o.drive_mass_kg;
        body.mass_kg +=
            o.drive_mass_kg + 2.0 * (o.thigh_mass_kg + o.shank_mass_kg + o.footplate_mass_kg);
    }
    let gait = &design.gait;
    let [hip, knee, ankle] =
        [&gait.hip, &gait.knee, &gait.ankle].map(|f| joint_trajectories(design, f));
    let (hip, knee, ankle) = (hip?, knee?, ankle?);
    let rad =
        |t: &crate::stages::trajectory::LegTrajectory| t.fit.series.scaled(t.sign.to_radians());
    let still = crate::math::gait::FourierSeries::default;
    // In the orthosis the ankle stands on the footplate; a locked knee is straight.
    let knee_of = |t| {
        if variant.knee_driven() {
            rad(t)
        } else {
            still()
        }
    };
    let ankle_of = |t| if variant.orthosis() { still() } else { rad(t) };
    if variant == settings::Variant::CurrentPgo {
        // One leg at a time: both legs run the data leg's drive, half of a two-stride cycle apart.
        let hip_fit = rad(&hip.given);
        let (four_bar, _) = current_pgo::resolve_four_bar(s.orthosis.four_bar_hip, &hip_fit)?;
        let pgo = current_pgo::current_pgo_legs(&four_bar, &hip_fit, &rad(&knee.given))?;
        let inclination = s
            .sole
            .inclination_rad
            .unwrap_or_else(|| flat_foot_inclination(&pgo.drive, gait.stride_period_s));
        return Ok(WalkingModel {
            body,
            leg_names: hip.data_order().map(|l| l.name()),
            legs: pgo.legs,
            leg_phase: [0.0, 0.5],
            sole: s.sole.clone(),
            inclination_rad: inclination,
            friction: s.friction,
            stride_s: 2.0 * gait.stride_period_s,
            variant,
            orthosis,
        });
    }
    let legs = [
        LegSeries {
            hip: rad(&hip.given),
            knee: knee_of(&knee.given),
            ankle: ankle_of(&ankle.given),
        },
        LegSeries {
            hip: rad(&hip.opposite),
            knee: knee_of(&knee.opposite),
            ankle: ankle_of(&ankle.opposite),
        },
    ];
    let left_phase = match gait.opposite_leg {
        OppositeLeg::SampleShift { shift_samples } => model_phase_of(design, shift_samples),
        OppositeLeg::PhaseShift { phase_shift } => phase_shift,
    };
    let inclination = s
        .sole
        .inclination_rad
        .unwrap_or_else(|| flat_foot_inclination(&legs[0], gait.stride_period_s));
    Ok(WalkingModel {
        body,
        leg_names: hip.data_order().map(|l| l.name()),
        legs,
        leg_phase: [0.0, left_phase],
        sole: s.sole.clone(),
        inclination_rad: inclination,
        friction: s.friction,
        stride_s: gait.stride_period_s,
        variant,
        orthosis,
    })
}

/// The stride fraction a circular shift of `shift` samples amounts to in the design's period convention.
fn model_phase_of(design: &Design, shift: usize) -> f64 {
    let n = match design.gait.period {
        PeriodConvention::Thesis => design.gait.table.len(),
        PeriodConvention::Exact => design.gait.table.len().saturating_sub(1),
    };
    shift as f64 / n.max(1) as f64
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

/// Walks the design: the design's friction law, then (for comparison) the other law with its defaults.
pub fn simulate(design: &Design) -> Result<Outcome, DynamicsError> {
    let model = walking_model(design)?;
    let settings = &design.dynamics;
    let mut sim = match walk(&model, settings) {
        Ok(s) => s,
        Err(why) => return Ok(Outcome::NotWalking(why)),
    };
    let other = match settings.friction {
        FrictionLaw::PseudoCoulomb { .. } => FrictionLaw::LUGRE,
        FrictionLaw::LuGre { .. } => FrictionLaw::STUDY,
    };
    let mut runs = vec![friction_run(settings.friction, &sim.figures)];
    let quick = DynamicsSettings {
        friction: other,
        integrator: settings::Integrator::SemiImplicit,
        ..settings.clone()
    };
    let other_model = WalkingModel {
        friction: other,
        ..model
    };
    if let Ok(o) = walk(&other_model, &quick) {
        runs.push(friction_run(other, &o.figures));
    }
    sim.friction_runs = runs;
    if design.gait.period == PeriodConvention::Thesis {
        sim.notes.push(
            "the gait series use the study's period convention (all samples of the table as one period): the \
             repeated 100 % sample holds every joint still for one sample at heel strike, which raises the \
             impacts; judge the model by the exact convention (designs/reference_exact.toml)"
                .to_string(),
        );
    }
    if settings.variant == settings::Variant::CurrentPgo {
        let hip = joint_trajectories(design, &design.gait.hip)?.given;
        let (h, synthesized) = current_pgo::resolve_four_bar(
            settings.orthosis.four_bar_hip,
            &hip.fit.series.scaled(hip.sign.to_radians()),
        )?;
        sim.notes.push(format!(
            "the current PGO moves one leg at a time: its cycle (the \"stride\" of these figures) lasts two gait strides, {:.3} s; each leg's drive turns one revolution in its half while the other leg is held at its heel-strike pose",
            sim.model.stride_s
        ));
        sim.notes.push(format!(
            "four-bar hip: ground {:.2} mm, crank {:.2} mm, coupler {:.2} mm, rocker {:.2} mm, zero at {:.2} deg, swing {:.2} deg, flexion over {:.1} % of a crank turn{}",
            1e3 * h.ground_m,
            1e3 * h.crank_m,
            1e3 * h.coupler_m,
            1e3 * h.rocker_m,
            h.rocker_zero_rad.to_degrees(),
            h.swing_rad().to_degrees(),
            100.0 * h.flexion_share(),
            if synthesized {
                " (synthesized for this design's hip range: assumed, the brief gives no dimensions)"
            } else {
                " (from the design)"
            }
        ));
    } else if let OppositeLeg::SampleShift { shift_samples } = design.gait.opposite_leg {
        if (model_phase_of(design, shift_samples) - 0.5).abs() > 1e-9 {
            sim.notes.push(format!(
                "the opposite leg is the data shifted by {shift_samples} samples, {:.2} % of a stride off half a stride: the legs land unlike each other",
                100.0 * (model_phase_of(design, shift_samples) - 0.5).abs()
            ));
        }
    }
    Ok(Outcome::Walked(Box::new(sim)))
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

#[cfg(test)]
mod tests;
