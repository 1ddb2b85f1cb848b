//! The optimized design checked again in full, as `gaitcam check --strict` checks it: the Newton synthesis
//! of both cams with every kinematic check, then every strength and drive check. A failure that the
//! starting design shows with the same value is marked *unchanged*: it does not depend on the
//! optimizer's variables (the foot-release motor, say), so no choice of them can mend it.

use crate::core::check::Check;
use crate::design::Design;
use crate::stages::analysis::{Analysis, CheckRow};
use serde::Serialize;

/// One failing check of the optimized design.
#[derive(Debug, Clone, Serialize)]
pub struct RecheckFailure {
    /// Leg (`left`, `right`).
    pub leg: String,
    /// `kinematic` (module cam) or `strength` (module strength).
    pub kind: &'static str,
    /// The check.
    pub check: Check,
    /// The starting design fails it with the same value: not changed by the optimizer's variables.
    pub unchanged_from_start: bool,
}

/// The full re-check.
#[derive(Debug, Clone, Serialize)]
pub struct Recheck {
    /// Every check passes (what `gaitcam check --strict` requires).
    pub passes: bool,
    /// Why the cams could not be synthesized, if so.
    pub infeasible: Option<String>,
    /// Every failing check.
    pub failures: Vec<RecheckFailure>,
    /// Why the cams could not be synthesized, in a few words (`cam::Infeasible::cause`; `infeasible`
    /// is the full diagnostic), for a headline beside figures that are then not a cam's.
    #[serde(skip)]
    pub infeasible_cause: Option<String>,
}

/// Every check row of the analysis `a`, or why its cams cannot be made: (the full diagnostic, the cause in a few
/// words).
fn all_checks(
    a: Result<Analysis, crate::stages::analysis::AnalysisError>,
) -> Result<Vec<CheckRow>, (String, String)> {
    let a = a.map_err(|e| (e.to_string(), e.to_string()))?;
    let cause = super::joint::cams_not_made(&a, crate::core::legs::Joint::Hip).or_else(|| {
        super::joint::cams_not_made(&a, crate::core::legs::Joint::Knee)
            .map(|c| format!("knee cam: {c}"))
    });
    a.check_rows().map_err(|e| (e.clone(), cause.unwrap_or(e)))
}

/// Checks `optimized` in full and compares its failures with the starting design's analysis `start`.
pub fn recheck(start: &Analysis, optimized: &Design) -> Recheck {
    recheck_of(start, all_checks(Analysis::full(optimized)))
}

/// [`recheck`] under the starting design's trajectories and walk: for a design that differs from the
/// start only in its cams' links and roller (a Pareto point), whose walk is the start's (the walking
/// model reads no cam, roller or follower field), so the walk is not simulated again.
pub fn recheck_under_start_loads(start: &Analysis, optimized: &Design) -> Recheck {
    recheck_of(
        start,
        all_checks(Analysis::with_loads(
            optimized,
            &crate::stages::analysis::Scope::full(),
            start.trajectories.clone(),
            start.loads.clone(),
        )),
    )
}

fn recheck_of(start: &Analysis, rows: Result<Vec<CheckRow>, (String, String)>) -> Recheck {
    let rows = match rows {
        Ok(r) => r,
        Err((e, cause)) => {
            return Recheck {
                passes: false,
                infeasible: Some(e),
                failures: Vec::new(),
                infeasible_cause: Some(cause),
            }
        }
    };
    let before = start.check_rows().unwrap_or_default();
    let failures: Vec<RecheckFailure> = rows
        .into_iter()
        .filter(|(_, _, c)| !c.pass)
        .map(|(leg, kind, check)| {
            let unchanged_from_start = before.iter().any(|(l, _, b)| {
                *l == leg
                    && b.id == check.id
                    && !b.pass
                    && (b.value - check.value).abs()
                        <= crate::core::tolerance::UNCHANGED_RELATIVE
                            * check.value.abs().max(f64::MIN_POSITIVE)
            });
            RecheckFailure {
                leg,
                kind,
                check,
                unchanged_from_start,
            }
        })
        .collect();
    Recheck {
        passes: failures.is_empty(),
        infeasible: None,
        failures,
        infeasible_cause: None,
    }
}

/// Why the optimized design could not be written or loaded again.
#[derive(Debug, thiserror::Error)]
pub enum RecheckError {
    /// The design text could not be rewritten.
    #[error(transparent)]
    Write(#[from] super::write::WriteDesignError),
    /// The rewritten design does not load (a bug in the writer).
    #[error("the optimized design does not load: {0}")]
    Reload(#[from] crate::design::DesignError),
}

/// The optimized design file's text (as read from `source`'s folder; relocate its paths with
/// `write::relocate_paths` before writing it elsewhere), and its full re-check against `start`: the
/// text is loaded again exactly as every command loads a design file.
pub fn write_and_recheck(
    start: &Design,
    analysis: &Analysis,
    source: &crate::design::DesignSource,
    overrides: &[crate::design::Override],
    optimized: &super::roller::Optimized,
) -> Result<(String, Recheck), RecheckError> {
    let text = super::write::optimized_design_text(
        &source.text,
        overrides,
        &optimized.outcome,
        optimized.rollers.iter().find(|r| r.chosen),
        &optimized.parts,
        optimized.evaluations,
        &format!("{}_optimized", start.name),
    )?;
    let reloaded = crate::design::load_design(
        &crate::design::DesignSource {
            name: format!("{} (optimized)", source.name),
            base_dir: source.base_dir.clone(),
            text: text.clone(),
        },
        &[],
    )?;
    Ok((text, recheck(analysis, &reloaded)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    /// The reference design against itself: every failure is unchanged; against another crank length, the
    /// linkage-dependent failures are changed and the foot-release motor is not.
    #[test]
    fn unchanged_failures_are_the_ones_the_variables_do_not_reach() {
        let start = load_design(&DesignSource::builtin(), &[]).unwrap();
        let analysis = Analysis::full(&start).unwrap();
        let same = recheck(&analysis, &start);
        assert!(!same.passes);
        assert!(same.failures.iter().all(|f| f.unchanged_from_start));
        let ids: Vec<&str> = same.failures.iter().map(|f| f.check.id.as_str()).collect();
        for id in [
            "pressure_angle",
            "follower.diameter",
            "motor.foot_release.starting_torque",
        ] {
            assert!(ids.contains(&id), "{id} in {ids:?}");
        }
        let other = load_design(
            &DesignSource::builtin(),
            &["hip-cam.r4=2.7 in".parse().unwrap()],
        )
        .unwrap();
        let moved = recheck(&analysis, &other);
        for f in &moved.failures {
            match f.check.id.as_str() {
                "motor.foot_release.starting_torque" | "follower.diameter" => {
                    assert!(f.unchanged_from_start, "{}", f.check.id)
                }
                "pressure_angle" | "contact.simulated_force" => {
                    assert!(!f.unchanged_from_start, "{}", f.check.id)
                }
                _ => {}
            }
        }
    }
}
