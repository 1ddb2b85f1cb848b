//! Kinematic checks of one leg's cam against the design's limits: pressure angle, flank radius of
//! curvature, undercut (cusps) and self-intersection of either flank, transmission angle, and agreement
//! of Newton's solution with the closed form.

use super::intersection::self_crossings;
use super::{CamPoint, CamSettings};
use crate::core::check::{Check, Location};
use serde::Serialize;

/// Which groove flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Flank {
    /// Towards the cam centre.
    Inner,
    /// Away from the cam centre.
    Outer,
}

/// A flank that cannot be machined as designed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum FlankDefect {
    /// The offset has a cusp (the roller radius exceeds the local radius of curvature): undercut over a
    /// range of the stride.
    Undercut {
        /// Which flank.
        flank: Flank,
        /// First stride fraction of the range.
        from_stride_fraction: f64,
        /// Last stride fraction of the range.
        to_stride_fraction: f64,
        /// Smallest regularity factor 1 -+ kappa rho_f in the range (not positive).
        worst_factor: f64,
    },
    /// The flank crosses itself.
    SelfIntersection {
        /// Which flank.
        flank: Flank,
        /// Stride fraction of the first crossing segment.
        at_stride_fraction: f64,
        /// Stride fraction of the second crossing segment.
        with_stride_fraction: f64,
        /// The crossing point in the cam frame, m.
        point_m: [f64; 2],
    },
}

/// A check of `value` against `limit` with its description, method and location.
#[allow(clippy::too_many_arguments)]
fn check(
    id: &str,
    description: &str,
    value: f64,
    limit: f64,
    unit: &str,
    at_most: bool,
    method: &str,
    at: Option<f64>,
    period_s: f64,
) -> Check {
    let c = if at_most {
        Check::at_most(id, value, limit, unit)
    } else {
        Check::at_least(id, value, limit, unit)
    };
    let c = c.describe(description).method(method);
    match at {
        Some(t) if t.is_finite() => c.at(Location::stride(t, t * period_s)),
        _ => c,
    }
}

/// The worst value of one figure over the samples and its stride fraction, offered one sample at a time
/// (so that every figure is found in one pass over the points): the largest (`LARGER`) or smallest
/// value, the first sample on ties; a NaN is worst of all and the first one is kept.
#[derive(Debug, Clone, Copy)]
struct Worst<const LARGER: bool> {
    value: f64,
    at: f64,
}

impl<const LARGER: bool> Worst<LARGER> {
    fn new() -> Self {
        Self {
            value: if LARGER {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            },
            at: f64::NAN,
        }
    }

    fn offer(&mut self, v: f64, at: f64) {
        // Once the value is NaN no comparison is true and it stays.
        let worse = if LARGER {
            v > self.value
        } else {
            v < self.value
        };
        if worse || (v.is_nan() && !self.value.is_nan()) {
            (self.value, self.at) = (v, at);
        }
    }

    fn get(&self) -> (f64, f64) {
        (self.value, self.at)
    }
}

/// The ranges of consecutive samples where a flank's regularity factor is not positive, offered one
/// sample at a time.
#[derive(Debug)]
struct Undercuts {
    flank: Flank,
    /// (first, last stride fraction, worst factor) of the open range.
    run: Option<(f64, f64, f64)>,
    found: Vec<FlankDefect>,
}

impl Undercuts {
    fn new(flank: Flank) -> Self {
        Self {
            flank,
            run: None,
            found: Vec::new(),
        }
    }

    fn offer(&mut self, factor: f64, at: f64) {
        if factor <= 0.0 {
            self.run = Some(match self.run {
                None => (at, at, factor),
                Some((a, _, w)) => (a, at, w.min(factor)),
            });
        } else {
            self.close();
        }
    }

    fn close(&mut self) {
        if let Some((a, b, w)) = self.run.take() {
            self.found.push(FlankDefect::Undercut {
                flank: self.flank,
                from_stride_fraction: a,
                to_stride_fraction: b,
                worst_factor: w,
            });
        }
    }

