//! SVG plots of the studies (`crate::io::plot`): the step-length study's hip (and knee) curves, raw and
//! aligned, one series per offset; a four-bar drive against its target.

use crate::core::legs::Leg;
use crate::io::plot::{render_svg_stack, Chart, PlotError, Series};
use crate::study::four_bar_drive::DriveComparison;
use crate::study::step_length::{LegResult, StepLengthStudy, StepLengthVariant};

/// The step-length study's curves: for each leg, the raw and the aligned hip angle over the stride, one
/// series per solved offset and the design's curve dashed; four charts stacked in one SVG. A zero
/// offset is the design itself: it is the dashed curve, not drawn a second time. A design with a knee
/// cam has four more charts, the knee's, drawn the same way.
pub fn step_length_svg(study: &StepLengthStudy) -> Result<String, PlotError> {
    let mut charts = joint_charts(study, "hip", |v, leg| v.leg(leg));
    if study.knee.is_some() {
        charts.extend(joint_charts(study, "knee", |v, leg| {
            v.knee.as_ref().and_then(|k| k.leg(leg))
        }));
    }
    render_svg_stack(&charts)
}

/// The four charts (each leg raw and aligned) of one joint's curves, `leg_of` picking them from a variant.
fn joint_charts(
    study: &StepLengthStudy,
    joint: &str,
    leg_of: impl Fn(&StepLengthVariant, Leg) -> Option<&LegResult>,
) -> Vec<Chart> {
    let mut charts = Vec::new();
    for leg in Leg::BOTH {
        for aligned in [false, true] {
            let mut series = Vec::new();
            if let Some(l) = study.variants.iter().find_map(|v| leg_of(v, leg)) {
                let design = l
                    .curve
                    .iter()
                    .map(|p| (100.0 * p.stride_fraction, p.hip_design_deg))
                    .collect();
                series.push(Series::dashed("design", design));
            }
            for v in study.variants.iter().filter(|v| v.offset_m != 0.0) {
                if let Some(l) = leg_of(v, leg) {
                    series.push(Series::line(
                        format!("{} {:+.1} mm", study.variable, 1e3 * v.offset_m),
                        curve(l, aligned),
                    ));
                }
            }
            let how = if aligned {
                "aligned at heel strike"
            } else {
                "raw"
            };
            charts.push(Chart {
                title: format!(
                    "{}: {} leg {joint} angle, {} changed, {how}",
                    study.design,
                    leg.name(),
                    study.variable
                ),
                x_label: "stride (%)".into(),
                y_label: format!("{joint} angle (deg)"),
                series,
                equal_aspect: false,
            });
        }
    }
    charts
}

fn curve(l: &LegResult, aligned: bool) -> Vec<(f64, f64)> {
    l.curve
        .iter()
        .map(|p| {
            (
                100.0 * p.stride_fraction,
                if aligned {
                    p.hip_aligned_deg
                } else {
                    p.hip_deg
                },
            )
        })
        .collect()
}

/// A four-bar drive against its target: hip angles, and the error, stacked.
pub fn four_bar_svg(design_name: &str, cmp: &DriveComparison) -> Result<String, PlotError> {
    let pts = |f: fn(&crate::study::DriveSample) -> f64| {
        cmp.samples
            .iter()
            .map(|s| (100.0 * s.stride_fraction, f(s)))
            .collect()
    };
    let hips = Chart {
        title: format!("{design_name}: four-bar hip drive against the target"),
        x_label: "stride (%)".into(),
        y_label: "hip angle (deg)".into(),
        series: vec![
            Series::dashed("target", pts(|s| s.target_deg)),
            Series::line("four-bar", pts(|s| s.hip_deg)),
        ],
        equal_aspect: false,
    };
    let error = Chart {
        title: format!(
            "error (rms {:.3} deg, max {:.3} deg)",
            cmp.rms_error_deg, cmp.max_abs_error_deg
        ),
        x_label: "stride (%)".into(),
        y_label: "four-bar - target (deg)".into(),
        series: vec![Series::line("error", pts(|s| s.error_deg))],
        equal_aspect: false,
    };
    render_svg_stack(&[hips, error])
}
