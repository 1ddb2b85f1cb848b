//! Drawing a chart as SVG (plotters' SVG backend): axes, grid, legend, the palette and the warning
//! colour; one chart or a stack of charts in one picture.

use super::{Chart, Mark, PlotError};
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// The warning colour of limits and violations: a strong orange-red, readable on white and on dark
/// backgrounds, and apart from every colour of the palette.
pub const WARNING: RGBColor = RGBColor(230, 60, 0);

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(23, 190, 207),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
];

/// Size of every chart, pixels.
const SIZE: (u32, u32) = (800, 520);

fn bounds(chart: &Chart) -> Option<((f64, f64), (f64, f64))> {
    let pts = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        return None;
    }
    let pad = |a: f64, b: f64| {
        let span = if b > a { b - a } else { a.abs().max(1.0) };
        (a - 0.05 * span, b + 0.05 * span)
    };
    let (mut xr, mut yr) = (pad(x0, x1), pad(y0, y1));
    if chart.equal_aspect {
        // Same units per pixel on both axes.
        let plot_w = f64::from(SIZE.0 - 140);
        let plot_h = f64::from(SIZE.1 - 110);
        let scale = ((xr.1 - xr.0) / plot_w).max((yr.1 - yr.0) / plot_h);
        let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        xr = (cx - 0.5 * scale * plot_w, cx + 0.5 * scale * plot_w);
        yr = (cy - 0.5 * scale * plot_h, cy + 0.5 * scale * plot_h);
    }
    Some((xr, yr))
}

/// Draws the chart as SVG text.
pub fn render_svg(chart: &Chart) -> Result<String, PlotError> {
    render_svg_stack(std::slice::from_ref(chart))
}

/// Draws several charts stacked top to bottom in one SVG (e.g. displacement, velocity, acceleration, jerk).
pub fn render_svg_stack(charts: &[Chart]) -> Result<String, PlotError> {
    let title = charts.first().map(|c| c.title.clone()).unwrap_or_default();
    let err = |e: &dyn std::fmt::Display| PlotError {
        title: title.clone(),
        reason: e.to_string(),
    };
    let mut out = String::new();
    {
        let size = (SIZE.0, SIZE.1 * charts.len().max(1) as u32);
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let areas = root.split_evenly((charts.len().max(1), 1));
        for (chart, area) in charts.iter().zip(areas.iter()) {
            draw(chart, area)?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok(out)
}

fn draw(
    chart: &Chart,
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| PlotError {
        title: chart.title.clone(),
        reason: e.to_string(),
    };
    let Some(((x0, x1), (y0, y1))) = bounds(chart) else {
        // Nothing finite to draw (an optimizer that found no feasible point, say): an empty chart that
        // says so, not an error that would stop the run whose result it illustrates.
        let (w, h) = area.dim_in_pixel();
        area.titled(&chart.title, ("sans-serif", 20))
            .and_then(|a| {
                a.draw(&Text::new(
                    "no finite points to draw",
                    (w as i32 / 2 - 110, h as i32 / 2 - 40),
                    ("sans-serif", 18),
                ))
            })
            .map_err(|e| err(&e))?;
        return Ok(());
    };
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, s) in chart.series.iter().enumerate() {
        let color = if s.warning {
            WARNING
        } else {
            PALETTE[i % PALETTE.len()]
        };
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        // Each legend swatch is drawn as its series is: a line, a dashed line, or a marker.
        let label = s.label.clone();
        match s.mark {
            Mark::Line => {
                ctx.draw_series(LineSeries::new(pts, color.stroke_width(2)))
                    .map_err(|e| err(&e))?
                    .label(label)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
            }
            Mark::Dashed => {
                ctx.draw_series(DashedLineSeries::new(pts, 8, 6, color.stroke_width(1)))
                    .map_err(|e| err(&e))?
                    .label(label)
                    .legend(move |(x, y)| {
                        DashedPathElement::new(
                            vec![(x, y), (x + 22, y)],
                            5,
                            4,
                            color.stroke_width(1),
                        )
                    });
            }
            Mark::Points => {
                ctx.draw_series(
                    pts.into_iter()
                        .map(|p| Circle::new(p, 3, color.stroke_width(1))),
                )
                .map_err(|e| err(&e))?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.stroke_width(1)));
            }
            Mark::Segments => {
                ctx.draw_series(
                    pts.chunks_exact(2).map(|pair| {
                        PathElement::new(vec![pair[0], pair[1]], color.stroke_width(3))
                    }),
                )
                .map_err(|e| err(&e))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                });
            }
        }
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::plot::Series;

    /// Legend swatches are drawn like their series: a marker series had a line in the legend.
    #[test]
    fn legend_swatches_match_their_series() {
        let chart = |series: Series| Chart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![series],
            equal_aspect: false,
        };
        let pts = vec![(0.0, 0.0), (1.0, 1.0), (2.0, 0.5)];
        let markers = render_svg(&chart(Series::points("iterates", pts.clone()))).unwrap();
        assert_eq!(
            markers.matches("<circle").count(),
            pts.len() + 1,
            "{markers}"
        );
        let line = render_svg(&chart(Series::line("objective", pts.clone()))).unwrap();
        assert_eq!(line.matches("<circle").count(), 0);
        // The legend follows its label: a dashed swatch is several dashes, a solid one one line.
        let dashed = render_svg(&chart(Series::dashed("design", pts))).unwrap();
        let swatch = |svg: &str, label: &str| {
            let after = svg
                .split(&format!("{label}\n</text>"))
                .nth(1)
                .unwrap_or_default();
            after.matches("<polyline").count()
        };
        assert_eq!(swatch(&line, "objective"), 1, "{line}");
        assert!(swatch(&dashed, "design") >= 2, "{dashed}");
    }

    /// A chart whose points are all non-finite stopped `gaitcam run` with "no finite points"; it is
    /// drawn empty, saying so.
    #[test]
    fn a_chart_without_finite_points_is_drawn_empty_with_a_note() {
        let chart = Chart {
            title: "convergence".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series::line(
                "objective",
                vec![(0.0, f64::NAN), (1.0, f64::INFINITY)],
            )],
            equal_aspect: false,
        };
        let svg = render_svg(&chart).unwrap();
        assert!(
            svg.contains("no finite points to draw") && svg.contains("convergence"),
            "{svg}"
        );
    }
}
