//! What the prescribed motion costs: joint moments by a Newton-Euler recursion from each foot up, joint
//! powers, the balance torque that holds the torso upright, and the mechanical energy (for the
//! virtual-power check).
//!
//! Per leg, with a_c the CoM accelerations, alpha the segment angular accelerations, g^ = (0, g), forces
//! F on a segment from its proximal neighbour and counter-clockwise moments M, cross(a, b) = a_x b_y - a_y b_x:
//! ```text
//! foot:  F_a = m_f (a_f + g^) - sum F_k,   M_a = I_f alpha_f - cross(A - c_f, F_a) - sum cross(P_k - c_f, F_k)
//! shank: F_k = m_s (a_s + g^) + F_a,       M_k = I_s alpha_s + M_a - cross(K - c_s, F_k) + cross(A - c_s, F_a)
//! thigh: F_h = m_t (a_t + g^) + F_k,       M_h = I_t alpha_t + M_k - cross(H - c_t, F_h) + cross(K - c_t, F_k)
//! ```
//! The joint moments are reported conjugate to the joint angles (so that power = moment x angle rate):
//! hip = M_h (flexor positive), knee = -M_k (flexor positive), ankle = M_a (dorsiflexor positive).
//! Upper body (no rotation, CoM y_u above the hip): balance torque = sum M_h + y_u sum F_h,x.

use super::model::{HipState, PointForce, WalkingModel};
use super::motion::LegPose;
use crate::core::scalar::V2;
use crate::core::units::STANDARD_GRAVITY_M_PER_S2;

fn cross(a: V2, b: V2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// One leg's joint loads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegLoads {
    /// Hip, knee, ankle moments conjugate to flexion, flexion, dorsiflexion, N*m.
    pub moments_n_m: [f64; 3],
    /// Hip, knee, ankle powers (moment x joint angle rate), W.
    pub powers_w: [f64; 3],
    /// Force on the thigh from the pelvis at the hip, N.
    pub hip_force_n: V2,
    /// Total ground force on this foot, N.
    pub ground_force_n: V2,
    /// Centre of pressure x (world), m; `None` without contact.
    pub cop_x_m: Option<f64>,
    /// Deepest penetration of this sole, m (negative above the ground).
    pub penetration_m: f64,
    /// Force-weighted sliding speed of this sole, sum F_n |v_x| / sum F_n, m/s (0 without contact).
    pub slip_speed_m_per_s: f64,
}

/// Everything at one output sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Hip state.
    pub hip: HipState,
    /// Hip acceleration, m/s^2.
    pub hip_acceleration: V2,
    /// Whole-body centre of mass (world), m.
    pub com_m: V2,
    /// Both legs' poses relative to the hip.
    pub poses: [LegPose; 2],
    /// Both legs' loads, in the order of [`super::model::WalkingModel::leg_order`].
    pub legs: [LegLoads; 2],
    /// Balance (torso constraint) torque, N*m, counter-clockwise on the upper body.
    pub balance_torque_n_m: f64,
    /// Every contact point's force.
    pub points: Vec<PointForce>,
}

/// The sample at time `t_s` for the state [x, y, x', y', z..].
pub fn sample(model: &WalkingModel, t_s: f64, state: &[f64]) -> Sample {
    let poses = model.poses(t_s);
    let hip = HipState {
        x_m: state[0],
        y_m: state[1],
        vx_m_per_s: state[2],
        vy_m_per_s: state[3],
    };
    let points = model.point_forces(&poses, &hip, &state[4..]);
    let ground: V2 = points.iter().map(|p| p.force).sum();
    let d = model.com_offset(&poses);
    let a_h = model.hip_acceleration(ground, &d);
    let h = V2::new(hip.x_m, hip.y_m);
    let n = model.points();
    let legs = [0, 1].map(|l| leg_loads(model, &poses[l], h, a_h, &points[l * n..(l + 1) * n]));
    let b = &model.body.upper_body;
    let balance = legs
        .iter()
        .map(|l| l.moments_n_m[0] + b.com_above_hip_m * l.hip_force_n.x)
        .sum();
    Sample {
        t_s,
        hip,
        hip_acceleration: a_h,
        com_m: h + d.p,
        poses,
        legs,
        balance_torque_n_m: balance,
        points,
    }
}

