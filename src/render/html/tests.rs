use super::*;
use crate::core::check::Check;
use crate::io::output::OutputFile;
use crate::stages::analysis::Analysis;

#[test]
fn a_failed_check_shows_its_value_limit_unit_margin_and_hint() {
    let c = Check::at_most("pressure_angle", 34.1785, 30.0, "deg");
    let line = CheckLine::new("right", "kinematic", &c);
    assert_eq!(line.value, "34.18");
    assert_eq!(line.limit, "<= 30.00");
    assert_eq!(line.unit, "deg");
    assert_eq!(line.margin, "-13.9 %");
    assert!(!line.pass);
    assert!(line.hint.contains("optimizer"), "{}", line.hint);
}

#[test]
fn strength_units_are_shown_for_people() {
    let c = Check::at_least("follower.diameter", 0.01524, 0.0347, "m");
    let line = CheckLine::new("left", "strength", &c);
    assert_eq!(
        (line.value.as_str(), line.limit.as_str(), line.unit.as_str()),
        ("15.240", ">= 34.700", "mm")
    );
    let c = Check::at_most("contact.inner_flank", 1.5e9, 2.0e9, "Pa");
    assert_eq!(CheckLine::new("left", "strength", &c).unit, "MPa");
}

#[test]
fn no_hint_where_no_remedy_is_obvious() {
    assert_eq!(what_to_change("newton_closed_form_agreement"), None);
    assert!(what_to_change("motor.foot_release.starting_torque").is_some());
}

/// The built-in design's report: every failed check of the analysis is on the first screen (before the
/// first section), the SVG charts are inline and nothing is fetched from the network.
#[test]
fn the_report_of_the_builtin_design_lists_every_failed_check_first() {
    let source = crate::design::DesignSource::builtin();
    let design = crate::design::load_design(&source, &[]).unwrap();
    let analysis = Analysis::full(&design).unwrap();
    let chart = "<svg width=\"10\" height=\"10\" xmlns=\"http://www.w3.org/2000/svg\"></svg>";
    let files = vec![OutputFile {
        name: "hip_trajectory.svg".into(),
        bytes: chart.as_bytes().to_vec(),
    }];
    let html = report_html(&ReportInput {
        design: &design,
        source_name: "built-in",
        analysis: &analysis,
        dynamics: None,
        optimizer: None,
        pareto: None,
        step_length: None,
        drawings_error: None,
        files: &files,
        stage_summaries: &[],
    })
    .unwrap();
    let first_screen = &html[..html.find("<section").unwrap()];
    let rows = analysis.checks();
    let failed: Vec<_> = rows.iter().map(|r| &r.check).filter(|c| !c.pass).collect();
    assert!(!failed.is_empty());
    for c in failed {
        assert!(
            first_screen.contains(&format!("<code>{}</code>", c.id)),
            "{} missing",
            c.id
        );
    }
    assert!(first_screen.contains(&design.content_hash));
    assert!(html.contains(chart), "the chart is embedded as written");
    assert!(!html.contains("<script"));
    assert!(!html.contains("href=\"http"));
}

/// The dynamics section says where the checks' loads came from, leg by leg, and what the design's load
/// case says beside them; the checks of the loads themselves are in the check table.
#[test]
fn the_report_names_the_source_of_the_loads() {
    let source = crate::design::DesignSource::builtin();
    let design = crate::design::load_design(&source, &[]).unwrap();
    let analysis = Analysis::full(&design).unwrap();
    let walk =
        crate::math::dynamics::Outcome::Walked(Box::new(analysis.loads.walk().unwrap().clone()));
    let html = report_html(&ReportInput {
        design: &design,
        source_name: "built-in",
        analysis: &analysis,
        dynamics: Some(&walk),
        optimizer: None,
        pareto: None,
        step_length: None,
        drawings_error: None,
        files: &[],
        stage_summaries: &[],
    })
    .unwrap();
    let loads = &html[html.find("Loads the checks read").expect("a loads list")..];
    for leg in ["left", "right"] {
        assert!(
            loads.contains(&format!(
                "loads, {leg} leg: the walking dynamics of the foot-release PGO"
            )),
            "{leg}"
        );
    }
    assert!(loads.contains("stated against simulated"));
    assert!(html.contains("<code>foot_release.test_force</code>"));
}

