//! The design file: parse (TOML), validate (every problem at once, by field path), resolve (SI units).
//!
//! A design file describes one PGO drive: where its gait data come from and how they are fitted, the hip
//! cam's linkage, the limits its checks apply, the body it fits, the load case and the foot-release drive.
//! [`load_design`] turns the text into a checked [`Design`] in SI units or a [`DesignError`] listing every
//! problem with its field path and offending value. Later stages accept only the checked type.
//!
//! The field reference is `docs/design-file.md`.

mod builtin;
mod cam_fields;
mod catalog_fields;
mod defaults;
mod drive_fields;
mod dynamics_fields;
mod inputs;
mod key_points;
mod load;
mod overrides;
mod problems;
mod ranges;
mod reader;
mod strength_fields;
mod text;
mod tolerances;
mod types;
mod validate;

pub use builtin::{builtin_design_text, BUILTIN_NAME};
pub use catalog_fields::{BUILTIN_CATALOG, BUILTIN_MOTORS, BUILTIN_WORM_SETS};
pub use key_points::read_key_points;
pub use load::{load_design, DesignSource};
pub use overrides::{apply_overrides, Override, OverrideError};
pub use problems::{DesignError, Problem};
pub use text::design_text;
pub use tolerances::{ManufacturingTolerances, MAX_TOLERANCE_M, TOLERANCE_KEYS};
pub use types::*;

/// The schema version this gaitcam reads.
pub const SCHEMA_VERSION: i64 = 1;
