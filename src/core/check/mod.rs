//! The record every check in gaitcam reports (kinematic, strength, drive), and the helpers that build it.
//!
//! Every check compares one `value` with one `limit` in one `unit` (SI), in one direction (`Sense`):
//!
//! - `AtMost` (a load against a capacity): pass when value <= limit; safety factor = limit / value;
//!   margin = (limit - value) / limit = 1 - 1 / safety factor.
//! - `AtLeast` (a size against a least size): pass when value >= limit; safety factor = value / limit;
//!   margin = (value - limit) / limit = safety factor - 1.
//!
//! A margin of -0.12 is "fails by 12 %". The safety factor is `None` where it is undefined (a zero load).
//! A check that a method cannot evaluate (outside its validity range, data missing) is not a `Check` but a
//! [`NotEvaluated`] with the reason, so that "not checked" never reads as "passed".

mod row;
mod text;
pub use row::{CheckKey, CheckKind, CheckOwner, CheckRow};
pub use text::{check_table_text, location_text};
mod record;
pub use record::{Check, CheckList, Location, NotEvaluated, Sense};
