//! A 2-D figure: axes with nice ticks (linear or log10), grid, labels with units, title, legend,
//! line and marker series, colour-coded scatter with a colour bar, heat maps, waterfalls,
//! reference lines, text annotations and shapes in data coordinates. Renders to SVG text.

use std::fmt::Write as _;
use std::path::Path;

use super::colour::ColourScale;
use super::output::{write_figure, PlotError};
use super::svg::{element, escape, palette, px, Colour};
use super::ticks::{decade_exponent, format_linear, inner_linear, log_ticks, loose_linear};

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
    fn title(&self) -> String {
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
    fn attr(self) -> Option<&'static str> {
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
    fn attr(self) -> &'static str {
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

#[derive(Debug, Clone, PartialEq)]
enum Item {
    Line(LineSeries),
    ColourScatter(ColourScatter),
    HeatMap(HeatMap),
    Waterfall(Waterfall),
    RefLine(RefLine),
    Annotation(Annotation),
    Shape(Shape),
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

/// A figure. Build it, then `to_svg()` or `save(path)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    pub subtitle: String,
    pub width: f64,
    pub height: f64,
    pub x_axis: Axis,
    pub y_axis: Axis,
    pub legend: LegendPosition,
    pub colour_bar: Option<ColourBar>,
    pub grid: bool,
    items: Vec<Item>,
    auto_colours: usize,
}

pub(crate) const FONT: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
const TICK_FONT: f64 = 12.0;
const LABEL_FONT: f64 = 14.0;
const LEGEND_FONT: f64 = 12.0;

/// Rough rendered width of text in a sans-serif font (no font metrics available here).
fn text_width(text: &str, font_size: f64) -> f64 {
    text.chars().count() as f64 * font_size * 0.58
}

/// An axis resolved against the data: range, ticks and the value -> [0, 1] map.
struct ResolvedAxis {
    scale: Scale,
    lo: f64,
    hi: f64,
    /// (value, label, is a power of ten written as 10^n)
    major: Vec<(f64, String, Option<i32>)>,
    minor: Vec<f64>,
}

impl ResolvedAxis {
    fn new(axis: &Axis, data: &Extent) -> ResolvedAxis {
        match axis.scale {
            Scale::Linear => {
                let ticks = match axis.range {
                    Some((a, b)) => inner_linear(a, b, 6),
                    None => loose_linear(data.lo, data.hi, 6),
                };
                let major = ticks
                    .values
                    .iter()
                    .map(|&v| (v, format_linear(v, ticks.step), None))
                    .collect();
                ResolvedAxis {
                    scale: Scale::Linear,
                    lo: ticks.min,
                    hi: ticks.max,
                    major,
                    minor: Vec::new(),
                }
            }
            Scale::Log10 => {
                let ticks = match axis.range {
                    Some((a, b)) => log_ticks(a, b, false),
                    None => log_ticks(data.lo_positive, data.hi, true),
                };
                let decades = (ticks.max / ticks.min).log10();
                // Label every decade up to 8 decades, then every other one.
                let stride = if decades > 8.0 { 2 } else { 1 };
                let major = ticks
                    .major
                    .iter()
                    .filter(|&&v| decade_exponent(v) % stride == 0)
                    .map(|&v| (v, "10".to_string(), Some(decade_exponent(v))))
                    .collect();
                ResolvedAxis {
                    scale: Scale::Log10,
                    lo: ticks.min,
                    hi: ticks.max,
                    major,
                    minor: ticks.minor,
                }
            }
        }
    }

    /// Fraction along the axis, or None if the value cannot be shown (NaN, <= 0 on a log axis).
    fn fraction(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        match self.scale {
            Scale::Linear => Some((v - self.lo) / (self.hi - self.lo)),
            Scale::Log10 if v > 0.0 => {
                Some((v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10()))
            }
            Scale::Log10 => None,
        }
    }

    fn label_width(&self) -> f64 {
        self.major
            .iter()
            .map(|(_, text, exp)| tick_text_width(text, *exp))
            .fold(0.0, f64::max)
    }
}

/// Data extent along one axis.
#[derive(Debug, Clone, Copy)]
struct Extent {
    lo: f64,
    hi: f64,
    lo_positive: f64,
}

impl Extent {
    fn empty() -> Extent {
        Extent {
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            lo_positive: f64::INFINITY,
        }
    }
    fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.lo = self.lo.min(v);
            self.hi = self.hi.max(v);
            if v > 0.0 {
                self.lo_positive = self.lo_positive.min(v);
            }
        }
    }
}

