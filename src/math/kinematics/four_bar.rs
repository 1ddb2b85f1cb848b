//! The older prototype's hip drive: a planar four-bar linkage (brief section 1, "current PGO").
//!
//! Standard Freudenstein setup (Norton, *Design of Machinery*, ch. 4, algebraic position analysis):
//! ground pivots O2 = (0, 0) and O4 = (a1, 0), crank O2A of length a2 at the input angle theta2, coupler AB
//! of length a3 at theta3, rocker O4B of length a4 at the output angle theta4, all measured
//! counter-clockwise from the x axis.
//! Loop: a2 e^{i theta2} + a3 e^{i theta3} - a4 e^{i theta4} - a1 = 0. Solved in closed form (Freudenstein's
//! equation with the tangent half-angle substitution, open and crossed branches) and by Newton on the loop
//! equations; classified by Grashof's condition; compared with a target rocker curve.

use std::fmt;

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use super::error::{check_length, AssemblyFailure, GeometryError, LoopFailure};
use super::newton::NewtonSettings;
use super::on_branch::newton_on_branch;
use super::{check_dyad, chord_m, cross, transmission_angle_rad, wrap_angle_rad};
use crate::core::tolerance;

/// The two assembly branches of a four-bar for a given crank angle (Norton's open and crossed circuits).
///
/// `Open`: the pin B lies to the left of the directed line from the crank pin A to the rocker pivot O4,
/// (O4 - A) x (B - A) > 0; for the usual drawing (crank up and to the right of O2, O4 to the right) the
/// coupler and rocker form an open, uncrossed quadrilateral O2 A B O4 above the ground link. It is the root
/// with the minus sign in Norton's tangent half-angle solution for theta4. `Crossed`: B mirrored in the
/// line A O4 (plus sign), the coupler crosses the ground link's side of the quadrilateral.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FourBarBranch {
    /// B left of A -> O4; minus sign in the half-angle formula.
    Open,
    /// B right of A -> O4; plus sign in the half-angle formula.
    Crossed,
}

impl FourBarBranch {
    /// The sign of the square root in theta4 = 2 atan((-B +- sqrt(B^2 - 4 A C)) / (2 A)):
    /// -1 `Open`, +1 `Crossed`.
    pub fn root_sign(self) -> f64 {
        match self {
            Self::Open => -1.0,
            Self::Crossed => 1.0,
        }
    }

    /// The other branch.
    pub fn other(self) -> Self {
        match self {
            Self::Open => Self::Crossed,
            Self::Crossed => Self::Open,
        }
    }
}

impl fmt::Display for FourBarBranch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Open => "open",
            Self::Crossed => "crossed",
        })
    }
}

/// Grashof class of a four-bar (Norton, *Design of Machinery*, ch. 2, the Grashof condition), with s, l the
/// shortest and longest links and p, q the other two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum GrashofClass {
    /// s + l < p + q, the crank a2 shortest: the crank turns fully, the rocker oscillates.
    CrankRocker,
    /// s + l < p + q, the rocker a4 shortest: the output turns fully, the input crank a2 only rocks
    /// (Norton's crank-rocker seen from the other ground pivot).
    RockerCrank,
    /// s + l < p + q, the ground a1 shortest: both grounded links turn fully (drag link).
    DoubleCrank,
    /// s + l < p + q, the coupler a3 shortest: both grounded links rock, the coupler turns fully
    /// (Grashof double rocker).
    DoubleRocker,
    /// s + l = p + q (within `tolerance::LENGTH_M`): change point, the links can become collinear and
    /// switch branch there (parallelogram, antiparallelogram, deltoid).
    ChangePoint,
    /// s + l > p + q: non-Grashof, no link turns fully (triple rocker).
    TripleRocker,
}

/// A four-bar with its link lengths and the branch it is assembled on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBar {
    /// Ground link |O2 O4|, in metres.
    pub a1_m: f64,
    /// Input crank |O2 A|, in metres.
    pub a2_m: f64,
    /// Coupler |AB|, in metres.
    pub a3_m: f64,
    /// Output rocker |O4 B|, in metres.
    pub a4_m: f64,
    /// The assembly branch.
    pub branch: FourBarBranch,
}

