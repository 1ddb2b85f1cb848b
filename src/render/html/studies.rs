//! The report's study sections: the optimizer's Pareto front and the step-length study, built from the
//! same values the run serialises to `optimize_pareto.json` and `step_length.json`, every number in its
//! display unit ([`crate::core::units::DisplayUnit`]: mm, kN, deg), with the charts the run wrote.

use super::page::WhyNotMade;
use super::view::{chart, row, StudyView};
use crate::core::legs::Leg;
use crate::core::units::{display, DisplayUnit};
use crate::io::output::OutputFile;
use crate::optimize::pareto::ParetoPoint;
use crate::study::step_length::LegResult;
use crate::study::StepLengthStudy;

/// The Pareto front's data, as the run writes it (and the report links it).
pub const PARETO_JSON: &str = "optimize_pareto.json";
/// The Pareto front's chart.
pub const PARETO_SVG: &str = "optimize_pareto.svg";
/// The step-length study's data.
pub const STEP_LENGTH_JSON: &str = "step_length.json";
/// The step-length study's chart.
pub const STEP_LENGTH_SVG: &str = "step_length.svg";

fn not_made(reason: &str, file: &str) -> StudyView {
    StudyView {
        not_made: Some(reason.to_string()),
        figures: Vec::new(),
        header: Vec::new(),
        rows: Vec::new(),
        chart: None,
        file: file.to_string(),
    }
}

fn heading(label: &str, si_unit: &str) -> String {
    format!("{label} ({})", DisplayUnit::of(si_unit).unit)
}

fn number(value_si: f64, si_unit: &str) -> String {
    DisplayUnit::of(si_unit).number(value_si)
}

fn yes(b: bool) -> String {
    if b { "yes" } else { "no" }.to_string()
}

/// The Pareto front: one row per design, from the smallest cam to the least follower force.
pub fn pareto_view(
    front: Result<&[ParetoPoint], WhyNotMade<'_>>,
    files: &[OutputFile],
) -> StudyView {
    let front = match front {
        Ok(f) => f,
        Err(e) => return not_made(&e.to_string(), PARETO_JSON),
    };
    let names: Vec<&str> = front
        .first()
        .map(|p| p.variables.iter().map(|(k, _)| *k).collect())
        .unwrap_or_default();
    let mut header = vec![
        "design".to_string(),
        heading("force limit", "N"),
        heading("cam outer radius", "m"),
        heading("peak follower force", "N"),
    ];
    header.extend(names.iter().map(|k| heading(k, "m")));
    header.push("feasible".into());
    let rows = front
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut r = vec![
                (i + 1).to_string(),
                number(p.force_limit_n, "N"),
                number(p.cam_size_m, "m"),
                number(p.follower_force_n, "N"),
            ];
            r.extend(p.variables.iter().map(|(_, v)| number(*v, "m")));
            r.push(yes(p.feasible));
            r
        })
        .collect();
    StudyView {
        not_made: None,
        figures: vec![row(
            "designs on the front",
            format!("{} (each a whole optimization)", front.len()),
        )],
        header,
        rows,
        chart: chart(files, PARETO_SVG),
        file: PARETO_JSON.to_string(),
    }
}

/// Each leg's range and angle at heel strike of one joint in a variant's row (`solved`: the leg's
/// result, `None` where it could not be solved).
fn joint_cells<'a>(
    r: &mut Vec<String>,
    legs: &[Leg],
    solved: impl Fn(Leg) -> Option<&'a LegResult>,
) {
    for &l in legs {
        match solved(l) {
            Some(x) => {
                r.push(number(x.figures.hip_range_deg, "deg"));
                r.push(number(x.figures.hip_at_heel_strike_deg, "deg"));
            }
            None => r.extend(["-".to_string(), "-".to_string()]),
        }
    }
}

