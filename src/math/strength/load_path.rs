//! The hip drive's load path at every phase: hip moment -> coupler force -> follower normal force on the
//! cam and guide side load -> cam shaft torque.
//!
//! # The mechanism state and its sign conventions
//!
//! Ground frame, origin at the cam centre O, angles counter-clockwise from x. The guide has direction
//! u = (cos theta2, sin theta2) and normal n = (-sin theta2, cos theta2), offset e (`guide_offset_m`) from
//! O along n. Roller centre A = r2 u + e n. Coupler AB of length r3 at angle theta3: B = A + r3 e^{i theta3}.
//! Crank HB of length r4 at angle theta4 about the hip pivot H = r1 e^{i theta1}. The loop is
//! r2 e^{i theta2} + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1} = 0 (`kinematics::slider_crank`).
//!
//! The cam turns at the signed angular velocity omega (`cam_speed_rad_s`, counter-clockwise positive). In
//! the study's convention the cam angle of the roller is phi = theta2 + 2 pi t, so the cam turns clockwise,
//! omega = -2 pi / T (T the stride period). The relative velocity of A with respect to the cam,
//! v_rel = (dr2/dt) u - omega k x A, is tangent to the pitch curve; the pitch-curve normal n_c is
//! perpendicular to it, oriented so that n_c . u >= 0. The pressure angle alpha is the angle from u to n_c,
//! n_c = cos(alpha) u - sin(alpha) n; for e = 0 this is tan(alpha) = (dr2/dphi) / r2 with
//! dr2/dphi = (dr2/dt) / (-omega): positive while the roller moves outward.
//!
//! # Statics (massless links, frictionless guide and pins)
//!
//! The hip moment M is the moment the drive applies to the leg about H, counter-clockwise positive (the
//! sense of theta4), so the drive delivers the power M dtheta4/dt to the leg.
//!
//! 1. The coupler is a two-force member. With P its tension (force P w3 on A, -P w3 on B,
//!    w3 = e^{i theta3}), the moment about H is M = -P r4 sin(theta3 - theta4), so
//!    P = -M / (r4 sin(theta3 - theta4)) and |F_c| = |M| / (r4 |sin(theta3 - theta4)|).
//! 2. The roller is in equilibrium under P w3, the cam's normal force N n_c and the guide's side force S n:
//!    along u, N = -P cos(theta3 - theta2) / cos(alpha); along n, S = -P sin(theta3 - theta2) + N sin(alpha).
//!    N > 0: the cam pushes the roller outward along n_c, so the flank on the -n_c side of the pitch curve
//!    (the *inner* flank, towards O) carries the load; N < 0: the *outer* flank.
//! 3. The torque the drive applies to the cam about O (counter-clockwise positive) balances the moment of the
//!    roller's reaction: T = N (A x n_c). Virtual work: T omega = M dtheta4/dt at every phase, because
//!    n_c is perpendicular to v_rel (tested to `tolerance::RELATIVE` on states built from the closed form).
//!
//! Given only a peak moment (`JointMoment::Envelope`), |M| = peak is applied at every phase; the loads are then
//! computed with M = +peak and reported as magnitudes, and both flanks are checked at every phase.

use serde::Serialize;

use super::error::StrengthError;
use crate::core::loads::{JointMoment, JointMomentAt};
use crate::core::tolerance;

/// The mechanism state at one phase, from the cam synthesis (see the module doc for the conventions).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveState {
    /// Stride fraction t in [0, 1] (0 = heel strike).
    pub stride_fraction: f64,
    /// Time since heel strike, in seconds (t times the stride period).
    pub time_s: f64,
    /// Follower position r2 along the guide, in metres.
    pub r2_m: f64,
    /// dr2/dt, in m/s.
    pub dr2_dt_m_s: f64,
    /// Guide direction theta2, in radians.
    pub theta2_rad: f64,
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Crank (hip) angle theta4, in radians.
    pub theta4_rad: f64,
    /// dtheta4/dt, in rad/s.
    pub dtheta4_dt_rad_s: f64,
    /// Signed cam angular velocity omega, counter-clockwise positive, in rad/s (study: -2 pi / T).
    pub cam_speed_rad_s: f64,
    /// Signed curvature of the pitch curve at A, in 1/m: > 0 where the pitch curve is convex (centre of
    /// curvature on the -n_c side, towards O, as for a circle about O), < 0 where concave, 0 where straight.
    /// For a polar pitch curve r(phi): (r^2 + 2 r'^2 - r r'') / (r^2 + r'^2)^{3/2}, ' = d/dphi.
    pub pitch_curvature_per_m: f64,
    /// The moment at the hip that accelerates the linkage's own parts, in N*m (sense of theta4;
    /// `kinematics::SliderCrank::inertia_moment_n_m`), added to the leg's hip moment.
    pub linkage_inertia_moment_n_m: f64,
}

