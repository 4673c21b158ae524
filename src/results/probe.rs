//! The whole analysis of one probe record: window length from the whirl content, start-up
//! transient, orbit size after it, whirl lines and the limit-cycle state.
//!
//! Window length: the smallest whole number of revolutions (at least `min_window_revolutions`)
//! spanning `whirl_periods_per_window` periods of the slowest significant line of the record's
//! second half; doubled while the record does not pass the stationarity test and at least
//! `reference_windows + 3` windows remain.

use super::limit_cycle::{classify, LimitCycle};
use super::orbit::{orbit_size, OrbitSize};
use super::settle::{detect_settling, SettleOptions, Settling};
use super::spectrum::{dominant_subsynchronous, whirl_lines, LineOptions, WhirlLine};
use super::ResultsError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisOptions {
    /// Relative band of the stationarity test (see `settle`).
    pub tolerance: f64,
    /// Windows in the stationarity reference.
    pub reference_windows: usize,
    /// Shortest window in revolutions.
    pub min_window_revolutions: usize,
    /// Whirl periods of the slowest significant line a window should span.
    pub whirl_periods_per_window: f64,
    /// Lines weaker than this fraction of the strongest do not set the window length.
    pub window_line_fraction: f64,
    /// Lines below this fraction of running speed count as sub-synchronous.
    pub subsynchronous_below: f64,
    pub lines: LineOptions,
    /// The whirl lines come from at most this many of the record's last samples (the settled
    /// window's end): the spectrum's cost stays bounded on long runs, and 65,536 samples (0.66 s
    /// at the default 10 us) resolve lines 3 Hz apart, a two-hundredth of running speed at
    /// 40,000 rpm.
    pub max_spectrum_samples: usize,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            tolerance: 0.05,
            reference_windows: 3,
            min_window_revolutions: 4,
            whirl_periods_per_window: 2.0,
            window_line_fraction: 0.1,
            subsynchronous_below: 0.95,
            lines: LineOptions::default(),
            max_spectrum_samples: 1 << 16,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrbitAnalysis {
    /// Window length used by the stationarity test [revolutions].
    pub window_revolutions: usize,
    pub settling: Settling,
    /// Revolutions from the record start to the settle time.
    pub settle_revolutions: f64,
    /// Orbit size over the record after the start-up transient.
    pub orbit: OrbitSize,
    /// Whirl lines after the transient, strongest first ...
    pub lines: Vec<WhirlLine>,
    /// ... from the samples from this index on (the settled window's last
    /// `max_spectrum_samples` at most).
    pub spectrum_start_index: usize,
    /// Strongest line below `subsynchronous_below` x running speed.
    pub subsynchronous: Option<WhirlLine>,
    pub limit_cycle: LimitCycle,
}

/// Analyse the orbit (t[i], x[i], y[i]) sampled uniformly with the shaft at `running_hz` [Hz].
pub fn analyse_orbit(
    t: &[f64],
    x: &[f64],
    y: &[f64],
    running_hz: f64,
    options: &AnalysisOptions,
) -> Result<OrbitAnalysis, ResultsError> {
    let n = t.len();
    if n < 16 || x.len() != n || y.len() != n {
        return Err(ResultsError::invalid(
            "orbit",
            format!(
                "t, x, y have {n}, {}, {} samples: expected equal lengths of at least 16",
                x.len(),
                y.len()
            ),
        ));
    }
    if !(running_hz.is_finite() && running_hz > 0.0) {
        return Err(ResultsError::invalid(
            "running speed",
            format!("{running_hz} Hz: expected a positive speed"),
        ));
    }
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    let period = 1.0 / running_hz;
    let revolutions = (t[n - 1] - t[0]) / period;
    // Window length: a whole number of revolutions spanning a few periods of the slowest
    // significant whirl line of the second half, but short enough for enough windows.
    let half = (n / 2).max(n.saturating_sub(options.max_spectrum_samples.max(16)));
    let late = whirl_lines(&x[half..], &y[half..], dt, &options.lines)?;
    let strongest = late.first().map_or(0.0, |l| l.amplitude);
    let slowest = late
        .iter()
        .filter(|l| l.amplitude >= options.window_line_fraction * strongest)
        .map(|l| l.frequency_hz.abs())
        .fold(f64::INFINITY, f64::min);
    let wanted = if slowest.is_finite() && slowest > 0.0 {
        // Rounded up, but a refined 0.4x line at 0.39999x still gives 5, not 6, revolutions.
        (options.whirl_periods_per_window * running_hz / slowest - 1e-3).ceil() as usize
    } else {
        0
    };
    let needed_windows = options.reference_windows + 3;
    let most = (revolutions / needed_windows as f64).floor() as usize;
    if most < 1 {
        return Err(ResultsError::invalid(
            "record",
            format!(
                "{revolutions:.1} revolutions: the start-up analysis needs at least {needed_windows} (a longer run)"
            ),
        ));
    }
    // An orbit whose amplitude is modulated (close lines beating) only looks stationary over
    // windows longer than the modulation: double the window until it does, while enough
    // windows remain. An orbit that never settles is judged on the shortest window.
    let first = wanted.max(options.min_window_revolutions).min(most).max(1);
    let settle_with = |revs: usize| {
        let window_samples = ((revs as f64 * period / dt).round() as usize).max(4);
        detect_settling(
            t,
            x,
            y,
            &SettleOptions {
                window_samples,
                tolerance: options.tolerance,
                reference_windows: options.reference_windows,
            },
        )
    };
    let mut window_revolutions = first;
    let mut settling = settle_with(first)?;
    let mut revs = first * 2;
    while !settling.settled && revs <= most {
        let candidate = settle_with(revs)?;
        if candidate.settled {
            window_revolutions = revs;
            settling = candidate;
        }
        revs *= 2;
    }
    let from = settling.start_index;
    let orbit = orbit_size(&x[from..], &y[from..]);
    let spectral_from = from.max(n.saturating_sub(options.max_spectrum_samples.max(16)));
    // On long records both spectra are of the same last samples.
    let lines = if spectral_from == half {
        late
    } else {
        whirl_lines(&x[spectral_from..], &y[spectral_from..], dt, &options.lines)?
    };
    let subsynchronous = dominant_subsynchronous(&lines, running_hz, options.subsynchronous_below);
    let limit_cycle = classify(&settling, period, t[0]);
    Ok(OrbitAnalysis {
        window_revolutions,
        settle_revolutions: (settling.settle_time - t[0]) / period,
        settling,
        orbit,
        lines,
        spectrum_start_index: spectral_from,
        subsynchronous,
        limit_cycle,
    })
}
