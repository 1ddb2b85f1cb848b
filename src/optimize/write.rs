//! The optimized design as a design file: the original text with its comments and units kept, the
//! command line's `--set` overrides applied, and the optimized variables written in the unit the file
//! used for them (toml_edit preserves everything else). The variables, the chosen roller and Newton's
//! first guess go to the section of the optimized cam (`[hip-cam]`, or `[knee-cam]` for `--joint
//! knee`); the other cam's section is left as it was.

use super::joint;
use super::roller::RollerTrial;
use super::variables::VariableAccess;
use super::OptimizeOutcome;
use crate::core::units::{from_si, Dimension};
use crate::design::Override;
use crate::stages::drive::parts::{PartChoice, PartRole};

/// Why the design file could not be rewritten.
#[derive(Debug, thiserror::Error)]
#[error("cannot write the optimized design: {0}")]
pub struct WriteDesignError(pub String);

/// A number as the design file writes it: nine decimals (as before) when they hold the value to a
/// relative 1e-9, else the shortest exponent form that reads back exactly, so that a small positive
/// value is never written as `0.000000000` (which the loader refuses as not > 0).
fn number_text(value: f64) -> String {
    let fixed = format!("{value:.9}");
    let back: f64 = fixed.parse().unwrap_or(f64::NAN);
    if (back - value).abs() <= 1e-9 * value.abs() {
        fixed
    } else {
        format!("{value:e}")
    }
}

/// Newton's first guess of r2 as written (0.1 mm), when the loader accepts it (> 0): a pose with
/// r2 <= 0 is not written and the file's own guess stays (the re-check then reports what happens).
fn first_guess_r2_text(r2_m: f64) -> Option<String> {
    let text = format!("{:.1} mm", 1e3 * r2_m);
    let mm: f64 = text.trim_end_matches(" mm").parse().ok()?;
    (mm > 0.0).then_some(text)
}

fn unit_of(text: &str) -> Option<String> {
    let t = text.trim();
    let i = t.find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E')?;
    Some(t[i..].trim().to_string())
}

fn set(
    doc: &mut toml_edit::DocumentMut,
    path: &str,
    value: toml_edit::Item,
) -> Result<(), WriteDesignError> {
    let keys: Vec<&str> = path.split('.').collect();
    let (last, parents) = keys
        .split_last()
        .ok_or_else(|| WriteDesignError(format!("empty path {path}")))?;
    // A section may be written as a table or as an inline table (`hip-cam = { r1 = "5 in", ... }`,
    // which validates like the other and ended in "hip-cam is not a table").
    let mut table: &mut dyn toml_edit::TableLike = doc.as_table_mut();
    for k in parents {
        if !table.contains_key(k) {
            table.insert(k, toml_edit::Item::Table(toml_edit::Table::new()));
        }
        table = table
            .get_mut(k)
            .and_then(toml_edit::Item::as_table_like_mut)
            .ok_or_else(|| WriteDesignError(format!("{path}: {k} is not a table")))?;
    }
    table.insert(last, value);
    Ok(())
}

