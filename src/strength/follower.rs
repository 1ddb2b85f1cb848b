//! Roller (cam) followers: the catalog file, the selection of the smallest adequate follower and its
//! rating life.
//!
//! A catalog (`designs/catalogs/rollers.toml`, editable) lists stud-type cam followers with their roller
//! diameter and width, stud diameter, basic dynamic rating C, basic static rating C0, an optional maximum
//! static load (stud strength), and a track capacity with the track hardness it refers to and the name of
//! the manufacturer's hardness-factor table. Quantities carry units ("16 mm", "3660 N", "0.625 in").
//!
//! **Selection.** The follower must carry F_design x SF, where F_design is the larger of the load path's
//! peak normal force and the load case's simulated follower force. An entry's capacity is
//! min(C0, max static load, track capacity x k(H_cam) / k(H_ref)), with k the entry's hardness-factor table
//! (track capacity rises with track hardness; RBC and IKO publish such tables for a reference of HRC 40).
//! The smallest adequate roller diameter (then width) is selected.
//!
//! **Rating life** (ISO 281 for roller bearings, exponent 10/3, as THK and IKO use for cam followers):
//! L10 = (C / P)^(10/3) 10^6 revolutions, with the cycle's equivalent load
//! P = (sum w_k v_k |F_k|^(10/3) / sum w_k v_k)^(3/10) (w_k time weights, v_k the roller's rolling speed,
//! taken as the pitch-curve speed) and the roller revolutions per stride sum(w_k v_k) T / (pi D).

use std::collections::BTreeMap;

use serde::Serialize;

use super::error::{positive, positive_opt, StrengthError};
use super::material::{interpolate_clamped_above, Material};
use crate::tolerance;
use crate::units::{parse_si, Dimension};

/// Load-life exponent of roller bearings (ISO 281).
pub const ROLLER_LIFE_EXPONENT: f64 = 10.0 / 3.0;

/// The shape of a follower's outer ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum OuterRing {
    /// Cylindrical running surface: line contact.
    Cylindrical,
    /// Crowned running surface: point-like contact, lower track capacity, tolerant of misalignment.
    Crowned,
}

/// A track-capacity hardness-factor table: k(HRC), equal to 1 at the catalog's reference hardness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackFactorTable {
    /// Where the table comes from.
    pub source: String,
    /// Track hardness, Rockwell C, increasing.
    pub hardness_hrc: Vec<f64>,
    /// Factor at each hardness.
    pub factor: Vec<f64>,
}

impl TrackFactorTable {
    /// k at `hrc` by linear interpolation; the last value above the table (conservative, k increases with
    /// hardness); `None` below it.
    pub fn factor_at(&self, hrc: f64) -> Option<f64> {
        let rows: Vec<(f64, f64)> = self
            .hardness_hrc
            .iter()
            .copied()
            .zip(self.factor.iter().copied())
            .collect();
        interpolate_clamped_above(&rows, hrc)
    }
}

/// One catalog follower (SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerEntry {
    /// Designation ("IKO CF 16 WBUUR/SG").
    pub designation: String,
    /// Manufacturer.
    pub manufacturer: String,
    /// Outer-ring shape.
    pub outer_ring: OuterRing,
    /// Roller (outer ring) diameter D, in m.
    pub roller_diameter_m: f64,
    /// Roller (outer ring) width, in m.
    pub roller_width_m: f64,
    /// Stud diameter, in m.
    pub stud_diameter_m: f64,
    /// Basic dynamic load rating C, in N.
    pub dynamic_rating_n: f64,
    /// Basic static load rating C0, in N.
    pub static_rating_n: f64,
    /// Maximum static load set by the stud's strength, in N (if the catalog gives one).
    pub max_static_load_n: Option<f64>,
    /// Track capacity at `track_hardness_hrc`, in N.
    pub track_capacity_n: f64,
    /// The track hardness the capacity refers to, HRC.
    pub track_hardness_hrc: f64,
    /// Name of the hardness-factor table in the catalog.
    pub track_factor_table: String,
    /// Where the figures come from.
    pub source: String,
    /// True when any figure is assumed or estimated rather than published.
    pub assumed: bool,
    /// What is assumed, or anything else to know.
    pub note: String,
}

