//! Link-length optimizer: the smallest cam (or the least follower force, or the smallest pressure
//! angle, or a weighted sum) that meets every kinematic and strength constraint.
//!
//! Method (docs/optimize.md): the cam problem (`problem`, `evaluate`, `samples`, built by `build`)
//! uses the closed form of the vector loop at the design's samples, and implements the solvers' traits
//! (`problem`: the SQP form, `solve::sqp::SmoothProblem`; `search`: what the global phase reads,
//! `solve::problem::GlobalProblem`); the solvers are
//! `solve`'s, generic over the problem: a seeded global phase, by default the multi-start of the
//! local method from the starting design and screened Halton points in parallel
//! (`solve::multistart`), or argmin's particle swarm on an exact-penalty cost followed by the local
//! method (`solve::swarm`); the local method is a trust-region SQP method with exact first
//! derivatives, damped BFGS and a dual active-set QP subproblem (`solve::sqp`), converging to a KKT
//! point; the result reports its feasibility and optimality residuals (`outcome`). `run` runs them on
//! a design's cam. Neighbouring problems (a Pareto front's points, the later rollers of a roller
//! choice) start from a neighbour's optimum instead (`continuation`). The optimized design is then
//! re-checked by the full synthesis (`recheck`).
//!
//! The workflow around the problem: what to optimize (`spec`), the limits from the starting design's
//! checks (`limits`), the roller (`roller`) and drive parts (`drive_parts`) chosen from their
//! catalogs, the Pareto front (`pareto`), the hip cam or the knee cam (`joint`), the optimized design
//! file (`write`), its text (`text`), and why it could not run (`error`).

mod build;
pub mod continuation;
pub mod drive_parts;
mod error;
pub mod evaluate;
pub mod joint;
pub mod limits;
pub mod outcome;
pub mod pareto;
pub mod problem;
pub mod recheck;
pub mod roller;
mod run;
pub mod samples;
pub mod search;
mod spec;
pub mod variables;
pub mod write;

#[cfg(test)]
mod derivatives_tests;
#[cfg(test)]
mod knee_tests;

pub use build::{build_problem, evaluate_start};
pub use error::OptimizeError;
pub use evaluate::{ContactLimit, Group, LoadLimits};
pub use limits::{limits_from_checks, limits_of};
pub use outcome::{CandidateReport, OptimizeOutcome, Status};
pub use run::{optimize, Progress};
pub use spec::OptimizeSpec;
pub use variables::{Bounded, VariableAccess};

pub(crate) use build::nominal_scale;
pub(crate) use run::{check_spec, outcome_of_runs, sqp_settings};
