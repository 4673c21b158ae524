//! Mode-shape plot: the shaft outline to scale in light grey (sections as rectangles from their
//! axial ranges and diameters), disks as dark bars at their stations, bearings as triangles on a
//! hatched ground, and the normalised deflected shapes drawn over it.

use std::path::Path;

use super::figure::{
    Anchor, Annotation, Axis, Dash, Figure, LegendPosition, LineSeries, Marker, Shape,
};
use super::output::PlotError;
use super::svg::Colour;
use turborotor::model::RotorModel;

/// Unit of the axial-position axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LengthUnit {
    Millimetre,
    Inch,
}

impl LengthUnit {
    fn per_metre(self) -> f64 {
        match self {
            LengthUnit::Millimetre => 1000.0,
            LengthUnit::Inch => 1.0 / 0.0254,
        }
    }
    fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Millimetre => "mm",
            LengthUnit::Inch => "in",
        }
    }
}

/// One shaft section of the outline [m].
#[derive(Debug, Clone, PartialEq)]
pub struct SectionOutline {
    pub z_start: f64,
    pub z_end: f64,
    pub outer_diameter: f64,
    pub inner_diameter: f64,
}

/// The geometry a mode-shape plot draws under the shapes, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorOutline {
    pub sections: Vec<SectionOutline>,
    /// (name, z)
    pub disks: Vec<(String, f64)>,
    /// (name, z)
    pub bearings: Vec<(String, f64)>,
}

impl RotorOutline {
    pub fn from_model(model: &RotorModel) -> RotorOutline {
        let mut z = 0.0;
        let mut sections = Vec::with_capacity(model.shaft.len());
        for s in &model.shaft {
            sections.push(SectionOutline {
                z_start: z,
                z_end: z + s.length,
                outer_diameter: s.outer_diameter,
                inner_diameter: s.inner_diameter,
            });
            z += s.length;
        }
        RotorOutline {
            sections,
            disks: model.disks.iter().map(|d| (d.name.clone(), d.z)).collect(),
            bearings: model
                .bearings
                .iter()
                .map(|b| (b.name.clone(), b.z))
                .collect(),
        }
    }

    fn length(&self) -> f64 {
        self.sections.iter().map(|s| s.z_end).fold(0.0, f64::max)
    }

    fn max_radius(&self) -> f64 {
        self.sections
            .iter()
            .map(|s| s.outer_diameter / 2.0)
            .filter(|r| r.is_finite())
            .fold(0.0, f64::max)
    }

    /// Outer radius of the shaft at z (largest of the sections touching z).
    fn radius_at(&self, z: f64) -> f64 {
        let tol = 1e-9 + 1e-6 * self.length();
        self.sections
            .iter()
            .filter(|s| z >= s.z_start - tol && z <= s.z_end + tol)
            .map(|s| s.outer_diameter / 2.0)
            .fold(0.0, f64::max)
    }
}

/// A deflected shape: axial positions [m] and amplitudes (any scale; normalised when drawn).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    pub label: String,
    pub z: Vec<f64>,
    pub amplitude: Vec<f64>,
}

/// Builder for a mode-shape figure.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShapePlot {
    pub title: String,
    pub subtitle: String,
    pub outline: RotorOutline,
    pub unit: LengthUnit,
    pub shapes: Vec<ModeShape>,
}

/// Half-height of the tallest shaft section on the normalised amplitude axis.
const SHAFT_HALF_HEIGHT: f64 = 0.32;

impl ModeShapePlot {
    pub fn new(title: &str, outline: RotorOutline) -> ModeShapePlot {
        ModeShapePlot {
            title: title.to_string(),
            subtitle: String::new(),
            outline,
            unit: LengthUnit::Millimetre,
            shapes: Vec::new(),
        }
    }

    pub fn subtitle(mut self, text: &str) -> Self {
        self.subtitle = text.to_string();
        self
    }

    pub fn unit(mut self, unit: LengthUnit) -> Self {
        self.unit = unit;
        self
    }

    pub fn add_shape(&mut self, label: &str, z: Vec<f64>, amplitude: Vec<f64>) {
        self.shapes.push(ModeShape {
            label: label.to_string(),
            z,
            amplitude,
        });
    }