/// A roller-follower catalog.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerCatalog {
    /// Hardness-factor tables by name.
    pub track_factor_tables: BTreeMap<String, TrackFactorTable>,
    /// The followers, in file order.
    pub followers: Vec<FollowerEntry>,
}

const ENTRY_KEYS: [&str; 15] = [
    "designation",
    "manufacturer",
    "outer-ring",
    "roller-diameter",
    "roller-width",
    "stud-diameter",
    "dynamic-rating",
    "static-rating",
    "max-static-load",
    "track-capacity",
    "track-hardness-hrc",
    "track-factor-table",
    "source",
    "assumed",
    "note",
];

impl FollowerCatalog {
    /// Reads a catalog from TOML text (see `designs/catalogs/rollers.toml` for the format). Unknown keys,
    /// missing fields, quantities of the wrong dimension and references to missing tables are errors that
    /// name the entry and the field.
    pub fn from_toml_str(text: &str) -> Result<Self, StrengthError> {
        let top: toml::Table = toml::from_str(text).map_err(|e| StrengthError::Catalog {
            entry: "file".into(),
            field: "-".into(),
            message: e.to_string(),
        })?;
        let file_err = |field: &str, message: String| StrengthError::Catalog {
            entry: "file".into(),
            field: field.into(),
            message,
        };
        for key in top.keys() {
            if !["schema-version", "track-factor-tables", "follower"].contains(&key.as_str()) {
                return Err(file_err(
                    key,
                    "unknown key (expected schema-version, track-factor-tables, follower)".into(),
                ));
            }
        }
        match top.get("schema-version").and_then(toml::Value::as_integer) {
            Some(1) => {}
            other => {
                return Err(file_err(
                    "schema-version",
                    format!("must be 1, got {other:?}"),
                ))
            }
        }
        let mut tables = BTreeMap::new();
        if let Some(t) = top.get("track-factor-tables") {
            let t = t
                .as_table()
                .ok_or_else(|| file_err("track-factor-tables", "must be a table".into()))?;
            for (name, v) in t {
                tables.insert(name.clone(), parse_table(name, v)?);
            }
        }
        let list = top
            .get("follower")
            .and_then(toml::Value::as_array)
            .ok_or_else(|| file_err("follower", "needs at least one [[follower]] entry".into()))?;
        let mut followers = Vec::with_capacity(list.len());
        for (i, v) in list.iter().enumerate() {
            followers.push(parse_entry(i, v, &tables)?);
        }
        if followers.is_empty() {
            return Err(file_err(
                "follower",
                "needs at least one [[follower]] entry".into(),
            ));
        }
        Ok(Self {
            track_factor_tables: tables,
            followers,
        })
    }

    /// The first entry whose roller diameter equals `diameter_m` within `tolerance::CATALOG_DIAMETER_M`.
    pub fn entry_with_diameter(&self, diameter_m: f64) -> Option<&FollowerEntry> {
        self.followers
            .iter()
            .find(|e| (e.roller_diameter_m - diameter_m).abs() < tolerance::CATALOG_DIAMETER_M)
    }

    /// The entry with this designation.
    pub fn entry_named(&self, designation: &str) -> Option<&FollowerEntry> {
        self.followers.iter().find(|e| e.designation == designation)
    }

    /// The follower in use: the named entry when a designation is given, else the first entry with
    /// the roller diameter.
    pub fn entry_in_use(
        &self,
        designation: Option<&str>,
        diameter_m: f64,
    ) -> Option<&FollowerEntry> {
        match designation {
            Some(d) => self.entry_named(d),
            None => self.entry_with_diameter(diameter_m),
        }
    }

    /// The entry whose roller diameter is nearest to `diameter_m` (first of equals).
    pub fn nearest_diameter(&self, diameter_m: f64) -> &FollowerEntry {
        let mut best = &self.followers[0];
        for e in &self.followers {
            if (e.roller_diameter_m - diameter_m).abs()
                < (best.roller_diameter_m - diameter_m).abs()
            {
                best = e;
            }
        }
        best
    }
}

