//! SVG charts of one leg's cam: profile, r2, pressure angle, transmission angle and SVAJ.

use super::{CamLeg, CamSettings};
use crate::plot::{render_svg, render_svg_stack, Chart, PlotError, Series};

fn chart(title: String, x: &str, y: &str, series: Vec<Series>) -> Chart {
    Chart {
        title,
        x_label: x.to_string(),
        y_label: y.to_string(),
        series,
        equal_aspect: false,
    }
}

/// (file name, SVG text) for each chart of one leg.
pub fn cam_charts(
    design_name: &str,
    settings: &CamSettings,
    cam: &CamLeg,
    toe_off_fraction: f64,
) -> Result<Vec<(String, String)>, PlotError> {
    let leg = cam.leg.name();
    let joint = settings.joint.name();
    let prefix = settings.joint.file_prefix();
    // The hip cam's charts keep their titles ("left leg, ..."); the knee cam's say whose they are.
    let subject = match settings.joint {
        super::Joint::Hip => format!("{leg} leg"),
        super::Joint::Knee => format!("{leg} leg {joint} cam"),
    };
    let mm = |v: [f64; 2]| (1e3 * v[0], 1e3 * v[1]);
    let pts = &cam.points;
    let mut out = Vec::new();

    // Profile: pitch curve, both flanks, the heel-strike mark and the bore centre, closed curves.
    let closed = |f: &dyn Fn(&super::CamPoint) -> (f64, f64)| {
        let mut v: Vec<(f64, f64)> = pts.iter().map(f).collect();
        if let Some(&first) = v.first() {
            v.push(first);
        }
        v
    };
    let heel_strike = cam
        .heel_strike_point()
        .map(|p| mm(p.outer_flank_m))
        .unwrap_or((0.0, 0.0));
    let profile = Chart {
        title: format!(
            "{design_name}: {leg} {joint} cam in its own frame (turns clockwise, 1 rev per stride)"
        ),
        x_label: "x (mm)".into(),
        y_label: "y (mm)".into(),
        series: vec![
            Series::dashed("pitch curve (roller centre)", closed(&|p| mm(p.pitch_m))),
            Series::line("inner flank", closed(&|p| mm(p.inner_flank_m))),
            Series::line("outer flank", closed(&|p| mm(p.outer_flank_m))),
            Series::line(
                format!("{leg} heel strike (t = {:.3})", cam.heel_strike_fraction),
                vec![(0.0, 0.0), heel_strike],
            ),
            Series::points("cam centre", vec![(0.0, 0.0)]),
        ],
        equal_aspect: true,
    };
    out.push((
        format!("{prefix}cam_profile_{leg}.svg"),
        render_svg(&profile)?,
    ));

    let deg = |p: &super::CamPoint| {
        p.cam_angle_rad.to_degrees() - settings.zero_mark_cam_angle_rad().to_degrees()
    };
    let x_label = "cam rotation from t = 0 (deg)";
    let r2 = chart(
        format!("{design_name}: {subject}, follower position r2"),
        x_label,
        "r2 (mm)",
        vec![Series::line(
            "r2",
            pts.iter().map(|p| (deg(p), 1e3 * p.r2_m)).collect(),
        )],
    );
    out.push((format!("{prefix}cam_r2_{leg}.svg"), render_svg(&r2)?));

    let lim = settings.limits.pressure_angle_max_rad.to_degrees();
    let pressure: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| (deg(p), p.pressure_angle_rad.to_degrees()))
        .collect();
    let span = vec![(0.0, lim), (360.0, lim)];
    let pa = chart(
        format!("{design_name}: {subject}, pressure angle"),
        x_label,
        "pressure angle (deg)",
        vec![
            Series::line("pressure angle", pressure.clone()),
            Series::dashed(format!("limit +{lim:.0} deg"), span.clone()).warning(),
            Series::dashed(
                format!("limit -{lim:.0} deg"),
                span.iter().map(|&(x, y)| (x, -y)).collect(),
            )
            .warning(),
        ],
    );
    let pa = with_events(
        with_violations(pa, &pressure, Limit::Magnitude(lim), "deg"),
        cam.heel_strike_fraction,
        toe_off_fraction,
    );
    out.push((
        format!("{prefix}cam_pressure_angle_{leg}.svg"),
        render_svg(&pa)?,
    ));

    let (mu0, mu1) = (
        settings.limits.transmission_angle_min_rad.to_degrees(),
        settings.limits.transmission_angle_max_rad.to_degrees(),
    );
    let transmission: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| (deg(p), p.transmission_angle_rad.to_degrees()))
        .collect();
    let ta = chart(
        format!("{design_name}: {subject}, transmission angle"),
        x_label,
        "transmission angle (deg)",
        vec![
            Series::line("transmission angle", transmission.clone()),
            Series::dashed(
                format!("limit {mu0:.0} deg"),
                vec![(0.0, mu0), (360.0, mu0)],
            )
            .warning(),
            Series::dashed(
                format!("limit {mu1:.0} deg"),
                vec![(0.0, mu1), (360.0, mu1)],
            )
            .warning(),
        ],
    );
    let ta = with_events(
        with_violations(ta, &transmission, Limit::Band(mu0, mu1), "deg"),
        cam.heel_strike_fraction,
        toe_off_fraction,
    );
    out.push((
        format!("{prefix}cam_transmission_angle_{leg}.svg"),
        render_svg(&ta)?,
    ));

    let r2_min = cam.r2_min_m;
    let panel = |name: &str, unit: &str, f: &dyn Fn(&super::CamPoint) -> f64| {
        chart(
            format!("{design_name}: {subject}, follower {name}"),
            "time from heel strike (s)",
            &format!("{name} ({unit})"),
            vec![Series::line(
                name,
                pts.iter().map(|p| (p.time_s, f(p))).collect(),
            )],
        )
    };
    let svaj = [
        panel("displacement r2 - r2_min", "mm", &|p| {
            1e3 * (p.r2_m - r2_min)
        }),
        panel("velocity", "m/s", &|p| p.follower_time_derivatives[0]),
        panel("acceleration", "m/s^2", &|p| p.follower_time_derivatives[1]),
        panel("jerk", "m/s^3", &|p| p.follower_time_derivatives[2]),
    ];
    out.push((
        format!("{prefix}cam_svaj_{leg}.svg"),
        render_svg_stack(&svaj)?,
    ));
    let panel_phi = |name: &str, unit: &str, f: &dyn Fn(&super::CamPoint) -> f64| {
        chart(
            format!("{design_name}: {subject}, follower {name} per cam angle"),
            x_label,
            &format!("{name} ({unit})"),
            vec![Series::line(
                name,
                pts.iter().map(|p| (deg(p), f(p))).collect(),
            )],
        )
    };
    let svaj_phi = [
        panel_phi("displacement r2 - r2_min", "mm", &|p| {
            1e3 * (p.r2_m - r2_min)
        }),
        panel_phi("dr2/dphi", "mm/rad", &|p| 1e3 * p.r2_phi_derivatives[0]),
        panel_phi("d2r2/dphi2", "mm/rad^2", &|p| 1e3 * p.r2_phi_derivatives[1]),
        panel_phi("d3r2/dphi3", "mm/rad^3", &|p| 1e3 * p.r2_phi_derivatives[2]),
    ];
    out.push((
        format!("{prefix}cam_svaj_angle_{leg}.svg"),
        render_svg_stack(&svaj_phi)?,
    ));
    Ok(out)
}

