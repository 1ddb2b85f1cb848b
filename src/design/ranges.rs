//! Plausible ranges of design-file values for a wearable orthosis (issue 25, item 4): one table of
//! defaults by dimension, and named ranges that narrow them where the physics says so. The design
//! reader (`reader::Section`) applies them to every quantity and plain number it reads, and `--set`
//! values go through the same reader. A value outside its range is a problem naming the field, the
//! value as written and the range in the units the table writes it in.
//!
//! The ranges are wide: they refuse typing errors and absurd values (`r1 = "1e300 in"`, a plate stack
//! of 1e24 mm, a follower force of 6e9 N) that no orthosis can have, and that sent later stages into
//! endless loops or non-finite results; the checks of the design (pressure angle, strength) judge
//! everything in between. `docs/design-file.md`, "Plausible ranges", lists this table; a test keeps
//! the two equal.

use crate::core::units::{parse_si, Dimension};

/// The default range of a dimension: the smallest magnitude of a value that must be positive, and the
/// largest magnitude of any value (a signed value lies in -largest ..= largest).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DimensionRange {
    /// The dimension.
    pub dimension: Dimension,
    /// The smallest value of a field that must be positive, with its unit.
    pub smallest_positive: &'static str,
    /// The largest magnitude, with its unit.
    pub largest: &'static str,
}

/// A named field's range, inclusive at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldRange {
    /// The field's dotted path; a segment `*` matches any key, `*suffix` any key ending in `suffix`, and a
    /// leading `**.` any number of keys before the rest.
    pub field: &'static str,
    /// The dimension, or `None` for a plain number.
    pub dimension: Option<Dimension>,
    /// The least value, with its unit (a plain number for a plain number).
    pub lo: &'static str,
    /// The largest value.
    pub hi: &'static str,
    /// Why, in a few words (for the message and the docs).
    pub why: &'static str,
}

use Dimension::*;

/// The defaults by dimension.
pub const DIMENSION_RANGES: [DimensionRange; 13] = [
    dim(Length, "1 um", "2 m"),
    dim(Angle, "1e-6 deg", "360 deg"),
    dim(Force, "0.001 N", "100 kN"),
    dim(Torque, "1e-6 N*m", "10000 N*m"),
    dim(Time, "1e-9 s", "60 min"),
    dim(Power, "0.001 W", "100 kW"),
    dim(Mass, "1 g", "500 kg"),
    dim(Pressure, "1 kPa", "2000 GPa"),
    dim(AngularSpeed, "1e-6 rad/s", "100000 rpm"),
    dim(Speed, "1e-9 m/s", "100 m/s"),
    dim(Stiffness, "1 N/m", "1e10 N/m"),
    dim(Damping, "1e-6 N*s/m", "1e8 N*s/m"),
    dim(Density, "1 kg/m^3", "25000 kg/m^3"),
];

/// The default range of a plain number (a factor, a ratio, a weight): -1e6 ..= 1e6.
pub const NUMBER_LARGEST: &str = "1e6";

const fn dim(
    dimension: Dimension,
    smallest_positive: &'static str,
    largest: &'static str,
) -> DimensionRange {
    DimensionRange {
        dimension,
        smallest_positive,
        largest,
    }
}

const fn field(
    field: &'static str,
    dimension: Option<Dimension>,
    lo: &'static str,
    hi: &'static str,
    why: &'static str,
) -> FieldRange {
    FieldRange {
        field,
        dimension,
        lo,
        hi,
        why,
    }
}

