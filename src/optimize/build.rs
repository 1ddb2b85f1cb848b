//! The cam problem of a design (`build_problem`): its variables, samples, limits and objective terms,
//! scaled by the starting design's values, and the starting point; and the starting design's report
//! under the same problem (`evaluate_start`).

use super::outcome::{self, CandidateReport};
use super::problem::CamProblem;
use super::samples;
use super::variables::VariableAccess;
use super::{joint, LoadLimits, OptimizeError, OptimizeSpec};
use crate::core::legs::Leg;
use crate::design::Design;
use crate::design::ObjectiveTerm;
use crate::stages::cam::stride_fractions;
use std::sync::atomic::AtomicUsize;
use std::sync::Arc;

/// Typical size of each term, used to scale when the starting design does not assemble.
pub(crate) fn nominal_scale(t: ObjectiveTerm) -> f64 {
    match t {
        ObjectiveTerm::CamSize => 0.1,
        ObjectiveTerm::FollowerForce => 1e4,
        ObjectiveTerm::PressureAngle => 0.5,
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
    Ok(outcome::candidate(&problem, &xi0))
}
