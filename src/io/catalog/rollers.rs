//! The roller-follower catalog (`designs/catalogs/rollers.toml`, editable): stud-type cam followers with
//! their roller diameter and width, stud diameter, basic dynamic rating C, basic static rating C0, an
//! optional maximum static load (stud strength), and a track capacity with the track hardness it refers
//! to and the name of the manufacturer's hardness-factor table. Quantities carry units ("16 mm",
//! "3660 N", "0.625 in").
//!
//! Read by serde: [`FollowerRow`] and [`TrackTableRow`] are the file's rows (unknown keys refused),
//! [`FollowerEntry`] and [`TrackFactorTable`] the figures in SI that the follower selection
//! (`math::strength::follower`) rates. Checks across fields (a table that exists, a hardness inside it,
//! an assumed row that says what is assumed) follow the rows' reading, with the same row and field names.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::quantity::{Force, Length, Quantity};
use super::read::{CatalogError, Layout};
use crate::core::tolerance;

const LAYOUT: Layout = Layout {
    catalog: "roller",
    rows: &[("follower", "designation")],
};

/// The shape of a follower's outer ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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
    /// Track hardness, Rockwell C, increasing (at least two).
    pub hardness_hrc: Vec<f64>,
    /// Factor at each hardness (> 0).
    pub factor: Vec<f64>,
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

/// The file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RollerFile {
    schema_version: Option<toml::Value>,
    #[serde(default)]
    track_factor_tables: BTreeMap<String, TrackTableRow>,
    #[serde(default)]
    follower: Vec<FollowerRow>,
}

/// A `[track-factor-tables.<name>]` table as the file writes it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct TrackTableRow {
    source: String,
    hardness_hrc: Vec<f64>,
    factor: Vec<f64>,
}

/// A `[[follower]]` row as the file writes it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct FollowerRow {
    designation: String,
    manufacturer: String,
    outer_ring: OuterRing,
    roller_diameter: Quantity<Length>,
    roller_width: Quantity<Length>,
    stud_diameter: Quantity<Length>,
    dynamic_rating: Quantity<Force>,
    static_rating: Quantity<Force>,
    max_static_load: Option<Quantity<Force>>,
    track_capacity: Quantity<Force>,
    track_hardness_hrc: f64,
    track_factor_table: String,
    source: String,
    assumed: bool,
    #[serde(default)]
    note: String,
}

fn table(name: &str, row: TrackTableRow) -> Result<TrackFactorTable, CatalogError> {
    let err = |field: &str, message: &str| CatalogError {
        catalog: LAYOUT.catalog,
        entry: format!("track-factor-tables.{name}"),
        field: field.into(),
        message: message.into(),
    };
    if row.hardness_hrc.len() != row.factor.len() || row.hardness_hrc.len() < 2 {
        return Err(err(
            "factor",
            "needs as many factors as hardnesses, at least 2",
        ));
    }
    if row.hardness_hrc.iter().any(|h| !h.is_finite())
        || row
            .hardness_hrc
            .windows(2)
            .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(err("hardness-hrc", "must increase"));
    }
    if row.factor.iter().any(|f| !(f.is_finite() && *f > 0.0)) {
        return Err(err("factor", "factors must be > 0"));
    }
    Ok(TrackFactorTable {
        source: row.source,
        hardness_hrc: row.hardness_hrc,
        factor: row.factor,
    })
}

fn entry(
    index: usize,
    row: FollowerRow,
    tables: &BTreeMap<String, TrackFactorTable>,
) -> Result<FollowerEntry, CatalogError> {
    let err = |field: &str, message: String| {
        LAYOUT.row_error("follower", index, &row.designation, field, message)
    };
    let hardness = row.track_hardness_hrc;
    if !hardness.is_finite() {
        return Err(err(
            "track-hardness-hrc",
            format!("must be a finite number (Rockwell C), got {hardness}"),
        ));
    }
    let name = &row.track_factor_table;
    let Some(factors) = tables.get(name) else {
        return Err(err(
            "track-factor-table",
            format!("no table \"{name}\" under [track-factor-tables]"),
        ));
    };
    if hardness < factors.hardness_hrc[0] {
        return Err(err(
            "track-hardness-hrc",
            format!("HRC {hardness} is below table \"{name}\""),
        ));
    }
    if row.assumed && row.note.trim().is_empty() {
        return Err(err(
            "note",
            "an assumed entry must say what is assumed".into(),
        ));
    }
    Ok(FollowerEntry {
        designation: row.designation,
        manufacturer: row.manufacturer,
        outer_ring: row.outer_ring,
        roller_diameter_m: row.roller_diameter.si(),
        roller_width_m: row.roller_width.si(),
        stud_diameter_m: row.stud_diameter.si(),
        dynamic_rating_n: row.dynamic_rating.si(),
        static_rating_n: row.static_rating.si(),
        max_static_load_n: row.max_static_load.map(Quantity::si),
        track_capacity_n: row.track_capacity.si(),
        track_hardness_hrc: hardness,
        track_factor_table: row.track_factor_table,
        source: row.source,
        assumed: row.assumed,
        note: row.note,
    })
}

