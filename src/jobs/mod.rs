//! One library function per command: a design (or a request) in, a result value out. The command line
//! (`src/cli/`) parses its arguments, calls the job, renders the value (text through the library's text
//! functions, JSON by serialising the value) and maps it to an exit code; a browser front end calls the
//! same functions. A job never prints, never reads the terminal and takes no command-line type; progress
//! goes through a callback. Outcomes (a check fails, no cam can be made) are values; `Err` is bad input
//! or an internal failure.
//!
//! May import every layer below it (core to render); nothing but the binary imports it.

pub mod cam;
pub mod check;
pub mod export;
pub mod fit;
pub mod forceplate;
pub mod optimize;
pub mod run;
pub mod simulate;
pub mod study;
pub mod validate;
