//! The equations of motion of the walking body. With the torso upright and every joint prescribed the body
//! can only translate: its two coordinates are the hip joint's x and y, and Newton's law for the whole body
//!
//! ```text
//! M x'' = sum F_x - M d_x''(t),      M y'' = sum F_y - M g - M d_y''(t)
//! ```
//! is exact, d(t) being the prescribed offset of the whole-body centre of mass from the hip. The ground
//! forces at the sole points decide where the body goes. The torso's orientation is held by a constraint
//! moment, the balance torque (see [`super::inverse`]).

use super::body::Body;
use super::contact::{friction, normal_force};
use super::motion::{leg_pose, sole_points, Kinematic, LegPose, LegSeries, SoleShift};
use super::settings::{FrictionLaw, Orthosis, Sole, Variant};
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use crate::core::units::STANDARD_GRAVITY_M_PER_S2;
use serde::Serialize;

/// The walking model: body, prescribed gait, sole and friction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WalkingModel {
    /// The scaled body.
    pub body: Body,
    /// The two legs, index 0 the data as given (the trajectory's `data-leg`), 1 the other.
    pub leg_order: [Leg; 2],
    /// Joint angle series of the two legs, in the order of `leg_order`.
    pub legs: [LegSeries; 2],
    /// Stride fraction at which each leg's gait data start (its heel strike in the data): 0 for the
    /// data leg, the opposite-leg shift for the other.
    pub leg_phase: [f64; 2],
    /// The sole and its contact points.
    pub sole: Sole,
    /// The sole inclination used, rad (toe up positive).
    pub inclination_rad: f64,
    /// Friction law.
    pub friction: FrictionLaw,
    /// Stride period, s.
    pub stride_s: f64,
    /// What walks.
    pub variant: Variant,
    /// The orthosis of a PGO variant (its masses are already in `body`).
    pub orthosis: Option<Orthosis>,
}

/// The hip's position and velocity, m and m/s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct HipState {
    /// Forward position, m.
    pub x_m: f64,
    /// Height, m.
    pub y_m: f64,
    /// Forward velocity, m/s.
    pub vx_m_per_s: f64,
    /// Vertical velocity, m/s.
    pub vy_m_per_s: f64,
}

/// The force at one contact point and where it acts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointForce {
    /// World position of the point, m.
    pub position: V2,
    /// World velocity of the point, m/s.
    pub velocity: V2,
    /// Penetration, m (negative above the ground).
    pub penetration_m: f64,
    /// Force on the foot (F_x, F_y), N.
    pub force: V2,
    /// LuGre bristle rate, m/s (0 for the pseudo-Coulomb law).
    pub bristle_rate_m_per_s: f64,
}

