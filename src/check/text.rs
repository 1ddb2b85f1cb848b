//! Checks for people: the table every command prints and where a value occurs, in words.

use super::{Check, Location};
use crate::units::DisplayUnit;

/// Where a check's value occurs, in words.
pub fn location_text(l: &Location) -> String {
    use Location::*;
    match l {
        StrideFraction {
            stride_fraction,
            time_s,
        } => format!(
            "{:.1} % of the stride ({time_s:.3} s)",
            100.0 * stride_fraction
        ),
        CrankAngle {
            crank_angle_rad,
            retraction_m,
        } => {
            format!(
                "crank {:.1} deg, retraction {:.2} mm",
                crank_angle_rad.to_degrees(),
                1e3 * retraction_m
            )
        }
        ReleaseTime {
            time_s,
            retraction_m,
        } => format!(
            "{time_s:.3} s into the release, retraction {:.2} mm",
            1e3 * retraction_m
        ),
        WholeCycle => "whole cycle".into(),
        Static => "static".into(),
    }
}

/// Checks as a table: id, value, limit, unit, margin, safety factor, pass, where.
pub fn check_table_text(checks: &[Check]) -> String {
    let mut t = format!(
        "  {:<42} {:>13} {:>13} {:>6} {:>9} {:>7} {:>5}  {}\n",
        "check", "value", "limit", "unit", "margin", "SF", "pass", "where"
    );
    for c in checks {
        let shown = DisplayUnit::of(&c.unit);
        let margin = c
            .margin_percent()
            .map_or_else(|| "-".into(), |m| format!("{m:.1}%"));
        let sf = c
            .safety_factor
            .filter(|s| s.is_finite())
            .map(|s| format!("{s:.2}"))
            .unwrap_or_else(|| "-".into());
        t.push_str(&format!(
            "  {:<42} {:>13} {:>13} {:>6} {:>9} {:>7} {:>5}  {}\n",
            c.id,
            shown.table_number(c.value),
            shown.table_number(c.limit),
            shown.unit,
            margin,
            sf,
            if c.pass { "ok" } else { "FAIL" },
            location_text(&c.location)
        ));
    }
    t
}
