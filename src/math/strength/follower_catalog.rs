//! The roller-follower catalog file and its parser.
//!
//! A catalog (`designs/catalogs/rollers.toml`, editable) lists stud-type cam followers with their roller
//! diameter and width, stud diameter, basic dynamic rating C, basic static rating C0, an optional maximum
//! static load (stud strength), and a track capacity with the track hardness it refers to and the name of
//! the manufacturer's hardness-factor table. Quantities carry units ("16 mm", "3660 N", "0.625 in").

use std::collections::BTreeMap;

use serde::Serialize;

use super::error::{positive, positive_opt, StrengthError};
use super::material::interpolate_clamped_above;
use crate::core::tolerance;
use crate::core::units::{parse_si, Dimension};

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
            catalog: "roller",
            entry: "file".into(),
            field: "-".into(),
            message: e.to_string(),
        })?;
        let file_err = |field: &str, message: String| StrengthError::Catalog {
            catalog: "roller",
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
        match top.get("schema-version") {
            Some(toml::Value::Integer(1)) => {}
            other => {
                return Err(file_err(
                    "schema-version",
                    match other {
                        None => "missing (it must be 1)".to_string(),
                        Some(v) => format!("must be 1, got {v}"),
                    },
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
        catalog: "roller",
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
        catalog: "roller",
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
        catalog: "roller",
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