/// The step-length study: one row per variant, hip figures of both legs and the step length; for a
/// design with a knee cam also both knees' figures and the knee-flexed step length (after the hip's
/// columns, so a hip-only design's table is unchanged).
pub fn step_length_view(
    study: Result<&StepLengthStudy, WhyNotMade<'_>>,
    files: &[OutputFile],
    walk: Option<&crate::math::dynamics::Simulation>,
) -> StudyView {
    let s = match study {
        Ok(s) => s,
        Err(e) => return not_made(&e.to_string(), STEP_LENGTH_JSON),
    };
    let legs: Vec<_> = s.design_legs.iter().map(|l| l.leg).collect();
    // Each leg's range and angle at heel strike of one joint (`joint_cells`): its headings.
    let joint_headings = |header: &mut Vec<String>, joint: &str| {
        for l in &legs {
            header.push(format!("{} {joint} range (deg)", l.name()));
            header.push(format!("{} {joint} at heel strike (deg)", l.name()));
        }
    };
    let mut header = vec![heading("offset", "m"), heading(s.variable.name(), "m")];
    joint_headings(&mut header, "hip");
    header.extend([
        heading("kinematic step length, locked knee, raw", "m"),
        heading("kinematic step length, locked knee, aligned", "m"),
        "solved".into(),
    ]);
    if s.knee.is_some() {
        joint_headings(&mut header, "knee");
        header.extend([
            heading("kinematic step length, knees flexed, raw", "m"),
            heading("kinematic step length, knees flexed, aligned", "m"),
            "knees solved".into(),
        ]);
    }
    let rows = s
        .variants
        .iter()
        .map(|v| {
            let mut r = vec![number(v.offset_m, "m"), number(v.value_m, "m")];
            joint_cells(&mut r, &legs, |l| v.leg(l));
            r.push(v.step_length_raw_m.map_or("-".into(), |x| number(x, "m")));
            r.push(
                v.step_length_aligned_m
                    .map_or("-".into(), |x| number(x, "m")),
            );
            r.push(yes(v.solved));
            if s.knee.is_some() {
                let knee = v.knee.as_ref();
                joint_cells(&mut r, &legs, |l| knee.and_then(|k| k.leg(l)));
                let step = |x: Option<f64>| x.map_or("-".into(), |x| number(x, "m"));
                r.push(step(knee.and_then(|k| k.step_length_knee_flexed_raw_m)));
                r.push(step(knee.and_then(|k| k.step_length_knee_flexed_aligned_m)));
                r.push(yes(knee.is_some_and(|k| k.solved)));
            }
            r
        })
        .collect();
    let mut figures = vec![
        row(
            "changed",
            format!("{} ({})", s.variable, s.variable_description),
        ),
        row("design value", display(s.design_value_m, "m")),
        row(
            "leg length L of the kinematic step length (body.leg-length, hip joint to sole)",
            display(s.leg_length_m, "m"),
        ),
        row(
            "toe-off",
            format!(
                "{:.1} % of the stride after heel strike",
                100.0 * s.toe_off_fraction
            ),
        ),
        row(
            "kinematic step length, locked knee (the design, at the data leg's heel strike)",
            display(s.design_step_length_m, "m"),
        ),
    ];
    if let Some(k) = &s.knee {
        figures.extend([
            row("linkage changed", k.changed_joint.name().to_string()),
            row(
                "thigh, hip to knee (the walking model's)",
                display(k.thigh_length_m, "m"),
            ),
            row(
                "knee to sole (leg length less thigh)",
                display(k.below_knee_length_m, "m"),
            ),
            row(
                "kinematic step length, knees flexed (the design)",
                display(k.design_step_length_knee_flexed_m, "m"),
            ),
        ]);
    }
    if let Some(sim) = walk {
        figures.extend(differences(s, sim));
    }
    StudyView {
        not_made: None,
        figures,
        header,
        rows,
        chart: chart(files, STEP_LENGTH_SVG),
        file: STEP_LENGTH_JSON.to_string(),
    }
}

/// The step-length study's figures beside the walk's, where the report shows both (docs/report.md,
/// "Figures with two meanings"): the leg length L of the kinematic step length against the walking
/// model's leg, and the kinematic step length against the simulated one.
fn differences(s: &StepLengthStudy, sim: &crate::math::dynamics::Simulation) -> Vec<[String; 2]> {
    let body_leg = sim.model.body.leg_length_m();
    let on_plate = sim.model.orthosis.map_or(String::new(), |o| {
        format!(
            ", {} to the bottom of its {} footplate stack",
            display(body_leg + o.plate_stack_m, "m"),
            display(o.plate_stack_m, "m")
        )
    });
    let f = &sim.figures;
    vec![
        row(
            "why the leg lengths differ",
            format!(
                "L ({}) is the design's body.leg-length (by default 0.530 x 1.755 m, Winter's greater-trochanter height), read only by the kinematic step length; the walking model's body (section 3) is {} from hip joint to sole, its Hanavan segments scaled to the stature{on_plate}",
                display(s.leg_length_m, "m"),
                display(body_leg, "m"),
            ),
        ),
        row(
            "why the step lengths differ",
            format!(
                "the kinematic step length ({}) is L (sin theta_lead - sin theta_trail) of the hip angles at the data leg's heel strike in the gait data, legs straight and rigid; the simulated step length at heel strike (section 3, {}) is the walking model's heel-to-heel distance where each simulated stance begins ({:.1} % of the leg's cycle after the data's heel strike), with its own leg, sole, knee and ankle and sliding soles",
                display(s.design_step_length_m, "m"),
                display(f.step_length_m, "m"),
                100.0 * f.heel_strike_fraction,
            ),
        ),
    ]
}
