//! Colour maps for coloured scatter points, heat maps and their colour bars.

use super::svg::Colour;

/// How values are turned into colours.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ColourMap {
    /// Two ramps meeting at `centre`: dark red (lowest) to near white (centre), then near white to
    /// dark blue (highest). Made for log decrement, where values below 0 are unstable.
    Diverging { centre: f64 },
    /// One ramp from dark blue through teal and green to yellow, for amplitudes.
    Sequential,
}

/// Below-centre ramp, from the lowest value up to the centre.
const WARM: [Colour; 4] = [
    Colour(120, 0, 15),
    Colour(210, 35, 35),
    Colour(245, 150, 120),
    Colour(245, 240, 235),
];
/// Above-centre ramp, from the centre up to the highest value.
const COOL: [Colour; 4] = [
    Colour(235, 240, 245),
    Colour(160, 200, 230),
    Colour(50, 120, 190),
    Colour(10, 45, 120),
];
const SEQUENTIAL: [Colour; 5] = [
    Colour(40, 25, 90),
    Colour(35, 95, 145),
    Colour(30, 155, 140),
    Colour(130, 200, 80),
    Colour(250, 230, 40),
];

fn ramp(stops: &[Colour], t: f64) -> Colour {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let segments = (stops.len() - 1) as f64;
    let pos = t * segments;
    let i = (pos.floor() as usize).min(stops.len() - 2);
    stops[i].lerp(stops[i + 1], pos - i as f64)
}

/// Whether colour values are spread linearly or by their logarithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColourNorm {
    Linear,
    Log10,
}

/// A colour map with its value range.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourScale {
    pub map: ColourMap,
    pub norm: ColourNorm,
    pub min: f64,
    pub max: f64,
}

impl ColourScale {
    /// Scale covering the finite values given (positive ones for a log norm). A diverging map's
    /// range always includes its centre, so "unstable" and "stable" keep their colours.
    pub fn fit(
        map: ColourMap,
        norm: ColourNorm,
        values: impl IntoIterator<Item = f64>,
    ) -> ColourScale {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for v in values {
            if v.is_finite() && (norm == ColourNorm::Linear || v > 0.0) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if let ColourMap::Diverging { centre } = map {
            lo = lo.min(centre);
            hi = hi.max(centre);
        }
        if !lo.is_finite() || !hi.is_finite() {
            (lo, hi) = if norm == ColourNorm::Log10 {
                (1.0, 10.0)
            } else {
                (0.0, 1.0)
            };
        }
        if hi <= lo {
            hi = if norm == ColourNorm::Log10 {
                lo * 10.0
            } else {
                lo + 1.0
            };
        }
        ColourScale {
            map,
            norm,
            min: lo,
            max: hi,
        }
    }

    fn position(&self, v: f64) -> f64 {
        match self.norm {
            ColourNorm::Linear => v,
            ColourNorm::Log10 => v.log10(),
        }
    }

    /// Colour of `value`, or None for values that have no colour (NaN, non-positive on a log norm).
    pub fn colour(&self, value: f64) -> Option<Colour> {
        if !value.is_finite() || (self.norm == ColourNorm::Log10 && value <= 0.0) {
            return None;
        }
        let (lo, hi, v) = (
            self.position(self.min),
            self.position(self.max),
            self.position(value),
        );
        Some(match self.map {
            ColourMap::Sequential => ramp(&SEQUENTIAL, (v - lo) / (hi - lo)),
            ColourMap::Diverging { centre } => {
                let c = self.position(centre);
                if v < c {
                    ramp(&WARM, if c > lo { (v - lo) / (c - lo) } else { 1.0 })
                } else {
                    ramp(&COOL, if hi > c { (v - c) / (hi - c) } else { 0.0 })
                }
            }
        })
    }

    /// Fraction 0..1 of the bar height at which `value` sits.
    pub fn fraction(&self, value: f64) -> f64 {
        let (lo, hi) = (self.position(self.min), self.position(self.max));
        ((self.position(value) - lo) / (hi - lo)).clamp(0.0, 1.0)
    }

    /// Value at fraction `t` of the bar height.
    pub fn value_at(&self, t: f64) -> f64 {
        let (lo, hi) = (self.position(self.min), self.position(self.max));
        let p = lo + (hi - lo) * t;
        match self.norm {
            ColourNorm::Linear => p,
            ColourNorm::Log10 => 10f64.powf(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diverging_map_marks_negative_values_red_and_positive_blue() {
        let s = ColourScale::fit(
            ColourMap::Diverging { centre: 0.0 },
            ColourNorm::Linear,
            [-0.4, 0.1, 1.2],
        );
        assert_eq!((s.min, s.max), (-0.4, 1.2));
        let most_unstable = s.colour(-0.4).unwrap();
        assert!(
            most_unstable.0 > 100 && most_unstable.1 < 20,
            "{most_unstable:?}"
        );
        let slightly_unstable = s.colour(-0.01).unwrap();
        assert!(
            slightly_unstable.0 > slightly_unstable.2,
            "red dominates below zero: {slightly_unstable:?}"
        );
        let stable = s.colour(1.2).unwrap();
        assert!(stable.2 > stable.0 + 50, "{stable:?}");
        assert!(s.colour(f64::NAN).is_none());
    }

    #[test]
    fn diverging_range_always_contains_the_centre() {
        let s = ColourScale::fit(
            ColourMap::Diverging { centre: 0.0 },
            ColourNorm::Linear,
            [0.3, 0.9],
        );
        assert_eq!(s.min, 0.0);
        let s = ColourScale::fit(
            ColourMap::Diverging { centre: 0.0 },
            ColourNorm::Linear,
            [-0.3, -0.1],
        );
        assert_eq!(s.max, 0.0);
    }

    #[test]
    fn log_norm_ignores_non_positive_values() {
        let s = ColourScale::fit(
            ColourMap::Sequential,
            ColourNorm::Log10,
            [0.0, -1.0, 1e-3, 1e-1, f64::NAN],
        );
        assert_eq!((s.min, s.max), (1e-3, 1e-1));
        assert!(s.colour(0.0).is_none());
        assert!((s.fraction(1e-2) - 0.5).abs() < 1e-12);
        assert!((s.value_at(0.5) - 1e-2).abs() < 1e-15);
    }
}
