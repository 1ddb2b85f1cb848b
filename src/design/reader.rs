//! A reader over one TOML table that records every problem it meets and every key it reads,
//! so that unknown keys can be reported when the section is finished.

use super::problems::Problems;
use super::ranges::Sign;
use crate::core::units::{parse_si, Dimension};
use std::cell::RefCell;
use toml::{Table, Value};

/// One table of the design file, at a dotted path.
pub struct Section<'a> {
    path: String,
    table: &'a Table,
    used: RefCell<Vec<String>>,
}

impl<'a> Section<'a> {
    /// The top-level table.
    pub fn root(table: &'a Table) -> Self {
        Section {
            path: String::new(),
            table,
            used: RefCell::new(Vec::new()),
        }
    }

    /// A stand-in for a section that is absent, so that its defaults still resolve; problems about its
    /// missing fields are dropped by validation when the section itself was reported missing.
    pub fn absent(path: &str, table: &'a Table) -> Self {
        Section {
            path: path.to_string(),
            table,
            used: RefCell::new(Vec::new()),
        }
    }

    /// The dotted path of this section.
    pub fn path(&self) -> String {
        self.path.clone()
    }

    /// The dotted path of `key` in this section.
    pub fn path_of(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{}", self.path, key)
        }
    }

    fn get(&self, key: &str) -> Option<&'a Value> {
        self.used.borrow_mut().push(key.to_string());
        self.table.get(key)
    }

    /// The key's value if it is a string (and marks it read).
    pub fn str_value(&self, key: &str) -> Option<&'a str> {
        self.get(key).and_then(Value::as_str)
    }

    /// The key's raw value (and marks it read).
    pub fn raw_value(&self, key: &str) -> Option<&'a Value> {
        self.get(key)
    }

    /// True if the key is present (and marks it read).
    pub fn has(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    /// A sub-table; `None` (with a problem if `required`) when absent or not a table.
    pub fn section(&self, key: &str, required: bool, p: &mut Problems) -> Option<Section<'a>> {
        match self.get(key) {
            Some(Value::Table(t)) => Some(Section {
                path: self.path_of(key),
                table: t,
                used: RefCell::new(Vec::new()),
            }),
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!(
                        "expected a table [{}], got {}",
                        self.path_of(key),
                        show(other)
                    ),
                );
                None
            }
            None => {
                if required {
                    p.push(self.path_of(key), "missing section".to_string());
                }
                None
            }
        }
    }

    /// A quantity with a unit, in SI, within its plausible range (`ranges`, either sign); `default` (SI)
    /// when absent, a problem when absent without default. A value outside its range is reported and
    /// read as NaN, so that checks which build on it stay quiet.
    pub fn quantity(
        &self,
        key: &str,
        dim: Dimension,
        default: Option<f64>,
        p: &mut Problems,
    ) -> f64 {
        let v = self.read_quantity(key, dim, default, p);
        self.plausible(key, Some(dim), Sign::Signed, v, p)
    }

    /// `v` read from `key`, or NaN (with a problem) when the key was written and `v` lies outside the
    /// field's plausible range. A default (the key absent) is not checked.
    fn plausible(
        &self,
        key: &str,
        dim: Option<Dimension>,
        sign: Sign,
        v: f64,
        p: &mut Problems,
    ) -> f64 {
        let Some(raw) = self.table.get(key) else {
            return v;
        };
        let written = match raw {
            Value::String(s) => crate::core::units::excerpt(s.trim()),
            other => show(other),
        };
        plausible_at(&self.path_of(key), dim, sign, v, &written, p)
    }

    fn read_quantity(
        &self,
        key: &str,
        dim: Dimension,
        default: Option<f64>,
        p: &mut Problems,
    ) -> f64 {
        match self.get(key) {
            Some(Value::String(s)) => match parse_si(s, dim) {
                Ok(v) => v,
                Err(e) => {
                    p.push(self.path_of(key), e.to_string());
                    f64::NAN
                }
            },
            Some(Value::Integer(_)) | Some(Value::Float(_)) => {
                let v = self.table.get(key).map(show).unwrap_or_default();
                p.push(
                    self.path_of(key),
                    format!("{v} has no unit; write it as a string with a unit of {dim}, for example \"{}\"", dim.example()),
                );
                f64::NAN
            }
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!(
                        "expected a {dim} such as \"{}\", got {}",
                        dim.example(),
                        show(other)
                    ),
                );
                f64::NAN
            }
            None => default.unwrap_or_else(|| {
                p.push(
                    self.path_of(key),
                    format!("missing field (a {dim}, for example \"{}\")", dim.example()),
                );
                f64::NAN
            }),
        }
    }

    /// A quantity that must be strictly positive.
    pub fn positive(
        &self,
        key: &str,
        dim: Dimension,
        default: Option<f64>,
        p: &mut Problems,
    ) -> f64 {
        let v = self.read_quantity(key, dim, default, p);
        if v.is_finite() && v <= 0.0 {
            let text = self.raw_text(key);
            p.push(self.path_of(key), format!("must be > 0, got {text}"));
        } else if v >= f64::MIN_POSITIVE {
            // Infinite too: "1e300 GPa" is a finite number times its unit's factor.
            return self.plausible(key, Some(dim), Sign::Positive, v, p);
        } else if v.is_finite() {
            // A subnormal value (5e-324 s) passed "> 0" and ended in a non-finite state much later.
            let text = self.raw_text(key);
            p.push(
                self.path_of(key),
                format!(
                    "must be > 0 and not vanishingly small (at least {:e} in SI units), got {text}",
                    f64::MIN_POSITIVE
                ),
            );
        }
        v
    }

    /// A positive quantity within a physical range `lo_si ..= hi_si` (SI units); `range` says the range
    /// in the units people write (`"0.1 s .. 60 s"`).
    pub fn positive_within(
        &self,
        key: &str,
        dim: Dimension,
        default: Option<f64>,
        (lo_si, hi_si): (f64, f64),
        range: &str,
        p: &mut Problems,
    ) -> f64 {
        let v = self.positive(key, dim, default, p);
        if v > 0.0 && !(lo_si..=hi_si).contains(&v) {
            let text = self.raw_text(key);
            p.push(
                self.path_of(key),
                format!("must be within {range}, got {text}"),
            );
        }
        v
    }

    /// The value as written, for messages.
    pub fn raw_text(&self, key: &str) -> String {
        self.table
            .get(key)
            .map(show)
            .unwrap_or_else(|| "the default".to_string())
    }

    /// A plain (dimensionless) number, finite and within its plausible range (`ranges`).
    pub fn number(&self, key: &str, default: Option<f64>, p: &mut Problems) -> f64 {
        let v = self.read_number(key, default, p);
        self.plausible(key, None, Sign::Signed, v, p)
    }

    fn read_number(&self, key: &str, default: Option<f64>, p: &mut Problems) -> f64 {
        match self.get(key) {
            Some(Value::Float(f)) if f.is_finite() => *f,
            Some(Value::Integer(i)) => *i as f64,
            Some(Value::Float(f)) => {
                p.push(
                    self.path_of(key),
                    format!("must be a finite number, got {f}"),
                );
                f64::NAN
            }
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!("expected a plain number, got {}", show(other)),
                );
                f64::NAN
            }
            None => default.unwrap_or_else(|| {
                p.push(self.path_of(key), "missing field (a number)");
                f64::NAN
            }),
        }
    }

    /// An integer within `range`; a value outside it is reported and read as the nearest end of the range.
    pub fn integer(
        &self,
        key: &str,
        default: Option<i64>,
        range: std::ops::RangeInclusive<i64>,
        p: &mut Problems,
    ) -> i64 {
        let v = match self.get(key) {
            Some(Value::Integer(i)) => *i,
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!("expected an integer, got {}", show(other)),
                );
                return *range.start();
            }
            None => match default {
                Some(d) => d,
                None => {
                    p.push(self.path_of(key), "missing field (an integer)");
                    return *range.start();
                }
            },
        };
        if !range.contains(&v) {
            p.push(
                self.path_of(key),
                format!("must be in {}..={}, got {v}", range.start(), range.end()),
            );
            // A value out of range is never used: -1 points allocated 2^64 of them (a panic).
            return v.clamp(*range.start(), *range.end());
        }
        v
    }

    /// A boolean.
    pub fn boolean(&self, key: &str, default: bool, p: &mut Problems) -> bool {
        match self.get(key) {
            Some(Value::Boolean(b)) => *b,
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!("expected true or false, got {}", show(other)),
                );
                default
            }
            None => default,
        }
    }

    /// A string.
    pub fn string(&self, key: &str, default: Option<&str>, p: &mut Problems) -> String {
        match self.get(key) {
            Some(Value::String(s)) => s.clone(),
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!("expected a string, got {}", show(other)),
                );
                String::new()
            }
            None => match default {
                Some(d) => d.to_string(),
                None => {
                    p.push(self.path_of(key), "missing field (a string)");
                    String::new()
                }
            },
        }
    }

    /// One of a fixed set of words.
    pub fn choice<T: Copy>(
        &self,
        key: &str,
        options: &[(&str, T)],
        default: Option<T>,
        p: &mut Problems,
    ) -> Option<T> {
        let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
        match self.get(key) {
            Some(Value::String(s)) => match options.iter().find(|(n, _)| n == s) {
                Some((_, v)) => Some(*v),
                None => {
                    p.push(
                        self.path_of(key),
                        format!(
                            "unknown value \"{}\"; expected one of {}",
                            crate::core::units::excerpt(s),
                            names.join(", ")
                        ),
                    );
                    None
                }
            },
            Some(other) => {
                p.push(
                    self.path_of(key),
                    format!("expected one of {}, got {}", names.join(", "), show(other)),
                );
                None
            }
            None => {
                if default.is_none() {
                    p.push(
                        self.path_of(key),
                        format!("missing field (one of {})", names.join(", ")),
                    );
                }
                default
            }
        }
    }

    /// A list of positive integers (harmonic numbers); `None` when absent.
    pub fn integer_list(&self, key: &str, p: &mut Problems) -> Option<Vec<u32>> {
        match self.get(key)? {
            Value::Array(items) => {
                let mut out = Vec::new();
                for (i, item) in items.iter().enumerate() {
                    match item {
                        Value::Integer(k) if *k >= 1 && *k <= u32::MAX as i64 => {
                            out.push(*k as u32)
                        }
                        other => p.push(
                            format!("{}[{i}]", self.path_of(key)),
                            format!("expected a positive integer, got {}", show(other)),
                        ),
                    }
                }
                Some(out)
            }
            other => {
                p.push(
                    self.path_of(key),
                    format!(
                        "expected a list of integers such as [1, 2, 3], got {}",
                        show(other)
                    ),
                );
                None
            }
        }
    }

    /// A list of strings; `None` when absent.
    pub fn string_list(&self, key: &str, p: &mut Problems) -> Option<Vec<String>> {
        match self.get(key)? {
            Value::Array(items) => Some(
                items
                    .iter()
                    .enumerate()
                    .filter_map(|(i, it)| match it {
                        Value::String(s) => Some(s.clone()),
                        other => {
                            p.push(
                                format!("{}[{i}]", self.path_of(key)),
                                format!("expected a string, got {}", show(other)),
                            );
                            None
                        }
                    })
                    .collect(),
            ),
            other => {
                p.push(
                    self.path_of(key),
                    format!("expected a list of strings, got {}", show(other)),
                );
                None
            }
        }
    }

    /// A pair of quantities `["3 in", "8 in"]` (lower, upper), SI.
    pub fn quantity_pair(&self, key: &str, dim: Dimension, p: &mut Problems) -> Option<(f64, f64)> {
        match self.get(key)? {
            Value::Array(items) if items.len() == 2 => {
                let mut out = [f64::NAN; 2];
                for (i, it) in items.iter().enumerate() {
                    match it {
                        Value::String(s) => match parse_si(s, dim) {
                            Ok(v) => {
                                let at = format!("{}[{i}]", self.path_of(key));
                                let written = crate::core::units::excerpt(s.trim());
                                out[i] = plausible_at(&at, Some(dim), Sign::Signed, v, &written, p);
                            }
                            Err(e) => p.push(format!("{}[{i}]", self.path_of(key)), e.to_string()),
                        },
                        other => p.push(
                            format!("{}[{i}]", self.path_of(key)),
                            format!(
                                "expected a {dim} with its unit such as \"{}\", got {}",
                                dim.example(),
                                show(other)
                            ),
                        ),
                    }
                }
                Some((out[0], out[1]))
            }
            other => {
                p.push(
                    self.path_of(key),
                    format!(
                        "expected [lower, upper] with units, e.g. [\"3 in\", \"8 in\"], got {}",
                        show(other)
                    ),
                );
                None
            }
        }
    }

    /// Reports every key of this table that was never read.
    pub fn finish(&self, p: &mut Problems) {
        let used = self.used.borrow();
        // A key read more than once (a default, then its value) is listed once.
        let mut distinct: Vec<&str> = Vec::new();
        for u in used.iter() {
            if !distinct.contains(&u.as_str()) {
                distinct.push(u);
            }
        }
        for key in self.table.keys() {
            if !used.iter().any(|u| u == key) {
                let known = distinct.join(", ");
                let hint = nearest_key(key, &used)
                    .map(|k| format!("did you mean \"{k}\"? "))
                    .unwrap_or_default();
                p.push(
                    self.path_of(key),
                    format!("unknown key; {hint}known keys here: {known}"),
                );
            }
        }
    }
}

