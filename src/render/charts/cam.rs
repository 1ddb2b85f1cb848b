//! SVG charts of one leg's cam: profile, r2, pressure angle, transmission angle and SVAJ.

use crate::io::plot::{render_svg, render_svg_stack, Chart, PlotError, Series};
use crate::stages::cam::{CamLeg, CamSettings};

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
        crate::core::legs::Joint::Hip => format!("{leg} leg"),
        crate::core::legs::Joint::Knee => format!("{leg} leg {joint} cam"),
    };
    let mm = |v: [f64; 2]| (1e3 * v[0], 1e3 * v[1]);
    let pts = &cam.points;
    let mut out = Vec::new();

    // Profile: pitch curve, both flanks, the heel-strike mark and the bore centre, closed curves.
    let closed = |f: &dyn Fn(&crate::stages::cam::CamPoint) -> (f64, f64)| {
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
    let heel_strike_angle = cam.heel_strike_point().map_or(String::new(), |p| {
        format!(", cam angle {:.1} deg", p.cam_angle_rad.to_degrees())
    });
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
                format!(
                    "{leg} heel strike (t = {:.3}{heel_strike_angle})",
                    cam.heel_strike_fraction
                ),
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

    let deg = |p: &crate::stages::cam::CamPoint| {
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
    let events = Events::of(cam, settings, toe_off_fraction);
    let pa = with_events(
        with_violations(pa, &pressure, Limit::Magnitude(lim), "deg"),
        &events,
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
        &events,
    );
    out.push((
        format!("{prefix}cam_transmission_angle_{leg}.svg"),
        render_svg(&ta)?,
    ));

    let r2_min = cam.r2_min_m;
    // The SVAJ's time runs from this leg's own heel strike (the samples' `time_s` from t = 0, the data
    // leg's): the samples in the order of that time.
    let from_heel_strike = svaj_order(cam, settings.stride_period_s);
    let time_label = format!("time from the {leg} heel strike (s)");
    let panel = |name: &str, unit: &str, f: &dyn Fn(&crate::stages::cam::CamPoint) -> f64| {
        chart(
            format!("{design_name}: {subject}, follower {name}"),
            &time_label,
            &format!("{name} ({unit})"),
            vec![Series::line(
                name,
                from_heel_strike
                    .iter()
                    .map(|&(t, i)| (t, f(&pts[i])))
                    .collect(),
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
    let panel_phi = |name: &str, unit: &str, f: &dyn Fn(&crate::stages::cam::CamPoint) -> f64| {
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

/// (time from this leg's heel strike, s; sample index) of every sample, in time order: the time
/// ((t - t_hs) mod 1) T of the sample at stride fraction t, t_hs the leg's heel strike, T the stride
/// period.
pub fn svaj_order(cam: &CamLeg, stride_period_s: f64) -> Vec<(f64, usize)> {
    let mut v: Vec<(f64, usize)> = cam
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let f = (p.stride_fraction - cam.heel_strike_fraction).rem_euclid(1.0);
            (f * stride_period_s, i)
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// A leg's heel strike and toe-off on the angle charts, whose x is the cam's rotation from its t = 0
/// mark, 360 deg x stride fraction.
struct Events {
    leg: &'static str,
    /// The heel-strike sample's rotation from the t = 0 mark, deg, and its cam angle in the cam frame
    /// (`cam.json`'s `heel_strike_cam_angle_deg`, the same sample), deg.
    heel_strike: Option<(f64, f64)>,
    /// Toe-off's rotation from the t = 0 mark, deg.
    toe_off_deg: f64,
}

impl Events {
    fn of(cam: &CamLeg, settings: &CamSettings, toe_off_fraction: f64) -> Self {
        let zero = settings.zero_mark_cam_angle_rad().to_degrees();
        Events {
            leg: cam.leg.name(),
            heel_strike: cam.heel_strike_point().map(|p| {
                let angle = p.cam_angle_rad.to_degrees();
                (angle - zero, angle)
            }),
            toe_off_deg: 360.0 * (cam.heel_strike_fraction + toe_off_fraction).rem_euclid(1.0),
        }
    }
}

/// Adds vertical lines at the leg's heel strike (the sample `cam.json` reports it at) and toe-off over
/// the chart's y range; the heel strike's label gives its rotation from t = 0 (the chart's x) and its cam
/// angle in the cam frame, the figure `cam.json` and `gaitcam cam` report.
fn with_events(mut chart: Chart, events: &Events) -> Chart {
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
    if let Some((hs, angle)) = events.heel_strike {
        chart.series.push(Series::segments(
            format!(
                "{} heel strike ({hs:.1} deg from t = 0; cam angle {angle:.1} deg)",
                events.leg
            ),
            vec![(hs, lo), (hs, hi)],
        ));
    }
    let to = events.toe_off_deg;
    chart.series.push(Series::dashed(
        format!("{} toe-off ({to:.1} deg from t = 0)", events.leg),
        vec![(to, lo), (to, hi)],
    ));
    chart
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::legs::Leg;
    use crate::design::{load_design, DesignSource};
    use crate::stages::cam::*;
    use crate::stages::cam::{synthesize_cam, CamLegSummary};
    use crate::stages::trajectory::hip_trajectories;

    /// The thesis design's right cam: its heel strike is 26/51 of the stride after t = 0 (a circular
    /// shift of 25 of 51 samples), sampled at t = i / 100.
    fn thesis_right() -> (CamSettings, CamLeg) {
        let src = DesignSource {
            name: "thesis.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/thesis_foot_release.toml"
            ))
            .into(),
        };
        let d = load_design(&src, &[]).unwrap();
        let s = CamSettings::from_design(&d);
        let traj = hip_trajectories(&d).unwrap();
        let cam = synthesize_cam(&s, traj.leg(Leg::Right)).unwrap();
        (s, cam)
    }

    fn svg<'a>(charts: &'a [(String, String)], name: &str) -> &'a str {
        &charts.iter().find(|(n, _)| n == name).unwrap().1
    }

    /// Issue 25 item 9: the angle charts said "heel strike (184 deg)" (the rotation from t = 0) where
    /// cam.json says cam angle 93.6 deg (the cam frame). By hand: the nearest sample to t = 26/51 =
    /// 0.5098 is t = 0.51, 183.6 deg from the t = 0 mark; the mark is at theta2 = -90 deg, so the cam
    /// angle is 93.6 deg. Every chart names both, from the sample cam.json reports.
    #[test]
    fn the_charts_heel_strike_cam_angle_matches_the_json() {
        let (s, cam) = thesis_right();
        let json = CamLegSummary::new(&cam, s.roller_radius_m);
        assert!((json.heel_strike_cam_angle_deg - 93.6).abs() < 1e-9);
        let charts = cam_charts("t", &s, &cam, 0.62).unwrap();
        let label = format!(
            "right heel strike ({:.1} deg from t = 0; cam angle {:.1} deg)",
            183.6, json.heel_strike_cam_angle_deg
        );
        assert_eq!(
            label,
            "right heel strike (183.6 deg from t = 0; cam angle 93.6 deg)"
        );
        for name in [
            "cam_pressure_angle_right.svg",
            "cam_transmission_angle_right.svg",
        ] {
            assert!(svg(&charts, name).contains(&label), "{name}");
        }
        assert!(svg(&charts, "cam_profile_right.svg")
            .contains("right heel strike (t = 0.510, cam angle 93.6 deg)"));
    }

    /// Issue 25 item 9: the right leg's SVAJ "time from heel strike" was the time from t = 0, the
    /// left leg's heel strike: 26/51 x 1.1 s = 0.561 s off. Now it starts at the right heel strike: by
    /// hand, the sample at t = 0.51 is 0.51 - 26/51 = 0.000196 of a stride (0.216 ms) after it, and the
    /// sample at t = 0 is (1 - 26/51) x 1.1 s = 0.5392 s after it.
    #[test]
    fn the_right_legs_svaj_time_starts_at_its_heel_strike() {
        let (s, cam) = thesis_right();
        let t_hs = 26.0 / 51.0;
        let order = svaj_order(&cam, s.stride_period_s);
        let (t0, first) = order[0];
        assert!((cam.points[first].stride_fraction - 0.51).abs() < 1e-12);
        assert!((t0 - (0.51 - t_hs) * 1.1).abs() < 1e-12, "{t0}");
        let at_zero = order
            .iter()
            .find(|&&(_, i)| cam.points[i].stride_fraction == 0.0)
            .unwrap();
        assert!(
            (at_zero.0 - (1.0 - t_hs) * 1.1).abs() < 1e-12,
            "{}",
            at_zero.0
        );
        assert!(order.windows(2).all(|w| w[0].0 <= w[1].0));
        assert!(order.iter().all(|&(t, _)| (0.0..1.1).contains(&t)));
        let charts = cam_charts("t", &s, &cam, 0.62).unwrap();
        let svaj = svg(&charts, "cam_svaj_right.svg");
        assert!(svaj.contains("time from the right heel strike (s)"));
        assert!(!svaj.contains("time from heel strike"));
    }
}
