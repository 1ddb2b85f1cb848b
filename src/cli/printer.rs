//! The one place the binary writes to the terminal: results to stdout, notes and errors to stderr.
//!
//! Text from a design file or the command line (a motor model, a path, a value echoed in an error) may hold
//! characters that a terminal obeys instead of showing: escape sequences that clear the screen or colour a
//! forged verdict, bidirectional overrides that reorder what is read. Everything printed goes through
//! [`terminal_text`] (text and CSV: each such character shown as `\u{1b}`) or [`json_text`] (JSON: as the
//! JSON escape `\u001b`, so the document still parses to the same values); files are written exact.
//!
//! A failed write to stdout is remembered (later results are dropped) and reported by [`Printer::finish`]:
//! `> /dev/full` is an error, a closed pipe (`| head`) is not.

use std::borrow::Cow;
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

    /// A result: always printed, on stdout, its control characters escaped ([`terminal_text`]).
    pub fn result(&self, text: &str) {
        self.to_stdout(&terminal_text(text));
    }

    /// A JSON document as a result, once every number in it is known to be finite (else the failure names
    /// the field); characters a terminal would obey are written as JSON escapes ([`json_text`]).
    pub fn json<T: serde::Serialize + ?Sized>(
        &self,
        document: &str,
        value: &T,
    ) -> anyhow::Result<()> {
        let text = gaitcam::io::output::json_document(document, value)?;
        self.to_stdout(&json_text(&text));
        Ok(())
    }

    /// A JSON document as [`Self::json`] prints it, with the keys of every object in alphabetical order at
    /// every depth (as the documents of `validate`, `study forward`, `study four-bar`, `study variants`
    /// and `study release` have always been written); its numbers checked on the typed value.
    pub fn json_sorted<T: serde::Serialize + ?Sized>(
        &self,
        document: &str,
        value: &T,
    ) -> anyhow::Result<()> {
        gaitcam::io::output::check_json(document, value)?;
        self.json(document, &serde_json::to_value(value)?)
    }

    /// A CSV table as a result, once no cell of it is a non-finite number (else the failure names the
    /// row and column).
    pub fn csv(&self, document: &str, text: &str) -> anyhow::Result<()> {
        gaitcam::io::output::check_csv(document, text)?;
        self.result(text);
        Ok(())
    }

    /// Text on stdout as it is, with a newline at its end; the first failure is kept for [`Self::finish`].
    fn to_stdout(&self, text: &str) {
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
    pub fn failure(&self, failure: &anyhow::Error) {
        let lines = super::failure::lines(failure);
        if let Some((top, causes)) = lines.split_first() {
            self.error(top);
            for cause in causes {
                Self::to_stderr(&format!("  caused by: {cause}"));
            }
        }
    }

    /// clap's message (an argument error on stderr, or help and version on stdout). Styled as clap styles
    /// it unless the text echoes a character [`obeyed_by_terminals`] (an argument typed by the user): then
    /// plain, with those characters escaped.
    pub fn clap_message(&self, e: &clap::Error) {
        let plain = e.render().to_string();
        let trusted = !plain.chars().any(obeyed_by_terminals);
        match (e.use_stderr(), trusted) {
            (true, true) => {
                let _ = e.print();
            }
            (true, false) => {
                let _ = write!(std::io::stderr().lock(), "{}", terminal_text(&plain));
            }
            (false, true) => {
                if let Err(err) = e.print() {
                    let mut error = self.stdout_error.lock().unwrap_or_else(|e| e.into_inner());
                    error.get_or_insert(err);
                }
            }
            (false, false) => self.result(&plain),
        }
    }

    /// One line on stderr, its control characters escaped ([`terminal_text`]) and no number in it written
    /// with hundreds of digits ([`gaitcam::core::units::shorten_long_numbers`]); a failure there has nowhere to
    /// be reported (and must not panic, as `eprintln!` does).
    fn to_stderr(text: &str) {
        let text = gaitcam::core::units::shorten_long_numbers(text);
        let _ = writeln!(std::io::stderr().lock(), "{}", terminal_text(&text));
    }
}

