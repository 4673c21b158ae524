//! Tick placement with "nice" numbers (1, 2, 2.5, 5 times a power of ten) and decade ticks for
//! logarithmic axes.

/// The smallest nice step (1, 2, 2.5 or 5 times a power of ten) not below `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if !raw.is_finite() || raw <= 0.0 {
        return 1.0;
    }
    let magnitude = 10f64.powf(raw.log10().floor());
    for factor in [1.0, 2.0, 2.5, 5.0, 10.0] {
        let step = factor * magnitude;
        if step >= raw * (1.0 - 1e-9) {
            return step;
        }
    }
    10.0 * magnitude
}

/// Linear ticks: the (possibly widened) axis range and the tick values in it.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearTicks {
    pub min: f64,
    pub max: f64,
    pub step: f64,
    pub values: Vec<f64>,
}

/// Widen a degenerate or non-finite data range into something an axis can show.
pub fn sane_range(lo: f64, hi: f64) -> (f64, f64) {
    let (lo, hi) = match (lo.is_finite(), hi.is_finite()) {
        (true, true) => (lo.min(hi), lo.max(hi)),
        (true, false) => (lo, lo),
        (false, true) => (hi, hi),
        (false, false) => (0.0, 1.0),
    };
    if hi - lo > 1e-12 * lo.abs().max(hi.abs()) && hi > lo {
        (lo, hi)
    } else if lo == 0.0 {
        (-1.0, 1.0)
    } else {
        let pad = 0.1 * lo.abs();
        (lo - pad, hi + pad)
    }
}

