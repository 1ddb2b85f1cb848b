//! `--set path=value`: overrides of design-file fields from the command line, applied to the parsed
//! TOML table before validation, so an override is checked exactly like the file itself.

use super::problems::Problem;
use crate::core::units::excerpt;
use toml::{Table, Value};

/// The most keys in a `--set` path. The design file's deepest field has four (`gait.hip.column` is three);
/// the bound keeps a path of thousands of keys from overflowing the stack (exit 134 before).
pub const MAX_SET_PATH_KEYS: usize = 8;

/// Says which `--set` gave the value of each problem's field: a problem at, under or above an override's
/// path is blamed on the last such override, "(from --set path=value)", the value as an excerpt.
pub fn blame_overrides(problems: &mut [Problem], overrides: &[Override]) {
    let related = |field: &str, set: &str| {
        field == set
            || field.strip_prefix(set).is_some_and(|r| r.starts_with('.'))
            || set.strip_prefix(field).is_some_and(|r| r.starts_with('.'))
    };
    for p in problems {
        if let Some(o) = overrides.iter().rev().find(|o| related(&p.path, &o.path)) {
            p.message = match &o.option {
                Some(option) => format!("{} (from {})", p.message, excerpt(option)),
                None => format!(
                    "{} (from --set {}={})",
                    p.message,
                    excerpt(&o.path),
                    excerpt(&o.value)
                ),
            };
            p.line = None;
            p.column = None;
        }
    }
}

/// One `path=value` override, e.g. `hip-cam.r4=2.7 in`.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Dotted field path.
    pub path: String,
    /// The value: a TOML literal (`101`, `true`, `[1, 2]`, `"2.7 in"`), or else taken as a string.
    pub value: String,
    /// The command-line option it came from with the value as typed (`--samples 0`), when not `--set`:
    /// a problem with the field then blames that option.
    pub option: Option<String>,
}

impl Override {
    /// The override that a command's own option makes (`cam --samples 0` sets `hip-cam.samples`): a
    /// problem with the field is blamed on `option` as the user typed it.
    pub fn from_option(option: impl Into<String>, path: &str, value: impl Into<String>) -> Self {
        Override {
            path: path.to_string(),
            value: value.into(),
            option: Some(option.into()),
        }
    }
}

/// Why a `--set` option cannot be read (bad input: exit 2). The paths and values are excerpts.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum OverrideError {
    /// No `=` between the path and the value.
    #[error("--set expects path=value, got \"{0}\"")]
    NoEquals(String),
    /// An empty path, or a path with an empty key (`a..b`).
    #[error("--set: bad field path \"{0}\"")]
    BadPath(String),
    /// More keys than any design field has.
    #[error("--set: the field path \"{path}\" has {keys} keys; a design field has at most {MAX_SET_PATH_KEYS}")]
    TooManyKeys {
        /// The path.
        path: String,
        /// Its number of keys.
        keys: usize,
    },
}

impl std::str::FromStr for Override {
    type Err = OverrideError;
    fn from_str(s: &str) -> Result<Self, OverrideError> {
        let (path, value) = s
            .split_once('=')
            .ok_or_else(|| OverrideError::NoEquals(excerpt(s)))?;
        let path = path.trim();
        if path.is_empty() || path.split('.').any(str::is_empty) {
            return Err(OverrideError::BadPath(excerpt(path)));
        }
        let keys = path.split('.').count();
        if keys > MAX_SET_PATH_KEYS {
            return Err(OverrideError::TooManyKeys {
                path: excerpt(path),
                keys,
            });
        }
        Ok(Override {
            path: path.to_string(),
            value: value.trim().to_string(),
            option: None,
        })
    }
}

/// Why an override's path or value cannot be set (a problem of its field, reported with the others).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
enum ValueError {
    /// More keys than any design field has.
    #[error("the field path has {0} keys; a design field has at most {MAX_SET_PATH_KEYS}")]
    TooManyKeys(usize),
    /// One literal followed by more TOML. Value and key are excerpts.
    #[error("the value \"{value}\" holds more TOML after its first value (a key \"{key}\"); give one value, or quote it as a string")]
    MoreToml {
        /// The value.
        value: String,
        /// The first key after it.
        key: String,
    },
}

/// Parses the override's value as a TOML literal, or takes it as a plain string. A value that is one
/// literal followed by more TOML (`1\nother = 2`) is refused, not cut to its first literal.
fn parse_value(text: &str) -> Result<Value, ValueError> {
    let doc = format!("v = {text}");
    match toml::from_str::<Table>(&doc) {
        Ok(mut t) => {
            let v = t.remove("v");
            match (v, t.keys().next()) {
                (Some(v), None) => Ok(v),
                (_, Some(extra)) => Err(ValueError::MoreToml {
                    value: excerpt(text),
                    key: excerpt(extra),
                }),
                (None, None) => Ok(Value::String(text.to_string())),
            }
        }
        Err(_) => Ok(Value::String(text.to_string())),
    }
}

