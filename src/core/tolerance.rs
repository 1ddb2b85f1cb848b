//! Named numerical tolerances, in one place.
//!
//! Every tolerance used by the library lives here, with its unit and why it has the value it has.
//! Length tolerances are absolute in metres: the mechanisms gaitcam designs are 10 mm to 500 mm in size,
//! so 1e-12 m is about 1e-10 of the smallest link, far below manufacturing precision (1e-5 m) and far above
//! f64 round-off at that size (about 1e-16 m).

/// Newton iteration on the vector loop stops when both residual components are below this, in metres.
/// The study stopped at 1e-6 in (2.5e-8 m); gaitcam iterates much further, to near round-off.
pub const LOOP_RESIDUAL_M: f64 = 1e-12;

/// Newton iteration cap for one loop solve (warm-started solves need 2 to 4).
pub const LOOP_MAX_ITERATIONS: u32 = 50;

/// Two angles are the same when they differ by less than this, in radians.
pub const ANGLE_RAD: f64 = 1e-12;

/// A result that should lie on a given assembly branch may be this far (in metres) from the closed-form
/// solution of that branch before it is called off-branch.
pub const BRANCH_MATCH_M: f64 = 1e-9;

/// Relative tolerance for comparing floating-point results of two independent computations of the same
/// quantity (fits, conservation checks).
pub const RELATIVE: f64 = 1e-9;

/// The minimax linear program is solved to this absolute gap, in the data's units (degrees for gait data).
pub const MINIMAX_GAP: f64 = 1e-9;

/// A harmonic amplitude below this (data units) counts as zero in automatic harmonic selection.
pub const NEGLIGIBLE_AMPLITUDE: f64 = 1e-14;

/// Solving x(u) = x on one cubic Bezier segment stops when the bracket on the curve parameter u (unitless,
/// in [0, 1]) is narrower than this, or the x residual (stride fraction) is below it. 1e-14 is a few ulps
/// of u near 1, so the evaluated y is exact to round-off.
pub const BEZIER_PARAMETER: f64 = 1e-14;

/// Iteration cap for the safeguarded Newton solve of x(u) = x on a Bezier segment. Bisection alone halves
/// the bracket each step and reaches `BEZIER_PARAMETER` in 47 steps, so 100 is never hit in practice.
pub const BEZIER_MAX_ITERATIONS: u32 = 100;

/// A worm set's centre distance must equal half the sum of the pitch diameters within this, in metres
/// (0.1 mm: catalog dimensions are given to 0.001 in = 0.025 mm, with room for rounding).
pub const WORM_CENTER_DISTANCE_M: f64 = 1e-4;

/// Two lengths are the same when they differ by less than this, in metres (used for the Grashof
/// equality s + l = p + q of a change-point linkage, and for zero distances between pivots).
/// Same scale argument as `LOOP_RESIDUAL_M`.
pub const LENGTH_M: f64 = 1e-12;

/// A 2x2 Newton Jacobian J counts as singular when |det J| <= this * ||J||_F^2 / 2.
/// The ratio |det J| / (||J||_F^2 / 2) = 2 s1 s2 / (s1^2 + s2^2) lies in [0, 1] (s1, s2 the singular values)
/// and is about 2 / cond(J), so this stops Newton once cond(J) exceeds about 2e12, where a step would lose
/// all but about 4 of f64's 16 digits.
pub const JACOBIAN_SINGULAR_RELATIVE: f64 = 1e-12;

/// A phase shift is a whole number of samples when it is within this many samples of one.
pub const SAMPLE_FRACTION: f64 = 1e-9;

/// Two cam profiles are the same part when their radii differ by less than this, in metres (1 um, a tenth
/// of a good CNC machine's tolerance).
pub const PROFILE_MATCH_M: f64 = 1e-6;

