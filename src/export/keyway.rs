//! The cam's bore and its hub keyway: the default bore, the key standard of a bore's unit system
//! ([`KeyStandard::for_bore`]), and the keyway's width and depth from the standard key for the bore's
//! diameter.
//!
//! - **ANSI B17.1-1967 (R2013)**, square parallel keys: key width W = height H by shaft diameter; hub
//!   keyseat depth H/2 measured at the keyseat's side wall from the bore (the standard's dimension
//!   T = D - Y + H/2, Y = (D - sqrt(D^2 - W^2)) / 2 the chordal height; clearance C not included).
//! - **DIN 6885-1 (1968)**, parallel keys form A: key b x h by shaft diameter; hub keyway depth t2 measured
//!   from the bore at the keyway's centre line (the standard's dimension d + t2).
//!
//! Both give the keyway's top as a distance from the bore centre; tolerance classes (ANSI class 1/2,
//! DIN P9/JS9) are for the shop's note on the drawing, not part of the geometry.

use serde::Serialize;

/// The bore (cam shaft) diameter drawn when none is given: 0.75 in = 19.05 mm, m. `gaitcam run` and
/// `gaitcam export` pass the design's shaft diameter, or the strength check's least shaft diameter,
/// instead ([`crate::stages::drive::bore_diameter_m`]); its standard is then [`KeyStandard::for_bore`].
pub const DEFAULT_BORE_DIAMETER_M: f64 = 0.75 * IN;

/// Which standard sizes the keyway.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum KeyStandard {
    /// ANSI B17.1 square parallel key (inch bores).
    AnsiB17_1,
    /// DIN 6885-1 form A parallel key (metric bores).
    Din6885,
    /// No keyway: the bore is a plain circle with a timing notch on the heel-strike line.
    None,
}

/// A hub keyway: a rectangular slot in the bore wall.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Keyway {
    /// The standard it follows.
    pub standard: KeyStandard,
    /// Key designation, e.g. "3/16 x 3/16 in" or "6 x 6 mm".
    pub key: &'static str,
    /// Keyway width, m.
    pub width_m: f64,
    /// Distance from the bore centre to the keyway's top (flat bottom of the slot in the hub), m.
    pub top_from_center_m: f64,
}

const IN: f64 = crate::core::units::INCH_M;
const MM: f64 = 1e-3;

/// ANSI B17.1 table 1, square keys: (shaft diameter over, up to and including, key width = height), in.
const ANSI_SQUARE: [(f64, f64, f64, &str); 10] = [
    (5.0 / 16.0, 7.0 / 16.0, 3.0 / 32.0, "3/32 x 3/32 in"),
    (7.0 / 16.0, 9.0 / 16.0, 1.0 / 8.0, "1/8 x 1/8 in"),
    (9.0 / 16.0, 7.0 / 8.0, 3.0 / 16.0, "3/16 x 3/16 in"),
    (7.0 / 8.0, 1.25, 1.0 / 4.0, "1/4 x 1/4 in"),
    (1.25, 1.375, 5.0 / 16.0, "5/16 x 5/16 in"),
    (1.375, 1.75, 3.0 / 8.0, "3/8 x 3/8 in"),
    (1.75, 2.25, 1.0 / 2.0, "1/2 x 1/2 in"),
    (2.25, 2.75, 5.0 / 8.0, "5/8 x 5/8 in"),
    (2.75, 3.25, 3.0 / 4.0, "3/4 x 3/4 in"),
    (3.25, 3.75, 7.0 / 8.0, "7/8 x 7/8 in"),
];

/// DIN 6885-1 form A: (shaft diameter over, up to and including, b, t2), mm.
const DIN_6885: [(f64, f64, f64, f64, &str); 12] = [
    (6.0, 8.0, 2.0, 1.0, "2 x 2 mm"),
    (8.0, 10.0, 3.0, 1.4, "3 x 3 mm"),
    (10.0, 12.0, 4.0, 1.8, "4 x 4 mm"),
    (12.0, 17.0, 5.0, 2.3, "5 x 5 mm"),
    (17.0, 22.0, 6.0, 2.8, "6 x 6 mm"),
    (22.0, 30.0, 8.0, 3.3, "8 x 7 mm"),
    (30.0, 38.0, 10.0, 3.3, "10 x 8 mm"),
    (38.0, 44.0, 12.0, 3.3, "12 x 8 mm"),
    (44.0, 50.0, 14.0, 3.8, "14 x 9 mm"),
    (50.0, 58.0, 16.0, 4.3, "16 x 10 mm"),
    (58.0, 65.0, 18.0, 4.4, "18 x 11 mm"),
    (65.0, 75.0, 20.0, 4.9, "20 x 12 mm"),
];