/// A four-bar pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBarPose {
    /// Crank angle theta2 (the input), in radians.
    pub theta2_rad: f64,
    /// Coupler angle theta3, in (-pi, pi], in radians.
    pub theta3_rad: f64,
    /// Rocker angle theta4, in (-pi, pi], in radians.
    pub theta4_rad: f64,
}

impl FourBarPose {
    /// Transmission angle between coupler and rocker, mu = |wrap(theta3 - theta4)| in [0, pi]: the
    /// interior angle at B of the triangle A B O4 (same convention as the slider crank,
    /// `kinematics::transmission_angle_rad`; Norton quotes the acute form min(mu, pi - mu)).
    pub fn transmission_angle_rad(&self) -> f64 {
        transmission_angle_rad(self.theta3_rad, self.theta4_rad)
    }
}

/// Starting point of a four-bar Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBarGuess {
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Rocker angle theta4, in radians.
    pub theta4_rad: f64,
}

/// A four-bar pose found by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBarSolution {
    /// The pose (angles in (-pi, pi]).
    pub pose: FourBarPose,
    /// Newton steps taken.
    pub iterations: u32,
    /// Largest loop residual component at the solution, in metres.
    pub residual_m: f64,
}

/// Rocker angle error of a four-bar against a target curve, error_i = wrap(theta4_i - target_i).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RockerErrorStats {
    /// Number of samples.
    pub samples: usize,
    /// Mean error (bias), in radians.
    pub mean_rad: f64,
    /// Root-mean-square error, in radians.
    pub rms_rad: f64,
    /// Largest |error|, in radians.
    pub max_abs_rad: f64,
    /// Index of the sample with the largest |error|.
    pub max_index: usize,
    /// Crank angle at that sample, in radians.
    pub max_at_theta2_rad: f64,
}

/// Why a target comparison produced no statistics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[serde(rename_all = "kebab-case")]
pub enum TargetComparisonFailure {
    /// The two slices differ in length (bad input).
    #[error("crank angles ({crank} samples) and target rocker angles ({target} samples) differ in length")]
    LengthMismatch {
        /// Number of crank angles.
        crank: usize,
        /// Number of target angles.
        target: usize,
    },
    /// No samples (bad input).
    #[error("no samples to compare")]
    Empty,
    /// The linkage does not assemble at one of the crank angles (an outcome).
    #[error("sample {sample_index} (theta2 = {theta2_rad:.6} rad): {failure}")]
    NoAssembly {
        /// Index of the sample.
        sample_index: usize,
        /// Crank angle of the sample, in radians.
        theta2_rad: f64,
        /// The failed condition.
        failure: AssemblyFailure,
    },
}

impl FourBar {
    /// Checks the link lengths: all finite and > 0.
    pub fn validate(&self) -> Result<(), GeometryError> {
        check_length("a1_m", self.a1_m)?;
        check_length("a2_m", self.a2_m)?;
        check_length("a3_m", self.a3_m)?;
        check_length("a4_m", self.a4_m)
    }

    /// Freudenstein's constants (Norton, ch. 4): K1 = a1/a2, K2 = a1/a4,
    /// K3 = (a2^2 - a3^2 + a4^2 + a1^2) / (2 a2 a4).
    pub fn freudenstein_constants(&self) -> [f64; 3] {
        let (a1, a2, a3, a4) = (self.a1_m, self.a2_m, self.a3_m, self.a4_m);
        [
            a1 / a2,
            a1 / a4,
            (a2 * a2 - a3 * a3 + a4 * a4 + a1 * a1) / (2.0 * a2 * a4),
        ]
    }

    /// Freudenstein's equation (Norton, ch. 4) as a residual, zero on a closed loop:
    /// K1 cos theta4 - K2 cos theta2 + K3 - cos(theta2 - theta4).
    pub fn freudenstein_residual(&self, theta2_rad: f64, theta4_rad: f64) -> f64 {
        let [k1, k2, k3] = self.freudenstein_constants();
        k1 * theta4_rad.cos() - k2 * theta2_rad.cos() + k3 - (theta2_rad - theta4_rad).cos()
    }