/// `v` (written as `written`) at the field `path` (a list item: `dynamics.sole.stiffness[2]`), or NaN with
/// a problem when it lies outside the field's plausible range (`ranges`).
pub fn plausible_at(
    path: &str,
    dim: Option<Dimension>,
    sign: Sign,
    v: f64,
    written: &str,
    p: &mut Problems,
) -> f64 {
    match super::ranges::problem(path, dim, sign, v, written) {
        Some(message) => {
            p.push(path, message);
            f64::NAN
        }
        None => v,
    }
}

/// The known key nearest to a mistyped one, when it is near enough to be what was meant: at most two
/// edits (Damerau-Levenshtein: a swap of neighbours is one), and fewer than half the key's length.
fn nearest_key<'k>(key: &str, known: &'k [String]) -> Option<&'k str> {
    known
        .iter()
        .map(|k| (strsim::damerau_levenshtein(key, k), k.as_str()))
        .filter(|&(d, _)| d <= 2 && 2 * d < key.chars().count())
        .min_by_key(|&(d, _)| d)
        .map(|(_, k)| k)
}

/// A TOML value as the user wrote it, for messages.
pub fn show(v: &Value) -> String {
    use crate::core::units::excerpt;
    match v {
        Value::String(s) => format!("\"{}\"", excerpt(s)),
        Value::Table(_) => "a table".to_string(),
        Value::Array(_) => format!("the list {}", excerpt(&v.to_string())),
        other => excerpt(&other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::nearest_key;

    #[test]
    fn a_near_miss_names_the_key_and_a_stranger_nothing() {
        let known: Vec<String> = ["r1", "r3", "roller-diameter", "guide-offset"]
            .map(String::from)
            .to_vec();
        assert_eq!(
            nearest_key("rollre-diameter", &known),
            Some("roller-diameter")
        );
        assert_eq!(nearest_key("guide-ofset", &known), Some("guide-offset"));
        assert_eq!(
            nearest_key("r2", &known),
            None,
            "one edit of two letters is a guess"
        );
        assert_eq!(nearest_key("safety-factor", &known), None);
    }
}
