//! Units for people: one display unit per quantity kind, used by every text table and report (issue 11,
//! item 13). Inside gaitcam values stay SI; only text shown to an engineer goes through here. JSON and
//! CSV keep SI with the unit in the field name.
//!
//! | SI unit | shown as | decimals |
//! |---|---|---|
//! | m | mm | 3 |
//! | rad | deg | 2 |
//! | Pa | MPa | 1 |
//! | N | kN | 3 |
//! | N*m | N*m | 2 |
//! | W | W | 1 |
//! | rad/s | rad/s | 3 |
//! | s | s | 3 |
//! | h | h | 0 |
//! | count | count | 0 |
//! | 1 (a ratio) | 1 | 3 |
//!
//! Any other unit is shown as it is, with 3 decimals.

/// How one SI unit is shown: the display unit, its factor from SI, and the digits after the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit<'a> {
    /// The unit shown ("mm", "MPa", ...).
    pub unit: &'a str,
    /// Display value per SI value (1e3 for m to mm).
    pub per_si: f64,
    /// Digits after the decimal point.
    pub decimals: usize,
}

impl<'a> DisplayUnit<'a> {
    /// The display unit of a quantity whose SI unit is `si_unit` (see the module's table).
    pub fn of(si_unit: &'a str) -> DisplayUnit<'a> {
        let (unit, per_si, decimals) = match si_unit {
            "m" => ("mm", 1e3, 3),
            "rad" => ("deg", 180.0 / std::f64::consts::PI, 2),
            "deg" => ("deg", 1.0, 2),
            "Pa" => ("MPa", 1e-6, 1),
            "N" => ("kN", 1e-3, 3),
            "N*m" => ("N*m", 1.0, 2),
            "W" => ("W", 1.0, 1),
            "rad/s" => ("rad/s", 1.0, 3),
            "s" => ("s", 1.0, 3),
            "h" => ("h", 1.0, 0),
            "count" => ("count", 1.0, 0),
            "1" => ("1", 1.0, 3),
            _ => {
                return DisplayUnit {
                    unit: si_unit,
                    per_si: 1.0,
                    decimals: 3,
                }
            }
        };
        DisplayUnit {
            unit,
            per_si,
            decimals,
        }
    }

    /// The number alone, in this unit with its decimals ("-" when not finite).
    pub fn number(&self, value_si: f64) -> String {
        self.number_with(value_si, self.decimals)
    }

    /// The number alone with `decimals` digits after the point ("-" when not finite).
    pub fn number_with(&self, value_si: f64, decimals: usize) -> String {
        let v = value_si * self.per_si;
        if !v.is_finite() {
            return "-".into();
        }
        // No "-0.000": a value that rounds to zero is shown as zero.
        let shown = format!("{v:.decimals$}");
        if shown
            .trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            format!("{:.decimals$}", 0.0)
        } else {
            shown
        }
    }

    /// The number for a table: as [`Self::number`], but a non-zero value too small to show in the
    /// unit's decimals (a Newton residual, a tolerance) in scientific notation in the same unit.
    pub fn table_number(&self, value_si: f64) -> String {
        let v = value_si * self.per_si;
        if v != 0.0 && v.is_finite() && v.abs() < 0.5 * 10f64.powi(-(self.decimals as i32)) {
            format!("{v:.3e}")
        } else {
            self.number(value_si)
        }
    }
}

/// An SI value in its display unit: number and unit ("874.5 MPa", "14.490 kN").
pub fn display(value_si: f64, si_unit: &str) -> String {
    let u = DisplayUnit::of(si_unit);
    format!("{} {}", u.number(value_si), u.unit)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The examples: never "8.745e8 Pa", "14490.000000 N", "0.000000 count", rad.
    #[test]
    fn each_quantity_kind_has_one_display_unit() {
        assert_eq!(display(8.745e8, "Pa"), "874.5 MPa");
        assert_eq!(display(14490.0, "N"), "14.490 kN");
        assert_eq!(display(0.0, "count"), "0 count");
        assert_eq!(display(0.015_24, "m"), "15.240 mm");
        assert_eq!(display(std::f64::consts::FRAC_PI_2, "rad"), "90.00 deg");
        assert_eq!(display(42.867_586, "N*m"), "42.87 N*m");
        assert_eq!(display(0.08, "1"), "0.080 1");
        assert_eq!(display(2.0, "m/s"), "2.000 m/s");
    }

    #[test]
    fn a_tolerance_below_the_units_decimals_stays_visible() {
        let mm = DisplayUnit::of("m");
        assert_eq!(mm.table_number(2.54e-7), "2.540e-4");
        assert_eq!(mm.table_number(0.0), "0.000");
        assert_eq!(mm.table_number(0.0152), "15.200");
    }

    #[test]
    fn no_negative_zero_and_no_nan_digits() {
        assert_eq!(display(-1e-9, "m"), "0.000 mm");
        assert_eq!(DisplayUnit::of("N").number(f64::INFINITY), "-");
        assert_eq!(DisplayUnit::of("N").number(f64::NAN), "-");
    }
}