/// The text of the optimized design file; `roller` is the follower chosen from the catalog, if the
/// roller was a variable (for the hip cam written as `follower` and `roller-diameter`, a `roller-width`
/// of the old roller removed so that the catalog's applies; for the knee cam, which names no follower,
/// as `roller-diameter`, the catalog's first entry of that diameter).
pub fn optimized_design_text(
    source: &str,
    overrides: &[Override],
    outcome: &OptimizeOutcome,
    roller: Option<&RollerTrial>,
    parts: &[PartChoice],
    evaluations: usize,
    name: &str,
) -> Result<String, WriteDesignError> {
    let mut doc: toml_edit::DocumentMut = source
        .parse()
        .map_err(|e: toml_edit::TomlError| WriteDesignError(e.to_string()))?;
    for o in overrides {
        let item = format!("v = {}", o.value)
            .parse::<toml_edit::DocumentMut>()
            .ok()
            .and_then(|d| d.get("v").cloned())
            .unwrap_or_else(|| toml_edit::value(o.value.clone()));
        set(&mut doc, &o.path, item)?;
    }
    let cam = joint::section(outcome.spec.joint);
    for b in &outcome.spec.variables {
        let v = b.variable;
        let key = format!("{cam}.{}", v.key());
        let old = doc
            .get(cam)
            .and_then(|t| t.get(v.key()))
            .and_then(|i| i.as_str())
            .map(str::to_string);
        let dim = if v.is_length() {
            Dimension::Length
        } else {
            Dimension::Angle
        };
        let unit = old
            .as_deref()
            .and_then(unit_of)
            .filter(|u| from_si(1.0, u, dim).is_some())
            .unwrap_or_else(|| {
                if v.is_length() {
                    "mm".into()
                } else {
                    "deg".into()
                }
            });
        let value = from_si(v.get(&outcome.settings), &unit, dim)
            .filter(|x| x.is_finite())
            .ok_or_else(|| WriteDesignError(format!("{key}: no finite value in {unit}")))?;
        let text = format!("{} {unit}", number_text(value));
        let mut item = toml_edit::value(text);
        // Keep the line's comment.
        if let Some(old_item) = doc
            .get(cam)
            .and_then(|t| t.get(v.key()))
            .and_then(|i| i.as_value())
        {
            if let Some(val) = item.as_value_mut() {
                *val.decor_mut() = old_item.decor().clone();
            }
        }
        set(&mut doc, &key, item)?;
    }
    if let Some(r) = roller {
        let comment = format!(
            " # {} chosen by gaitcam optimize from the catalog",
            r.designation
        );
        let mut item = toml_edit::value(format!("{:.3} mm", 1e3 * r.roller_diameter_m));
        if let Some(v) = item.as_value_mut() {
            v.decor_mut().set_suffix(comment);
        }
        set(&mut doc, &format!("{cam}.roller-diameter"), item)?;
        if outcome.spec.joint == crate::core::legs::Joint::Hip {
            set(
                &mut doc,
                "hip-cam.follower",
                toml_edit::value(r.designation.clone()),
            )?;
            if let Some(t) = doc.get_mut("hip-cam").and_then(|t| t.as_table_like_mut()) {
                t.remove("roller-width");
            }
        }
    }
    write_parts(&mut doc, parts)?;
    // Newton's first guess near the optimized linkage's own pose (the old guess may lie nearer the other
    // assembly branch): the closed form at heel strike, rounded to 0.1 mm and 1 deg.
    if let Some((r2_text, theta3)) = outcome
        .first_pose
        .and_then(|(r2, theta3)| Some((first_guess_r2_text(r2)?, theta3)))
    {
        set(
            &mut doc,
            &format!("{cam}.first-guess-r2"),
            toml_edit::value(r2_text),
        )?;
        set(
            &mut doc,
            &format!("{cam}.first-guess-theta3"),
            toml_edit::value(format!("{:.0} deg", theta3.to_degrees())),
        )?;
    }
    set(&mut doc, "name", toml_edit::value(name))?;
    // The knee cam's variables by their section (`knee-cam.r1`); the hip cam's as they always were.
    let of_cam = |key: &str| match outcome.spec.joint {
        crate::core::legs::Joint::Hip => key.to_string(),
        crate::core::legs::Joint::Knee => format!("{cam}.{key}"),
    };
    let chosen: Vec<String> = outcome
        .spec
        .variables
        .iter()
        .map(|b| of_cam(b.variable.key()))
        .chain(roller.map(|_| of_cam("roller")))
        .chain(
            parts
                .iter()
                .filter(|p| p.smallest_adequate.is_some())
                .map(|p| p.role.key().to_string()),
        )
        .collect();
    let description = doc
        .get("description")
        .and_then(|d| d.as_str())
        .filter(|d| !d.is_empty())
        .map_or_else(
            || format!("optimized by gaitcam ({})", chosen.join(", ")),
            |d| format!("{d}, optimized by gaitcam ({})", chosen.join(", ")),
        );
    set(&mut doc, "description", toml_edit::value(description))?;
    let mut out = format!(
        "# Optimized by gaitcam optimize (seed {}, {evaluations} evaluations): {}\n",
        outcome.seed,
        chosen.join(", ")
    );
    out.push_str(&doc.to_string());
    Ok(out)
}

