//! The check record: what a check is (value, limit, sense, margin), why one was not evaluated, a
//! list of them.

use serde::Serialize;

/// Which way a check goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sense {
    /// Pass when value <= limit (a demand against a capacity).
    AtMost,
    /// Pass when value >= limit (a size against a least size).
    AtLeast,
}

/// Where in the cycle, or in which position, a check's value occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Location {
    /// A phase of the gait cycle.
    StrideFraction {
        /// Stride fraction t in [0, 1] (0 = heel strike).
        stride_fraction: f64,
        /// Time since heel strike, in seconds.
        time_s: f64,
    },
    /// A position of the foot-release crank-slider.
    CrankAngle {
        /// Crank (worm wheel) angle, in radians, measured as in `FootReleaseGeometry`.
        crank_angle_rad: f64,
        /// Retraction of the lower plate from the extended position, in metres.
        retraction_m: f64,
    },
    /// A time within the release motion.
    ReleaseTime {
        /// Time since the start of the retraction, in seconds.
        time_s: f64,
        /// Retraction of the lower plate at that time, in metres.
        retraction_m: f64,
    },
    /// A quantity of the whole cycle (an RMS, a life, a least size over all phases).
    WholeCycle,
    /// A single static load case with no position.
    Static,
}

impl Location {
    /// A phase of the gait cycle.
    pub fn stride(stride_fraction: f64, time_s: f64) -> Self {
        Self::StrideFraction {
            stride_fraction,
            time_s,
        }
    }
}

/// One check: {id, value, limit, unit, margin, safety factor, pass, method, location}.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Stable identifier, dotted (`contact.inner_flank`, `worm.foot_release.momentary_overload`).
    pub id: String,
    /// One line saying what is compared.
    pub description: String,
    /// The demand or size found, in `unit`.
    pub value: f64,
    /// The capacity or least size, in `unit`.
    pub limit: f64,
    /// SI unit of `value` and `limit` ("N", "Pa", "N*m", "m", "rad/s", "W", "1" for ratios, "h").
    pub unit: String,
    /// Which way the comparison goes.
    pub sense: Sense,
    /// Margin as a fraction of the limit (see the module doc); negative when the check fails. `None`
    /// (null in the JSON) when undefined: a limit of zero has no relative margin.
    pub margin: Option<f64>,
    /// Safety factor (see the module doc); `None` when undefined (zero demand).
    pub safety_factor: Option<f64>,
    /// Whether the check passes.
    pub pass: bool,
    /// The formula or standard followed, with its source.
    pub method: String,
    /// Where in the cycle (or stroke) the value occurs.
    pub location: Location,
    /// Anything the reader must know to trust the number (assumptions, envelopes, clamped tables).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The catalog figures the check rests on that are assumed or estimated rather than published (the
    /// catalog entry's `assumed` field); empty, and absent from the JSON, when every figure is published.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub assumed: Vec<String>,
}

impl Check {
    /// The margin in per cent, where it is defined: `None` for a limit of zero (a relative margin of a
    /// zero limit is not a number), which every table shows as "-".
    pub fn margin_percent(&self) -> Option<f64> {
        self.margin.map(|m| 100.0 * m)
    }

    /// A demand `value` against a capacity `limit`: pass when value <= limit.
    pub fn at_most(id: impl Into<String>, value: f64, limit: f64, unit: &str) -> Self {
        Self::new(id.into(), value, limit, unit, Sense::AtMost)
    }

    /// A size `value` against a least size `limit`: pass when value >= limit.
    pub fn at_least(id: impl Into<String>, value: f64, limit: f64, unit: &str) -> Self {
        Self::new(id.into(), value, limit, unit, Sense::AtLeast)
    }

    fn new(id: String, value: f64, limit: f64, unit: &str, sense: Sense) -> Self {
        let (margin, safety_factor, pass) = match sense {
            Sense::AtMost => (
                (limit - value) / limit,
                (value != 0.0).then(|| limit / value),
                value <= limit,
            ),
            Sense::AtLeast => (
                (value - limit) / limit,
                (limit != 0.0).then(|| value / limit),
                value >= limit,
            ),
        };
        let margin = Some(margin).filter(|m| m.is_finite());
        Self {
            id,
            description: String::new(),
            value,
            limit,
            unit: unit.to_string(),
            sense,
            margin,
            safety_factor,
            pass,
            method: String::new(),
            location: Location::WholeCycle,
            note: None,
            assumed: Vec::new(),
        }
    }