impl WalkingModel {
    /// Total body mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.body.mass_kg
    }

    /// The contact points in the foot frame.
    pub fn sole_frame(&self) -> Vec<V2> {
        sole_points(&self.body, &self.sole, self.inclination_rad)
    }

    /// Contact points per sole.
    pub fn points(&self) -> usize {
        self.sole.points.len()
    }

    /// Both legs' poses relative to the hip at time `t_s`.
    pub fn poses(&self, t_s: f64) -> [LegPose; 2] {
        let frame = self.sole_frame();
        let pose = |l: usize| {
            leg_pose(
                &self.body,
                &frame,
                self.legs[l].angles(t_s, self.stride_s),
                &self.sole_shift(l, t_s),
            )
        };
        [pose(0), pose(1)]
    }

    /// The sole's shift in leg `l`'s foot frame at time `t_s`: none for the bare foot; for a PGO minus the
    /// plate stack, plus the lower plate's retraction while it releases (in the leg's own cycle).
    pub fn sole_shift(&self, l: usize, t_s: f64) -> SoleShift {
        let Some(o) = &self.orthosis else {
            return [0.0; 3];
        };
        let r = if self.variant.releases() {
            o.retraction((t_s / self.stride_s - self.leg_phase[l]).rem_euclid(1.0))
        } else {
            [0.0; 3]
        };
        let t = self.stride_s;
        [-o.plate_stack_m + r[0], r[1] / t, r[2] / (t * t)]
    }

    /// The whole-body centre of mass relative to the hip, d(t), with its derivatives.
    pub fn com_offset(&self, poses: &[LegPose; 2]) -> Kinematic {
        let b = &self.body;
        let masses = [b.thigh.mass_kg, b.shank.mass_kg, b.foot.mass_kg];
        let mut sum = Kinematic {
            p: V2::new(0.0, b.upper_body.mass_kg * b.upper_body.com_above_hip_m),
            ..Kinematic::default()
        };
        for pose in poses {
            for (c, m) in pose.com.iter().zip(masses) {
                sum.p += m * c.p;
                sum.v += m * c.v;
                sum.a += m * c.a;
            }
        }
        let m = self.mass_kg();
        Kinematic {
            p: sum.p / m,
            v: sum.v / m,
            a: sum.a / m,
        }
    }

    /// The force at every contact point (leg-major, heel first) for the hip state and bristle deflections
    /// `bristles_m` (one per point; ignored by the pseudo-Coulomb law).
    pub fn point_forces(
        &self,
        poses: &[LegPose; 2],
        hip: &HipState,
        bristles_m: &[f64],
    ) -> Vec<PointForce> {
        let origin = V2::new(hip.x_m, hip.y_m);
        let speed = V2::new(hip.vx_m_per_s, hip.vy_m_per_s);
        let n = self.points();
        let mut out = Vec::with_capacity(2 * n);
        for (l, pose) in poses.iter().enumerate() {
            for (i, (c, k)) in self.sole.points.iter().zip(&pose.contacts).enumerate() {
                let position = origin + k.p;
                let velocity = speed + k.v;
                let pen = -position.y;
                let (fy, _) = normal_force(c, pen, velocity.y);
                let f = friction(
                    &self.friction,
                    fy,
                    velocity.x,
                    bristles_m.get(l * n + i).copied().unwrap_or(0.0),
                );
                out.push(PointForce {
                    position,
                    velocity,
                    penetration_m: pen,
                    force: V2::new(f.fx_n, fy),
                    bristle_rate_m_per_s: f.bristle_rate_m_per_s,
                });
            }
        }
        out
    }

    /// The hip's acceleration under total ground force `ground`, m/s^2.
    pub fn hip_acceleration(&self, ground: V2, com_offset: &Kinematic) -> V2 {
        ground / self.mass_kg() - V2::new(0.0, STANDARD_GRAVITY_M_PER_S2) - com_offset.a
    }

    /// The right-hand side of the state equations for the adaptive reference:
    /// state = [x, y, x', y', z_1 .. z_2n] (z the bristle deflections).
    pub fn rhs(&self, t_s: f64, state: &[f64], rate: &mut [f64]) {
        let poses = self.poses(t_s);
        let hip = HipState {
            x_m: state[0],
            y_m: state[1],
            vx_m_per_s: state[2],
            vy_m_per_s: state[3],
        };
        let forces = self.point_forces(&poses, &hip, &state[4..]);
        let ground: V2 = forces.iter().map(|f| f.force).sum();
        let a = self.hip_acceleration(ground, &self.com_offset(&poses));
        rate[0] = state[2];
        rate[1] = state[3];
        rate[2] = a.x;
        rate[3] = a.y;
        for (r, f) in rate[4..].iter_mut().zip(&forces) {
            *r = f.bristle_rate_m_per_s;
        }
    }

    /// The start the issue asks for: standing on the data leg's foot (index 0) at the gait's speed. At
    /// t = 0 the hip is placed so that that sole's lowest point penetrates half the depth at which one sole carries the
    /// body's weight, and moves so that this point is at rest. With `from_rest` the hip starts at rest
    /// instead (the study's window).
    pub fn start(&self, from_rest: bool) -> HipState {
        let poses = self.poses(0.0);
        let (lowest, c) = poses[0]
            .contacts
            .iter()
            .zip(&self.sole.points)
            .min_by(|a, b| a.0.p.y.total_cmp(&b.0.p.y))
            .expect("a sole has at least one point");
        let k_sole: f64 = self.sole.points.iter().map(|p| p.stiffness_n_per_m).sum();
        let weight = self.mass_kg() * STANDARD_GRAVITY_M_PER_S2;
        let pen = 0.5 * (weight / k_sole).powf(1.0 / c.exponent);
        let (vx, vy) = if from_rest {
            (0.0, 0.0)
        } else {
            (-lowest.v.x, -lowest.v.y)
        };
        HipState {
            x_m: 0.0,
            y_m: -lowest.p.y - pen,
            vx_m_per_s: vx,
            vy_m_per_s: vy,
        }
    }
}