/// The plot area in pixels and the two resolved axes.
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: ResolvedAxis,
    y: ResolvedAxis,
}

impl Frame {
    fn px_x(&self, v: f64) -> Option<f64> {
        self.x
            .fraction(v)
            .map(|t| (self.left + t * self.width).clamp(-1e5, 1e5))
    }
    fn px_y(&self, v: f64) -> Option<f64> {
        self.y
            .fraction(v)
            .map(|t| (self.top + (1.0 - t) * self.height).clamp(-1e5, 1e5))
    }
    fn point(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        Some((self.px_x(x)?, self.px_y(y)?))
    }
    fn right(&self) -> f64 {
        self.left + self.width
    }
    fn bottom(&self) -> f64 {
        self.top + self.height
    }
}

fn marker_svg(
    out: &mut String,
    marker: Marker,
    cx: f64,
    cy: f64,
    size: f64,
    fill: &str,
    stroke: &str,
) {
    let r = size / 2.0;
    match marker {
        Marker::None => {}
        Marker::Circle => {
            let _ = writeln!(
                out,
                r#"<circle cx="{}" cy="{}" r="{}" fill="{fill}" stroke="{stroke}" stroke-width="0.7"/>"#,
                px(cx),
                px(cy),
                px(r)
            );
        }
        Marker::Square => {
            let _ = writeln!(
                out,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="{stroke}" stroke-width="0.7"/>"#,
                px(cx - r * 0.9),
                px(cy - r * 0.9),
                px(1.8 * r),
                px(1.8 * r)
            );
        }
        Marker::Triangle => {
            let _ = writeln!(
                out,
                r#"<path d="M{} {}L{} {}L{} {}Z" fill="{fill}" stroke="{stroke}" stroke-width="0.7"/>"#,
                px(cx),
                px(cy - 1.15 * r),
                px(cx + r),
                px(cy + 0.75 * r),
                px(cx - r),
                px(cy + 0.75 * r)
            );
        }
        Marker::Diamond => {
            let _ = writeln!(
                out,
                r#"<path d="M{} {}L{} {}L{} {}L{} {}Z" fill="{fill}" stroke="{stroke}" stroke-width="0.7"/>"#,
                px(cx),
                px(cy - 1.2 * r),
                px(cx + r),
                px(cy),
                px(cx),
                px(cy + 1.2 * r),
                px(cx - r),
                px(cy)
            );
        }
        Marker::Cross => {
            let colour = if fill == "none" { stroke } else { fill };
            let _ = writeln!(
                out,
                r#"<path d="M{} {}L{} {}M{} {}L{} {}" stroke="{colour}" stroke-width="1.5" fill="none"/>"#,
                px(cx - r),
                px(cy - r),
                px(cx + r),
                px(cy + r),
                px(cx - r),
                px(cy + r),
                px(cx + r),
                px(cy - r)
            );
        }
    }
}

/// Polyline path through the points, starting a new sub-path after every missing point.
fn broken_path(points: impl Iterator<Item = Option<(f64, f64)>>) -> String {
    let mut d = String::new();
    let mut pen_down = false;
    for p in points {
        match p {
            Some((x, y)) => {
                let _ = write!(d, "{}{} {}", if pen_down { "L" } else { "M" }, px(x), px(y));
                pen_down = true;
            }
            None => pen_down = false,
        }
    }
    d
}

/// Legend entry: label and how to draw its sample.
struct LegendEntry {
    label: String,
    colour: Colour,
    width: f64,
    dash: Dash,
    marker: Marker,
    marker_fill: Option<Colour>,
}

impl Figure {
    pub fn new(title: &str, x_axis: Axis, y_axis: Axis) -> Figure {
        Figure {
            title: title.to_string(),
            subtitle: String::new(),
            width: 820.0,
            height: 560.0,
            x_axis,
            y_axis,
            legend: LegendPosition::TopRight,
            colour_bar: None,
            grid: true,
            items: Vec::new(),
            auto_colours: 0,
        }
    }

    pub fn size(mut self, width: f64, height: f64) -> Self {
        self.width = width.max(200.0);
        self.height = height.max(150.0);
        self
    }

    pub fn subtitle(mut self, text: &str) -> Self {
        self.subtitle = text.to_string();
        self
    }

    pub fn legend(mut self, position: LegendPosition) -> Self {
        self.legend = position;
        self
    }

    pub fn set_colour_bar(&mut self, bar: ColourBar) {
        self.colour_bar = Some(bar);
    }

    /// Add a line series; series without a colour take the next palette colour.
    pub fn line(&mut self, mut series: LineSeries) {
        if series.colour.is_none() {
            series.colour = Some(palette(self.auto_colours));
            self.auto_colours += 1;
        }
        self.items.push(Item::Line(series));
    }

