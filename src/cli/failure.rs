//! A command failure (exit 2) as an `anyhow` chain of the library's typed errors, and the lines it is
//! printed as.

/// A failure the CLI words itself (no cause below it).
pub fn message(text: impl Into<String>) -> anyhow::Error {
    anyhow::Error::msg(text.into())
}

/// `cause` put in the words of the command line: printed as `{context}: {cause}`, the cause kept in the
/// chain.
pub fn context<E>(context: impl std::fmt::Display, cause: E) -> anyhow::Error
where
    E: std::error::Error + Send + Sync + 'static,
{
    let text = format!("{context}: {cause}");
    anyhow::Error::new(cause).context(text)
}

/// The lines to print: the failure itself, then each cause in its chain that the lines before it do not
/// already say (most errors include their cause in their own message).
pub fn lines(error: &anyhow::Error) -> Vec<String> {
    let mut said = String::new();
    let mut lines = Vec::new();
    for cause in error.chain() {
        let text = cause.to_string();
        if lines.is_empty() || !said.contains(&text) {
            said.push_str(&text);
            lines.push(text);
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;
    use std::fmt;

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
        let f = anyhow::Error::new(Silent(io()));
        assert_eq!(lines(&f), ["cannot read the table", "no such file"]);
    }

    #[test]
    fn a_cause_the_message_already_says_is_printed_once() {
        assert_eq!(lines(&context("--cam", io())), ["--cam: no such file"]);
        let f = context("--data", Silent(io()));
        assert_eq!(lines(&f), ["--data: cannot read the table", "no such file"]);
        assert_eq!(lines(&message("bad")), ["bad"]);
    }
}
