//! Start-up transient detection: where the orbit becomes stationary.
//!
//! The record is cut into consecutive windows of equal length (the caller chooses a whole number
//! of revolutions spanning a few whirl periods, so every window sees the same mix of components).
//! Each window's size is its RMS orbit radius about the window's mean position,
//! sqrt(mean |z - mean z|^2): for a sum of circular components it is sqrt(sum r_k^2) whatever
//! their relative phases, so incommensurate whirl lines do not make it jitter the way a
//! window's peak-to-peak does. The reference is the mean over the last `reference_windows`
//! windows; the orbit has settled at the start of the earliest window from which every later
//! window stays within `tolerance` (relative) of the reference, in RMS radius and in maximum
//! diameter alike: the RMS radius tracks the energy of the orbit, the diameter its peak-to-peak
//! (a decaying component adds to the RMS only in quadrature, to the diameter linearly).
//! Rather than a fixed cut, the excluded start-up transient is exactly what precedes that window.

use super::orbit::max_diameter;
use super::ResultsError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettleOptions {
    /// Samples per window (>= 4).
    pub window_samples: usize,
    /// Relative band around the reference diameter, e.g. 0.05.
    pub tolerance: f64,
    /// Windows averaged for the reference, and the fewest stationary windows that count as
    /// settled (>= 2).
    pub reference_windows: usize,
}

/// Orbit size of one window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindowSize {
    /// Time of the window's first sample [s].
    pub start: f64,
    /// Time of the window's last sample [s].
    pub end: f64,
    /// RMS orbit radius about the window's mean position [m] (the stationarity statistic).
    pub rms_radius: f64,
    /// Maximum orbit diameter within the window [m] (for reports).
    pub diameter: f64,
}

/// RMS distance of the points from their mean.
pub fn rms_radius(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    if n == 0 {
        return 0.0;
    }
    let (mx, my) = (
        x[..n].iter().sum::<f64>() / n as f64,
        y[..n].iter().sum::<f64>() / n as f64,
    );
    let s: f64 = x[..n]
        .iter()
        .zip(&y[..n])
        .map(|(a, b)| (a - mx).powi(2) + (b - my).powi(2))
        .sum();
    (s / n as f64).sqrt()
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settling {
    /// The orbit is stationary (within tolerance) over at least `reference_windows` windows at
    /// the end of the record.
    pub settled: bool,
    /// Index of the first sample after the start-up transient (the start of the first
    /// stationary window; for an unsettled record, the start of the last `reference_windows`).
    pub start_index: usize,
    /// Time of that sample [s].
    pub settle_time: f64,
    /// Reference RMS radius [m] (mean of the last windows).
    pub reference_rms_radius: f64,
    /// Reference maximum diameter [m] (mean of the last windows).
    pub reference_diameter: f64,
    pub windows: Vec<WindowSize>,
    pub tolerance: f64,
}

/// Detect the end of the start-up transient in the orbit (t[i], x[i], y[i]).
pub fn detect_settling(
    t: &[f64],
    x: &[f64],
    y: &[f64],
    options: &SettleOptions,
) -> Result<Settling, ResultsError> {
    let n = t.len();
    if x.len() != n || y.len() != n {
        return Err(ResultsError::invalid(
            "orbit",
            format!("t, x, y have {n}, {}, {} samples", x.len(), y.len()),
        ));
    }
    let w = options.window_samples;
    if w < 4 {
        return Err(ResultsError::invalid(
            "window",
            format!("{w} samples: expected at least 4"),
        ));
    }
    if !(options.tolerance > 0.0 && options.tolerance < 1.0) {
        return Err(ResultsError::invalid(
            "tolerance",
            format!("{}: expected a fraction in (0, 1)", options.tolerance),
        ));
    }
    let r = options.reference_windows.max(2);
    let m = n / w;
    if m < r + 1 {
        return Err(ResultsError::invalid(
            "record",
            format!(
                "{n} samples make {m} windows of {w}: at least {} are needed (a longer run or a shorter window)",
                r + 1
            ),
        ));
    }
    // Windows are aligned to the end of the record, so the stationary tail is fully used; the
    // incomplete remainder is at the start, inside the transient.
    let offset = n - m * w;
    let windows: Vec<WindowSize> = (0..m)
        .map(|i| {
            let (a, b) = (offset + i * w, offset + (i + 1) * w);
            WindowSize {
                start: t[a],
                end: t[b - 1],
                rms_radius: rms_radius(&x[a..b], &y[a..b]),
                diameter: max_diameter(&x[a..b], &y[a..b]),
            }
        })
        .collect();
    let reference = windows[m - r..].iter().map(|w| w.rms_radius).sum::<f64>() / r as f64;
    let ref_diameter = windows[m - r..].iter().map(|w| w.diameter).sum::<f64>() / r as f64;
    let close = |v: f64, reference: f64| (v - reference).abs() <= options.tolerance * reference;
    let within = |w: &WindowSize| close(w.rms_radius, reference) && close(w.diameter, ref_diameter);
    let mut first = m;
    for i in (0..m).rev() {
        if within(&windows[i]) {
            first = i;
        } else {
            break;
        }
    }
    let settled = reference > 0.0 && first <= m - r;
    let first = if settled { first } else { m - r };
    let start_index = offset + first * w;
    Ok(Settling {
        settled,
        start_index,
        settle_time: t[start_index],
        reference_rms_radius: reference,
        reference_diameter: ref_diameter,
        windows,
        tolerance: options.tolerance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_pure_circle_is_settled_from_the_first_window() {
        let dt = 1e-4;
        let t: Vec<f64> = (0..2000).map(|i| i as f64 * dt).collect();
        let x: Vec<f64> = t.iter().map(|t| (2.0 * PI * 100.0 * t).cos()).collect();
        let y: Vec<f64> = t.iter().map(|t| (2.0 * PI * 100.0 * t).sin()).collect();
        let s = detect_settling(
            &t,
            &x,
            &y,
            &SettleOptions {
                window_samples: 200,
                tolerance: 0.01,
                reference_windows: 3,
            },
        )
        .unwrap();
        assert!(s.settled);
        assert_eq!(s.start_index, 0);
        assert!((s.reference_rms_radius - 1.0).abs() < 1e-9);
    }

    #[test]
    fn growing_orbit_never_settles_and_short_records_are_rejected() {
        let dt = 1e-4;
        let t: Vec<f64> = (0..2000).map(|i| i as f64 * dt).collect();
        let r = |t: f64| (t / 0.05).exp();
        let x: Vec<f64> = t
            .iter()
            .map(|&t| r(t) * (2.0 * PI * 100.0 * t).cos())
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| r(t) * (2.0 * PI * 100.0 * t).sin())
            .collect();
        let opts = SettleOptions {
            window_samples: 200,
            tolerance: 0.02,
            reference_windows: 3,
        };
        let s = detect_settling(&t, &x, &y, &opts).unwrap();
        assert!(!s.settled);
        assert_eq!(s.start_index, 1400);
        assert!(detect_settling(&t[..500], &x[..500], &y[..500], &opts).is_err());
    }
}
