//! Outcomes of a loop solve that are not a pose, as values with their numbers.
//!
//! "No assembly", "Newton did not converge" and "converged onto the other branch" are results a design
//! study meets routinely (an optimizer tries link sets that do not close). They are reported, not panicked:
//! `AssemblyFailure` says which closure condition failed and by how much, `LoopFailure` wraps it together
//! with the Newton outcomes for one pose, and `SynthesisFailure` / `ForwardFailure` add the sample of the
//! cycle at which a whole-cycle solve stopped. `GeometryError` is the one real error: link data that are
//! not finite positive numbers.

use std::fmt;

use serde::Serialize;

use super::newton::NewtonFailure;

/// A loop that cannot close for the given link lengths and input, with the numbers of the failed condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[serde(rename_all = "kebab-case")]
pub enum AssemblyFailure {
    /// Slider-crank synthesis: the coupler cannot bridge the distance `c` of the crank pin from the guide
    /// line, |c| > r3.
    #[error(
        "no assembly: r3 is {:.1} mm short (the crank pin is |c| = {:.1} mm from the guide, r3 = {:.1} mm): lengthen r3, or shorten r4 or move the pivots to bring the pin nearer the guide",
        1e3 * (c_abs_m - r3_m), 1e3 * c_abs_m, 1e3 * r3_m
    )]
    PinBeyondCoupler {
        /// |c|, distance of the crank pin B from the guide line, in metres.
        c_abs_m: f64,
        /// Coupler length r3, in metres.
        r3_m: f64,
    },
    /// Slider-crank synthesis at the limit of assembly: the coupler is perpendicular to the guide
    /// (|c| = r3), the pose exists but dr2/dtheta4 is unbounded.
    #[error(
        "singular position: |c| = {c_abs_m:.4} m = r3 = {r3_m:.4} m (coupler perpendicular to the guide), \
         derivatives of r2 are unbounded"
    )]
    CouplerNormalToGuide {
        /// |c|, distance of the crank pin B from the guide line, in metres.
        c_abs_m: f64,
        /// Coupler length r3, in metres.
        r3_m: f64,
    },
    /// Dyad closure (forward slider crank, four-bar): the two links cannot reach from one end to the
    /// other, distance > coupler + crank.
    #[error(
        "no assembly: coupler + crank are {:.1} mm short of the pivot distance ({:.1} mm > {:.1} mm): lengthen the coupler or the crank, or bring the pivots nearer",
        1e3 * (distance_m - reach_m), 1e3 * distance_m, 1e3 * reach_m
    )]
    DyadTooShort {
        /// Distance between the two ends the dyad must join, in metres.
        distance_m: f64,
        /// Sum of the two link lengths, in metres.
        reach_m: f64,
    },
    /// Dyad closure: the ends are closer than the difference of the link lengths, distance <
    /// |coupler - crank|.
    #[error(
        "no assembly: the pivots are {:.1} mm too close (distance {:.1} mm < |coupler - crank| = {:.1} mm): make coupler and crank nearer in length, or move the pivots apart",
        1e3 * (min_m - distance_m), 1e3 * distance_m, 1e3 * min_m
    )]
    DyadTooClose {
        /// Distance between the two ends the dyad must join, in metres.
        distance_m: f64,
        /// Difference of the two link lengths, in metres.
        min_m: f64,
    },
}

/// The outcome of one loop solve that did not give a pose on the requested branch.
///
/// `B` is the branch type of the loop (`Branch`, `CrankBranch`, `FourBarBranch`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoopFailure<B> {
    /// The loop cannot close (closed form): see the condition.
    NoAssembly(AssemblyFailure),
    /// Newton stopped without a root.
    Newton(NewtonFailure),
    /// Newton converged, but onto a pose that is not the requested branch's closed-form pose.
    OffBranch {
        /// The branch that was asked for.
        expected: B,
        /// The branch Newton's pose matches instead, if it matches one within `tolerance::BRANCH_MATCH_M`.
        found: Option<B>,
        /// Distance of Newton's pose from the expected branch's pose, in metres (see the solver for
        /// how pose distance is measured).
        distance_m: f64,
        /// Newton steps taken.
        iterations: u32,
        /// Largest residual component at Newton's pose, in metres.
        residual_m: f64,
    },
}