fn leg_loads(model: &WalkingModel, pose: &LegPose, h: V2, a_h: V2, pts: &[PointForce]) -> LegLoads {
    let b = &model.body;
    let g = V2::new(0.0, STANDARD_GRAVITY_M_PER_S2);
    let seg = &pose.segments;
    let (ct, cs, cf) = (h + pose.com[0].p, h + pose.com[1].p, h + pose.com[2].p);
    let (knee, ankle) = (h + pose.knee.p, h + pose.ankle.p);
    let acc = |i: usize| a_h + pose.com[i].a + g;
    let ground: V2 = pts.iter().map(|p| p.force).sum();
    let f_a = b.foot.mass_kg * acc(2) - ground;
    let m_a = b.foot.inertia_kg_m2 * seg.foot.acceleration_rad_per_s2
        - cross(ankle - cf, f_a)
        - pts
            .iter()
            .map(|p| cross(p.position - cf, p.force))
            .sum::<f64>();
    let f_k = b.shank.mass_kg * acc(1) + f_a;
    let m_k = b.shank.inertia_kg_m2 * seg.shank.acceleration_rad_per_s2 + m_a
        - cross(knee - cs, f_k)
        + cross(ankle - cs, f_a);
    let f_h = b.thigh.mass_kg * acc(0) + f_k;
    let m_h = b.thigh.inertia_kg_m2 * seg.thigh.acceleration_rad_per_s2 + m_k - cross(h - ct, f_h)
        + cross(knee - ct, f_k);
    let j = &pose.joints;
    let moments = [m_h, -m_k, m_a];
    let rates = [
        j.hip.rate_rad_per_s,
        j.knee.rate_rad_per_s,
        j.ankle.rate_rad_per_s,
    ];
    let fy: f64 = pts.iter().map(|p| p.force.y).sum();
    let (cop, slip) = if fy > 0.0 {
        (
            Some(pts.iter().map(|p| p.force.y * p.position.x).sum::<f64>() / fy),
            pts.iter()
                .map(|p| p.force.y * p.velocity.x.abs())
                .sum::<f64>()
                / fy,
        )
    } else {
        (None, 0.0)
    };
    LegLoads {
        moments_n_m: moments,
        powers_w: [0, 1, 2].map(|i| moments[i] * rates[i]),
        hip_force_n: f_h,
        ground_force_n: ground,
        cop_x_m: cop,
        penetration_m: pts
            .iter()
            .map(|p| p.penetration_m)
            .fold(f64::NEG_INFINITY, f64::max),
        slip_speed_m_per_s: slip,
    }
}

/// Mechanical energy (kinetic + potential, ground level zero) and its rate from the analytic
/// accelerations, J and W.
pub fn energy(model: &WalkingModel, s: &Sample) -> (f64, f64) {
    let b = &model.body;
    let g = STANDARD_GRAVITY_M_PER_S2;
    let vh = V2::new(s.hip.vx_m_per_s, s.hip.vy_m_per_s);
    let mu = b.upper_body.mass_kg;
    let mut e = 0.5 * mu * vh.norm_squared() + mu * g * (s.hip.y_m + b.upper_body.com_above_hip_m);
    let mut rate = mu * vh.dot(&s.hip_acceleration) + mu * g * vh.y;
    let parts = [
        (b.thigh.mass_kg, b.thigh.inertia_kg_m2),
        (b.shank.mass_kg, b.shank.inertia_kg_m2),
        (b.foot.mass_kg, b.foot.inertia_kg_m2),
    ];
    for pose in &s.poses {
        let angles = [pose.segments.thigh, pose.segments.shank, pose.segments.foot];
        for ((c, (m, i)), w) in pose.com.iter().zip(parts).zip(angles) {
            let v = vh + c.v;
            let a = s.hip_acceleration + c.a;
            let y = s.hip.y_m + c.p.y;
            e += 0.5 * m * v.norm_squared() + 0.5 * i * w.rate_rad_per_s.powi(2) + m * g * y;
            rate += m * v.dot(&a) + i * w.rate_rad_per_s * w.acceleration_rad_per_s2 + m * g * v.y;
        }
    }
    (e, rate)
}

/// Power of the ground forces on the feet, sum F_k . v_k, W.
pub fn contact_power(s: &Sample) -> f64 {
    s.points.iter().map(|p| p.force.dot(&p.velocity)).sum()
}
