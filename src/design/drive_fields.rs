//! The design-file fields of the drive train: the parts a design names from the motor and worm-set
//! catalogs (`catalog_fields`): `[foot-release] motor = "<model>"` or a
//! `[foot-release.motor]` table of the design's own figures, `[foot-release] worm = "<designation>"` or a
//! `[foot-release.worm]` table, `[hip-cam] motor = "<gearmotor model>"` or a `[hip-cam.motor]` table.

use super::catalog_fields::DriveCatalogs;
use super::problems::Problems;
use super::reader::Section;
use crate::core::units::Dimension::*;
use crate::io::catalog::motors::Gearmotor;
use crate::math::strength::{StepMotor, WormGeometry};

/// A `[foot-release.motor]` table: the design's own step motor figures (`model`, `rated-torque` = holding
/// torque, `step-angle` default 1.8 deg). No pull-out curve and no rotor inertia: the checks at speed are
/// then not evaluated, and say so.
fn step_motor_table(m: &Section, p: &mut Problems) -> StepMotor {
    if let Some(k) = m.str_value("kind") {
        if k != "step" {
            p.push(
                m.path_of("kind"),
                format!("the foot release's motor is a step motor (\"step\"), got \"{k}\""),
            );
        }
    }
    let mut assumed = Vec::new();
    if !m.has("step-angle") {
        assumed.push("step angle 1.8 deg (default; the design does not state it)".to_string());
    }
    let motor = StepMotor {
        model: m.string("model", Some(""), p),
        source: format!("the design file's [{}] table", m.path()),
        assumed,
        holding_torque_n_m: m.positive("rated-torque", Torque, None, p),
        holding_torque_is_lower_bound: false,
        rotor_inertia_kg_m2: None,
        step_angle_rad: m.positive("step-angle", Angle, Some(1.8f64.to_radians()), p),
        pull_out: Vec::new(),
    };
    m.finish(p);
    motor
}

/// The stand-in for a step motor a catalog without step motors does not have: a refused design's value,
/// never checked.
fn no_step_motor(name: &str) -> StepMotor {
    StepMotor {
        model: name.to_string(),
        source: String::new(),
        assumed: Vec::new(),
        holding_torque_n_m: f64::NAN,
        holding_torque_is_lower_bound: false,
        rotor_inertia_kg_m2: None,
        step_angle_rad: f64::NAN,
        pull_out: Vec::new(),
    }
}

/// The stand-in for a worm set a catalog without sets does not have (as `no_step_motor`).
fn no_worm_set(name: &str) -> WormGeometry {
    WormGeometry {
        designation: name.to_string(),
        wheel_teeth: 1,
        starts: 1,
        wheel_pitch_diameter_m: f64::NAN,
        worm_pitch_diameter_m: f64::NAN,
        normal_pressure_angle_rad: f64::NAN,
        friction_coefficient: f64::NAN,
        center_distance_m: None,
        face_width_m: None,
        wheel_material: crate::math::strength::WheelMaterial::Other,
        bending_stress_factor_pa: None,
        catalog_output_torque_n_m: None,
        catalog_speed_rad_s: None,
    }
}

fn unknown(p: &mut Problems, path: String, kind: &str, name: &str, known: Vec<&str>) {
    p.push(
        path,
        format!(
            "\"{name}\" is not in the {kind} catalog; it has: {}",
            known.join(", ")
        ),
    );
}

/// `[foot-release] motor`: a catalog model (the second value) or the design's own table.
pub fn foot_release_motor(
    f: &Section,
    c: &DriveCatalogs,
    p: &mut Problems,
) -> (StepMotor, Option<String>) {
    if let Some(name) = f.str_value("motor") {
        return match c.motors.step_motor(name) {
            Some(m) => (StepMotor::from(m), Some(name.to_string())),
            None => {
                let known = c
                    .motors
                    .step_motors
                    .iter()
                    .map(|m| m.model.as_str())
                    .collect();
                unknown(p, f.path_of("motor"), "step motor", name, known);
                // The design is refused; a catalog without step motors stands in no motor at all.
                let stand_in = c.motors.step_motors.first().map(StepMotor::from);
                (stand_in.unwrap_or_else(|| no_step_motor(name)), None)
            }
        };
    }
    let empty = toml::Table::new();
    let m = f
        .section("motor", true, p)
        .unwrap_or_else(|| Section::absent(&f.path_of("motor"), &empty));
    (step_motor_table(&m, p), None)
}

/// `[foot-release] worm`: a catalog designation (the second value) or the design's own table.
pub fn foot_release_worm(
    f: &Section,
    c: &DriveCatalogs,
    p: &mut Problems,
) -> (WormGeometry, Option<String>) {
    if let Some(name) = f.str_value("worm") {
        return match c.worm_sets.set_named(name) {
            Some(e) => (WormGeometry::from(e), Some(name.to_string())),
            None => {
                let known = c
                    .worm_sets
                    .sets
                    .iter()
                    .map(|s| s.designation.as_str())
                    .collect();
                unknown(p, f.path_of("worm"), "worm-set", name, known);
                // The design is refused; a catalog without sets stands in no set at all.
                let stand_in = c.worm_sets.sets.first().map(WormGeometry::from);
                (stand_in.unwrap_or_else(|| no_worm_set(name)), None)
            }
        };
    }
    let empty = toml::Table::new();
    let w = f
        .section("worm", true, p)
        .unwrap_or_else(|| Section::absent(&f.path_of("worm"), &empty));
    (super::strength_fields::worm(&w, p), None)
}

/// `[hip-cam] motor = "<model>"`: a catalog gearmotor on the cam shaft (`None` when the key is a table or
/// absent).
pub fn hip_gearmotor(c: &Section, cat: &DriveCatalogs, p: &mut Problems) -> Option<Gearmotor> {
    let name = c.str_value("motor")?;
    match cat.motors.gearmotor(name) {
        Some(g) => Some(g.clone()),
        None => {
            let known = cat
                .motors
                .gearmotors
                .iter()
                .map(|g| g.model.as_str())
                .collect();
            unknown(p, c.path_of("motor"), "gearmotor", name, known);
            None
        }
    }
}
