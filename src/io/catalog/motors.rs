//! The motor catalog (`designs/catalogs/motors.toml`): step motors for the foot release (holding torque,
//! rotor inertia, step angle, pull-out torque against step rate) and gearmotors for the hip drive (a DC or
//! brushless motor with its gearhead). Every entry says where its figures come from and which of them are
//! assumed; the report repeats both.
//!
//! Read by serde: the rows as the file writes them, then the figures in SI. A [`Gearmotor`] is what the
//! hip-motor check (`math::strength::hip_motor`) takes; a [`StepMotorEntry`] becomes the strength
//! checks' `StepMotor` (`From` in `math::strength::step_motor`), which a design file can also give as
//! its own table.

use serde::{Deserialize, Serialize};

use super::quantity::{Angle, AngularSpeed, Positive, Power, Quantity, Torque};
use super::read::{CatalogError, Layout};

/// kg*m^2 per g*cm^2.
pub const KG_M2_PER_G_CM2: f64 = 1e-7;

const LAYOUT: Layout = Layout {
    catalog: "motor",
    rows: &[("step-motor", "model"), ("gearmotor", "model")],
};

/// A catalog step motor (SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepMotorEntry {
    /// Model name.
    pub model: String,
    /// Where the figures come from.
    pub source: String,
    /// Which figures are assumed (empty: all published).
    pub assumed: Vec<String>,
    /// Holding torque, in N*m.
    pub holding_torque_n_m: f64,
    /// The holding torque is a lower bound ("above 80 oz*in"), not a rating.
    pub holding_torque_is_lower_bound: bool,
    /// Rotor inertia, in kg*m^2 (`None`: unknown).
    pub rotor_inertia_kg_m2: Option<f64>,
    /// Full step angle, in rad.
    pub step_angle_rad: f64,
    /// The pull-out curve's full-step rates, in steps/s, increasing (empty: no curve).
    pub pull_out_steps_per_s: Vec<f64>,
    /// The pull-out torque at each rate, in N*m.
    pub pull_out_torque_n_m: Vec<f64>,
}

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
    /// Gearhead efficiency, in (0, 1].
    pub gear_efficiency: f64,
}

