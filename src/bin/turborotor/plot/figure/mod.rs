//! A 2-D figure: axes with nice ticks (linear or log10), grid, labels with units, title, legend,
//! line and marker series, colour-coded scatter with a colour bar, heat maps, waterfalls,
//! reference lines, text annotations and shapes in data coordinates. Renders to SVG text.

mod axes;
mod draw;
mod elements;
mod layout;

pub use elements::{
    Anchor, Annotation, Axis, ColourBar, ColourScatter, Dash, HeatMap, LegendPosition, LineSeries,
    Marker, Orientation, RefLine, Scale, Shape, Waterfall,
};

use std::fmt::Write as _;
use std::path::Path;

use super::output::{write_figure, PlotError};
use super::svg::{palette, px, Colour};
use axes::{colour_bar_ticks, draw_colour_bar, tick_text_width, LegendEntry};
use draw::{draw_annotation, draw_ref_label};
use layout::{text_width, Extent, Frame, ResolvedAxis};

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
}
