//! The legs and the joints a cam drives: the keys of every per-leg and per-joint result.

use serde::Serialize;

/// Which leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Leg {
    /// The right leg.
    Right,
    /// The left leg.
    Left,
}

impl Leg {
    /// Both legs, right first (the order of outputs, not of the data).
    pub const BOTH: [Leg; 2] = [Leg::Right, Leg::Left];

    /// The leg whose hip the study's data are (`[gait] data-leg`'s default): the study calls the unshifted
    /// series its left hip and makes the right one by the circular shift.
    pub const STUDY_DATA_LEG: Leg = Leg::Left;

    /// "right" or "left".
    pub fn name(self) -> &'static str {
        match self {
            Leg::Right => "right",
            Leg::Left => "left",
        }
    }

    /// The other leg.
    pub fn other(self) -> Leg {
        match self {
            Leg::Right => Leg::Left,
            Leg::Left => Leg::Right,
        }
    }
}

/// The joint a cam-modulated slider crank drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Joint {
    /// The hip: theta4 = hip flexion + crank offset (`[hip-cam]`).
    Hip,
    /// The knee: theta4 = knee flexion + crank offset (`[knee-cam]`).
    Knee,
}

impl Joint {
    /// "hip" or "knee".
    pub fn name(self) -> &'static str {
        match self {
            Joint::Hip => "hip",
            Joint::Knee => "knee",
        }
    }

    /// Prefix of the cam stage's output files (`cam.json`, `cam_points_<leg>.csv`, `cam_profile_<leg>.svg`):
    /// none for the hip, whose files keep their names, `knee_` for the knee.
    pub fn file_prefix(self) -> &'static str {
        match self {
            Joint::Hip => "",
            Joint::Knee => "knee_",
        }
    }
}
