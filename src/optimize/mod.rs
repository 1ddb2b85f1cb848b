//! Link-length optimizer: the smallest cam (or the least follower force, or the smallest pressure
//! angle, or a weighted sum) that meets every kinematic and strength constraint.
//!
//! Method (docs/optimize.md): a seeded global phase, by default the multi-start of the local method from
//! the starting design and screened Halton points in parallel (`multistart`), or argmin's particle swarm
//! on an exact-penalty cost followed by the local method (`global`); the local method is a trust-region
//! SQP method with exact first derivatives, damped BFGS and a dual active-set QP subproblem (`sqp`),
//! converging to a KKT point; the result reports its feasibility and optimality residuals. Neighbouring
//! problems (a Pareto front's points, the later rollers of a roller choice) start from a neighbour's
//! optimum instead (`continuation`). The problem (`problem`, `evaluate`) uses the closed form of
//! the vector loop at the design's samples; the optimized design is then re-checked by the full synthesis.

pub mod continuation;
pub mod drive_parts;
pub mod evaluate;
pub mod global;
pub mod joint;
pub mod limits;
pub mod multistart;
pub mod pareto;
pub mod phase_one;
pub mod problem;
pub mod recheck;
pub mod report;
pub mod roller;
pub mod samples;
pub mod sqp;
pub mod variables;
pub mod write;

#[cfg(test)]
mod derivatives_tests;
#[cfg(test)]
mod knee_tests;

pub use evaluate::{ContactLimit, Group, LoadLimits};
pub use limits::{limits_from_checks, limits_of};
pub use report::{CandidateReport, OptimizeOutcome, Status};
pub use variables::{Bounded, VariableAccess};

use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::design::DesignVariable;
use crate::design::GlobalMethod;
use crate::design::ObjectiveTerm;
use crate::stages::cam::stride_fractions;
use problem::CamProblem;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// What to optimize and how.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizeSpec {
    /// The joint whose cam is optimized (module `joint`); the other cam is held as the design has it.
    pub joint: Joint,
    /// The variables and their bounds.
    pub variables: Vec<Bounded>,
    /// Choose the roller follower from the catalog too (module `roller`).
    pub choose_roller: bool,
    /// Drive parts chosen from their catalogs (module `drive_parts`).
    pub drive_parts: Vec<crate::stages::drive::parts::PartRole>,
    /// Objective terms with weights (one term with weight 1 for a plain objective).
    pub terms: Vec<(ObjectiveTerm, f64)>,
    /// Seed of the global phase.
    pub seed: u64,
    /// The global phase's method.
    pub global: GlobalMethod,
    /// Multi-start: low-discrepancy starts besides the starting design.
    pub starts: usize,
    /// Particles of the swarm.
    pub particles: usize,
    /// Iterations of the swarm.
    pub iterations: u64,
}

/// Progress of a run, for a progress bar.
#[derive(Debug, Clone, Copy)]
pub enum Progress {
    /// The swarm finished an iteration.
    Global {
        /// Iteration number.
        iteration: u64,
        /// Of how many.
        of: u64,
        /// Best penalty cost so far.
        best_cost: f64,
    },
    /// The local phase took an iteration.
    Local {
        /// Which start (0: swarm's best, 1: the starting design).
        start: usize,
    },
    /// With the roller chosen from the catalog: one candidate roller's optimization finished.
    Roller {
        /// Candidates finished.
        done: usize,
        /// Of how many.
        of: usize,
    },
}

