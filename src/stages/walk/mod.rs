//! A design walked: the stage above the design that builds the walking model of a checked `Design` and
//! runs it on the engine (`math::dynamics`), the loads the walk puts on the drive, and the study of the
//! PGO variants.
//!
//! - `model`: the walking model of a design (`walking_model`): body, both legs' gait series, sole,
//!   friction, the current PGO's four-bar drive;
//! - `simulate`: the design walked (`simulate`), with the other friction law for comparison and the notes
//!   on its inputs;
//! - `loads`: one `LoadHistory` per leg from the walk's last stride, for the strength checks and the
//!   optimizer (docs/dynamics.md, "Loads on the drive");
//! - `variants`: the study's PGO variants walked side by side, and the release-timing sweep; their text
//!   (`render::text::variants`) and chart (`render::charts::variants`).
//!
//! `walk` imports `core`, `io`, `math`, `design` and `stages::trajectory`; the loads are computed once,
//! upstream of the mechanism, and read by `stages::analysis`.

pub mod loads;
mod model;
mod simulate;
pub mod variants;

pub use model::walking_model;
pub use simulate::simulate;