/// The hip linkage data the statics need besides the state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HipLinkage {
    /// Crank length r4 = |HB|, in metres.
    pub crank_length_m: f64,
    /// Guide offset e from O along n, in metres. Default 0 (guide through O).
    pub guide_offset_m: f64,
}

/// The loads at one phase (signs as in the module doc; for an envelope, computed with M = +peak).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct PhaseLoads {
    /// Stride fraction.
    pub stride_fraction: f64,
    /// Time since heel strike, in s.
    pub time_s: f64,
    /// Hip moment M applied (the leg's load plus the linkage's inertia), in N*m.
    pub hip_moment_n_m: f64,
    /// The linkage's inertia moment within it, in N*m.
    pub linkage_inertia_moment_n_m: f64,
    /// Hip power M dtheta4/dt, in W.
    pub hip_power_w: f64,
    /// Coupler tension P (negative: compression), in N.
    pub coupler_force_n: f64,
    /// Normal force N of the cam on the roller along n_c (> 0: inner flank loaded), in N.
    pub normal_force_n: f64,
    /// Guide side force S on the roller along n, in N.
    pub side_force_n: f64,
    /// Pressure angle alpha, in rad.
    pub pressure_angle_rad: f64,
    /// Drive torque T on the cam about O, counter-clockwise positive, in N*m.
    pub cam_torque_n_m: f64,
    /// Cam power T omega, in W (equals the hip power).
    pub cam_power_w: f64,
    /// Cam angular velocity omega (copied from the state), in rad/s.
    pub cam_speed_rad_s: f64,
    /// Speed of the roller centre relative to the cam (along the pitch curve), in m/s.
    pub pitch_speed_m_s: f64,
    /// Pitch-curve curvature (copied from the state), in 1/m.
    pub pitch_curvature_per_m: f64,
    /// Roller centre distance from O, |A|, in m.
    pub roller_radius_from_cam_centre_m: f64,
}

/// |N|, the cam's normal force on the roller under a hip moment of magnitude |M| (module doc, steps 1 and
/// 2 with the pressure angle alpha): |N| = |M| |cos(theta3 - theta2)| / (r4 |sin(theta3 - theta4)| cos alpha).
/// The per-sample formula the optimizer's follower-force and contact rows evaluate; [`phase_loads`] gives
/// the same value with its sign from the state's velocities (tested against it).
pub fn normal_force_magnitude_n<T: crate::core::scalar::Real>(
    moment_n_m: T,
    crank_length_m: T,
    theta2_rad: T,
    theta3_rad: T,
    theta4_rad: T,
    pressure_angle_rad: T,
) -> T {
    normal_force_magnitude_from_n(
        moment_n_m,
        crank_length_m,
        (theta3_rad - theta2_rad).cos(),
        (theta3_rad - theta4_rad).sin(),
        pressure_angle_rad.cos(),
    )
}

/// [`normal_force_magnitude_n`] from the cosine of theta3 - theta2, the sine of theta3 - theta4 and the
/// cosine of the pressure angle: |N| = |M| |cos(theta3 - theta2)| / (r4 |sin(theta3 - theta4)| cos alpha),
/// for a caller that has them from the loop's closed form without the angles (the optimizer's rows:
/// r3 sin(theta3 - theta2) = c, r3 cos(theta3 - theta2) = s g, cos alpha = r2 / |(r2, r2' - e)|).
pub fn normal_force_magnitude_from_n<T: crate::core::scalar::Real>(
    moment_n_m: T,
    crank_length_m: T,
    cos_theta3_less_theta2: T,
    sin_theta3_less_theta4: T,
    cos_pressure_angle: T,
) -> T {
    moment_n_m.abs() * cos_theta3_less_theta2.abs()
        / (crank_length_m * sin_theta3_less_theta4.abs() * cos_pressure_angle)
}

/// Why the loads at a phase cannot be found: the mechanism is at a singular pose there.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SingularPose {
    /// Coupler and crank collinear: theta3 - theta4, rad.
    #[error("coupler and crank are collinear (theta3 - theta4 = {0:.6} rad): toggle, unbounded coupler force")]
    Toggle(f64),
    /// The roller does not move relative to the cam.
    #[error("the roller does not move relative to the cam (v_rel = 0): no pitch-curve normal")]
    NoRelativeMotion,
    /// A pressure angle of 90 deg.
    #[error("pressure angle of 90 deg: the cam pushes normal to the guide (jammed follower)")]
    Jammed,
}

