//! A format-neutral 2-D drawing: named layers and a few entity kinds (line, arc, circle, closed contour
//! of arcs and lines, filled triangle, single-line text), in drawing units (mm or in), y up, the cam seen
//! from the side the synthesis looks at it (never mirrored). The DXF and SVG writers translate it
//! entity for entity, so both files carry the same geometry.

use super::biarc::Segment;
use super::DrawingUnits;
use crate::core::scalar::V2;
use serde::Serialize;

/// The drawing's layers. Names are upper case, with no spaces, as CAD/CAM layer filters expect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub enum Layer {
    /// Both groove flanks: the machined contours (closed chains of arcs and lines).
    Groove,
    /// The cam blank's outer circle (machined).
    Outline,
    /// The bore with its keyway (machined).
    Bore,
    /// The pitch curve (the roller centre's path): construction geometry, not machined.
    Pitch,
    /// Centre lines and the centre mark.
    Center,
    /// Heel-strike mark, direction of rotation, title block.
    Annotation,
    /// Dimensions, drawn as lines, arrowheads and text.
    Dimension,
    /// The "NOT FOR MANUFACTURE" note of a cam that fails a check (`export::marks`); only on a marked
    /// drawing, which alone lists the layer.
    Notes,
}

/// A layer's colour as an AutoCAD Color Index and as an SVG colour, and its line pattern.
#[derive(Debug, Clone, Copy)]
pub struct LayerStyle {
    /// AutoCAD Color Index (7 = white on a dark background, black on paper).
    pub aci: u8,
    /// SVG stroke/fill colour.
    pub svg_color: &'static str,
    /// Line pattern.
    pub pattern: LinePattern,
}

/// Line pattern of a layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinePattern {
    /// Solid.
    Continuous,
    /// Dashes (construction geometry).
    Dashed,
    /// Long dash, short dash (centre lines).
    Center,
}

impl Layer {
    /// Every layer, in drawing order (the notes last, on top).
    pub const ALL: [Layer; 8] = [
        Layer::Outline,
        Layer::Groove,
        Layer::Bore,
        Layer::Pitch,
        Layer::Center,
        Layer::Annotation,
        Layer::Dimension,
        Layer::Notes,
    ];

    /// True for the layers every drawing lists, used or not; the notes layer is listed only where a
    /// drawing has a note, so that a passing cam's drawing is as it always was.
    pub fn always_listed(self) -> bool {
        self != Layer::Notes
    }

    /// The layer's name in the files.
    pub fn name(self) -> &'static str {
        match self {
            Layer::Groove => "CAM-GROOVE",
            Layer::Outline => "CAM-OUTLINE",
            Layer::Bore => "CAM-BORE",
            Layer::Pitch => "PITCH",
            Layer::Center => "CENTER",
            Layer::Annotation => "ANNOTATION",
            Layer::Dimension => "DIMENSION",
            Layer::Notes => "NOTES",
        }
    }

    /// What the layer holds, in words (docs/export.md has the same table).
    pub fn description(self) -> &'static str {
        match self {
            Layer::Groove => "groove flanks, inner and outer: machined contours",
            Layer::Outline => "cam blank outer circle: machined",
            Layer::Bore => "bore and keyway: machined",
            Layer::Pitch => "pitch curve (roller centre path): construction, not machined",
            Layer::Center => "centre lines and centre mark",
            Layer::Annotation => "heel-strike mark, direction of rotation, title block",
            Layer::Dimension => "dimensions (lines, arrowheads, text)",
            Layer::Notes => {
                "NOT FOR MANUFACTURE note naming the failed checks (a failing cam only)"
            }
        }
    }

    /// Colour and line pattern.
    pub fn style(self) -> LayerStyle {
        let (aci, svg_color, pattern) = match self {
            Layer::Groove | Layer::Outline | Layer::Bore => (7, "#000000", LinePattern::Continuous),
            Layer::Pitch => (3, "#008000", LinePattern::Dashed),
            Layer::Center => (1, "#c00000", LinePattern::Center),
            // ACI 30 (orange) reads on the black model space of most CAD programs and on white paper;
            // ACI 5 (dark blue) all but vanished on black.
            Layer::Annotation => (30, "#0000c0", LinePattern::Continuous),
            Layer::Dimension => (6, "#a000a0", LinePattern::Continuous),
            // Red in both files: a warning, not geometry.
            Layer::Notes => (1, "#d00000", LinePattern::Continuous),
        };
        LayerStyle {
            aci,
            svg_color,
            pattern,
        }
    }
}

