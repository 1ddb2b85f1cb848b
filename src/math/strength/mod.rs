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
//! motor and reducer), `follower` (selection, rating life; its catalog parser in `follower_catalog`),
//! `contact` (`analyse_contact`), `shaft`, `foot_release_drive` (self-locked test load, release motion,
//! worm set, step motor), with `worm`, `motor`, `step_motor` and `hip_motor` checking the drive parts they
//! are given. [`check_strength`] calls them in data-flow order and appends their lists. Shared vocabulary:
//! `check` (the record), `load_path` (the statics at every phase), `hertz`, `material`, `report` (the
//! whole report), `error`. Adding a check to a part touches that part's file (and `docs/strength.md`).
//! This module depends only on `crate::core::units`, `crate::core::tolerance`, `crate::core::loads` (and
//! `crate::math::kinematics` in tests). Methods, validity ranges and sources: `docs/strength.md`.

pub(crate) use crate::core::check;
pub(crate) mod catalog_entry;
pub mod contact;
pub mod error;
pub mod follower;
pub mod follower_catalog;
pub mod foot_release;
pub mod foot_release_drive;
pub mod hertz;
pub mod hip_drive;
pub mod hip_motor;
pub mod load_path;
pub mod material;
pub mod motor;
pub mod motor_catalog;

pub mod operating;
pub mod report;
pub mod shaft;
pub mod shaft_sizes;
pub mod shared_shaft;
pub mod step_motor;
pub mod worm;
pub mod worm_catalog;

#[cfg(test)]
mod tests;

use std::collections::BTreeMap;

pub use crate::core::check::{Check, CheckList, Location, NotEvaluated, Sense};
pub use contact::{ContactReport, Flank};
pub use error::StrengthError;
pub use follower::{FollowerCatalog, FollowerEntry, FollowerSelection, FollowerSpec};
pub use foot_release::{FootReleaseGeometry, FootReleaseInput};
pub use load_path::{DriveState, HipLinkage, PhaseLoads};
pub use material::Material;
pub use motor::{Motor, MotorKind};
pub use report::{is_cam_part_check, StrengthReport, WormGearReport, CAM_PART_CHECKS};
pub use shaft::{ShaftSpec, ShaftSupports};
pub use shared_shaft::{OtherCams, SharedShaft};
pub use step_motor::{PullOutPoint, StepMotor};
pub use worm::{WheelMaterial, WormGeometry};

use crate::core::loads::LoadHistory;
use error::positive;
use load_path::{cycle_weights, hip_drive_loads, validate_states};

/// Everything the strength checks need besides the mechanism states (SI units throughout).
#[derive(Debug, Clone, PartialEq)]
pub struct StrengthInput {
    /// Duration of one stride, in s.
    pub stride_period_s: f64,
    /// Crank length and guide offset of the hip linkage.
    pub hip_linkage: HipLinkage,
    /// The loads of one stride: the hip moment (a peak or a curve), a simulated follower force.
    pub loads: LoadHistory,
    /// The cam's material (hardness for the track capacity and the allowable contact stress).
    pub cam_material: Material,
    /// The design's roller follower.
    pub follower: FollowerSpec,
    /// The roller-follower catalog (`FollowerCatalog::from_toml_str`).
    pub catalog: FollowerCatalog,
    /// The cam shaft.
    pub shaft: ShaftSpec,
    /// The hip drive's worm reducer (motor -> cam shaft). None: motor demand not computed.
    pub hip_reducer: Option<WormGeometry>,
    /// The hip drive's motor behind `hip_reducer`. None: motor not checked.
    pub hip_motor: Option<Motor>,
    /// A gearmotor on the cam shaft (module `hip_motor`). None: not checked.
    pub hip_gearmotor: Option<motor_catalog::Gearmotor>,
    /// The foot-release drive, if the design has one.
    pub foot_release: Option<FootReleaseInput>,
    /// The other cams on the cam's shaft (the knee cam on the hip cam's) and whether this cam's checks
    /// include the shaft's drive (module `shared_shaft`). Default: alone on its shaft, with its drive.
    pub shared_shaft: SharedShaft,
}

impl StrengthInput {
    /// Checks every field; errors name the field path.
    pub fn validate(&self) -> Result<(), StrengthError> {
        positive("stride_period_s", self.stride_period_s)?;
        positive(
            "hip_linkage.crank_length_m",
            self.hip_linkage.crank_length_m,
        )?;
        error::finite(
            "hip_linkage.guide_offset_m",
            self.hip_linkage.guide_offset_m,
        )?;
        self.loads.validate()?;
        self.cam_material.validate("cam_material")?;
        self.follower.validate()?;
        self.shaft.validate()?;
        if let Some(w) = &self.hip_reducer {
            w.validate("hip_reducer")?;
        }
        if let Some(m) = &self.hip_motor {
            m.validate("hip_motor")?;
        }
        if let Some(f) = &self.foot_release {
            f.validate()?;
        }
        Ok(())
    }
}

/// Runs every strength and drive check on a design (see the module doc).
pub fn check_strength(
    input: &StrengthInput,
    states: &[DriveState],
) -> Result<StrengthReport, StrengthError> {
    input.validate()?;
    validate_states(states)?;
    let phases = hip_drive_loads(states, &input.hip_linkage, &input.loads.moment)?;
    let fractions: Vec<f64> = phases.iter().map(|p| p.stride_fraction).collect();
    let weights = cycle_weights(&fractions);
    let envelope = input.loads.moment.is_envelope();
    let mut list = CheckList::default();
    let mut worm_gears = BTreeMap::new();

    // The shaft's torque: this cam's and the other cams' on it (the drive and the shaft's torsion).
    let shaft_phases = shared_shaft::shaft_phases(&phases, &input.shared_shaft, envelope);
    let (hip_drive, checks, gears) =
        hip_drive::check_hip_drive(input, &phases, &shaft_phases, &weights);
    list.append(checks);
    worm_gears.extend(gears);
    // One follower force for the follower, its contact and the shaft it bends (issue 14, item 7).
    let force = follower::DesignForce::new(
        hip_drive.normal_force_peak_n.value,
        input.loads.follower_force_peak_n,
    );
    let (follower, checks, width, width_source) =
        follower::check_follower(input, &phases, &weights, &force);
    list.append(checks);
    let (contact, contact_checks) = contact::analyse_contact(
        &phases,
        &contact::ContactSetup {
            roller_diameter_m: input.follower.roller_diameter_m,
            roller_width_m: width,
            roller_width_source: width_source,
            cam: &input.cam_material,
            roller: &input.follower.roller_material,
            envelope,
            simulated_force_n: input.loads.follower_force_peak_n,
        },
    );
    list.append(contact_checks);
    let (shaft, checks) = shaft::check_shaft(input, &phases, &shaft_phases, envelope, &force);
    list.append(checks);
    let foot_release = input.foot_release.as_ref().map(|f| {
        let (report, checks, gears) =
            foot_release_drive::check_foot_release(f, input.stride_period_s);
        list.append(checks);
        worm_gears.extend(gears);
        report
    });

    Ok(StrengthReport {
        all_pass: list.checks.iter().all(|c| c.pass),
        checks: list.checks,
        not_evaluated: list.not_evaluated,
        hip_drive,
        follower,
        contact,
        shaft,
        worm_gears,
        foot_release,
    })
}
