//! What the global phase found, by either method (`multistart`'s runs through `from_multistart`, or
//! `swarm`): its best design point, that point's penalty cost, the best cost after each iteration or
//! start, and the evaluations it spent.

/// One iteration of the swarm (or one start of the multi-start): the best penalty cost so far and the
/// model evaluations spent so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlobalIterate {
    /// Swarm iteration (0: the initial population), or the start's index.
    pub iteration: u64,
    /// Model evaluations of the problem so far.
    pub evaluations: usize,
    /// Best penalty cost so far.
    pub best_cost: f64,
}

/// What the global phase found.
#[derive(Debug, Clone)]
pub struct GlobalPhase {
    /// The best point (design variables).
    pub best: Vec<f64>,
    /// Its penalty cost.
    pub best_cost: f64,
    /// The best cost after each iteration (swarm) or each start (multi-start).
    pub history: Vec<GlobalIterate>,
    /// Model evaluations the phase spent.
    pub evaluations: usize,
}
