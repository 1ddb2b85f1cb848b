//! Quantities with units: parsing "5 in" into SI, converting back, and echoing numbers in messages.

use super::display::DisplayUnit;
use super::table::unit_names;
use super::table::Dimension;
/// Standard gravity, m/s^2 (exact by definition, CGPM 1901).
pub const STANDARD_GRAVITY_M_PER_S2: f64 = 9.806_65;

use std::fmt;

/// Why a text could not be read as a quantity of the expected dimension.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The text has no number at its start.
    #[error("expected a number followed by a unit of {dimension} (for example \"{example}\"), got \"{text}\"")]
    NotANumber {
        /// The offending text.
        text: String,
        /// What was expected.
        dimension: Dimension,
        /// An example of a valid value.
        example: &'static str,
    },
    /// A number without its unit.
    #[error(
        "\"{text}\" has no unit; write it with a unit of {dimension}, for example \"{example}\""
    )]
    MissingUnit {
        /// The offending text.
        text: String,
        /// What was expected.
        dimension: Dimension,
        /// An example of a valid value.
        example: &'static str,
    },
    /// A unit that gaitcam does not know at all.
    #[error("unknown unit \"{unit}\" in \"{text}\"; units of {dimension}: {known}")]
    UnknownUnit {
        /// The offending text.
        text: String,
        /// The unit part.
        unit: String,
        /// What was expected.
        dimension: Dimension,
        /// The units gaitcam knows for this dimension.
        known: String,
    },
    /// A known unit of another dimension ("5 N" for a length).
    #[error("\"{text}\" is a {found}, expected a {dimension} (units: {known})")]
    WrongDimension {
        /// The offending text.
        text: String,
        /// The dimension of the unit given.
        found: Dimension,
        /// What was expected.
        dimension: Dimension,
        /// The units gaitcam knows for this dimension.
        known: String,
    },
    /// NaN or infinity.
    #[error("\"{text}\" is not a finite number")]
    NotFinite {
        /// The offending text.
        text: String,
    },
}

/// Parses `text` (a number, optional spaces, a unit) as a quantity of `dimension`, in SI units.
///
/// The number may carry a sign and an exponent ("-90 deg", "2.5e-3 m"). The unit is required for every
/// dimension; "5" alone is an error naming an example. NaN and infinity are rejected.
pub fn parse_si(text: &str, dimension: Dimension) -> Result<f64, UnitError> {
    let trimmed = text.trim();
    let split = number_prefix_len(trimmed);
    let (number, unit) = trimmed.split_at(split);
    let unit = unit.trim();
    let lower = number.to_ascii_lowercase();
    if lower.contains("nan") || lower.contains("inf") {
        return Err(UnitError::NotFinite {
            text: excerpt(text),
        });
    }
    let value: f64 = match number.parse() {
        Ok(v) => v,
        Err(_) => {
            let word = trimmed.to_ascii_lowercase();
            if word.starts_with("nan")
                || word.starts_with("inf")
                || word.starts_with("+inf")
                || word.starts_with("-inf")
            {
                return Err(UnitError::NotFinite {
                    text: excerpt(text),
                });
            }
            return Err(UnitError::NotANumber {
                text: excerpt(text),
                dimension,
                example: dimension.example(),
            });
        }
    };
    if !value.is_finite() {
        return Err(UnitError::NotFinite {
            text: excerpt(text),
        });
    }
    if unit.is_empty() {
        return Err(UnitError::MissingUnit {
            text: excerpt(text),
            dimension,
            example: dimension.example(),
        });
    }
    match super::table::lookup(unit) {
        Some((found, factor, offset)) if found == dimension => Ok(value * factor + offset),
        Some((found, _, _)) => Err(UnitError::WrongDimension {
            text: excerpt(text),
            found,
            dimension,
            known: unit_names(dimension).join(", "),
        }),
        None => Err(UnitError::UnknownUnit {
            text: excerpt(text),
            unit: unit.to_string(),
            dimension,
            known: unit_names(dimension).join(", "),
        }),
    }
}

/// Converts an SI value to the named unit of its dimension (for output in inches, lbf*in, ...).
///
/// Returns `None` if the unit is unknown or of another dimension.
pub fn from_si(value_si: f64, unit: &str, dimension: Dimension) -> Option<f64> {
    match super::table::lookup(unit) {
        Some((found, factor, offset)) if found == dimension => Some((value_si - offset) / factor),
        _ => None,
    }
}

