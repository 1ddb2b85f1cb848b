//! The leg and the joint a study command names.

use clap::ValueEnum;
use gaitcam::core::legs::{Joint, Leg};

/// A leg chosen on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LegChoice {
    Right,
    Left,
}

impl From<LegChoice> for Leg {
    fn from(l: LegChoice) -> Self {
        match l {
            LegChoice::Right => Leg::Right,
            LegChoice::Left => Leg::Left,
        }
    }
}

/// A joint chosen on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum JointChoice {
    Hip,
    Knee,
}

impl From<JointChoice> for Joint {
    fn from(j: JointChoice) -> Self {
        match j {
            JointChoice::Hip => Joint::Hip,
            JointChoice::Knee => Joint::Knee,
        }
    }
}
