//! The figure's guides around the data: grid, axes with tick labels and titles, legend and
//! colour bar.

use std::fmt::Write as _;

use super::super::colour::ColourScale;
use super::super::svg::{element, escape, px, Colour};
use super::super::ticks::{decade_exponent, format_linear, inner_linear, log_ticks};
use super::draw::marker_svg;
use super::layout::{text_width, Frame};
use super::{
    ColourBar, Dash, Figure, Item, LegendPosition, Marker, LABEL_FONT, LEGEND_FONT, TICK_FONT,
};

/// Legend entry: label and how to draw its sample.
pub(super) struct LegendEntry {
    pub(super) label: String,
    pub(super) colour: Colour,
    pub(super) width: f64,
    pub(super) dash: Dash,
    pub(super) marker: Marker,
    pub(super) marker_fill: Option<Colour>,
}

impl Figure {
    pub(super) fn legend_entries(&self) -> Vec<LegendEntry> {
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

    pub(super) fn draw_grid(&self, out: &mut String, f: &Frame) {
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

    pub(super) fn draw_axes(&self, out: &mut String, f: &Frame) {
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

    pub(super) fn draw_legend(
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

pub(super) fn tick_label(
    out: &mut String,
    x: f64,
    y: f64,
    anchor: &str,
    text: &str,
    exponent: Option<i32>,
) {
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

/// Tick values and labels (with the exponent of a 10^n label) for a colour bar.
pub(super) fn colour_bar_ticks(scale: &ColourScale) -> Vec<(f64, String, Option<i32>)> {
    match scale.norm {
        super::super::colour::ColourNorm::Linear => {
            let t = inner_linear(scale.min, scale.max, 5);
            t.values
                .iter()
                .map(|&v| (v, format_linear(v, t.step), None))
                .collect()
        }
        super::super::colour::ColourNorm::Log10 => {
            let t = log_ticks(scale.min, scale.max, false);
            t.major
                .iter()
                .map(|&v| (v, "10".to_string(), Some(decade_exponent(v))))
                .collect()
        }
    }
}

pub(super) fn tick_text_width(text: &str, exponent: Option<i32>) -> f64 {
    text_width(text, TICK_FONT)
        + exponent.map_or(0.0, |e| text_width(&e.to_string(), TICK_FONT * 0.75))
}

pub(super) fn draw_colour_bar(out: &mut String, f: &Frame, bar: &ColourBar) {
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
    if let (super::super::colour::ColourMap::Diverging { centre }, Some(note)) =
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
