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
//!   -> shaft        least diameter (von Mises, DE-Goodman), r2 lower bound for the optimizer
//!   -> motor/worm   motor torque, speed, power through the hip reducer; self-locking, overload, AGMA
//! foot release: crank-slider wheel torque under the test ground force, release motion, worm, step motor
//! ```
//!
//! Module files, one per part: `check` (the record), `load_path`, `follower`, `hertz`, `contact`,
//! `material`, `shaft`, `worm`, `motor`, `foot_release`, `report`, `error`. This module depends only on
//! `crate::units`, `crate::tolerance` (and `crate::kinematics` in tests). Methods, validity ranges and
//! sources: `docs/strength.md`.

pub(crate) use crate::check;
pub(crate) mod catalog_entry;
pub mod contact;
pub mod error;
pub mod follower;
pub mod foot_release;
pub mod foot_release_drive;
pub mod hertz;
pub mod hip_motor;
pub mod load_path;
pub mod material;
pub mod motor;
pub mod motor_catalog;

pub mod operating;
pub mod report;
pub mod shaft;
pub mod step_motor;
pub mod worm;
pub mod worm_catalog;

#[cfg(test)]
mod tests;

use std::collections::BTreeMap;

pub use crate::check::{Check, CheckList, Location, NotEvaluated, Sense};
pub use contact::{ContactReport, Flank};
pub use error::StrengthError;
pub use follower::{FollowerCatalog, FollowerEntry, FollowerSelection, FollowerSpec};
pub use foot_release::{FootReleaseGeometry, FootReleaseInput};
pub use load_path::{DriveState, HipLinkage, PhaseLoads};
pub use material::Material;
pub use motor::{Motor, MotorKind};
pub use report::{StrengthReport, WormGearReport};
pub use shaft::{ShaftSpec, ShaftSupports};
pub use step_motor::{PullOutPoint, StepMotor};
pub use worm::{WheelMaterial, WormGeometry};

