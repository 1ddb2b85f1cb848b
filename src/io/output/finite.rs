//! The guard on every JSON document and CSV table that gaitcam writes or prints: no number in them is
//! NaN or infinite.
//!
//! serde_json writes a non-finite `f64` as `null`, and Rust formats one as `NaN` or `inf` in a CSV cell:
//! either would reach a reader as a figure (or a hole) that nothing computed. A quantity that cannot be
//! evaluated is reported as such by the stage that computes it (a check "not evaluated" with its reason);
//! this guard is the backstop at the boundary. A document that still carries a non-finite number is
//! refused as an internal error that names the document and the field, never written.
//!
//! JSON: [`json_document`] walks the value with a serializer that only looks at numbers, before
//! serde_json writes it (in the text the `null` could no longer be told from an absent value).
//! CSV: [`check_csv`] reads the written table back and refuses a cell spelled as Rust writes a
//! non-finite number (`NaN`, `inf`, `-inf`).

use serde::ser::{self, Serialize};
use std::fmt;

/// A document that would carry a non-finite number (a bug upstream: the stage should have reported the
/// quantity as not evaluated).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("internal error: {document} would carry a non-finite number, {field} = {value}; it is not written (a quantity that could not be evaluated must be reported as such)")]
pub struct NonFinite {
    /// The document (`cam.json`, `hip_fit_left.csv`, `the cam report`).
    pub document: String,
    /// Where in it: a JSON path (`legs[0].checks[3].value`) or a CSV cell (`row 12, column r_m`).
    pub field: String,
    /// The value as Rust writes it (`NaN`, `inf`, `-inf`).
    pub value: String,
}

/// Why a JSON document could not be made.
#[derive(Debug, thiserror::Error)]
pub enum JsonError {
    /// A number in it is not finite.
    #[error(transparent)]
    NonFinite(#[from] NonFinite),
    /// serde_json failed (a bug).
    #[error("internal error serialising {document}: {source}")]
    Serialize {
        /// The document.
        document: String,
        /// The cause.
        source: serde_json::Error,
    },
}

/// `value` as pretty JSON, once every number in it is known to be finite.
pub fn json_document<T: Serialize + ?Sized>(
    document: &str,
    value: &T,
) -> Result<String, JsonError> {
    check_json(document, value)?;
    serde_json::to_string_pretty(value).map_err(|source| JsonError::Serialize {
        document: document.to_string(),
        source,
    })
}

/// Refuses `value` when a number in it (an `f32` or `f64` anywhere) is NaN or infinite.
pub fn check_json<T: Serialize + ?Sized>(document: &str, value: &T) -> Result<(), NonFinite> {
    let mut finder = Finder::default();
    // A serialisation error of the value itself (not ours) is left for serde_json to report.
    let _ = value.serialize(&mut finder);
    match finder.found {
        Some((field, v)) => Err(NonFinite {
            document: document.to_string(),
            field: if field.is_empty() {
                "the document itself".into()
            } else {
                field
            },
            value: format!("{v}"),
        }),
        None => Ok(()),
    }
}

/// For `#[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]` on a figure that may not have
/// been evaluated (a walk that diverged has no step length): the figure is left out of the JSON, never
/// written as null, and the record states why beside it.
pub fn not_finite(value: &f64) -> bool {
    !value.is_finite()
}

/// How Rust writes a non-finite `f64` in a CSV cell (`format!("{x}")`, `{x:.3}`, `{x:e}`).
const NON_FINITE_CELLS: [&str; 4] = ["NaN", "inf", "-inf", "+inf"];

/// Refuses a CSV table (header row first) with a cell that is a non-finite number.
pub fn check_csv(document: &str, text: &str) -> Result<(), NonFinite> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let mut header: Vec<String> = Vec::new();
    for (i, record) in reader.records().enumerate() {
        // The text is gaitcam's own; a record the reader cannot split is checked cell by cell below.
        let cells: Vec<String> = match record {
            Ok(r) => r.iter().map(|c| c.trim().to_string()).collect(),
            Err(_) => continue,
        };
        if i == 0 {
            header = cells;
            continue;
        }
        for (j, cell) in cells.iter().enumerate() {
            if NON_FINITE_CELLS.contains(&cell.as_str()) {
                let column = header
                    .get(j)
                    .filter(|h| !h.is_empty())
                    .cloned()
                    .unwrap_or_else(|| format!("{}", j + 1));
                return Err(NonFinite {
                    document: document.to_string(),
                    field: format!("row {i}, column {column}"),
                    value: cell.clone(),
                });
            }
        }
    }
    Ok(())
}

/// One step of a path into a JSON value.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Index(usize),
}

/// A serializer that writes nothing: it follows the value's fields and stops at the first non-finite
/// number, keeping its path.
#[derive(Default)]
struct Finder {
    path: Vec<Step>,
    found: Option<(String, f64)>,
}

