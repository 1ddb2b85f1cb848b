//! The motor catalog (`designs/catalogs/motors.toml`): step motors for the foot release (holding torque,
//! rotor inertia, step angle, pull-out torque against step rate) and gearmotors for the hip drive (a DC or
//! brushless motor with its gearhead). Every entry says where its figures come from and which of them are
//! assumed; the report repeats both.

use serde::Serialize;

use super::catalog_entry::{entries, parse_text, Entry};
use super::error::StrengthError;
use super::step_motor::{PullOutPoint, StepMotor};
use crate::core::units::Dimension;

/// kg*m^2 per g*cm^2.
pub const KG_M2_PER_G_CM2: f64 = 1e-7;

/// A motor with its gearhead, as it drives the hip cam shaft (SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gearmotor {
    /// Model name (motor and gearhead).
    pub model: String,
    /// Where the figures come from.
    pub source: String,
    /// Which figures are assumed (empty: all published).
    pub assumed: Vec<String>,
    /// Motor continuous (rated) torque, in N*m.
    pub continuous_torque_n_m: f64,
    /// Motor peak (intermittent) torque, in N*m.
    pub peak_torque_n_m: f64,
    /// Motor's highest speed at which the ratings hold, in rad/s.
    pub max_speed_rad_s: f64,
    /// Motor rated power, in W.
    pub rated_power_w: f64,
    /// Gearhead ratio (motor turns per output turn).
    pub gear_ratio: f64,
    /// Gearhead efficiency.
    pub gear_efficiency: f64,
}

impl Gearmotor {
    /// Continuous torque at the output, T_c i eta, in N*m.
    pub fn output_continuous_torque_n_m(&self) -> f64 {
        self.continuous_torque_n_m * self.gear_ratio * self.gear_efficiency
    }

    /// Peak torque at the output, T_p i eta, in N*m.
    pub fn output_peak_torque_n_m(&self) -> f64 {
        self.peak_torque_n_m * self.gear_ratio * self.gear_efficiency
    }

    /// Highest output speed, omega_max / i, in rad/s.
    pub fn output_max_speed_rad_s(&self) -> f64 {
        self.max_speed_rad_s / self.gear_ratio
    }

    /// Rated power at the output, P eta, in W.
    pub fn output_rated_power_w(&self) -> f64 {
        self.rated_power_w * self.gear_efficiency
    }
}

/// The motor catalog.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct MotorCatalog {
    /// Step motors, in file order.
    pub step_motors: Vec<StepMotor>,
    /// Gearmotors, in file order.
    pub gearmotors: Vec<Gearmotor>,
}

const STEP_KEYS: [&str; 10] = [
    "model",
    "source",
    "assumed",
    "holding-torque",
    "holding-torque-is-lower-bound",
    "rotor-inertia-g-cm2",
    "step-angle",
    "pull-out-steps-per-s",
    "pull-out-torque",
    "note",
];

const GEAR_KEYS: [&str; 10] = [
    "model",
    "source",
    "assumed",
    "continuous-torque",
    "peak-torque",
    "max-speed",
    "rated-power",
    "gear-ratio",
    "gear-efficiency",
    "note",
];

fn step_motor(i: usize, v: &toml::Value) -> Result<StepMotor, StrengthError> {
    let e = Entry::new("motor", "step-motor", i, v, "model", &STEP_KEYS)?;
    let rates = e.numbers("pull-out-steps-per-s")?;
    let torques = e.quantities("pull-out-torque", Dimension::Torque)?;
    if rates.len() != torques.len() {
        return Err(e.err(
            "pull-out-torque",
            format!("{} torques for {} step rates", torques.len(), rates.len()),
        ));
    }
    let m = StepMotor {
        model: e.text("model")?,
        source: e.text("source")?,
        assumed: e.texts("assumed")?,
        holding_torque_n_m: e.required("holding-torque", Dimension::Torque)?,
        holding_torque_is_lower_bound: e.flag("holding-torque-is-lower-bound")?,
        rotor_inertia_kg_m2: e
            .number("rotor-inertia-g-cm2")?
            .map(|j| j * KG_M2_PER_G_CM2),
        step_angle_rad: e.required("step-angle", Dimension::Angle)?,
        pull_out: rates
            .into_iter()
            .zip(torques)
            .map(|(r, t)| PullOutPoint {
                step_rate_hz: r,
                torque_n_m: t,
            })
            .collect(),
    };
    m.validate("step-motor")
        .map_err(|x| e.err("pull-out-steps-per-s", x.to_string()))?;
    Ok(m)
}

