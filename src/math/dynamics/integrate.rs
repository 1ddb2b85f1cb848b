//! Integration of the equations of motion: the fast fixed-step scheme and the adaptive reference.
//!
//! **Semi-implicit midpoint**, implicit in velocity: the contact is evaluated at the half step
//! q_m = q_n + h/2 v_n, t_m = t_n + h/2, with the forces linearised in the velocity about v_n,
//! F(q_m, (v_n + v_n+1)/2) ~ F(q_m, v_n) + J (v_n+1 - v_n)/2, J the 2 x 2 Jacobian dF/dv:
//!
//! ```text
//! (I - h J / (2M)) (v_n+1 - v_n) = h a(q_m, v_n, t_m),     q_n+1 = q_m + h/2 v_n+1
//! ```
//! Second order (a Stormer-Verlet step whose velocity update is the implicit midpoint rule), and
//! stable where the regularised friction law is stiff (dF_x/dv = gamma F_n / eps near zero slip). The step
//! divides the stride exactly, so the prescribed kinematics are tabulated once per stride at every half
//! step (from the series on a phasor grid) and reused. LuGre bristles are updated implicitly per point after
//! the velocity. **Reference**: Radau IIA of order 5 with adaptive steps (`differential-equations`).

use super::contact::{friction, friction_step, normal_force};
use super::model::{HipState, WalkingModel};
use super::motion::{leg_contacts_and_mass_acceleration, Angle, JointAngles, LegSeries};
use super::settings::{DynamicsSettings, Integrator};
use crate::core::scalar::V2;
use crate::math::gait::series::turn_phasors;
use serde::Serialize;

/// The hip and bristle states at the output samples.
#[derive(Debug, Clone, PartialEq)]
pub struct StateHistory {
    /// Sample times, s.
    pub times_s: Vec<f64>,
    /// [x, y, x', y', z_1 .. z_2n] per sample.
    pub states: Vec<Vec<f64>>,
    /// Integration steps taken (accepted steps for the adaptive reference).
    pub steps: usize,
    /// The fixed step used, s (`None` for the adaptive reference).
    pub step_s: Option<f64>,
}

/// Why a run stopped before its end: an outcome, not an error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Divergence {
    /// When, s.
    pub time_s: f64,
    /// What happened.
    pub cause: String,
}

impl std::fmt::Display for Divergence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the walking simulation diverged at t = {:.4} s: {}",
            self.time_s, self.cause
        )
    }
}

/// The hip is "through the floor" below this fraction of the leg length.
pub const FLOOR_FRACTION_OF_LEG: f64 = 0.5;

fn check_state(model: &WalkingModel, t: f64, s: &[f64]) -> Result<(), Divergence> {
    if s.iter().any(|v| !v.is_finite()) {
        return Err(Divergence {
            time_s: t,
            cause: "the state is no longer finite (a step too large for the contact stiffness?)"
                .into(),
        });
    }
    let floor = FLOOR_FRACTION_OF_LEG * model.body.leg_length_m();
    if s[1] < floor {
        return Err(Divergence {
            time_s: t,
            cause: format!(
                "the body fell through the floor: hip {:.3} m above the ground, below half the leg length ({:.3} m); the contact is too soft for the body's weight",
                s[1], floor
            ),
        });
    }
    if s[1] > 3.0 * model.body.leg_length_m() {
        return Err(Divergence {
            time_s: t,
            cause: format!("the body flew off: hip {:.3} m above the ground", s[1]),
        });
    }
    Ok(())
}

/// One stride of prescribed kinematics at the mid-steps: per step, the contact points' heights and
/// velocities relative to the hip (leg-major), and the CoM offset's acceleration.
struct StrideTable {
    contact_y: Vec<f64>,
    contact_v: Vec<V2>,
    com_a: Vec<V2>,
    per_step: usize,
}

fn angles_on_grid(
    leg: &LegSeries,
    phasors: &[(f64, f64)],
    n: usize,
    stride_s: f64,
) -> Vec<JointAngles> {
    let one = |s: &crate::math::gait::FourierSeries| -> Vec<Angle> {
        s.derivatives_on_grid(phasors, n)
            .into_iter()
            .map(|d| Angle {
                value_rad: d[0],
                rate_rad_per_s: d[1] / stride_s,
                acceleration_rad_per_s2: d[2] / (stride_s * stride_s),
            })
            .collect()
    };
    let (h, k, a) = (one(&leg.hip), one(&leg.knee), one(&leg.ankle));
    (0..n)
        .map(|i| JointAngles {
            hip: h[i],
            knee: k[i],
            ankle: a[i],
        })
        .collect()
}