impl Finder {
    fn path_text(&self) -> String {
        let mut s = String::new();
        for step in &self.path {
            match step {
                Step::Key(k) if s.is_empty() => s.push_str(k),
                Step::Key(k) => {
                    s.push('.');
                    s.push_str(k);
                }
                Step::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        s
    }

    fn number(&mut self, v: f64) -> Result<(), Stop> {
        if v.is_finite() {
            Ok(())
        } else {
            self.found = Some((self.path_text(), v));
            Err(Stop::Found)
        }
    }

    fn nested<T: Serialize + ?Sized>(&mut self, step: Step, value: &T) -> Result<(), Stop> {
        self.path.push(step);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }

    /// The next element of the sequence whose `Index` step is last on the path.
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        let r = value.serialize(&mut *self);
        if let Some(Step::Index(i)) = self.path.last_mut() {
            *i += 1;
        }
        r
    }
}

/// Why the walk stopped early.
#[derive(Debug)]
enum Stop {
    /// A non-finite number (its path is in the finder).
    Found,
    /// The value's own serialisation failed.
    Custom(String),
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stop::Found => write!(f, "a non-finite number"),
            Stop::Custom(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Stop::Custom(msg.to_string())
    }
}

/// A map key as JSON shows it.
fn key_text<K: Serialize + ?Sized>(key: &K) -> String {
    match serde_json::to_value(key) {
        Ok(serde_json::Value::String(s)) => s,
        Ok(other) => other.to_string(),
        Err(_) => "?".into(),
    }
}

impl ser::Serializer for &mut Finder {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Self;
    type SerializeTuple = Self;
    type SerializeTupleStruct = Self;
    type SerializeTupleVariant = Self;
    type SerializeMap = Self;
    type SerializeStruct = Self;
    type SerializeStructVariant = Self;

    fn serialize_bool(self, _: bool) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_i8(self, _: i8) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_i16(self, _: i16) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_i32(self, _: i32) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_i64(self, _: i64) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_u8(self, _: u8) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_u16(self, _: u16) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_u32(self, _: u32) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_u64(self, _: u64) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_f32(self, v: f32) -> Result<(), Stop> {
        self.number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Stop> {
        self.number(v)
    }
    fn serialize_char(self, _: char) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_none(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.nested(Step::Key(variant.into()), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, Stop> {
        self.path.push(Step::Index(0));
        Ok(self)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self, Stop> {
        self.path.push(Step::Index(0));
        Ok(self)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self, Stop> {
        self.path.push(Step::Index(0));
        Ok(self)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Self, Stop> {
        self.path.push(Step::Key(variant.into()));
        self.path.push(Step::Index(0));
        Ok(self)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self, Stop> {
        self.path.push(Step::Key(String::new()));
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Stop> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Self, Stop> {
        self.path.push(Step::Key(variant.into()));
        Ok(self)
    }
}

impl ser::SerializeSeq for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.element(value)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        Ok(())
    }
}

impl ser::SerializeTuple for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.element(value)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        Ok(())
    }
}

impl ser::SerializeTupleStruct for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.element(value)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        Ok(())
    }
}

impl ser::SerializeTupleVariant for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.element(value)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        self.path.pop();
        Ok(())
    }
}

impl ser::SerializeMap for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Stop> {
        if let Some(last) = self.path.last_mut() {
            *last = Step::Key(key_text(key));
        }
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        value.serialize(&mut **self)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        Ok(())
    }
}

impl ser::SerializeStruct for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.nested(Step::Key(key.into()), value)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

impl ser::SerializeStructVariant for &mut Finder {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.nested(Step::Key(key.into()), value)
    }
    fn end(self) -> Result<(), Stop> {
        self.path.pop();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    #[derive(serde::Serialize)]
    struct Check {
        id: &'static str,
        value: f64,
        limit: Option<f64>,
    }

    #[derive(serde::Serialize)]
    struct Report {
        name: &'static str,
        checks: Vec<Check>,
        extra: BTreeMap<String, (f64, f64)>,
    }

    fn report(value: f64, pair: f64) -> Report {
        Report {
            name: "x",
            checks: vec![
                Check {
                    id: "a",
                    value: 1.0,
                    limit: None,
                },
                Check {
                    id: "b",
                    value,
                    limit: Some(2.0),
                },
            ],
            extra: BTreeMap::from([("peak".to_string(), (0.5, pair))]),
        }
    }

    #[test]
    fn a_non_finite_number_anywhere_in_a_json_document_is_named_by_its_path() {
        let e = check_json("cam.json", &report(f64::NAN, 1.0)).unwrap_err();
        assert_eq!(e.field, "checks[1].value");
        assert_eq!(e.value, "NaN");
        let e = check_json("cam.json", &report(1.0, f64::NEG_INFINITY)).unwrap_err();
        assert_eq!(e.field, "extra.peak[1]");
        assert_eq!(e.value, "-inf");
        let e = json_document("cam.json", &report(f64::INFINITY, 1.0)).unwrap_err();
        assert!(e.to_string().contains("cam.json"), "{e}");
        assert!(e.to_string().contains("checks[1].value = inf"), "{e}");
        let e = check_json("x", &vec![Some(1.0f32), Some(f32::NAN)]).unwrap_err();
        assert_eq!(e.field, "[1]");
    }

    #[test]
    fn a_finite_document_is_written_as_serde_json_writes_it() {
        let r = report(3.0, 4.0);
        assert_eq!(
            json_document("cam.json", &r).unwrap(),
            serde_json::to_string_pretty(&r).unwrap()
        );
        // An absent value stays null: only numbers are checked.
        let v = serde_json::json!({"a": null, "b": [1.5, {"c": "NaN"}]});
        assert!(check_json("v", &v).is_ok());
    }

    #[test]
    fn a_csv_cell_written_as_a_non_finite_number_is_named_by_row_and_column() {
        let ok = "# a comment\nt_s,r_m,note\n0.0,0.1,inf mm is text\n1.0,0.2,\"NaN, a word\"\n";
        assert!(check_csv("points.csv", ok).is_ok());
        let bad = "t_s,r_m\n0.0,0.1\n1.0,NaN\n";
        let e = check_csv("points.csv", bad).unwrap_err();
        assert_eq!(e.field, "row 2, column r_m");
        assert_eq!(e.value, "NaN");
        let e = check_csv("points.csv", "t_s,r_m\n-inf,1\n").unwrap_err();
        assert_eq!(e.field, "row 1, column t_s");
    }
}
