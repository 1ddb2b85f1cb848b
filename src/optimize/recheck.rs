//! The optimized design checked again in full, as `gaitcam check --strict` checks it: the Newton synthesis
//! of both cams with every kinematic check, then every strength and drive check. A failure that the
//! starting design shows with the same value is marked *unchanged*: it does not depend on the
//! optimizer's variables (the foot-release motor, say), so no choice of them can mend it.

use crate::core::check::{Check, CheckKey, CheckRow};
use crate::design::Design;
use crate::stages::analysis::Analysis;
use serde::Serialize;

/// One failing check of the optimized design.
#[derive(Debug, Clone, Serialize)]
pub struct RecheckFailure {
    /// Whose check and what kind (serialised as `leg`: `left`, `right knee`, `both`; and `kind`:
    /// `kinematic` or `strength`).
    #[serde(flatten)]
    pub key: CheckKey,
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
    if let Some(e) = a.cams_not_made() {
        let cause = super::joint::cams_not_made(&a, crate::core::legs::Joint::Hip).or_else(|| {
            super::joint::cams_not_made(&a, crate::core::legs::Joint::Knee)
                .map(|c| format!("knee cam: {c}"))
        });
        return Err((e.clone(), cause.unwrap_or(e)));
    }
    Ok(a.checks())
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
    // The start's rows, when its cams could be made (else no failure is the start's).
    let before = match start.cams_not_made() {
        None => start.checks(),
        Some(_) => Vec::new(),
    };
    let failures: Vec<RecheckFailure> = rows
        .into_iter()
        .filter(|r| !r.check.pass)
        .map(|row| {
            let unchanged_from_start = before.iter().any(|b| {
                b.same_check(&row)
                    && !b.check.pass
                    && (b.check.value - row.check.value).abs()
                        <= crate::core::tolerance::UNCHANGED_RELATIVE
                            * row.check.value.abs().max(f64::MIN_POSITIVE)
            });
            RecheckFailure {
                key: row.key,
                check: row.check,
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

    /// Issue 26: the re-check enumerated the rows under (leg name, id) strings. It reads the analysis'
    /// rows (`Analysis::checks`): a design re-checked against itself fails exactly its failing rows,
    /// under the same keys, in the same order, every one unchanged; on a knee design too.
    #[test]
    fn the_recheck_reads_the_analysis_rows() {
        let knee = DesignSource {
            name: "knee_release.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/knee_release.toml"
            ))
            .into(),
        };
        for source in [DesignSource::builtin(), knee] {
            let design = load_design(&source, &[]).unwrap();
            let analysis = Analysis::full(&design).unwrap();
            let again = recheck(&analysis, &design);
            let failing: Vec<(CheckKey, String)> = analysis
                .checks()
                .into_iter()
                .filter(|r| !r.check.pass)
                .map(|r| (r.key, r.check.id))
                .collect();
            let got: Vec<(CheckKey, String)> = again
                .failures
                .iter()
                .map(|f| (f.key, f.check.id.clone()))
                .collect();
            assert!(!failing.is_empty());
            assert_eq!(got, failing);
            assert!(again.failures.iter().all(|f| f.unchanged_from_start));
            assert_eq!(again.passes, analysis.all_pass());
        }
    }
}
