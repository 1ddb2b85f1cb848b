//! What an SQP run returns: the final point with its KKT residuals, why it stopped, and one record per
//! iteration.

/// Why the SQP method stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SqpStop {
    /// The KKT conditions hold within tolerance.
    Converged,
    /// The trust region shrank below round-off without progress.
    StepTooSmall,
    /// The iteration cap was reached.
    MaxIterations,
    /// The model is undefined at the start point.
    UndefinedStart,
    /// The quadratic subproblem could not be solved.
    SubproblemFailed,
}

/// One iteration's record.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SqpIterate {
    /// Iteration number.
    pub iteration: usize,
    /// Objective value.
    pub objective: f64,
    /// Largest constraint violation max(0, g).
    pub infeasibility: f64,
    /// Trust radius after the iteration.
    pub radius: f64,
    /// Stationarity residual.
    pub stationarity: f64,
    /// Problem evaluations of this run so far.
    pub evaluations: usize,
}

/// The SQP result.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SqpResult {
    /// The final point.
    pub x: Vec<f64>,
    /// Objective there.
    pub objective: f64,
    /// Constraint values there.
    #[serde(skip)]
    pub constraints: Vec<f64>,
    /// Multipliers of the constraints.
    #[serde(skip)]
    pub multipliers: Vec<f64>,
    /// |grad f + J' lambda|_inf, projected on the bounds.
    pub stationarity: f64,
    /// max(0, g_i).
    pub infeasibility: f64,
    /// max |lambda_i g_i|.
    pub complementarity: f64,
    /// Why it stopped.
    pub stop: SqpStop,
    /// Iterations taken.
    pub iterations: usize,
    /// Problem evaluations used.
    pub evaluations: usize,
    /// The history.
    pub history: Vec<SqpIterate>,
}

impl SqpResult {
    /// The result when the model is undefined at the (clamped) start point `x`, after one evaluation.
    pub(super) fn undefined_start(x: Vec<f64>) -> Self {
        SqpResult {
            x,
            objective: f64::NAN,
            constraints: Vec::new(),
            multipliers: Vec::new(),
            stationarity: f64::NAN,
            infeasibility: f64::NAN,
            complementarity: f64::NAN,
            stop: SqpStop::UndefinedStart,
            iterations: 0,
            evaluations: 1,
            history: Vec::new(),
        }
    }
}