    pub fn colour_scatter(&mut self, series: ColourScatter) {
        self.items.push(Item::ColourScatter(series));
    }

    pub fn heat_map(&mut self, map: HeatMap) {
        self.items.push(Item::HeatMap(map));
    }

    pub fn waterfall(&mut self, waterfall: Waterfall) {
        self.items.push(Item::Waterfall(waterfall));
    }

    pub fn hline(&mut self, y: f64, label: &str, colour: Colour, dash: Dash) {
        self.items.push(Item::RefLine(RefLine {
            orientation: Orientation::Horizontal,
            value: y,
            label: label.to_string(),
            colour,
            dash,
        }));
    }

    pub fn vline(&mut self, x: f64, label: &str, colour: Colour, dash: Dash) {
        self.items.push(Item::RefLine(RefLine {
            orientation: Orientation::Vertical,
            value: x,
            label: label.to_string(),
            colour,
            dash,
        }));
    }

    pub fn annotate(&mut self, annotation: Annotation) {
        self.items.push(Item::Annotation(annotation));
    }

    pub fn shape(&mut self, shape: Shape) {
        self.items.push(Item::Shape(shape));
    }

    fn extents(&self) -> (Extent, Extent) {
        let mut ex = Extent::empty();
        let mut ey = Extent::empty();
        let add_pairs = |xs: &[f64], ys: &[f64], ex: &mut Extent, ey: &mut Extent| {
            for (&x, &y) in xs.iter().zip(ys) {
                if x.is_finite() && y.is_finite() {
                    ex.add(x);
                    ey.add(y);
                }
            }
        };
        for item in &self.items {
            match item {
                Item::Line(s) => add_pairs(&s.x, &s.y, &mut ex, &mut ey),
                Item::ColourScatter(s) => add_pairs(&s.x, &s.y, &mut ex, &mut ey),
                Item::HeatMap(h) => {
                    h.x.iter().for_each(|&v| ex.add(v));
                    h.y.iter().for_each(|&v| ey.add(v));
                }
                Item::Waterfall(w) => {
                    w.x.iter().for_each(|&v| ex.add(v));
                    for (base, amps) in &w.rows {
                        ey.add(*base);
                        let peak = amps
                            .iter()
                            .copied()
                            .filter(|a| a.is_finite())
                            .fold(0.0, f64::max);
                        ey.add(base + peak * w.height_per_unit);
                    }
                }
                Item::Shape(s) => {
                    for &(x, y) in &s.points {
                        ex.add(x);
                        ey.add(y);
                    }
                }
                Item::RefLine(_) | Item::Annotation(_) => {}
            }
        }
        (ex, ey)
    }

    fn legend_entries(&self) -> Vec<LegendEntry> {
        let mut entries = Vec::new();
        for item in &self.items {
            match item {
                Item::Line(s) if !s.label.is_empty() => entries.push(LegendEntry {
                    label: s.label.clone(),
                    colour: s.colour.unwrap_or(Colour::BLACK),
                    width: s.width,
                    dash: s.dash,
                    marker: s.marker,
                    marker_fill: None,
                }),
                Item::ColourScatter(s) if !s.label.is_empty() => entries.push(LegendEntry {
                    label: s.label.clone(),
                    colour: Colour::DARK_GREY,
                    width: 0.0,
                    dash: Dash::Solid,
                    marker: s.marker,
                    marker_fill: Some(Colour(190, 190, 190)),
                }),
                _ => {}
            }
        }
        entries
    }

