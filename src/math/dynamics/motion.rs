//! Prescribed motion of the limbs relative to the hip joint: every joint angle follows its Fourier series,
//! so every point of a leg is a known function of time, with analytic velocity and acceleration.
//!
//! Sagittal plane, x forward, y up, angles counter-clockwise. The torso stands upright; a limb segment
//! at absolute angle 0 points straight down. Absolute angles of one leg:
//!
//! ```text
//! thigh = hip,   shank = hip - knee,   foot = hip - knee + ankle
//! ```
//! (hip flexion, knee flexion and ankle dorsiflexion positive). A vector fixed in a segment at angle phi,
//! w = R(phi) w0, moves as w' = phi' J w and w'' = phi'' J w - phi'^2 w, with J the quarter turn.

use super::body::Body;
use super::settings::Sole;
use crate::core::scalar::V2;
use crate::math::gait::FourierSeries;
use serde::Serialize;

/// Position, velocity and acceleration of a point (relative to the hip), m, m/s, m/s^2.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematic {
    /// Position.
    pub p: V2,
    /// Velocity.
    pub v: V2,
    /// Acceleration.
    pub a: V2,
}

impl std::ops::Add for Kinematic {
    type Output = Kinematic;
    fn add(self, o: Kinematic) -> Kinematic {
        Kinematic {
            p: self.p + o.p,
            v: self.v + o.v,
            a: self.a + o.a,
        }
    }
}

/// An angle and its first two time derivatives, rad, rad/s, rad/s^2.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Angle {
    /// Value, rad.
    pub value_rad: f64,
    /// Rate, rad/s.
    pub rate_rad_per_s: f64,
    /// Acceleration, rad/s^2.
    pub acceleration_rad_per_s2: f64,
}

impl Angle {
    fn combine(terms: &[(f64, Angle)]) -> Angle {
        let mut a = Angle::default();
        for (c, x) in terms {
            a.value_rad += c * x.value_rad;
            a.rate_rad_per_s += c * x.rate_rad_per_s;
            a.acceleration_rad_per_s2 += c * x.acceleration_rad_per_s2;
        }
        a
    }
}

/// The vector `w0` fixed in a segment at absolute angle `phi`, with its derivatives.
pub fn rotating(phi: Angle, w0: V2) -> Kinematic {
    rotating_sc(phi.value_rad.sin_cos(), phi, w0)
}

/// [`rotating`] with (sin phi, cos phi) given (shared by every point of one segment).
pub fn rotating_sc((s, c): (f64, f64), phi: Angle, w0: V2) -> Kinematic {
    let w = V2::new(c * w0.x - s * w0.y, s * w0.x + c * w0.y);
    let jw = V2::new(-w.y, w.x);
    let (r, acc) = (phi.rate_rad_per_s, phi.acceleration_rad_per_s2);
    Kinematic {
        p: w,
        v: r * jw,
        a: acc * jw - r * r * w,
    }
}

/// One leg's joint angle series, in radians of flexion (hip, knee) and dorsiflexion (ankle), as functions of
/// the stride fraction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegSeries {
    /// Hip flexion, rad.
    pub hip: FourierSeries,
    /// Knee flexion, rad.
    pub knee: FourierSeries,
    /// Ankle dorsiflexion, rad.
    pub ankle: FourierSeries,
}

/// Joint angles of one leg at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct JointAngles {
    /// Hip flexion.
    pub hip: Angle,
    /// Knee flexion.
    pub knee: Angle,
    /// Ankle dorsiflexion.
    pub ankle: Angle,
}

impl LegSeries {
    /// The joint angles at time `t_s` for a stride of `stride_s` seconds.
    pub fn angles(&self, t_s: f64, stride_s: f64) -> JointAngles {
        let f = (t_s / stride_s).rem_euclid(1.0);
        let one = |s: &FourierSeries| {
            let d = s.derivatives(f);
            Angle {
                value_rad: d[0],
                rate_rad_per_s: d[1] / stride_s,
                acceleration_rad_per_s2: d[2] / (stride_s * stride_s),
            }
        };
        JointAngles {
            hip: one(&self.hip),
            knee: one(&self.knee),
            ankle: one(&self.ankle),
        }
    }
}

/// Absolute segment angles of one leg.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentAngles {
    /// Thigh.
    pub thigh: Angle,
    /// Shank.
    pub shank: Angle,
    /// Foot.
    pub foot: Angle,
}

impl JointAngles {
    /// thigh = hip, shank = hip - knee, foot = hip - knee + ankle.
    pub fn segments(&self) -> SegmentAngles {
        SegmentAngles {
            thigh: self.hip,
            shank: Angle::combine(&[(1.0, self.hip), (-1.0, self.knee)]),
            foot: Angle::combine(&[(1.0, self.hip), (-1.0, self.knee), (1.0, self.ankle)]),
        }
    }
}