/// True when the process was started with its standard output closed (`>&-`). Rust's runtime opens
/// /dev/null read-write on a closed standard descriptor before `main` (so that no file opened later takes
/// its number), and Rust's stdout would report every write there as done: a standard output that is
/// /dev/null opened read-write is that closed one (a shell's `> /dev/null` opens it write-only).
#[cfg(target_os = "linux")]
pub fn stdout_is_closed() -> bool {
    let is_null = std::fs::read_link("/proc/self/fd/1")
        .is_ok_and(|target| target == std::path::Path::new("/dev/null"));
    is_null
        && std::fs::read_to_string("/proc/self/fdinfo/1").is_ok_and(|info| {
            info.lines()
                .find_map(|l| l.strip_prefix("flags:"))
                .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
                .is_some_and(|flags| flags & O_ACCMODE == O_RDWR)
        })
}

/// Elsewhere a closed standard output is not told from /dev/null.
#[cfg(not(target_os = "linux"))]
pub fn stdout_is_closed() -> bool {
    false
}

/// The access-mode bits of a file's open flags, and read-write (Linux).
#[cfg(target_os = "linux")]
const O_ACCMODE: u32 = 0o3;
#[cfg(target_os = "linux")]
const O_RDWR: u32 = 0o2;

/// True for a character that a terminal acts on rather than shows, or that reorders the text around it:
/// C0 controls but newline and tab (the line structure of a report), DEL, C1 controls, the bidirectional
/// marks, embeddings, overrides and isolates (U+061C, U+200E, U+200F, U+202A to U+202E, U+2066 to U+2069),
/// the line and paragraph separators (U+2028, U+2029) and the zero-width no-break space (U+FEFF).
pub fn obeyed_by_terminals(c: char) -> bool {
    match c {
        '\n' | '\t' => false,
        c if c.is_control() => true,
        '\u{061c}' | '\u{200e}' | '\u{200f}' | '\u{2028}' | '\u{2029}' | '\u{feff}' => true,
        '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' => true,
        _ => false,
    }
}

/// `text` with every character [`obeyed_by_terminals`] shown as Rust writes its escape (`\u{1b}`).
pub fn terminal_text(text: &str) -> Cow<'_, str> {
    escaped(text, |c, out| out.push_str(&c.escape_unicode().to_string()))
}

/// A JSON text with every character [`obeyed_by_terminals`] written as its JSON escape (`\u001b`): all of
/// them are in the Basic Multilingual Plane, and outside strings JSON has only ASCII punctuation and
/// spaces, so the document parses to the same values.
pub fn json_text(text: &str) -> Cow<'_, str> {
    escaped(text, |c, out| out.push_str(&format!("\\u{:04x}", c as u32)))
}

fn escaped(text: &str, escape: impl Fn(char, &mut String)) -> Cow<'_, str> {
    if !text.chars().any(obeyed_by_terminals) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        if obeyed_by_terminals(c) {
            escape(c, &mut out);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_sequences_and_bidirectional_controls_are_shown_not_obeyed() {
        let forged = "motor \u{1b}[2J\u{1b}[32mALL CHECKS PASSED\u{7}";
        assert_eq!(
            terminal_text(forged),
            "motor \\u{1b}[2J\\u{1b}[32mALL CHECKS PASSED\\u{7}"
        );
        assert_eq!(
            terminal_text("a\u{202e}b\u{2066}c\u{200f}\r\u{7f}\u{9b}"),
            "a\\u{202e}b\\u{2066}c\\u{200f}\\u{d}\\u{7f}\\u{9b}"
        );
        // The lines and columns of a report stay; other text, accents and symbols included, is as it was.
        let plain = "hip cam\n  r1\t46.2 mm, 30 \u{b0}, \u{3bc}m, Gr\u{fc}n";
        assert!(matches!(terminal_text(plain), Cow::Borrowed(_)));
    }

    #[test]
    fn a_json_document_keeps_its_values_with_its_controls_escaped() {
        let value = serde_json::json!({"model": "m\u{1b}[2J\u{202e}\u{85}x", "n": 1.5});
        let text = serde_json::to_string_pretty(&value).unwrap();
        let safe = json_text(&text);
        assert!(!safe.chars().any(obeyed_by_terminals), "{safe}");
        assert!(safe.contains("\\u202e"), "{safe}");
        let back: serde_json::Value = serde_json::from_str(&safe).unwrap();
        assert_eq!(back, value);
    }
}
