//! The one place the binary writes to the terminal: results to stdout, notes and errors to stderr.
//!
//! A failed write to stdout is remembered (later results are dropped) and reported by [`Printer::finish`]:
//! `> /dev/full` is an error, a closed pipe (`| head`) is not.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;

/// Prints results, notes and errors; notes are silenced by `--quiet`.
pub struct Printer {
    quiet: bool,
    /// The first error writing results to stdout.
    stdout_error: Mutex<Option<std::io::Error>>,
}

/// How writing the results ended.
pub enum Finish {
    /// Every result reached stdout.
    Written,
    /// The reader closed the pipe: not an error, nothing more to say.
    ClosedPipe,
    /// Stdout could not be written (a full disk, `/dev/full`, ...).
    Failed(std::io::Error),
}

impl Printer {
    /// A printer; `quiet` silences notes and progress.
    pub fn new(quiet: bool) -> Self {
        Printer {
            quiet,
            stdout_error: Mutex::new(None),
        }
    }

    /// A result: always printed, on stdout.
    pub fn result(&self, text: &str) {
        let mut error = self.stdout_error.lock().unwrap_or_else(|e| e.into_inner());
        if error.is_some() {
            return;
        }
        let mut out = std::io::stdout().lock();
        let mut written = out.write_all(text.as_bytes());
        if written.is_ok() && !text.ends_with('\n') {
            written = out.write_all(b"\n");
        }
        if let Err(e) = written {
            *error = Some(e);
        }
    }

    /// Flushes stdout and says whether every result reached it.
    pub fn finish(&self) -> Finish {
        let mut error = self.stdout_error.lock().unwrap_or_else(|e| e.into_inner());
        let flushed = std::io::stdout().lock().flush();
        match error.take().map_or(flushed, Err) {
            Ok(()) => Finish::Written,
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Finish::ClosedPipe,
            Err(e) => Finish::Failed(e),
        }
    }

    /// A note for people: on stderr, silenced by --quiet.
    pub fn note(&self, text: &str) {
        if !self.quiet {
            Self::to_stderr(text);
        }
    }

    /// Progress of long work: only on a terminal and not with --quiet.
    pub fn progress(&self, text: &str) {
        if !self.quiet && std::io::stderr().is_terminal() {
            Self::to_stderr(&format!("... {text}"));
        }
    }

    /// An error: always printed, on stderr.
    pub fn error(&self, text: &str) {
        Self::to_stderr(&format!("error: {text}"));
    }

    /// One line on stderr; a failure there has nowhere to be reported (and must not panic, as
    /// `eprintln!` does).
    fn to_stderr(text: &str) {
        let _ = writeln!(std::io::stderr().lock(), "{text}");
    }
}

/// Where a check's value occurs, in words.
pub fn location(l: &gaitcam::check::Location) -> String {
    use gaitcam::check::Location::*;
    match l {
        StrideFraction {
            stride_fraction,
            time_s,
        } => format!(
            "{:.1} % of the stride ({time_s:.3} s)",
            100.0 * stride_fraction
        ),
        CrankAngle {
            crank_angle_rad,
            retraction_m,
        } => {
            format!(
                "crank {:.1} deg, retraction {:.2} mm",
                crank_angle_rad.to_degrees(),
                1e3 * retraction_m
            )
        }
        ReleaseTime {
            time_s,
            retraction_m,
        } => format!(
            "{time_s:.3} s into the release, retraction {:.2} mm",
            1e3 * retraction_m
        ),
        WholeCycle => "whole cycle".into(),
        Static => "static".into(),
    }
}

/// Checks as a table: id, value, limit, unit, margin, safety factor, pass, where.
pub fn check_table(checks: &[gaitcam::check::Check]) -> String {
    let mut t = format!(
        "  {:<42} {:>13} {:>13} {:>6} {:>9} {:>7} {:>5}  {}\n",
        "check", "value", "limit", "unit", "margin", "SF", "pass", "where"
    );
    for c in checks {
        let shown = gaitcam::units::DisplayUnit::of(&c.unit);
        let margin = if c.margin.is_finite() {
            format!("{:.1}%", 100.0 * c.margin)
        } else {
            "-".into()
        };
        let sf = c
            .safety_factor
            .filter(|s| s.is_finite())
            .map(|s| format!("{s:.2}"))
            .unwrap_or_else(|| "-".into());
        t.push_str(&format!(
            "  {:<42} {:>13} {:>13} {:>6} {:>9} {:>7} {:>5}  {}\n",
            c.id,
            shown.table_number(c.value),
            shown.table_number(c.limit),
            shown.unit,
            margin,
            sf,
            if c.pass { "ok" } else { "FAIL" },
            location(&c.location)
        ));
    }
    t
}