/// The chosen catalog parts, by name: `foot-release.motor`, `foot-release.worm` and `hip-cam.motor` become
/// catalog names (replacing the design's own tables; a hip gearmotor also replaces a `[hip-cam.reducer]`,
/// its gearhead takes the reducer's place). A part no catalog entry supplies is left as it is.
fn write_parts(
    doc: &mut toml_edit::DocumentMut,
    parts: &[PartChoice],
) -> Result<(), WriteDesignError> {
    for p in parts {
        let Some(name) = &p.smallest_adequate else {
            continue;
        };
        let (table, key) = match p.role {
            PartRole::FootReleaseMotor => ("foot-release", "motor"),
            PartRole::WormSet => ("foot-release", "worm"),
            PartRole::HipMotor => ("hip-cam", "motor"),
        };
        if let Some(t) = doc.get_mut(table).and_then(|t| t.as_table_like_mut()) {
            t.remove(key);
            if p.role == PartRole::HipMotor {
                t.remove("reducer");
            }
        }
        let mut item = toml_edit::value(name.clone());
        if let Some(v) = item.as_value_mut() {
            v.decor_mut()
                .set_suffix(format!(" # chosen by gaitcam optimize from {}", p.catalog));
        }
        set(doc, &format!("{table}.{key}"), item)?;
    }
    Ok(())
}

/// The design-file keys that hold paths relative to the design file.
const PATH_KEYS: [(&str, &str); 5] = [
    ("gait", "data"),
    ("load-case", "hip-moment-curve"),
    ("strength", "catalog"),
    ("strength", "motor-catalog"),
    ("strength", "worm-catalog"),
];

/// The design text to be written to `out_path`: relative paths (gait data, hip-moment curve, roller
/// catalog) that resolved against `source_dir` are rewritten to resolve from the new file's folder (as
/// absolute paths when the folders differ), so that the written design loads wherever it is written.
pub fn relocate_paths(
    text: &str,
    source_dir: &std::path::Path,
    out_path: &std::path::Path,
) -> Result<String, WriteDesignError> {
    let out_dir = match out_path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let same = |a: &std::path::Path, b: &std::path::Path| match (a.canonicalize(), b.canonicalize())
    {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    };
    if same(source_dir, &out_dir) {
        return Ok(text.to_string());
    }
    let mut doc: toml_edit::DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| WriteDesignError(e.to_string()))?;
    let mut changed = false;
    for (table, key) in PATH_KEYS {
        let Some(item) = doc.get_mut(table).and_then(|t| t.get_mut(key)) else {
            continue;
        };
        let Some(rel) = item.as_str().map(str::to_string) else {
            continue;
        };
        if (table, rel.as_str()) == ("gait", "winter") || std::path::Path::new(&rel).is_absolute() {
            continue;
        }
        let joined = source_dir.join(&rel);
        let abs = joined.canonicalize().unwrap_or(joined);
        let decor = item.as_value().map(|v| v.decor().clone());
        *item = toml_edit::value(abs.display().to_string());
        if let (Some(d), Some(v)) = (decor, item.as_value_mut()) {
            *v.decor_mut() = d;
        }
        changed = true;
    }
    Ok(if changed {
        doc.to_string()
    } else {
        text.to_string()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::units::parse_si;

    /// Every number the writer can produce reads back through the loader's parser, to the value, with
    /// its sign: a subnormal r4 was written as "0.000000000 in".
    #[test]
    fn written_numbers_read_back_exactly_enough_and_stay_positive() {
        let values = [
            0.06858,
            0.1 + 0.2,
            -0.0178,
            1e-3,
            4e-10,
            1e-12,
            f64::MIN_POSITIVE,
            5e-324,
            123456.789,
            1e300,
        ];
        for v_m in values {
            for unit in ["in", "mm", "m"] {
                let in_unit = from_si(v_m, unit, Dimension::Length).unwrap();
                let text = format!("{} {unit}", number_text(in_unit));
                let back = parse_si(&text, Dimension::Length).unwrap();
                assert!(
                    (back - v_m).abs() <= 1e-9 * v_m.abs(),
                    "{v_m} m: {text} -> {back}"
                );
                assert_eq!(back > 0.0, v_m > 0.0, "{v_m} m: {text}");
            }
        }
        assert_eq!(
            number_text(2.7),
            "2.700000000",
            "ordinary values keep their old form"
        );
    }

    /// theta2 = 0 deg put the heel-strike pose at r2 = -17.8 mm, written as a first guess that the
    /// loader refuses (> 0): such a guess is not written.
    #[test]
    fn a_first_guess_the_loader_refuses_is_not_written() {
        assert_eq!(first_guess_r2_text(0.0623).as_deref(), Some("62.3 mm"));
        for r2_m in [-0.0178, 0.0, 1e-6, f64::NAN] {
            assert_eq!(first_guess_r2_text(r2_m), None, "{r2_m}");
        }
        let text = first_guess_r2_text(0.00005).unwrap();
        assert!(parse_si(&text, Dimension::Length).unwrap() > 0.0, "{text}");
    }
}
