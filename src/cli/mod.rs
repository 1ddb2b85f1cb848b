//! Command-line interface: clap definitions, dispatch and exit codes. Each command's file parses its
//! arguments, calls its job (`gaitcam::jobs`), renders the job's value through the printer and maps it
//! to an exit code; errors are `anyhow` chains of the library's typed errors (`failure`).
//!
//! Exit codes: 0 all good; 1 ran, but a check failed or the design is infeasible; 2 bad input or
//! internal error. One rule for the checking commands (`cam`, `check`, `optimize`): 1 when any check
//! fails. `export`: 1 when a drawing cannot be made. `run`, the main job and its report: 0 when it made
//! every output (its summary lists every failed check), 1 when no cam could be made or drawn, and with
//! `--strict` 1 when any check fails.

mod cam;
mod check;
mod export;
mod export_args;
pub mod failure;
mod fit;
mod forceplate;
mod optimize;
mod optimize_progress;
mod printer;
mod run;
mod simulate;
mod study;
mod study_choices;
mod study_forward;
mod study_four_bar;
mod study_tolerance;
mod study_variants;
mod validate;

use clap::{Parser, Subcommand, ValueEnum};
use failure::message;
use gaitcam::design::{load_design, Design, DesignError, DesignSource, Override};
use printer::Printer;
use std::path::Path;
use std::process::ExitCode;

/// Design the cam and linkage drive of a powered gait orthosis.
#[derive(Debug, Parser)]
#[command(name = "gaitcam", version, about, propagate_version = true)]
pub struct Cli {
    /// Print results only: no progress, no notes.
    #[arg(long, short, global = true)]
    quiet: bool,
    /// Override a design-file field, e.g. --set hip-cam.r4="2.7 in" (repeatable).
    #[arg(long = "set", global = true, value_name = "PATH=VALUE")]
    set: Vec<Override>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run every stage on a design and write the results (built-in reference design without a file).
    Run(run::RunArgs),
    /// Check a design file and print the resolved design in SI units.
    Validate(validate::ValidateArgs),
    /// Fit a Fourier series to one joint's gait data.
    Fit(fit::FitArgs),
    /// Synthesize the hip cam of each leg and run every kinematic check.
    Cam(cam::CamArgs),
    /// Manufacturing drawings (DXF, SVG) and CSV points of each leg's cam.
    Export(export_args::ExportArgs),
    /// Strength and drive checks: follower, contact stress, shaft, worm gears, motors, foot release.
    Check(check::CheckArgs),
    /// Choose the link lengths: the best design that meets every constraint.
    Optimize(optimize::OptimizeArgs),
    /// Studies: step length for changed links (step-length), an imported cam forward-solved (forward),
    /// a four-bar drive (four-bar), the PGO variants walked (variants), the release timing (release),
    /// manufacturing tolerances (tolerance).
    Study(study::StudyArgs),
    /// Walking dynamics: the body walking its gait on the ground (ground forces, timing, joint loads).
    Simulate(simulate::SimulateArgs),
    /// Force-plate recordings (8 channels) to vertical and friction force over time.
    Forceplate(forceplate::ForcePlateArgs),
}

/// Output format of a report.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable text.
    Text,
    /// JSON (stable, unit-suffixed field names).
    Json,
    /// CSV table.
    Csv,
}

/// Output format of a report that has no table form (`validate`, `check`): `--format csv` is refused
/// there, not silently printed as text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Human-readable text.
    Text,
    /// JSON (stable, unit-suffixed field names).
    Json,
}

/// What a command ended with.
pub enum Outcome {
    /// Everything passed.
    Ok,
    /// Ran, but a check failed or the design is infeasible.
    CheckFailed,
}

impl Outcome {
    /// `Ok` when `passes`, else `CheckFailed`.
    pub fn of(passes: bool) -> Self {
        if passes {
            Outcome::Ok
        } else {
            Outcome::CheckFailed
        }
    }
}

/// Parses arguments, runs the command, maps the result to an exit code.
pub fn main() -> ExitCode {
    // A panic (a bug) is reported through the printer too: its message may quote a design's text.
    std::panic::set_hook(Box::new(|info| {
        Printer::new(false).error(&format!("internal error (a bug): {info}"));
    }));
    // Before anything opens a file: a closed stdout's descriptor would be handed to the next file opened,
    // and Rust's stdout reports writes to a closed descriptor as done.
    if printer::stdout_is_closed() {
        Printer::new(false).error(
            "standard output is closed, so the results could not be printed: redirect it to a file or to /dev/null instead of closing it",
        );
        return ExitCode::from(2);
    }
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let printer = Printer::new(false);
            printer.clap_message(&e);
            let code = if e.use_stderr() { 2 } else { 0 };
            return match printer.finish() {
                printer::Finish::Failed(e) => {
                    printer.error(&format!("cannot write to standard output: {e}"));
                    ExitCode::from(2)
                }
                _ => ExitCode::from(code),
            };
        }
    };
    let printer = Printer::new(cli.quiet);
    let result = match &cli.command {
        Command::Run(a) => run::run(a, &cli.set, &printer),
        Command::Validate(a) => validate::run(a, &cli.set, &printer),
        Command::Forceplate(_) if !cli.set.is_empty() => Err(message(
            "--set: forceplate reads no design file, so there is no field to override",
        )),
        Command::Fit(_) if !cli.set.is_empty() => Err(message(
            "--set: fit reads no design file, so there is no field to override; give the fit's own options (--data, --joint, --harmonics, ...)",
        )),
        Command::Fit(a) => fit::run(a, &printer),
        Command::Cam(a) => cam::run(a, &cli.set, &printer),
        Command::Export(a) => export::run(a, &cli.set, &printer),
        Command::Check(a) => check::run(a, &cli.set, &printer),
        Command::Study(a) => study::run(a, &cli.set, &printer),
        Command::Simulate(a) => simulate::run(a, &cli.set, &printer),
        Command::Forceplate(a) => forceplate::run(a, &printer),
        Command::Optimize(a) => optimize::run(a, &cli.set, &printer, cli.quiet),
    };
    let code = match result {
        Ok(Outcome::Ok) => 0,
        Ok(Outcome::CheckFailed) => 1,
        Err(failure) => {
            printer.failure(&failure);
            2
        }
    };
    // Results that did not reach stdout are a failure, except when the reader closed the pipe
    // (`| head`): then the command's own outcome stands, quietly.
    match printer.finish() {
        printer::Finish::Written | printer::Finish::ClosedPipe => ExitCode::from(code),
        printer::Finish::Failed(e) => {
            printer.error(&format!("cannot write the results to standard output: {e}"));
            ExitCode::from(2)
        }
    }
}

/// Loads a design file (or the built-in reference design) with the global overrides.
pub fn load(path: Option<&Path>, set: &[Override]) -> Result<Design, DesignError> {
    Ok(load_with_source(path, set)?.0)
}

/// Loads a design file (or the built-in reference design) with the global overrides, with its source.
pub fn load_with_source(
    path: Option<&Path>,
    set: &[Override],
) -> Result<(Design, DesignSource), DesignError> {
    let source = match path {
        Some(p) => DesignSource::from_path(p)?,
        None => DesignSource::builtin(),
    };
    let design = load_design(&source, set)?;
    Ok((design, source))
}
