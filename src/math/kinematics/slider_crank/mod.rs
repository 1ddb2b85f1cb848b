//! The hip cam's vector loop: a slider crank whose slider position r2 is set by the cam groove.
//!
//! Points (ground frame, origin at the cam centre O): the roller centre A slides on a straight guide of
//! direction theta2, u = (cos theta2, sin theta2), offset by the signed distance e (`guide_offset_m`) along
//! the guide normal n = (-sin theta2, cos theta2), so A = r2 u + e n (e = 0: the guide passes through O);
//! the hip pivot H = r1 e^{i theta1}; the coupler AB (length r3, direction theta3) joins the roller to the
//! pin B of the crank HB (length r4, direction theta4, fixed to the leg). The loop
//!
//! ```text
//!     r2 e^{i theta2} + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1} = 0
//! ```
//!
//! is solved two ways. *Synthesis* (designing the cam): theta4(t) is the prescribed hip angle, the unknowns
//! are r2 and theta3; closed form with two branches (`Branch`), analytic derivatives up to third order, and
//! Newton as in the design study (brief section 3). *Forward* (a given cam, e.g. with a changed link,
//! brief section 6): r2 is known, the unknowns are theta3 and theta4; closed form (circle-circle, two
//! branches `CrankBranch`) and Newton.
//!
//! The code follows the loop's computations: `closed_form` (synthesis in closed form, its derivatives
//! and the loop jets), `synthesis` (Newton synthesis of one pose and of a cycle), `cycle` (the cycle
//! engine `SynthesisCycle`) and `forward` (a given cam: closed form, Newton and a cycle). This file has
//! the branches, the link data and the loop's geometry.

mod closed_form;
mod cycle;
mod forward;
mod inertia;
mod synthesis;
#[cfg(test)]
mod test_support;
pub use closed_form::{compose_jet, BranchPose, Jet, LoopJet};
pub use cycle::{CycleSample, SynthesisCycle};
pub use forward::{ForwardGuess, ForwardPose, ForwardSolution};
pub use inertia::LinkBars;
pub use synthesis::{LoopSolution, SynthesisGuess, STUDY_FIRST_GUESS};
mod linkage;
pub use linkage::{Branch, CrankBranch, LoopPose, SliderCrank};
