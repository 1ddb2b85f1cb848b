//! The opposite leg: the same trajectory half a stride later.
//!
//! The study circularly shifted the 51 Winter samples by 25 before fitting,
//! x'_n = x_{(n + 25) mod 51}, which is a phase shift of 25/51 = 0.490 stride, not exactly half. The exact
//! alternative is [`opposite_leg`], the fitted series shifted by half a stride,
//! [`FourierSeries::phase_shifted`]`(0.5)`. On the samples the two agree in this sense: a circular shift
//! by s samples multiplies c_k by e^{2 pi i k s / N}, so fitting shifted samples gives the fitted series
//! phase-shifted by s/N, for any harmonic set.

use super::series::FourierSeries;

/// x'_n = x_{(n + shift) mod N}; a negative `shift` moves the other way.
pub fn circular_shift(samples: &[f64], shift: isize) -> Vec<f64> {
    let n = samples.len();
    if n == 0 {
        return Vec::new();
    }
    let s = shift.rem_euclid(n as isize) as usize;
    samples[s..].iter().chain(&samples[..s]).copied().collect()
}

/// The study's opposite-leg shift in samples for a table of N samples: floor(N/2), which is 25 for Winter's
/// 51.
pub fn study_shift_samples(samples: usize) -> isize {
    (samples / 2) as isize
}

/// The opposite leg's trajectory, exactly half a stride later: s(t + 1/2).
pub fn opposite_leg(series: &FourierSeries) -> FourierSeries {
    series.phase_shifted(0.5)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::gait::fit::tests::{direct_dft, winter_hip, HIP_HARMONICS};
    use crate::math::gait::fit::{fit_least_squares, HarmonicSelection, PeriodConvention};

    #[test]
    fn circular_shift_moves_samples_forward() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        assert_eq!(circular_shift(&x, 2), [2.0, 3.0, 4.0, 0.0, 1.0]);
        assert_eq!(circular_shift(&x, -1), [4.0, 0.0, 1.0, 2.0, 3.0]);
        assert_eq!(circular_shift(&x, 7), circular_shift(&x, 2));
        assert!(circular_shift(&[], 3).is_empty());
        assert_eq!(study_shift_samples(51), 25);
    }

    /// Fit of the shifted samples = fit of the samples, phase-shifted by s/N (all harmonics and the hip
    /// set, thesis convention, N = 51).
    #[test]
    fn shift_then_fit_equals_fit_then_phase_shift() {
        let hip = winter_hip();
        for selection in [
            HarmonicSelection::up_to(25),
            HarmonicSelection::Explicit(HIP_HARMONICS.to_vec()),
        ] {
            for s in [1, 25, -7] {
                let conv = PeriodConvention::Thesis;
                let shifted =
                    fit_least_squares(&circular_shift(&hip, s), conv, &selection).unwrap();
                let expected = fit_least_squares(&hip, conv, &selection)
                    .unwrap()
                    .series
                    .phase_shifted(s as f64 / 51.0);
                assert!((shifted.series.mean - expected.mean).abs() < 1e-12);
                for (p, q) in shifted.series.terms.iter().zip(&expected.terms) {
                    assert_eq!(p.k, q.k);
                    assert!((p.cos - q.cos).abs() < 1e-12, "s = {s}: {p:?} vs {q:?}");
                    assert!((p.sin - q.sin).abs() < 1e-12, "s = {s}: {p:?} vs {q:?}");
                }
            }
        }
    }

    /// The study's opposite-leg hip cam series: negated hip, shifted by 25, thesis convention; checked
    /// against the direct DFT and against values from an independent plain-Python direct-sum DFT.
    #[test]
    fn winter_negated_shifted_hip_thesis_reference_values() {
        let neg: Vec<f64> = winter_hip().iter().map(|v| -v).collect();
        let shifted = circular_shift(&neg, study_shift_samples(neg.len()));
        let fit = fit_least_squares(
            &shifted,
            PeriodConvention::Thesis,
            &HarmonicSelection::Explicit(HIP_HARMONICS.to_vec()),
        )
        .unwrap();
        for h in &fit.series.terms {
            let (a, b) = direct_dft(&shifted, h.k);
            assert!(
                (h.cos - a).abs() < 1e-12 && (h.sin - b).abs() < 1e-12,
                "{h:?}"
            );
        }
        let s = &fit.series;
        let pinned = [
            (s.mean, -7.228823529411766),
            (s.terms[0].cos, 15.346034021207998),
            (s.terms[0].sin, -4.360037136535602),
            (s.terms[1].cos, 3.08942797454154),
            (s.terms[1].sin, 1.0698038118577484),
        ];
        for (got, want) in pinned {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        // The exact half-stride shift differs from the 25-sample one by 1/102 stride.
        let exact = opposite_leg(
            &fit_least_squares(
                &neg,
                PeriodConvention::Thesis,
                &HarmonicSelection::Explicit(HIP_HARMONICS.to_vec()),
            )
            .unwrap()
            .series,
        );
        // For harmonic 1 the coefficient vectors are the same length A, 2 pi / 102 apart.
        let gap = (exact.terms[0].cos - s.terms[0].cos).hypot(exact.terms[0].sin - s.terms[0].sin);
        let chord = 2.0 * s.amplitude(1) * (std::f64::consts::PI / 102.0).sin();
        assert!((gap - chord).abs() < 1e-12, "{gap} vs {chord}");
    }
}
