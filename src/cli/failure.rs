//! A command failure (exit 2) that keeps its error chain: the error itself, typed, with its sources.

use std::error::Error;
use std::fmt;

/// Any error of a command, typed; `message` and `context` make the CLI's own.
pub type BoxError = Box<dyn Error + Send + Sync + 'static>;

/// A command failure: bad input or internal error (exit 2). It keeps the error it was made from, so the
/// causes (its `source()` chain) can be printed below it.
pub struct Failure(BoxError);

/// An error put in the words of the command line (`--offsets: ...`), its cause kept as the source.
#[derive(Debug)]
struct Context {
    /// What the cause is about, e.g. `--offsets`.
    context: String,
    /// The cause.
    source: BoxError,
}

impl fmt::Display for Context {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.context, self.source)
    }
}

impl Error for Context {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        Some(self.source.as_ref())
    }
}

impl Failure {
    /// A failure the CLI words itself (no cause below it).
    pub fn message(text: impl Into<String>) -> Self {
        Failure(text.into().into())
    }

    /// `cause` put in the words of the command line: printed as `{context}: {cause}`, the cause kept.
    pub fn context(context: impl fmt::Display, cause: impl Into<BoxError>) -> Self {
        Failure(Box::new(Context {
            context: context.to_string(),
            source: cause.into(),
        }))
    }

    /// The lines to print: the failure itself, then each cause in its `source()` chain that the lines
    /// before it do not already say (most errors include their cause in their own message).
    pub fn lines(&self) -> Vec<String> {
        let top = self.0.to_string();
        let mut said = top.clone();
        let mut lines = vec![top];
        let mut source = self.0.source();
        while let Some(cause) = source {
            let text = cause.to_string();
            if !said.contains(&text) {
                said.push_str(&text);
                lines.push(text);
            }
            source = cause.source();
        }
        lines
    }
}

impl<E: Error + Send + Sync + 'static> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(Box::new(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug)]
    struct Silent(std::io::Error);
    impl fmt::Display for Silent {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "cannot read the table")
        }
    }
    impl Error for Silent {
        fn source(&self) -> Option<&(dyn Error + 'static)> {
            Some(&self.0)
        }
    }

    fn io() -> std::io::Error {
        std::io::Error::new(std::io::ErrorKind::NotFound, "no such file")
    }

    #[test]
    fn a_cause_the_message_does_not_say_is_printed_below_it() {
        let f = Failure::from(Silent(io()));
        assert_eq!(f.lines(), ["cannot read the table", "no such file"]);
    }

    #[test]
    fn a_cause_the_message_already_says_is_printed_once() {
        let f = Failure::context("--cam", io());
        assert_eq!(f.lines(), ["--cam: no such file"]);
        let f = Failure::context("--data", Silent(io()));
        assert_eq!(f.lines(), ["--data: cannot read the table", "no such file"]);
        assert_eq!(Failure::message("bad").lines(), ["bad"]);
    }
}
