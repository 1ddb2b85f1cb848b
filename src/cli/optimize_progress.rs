//! The optimizer's progress bar (indicatif): on a terminal only, not with `--quiet`.

use gaitcam::optimize::{OptimizeSpec, Progress};
use std::io::IsTerminal;
use std::sync::Arc;

/// A progress bar, or nothing off a terminal.
pub struct Bar(Option<indicatif::ProgressBar>);

impl Bar {
    /// A bar for an optimization of `spec` (by candidate roller, or by global iteration), when `show`
    /// and stderr is a terminal.
    pub fn new(show: bool, spec: &OptimizeSpec) -> Self {
        Bar((show && std::io::stderr().is_terminal()).then(|| {
            let b = indicatif::ProgressBar::new(if spec.choose_roller {
                0
            } else {
                spec.iterations
            });
            b.set_style(
                indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg}")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            b.set_prefix(if spec.choose_roller {
                "rollers"
            } else {
                "global search"
            });
            b
        }))
    }

    /// The optimizer's progress callback, moving the bar.
    pub fn callback(&self) -> Arc<dyn Fn(Progress) + Send + Sync> {
        let bar = self.0.clone();
        Arc::new(move |p| {
            let Some(b) = &bar else { return };
            match p {
                Progress::Global {
                    iteration,
                    of,
                    best_cost,
                } => {
                    b.set_length(of);
                    b.set_position(iteration);
                    b.set_message(format!("last cost {best_cost:.5}"));
                }
                Progress::Local { start } => {
                    b.set_message(format!("local refinement from start {start} done"))
                }
                Progress::Roller { done, of } => {
                    b.set_length(of as u64);
                    b.set_position(done as u64);
                    b.set_message("candidate rollers optimized");
                }
            }
        })
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}