    /// Crank pin A = a2 (cos theta2, sin theta2), in metres.
    pub fn crank_pin_m(&self, theta2_rad: f64) -> Vector2<f64> {
        self.a2_m * Vector2::new(theta2_rad.cos(), theta2_rad.sin())
    }

    /// Rocker pin B = O4 + a4 (cos theta4, sin theta4), in metres.
    pub fn rocker_pin_m(&self, theta4_rad: f64) -> Vector2<f64> {
        Vector2::new(self.a1_m, 0.0) + self.a4_m * Vector2::new(theta4_rad.cos(), theta4_rad.sin())
    }

    /// The loop residual a2 e^{i theta2} + a3 e^{i theta3} - a4 e^{i theta4} - a1 (x, y), in metres.
    pub fn loop_residual_m(
        &self,
        theta2_rad: f64,
        theta3_rad: f64,
        theta4_rad: f64,
    ) -> Vector2<f64> {
        self.crank_pin_m(theta2_rad) + self.a3_m * Vector2::new(theta3_rad.cos(), theta3_rad.sin())
            - self.rocker_pin_m(theta4_rad)
    }

    /// The branch a pose lies on: `Open` when (O4 - A) x (B - A) > 0, else `Crossed`.
    pub fn branch_of(&self, pose: &FourBarPose) -> FourBarBranch {
        let a = self.crank_pin_m(pose.theta2_rad);
        let o4 = Vector2::new(self.a1_m, 0.0);
        let b = self.rocker_pin_m(pose.theta4_rad);
        if cross(&(o4 - a), &(b - a)) > 0.0 {
            FourBarBranch::Open
        } else {
            FourBarBranch::Crossed
        }
    }

    /// Grashof class from s + l against p + q (Norton, ch. 2), equality within `tolerance::LENGTH_M`.
    pub fn grashof(&self) -> GrashofClass {
        let mut sorted = [self.a1_m, self.a2_m, self.a3_m, self.a4_m];
        sorted.sort_by(f64::total_cmp);
        let excess = (sorted[0] + sorted[3]) - (sorted[1] + sorted[2]);
        if excess.abs() <= tolerance::LENGTH_M {
            return GrashofClass::ChangePoint;
        }
        if excess > 0.0 {
            return GrashofClass::TripleRocker;
        }
        // Grashof: the shortest link is unique (a tie s = p would need l < q).
        let s = sorted[0];
        if self.a1_m == s {
            GrashofClass::DoubleCrank
        } else if self.a2_m == s {
            GrashofClass::CrankRocker
        } else if self.a4_m == s {
            GrashofClass::RockerCrank
        } else {
            GrashofClass::DoubleRocker
        }
    }

    /// Closed-form position on the four-bar's own branch (see `closed_form_on`).
    pub fn closed_form(&self, theta2_rad: f64) -> Result<FourBarPose, AssemblyFailure> {
        self.closed_form_on(theta2_rad, self.branch)
    }