/// Every point of one leg the model needs, relative to the hip joint.
#[derive(Debug, Clone, PartialEq)]
pub struct LegPose {
    /// Joint angles.
    pub joints: JointAngles,
    /// Absolute segment angles.
    pub segments: SegmentAngles,
    /// Knee joint.
    pub knee: Kinematic,
    /// Ankle joint.
    pub ankle: Kinematic,
    /// Centres of mass of thigh, shank and foot.
    pub com: [Kinematic; 3],
    /// Contact points, heel first.
    pub contacts: Vec<Kinematic>,
}

/// A contact point's position in the foot frame (x along the foot axis, y up), m.
pub fn sole_point(body: &Body, along_sole_m: f64, inclination_rad: f64) -> V2 {
    V2::new(
        along_sole_m * inclination_rad.cos(),
        -body.ankle_height_m + along_sole_m * inclination_rad.sin(),
    )
}

/// Every contact point of `sole` in the foot frame (see [`sole_point`]).
pub fn sole_points(body: &Body, sole: &Sole, inclination_rad: f64) -> Vec<V2> {
    sole.points
        .iter()
        .map(|c| sole_point(body, c.along_sole_m, inclination_rad))
        .collect()
}

/// The sole's offset along the foot frame's y axis (up, towards the knee with the ankle fixed) and its
/// time derivatives, m, m/s, m/s^2: zero for the bare foot; minus the footplate stack plus the release
/// retraction for a PGO.
pub type SoleShift = [f64; 3];

/// `rotating_sc` of a vector w(t) = w0 + (0, shift) that also moves in the segment's frame:
/// v = phi' J R w + R w', a = phi'' J R w - phi'^2 R w + 2 phi' J R w' + R w''.
fn rotating_shifted(sc: (f64, f64), phi: Angle, w0: V2, shift: &SoleShift) -> Kinematic {
    let k = rotating_sc(sc, phi, V2::new(w0.x, w0.y + shift[0]));
    if shift[1] == 0.0 && shift[2] == 0.0 {
        return k;
    }
    let (s, c) = sc;
    let r = |w: V2| V2::new(c * w.x - s * w.y, s * w.x + c * w.y);
    let (rd, rdd) = (r(V2::new(0.0, shift[1])), r(V2::new(0.0, shift[2])));
    let j = |w: V2| V2::new(-w.y, w.x);
    Kinematic {
        p: k.p,
        v: k.v + rd,
        a: k.a + 2.0 * phi.rate_rad_per_s * j(rd) + rdd,
    }
}

/// The pose of one leg, its contact points given in the foot frame ([`sole_points`]) and shifted by `shift`.
pub fn leg_pose(body: &Body, sole_frame: &[V2], joints: JointAngles, shift: &SoleShift) -> LegPose {
    let seg = joints.segments();
    let down = |l: f64| V2::new(0.0, -l);
    let (st, ss, sf) = (
        seg.thigh.value_rad.sin_cos(),
        seg.shank.value_rad.sin_cos(),
        seg.foot.value_rad.sin_cos(),
    );
    let thigh = |w0| rotating_sc(st, seg.thigh, w0);
    let shank = |w0| rotating_sc(ss, seg.shank, w0);
    let foot = |w0| rotating_sc(sf, seg.foot, w0);
    let knee = thigh(down(body.thigh.length_m));
    let ankle = knee + shank(down(body.shank.length_m));
    let com = [
        thigh(down(body.thigh.com_from_proximal_m)),
        knee + shank(down(body.shank.com_from_proximal_m)),
        ankle
            + foot(V2::new(
                body.foot.com_ahead_of_ankle_m,
                -body.foot.com_below_ankle_m,
            )),
    ];
    let contacts = sole_frame
        .iter()
        .map(|&w| ankle + rotating_shifted(sf, seg.foot, w, shift))
        .collect();
    LegPose {
        joints,
        segments: seg,
        knee,
        ankle,
        com,
        contacts,
    }
}

/// What the fixed-step integrator needs of one leg at one instant, without building a [`LegPose`]: each
/// contact point's height and velocity relative to the hip are pushed onto `heights_m` and `velocities`,
/// and the mass-weighted sum of the three segments' CoM accelerations, sum m_i a_i (kg*m/s^2), is returned.
pub fn leg_contacts_and_mass_acceleration(
    body: &Body,
    sole_frame: &[V2],
    joints: &JointAngles,
    shift: &SoleShift,
    heights_m: &mut Vec<f64>,
    velocities: &mut Vec<V2>,
) -> V2 {
    let seg = joints.segments();
    let down = |l: f64| V2::new(0.0, -l);
    let (st, ss, sf) = (
        seg.thigh.value_rad.sin_cos(),
        seg.shank.value_rad.sin_cos(),
        seg.foot.value_rad.sin_cos(),
    );
    let knee = rotating_sc(st, seg.thigh, down(body.thigh.length_m));
    let ankle = knee + rotating_sc(ss, seg.shank, down(body.shank.length_m));
    let a_thigh = rotating_sc(st, seg.thigh, down(body.thigh.com_from_proximal_m)).a;
    let a_shank = knee.a + rotating_sc(ss, seg.shank, down(body.shank.com_from_proximal_m)).a;
    let foot_com = V2::new(body.foot.com_ahead_of_ankle_m, -body.foot.com_below_ankle_m);
    let a_foot = ankle.a + rotating_sc(sf, seg.foot, foot_com).a;
    for &w in sole_frame {
        let c = rotating_shifted(sf, seg.foot, w, shift);
        heights_m.push(ankle.p.y + c.p.y);
        velocities.push(ankle.v + c.v);
    }
    body.thigh.mass_kg * a_thigh + body.shank.mass_kg * a_shank + body.foot.mass_kg * a_foot
}

