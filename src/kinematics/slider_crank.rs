//! The hip cam's vector loop: a slider crank whose slider position r2 is set by the cam groove.
//!
//! Points (ground frame, origin at the cam centre O): the roller centre A slides on a straight guide of
//! direction theta2, u = (cos theta2, sin theta2), offset by the signed distance e (`guide_offset_m`) along
//! the guide normal n = (-sin theta2, cos theta2), so A = r2 u + e n (e = 0: the guide passes through O);
//! the hip pivot H = r1 e^{i theta1}; the coupler AB (length r3, direction theta3) joins the roller to the
//! pin B of the crank HB (length r4, direction theta4, fixed to the leg). The loop
//!
//! ```text
//!     r2 e^{i theta2} + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1} = 0
//! ```
//!
//! is solved two ways. *Synthesis* (designing the cam): theta4(t) is the prescribed hip angle, the unknowns
//! are r2 and theta3; closed form with two branches (`Branch`), analytic derivatives up to third order, and
//! Newton as in the design study (brief section 3). *Forward* (a given cam, e.g. with a changed link,
//! brief section 6): r2 is known, the unknowns are theta3 and theta4; closed form (circle-circle, two
//! branches `CrankBranch`) and Newton.

use std::f64::consts::PI;
use std::fmt;

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

use super::error::{
    check_finite, check_length, AssemblyFailure, ForwardFailure, GeometryError, LoopFailure,
    SynthesisFailure,
};
use super::newton::{solve_2x2, solve_2x2_joint, NewtonSettings};
use super::{chord_m, close_dyad, cross, transmission_angle_rad, wrap_angle_rad};
use crate::tolerance;

/// A scalar and its first three derivatives with respect to one parameter: [f, f', f'', f'''].
pub type Jet = [f64; 4];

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

/// The hip cam's slider crank (see the module doc for the points and the loop).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SliderCrank {
    /// |OH|, cam centre to hip pivot, in metres.
    pub r1_m: f64,
    /// Coupler length |AB|, in metres.
    pub r3_m: f64,
    /// Crank length |HB|, in metres.
    pub r4_m: f64,
    /// Direction of H from O, in radians.
    pub theta1_rad: f64,
    /// Direction u of the guide, in radians (r2 is measured along u).
    pub theta2_rad: f64,
    /// Signed offset e of the guide from O along n = (-sin theta2, cos theta2), in metres. Default 0.
    #[serde(default)]
    pub guide_offset_m: f64,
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

/// Starting point of a synthesis Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SynthesisGuess {
    /// Follower position r2, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
}

/// The design study's first guess (brief section 3): r2 = 1 in (0.0254 m exactly), theta3 = 150 deg.
pub const STUDY_FIRST_GUESS: SynthesisGuess = SynthesisGuess {
    r2_m: 0.0254,
    theta3_rad: 150.0 * PI / 180.0,
};

/// A synthesis pose found by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopSolution {
    /// Follower position r2, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta3_rad: f64,
    /// Newton steps taken.
    pub iterations: u32,
    /// Largest loop residual component at the solution, in metres.
    pub residual_m: f64,
}

/// r2 and theta3 with their first three derivatives with respect to one parameter (theta4 itself, or the
/// stride fraction or time when built by `SliderCrank::loop_jet`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopJet {
    /// [r2, r2', r2'', r2'''], in metres per unit of the parameter to the power k.
    pub r2_m: Jet,
    /// [theta3, theta3', theta3'', theta3'''], in radians per unit of the parameter to the power k.
    pub theta3_rad: Jet,
}

/// The closed form of the design's branch at one crank angle with its intermediate quantities
/// (`SliderCrank::branch_pose`), for callers that go on to Newton's branch check and the derivatives: one
/// `sin_cos` of d = theta4 - theta2 and one square root serve all three.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BranchPose {
    /// Crank angle theta4, in radians.
    pub theta4_rad: f64,
    /// sin(theta4 - theta2).
    pub sin_d: f64,
    /// cos(theta4 - theta2).
    pub cos_d: f64,
    /// c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e = r3 sin(theta3 - theta2), in metres.
    pub c_m: f64,
    /// g = sqrt(r3^2 - c^2) = s r3 cos(theta3 - theta2) >= 0, in metres.
    pub g_m: f64,
    /// r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - s g, in metres.
    pub r2_m: f64,
}

/// A forward pose (r2 given): coupler and crank angles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardPose {
    /// Coupler angle theta3, in (-pi, pi], in radians.
    pub theta3_rad: f64,
    /// Crank angle theta4, in (-pi, pi], in radians.
    pub theta4_rad: f64,
}

/// Starting point of a forward Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForwardGuess {
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Crank angle theta4, in radians.
    pub theta4_rad: f64,
}

/// A forward pose found by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardSolution {
    /// Coupler angle theta3, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta3_rad: f64,
    /// Crank angle theta4, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta4_rad: f64,
    /// Newton steps taken.
    pub iterations: u32,
    /// Largest loop residual component at the solution, in metres.
    pub residual_m: f64,
}