    /// The figure as a standalone SVG document.
    pub fn to_svg(&self) -> String {
        let (ex, ey) = self.extents();
        let x = ResolvedAxis::new(&self.x_axis, &ex);
        let y = ResolvedAxis::new(&self.y_axis, &ey);
        let entries = self.legend_entries();
        let legend_width = entries
            .iter()
            .map(|e| text_width(&e.label, LEGEND_FONT))
            .fold(0.0, f64::max)
            + 50.0;

        let top = if self.title.is_empty() { 16.0 } else { 40.0 }
            + if self.subtitle.is_empty() { 0.0 } else { 16.0 };
        let left = 14.0 + LABEL_FONT + 10.0 + y.label_width() + 8.0;
        let bottom = 8.0 + TICK_FONT + 14.0 + LABEL_FONT + 12.0;
        let mut right = 24.0;
        let bar_block = self.colour_bar.as_ref().map(|bar| {
            let ticks = colour_bar_ticks(&bar.scale);
            let widest = ticks
                .iter()
                .map(|(_, t, e)| tick_text_width(t, *e))
                .fold(0.0, f64::max);
            30.0 + 16.0 + 6.0 + widest + 10.0 + LABEL_FONT
        });
        if let Some(w) = bar_block {
            right += w;
        }
        if self.legend == LegendPosition::Outside && !entries.is_empty() {
            right += legend_width + 12.0;
        }
        let frame = Frame {
            left,
            top,
            width: (self.width - left - right).max(40.0),
            height: (self.height - top - bottom).max(40.0),
            x,
            y,
        };

        let mut out = String::new();
        let _ = writeln!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT}">"#,
            w = px(self.width),
            h = px(self.height)
        );
        let _ = writeln!(
            out,
            r#"<rect x="0" y="0" width="{}" height="{}" fill="white"/>"#,
            px(self.width),
            px(self.height)
        );
        let _ = writeln!(
            out,
            r#"<defs><clipPath id="plot-area"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath></defs>"#,
            px(frame.left),
            px(frame.top),
            px(frame.width),
            px(frame.height)
        );
        self.draw_grid(&mut out, &frame);
        let _ = writeln!(out, r#"<g clip-path="url(#plot-area)">"#);
        for item in &self.items {
            self.draw_item(&mut out, &frame, item);
        }
        out.push_str("</g>\n");
        self.draw_axes(&mut out, &frame);
        // Reference-line labels and annotations sit above everything in the plot area.
        for item in &self.items {
            match item {
                Item::RefLine(r) => draw_ref_label(&mut out, &frame, r),
                Item::Annotation(a) => draw_annotation(&mut out, &frame, a),
                _ => {}
            }
        }
        if let Some(bar) = &self.colour_bar {
            draw_colour_bar(&mut out, &frame, bar);
        }
        if !entries.is_empty() && self.legend != LegendPosition::Hidden {
            let bar_offset = bar_block.unwrap_or(0.0);
            self.draw_legend(&mut out, &frame, &entries, legend_width, bar_offset);
        }
        out.push_str("</svg>\n");
        out
    }

    /// Write the figure to `path`, as SVG or PNG by the extension (see `write_figure`).
    pub fn save(&self, path: &Path) -> Result<(), PlotError> {
        write_figure(path, &self.to_svg())
    }

    fn draw_grid(&self, out: &mut String, f: &Frame) {
        if !self.grid {
            return;
        }
        let minor = Colour(240, 240, 240).hex();
        let major = Colour::GRID.hex();
        for &v in &f.x.minor {
            if let Some(xp) = f.px_x(v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="{minor}" stroke-width="0.7"/>"#,
                    px(f.top),
                    px(f.bottom()),
                    x = px(xp)
                );
            }
        }
        for &v in &f.y.minor {
            if let Some(yp) = f.px_y(v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="{minor}" stroke-width="0.7"/>"#,
                    px(f.left),
                    px(f.right()),
                    y = px(yp)
                );
            }
        }
        for (v, _, _) in &f.x.major {
            if let Some(xp) = f.px_x(*v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="{major}" stroke-width="0.9"/>"#,
                    px(f.top),
                    px(f.bottom()),
                    x = px(xp)
                );
            }
        }
        for (v, _, _) in &f.y.major {
            if let Some(yp) = f.px_y(*v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="{major}" stroke-width="0.9"/>"#,
                    px(f.left),
                    px(f.right()),
                    y = px(yp)
                );
            }
        }
    }

    fn draw_item(&self, out: &mut String, f: &Frame, item: &Item) {
        match item {
            Item::Line(s) => draw_line(out, f, s),
            Item::ColourScatter(s) => {
                for i in 0..s.x.len().min(s.y.len()).min(s.values.len()) {
                    if let (Some((xp, yp)), Some(c)) =
                        (f.point(s.x[i], s.y[i]), s.scale.colour(s.values[i]))
                    {
                        marker_svg(
                            out,
                            s.marker,
                            xp,
                            yp,
                            s.marker_size,
                            &c.hex(),
                            &Colour::DARK_GREY.hex(),
                        );
                    }
                }
            }
            Item::HeatMap(h) => draw_heat_map(out, f, h),
            Item::Waterfall(w) => draw_waterfall(out, f, w),
            Item::RefLine(r) => {
                let dash = r
                    .dash
                    .attr()
                    .map(|d| format!(r#" stroke-dasharray="{d}""#))
                    .unwrap_or_default();
                let line = match r.orientation {
                    Orientation::Horizontal => {
                        f.px_y(r.value).map(|yp| (f.left, yp, f.right(), yp))
                    }
                    Orientation::Vertical => f.px_x(r.value).map(|xp| (xp, f.top, xp, f.bottom())),
                };
                if let Some((x1, y1, x2, y2)) = line {
                    let _ = writeln!(
                        out,
                        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{}" stroke-width="1.3"{dash}/>"#,
                        px(x1),
                        px(y1),
                        px(x2),
                        px(y2),
                        r.colour.hex()
                    );
                }
            }
            Item::Annotation(_) => {}
            Item::Shape(s) => {
                let pts: Option<Vec<(f64, f64)>> =
                    s.points.iter().map(|&(x, y)| f.point(x, y)).collect();
                let Some(pts) = pts else { return };
                if pts.is_empty() {
                    return;
                }
                let mut d = broken_path(pts.iter().map(|&p| Some(p)));
                if s.closed {
                    d.push('Z');
                }
                let fill = s.fill.map_or("none".to_string(), |c| c.hex());
                let stroke = s.stroke.map_or("none".to_string(), |c| c.hex());
                let _ = writeln!(
                    out,
                    r#"<path d="{d}" fill="{fill}" stroke="{stroke}" stroke-width="{}"/>"#,
                    px(s.stroke_width)
                );
            }
        }
    }

    fn draw_axes(&self, out: &mut String, f: &Frame) {
        let _ = writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="black" stroke-width="1"/>"#,
            px(f.left),
            px(f.top),
            px(f.width),
            px(f.height)
        );
        let tick = 5.0;
        for &v in &f.x.minor {
            if let Some(xp) = f.px_x(v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="black" stroke-width="0.7"/>"#,
                    px(f.bottom()),
                    px(f.bottom() - 3.0),
                    x = px(xp)
                );
            }
        }
        for &v in &f.y.minor {
            if let Some(yp) = f.px_y(v) {
                let _ = writeln!(
                    out,
                    r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="black" stroke-width="0.7"/>"#,
                    px(f.left),
                    px(f.left + 3.0),
                    y = px(yp)
                );
            }
        }
        for (v, text, exp) in &f.x.major {
            let Some(xp) = f.px_x(*v) else { continue };
            let _ = writeln!(
                out,
                r#"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="black" stroke-width="1"/>"#,
                px(f.bottom()),
                px(f.bottom() - tick),
                x = px(xp)
            );
            tick_label(out, xp, f.bottom() + 8.0 + TICK_FONT, "middle", text, *exp);
        }
        for (v, text, exp) in &f.y.major {
            let Some(yp) = f.px_y(*v) else { continue };
            let _ = writeln!(
                out,
                r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="black" stroke-width="1"/>"#,
                px(f.left),
                px(f.left + tick),
                y = px(yp)
            );
            tick_label(out, f.left - 7.0, yp + TICK_FONT * 0.35, "end", text, *exp);
        }
        let cx = f.left + f.width / 2.0;
        element(
            out,
            "text",
            &[
                ("x", px(cx)),
                (
                    "y",
                    px(f.bottom() + 8.0 + TICK_FONT + 14.0 + LABEL_FONT * 0.8),
                ),
                ("text-anchor", "middle".into()),
                ("font-size", px(LABEL_FONT)),
            ],
            Some(&self.x_axis.title()),
        );
        let cy = f.top + f.height / 2.0;
        let ylx = 14.0 + LABEL_FONT * 0.8;
        element(
            out,
            "text",
            &[
                ("x", px(ylx)),
                ("y", px(cy)),
                ("text-anchor", "middle".into()),
                ("font-size", px(LABEL_FONT)),
                ("transform", format!("rotate(-90 {} {})", px(ylx), px(cy))),
            ],
            Some(&self.y_axis.title()),
        );
        if !self.title.is_empty() {
            element(
                out,
                "text",
                &[
                    ("x", px(cx)),
                    ("y", "26".into()),
                    ("text-anchor", "middle".into()),
                    ("font-size", "16".into()),
                    ("font-weight", "bold".into()),
                ],
                Some(&self.title),
            );
        }
        if !self.subtitle.is_empty() {
            let ys = if self.title.is_empty() { 18.0 } else { 44.0 };
            element(
                out,
                "text",
                &[
                    ("x", px(cx)),
                    ("y", px(ys)),
                    ("text-anchor", "middle".into()),
                    ("font-size", "12".into()),
                    ("fill", Colour::DARK_GREY.hex()),
                ],
                Some(&self.subtitle),
            );
        }
    }

    fn draw_legend(
        &self,
        out: &mut String,
        f: &Frame,
        entries: &[LegendEntry],
        width: f64,
        bar_offset: f64,
    ) {
        let row = LEGEND_FONT + 7.0;
        let height = entries.len() as f64 * row + 10.0;
        let pad = 8.0;
        let (x0, y0) = match self.legend {
            LegendPosition::TopRight => (f.right() - width - pad, f.top + pad),
            LegendPosition::TopLeft => (f.left + pad, f.top + pad),
            LegendPosition::BottomRight => (f.right() - width - pad, f.bottom() - height - pad),
            LegendPosition::BottomLeft => (f.left + pad, f.bottom() - height - pad),
            LegendPosition::Outside => (f.right() + bar_offset + 12.0, f.top),
            LegendPosition::Hidden => return,
        };
        let _ = writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="white" fill-opacity="0.88" stroke="{}" stroke-width="0.8"/>"#,
            px(x0),
            px(y0),
            px(width),
            px(height),
            Colour::GREY.hex()
        );
        for (i, e) in entries.iter().enumerate() {
            let yc = y0 + 5.0 + row * (i as f64 + 0.5);
            let colour = e.colour.hex();
            if e.width > 0.0 {
                let dash = e
                    .dash
                    .attr()
                    .map(|d| format!(r#" stroke-dasharray="{d}""#))
                    .unwrap_or_default();
                let _ = writeln!(
                    out,
                    r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="{colour}" stroke-width="{}"{dash}/>"#,
                    px(x0 + 8.0),
                    px(x0 + 34.0),
                    px(e.width),
                    y = px(yc)
                );
            }
            let fill = e.marker_fill.map_or(colour.clone(), |c| c.hex());
            marker_svg(out, e.marker, x0 + 21.0, yc, 6.0, &fill, &colour);
            element(
                out,
                "text",
                &[
                    ("x", px(x0 + 42.0)),
                    ("y", px(yc + LEGEND_FONT * 0.35)),
                    ("font-size", px(LEGEND_FONT)),
                ],
                Some(&e.label),
            );
        }
    }
}

