//! Bezier key points of a designed joint trajectory: `key-points = [[0.0, "19 deg"], [0.1, "21 deg"], ...]`
//! in `[gait.hip]` (or `[gait.knee]`, `[gait.ankle]`) of a design file, or at the top of a key-point file
//! for `gaitcam fit --key-points`.
//!
//! Each entry is one control point `[stride fraction, angle with its unit]`; 3m + 1 of them make m cubic
//! Bezier segments sharing end points ([`crate::math::gait::bezier`]): the 1st, 4th, 7th, ... points are on the
//! curve, the two between each pair shape its tangents. The first point is at 0, the last at 1, and the
//! last angle must equal the first (one stride of a periodic trajectory). Problems are reported by field
//! path, per point where one point is at fault (`gait.hip.key-points[3]`).

use super::problems::{DesignError, Problem, Problems};
use super::reader::{plausible_at, show, Section};
use crate::core::units::{parse_si, Dimension};
use crate::math::gait::{BezierCurve, GaitError};
use toml::Value;

/// The closure of a key-point trajectory: last and first angle may differ by this, in degrees (1e-9 deg
/// is far below any angle written in a design file).
const CLOSURE_DEG: f64 = 1e-9;

/// Reads `key` of `section` as key points (angles in degrees); `None` when absent or with problems.
pub fn key_points(section: &Section, key: &str, p: &mut Problems) -> Option<BezierCurve> {
    let value = section.raw_value(key)?;
    let path = section.path_of(key);
    let Value::Array(items) = value else {
        p.push(
            &path,
            format!(
                "expected a list of [stride fraction, angle] points, e.g. [[0.0, \"19 deg\"], [0.1, \"21 deg\"], ...], got {}",
                show(value)
            ),
        );
        return None;
    };
    let before = p.0.len();
    let mut points = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let at = format!("{path}[{i}]");
        let pair = match item {
            Value::Array(pair) if pair.len() == 2 => pair,
            other => {
                p.push(&at, format!("expected [stride fraction, angle with its unit], e.g. [0.25, \"-5 deg\"], got {}", show(other)));
                continue;
            }
        };
        let x = match &pair[0] {
            Value::Float(x) => *x,
            Value::Integer(x) => *x as f64,
            other => {
                p.push(
                    &at,
                    format!(
                        "the stride fraction must be a number in [0, 1], got {}",
                        show(other)
                    ),
                );
                continue;
            }
        };
        let y = match &pair[1] {
            Value::String(s) => match parse_si(s, Dimension::Angle) {
                Ok(rad) => {
                    let before = p.0.len();
                    let written = crate::core::units::excerpt(s.trim());
                    let sign = super::ranges::Sign::Signed;
                    plausible_at(&at, Some(Dimension::Angle), sign, rad, &written, p);
                    if p.0.len() > before {
                        continue;
                    }
                    rad.to_degrees()
                }
                Err(e) => {
                    p.push(&at, e.to_string());
                    continue;
                }
            },
            other => {
                p.push(
                    &at,
                    format!(
                        "the angle needs its unit, e.g. \"-5 deg\", got {}",
                        show(other)
                    ),
                );
                continue;
            }
        };
        points.push([x, y]);
    }
    if p.0.len() > before {
        return None;
    }
    let curve = BezierCurve::new(points).map_err(|e| {
        let index = match e {
            GaitError::BezierNonFinite { index, .. }
            | GaitError::BezierNotIncreasing { index, .. } => Some(index),
            GaitError::BezierNotMonotone { segment, .. } => Some(3 * segment + 1),
            _ => None,
        };
        let at = index.map_or(path.clone(), |i| format!("{path}[{i}]"));
        p.push(at, e.to_string());
    });
    let curve = curve.ok()?;
    let (first, last) = (
        curve.points()[0][1],
        curve.points()[curve.points().len() - 1][1],
    );
    if (last - first).abs() > CLOSURE_DEG {
        p.push(
            format!("{path}[{}]", curve.points().len() - 1),
            format!("one stride must end where it starts: the last angle is {last} deg, the first {first} deg"),
        );
        return None;
    }
    Some(curve)
}

/// Reads a key-point file: TOML with one key, `key-points` (module docs); every problem by field path.
pub fn read_key_points(name: &str, text: &str) -> Result<BezierCurve, DesignError> {
    let error = |problems: Vec<Problem>| DesignError {
        source_name: name.to_string(),
        problems,
    };
    let table: toml::Table = toml::from_str(text).map_err(|e| {
        let (line, column) = e
            .span()
            .map(|s| super::problems::line_column(text, s.start))
            .unzip();
        error(vec![Problem {
            path: String::new(),
            message: format!("malformed TOML: {}", e.message()),
            line,
            column,
        }])
    })?;
    let root = Section::root(&table);
    let mut p = Problems::default();
    let curve = key_points(&root, "key-points", &mut p);
    if !root.has("key-points") {
        p.push(
            "key-points",
            "missing: the list of [stride fraction, angle] control points",
        );
    }
    root.finish(&mut p);
    match curve {
        Some(c) if p.0.is_empty() => Ok(c),
        _ => Err(error(p.0)),
    }
}
