//! Reading a catalog file: TOML text -> the file's serde type, the schema version checked, and every
//! error turned into a [`CatalogError`] that names the catalog, the row (`follower[3] "IKO CF 6 WBUUR/SG"`,
//! `track-factor-tables.rbc`, or `file`) and the field (serde_path_to_error's path of the value).

use serde::de::DeserializeOwned;
use serde_path_to_error::Segment;

/// A catalog file (or one of its rows) is malformed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{catalog} catalog, {entry}, field `{field}`: {message}")]
pub struct CatalogError {
    /// Which catalog: `roller`, `motor` or `worm-set`.
    pub catalog: &'static str,
    /// The row (`follower[3] "IKO CF 6 WBUUR/SG"`), table (`track-factor-tables.rbc`) or `file`.
    pub entry: String,
    /// The field (`-` for the file or row as a whole).
    pub field: String,
    /// What is wrong, with the value found.
    pub message: String,
}

/// The only schema version the catalogs have.
pub const SCHEMA_VERSION: i64 = 1;

/// One catalog file's layout: its name in errors and the key naming each kind of row.
pub(crate) struct Layout {
    /// `roller`, `motor`, `worm-set`.
    pub catalog: &'static str,
    /// Each list of rows (`follower`, `step-motor`) with the field that names a row (`designation`).
    pub rows: &'static [(&'static str, &'static str)],
}

impl Layout {
    /// An error of the file as a whole.
    pub fn file_error(&self, field: &str, message: impl Into<String>) -> CatalogError {
        CatalogError {
            catalog: self.catalog,
            entry: "file".into(),
            field: field.into(),
            message: message.into(),
        }
    }

    /// An error of `field` of row `index` of the list `kind`, named as `name`.
    pub fn row_error(
        &self,
        kind: &str,
        index: usize,
        name: &str,
        field: &str,
        message: impl Into<String>,
    ) -> CatalogError {
        CatalogError {
            catalog: self.catalog,
            entry: format!("{kind}[{index}] \"{name}\""),
            field: field.into(),
            message: message.into(),
        }
    }

    /// Reads `text` as the file type `F` (`schema-version` an `Option<toml::Value>` in it, checked by
    /// [`Layout::schema`]).
    pub fn read<F: DeserializeOwned>(&self, text: &str) -> Result<F, CatalogError> {
        let top: toml::Table =
            toml::from_str(text).map_err(|e| self.file_error("-", e.to_string()))?;
        serde_path_to_error::deserialize(toml::Value::Table(top.clone()))
            .map_err(|e| self.serde_error(&top, e))
    }

    /// `schema-version` must be 1.
    pub fn schema(&self, version: &Option<toml::Value>) -> Result<(), CatalogError> {
        match version {
            Some(toml::Value::Integer(SCHEMA_VERSION)) => Ok(()),
            None => Err(self.file_error(
                "schema-version",
                format!("missing (it must be {SCHEMA_VERSION})"),
            )),
            Some(v) => Err(self.file_error(
                "schema-version",
                format!("must be {SCHEMA_VERSION}, got {v}"),
            )),
        }
    }

    /// A serde error at a path in the file: the row from the path's head, the field from its rest.
    fn serde_error(
        &self,
        top: &toml::Table,
        e: serde_path_to_error::Error<toml::de::Error>,
    ) -> CatalogError {
        let segments: Vec<&Segment> = e.path().iter().collect();
        let message = e.inner().message().trim().to_string();
        let rest = |from: usize| {
            let mut field = String::new();
            for s in &segments[from.min(segments.len())..] {
                match s {
                    Segment::Seq { index } => field.push_str(&format!("[{index}]")),
                    Segment::Map { key } | Segment::Enum { variant: key } => {
                        if !field.is_empty() {
                            field.push('.');
                        }
                        field.push_str(key);
                    }
                    Segment::Unknown => field.push('?'),
                }
            }
            field
        };
        let (entry, from) = match segments.as_slice() {
            [Segment::Map { key }, Segment::Seq { index }, ..] => {
                let name_key = self
                    .rows
                    .iter()
                    .find(|(kind, _)| kind == key)
                    .map_or("name", |(_, n)| *n);
                let name = top
                    .get(key)
                    .and_then(|list| list.get(*index))
                    .and_then(|row| row.get(name_key))
                    .and_then(toml::Value::as_str)
                    .unwrap_or("?");
                (format!("{key}[{index}] \"{name}\""), 2)
            }
            [Segment::Map { key }, Segment::Map { key: name }, ..]
                if top.get(key).is_some_and(toml::Value::is_table) =>
            {
                (format!("{key}.{name}"), 2)
            }
            _ => ("file".to_string(), 0),
        };
        let mut field = rest(from);
        // serde names a missing field in its message, not in the path.
        let message = match message.strip_prefix("missing field `") {
            Some(tail) => {
                let name = tail.trim_end_matches('`');
                field = if field.is_empty() {
                    name.to_string()
                } else {
                    format!("{field}.{name}")
                };
                "missing".to_string()
            }
            None => message,
        };
        CatalogError {
            catalog: self.catalog,
            entry,
            field: if field.is_empty() { "-".into() } else { field },
            message,
        }
    }
}