impl FollowerCatalog {
    /// Reads a catalog from TOML text (see `designs/catalogs/rollers.toml` for the format). Unknown keys,
    /// missing fields, quantities of the wrong dimension and references to missing tables are errors that
    /// name the entry and the field.
    pub fn from_toml_str(text: &str) -> Result<Self, CatalogError> {
        let file: RollerFile = LAYOUT.read(text)?;
        LAYOUT.schema(&file.schema_version)?;
        let track_factor_tables = file
            .track_factor_tables
            .into_iter()
            .map(|(name, row)| table(&name, row).map(|t| (name, t)))
            .collect::<Result<BTreeMap<_, _>, _>>()?;
        if file.follower.is_empty() {
            return Err(LAYOUT.file_error("follower", "needs at least one [[follower]] entry"));
        }
        let followers = file
            .follower
            .into_iter()
            .enumerate()
            .map(|(i, row)| entry(i, row, &track_factor_tables))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            track_factor_tables,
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

/// A small catalog for tests: two followers, one hardness table.
#[cfg(test)]
pub(crate) const SMALL: &str = r#"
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_units_and_tables() {
        let c = FollowerCatalog::from_toml_str(SMALL).unwrap();
        assert_eq!(c.followers.len(), 2);
        let a = &c.followers[0];
        assert!((a.roller_diameter_m - 0.01905).abs() < 1e-15);
        assert!((a.dynamic_rating_n - 4_448.221_615_260_5).abs() < 1e-9);
        assert_eq!(c.followers[1].max_static_load_n, Some(1950.0));
        assert_eq!(c.track_factor_tables["rbc"].factor, vec![0.45, 1.0, 2.78]);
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

    /// Issue 26: the catalogs are read by serde with a unit-aware quantity; an error still names the
    /// catalog, the row, the field and the value, and a missing field is named as the field.
    #[test]
    fn a_serde_catalog_error_names_the_row_the_field_and_the_value() {
        let bad = SMALL.replace("roller-width = \"11 mm\"", "roller-width = \"11 N\"");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("roller catalog, follower[1] \"B\", field `roller-width`: \"11 N\" is a force, expected a length"),
            "{e}"
        );
        let bad = SMALL.replace("stud-diameter = \"6 mm\"\n", "");
        let e = FollowerCatalog::from_toml_str(&bad).unwrap_err();
        assert_eq!(
            (e.entry.as_str(), e.field.as_str(), e.message.as_str()),
            ("follower[1] \"B\"", "stud-diameter", "missing")
        );
        let bad = SMALL.replace("factor = [0.45, 1.0, 2.78]", "factor = [0.45, 1.0, \"x\"]");
        let e = FollowerCatalog::from_toml_str(&bad).unwrap_err();
        assert_eq!(
            (e.entry.as_str(), e.field.as_str()),
            ("track-factor-tables.rbc", "factor[2]"),
            "{e}"
        );
        let bad = SMALL.replace("outer-ring = \"crowned\"", "outer-ring = \"round\"");
        let e = FollowerCatalog::from_toml_str(&bad)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("field `outer-ring`") && e.contains("round"),
            "{e}"
        );
        let e = FollowerCatalog::from_toml_str("schema-version = 1\ncolour = 1\n[[follower]]\n")
            .unwrap_err();
        assert_eq!(
            (e.entry.as_str(), e.field.as_str()),
            ("file", "colour"),
            "{e}"
        );
    }
}