/// One entity, in drawing units.
#[derive(Debug, Clone, PartialEq)]
pub enum Entity {
    /// A straight line.
    Line {
        /// Start.
        a: V2,
        /// End.
        b: V2,
    },
    /// An open circular arc (a single piece, e.g. the rotation arrow's shaft).
    Arc(Segment),
    /// A full circle.
    Circle {
        /// Centre.
        center: V2,
        /// Radius.
        radius: f64,
    },
    /// A closed contour of arcs and lines (a groove flank, the keyed bore, the pitch curve).
    Contour(Vec<Segment>),
    /// A filled triangle (an arrowhead).
    Triangle([V2; 3]),
    /// Single-line text, left-aligned at its insertion point (baseline start).
    Text {
        /// Insertion point.
        at: V2,
        /// Cap height (DXF text height).
        height: f64,
        /// Rotation about the insertion point, rad counter-clockwise.
        rotation_rad: f64,
        /// The text; a diameter is written as "Ø" (the DXF writer turns it into %%c).
        text: String,
    },
}

/// A drawing: units and entities on layers.
#[derive(Debug, Clone)]
pub struct Drawing {
    /// The drawing's units.
    pub units: DrawingUnits,
    /// Entities with their layers, in drawing order.
    pub entities: Vec<(Layer, Entity)>,
}

impl Drawing {
    /// An empty drawing.
    pub fn new(units: DrawingUnits) -> Self {
        Drawing {
            units,
            entities: Vec::new(),
        }
    }

    /// Adds an entity given in metres, converting it to drawing units.
    pub fn add_si(&mut self, layer: Layer, entity: Entity) {
        let k = self.units.per_metre();
        let e = match entity {
            Entity::Line { a, b } => Entity::Line { a: a * k, b: b * k },
            Entity::Arc(s) => Entity::Arc(s.scaled(k)),
            Entity::Circle { center, radius } => Entity::Circle {
                center: center * k,
                radius: radius * k,
            },
            Entity::Contour(segs) => Entity::Contour(segs.iter().map(|s| s.scaled(k)).collect()),
            Entity::Triangle(p) => Entity::Triangle(p.map(|q| q * k)),
            Entity::Text {
                at,
                height,
                rotation_rad,
                text,
            } => Entity::Text {
                at: at * k,
                height: height * k,
                rotation_rad,
                text,
            },
        };
        self.entities.push((layer, e));
    }

    /// The entities of one layer.
    pub fn on(&self, layer: Layer) -> impl Iterator<Item = &Entity> {
        self.entities
            .iter()
            .filter(move |(l, _)| *l == layer)
            .map(|(_, e)| e)
    }

    /// Bounding box [min, max] of the entities of the given layers (text by its insertion point and an
    /// estimated width), in drawing units; `None` when they hold nothing.
    pub fn extents(&self, layers: &[Layer]) -> Option<[V2; 2]> {
        let mut lo = V2::repeat(f64::INFINITY);
        let mut hi = V2::repeat(f64::NEG_INFINITY);
        let mut add = |p: V2| {
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        };
        for (l, e) in &self.entities {
            if !layers.contains(l) {
                continue;
            }
            match e {
                Entity::Line { a, b } => {
                    add(*a);
                    add(*b);
                }
                Entity::Arc(s) => segment_box(s, &mut add),
                Entity::Circle { center, radius } => {
                    add(center - V2::repeat(*radius));
                    add(center + V2::repeat(*radius));
                }
                Entity::Contour(segs) => segs.iter().for_each(|s| segment_box(s, &mut add)),
                Entity::Triangle(p) => p.iter().for_each(|q| add(*q)),
                Entity::Text {
                    at,
                    height,
                    rotation_rad,
                    text,
                } => {
                    let dir = V2::new(rotation_rad.cos(), rotation_rad.sin());
                    let up = V2::new(-dir[1], dir[0]);
                    let width = text_width(text, *height);
                    add(*at);
                    add(at + dir * width);
                    add(at + up * *height);
                    add(at + dir * width + up * *height);
                }
            }
        }
        lo[0].is_finite().then_some([lo, hi])
    }
}

/// An estimate of a single-line text's width: 0.85 cap heights per character (sans-serif fonts average
/// about 0.6 em per character with caps 0.72 em high; CAD stroke fonts are similar), enough to lay out
/// marks and the title block and to size the sheet.
pub fn text_width(text: &str, height: f64) -> f64 {
    const WIDTH_PER_HEIGHT: f64 = 0.85;
    WIDTH_PER_HEIGHT * height * text.chars().count() as f64
}

/// Adds a segment's bounding box: its end points and the axis extremes its sweep passes.
fn segment_box(s: &Segment, add: &mut dyn FnMut(V2)) {
    add(s.start());
    add(s.end());
    if let Segment::Arc {
        center,
        radius,
        start_rad,
        sweep_rad,
    } = *s
    {
        for k in 0..4 {
            let ang = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let along = ((ang - start_rad) * sweep_rad.signum()).rem_euclid(std::f64::consts::TAU);
            if along <= sweep_rad.abs() {
                add(center + V2::new(ang.cos(), ang.sin()) * radius);
            }
        }
    }
}