fn gearmotor(i: usize, v: &toml::Value) -> Result<Gearmotor, StrengthError> {
    let e = Entry::new("motor", "gearmotor", i, v, "model", &GEAR_KEYS)?;
    let eff = e
        .number("gear-efficiency")?
        .ok_or_else(|| e.err("gear-efficiency", "missing".into()))?;
    if eff > 1.0 {
        return Err(e.err("gear-efficiency", format!("must be <= 1, got {eff}")));
    }
    Ok(Gearmotor {
        model: e.text("model")?,
        source: e.text("source")?,
        assumed: e.texts("assumed")?,
        continuous_torque_n_m: e.required("continuous-torque", Dimension::Torque)?,
        peak_torque_n_m: e.required("peak-torque", Dimension::Torque)?,
        max_speed_rad_s: e.required("max-speed", Dimension::AngularSpeed)?,
        rated_power_w: e.required("rated-power", Dimension::Power)?,
        gear_ratio: e
            .number("gear-ratio")?
            .ok_or_else(|| e.err("gear-ratio", "missing".into()))?,
        gear_efficiency: eff,
    })
}

impl MotorCatalog {
    /// Reads a catalog from TOML text (format: `designs/catalogs/motors.toml`); errors name the entry and
    /// the field.
    pub fn from_toml_str(text: &str) -> Result<Self, StrengthError> {
        let top = parse_text("motor", text)?;
        let lists = entries("motor", &top, &["step-motor", "gearmotor"])?;
        let mut out = Self::default();
        for (kind, list) in lists {
            for (i, v) in list.iter().enumerate() {
                match kind {
                    "step-motor" => out.step_motors.push(step_motor(i, v)?),
                    _ => out.gearmotors.push(gearmotor(i, v)?),
                }
            }
        }
        Ok(out)
    }

    /// The step motor of this model.
    pub fn step_motor(&self, model: &str) -> Option<&StepMotor> {
        self.step_motors.iter().find(|m| m.model == model)
    }

    /// The gearmotor of this model.
    pub fn gearmotor(&self, model: &str) -> Option<&Gearmotor> {
        self.gearmotors.iter().find(|m| m.model == model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BUILTIN: &str = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/catalogs/motors.toml"
    ));

    /// The built-in catalog reads; the study's AM23-150-2 carries the brief's 80 oz*in (0.5649 N*m) as a
    /// lower bound, with no pull-out curve and no rotor inertia (the brief gives none).
    #[test]
    fn builtin_catalog_and_the_study_motor() {
        let c = MotorCatalog::from_toml_str(BUILTIN).unwrap();
        let m = c.step_motor("AM23-150-2").unwrap();
        assert!(m.holding_torque_is_lower_bound);
        assert!((m.holding_torque_n_m - 0.564_924).abs() < 1e-6);
        assert!(m.pull_out.is_empty() && m.rotor_inertia_kg_m2.is_none());
        assert!(!m.assumed.is_empty());
        assert!(!c.gearmotors.is_empty());
        for g in &c.gearmotors {
            assert!(
                g.gear_efficiency <= 1.0 && !g.assumed.is_empty(),
                "{}",
                g.model
            );
        }
    }

    /// Errors name the entry and the field.
    #[test]
    fn catalog_errors_name_entry_and_field() {
        let bad = "schema-version = 1\n[[step-motor]]\nmodel = \"X\"\nsource = \"s\"\nholding-torque = \"1 N\"\nstep-angle = \"1.8 deg\"\n";
        let e = MotorCatalog::from_toml_str(bad).unwrap_err().to_string();
        assert!(
            e.contains("step-motor[0] \"X\"") && e.contains("holding-torque"),
            "{e}"
        );
        let odd = "schema-version = 1\n[[step-motor]]\nmodel = \"X\"\nsource = \"s\"\nholding-torque = \"1 N*m\"\nstep-angle = \"1.8 deg\"\npull-out-steps-per-s = [0, 100]\npull-out-torque = [\"1 N*m\"]\n";
        let e = MotorCatalog::from_toml_str(odd).unwrap_err().to_string();
        assert!(e.contains("pull-out-torque"), "{e}");
        let unknown = "schema-version = 1\n[[gearmotor]]\nmodel = \"G\"\ncolour = \"red\"\n";
        let e = MotorCatalog::from_toml_str(unknown)
            .unwrap_err()
            .to_string();
        assert!(e.contains("colour"), "{e}");
    }

    /// Issue 25 item 12: every catalog's errors said "roller catalog", and a missing schema version
    /// "got None".
    #[test]
    fn a_catalog_error_names_its_own_catalog() {
        let unknown = "schema-version = 1\n[[gearmotor]]\nmodel = \"G\"\ncolour = \"red\"\n";
        let e = MotorCatalog::from_toml_str(unknown)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("motor catalog, gearmotor[0]"), "{e}");
        let e = super::super::worm_catalog::WormSetCatalog::from_toml_str("x = [")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("worm-set catalog, file"), "{e}");
        let e = MotorCatalog::from_toml_str("").unwrap_err().to_string();
        assert!(e.contains("schema-version`: missing (it must be 1)"), "{e}");
        let e =
            super::super::follower_catalog::FollowerCatalog::from_toml_str("schema-version = 2")
                .unwrap_err()
                .to_string();
        assert!(
            e.starts_with("roller catalog, file") && e.contains("got 2"),
            "{e}"
        );
    }
}