/// The limits a charted quantity must keep, in the chart's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Limit {
    /// |y| <= the bound (the pressure angle's +/- limit).
    Magnitude(f64),
    /// lower <= y <= upper; an infinite end is no limit on that side (a lower limit alone:
    /// `Band(lower, f64::INFINITY)`).
    Band(f64, f64),
}

impl Limit {
    /// How far `y` lies beyond the limit (> 0 violates; <= 0 within it, by that much).
    pub(crate) fn excess(self, y: f64) -> f64 {
        match self {
            Limit::Magnitude(bound) => y.abs() - bound,
            Limit::Band(lower, upper) => (lower - y).max(y - upper),
        }
    }

    /// The legend of the worst point `(x, y)`: its value and the limit it breaks, named by side
    /// ("minimum 35.45 deg at 320.4 deg, below the 40 deg limit").
    fn worst_label(self, (x, y): (f64, f64), unit: &str) -> String {
        let (what, side, bound) = match self {
            Limit::Magnitude(bound) => ("largest |value|", "beyond", format!("+/-{bound:.0}")),
            Limit::Band(lower, _) if y < lower => ("minimum", "below", format!("{lower:.0}")),
            Limit::Band(_, upper) => ("maximum", "above", format!("{upper:.0}")),
        };
        format!("{what} {y:.2} {unit} at {x:.1} deg, {side} the {bound} {unit} limit")
    }
}

/// Adds the stretches of `curve` where it breaks `limit`, in the warning colour, and its worst point
/// against that limit (the farthest beyond it: the minimum below a lower limit, the maximum above an
/// upper one, the largest |y| beyond a magnitude) labelled with its value.
fn with_violations(mut chart: Chart, curve: &[(f64, f64)], limit: Limit, unit: &str) -> Chart {
    let violates = |y: f64| limit.excess(y) > 0.0;
    let bad: Vec<usize> = (0..curve.len()).filter(|&i| violates(curve[i].1)).collect();
    if bad.is_empty() {
        return chart;
    }
    // Each violating sample contributes the segments to its violating neighbours (a lone sample a dot).
    let mut stretch = Vec::new();
    for &i in &bad {
        let next = i + 1;
        if next < curve.len() && violates(curve[next].1) {
            stretch.extend([curve[i], curve[next]]);
        } else {
            stretch.extend([curve[i], curve[i]]);
        }
    }
    let worst = worst_point(curve, limit).unwrap_or(curve[bad[0]]);
    chart
        .series
        .push(Series::segments("beyond the limit", stretch).warning());
    chart
        .series
        .push(Series::points(limit.worst_label(worst, unit), vec![worst]).warning());
    chart
}

/// The point of `curve` farthest beyond `limit` (or nearest to it, when none breaks it); `None` for an
/// empty curve. Ties go to the first.
pub(crate) fn worst_point(curve: &[(f64, f64)], limit: Limit) -> Option<(f64, f64)> {
    curve.iter().copied().reduce(|worst, p| {
        if limit.excess(p.1) > limit.excess(worst.1) {
            p
        } else {
            worst
        }
    })
}

/// Adds vertical lines at the leg's heel strike and toe-off (x = 360 deg x stride fraction) over the
/// chart's y range.
fn with_events(mut chart: Chart, heel_strike_fraction: f64, toe_off_fraction: f64) -> Chart {
    let ys = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return chart;
    }
    let at = |f: f64| 360.0 * f.rem_euclid(1.0);
    let hs = at(heel_strike_fraction);
    let to = at(heel_strike_fraction + toe_off_fraction);
    chart.series.push(Series::segments(
        format!("heel strike ({hs:.0} deg)"),
        vec![(hs, lo), (hs, hi)],
    ));
    chart.series.push(Series::dashed(
        format!("toe-off ({to:.0} deg)"),
        vec![(to, lo), (to, hi)],
    ));
    chart
}