/// Faa di Bruno's formula to third order: the derivatives of y(t) = f(x(t)).
///
/// `f` = [f, df/dx, d2f/dx2, d3f/dx3] at x(t), `x` = [x, x', x'', x'''] (derivatives in t):
/// y' = f' x', y'' = f'' x'^2 + f' x'', y''' = f''' x'^3 + 3 f'' x' x'' + f' x'''.
pub fn compose_jet(f: Jet, x: Jet) -> Jet {
    [
        f[0],
        f[1] * x[1],
        f[2] * x[1] * x[1] + f[1] * x[2],
        f[3] * x[1] * x[1] * x[1] + 3.0 * f[2] * x[1] * x[2] + f[1] * x[3],
    ]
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

    /// Distance of the pin B from the guide line, c(theta4), in metres (signed along n).
    ///
    /// Projecting the loop on n: r3 sin(theta3 - theta2) = c(theta4) :=
    /// r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e.
    pub fn pin_offset_m(&self, theta4_rad: f64) -> f64 {
        self.r1_m * (self.theta1_rad - self.theta2_rad).sin()
            + self.r4_m * (theta4_rad - self.theta2_rad).sin()
            - self.guide_offset_m
    }

    /// Closed-form synthesis on the design's branch (see `closed_form_on`).
    pub fn closed_form(&self, theta4_rad: f64) -> Result<LoopPose, AssemblyFailure> {
        self.closed_form_on(theta4_rad, self.branch)
    }

    /// Closed-form synthesis: r2 and theta3 for the crank angle theta4 on `branch`.
    ///
    /// On n: r3 sin(theta3 - theta2) = c(theta4) (`pin_offset_m`), so assembly needs |c| <= r3; then
    /// cos(theta3 - theta2) = s sqrt(1 - (c/r3)^2) with s = +1 `Outward`, -1 `Inward`, and on u:
    /// r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - r3 cos(theta3 - theta2).
    /// With theta1 = theta2 = -90 deg and e = 0 (the reference layout) c = r4 cos theta4, so the loop fails
    /// to assemble exactly when |r4 cos theta4| > r3.
    pub fn closed_form_on(
        &self,
        theta4_rad: f64,
        branch: Branch,
    ) -> Result<LoopPose, AssemblyFailure> {
        let c = self.pin_offset_m(theta4_rad);
        if c.is_nan() || c.abs() > self.r3_m {
            return Err(AssemblyFailure::PinBeyondCoupler {
                c_abs_m: c.abs(),
                r3_m: self.r3_m,
            });
        }
        let sg = branch.sign() * (self.r3_m * self.r3_m - c * c).sqrt();
        let r2 = self.r1_m * (self.theta1_rad - self.theta2_rad).cos()
            + self.r4_m * (theta4_rad - self.theta2_rad).cos()
            - sg;
        Ok(LoopPose {
            theta4_rad,
            r2_m: r2,
            theta3_rad: wrap_angle_rad(self.theta2_rad + c.atan2(sg)),
        })
    }

    /// r2 and theta3 with their first three derivatives with respect to theta4, on the design's branch.
    ///
    /// With d = theta4 - theta2, c = r1 sin(theta1 - theta2) + r4 sin d - e (c' = r4 cos d,
    /// c'' = -r4 sin d, c''' = -r4 cos d), p = r1 cos(theta1 - theta2) + r4 cos d, g = sqrt(r3^2 - c^2):
    /// r2 = p - s g, where differentiating g^2 = r3^2 - c^2 gives
    /// g g' = -c c', g g'' + g'^2 = -(c'^2 + c c''), g g''' + 3 g' g'' = -(3 c' c'' + c c''').
    /// For psi = theta3 - theta2 (r3 sin psi = c, r3 cos psi = s g):
    /// psi' = c' / (s g), psi'' = (c'' + c psi'^2) / (s g),
    /// psi''' = (c''' + 3 c psi' psi'' + s g psi'^3) / (s g).
    /// At |c| = r3 (g = 0, coupler perpendicular to the guide) the derivatives are unbounded:
    /// `AssemblyFailure::CouplerNormalToGuide`.
    pub fn derivatives_wrt_theta4(&self, theta4_rad: f64) -> Result<LoopJet, AssemblyFailure> {
        let pose = self.branch_pose(theta4_rad, (theta4_rad - self.theta2_rad).sin_cos())?;
        let (r2, [c1, c2, c3]) = self.r2_wrt_theta4(&pose)?;
        let c = pose.c_m;
        let sg = self.branch.sign() * pose.g_m;
        let psi1 = c1 / sg;
        let psi2 = (c2 + c * psi1 * psi1) / sg;
        let psi3 = (c3 + 3.0 * c * psi1 * psi2 + sg * psi1 * psi1 * psi1) / sg;
        Ok(LoopJet {
            r2_m: r2,
            theta3_rad: [
                wrap_angle_rad(self.theta2_rad + c.atan2(sg)),
                psi1,
                psi2,
                psi3,
            ],
        })
    }

    /// The closed form of the design's branch at theta4, from (sin d, cos d), d = theta4 - theta2, with
    /// c and g kept (see `BranchPose`): the arithmetic of `closed_form` without theta3 (no `atan2`).
    pub fn branch_pose(
        &self,
        theta4_rad: f64,
        sin_cos_d: (f64, f64),
    ) -> Result<BranchPose, AssemblyFailure> {
        self.branch_pose_with(theta4_rad, sin_cos_d, self.hip_on_guide_m())
    }

    /// H in the guide's frame: (r1 sin(theta1 - theta2), r1 cos(theta1 - theta2)), in metres.
    fn hip_on_guide_m(&self) -> (f64, f64) {
        let (s, c) = (self.theta1_rad - self.theta2_rad).sin_cos();
        (self.r1_m * s, self.r1_m * c)
    }

    /// `branch_pose` with H in the guide's frame (`hip_on_guide_m`) given.
    fn branch_pose_with(
        &self,
        theta4_rad: f64,
        (sin_d, cos_d): (f64, f64),
        (hip_n_m, hip_u_m): (f64, f64),
    ) -> Result<BranchPose, AssemblyFailure> {
        let c = hip_n_m + self.r4_m * sin_d - self.guide_offset_m;
        if c.is_nan() || c.abs() > self.r3_m {
            return Err(AssemblyFailure::PinBeyondCoupler {
                c_abs_m: c.abs(),
                r3_m: self.r3_m,
            });
        }
        let g = (self.r3_m * self.r3_m - c * c).sqrt();
        let r2 = hip_u_m + self.r4_m * cos_d - self.branch.sign() * g;
        Ok(BranchPose {
            theta4_rad,
            sin_d,
            cos_d,
            c_m: c,
            g_m: g,
            r2_m: r2,
        })
    }

    /// [r2, dr2/dtheta4, d2r2/dtheta4^2, d3r2/dtheta4^3] at a branch pose (the r2 half of
    /// `derivatives_wrt_theta4`, whose doc gives the equations), and [c', c'', c'''] for theta3's half.
    fn r2_wrt_theta4(&self, pose: &BranchPose) -> Result<(Jet, [f64; 3]), AssemblyFailure> {
        let (c, g) = (pose.c_m, pose.g_m);
        if g <= tolerance::LENGTH_M {
            return Err(AssemblyFailure::CouplerNormalToGuide {
                c_abs_m: c.abs(),
                r3_m: self.r3_m,
            });
        }
        let (r4, sin_d, cos_d) = (self.r4_m, pose.sin_d, pose.cos_d);
        let (c1, c2, c3) = (r4 * cos_d, -r4 * sin_d, -r4 * cos_d);
        let (p1, p2, p3) = (-r4 * sin_d, -r4 * cos_d, r4 * sin_d);
        let g1 = -c * c1 / g;
        let g2 = -(c1 * c1 + c * c2 + g1 * g1) / g;
        let g3 = -(3.0 * c1 * c2 + c * c3 + 3.0 * g1 * g2) / g;
        let s = self.branch.sign();
        Ok((
            [pose.r2_m, p1 - s * g1, p2 - s * g2, p3 - s * g3],
            [c1, c2, c3],
        ))
    }

    /// r2(t) with its first three derivatives in any parameter t, from the branch pose at theta4(t) and
    /// the jet theta4 = [th, th', th'', th''']: the r2 half of `loop_jet` without solving the closed form
    /// again. `AssemblyFailure::CouplerNormalToGuide` as in `derivatives_wrt_theta4`.
    pub fn r2_jet_at(&self, pose: &BranchPose, theta4: Jet) -> Result<Jet, AssemblyFailure> {
        Ok(compose_jet(self.r2_wrt_theta4(pose)?.0, theta4))
    }

    /// r2(t) and theta3(t) with derivatives in any parameter t, from theta4(t) = [th, th', th'', th'''].
    ///
    /// The chain rule (`compose_jet`, Faa di Bruno) applied to `derivatives_wrt_theta4`:
    /// r2' = r2_th th', r2'' = r2_thth th'^2 + r2_th th'',
    /// r2''' = r2_ththth th'^3 + 3 r2_thth th' th'' + r2_th th''', and likewise for theta3. With t the stride fraction these are the follower's displacement, velocity,
    /// acceleration and jerk per stride; divide by the stride period to the power k for time.
    pub fn loop_jet(&self, theta4: Jet) -> Result<LoopJet, AssemblyFailure> {
        let d = self.derivatives_wrt_theta4(theta4[0])?;
        Ok(LoopJet {
            r2_m: compose_jet(d.r2_m, theta4),
            theta3_rad: compose_jet(d.theta3_rad, theta4),
        })
    }

    /// Distance in metres between two synthesis poses: max(|r2_a - r2_b|, chord of the coupler
    /// 2 r3 |sin((theta3_a - theta3_b) / 2)|); whole turns of theta3 do not count.
    fn synthesis_distance_m(&self, r2_a: f64, theta3_a: f64, r2_b: f64, theta3_b: f64) -> f64 {
        (r2_a - r2_b)
            .abs()
            .max(chord_m(self.r3_m, theta3_a, theta3_b))
    }

    /// Newton on the loop for (r2, theta3), then the branch check. Returns theta3 as iterated (unwrapped).
    fn synthesis_newton(
        &self,
        theta4_rad: f64,
        guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<LoopSolution, LoopFailure<Branch>> {
        // The closed form first: it names the failed assembly condition, Newton could only fail to converge.
        let expected = self
            .closed_form(theta4_rad)
            .map_err(LoopFailure::NoAssembly)?;
        let (c2, s2) = (self.theta2_rad.cos(), self.theta2_rad.sin());
        let r3 = self.r3_m;
        let sol = solve_2x2(
            |x| self.loop_residual_m(x[0], x[1], theta4_rad),
            |x| Matrix2::new(c2, -r3 * x[1].sin(), s2, r3 * x[1].cos()),
            Vector2::new(guess.r2_m, guess.theta3_rad),
            settings,
        )
        .map_err(LoopFailure::Newton)?;
        let (r2, theta3) = (sol.x[0], sol.x[1]);
        let distance = self.synthesis_distance_m(r2, theta3, expected.r2_m, expected.theta3_rad);
        if distance > tolerance::BRANCH_MATCH_M {
            let other = self.closed_form_on(theta4_rad, self.branch.other());
            let found = other.ok().and_then(|o| {
                (self.synthesis_distance_m(r2, theta3, o.r2_m, o.theta3_rad)
                    <= tolerance::BRANCH_MATCH_M)
                    .then_some(self.branch.other())
            });
            return Err(LoopFailure::OffBranch {
                expected: self.branch,
                found,
                distance_m: distance,
                iterations: sol.iterations,
                residual_m: sol.residual_norm,
            });
        }
        Ok(LoopSolution {
            r2_m: r2,
            theta3_rad: theta3,
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }

    /// Newton synthesis of one pose: (r2, theta3) for the crank angle theta4, from `guess`.
    ///
    /// Residual F = r2 u + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1}; Jacobian with respect to
    /// (r2, theta3): [[cos theta2, -r3 sin theta3], [sin theta2, r3 cos theta3]] (the offset e n is constant),
    /// det = r3 cos(theta3 - theta2), singular with the coupler perpendicular to the guide. After
    /// convergence the pose is compared with the closed form of the design's branch: more than
    /// `tolerance::BRANCH_MATCH_M` away (`synthesis_distance_m`) is `LoopFailure::OffBranch`. The assembly
    /// condition is checked first, so an impossible pose reports `NoAssembly` with its numbers rather than a
    /// Newton failure. theta3 is returned in (-pi, pi].
    pub fn solve_newton(
        &self,
        theta4_rad: f64,
        guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<LoopSolution, LoopFailure<Branch>> {
        let mut sol = self.synthesis_newton(theta4_rad, guess, settings)?;
        sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
        Ok(sol)
    }

    /// Newton synthesis over a cycle of crank angles, warm-started from sample to sample.
    ///
    /// Sample 0 starts from `first_guess`, each later sample from the previous solution (the design
    /// study's scheme). theta3 of sample 0 is in (-pi, pi] and continuous (unwrapped) after that. The first
    /// sample that fails stops the cycle with a `SynthesisFailure` naming it. Each sample is one
    /// `SynthesisCycle::solve`.
    pub fn synthesize_cycle(
        &self,
        theta4_samples: &[f64],
        first_guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<Vec<LoopSolution>, SynthesisFailure> {
        let mut cycle = SynthesisCycle::new(self, first_guess, settings);
        theta4_samples
            .iter()
            .map(|&theta4| cycle.solve(theta4).map(|s| s.solution))
            .collect()
    }

    /// The forward branch that reproduces a synthesis pose: `Left` when (H - A) x (B - A) >= 0 with
    /// A = r2 u + e n and B = H + r4 e^{i theta4}, else `Right`. (At a toggle, cross = 0, both coincide.)
    pub fn crank_branch(&self, pose: &LoopPose) -> CrankBranch {
        let a = self.roller_m(pose.r2_m);
        let h = self.hip_pivot_m();
        let b = self.pin_m(pose.theta4_rad);
        if cross(&(h - a), &(b - a)) >= 0.0 {
            CrankBranch::Left
        } else {
            CrankBranch::Right
        }
    }

    /// Closed-form forward solve: theta3 and theta4 for a known follower position r2, on `branch`.
    ///
    /// A = r2 u + e n is known; B lies on the circle of radius r3 about A and of radius r4 about H.
    /// With d = |H - A|, w = (H - A)/d and w_perp = w turned by +90 deg:
    /// a = (r3^2 - r4^2 + d^2) / (2 d), h = sqrt(r3^2 - a^2), B = A + a w + sign h w_perp (sign +1 `Left`);
    /// theta3 = arg(B - A), theta4 = arg(B - H). No assembly when d > r3 + r4 or d < |r3 - r4|.
    pub fn forward_closed_form(
        &self,
        r2_m: f64,
        branch: CrankBranch,
    ) -> Result<ForwardPose, AssemblyFailure> {
        let a = self.roller_m(r2_m);
        let h = self.hip_pivot_m();
        let b = close_dyad(&a, &h, self.r3_m, self.r4_m, branch.sign())?;
        let ab = b - a;
        let hb = b - h;
        Ok(ForwardPose {
            theta3_rad: ab[1].atan2(ab[0]),
            theta4_rad: hb[1].atan2(hb[0]),
        })
    }

    /// Distance in metres between two forward poses: the larger of the coupler and crank chords.
    fn forward_distance_m(&self, a: (f64, f64), b: (f64, f64)) -> f64 {
        chord_m(self.r3_m, a.0, b.0).max(chord_m(self.r4_m, a.1, b.1))
    }

    /// Newton on the loop for (theta3, theta4), then the branch check. Returns the angles as iterated.
    fn forward_newton_raw(
        &self,
        r2_m: f64,
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<ForwardSolution, LoopFailure<CrankBranch>> {
        let expected = self
            .forward_closed_form(r2_m, branch)
            .map_err(LoopFailure::NoAssembly)?;
        let (r3, r4) = (self.r3_m, self.r4_m);
        let sol = solve_2x2(
            |x| self.loop_residual_m(r2_m, x[0], x[1]),
            |x| {
                let (s3, c3) = x[0].sin_cos();
                let (s4, c4) = x[1].sin_cos();
                Matrix2::new(-r3 * s3, r4 * s4, r3 * c3, -r4 * c4)
            },
            Vector2::new(guess.theta3_rad, guess.theta4_rad),
            settings,
        )
        .map_err(LoopFailure::Newton)?;
        let x = (sol.x[0], sol.x[1]);
        let distance = self.forward_distance_m(x, (expected.theta3_rad, expected.theta4_rad));
        if distance > tolerance::BRANCH_MATCH_M {
            let found = self
                .forward_closed_form(r2_m, branch.other())
                .ok()
                .and_then(|o| {
                    (self.forward_distance_m(x, (o.theta3_rad, o.theta4_rad))
                        <= tolerance::BRANCH_MATCH_M)
                        .then_some(branch.other())
                });
            return Err(LoopFailure::OffBranch {
                expected: branch,
                found,
                distance_m: distance,
                iterations: sol.iterations,
                residual_m: sol.residual_norm,
            });
        }
        Ok(ForwardSolution {
            theta3_rad: x.0,
            theta4_rad: x.1,
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }

    /// Newton forward solve of one pose: (theta3, theta4) for a known follower position r2, from `guess`.
    ///
    /// Residual as in `solve_newton`; Jacobian with respect to (theta3, theta4):
    /// [[-r3 sin theta3, r4 sin theta4], [r3 cos theta3, -r4 cos theta4]], det = r3 r4 sin(theta3 - theta4),
    /// singular when coupler and crank are collinear (transmission angle 0 or pi). After convergence the pose
    /// is compared with `forward_closed_form` on `branch` (off by more than `tolerance::BRANCH_MATCH_M` in
    /// either link's chord is `OffBranch`); the assembly condition is checked first. Angles are returned in
    /// (-pi, pi].
    pub fn forward_newton(
        &self,
        r2_m: f64,
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<ForwardSolution, LoopFailure<CrankBranch>> {
        let mut sol = self.forward_newton_raw(r2_m, guess, branch, settings)?;
        sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
        sol.theta4_rad = wrap_angle_rad(sol.theta4_rad);
        Ok(sol)
    }

    /// Newton forward solve over a cycle of follower positions, warm-started from sample to sample.
    ///
    /// The hip-angle curve a given cam produces (brief section 6: the same cam with a changed link).
    /// Angles of sample 0 are in (-pi, pi], continuous (unwrapped) after that; the first failing sample
    /// stops the cycle with a `ForwardFailure`.
    pub fn forward_cycle(
        &self,
        r2_samples: &[f64],
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<Vec<ForwardSolution>, ForwardFailure> {
        let mut out: Vec<ForwardSolution> = Vec::with_capacity(r2_samples.len());
        let mut guess = guess;
        for (i, &r2) in r2_samples.iter().enumerate() {
            let mut sol = self
                .forward_newton_raw(r2, guess, branch, settings)
                .map_err(|condition| ForwardFailure {
                    sample_index: i,
                    r2_m: r2,
                    iterations: condition.iterations(),
                    residual_m: condition.residual_m(),
                    condition,
                })?;
            match out.last() {
                None => {
                    sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
                    sol.theta4_rad = wrap_angle_rad(sol.theta4_rad);
                }
                Some(prev) => {
                    sol.theta3_rad =
                        prev.theta3_rad + wrap_angle_rad(sol.theta3_rad - prev.theta3_rad);
                    sol.theta4_rad =
                        prev.theta4_rad + wrap_angle_rad(sol.theta4_rad - prev.theta4_rad);
                }
            }
            guess = ForwardGuess {
                theta3_rad: sol.theta3_rad,
                theta4_rad: sol.theta4_rad,
            };
            out.push(sol);
        }
        Ok(out)
    }
}

/// Newton synthesis along a cycle of crank angles, one sample at a time: the engine of
/// `SliderCrank::synthesize_cycle`, driven directly by the cam synthesis, which also keeps each sample's
/// closed form (`CycleSample::pose`) for the derivatives.
///
/// Each sample is what `solve_newton` does, from the previous sample's solution: the closed form of the
/// design's branch (`branch_pose`: one `sin_cos` of theta4 - theta2, one square root; it also names a
/// failed assembly), then Newton (the iteration of `solve_2x2`, as `solve_2x2_joint`) on the same residual
/// and Jacobian, then the branch check. What differs is only how the terms are evaluated, each to
/// round-off:
/// - the loop's constant terms (u, e n, H) are computed once per cycle, and the crank pin
///   B = H + r4 e^{i theta4} from the closed form's sin_cos as e^{i theta2} e^{i (theta4 - theta2)};
/// - sin and cos of Newton's iterates theta3 come from one `sin_cos` at the guess and the angle-addition
///   formulas for the step from it (`LoopTrig`), shared by the residual and the Jacobian at an iterate;
/// - the branch check measures the coupler chord between unit vectors,
///   |e^{i theta3} - e^{i theta3_cf}| = 2 |sin((theta3 - theta3_cf) / 2)|, with
///   e^{i theta3_cf} = e^{i theta2} (s g + i c) / r3 from the closed form (no `atan2`).
///
/// A sample where Newton fails, or whose chord distance is not below half of
/// `tolerance::BRANCH_MATCH_M` (far beyond any round-off difference), is solved again by `solve_newton`'s
/// own code (`synthesis_newton`), so a failure is reported with exactly its numbers and the branch
/// decision is the same.
#[derive(Debug, Clone)]
pub struct SynthesisCycle<'a> {
    link: &'a SliderCrank,
    settings: &'a NewtonSettings,
    /// Newton's start at the next sample.
    guess: SynthesisGuess,
    /// theta3 of the previous sample (unwrapped), for continuity.
    previous_theta3_rad: Option<f64>,
    /// Index of the next sample.
    sample_index: usize,
    /// u = (cos theta2, sin theta2).
    u: [f64; 2],
    /// e n, in metres.
    offset_m: [f64; 2],
    /// H, in metres.
    hip_m: [f64; 2],
    /// H in the guide's frame (`SliderCrank::hip_on_guide_m`).
    hip_on_guide_m: (f64, f64),
}

/// One solved sample of a `SynthesisCycle`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleSample {
    /// Newton's solution; theta3 continuous along the cycle.
    pub solution: LoopSolution,
    /// The closed form of the design's branch at the same theta4, which the solution was checked against.
    pub pose: BranchPose,
}

impl<'a> SynthesisCycle<'a> {
    /// A cycle on `link` whose first sample starts from `first_guess`.
    pub fn new(
        link: &'a SliderCrank,
        first_guess: SynthesisGuess,
        settings: &'a NewtonSettings,
    ) -> Self {
        let (u, n, h) = (
            link.guide_direction(),
            link.guide_normal(),
            link.hip_pivot_m(),
        );
        let e = link.guide_offset_m;
        Self {
            link,
            settings,
            guess: first_guess,
            previous_theta3_rad: None,
            sample_index: 0,
            u: [u[0], u[1]],
            offset_m: [e * n[0], e * n[1]],
            hip_m: [h[0], h[1]],
            hip_on_guide_m: link.hip_on_guide_m(),
        }
    }

    /// Solves the next sample, at crank angle `theta4_rad`.
    pub fn solve(&mut self, theta4_rad: f64) -> Result<CycleSample, SynthesisFailure> {
        let link = self.link;
        let sample_index = self.sample_index;
        self.sample_index += 1;
        let fail = |condition: LoopFailure<Branch>| SynthesisFailure {
            sample_index,
            theta4_rad,
            iterations: condition.iterations(),
            residual_m: condition.residual_m(),
            condition,
        };
        let d = (theta4_rad - link.theta2_rad).sin_cos();
        let pose = link
            .branch_pose_with(theta4_rad, d, self.hip_on_guide_m)
            .map_err(|a| fail(LoopFailure::NoAssembly(a)))?;
        let mut solution = match self.newton(&pose) {
            Some(s) => s,
            None => link
                .synthesis_newton(theta4_rad, self.guess, self.settings)
                .map_err(fail)?,
        };
        solution.theta3_rad = match self.previous_theta3_rad {
            None => wrap_angle_rad(solution.theta3_rad),
            Some(prev) => prev + wrap_angle_rad(solution.theta3_rad - prev),
        };
        self.previous_theta3_rad = Some(solution.theta3_rad);
        self.guess = SynthesisGuess {
            r2_m: solution.r2_m,
            theta3_rad: solution.theta3_rad,
        };
        Ok(CycleSample { solution, pose })
    }

    /// Newton from the guess with the branch check against `pose`; `None` for anything but a clear pass.
    fn newton(&self, pose: &BranchPose) -> Option<LoopSolution> {
        let link = self.link;
        let (r3, r4) = (link.r3_m, link.r4_m);
        let ([c2, s2], [en_x, en_y]) = (self.u, self.offset_m);
        let (sin_d, cos_d) = (pose.sin_d, pose.cos_d);
        let pin = [
            self.hip_m[0] + r4 * (c2 * cos_d - s2 * sin_d),
            self.hip_m[1] + r4 * (s2 * cos_d + c2 * sin_d),
        ];
        let mut trig = LoopTrig::new(self.guess.theta3_rad);
        let sol = solve_2x2_joint(
            |x| {
                let (s3, c3) = trig.sin_cos(x[1]);
                let residual = Vector2::new(
                    x[0] * c2 + en_x + r3 * c3 - pin[0],
                    x[0] * s2 + en_y + r3 * s3 - pin[1],
                );
                (residual, Matrix2::new(c2, -r3 * s3, s2, r3 * c3))
            },
            Vector2::new(self.guess.r2_m, self.guess.theta3_rad),
            self.settings,
        )
        .ok()?;
        let (r2, theta3) = (sol.x[0], sol.x[1]);
        let (s3, c3) = trig.sin_cos(theta3);
        let sg = link.branch.sign() * pose.g_m;
        let (cf_c, cf_s) = (
            (c2 * sg - s2 * pose.c_m) / r3,
            (s2 * sg + c2 * pose.c_m) / r3,
        );
        let chord = r3 * ((c3 - cf_c) * (c3 - cf_c) + (s3 - cf_s) * (s3 - cf_s)).sqrt();
        let distance = (r2 - pose.r2_m).abs().max(chord);
        (distance <= 0.5 * tolerance::BRANCH_MATCH_M).then_some(LoopSolution {
            r2_m: r2,
            theta3_rad: theta3,
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }
}

/// Largest |step| from the last exactly evaluated angle that `LoopTrig` takes by angle addition, in
/// radians (2^-5). The Taylor series of sin and cos - 1 to the 9th and 10th power leave a truncation
/// error below (2^-5)^11 / 11! = 7e-25, far below one ulp of the result.
const SMALL_STEP_RAD: f64 = 1.0 / 32.0;

/// sin and cos of the angles one Newton solve visits: exact (`sin_cos`) at an anchor angle a, and for an
/// angle a + d with |d| <= `SMALL_STEP_RAD` by angle addition,
/// sin(a + d) = sin a + (sin a (cos d - 1) + cos a sin d), cos(a + d) = cos a + (cos a (cos d - 1) - sin a sin d),
/// with sin d and cos d - 1 from their Taylor series. The correction is at most |d| and carries a
/// relative error of a few ulp, so the result is within about one ulp of `sin_cos`; every step is taken
/// from the anchor (a fresh `sin_cos` when it is farther), so errors do not accumulate. The two angles
/// evaluated last are remembered: Newton's first iterate is the anchor itself, and its root is the last
/// iterate or, when the polishing step was not kept, the one before.
#[derive(Debug, Clone, Copy)]
struct LoopTrig {
    /// [a, sin a, cos a].
    anchor: [f64; 3],
    /// [angle, sin, cos] of the last two angles asked for, newest first.
    recent: [[f64; 3]; 2],
}

impl LoopTrig {
    fn new(anchor_rad: f64) -> Self {
        let (s, c) = anchor_rad.sin_cos();
        let a = [anchor_rad, s, c];
        Self {
            anchor: a,
            recent: [a, [f64::NAN; 3]],
        }
    }

    /// (sin, cos) of `angle_rad`.
    fn sin_cos(&mut self, angle_rad: f64) -> (f64, f64) {
        if let Some(r) = self.recent.iter().find(|r| r[0] == angle_rad) {
            return (r[1], r[2]);
        }
        let [a, sa, ca] = self.anchor;
        let d = angle_rad - a;
        let v = if d.abs() <= SMALL_STEP_RAD {
            let d2 = d * d;
            let sin_d = d - d
                * d2
                * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0 - d2 * (1.0 / 362_880.0))));
            let cos_d_m1 = -d2
                * (0.5
                    - d2 * (1.0 / 24.0
                        - d2 * (1.0 / 720.0 - d2 * (1.0 / 40_320.0 - d2 * (1.0 / 3_628_800.0)))));
            [
                angle_rad,
                sa + (sa * cos_d_m1 + ca * sin_d),
                ca + (ca * cos_d_m1 - sa * sin_d),
            ]
        } else {
            let (s, c) = angle_rad.sin_cos();
            self.anchor = [angle_rad, s, c];
            self.anchor
        };
        self.recent = [v, self.recent[0]];
        (v[1], v[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::newton::NewtonFailureReason;
    use proptest::prelude::*;

    /// One inch in metres (exact by definition).
    const IN: f64 = 0.0254;

    /// The study's final hip cam (brief section 3).
    fn reference(branch: Branch) -> SliderCrank {
        SliderCrank {
            r1_m: 5.0 * IN,
            r3_m: 3.7 * IN,
            r4_m: 2.6 * IN,
            theta1_rad: -PI / 2.0,
            theta2_rad: -PI / 2.0,
            guide_offset_m: 0.0,
            branch,
        }
    }

    /// The test hip trajectory theta4(t) = 0.1 + 0.25 sin(2 pi t) + 0.05 cos(6 pi t) rad and its
    /// derivatives in t.
    fn theta4_jet(t: f64) -> Jet {
        let (w1, w3) = (2.0 * PI, 6.0 * PI);
        let (s1, c1) = (w1 * t).sin_cos();
        let (s3, c3) = (w3 * t).sin_cos();
        [
            0.1 + 0.25 * s1 + 0.05 * c3,
            0.25 * w1 * c1 - 0.05 * w3 * s3,
            -0.25 * w1 * w1 * s1 - 0.05 * w3 * w3 * c3,
            -0.25 * w1.powi(3) * c1 + 0.05 * w3.powi(3) * s3,
        ]
    }

    /// 101 samples t = i / 100 of the test trajectory.
    fn theta4_cycle() -> Vec<f64> {
        (0..=100).map(|i| theta4_jet(i as f64 / 100.0)[0]).collect()
    }

    fn branch_strategy() -> impl Strategy<Value = Branch> {
        prop_oneof![Just(Branch::Outward), Just(Branch::Inward)]
    }

    /// Random geometries with r1, r3, r4 in 0.02..0.2 m, any theta1, theta2, |e| < 0.01 m, and a theta4
    /// at which the loop assembles with margin (|c| <= 0.9 r3).
    fn feasible_case() -> impl Strategy<Value = (SliderCrank, f64)> {
        (
            (0.02..0.2f64, 0.02..0.2f64, 0.02..0.2f64),
            (-PI..PI, -PI..PI, -0.01..0.01f64),
            (-1.0..1.0f64, any::<bool>(), branch_strategy()),
        )
            .prop_filter_map(
                "the loop must assemble",
                |((r1, r3, r4), (theta1, theta2, e), (k, mirror, branch))| {
                    let sc = SliderCrank {
                        r1_m: r1,
                        r3_m: r3,
                        r4_m: r4,
                        theta1_rad: theta1,
                        theta2_rad: theta2,
                        guide_offset_m: e,
                        branch,
                    };
                    // Aim c at k * 0.9 r3 and solve sin(theta4 - theta2) for it.
                    let sin_d = (k * 0.9 * r3 - r1 * (theta1 - theta2).sin() + e) / r4;
                    if sin_d.abs() > 1.0 {
                        return None;
                    }
                    let d = if mirror {
                        PI - sin_d.asin()
                    } else {
                        sin_d.asin()
                    };
                    Some((sc, wrap_angle_rad(theta2 + d)))
                },
            )
    }

    #[test]
    fn reference_design_at_theta4_zero_by_hand() {
        // theta1 = theta2 = -90 deg, e = 0, theta4 = 0:
        // c = r1 sin(0) + r4 sin(0 + 90 deg) - 0 = r4 = 2.6 in,
        // g = sqrt(r3^2 - c^2) = sqrt(3.7^2 - 2.6^2) in = sqrt(13.69 - 6.76) in = sqrt(6.93) in = 2.632489 in,
        // p = r1 cos(0) + r4 cos(90 deg) = 5 in.
        // Outward: r2 = 5 - 2.632489 = 2.367511 in = 0.060135 m, theta3 = -90 deg + atan2(2.6, 2.632489).
        // Inward:  r2 = 5 + 2.632489 = 7.632489 in = 0.193865 m, theta3 = -90 deg + atan2(2.6, -2.632489).
        let g_in = 6.93f64.sqrt();
        let out = reference(Branch::Outward).closed_form(0.0).unwrap();
        assert!((out.r2_m - (5.0 - g_in) * IN).abs() < 1e-15, "{out:?}");
        assert!((out.r2_m - 0.060135).abs() < 1e-6);
        assert!((out.theta3_rad - (-PI / 2.0 + 2.6f64.atan2(g_in))).abs() < 1e-15);
        assert!((out.theta3_rad.to_degrees() + 45.3558).abs() < 1e-4);
        let inw = reference(Branch::Inward).closed_form(0.0).unwrap();
        assert!((inw.r2_m - (5.0 + g_in) * IN).abs() < 1e-15, "{inw:?}");
        assert!((inw.r2_m - 0.193865).abs() < 1e-6);
        assert!((inw.theta3_rad - (-PI / 2.0 + 2.6f64.atan2(-g_in))).abs() < 1e-15);
        assert!((inw.theta3_rad.to_degrees() - 45.3558).abs() < 1e-4);
    }

    #[test]
    fn reference_transmission_angle_by_hand() {
        // Triangle A B H at theta4 = 0 (outward): |AB| = 3.7, |HB| = 2.6, |AH| = r1 - r2 = sqrt(6.93) in;
        // law of cosines at B: cos mu = (3.7^2 + 2.6^2 - 6.93) / (2 * 3.7 * 2.6) = 13.52 / 19.24.
        let pose = reference(Branch::Outward).closed_form(0.0).unwrap();
        let mu_hand = (13.52f64 / 19.24).acos();
        assert!((pose.transmission_angle_rad() - mu_hand).abs() < 1e-12);
        assert!((mu_hand.to_degrees() - 45.3558).abs() < 1e-4);
        // Collinear links: 0 and pi.
        assert_eq!(transmission_angle_rad(0.3, 0.3), 0.0);
        assert!((transmission_angle_rad(0.3 + PI, 0.3) - PI).abs() < 1e-15);
    }

    #[test]
    fn impossible_geometry_reports_its_numbers() {
        // r4 = 5 in > r3 = 3.7 in: at theta4 = 0, c = r4 cos 0 = 0.1270 m > r3 = 0.0940 m.
        let sc = SliderCrank {
            r4_m: 5.0 * IN,
            ..reference(Branch::Outward)
        };
        let e = sc.closed_form(0.0).unwrap_err();
        assert_eq!(
            e,
            AssemblyFailure::PinBeyondCoupler {
                c_abs_m: 5.0 * IN,
                r3_m: 3.7 * IN
            }
        );
        assert!(
            e.to_string()
                .contains("r3 is 33.0 mm short (the crank pin is |c| = 127.0 mm from the guide, r3 = 94.0 mm)"),
            "{e}"
        );
        // Newton reports the same condition rather than a bare non-convergence.
        let n = sc
            .solve_newton(0.0, STUDY_FIRST_GUESS, &NewtonSettings::default())
            .unwrap_err();
        assert_eq!(n, LoopFailure::NoAssembly(e));
        // Forward: r2 = -5 in puts A 5 in above O, |AH| = 10 in > r3 + r4 = 6.3 in.
        let f = reference(Branch::Outward)
            .forward_closed_form(-5.0 * IN, CrankBranch::Left)
            .unwrap_err();
        assert_eq!(
            f,
            AssemblyFailure::DyadTooShort {
                distance_m: 10.0 * IN,
                reach_m: 6.3 * IN
            }
        );
        assert!(
            f.to_string().contains(
                "coupler + crank are 94.0 mm short of the pivot distance (254.0 mm > 160.0 mm)"
            ),
            "{f}"
        );
    }

    /// Regression (found by the Newton-against-closed-form property test): a small coupler (r3 = 0.02 m)
    /// with cos(theta3 - theta2) = 0.54 stopped at a residual of 1.3e-14 m, which left theta3 1.2e-12 rad
    /// off the closed form. The driver's polishing step now brings it to round-off.
    #[test]
    fn newton_on_small_coupler_reaches_closed_form_to_round_off() {
        let sc = SliderCrank {
            r1_m: 0.02,
            r3_m: 0.02,
            r4_m: 0.15406624512803455,
            theta1_rad: 0.0,
            theta2_rad: 0.0,
            guide_offset_m: 0.0,
            branch: Branch::Outward,
        };
        let theta4 = -0.10911293190765964;
        let cf = sc.closed_form(theta4).unwrap();
        let guess = SynthesisGuess {
            r2_m: cf.r2_m,
            theta3_rad: cf.theta3_rad + 0.05 * 0.8456542154800774,
        };
        let sol = sc
            .solve_newton(theta4, guess, &NewtonSettings::default())
            .unwrap();
        assert!((sol.r2_m - cf.r2_m).abs() <= 1e-12, "{sol:?} vs {cf:?}");
        assert!(
            wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() <= 1e-12,
            "{sol:?} vs {cf:?}"
        );
    }

    #[test]
    fn newton_with_one_iteration_from_far_does_not_converge() {
        let s = NewtonSettings {
            max_iterations: 1,
            ..NewtonSettings::default()
        };
        let e = reference(Branch::Outward)
            .solve_newton(0.0, STUDY_FIRST_GUESS, &s)
            .unwrap_err();
        match e {
            LoopFailure::Newton(n) => {
                assert_eq!(n.reason, NewtonFailureReason::NoConvergence);
                assert_eq!(n.iterations, 1);
                assert!(n.residual_norm > s.residual_tol_m);
            }
            other => panic!("expected a Newton failure, got {other}"),
        }
    }

    #[test]
    fn newton_from_coupler_normal_to_guide_is_singular() {
        // theta3 = theta2 + 90 deg = 0: det J = r3 cos(theta3 - theta2) = 0.
        let guess = SynthesisGuess {
            r2_m: IN,
            theta3_rad: 0.0,
        };
        let e = reference(Branch::Outward)
            .solve_newton(0.0, guess, &NewtonSettings::default())
            .unwrap_err();
        match e {
            LoopFailure::Newton(n) => {
                assert_eq!(n.reason, NewtonFailureReason::SingularJacobian);
                assert_eq!(n.iterations, 0);
            }
            other => panic!("expected a singular Jacobian, got {other}"),
        }
    }

    #[test]
    fn derivatives_at_the_limit_of_assembly_are_reported() {
        // r4 = r3 and theta4 = 0 give c = r3: the pose exists, dr2/dtheta4 does not.
        let sc = SliderCrank {
            r4_m: 3.7 * IN,
            ..reference(Branch::Outward)
        };
        assert!(sc.closed_form(0.0).is_ok());
        assert!(matches!(
            sc.derivatives_wrt_theta4(0.0),
            Err(AssemblyFailure::CouplerNormalToGuide { .. })
        ));
    }

    /// Branch finding (pinned): Newton from the study's first guess (r2 = 1 in, theta3 = 150 deg) converges
    /// onto the outward branch for every theta4 in [-0.2, 0.4] rad, in 5 or 6 iterations, so an
    /// inward design started there is reported off-branch.
    #[test]
    fn study_first_guess_converges_to_the_outward_branch() {
        let s = NewtonSettings::default();
        let out = reference(Branch::Outward);
        let inw = reference(Branch::Inward);
        for i in 0..=60 {
            let theta4 = -0.2 + 0.01 * i as f64;
            let sol = out.solve_newton(theta4, STUDY_FIRST_GUESS, &s).unwrap();
            assert!((5..=6).contains(&sol.iterations), "{sol:?}");
            let e = inw.solve_newton(theta4, STUDY_FIRST_GUESS, &s).unwrap_err();
            match e {
                LoopFailure::OffBranch {
                    expected, found, ..
                } => {
                    assert_eq!(expected, Branch::Inward);
                    assert_eq!(found, Some(Branch::Outward));
                }
                other => panic!("expected off-branch at theta4 = {theta4}, got {other}"),
            }
        }
        let cycle = inw
            .synthesize_cycle(&theta4_cycle(), STUDY_FIRST_GUESS, &s)
            .unwrap_err();
        assert_eq!(cycle.sample_index, 0);
        assert!(cycle.to_string().contains("off branch"), "{cycle}");
    }

    #[test]
    fn reference_cycle_synthesis_and_forward_round_trip() {
        let sc = reference(Branch::Outward);
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        let synth = sc.synthesize_cycle(&theta4, STUDY_FIRST_GUESS, &s).unwrap();
        assert_eq!(synth.len(), 101);
        for (sol, &th4) in synth.iter().zip(&theta4) {
            let cf = sc.closed_form(th4).unwrap();
            assert!((sol.r2_m - cf.r2_m).abs() < 1e-12);
            assert!(wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() < 1e-12);
            assert!(sol.iterations <= 5 && sol.residual_m <= s.residual_tol_m);
        }
        // Warm-started samples need 2 or 3 steps.
        assert!(synth[1..].iter().all(|x| x.iterations <= 3));
        // Reference ranges over this trajectory (pinned from this computation).
        let r2: Vec<f64> = synth.iter().map(|x| x.r2_m).collect();
        let th3: Vec<f64> = synth.iter().map(|x| x.theta3_rad).collect();
        let (r2_lo, r2_hi) = lo_hi(&r2);
        let (th3_lo, th3_hi) = lo_hi(&th3);
        assert!((r2_lo - 0.031441).abs() < 1e-6 && (r2_hi - 0.070825).abs() < 1e-6);
        assert!((th3_lo + 0.859205).abs() < 1e-6 && (th3_hi + 0.791608).abs() < 1e-6);

        // The forward solve on the synthesis pose's crank branch returns theta4.
        let branch = sc.crank_branch(&sc.closed_form(theta4[0]).unwrap());
        assert_eq!(branch, CrankBranch::Left);
        let guess = ForwardGuess {
            theta3_rad: synth[0].theta3_rad + 0.05,
            theta4_rad: theta4[0] - 0.05,
        };
        let fwd = sc.forward_cycle(&r2, guess, branch, &s).unwrap();
        for ((f, &th4), sy) in fwd.iter().zip(&theta4).zip(&synth) {
            assert!((f.theta4_rad - th4).abs() < 1e-9, "{f:?} vs {th4}");
            assert!((f.theta3_rad - sy.theta3_rad).abs() < 1e-9);
            let cf = sc.forward_closed_form(sy.r2_m, branch).unwrap();
            assert!((cf.theta4_rad - th4).abs() < 1e-9);
        }
        // The other crank branch is a different pose, and asking for it from this guess is off-branch.
        let other = sc
            .forward_newton(r2[0], guess, branch.other(), &s)
            .unwrap_err();
        assert!(matches!(
            other,
            LoopFailure::OffBranch {
                found: Some(CrankBranch::Left),
                ..
            }
        ));
    }

    fn lo_hi(v: &[f64]) -> (f64, f64) {
        (
            v.iter().cloned().fold(f64::MAX, f64::min),
            v.iter().cloned().fold(f64::MIN, f64::max),
        )
    }

    /// Brief section 6: with the same cam, a shorter crank r4 lowers the hip curve and widens its range, a
    /// longer one raises it and narrows it (the study's finding for the moved coupler-crank joint).
    #[test]
    fn changed_crank_length_shifts_hip_curve_as_in_the_study() {
        let sc = reference(Branch::Outward);
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        let r2: Vec<f64> = theta4
            .iter()
            .map(|&t| sc.closed_form(t).unwrap().r2_m)
            .collect();
        let (lo0, hi0) = lo_hi(&theta4);
        let guess = ForwardGuess {
            theta3_rad: -0.8,
            theta4_rad: theta4[0],
        };
        for dr4_m in [-0.005, -0.002, 0.002, 0.005] {
            let changed = SliderCrank {
                r4_m: sc.r4_m + dr4_m,
                ..sc
            };
            let th: Vec<f64> = changed
                .forward_cycle(&r2, guess, CrankBranch::Left, &s)
                .unwrap()
                .iter()
                .map(|x| x.theta4_rad)
                .collect();
            let (lo, hi) = lo_hi(&th);
            if dr4_m < 0.0 {
                assert!(th[0] < theta4[0] && hi - lo > hi0 - lo0, "dr4 = {dr4_m}");
            } else {
                assert!(th[0] > theta4[0] && hi - lo < hi0 - lo0, "dr4 = {dr4_m}");
            }
        }
    }

    /// The cycle engine takes the steps `solve_newton` takes from the same guesses, on either branch,
    /// and lands on the same pose to round-off.
    #[test]
    fn cycle_engine_matches_solve_newton_sample_by_sample() {
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        for branch in [Branch::Outward, Branch::Inward] {
            let sc = reference(branch);
            let start = sc.closed_form(theta4[0]).unwrap();
            let first_guess = SynthesisGuess {
                r2_m: start.r2_m + 0.002,
                theta3_rad: start.theta3_rad - 0.05,
            };
            let cycle = sc.synthesize_cycle(&theta4, first_guess, &s).unwrap();
            let mut guess = first_guess;
            let mut engine = SynthesisCycle::new(&sc, first_guess, &s);
            for (sol, &th4) in cycle.iter().zip(&theta4) {
                // The engine's own Newton, not its fallback to `synthesis_newton`, solved the sample.
                let pose = sc
                    .branch_pose(th4, (th4 - sc.theta2_rad).sin_cos())
                    .unwrap();
                assert!(engine.newton(&pose).is_some(), "{branch} at theta4 = {th4}");
                assert_eq!(engine.solve(th4).unwrap().solution, *sol);
                let one = sc.solve_newton(th4, guess, &s).unwrap();
                assert_eq!(sol.iterations, one.iterations, "{branch} at theta4 = {th4}");
                assert!((sol.r2_m - one.r2_m).abs() <= 1e-16, "{sol:?} vs {one:?}");
                assert!(wrap_angle_rad(sol.theta3_rad - one.theta3_rad).abs() <= 1e-15);
                assert!(sol.residual_m <= s.residual_tol_m);
                guess = SynthesisGuess {
                    r2_m: sol.r2_m,
                    theta3_rad: sol.theta3_rad,
                };
            }
        }
    }

    #[test]
    fn synthesis_failure_names_the_sample() {
        // r4 = 4 in > r3 = 3.7 in: c = r4 cos theta4 exceeds r3 near theta4 = 0.
        let sc = SliderCrank {
            r4_m: 4.0 * IN,
            ..reference(Branch::Outward)
        };
        let e = sc
            .synthesize_cycle(
                &[1.2, 0.9, 0.0],
                STUDY_FIRST_GUESS,
                &NewtonSettings::default(),
            )
            .unwrap_err();
        assert_eq!(e.sample_index, 2);
        assert_eq!(e.theta4_rad, 0.0);
        assert!(matches!(
            e.condition,
            LoopFailure::NoAssembly(AssemblyFailure::PinBeyondCoupler { .. })
        ));
        assert!(
            e.to_string().starts_with("synthesis failed at sample 2"),
            "{e}"
        );
    }

    #[test]
    fn compose_jet_matches_exact_derivatives() {
        // y = sin(x(t)), x = t^3: y' = 3 t^2 cos u, y'' = 6 t cos u - 9 t^4 sin u,
        // y''' = 6 cos u - 54 t^3 sin u - 27 t^6 cos u, with u = t^3.
        let t: f64 = 0.7;
        let u = t.powi(3);
        let (su, cu) = u.sin_cos();
        let y = compose_jet([su, cu, -su, -cu], [u, 3.0 * t * t, 6.0 * t, 6.0]);
        let exact = [
            su,
            3.0 * t * t * cu,
            6.0 * t * cu - 9.0 * t.powi(4) * su,
            6.0 * cu - 54.0 * u * su - 27.0 * t.powi(6) * cu,
        ];
        for k in 0..4 {
            assert!((y[k] - exact[k]).abs() < 1e-14, "order {k}");
        }
    }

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

    /// Central difference (f(x + h) - f(x - h)) / (2 h).
    fn central(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    fn assert_fd(fd: f64, analytic: f64, scale: f64, what: &str) -> Result<(), TestCaseError> {
        prop_assert!(
            (fd - analytic).abs() <= 1e-6 * (scale + analytic.abs()),
            "{what}: finite difference {fd}, analytic {analytic}"
        );
        Ok(())
    }

    proptest! {
        #[test]
        fn closed_form_closes_the_loop((sc, theta4) in feasible_case()) {
            let pose = sc.closed_form(theta4).unwrap();
            let res = sc.loop_residual_m(pose.r2_m, pose.theta3_rad, theta4);
            prop_assert!(res.amax() < 1e-15, "residual {res:?}");
            let cos_sign = (pose.theta3_rad - sc.theta2_rad).cos().signum();
            prop_assert_eq!(cos_sign, sc.branch.sign());
        }

        #[test]
        fn newton_from_nearby_guess_matches_closed_form(
            (sc, theta4) in feasible_case(),
            dr2 in -1.0..1.0f64,
            dth3 in -1.0..1.0f64,
        ) {
            let cf = sc.closed_form(theta4).unwrap();
            let guess = SynthesisGuess {
                r2_m: cf.r2_m + 0.05 * sc.r3_m * dr2,
                theta3_rad: cf.theta3_rad + 0.05 * dth3,
            };
            let sol = sc.solve_newton(theta4, guess, &NewtonSettings::default()).unwrap();
            prop_assert!((sol.r2_m - cf.r2_m).abs() <= 1e-12, "{:?} vs {:?}", sol, cf);
            prop_assert!(wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() <= 1e-12, "{:?} vs {:?}", sol, cf);
        }

        #[test]
        fn derivatives_wrt_theta4_match_central_differences((sc, theta4) in feasible_case()) {
            let h = 1e-5;
            let jet = sc.derivatives_wrt_theta4(theta4).unwrap();
            let at = |x: f64| sc.derivatives_wrt_theta4(x).unwrap();
            let r2 = |k: usize| move |x: f64| at(x).r2_m[k];
            let th3 = |k: usize| move |x: f64| at(x).theta3_rad[k];
            let d_th3 = (wrap_angle_rad(at(theta4 + h).theta3_rad[0] - at(theta4 - h).theta3_rad[0])) / (2.0 * h);
            for k in 1..4 {
                assert_fd(central(r2(k - 1), theta4, h), jet.r2_m[k], sc.r3_m, &format!("d{k} r2"))?;
            }
            assert_fd(d_th3, jet.theta3_rad[1], 1.0, "d1 theta3")?;
            for k in 2..4 {
                assert_fd(central(th3(k - 1), theta4, h), jet.theta3_rad[k], 1.0, &format!("d{k} theta3"))?;
            }
        }

        #[test]
        fn chain_rule_matches_central_differences_in_t(t in 0.0..1.0f64, inward in any::<bool>()) {
            let sc = reference(if inward { Branch::Inward } else { Branch::Outward });
            let h = 1e-5;
            let jet = sc.loop_jet(theta4_jet(t)).unwrap();
            let at = |x: f64| sc.loop_jet(theta4_jet(x)).unwrap();
            for k in 1..4 {
                let fd_r2 = central(|x| at(x).r2_m[k - 1], t, h);
                assert_fd(fd_r2, jet.r2_m[k], sc.r3_m, &format!("d{k} r2/dt{k}"))?;
                let fd_th3 = if k == 1 {
                    wrap_angle_rad(at(t + h).theta3_rad[0] - at(t - h).theta3_rad[0]) / (2.0 * h)
                } else {
                    central(|x| at(x).theta3_rad[k - 1], t, h)
                };
                assert_fd(fd_th3, jet.theta3_rad[k], 1.0, &format!("d{k} theta3/dt{k}"))?;
            }
        }

        #[test]
        fn forward_of_synthesis_returns_theta4((sc, theta4) in feasible_case(), dth in -1.0..1.0f64) {
            let pose = sc.closed_form(theta4).unwrap();
            let branch = sc.crank_branch(&pose);
            let cf = sc.forward_closed_form(pose.r2_m, branch).unwrap();
            prop_assert!(wrap_angle_rad(cf.theta4_rad - theta4).abs() < 1e-9, "{:?} vs {}", cf, theta4);
            prop_assert!(wrap_angle_rad(cf.theta3_rad - pose.theta3_rad).abs() < 1e-9);
            let guess = ForwardGuess {
                theta3_rad: pose.theta3_rad + 0.02 * dth,
                theta4_rad: theta4 - 0.02 * dth,
            };
            let s = NewtonSettings::default();
            // Near a toggle (coupler and crank nearly collinear) Newton may legitimately report a
            // singular Jacobian; otherwise it must land on the closed form.
            if pose.transmission_angle_rad().sin() > 0.1 {
                let sol = sc.forward_newton(pose.r2_m, guess, branch, &s).unwrap();
                prop_assert!(wrap_angle_rad(sol.theta4_rad - theta4).abs() < 1e-9);
            }
        }
    }
}