/// The loads at one phase for the hip moment `moment_n_m` (module doc, steps 1 to 3).
pub fn phase_loads(
    state: &DriveState,
    linkage: &HipLinkage,
    moment_n_m: f64,
) -> Result<PhaseLoads, SingularPose> {
    let (s2, c2) = state.theta2_rad.sin_cos();
    let u = [c2, s2];
    let n = [-s2, c2];
    let e = linkage.guide_offset_m;
    let a = [state.r2_m * u[0] + e * n[0], state.r2_m * u[1] + e * n[1]];
    let sin34 = (state.theta3_rad - state.theta4_rad).sin();
    if sin34.abs() < tolerance::TOGGLE_SIN {
        return Err(SingularPose::Toggle(state.theta3_rad - state.theta4_rad));
    }
    let p = -moment_n_m / (linkage.crank_length_m * sin34);
    // Relative velocity of A with respect to the cam: v_rel = r2' u - omega k x A.
    let w = state.cam_speed_rad_s;
    let v_rel = [
        state.dr2_dt_m_s * u[0] + w * a[1],
        state.dr2_dt_m_s * u[1] - w * a[0],
    ];
    let speed = v_rel[0].hypot(v_rel[1]);
    if speed.is_nan() || speed <= 0.0 {
        return Err(SingularPose::NoRelativeMotion);
    }
    let mut nc = [-v_rel[1] / speed, v_rel[0] / speed];
    if nc[0] * u[0] + nc[1] * u[1] < 0.0 {
        nc = [-nc[0], -nc[1]];
    }
    let cos_a = nc[0] * u[0] + nc[1] * u[1];
    let sin_a = -(nc[0] * n[0] + nc[1] * n[1]);
    if cos_a < tolerance::JAM_COS {
        return Err(SingularPose::Jammed);
    }
    let d32 = state.theta3_rad - state.theta2_rad;
    let normal = -p * d32.cos() / cos_a;
    let side = -p * d32.sin() + normal * sin_a;
    let torque = normal * (a[0] * nc[1] - a[1] * nc[0]);
    Ok(PhaseLoads {
        stride_fraction: state.stride_fraction,
        time_s: state.time_s,
        hip_moment_n_m: moment_n_m,
        linkage_inertia_moment_n_m: state.linkage_inertia_moment_n_m,
        hip_power_w: moment_n_m * state.dtheta4_dt_rad_s,
        coupler_force_n: p,
        normal_force_n: normal,
        side_force_n: side,
        pressure_angle_rad: sin_a.atan2(cos_a),
        cam_torque_n_m: torque,
        cam_power_w: torque * w,
        cam_speed_rad_s: w,
        pitch_speed_m_s: speed,
        pitch_curvature_per_m: state.pitch_curvature_per_m,
        roller_radius_from_cam_centre_m: a[0].hypot(a[1]),
    })
}

/// Checks the states: at least 2, finite, stride fractions increasing, cam speed non-zero and of one sign.
pub fn validate_states(states: &[DriveState]) -> Result<(), StrengthError> {
    if states.len() < 2 {
        return Err(StrengthError::input(
            "states",
            format!("need at least 2 mechanism states, got {}", states.len()),
        ));
    }
    let sign = states[0].cam_speed_rad_s.signum();
    for (i, s) in states.iter().enumerate() {
        let bad = |message: String| StrengthError::State {
            index: i,
            stride_fraction: s.stride_fraction,
            message,
        };
        let fields = [
            ("stride_fraction", s.stride_fraction),
            ("time_s", s.time_s),
            ("r2_m", s.r2_m),
            ("dr2_dt_m_s", s.dr2_dt_m_s),
            ("theta2_rad", s.theta2_rad),
            ("theta3_rad", s.theta3_rad),
            ("theta4_rad", s.theta4_rad),
            ("dtheta4_dt_rad_s", s.dtheta4_dt_rad_s),
            ("cam_speed_rad_s", s.cam_speed_rad_s),
            ("pitch_curvature_per_m", s.pitch_curvature_per_m),
            ("linkage_inertia_moment_n_m", s.linkage_inertia_moment_n_m),
        ];
        if let Some((name, v)) = fields.iter().find(|(_, v)| !v.is_finite()) {
            return Err(bad(format!("{name} is not finite ({v})")));
        }
        if !(0.0..=1.0).contains(&s.stride_fraction) {
            return Err(bad("stride_fraction must lie in [0, 1]".into()));
        }
        if i > 0 && s.stride_fraction <= states[i - 1].stride_fraction {
            return Err(bad("stride fractions must increase".into()));
        }
        if s.cam_speed_rad_s == 0.0 || s.cam_speed_rad_s.signum() != sign {
            return Err(bad(format!(
                "cam speed must be non-zero and of one sign, got {}",
                s.cam_speed_rad_s
            )));
        }
    }
    Ok(())
}

