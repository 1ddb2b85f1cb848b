//! The variants study's chart: the power ratio and the peak hip moment of each variant, as bars.

use crate::io::plot::{Chart, Series};
use crate::stages::walk::variants::VariantRow;

/// A bar chart of the variants: the power ratio and the peak hip moment of each.
pub fn variants_chart(design_name: &str, rows: &[VariantRow]) -> Chart {
    let bars = |pick: &dyn Fn(&VariantRow) -> f64| -> Vec<(f64, f64)> {
        rows.iter()
            .enumerate()
            .filter(|(_, r)| pick(r).is_finite())
            .flat_map(|(i, r)| [(i as f64, 0.0), (i as f64, pick(r))])
            .collect()
    };
    Chart {
        title: format!(
            "{}: variants ({})",
            design_name,
            rows.iter()
                .enumerate()
                .map(|(i, r)| format!("{i} = {}", r.variant))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        x_label: "variant".into(),
        y_label: "power ratio (W/m), peak hip moment (N*m)".into(),
        series: vec![
            Series::segments(
                "power ratio, 0 to 2 s from rest (W/m)",
                bars(&|r| r.power_ratio_w_per_m),
            ),
            Series::segments(
                "peak |hip moment| (N*m)",
                bars(&|r| r.hip_moment_peak_n_m)
                    .into_iter()
                    .map(|(x, y)| (x + 0.15, y))
                    .collect(),
            ),
        ],
        equal_aspect: false,
    }
}
