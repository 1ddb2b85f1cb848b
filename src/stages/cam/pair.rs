//! Are the two legs' cams one profile turned by half a revolution?
//!
//! The opposite leg (O) moves half a stride after the data leg (D), theta4_O(t) = theta4_D(t + 1/2)
//! exactly when the opposite leg is an exact phase shift; then r2_O(phi) = r2_D(phi + pi) and one cam
//! profile serves both hips, turned by 180 degrees. The study's 25-of-51 sample shift is 25/51 of a stride,
//! not 1/2, so its two cams differ slightly. The difference is measured at every sample of the opposite
//! leg against the data leg's cam evaluated, in closed form, half a stride later.

use super::{CamLeg, CamSettings};
use crate::core::legs::Leg;
use crate::stages::trajectory::LegTrajectory;
use serde::Serialize;

/// How far the opposite leg's cam is from the data leg's cam turned by half a revolution.
#[derive(Debug, Clone, Serialize)]
pub struct LegComparison {
    /// The opposite leg, whose cam is compared.
    pub leg: Leg,
    /// The data leg, whose cam is the reference.
    pub reference: Leg,
    /// Largest |r2_O(t) - r2_D(t + 1/2)|, m.
    pub max_difference_m: f64,
    /// Where (stride fraction).
    pub at_stride_fraction: f64,
    /// True when the difference is below the manufacturing resolution (1 um): one profile fits both.
    pub same_profile_turned_half: bool,
}

/// Compares the opposite leg's cam with the data leg's (`given`) turned by half a revolution.
pub fn compare_legs(
    settings: &CamSettings,
    given: &LegTrajectory,
    opposite: &CamLeg,
) -> LegComparison {
    let mut out = LegComparison {
        leg: opposite.leg,
        reference: given.leg,
        max_difference_m: 0.0,
        at_stride_fraction: 0.0,
        same_profile_turned_half: true,
    };
    for p in &opposite.points {
        let theta4_r = settings.theta4_jet(given, (p.stride_fraction + 0.5).rem_euclid(1.0))[0];
        let d = match settings.linkage.closed_form(theta4_r) {
            Ok(pose) => (pose.r2_m - p.r2_m).abs(),
            Err(_) => f64::INFINITY,
        };
        if d > out.max_difference_m {
            out.max_difference_m = d;
            out.at_stride_fraction = p.stride_fraction;
        }
    }
    out.same_profile_turned_half = out.max_difference_m <= crate::core::tolerance::PROFILE_MATCH_M;
    out
}
