//! The files of a run, stage by stage, as named byte buffers.

use super::RunError;
use crate::core::check::CheckOwner;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::io::output::OutputFile;
use crate::io::plot::render_svg;
use crate::render::charts::cam::cam_charts;
use crate::stages::analysis::KneeCams;
use crate::stages::cam::{points_csv, CamReport, CamStage, KneeCamReport};
use crate::stages::drive::DriveStage;
use crate::stages::trajectory::{fit_csv, hip_chart, FitSummary, HipTrajectories};

/// `value` as a JSON file, refused when a number in it is not finite ([`crate::io::output::finite`]).
pub(super) fn json<T: serde::Serialize>(what: &str, value: &T) -> Result<Vec<u8>, RunError> {
    let mut s = crate::io::output::json_document(what, value)?;
    s.push('\n');
    Ok(s.into_bytes())
}

/// `design.json`: the resolved design in SI units.
pub(super) fn design_files(design: &Design, out: &mut Vec<OutputFile>) -> Result<(), RunError> {
    out.push(OutputFile {
        name: "design.json".to_string(),
        bytes: json("design.json", design)?,
    });
    Ok(())
}

/// `hip_fit.json`, `hip_fit_<leg>.csv` and `hip_trajectory.svg`.
pub(super) fn trajectory_files(
    design: &Design,
    traj: &HipTrajectories,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Result<(), RunError> {
    let legs: Vec<FitSummary> = Leg::BOTH
        .iter()
        .map(|&l| FitSummary::of_leg(traj.leg(l)))
        .collect();
    out.push(OutputFile {
        name: "hip_fit.json".to_string(),
        bytes: json("hip_fit.json", &legs)?,
    });
    for leg in Leg::BOTH {
        let t = traj.leg(leg);
        out.push(OutputFile {
            name: format!("hip_fit_{}.csv", leg.name()),
            bytes: fit_csv(&t.fit, &t.samples_deg).into_bytes(),
        });
        summaries.push(format!(
            "hip fit, {} leg: {} harmonics {:?}, {} convention, N = {}, RMS error {:.4} deg, max error {:.4} deg at {:.1} % of the stride",
            leg.name(),
            t.fit.series.terms.len(),
            t.fit.series.harmonics(),
            t.fit.convention,
            t.fit.samples,
            t.fit.report.rms_error,
            t.fit.report.max_error,
            100.0 * t.fit.report.max_error_at
        ));
    }
    let chart = hip_chart(&format!("{}: hip trajectories", design.name), traj);
    out.push(OutputFile {
        name: "hip_trajectory.svg".to_string(),
        bytes: render_svg(&chart)?.into_bytes(),
    });
    Ok(())
}

/// `cam.json`, `cam_points_<leg>.csv` and the cam charts; with knee cams also their report inside
/// `cam.json`, `knee_cam_points_<leg>.csv` and the `knee_cam_*` charts.
pub(super) fn cam_files(
    design: &Design,
    stage: &CamStage,
    knee: Option<&KneeCams>,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Result<(), RunError> {
    let mut report = stage.report(&design.name);
    if let Some(knee) = knee {
        report = knee.joined_report(report);
    }
    out.push(OutputFile {
        name: "cam.json".into(),
        bytes: json("cam.json", &report)?,
    });
    joint_cam_files(design, stage, &report, out, summaries)?;
    match (knee.map(|k| &k.cams), &report.knee_cam) {
        (Some(Ok(knee_stage)), Some(KneeCamReport::Feasible(knee_report))) => {
            joint_cam_files(design, knee_stage, knee_report, out, summaries)?;
        }
        (Some(Err(infeasible)), _) => {
            summaries.push(format!("knee cam synthesis: INFEASIBLE: {infeasible}"));
        }
        _ => {}
    }
    Ok(())
}

/// One joint's cam files (points and charts per leg) and summary lines, from its stage and report.
fn joint_cam_files(
    design: &Design,
    stage: &CamStage,
    report: &CamReport,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Result<(), RunError> {
    let joint = stage.settings.joint;
    for (leg, summary) in stage.legs.iter().zip(&report.legs) {
        out.push(OutputFile {
            name: format!("{}cam_points_{}.csv", joint.file_prefix(), leg.leg.name()),
            bytes: points_csv(leg).into_bytes(),
        });
        for (name, svg) in cam_charts(
            &design.name,
            &stage.settings,
            leg,
            design.gait.toe_off_fraction,
        )? {
            out.push(OutputFile {
                name,
                bytes: svg.into_bytes(),
            });
        }
        let failed: Vec<&str> = summary
            .checks
            .iter()
            .filter(|c| !c.pass)
            .map(|c| c.id.as_str())
            .collect();
        summaries.push(format!(
            "{} cam, {} leg: r2 {:.3} .. {:.3} mm, cam outer radius {:.3} mm, |pressure angle| max {:.2} deg, transmission angle {:.2} .. {:.2} deg; {}",
            joint.name(),
            leg.leg.name(),
            1e3 * summary.r2_min_m,
            1e3 * summary.r2_max_m,
            1e3 * summary.cam_outer_radius_m,
            summary.pressure_angle_max_deg,
            summary.transmission_angle_min_deg,
            summary.transmission_angle_max_deg,
            if failed.is_empty() { "all kinematic checks pass".to_string() } else { format!("FAILED: {}", failed.join(", ")) }
        ));
    }
    if let Some(c) = &report.leg_comparison {
        let cam = |leg: Leg| match joint {
            Joint::Hip => format!("{} cam", leg.name()),
            joint => format!("{} {} cam", leg.name(), joint.name()),
        };
        summaries.push(format!(
            "{} vs {} turned half a revolution: largest r2 difference {:.4} mm ({})",
            cam(c.leg),
            cam(c.reference),
            1e3 * c.max_difference_m,
            if c.same_profile_turned_half {
                "one profile serves both legs"
            } else {
                "two different profiles"
            }
        ));
    }
    Ok(())
}

/// `strength.json` and a summary line per hip cam (by its rows' label, "left"), then per knee cam ("left
/// knee").
pub(super) fn drive_files(
    stage: &DriveStage,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Result<(), RunError> {
    out.push(OutputFile {
        name: "strength.json".into(),
        bytes: json("strength.json", stage)?,
    });
    let owners = [Joint::Hip, Joint::Knee].into_iter().flat_map(|joint| {
        let reports = stage.reports(joint).iter_in(Leg::BY_NAME);
        reports.map(move |(leg, r)| (CheckOwner::cam(leg, joint), r))
    });
    for (leg, r) in owners {
        let failed: Vec<String> = r
            .checks
            .iter()
            .filter(|c| !c.pass)
            .map(|c| match c.margin_percent() {
                Some(m) => format!("{} ({m:+.0} %)", c.id),
                None => c.id.clone(),
            })
            .collect();
        summaries.push(format!(
            "strength, {leg}: {} checks, {} not evaluated; {}",
            r.checks.len(),
            r.not_evaluated.len(),
            if failed.is_empty() {
                "all pass".to_string()
            } else {
                format!("FAILED: {}", failed.join(", "))
            }
        ));
    }
    Ok(())
}

/// The optimizer's report (`optimize.json`), its history (`optimize_history.csv`, `optimize_convergence.svg`)
/// and the optimized design file (`<name>_optimized.toml`), checked again in full. Returns the
/// optimizer's result and the re-check (for the report), and whether the optimizer found no feasible
/// design or the optimized design fails a check.
pub(super) fn optimize_files(
    design: &Design,
    analysis: &crate::stages::analysis::Analysis,
    spec: &crate::optimize::OptimizeSpec,
    source: &crate::design::DesignSource,
    overrides: &[crate::design::Override],
    out_dir: &std::path::Path,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Result<OptimizerResult, RunError> {
    use crate::optimize::recheck::write_and_recheck;
    use crate::optimize::roller::optimize_design;
    use crate::optimize::write::relocate_paths;
    use crate::optimize::Status;
    let optimized = optimize_design(design, analysis, spec, std::sync::Arc::new(|_| {}))?;
    let outcome = &optimized.outcome;
    let name = format!("{}_optimized", design.name);
    let (text, full) = write_and_recheck(design, analysis, source, overrides, &optimized)?;
    let report = crate::render::text::optimize::optimize_json(&optimized, &full, false);
    out.push(OutputFile {
        name: "optimize.json".into(),
        bytes: json("optimize.json", &report)?,
    });
    out.push(OutputFile {
        name: "optimize_history.csv".into(),
        bytes: crate::optimize::outcome::history_csv(outcome).into_bytes(),
    });
    out.push(OutputFile {
        name: "optimize_convergence.svg".into(),
        bytes: crate::io::plot::render_svg_stack(&crate::optimize::outcome::history_charts(
            outcome,
            &design.name,
        ))?
        .into_bytes(),
    });
    let file = format!("{name}.toml");
    out.push(OutputFile {
        bytes: relocate_paths(&text, &source.base_dir, &out_dir.join(&file))?.into_bytes(),
        name: file.clone(),
    });
    let infeasible = matches!(outcome.result, Status::Infeasible { .. });
    summaries.extend(crate::render::text::optimize::optimize_summary(
        &optimized, &full, &file,
    ));
    Ok(OptimizerResult {
        failed: infeasible || !full.passes,
        optimized,
        recheck: full,
    })
}

/// What the optimizer stage found: its result, the re-check of the optimized design, and whether that
/// counts as a failure of the run.
pub(super) struct OptimizerResult {
    /// The optimizer found no feasible design, or the optimized design fails a check.
    pub failed: bool,
    /// The optimizer's result (`optimize.json`'s outcome, rollers, notes).
    pub optimized: crate::optimize::roller::Optimized,
    /// The optimized design checked in full (`optimize.json`'s recheck).
    pub recheck: crate::optimize::recheck::Recheck,
}
