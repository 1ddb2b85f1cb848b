//! Files in and out: bounded reads of regular input files, atomic writes and run folders swapped in whole,
//! the drive-part catalogs (serde, units through `core::units`), and the SVG charts (plotters) the stages
//! draw.
//!
//! `io` imports only `core`.

pub mod catalog;
pub mod input;
pub mod output;
pub mod plot;