/// The motor catalog.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct MotorCatalog {
    /// Step motors, in file order.
    pub step_motors: Vec<StepMotorEntry>,
    /// Gearmotors, in file order.
    pub gearmotors: Vec<Gearmotor>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct MotorFile {
    schema_version: Option<toml::Value>,
    #[serde(default)]
    step_motor: Vec<StepMotorRow>,
    #[serde(default)]
    gearmotor: Vec<GearmotorRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct StepMotorRow {
    model: String,
    source: String,
    #[serde(default)]
    assumed: Vec<String>,
    holding_torque: Quantity<Torque>,
    #[serde(default)]
    holding_torque_is_lower_bound: bool,
    rotor_inertia_g_cm2: Option<Positive>,
    step_angle: Quantity<Angle>,
    #[serde(default)]
    pull_out_steps_per_s: Vec<f64>,
    #[serde(default)]
    pull_out_torque: Vec<Quantity<Torque>>,
    #[serde(default)]
    #[allow(dead_code)]
    note: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct GearmotorRow {
    model: String,
    source: String,
    #[serde(default)]
    assumed: Vec<String>,
    continuous_torque: Quantity<Torque>,
    peak_torque: Quantity<Torque>,
    max_speed: Quantity<AngularSpeed>,
    rated_power: Quantity<Power>,
    gear_ratio: Positive,
    gear_efficiency: Positive,
    #[serde(default)]
    #[allow(dead_code)]
    note: String,
}

fn step_motor(index: usize, row: StepMotorRow) -> Result<StepMotorEntry, CatalogError> {
    let err = |field: &str, message: String| {
        LAYOUT.row_error("step-motor", index, &row.model, field, message)
    };
    let rates = &row.pull_out_steps_per_s;
    if rates.len() != row.pull_out_torque.len() {
        return Err(err(
            "pull-out-torque",
            format!(
                "{} torques for {} step rates",
                row.pull_out_torque.len(),
                rates.len()
            ),
        ));
    }
    if let Some(r) = rates.iter().find(|r| !(r.is_finite() && **r >= 0.0)) {
        return Err(err(
            "pull-out-steps-per-s",
            format!("must be numbers >= 0, got {r}"),
        ));
    }
    if rates.windows(2).any(|w| w[1] <= w[0]) {
        return Err(err(
            "pull-out-steps-per-s",
            "step rates must increase".into(),
        ));
    }
    Ok(StepMotorEntry {
        holding_torque_n_m: row.holding_torque.si(),
        holding_torque_is_lower_bound: row.holding_torque_is_lower_bound,
        rotor_inertia_kg_m2: row.rotor_inertia_g_cm2.map(|j| j.0 * KG_M2_PER_G_CM2),
        step_angle_rad: row.step_angle.si(),
        pull_out_steps_per_s: row.pull_out_steps_per_s,
        pull_out_torque_n_m: row.pull_out_torque.into_iter().map(Quantity::si).collect(),
        model: row.model,
        source: row.source,
        assumed: row.assumed,
    })
}

fn gearmotor(index: usize, row: GearmotorRow) -> Result<Gearmotor, CatalogError> {
    let eff = row.gear_efficiency.0;
    if eff > 1.0 {
        return Err(LAYOUT.row_error(
            "gearmotor",
            index,
            &row.model,
            "gear-efficiency",
            format!("must be <= 1, got {eff}"),
        ));
    }
    Ok(Gearmotor {
        model: row.model,
        source: row.source,
        assumed: row.assumed,
        continuous_torque_n_m: row.continuous_torque.si(),
        peak_torque_n_m: row.peak_torque.si(),
        max_speed_rad_s: row.max_speed.si(),
        rated_power_w: row.rated_power.si(),
        gear_ratio: row.gear_ratio.0,
        gear_efficiency: eff,
    })
}

impl MotorCatalog {
    /// Reads a catalog from TOML text (format: `designs/catalogs/motors.toml`); errors name the entry and
    /// the field.
    pub fn from_toml_str(text: &str) -> Result<Self, CatalogError> {
        let file: MotorFile = LAYOUT.read(text)?;
        LAYOUT.schema(&file.schema_version)?;
        Ok(Self {
            step_motors: file
                .step_motor
                .into_iter()
                .enumerate()
                .map(|(i, r)| step_motor(i, r))
                .collect::<Result<_, _>>()?,
            gearmotors: file
                .gearmotor
                .into_iter()
                .enumerate()
                .map(|(i, r)| gearmotor(i, r))
                .collect::<Result<_, _>>()?,
        })
    }

    /// The step motor of this model.
    pub fn step_motor(&self, model: &str) -> Option<&StepMotorEntry> {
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
        assert!(m.pull_out_steps_per_s.is_empty() && m.rotor_inertia_kg_m2.is_none());
        assert!(!m.assumed.is_empty());
        let nema = &c.step_motors[1];
        assert_eq!(
            nema.pull_out_steps_per_s.len(),
            nema.pull_out_torque_n_m.len()
        );
        assert!((nema.rotor_inertia_kg_m2.unwrap() - 300.0 * KG_M2_PER_G_CM2).abs() < 1e-18);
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
        let down = odd
            .replace("[0, 100]", "[100, 0]")
            .replace("[\"1 N*m\"]", "[\"1 N*m\", \"1 N*m\"]");
        let e = MotorCatalog::from_toml_str(&down).unwrap_err().to_string();
        assert!(
            e.contains("field `pull-out-steps-per-s`: step rates must increase"),
            "{e}"
        );
        let e = MotorCatalog::from_toml_str(&odd.replace("[\"1 N*m\"]", "[\"1 N*m\", \"1 N\"]"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("field `pull-out-torque[1]`: \"1 N\" is a force"),
            "{e}"
        );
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
        let e = super::super::worm_sets::WormSetCatalog::from_toml_str("x = [")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("worm-set catalog, file"), "{e}");
        let e = MotorCatalog::from_toml_str("").unwrap_err().to_string();
        assert!(e.contains("schema-version`: missing (it must be 1)"), "{e}");
        let e = super::super::rollers::FollowerCatalog::from_toml_str("schema-version = 2")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("roller catalog, file") && e.contains("got 2"),
            "{e}"
        );
    }
}