/// Strength checks: a coupler whose |sin(theta3 - theta4)| is below this is at a toggle (coupler and crank
/// collinear), where the coupler force for a finite hip moment is unbounded. 1e-9 corresponds to a
/// transmission angle within 6e-8 deg of 0 or 180 deg; a synthesis that respects the transmission-angle
/// limits (40 to 140 deg) never comes near it.
pub const TOGGLE_SIN: f64 = 1e-9;

/// Strength checks: a pressure angle whose cosine is below this is a follower jammed normal to its guide
/// (|alpha| within 6e-8 deg of 90 deg), where the cam's normal force is unbounded.
pub const JAM_COS: f64 = 1e-9;

/// Two stride fractions are the same when they differ by less than this (used to recognise a repeated
/// end sample t = 1 of a cycle that also has t = 0). Stride fractions are given to far fewer digits.
pub const STRIDE_FRACTION: f64 = 1e-9;

/// A design's roller is the catalog entry of the same diameter when the diameters differ by less than this,
/// in metres (0.1 mm: catalog diameters are given to 0.01 mm or 0.001 in = 0.025 mm).
pub const CATALOG_DIAMETER_M: f64 = 1e-4;

/// Bisection on a crank angle (foot-release crank-slider: the angle at a given retraction) stops when the
/// bracket is narrower than this, in radians. Same value as `ANGLE_RAD`; at a 20 mm crank it is 2e-14 m.
pub const CRANK_ANGLE_RAD: f64 = 1e-12;

/// Bisection on a length (the foot-release crank radius that gives the stroke) stops when the bracket is
/// narrower than this, in metres. Same scale argument as `LOOP_RESIDUAL_M`.
pub const BISECTION_LENGTH_M: f64 = 1e-12;

/// The most steps of a bisection. A bracket [0, b] narrows to a relative width of 4 epsilon in 51
/// halvings, whatever b; the bound only ends a loop that a non-finite bracket would keep going.
pub const BISECTION_MAX_STEPS: usize = 200;

/// Imported cam samples lie on a uniform grid of cam angles when each is within this of its grid point, in
/// radians (study of a given cam). 1e-6 rad is 5.7e-5 deg, below any angle a cam table is written to; the
/// sample is then taken at its grid point, which moves r2 by |dr2/dphi| * 1e-6 rad, about 0.05 um for
/// the reference cam: far below machining precision (10 um).
pub const CAM_ANGLE_GRID_RAD: f64 = 1e-6;

/// The optimizer's KKT stationarity tolerance, in objective units per (normalised) variable unit.
pub const KKT_STATIONARITY: f64 = 1e-7;

/// The optimizer's feasibility tolerance, in (normalised) constraint units.
pub const KKT_FEASIBILITY: f64 = 1e-9;

/// Relative finite-difference step for optimizer gradients (about the cube root of f64 epsilon, the
/// best step for central differences).
pub const FD_STEP_RELATIVE: f64 = 6e-6;

/// A variable within this of its bound counts as on it (normalised units).
pub const BOUND_ACTIVE: f64 = 1e-10;

/// A step (normalised units, infinity norm) below this is no step.
pub const STEP_NEGLIGIBLE: f64 = 1e-12;

/// The SQP method stops when the predicted decrease of its merit function is below this, relative to the
/// merit function's size (round-off level).
pub const PREDICTED_DECREASE_NEGLIGIBLE: f64 = 1e-14;

/// Clarabel's gap and feasibility tolerances for the SQP subproblems (its defaults, 1e-8, limit the
/// accuracy of the step and multipliers; these QPs are small and well scaled).
pub const QP_TOLERANCE: f64 = 1e-11;

/// The SQP subproblem's dual active-set solve gives a variable the problem is linear in (a zero row of
/// the Hessian model) the curvature |grad_j| / (this * box width_j): strictly convex, with the
/// unconstrained step at most this many box widths (solve::sqp::subproblem).
pub const QP_LINEAR_REACH: f64 = 1e3;

/// The SQP subproblem starts its working set with the rows within this of their limit (g_i >= -this,
/// scaled constraint units); rows the step violates join it (solve::sqp::subproblem).
pub const QP_WORKING_SET_MARGIN: f64 = 0.005;

