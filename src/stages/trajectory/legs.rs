//! One leg's trajectory of a joint (the fitted series, its sign, its samples, its heel strike) and both
//! legs' together.

use crate::core::legs::Leg;
use crate::math::gait::Fit;
use serde::Serialize;

/// One leg's hip trajectory: the fitted series (degrees, as fitted) and how it maps to theta4.
#[derive(Debug, Clone, Serialize)]
pub struct LegTrajectory {
    /// The leg.
    pub leg: Leg,
    /// The fit: series in degrees of the (possibly negated, possibly shifted) data.
    pub fit: Fit,
    /// How the series was made, in words (for reports).
    pub provenance: String,
    /// +1, or -1 when the fitted data were negated: theta4 = sign * series * pi/180.
    pub sign: f64,
    /// The data samples the fit was measured against (degrees, after negation and shift), one period.
    pub samples_deg: Vec<f64>,
    /// Stride fraction of this leg's own heel strike: 0 for the data leg, -shift mod 1 for the other.
    pub heel_strike_fraction: f64,
}

impl LegTrajectory {
    /// Hip flexion angle theta4 and its first three derivatives with respect to the stride fraction,
    /// in rad, rad, rad, rad (per unit stride fraction to the power 0..3).
    pub fn theta4(&self, t: f64) -> [f64; 4] {
        let k = self.sign.to_radians();
        self.fit.series.derivatives(t).map(|d| k * d)
    }

    /// Hip flexion angle in degrees at stride fraction t.
    pub fn hip_deg(&self, t: f64) -> f64 {
        self.sign * self.fit.series.value(t)
    }
}

/// Both legs' hip trajectories.
#[derive(Debug, Clone, Serialize)]
pub struct HipTrajectories {
    /// The leg of the data as given (`[gait] data-leg`).
    pub data_leg: Leg,
    /// The data leg's trajectory (the data as given).
    pub given: LegTrajectory,
    /// The other leg's trajectory (the opposite-leg rule).
    pub opposite: LegTrajectory,
}

impl HipTrajectories {
    /// The trajectory of one leg.
    pub fn leg(&self, leg: Leg) -> &LegTrajectory {
        if leg == self.data_leg {
            &self.given
        } else {
            &self.opposite
        }
    }

    /// The legs in the data's order: the data leg, then the other.
    pub fn data_order(&self) -> [Leg; 2] {
        [self.data_leg, self.data_leg.other()]
    }
}

/// Both legs' trajectories of one joint: the hip's, or the knee's for a knee cam (the same type; its
/// `theta4` is then the knee flexion angle).
pub type JointTrajectories = HipTrajectories;