/// Applies overrides in order; intermediate tables are created as needed. Unknown fields are then
/// reported by validation like any unknown key.
pub fn apply_overrides(table: &mut Table, overrides: &[Override]) -> Result<(), Vec<Problem>> {
    let mut problems = Vec::new();
    for o in overrides {
        let keys: Vec<&str> = o.path.split('.').collect();
        let parsed = if keys.len() > MAX_SET_PATH_KEYS {
            Err(ValueError::TooManyKeys(keys.len()))
        } else {
            parse_value(&o.value)
        };
        let value = match parsed {
            Ok(v) => v,
            Err(message) => {
                problems.push(Problem {
                    path: excerpt(&o.path),
                    message: format!("--set {}: {message}", excerpt(&o.path)),
                    line: None,
                    column: None,
                });
                continue;
            }
        };
        if let Err(depth) = set_path(table, &keys, value) {
            problems.push(Problem {
                path: keys[..=depth].join("."),
                message: format!("--set {}: this field is not a table", o.path),
                line: None,
                column: None,
            });
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}

/// Sets `keys` (a dotted path) to `value`, creating tables; `Err(i)` when `keys[i]` is not a table.
fn set_path(table: &mut Table, keys: &[&str], value: Value) -> Result<(), usize> {
    match keys {
        [] => Ok(()),
        [last] => {
            table.insert(last.to_string(), value);
            Ok(())
        }
        [first, rest @ ..] => match table
            .entry(first.to_string())
            .or_insert_with(|| Value::Table(Table::new()))
        {
            Value::Table(t) => set_path(t, rest, value).map_err(|i| i + 1),
            _ => Err(0),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn applied(path: &str, value: &str) -> Result<Table, Vec<Problem>> {
        let mut t = Table::new();
        let o = Override {
            path: path.into(),
            value: value.into(),
            option: None,
        };
        apply_overrides(&mut t, &[o]).map(|()| t)
    }

    #[test]
    fn literals_and_plain_strings() {
        let t = applied("hip-cam.r4", "2.7 in").unwrap();
        assert_eq!(t["hip-cam"]["r4"].as_str(), Some("2.7 in"));
        let t = applied("a.b", "[1, 2] # a comment").unwrap();
        assert_eq!(t["a"]["b"].as_array().unwrap().len(), 2);
        assert_eq!(
            applied("a", "\"x = 1\"").unwrap()["a"].as_str(),
            Some("x = 1")
        );
    }

    /// `1\nother = 2` was cut to `1`, silently dropping `other`.
    #[test]
    fn trailing_toml_is_refused_not_cut() {
        for value in ["1\nother = 2", "\"2.7 in\"\n[hip-cam]\nr1 = 5"] {
            let e = applied("hip-cam.r4", value).unwrap_err();
            assert_eq!(e[0].path, "hip-cam.r4");
            assert!(e[0].message.contains("holds more TOML"), "{}", e[0].message);
        }
    }

    /// Thousands of keys overflowed the stack (exit 134).
    #[test]
    fn deep_paths_are_refused() {
        let deep = format!("{}b", "a.".repeat(10_000));
        let e = format!("{deep}=1")
            .parse::<Override>()
            .unwrap_err()
            .to_string();
        assert!(e.contains("has 10001 keys") && e.len() < 200, "{e}");
        let e = applied(&deep, "1").unwrap_err();
        assert!(e[0].message.contains("at most 8"), "{}", e[0].message);
        let limit = ["k"; MAX_SET_PATH_KEYS].join(".");
        assert!(applied(&limit, "1").is_ok());
        assert!(format!("{limit}=1").parse::<Override>().is_ok());
    }

    /// The `--set` errors were strings; they are typed now, and say what they said.
    #[test]
    fn set_errors_are_typed_and_keep_their_text() {
        let e = "hip-cam.r4".parse::<Override>().unwrap_err();
        assert_eq!(e, OverrideError::NoEquals("hip-cam.r4".into()));
        assert_eq!(
            e.to_string(),
            "--set expects path=value, got \"hip-cam.r4\""
        );
        let e = "hip-cam..r4=1".parse::<Override>().unwrap_err();
        assert_eq!(e.to_string(), "--set: bad field path \"hip-cam..r4\"");
        assert_eq!(
            parse_value("1\nother = 2"),
            Err(ValueError::MoreToml {
                value: "1\nother = 2".into(),
                key: "other".into()
            })
        );
    }
}
