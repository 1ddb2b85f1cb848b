//! A trust-region SQP method (Sl1QP, Fletcher, *Practical Methods of Optimization*, ch. 12.4) for
//! smooth problems
//!
//! ```text
//! minimise f(x)  subject to  g_i(x) <= 0,  lo <= x <= hi
//! ```
//!
//! Each iteration solves the quadratic subproblem (by Goldfarb and Idnani's dual active-set method, or
//! clarabel for the elastic case: `subproblem`):
//!
//! ```text
//! minimise  grad f' d + 1/2 d' B d + nu sum s_i
//! subject to g + J d <= s,  s >= 0,  |d|_inf <= Delta,  lo <= x + d <= hi
//! ```
//!
//! (elastic slacks s keep it feasible when the linearised constraints are not), accepts the step when the
//! exact penalty phi(x) = f + nu sum max(0, g_i) decreases by more than a tenth of the predicted decrease
//! (`SqpSettings::accept_ratio`), adapts the trust radius Delta, and takes B from the damped BFGS
//! update of the Lagrangian's Hessian (or by finite differences, convexified), with the subproblem's
//! multipliers. Gradients are the problem's exact ones where it has them, else central finite
//! differences, evaluated in parallel. The result carries the KKT residuals: stationarity
//! |grad f + J' lambda| (projected on the bounds), feasibility max(0, g) and complementarity
//! max |lambda_i g_i|.
//!
//! `solve` runs the iterations of `Sqp`, each in named steps: the Hessian model at a new point or new
//! multipliers (`linearization`), the subproblem with the penalty weight raised while it pays for slack
//! at a feasible point (`subproblem`), the KKT test (`kkt`), then the step: predicted decrease, trial
//! point with a second-order correction, acceptance and the trust radius (`trust_region`). The
//! constants of the trust region and of the penalty are `SqpSettings` fields (`settings`).
//!
//! Files: `method` (`solve` and the iteration), `result` (what a run returns), `settings` (validated
//! constants), and the iteration's steps: `linearization` (values, derivatives, the Hessian model),
//! `subproblem` with its two QP solvers (`dual_qp`: Goldfarb-Idnani; `elastic_qp`: clarabel), `kkt`,
//! `trust_region`; the problem's side, `problem` (`SmoothProblem`, `FirstOrder`). It imports nothing
//! of `solve` but itself.

mod dual_qp;
mod elastic_qp;
mod kkt;
mod linearization;
mod method;
mod problem;
mod result;
mod settings;
mod subproblem;
mod trust_region;

#[cfg(test)]
mod tests;

pub use method::solve;
pub use problem::{FirstOrder, SmoothProblem};
pub use result::{SqpIterate, SqpResult, SqpStop};
pub use settings::{HessianModel, SqpSettings, SqpSettingsError};
