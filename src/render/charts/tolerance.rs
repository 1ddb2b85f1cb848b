//! SVG plots of the tolerance study (`crate::io::plot`): the histogram of the peak hip error, and the
//! hip-curve band over the stride against the nominal.

use crate::io::plot::{render_svg, render_svg_stack, Chart, PlotError, Series};
use crate::study::tolerance::study::ToleranceStudy;

/// The histogram of the peak |hip error| per sample, drawn as its outline (a step line), with the
/// 95 % quantile and the worst case marked.
pub fn tolerance_histogram_svg(s: &ToleranceStudy) -> Result<String, PlotError> {
    let h = &s.hip_error_peak_histogram_deg;
    let mut outline = vec![(0.0, 0.0)];
    for (k, &c) in h.counts.iter().enumerate() {
        let (x0, x1) = (k as f64 * h.bin_width, (k + 1) as f64 * h.bin_width);
        outline.push((x0, c as f64));
        outline.push((x1, c as f64));
    }
    outline.push((h.counts.len() as f64 * h.bin_width, 0.0));
    let top = h.counts.iter().copied().max().unwrap_or(0) as f64;
    let marker = |x: f64| vec![(x, 0.0), (x, top)];
    let chart = Chart {
        title: format!(
            "{}: peak |hip error| of {} samples ({} leg, seed {})",
            s.design, s.solved_samples, s.leg, s.seed
        ),
        x_label: "peak |hip error| over the stride (deg)".into(),
        y_label: "samples".into(),
        series: vec![
            Series::line("samples per bin", outline),
            Series::dashed(
                format!("95 % quantile {:.4} deg", s.hip_error_peak_deg.p95),
                marker(s.hip_error_peak_deg.p95),
            ),
            Series::dashed(
                format!("worst case {:.4} deg", s.worst_case.hip_error_peak_deg),
                marker(s.worst_case.hip_error_peak_deg),
            )
            .warning(),
        ],
        equal_aspect: false,
    };
    render_svg(&chart)
}

/// The hip-curve band: nominal, 5-95 % and min-max of the samples, the corners' envelope; above it the
/// same band as error from the nominal.
pub fn tolerance_band_svg(s: &ToleranceStudy) -> Result<String, PlotError> {
    let pts = |f: fn(&crate::study::tolerance::BandPoint) -> f64| -> Vec<(f64, f64)> {
        s.band
            .iter()
            .map(|b| (100.0 * b.stride_fraction, f(b)))
            .collect()
    };
    let err = |f: fn(&crate::study::tolerance::BandPoint) -> f64| -> Vec<(f64, f64)> {
        s.band
            .iter()
            .map(|b| (100.0 * b.stride_fraction, f(b) - b.hip_nominal_deg))
            .collect()
    };
    let hip = Chart {
        title: format!(
            "{}: {} leg hip angle, as built ({} samples)",
            s.design, s.leg, s.solved_samples
        ),
        x_label: "stride (%)".into(),
        y_label: "hip angle (deg)".into(),
        series: vec![
            Series::line("nominal", pts(|b| b.hip_nominal_deg)),
            Series::dashed("samples max", pts(|b| b.hip_max_deg)),
            Series::dashed("samples min", pts(|b| b.hip_min_deg)),
        ],
        equal_aspect: false,
    };
    let band = Chart {
        title: format!(
            "hip error from the nominal (worst case {:.4} deg)",
            s.worst_case.hip_error_peak_deg
        ),
        x_label: "stride (%)".into(),
        y_label: "as built - nominal (deg)".into(),
        series: vec![
            Series::line("95 %", err(|b| b.hip_p95_deg)),
            Series::line("5 %", err(|b| b.hip_p5_deg)),
            Series::dashed("max", err(|b| b.hip_max_deg)),
            Series::dashed("min", err(|b| b.hip_min_deg)),
            Series::dashed("corners max", err(|b| b.hip_corner_max_deg)).warning(),
            Series::dashed("corners min", err(|b| b.hip_corner_min_deg)).warning(),
        ],
        equal_aspect: false,
    };
    render_svg_stack(&[hip, band])
}
