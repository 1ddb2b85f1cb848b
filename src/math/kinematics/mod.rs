//! Position kinematics of gaitcam's planar linkages: vector loops, their closed forms and Newton solutions.
//!
//! - `slider_crank`: the hip cam's loop (roller follower A on a straight guide, coupler AB, crank HB fixed
//!   to the leg), solved for the cam (theta4 given: r2, theta3 and their derivatives) and the other way for
//!   a given cam (r2 given: theta3, theta4), with explicit assembly branches.
//! - `cam_profile`: a cam as a periodic function r2(psi) of the cam-frame angle (Fourier interpolation of
//!   its samples, or of a CSV table); `cam_forward`: the slider crank driven by a given cam through a
//!   possibly changed linkage, the hip curve theta4(t) it produces (brief section 6).
//! - `four_bar`: the older prototype's four-bar hip drive (Freudenstein's equation, Grashof class).
//! - `newton`: the 2x2 Newton driver both use; `on_branch`: Newton on a loop, then the branch check
//!   (every loop solved from a guess); `error`: the outcomes that are not a pose.
//! - `angles` (wrapping, transmission angle), `dyad` (two links closed between two points),
//!   `golden_section` (a 1-D minimum): the pieces both use.
//!
//! All quantities are SI (metres, radians); angles are measured counter-clockwise from the x axis of the
//! ground frame. This module depends only on `crate::core` (tolerances, units, scalars).

mod angles;
pub mod cam_forward;
pub mod cam_profile;
mod dyad;
pub mod error;
pub mod four_bar;
mod golden_section;
pub mod newton;
pub mod on_branch;
pub mod slider_crank;

pub(crate) use angles::chord_m;
pub use angles::{transmission_angle_rad, wrap_angle_rad};
pub use cam_forward::{
    design_crank_branch, CamGuide, ForwardCurve, ForwardProblem, ForwardSample, ForwardStop,
};
pub use cam_profile::{CamProfile, ProfileError};
pub(crate) use dyad::{check_dyad, close_dyad, cross};
pub use golden_section::golden_section_min;

pub use error::{AssemblyFailure, ForwardFailure, GeometryError, LoopFailure, SynthesisFailure};
pub use four_bar::{
    FourBar, FourBarBranch, FourBarGuess, FourBarPose, FourBarSolution, GrashofClass,
    RockerErrorStats, TargetComparisonFailure,
};
pub use newton::{
    solve_2x2, NewtonFailure, NewtonFailureReason, NewtonSettings, NewtonSettingsError,
    NewtonSolution,
};
pub use slider_crank::{
    compose_jet, Branch, CrankBranch, ForwardGuess, ForwardPose, ForwardSolution, Jet, LinkBars,
    LoopJet, LoopPose, LoopSolution, SliderCrank, SynthesisGuess, STUDY_FIRST_GUESS,
};
