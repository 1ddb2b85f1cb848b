//! The vocabulary every layer shares, and nothing else: quantities with units and the unit constants, the
//! named tolerances, the scalar types (f64 and the dual numbers the optimizer differentiates with), the
//! check record, and the load history every check and constraint reads.
//!
//! `core` imports nothing of gaitcam's; every other layer may import it.

pub mod check;
pub mod legs;
pub mod loads;
pub mod sampling;
pub mod scalar;
pub mod tolerance;
pub mod units;
