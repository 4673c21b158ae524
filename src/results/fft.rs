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

/// Forward DFT X_k = sum_n x_n exp(-2 pi i k n / N) in place, any length (rustfft). Plans are
/// kept per thread and length: planning computes the twiddle factors, which for the long records
/// of a transient costs as much as the transform itself.
pub fn fft_forward(data: &mut [Complex64]) {
    thread_local! {
        static PLANNER: std::cell::RefCell<FftPlanner<f64>> = std::cell::RefCell::new(FftPlanner::new());
    }
    if data.len() > 1 {
        let plan = PLANNER.with(|p| p.borrow_mut().plan_fft_forward(data.len()));
        plan.process(data);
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

/// Moments of the DTFT of the (already windowed) samples v_n = re_n + i im_n at the angular
/// frequency `theta` [rad per sample]: S_j = sum_n m^j v_n exp(-i theta m) for j < J, with the
/// centred index m = n - (N - 1) / 2 (a pure phase factor on S_0; it keeps the derivative sums
/// small). dS_0/dtheta = -i S_1 and d2S_0/dtheta2 = -S_2, so J = 3 gives what a Newton step on
/// |S_0|^2 needs in one pass. Four interleaved phasor chains, re-seeded every 4096 samples
/// (the recurrence's round-off grows like its length times 1e-16), keep the lanes independent
/// (SIMD).
pub fn dtft_moments<const J: usize>(re: &[f64], im: &[f64], theta: f64) -> [Complex; J] {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above).
        return unsafe { dtft_moments_avx2(re, im, theta) };
    }
    dtft_moments_lanes(re, im, theta)
}

/// The kernel with 4-wide AVX2 arithmetic: plain multiplies and adds (no fused multiply-add),
/// so the values are the same as the scalar build's.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn dtft_moments_avx2<const J: usize>(re: &[f64], im: &[f64], theta: f64) -> [Complex; J] {
    dtft_moments_lanes(re, im, theta)
}

#[inline(always)]
fn dtft_moments_lanes<const J: usize>(re: &[f64], im: &[f64], theta: f64) -> [Complex; J] {
    const LANES: usize = 4;
    const RESEED: usize = 1024;
    let n = re.len().min(im.len());
    let (re, im) = (&re[..n], &im[..n]);
    let centre = 0.5 * (n as f64 - 1.0);
    let phasor = |k: usize| {
        let (s, c) = (-theta * (k as f64 - centre)).sin_cos();
        (c, s)
    };
    let seed = |k: usize| {
        let ph: [Complex; LANES] = std::array::from_fn(|r| phasor(k + r));
        (ph.map(|p| p.0), ph.map(|p| p.1))
    };
    let (ai, ar) = (-theta * LANES as f64).sin_cos();
    let (mut cr, mut ci) = seed(0);
    let mut m: [f64; LANES] = std::array::from_fn(|r| r as f64 - centre);
    let (mut sr, mut si) = ([[0.0; LANES]; J], [[0.0; LANES]; J]);
    let re_chunks = re.chunks_exact(LANES);
    let n_full = n - re_chunks.remainder().len();
    for (k, (zr, zi)) in re_chunks.zip(im.chunks_exact(LANES)).enumerate() {
        // Whole lane arrays, one operation at a time (vector registers).
        let (Ok(zr), Ok(zi)) = (<&[f64; LANES]>::try_from(zr), <&[f64; LANES]>::try_from(zi))
        else {
            break;
        };
        let mut vr: [f64; LANES] = std::array::from_fn(|r| zr[r] * cr[r] - zi[r] * ci[r]);
        let mut vi: [f64; LANES] = std::array::from_fn(|r| zr[r] * ci[r] + zi[r] * cr[r]);
        for j in 0..J {
            sr[j] = std::array::from_fn(|r| sr[j][r] + vr[r]);
            si[j] = std::array::from_fn(|r| si[j][r] + vi[r]);
            if j + 1 < J {
                vr = std::array::from_fn(|r| vr[r] * m[r]);
                vi = std::array::from_fn(|r| vi[r] * m[r]);
            }
        }
        m = std::array::from_fn(|r| m[r] + LANES as f64);
        if k % RESEED == RESEED - 1 {
            (cr, ci) = seed(LANES * (k + 1));
        } else {
            for r in 0..LANES {
                (cr[r], ci[r]) = (cr[r] * ar - ci[r] * ai, cr[r] * ai + ci[r] * ar);
            }
        }
    }
    let mut out = [(0.0, 0.0); J];
    for j in 0..J {
        out[j] = (sr[j].iter().sum(), si[j].iter().sum());
    }
    for k in n_full..n {
        let (c, s) = phasor(k);
        let (mut vr, mut vi) = (re[k] * c - im[k] * s, re[k] * s + im[k] * c);
        for o in out.iter_mut() {
            o.0 += vr;
            o.1 += vi;
            vr *= k as f64 - centre;
            vi *= k as f64 - centre;
        }
    }
    out
}

