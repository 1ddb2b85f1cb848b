//! Gait trajectories: joint angles over one stride, read from tables and fitted with truncated Fourier
//! series in the stride fraction t (period 1), the study's way (brief section 2) and the exact way.
//!
//! Layers, each using only those before it:
//! `error` -> `data` (CSV gait tables, Winter's embedded), `storage` (OpenSim `.mot`/`.sto`), `sampling` (closed or open, from
//! `cycle_percent`) -> `series` (the Fourier series, analytic
//! derivatives, phase shift) -> `fit` (least squares by FFT, period conventions, automatic harmonic
//! selection) -> `minimax` (Chebyshev fit by linear program), `shift` (opposite leg), `bezier` (key-point
//! curves for the arms). Angles stay in the data's units (degrees for the tables); nothing here prints.

pub mod bezier;
pub mod data;
pub mod error;
pub mod fit;
pub mod minimax;
pub mod sampling;
pub mod series;
pub mod shift;
pub mod storage;

pub use bezier::{fit_bezier, BezierCurve, BEZIER_RESAMPLE_POINTS};
pub use data::{joint_column, GaitTable};
pub use error::GaitError;
pub use fit::{
    fit_least_squares, Fit, FitMethod, FitReport, HarmonicSelection, PeriodConvention,
    MIN_PERIOD_SAMPLES,
};
pub use minimax::fit_minimax;
pub use sampling::{StrideSampling, CYCLE_COLUMN};
pub use series::{FourierSeries, Harmonic};
pub use shift::{circular_shift, opposite_leg, study_shift_samples};
pub use storage::Storage;
