//! Several figures laid out in a grid in one SVG document (e.g. orbits at every probe next to a
//! spectrum). Each figure is rendered on its own and nested as an inner `<svg>`; its clip path
//! gets a panel-specific id so the panels do not clip each other.

use super::figure::{Figure, FONT};
use super::svg::{escape, px};

/// The figures in rows of `columns`, each at its own size, under an optional title.
pub fn panels_svg(title: &str, figures: &[Figure], columns: usize) -> String {
    let columns = columns.max(1);
    let cell_w = figures.iter().map(|f| f.width).fold(0.0, f64::max);
    let cell_h = figures.iter().map(|f| f.height).fold(0.0, f64::max);
    let top = if title.is_empty() { 0.0 } else { 36.0 };
    let rows = figures.len().div_ceil(columns);
    let width = cell_w * columns.min(figures.len().max(1)) as f64;
    let height = top + cell_h * rows as f64;
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT}\">\n<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n",
        w = px(width),
        h = px(height)
    );
    if !title.is_empty() {
        out.push_str(&format!(
            "<text x=\"{}\" y=\"24\" font-size=\"17\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
            px(width / 2.0),
            escape(title)
        ));
    }
    for (i, fig) in figures.iter().enumerate() {
        let (col, row) = (i % columns, i / columns);
        let id = format!("plot-area-{}", i + 1);
        let inner = fig
            .to_svg()
            .replace("id=\"plot-area\"", &format!("id=\"{id}\""))
            .replace("url(#plot-area)", &format!("url(#{id})"));
        // Position the nested document: its root element gets x and y attributes.
        let placed = inner.replacen(
            "<svg ",
            &format!(
                "<svg x=\"{}\" y=\"{}\" ",
                px(col as f64 * cell_w),
                px(top + row as f64 * cell_h)
            ),
            1,
        );
        out.push_str(&placed);
    }
    out.push_str("</svg>\n");
    out
}
