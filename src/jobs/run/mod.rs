//! The main job (`gaitcam run`): every stage that exists, in data-flow order, on one design, and the
//! files it writes (moved here from `pipeline/`, issue 26). The drawings' bore and keyway are decided as
//! `gaitcam export` decides them (`export::bore::drawing_options`), and the Pareto front is that of
//! `gaitcam optimize --pareto` (`jobs::optimize::pareto_front`, from the same spec and limits).
//!
//! All results are computed first and written afterwards as one folder, swapped in whole
//! ([`crate::io::output::replace_folder`]): a run that fails or is killed part-way leaves the previous run's
//! complete folder, and a run never leaves a file of an earlier run beside its own. Progress is reported
//! through a callback; the library never prints.

mod files;
mod job;
pub mod studies;
pub mod text;
pub use job::{default_out_dir, run, RunError, RunReport};
