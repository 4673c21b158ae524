//! Whirl spectrum of the complex orbit signal z = x + i y.
//!
//! Positive frequencies turn from x to y, the sense of positive spin: forward whirl. Negative
//! frequencies are backward whirl. A circular orbit z = r exp(i 2 pi f t) shows one line of
//! amplitude r at +f (f > 0 forward); a line's amplitude is the radius of that circular
//! component. An elliptical 1x orbit is the sum of a forward and a smaller backward circle.
//!
//! Method: the mean (static offset, e.g. gravity sag) is removed, a Hann window applied, the
//! record zero-padded to a power of two at least twice its length (finer bins), then a radix-2
//! FFT. Peaks are refined between bins by maximising the windowed DTFT, which also gives their
//! amplitude free of the window's scalloping loss.

use super::fft::{dtft_peak, fft_forward, hann, next_power_of_two, Complex64};
use super::ResultsError;
use serde::{Deserialize, Serialize};

/// Whirl direction of a spectral line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    Forward,
    Backward,
}

impl Whirl {
    pub fn name(self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
        }
    }
}

/// One spectral line (a circular whirl component).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WhirlLine {
    /// Signed frequency [Hz]: > 0 forward, < 0 backward.
    pub frequency_hz: f64,
    /// Radius of the circular component [m] (amplitude of z).
    pub amplitude: f64,
    pub direction: Whirl,
}

impl WhirlLine {
    /// Whirl frequency over running speed, signed like the frequency (1x forward = +1).
    pub fn order(&self, running_hz: f64) -> f64 {
        self.frequency_hz / running_hz
    }
}

/// Amplitude spectrum on the zero-padded grid, frequencies ascending from -fs/2 to fs/2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    pub frequency_hz: Vec<f64>,
    /// Window-normalised amplitude |Z| / sum(w) [m]: a bin-centred circle of radius r reads r.
    pub amplitude: Vec<f64>,
    /// 1 / record length [Hz]: lines closer than about 2 of these are not separated.
    pub resolution_hz: f64,
    /// Record length used [s].
    pub duration: f64,
}

/// Options of the line search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineOptions {
    /// Lines weaker than this fraction of the strongest are dropped. The Hann window's highest
    /// side lobe is 2.7 % of its main lobe, so thresholds below 3 % may report side lobes.
    pub relative_threshold: f64,
    /// At most this many lines, strongest first.
    pub max_lines: usize,
}

impl Default for LineOptions {
    fn default() -> Self {
        LineOptions {
            relative_threshold: 0.03,
            max_lines: 8,
        }
    }
}

/// A uniformly sampled orbit record with its window, ready for spectra and line search.
struct Prepared {
    /// Windowed, mean-free samples, real and imaginary parts apart (the DTFT vectorises).
    re: Vec<f64>,
    im: Vec<f64>,
    window_sum: f64,
    dt: f64,
}

fn prepare(x: &[f64], y: &[f64], dt: f64) -> Result<Prepared, ResultsError> {
    let n = x.len();
    if y.len() != n {
        return Err(ResultsError::invalid(
            "orbit",
            format!("x has {n} samples, y has {}", y.len()),
        ));
    }
    if n < 8 {
        return Err(ResultsError::invalid(
            "orbit",
            format!("{n} samples: a spectrum needs at least 8"),
        ));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(ResultsError::invalid(
            "sample interval",
            format!("{dt} s: expected a finite positive interval"),
        ));
    }
    if x.iter().chain(y).any(|v| !v.is_finite()) {
        return Err(ResultsError::invalid("orbit", "non-finite samples".into()));
    }
    let (mx, my) = (
        x.iter().sum::<f64>() / n as f64,
        y.iter().sum::<f64>() / n as f64,
    );
    let window = hann(n);
    let window_sum = window.iter().sum();
    let re = x.iter().zip(&window).map(|(a, w)| w * (a - mx)).collect();
    let im = y.iter().zip(&window).map(|(b, w)| w * (b - my)).collect();
    Ok(Prepared {
        re,
        im,
        window_sum,
        dt,
    })
}

impl Prepared {
    fn spectrum(&self) -> Spectrum {
        let n = self.re.len();
        let nfft = next_power_of_two(2 * n);
        let mut buf = vec![Complex64::new(0.0, 0.0); nfft];
        for (b, (re, im)) in buf.iter_mut().zip(self.re.iter().zip(&self.im)) {
            *b = Complex64::new(*re, *im);
        }
        fft_forward(&mut buf);
        let df = 1.0 / (nfft as f64 * self.dt);
        // Reorder so frequencies ascend: bins nfft/2.. are the negative ones.
        let half = nfft / 2;
        let (mut f, mut a) = (Vec::with_capacity(nfft), Vec::with_capacity(nfft));
        for k in (half..nfft).chain(0..half) {
            let signed = if k >= half {
                k as f64 - nfft as f64
            } else {
                k as f64
            };
            f.push(signed * df);
            a.push((buf[k].re * buf[k].re + buf[k].im * buf[k].im).sqrt() / self.window_sum);
        }
        Spectrum {
            frequency_hz: f,
            amplitude: a,
            resolution_hz: 1.0 / (n as f64 * self.dt),
            duration: n as f64 * self.dt,
        }
    }

    /// The local maximum of the windowed DTFT's magnitude in [a, b] Hz, from `start`: its
    /// frequency and window-normalised amplitude.
    fn refine(&self, a: f64, b: f64, start: f64) -> (f64, f64) {
        let (f, magnitude) = dtft_peak(&self.re, &self.im, self.dt, a, b, start);
        (f, magnitude / self.window_sum)
    }
}