impl StrideTable {
    /// The table at the n mid-steps t = (i + 1/2) T / n: the series shifted exactly by half a step
    /// (`phase_shifted`), evaluated on the phasor grid of n.
    fn at_midsteps(model: &WalkingModel, n: usize) -> StrideTable {
        let phasors = turn_phasors(n);
        let half = 0.5 / n as f64;
        let grids: Vec<Vec<JointAngles>> = model
            .legs
            .iter()
            .map(|l| {
                let shifted = LegSeries {
                    hip: l.hip.phase_shifted(half),
                    knee: l.knee.phase_shifted(half),
                    ankle: l.ankle.phase_shifted(half),
                };
                angles_on_grid(&shifted, &phasors, n, model.stride_s)
            })
            .collect();
        let per_step = 2 * model.points();
        let frame = model.sole_frame();
        let mut table = StrideTable {
            contact_y: Vec::with_capacity(n * per_step),
            contact_v: Vec::with_capacity(n * per_step),
            com_a: Vec::with_capacity(n),
            per_step,
        };
        let m = model.mass_kg();
        let h = model.stride_s / n as f64;
        for i in 0..n {
            let mut sum = V2::zeros();
            let t = (i as f64 + 0.5) * h;
            for (l, grid) in grids.iter().enumerate() {
                let shift = model.sole_shift(l, t);
                sum += leg_contacts_and_mass_acceleration(
                    &model.body,
                    &frame,
                    &grid[i],
                    &shift,
                    &mut table.contact_y,
                    &mut table.contact_v,
                );
            }
            // The upper body does not rotate: its CoM offset is constant and adds no acceleration.
            table.com_a.push(sum / m);
        }
        table
    }
}

/// Steps per stride and output samples per step for the settings.
pub fn grid(settings: &DynamicsSettings, stride_s: f64) -> (usize, usize) {
    let n = (stride_s / settings.step_s).round().max(1.0) as usize;
    let h = stride_s / n as f64;
    let every = (settings.output_interval_s / h).round().max(1.0) as usize;
    (n, every)
}

/// Integrates from `start` over `duration_s` with the fixed-step (semi-implicit midpoint) scheme, sampling every
/// `output_interval_s` (both rounded to whole steps).
pub fn semi_implicit(
    model: &WalkingModel,
    settings: &DynamicsSettings,
    start: HipState,
    duration_s: f64,
) -> Result<StateHistory, Divergence> {
    let (n, every) = grid(settings, model.stride_s);
    let h = model.stride_s / n as f64;
    // Kinematics at every mid-step: the contact is evaluated there.
    let table = StrideTable::at_midsteps(model, n);
    let total = (duration_s / h).round() as usize;
    let m = model.mass_kg();
    let g = crate::core::units::STANDARD_GRAVITY_M_PER_S2;
    let points = &model.sole.points;
    let np = points.len();
    let mut q = V2::new(start.x_m, start.y_m);
    let mut v = V2::new(start.vx_m_per_s, start.vy_m_per_s);
    let mut z = vec![0.0; 2 * np];
    let lugre = matches!(model.friction, super::settings::FrictionLaw::LuGre { .. });
    let mut hist = StateHistory {
        times_s: Vec::with_capacity(total / every + 1),
        states: Vec::with_capacity(total / every + 1),
        steps: total,
        step_s: Some(h),
    };
    let record = |hist: &mut StateHistory, t: f64, q: V2, v: V2, z: &[f64]| {
        let mut s = vec![q.x, q.y, v.x, v.y];
        s.extend_from_slice(z);
        hist.times_s.push(t);
        hist.states.push(s);
    };
    record(&mut hist, 0.0, q, v, &z);
    for i in 0..total {
        let jm = i % n;
        let j = jm * table.per_step;
        let q_eval = q + 0.5 * h * v;
        let mut f = V2::zeros();
        let (mut jxx, mut jxy, mut jyy) = (0.0, 0.0, 0.0);
        for k in 0..2 * np {
            let pen = -(q_eval.y + table.contact_y[j + k]);
            if pen <= 0.0 {
                continue;
            }
            let vc = v + table.contact_v[j + k];
            let (fy, dfy) = normal_force(&points[k % np], pen, vc.y);
            if fy == 0.0 {
                continue;
            }
            let fr = if lugre {
                friction_step(&model.friction, fy, vc.x, z[k], h).0
            } else {
                friction(&model.friction, fy, vc.x, 0.0)
            };
            f += V2::new(fr.fx_n, fy);
            jxx += fr.dfx_dvx;
            jxy += fr.dfx_dfn * dfy;
            jyy += dfy;
        }
        let a = f / m - V2::new(0.0, g) - table.com_a[jm];
        // (I - h J / (2M)) dv = h a, J = [[jxx, jxy], [0, jyy]]: upper triangular.
        let hj = 0.5 * h;
        let (a11, a12, a22) = (1.0 - hj * jxx / m, -hj * jxy / m, 1.0 - hj * jyy / m);
        let dvy = h * a.y / a22;
        let dvx = (h * a.x - a12 * dvy) / a11;
        v += V2::new(dvx, dvy);
        q = q_eval + 0.5 * h * v;
        if lugre {
            for (k, zk) in z.iter_mut().enumerate() {
                let vx = v.x + table.contact_v[j + k].x;
                *zk = friction_step(&model.friction, 0.0, vx, *zk, h).1;
            }
        }
        if (i + 1) % every == 0 {
            let t = (i + 1) as f64 * h;
            check_state(model, t, &[q.x, q.y, v.x, v.y])?;
            record(&mut hist, t, q, v, &z);
        }
    }
    Ok(hist)
}