/// The named ranges; the first that matches a field applies.
pub const FIELD_RANGES: &[FieldRange] = &[
    field(
        "*-cam.r1",
        Some(Length),
        "1 mm",
        "2 m",
        "a link of an orthosis",
    ),
    field(
        "*-cam.r3",
        Some(Length),
        "1 mm",
        "2 m",
        "a link of an orthosis",
    ),
    field(
        "*-cam.r4",
        Some(Length),
        "1 mm",
        "2 m",
        "a link of an orthosis",
    ),
    field(
        "*-cam.roller-diameter",
        Some(Length),
        "1 mm",
        "100 mm",
        "a cam follower's roller",
    ),
    field(
        "*-cam.roller-width",
        Some(Length),
        "0.1 mm",
        "100 mm",
        "a cam follower's roller",
    ),
    field(
        "*-cam.rim-width",
        Some(Length),
        "0.1 mm",
        "200 mm",
        "a cam's rim",
    ),
    field(
        "**.pressure-angle-max",
        Some(Angle),
        "0.01 deg",
        "90 deg",
        "a pressure angle",
    ),
    field(
        "**.transmission-angle-min",
        Some(Angle),
        "0.01 deg",
        "180 deg",
        "a transmission angle",
    ),
    field(
        "**.transmission-angle-max",
        Some(Angle),
        "0.01 deg",
        "180 deg",
        "a transmission angle",
    ),
    field(
        "**.flank-curvature-ratio-min",
        None,
        "1",
        "100",
        "flank radius over roller radius",
    ),
    field("**.hardness-hrc", None, "0", "75", "the Rockwell C scale"),
    field("**.*safety-factor", None, "0.01", "100", "a safety factor"),
    field(
        "**.keyseat-kf",
        None,
        "1",
        "10",
        "a stress-concentration factor",
    ),
    field(
        "**.keyseat-kfs",
        None,
        "1",
        "10",
        "a stress-concentration factor",
    ),
    field(
        "**.youngs-modulus",
        Some(Pressure),
        "1 MPa",
        "2000 GPa",
        "an engineering material",
    ),
    field(
        "**.yield-strength",
        Some(Pressure),
        "1 MPa",
        "10 GPa",
        "an engineering material",
    ),
    field(
        "**.ultimate-strength",
        Some(Pressure),
        "1 MPa",
        "10 GPa",
        "an engineering material",
    ),
    field(
        "**.endurance-limit",
        Some(Pressure),
        "1 MPa",
        "10 GPa",
        "an engineering material",
    ),
    field(
        "**.allowable-contact-stress",
        Some(Pressure),
        "1 MPa",
        "10 GPa",
        "an engineering material",
    ),
    field(
        "**.bending-stress-factor",
        Some(Pressure),
        "1 MPa",
        "10 GPa",
        "an engineering material",
    ),
    field(
        "foot-release.stroke",
        Some(Length),
        "0.1 mm",
        "500 mm",
        "a footplate's retraction",
    ),
    field(
        "foot-release.plate-stack",
        Some(Length),
        "1 mm",
        "500 mm",
        "a footplate's plate stack",
    ),
    field(
        "body.leg-length",
        Some(Length),
        "0.3 m",
        "1.5 m",
        "an adult's leg",
    ),
    field(
        "solver.residual-tolerance",
        Some(Length),
        "1e-15 m",
        "1 mm",
        "a loop-closure residual",
    ),
    field(
        "optimize.weights.*",
        None,
        "0",
        "1e6",
        "an objective's weight",
    ),
];

/// A resolved range in SI units, with its text for messages.
#[derive(Debug, Clone, PartialEq)]
pub struct Range {
    /// Least value, SI.
    pub lo_si: f64,
    /// Largest value, SI.
    pub hi_si: f64,
    /// The least value as the table writes it.
    pub lo: String,
    /// The largest value as the table writes it.
    pub hi: &'static str,
    /// Why (a named range), or `None` for a dimension's default.
    pub why: Option<&'static str>,
}

/// Whether a field must be positive (the reader's `positive`) or may have either sign (`quantity`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sign {
    /// `> 0`: the default range starts at the dimension's smallest positive value.
    Positive,
    /// Either sign: the default range is symmetric about zero.
    Signed,
}

fn value_of(text: &str, dimension: Option<Dimension>) -> f64 {
    match dimension {
        Some(d) => parse_si(text, d).unwrap_or(f64::NAN),
        None => text.trim().parse().unwrap_or(f64::NAN),
    }
}

/// Whether `pattern` (module docs of [`FieldRange::field`]) matches the dotted `path`; list indices
/// (`stiffness[3]`) are ignored.
fn matches(pattern: &str, path: &str) -> bool {
    let path = path.split('[').next().unwrap_or(path);
    if let Some(rest) = pattern.strip_prefix("**.") {
        let keys = path.split('.').count();
        let wanted = rest.split('.').count();
        return keys >= wanted
            && matches(
                rest,
                &path
                    .split('.')
                    .skip(keys - wanted)
                    .collect::<Vec<_>>()
                    .join("."),
            );
    }
    let (mut p, mut f) = (pattern.split('.'), path.split('.'));
    loop {
        match (p.next(), f.next()) {
            (None, None) => return true,
            (Some(ps), Some(fs)) => {
                let ok = match ps.strip_prefix('*') {
                    Some(suffix) => fs.ends_with(suffix),
                    None => ps == fs,
                };
                if !ok {
                    return false;
                }
            }
            _ => return false,
        }
    }
}

