//! An export for people.

use crate::export::profile::Curve;
use crate::export::{CurveFit, DrawingUnits, Export, NOT_FOR_MANUFACTURE};

impl Export {
    /// Per leg and curve: arcs, lines, largest deviation from the exact flank and tangent jump.
    pub fn curves_text(&self) -> String {
        let mut text = String::new();
        for leg in &self.legs {
            for c in &leg.curves {
                text.push_str(&format!(
                    "{} {}: {} arcs, {} lines, max deviation {:.4} um, max tangent jump {:.1e} rad\n",
                    leg.label(),
                    c.curve.name(),
                    c.arcs,
                    c.lines,
                    1e6 * c.max_deviation_m,
                    c.max_joint_angle_rad
                ));
            }
        }
        text
    }

    /// One line for a run's summary: arcs per flank and the largest deviation, per leg.
    pub fn summary(&self) -> String {
        let legs: Vec<String> = self
            .legs
            .iter()
            .map(|l| {
                let flank = |c: Curve| l.curves.iter().find(|f| f.curve == c);
                let (inner, outer) = (flank(Curve::InnerFlank), flank(Curve::OuterFlank));
                let pieces = |f: Option<&CurveFit>| f.map_or(0, |f| f.arcs + f.lines);
                let dev = [inner, outer]
                    .iter()
                    .flatten()
                    .map(|f| f.max_deviation_m)
                    .fold(0.0, f64::max);
                format!(
                    "{} {} + {} arcs, max deviation {:.1} um",
                    l.label(),
                    pieces(inner),
                    pieces(outer),
                    1e6 * dev
                )
            })
            .collect();
        let marked: Vec<String> = self
            .legs
            .iter()
            .filter(|l| !l.verdict.passes())
            .map(|l| {
                format!(
                    "{} ({})",
                    l.label(),
                    l.verdict.lines(DrawingUnits::Mm).join("; ")
                )
            })
            .collect();
        let marked = if marked.is_empty() {
            String::new()
        } else {
            format!("; marked {NOT_FOR_MANUFACTURE}: {}", marked.join("; "))
        };
        format!(
            "cam drawings: {} files; {}{marked}",
            self.files.len(),
            legs.join("; ")
        )
    }
}
