//! A fit summary for people.

use crate::math::gait::FitMethod;
use crate::stages::trajectory::FitSummary;

/// A fit for people: the series' form, the mean and each harmonic term, and the fit's errors.
pub fn fit_text(s: &FitSummary) -> String {
    let mut out = format!(
        "{} ({}), {} convention, {} fit, N = {} samples\ntheta(t) = mean + sum( a_k cos(2 pi k t) + b_k sin(2 pi k t) ), t = stride fraction\n\n  mean = {:>10.5} deg\n",
        s.joint,
        s.provenance,
        s.period,
        match s.method {
            FitMethod::LeastSquares => "least-squares",
            FitMethod::Minimax => "minimax",
        },
        s.samples,
        s.mean_deg
    );
    out.push_str("     k      a_k (deg)      b_k (deg)  amplitude (deg)\n");
    for t in &s.terms {
        out.push_str(&format!(
            "  {:>4}  {:>13.5}  {:>13.5}  {:>15.5}\n",
            t.harmonic, t.cos_deg, t.sin_deg, t.amplitude_deg
        ));
    }
    out.push_str(&format!(
        "\n  RMS error {:.4} deg, max error {:.4} deg at {:.1} % of the stride",
        s.rms_error_deg,
        s.max_error_deg,
        100.0 * s.max_error_at_fraction
    ));
    out
}