/// The local maximum of |S(f)| (S the DTFT of the windowed samples `re` + i `im`, taken every `dt`
/// seconds) in [lo, hi] Hz, from `start`: safeguarded Newton steps on |S|^2 (a bisection step
/// whenever Newton would leave the bracket or the curvature is not negative), until a step is
/// below 1e-5 of a bin. Returns the frequency of the last step and |S| one step before (off by
/// the square of that step: below 1e-10 relative). Two to four passes over the samples, where
/// a golden-section search needs forty.
pub fn dtft_peak(re: &[f64], im: &[f64], dt: f64, lo: f64, hi: f64, start: f64) -> (f64, f64) {
    let per_hz = 2.0 * PI * dt;
    let n = re.len().min(im.len()).max(1);
    let tolerance = 1e-5 * 2.0 * PI / n as f64;
    let (mut a, mut b) = (lo * per_hz, hi * per_hz);
    let mut theta = (start * per_hz).clamp(a, b);
    let mut amplitude = 0.0;
    for _ in 0..60 {
        let [s0, s1, s2] = dtft_moments::<3>(re, im, theta);
        amplitude = s0.0.hypot(s0.1);
        // dS/dtheta = -i S_1; d|S|^2/dtheta = 2 Re(conj(S) dS), the second derivative
        // 2 (|dS|^2 + Re(conj(S) d2S)) with d2S = -S_2.
        let ds = (s1.1, -s1.0);
        let slope = 2.0 * (s0.0 * ds.0 + s0.1 * ds.1);
        let curvature = 2.0 * (ds.0 * ds.0 + ds.1 * ds.1 - (s0.0 * s2.0 + s0.1 * s2.1));
        if slope > 0.0 {
            a = theta;
        } else {
            b = theta;
        }
        let newton = theta - slope / curvature;
        let next = if curvature < 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        let converged = (next - theta).abs() <= tolerance || b - a <= tolerance;
        theta = next;
        if converged {
            break;
        }
    }
    (theta / per_hz, amplitude)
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
            let (re, im): (Vec<f64>, Vec<f64>) =
                x.iter().zip(&ones).map(|(v, w)| (w * v.0, w * v.1)).unzip();
            let [d] = dtft_moments::<1>(&re, &im, 2.0 * PI * f * dt);
            // The centred index turns the bin by exp(i theta (N - 1) / 2): undo it.
            let phase = -2.0 * PI * f * dt * 0.5 * (n as f64 - 1.0);
            let (c, s) = (phase.cos(), phase.sin());
            let d = (d.0 * c - d.1 * s, d.0 * s + d.1 * c);
            assert!(
                (d.0 - y[k].0).abs() < 1e-8 && (d.1 - y[k].1).abs() < 1e-8,
                "bin {k}"
            );
        }
        assert!((hann(8).iter().sum::<f64>() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn dtft_moments_are_the_derivatives_of_the_transform() {
        let n = 5001;
        let (re, im): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| ((i as f64 * 0.013).cos() + 0.3, (i as f64 * 0.021).sin()))
            .unzip();
        let theta = 0.0125;
        let h = 1e-6;
        let [s0, s1, s2] = dtft_moments::<3>(&re, &im, theta);
        let [p] = dtft_moments::<1>(&re, &im, theta + h);
        let [m] = dtft_moments::<1>(&re, &im, theta - h);
        assert_eq!(dtft_moments::<1>(&re, &im, theta)[0], s0);
        // dS/dtheta = -i S_1, d2S/dtheta2 = -S_2 (central differences).
        let d1 = ((p.0 - m.0) / (2.0 * h), (p.1 - m.1) / (2.0 * h));
        let d2 = (
            (p.0 - 2.0 * s0.0 + m.0) / (h * h),
            (p.1 - 2.0 * s0.1 + m.1) / (h * h),
        );
        let scale1 = s1.0.hypot(s1.1);
        assert!((d1.0 - s1.1).abs() < 1e-6 * scale1 && (d1.1 + s1.0).abs() < 1e-6 * scale1);
        let scale2 = s2.0.hypot(s2.1);
        assert!((d2.0 + s2.0).abs() < 1e-3 * scale2 && (d2.1 + s2.1).abs() < 1e-3 * scale2);
    }

    #[test]
    fn dtft_peak_finds_a_windowed_tone_between_bins() {
        let (n, dt) = (3000usize, 2e-5);
        let w = hann(n);
        for (f, r) in [(1234.567, 2.5e-5), (-333.3, 1e-6), (800.0, 1.0)] {
            let (re, im): (Vec<f64>, Vec<f64>) = (0..n)
                .map(|i| {
                    let a = 2.0 * PI * f * i as f64 * dt;
                    (w[i] * r * a.cos(), w[i] * r * a.sin())
                })
                .unzip();
            let bin = 1.0 / (n as f64 * dt);
            let (found, amplitude) =
                dtft_peak(&re, &im, dt, f - 0.9 * bin, f + 0.7 * bin, f + 0.4 * bin);
            let sum: f64 = w.iter().sum();
            assert!((found - f).abs() < 1e-6 * bin, "{f}: found {found}");
            assert!((amplitude / sum - r).abs() < 1e-9 * r, "{f}: {amplitude}");
        }
    }
}