/// State length of the Radau reference: the hip's 4 and up to [`RADAU_MAX_BRISTLES`] bristles (padding
/// rates zero). Fixed-size, because the crate's Radau needs a state whose shape it knows at compile time.
const RADAU_STATE: usize = 4 + RADAU_MAX_BRISTLES;
/// Largest step of the Radau reference, s: contact transitions last a few milliseconds.
pub const RADAU_MAX_STEP_S: f64 = 5e-4;
/// Most LuGre bristle states (2 x points a sole) the Radau reference carries.
pub const RADAU_MAX_BRISTLES: usize = 12;

/// The same run with the adaptive Radau IIA reference, sampled on the same grid.
pub fn radau(
    model: &WalkingModel,
    settings: &DynamicsSettings,
    start: HipState,
    duration_s: f64,
) -> Result<StateHistory, Divergence> {
    use differential_equations::prelude::*;
    let bristles = match model.friction {
        super::settings::FrictionLaw::PseudoCoulomb { .. } => 0,
        super::settings::FrictionLaw::LuGre { .. } => 2 * model.points(),
    };
    if bristles > RADAU_MAX_BRISTLES {
        return Err(Divergence {
            time_s: 0.0,
            cause: format!(
                "the Radau reference carries LuGre bristles of at most {} points a sole, got {}; use the semi-implicit integrator",
                RADAU_MAX_BRISTLES / 2,
                model.points()
            ),
        });
    }
    struct Rhs<'a>(&'a WalkingModel, usize);
    impl ODE<f64, [f64; RADAU_STATE]> for Rhs<'_> {
        fn diff(&self, t: f64, y: &[f64; RADAU_STATE], dydt: &mut [f64; RADAU_STATE]) {
            let n = 4 + self.1;
            self.0.rhs(t, &y[..n], &mut dydt[..n]);
            for r in &mut dydt[n..] {
                *r = 0.0;
            }
        }
    }
    let (n, every) = grid(settings, model.stride_s);
    let h = model.stride_s / n as f64;
    let dt = every as f64 * h;
    let count = (duration_s / h).round() as usize / every;
    let times: Vec<f64> = (0..=count).map(|i| i as f64 * dt).collect();
    let mut y0 = [0.0; RADAU_STATE];
    y0[..4].copy_from_slice(&[start.x_m, start.y_m, start.vx_m_per_s, start.vy_m_per_s]);
    let rhs = Rhs(model, bristles);
    let end = *times.last().unwrap_or(&0.0);
    let solution = IVP::ode(&rhs, 0.0, end, y0)
        .t_eval(&times)
        .method(
            ImplicitRungeKutta::radau5()
                .rtol(settings.relative_tolerance)
                .atol(settings.absolute_tolerance)
                .h0(1e-5)
                .h_max(RADAU_MAX_STEP_S)
                .max_steps(100_000_000),
        )
        .solve()
        .map_err(|e| Divergence {
            time_s: end,
            cause: format!("the adaptive reference failed: {e:?}"),
        })?;
    let mut hist = StateHistory {
        times_s: Vec::new(),
        states: Vec::new(),
        steps: solution.steps.accepted,
        step_s: None,
    };
    let keep = 4 + 2 * model.points();
    for (t, y) in solution.iter() {
        check_state(model, *t, y)?;
        let mut s = y[..4 + bristles].to_vec();
        s.resize(keep, 0.0);
        hist.times_s.push(*t);
        hist.states.push(s);
    }
    Ok(hist)
}

/// Integrates with the settings' integrator.
pub fn integrate(
    model: &WalkingModel,
    settings: &DynamicsSettings,
    start: HipState,
    duration_s: f64,
) -> Result<StateHistory, Divergence> {
    match settings.integrator {
        Integrator::SemiImplicit => semi_implicit(model, settings, start, duration_s),
        Integrator::Radau => radau(model, settings, start, duration_s),
    }
}