    /// Names the assumed catalog figures the check rests on (see [`Check::assumed`]).
    pub fn assumed_figures(mut self, figures: Vec<String>) -> Self {
        self.assumed = figures;
        self
    }

    /// Sets the description.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// Sets the formula or standard.
    pub fn method(mut self, method: impl Into<String>) -> Self {
        self.method = method.into();
        self
    }

    /// Sets where the value occurs.
    pub fn at(mut self, location: Location) -> Self {
        self.location = location;
        self
    }

    /// Adds a note (appended to any existing note).
    pub fn note(mut self, note: impl Into<String>) -> Self {
        let note = note.into();
        self.note = Some(match self.note.take() {
            Some(old) => format!("{old}; {note}"),
            None => note,
        });
        self
    }
}

/// A check that was not evaluated, and why (method outside its validity range, data missing).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NotEvaluated {
    /// The id the check would have had.
    pub id: String,
    /// Why it was not evaluated, in words a designer can act on.
    pub reason: String,
}

impl NotEvaluated {
    /// A check not evaluated, with its reason.
    pub fn new(id: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            id: id.into(),
            reason: reason.into(),
        }
    }
}

/// Checks and skipped checks collected by one part of the strength analysis.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct CheckList {
    /// The checks evaluated.
    pub checks: Vec<Check>,
    /// The checks not evaluated, with reasons.
    pub not_evaluated: Vec<NotEvaluated>,
}

impl CheckList {
    /// Adds a check.
    pub fn push(&mut self, check: Check) {
        self.checks.push(check);
    }

    /// Records a check not evaluated.
    pub fn skip(&mut self, id: impl Into<String>, reason: impl Into<String>) {
        self.not_evaluated.push(NotEvaluated::new(id, reason));
    }

    /// Moves everything from `other` into `self`.
    pub fn append(&mut self, mut other: CheckList) {
        self.checks.append(&mut other.checks);
        self.not_evaluated.append(&mut other.not_evaluated);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_most_margin_and_safety_factor() {
        // 112 N on a 100 N capacity fails by 12 %: margin -0.12, safety factor 100/112.
        let c = Check::at_most("x", 112.0, 100.0, "N");
        assert!(!c.pass);
        assert!((c.margin.unwrap() + 0.12).abs() < 1e-15);
        assert!((c.safety_factor.unwrap() - 100.0 / 112.0).abs() < 1e-15);
        let ok = Check::at_most("x", 40.0, 100.0, "N");
        assert!(ok.pass && (ok.margin.unwrap() - 0.6).abs() < 1e-15);
        assert!((ok.safety_factor.unwrap() - 2.5).abs() < 1e-15);
        assert_eq!(Check::at_most("x", 0.0, 1.0, "N").safety_factor, None);
        assert!(Check::at_most("x", 1.0, 1.0, "N").pass);
    }

    #[test]
    fn a_zero_limit_has_no_margin() {
        // 3 N against a zero capacity fails, with no relative margin to show and no safety factor
        // beyond 0; a zero demand against zero passes, likewise without a margin.
        let c = Check::at_most("x", 3.0, 0.0, "N");
        assert!(!c.pass && c.margin_percent().is_none());
        let z = Check::at_most("x", 0.0, 0.0, "N");
        assert!(z.pass && z.margin_percent().is_none());
        assert_eq!(
            Check::at_most("x", 112.0, 100.0, "N").margin_percent(),
            Some(100.0 * (100.0 - 112.0) / 100.0)
        );
        assert!(
            !super::super::text::check_table_text(&[c]).contains("NaN")
                && !super::super::text::check_table_text(&[z]).contains("inf")
        );
    }

    #[test]
    fn at_least_margin_and_safety_factor() {
        let c = Check::at_least("d", 0.018, 0.015, "m");
        assert!(c.pass);
        assert!((c.margin.unwrap() - 0.2).abs() < 1e-12);
        assert!((c.safety_factor.unwrap() - 1.2).abs() < 1e-12);
        assert!(!Check::at_least("d", 0.01, 0.015, "m").pass);
    }

    #[test]
    fn notes_accumulate_and_serialise() {
        let c = Check::at_most("x", 1.0, 2.0, "N")
            .note("a")
            .note("b")
            .at(Location::stride(0.5, 0.55));
        assert_eq!(c.note.as_deref(), Some("a; b"));
        let json = serde_json::to_value(&c).unwrap();
        assert_eq!(json["location"]["kind"], "stride-fraction");
        assert_eq!(json["sense"], "at-most");
        assert_eq!(json["pass"], true);
    }
}