impl KeyStandard {
    /// The key standard of a bore's unit system: ANSI B17.1 for a bore that is a whole number of
    /// sixteenths of an inch and not a whole millimetre (3/4 in, 1 in), DIN 6885 otherwise (20 mm).
    pub fn for_bore(diameter_m: f64) -> KeyStandard {
        let whole = |x: f64| (x - x.round()).abs() < 1e-6;
        if whole(diameter_m / IN * 16.0) && !whole(diameter_m / MM) {
            KeyStandard::AnsiB17_1
        } else {
            KeyStandard::Din6885
        }
    }
}

/// The standard keyway for a bore of `diameter_m`; `None` when the standard is `None` or its table
/// does not cover the diameter.
pub fn keyway_for_bore(standard: KeyStandard, diameter_m: f64) -> Option<Keyway> {
    match standard {
        KeyStandard::AnsiB17_1 => {
            let d = diameter_m / IN;
            ANSI_SQUARE
                .iter()
                .find(|r| d > r.0 && d <= r.1)
                .map(|&(_, _, w, key)| {
                    // Side wall meets the bore at sqrt(r^2 - (W/2)^2) from the centre; the slot is H/2 = W/2 deep there.
                    let r = 0.5 * d;
                    let top = (r * r - 0.25 * w * w).sqrt() + 0.5 * w;
                    Keyway {
                        standard,
                        key,
                        width_m: w * IN,
                        top_from_center_m: top * IN,
                    }
                })
        }
        KeyStandard::Din6885 => {
            let d = diameter_m / MM;
            DIN_6885
                .iter()
                .find(|r| d > r.0 && d <= r.1)
                .map(|&(_, _, b, t2, key)| Keyway {
                    standard,
                    key,
                    width_m: b * MM,
                    top_from_center_m: (0.5 * d + t2) * MM,
                })
        }
        KeyStandard::None => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ANSI B17.1 for a 3/4 in bore: 3/16 in square key; T = D - Y + H/2 = 0.75 - 0.01191 + 0.09375 in
    /// from the far side of the bore (Machinery's Handbook, 29th ed., keys and keyseats).
    #[test]
    fn ansi_three_quarter_inch_bore() {
        let k = keyway_for_bore(KeyStandard::AnsiB17_1, 0.75 * IN).unwrap();
        assert!((k.width_m - 0.1875 * IN).abs() < 1e-12);
        let y = (0.75 - (0.75f64.powi(2) - 0.1875f64.powi(2)).sqrt()) / 2.0;
        let t = 0.75 - y + 0.09375;
        assert!((k.top_from_center_m - (t - 0.375) * IN).abs() < 1e-12);
    }

    /// DIN 6885 for a 20 mm bore: 6 x 6 key, t2 = 2.8 mm, so d + t2 = 22.8 mm.
    #[test]
    fn din_twenty_millimetre_bore() {
        let k = keyway_for_bore(KeyStandard::Din6885, 20.0 * MM).unwrap();
        assert!((k.width_m - 6.0 * MM).abs() < 1e-12);
        assert!((k.top_from_center_m + 10.0 * MM - 22.8 * MM).abs() < 1e-12);
        assert!(keyway_for_bore(KeyStandard::Din6885, 200.0 * MM).is_none());
    }
}

#[cfg(test)]
mod preferred_tests {
    use super::*;

    /// Issue 11 item 14: a metric bore from the preferred sizes gets a metric key, an inch bore an inch key.
    #[test]
    fn bores_are_preferred_sizes_and_keys_follow_their_unit_system() {
        assert_eq!(KeyStandard::for_bore(0.022), KeyStandard::Din6885);
        assert_eq!(KeyStandard::for_bore(0.75 * IN), KeyStandard::AnsiB17_1);
        assert_eq!(KeyStandard::for_bore(IN), KeyStandard::AnsiB17_1);
        assert_eq!(KeyStandard::for_bore(0.0215), KeyStandard::Din6885);
        let k = keyway_for_bore(KeyStandard::for_bore(0.022), 0.022).unwrap();
        assert_eq!(k.key, "6 x 6 mm");
        // Every preferred shaft size (the bore a design without a shaft diameter gets) is metric.
        for d in crate::math::strength::shaft_sizes::preferred_diameters_m() {
            assert_eq!(KeyStandard::for_bore(d), KeyStandard::Din6885, "{d}");
        }
    }
}
