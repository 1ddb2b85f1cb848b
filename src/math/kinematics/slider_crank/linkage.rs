//! The slider crank's links, its assembly branches and a pose of its loop.

use std::fmt;

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::super::error::{check_finite, check_length, GeometryError};
use super::super::transmission_angle_rad;
use crate::core::scalar::Real;

/// The synthesis branch: the sign s of cos(theta3 - theta2), i.e. where the coupler points along the guide.
///
/// Picture the guide as a straight rail leaving the cam centre O in the direction u, the roller A riding on
/// it and the coupler going from A to the crank pin B. `Outward` (s = +1): B lies further out along the rail
/// than A, the coupler points away from the cam centre. `Inward` (s = -1): B lies back towards (or beyond)
/// the cam centre, the coupler points along -u. Both close the same loop at the same theta4, with the
/// roller at r2 = p - s g, the two positions mirror-symmetric about the foot of B on the rail.
/// The reference design (theta1 = theta2 = -90 deg: rail pointing down from O to the hip) runs `Outward`:
/// the roller sits between the cam centre and the hip. At theta4 = 0:
///
/// ```text
///     O            cam centre; the rail runs straight down from O (u, theta2 = -90 deg)
///     |
///     A            Outward roller, r2 = p - g: the coupler A -> B points down the rail (+u)
///     |  ///     |    ///     H------B     hip pivot H and crank HB; the foot of B on the rail is at r2 = p
///     |    /
///     |  /
///     A'           Inward roller, r2 = p + g: the coupler A' -> B points back up the rail (-u)
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Branch {
    /// cos(theta3 - theta2) >= 0: coupler from A to B points along +u, away from the cam centre.
    Outward,
    /// cos(theta3 - theta2) < 0: coupler from A to B points along -u, towards the cam centre.
    Inward,
}

impl Branch {
    /// s = +1 for `Outward`, -1 for `Inward`.
    pub fn sign(self) -> f64 {
        match self {
            Self::Outward => 1.0,
            Self::Inward => -1.0,
        }
    }

    /// The other branch.
    pub fn other(self) -> Self {
        match self {
            Self::Outward => Self::Inward,
            Self::Inward => Self::Outward,
        }
    }
}

impl fmt::Display for Branch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Outward => "outward",
            Self::Inward => "inward",
        })
    }
}

/// The forward-solve branch: on which side of the directed line from the roller A to the hip pivot H
/// the pin B lies.
///
/// `Left`: (H - A) x (B - A) > 0, B counter-clockwise from the line A -> H (equivalently
/// (B - A) x (H - A) < 0). `Right`: the mirror image of B in that line. For a cam designed on a `Branch`,
/// `SliderCrank::crank_branch` of the synthesis pose tells which of these returns the design's theta4; the
/// reference design is `Left` (A above H on a vertical rail, B to the +x side).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CrankBranch {
    /// B to the left of A -> H.
    Left,
    /// B to the right of A -> H.
    Right,
}

impl CrankBranch {
    /// +1 for `Left`, -1 for `Right`.
    pub fn sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }

    /// The other branch.
    pub fn other(self) -> Self {
        match self {
            Self::Left => Self::Right,
            Self::Right => Self::Left,
        }
    }
}

impl fmt::Display for CrankBranch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Left => "left",
            Self::Right => "right",
        })
    }
}

/// The hip cam's slider crank (see the module doc for the points and the loop). Its lengths are `f64`,
/// or dual numbers (`core::scalar`) where the optimizer differentiates with respect to them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SliderCrank<T = f64> {
    /// |OH|, cam centre to hip pivot, in metres.
    pub r1_m: T,
    /// Coupler length |AB|, in metres.
    pub r3_m: T,
    /// Crank length |HB|, in metres.
    pub r4_m: T,
    /// Direction of H from O, in radians (never a design variable: `f64` in every scalar).
    pub theta1_rad: f64,
    /// Direction u of the guide, in radians (r2 is measured along u; `f64` in every scalar).
    pub theta2_rad: f64,
    /// Signed offset e of the guide from O along n = (-sin theta2, cos theta2), in metres. Default 0.
    #[serde(default)]
    pub guide_offset_m: T,
    /// The synthesis branch the design runs on.
    pub branch: Branch,
}

/// A closed-form synthesis pose: the crank angle and the follower position and coupler angle that close
/// the loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopPose {
    /// Crank angle theta4, in radians (the input).
    pub theta4_rad: f64,
    /// Follower position r2 along the guide, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in (-pi, pi], in radians.
    pub theta3_rad: f64,
}

