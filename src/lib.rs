//! gaitcam: design of the cam and linkage drive of a powered gait orthosis (PGO).
//!
//! Data flow one way, and so do module dependencies (see `docs/architecture.md`):
//!
//! ```text
//! units, tolerance, loads               vocabulary (loads: the load history every check reads)
//! gait          Fourier fits of gait data (rustfft, clarabel)
//! kinematics    vector-loop and four-bar solvers (nalgebra)
//! design        design file: parse, validate, resolve to SI
//! trajectory    both legs' hip trajectories from a design
//! cam           cam synthesis, groove geometry, kinematic checks
//! drive         strength and drive checks of a design's cams (module strength)
//! analysis      one design analysed once: trajectories, loads, cams, strength and drive checks
//! study         a given cam with changed links: forward solve, step length, four-bar drive
//! optimize      link lengths: particle swarm (argmin) + SQP (clarabel)
//! export        manufacturing drawings: DXF, SVG, CSV of the cams
//! report        the run's engineering report (report.html: minijinja template, inline SVG)
//! plot, output  SVG charts, atomic file writes
//! input         bounded reads of regular input files
//! pipeline      the main job: every stage on one design
//! ```
//!
//! The library never prints; the `gaitcam` binary is a thin layer over it.
#![warn(missing_docs)]

pub mod analysis;
pub mod cam;
pub mod check;
pub mod design;
pub mod drive;
pub mod dynamics;
pub mod export;
pub mod forceplate;
pub mod gait;
pub mod input;
pub mod kinematics;
pub mod loads;
pub mod optimize;
pub mod output;
pub mod pipeline;
pub mod plot;
pub mod report;
pub mod strength;
pub mod study;
pub mod tolerance;
pub mod trajectory;
pub mod units;