    /// Closed-form position for the crank angle theta2 on `branch` (Norton, ch. 4: Freudenstein's equation
    /// by the tangent half-angle substitution).
    ///
    /// With t = tan(theta4 / 2) Freudenstein's equation becomes A t^2 + B t + C = 0,
    /// A = cos theta2 - K1 - K2 cos theta2 + K3, B = -2 sin theta2, C = K1 - (K2 + 1) cos theta2 + K3,
    /// so theta4 = 2 atan((-B + sign sqrt(B^2 - 4 A C)) / (2 A)), sign -1 `Open`, +1 `Crossed`
    /// (evaluated as atan2, or as 2 atan(2 C / (-B - sign sqrt(..))) where that avoids cancellation).
    /// Real roots exist exactly when the dyad closes: |a3 - a4| <= |A O4| <= a3 + a4, which is checked
    /// first and reported with its numbers. theta3 = arg(B - A) with B = O4 + a4 e^{i theta4}.
    pub fn closed_form_on(
        &self,
        theta2_rad: f64,
        branch: FourBarBranch,
    ) -> Result<FourBarPose, AssemblyFailure> {
        let crank_pin = self.crank_pin_m(theta2_rad);
        let distance = (Vector2::new(self.a1_m, 0.0) - crank_pin).norm();
        check_dyad(distance, self.a3_m, self.a4_m)?;
        let [k1, k2, k3] = self.freudenstein_constants();
        let (s2, c2) = theta2_rad.sin_cos();
        let a = c2 - k1 - k2 * c2 + k3;
        let b = -2.0 * s2;
        let c = k1 - (k2 + 1.0) * c2 + k3;
        // Rounding can make the discriminant slightly negative at the limit of assembly checked above.
        let root = branch.root_sign() * (b * b - 4.0 * a * c).max(0.0).sqrt();
        let half = if -b * root >= 0.0 {
            // -B and sign sqrt(D) do not cancel.
            (-b + root).atan2(2.0 * a)
        } else {
            (2.0 * c).atan2(-b - root)
        };
        let theta4 = wrap_angle_rad(2.0 * half);
        let ab = self.rocker_pin_m(theta4) - crank_pin;
        Ok(FourBarPose {
            theta2_rad,
            theta3_rad: ab[1].atan2(ab[0]),
            theta4_rad: theta4,
        })
    }