/// The range of the field at `path`: its named range, else its dimension's default.
pub fn range_of(path: &str, dimension: Option<Dimension>, sign: Sign) -> Range {
    if let Some(r) = FIELD_RANGES
        .iter()
        .find(|r| r.dimension == dimension && matches(r.field, path))
    {
        return Range {
            lo_si: value_of(r.lo, dimension),
            hi_si: value_of(r.hi, dimension),
            lo: r.lo.to_string(),
            hi: r.hi,
            why: Some(r.why),
        };
    }
    match dimension.and_then(|d| DIMENSION_RANGES.iter().find(|r| r.dimension == d)) {
        Some(r) => {
            let hi_si = value_of(r.largest, dimension);
            match sign {
                Sign::Positive => Range {
                    lo_si: value_of(r.smallest_positive, dimension),
                    hi_si,
                    lo: r.smallest_positive.to_string(),
                    hi: r.largest,
                    why: None,
                },
                Sign::Signed => Range {
                    lo_si: -hi_si,
                    hi_si,
                    lo: format!("-{}", r.largest),
                    hi: r.largest,
                    why: None,
                },
            }
        }
        None => {
            let hi_si = value_of(NUMBER_LARGEST, None);
            Range {
                lo_si: -hi_si,
                hi_si,
                lo: format!("-{NUMBER_LARGEST}"),
                hi: NUMBER_LARGEST,
                why: None,
            }
        }
    }
}

/// The problem with `value_si` (written as `written`) at `path`, if it lies outside its range.
pub fn problem(
    path: &str,
    dimension: Option<Dimension>,
    sign: Sign,
    value_si: f64,
    written: &str,
) -> Option<String> {
    // NaN marks a value already reported; an infinite one is a finite number times its unit's factor
    // ("1e300 GPa"), outside every range.
    if value_si.is_nan() {
        return None;
    }
    let r = range_of(path, dimension, sign);
    if (r.lo_si..=r.hi_si).contains(&value_si) {
        return None;
    }
    let why = r.why.map(|w| format!(" ({w})")).unwrap_or_default();
    Some(format!(
        "{written} is outside the plausible range {} to {} for a wearable orthosis{why}",
        r.lo, r.hi
    ))
}

/// The ranges as the Markdown tables of `docs/design-file.md` ("Plausible ranges"): the defaults by
/// dimension, then the named fields.
#[cfg(test)]
fn markdown_tables() -> String {
    let mut out =
        String::from("| dimension | a field that must be > 0 | any other field |\n|---|---|---|\n");
    for r in DIMENSION_RANGES {
        out.push_str(&format!(
            "| {} | {} to {} | -{} to {} |\n",
            r.dimension, r.smallest_positive, r.largest, r.largest, r.largest
        ));
    }
    out.push_str(&format!(
        "| plain number | | -{NUMBER_LARGEST} to {NUMBER_LARGEST} |\n\n"
    ));
    out.push_str("| field | range | why |\n|---|---|---|\n");
    for r in FIELD_RANGES {
        out.push_str(&format!(
            "| `{}` | {} to {} | {} |\n",
            r.field, r.lo, r.hi, r.why
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The docs' tables are this module's, verbatim (the code is the source of truth).
    #[test]
    fn the_design_file_reference_lists_these_ranges() {
        let doc = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/design-file.md"));
        let tables = markdown_tables();
        assert!(
            doc.contains(&tables),
            "docs/design-file.md, \"Plausible ranges\", must hold exactly:\n{tables}"
        );
    }

    #[test]
    fn every_range_reads_in_its_dimension_and_is_ordered() {
        for r in FIELD_RANGES {
            let (lo, hi) = (value_of(r.lo, r.dimension), value_of(r.hi, r.dimension));
            assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{r:?}");
        }
        for r in DIMENSION_RANGES {
            let d = Some(r.dimension);
            let (lo, hi) = (value_of(r.smallest_positive, d), value_of(r.largest, d));
            assert!(lo > 0.0 && hi > lo, "{r:?}");
            let neg = range_of("x", d, Sign::Signed);
            assert_eq!(value_of(&neg.lo, d), -hi, "{r:?}");
        }
    }

    #[test]
    fn r1_of_1e300_in_is_outside_the_plausible_range() {
        let m = problem(
            "hip-cam.r1",
            Some(Length),
            Sign::Positive,
            1e300 * 0.0254,
            "1e300 in",
        );
        assert_eq!(
            m.as_deref(),
            Some("1e300 in is outside the plausible range 1 mm to 2 m for a wearable orthosis (a link of an orthosis)")
        );
        assert_eq!(
            problem("knee-cam.r1", Some(Length), Sign::Positive, 0.127, "5 in"),
            None
        );
    }

    #[test]
    fn patterns_match_whole_segments_and_suffixes() {
        assert!(matches("*-cam.r1", "knee-cam.r1"));
        assert!(!matches("*-cam.r1", "tolerances.r1"));
        assert!(matches(
            "**.*safety-factor",
            "hip-cam.follower-safety-factor"
        ));
        assert!(matches("**.*safety-factor", "hip-cam.shaft.safety-factor"));
        assert!(matches(
            "**.pressure-angle-max",
            "limits.pressure-angle-max"
        ));
        assert!(!matches("**.pressure-angle-max", "pressure-angle-max.x"));
        assert!(matches("*.stiffness", "dynamics.stiffness[3]"));
        assert!(!matches("a.b", "a.b.c"));
    }
}
