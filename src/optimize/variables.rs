//! The optimizer's design variables and how a vector of them changes the cam settings.

use super::evaluate::Candidate;
use crate::core::scalar::Real;
use crate::math::kinematics::SliderCrank;
use crate::stages::cam::CamSettings;
use serde::Serialize;

use crate::design::DesignVariable;

/// Reading and writing a variable in a settings set, SI.
pub trait VariableAccess {
    /// The variable's value.
    fn get(self, s: &CamSettings) -> f64;
    /// Sets the variable.
    fn set(self, s: &mut CamSettings, v: f64);
}

impl VariableAccess for DesignVariable {
    fn get(self, s: &CamSettings) -> f64 {
        let (mut linkage, mut offset) = (s.linkage, s.crank_offset_rad);
        *self.slot(&mut linkage, &mut offset)
    }

    fn set(self, s: &mut CamSettings, v: f64) {
        *self.slot(&mut s.linkage, &mut s.crank_offset_rad) = v;
    }
}

impl DesignVariable {
    /// The field of a linkage and crank offset (in any scalar) that the variable is: the one place
    /// that maps variables to fields.
    fn slot<'a, T>(
        self,
        linkage: &'a mut SliderCrank<T>,
        crank_offset_rad: &'a mut T,
    ) -> &'a mut T {
        match self {
            DesignVariable::R1 => &mut linkage.r1_m,
            DesignVariable::R3 => &mut linkage.r3_m,
            DesignVariable::R4 => &mut linkage.r4_m,
            DesignVariable::GuideOffset => &mut linkage.guide_offset_m,
            DesignVariable::CrankOffset => crank_offset_rad,
        }
    }

    /// Sets the variable in a candidate of the evaluation's scalar (`evaluate::Candidate`).
    pub fn set_in<T: Real>(self, c: &mut Candidate<T>, v: T) {
        *self.slot(&mut c.linkage, &mut c.crank_offset_rad) = v;
    }
}

/// A variable with its bounds, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bounded {
    /// The variable.
    pub variable: DesignVariable,
    /// Lower bound, SI.
    pub lower: f64,
    /// Upper bound, SI.
    pub upper: f64,
}

impl Bounded {
    /// Normalised coordinate xi in [0, 1] -> SI value.
    pub fn value(&self, xi: f64) -> f64 {
        self.lower + (self.upper - self.lower) * xi
    }

    /// SI value -> normalised coordinate.
    pub fn normalised(&self, v: f64) -> f64 {
        (v - self.lower) / (self.upper - self.lower)
    }
}

/// The settings for normalised coordinates `xi` of `vars`.
pub fn apply(base: &CamSettings, vars: &[Bounded], xi: &[f64]) -> CamSettings {
    let mut s = base.clone();
    for (b, &x) in vars.iter().zip(xi) {
        b.variable.set(&mut s, b.value(x));
    }
    s
}
