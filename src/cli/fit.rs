//! `gaitcam fit`: a Fourier series fitted to one joint's gait data, or to a designed key-point trajectory.

use super::{Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::design::read_key_points;
use gaitcam::io::input::read_text;
use gaitcam::io::output::write_atomic;
use gaitcam::io::plot::render_svg;
use gaitcam::math::gait::{
    joint_column, FitMethod, GaitTable, HarmonicSelection, PeriodConvention, StrideSampling,
    BEZIER_RESAMPLE_POINTS,
};
use gaitcam::render::text::trajectory::fit_text;
use gaitcam::stages::trajectory::{
    fit_chart, fit_csv, key_point_series, run_fit, FitRequest, FitSummary,
};
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Period {
    /// Open sampling (also the study's choice for Winter): all samples (51 for Winter) as one period.
    #[value(alias = "open")]
    Thesis,
    /// Closed sampling: the repeated last sample dropped (50 for Winter).
    #[value(alias = "closed")]
    Exact,
}

#[derive(Debug, Args)]
pub struct FitArgs {
    /// Gait data CSV (columns by name, degrees) or OpenSim .mot/.sto; default: Winter's natural-cadence
    /// table, embedded.
    #[arg(long, conflicts_with = "key_points")]
    data: Option<PathBuf>,
    /// A designed trajectory: a TOML file with key-points = [[stride fraction, "angle"], ...] (cubic
    /// Bezier control points), resampled on 100 points and fitted.
    #[arg(long)]
    key_points: Option<PathBuf>,
    /// Joint (hip, knee, ankle) or column name.
    #[arg(long, default_value = "hip")]
    joint: String,
    /// Period convention (open = thesis, closed = exact); default: from the data's cycle_percent
    /// (closed when the last row repeats the first), else exact.
    #[arg(long, value_enum)]
    period: Option<Period>,
    /// Harmonics to keep, e.g. 1,2,3,5,8,10 (default: the study's set for hip, knee and ankle).
    #[arg(long, value_delimiter = ',', conflicts_with = "max_error")]
    harmonics: Option<Vec<u32>>,
    /// Automatic selection: the fewest harmonics, largest first, reaching this max error, e.g. 0.2deg.
    #[arg(long)]
    max_error: Option<String>,
    /// Minimax (Chebyshev) fit instead of least squares.
    #[arg(long)]
    minimax: bool,
    /// Circular shift of the samples before fitting (the study used 25 for the opposite leg).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    shift_samples: isize,
    /// Phase shift of the fitted series, stride fraction (0.5 = the opposite leg, exactly).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    phase_shift: f64,
    /// Negate the data before fitting (the study fitted -hip).
    #[arg(long)]
    negate: bool,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Also draw data and fit to this SVG file.
    #[arg(long)]
    plot: Option<PathBuf>,
}

/// The study's harmonic sets (brief section 2).
fn study_harmonics(joint: &str) -> Option<Vec<u32>> {
    match joint {
        "hip" | "hip_deg" => Some(vec![1, 2, 3, 5, 8, 10]),
        "knee" | "knee_deg" => Some(vec![1, 2, 3, 4, 5, 6, 8]),
        "ankle" | "ankle_deg" => Some(vec![1, 2, 3, 4, 5, 7, 9]),
        _ => None,
    }
}

/// `--joint` must name a joint or a column of the data before anything else is said about it: a mistyped
/// `--joint hipp` is an unknown joint, with the nearest name when one is near enough to be what was meant.
fn known_joint(table: &GaitTable, joint: &str) -> Result<(), Failure> {
    if table.joint(joint).is_ok() {
        return Ok(());
    }
    let mut names: Vec<&str> = ["hip", "knee", "ankle"]
        .into_iter()
        .filter(|j| table.joint(j).is_ok())
        .collect();
    names.extend(table.columns().iter().map(String::as_str));
    let nearest = names
        .iter()
        .map(|n| (strsim::damerau_levenshtein(joint, n), *n))
        .filter(|&(d, _)| d <= 2 && 2 * d < joint.chars().count())
        .min_by_key(|&(d, _)| d)
        .map(|(_, n)| format!(", did you mean \"{n}\"?"))
        .unwrap_or_default();
    Err(Failure::message(format!(
        "--joint: unknown joint \"{joint}\"{nearest} (the data has: {})",
        names.join(", ")
    )))
}

/// The period convention: as given, else the one the data's sampling calls for; "exact" (closed) on
/// open data would drop a real sample and is refused.
fn period_of(given: Option<Period>, table: &GaitTable) -> Result<PeriodConvention, Failure> {
    let sampling = table
        .sampling()
        .map_err(|e| Failure::context("--data", e))?;
    Ok(match (given, sampling) {
        (Some(Period::Thesis), _) => PeriodConvention::Thesis,
        (Some(Period::Exact), Some(StrideSampling::Open)) => {
            return Err(Failure::message(format!(
                "--period exact drops the last row as a repeat of the first, but the data's cycle_percent shows {}: give --period open, or leave it out",
                StrideSampling::Open
            )))
        }
        (Some(Period::Exact), _) | (None, None) => PeriodConvention::Exact,
        (None, Some(s)) => s.convention(),
    })
}

pub fn run(args: &FitArgs, printer: &Printer) -> Result<Outcome, Failure> {
    let curve = match &args.key_points {
        Some(p) => {
            let text = read_text(p).map_err(|e| Failure::context("--key-points", e))?;
            Some(read_key_points(&p.display().to_string(), &text)?)
        }
        None => None,
    };
    let table = match (&args.data, &curve) {
        (_, Some(c)) => {
            GaitTable::from_bezier(c, BEZIER_RESAMPLE_POINTS, joint_column(&args.joint))
        }
        (Some(p), None) => GaitTable::from_path(p).map_err(|e| Failure::context("--data", e))?,
        (None, None) => GaitTable::winter(),
    };
    known_joint(&table, &args.joint)?;
    let selection = match (&args.harmonics, &args.max_error) {
        (Some(ks), _) => HarmonicSelection::Explicit(ks.clone()),
        (None, Some(e)) => {
            let rad =
                parse_si(e, Dimension::Angle).map_err(|e| Failure::context("--max-error", e))?;
            if rad <= 0.0 {
                return Err(Failure::message(format!(
                    "--max-error: must be > 0, got \"{e}\""
                )));
            }
            HarmonicSelection::MaxError(rad.to_degrees())
        }
        (None, None) => {
            HarmonicSelection::Explicit(study_harmonics(&args.joint).ok_or_else(|| {
                Failure::message(format!(
                    "--joint {}: no default harmonic set; give --harmonics or --max-error",
                    args.joint
                ))
            })?)
        }
    };
    // The same range as the design file's gait.opposite-leg.phase-shift.
    if !(0.0..1.0).contains(&args.phase_shift) {
        return Err(Failure::message(format!(
            "--phase-shift: must be a stride fraction in [0, 1), got {}",
            args.phase_shift
        )));
    }
    let req = FitRequest {
        joint: args.joint.clone(),
        period: period_of(args.period, &table)?,
        selection,
        method: if args.minimax {
            FitMethod::Minimax
        } else {
            FitMethod::LeastSquares
        },
        negate: args.negate,
        shift_samples: args.shift_samples,
        phase_shift: args.phase_shift,
    };
    let outcome = run_fit(&table, &req)?;
    let summary = FitSummary::new(&args.joint, &outcome.fit, &outcome.provenance);
    // Draw before printing so that a failure leaves neither.
    let svg = match &args.plot {
        Some(_) => {
            let title = match &curve {
                Some(c) => format!(
                    "{} fit of Bezier key points ({} segments, resampled on {BEZIER_RESAMPLE_POINTS} points)",
                    args.joint,
                    c.segments()
                ),
                None => format!("{} fit ({})", args.joint, outcome.provenance),
            };
            let mut chart = fit_chart(
                &title,
                &format!("{} angle (deg)", args.joint),
                &[(&args.joint, &outcome.fit, &outcome.samples_deg)],
            );
            if let Some(c) = &curve {
                let sign = if args.negate { -1.0 } else { 1.0 };
                chart.series.extend(key_point_series(c, sign));
            }
            Some(render_svg(&chart)?)
        }
        None => None,
    };
    match args.format {
        Format::Json => printer.json("the fit", &summary)?,
        Format::Csv => printer.csv("the fit", &fit_csv(&outcome.fit, &outcome.samples_deg))?,
        Format::Text => printer.result(&fit_text(&summary)),
    }
    if let (Some(path), Some(svg)) = (&args.plot, svg) {
        write_atomic(path, svg.as_bytes(), true)?;
        printer.note(&format!("plot written to {}", path.display()));
    }
    Ok(Outcome::Ok)
}
