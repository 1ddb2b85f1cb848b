//! [`check_strength`]: every part's check in data-flow order (the module map in `strength`'s doc), their
//! check lists appended into one [`StrengthReport`].

use std::collections::BTreeMap;

use super::check::CheckList;
use super::error::StrengthError;
use super::input::StrengthInput;
use super::load_path::{cycle_weights, hip_drive_loads, validate_states, DriveState};
use super::report::StrengthReport;
use super::{contact, follower, foot_release_drive, hip_drive, shaft, shared_shaft};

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
