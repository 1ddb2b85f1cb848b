//! The design-file fields of the drive train: the motor and worm-set catalogs (`[strength] motor-catalog`,
//! `worm-catalog`), and the parts a design names from them: `[foot-release] motor = "<model>"` or a
//! `[foot-release.motor]` table of the design's own figures, `[foot-release] worm = "<designation>"` or a
//! `[foot-release.worm]` table, `[hip-cam] motor = "<gearmotor model>"` or a `[hip-cam.motor]` table.

use super::problems::Problems;
use super::reader::Section;
use crate::core::units::Dimension::*;
use crate::math::strength::motor_catalog::{Gearmotor, MotorCatalog};
use crate::math::strength::worm_catalog::WormSetCatalog;
use crate::math::strength::{StepMotor, WormGeometry};

/// The built-in motor catalog (`designs/catalogs/motors.toml`).
pub const BUILTIN_MOTORS: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/catalogs/motors.toml"
));
/// The built-in worm-set catalog (`designs/catalogs/worm_sets.toml`).
pub const BUILTIN_WORM_SETS: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/catalogs/worm_sets.toml"
));

/// The drive catalogs a design uses.
#[derive(Debug, Clone, Default)]
pub struct DriveCatalogs {
    /// Motors.
    pub motors: MotorCatalog,
    /// Worm sets.
    pub worm_sets: WormSetCatalog,
    /// Where the motors came from.
    pub motor_source: String,
    /// Where the worm sets came from.
    pub worm_source: String,
}

fn read_or_builtin<T>(
    s: &Section,
    key: &str,
    builtin: (&str, &str),
    base_dir: &std::path::Path,
    parse: impl Fn(&str) -> Result<T, crate::math::strength::StrengthError>,
    p: &mut Problems,
) -> (T, String) {
    let fallback = || parse(builtin.1).expect("built-in catalog parses");
    if !s.has(key) {
        return (fallback(), format!("built-in {}", builtin.0));
    }
    let rel = s.string(key, None, p);
    let path = base_dir.join(&rel);
    // The same bounded, regular-file-only reader as every other input (a FIFO blocked, /dev/zero
    // read without bound).
    match crate::io::input::read_text(&path).map(|t| parse(&t)) {
        Ok(Ok(c)) => (c, path.display().to_string()),
        Ok(Err(e)) => {
            p.push(s.path_of(key), format!("{}: {e}", path.display()));
            (fallback(), rel)
        }
        Err(e) => {
            p.push(
                s.path_of(key),
                format!("cannot read \"{}\": {e}", path.display()),
            );
            (fallback(), rel)
        }
    }
}

/// The motor and worm-set catalogs of `[strength]` (paths relative to the design file) or the built-in ones.
pub fn drive_catalogs(s: &Section, base_dir: &std::path::Path, p: &mut Problems) -> DriveCatalogs {
    let (motors, ms) = read_or_builtin(
        s,
        "motor-catalog",
        ("designs/catalogs/motors.toml", BUILTIN_MOTORS),
        base_dir,
        MotorCatalog::from_toml_str,
        p,
    );
    let (worm_sets, ws) = read_or_builtin(
        s,
        "worm-catalog",
        ("designs/catalogs/worm_sets.toml", BUILTIN_WORM_SETS),
        base_dir,
        WormSetCatalog::from_toml_str,
        p,
    );
    DriveCatalogs {
        motors,
        worm_sets,
        motor_source: ms,
        worm_source: ws,
    }
}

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
            Some(m) => (m.clone(), Some(name.to_string())),
            None => {
                let known = c
                    .motors
                    .step_motors
                    .iter()
                    .map(|m| m.model.as_str())
                    .collect();
                unknown(p, f.path_of("motor"), "step motor", name, known);
                (c.motors.step_motors[0].clone(), None)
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
            Some(e) => (e.set.clone(), Some(name.to_string())),
            None => {
                let known = c
                    .worm_sets
                    .sets
                    .iter()
                    .map(|s| s.set.designation.as_str())
                    .collect();
                unknown(p, f.path_of("worm"), "worm-set", name, known);
                (c.worm_sets.sets[0].set.clone(), None)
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