use crate::loads::{HipMoment, LoadHistory};
use error::positive;
use load_path::{cycle_weights, hip_drive_loads, validate_states};
use motor::{MotorDemand, MotorPoint};
use report::{FollowerReport, HipDriveReport, Peak};
use worm::{check_worm, WormDemand};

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
    let phases = hip_drive_loads(states, &input.hip_linkage, &input.loads.hip_moment)?;
    let fractions: Vec<f64> = phases.iter().map(|p| p.stride_fraction).collect();
    let weights = cycle_weights(&fractions);
    let envelope = input.loads.hip_moment.is_envelope();
    let mut list = CheckList::default();
    let mut worm_gears = BTreeMap::new();

    let hip_drive = hip_drive_report(input, &phases, &weights, &mut list, &mut worm_gears);
    let (follower, width, width_source) = follower_report(
        input,
        &phases,
        &weights,
        hip_drive.normal_force_peak_n.value,
        &mut list,
    );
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
    let shaft = shaft_report(input, &phases, envelope, &mut list);
    let foot_release = input.foot_release.as_ref().map(|f| {
        foot_release_drive::foot_release_report(
            f,
            input.stride_period_s,
            &mut list,
            &mut worm_gears,
        )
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

fn peak_by(phases: &[PhaseLoads], value: impl Fn(&PhaseLoads) -> f64) -> Peak {
    let best = phases
        .iter()
        .max_by(|a, b| value(a).abs().total_cmp(&value(b).abs()))
        .expect("at least two phases (validated)");
    Peak {
        value: value(best).abs(),
        location: Location::stride(best.stride_fraction, best.time_s),
    }
}

fn load_basis(load: &HipMoment) -> String {
    match load {
        HipMoment::Envelope { peak_n_m } => format!(
            "hip moment envelope: |M| = {peak_n_m} N*m applied at every phase (no hip-moment curve given); \
             forces, torques and powers are upper bounds, both groove flanks are checked at every phase"
        ),
        HipMoment::Curve { samples } => format!("hip-moment curve of {} samples, linear between samples", samples.len()),
    }
}

fn hip_drive_report(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    weights: &[f64],
    list: &mut CheckList,
    worm_gears: &mut BTreeMap<String, WormGearReport>,
) -> HipDriveReport {
    let envelope = input.loads.hip_moment.is_envelope();
    let basis = load_basis(&input.loads.hip_moment);
    let cam_torque = peak_by(phases, |p| p.cam_torque_n_m);
    let mut motor_phases = Vec::new();
    let mut motor = None;
    match &input.hip_reducer {
        Some(worm) => {
            motor_phases = phases
                .iter()
                .map(|p| {
                    let power = if envelope { p.cam_power_w.abs() } else { p.cam_power_w };
                    motor::through_reducer(worm, power, p.cam_speed_rad_s)
                })
                .collect::<Vec<MotorPoint>>();
            let at = |k: usize| Location::stride(phases[k].stride_fraction, phases[k].time_s);
            let argmax = |f: &dyn Fn(&MotorPoint) -> f64| {
                (0..motor_phases.len()).max_by(|&a, &b| f(&motor_phases[a]).total_cmp(&f(&motor_phases[b]))).unwrap_or(0)
            };
            let kt = argmax(&|m| m.torque_n_m.abs());
            let ks = argmax(&|m| m.speed_rad_s);
            let kp = argmax(&|m| m.power_w);
            let rms = motor_phases.iter().zip(weights).map(|(m, w)| w * m.torque_n_m * m.torque_n_m).sum::<f64>().sqrt();
            let demand = MotorDemand {
                torque_peak_n_m: motor_phases[kt].torque_n_m.abs(),
                torque_peak_location: at(kt),
                torque_rms_n_m: Some(rms),
                speed_peak_rad_s: motor_phases[ks].speed_rad_s,
                speed_peak_location: at(ks),
                power_peak_w: motor_phases[kp].power_w,
                power_peak_location: at(kp),
                basis: basis.clone(),
            };
            match &input.hip_motor {
                Some(m) => list.append(motor::check_motor("hip", m, &demand)),
                None => list.skip("motor.hip", "no hip motor given: the demand at the worm is reported, not checked"),
            }
            let (report, checks) = check_worm(
                "hip",
                worm,
                &WormDemand {
                    holding_torque_n_m: cam_torque.value,
                    holding_location: cam_torque.location,
                    holding_basis: "peak cam shaft torque over the cycle".into(),
                    running_torque_n_m: cam_torque.value,
                    worm_speed_peak_rad_s: demand.speed_peak_rad_s,
                    self_locking_required: false,
                    overload_safety_factor: 1.0,
                },
            );
            list.append(checks);
            worm_gears.insert("hip".to_string(), report);
            motor = Some(demand);
        }
        None if input.hip_gearmotor.is_some() => {}
        None if input.hip_motor.is_some() => list.skip(
            "motor.hip",
            "a hip motor behind a reducer is given but no hip reducer: motor torque and power not computed",
        ),
        None => list.skip(
            "motor.hip",
            "no hip motor given: motor torque and power not computed (the cam shaft torque and power are reported)",
        ),
    }
    let demand = hip_motor::hip_demand(phases, weights, &basis);
    if let Some(g) = &input.hip_gearmotor {
        list.append(hip_motor::check_gearmotor(
            g,
            &demand,
            "named by the design",
        ));
    }
    HipDriveReport {
        envelope,
        load_basis: basis,
        hip_moment_peak_n_m: input.loads.hip_moment.peak_n_m(),
        coupler_force_peak_n: peak_by(phases, |p| p.coupler_force_n),
        normal_force_peak_n: peak_by(phases, |p| p.normal_force_n),
        side_force_peak_n: peak_by(phases, |p| p.side_force_n),
        pressure_angle_peak_rad: peak_by(phases, |p| p.pressure_angle_rad),
        cam_torque_peak_n_m: cam_torque,
        cam_power_peak_w: peak_by(phases, |p| p.cam_power_w),
        motor,
        demand,
        phases: phases.to_vec(),
        motor_phases,
    }
}

/// The follower report and checks; returns it with the contact width and where the width comes from.
fn follower_report(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    weights: &[f64],
    normal_peak_n: f64,
    list: &mut CheckList,
) -> (FollowerReport, f64, String) {
    let spec = &input.follower;
    let catalog = &input.catalog;
    let (design_force, force_basis) = match input.loads.follower_force_peak_n {
        Some(f) if f > normal_peak_n => (
            f,
            format!("the load case's simulated {f:.0} N (load path peak {normal_peak_n:.0} N)"),
        ),
        _ => (
            normal_peak_n,
            format!("the load path's peak normal force {normal_peak_n:.0} N"),
        ),
    };
    let selection = follower::select_follower(
        catalog,
        design_force,
        spec.safety_factor,
        &input.cam_material,
    );
    let method =
        "capacity = min(C0, stud max static load, track capacity x k(H_cam) / k(H_ref)) >= F x SF \
                  (catalog track-capacity hardness factors)";
    let hardness_note = match input.cam_material.hardness_hrc {
        Some(h) => format!("track capacities scaled to the cam's HRC {h}"),
        None => "the cam's hardness is unknown: track capacity not applied".to_string(),
    };
    match selection.selected() {
        Some(sel) => {
            let e = &catalog.followers[selection.selected.unwrap_or(0)];
            list.push(
                Check::at_most(
                    "follower.selection",
                    selection.required_capacity_n,
                    sel.capacity_n,
                    "N",
                )
                .describe(format!(
                    "smallest catalog follower carrying {force_basis} x SF {}: {} (D = {:.2} mm)",
                    spec.safety_factor,
                    sel.designation,
                    sel.roller_diameter_m * 1e3
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(format!(
                    "limited by {}; {hardness_note}",
                    sel.limited_by.label()
                ))
                .note(if e.assumed {
                    format!("catalog entry has assumed figures: {}", e.note)
                } else {
                    format!("source: {}", e.source)
                }),
            );
            list.push(
                Check::at_least("follower.diameter", spec.roller_diameter_m, sel.roller_diameter_m, "m")
                    .describe(format!(
                        "design roller diameter {:.2} mm against the smallest adequate catalog roller {:.2} mm",
                        spec.roller_diameter_m * 1e3,
                        sel.roller_diameter_m * 1e3
                    ))
                    .method(method)
                    .at(Location::WholeCycle),
            );
        }
        None => {
            let best = selection
                .candidates
                .iter()
                .map(|c| c.capacity_n)
                .fold(0.0, f64::max);
            list.push(
                Check::at_most(
                    "follower.selection",
                    selection.required_capacity_n,
                    best,
                    "N",
                )
                .describe(format!(
                    "no catalog follower carries {force_basis} x SF {}",
                    spec.safety_factor
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(hardness_note.clone()),
            );
            list.skip("follower.diameter", "no catalog follower is adequate");
        }
    }
    let in_use = catalog.entry_in_use(spec.designation.as_deref(), spec.roller_diameter_m);
    let mut rating_life = None;
    match in_use {
        Some(e) => {
            let r = follower::rate_entry(
                catalog,
                e,
                input.cam_material.hardness_hrc,
                selection.required_capacity_n,
            );
            list.push(
                Check::at_most(
                    "follower.capacity",
                    selection.required_capacity_n,
                    r.capacity_n,
                    "N",
                )
                .describe(format!(
                    "the design's roller {} against {force_basis} x SF {}",
                    e.designation, spec.safety_factor
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(format!("limited by {}", r.limited_by.label())),
            );
            let forces: Vec<f64> = phases.iter().map(|p| p.normal_force_n).collect();
            let speeds: Vec<f64> = phases.iter().map(|p| p.pitch_speed_m_s).collect();
            rating_life = follower::rating_life(
                e.dynamic_rating_n,
                e.roller_diameter_m,
                input.stride_period_s,
                &forces,
                &speeds,
                weights,
            );
            match (spec.required_life_h, rating_life) {
                (Some(req), Some(life)) => list.push(
                    Check::at_least("follower.rating_life", life.l10_hours, req, "h")
                        .describe(format!("L10 life of {} over the gait cycle (P = {:.0} N)", e.designation, life.equivalent_load_n))
                        .method("L10 = (C / P)^(10/3) 1e6 rev (ISO 281), P cube-mean over the cycle weighted by rolling")
                        .at(Location::WholeCycle),
                ),
                (None, _) => list.skip("follower.rating_life", "no required life given (life is reported)"),
                (Some(_), None) => list.skip("follower.rating_life", "the roller does not roll or carries no load"),
            }
        }
        None => {
            let reason = format!(
                "the design's roller ({:.2} mm) is not in the catalog: its ratings are unknown",
                spec.roller_diameter_m * 1e3
            );
            list.skip("follower.capacity", reason.clone());
            list.skip("follower.rating_life", reason);
        }
    }
    let (width, source) = match (spec.roller_width_m, in_use) {
        (Some(w), _) => (w, "design".to_string()),
        (None, Some(e)) => (e.roller_width_m, format!("catalog entry {}", e.designation)),
        (None, None) => {
            let e = catalog.nearest_diameter(spec.roller_diameter_m);
            (
                e.roller_width_m,
                format!(
                    "assumed: width of {}, the catalog entry nearest in diameter",
                    e.designation
                ),
            )
        }
    };
    (
        FollowerReport {
            roller_diameter_m: spec.roller_diameter_m,
            in_use: in_use.map(|e| e.designation.clone()),
            selection,
            rating_life,
        },
        width,
        source,
    )
}

fn shaft_report(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    envelope: bool,
    list: &mut CheckList,
) -> shaft::ShaftReport {
    let forces: Vec<f64> = phases.iter().map(|p| p.normal_force_n).collect();
    let torques: Vec<f64> = phases
        .iter()
        .map(|p| {
            if envelope {
                p.cam_torque_n_m.abs()
            } else {
                p.cam_torque_n_m
            }
        })
        .collect();
    let fractions: Vec<f64> = phases.iter().map(|p| p.stride_fraction).collect();
    let spec = &input.shaft;
    let r = shaft::analyse_shaft(
        spec,
        &forces,
        &torques,
        &fractions,
        envelope,
        0.5 * input.follower.roller_diameter_m,
    );
    let time_of = |t: f64| t * input.stride_period_s;
    let method = format!(
        "static: d = (16 n sqrt(4 M^2 + 3 T^2) / (pi S_y))^(1/3) (von Mises, Shigley sec. 7-4) = {:.2} mm; \
         fatigue: DE-Goodman (Shigley eq. 7-8) = {}",
        r.static_diameter_m * 1e3,
        r.fatigue_diameter_m.map_or("not evaluated".to_string(), |d| format!("{:.2} mm", d * 1e3))
    );
    match spec.diameter_m {
        Some(d) => list.push(
            Check::at_least("shaft.diameter", d, r.least_diameter_m, "m")
                .describe(format!("chosen cam shaft diameter against the least for bending {:.1} N*m and torsion {:.1} N*m", r.bending_peak_n_m, r.torque_peak_n_m))
                .method(method)
                .at(Location::stride(r.static_stride_fraction, time_of(r.static_stride_fraction))),
        ),
        None => list.skip("shaft.diameter", format!("no shaft diameter chosen; the least is {:.2} mm ({method})", r.least_diameter_m * 1e3)),
    }
    if r.fatigue_diameter_m.is_none() {
        list.skip("shaft.fatigue", "the shaft material needs ultimate_strength_pa and endurance_limit_pa for the fatigue check");
    }
    let closest = phases
        .iter()
        .min_by(|a, b| {
            a.roller_radius_from_cam_centre_m
                .total_cmp(&b.roller_radius_from_cam_centre_m)
        })
        .expect("validated: at least two phases");
    list.push(
        Check::at_least("shaft.r2_min", closest.roller_radius_from_cam_centre_m, r.r2_lower_bound_m, "m")
            .describe(format!(
                "least cam-centre to roller-centre distance against shaft radius + hub wall + roller radius + clearance \
                 = {:.2} + {:.2} + {:.2} + {:.2} mm",
                0.5 * r.diameter_used_m * 1e3,
                spec.hub_wall_m * 1e3,
                r.roller_radius_m * 1e3,
                spec.clearance_m * 1e3
            ))
            .method("r2_min = d/2 + hub wall + R_roller + clearance (the optimizer's lower bound on r2)")
            .at(Location::stride(closest.stride_fraction, closest.time_s)),
    );
    r
}