/// Converts a value in the named unit to SI. Returns `None` if the unit is unknown or of another dimension.
pub fn to_si(value: f64, unit: &str, dimension: Dimension) -> Option<f64> {
    match super::table::lookup(unit) {
        Some((found, factor, offset)) if found == dimension => Some(value * factor + offset),
        _ => None,
    }
}

/// Length of the numeric prefix of `s`: sign, digits, decimal point, exponent.
fn number_prefix_len(s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let mut digits = 0;
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
        digits += 1;
    }
    if digits > 0 && i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > start {
            i = j;
        }
    }
    i
}

/// Characters of an offending value that messages quote: a longer value is cut, with its length said.
pub const EXCERPT_CHARS: usize = 40;

/// `text` as an error message quotes it: whole when short, else its first [`EXCERPT_CHARS`] characters,
/// an ellipsis and the full length ("xxxx... (306 characters)").
pub fn excerpt(text: &str) -> String {
    let n = text.chars().count();
    if n <= EXCERPT_CHARS {
        text.to_string()
    } else {
        let head: String = text.chars().take(EXCERPT_CHARS).collect();
        format!("{head}... ({n} characters)")
    }
}

/// An SI value in its display unit ([`DisplayUnit::of`]: m as mm, rad as deg, Pa as MPa, N as kN, ...)
/// with `decimals` digits after the point.
pub fn display_si(value_si: f64, si_unit: &str, decimals: usize) -> String {
    let u = DisplayUnit::of(si_unit);
    format!("{} {}", u.number_with(value_si, decimals), u.unit)
}

/// Significant digits of a number that a message echoes ([`echo_number`]).
pub const ECHO_SIGNIFICANT_DIGITS: usize = 6;

/// A number as a message echoes it: at most [`ECHO_SIGNIFICANT_DIGITS`] significant digits, trailing zeros
/// dropped; in exponent form below 1e-4 or from 1e6 up ("2.54e298", never 300 digits); zero without a
/// sign; `NaN` and `inf` as Rust writes them.
pub fn echo_number(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return "0".into();
    }
    let digits = ECHO_SIGNIFICANT_DIGITS;
    let trim = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    let magnitude = value.abs().log10().floor() as i32;
    if (-4..6).contains(&magnitude) {
        let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
        let fixed = format!("{value:.decimals$}");
        // Rounding may carry into a new digit (999999.7 -> "1000000"): then the exponent form.
        if fixed
            .trim_start_matches('-')
            .split('.')
            .next()
            .map_or(0, str::len)
            <= digits
        {
            return trim(&fixed);
        }
    }
    let sci = format!("{:.*e}", digits - 1, value);
    match sci.split_once('e') {
        Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
        None => sci,
    }
}

/// The most digits a number in a message is written with as it is: an `f64` written by Rust's shortest
/// round-trip formatting has at most 17 significant digits, so with a few zeros before them (0.000012...)
/// no ordinary value needs more; a longer run is the zeros of a very large or very small value (`{}` of
/// 1e300 writes 301 digits, of 1.5e-30 32).
pub const MESSAGE_NUMBER_DIGITS: usize = 24;

/// `message` with every number written with more than [`MESSAGE_NUMBER_DIGITS`] digits shortened to
/// [`echo_number`]'s form ("got 1e300", not 301 digits); other text, and numbers inside words (a hash),
/// unchanged. The messages of a design's problems and every error the command line prints go through it.
pub fn shorten_long_numbers(message: &str) -> std::borrow::Cow<'_, str> {
    let b = message.as_bytes();
    let word = |i: usize| {
        b.get(i)
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_')
    };
    let mut out = String::new();
    let mut copied = 0;
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit() && (i == 0 || !word(i - 1));
        if !starts {
            i += 1;
            continue;
        }
        let mut j = i;
        let mut digits = 0;
        while j < b.len()
            && (b[j].is_ascii_digit()
                || (b[j] == b'.' && b.get(j + 1).is_some_and(u8::is_ascii_digit)))
        {
            digits += usize::from(b[j].is_ascii_digit());
            j += 1;
        }
        if digits > MESSAGE_NUMBER_DIGITS && !word(j) {
            if let Ok(v) = message[i..j].parse::<f64>() {
                out.push_str(&message[copied..i]);
                out.push_str(&echo_number(v));
                copied = j;
            }
        }
        i = j;
    }
    if copied == 0 {
        return std::borrow::Cow::Borrowed(message);
    }
    out.push_str(&message[copied..]);
    std::borrow::Cow::Owned(out)
}

/// An SI value formatted with its SI unit, for messages and the resolved design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Si(pub f64, pub Dimension);

impl fmt::Display for Si {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", echo_number(self.0), self.1.si_unit())
    }
}
