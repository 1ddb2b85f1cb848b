//! SVG charts of a run: ground forces against Winter's measured curves, the contact timeline, joint moments
//! and powers, the centre-of-mass path and a stick figure of one stride.

use crate::core::legs::Leg;
use crate::io::plot::{render_svg, Chart, PlotError, Series};
use crate::math::dynamics::figures::{winter_grf, JOINTS};
use crate::math::dynamics::inverse::Sample;
use crate::math::dynamics::Simulation;

/// The samples of the last stride and, per leg, their stride fraction in % of that leg's own cycle.
fn last_stride(sim: &Simulation) -> Vec<&Sample> {
    let t = sim.model.stride_s;
    let end = sim.settings.strides as f64 * t;
    sim.samples
        .iter()
        .filter(|s| s.t_s >= end - t - 1e-9 && s.t_s < end - 1e-9)
        .collect()
}

fn per_leg(sim: &Simulation, l: usize, value: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    let t = sim.model.stride_s;
    let mut pts: Vec<(f64, f64)> = last_stride(sim)
        .into_iter()
        .map(|s| {
            (
                100.0 * (s.t_s / t - sim.model.leg_phase[l]).rem_euclid(1.0),
                value(s),
            )
        })
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

fn chart(title: String, y: &str, series: Vec<Series>) -> Chart {
    Chart {
        title,
        x_label: "stride (% from the leg's heel strike in the gait data)".into(),
        y_label: y.into(),
        series,
        equal_aspect: false,
    }
}

/// Every chart, as (file name, SVG text).
pub fn charts(design: &str, sim: &Simulation) -> Result<Vec<(String, String)>, PlotError> {
    let weight = sim.model.mass_kg() * crate::core::units::STANDARD_GRAVITY_M_PER_S2;
    let winter = winter_grf();
    let mut out = Vec::new();
    for (name, axis, pick, wi) in [
        ("grf_vertical.svg", "vertical", 1usize, 2usize),
        ("grf_fore_aft.svg", "fore-aft (forward +)", 0, 1),
    ] {
        let mut series: Vec<Series> = (0..2)
            .map(|l| {
                Series::line(
                    format!("{} foot, gaitcam", sim.model.leg_order[l].name()),
                    per_leg(sim, l, |s| s.legs[l].ground_force_n[pick] / weight),
                )
            })
            .collect();
        let w: Vec<(f64, f64)> = winter
            .iter()
            .map(|r| (100.0 * r.0, if wi == 1 { r.1 } else { r.2 }))
            .collect();
        series.push(Series::points("Winter (1991), measured", w));
        out.push((
            name.to_string(),
            render_svg(&chart(
                format!("{design}: {axis} ground force"),
                "force (body weights)",
                series,
            ))?,
        ));
    }
    // Contact timeline: stances as thick bars, scuffs as bars below them.
    let bar = |leg: usize,
               level: f64,
               list: &[crate::math::dynamics::figures::Contact]|
     -> Vec<(f64, f64)> {
        list.iter()
            .filter(|c| c.leg == sim.model.leg_order[leg])
            .flat_map(|c| [(c.start_s, level), (c.end_s, level)])
            .collect()
    };
    let mut series = Vec::new();
    for (l, leg) in sim.model.leg_order.into_iter().enumerate() {
        let level = 2.0 - l as f64;
        series.push(Series::segments(
            format!("{} stance", leg.name()),
            bar(l, level, &sim.stances),
        ));
        if sim.stances.iter().chain(&sim.scuffs).any(|c| c.leg == leg) {
            series.push(Series::segments(
                format!("{} scuffs", leg.name()),
                bar(l, level - 0.2, &sim.scuffs),
            ));
        }
    }
    out.push((
        "contact_timeline.svg".into(),
        render_svg(&Chart {
            title: format!(
                "{design}: contact timeline (steady strides; 2 = {}, 1 = {})",
                sim.model.leg_order[0].name(),
                sim.model.leg_order[1].name()
            ),
            x_label: "time (s)".into(),
            y_label: "foot".into(),
            series,
            equal_aspect: false,
        })?,
    ));
    for (name, what, unit, moment) in [
        (
            "joint_moments.svg",
            "joint moments (flexor / dorsiflexor +)",
            "moment (N*m)",
            true,
        ),
        ("joint_powers.svg", "joint powers", "power (W)", false),
    ] {
        let mut series = Vec::new();
        for (l, leg) in sim.model.leg_order.map(Leg::name).into_iter().enumerate() {
            for (j, joint) in JOINTS.iter().enumerate() {
                series.push(Series::line(
                    format!("{leg} {joint}"),
                    per_leg(sim, l, |s| {
                        if moment {
                            s.legs[l].moments_n_m[j]
                        } else {
                            s.legs[l].powers_w[j]
                        }
                    }),
                ));
            }
        }
        out.push((
            name.into(),
            render_svg(&chart(format!("{design}: {what}"), unit, series))?,
        ));
    }
    let steady: Vec<&Sample> = sim
        .samples
        .iter()
        .filter(|s| s.t_s >= sim.model.stride_s)
        .collect();
    out.push((
        "com_path.svg".into(),
        render_svg(&Chart {
            title: format!("{design}: centre of mass path (steady strides)"),
            x_label: "forward (m)".into(),
            y_label: "height (mm)".into(),
            series: vec![Series::line(
                "centre of mass",
                steady
                    .iter()
                    .map(|s| (s.com_m.x, 1e3 * s.com_m.y))
                    .collect(),
            )],
            equal_aspect: false,
        })?,
    ));
    // Stick figure: INSTANTS instants of the last stride, legs only, true proportions, each instant drawn
    // STROBE_M further forward than the body was, so that they do not overlap.
    const INSTANTS: usize = 8;
    const STROBE_M: f64 = 0.35;
    let stride = last_stride(sim);
    let mut links = [Vec::new(), Vec::new()];
    let x0 = stride.first().map(|s| s.hip.x_m).unwrap_or(0.0);
    let mut x_end = 0.0;
    for k in 0..INSTANTS {
        let Some(s) = stride.get(k * stride.len() / INSTANTS) else {
            continue;
        };
        let shift = nalgebra::Vector2::new(k as f64 * STROBE_M - x0, 0.0);
        let h = nalgebra::Vector2::new(s.hip.x_m, s.hip.y_m) + shift;
        x_end = h.x;
        let np = sim.model.points();
        for (l, pose) in s.poses.iter().enumerate() {
            let (knee, ankle) = (h + pose.knee.p, h + pose.ankle.p);
            let heel = s.points[l * np].position + shift;
            let toe = s.points[l * np + np - 1].position + shift;
            for (a, b) in [
                (h, knee),
                (knee, ankle),
                (ankle, heel),
                (heel, toe),
                (toe, ankle),
            ] {
                links[l].push((a.x, a.y));
                links[l].push((b.x, b.y));
            }
        }
    }
    let [given, other] = links;
    out.push((
        "stick_figure.svg".into(),
        render_svg(&Chart {
            title: format!(
                "{design}: the legs at {} instants of the last stride",
                INSTANTS
            ),
            x_label: format!(
                "forward from the hip at the stride's start, each instant {} m further apart (m)",
                STROBE_M
            ),
            y_label: "height (m)".into(),
            series: vec![
                Series::segments(format!("{} leg", sim.model.leg_order[0].name()), given),
                Series::segments(format!("{} leg", sim.model.leg_order[1].name()), other),
                Series::line("ground", vec![(-0.6, 0.0), (x_end + 0.6, 0.0)]),
            ],
            equal_aspect: true,
        })?,
    ));
    Ok(out)
}