fn parse_table(name: &str, v: &toml::Value) -> Result<TrackFactorTable, StrengthError> {
    let entry = format!("track-factor-tables.{name}");
    let err = |field: &str, message: String| StrengthError::Catalog {
        entry: entry.clone(),
        field: field.into(),
        message,
    };
    let t = v
        .as_table()
        .ok_or_else(|| err("-", "must be a table".into()))?;
    for key in t.keys() {
        if !["source", "hardness-hrc", "factor"].contains(&key.as_str()) {
            return Err(err(
                key,
                "unknown key (expected source, hardness-hrc, factor)".into(),
            ));
        }
    }
    let numbers = |field: &str| -> Result<Vec<f64>, StrengthError> {
        let a = t
            .get(field)
            .and_then(toml::Value::as_array)
            .ok_or_else(|| err(field, "missing array".into()))?;
        a.iter()
            .map(|x| {
                x.as_float()
                    .or_else(|| x.as_integer().map(|i| i as f64))
                    .ok_or_else(|| err(field, format!("expected numbers, got {x}")))
            })
            .collect()
    };
    let hardness = numbers("hardness-hrc")?;
    let factor = numbers("factor")?;
    if hardness.len() != factor.len() || hardness.len() < 2 {
        return Err(err(
            "factor",
            "needs as many factors as hardnesses, at least 2".into(),
        ));
    }
    if hardness
        .windows(2)
        .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(err("hardness-hrc", "must increase".into()));
    }
    if factor.iter().any(|f| !(f.is_finite() && *f > 0.0)) {
        return Err(err("factor", "factors must be > 0".into()));
    }
    let source = t
        .get("source")
        .and_then(toml::Value::as_str)
        .ok_or_else(|| err("source", "missing (say where the table comes from)".into()))?
        .to_string();
    Ok(TrackFactorTable {
        source,
        hardness_hrc: hardness,
        factor,
    })
}

