//! Physical quantities with explicit units, as written in design files and on the command line.
//!
//! A design file states every dimensional value as text with its unit ("5 in", "127 mm", "-90 deg",
//! "7245 N", "77.5 N*m", "1.1 s"). This module parses such text into SI values of a known
//! [`Dimension`] and formats SI values back. Inside gaitcam everything is SI: metres, radians,
//! newtons, newton-metres, seconds, watts, kilograms, pascals, radians per second.
//!
//! Conversion factors are exact by definition (1 in = 0.0254 m, 1 lbf = 4.4482216152605 N,
//! 1 oz = lbf / 16), see `docs/design-file.md`.

pub mod decimal;
mod display;
mod table;
pub use display::{display, DisplayUnit};
pub use table::{unit_names, Dimension, INCH_M, LBF_N, M_S_PER_FT_MIN, N_M_PER_LBF_IN, PA_PER_PSI};
mod quantity;
#[cfg(test)]
mod tests;
pub use quantity::{
    display_si, echo_number, excerpt, from_si, parse_si, shorten_long_numbers, to_si, Si,
    UnitError, ECHO_SIGNIFICANT_DIGITS, EXCERPT_CHARS, MESSAGE_NUMBER_DIGITS,
    STANDARD_GRAVITY_M_PER_S2,
};
