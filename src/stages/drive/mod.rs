//! The strength and drive checks of a design: its synthesized cams turned into the strength module's
//! mechanism states, its design file into the strength module's inputs, and the checks run for each leg.
//!
//! Data flow: `Design` + `cam::CamStage` -> [`drive_states`] + [`strength_input`] ->
//! `strength::check_strength` -> [`DriveStage`] (one `StrengthReport` per leg).

#[cfg(test)]
mod knee_tests;
pub mod parts;
mod stage;
pub use stage::{
    bore_diameter_m, drive_states, foot_release_input, run_drive_checks, strength_input,
    DriveStage, KneeDrive, LoadReport,
};
