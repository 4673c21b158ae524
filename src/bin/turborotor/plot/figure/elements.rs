//! What a figure is made of: axes and their scales, line and scatter series, colour bar, heat
//! maps, waterfalls, reference lines, annotations, shapes and the legend position.

use super::super::colour::ColourScale;
use super::super::svg::{palette, px, Colour};

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Linear,
    Log10,
}

/// An axis: label, unit (shown as "label [unit]"), scale and an optional fixed range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub label: String,
    pub unit: String,
    pub scale: Scale,
    /// Fixed range; None = fit the data and widen to nice ticks.
    pub range: Option<(f64, f64)>,
}

impl Axis {
    pub fn linear(label: &str, unit: &str) -> Axis {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Linear,
            range: None,
        }
    }
    pub fn log10(label: &str, unit: &str) -> Axis {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Log10,
            range: None,
        }
    }
    pub fn with_range(mut self, lo: f64, hi: f64) -> Axis {
        self.range = Some((lo, hi));
        self
    }
    pub(super) fn title(&self) -> String {
        if self.unit.is_empty() {
            self.label.clone()
        } else {
            format!("{} [{}]", self.label, self.unit)
        }
    }
}

/// Line dash pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

impl Dash {
    pub(super) fn attr(self) -> Option<&'static str> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some("7 4"),
            Dash::Dotted => Some("1.5 3"),
            Dash::DashDot => Some("8 3 1.5 3"),
        }
    }
}

/// Point marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    None,
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
}

/// A series of (x, y) points drawn as a line and/or markers. Points with a non-finite coordinate
/// (or a non-positive one on a log axis) are skipped and break the line.
#[derive(Debug, Clone, PartialEq)]
pub struct LineSeries {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// None = next palette colour.
    pub colour: Option<Colour>,
    /// Line width [px]; 0 = markers only.
    pub width: f64,
    pub dash: Dash,
    pub marker: Marker,
    pub marker_size: f64,
}

impl LineSeries {
    pub fn new(label: &str, x: Vec<f64>, y: Vec<f64>) -> LineSeries {
        LineSeries {
            label: label.to_string(),
            x,
            y,
            colour: None,
            width: 1.8,
            dash: Dash::Solid,
            marker: Marker::None,
            marker_size: 6.0,
        }
    }
    /// Markers only, no connecting line.
    pub fn points(label: &str, x: Vec<f64>, y: Vec<f64>, marker: Marker) -> LineSeries {
        LineSeries {
            width: 0.0,
            marker,
            ..LineSeries::new(label, x, y)
        }
    }
    pub fn colour(mut self, colour: Colour) -> Self {
        self.colour = Some(colour);
        self
    }
    pub fn width(mut self, width: f64) -> Self {
        self.width = width;
        self
    }
    pub fn dash(mut self, dash: Dash) -> Self {
        self.dash = dash;
        self
    }
    pub fn marker(mut self, marker: Marker, size: f64) -> Self {
        self.marker = marker;
        self.marker_size = size;
        self
    }
}

/// Scatter points filled by a colour scale (the figure's colour bar explains it). Points whose
/// colour value is non-finite are skipped.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourScatter {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub values: Vec<f64>,
    pub scale: ColourScale,
    pub marker: Marker,
    pub marker_size: f64,
}

impl ColourScatter {
    pub fn new(
        label: &str,
        x: Vec<f64>,
        y: Vec<f64>,
        values: Vec<f64>,
        scale: ColourScale,
    ) -> ColourScatter {
        ColourScatter {
            label: label.to_string(),
            x,
            y,
            values,
            scale,
            marker: Marker::Circle,
            marker_size: 7.0,
        }
    }
    pub fn marker(mut self, marker: Marker, size: f64) -> Self {
        self.marker = marker;
        self.marker_size = size;
        self
    }
}

/// Colour bar at the right of the plot area.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourBar {
    pub label: String,
    pub unit: String,
    pub scale: ColourScale,
    /// Text marking the part of the bar below the diverging map's centre (e.g. "unstable").
    pub below_centre_note: Option<String>,
}

impl ColourBar {
    pub fn new(label: &str, unit: &str, scale: ColourScale) -> ColourBar {
        ColourBar {
            label: label.to_string(),
            unit: unit.to_string(),
            scale,
            below_centre_note: None,
        }
    }
    pub fn note_below_centre(mut self, note: &str) -> Self {
        self.below_centre_note = Some(note.to_string());
        self
    }
}

