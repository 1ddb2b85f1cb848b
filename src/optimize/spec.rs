//! What to optimize and how (`OptimizeSpec`): the cam's joint, the variables and their bounds, the roller
//! and drive-part choices, the objective's terms and weights, and the global phase's method and seed;
//! from a design's `[optimize]` section, for the hip cam or the knee cam.

use super::joint;
use super::variables::{Bounded, VariableAccess};
use super::OptimizeError;
use crate::core::legs::Joint;
use crate::design::Design;
use crate::design::DesignVariable;
use crate::design::GlobalMethod;
use crate::design::ObjectiveTerm;
use serde::Serialize;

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