/// The optimizer keeps |c| / r3 below 1 - this: a linkage closer to the assembly limit has a near-infinite
/// pressure angle and is useless anyway.
pub const ASSEMBLY_MARGIN: f64 = 1e-3;

/// Phase one of the optimizer (solve::phase_one) moves a start that does not assemble until every
/// sample has (c / r3)^2 at most (1 - ASSEMBLY_MARGIN)^2 - this: inside the region where the cam problem
/// is defined, with room for the main problem's first steps.
pub const PHASE_ONE_DEPTH: f64 = 0.05;

/// Upper bound of the optimizer's epigraph variables (objective terms scaled by their starting value).
pub const EPIGRAPH_MAX: f64 = 1e3;

/// A scaled optimizer constraint counts as satisfied up to this (1e-7 of its limit).
pub const CONSTRAINT_SATISFIED: f64 = 1e-7;

/// A scaled optimizer constraint within this of zero is active (on its limit).
pub const CONSTRAINT_ACTIVE: f64 = 1e-5;

/// The local phase solves g + this <= 0: an active constraint ends 1e-6 of its limit inside it, well
/// above the solver's feasibility tolerance and the rounding of the written design file, so that the
/// full checks of the optimized design (strict inequalities) pass.
pub const CONSTRAINT_BACKOFF: f64 = 1e-6;

/// Export: a biarc piece whose tangent turns by less than this, in radians, is written as a straight line.
/// Its sagitta is then below 1e-9 / 8 of its length, and the tangent jump it leaves at its ends is below
/// 1e-9 rad, far inside the 1e-6 rad tangent continuity the drawings promise.
pub const ARC_DEGENERATE_RAD: f64 = 1e-9;

/// Export: a cam curve closes when its end (t = 1) is within this of its start (t = 0), in metres (1 nm:
/// a periodic series closes to round-off, about 1e-16 m; anything larger is a real gap).
pub const CURVE_CLOSURE_M: f64 = 1e-9;

/// The optimizer's Hessian is made positive definite by raising its eigenvalues to at least this
/// fraction of the largest one.
pub const HESSIAN_EIGEN_MIN: f64 = 1e-8;

/// Positions of the foot-release crank-slider at which the self-locked wheel torque is evaluated
/// (every 1 degree of a 120 degree sweep).
pub const FOOT_RELEASE_POSITIONS: usize = 121;

/// Relative step of the optimizer's finite-difference Hessian (differences of finite-difference
/// gradients: about the fourth root of f64 epsilon).
pub const HESSIAN_STEP_RELATIVE: f64 = 1e-4;

/// Largest penalty weight the SQP method's merit function may reach.
pub const PENALTY_MAX: f64 = 1e8;

/// When the SQP method's predicted decrease reaches round-off, it reports convergence only if the
/// stationarity residual is below this (the finite-difference gradients' own accuracy, about h^2 f''').
pub const KKT_STATIONARITY_ROUNDOFF: f64 = 1e-5;

/// A check of the optimized design whose value equals the starting design's to this relative tolerance is
/// "unchanged by the optimizer" (it does not depend on the optimizer's variables).
pub const UNCHANGED_RELATIVE: f64 = 1e-9;

/// The optimum counts as no worse than the starting design when its scaled objective (1 = the start)
/// exceeds the start's by at most this.
pub const OBJECTIVE_NO_WORSE: f64 = 1e-12;

/// Central-difference step of the tolerance study's sensitivity check, in metres (1 um): a tenth of
/// the tightest usual tolerance, so the difference stays first order (the truncation error, about
/// h^2 / 6 of the third derivative, is 1e-12 of the slope for links of 50 mm), and far above round-off
/// (1e-16 rad over 2e-6 m is 5e-11 rad/m against slopes of about 10 rad/m).
pub const TOLERANCE_STUDY_FD_STEP_M: f64 = 1e-6;
