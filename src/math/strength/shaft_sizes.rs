//! Preferred shaft diameters: the one table of standard sizes from which the cam shaft's diameter is
//! selected when the design names none (`shaft`), and which the drawings' bore takes (`export`).
//!
//! The sizes are the cylindrical shaft-end diameters of DIN 748-1 and IEC 60072-1 from 6 to 95 mm, the
//! sizes for which shafts, hubs and keys are stocked; from 20 mm up most of them are ISO 3 R20 preferred
//! numbers in ISO 497's rounded form R'20 (20, 22, 25, 28, 32, 40, 45, 50, 56, 63, 71, 80, 90), with the
//! common shaft sizes between them. Sources and the selection rule: `docs/strength.md`, 4.

/// Preferred shaft diameters, mm, increasing (module doc).
pub const PREFERRED_SHAFT_DIAMETERS_MM: [f64; 37] = [
    6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0, 16.0, 18.0, 19.0, 20.0, 22.0, 24.0, 25.0, 28.0,
    30.0, 32.0, 35.0, 38.0, 40.0, 42.0, 45.0, 48.0, 50.0, 55.0, 56.0, 60.0, 63.0, 65.0, 70.0, 71.0,
    75.0, 80.0, 85.0, 90.0, 95.0,
];

/// Where the table comes from, for reports.
pub const PREFERRED_SHAFT_DIAMETERS_SOURCE: &str =
    "DIN 748-1 / IEC 60072-1 cylindrical shaft-end diameters, 6 to 95 mm";

/// The preferred diameters, m, increasing.
pub fn preferred_diameters_m() -> impl Iterator<Item = f64> {
    PREFERRED_SHAFT_DIAMETERS_MM.iter().map(|d| d * 1e-3)
}

/// The smallest preferred diameter that is at least `least_m` (exactly: a diameter equal to the least
/// passes), m; `None` when the least exceeds the largest size of the table.
pub fn smallest_preferred_m(least_m: f64) -> Option<f64> {
    preferred_diameters_m().find(|&d| d >= least_m)
}

/// The preferred diameter just below `diameter_m`, m (`None` for the smallest size or below).
pub fn next_smaller_preferred_m(diameter_m: f64) -> Option<f64> {
    preferred_diameters_m()
        .take_while(|&d| d < diameter_m)
        .last()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_increases_and_the_selection_rounds_up() {
        assert!(PREFERRED_SHAFT_DIAMETERS_MM.windows(2).all(|w| w[0] < w[1]));
        // 20.85 mm (the study's load case) -> 22 mm; a size itself is its own selection.
        assert_eq!(smallest_preferred_m(0.020_85), Some(0.022));
        assert_eq!(smallest_preferred_m(0.020), Some(0.020));
        assert_eq!(smallest_preferred_m(0.001), Some(0.006));
        assert_eq!(smallest_preferred_m(0.2), None);
        assert_eq!(next_smaller_preferred_m(0.022), Some(0.020));
        assert_eq!(next_smaller_preferred_m(0.006), None);
    }
}
