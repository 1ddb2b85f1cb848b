//! Why a cam cannot be made, in a few words: what went wrong, where in the stride and on which leg
//! ("the linkage does not assemble at 43 % of the stride (left leg)"). The full diagnostic (the
//! sample, Newton's iterations and residual, the remedy) is [`Infeasible`]'s `Display`; a headline
//! reads this, the detail below it that.

use super::Infeasible;
use crate::core::legs::Leg;
use crate::math::kinematics::LoopFailure;

impl Infeasible {
    /// The cause in a few words, with the stride position and the leg.
    pub fn cause(&self) -> String {
        let at =
            |leg: &Leg, t: f64| format!("at {:.0} % of the stride ({} leg)", 100.0 * t, leg.name());
        match self {
            Infeasible::Synthesis {
                leg,
                stride_fraction,
                failure,
            } => {
                let what = match failure.condition {
                    LoopFailure::NoAssembly(_) => "the linkage does not assemble",
                    LoopFailure::Newton(_) => "the synthesis (Newton) does not converge",
                    LoopFailure::OffBranch { .. } => "the linkage leaves its assembly branch",
                };
                format!("{what} {}", at(leg, *stride_fraction))
            }
            Infeasible::Singular {
                leg,
                stride_fraction,
                ..
            } => format!(
                "the linkage reaches a singular position (the coupler normal to the guide) {}",
                at(leg, *stride_fraction)
            ),
            Infeasible::NonPositiveRadius {
                leg,
                stride_fraction,
                ..
            } => format!(
                "the roller would pass the cam centre {}",
                at(leg, *stride_fraction)
            ),
        }
    }
}
