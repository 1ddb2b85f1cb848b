//! Strength and drive checks: will the parts of a design survive the user's weight and the walking loads,
//! and which part fails by how much.
//!
//! Input: the mechanism state at every phase from the cam synthesis ([`DriveState`], conventions in
//! `load_path`) and a [`StrengthInput`] (load case, materials, catalog, shaft, worm sets, motors, foot
//! release), all SI. Output: a [`StrengthReport`] with every check as {id, value, limit, unit, margin,
//! safety factor, pass, method, location}, the checks that could not be evaluated and why, and the numbers
//! behind them. A failing check is a value; `Err` is only for bad input.
//!
//! ```text
//! hip moment M(t) (peak envelope or CSV curve)
//!   -> load_path    coupler force, cam normal force N (pressure angle), guide side load, cam torque T
//!   -> follower     smallest catalog roller carrying max(|N|, simulated) x SF; rating life
//!   -> contact      Hertz stress on the loaded flank at every phase (hertz, material)
//!   -> shaft        bent by the follower's design force max(|N|, simulated); least diameter (von Mises,
//!                   DE-Goodman), the preferred size selected (shaft_sizes), r2 lower bound for the optimizer
//!   -> motor/worm   motor torque, speed, power through the hip reducer; self-locking, overload, AGMA
//!   (shaft torsion and drive: this cam's torque plus the other cams' on its shaft, `shared_shaft`)
//! foot release: crank-slider wheel torque under the test ground force, release motion, worm, step motor
//! ```
//!
//! **One shape per part.** Each part's module holds its formulas, its report type and one function
//! `check_<part>(input, loads) -> (Report, CheckList[, worm-set reports])`: `hip_drive` (load-path peaks,
//! motor and reducer), `follower` (selection, rating life; the catalog it selects from is read by `io::catalog`),
//! `contact` (`analyse_contact`), `shaft`, `foot_release_drive` (self-locked test load, release motion,
//! worm set, step motor), with `worm`, `motor`, `step_motor` and `hip_motor` checking the drive parts they
//! are given; `worm_selection` rates the catalog's worm sets. [`check_strength`] (`run`) calls them in
//! data-flow order and appends their lists into the [`StrengthReport`]; [`StrengthInput`] (`input`) is
//! what they read. Shared vocabulary: `check` (the record), `load_path` (the statics at every phase),
//! `hertz`, `material`, `report` (the whole report), `error`. Adding a check to a part touches that
//! part's file (and `docs/strength.md`). This module (a map: no logic here) depends only on
//! `crate::core` (units, tolerance, loads, check) and the catalog rows of `crate::io::catalog` (and
//! `crate::math::kinematics` in tests). Methods, validity ranges and sources: `docs/strength.md`.

pub(crate) use crate::core::check;
pub mod contact;
pub mod error;
pub mod follower;
pub mod foot_release;
pub mod foot_release_drive;
pub mod hertz;
pub mod hip_drive;
pub mod hip_motor;
pub mod input;
pub mod load_path;
pub mod material;
pub mod motor;
pub mod operating;
pub mod report;
pub mod run;
pub mod shaft;
pub mod shaft_sizes;
pub mod shared_shaft;
pub mod step_motor;
pub mod worm;
pub mod worm_selection;

#[cfg(test)]
mod tests;

pub use crate::core::check::{Check, CheckList, Location, NotEvaluated, Sense};
pub use contact::{ContactReport, Flank};
pub use error::StrengthError;
pub use follower::{FollowerSelection, FollowerSpec};
pub use foot_release::{FootReleaseGeometry, FootReleaseInput};
pub use input::StrengthInput;
pub use load_path::{DriveState, HipLinkage, PhaseLoads};
pub use material::Material;
pub use motor::{Motor, MotorKind};
pub use report::{is_cam_part_check, StrengthReport, WormGearReport, CAM_PART_CHECKS};
pub use run::check_strength;
pub use shaft::{ShaftSpec, ShaftSupports};
pub use shared_shaft::{OtherCams, SharedShaft};
pub use step_motor::{PullOutPoint, StepMotor};
pub use worm::{WheelMaterial, WormGeometry};