/// Why the optimizer could not run (bad input).
#[derive(Debug, thiserror::Error)]
pub enum OptimizeError {
    /// The gait stage failed.
    #[error(transparent)]
    Gait(#[from] crate::math::gait::GaitError),
    /// The global phase failed.
    #[error("{0}")]
    Global(String),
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

/// Typical size of each term, used to scale when the starting design does not assemble.
pub(crate) fn nominal_scale(t: ObjectiveTerm) -> f64 {
    match t {
        ObjectiveTerm::CamSize => 0.1,
        ObjectiveTerm::FollowerForce => 1e4,
        ObjectiveTerm::PressureAngle => 0.5,
    }
}

impl OptimizeSpec {
    /// The specification of a design's `[optimize]` section.
    pub fn from_design(d: &Design) -> Self {
        let o = &d.optimize;
        OptimizeSpec {
            joint: Joint::Hip,
            variables: o
                .variables
                .iter()
                .map(|v| Bounded {
                    variable: v.variable,
                    lower: v.lower,
                    upper: v.upper,
                })
                .collect(),
            choose_roller: o.choose_roller,
            drive_parts: [
                (
                    o.choose_foot_release_motor,
                    crate::stages::drive::parts::PartRole::FootReleaseMotor,
                ),
                (
                    o.choose_worm_set,
                    crate::stages::drive::parts::PartRole::WormSet,
                ),
                (
                    o.choose_hip_motor,
                    crate::stages::drive::parts::PartRole::HipMotor,
                ),
            ]
            .into_iter()
            .filter_map(|(on, role)| on.then_some(role))
            .collect(),
            terms: o.objective.clone(),
            seed: o.seed,
            global: o.global,
            starts: o.starts,
            particles: o.particles,
            iterations: o.iterations,
        }
    }

    /// The specification of a design's `[optimize]` section for the cam of `joint`. For the hip cam it is
    /// [`OptimizeSpec::from_design`]. For the knee cam the same variables, objective and method, each
    /// variable bounded by the default rule about the knee cam's own value
    /// (`DesignVariable::default_bounds`: a link length 0.6 to 1.6 times it, the guide offset +-25 mm,
    /// the crank offset +-30 deg); bounds the file gives (`[optimize.bounds]`) are the hip cam's
    /// absolute values and bound the hip cam alone ([`OptimizeSpec::hip_bounds_given`]). `Err` when the
    /// design has no cam of `joint`.
    pub fn for_joint(d: &Design, joint: Joint) -> Result<Self, OptimizeError> {
        let mut spec = Self::from_design(d);
        spec.joint = joint;
        if joint == Joint::Hip {
            return Ok(spec);
        }
        let base = joint::cam_settings(d, joint)?;
        for b in &mut spec.variables {
            (b.lower, b.upper) = b.variable.default_bounds(b.variable.get(&base));
        }
        Ok(spec)
    }

    /// The variables whose bounds the design file gives (`[optimize.bounds]`): the hip cam's, which a
    /// knee optimization does not apply.
    pub fn hip_bounds_given(d: &Design) -> Vec<DesignVariable> {
        d.optimize
            .variables
            .iter()
            .filter(|v| v.given)
            .map(|v| v.variable)
            .collect()
    }
}

/// The problem of the design's cam of `spec.joint` and the starting point's normalised coordinates
/// (clamped to the bounds), as `optimize` builds it (public for the benchmark); `traj`: that joint's
/// trajectories (`joint::trajectories`). `Err` when the design has no cam of that joint.
pub fn build_problem(
    design: &Design,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    traj: &crate::stages::trajectory::JointTrajectories,
) -> Result<(CamProblem, Vec<f64>), OptimizeError> {
    let base = joint::cam_settings(design, spec.joint)?;
    // t = 1 repeats t = 0 in a closed sampling: one constraint row per distinct phase.
    let ts: Vec<f64> = stride_fractions(&base)
        .into_iter()
        .filter(|&t| t < 1.0)
        .collect();
    let legs = [traj.leg(Leg::Right), traj.leg(Leg::Left)];
    let mut problem = CamProblem {
        base: base.clone(),
        vars: spec.variables.clone(),
        samples: samples::Samples::new(&legs, &ts, limits),
        limits: limits.clone(),
        terms: spec.terms.clone(),
        scales: spec.terms.iter().map(|(t, _)| nominal_scale(*t)).collect(),
        evaluations: Arc::new(AtomicUsize::new(0)),
    };
    let xi0: Vec<f64> = spec
        .variables
        .iter()
        .map(|b| b.normalised(b.variable.get(&base)).clamp(0.0, 1.0))
        .collect();
    if let Ok(ev) = problem.evaluate_design(&xi0) {
        problem.scales = (0..spec.terms.len())
            .map(|j| ev.peak(j).abs().max(f64::MIN_POSITIVE))
            .collect();
    }
    Ok((problem, xi0))
}

/// The report of a design as it stands (its variables, objective terms and constraint groups) under
/// `limits`, without optimizing (`traj`: the trajectories of `spec.joint`, from its analysis).
pub fn evaluate_start(
    design: &Design,
    traj: &crate::stages::trajectory::JointTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
) -> Result<CandidateReport, OptimizeError> {
    let (problem, xi0) = build_problem(design, spec, limits, traj)?;
    Ok(report::candidate(&problem, &xi0))
}

/// A specification the optimizer can run: at least one variable and one objective term.
pub(crate) fn check_spec(spec: &OptimizeSpec) -> Result<(), OptimizeError> {
    if spec.variables.is_empty() || spec.terms.is_empty() {
        return Err(OptimizeError::Spec(
            "needs at least one variable and one objective term".into(),
        ));
    }
    Ok(())
}

/// The SQP method's settings, validated.
pub(crate) fn sqp_settings() -> Result<sqp::SqpSettings, OptimizeError> {
    let settings = sqp::SqpSettings::default();
    settings
        .validate()
        .map_err(|e| OptimizeError::Spec(format!("SQP settings: {e}")))?;
    Ok(settings)
}

/// The outcome of local runs from several starts (the multi-start's, or a continuation's): the best
/// feasible run is the optimum and the others are the global phase (`global::from_multistart`), reported
/// with `spec`'s global method; `progress` hears which start was chosen.
pub(crate) fn outcome_of_runs(
    problem: &CamProblem,
    design: &Design,
    spec: &OptimizeSpec,
    xi0: &[f64],
    runs: Vec<multistart::StartRun>,
    tol: f64,
    progress: &(dyn Fn(Progress) + Send + Sync),
) -> Result<OptimizeOutcome, OptimizeError> {
    let (mut global, chosen) = global::from_multistart(problem, xi0, runs, tol);
    global.method = spec.global;
    if let Some((k, _, _)) = &chosen {
        progress(Progress::Local { start: *k });
    }
    let global_evaluations = global.evaluations;
    let evaluations = problem.evaluations.load(Ordering::Relaxed);
    report::build(
        problem,
        design,
        spec,
        xi0,
        &global,
        global_evaluations,
        chosen.into_iter().collect(),
        evaluations,
        tol,
    )
}

/// Runs the optimizer on the design's cam of `spec.joint` (`traj`: that joint's trajectories, from the
/// design's analysis: `joint::trajectories`).
pub fn optimize(
    design: &Design,
    traj: &crate::stages::trajectory::JointTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<OptimizeOutcome, OptimizeError> {
    check_spec(spec)?;
    let (problem, xi0) = build_problem(design, spec, limits, traj)?;
    let settings = sqp_settings()?;
    let tol = settings.feasibility_tol * 1e3;
    if spec.global == GlobalMethod::Multistart {
        let runs = multistart::multistart(
            &problem,
            &xi0,
            spec.seed,
            spec.starts,
            &settings,
            progress.clone(),
        );
        return outcome_of_runs(&problem, design, spec, &xi0, runs, tol, &*progress);
    }

    let swarm = global::particle_swarm(
        &problem,
        spec.seed,
        spec.particles,
        spec.iterations,
        progress.clone(),
    )
    .map_err(OptimizeError::Global)?;
    let xi_global = swarm.best.clone();
    let global_evaluations = problem.evaluations.load(Ordering::Relaxed);

    // The starting design's scaled objective when it is feasible: the optimum may not be worse.
    let start_objective = problem
        .evaluate_design(&xi0)
        .ok()
        .filter(|ev| {
            ev.g.iter()
                .all(|g| *g <= crate::core::tolerance::CONSTRAINT_SATISFIED)
        })
        .map(|ev| problem.objective(&ev));
    // (start index, the problem's evaluation count when the run began, the run)
    let mut runs: Vec<(usize, usize, sqp::SqpResult)> = Vec::new();
    for (k, start) in [xi_global.clone(), xi0.clone()].into_iter().enumerate() {
        // The second start, the design itself, is needed only when the first run did not end at a
        // feasible KKT point at least as good as the starting design.
        if let Some((_, _, first)) = runs.first() {
            let settled = first.stop == sqp::SqpStop::Converged
                && first.infeasibility <= tol
                && start_objective.is_none_or(|f0| {
                    first.objective <= f0 + crate::core::tolerance::OBJECTIVE_NO_WORSE
                });
            if settled {
                break;
            }
        }
        // A start that does not assemble goes through phase one first.
        let before = problem.evaluations.load(Ordering::Relaxed);
        let Some(r) = multistart::run_from(&problem, k, &start, &settings).local else {
            continue;
        };
        progress(Progress::Local { start: k });
        runs.push((k, before, r));
    }
    // Best: feasible with the least objective; otherwise the least infeasible.
    runs.sort_by(|a, b| {
        let fa = a.2.infeasibility <= tol;
        let fb = b.2.infeasibility <= tol;
        fb.cmp(&fa).then(if fa && fb {
            a.2.objective.total_cmp(&b.2.objective)
        } else {
            a.2.infeasibility.total_cmp(&b.2.infeasibility)
        })
    });
    let evaluations = problem.evaluations.load(Ordering::Relaxed);
    report::build(
        &problem,
        design,
        spec,
        &xi0,
        &swarm,
        global_evaluations,
        runs,
        evaluations,
        tol,
    )
}
