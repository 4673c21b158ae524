//! Limit-cycle detection: has the orbit reached a bounded stationary state, and after how many
//! revolutions, or is it still growing or decaying?
//!
//! Built on the window sizes of `settle`: a settled record is stationary (a limit cycle when
//! self-excited whirl is present, a forced synchronous orbit otherwise: the spectrum tells which).
//! The trend of ln(RMS radius) over the stationary windows (or, unsettled, the second half of the
//! windows) gives a growth rate per revolution; a settled record whose trend drifts by more than
//! the tolerance across its stationary part counts as growing or decaying, by the trend's sign.

use super::settle::Settling;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OrbitState {
    /// Window sizes stay within tolerance to the end of the record.
    Stationary,
    Growing,
    Decaying,
    /// No orbit (zero size) or too few windows to tell.
    Undetermined,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitCycle {
    pub state: OrbitState,
    /// A bounded stationary orbit was reached.
    pub reached: bool,
    /// Revolutions from the start of the record to the settle time (when reached).
    pub after_revolutions: Option<f64>,
    /// Relative change of the window RMS radius per revolution (least-squares slope of its
    /// logarithm over the stationary windows, or the second half of the windows).
    pub growth_per_revolution: f64,
}

/// Classify the orbit from its settling analysis; `revolution_period` [s] = 2 pi / shaft speed,
/// `record_start` [s] = time of the first sample.
pub fn classify(settling: &Settling, revolution_period: f64, record_start: f64) -> LimitCycle {
    let w = &settling.windows;
    // Trend over the stationary part when there is one (at least two windows), else over the
    // second half of the record.
    let settled_from = w
        .iter()
        .position(|s| s.start >= settling.settle_time)
        .unwrap_or(w.len());
    let from = if settling.settled && w.len() - settled_from >= 2 {
        settled_from
    } else {
        w.len() / 2
    };
    let tail: Vec<(f64, f64)> = w[from..]
        .iter()
        .filter(|s| s.rms_radius > 0.0)
        .map(|s| (0.5 * (s.start + s.end), s.rms_radius.ln()))
        .collect();
    let slope = if tail.len() >= 2 {
        let n = tail.len() as f64;
        let (mt, ml) = (
            tail.iter().map(|p| p.0).sum::<f64>() / n,
            tail.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let (sxy, sxx) = tail.iter().fold((0.0, 0.0), |(a, b), p| {
            (a + (p.0 - mt) * (p.1 - ml), b + (p.0 - mt).powi(2))
        });
        if sxx > 0.0 {
            sxy / sxx
        } else {
            0.0
        }
    } else {
        0.0
    };
    let growth = slope * revolution_period;
    let period_ok = revolution_period.is_finite() && revolution_period > 0.0;
    // A settled record must also not drift by more than the tolerance across its stationary
    // part (a slow growth can keep neighbouring windows within the band).
    let span = match (tail.first(), tail.last()) {
        (Some(a), Some(b)) => b.0 - a.0,
        _ => 0.0,
    };
    let drift_ok = (slope * span).abs() <= settling.tolerance;
    let state = if settling.reference_rms_radius <= 0.0 || tail.len() < 2 {
        OrbitState::Undetermined
    } else if settling.settled && drift_ok {
        OrbitState::Stationary
    } else if growth > 0.0 {
        OrbitState::Growing
    } else {
        OrbitState::Decaying
    };
    let reached = state == OrbitState::Stationary;
    LimitCycle {
        state,
        reached,
        after_revolutions: (reached && period_ok)
            .then(|| (settling.settle_time - record_start) / revolution_period),
        growth_per_revolution: if period_ok { growth } else { f64::NAN },
    }
}

#[cfg(test)]
mod tests {
    use super::super::settle::{detect_settling, SettleOptions};
    use super::*;
    use std::f64::consts::PI;

    fn run(rate: f64) -> LimitCycle {
        let dt = 1e-4;
        let t: Vec<f64> = (0..3000).map(|i| i as f64 * dt).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&t| (rate * t).exp() * (2.0 * PI * 100.0 * t).cos())
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| (rate * t).exp() * (2.0 * PI * 100.0 * t).sin())
            .collect();
        let s = detect_settling(
            &t,
            &x,
            &y,
            &SettleOptions {
                window_samples: 200,
                tolerance: 0.02,
                reference_windows: 3,
            },
        )
        .unwrap();
        classify(&s, 0.01, 0.0)
    }

    #[test]
    fn growth_decay_and_stationary_orbits_are_told_apart() {
        let g = run(20.0);
        assert_eq!(g.state, OrbitState::Growing);
        assert!(!g.reached && g.after_revolutions.is_none());
        // ln growth 20 /s over 0.01 s per revolution = 0.2 per revolution.
        assert!((g.growth_per_revolution - 0.2).abs() < 0.01, "{g:?}");
        assert_eq!(run(-20.0).state, OrbitState::Decaying);
        let s = run(0.0);
        assert_eq!(s.state, OrbitState::Stationary);
        assert_eq!(s.after_revolutions, Some(0.0));
    }
}