fn tick_label(out: &mut String, x: f64, y: f64, anchor: &str, text: &str, exponent: Option<i32>) {
    match exponent {
        None => element(
            out,
            "text",
            &[
                ("x", px(x)),
                ("y", px(y)),
                ("text-anchor", anchor.into()),
                ("font-size", px(TICK_FONT)),
            ],
            Some(text),
        ),
        Some(e) => {
            // 10^n with a raised, smaller exponent.
            let _ = writeln!(
                out,
                r#"<text x="{}" y="{}" text-anchor="{anchor}" font-size="{}">{}<tspan dy="-5" font-size="{}">{}</tspan></text>"#,
                px(x),
                px(y),
                px(TICK_FONT),
                escape(text),
                px(TICK_FONT * 0.75),
                e
            );
        }
    }
}

fn draw_line(out: &mut String, f: &Frame, s: &LineSeries) {
    let colour = s.colour.unwrap_or(Colour::BLACK).hex();
    let n = s.x.len().min(s.y.len());
    let points: Vec<Option<(f64, f64)>> = (0..n).map(|i| f.point(s.x[i], s.y[i])).collect();
    if s.width > 0.0 {
        let d = broken_path(points.iter().copied());
        if !d.is_empty() {
            let dash = s
                .dash
                .attr()
                .map(|d| format!(r#" stroke-dasharray="{d}""#))
                .unwrap_or_default();
            let _ = writeln!(
                out,
                r#"<path d="{d}" fill="none" stroke="{colour}" stroke-width="{}" stroke-linejoin="round" stroke-linecap="round"{dash}/>"#,
                px(s.width)
            );
        }
    }
    if s.marker != Marker::None {
        let fill = if s.width > 0.0 {
            "white".to_string()
        } else {
            colour.clone()
        };
        for (xp, yp) in points.into_iter().flatten() {
            marker_svg(out, s.marker, xp, yp, s.marker_size, &fill, &colour);
        }
    }
}

/// Pixel edges of cells centred on `centres` (already in pixels, any order).
fn cell_edges(centres: &[Option<f64>]) -> Vec<Option<(f64, f64)>> {
    let n = centres.len();
    (0..n)
        .map(|i| {
            let c = centres[i]?;
            let prev = if i > 0 { centres[i - 1] } else { None };
            let next = if i + 1 < n { centres[i + 1] } else { None };
            let half_before = prev
                .map(|p| (c - p) / 2.0)
                .or(next.map(|q| (q - c) / 2.0))
                .unwrap_or(4.0);
            let half_after = next
                .map(|q| (q - c) / 2.0)
                .or(prev.map(|p| (c - p) / 2.0))
                .unwrap_or(4.0);
            Some((c - half_before, c + half_after))
        })
        .collect()
}

fn draw_heat_map(out: &mut String, f: &Frame, h: &HeatMap) {
    let xs: Vec<Option<f64>> = h.x.iter().map(|&v| f.px_x(v)).collect();
    let ys: Vec<Option<f64>> = h.y.iter().map(|&v| f.px_y(v)).collect();
    let x_edges = cell_edges(&xs);
    let y_edges = cell_edges(&ys);
    out.push_str("<g shape-rendering=\"crispEdges\">\n");
    for (j, row) in h.values.iter().enumerate() {
        let Some(Some((ya, yb))) = y_edges.get(j) else {
            continue;
        };
        for (i, &v) in row.iter().enumerate() {
            let Some(Some((xa, xb))) = x_edges.get(i) else {
                continue;
            };
            let Some(c) = h.scale.colour(v) else { continue };
            let _ = writeln!(
                out,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{c}" stroke="{c}" stroke-width="0.3"/>"#,
                px(xa.min(*xb)),
                px(ya.min(*yb)),
                px((xb - xa).abs()),
                px((yb - ya).abs()),
                c = c.hex()
            );
        }
    }
    out.push_str("</g>\n");
}

fn draw_waterfall(out: &mut String, f: &Frame, w: &Waterfall) {
    let mut rows: Vec<&(f64, Vec<f64>)> = w.rows.iter().filter(|r| r.0.is_finite()).collect();
    // Back (highest baseline) first, so nearer traces cover it.
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    let colour = w.colour.hex();
    for (base, amps) in rows {
        let Some(base_px) = f.px_y(*base) else {
            continue;
        };
        let pts: Vec<Option<(f64, f64)>> =
            w.x.iter()
                .zip(amps)
                .map(|(&x, &a)| {
                    if a.is_finite() {
                        f.point(x, base + a.max(0.0) * w.height_per_unit)
                    } else {
                        None
                    }
                })
                .collect();
        let valid: Vec<(f64, f64)> = pts.iter().flatten().copied().collect();
        if valid.len() >= 2 {
            let mut d = broken_path(valid.iter().map(|&p| Some(p)));
            let _ = write!(
                d,
                "L{} {}L{} {}Z",
                px(valid[valid.len() - 1].0),
                px(base_px),
                px(valid[0].0),
                px(base_px)
            );
            let _ = writeln!(out, r#"<path d="{d}" fill="white" stroke="none"/>"#);
        }
        let d = broken_path(pts.into_iter());
        if !d.is_empty() {
            let _ = writeln!(
                out,
                r#"<path d="{d}" fill="none" stroke="{colour}" stroke-width="1" stroke-linejoin="round"/>"#
            );
        }
    }
}

fn draw_ref_label(out: &mut String, f: &Frame, r: &RefLine) {
    if r.label.is_empty() {
        return;
    }
    let pos = match r.orientation {
        Orientation::Horizontal => f
            .px_y(r.value)
            .map(|yp| (f.right() - 4.0, yp - 4.0, "end", false)),
        // Vertical labels read upwards along the line, from its foot (legends sit at the top).
        Orientation::Vertical => f
            .px_x(r.value)
            .map(|xp| (xp - 4.0, f.bottom() - 6.0, "start", true)),
    };
    let Some((x, y, anchor, rotated)) = pos else {
        return;
    };
    if x < f.left - 1.0 || x > f.right() + 1.0 || y < f.top - 1.0 || y > f.bottom() + 1.0 {
        return;
    }
    let mut attrs = vec![
        ("x", px(x)),
        ("y", px(y)),
        ("text-anchor", anchor.to_string()),
        ("font-size", "11".to_string()),
        ("fill", r.colour.hex()),
    ];
    if rotated {
        attrs.push(("transform", format!("rotate(-90 {} {})", px(x), px(y))));
    }
    element(out, "text", &attrs, Some(&r.label));
}

fn draw_annotation(out: &mut String, f: &Frame, a: &Annotation) {
    let Some((x, y)) = f.point(a.x, a.y) else {
        return;
    };
    element(
        out,
        "text",
        &[
            ("x", px(x + a.offset.0)),
            ("y", px(y + a.offset.1)),
            ("text-anchor", a.anchor.attr().into()),
            ("font-size", px(a.font_size)),
            ("fill", a.colour.hex()),
        ],
        Some(&a.text),
    );
}

/// Tick values and labels (with the exponent of a 10^n label) for a colour bar.
fn colour_bar_ticks(scale: &ColourScale) -> Vec<(f64, String, Option<i32>)> {
    match scale.norm {
        super::colour::ColourNorm::Linear => {
            let t = inner_linear(scale.min, scale.max, 5);
            t.values
                .iter()
                .map(|&v| (v, format_linear(v, t.step), None))
                .collect()
        }
        super::colour::ColourNorm::Log10 => {
            let t = log_ticks(scale.min, scale.max, false);
            t.major
                .iter()
                .map(|&v| (v, "10".to_string(), Some(decade_exponent(v))))
                .collect()
        }
    }
}

fn tick_text_width(text: &str, exponent: Option<i32>) -> f64 {
    text_width(text, TICK_FONT)
        + exponent.map_or(0.0, |e| text_width(&e.to_string(), TICK_FONT * 0.75))
}

fn draw_colour_bar(out: &mut String, f: &Frame, bar: &ColourBar) {
    let x0 = f.right() + 30.0;
    let w = 16.0;
    let (top, height) = (f.top, f.height);
    let steps = 96;
    out.push_str("<g shape-rendering=\"crispEdges\">\n");
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let t1 = (k + 1) as f64 / steps as f64;
        let c = bar
            .scale
            .colour(bar.scale.value_at((t0 + t1) / 2.0))
            .unwrap_or(Colour::WHITE)
            .hex();
        let y_top = top + (1.0 - t1) * height;
        let _ = writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{c}"/>"#,
            px(x0),
            px(y_top),
            px(w),
            px(height / steps as f64 + 0.4)
        );
    }
    out.push_str("</g>\n");
    let _ = writeln!(
        out,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="black" stroke-width="0.8"/>"#,
        px(x0),
        px(top),
        px(w),
        px(height)
    );
    let ticks = colour_bar_ticks(&bar.scale);
    let widest = ticks
        .iter()
        .map(|(_, t, e)| tick_text_width(t, *e))
        .fold(0.0, f64::max);
    for (v, text, exp) in ticks {
        let yp = top + (1.0 - bar.scale.fraction(v)) * height;
        let _ = writeln!(
            out,
            r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="black" stroke-width="0.8"/>"#,
            px(x0 + w),
            px(x0 + w + 4.0),
            y = px(yp)
        );
        tick_label(
            out,
            x0 + w + 6.0,
            yp + TICK_FONT * 0.35,
            "start",
            &text,
            exp,
        );
    }
    let title = if bar.unit.is_empty() {
        bar.label.clone()
    } else {
        format!("{} [{}]", bar.label, bar.unit)
    };
    // Rotated title at the far right, like the y-axis title, so long labels never clip.
    let (tx, ty) = (
        x0 + w + 6.0 + widest + 10.0 + LABEL_FONT * 0.8,
        top + height / 2.0,
    );
    element(
        out,
        "text",
        &[
            ("x", px(tx)),
            ("y", px(ty)),
            ("text-anchor", "middle".into()),
            ("font-size", px(LABEL_FONT)),
            ("transform", format!("rotate(-90 {} {})", px(tx), px(ty))),
        ],
        Some(&title),
    );
    if let (super::colour::ColourMap::Diverging { centre }, Some(note)) =
        (bar.scale.map, &bar.below_centre_note)
    {
        if bar.scale.min < centre {
            let y_centre = top + (1.0 - bar.scale.fraction(centre)) * height;
            let y_bottom = top + height;
            let red = Colour::RED.hex();
            // Bracket beside the below-centre part of the bar, a bold centre line, and the note.
            let _ = writeln!(
                out,
                r#"<path d="M{xa} {y1}L{xb} {y1}L{xb} {y2}L{xa} {y2}" fill="none" stroke="{red}" stroke-width="1.5"/>"#,
                xa = px(x0 - 2.0),
                xb = px(x0 - 6.0),
                y1 = px(y_centre),
                y2 = px(y_bottom)
            );
            let _ = writeln!(
                out,
                r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="black" stroke-width="1.5"/>"#,
                px(x0 - 2.0),
                px(x0 + w),
                y = px(y_centre)
            );
            let (tx, ty) = (x0 - 9.0, (y_centre + y_bottom) / 2.0);
            element(
                out,
                "text",
                &[
                    ("x", px(tx)),
                    ("y", px(ty)),
                    ("text-anchor", "middle".into()),
                    ("font-size", "11".into()),
                    ("font-weight", "bold".into()),
                    ("fill", red),
                    ("transform", format!("rotate(-90 {} {})", px(tx), px(ty))),
                ],
                Some(note),
            );
        }
    }
}