    /// The figure: outline behind, shapes scaled so each one's largest |amplitude| is 1.
    pub fn to_figure(&self) -> Figure {
        let scale = self.unit.per_metre();
        let length = self.outline.length();
        let x_axis = Axis::linear("Axial position z", self.unit.symbol())
            .with_range(0.0 - 0.03 * length * scale, length * scale * 1.03);
        let y_axis = Axis::linear("Normalised deflection", "-").with_range(-1.35, 1.35);
        let mut fig = Figure::new(&self.title, x_axis, y_axis)
            .size(900.0, 520.0)
            .subtitle(&self.subtitle)
            .legend(LegendPosition::Outside);
        if length > 0.0 {
            self.draw_outline(&mut fig, scale, length);
        }
        fig.hline(0.0, "", Colour::GREY, Dash::Dashed);
        let markers = [
            Marker::Circle,
            Marker::Square,
            Marker::Triangle,
            Marker::Diamond,
        ];
        for (i, shape) in self.shapes.iter().enumerate() {
            let peak = shape
                .amplitude
                .iter()
                .copied()
                .filter(|a| a.is_finite())
                .fold(0.0, |m: f64, a| m.max(a.abs()));
            let norm = if peak > 0.0 { 1.0 / peak } else { 1.0 };
            let x: Vec<f64> = shape.z.iter().map(|z| z * scale).collect();
            let y: Vec<f64> = shape.amplitude.iter().map(|a| a * norm).collect();
            // Markers only on coarse shapes, where they show the stations without clutter.
            let marker = if x.len() <= 60 {
                markers[i % markers.len()]
            } else {
                Marker::None
            };
            fig.line(
                LineSeries::new(&shape.label, x, y)
                    .width(2.0)
                    .marker(marker, 4.5),
            );
        }
        fig
    }

    fn draw_outline(&self, fig: &mut Figure, scale: f64, length: f64) {
        let r_max = self.outline.max_radius();
        let k = if r_max > 0.0 {
            SHAFT_HALF_HEIGHT / r_max
        } else {
            0.0
        };
        let shaft_fill = Colour(225, 225, 225);
        let shaft_edge = Colour(170, 170, 170);
        for s in &self.outline.sections {
            let (x0, x1) = (s.z_start * scale, s.z_end * scale);
            let r = s.outer_diameter / 2.0 * k;
            fig.shape(Shape::rect(x0, -r, x1, r, shaft_fill, shaft_edge));
            if s.inner_diameter > 0.0 {
                let ri = s.inner_diameter / 2.0 * k;
                fig.shape(Shape::rect(
                    x0,
                    -ri,
                    x1,
                    ri,
                    Colour(245, 245, 245),
                    shaft_edge,
                ));
            }
        }
        let disk_half_width = 0.006 * length * scale;
        for (i, (name, z)) in self.outline.disks.iter().enumerate() {
            let x = z * scale;
            fig.shape(Shape::rect(
                x - disk_half_width,
                -0.62,
                x + disk_half_width,
                0.62,
                Colour(150, 150, 150),
                Colour(110, 110, 110),
            ));
            // Alternate label heights so neighbouring disks stay readable.
            let y = if i % 2 == 0 { 1.18 } else { 1.04 };
            fig.annotate(
                Annotation::new(x, y, name)
                    .anchor(Anchor::Middle)
                    .size(10.0)
                    .colour(Colour(90, 90, 90)),
            );
        }
        let tri_half_width = 0.018 * length * scale;
        for (name, z) in &self.outline.bearings {
            let x = z * scale;
            let apex = -self.outline.radius_at(*z) * k;
            let base = apex - 0.2;
            let edge = Colour(60, 60, 60);
            fig.shape(Shape::polygon(
                vec![
                    (x, apex),
                    (x + tri_half_width, base),
                    (x - tri_half_width, base),
                ],
                Colour(190, 190, 190),
                edge,
            ));
            let ground = 1.6 * tri_half_width;
            fig.shape(Shape::polyline(
                vec![(x - ground, base), (x + ground, base)],
                edge,
                1.2,
            ));
            // Hatching under the ground line.
            let n = 6;
            for h in 0..n {
                let xa = x - ground + (h as f64 + 0.5) * 2.0 * ground / n as f64;
                fig.shape(Shape::polyline(
                    vec![
                        (xa, base),
                        (xa - 0.35 * ground / n as f64 * 2.0, base - 0.06),
                    ],
                    edge,
                    0.8,
                ));
            }
            fig.annotate(
                Annotation::new(x, base - 0.06, name)
                    .anchor(Anchor::Middle)
                    .size(10.0)
                    .colour(Colour(90, 90, 90))
                    .offset(0.0, 12.0),
            );
        }
    }

    pub fn to_svg(&self) -> String {
        self.to_figure().to_svg()
    }

    pub fn save(&self, path: &Path) -> Result<(), PlotError> {
        self.to_figure().save(path)
    }
}
