//! gaitcam: design of the cam and linkage drive of a powered gait orthosis (PGO).
//!
//! Data flow one way, and so do module dependencies. Layers, lowest first: each imports only itself and
//! the layers above it in this list (`docs/architecture.md` has the tree, what each layer may import, the
//! data flow of `gaitcam run` and where a change goes; `layers_tests` holds the code to this order).
//!
//! ```text
//! core       vocabulary: units, tolerances, scalars, legs and joints, sampling, the check record, loads
//! io         bounded input reads; atomic writes and run folders; SVG charts
//! math       gait fits (rustfft, clarabel), linkage kinematics (nalgebra), strength formulas, the
//!            walking dynamics' engine, force-plate recordings
//! solve      solvers generic over the problem: SQP (dual QP, clarabel), multi-start, swarm, phase one
//! design     design file: parse, validate, resolve to SI
//! stages     a design's trajectories, the PGO walked (its loads), cams and drive checks; one analysis
//! study      a given cam with changed links: step length, four-bar drive, tolerances
//! optimize   link lengths: the cam problem (solve's traits), roller choice, Pareto, the optimized design
//! export     manufacturing drawings: DXF, SVG, CSV of the cams; interchange files
//! render     what people read: text, CSV and JSON tables, SVG charts, report.html (minijinja)
//! jobs       one function per command: run (the main job), cam, check, export, optimize, study, ...
//! ```
//!
//! ```no_run
//! // The library without the command line (examples/analyse_design.rs has more).
//! let design = gaitcam::design::load_design(&gaitcam::design::DesignSource::builtin(), &[])?;
//! let analysis = gaitcam::stages::analysis::Analysis::full(&design)?;
//! let failed = analysis.checks().iter().filter(|r| !r.check.pass).count();
//! println!("{}: {failed} checks fail", design.name);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The library never prints; the `gaitcam` binary is a thin layer over it.
#![warn(missing_docs)]

pub mod core;
pub mod design;
pub mod export;
pub mod io;
pub mod jobs;
pub mod math;
pub mod optimize;
pub mod render;
pub mod solve;
pub mod stages;
pub mod study;

#[cfg(test)]
mod layers_tests;
