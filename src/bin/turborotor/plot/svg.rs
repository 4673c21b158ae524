//! Low-level SVG text helpers: escaping, compact number formatting and colours.

use std::fmt::Write as _;

/// Escape text for use in SVG character data and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Control characters are not allowed in XML 1.0 text.
            c if (c as u32) < 0x20 && c != '\n' && c != '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// A pixel coordinate with two decimals, trailing zeros trimmed (keeps files small and diffable).
pub fn px(v: f64) -> String {
    if !v.is_finite() {
        return "0".to_string();
    }
    let mut s = format!("{:.2}", v);
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s
}

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Colour(pub u8, pub u8, pub u8);

impl Colour {
    pub const BLACK: Colour = Colour(0, 0, 0);
    pub const WHITE: Colour = Colour(255, 255, 255);
    pub const DARK_GREY: Colour = Colour(64, 64, 64);
    pub const GREY: Colour = Colour(128, 128, 128);
    pub const LIGHT_GREY: Colour = Colour(217, 217, 217);
    pub const GRID: Colour = Colour(225, 225, 225);
    pub const RED: Colour = Colour(200, 30, 30);
    pub const BLUE: Colour = Colour(31, 90, 170);

    /// `#rrggbb`.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }

    /// Linear interpolation in sRGB, `t` in [0, 1].
    pub fn lerp(self, other: Colour, t: f64) -> Colour {
        let t = t.clamp(0.0, 1.0);
        let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
        Colour(
            mix(self.0, other.0),
            mix(self.1, other.1),
            mix(self.2, other.2),
        )
    }
}

/// Series colours, chosen to stay distinguishable in print and for common colour-vision deficiencies.
pub const PALETTE: [Colour; 8] = [
    Colour(0, 94, 184),
    Colour(214, 96, 0),
    Colour(0, 140, 90),
    Colour(180, 40, 120),
    Colour(90, 90, 90),
    Colour(110, 170, 230),
    Colour(200, 160, 0),
    Colour(120, 60, 20),
];

/// Colour of the `index`-th series.
pub fn palette(index: usize) -> Colour {
    PALETTE[index % PALETTE.len()]
}

/// Append an element with attributes given as (name, value) pairs; values are escaped.
pub fn element(out: &mut String, name: &str, attrs: &[(&str, String)], body: Option<&str>) {
    let _ = write!(out, "<{name}");
    for (key, value) in attrs {
        let _ = write!(out, " {key}=\"{}\"", escape(value));
    }
    match body {
        Some(text) => {
            let _ = writeln!(out, ">{}</{name}>", escape(text));
        }
        None => out.push_str("/>\n"),
    }
}
