use super::*;

fn ring_of(n: usize, dt: f64, z: impl Fn(f64) -> (f64, f64)) -> SampleRing {
    let mut ring = SampleRing::new(n, 2);
    // Push more than the capacity: the ring must keep the last n in order.
    for k in 0..n + n / 3 {
        let (x, y) = z(k as f64 * dt);
        ring.push(&[x, y]);
    }
    ring
}

#[test]
fn ring_keeps_the_last_samples_in_order() {
    let mut ring = SampleRing::new(4, 1);
    for k in 0..10 {
        ring.push(&[k as f64]);
        let (a, b) = ring.rows_oldest_first();
        let rows: Vec<f64> = a.iter().chain(b).copied().collect();
        assert_eq!(rows, ring.channel(0).collect::<Vec<_>>());
    }
    assert_eq!(ring.len(), 4);
    assert_eq!(
        ring.channel(0).collect::<Vec<_>>(),
        vec![6.0, 7.0, 8.0, 9.0]
    );
}

#[test]
fn sliding_extent_equals_brute_force_max_minus_min() {
    let (n, dt) = (50, 1e-4);
    let mut ring = SampleRing::new(n, 2);
    let mut ext = SlidingExtent::new(&[(0, 1)], 8, n);
    for k in 0..400 {
        let t = k as f64 * dt;
        // Drift plus two tones: deques see rising, falling and oscillating stretches.
        let x = 3.0 * t + (2.0 * PI * 310.0 * t).sin() + 0.3 * (2.0 * PI * 47.0 * t).cos();
        let y = -t + 0.5 * (2.0 * PI * 130.0 * t).cos();
        ring.push(&[x, y]);
        ext.update(&ring);
        let xs: Vec<f64> = ring.channel(0).collect();
        let ys: Vec<f64> = ring.channel(1).collect();
        let pp = |v: &[f64]| {
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        assert_eq!(ext.peak_to_peak_x(&ring, 0), pp(&xs), "k = {k}");
        assert_eq!(ext.peak_to_peak_y(&ring, 0), pp(&ys), "k = {k}");
        for d in 0..8 {
            let (c, s) = (f64::cos(d as f64 * PI / 8.0), f64::sin(d as f64 * PI / 8.0));
            let proj: Vec<f64> = xs.iter().zip(&ys).map(|(x, y)| x * c + y * s).collect();
            let want = pp(&proj);
            let got = ext.extent(&ring, 0, d);
            assert!((got - want).abs() <= 1e-12 * want, "k = {k}, d = {d}");
        }
        // A tracker rebuilt from the ring (a restored state, at every offset within the
        // blocks) agrees bit for bit with the incrementally updated one, and continues so.
        let mut rebuilt = SlidingExtent::new(&[(0, 1)], 8, n);
        rebuilt.rebuild(&ring);
        for d in 0..8 {
            assert_eq!(
                rebuilt.extent(&ring, 0, d),
                ext.extent(&ring, 0, d),
                "k = {k}"
            );
        }
        if k % 37 == 0 {
            let (mut r2, mut e2) = (ring.clone(), ext.clone());
            for j in 0..2 * n {
                r2.push(&[j as f64 * 1e-3, (j as f64).sin()]);
                e2.update(&r2);
                rebuilt.update(&r2);
                for d in 0..8 {
                    assert_eq!(rebuilt.extent(&r2, 0, d), e2.extent(&r2, 0, d));
                }
            }
        }
    }
}

#[test]
fn diameter_of_circle_and_ellipse_within_the_direction_bound() {
    // Circle of radius r sampled densely: diameter 2 r; ellipse a > b: diameter 2 a.
    let (n, dt, f) = (2000, 1e-5, 500.0);
    let dirs = 12;
    let bound = (PI / (2.0 * dirs as f64)).cos();
    for (a, b, tilt) in [(1.0, 1.0, 0.0), (2.0, 0.5, 0.3), (1.5, 0.2, 1.0)] {
        let ring = ring_of(n, dt, |t| {
            let (u, v) = (a * (2.0 * PI * f * t).cos(), b * (2.0 * PI * f * t).sin());
            let (c, s) = (f64::cos(tilt), f64::sin(tilt));
            (c * u - s * v, s * u + c * v)
        });
        let mut ext = SlidingExtent::new(&[(0, 1)], dirs, n);
        ext.rebuild(&ring);
        let d = ext.diameter(&ring, 0);
        assert!(d <= 2.0 * a * (1.0 + 1e-9), "{d}");
        assert!(d >= 2.0 * a * bound * (1.0 - 1e-6), "{d} vs {}", 2.0 * a);
    }
}

#[test]
fn hermite_resampling_is_exact_for_cubics() {
    let p = |t: f64| 1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t;
    let v = |t: f64| 2.0 - 6.0 * t + 1.5 * t * t;
    let mut r = HermiteResampler::new(0.0, 0.1, 1);
    let mut out = vec![];
    // Irregular knots, some on the grid, some between.
    for t in [0.0, 0.13, 0.3, 0.31, 0.77, 1.0, 1.45] {
        r.push_knot(t, &[p(t)], &[v(t)], |s| out.push(s[0]));
    }
    assert_eq!(out.len(), 15); // grid 0.0, 0.1, ..., 1.4
    for (k, s) in out.iter().enumerate() {
        let t = k as f64 * 0.1;
        assert!((s - p(t)).abs() < 1e-12, "t = {t}: {s} vs {}", p(t));
    }
}

/// z = sync e^{i w1 t} + sub e^{i (w2 t + 0.7)} + backward e^{-i w2 t} + offset.
fn two_line_ring(n: usize, dt: f64, f1: f64, f2: f64, sync: f64, sub: f64) -> SampleRing {
    ring_of(n, dt, |t| {
        let (a1, a2) = (2.0 * PI * f1 * t, 2.0 * PI * f2 * t + 0.7);
        let back = -2.0 * PI * f2 * t;
        (
            3e-6 + sync * a1.cos() + sub * a2.cos() + 0.5 * sub * back.cos(),
            -8e-6 + sync * a1.sin() + sub * a2.sin() + 0.5 * sub * back.sin(),
        )
    })
}

#[test]
fn whirl_frequency_and_amplitudes_of_a_two_line_signal() {
    // 100,000 rpm (1666.7 Hz), 20 ms window at 20 us, sub-synchronous line at 0.437 x.
    let (n, dt) = (1000, 2e-5);
    let f1 = 100_000.0 / 60.0;
    for (ratio, sub) in [(0.437, 3e-6), (0.2, 1e-5), (0.81, 2e-6)] {
        let f2 = ratio * f1;
        let ring = two_line_ring(n, dt, f1, f2, 5e-6, sub);
        let mut est = WhirlEstimator::new(n, WhirlSearch::default());
        let w = est.estimate(&ring, 0, 1, dt, f1);
        assert!(
            (w.frequency - f2).abs() < 1e-3 * f2,
            "{ratio}: {} vs {f2}",
            w.frequency
        );
        assert!((w.ratio - ratio).abs() < 1e-3, "{}", w.ratio);
        assert!(
            (w.amplitude - sub).abs() < 0.01 * sub,
            "{} vs {sub}",
            w.amplitude
        );
        assert!((w.synchronous_amplitude - 5e-6).abs() < 0.01 * 5e-6);
    }
}

#[test]
fn tabulated_fft_and_phasor_dtft_match_direct_sums() {
    let n = 1001;
    let mut est = WhirlEstimator::new(n, WhirlSearch::default());
    for k in 0..n {
        let t = k as f64;
        est.z[k] = (
            (0.37 * t).sin() + 0.1 * (t * 1e-2).cos(),
            (0.11 * t).cos() - 0.3,
        );
        (est.z_re[k], est.z_im[k]) = est.z[k];
    }
    let m = est.spectrum.len();
    let scale: f64 = est.z.iter().map(|z| z.0.abs() + z.1.abs()).sum();
    // Decomposed low bins (and the full FFT when all bins are asked for).
    for (count, bins) in [
        (70, vec![0, 1, 7, 64, 69]),
        (m, vec![0, 7, 300, m / 2, m - 1]),
    ] {
        est.low_bins(count);
        for bin in bins {
            let (mut re, mut im) = (0.0, 0.0);
            for (k, z) in est.z.iter().enumerate() {
                let a = -2.0 * PI * (bin * k) as f64 / m as f64;
                re += z.0 * a.cos() - z.1 * a.sin();
                im += z.0 * a.sin() + z.1 * a.cos();
            }
            let got = est.bins[bin];
            assert!(
                (got.0 - re).abs() + (got.1 - im).abs() < 1e-12 * scale,
                "{count}: bin {bin}"
            );
        }
    }
    let dt = 2e-5;
    for f in [0.0, 123.4, 1666.7, -800.0] {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, z) in est.z.iter().enumerate() {
            let a = -2.0 * PI * f * k as f64 * dt;
            re += z.0 * a.cos() - z.1 * a.sin();
            im += z.0 * a.sin() + z.1 * a.cos();
        }
        let want = (re * re + im * im).sqrt() / est.window_sum;
        let got = est.amplitude_at(f, dt);
        assert!(
            (got - want).abs() < 1e-12 * scale / est.window_sum,
            "{f}: {got} vs {want}"
        );
    }
}

