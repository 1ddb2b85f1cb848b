//! Reading one `[[entry]]` table of a drive catalog file (motors, worm sets): every field by name with its
//! unit, unknown keys refused, every error naming the entry and the field.

use crate::core::units::{parse_si, Dimension};

use super::error::StrengthError;

/// One catalog entry being read.
pub(crate) struct Entry<'a> {
    catalog: &'static str,
    table: &'a toml::Table,
    name: String,
}

impl<'a> Entry<'a> {
    /// The entry `kind[index]` of `value` in the `catalog` (`motor`, `worm-set`), named by its `name_key`
    /// field; keys outside `keys` are errors.
    pub fn new(
        catalog: &'static str,
        kind: &str,
        index: usize,
        value: &'a toml::Value,
        name_key: &str,
        keys: &[&str],
    ) -> Result<Self, StrengthError> {
        let table = value.as_table().ok_or_else(|| StrengthError::Catalog {
            catalog,
            entry: format!("{kind}[{index}]"),
            field: "-".into(),
            message: "must be a table".into(),
        })?;
        let label = table
            .get(name_key)
            .and_then(toml::Value::as_str)
            .unwrap_or("?");
        let e = Self {
            catalog,
            table,
            name: format!("{kind}[{index}] \"{label}\""),
        };
        for key in table.keys() {
            if !keys.contains(&key.as_str()) {
                return Err(e.err(
                    key,
                    format!("unknown key (expected one of {})", keys.join(", ")),
                ));
            }
        }
        Ok(e)
    }

    /// An error of `field`.
    pub fn err(&self, field: &str, message: String) -> StrengthError {
        StrengthError::Catalog {
            catalog: self.catalog,
            entry: self.name.clone(),
            field: field.into(),
            message,
        }
    }

    /// A required text.
    pub fn text(&self, field: &str) -> Result<String, StrengthError> {
        self.table
            .get(field)
            .and_then(toml::Value::as_str)
            .map(str::to_string)
            .ok_or_else(|| self.err(field, "missing text".into()))
    }

    /// A list of texts (default empty).
    pub fn texts(&self, field: &str) -> Result<Vec<String>, StrengthError> {
        match self.table.get(field) {
            None => Ok(Vec::new()),
            Some(toml::Value::Array(a)) => a
                .iter()
                .map(|v| {
                    v.as_str()
                        .map(str::to_string)
                        .ok_or_else(|| self.err(field, "must be a list of texts".into()))
                })
                .collect(),
            Some(_) => Err(self.err(field, "must be a list of texts".into())),
        }
    }

    /// A flag (default false).
    pub fn flag(&self, field: &str) -> Result<bool, StrengthError> {
        match self.table.get(field) {
            None => Ok(false),
            Some(toml::Value::Boolean(b)) => Ok(*b),
            Some(_) => Err(self.err(field, "must be true or false".into())),
        }
    }

    /// An optional positive quantity with a unit, in SI.
    pub fn quantity(&self, field: &str, dim: Dimension) -> Result<Option<f64>, StrengthError> {
        match self.table.get(field) {
            None => Ok(None),
            Some(toml::Value::String(s)) => self.parse(field, s, dim).map(Some),
            Some(_) => Err(self.err(field, "must be a quantity with a unit, as text".into())),
        }
    }

    /// A required positive quantity with a unit, in SI.
    pub fn required(&self, field: &str, dim: Dimension) -> Result<f64, StrengthError> {
        self.quantity(field, dim)?
            .ok_or_else(|| self.err(field, "missing".into()))
    }

    /// A list of quantities with units, in SI (default empty).
    pub fn quantities(&self, field: &str, dim: Dimension) -> Result<Vec<f64>, StrengthError> {
        match self.table.get(field) {
            None => Ok(Vec::new()),
            Some(toml::Value::Array(a)) => a
                .iter()
                .map(|v| match v.as_str() {
                    Some(s) => self.parse(field, s, dim),
                    None => Err(self.err(field, "must be a list of quantities as text".into())),
                })
                .collect(),
            Some(_) => Err(self.err(field, "must be a list".into())),
        }
    }

    /// An optional positive number (units in the field's name).
    pub fn number(&self, field: &str) -> Result<Option<f64>, StrengthError> {
        match self.table.get(field) {
            None => Ok(None),
            Some(v) => match v.as_float().or_else(|| v.as_integer().map(|i| i as f64)) {
                Some(x) if x.is_finite() && x > 0.0 => Ok(Some(x)),
                _ => Err(self.err(field, format!("must be a number > 0, got {v}"))),
            },
        }
    }

    /// A list of numbers >= 0 (default empty).
    pub fn numbers(&self, field: &str) -> Result<Vec<f64>, StrengthError> {
        match self.table.get(field) {
            None => Ok(Vec::new()),
            Some(toml::Value::Array(a)) => a
                .iter()
                .map(
                    |v| match v.as_float().or_else(|| v.as_integer().map(|i| i as f64)) {
                        Some(x) if x.is_finite() && x >= 0.0 => Ok(x),
                        _ => Err(self.err(field, format!("must be numbers >= 0, got {v}"))),
                    },
                )
                .collect(),
            Some(_) => Err(self.err(field, "must be a list of numbers".into())),
        }
    }

    fn parse(&self, field: &str, s: &str, dim: Dimension) -> Result<f64, StrengthError> {
        let v = parse_si(s, dim).map_err(|e| self.err(field, e.to_string()))?;
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, format!("must be > 0, got \"{s}\"")))
        }
    }
}

/// The entries `kind` of a `catalog` file after checking its top-level keys and schema version.
pub(crate) fn entries<'a>(
    catalog: &'static str,
    top: &'a toml::Table,
    kinds: &[&'a str],
) -> Result<Vec<(&'a str, &'a [toml::Value])>, StrengthError> {
    let file_err = |field: &str, message: String| StrengthError::Catalog {
        catalog,
        entry: "file".into(),
        field: field.into(),
        message,
    };
    for key in top.keys() {
        if key != "schema-version" && !kinds.contains(&key.as_str()) {
            return Err(file_err(
                key,
                format!(
                    "unknown key (expected schema-version, {})",
                    kinds.join(", ")
                ),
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
    kinds
        .iter()
        .map(|k| match top.get(*k) {
            None => Ok((*k, &[][..])),
            Some(toml::Value::Array(a)) => Ok((*k, a.as_slice())),
            Some(_) => Err(file_err(k, "must be a list of [[tables]]".into())),
        })
        .collect()
}

/// Parses the TOML text of a `catalog` (`motor`, `worm-set`).
pub(crate) fn parse_text(catalog: &'static str, text: &str) -> Result<toml::Table, StrengthError> {
    toml::from_str(text).map_err(|e| StrengthError::Catalog {
        catalog,
        entry: "file".into(),
        field: "-".into(),
        message: e.to_string(),
    })
}
