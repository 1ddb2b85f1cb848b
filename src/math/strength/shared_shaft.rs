//! Cams on one shaft: the knee cam turns on the hip cam's shaft (one revolution a stride), so the shaft's
//! torsion and the drive behind it (motor, reducer, gearmotor) carry the sum of both cams' drive torques
//! at every phase, while each cam's follower, contact and bending stay its own (docs/strength.md, "Cams on
//! one shaft").
//!
//! T_shaft(t) = T_cam(t) + T_other(t), both counter-clockwise on the shaft at the same stride fraction t
//! (the cams' common clock; a knee cam's drive phase only turns its profile in its frame). T_other is the
//! other cams' torque at their own phases, read at this cam's by periodic linear interpolation (exact where
//! the phases coincide, as for equal sampling). When either torque comes from an envelope load (signs
//! unknown), the magnitudes add, |T_cam| + |T_other|, and the power |P_cam| + |T_other omega|: an upper bound.

use serde::Serialize;

use super::hip_drive::{peak_by, Peak};
use super::load_path::PhaseLoads;
use crate::core::loads::{JointMoment, MomentSample};

/// The other cams on a cam's shaft, and whether this cam's checks include the shaft's drive.
#[derive(Debug, Clone, PartialEq)]
pub struct SharedShaft {
    /// The other cams' drive torque on the shaft; `None`: the cam is alone on its shaft.
    pub other_cams: Option<OtherCams>,
    /// True when this cam's checks include the shaft's drive (the hip cam, whose design names the motor
    /// and reducer); false for a cam that rides on another cam's shaft (the knee cam), whose drive is
    /// checked with that cam's.
    pub checks_drive: bool,
}

impl Default for SharedShaft {
    /// Alone on its shaft, with its drive: the hip cam of a hip-only design.
    fn default() -> Self {
        SharedShaft {
            other_cams: None,
            checks_drive: true,
        }
    }
}

/// The other cams' drive torque on the shaft over the stride.
#[derive(Debug, Clone, PartialEq)]
pub struct OtherCams {
    /// Which cams, in words ("the right knee cam").
    pub names: String,
    /// Their torque at their phases (periodic, linear between).
    torque: JointMoment,
    /// True when it comes from an envelope load (magnitudes only).
    pub envelope: bool,
}

impl OtherCams {
    /// The other cams' torque from their phases' loads (`cam_torque_n_m`, N*m, at `stride_fraction`).
    pub fn from_phases(names: impl Into<String>, phases: &[PhaseLoads], envelope: bool) -> Self {
        OtherCams {
            names: names.into(),
            torque: JointMoment::Curve {
                samples: phases
                    .iter()
                    .map(|p| MomentSample {
                        stride_fraction: p.stride_fraction,
                        moment_n_m: p.cam_torque_n_m,
                    })
                    .collect(),
            },
            envelope,
        }
    }

    /// Their torque on the shaft at stride fraction `t`, N*m.
    pub fn torque_at_n_m(&self, t: f64) -> f64 {
        self.torque.moment_at_n_m(t)
    }
}

/// The shaft's loads at this cam's phases: its torque and power the sum of this cam's and the other cams'
/// (module doc); every other field this cam's own. Without other cams, the phases unchanged.
pub fn shaft_phases(own: &[PhaseLoads], shared: &SharedShaft, envelope: bool) -> Vec<PhaseLoads> {
    let Some(other) = &shared.other_cams else {
        return own.to_vec();
    };
    own.iter()
        .map(|p| {
            let t = other.torque_at_n_m(p.stride_fraction);
            let (torque, power) = if envelope || other.envelope {
                (
                    p.cam_torque_n_m.abs() + t.abs(),
                    p.cam_power_w.abs() + (t * p.cam_speed_rad_s).abs(),
                )
            } else {
                (
                    p.cam_torque_n_m + t,
                    (p.cam_torque_n_m + t) * p.cam_speed_rad_s,
                )
            };
            PhaseLoads {
                cam_torque_n_m: torque,
                cam_power_w: power,
                ..*p
            }
        })
        .collect()
}

