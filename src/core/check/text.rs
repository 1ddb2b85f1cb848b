//! Checks for people: the table every command prints and where a value occurs, in words.

use super::{Check, Location};
use crate::core::units::DisplayUnit;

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

/// `value` with `decimals` decimals when that fits in `width` characters, else in exponent form with two
/// significant digits (a safety factor of 123456.78 is "1.2e5", not a column pushed out of line); never
/// a signed zero.
fn fitted(value: f64, decimals: usize, width: usize) -> String {
    let fixed = format!("{value:.decimals$}");
    let text = if fixed.len() <= width {
        fixed
    } else {
        format!("{value:.1e}")
    };
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_string()
    } else {
        text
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
            .map_or_else(|| "-".into(), |m| format!("{}%", fitted(m, 1, 8)));
        let sf = c
            .safety_factor
            .filter(|s| s.is_finite())
            .map(|s| fitted(s, 2, 7))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 25 item 12: a safety factor of 123456.78 (a tiny load on a large part) kept its column.
    #[test]
    fn a_large_safety_factor_or_margin_keeps_the_table_in_line() {
        let big = Check::at_most("strength.tiny_load", 1e-3, 123.456_78, "N");
        let small = Check::at_most("strength.normal", 50.0, 100.0, "N");
        let table = check_table_text(&[big, small]);
        let lines: Vec<&str> = table.lines().collect();
        let pass_column = |line: &str| line.find(" ok ").expect("a pass column");
        assert_eq!(pass_column(lines[1]), pass_column(lines[2]), "{table}");
        assert!(lines[1].contains("1.2e5"), "{table}");
        assert_eq!(fitted(-0.001, 2, 7), "0.00");
        assert_eq!(fitted(1.5, 2, 7), "1.50");
    }
}