/// The moment the cam must deliver at the hip at stride fraction `t`: the leg's load plus the linkage's
/// inertia moment `inertia_n_m`. An envelope (signs unknown) bounds it by peak + |inertia|.
pub fn drive_moment_n_m<T: crate::core::scalar::Real>(
    load: &JointMoment,
    t: f64,
    inertia_n_m: T,
) -> T {
    drive_moment_at_n_m(load.at(t), inertia_n_m)
}

/// `drive_moment_n_m` from the load at the stride fraction, read already (the optimizer reads each
/// sample's load once for every candidate).
pub fn drive_moment_at_n_m<T: crate::core::scalar::Real>(load: JointMomentAt, inertia_n_m: T) -> T {
    match load {
        JointMomentAt::Envelope { peak_n_m } => inertia_n_m.abs() + peak_n_m,
        JointMomentAt::Moment { moment_n_m } => inertia_n_m + moment_n_m,
    }
}

/// The loads at every phase under `load` and the linkage's inertia (an envelope applies
/// +(peak + |inertia|) at every phase).
pub fn hip_drive_loads(
    states: &[DriveState],
    linkage: &HipLinkage,
    load: &JointMoment,
) -> Result<Vec<PhaseLoads>, StrengthError> {
    states
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let moment = drive_moment_n_m(load, s.stride_fraction, s.linkage_inertia_moment_n_m);
            phase_loads(s, linkage, moment).map_err(|pose| StrengthError::State {
                index: i,
                stride_fraction: s.stride_fraction,
                message: pose.to_string(),
            })
        })
        .collect()
}