fn parse_entry(
    index: usize,
    v: &toml::Value,
    tables: &BTreeMap<String, TrackFactorTable>,
) -> Result<FollowerEntry, StrengthError> {
    let t = v.as_table().ok_or_else(|| StrengthError::Catalog {
        entry: format!("follower[{index}]"),
        field: "-".into(),
        message: "must be a table".into(),
    })?;
    let name = t
        .get("designation")
        .and_then(toml::Value::as_str)
        .unwrap_or("?");
    let entry = format!("follower[{index}] \"{name}\"");
    let err = |field: &str, message: String| StrengthError::Catalog {
        entry: entry.clone(),
        field: field.into(),
        message,
    };
    for key in t.keys() {
        if !ENTRY_KEYS.contains(&key.as_str()) {
            return Err(err(
                key,
                format!("unknown key (expected one of {})", ENTRY_KEYS.join(", ")),
            ));
        }
    }
    let text = |field: &str| -> Result<String, StrengthError> {
        t.get(field)
            .and_then(toml::Value::as_str)
            .map(str::to_string)
            .ok_or_else(|| err(field, "missing text".into()))
    };
    let quantity = |field: &str, dim: Dimension| -> Result<Option<f64>, StrengthError> {
        match t.get(field) {
            None => Ok(None),
            Some(toml::Value::String(s)) => {
                let v = parse_si(s, dim).map_err(|e| err(field, e.to_string()))?;
                positive(field, v).map_err(|_| err(field, format!("must be > 0, got \"{s}\"")))?;
                Ok(Some(v))
            }
            Some(other) => Err(err(
                field,
                format!(
                    "expected a quantity with its unit, e.g. \"{}\", got {other}",
                    dim.example()
                ),
            )),
        }
    };
    let required = |field: &str, dim: Dimension| -> Result<f64, StrengthError> {
        quantity(field, dim)?.ok_or_else(|| {
            err(
                field,
                format!("missing (a {dim}, e.g. \"{}\")", dim.example()),
            )
        })
    };
    let outer_ring = match text("outer-ring")?.as_str() {
        "cylindrical" => OuterRing::Cylindrical,
        "crowned" => OuterRing::Crowned,
        other => {
            return Err(err(
                "outer-ring",
                format!("must be \"cylindrical\" or \"crowned\", got \"{other}\""),
            ))
        }
    };
    let hardness = t
        .get("track-hardness-hrc")
        .and_then(|x| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)))
        .filter(|h| h.is_finite())
        .ok_or_else(|| {
            err(
                "track-hardness-hrc",
                "missing finite number (Rockwell C)".into(),
            )
        })?;
    let table = text("track-factor-table")?;
    let factors = tables.get(&table).ok_or_else(|| {
        err(
            "track-factor-table",
            format!("no table \"{table}\" under [track-factor-tables]"),
        )
    })?;
    if factors.factor_at(hardness).is_none() {
        return Err(err(
            "track-hardness-hrc",
            format!("HRC {hardness} is below table \"{table}\""),
        ));
    }
    let assumed = match t.get("assumed") {
        Some(toml::Value::Boolean(b)) => *b,
        Some(other) => {
            return Err(err(
                "assumed",
                format!("must be true or false, got {other}"),
            ))
        }
        None => {
            return Err(err(
                "assumed",
                "missing (true if any figure is assumed or estimated)".into(),
            ))
        }
    };
    let note = t
        .get("note")
        .and_then(toml::Value::as_str)
        .unwrap_or("")
        .to_string();
    if assumed && note.trim().is_empty() {
        return Err(err(
            "note",
            "an assumed entry must say what is assumed".into(),
        ));
    }
    let e = FollowerEntry {
        designation: text("designation")?,
        manufacturer: text("manufacturer")?,
        outer_ring,
        roller_diameter_m: required("roller-diameter", Dimension::Length)?,
        roller_width_m: required("roller-width", Dimension::Length)?,
        stud_diameter_m: required("stud-diameter", Dimension::Length)?,
        dynamic_rating_n: required("dynamic-rating", Dimension::Force)?,
        static_rating_n: required("static-rating", Dimension::Force)?,
        max_static_load_n: quantity("max-static-load", Dimension::Force)?,
        track_capacity_n: required("track-capacity", Dimension::Force)?,
        track_hardness_hrc: hardness,
        track_factor_table: table,
        source: text("source")?,
        assumed,
        note,
    };
    positive_opt("max-static-load", e.max_static_load_n)
        .map_err(|x| err("max-static-load", x.to_string()))?;
    Ok(e)
}

/// Default safety factor on the design force for the follower selection (`hip-cam.follower-safety-factor`):
/// THK's static safety factor for impact loads is 2 to 3, and walking loads start with a heel strike.
pub const DEFAULT_SAFETY_FACTOR: f64 = 2.0;

/// The design's roller follower.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerSpec {
    /// Catalog designation of the follower in use; `None`: the first catalog entry of the diameter.
    pub designation: Option<String>,
    /// Roller diameter the cam was synthesised with, in m.
    pub roller_diameter_m: f64,
    /// Roller width (contact length), in m. Default: the width of the catalog entry of this diameter,
    /// else of the entry nearest in diameter (the report says which).
    pub roller_width_m: Option<f64>,
    /// Roller material. Default: bearing steel, E = 208 GPa, nu = 0.3, 58 HRC.
    pub roller_material: Material,
    /// Safety factor on the design force for the selection. Default 2.0 (THK's static safety factor for
    /// impact loads is 2 to 3; walking loads start with a heel strike).
    pub safety_factor: f64,
    /// Required L10 life, in hours of walking. Default: none (life reported, not checked).
    pub required_life_h: Option<f64>,
}

impl FollowerSpec {
    /// Checks the fields.
    pub fn validate(&self) -> Result<(), StrengthError> {
        positive("follower.roller_diameter_m", self.roller_diameter_m)?;
        positive_opt("follower.roller_width_m", self.roller_width_m)?;
        self.roller_material.validate("follower.roller_material")?;
        positive("follower.safety_factor", self.safety_factor)?;
        positive_opt("follower.required_life_h", self.required_life_h)
    }
}

