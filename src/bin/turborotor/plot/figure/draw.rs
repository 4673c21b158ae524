//! Drawing the plotted items into the plot area: series lines and markers, colour-coded
//! scatter, heat maps, waterfalls, reference lines and their labels, annotations and shapes.

use std::fmt::Write as _;

use super::super::svg::{element, px, Colour};
use super::layout::Frame;
use super::{
    Annotation, Figure, HeatMap, Item, LineSeries, Marker, Orientation, RefLine, Waterfall,
};

pub(super) fn marker_svg(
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
pub(super) fn broken_path(points: impl Iterator<Item = Option<(f64, f64)>>) -> String {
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

impl Figure {
    pub(super) fn draw_item(&self, out: &mut String, f: &Frame, item: &Item) {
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
}

pub(super) fn draw_line(out: &mut String, f: &Frame, s: &LineSeries) {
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
pub(super) fn cell_edges(centres: &[Option<f64>]) -> Vec<Option<(f64, f64)>> {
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

pub(super) fn draw_heat_map(out: &mut String, f: &Frame, h: &HeatMap) {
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

pub(super) fn draw_waterfall(out: &mut String, f: &Frame, w: &Waterfall) {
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

pub(super) fn draw_ref_label(out: &mut String, f: &Frame, r: &RefLine) {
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

pub(super) fn draw_annotation(out: &mut String, f: &Frame, a: &Annotation) {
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