/// The shaft's torque beside this cam's, when other cams share it (reported with the cam's drive).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SharedShaftReport {
    /// The other cams on the shaft, in words.
    pub other_cams: String,
    /// Largest |torque of the other cams| at this cam's phases, in N*m.
    pub other_cams_torque_peak_n_m: Peak,
    /// Largest |shaft torque| (this cam's plus the other cams'), in N*m: what the drive and the shaft's
    /// torsion carry.
    pub shaft_torque_peak_n_m: Peak,
    /// Largest |shaft power|, in W.
    pub shaft_power_peak_w: Peak,
    /// True when this cam's checks include the shaft's drive; false: the drive is checked with the other
    /// cam's (the knee cam on the hip cam's shaft).
    pub drive_checked_here: bool,
}

/// The report of a shared shaft, `None` for a cam alone on its shaft.
pub fn shared_shaft_report(
    own: &[PhaseLoads],
    shaft: &[PhaseLoads],
    shared: &SharedShaft,
) -> Option<SharedShaftReport> {
    let other = shared.other_cams.as_ref()?;
    let others: Vec<PhaseLoads> = own
        .iter()
        .map(|p| PhaseLoads {
            cam_torque_n_m: other.torque_at_n_m(p.stride_fraction),
            ..*p
        })
        .collect();
    Some(SharedShaftReport {
        other_cams: other.names.clone(),
        other_cams_torque_peak_n_m: peak_by(&others, |p| p.cam_torque_n_m),
        shaft_torque_peak_n_m: peak_by(shaft, |p| p.cam_torque_n_m),
        shaft_power_peak_w: peak_by(shaft, |p| p.cam_power_w),
        drive_checked_here: shared.checks_drive,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn phase(t: f64, torque: f64) -> PhaseLoads {
        PhaseLoads {
            stride_fraction: t,
            cam_torque_n_m: torque,
            cam_speed_rad_s: -2.0,
            cam_power_w: -2.0 * torque,
            ..PhaseLoads::default()
        }
    }

    /// Signed torques add at coinciding phases and interpolate between them; envelopes add magnitudes;
    /// a cam alone keeps its phases.
    #[test]
    fn the_shaft_carries_the_sum_of_the_cams_torques() {
        let own = [phase(0.0, 3.0), phase(0.5, -1.0)];
        let knee = [
            phase(0.0, -5.0),
            phase(0.25, 1.0),
            phase(0.5, 2.0),
            phase(0.75, 0.0),
        ];
        let shared = SharedShaft {
            other_cams: Some(OtherCams::from_phases("the knee cam", &knee, false)),
            checks_drive: true,
        };
        let s = shaft_phases(&own, &shared, false);
        assert_eq!(s[0].cam_torque_n_m, -2.0);
        assert_eq!(s[1].cam_torque_n_m, 1.0);
        assert_eq!(s[1].cam_power_w, -2.0);
        // Between phases: 0.125 lies halfway from -5 to 1.
        let other = shared.other_cams.as_ref().unwrap();
        assert!((other.torque_at_n_m(0.125) + 2.0).abs() < 1e-12);
        // Across the end of the stride: 0.875 lies halfway from 0 (0.75) to -5 (1.0).
        assert!((other.torque_at_n_m(0.875) + 2.5).abs() < 1e-12);
        let e = shaft_phases(&own, &shared, true);
        assert_eq!(e[0].cam_torque_n_m, 8.0);
        assert_eq!(e[0].cam_power_w, 16.0);
        let r = shared_shaft_report(&own, &s, &shared).unwrap();
        assert_eq!(r.other_cams_torque_peak_n_m.value, 5.0);
        assert_eq!(r.shaft_torque_peak_n_m.value, 2.0);
        let alone = SharedShaft::default();
        assert_eq!(shaft_phases(&own, &alone, false), own.to_vec());
        assert!(shared_shaft_report(&own, &own, &alone).is_none());
    }
}