    fn finish(mut self) -> Vec<FlankDefect> {
        self.close();
        self.found
    }
}

/// The self-crossings of one flank (its points in sample order) as defects.
fn intersections(points: &[CamPoint], flank: Flank, xy: &[[f64; 2]], out: &mut Vec<FlankDefect>) {
    for c in self_crossings(xy) {
        out.push(FlankDefect::SelfIntersection {
            flank,
            at_stride_fraction: points[c.i].stride_fraction,
            with_stride_fraction: points[c.j].stride_fraction,
            point_m: c.point,
        });
    }
}

/// Every figure the checks need, from one pass over the points.
struct Figures {
    pressure: Worst<true>,
    convex_radius: Worst<false>,
    inner_flank_radius: Worst<false>,
    outer_flank_radius: Worst<false>,
    transmission_min: Worst<false>,
    transmission_max: Worst<true>,
    closed_form_difference: Worst<true>,
    inner_undercuts: Undercuts,
    outer_undercuts: Undercuts,
    inner_flank: Vec<[f64; 2]>,
    outer_flank: Vec<[f64; 2]>,
}

impl Figures {
    fn of(points: &[CamPoint]) -> Self {
        let mut f = Figures {
            pressure: Worst::new(),
            convex_radius: Worst::new(),
            inner_flank_radius: Worst::new(),
            outer_flank_radius: Worst::new(),
            transmission_min: Worst::new(),
            transmission_max: Worst::new(),
            closed_form_difference: Worst::new(),
            inner_undercuts: Undercuts::new(Flank::Inner),
            outer_undercuts: Undercuts::new(Flank::Outer),
            inner_flank: Vec::with_capacity(points.len()),
            outer_flank: Vec::with_capacity(points.len()),
        };
        for p in points {
            let t = p.stride_fraction;
            f.pressure.offer(p.pressure_angle_rad.abs(), t);
            let rho = p.pitch_radius_of_curvature_m;
            f.convex_radius
                .offer(if rho > 0.0 { rho } else { f64::INFINITY }, t);
            f.inner_flank_radius.offer(p.inner_flank_radius_m.abs(), t);
            f.outer_flank_radius.offer(p.outer_flank_radius_m.abs(), t);
            f.transmission_min.offer(p.transmission_angle_rad, t);
            f.transmission_max.offer(p.transmission_angle_rad, t);
            f.closed_form_difference
                .offer(p.closed_form_difference_m, t);
            f.inner_undercuts.offer(p.inner_flank_factor, t);
            f.outer_undercuts.offer(p.outer_flank_factor, t);
            f.inner_flank.push(p.inner_flank_m);
            f.outer_flank.push(p.outer_flank_m);
        }
        f
    }
}