fn ticks_for_step(min: f64, max: f64, step: f64) -> Vec<f64> {
    let first = (min / step - 1e-9).ceil() as i64;
    let last = (max / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|i| {
            let v = i as f64 * step;
            // Multiplying an integer by the step avoids accumulating round-off; snap -0 and 1e-17.
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// Loose labelling: the axis is widened to the enclosing multiples of a nice step, so the first
/// and last tick sit on the axis ends. About `target` intervals.
pub fn loose_linear(lo: f64, hi: f64, target: usize) -> LinearTicks {
    let (lo, hi) = sane_range(lo, hi);
    let step = nice_step((hi - lo) / target.max(1) as f64);
    let min = (lo / step + 1e-9).floor() * step;
    let max = (hi / step - 1e-9).ceil() * step;
    LinearTicks {
        min,
        max,
        step,
        values: ticks_for_step(min, max, step),
    }
}

/// Ticks inside a fixed range (the range is kept as given).
pub fn inner_linear(lo: f64, hi: f64, target: usize) -> LinearTicks {
    let (lo, hi) = sane_range(lo, hi);
    let step = nice_step((hi - lo) / target.max(1) as f64);
    LinearTicks {
        min: lo,
        max: hi,
        step,
        values: ticks_for_step(lo, hi, step),
    }
}

/// Decade ticks of a log10 axis.
#[derive(Debug, Clone, PartialEq)]
pub struct LogTicks {
    pub min: f64,
    pub max: f64,
    /// Powers of ten inside [min, max] (labelled).
    pub major: Vec<f64>,
    /// 2..9 times each power of ten inside [min, max] (unlabelled), when few decades are shown.
    pub minor: Vec<f64>,
}

/// Log ticks for positive data in [lo, hi]; with `widen`, the range is widened to whole decades.
pub fn log_ticks(lo: f64, hi: f64, widen: bool) -> LogTicks {
    let (mut lo, mut hi) = (lo.min(hi), lo.max(hi));
    if !(lo.is_finite() && lo > 0.0) {
        lo = if hi.is_finite() && hi > 0.0 {
            hi / 10.0
        } else {
            1.0
        };
    }
    if !(hi.is_finite() && hi > 0.0) {
        hi = lo * 10.0;
    }
    if hi <= lo * (1.0 + 1e-12) {
        hi = lo * 10.0;
    }
    let lo_exp = (lo.log10() + 1e-9).floor() as i32;
    let hi_exp = (hi.log10() - 1e-9).ceil() as i32;
    let (min, max) = if widen {
        (10f64.powi(lo_exp), 10f64.powi(hi_exp))
    } else {
        (lo, hi)
    };
    let inside = |v: f64| v >= min * (1.0 - 1e-9) && v <= max * (1.0 + 1e-9);
    let major: Vec<f64> = (lo_exp..=hi_exp)
        .map(|e| 10f64.powi(e))
        .filter(|&v| inside(v))
        .collect();
    let decades = hi_exp - lo_exp;
    let mut minor = Vec::new();
    if decades <= 6 {
        for e in (lo_exp - 1)..=hi_exp {
            for m in 2..=9 {
                let v = m as f64 * 10f64.powi(e);
                if inside(v) {
                    minor.push(v);
                }
            }
        }
    }
    LogTicks {
        min,
        max,
        major,
        minor,
    }
}

/// Label for a linear tick with the given step: enough decimals to tell ticks apart, plain
/// notation for ordinary magnitudes, scientific notation for very large or small ones.
pub fn format_linear(value: f64, step: f64) -> String {
    if value == 0.0 {
        return "0".to_string();
    }
    let magnitude = value.abs().max(step.abs());
    if magnitude >= 1e7 || magnitude < 1e-4 {
        let exp = magnitude.log10().floor() as i32;
        let digits = ((exp as f64 - step.log10()).ceil().max(0.0) as usize).min(6);
        let mantissa = value / 10f64.powi(exp);
        return format!("{:.*}e{}", digits, mantissa, exp);
    }
    let exp = step.log10().floor();
    // 2.5 x 10^k needs one digit more than 10^k.
    let scaled = step / 10f64.powf(exp);
    let extra = if (scaled - 2.5).abs() < 1e-9 {
        1.0
    } else {
        0.0
    };
    let decimals = (extra - exp).max(0.0) as usize;
    format!("{:.*}", decimals.min(10), value)
}

/// Exponent of a power of ten (for log labels written as 10^n).
pub fn decade_exponent(value: f64) -> i32 {
    value.log10().round() as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_nice(step: f64) -> bool {
        let scaled = step / 10f64.powf(step.log10().floor());
        [1.0, 2.0, 2.5, 5.0]
            .iter()
            .any(|f| (scaled - f).abs() < 1e-9)
    }

    #[test]
    fn nice_steps_are_one_two_two_and_a_half_or_five() {
        assert_eq!(nice_step(0.13), 0.2);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(22.0), 25.0);
        assert_eq!(nice_step(15000.0), 20000.0);
        for raw in [1e-7, 0.0033, 0.9, 1.0, 1.01, 47.0, 123456.0] {
            let s = nice_step(raw);
            assert!(
                is_nice(s) && s >= raw * (1.0 - 1e-12) && s < raw * 2.51,
                "raw {raw} -> {s}"
            );
        }
    }

    #[test]
    fn loose_ticks_cover_the_data_range() {
        for (lo, hi) in [
            (0.0, 150000.0),
            (-0.37, 2.1),
            (18999.0, 103159.0),
            (1e-6, 3.3e-6),
            (-5.0, -4.9),
            (3.0, 3.0),
        ] {
            let t = loose_linear(lo, hi, 6);
            assert!(
                t.min <= lo.min(hi) && t.max >= lo.max(hi),
                "{lo}..{hi}: {t:?}"
            );
            assert!(is_nice(t.step));
            assert!(
                t.values.len() >= 3 && t.values.len() <= 13,
                "{lo}..{hi}: {t:?}"
            );
            assert!((t.values[0] - t.min).abs() < 1e-9 * t.step.max(1e-300) * 1e3);
            assert!((t.values.last().unwrap() - t.max).abs() < 1e-6 * t.step);
            for w in t.values.windows(2) {
                assert!(((w[1] - w[0]) / t.step - 1.0).abs() < 1e-9);
            }
        }
        let t = loose_linear(0.0, 150000.0, 6);
        assert_eq!(
            t.values,
            vec![0.0, 25000.0, 50000.0, 75000.0, 100000.0, 125000.0, 150000.0]
        );
    }

    #[test]
    fn non_finite_ranges_fall_back_to_a_usable_axis() {
        let t = loose_linear(f64::NAN, f64::INFINITY, 5);
        assert!(t.min < t.max && t.values.len() >= 2);
        let t = loose_linear(f64::NAN, 4.0, 5);
        assert!(t.min <= 4.0 && t.max >= 4.0);
    }

    #[test]
    fn log_ticks_sit_on_decades() {
        let t = log_ticks(2.0e4, 7.5e6, true);
        assert_eq!(t.min, 1e4);
        assert_eq!(t.max, 1e7);
        assert_eq!(t.major.len(), 4);
        for (v, e) in t.major.iter().zip(4..) {
            assert!((v / 10f64.powi(e) - 1.0).abs() < 1e-12);
            assert_eq!(decade_exponent(*v), e);
        }
        assert!(t.minor.contains(&2e4) && t.minor.contains(&9e6));
        assert!(t.minor.iter().all(|&v| v > t.min && v < t.max));
        // An exact decade as the upper bound is not widened by one more decade.
        let t = log_ticks(1e3, 1e5, true);
        assert_eq!((t.min, t.max), (1e3, 1e5));
    }

    #[test]
    fn labels_have_the_right_number_of_decimals() {
        assert_eq!(format_linear(25000.0, 25000.0), "25000");
        assert_eq!(format_linear(0.5, 0.5), "0.5");
        assert_eq!(format_linear(0.25, 0.25), "0.25");
        assert_eq!(format_linear(-0.2, 0.1), "-0.2");
        assert_eq!(format_linear(1.0, 0.2), "1.0");
        assert_eq!(format_linear(2.0e7, 1.0e7), "2e7");
        assert_eq!(format_linear(2.5e-6, 5e-7), "2.5e-6");
    }
}