/// What limits a candidate's capacity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CapacityLimit {
    /// The basic static rating C0.
    StaticRating,
    /// The stud's maximum static load.
    StudStrength,
    /// The track capacity scaled to the cam's hardness.
    TrackCapacity,
}

impl CapacityLimit {
    /// Words for reports.
    pub fn label(self) -> &'static str {
        match self {
            Self::StaticRating => "the basic static rating C0",
            Self::StudStrength => "the stud's maximum static load",
            Self::TrackCapacity => "the track capacity",
        }
    }
}

/// One catalog entry rated for this cam.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateRating {
    /// Designation.
    pub designation: String,
    /// Roller diameter, in m.
    pub roller_diameter_m: f64,
    /// Outer-ring shape.
    pub outer_ring: OuterRing,
    /// Track capacity scaled to the cam's hardness, in N (`None`: the cam's hardness is unknown).
    pub track_capacity_scaled_n: Option<f64>,
    /// The capacity, min of C0, stud strength and scaled track capacity, in N.
    pub capacity_n: f64,
    /// What sets the capacity.
    pub limited_by: CapacityLimit,
    /// capacity >= required capacity.
    pub adequate: bool,
    /// The entry has assumed figures.
    pub assumed: bool,
}

/// The result of the follower selection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerSelection {
    /// The force the follower is sized for, in N.
    pub design_force_n: f64,
    /// The safety factor applied.
    pub safety_factor: f64,
    /// design force x safety factor, in N.
    pub required_capacity_n: f64,
    /// The cam's hardness used for the track-capacity scaling, HRC.
    pub cam_hardness_hrc: Option<f64>,
    /// Every entry, rated.
    pub candidates: Vec<CandidateRating>,
    /// Index into `candidates` of the smallest adequate entry, if any.
    pub selected: Option<usize>,
}

impl FollowerSelection {
    /// The selected candidate.
    pub fn selected(&self) -> Option<&CandidateRating> {
        self.selected.map(|i| &self.candidates[i])
    }
}

/// Rates one entry on a cam of hardness `cam_hrc` (see the module doc).
pub fn rate_entry(
    catalog: &FollowerCatalog,
    e: &FollowerEntry,
    cam_hrc: Option<f64>,
    required_n: f64,
) -> CandidateRating {
    let table = &catalog.track_factor_tables[&e.track_factor_table];
    let track = cam_hrc.map(|h| {
        let reference = table.factor_at(e.track_hardness_hrc).unwrap_or(1.0);
        // Below the table the factor is unknown: rate the track as carrying nothing (not adequate).
        table
            .factor_at(h)
            .map_or(0.0, |k| e.track_capacity_n * k / reference)
    });
    let mut capacity = e.static_rating_n;
    let mut limited_by = CapacityLimit::StaticRating;
    if let Some(stud) = e.max_static_load_n {
        if stud < capacity {
            capacity = stud;
            limited_by = CapacityLimit::StudStrength;
        }
    }
    if let Some(t) = track {
        if t < capacity {
            capacity = t;
            limited_by = CapacityLimit::TrackCapacity;
        }
    }
    CandidateRating {
        designation: e.designation.clone(),
        roller_diameter_m: e.roller_diameter_m,
        outer_ring: e.outer_ring,
        track_capacity_scaled_n: track,
        capacity_n: capacity,
        limited_by,
        adequate: capacity >= required_n,
        assumed: e.assumed,
    }
}

/// Rates every entry and selects the smallest adequate one (roller diameter, then width, then file order).
pub fn select_follower(
    catalog: &FollowerCatalog,
    design_force_n: f64,
    safety_factor: f64,
    cam: &Material,
) -> FollowerSelection {
    let required = design_force_n * safety_factor;
    let candidates: Vec<CandidateRating> = catalog
        .followers
        .iter()
        .map(|e| rate_entry(catalog, e, cam.hardness_hrc, required))
        .collect();
    let mut selected: Option<usize> = None;
    for (i, c) in candidates.iter().enumerate() {
        if !c.adequate {
            continue;
        }
        let better = match selected {
            None => true,
            Some(j) => {
                let (a, b) = (&catalog.followers[i], &catalog.followers[j]);
                (a.roller_diameter_m, a.roller_width_m) < (b.roller_diameter_m, b.roller_width_m)
            }
        };
        if better {
            selected = Some(i);
        }
    }
    FollowerSelection {
        design_force_n,
        safety_factor,
        required_capacity_n: required,
        cam_hardness_hrc: cam.hardness_hrc,
        candidates,
        selected,
    }
}

