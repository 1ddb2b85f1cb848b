//! The drawing as SVG, with the `svg` crate: true scale (width and height in mm or in, the viewBox in
//! drawing units, so one user unit is one millimetre or one inch), one group per layer (`id` = layer
//! name, also an Inkscape layer), y up as in the drawing (coordinates are written with y negated; the
//! view is not mirrored).
//!
//! Coordinates are formatted by gaitcam (fixed decimals: 0.1 um in mm, 0.01 um in inches) rather than
//! through the crate's f32 numbers, so the file keeps the drawing's precision.

use super::biarc::Segment;
use super::drawing::{Drawing, Entity, Layer, LinePattern};
use crate::core::scalar::V2;
use std::f64::consts::PI;
use std::fmt::Write;
use svg::node::element::{Circle, Group, Line, Path, Polygon, Text as TextElement, Title};
use svg::Document;

/// Margin around the drawing, metres.
const MARGIN_M: f64 = 5e-3;

/// Stroke width of machined contours (ISO 128 wide line, 0.5 mm) and of everything else (0.25 mm), metres.
const WIDE_LINE_M: f64 = 0.5e-3;
/// Narrow line, metres.
const NARROW_LINE_M: f64 = 0.25e-3;

/// Cap height / font size of the usual sans-serif fonts (DejaVu Sans 0.73, Helvetica 0.72): the SVG font
/// size that gives the drawing's cap height, as DXF text heights are.
const CAP_HEIGHT_PER_EM: f64 = 0.72;

/// Dash patterns, metres (as in the DXF line types).
const DASHED_M: [f64; 2] = [6.0e-3, 2.0e-3];
const CENTER_M: [f64; 4] = [12.0e-3, 2.0e-3, 2.0e-3, 2.0e-3];

/// Number formatting for one unit system.
struct Fmt {
    decimals: usize,
}

impl Fmt {
    fn n(&self, v: f64) -> String {
        let s = format!("{:.*}", self.decimals, v);
        // "-0.0000" is "0.0000".
        if s.trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            s.trim_start_matches('-').to_string()
        } else {
            s
        }
    }
    /// x and y of a drawing point in SVG coordinates (y down).
    fn xy(&self, p: V2) -> (String, String) {
        (self.n(p[0]), self.n(-p[1]))
    }
}

/// The SVG document of a drawing.
pub fn svg_string(drawing: &Drawing, title: &str) -> String {
    let units = drawing.units;
    let k = units.per_metre();
    let f = Fmt {
        decimals: units.decimals() + 2,
    };
    let [lo, hi] = drawing
        .extents(&Layer::ALL)
        .unwrap_or([V2::zeros(), V2::zeros()]);
    let m = MARGIN_M * k;
    let (x0, y0) = (lo[0] - m, -(hi[1] + m));
    let (w, h) = (hi[0] - lo[0] + 2.0 * m, hi[1] - lo[1] + 2.0 * m);
    let u = units.name();
    let mut doc = Document::new()
        .set("width", format!("{}{u}", f.n(w)))
        .set("height", format!("{}{u}", f.n(h)))
        .set(
            "viewBox",
            format!("{} {} {} {}", f.n(x0), f.n(y0), f.n(w), f.n(h)),
        )
        .set(
            "xmlns:inkscape",
            "http://www.inkscape.org/namespaces/inkscape",
        )
        .add(Title::new(title));
    for layer in Layer::ALL {
        let style = layer.style();
        let width = if matches!(layer, Layer::Groove | Layer::Outline | Layer::Bore) {
            WIDE_LINE_M
        } else {
            NARROW_LINE_M
        };
        let mut g = Group::new()
            .set("id", layer.name())
            .set("inkscape:groupmode", "layer")
            .set("inkscape:label", layer.name())
            .set("fill", "none")
            .set("stroke", style.svg_color)
            .set("stroke-width", f.n(width * k))
            .set("stroke-linecap", "round")
            .set("stroke-linejoin", "round");
        let dashes: &[f64] = match style.pattern {
            LinePattern::Continuous => &[],
            LinePattern::Dashed => &DASHED_M,
            LinePattern::Center => &CENTER_M,
        };
        if !dashes.is_empty() {
            g = g.set(
                "stroke-dasharray",
                dashes
                    .iter()
                    .map(|d| f.n(d * k))
                    .collect::<Vec<_>>()
                    .join(" "),
            );
        }
        let mut any = false;
        for e in drawing.on(layer) {
            g = add_entity(g, e, &f, style.svg_color);
            any = true;
        }
        if any {
            doc = doc.add(g);
        }
    }
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&doc.to_string());
    s.push('\n');
    s
}

/// SVG path data of a chain of segments, from the first start point.
fn path_data(segs: &[Segment], f: &Fmt, closed: bool) -> String {
    let mut d = String::new();
    if let Some(first) = segs.first() {
        let (x, y) = f.xy(first.start());
        let _ = write!(d, "M{x} {y}");
    }
    for s in segs {
        let (x, y) = f.xy(s.end());
        match *s {
            Segment::Line { .. } => {
                let _ = write!(d, " L{x} {y}");
            }
            Segment::Arc {
                radius, sweep_rad, ..
            } => {
                // y is flipped: a counter-clockwise arc in the drawing is sweep-flag 0 in SVG.
                let large = u8::from(sweep_rad.abs() > PI);
                let sweep = u8::from(sweep_rad < 0.0);
                let r = f.n(radius);
                let _ = write!(d, " A{r} {r} 0 {large} {sweep} {x} {y}");
            }
        }
    }
    if closed {
        d.push_str(" Z");
    }
    d
}

fn add_entity(g: Group, e: &Entity, f: &Fmt, color: &str) -> Group {
    match e {
        Entity::Line { a, b } => {
            let ((x1, y1), (x2, y2)) = (f.xy(*a), f.xy(*b));
            g.add(
                Line::new()
                    .set("x1", x1)
                    .set("y1", y1)
                    .set("x2", x2)
                    .set("y2", y2),
            )
        }
        Entity::Arc(s) => g.add(Path::new().set("d", path_data(std::slice::from_ref(s), f, false))),
        Entity::Circle { center, radius } => {
            let (cx, cy) = f.xy(*center);
            g.add(
                Circle::new()
                    .set("cx", cx)
                    .set("cy", cy)
                    .set("r", f.n(*radius)),
            )
        }
        Entity::Contour(segs) => g.add(Path::new().set("d", path_data(segs, f, true))),
        Entity::Triangle(p) => {
            let pts: Vec<String> = p
                .iter()
                .map(|q| {
                    let (x, y) = f.xy(*q);
                    format!("{x},{y}")
                })
                .collect();
            g.add(
                Polygon::new()
                    .set("points", pts.join(" "))
                    .set("fill", color)
                    .set("stroke", "none"),
            )
        }
        Entity::Text {
            at,
            height,
            rotation_rad,
            text,
        } => {
            let (x, y) = f.xy(*at);
            let mut t = TextElement::new(text.clone())
                .set("x", x.clone())
                .set("y", y.clone())
                .set("font-size", f.n(*height / CAP_HEIGHT_PER_EM))
                .set("font-family", "sans-serif")
                .set("xml:space", "preserve")
                .set("fill", color)
                .set("stroke", "none");
            if *rotation_rad != 0.0 {
                // Counter-clockwise in the drawing is a negative SVG rotation (y down).
                let deg = format!("{:.4}", -rotation_rad.to_degrees());
                t = t.set("transform", format!("rotate({deg} {x} {y})"));
            }
            g.add(t)
        }
    }
}
