//! Engineering mathematics that knows nothing of design files: Fourier fits of gait data, the linkages'
//! vector loops, the strength formulas of each part, the walking dynamics' engine, and force-plate
//! recordings.
//!
//! `math` imports `core` and `io`; never `design` or anything above it.

pub mod dynamics;
pub mod forceplate;
pub mod gait;
pub mod kinematics;
pub mod strength;