/// The rating life of a follower over the gait cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RatingLife {
    /// Cycle equivalent load P, in N.
    pub equivalent_load_n: f64,
    /// Roller revolutions per stride.
    pub revolutions_per_stride: f64,
    /// L10 life, in roller revolutions.
    pub l10_revolutions: f64,
    /// L10 life, in strides.
    pub l10_strides: f64,
    /// L10 life, in hours of walking.
    pub l10_hours: f64,
}

/// Rating life (module doc) from the loads `forces_n`, rolling speeds `speeds_m_s` and time weights
/// `weights` (summing to 1 over a stride) at the phases; `None` when the roller does not roll or carries
/// nothing.
pub fn rating_life(
    dynamic_rating_n: f64,
    roller_diameter_m: f64,
    stride_period_s: f64,
    forces_n: &[f64],
    speeds_m_s: &[f64],
    weights: &[f64],
) -> Option<RatingLife> {
    let mut rolled = 0.0;
    let mut damage = 0.0;
    for ((f, v), w) in forces_n.iter().zip(speeds_m_s).zip(weights) {
        rolled += w * v.abs();
        damage += w * v.abs() * f.abs().powf(ROLLER_LIFE_EXPONENT);
    }
    if !(rolled > 0.0 && damage > 0.0) {
        return None;
    }
    let p = (damage / rolled).powf(1.0 / ROLLER_LIFE_EXPONENT);
    let revs_per_stride = rolled * stride_period_s / (std::f64::consts::PI * roller_diameter_m);
    let l10 = (dynamic_rating_n / p).powf(ROLLER_LIFE_EXPONENT) * 1e6;
    let strides = l10 / revs_per_stride;
    Some(RatingLife {
        equivalent_load_n: p,
        revolutions_per_stride: revs_per_stride,
        l10_revolutions: l10,
        l10_strides: strides,
        l10_hours: strides * stride_period_s / 3600.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = r#"
schema-version = 1
[track-factor-tables.rbc]
source = "RBC Table 1"
hardness-hrc = [26, 40, 58]
factor = [0.45, 1.0, 2.78]

[[follower]]
designation = "A"
manufacturer = "X"
outer-ring = "cylindrical"
roller-diameter = "0.75 in"
roller-width = "0.5 in"
stud-diameter = "0.375 in"
dynamic-rating = "1000 lbf"
static-rating = "8000 N"
track-capacity = "5000 N"
track-hardness-hrc = 40
track-factor-table = "rbc"
source = "test"
assumed = true
note = "made up for the test"

[[follower]]
designation = "B"
manufacturer = "X"
outer-ring = "crowned"
roller-diameter = "16 mm"
roller-width = "11 mm"
stud-diameter = "6 mm"
dynamic-rating = "3660 N"
static-rating = "3650 N"
max-static-load = "1950 N"
track-capacity = "1040 N"
track-hardness-hrc = 40
track-factor-table = "rbc"
source = "test"
assumed = false
"#;

    fn cam(hrc: Option<f64>) -> Material {
        Material {
            name: "cam".into(),
            youngs_modulus_pa: 205e9,
            poisson: 0.29,
            hardness_hrc: hrc,
            yield_strength_pa: None,
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        }
    }

    #[test]
    fn reads_units_and_tables() {
        let c = FollowerCatalog::from_toml_str(SMALL).unwrap();
        assert_eq!(c.followers.len(), 2);
        let a = &c.followers[0];
        assert!((a.roller_diameter_m - 0.01905).abs() < 1e-15);
        assert!((a.dynamic_rating_n - 4_448.221_615_260_5).abs() < 1e-9);
        assert_eq!(c.followers[1].max_static_load_n, Some(1950.0));
        assert!((c.track_factor_tables["rbc"].factor_at(49.0).unwrap() - 1.89).abs() < 1e-12);
        assert_eq!(c.entry_with_diameter(0.016).unwrap().designation, "B");
        assert!(c.entry_with_diameter(0.01524).is_none());
        assert_eq!(c.nearest_diameter(0.01524).designation, "B");
    }

    #[test]
    fn errors_name_entry_and_field() {
        let bad = SMALL.replace("roller-width = \"11 mm\"", "roller-widht = \"11 mm\"");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("follower[1] \"B\"") && e.contains("roller-widht") && e.contains("unknown"),
            "{e}"
        );
        let bad = SMALL.replace("static-rating = \"8000 N\"", "static-rating = \"8000 mm\"");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("follower[0] \"A\"") && e.contains("static-rating") && e.contains("force"),
            "{e}"
        );
        let bad = SMALL.replace("static-rating = \"8000 N\"", "static-rating = 8000");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("with its unit"), "{e}");
        let bad = SMALL.replace("note = \"made up for the test\"", "");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("assumed entry must say"), "{e}");
        let bad = SMALL.replace(
            "track-factor-table = \"rbc\"\nsource = \"test\"\nassumed = false",
            "track-factor-table = \"iko\"\nsource = \"test\"\nassumed = false",
        );
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("no table \"iko\""), "{e}");
    }

    /// 3000 N x SF 2 = 6000 N. On a 58 HRC cam: A: min(C0 8000, 5000 x 2.78) = 8000 (static rating);
    /// B: min(3650, 1950, 1040 x 2.78 = 2891.2) = 1950 (stud). Only A is adequate, although B is smaller.
    /// On a 30 HRC cam (k = 0.45 + (0.55)(4/14) = 0.60714): A's track carries 3035.7 N < 6000: none adequate.
    #[test]
    fn selection_scales_track_capacity_with_hardness() {
        let c = FollowerCatalog::from_toml_str(SMALL).unwrap();
        let s = select_follower(&c, 3000.0, 2.0, &cam(Some(58.0)));
        assert_eq!(s.required_capacity_n, 6000.0);
        assert_eq!(s.candidates[0].capacity_n, 8000.0);
        assert_eq!(s.candidates[0].limited_by, CapacityLimit::StaticRating);
        assert!((s.candidates[1].track_capacity_scaled_n.unwrap() - 2891.2).abs() < 1e-9);
        assert_eq!(s.candidates[1].limited_by, CapacityLimit::StudStrength);
        assert_eq!(s.selected().unwrap().designation, "A");
        let soft = select_follower(&c, 3000.0, 2.0, &cam(Some(30.0)));
        assert!((soft.candidates[0].capacity_n - 5000.0 * (0.45 + 0.55 * 4.0 / 14.0)).abs() < 1e-9);
        assert_eq!(soft.selected, None);
        // A small load picks the smaller roller.
        let light = select_follower(&c, 500.0, 2.0, &cam(Some(58.0)));
        assert_eq!(light.selected().unwrap().designation, "B");
    }

    /// Constant load F = C / 2 rolling steadily: P = F, L10 = 2^(10/3) 10^6 = 10.079e6 revolutions.
    /// Roller D = 20 mm rolling at 0.1 m/s for a 1 s stride: 0.1 / (pi 0.02) = 1.5915 rev per stride.
    #[test]
    fn rating_life_constant_load() {
        let n = 10;
        let w = vec![0.1; n];
        let l = rating_life(10_000.0, 0.02, 1.0, &vec![5000.0; n], &vec![0.1; n], &w).unwrap();
        assert!((l.equivalent_load_n - 5000.0).abs() < 1e-9);
        assert!((l.l10_revolutions - 2f64.powf(10.0 / 3.0) * 1e6).abs() < 1e-3);
        assert!((l.revolutions_per_stride - 0.1 / (std::f64::consts::PI * 0.02)).abs() < 1e-12);
        assert!((l.l10_hours - l.l10_strides / 3600.0).abs() < 1e-9);
        assert_eq!(rating_life(1.0, 0.02, 1.0, &[0.0], &[0.0], &[1.0]), None);
    }
}
