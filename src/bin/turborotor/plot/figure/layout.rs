//! The plot frame: axes resolved against the data extent (range, ticks, value -> pixel map) and
//! the plot area in pixels.

use super::super::ticks::{decade_exponent, format_linear, inner_linear, log_ticks, loose_linear};
use super::axes::tick_text_width;
use super::{Axis, Scale};

/// Rough rendered width of text in a sans-serif font (no font metrics available here).
pub(super) fn text_width(text: &str, font_size: f64) -> f64 {
    text.chars().count() as f64 * font_size * 0.58
}

/// An axis resolved against the data: range, ticks and the value -> [0, 1] map.
pub(super) struct ResolvedAxis {
    pub(super) scale: Scale,
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// (value, label, is a power of ten written as 10^n)
    pub(super) major: Vec<(f64, String, Option<i32>)>,
    pub(super) minor: Vec<f64>,
}

impl ResolvedAxis {
    pub(super) fn new(axis: &Axis, data: &Extent) -> ResolvedAxis {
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
    pub(super) fn fraction(&self, v: f64) -> Option<f64> {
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

    pub(super) fn label_width(&self) -> f64 {
        self.major
            .iter()
            .map(|(_, text, exp)| tick_text_width(text, *exp))
            .fold(0.0, f64::max)
    }
}

/// Data extent along one axis.
#[derive(Debug, Clone, Copy)]
pub(super) struct Extent {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) lo_positive: f64,
}

impl Extent {
    pub(super) fn empty() -> Extent {
        Extent {
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            lo_positive: f64::INFINITY,
        }
    }
    pub(super) fn add(&mut self, v: f64) {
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
pub(super) struct Frame {
    pub(super) left: f64,
    pub(super) top: f64,
    pub(super) width: f64,
    pub(super) height: f64,
    pub(super) x: ResolvedAxis,
    pub(super) y: ResolvedAxis,
}

impl Frame {
    pub(super) fn px_x(&self, v: f64) -> Option<f64> {
        self.x
            .fraction(v)
            .map(|t| (self.left + t * self.width).clamp(-1e5, 1e5))
    }
    pub(super) fn px_y(&self, v: f64) -> Option<f64> {
        self.y
            .fraction(v)
            .map(|t| (self.top + (1.0 - t) * self.height).clamp(-1e5, 1e5))
    }
    pub(super) fn point(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        Some((self.px_x(x)?, self.px_y(y)?))
    }
    pub(super) fn right(&self) -> f64 {
        self.left + self.width
    }
    pub(super) fn bottom(&self) -> f64 {
        self.top + self.height
    }
}
