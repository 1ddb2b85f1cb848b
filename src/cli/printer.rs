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

    /// A command failure, always printed on stderr: `error: ...`, then a `  caused by: ...` line for each
    /// cause its message does not already say.
    pub fn failure(&self, failure: &super::Failure) {
        let lines = failure.lines();
        if let Some((top, causes)) = lines.split_first() {
            self.error(top);
            for cause in causes {
                Self::to_stderr(&format!("  caused by: {cause}"));
            }
        }
    }

    /// One line on stderr; a failure there has nowhere to be reported (and must not panic, as
    /// `eprintln!` does).
    fn to_stderr(text: &str) {
        let _ = writeln!(std::io::stderr().lock(), "{text}");
    }
}