    /// Newton on the loop equations for (theta3, theta4) at the crank angle theta2, from `guess`.
    ///
    /// Residual a2 e^{i theta2} + a3 e^{i theta3} - a4 e^{i theta4} - a1, Jacobian with respect to
    /// (theta3, theta4): [[-a3 sin theta3, a4 sin theta4], [a3 cos theta3, -a4 cos theta4]]. After
    /// convergence the pose is compared with the closed form of the four-bar's branch (the larger of the
    /// coupler and rocker chords, against `tolerance::BRANCH_MATCH_M`); otherwise `OffBranch`
    /// (`on_branch::newton_on_branch`).
    pub fn solve_newton(
        &self,
        theta2_rad: f64,
        guess: FourBarGuess,
        settings: &NewtonSettings,
    ) -> Result<FourBarSolution, LoopFailure<FourBarBranch>> {
        let (a3, a4) = (self.a3_m, self.a4_m);
        let sol = newton_on_branch(
            self.branch,
            |b| self.closed_form_on(theta2_rad, b),
            |x| self.loop_residual_m(theta2_rad, x[0], x[1]),
            |x| {
                let (s3, c3) = x[0].sin_cos();
                let (s4, c4) = x[1].sin_cos();
                Matrix2::new(-a3 * s3, a4 * s4, a3 * c3, -a4 * c4)
            },
            Vector2::new(guess.theta3_rad, guess.theta4_rad),
            settings,
            |x, p: &FourBarPose| {
                chord_m(a3, x[0], p.theta3_rad).max(chord_m(a4, x[1], p.theta4_rad))
            },
        )?;
        let (theta3, theta4) = (sol.x[0], sol.x[1]);
        Ok(FourBarSolution {
            pose: FourBarPose {
                theta2_rad,
                theta3_rad: wrap_angle_rad(theta3),
                theta4_rad: wrap_angle_rad(theta4),
            },
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }

    /// Rocker angle error against a target: for each crank angle theta2_i, the closed-form theta4_i on the
    /// four-bar's branch, error_i = wrap(theta4_i - target_i); mean, rms = sqrt(sum error_i^2 / n), and the
    /// largest |error_i| with where it occurs.
    pub fn compare_with_target(
        &self,
        crank_angles_rad: &[f64],
        target_rocker_angles_rad: &[f64],
    ) -> Result<RockerErrorStats, TargetComparisonFailure> {
        if crank_angles_rad.len() != target_rocker_angles_rad.len() {
            return Err(TargetComparisonFailure::LengthMismatch {
                crank: crank_angles_rad.len(),
                target: target_rocker_angles_rad.len(),
            });
        }
        if crank_angles_rad.is_empty() {
            return Err(TargetComparisonFailure::Empty);
        }
        let (mut sum, mut sum_sq, mut max_abs, mut max_index) = (0.0, 0.0, 0.0, 0);
        for (i, (&theta2, &target)) in crank_angles_rad
            .iter()
            .zip(target_rocker_angles_rad)
            .enumerate()
        {
            let pose = self.closed_form(theta2).map_err(|failure| {
                TargetComparisonFailure::NoAssembly {
                    sample_index: i,
                    theta2_rad: theta2,
                    failure,
                }
            })?;
            let error = wrap_angle_rad(pose.theta4_rad - target);
            sum += error;
            sum_sq += error * error;
            if error.abs() > max_abs || i == 0 {
                max_abs = error.abs();
                max_index = i;
            }
        }
        let n = crank_angles_rad.len() as f64;
        Ok(RockerErrorStats {
            samples: crank_angles_rad.len(),
            mean_rad: sum / n,
            rms_rad: (sum_sq / n).sqrt(),
            max_abs_rad: max_abs,
            max_index,
            max_at_theta2_rad: crank_angles_rad[max_index],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    /// Norton, Design of Machinery, Example 4-1: a1 = 100, a2 = 40, a3 = 120, a4 = 80 (here in mm).
    fn norton_4_1(branch: FourBarBranch) -> FourBar {
        FourBar {
            a1_m: 0.100,
            a2_m: 0.040,
            a3_m: 0.120,
            a4_m: 0.080,
            branch,
        }
    }

    fn links(a1: f64, a2: f64, a3: f64, a4: f64) -> FourBar {
        FourBar {
            a1_m: a1,
            a2_m: a2,
            a3_m: a3,
            a4_m: a4,
            branch: FourBarBranch::Open,
        }
    }

    #[test]
    fn norton_example_4_1_open_branch() {
        // Norton's answer at theta2 = 40 deg, open: theta3 = 20.298 deg, theta4 = 57.325 deg.
        let fb = norton_4_1(FourBarBranch::Open);
        let p = fb.closed_form(40f64.to_radians()).unwrap();
        assert!((p.theta3_rad.to_degrees() - 20.298).abs() < 1e-3, "{p:?}");
        assert!((p.theta4_rad.to_degrees() - 57.325).abs() < 1e-3, "{p:?}");
        assert!(fb.freudenstein_residual(p.theta2_rad, p.theta4_rad).abs() < 1e-14);
        assert_eq!(fb.branch_of(&p), FourBarBranch::Open);
    }

    #[test]
    fn crossed_branch_is_the_mirror_in_line_a_o4() {
        let theta2 = 40f64.to_radians();
        let open = norton_4_1(FourBarBranch::Open).closed_form(theta2).unwrap();
        let fb = norton_4_1(FourBarBranch::Crossed);
        let crossed = fb.closed_form(theta2).unwrap();
        let a = fb.crank_pin_m(theta2);
        let o4 = Vector2::new(fb.a1_m, 0.0);
        let w = (o4 - a).normalize();
        let b = fb.rocker_pin_m(open.theta4_rad) - a;
        let mirrored = a + 2.0 * b.dot(&w) * w - b;
        assert!((fb.rocker_pin_m(crossed.theta4_rad) - mirrored).norm() < 1e-15);
        assert!(
            fb.loop_residual_m(theta2, crossed.theta3_rad, crossed.theta4_rad)
                .amax()
                < 1e-15
        );
        assert_eq!(fb.branch_of(&crossed), FourBarBranch::Crossed);
        // Both circuits have the same transmission angle (mirror images).
        assert!((open.transmission_angle_rad() - crossed.transmission_angle_rad()).abs() < 1e-12);
    }

    #[test]
    fn transmission_angle_by_hand() {
        // Law of cosines in triangle A B O4: cos mu = (a3^2 + a4^2 - |A O4|^2) / (2 a3 a4), in mm:
        // theta2 = 0:   |A O4| = 100 - 40 = 60,  cos mu = (14400 + 6400 - 3600) / 19200 = 17200 / 19200;
        // theta2 = 180: |A O4| = 100 + 40 = 140, cos mu = (14400 + 6400 - 19600) / 19200 = 1200 / 19200.
        let fb = norton_4_1(FourBarBranch::Open);
        let mu0 = fb.closed_form(0.0).unwrap().transmission_angle_rad();
        let mu180 = fb.closed_form(PI).unwrap().transmission_angle_rad();
        assert!(
            (mu0 - (17200f64 / 19200.0).acos()).abs() < 1e-12,
            "{}",
            mu0.to_degrees()
        );
        assert!((mu0.to_degrees() - 26.384).abs() < 1e-3);
        assert!(
            (mu180 - (1200f64 / 19200.0).acos()).abs() < 1e-12,
            "{}",
            mu180.to_degrees()
        );
        assert!((mu180.to_degrees() - 86.417).abs() < 1e-3);
    }

    #[test]
    fn grashof_classes_of_textbook_link_sets() {
        // (ground, crank, coupler, rocker); s + l against p + q.
        // Norton Example 4-1: s = crank 40, 40 + 120 < 100 + 80.
        assert_eq!(
            links(0.100, 0.040, 0.120, 0.080).grashof(),
            GrashofClass::CrankRocker
        );
        // Same lengths, the 40 link as rocker / ground / coupler.
        assert_eq!(
            links(0.100, 0.080, 0.120, 0.040).grashof(),
            GrashofClass::RockerCrank
        );
        assert_eq!(
            links(0.040, 0.100, 0.120, 0.080).grashof(),
            GrashofClass::DoubleCrank
        );
        assert_eq!(
            links(0.100, 0.080, 0.040, 0.120).grashof(),
            GrashofClass::DoubleRocker
        );
        // Parallelogram: 40 + 100 = 40 + 100.
        assert_eq!(
            links(0.100, 0.040, 0.100, 0.040).grashof(),
            GrashofClass::ChangePoint
        );
        // 2, 3, 4, 5 in: 2 + 5 = 3 + 4 up to the rounding of the inch conversion.
        let inch = crate::core::units::INCH_M;
        assert_eq!(
            links(5.0 * inch, 2.0 * inch, 3.0 * inch, 4.0 * inch).grashof(),
            GrashofClass::ChangePoint
        );
        // 60 + 100 > 70 + 80: non-Grashof.
        assert_eq!(
            links(0.100, 0.060, 0.080, 0.070).grashof(),
            GrashofClass::TripleRocker
        );
    }

    #[test]
    fn triple_rocker_does_not_assemble_everywhere() {
        // theta2 = 180 deg: |A O4| = 100 + 60 = 160 mm > a3 + a4 = 80 + 70 = 150 mm.
        let fb = links(0.100, 0.060, 0.080, 0.070);
        let e = fb.closed_form(PI).unwrap_err();
        match e {
            AssemblyFailure::DyadTooShort {
                distance_m,
                reach_m,
            } => {
                assert!((distance_m - 0.160).abs() < 1e-15 && (reach_m - 0.150).abs() < 1e-15);
            }
            other => panic!("expected DyadTooShort, got {other}"),
        }
        let guess = FourBarGuess {
            theta3_rad: 0.0,
            theta4_rad: 1.0,
        };
        let n = fb
            .solve_newton(PI, guess, &NewtonSettings::default())
            .unwrap_err();
        assert_eq!(n, LoopFailure::NoAssembly(e));
    }

    #[test]
    fn newton_from_the_other_circuit_is_off_branch() {
        let theta2 = 40f64.to_radians();
        let fb = norton_4_1(FourBarBranch::Open);
        let crossed = fb.closed_form_on(theta2, FourBarBranch::Crossed).unwrap();
        let guess = FourBarGuess {
            theta3_rad: crossed.theta3_rad + 0.01,
            theta4_rad: crossed.theta4_rad - 0.01,
        };
        let e = fb
            .solve_newton(theta2, guess, &NewtonSettings::default())
            .unwrap_err();
        assert!(
            matches!(
                e,
                LoopFailure::OffBranch {
                    expected: FourBarBranch::Open,
                    found: Some(FourBarBranch::Crossed),
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn compare_with_target_statistics() {
        // Target = own rocker curve minus 0.01 sin(theta2) on a uniform 360-point cycle: the error is
        // 0.01 sin(theta2), mean 0, rms 0.01 / sqrt 2, max 0.01 at sample 90 (theta2 = 90 deg).
        let fb = norton_4_1(FourBarBranch::Open);
        let theta2: Vec<f64> = (0..360).map(|i| 2.0 * PI * i as f64 / 360.0).collect();
        let target: Vec<f64> = theta2
            .iter()
            .map(|&t| fb.closed_form(t).unwrap().theta4_rad - 0.01 * t.sin())
            .collect();
        let stats = fb.compare_with_target(&theta2, &target).unwrap();
        assert_eq!(stats.samples, 360);
        assert!(stats.mean_rad.abs() < 1e-15);
        assert!((stats.rms_rad - 0.01 / 2f64.sqrt()).abs() < 1e-15);
        assert!((stats.max_abs_rad - 0.01).abs() < 1e-15);
        assert!(stats.max_index == 90 || stats.max_index == 270, "{stats:?}");
        assert_eq!(
            fb.compare_with_target(&theta2, &target[1..]),
            Err(TargetComparisonFailure::LengthMismatch {
                crank: 360,
                target: 359
            })
        );
        assert_eq!(
            fb.compare_with_target(&[], &[]),
            Err(TargetComparisonFailure::Empty)
        );
        let rocker = links(0.100, 0.060, 0.080, 0.070);
        let e = rocker
            .compare_with_target(&[0.0, PI], &[0.0, 0.0])
            .unwrap_err();
        assert!(
            matches!(
                e,
                TargetComparisonFailure::NoAssembly {
                    sample_index: 1,
                    ..
                }
            ),
            "{e}"
        );
    }

    /// Random four-bars (links 0.02..0.2 m) and crank angles that assemble away from the toggles.
    fn assembling_case() -> impl Strategy<Value = (FourBar, f64)> {
        (
            (0.02..0.2f64, 0.02..0.2f64, 0.02..0.2f64, 0.02..0.2f64),
            -PI..PI,
            prop_oneof![Just(FourBarBranch::Open), Just(FourBarBranch::Crossed)],
        )
            .prop_filter_map(
                "must assemble with margin",
                |((a1, a2, a3, a4), theta2, branch)| {
                    let fb = FourBar {
                        a1_m: a1,
                        a2_m: a2,
                        a3_m: a3,
                        a4_m: a4,
                        branch,
                    };
                    let d = (Vector2::new(a1, 0.0) - fb.crank_pin_m(theta2)).norm();
                    let margin = 0.05 * a3.min(a4);
                    (d >= (a3 - a4).abs() + margin && d <= a3 + a4 - margin).then_some((fb, theta2))
                },
            )
    }

    proptest! {
        #[test]
        fn closed_form_against_newton_on_both_branches(
            (fb, theta2) in assembling_case(),
            d3 in -1.0..1.0f64,
            d4 in -1.0..1.0f64,
        ) {
            let cf = fb.closed_form(theta2).unwrap();
            prop_assert!(fb.freudenstein_residual(theta2, cf.theta4_rad).abs() < 1e-12);
            prop_assert!(fb.loop_residual_m(theta2, cf.theta3_rad, cf.theta4_rad).amax() < 1e-15);
            // The half-angle formula's sign and the geometric side agree.
            prop_assert_eq!(fb.branch_of(&cf), fb.branch);
            let guess = FourBarGuess {
                theta3_rad: cf.theta3_rad + 0.03 * d3,
                theta4_rad: cf.theta4_rad + 0.03 * d4,
            };
            let sol = fb.solve_newton(theta2, guess, &NewtonSettings::default()).unwrap();
            prop_assert!(wrap_angle_rad(sol.pose.theta3_rad - cf.theta3_rad).abs() < 1e-12, "{:?} vs {:?}", sol, cf);
            prop_assert!(wrap_angle_rad(sol.pose.theta4_rad - cf.theta4_rad).abs() < 1e-12, "{:?} vs {:?}", sol, cf);
        }
    }
}