#[test]
fn no_line_below_threshold_and_backward_lines_do_not_count() {
    let (n, dt) = (1000, 2e-5);
    let f1 = 1500.0;
    // Sub-synchronous line at 5 % of 1x: below the default 10 % threshold.
    let ring = two_line_ring(n, dt, f1, 0.4 * f1, 1e-5, 5e-7);
    let mut est = WhirlEstimator::new(n, WhirlSearch::default());
    let w = est.estimate(&ring, 0, 1, dt, f1);
    assert_eq!((w.frequency, w.ratio), (0.0, 0.0));
    assert!((w.synchronous_amplitude - 1e-5).abs() < 1e-7);
    // A strong backward-only line at -0.4 x: the forward band holds nothing above threshold.
    let ring = ring_of(n, dt, |t| {
        let (a1, b) = (2.0 * PI * f1 * t, -2.0 * PI * 0.4 * f1 * t);
        (
            1e-5 * a1.cos() + 1e-5 * b.cos(),
            1e-5 * a1.sin() + 1e-5 * b.sin(),
        )
    });
    let w = est.estimate(&ring, 0, 1, dt, f1);
    assert_eq!(w.frequency, 0.0, "{w:?}");
    // Not full yet: zeros.
    let mut short = SampleRing::new(n, 2);
    short.push(&[1.0, 0.0]);
    assert_eq!(est.estimate(&short, 0, 1, dt, f1), WhirlEstimate::default());
}