/// Cells coloured by amplitude: `values[j][i]` belongs to (x[i], y[j]). Cells span half-way to
/// their neighbours. Non-finite values are left blank.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    pub scale: ColourScale,
}

/// Waterfall: one trace per row, drawn at baseline y = row value, rising by `height_per_unit`
/// (y-axis units per unit of amplitude); nearer (lower) rows hide the ones behind.
#[derive(Debug, Clone, PartialEq)]
pub struct Waterfall {
    pub x: Vec<f64>,
    pub rows: Vec<(f64, Vec<f64>)>,
    pub height_per_unit: f64,
    pub colour: Colour,
}

impl Waterfall {
    /// Height scale chosen so that the largest amplitude rises `spacing_multiple` row spacings.
    pub fn new(x: Vec<f64>, rows: Vec<(f64, Vec<f64>)>, spacing_multiple: f64) -> Waterfall {
        let peak = rows
            .iter()
            .flat_map(|(_, a)| a.iter().copied())
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        let mut ys: Vec<f64> = rows.iter().map(|r| r.0).filter(|y| y.is_finite()).collect();
        ys.sort_by(f64::total_cmp);
        let spacing = if ys.len() > 1 {
            (ys[ys.len() - 1] - ys[0]) / (ys.len() - 1) as f64
        } else {
            1.0
        };
        let height_per_unit = if peak > 0.0 {
            spacing * spacing_multiple / peak
        } else {
            0.0
        };
        Waterfall {
            x,
            rows,
            height_per_unit,
            colour: Colour(20, 60, 120),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    Horizontal,
    Vertical,
}

/// A straight reference line across the plot with its label written next to it.
#[derive(Debug, Clone, PartialEq)]
pub struct RefLine {
    pub orientation: Orientation,
    pub value: f64,
    pub label: String,
    pub colour: Colour,
    pub dash: Dash,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

impl Anchor {
    pub(super) fn attr(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Text at a data position.
#[derive(Debug, Clone, PartialEq)]
pub struct Annotation {
    pub x: f64,
    pub y: f64,
    pub text: String,
    pub anchor: Anchor,
    pub colour: Colour,
    pub font_size: f64,
    /// Pixel offset applied after mapping (dx, dy; dy positive downwards).
    pub offset: (f64, f64),
}

impl Annotation {
    pub fn new(x: f64, y: f64, text: &str) -> Annotation {
        Annotation {
            x,
            y,
            text: text.to_string(),
            anchor: Anchor::Start,
            colour: Colour::DARK_GREY,
            font_size: 11.0,
            offset: (0.0, 0.0),
        }
    }
    pub fn anchor(mut self, anchor: Anchor) -> Self {
        self.anchor = anchor;
        self
    }
    pub fn colour(mut self, colour: Colour) -> Self {
        self.colour = colour;
        self
    }
    pub fn size(mut self, font_size: f64) -> Self {
        self.font_size = font_size;
        self
    }
    pub fn offset(mut self, dx: f64, dy: f64) -> Self {
        self.offset = (dx, dy);
        self
    }
}

/// A filled shape in data coordinates (drawn in insertion order; add backgrounds first).
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    pub points: Vec<(f64, f64)>,
    /// Closed polygon (filled) or open polyline.
    pub closed: bool,
    pub fill: Option<Colour>,
    pub stroke: Option<Colour>,
    pub stroke_width: f64,
}

impl Shape {
    pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64, fill: Colour, stroke: Colour) -> Shape {
        Shape {
            points: vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)],
            closed: true,
            fill: Some(fill),
            stroke: Some(stroke),
            stroke_width: 0.8,
        }
    }
    pub fn polygon(points: Vec<(f64, f64)>, fill: Colour, stroke: Colour) -> Shape {
        Shape {
            points,
            closed: true,
            fill: Some(fill),
            stroke: Some(stroke),
            stroke_width: 0.8,
        }
    }
    pub fn polyline(points: Vec<(f64, f64)>, stroke: Colour, width: f64) -> Shape {
        Shape {
            points,
            closed: false,
            fill: None,
            stroke: Some(stroke),
            stroke_width: width,
        }
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    TopRight,
    TopLeft,
    BottomRight,
    BottomLeft,
    /// Outside the plot area, at its right.
    Outside,
    Hidden,
}