impl<B: fmt::Display> fmt::Display for LoopFailure<B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoAssembly(a) => write!(f, "{a}"),
            Self::Newton(n) => write!(f, "{n}"),
            Self::OffBranch {
                expected,
                found,
                distance_m,
                iterations,
                ..
            } => {
                write!(
                    f,
                    "off branch: Newton converged in {iterations} iterations "
                )?;
                match found {
                    Some(b) => write!(f, "onto the {b} branch")?,
                    None => write!(f, "onto neither branch")?,
                }
                write!(
                    f,
                    ", {distance_m:.4e} m from the {expected} branch that was asked for"
                )
            }
        }
    }
}

impl<B: fmt::Debug + fmt::Display> std::error::Error for LoopFailure<B> {}

impl<B> LoopFailure<B> {
    /// Newton steps taken (0 for a closed-form failure).
    pub fn iterations(&self) -> u32 {
        match self {
            Self::NoAssembly(_) => 0,
            Self::Newton(n) => n.iterations,
            Self::OffBranch { iterations, .. } => *iterations,
        }
    }

    /// Largest residual component reached, in metres (NaN for a closed-form failure, which has no iterate).
    pub fn residual_m(&self) -> f64 {
        match self {
            Self::NoAssembly(_) => f64::NAN,
            Self::Newton(n) => n.residual_norm,
            Self::OffBranch { residual_m, .. } => *residual_m,
        }
    }
}

/// Where and why a whole-cycle synthesis (theta4 given, r2 and theta3 found) stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SynthesisFailure {
    /// Index of the sample in `theta4_samples`.
    pub sample_index: usize,
    /// The crank angle of that sample, in radians.
    pub theta4_rad: f64,
    /// Newton steps taken at that sample.
    pub iterations: u32,
    /// Largest residual component reached at that sample, in metres; NaN for a closed-form failure (no
    /// iterate), which the JSON leaves out rather than write as null.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub residual_m: f64,
    /// The violated condition.
    pub condition: LoopFailure<super::slider_crank::Branch>,
}

/// Where and why a whole-cycle forward solve (r2 given, theta3 and theta4 found) stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardFailure {
    /// Index of the sample in `r2_samples`.
    pub sample_index: usize,
    /// The follower position of that sample, in metres.
    pub r2_m: f64,
    /// Newton steps taken at that sample.
    pub iterations: u32,
    /// Largest residual component reached at that sample, in metres; NaN for a closed-form failure (no
    /// iterate), which the JSON leaves out rather than write as null.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub residual_m: f64,
    /// The violated condition.
    pub condition: LoopFailure<super::slider_crank::CrankBranch>,
}

/// Link data that cannot describe a mechanism (bad input, not an outcome).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A length that must be finite and positive is not.
    #[error("{field}: must be finite and > 0, got {value:e} m")]
    NonPositiveLength {
        /// Field name.
        field: &'static str,
        /// The value given, in metres.
        value: f64,
    },
    /// A quantity that must be finite is NaN or infinite.
    #[error("{field}: must be finite, got {value}")]
    NonFinite {
        /// Field name.
        field: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Checks that `value` is a finite positive length.
pub(crate) fn check_length(field: &'static str, value: f64) -> Result<(), GeometryError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(GeometryError::NonPositiveLength { field, value })
    }
}

/// Checks that `value` is finite.
pub(crate) fn check_finite(field: &'static str, value: f64) -> Result<(), GeometryError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(GeometryError::NonFinite { field, value })
    }
}

/// "after N iterations, residual R m: " when Newton ran, nothing when the loop could not close at all.
fn newton_part<B>(condition: &LoopFailure<B>, iterations: u32, residual_m: f64) -> String {
    match condition {
        LoopFailure::NoAssembly(_) => String::new(),
        _ => format!(" after {iterations} iterations, residual {residual_m:.3e} m"),
    }
}

impl fmt::Display for SynthesisFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "synthesis failed at sample {} (theta4 = {:.4} deg){}: {}",
            self.sample_index,
            self.theta4_rad.to_degrees(),
            newton_part(&self.condition, self.iterations, self.residual_m),
            self.condition
        )
    }
}

impl std::error::Error for SynthesisFailure {}

impl fmt::Display for ForwardFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "forward solve failed at sample {} (r2 = {:.6} m){}: {}",
            self.sample_index,
            self.r2_m,
            newton_part(&self.condition, self.iterations, self.residual_m),
            self.condition
        )
    }
}

impl std::error::Error for ForwardFailure {}