/// Amplitude spectrum of z = x + i y sampled every `dt` seconds.
pub fn whirl_spectrum(x: &[f64], y: &[f64], dt: f64) -> Result<Spectrum, ResultsError> {
    Ok(prepare(x, y, dt)?.spectrum())
}

/// The strongest spectral lines of z = x + i y, strongest first. Lines inside the main lobe of
/// the removed mean (|f| < 2 / record length) are ignored: they are drift, not whirl.
pub fn whirl_lines(
    x: &[f64],
    y: &[f64],
    dt: f64,
    options: &LineOptions,
) -> Result<Vec<WhirlLine>, ResultsError> {
    let p = prepare(x, y, dt)?;
    let s = p.spectrum();
    let a = &s.amplitude;
    let df = s
        .frequency_hz
        .get(1)
        .map_or(0.0, |f1| f1 - s.frequency_hz[0]);
    let min_f = 2.0 * s.resolution_hz;
    let mut candidates: Vec<usize> = (1..a.len().saturating_sub(1))
        .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && s.frequency_hz[k].abs() >= min_f)
        .collect();
    candidates.sort_by(|&i, &j| a[j].total_cmp(&a[i]));
    let mut lines: Vec<WhirlLine> = Vec::new();
    let strongest = candidates.first().map_or(0.0, |&k| a[k]);
    for k in candidates {
        if lines.len() >= options.max_lines || a[k] < options.relative_threshold * strongest {
            break;
        }
        let f0 = s.frequency_hz[k];
        // Peaks within a main lobe of a stronger line are its shoulders, not new lines.
        if lines
            .iter()
            .any(|l| (l.frequency_hz - f0).abs() < 2.0 * s.resolution_hz)
        {
            continue;
        }
        let (f, amp) = p.refine(f0 - df, f0 + df, f0);
        if f.abs() < min_f || amp < options.relative_threshold * strongest {
            continue;
        }
        lines.push(WhirlLine {
            frequency_hz: f,
            amplitude: amp,
            direction: if f > 0.0 {
                Whirl::Forward
            } else {
                Whirl::Backward
            },
        });
    }
    lines.sort_by(|l, m| m.amplitude.total_cmp(&l.amplitude));
    Ok(lines)
}

/// The strongest line whose frequency magnitude is below `fraction_max` (e.g. 0.95) of the
/// running speed, forward or backward: the dominant sub-synchronous component.
pub fn dominant_subsynchronous(
    lines: &[WhirlLine],
    running_hz: f64,
    fraction_max: f64,
) -> Option<WhirlLine> {
    lines
        .iter()
        .filter(|l| l.frequency_hz.abs() < fraction_max * running_hz)
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn record(n: usize, dt: f64, parts: &[(f64, f64, f64)]) -> (Vec<f64>, Vec<f64>) {
        (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                parts.iter().fold((0.3, -0.2), |acc, &(r, f, ph)| {
                    let a = 2.0 * PI * f * t + ph;
                    (acc.0 + r * a.cos(), acc.1 + r * a.sin())
                })
            })
            .unzip()
    }

    #[test]
    fn forward_and_backward_lines_are_separated_with_their_amplitudes() {
        // 1x forward at 1000 Hz radius 2, 0.4x backward radius 0.5; off-bin frequencies.
        let dt = 1.0 / 31_000.0;
        let (x, y) = record(3001, dt, &[(2.0, 1000.0, 0.3), (0.5, -400.0, 1.1)]);
        let lines = whirl_lines(&x, &y, dt, &LineOptions::default()).unwrap();
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert_eq!(lines[0].direction, Whirl::Forward);
        assert!((lines[0].frequency_hz - 1000.0).abs() < 1e-3, "{lines:?}");
        assert!((lines[0].amplitude - 2.0).abs() < 2e-3);
        assert_eq!(lines[1].direction, Whirl::Backward);
        assert!((lines[1].frequency_hz + 400.0).abs() < 1e-2, "{lines:?}");
        assert!((lines[1].amplitude - 0.5).abs() < 2e-3);
        assert!((lines[1].order(1000.0) + 0.4).abs() < 1e-4);
        let sub = dominant_subsynchronous(&lines, 1000.0, 0.95).unwrap();
        assert_eq!(sub.direction, Whirl::Backward);
        let s = whirl_spectrum(&x, &y, dt).unwrap();
        let peak = s
            .amplitude
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, _)| s.frequency_hz[k])
            .unwrap();
        assert!((peak - 1000.0).abs() < s.resolution_hz, "{peak}");
        assert!(s.frequency_hz.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn bad_records_are_rejected() {
        assert!(whirl_spectrum(&[0.0; 4], &[0.0; 4], 1e-3).is_err());
        assert!(whirl_spectrum(&[0.0; 10], &[0.0; 9], 1e-3).is_err());
        assert!(whirl_spectrum(&[0.0; 10], &[0.0; 10], 0.0).is_err());
        let mut x = vec![0.0; 10];
        x[3] = f64::NAN;
        assert!(whirl_spectrum(&x, &[0.0; 10], 1e-3).is_err());
        // A still orbit has no lines.
        assert!(
            whirl_lines(&[1.0; 64], &[2.0; 64], 1e-3, &LineOptions::default())
                .unwrap()
                .is_empty()
        );
    }
}
