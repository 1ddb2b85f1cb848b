//! `gaitcam study ...`: what a design does when something changes, one job per kind: `step_length`
//! (links changed, cams kept), `forward` (an imported cam forward-solved), `four_bar` (a four-bar hip
//! drive), `variants` (the PGO variants walked, and the release timing swept) and `tolerance` (the
//! as-built machine). Their errors and the "no cams" outcome are in `failure`.

pub mod failure;
pub mod forward;
pub mod four_bar;
pub mod step_length;
pub mod tolerance;
pub mod variants;
