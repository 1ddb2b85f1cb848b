//! The walking dynamics' engine: a body walking with its prescribed gait, and the figures and joint
//! moments that follow from it (brief section 7; equations in `docs/dynamics.md`). It knows nothing of
//! design files: `stages::walk` builds a design's walking model and walks it.
//!
//! Every joint follows its Fourier series, the torso is held upright, and the body is free only to
//! translate: the hip's x and y, driven by the ground forces at points along each sole. From the run
//! come the ground forces, contact timing, step and stride, slip and penetration, the centre of mass path,
//! joint moments and powers (Newton-Euler), the balance torque and the study's power ratio.
//!
//! Layers: `settings` (every parameter and its default) -> `body` (Hanavan table, scaled) -> `motion`
//! (prescribed limb kinematics; `current_pgo`: the current PGO's four-bar drive fitted to series) ->
//! `contact` (normal and friction laws) -> `model` (equations of motion) -> `integrate` (semi-implicit
//! fixed step; Radau reference) -> `inverse` (joint moments, balance torque, energy) -> `figures` ->
//! `run` (a model walked and measured: `walk`, `Simulation`, `NotWalking`). `error`: why a model cannot
//! be built. Nothing here prints; a walk's JSON, CSV, text and charts are `render::text::walk` and
//! `render::charts::walk`.

pub mod body;
pub mod contact;
pub mod current_pgo;
mod error;
pub mod figures;
pub mod integrate;
pub mod inverse;
pub mod model;
pub mod motion;
mod run;
pub mod settings;

pub use error::DynamicsError;
pub use run::{
    walk, walk_with_friction_runs, FrictionRun, NotWalking, Outcome, Simulation, StudyWindow,
};

#[cfg(test)]
mod tests;