/// Time weights of the phases for cycle averages, summing to 1: a repeated end sample (t = 1 after t = 0)
/// gets weight 0; the others get half the periodic distance in stride fraction to their neighbours.
pub fn cycle_weights(stride_fractions: &[f64]) -> Vec<f64> {
    let n = stride_fractions.len();
    let mut weights = vec![0.0; n];
    if n == 0 {
        return weights;
    }
    let repeated =
        n > 1 && stride_fractions[n - 1] - stride_fractions[0] >= 1.0 - tolerance::STRIDE_FRACTION;
    let m = if repeated { n - 1 } else { n };
    if m == 1 {
        weights[0] = 1.0;
        return weights;
    }
    for k in 0..m {
        let next = if k + 1 < m {
            stride_fractions[k + 1]
        } else {
            stride_fractions[0] + 1.0
        };
        let prev = if k > 0 {
            stride_fractions[k - 1]
        } else {
            stride_fractions[m - 1] - 1.0
        };
        weights[k] = 0.5 * (next - prev);
    }
    weights
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_drop_a_repeated_end_sample() {
        let t: Vec<f64> = (0..=4).map(|i| i as f64 / 4.0).collect();
        let w = cycle_weights(&t);
        assert_eq!(w, vec![0.25, 0.25, 0.25, 0.25, 0.0]);
        let w = cycle_weights(&[0.0, 0.25, 0.5, 0.75]);
        assert_eq!(w, vec![0.25; 4]);
        assert!((cycle_weights(&[0.0, 0.1, 0.6]).iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }

    /// A hand-checkable pose: guide along -y (theta2 = -90 deg), roller at r2 = 0.05 m, coupler horizontal
    /// (theta3 = 0), crank vertical (theta4 = 90 deg), r4 = 0.1 m, cam at rest relative speed purely
    /// tangential (dr2/dt = 0, so alpha = 0). M = 10 N*m: P = -10 / (0.1 sin(-90 deg)) = 100 N; the coupler
    /// is normal to the guide, so N = -P cos(90 deg) = 0 and S = -P sin(90 deg) = -100 N: all the coupler
    /// force goes into the guide, none into the cam, and the cam torque is 0.
    #[test]
    fn coupler_normal_to_guide_loads_only_the_guide() {
        let state = DriveState {
            stride_fraction: 0.0,
            time_s: 0.0,
            r2_m: 0.05,
            dr2_dt_m_s: 0.0,
            theta2_rad: -std::f64::consts::FRAC_PI_2,
            theta3_rad: 0.0,
            theta4_rad: std::f64::consts::FRAC_PI_2,
            dtheta4_dt_rad_s: 0.0,
            cam_speed_rad_s: -5.0,
            pitch_curvature_per_m: 20.0,
            linkage_inertia_moment_n_m: 0.0,
        };
        let link = HipLinkage {
            crank_length_m: 0.1,
            guide_offset_m: 0.0,
        };
        let l = phase_loads(&state, &link, 10.0).unwrap();
        assert!((l.coupler_force_n - 100.0).abs() < 1e-12);
        assert!(l.normal_force_n.abs() < 1e-12);
        assert!((l.side_force_n + 100.0).abs() < 1e-12);
        assert!(l.pressure_angle_rad.abs() < 1e-15);
        assert!(l.cam_torque_n_m.abs() < 1e-12);
    }

    /// Coupler along the guide (theta3 = theta2 = -90 deg), crank horizontal (theta4 = 0): the coupler force
    /// P = -M / (r4 sin(-90 deg)) = M / r4 goes straight into the cam, N = -P / cos(alpha). With
    /// dr2/dt = 0.1 m/s, omega = -2 rad/s, r2 = 0.05 m: dr2/dphi = 0.1 / 2 = 0.05 m, tan(alpha) = 1, so
    /// alpha = 45 deg, N = -P sqrt(2), S = N sin(alpha) = -P, and T = N (A x n_c) with A = (0, -0.05),
    /// n_c = (cos 45, sin 45) rotated from u = (0, -1): n_c = cos(a) u - sin(a) n = (-0.7071, -0.7071),
    /// A x n_c = 0 * (-0.7071) - (-0.05)(-0.7071) = -0.035355, T = -P sqrt(2) (-0.035355) = 0.05 P.
    #[test]
    fn coupler_along_guide_hand_calculation() {
        let state = DriveState {
            stride_fraction: 0.2,
            time_s: 0.22,
            r2_m: 0.05,
            dr2_dt_m_s: 0.1,
            theta2_rad: -std::f64::consts::FRAC_PI_2,
            theta3_rad: -std::f64::consts::FRAC_PI_2,
            theta4_rad: 0.0,
            dtheta4_dt_rad_s: 1.0,
            cam_speed_rad_s: -2.0,
            pitch_curvature_per_m: 0.0,
            linkage_inertia_moment_n_m: 0.0,
        };
        let link = HipLinkage {
            crank_length_m: 0.08,
            guide_offset_m: 0.0,
        };
        let m = 8.0;
        let l = phase_loads(&state, &link, m).unwrap();
        let p = m / 0.08;
        assert!((l.coupler_force_n - p).abs() < 1e-9);
        assert!((l.pressure_angle_rad - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert!((l.normal_force_n + p * 2f64.sqrt()).abs() < 1e-9);
        assert!((l.side_force_n + p).abs() < 1e-9);
        assert!((l.cam_torque_n_m - 0.05 * p).abs() < 1e-9);
    }

    #[test]
    fn toggle_is_reported() {
        let state = DriveState {
            stride_fraction: 0.0,
            time_s: 0.0,
            r2_m: 0.05,
            dr2_dt_m_s: 0.0,
            theta2_rad: 0.0,
            theta3_rad: 0.3,
            theta4_rad: 0.3,
            dtheta4_dt_rad_s: 0.0,
            cam_speed_rad_s: -1.0,
            pitch_curvature_per_m: 0.0,
            linkage_inertia_moment_n_m: 0.0,
        };
        let link = HipLinkage {
            crank_length_m: 0.1,
            guide_offset_m: 0.0,
        };
        let e = phase_loads(&state, &link, 1.0).unwrap_err();
        assert_eq!(e, SingularPose::Toggle(0.0));
        assert!(e.to_string().contains("toggle"), "{e}");
    }

    /// The singular poses were strings; typed now, with the same text.
    #[test]
    fn a_roller_at_rest_on_the_cam_is_a_typed_singular_pose() {
        let state = DriveState {
            stride_fraction: 0.0,
            time_s: 0.0,
            r2_m: 0.05,
            dr2_dt_m_s: 0.0,
            theta2_rad: 0.0,
            theta3_rad: 0.3,
            theta4_rad: 1.3,
            dtheta4_dt_rad_s: 0.0,
            cam_speed_rad_s: 0.0,
            pitch_curvature_per_m: 0.0,
            linkage_inertia_moment_n_m: 0.0,
        };
        let link = HipLinkage {
            crank_length_m: 0.1,
            guide_offset_m: 0.0,
        };
        let e = phase_loads(&state, &link, 1.0).unwrap_err();
        assert_eq!(e, SingularPose::NoRelativeMotion);
        assert_eq!(
            e.to_string(),
            "the roller does not move relative to the cam (v_rel = 0): no pitch-curve normal"
        );
    }
}