impl LoopPose {
    /// Transmission angle between coupler and crank (see `transmission_angle_rad`), in [0, pi].
    pub fn transmission_angle_rad(&self) -> f64 {
        transmission_angle_rad(self.theta3_rad, self.theta4_rad)
    }
}

impl SliderCrank {
    /// Checks the link data: r1, r3, r4 finite and > 0; theta1, theta2, e finite.
    pub fn validate(&self) -> Result<(), GeometryError> {
        check_length("r1_m", self.r1_m)?;
        check_length("r3_m", self.r3_m)?;
        check_length("r4_m", self.r4_m)?;
        check_finite("theta1_rad", self.theta1_rad)?;
        check_finite("theta2_rad", self.theta2_rad)?;
        check_finite("guide_offset_m", self.guide_offset_m)
    }

    /// The same linkage in the scalar `T` (every field a constant, for dual numbers).
    pub fn lift<T: Real>(&self) -> SliderCrank<T> {
        SliderCrank {
            r1_m: T::constant(self.r1_m),
            r3_m: T::constant(self.r3_m),
            r4_m: T::constant(self.r4_m),
            theta1_rad: self.theta1_rad,
            theta2_rad: self.theta2_rad,
            guide_offset_m: T::constant(self.guide_offset_m),
            branch: self.branch,
        }
    }

    /// Guide direction u = (cos theta2, sin theta2).
    pub fn guide_direction(&self) -> Vector2<f64> {
        Vector2::new(self.theta2_rad.cos(), self.theta2_rad.sin())
    }

    /// Guide normal n = (-sin theta2, cos theta2).
    pub fn guide_normal(&self) -> Vector2<f64> {
        Vector2::new(-self.theta2_rad.sin(), self.theta2_rad.cos())
    }

    /// Hip pivot H = r1 (cos theta1, sin theta1), in metres.
    pub fn hip_pivot_m(&self) -> Vector2<f64> {
        self.r1_m * Vector2::new(self.theta1_rad.cos(), self.theta1_rad.sin())
    }

    /// Roller centre A = r2 u + e n, in metres.
    pub fn roller_m(&self, r2_m: f64) -> Vector2<f64> {
        r2_m * self.guide_direction() + self.guide_offset_m * self.guide_normal()
    }

    /// Crank pin B = H + r4 (cos theta4, sin theta4), in metres.
    pub fn pin_m(&self, theta4_rad: f64) -> Vector2<f64> {
        self.hip_pivot_m() + self.r4_m * Vector2::new(theta4_rad.cos(), theta4_rad.sin())
    }

    /// The loop residual r2 u + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1} (x, y), in metres.
    pub fn loop_residual_m(&self, r2_m: f64, theta3_rad: f64, theta4_rad: f64) -> Vector2<f64> {
        self.roller_m(r2_m) + self.r3_m * Vector2::new(theta3_rad.cos(), theta3_rad.sin())
            - self.pin_m(theta4_rad)
    }
}

impl<T: Real> SliderCrank<T> {
    /// Distance of the pin B from the guide line, c(theta4), in metres (signed along n).
    ///
    /// Projecting the loop on n: r3 sin(theta3 - theta2) = c(theta4) :=
    /// r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e.
    pub fn pin_offset_m(&self, theta4_rad: T) -> T {
        self.r1_m * (self.theta1_rad - self.theta2_rad).sin()
            + self.r4_m * Real::sin(theta4_rad - self.theta2_rad)
            - self.guide_offset_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn branch_serde_is_kebab_case() {
        assert_eq!(
            serde_json::to_string(&Branch::Outward).unwrap(),
            "\"outward\""
        );
        let b: CrankBranch = serde_json::from_str("\"right\"").unwrap();
        assert_eq!(b, CrankBranch::Right);
        let sc: SliderCrank = serde_json::from_str(
            r#"{"r1_m":0.127,"r3_m":0.09398,"r4_m":0.06604,"theta1_rad":-1.5,"theta2_rad":-1.5,"branch":"inward"}"#,
        )
        .unwrap();
        assert_eq!(sc.guide_offset_m, 0.0);
        assert!(sc.validate().is_ok());
        let bad = SliderCrank { r3_m: -1.0, ..sc };
        assert!(bad.validate().unwrap_err().to_string().starts_with("r3_m"));
    }
}
