//! A design walked: its walking model (`walking_model`) run by the engine, the other friction law for
//! comparison, and the notes on the design's inputs that distort the gait (the study's period
//! convention, the current PGO's one-leg-at-a-time cycle and its four-bar, an opposite leg off half a
//! stride).

use super::model::{model_phase_of, walking_model};
use crate::design::{Design, OppositeLeg};
use crate::math::dynamics::current_pgo::resolve_four_bar;
use crate::math::dynamics::settings::Variant;
use crate::math::dynamics::{walk_with_friction_runs, DynamicsError, Outcome};
use crate::math::gait::PeriodConvention;
use crate::stages::trajectory::joint_trajectories;

/// Walks the design: the design's friction law, then (for comparison) the other law with its defaults
/// (`dynamics::walk_with_friction_runs`), with what an engineer should know about the design's inputs
/// in the walk's `notes`.
pub fn simulate(design: &Design) -> Result<Outcome, DynamicsError> {
    let model = walking_model(design)?;
    let settings = &design.dynamics;
    let mut sim = match walk_with_friction_runs(&model, settings) {
        Outcome::Walked(s) => s,
        not_walking @ Outcome::NotWalking(_) => return Ok(not_walking),
    };
    if design.gait.period == PeriodConvention::Thesis {
        sim.notes.push(
            "the gait series use the study's period convention (all samples of the table as one period): the \
             repeated 100 % sample holds every joint still for one sample at heel strike, which raises the \
             impacts; judge the model by the exact convention (designs/reference_exact.toml)"
                .to_string(),
        );
    }
    if settings.variant == Variant::CurrentPgo {
        let hip = joint_trajectories(design, &design.gait.hip)?.given;
        let (h, synthesized) = resolve_four_bar(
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
    Ok(Outcome::Walked(sim))
}