/// Stride fractions over which the stance foot is flat in normal walking (Winter 1991: foot flat from
/// about 8 to 40 % of the stride; the window keeps clear of both transitions).
pub const FOOT_FLAT_WINDOW: (f64, f64) = (0.15, 0.40);

/// The sole inclination (toe up, rad) that makes the sole line level on average over the foot-flat window
/// of `leg`: minus the mean absolute foot angle there (26 samples).
pub fn flat_foot_inclination(leg: &LegSeries, stride_s: f64) -> f64 {
    let n = 26;
    let (a, b) = FOOT_FLAT_WINDOW;
    let sum: f64 = (0..n)
        .map(|i| {
            let f = a + (b - a) * i as f64 / (n - 1) as f64;
            leg.angles(f * stride_s, stride_s).segments().foot.value_rad
        })
        .sum();
    -sum / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::gait::Harmonic;

    fn series(mean: f64, a: f64, b: f64, k: u32) -> FourierSeries {
        FourierSeries {
            mean,
            terms: vec![Harmonic { k, cos: a, sin: b }],
        }
    }

    /// The integrator's lean evaluation gives what the full pose gives.
    #[test]
    fn lean_contacts_match_the_full_pose() {
        let body = crate::math::dynamics::body::hanavan_body(73.5, 1.755).unwrap();
        let sole = crate::math::dynamics::settings::DynamicsSettings::default().sole;
        let frame = sole_points(&body, &sole, 0.08);
        let leg = LegSeries {
            hip: series(0.05, 0.3, 0.1, 1),
            knee: series(0.4, -0.3, 0.2, 2),
            ankle: series(0.0, 0.1, -0.05, 3),
        };
        let j = leg.angles(0.37, 1.1);
        let shift = [-0.08, 0.2, -3.0];
        let pose = leg_pose(&body, &frame, j, &shift);
        let (mut h, mut v) = (Vec::new(), Vec::new());
        let ma = leg_contacts_and_mass_acceleration(&body, &frame, &j, &shift, &mut h, &mut v);
        for (i, c) in pose.contacts.iter().enumerate() {
            assert!((h[i] - c.p.y).abs() < 1e-15 && (v[i] - c.v).norm() < 1e-15);
        }
        let masses = [body.thigh.mass_kg, body.shank.mass_kg, body.foot.mass_kg];
        let want: V2 = pose.com.iter().zip(masses).map(|(c, m)| m * c.a).sum();
        assert!((ma - want).norm() < 1e-12);
    }

    /// Velocities and accelerations of every leg point against central differences of the positions.
    #[test]
    fn leg_points_derivatives_match_finite_differences() {
        let body = crate::math::dynamics::body::hanavan_body(73.5, 1.755).unwrap();
        let sole = crate::math::dynamics::settings::DynamicsSettings::default().sole;
        let leg = LegSeries {
            hip: series(0.05, 0.3, 0.1, 1),
            knee: series(0.4, -0.3, 0.2, 2),
            ankle: series(0.0, 0.1, -0.05, 3),
        };
        let frame = sole_points(&body, &sole, 0.08);
        // A sole moving in the foot frame as a release would: s(t) = -0.1 + 0.03 sin(5 t).
        let shift = |t: f64| {
            [
                -0.1 + 0.03 * (5.0 * t).sin(),
                0.15 * (5.0 * t).cos(),
                -0.75 * (5.0 * t).sin(),
            ]
        };
        let pose = |t: f64| leg_pose(&body, &frame, leg.angles(t, 1.1), &shift(t));
        let h = 1e-5;
        for i in 0..11 {
            let t = 0.1 * i as f64;
            let (m, c, p) = (pose(t - h), pose(t), pose(t + h));
            let pts = |x: &LegPose| {
                let mut v = vec![x.knee, x.ankle];
                v.extend(x.com);
                v.extend(x.contacts.iter().copied());
                v
            };
            for ((a, b), d) in pts(&m).iter().zip(pts(&c)).zip(pts(&p)) {
                let v_fd = (d.p - a.p) / (2.0 * h);
                let a_fd = (d.p - 2.0 * b.p + a.p) / (h * h);
                assert!((v_fd - b.v).norm() < 1e-7, "velocity at t = {t}");
                assert!(
                    (a_fd - b.a).norm() < 2e-4,
                    "acceleration at t = {t}: {a_fd} vs {}",
                    b.a
                );
            }
        }
    }
}
