//! Complex FFTs (by rustfft: SIMD kernels, 3 to 8 times faster than the radix-2 transform this
//! module used to carry, see examples/bench_fft.rs) and the windowed DTFT at one frequency, which
//! the spectra use to refine peaks between bins.

use std::f64::consts::PI;

pub use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

/// A complex sample as (re, im). Kept as a plain pair so the results layer needs no numeric crate.
pub type Complex = (f64, f64);

/// Smallest power of two >= n (1 for n = 0).
pub fn next_power_of_two(n: usize) -> usize {
    n.max(1).next_power_of_two()
}

/// Forward DFT X_k = sum_n x_n exp(-2 pi i k n / N) in place, any length (rustfft; planned per
/// call: for one-off spectra, not for hot loops, which keep their own plans).
pub fn fft_forward(data: &mut [Complex64]) {
    if data.len() > 1 {
        FftPlanner::new().plan_fft_forward(data.len()).process(data);
    }
}

/// The same on (re, im) pairs. `data.len()` must be a power of two (the callers' zero padding;
/// returns false otherwise and leaves the data untouched).
pub fn fft_in_place(data: &mut [Complex]) -> bool {
    let n = data.len();
    if n == 0 || !n.is_power_of_two() {
        return false;
    }
    let mut buf: Vec<Complex64> = data
        .iter()
        .map(|&(re, im)| Complex64::new(re, im))
        .collect();
    fft_forward(&mut buf);
    for (d, b) in data.iter_mut().zip(&buf) {
        *d = (b.re, b.im);
    }
    true
}

/// exp(-2 pi i k / m) for k < m / 2 (the whirl estimate recombines short transforms with them).
pub fn twiddle_table(m: usize) -> Vec<Complex> {
    (0..m / 2)
        .map(|k| {
            let a = -2.0 * PI * k as f64 / m as f64;
            (a.cos(), a.sin())
        })
        .collect()
}

/// Windowed DTFT of uniformly sampled `z` at frequency `f` [Hz]: sum_n w_n z_n exp(-2 pi i f n dt).
pub fn dtft_at(z: &[Complex], window: &[f64], dt: f64, f: f64) -> Complex {
    let step = -2.0 * PI * f * dt;
    let (sr, si) = (step.cos(), step.sin());
    let (mut c, mut s) = (1.0, 0.0);
    let (mut re, mut im) = (0.0, 0.0);
    for (n, (zn, wn)) in z.iter().zip(window).enumerate() {
        re += wn * (zn.0 * c - zn.1 * s);
        im += wn * (zn.0 * s + zn.1 * c);
        // Re-seed the rotating phasor now and then: the recurrence drifts over long records.
        if n % 1024 == 1023 {
            let a = step * (n + 1) as f64;
            (c, s) = (a.cos(), a.sin());
        } else {
            let c_next = c * sr - s * si;
            s = c * si + s * sr;
            c = c_next;
        }
    }
    (re, im)
}

/// Hann window of length n (periodic form, sums to n/2).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive_dft(x: &[Complex]) -> Vec<Complex> {
        let n = x.len();
        (0..n)
            .map(|k| {
                x.iter().enumerate().fold((0.0, 0.0), |acc, (j, v)| {
                    let a = -2.0 * PI * (k * j) as f64 / n as f64;
                    (
                        acc.0 + v.0 * a.cos() - v.1 * a.sin(),
                        acc.1 + v.0 * a.sin() + v.1 * a.cos(),
                    )
                })
            })
            .collect()
    }

    #[test]
    fn fft_matches_naive_dft() {
        for n in [1usize, 2, 4, 8, 64, 256] {
            let x: Vec<Complex> = (0..n)
                .map(|i| {
                    (
                        (i as f64 * 0.37).sin() + 0.1 * i as f64,
                        (i as f64 * 1.3).cos(),
                    )
                })
                .collect();
            let mut y = x.clone();
            assert!(fft_in_place(&mut y));
            for (a, b) in y.iter().zip(naive_dft(&x)) {
                assert!(
                    (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9,
                    "n={n}"
                );
            }
        }
        let mut odd = vec![(0.0, 0.0); 6];
        assert!(!fft_in_place(&mut odd), "not a power of two");
    }

    #[test]
    fn fft_forward_matches_naive_dft_for_any_length() {
        for n in [1usize, 3, 12, 128, 1000] {
            let x: Vec<Complex> = (0..n)
                .map(|i| {
                    (
                        (i as f64 * 0.71).cos() - 0.02 * i as f64,
                        (i as f64 * 0.23).sin(),
                    )
                })
                .collect();
            let mut y: Vec<Complex64> = x.iter().map(|&(re, im)| Complex64::new(re, im)).collect();
            fft_forward(&mut y);
            for (a, b) in y.iter().zip(naive_dft(&x)) {
                assert!(
                    (a.re - b.0).abs() < 1e-9 && (a.im - b.1).abs() < 1e-9,
                    "n={n}"
                );
            }
        }
    }

    #[test]
    fn dtft_agrees_with_fft_bins_over_long_records() {
        let n = 4096;
        let dt = 1e-4;
        let x: Vec<Complex> = (0..n)
            .map(|i| ((i as f64 * 0.011).cos(), (i as f64 * 0.029).sin()))
            .collect();
        let ones = vec![1.0; n];
        let mut y = x.clone();
        fft_in_place(&mut y);
        for k in [0usize, 3, 100, 4000] {
            let f = k as f64 / (n as f64 * dt);
            let d = dtft_at(&x, &ones, dt, f);
            assert!(
                (d.0 - y[k].0).abs() < 1e-8 && (d.1 - y[k].1).abs() < 1e-8,
                "bin {k}"
            );
        }
        assert!((hann(8).iter().sum::<f64>() - 4.0).abs() < 1e-12);
    }
}
