//! Why the optimizer could not run: bad input or an internal failure (an infeasible design is an
//! outcome, `Status::Infeasible`, not an error).

/// Why the optimizer could not run (bad input).
#[derive(Debug, thiserror::Error)]
pub enum OptimizeError {
    /// The gait stage failed.
    #[error(transparent)]
    Gait(#[from] crate::math::gait::GaitError),
    /// The global phase failed (the swarm, an internal failure).
    #[error(transparent)]
    Global(#[from] crate::solve::swarm::SwarmError),
    /// A drive part could not be rated (bad input).
    #[error(transparent)]
    Strength(#[from] crate::math::strength::StrengthError),
    /// The specification is unusable.
    #[error("optimize: {0}")]
    Spec(String),
    /// The walking model could not be built.
    #[error("walking dynamics: {0}")]
    Dynamics(#[from] crate::math::dynamics::DynamicsError),
}

impl From<crate::stages::analysis::AnalysisError> for OptimizeError {
    fn from(e: crate::stages::analysis::AnalysisError) -> Self {
        match e {
            crate::stages::analysis::AnalysisError::Gait(e) => OptimizeError::Gait(e),
            crate::stages::analysis::AnalysisError::Strength(e) => OptimizeError::Strength(e),
            crate::stages::analysis::AnalysisError::Dynamics(e) => OptimizeError::Dynamics(e),
        }
    }
}
