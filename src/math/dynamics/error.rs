//! Why a walking model could not be built (bad input): a gait fit, the body table, the current PGO's
//! four-bar.

use crate::math::gait::GaitError;

/// Why the walking model could not be built (bad input).
#[derive(Debug, thiserror::Error)]
pub enum DynamicsError {
    /// A gait fit failed.
    #[error("gait: {0}")]
    Gait(#[from] GaitError),
    /// The body table or its scaling.
    #[error("{0}")]
    Body(#[from] super::body::BodyError),
    /// The current PGO's four-bar does not assemble (validation admits crank-rockers only).
    #[error("current PGO four-bar: {0}")]
    FourBar(#[from] crate::math::kinematics::AssemblyFailure),
    /// No four-bar could be synthesized for the design's hip (give `[pgo]`'s four-bar).
    #[error("current PGO four-bar for this hip fit (give pgo.four-bar-ground, -crank, -coupler, -rocker and -zero): {0}")]
    Synthesis(#[from] super::current_pgo::SynthesisError),
}