/// Runs every kinematic check; returns the checks and the flank defects found.
pub fn kinematic_checks(
    settings: &CamSettings,
    points: &[CamPoint],
) -> (Vec<Check>, Vec<FlankDefect>) {
    let lim = &settings.limits;
    let rho_f = settings.roller_radius_m;
    let mut checks = Vec::new();
    let figures = Figures::of(points);

    let (alpha, at) = figures.pressure.get();
    checks.push(check(
        "pressure_angle",
        "largest |pressure angle| of the translating roller follower",
        alpha.to_degrees(),
        lim.pressure_angle_max_rad.to_degrees(),
        "deg",
        true,
        "tan(alpha) = (dr2/dphi - e) / r2 (Norton, Design of Machinery, sec. 8.8)",
        Some(at),
        settings.stride_period_s,
    ));

    let (rho_convex, at) = figures.convex_radius.get();
    checks.push(check(
        "pitch_curvature.convex",
        "smallest convex radius of curvature of the pitch curve against the roller radius (undercut)",
        rho_convex,
        rho_f,
        "m",
        false,
        "rho = |P'|^3 / (P' x P''); undercut where 0 < rho < roller radius",
        Some(at),
        settings.stride_period_s,
    ));

    let min_flank = lim.flank_curvature_ratio_min * rho_f;
    for (flank, id, worst) in [
        (
            Flank::Inner,
            "flank_curvature.inner",
            figures.inner_flank_radius,
        ),
        (
            Flank::Outer,
            "flank_curvature.outer",
            figures.outer_flank_radius,
        ),
    ] {
        let (v, at) = worst.get();
        checks.push(check(
            id,
            &format!(
                "smallest radius of curvature of the {} flank against {} x roller radius",
                name(flank),
                lim.flank_curvature_ratio_min
            ),
            v,
            min_flank,
            "m",
            false,
            "flank radius = rho -+ roller radius (true offset of the pitch curve)",
            Some(at),
            settings.stride_period_s,
        ));
    }

    let mut defects = figures.inner_undercuts.finish();
    defects.extend(figures.outer_undercuts.finish());
    intersections(points, Flank::Inner, &figures.inner_flank, &mut defects);
    intersections(points, Flank::Outer, &figures.outer_flank, &mut defects);
    for flank in [Flank::Inner, Flank::Outer] {
        let count = |kind_undercut: bool| {
            defects
                .iter()
                .filter(|d| match d {
                    FlankDefect::Undercut { flank: f, .. } => kind_undercut && *f == flank,
                    FlankDefect::SelfIntersection { flank: f, .. } => !kind_undercut && *f == flank,
                })
                .count() as f64
        };
        let first_at = |kind_undercut: bool| {
            defects.iter().find_map(|d| match d {
                FlankDefect::Undercut {
                    flank: f,
                    from_stride_fraction,
                    ..
                } if kind_undercut && *f == flank => Some(*from_stride_fraction),
                FlankDefect::SelfIntersection {
                    flank: f,
                    at_stride_fraction,
                    ..
                } if !kind_undercut && *f == flank => Some(*at_stride_fraction),
                _ => None,
            })
        };
        checks.push(check(
            &format!("undercut.{}", name(flank)),
            &format!(
                "ranges of the stride where the {} flank has a cusp",
                name(flank)
            ),
            count(true),
            0.0,
            "count",
            true,
            "cusp where 1 -+ kappa * roller radius <= 0",
            first_at(true),
            settings.stride_period_s,
        ));
        checks.push(check(
            &format!("self_intersection.{}", name(flank)),
            &format!("crossings of the {} flank with itself", name(flank)),
            count(false),
            0.0,
            "count",
            true,
            "segment crossing test on the sampled flank",
            first_at(false),
            settings.stride_period_s,
        ));
    }

    let (mu_min, at_min) = figures.transmission_min.get();
    let (mu_max, at_max) = figures.transmission_max.get();
    let method =
        "mu = |wrap(theta3 - theta4)|, angle between coupler and crank (Norton, sec. 4.10)";
    checks.push(check(
        "transmission_angle.min",
        "smallest transmission angle between coupler and crank",
        mu_min.to_degrees(),
        lim.transmission_angle_min_rad.to_degrees(),
        "deg",
        false,
        method,
        Some(at_min),
        settings.stride_period_s,
    ));
    checks.push(check(
        "transmission_angle.max",
        "largest transmission angle between coupler and crank",
        mu_max.to_degrees(),
        lim.transmission_angle_max_rad.to_degrees(),
        "deg",
        true,
        method,
        Some(at_max),
        settings.stride_period_s,
    ));

    let (diff, at) = figures.closed_form_difference.get();
    checks.push(check(
        "newton_closed_form_agreement",
        "largest difference between Newton's r2 and the closed form of the design's branch",
        diff,
        crate::core::tolerance::BRANCH_MATCH_M.max(settings.newton.residual_tol_m * 10.0),
        "m",
        true,
        "r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - s sqrt(r3^2 - c^2)",
        Some(at),
        settings.stride_period_s,
    ));
    (checks, defects)
}

fn name(f: Flank) -> &'static str {
    match f {
        Flank::Inner => "inner",
        Flank::Outer => "outer",
    }
}