/// The "assumed" flag is the check's own field, not a word in its note: a note that mentions
/// "representative" or "assumed" no longer flags a check, and a check naming assumed figures is flagged
/// and lists them.
#[test]
fn the_assumed_flag_is_the_checks_field() {
    let worded = Check::at_most("motor.hip.peak_torque", 1.0, 2.0, "N*m")
        .note("representative layout; the hub wall is an assumed default");
    assert!(!CheckLine::new("left", "strength", &worded).assumed);
    let flagged = Check::at_most("motor.hip.peak_torque", 1.0, 2.0, "N*m")
        .assumed_figures(vec!["every figure".into()]);
    let line = CheckLine::new("left", "strength", &flagged);
    assert!(line.assumed);
    assert_eq!(line.assumed_figures, "every figure");
}

/// On the built-in design the flagged checks are exactly those resting on catalog entries marked
/// assumed: the hip gearmotor the catalog named (every figure assumed) and the step motor's.
#[test]
fn assumed_checks_of_the_builtin_design_come_from_the_catalogs() {
    let design = crate::design::load_design(&crate::design::DesignSource::builtin(), &[]).unwrap();
    let analysis = Analysis::full(&design).unwrap();
    let rows = analysis.checks();
    let flagged: Vec<&str> = rows
        .iter()
        .map(|r| &r.check)
        .filter(|c| !c.assumed.is_empty())
        .map(|c| c.id.as_str())
        .collect();
    assert!(
        flagged.iter().any(|id| id.starts_with("motor.hip.")),
        "{flagged:?}"
    );
    assert!(
        flagged
            .iter()
            .all(|id| id.starts_with("motor.") || id.starts_with("follower.")),
        "{flagged:?}"
    );
    let motor = design
        .motor_catalog
        .gearmotor("brushless 200 W + planetary 50:1 (representative)");
    assert!(motor.is_some_and(|g| !g.assumed.is_empty()));
}

/// Issue 26: the report's check table was a fourth enumeration of the rows. It is the analysis' rows
/// (`Analysis::checks`), in their order and under their labels, on a hip design and a knee design; the
/// not-evaluated table likewise (`Analysis::not_evaluated`).
#[test]
fn the_report_lists_the_analysis_rows() {
    for analysis in crate::stages::analysis::tests::hip_and_knee_analyses() {
        let design =
            crate::design::load_design(&crate::design::DesignSource::builtin(), &[]).unwrap();
        let view = ReportView::new(&ReportInput {
            design: &design,
            source_name: "built-in",
            analysis: &analysis,
            dynamics: None,
            optimizer: None,
            pareto: None,
            step_length: None,
            drawings_error: None,
            files: &[],
            stage_summaries: &[],
        });
        let shown: Vec<(String, String, String)> = view
            .checks
            .iter()
            .map(|l| (l.leg.clone(), l.kind.clone(), l.id.clone()))
            .collect();
        let rows: Vec<(String, String, String)> = analysis
            .checks()
            .iter()
            .map(|r| {
                (
                    r.key.owner.label(),
                    r.key.kind.name().to_string(),
                    r.check.id.clone(),
                )
            })
            .collect();
        assert_eq!(shown, rows);
        assert!(shown.iter().any(|(l, _, _)| l == "left"));
        let skipped: Vec<[String; 3]> = analysis
            .not_evaluated()
            .into_iter()
            .map(|(k, n)| [k.owner.label(), n.id.clone(), n.reason.clone()])
            .collect();
        assert_eq!(view.not_evaluated, skipped);
    }
}
