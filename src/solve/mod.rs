//! Solvers, generic over the problem (layer `solve`: above `math`, below `design`; it imports only
//! `core`). The problem's side is two small traits: `sqp::SmoothProblem`, the SQP method's form
//! (objective and constraints, with exact first derivatives where the problem has them), and
//! `problem::GlobalProblem`, what the global phase adds (the design variables' box, a penalty cost, the lift of
//! a design point to the SQP form, restoration rows). The cam problem that implements them, and its
//! workflow, are `optimize`'s.
//!
//! - `sqp`: a trust-region SQP method (Sl1QP) with a dual active-set QP subproblem (Goldfarb-Idnani),
//!   clarabel for the elastic case, damped BFGS, KKT residuals;
//! - `multistart`: the local method from the starting point and from screened Halton points, in
//!   parallel; the best feasible run and the others as the global phase (`from_multistart`);
//! - `swarm`: argmin's particle swarm on the penalty cost, then the local method;
//! - `phase_one`: a start where the model is undefined moved to one where it is defined;
//! - `global`: what the global phase found (either method).
//!
//! Randomness is seeded: ChaCha12 (rand_chacha) from `seed_from_u64`.

pub mod global;
pub mod multistart;
pub mod phase_one;
pub mod problem;
pub mod sqp;
pub mod swarm;

#[cfg(test)]
mod tests;
