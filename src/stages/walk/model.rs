//! The walking model of a design: the Hanavan body of its mass and stature (with the orthosis' parts on
//! the segments they are strapped to), both legs' gait series from its trajectories, its sole and friction
//! law, and for the current PGO the four-bar drive fitted to series.

use crate::design::{Design, OppositeLeg};
use crate::math::dynamics::body::hanavan_body;
use crate::math::dynamics::current_pgo::{current_pgo_legs, resolve_four_bar};
use crate::math::dynamics::model::WalkingModel;
use crate::math::dynamics::motion::{flat_foot_inclination, LegSeries};
use crate::math::dynamics::settings::Variant;
use crate::math::dynamics::DynamicsError;
use crate::math::gait::{FourierSeries, PeriodConvention};
use crate::stages::trajectory::{joint_trajectories, LegTrajectory};

/// The walking model of a design: body, gait series of both legs, sole and friction.
pub fn walking_model(design: &Design) -> Result<WalkingModel, DynamicsError> {
    let s = &design.dynamics;
    let mut body = hanavan_body(s.body_mass_kg, s.stature_m)?;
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
    let rad = |t: &LegTrajectory| t.fit.series.scaled(t.sign.to_radians());
    let still = FourierSeries::default;
    // In the orthosis the ankle stands on the footplate; a locked knee is straight.
    let knee_of = |t| {
        if variant.knee_driven() {
            rad(t)
        } else {
            still()
        }
    };
    let ankle_of = |t| if variant.orthosis() { still() } else { rad(t) };
    if variant == Variant::CurrentPgo {
        // One leg at a time: both legs run the data leg's drive, half of a two-stride cycle apart.
        let hip_fit = rad(&hip.given);
        let (four_bar, _) = resolve_four_bar(s.orthosis.four_bar_hip, &hip_fit)?;
        let pgo = current_pgo_legs(&four_bar, &hip_fit, &rad(&knee.given))?;
        let inclination = s
            .sole
            .inclination_rad
            .unwrap_or_else(|| flat_foot_inclination(&pgo.drive, gait.stride_period_s));
        return Ok(WalkingModel {
            body,
            leg_order: hip.data_order(),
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
        leg_order: hip.data_order(),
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
pub(super) fn model_phase_of(design: &Design, shift: usize) -> f64 {
    let n = match design.gait.period {
        PeriodConvention::Thesis => design.gait.table.len(),
        PeriodConvention::Exact => design.gait.table.len().saturating_sub(1),
    };
    shift as f64 / n.max(1) as f64
}
