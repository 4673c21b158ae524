//! The radix-2 FFT the project carried (copied below) against rustfft, which replaced it, on the
//! transforms the project does (run with `--release`):
//! - the FMU's running whirl estimate (`WhirlEstimator`, default window 20 ms at 20 us: 1000
//!   samples zero-padded to m = 2048): at 100,000 rpm the searched band holds 66 bins, computed as
//!   16 transforms of 128 points and a 66 x 16 recombination; rustfft is also tried on the whole
//!   2048 points;
//! - the study spectra (`whirl_spectrum`, 2 x the record zero-padded to a power of two): run-up
//!   blocks of about 2,000 samples (4096 points), transient records of 5,000 to 10,000 samples
//!   (16384 and 32768 points).
//!
//! The input is complex (z = x + i y, forward and backward whirl), so a real-input FFT (realfft)
//! does not apply. Prints the best of many timings per call and the ratios within this run; the
//! kernels are separate non-inlined functions so that
//! `valgrind --tool=callgrind target/release/examples/bench_fft --reps 20` followed by
//! `callgrind_annotate --inclusive=yes` gives their instruction counts.
//!
//! Usage: cargo run --release --example bench_fft [-- --reps N]

use std::hint::black_box;
use std::time::Instant;

use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::PI;
use turborotor::results::streaming::{SampleRing, WhirlEstimator, WhirlSearch};
use turborotor::results::{twiddle_table, Complex};

// The radix-2 FFTs the project carried before rustfft (kept here as the comparison's baseline).

/// In-place forward DFT X_k = sum_n x_n exp(-2 pi i k n / N). `data.len()` must be a power of two
/// (checked by the caller; returns false otherwise and leaves the data untouched).
fn own_fft_recurrence(data: &mut [Complex]) -> bool {
    let n = data.len();
    if n == 0 || !n.is_power_of_two() {
        return false;
    }
    // Bit-reversal permutation.
    let bits = n.trailing_zeros();
    if bits > 0 {
        for i in 0..n {
            let j = i.reverse_bits() >> (usize::BITS - bits);
            if j > i {
                data.swap(i, j);
            }
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        let (w_re, w_im) = (ang.cos(), ang.sin());
        for start in (0..n).step_by(len) {
            // Twiddle by recurrence within the block; re-seeded per block to limit round-off.
            let (mut c, mut s) = (1.0, 0.0);
            for k in 0..len / 2 {
                let (a, b) = (data[start + k], data[start + k + len / 2]);
                let t = (b.0 * c - b.1 * s, b.0 * s + b.1 * c);
                data[start + k] = (a.0 + t.0, a.1 + t.1);
                data[start + k + len / 2] = (a.0 - t.0, a.1 - t.1);
                let c_next = c * w_re - s * w_im;
                s = c * w_im + s * w_re;
                c = c_next;
            }
        }
        len <<= 1;
    }
    true
}

/// In-place forward DFT of `data` (radix 2, decimation in time; length a power of two dividing
/// 2 x twiddles.len()) with the twiddles exp(-2 pi i k / (2 twiddles.len())), k < len: no serial
/// twiddle recurrence, and exact twiddles.
fn own_fft_tabulated(data: &mut [Complex], twiddles: &[Complex]) {
    let m = data.len();
    let bits = m.trailing_zeros();
    if m < 2 {
        return;
    }
    for i in 0..m {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            data.swap(i, j);
        }
    }
    let table = 2 * twiddles.len();
    let mut half = 1;
    while half < m {
        let stride = table / (2 * half);
        for block in data.chunks_exact_mut(2 * half) {
            let (lo, hi) = block.split_at_mut(half);
            for (k, (a, b)) in lo.iter_mut().zip(hi.iter_mut()).enumerate() {
                let w = twiddles[k * stride];
                let t = (b.0 * w.0 - b.1 * w.1, b.0 * w.1 + b.1 * w.0);
                (*a, *b) = ((a.0 + t.0, a.1 + t.1), (a.0 - t.0, a.1 - t.1));
            }
        }
        half *= 2;
    }
}

const WHIRL_M: usize = 2048;
const WHIRL_L: usize = 128;

/// A 1x whirl at 100,000 rpm (1667 Hz) and a 700 Hz sub-synchronous one, sampled every 20 us.
fn signal(n: usize) -> Vec<Complex> {
    (0..n)
        .map(|i| {
            let t = i as f64 * 20e-6;
            let (a, b) = (
                2.0 * std::f64::consts::PI * 1667.0 * t,
                2.0 * std::f64::consts::PI * 700.0 * t,
            );
            (a.cos() + 0.4 * b.cos(), a.sin() + 0.4 * b.sin())
        })
        .collect()
}

#[inline(never)]
fn whirl_own(buf: &mut [Complex], twiddles: &[Complex]) {
    for chunk in buf.chunks_exact_mut(WHIRL_L) {
        own_fft_tabulated(chunk, twiddles);
    }
}

#[inline(never)]
fn whirl_rustfft_batched(buf: &mut [Complex64], fft: &dyn Fft<f64>, scratch: &mut [Complex64]) {
    // One call transforms every 128-point chunk of the buffer.
    fft.process_with_scratch(buf, scratch);
}

#[inline(never)]
fn whirl_rustfft_whole(buf: &mut [Complex64], fft: &dyn Fft<f64>, scratch: &mut [Complex64]) {
    fft.process_with_scratch(buf, scratch);
}

#[inline(never)]
fn study_own(buf: &mut [Complex]) {
    own_fft_recurrence(buf);
}

#[inline(never)]
fn study_own_tabulated(buf: &mut [Complex], twiddles: &[Complex]) {
    own_fft_tabulated(buf, twiddles);
}

#[inline(never)]
fn study_rustfft(buf: &mut [Complex64], fft: &dyn Fft<f64>, scratch: &mut [Complex64]) {
    fft.process_with_scratch(buf, scratch);
}

#[inline(never)]
fn whirl_estimate(est: &mut WhirlEstimator, ring: &SampleRing) -> f64 {
    est.estimate(ring, 0, 1, 20e-6, 100_000.0 / 60.0).ratio
}

/// Best time per call [us] of `f` on `buf` over `reps` batches of `inner` calls; `buf` is reset
/// to `input` before each batch, outside the timing.
fn best_us<T: Copy>(
    reps: usize,
    inner: usize,
    input: &[T],
    buf: &mut [T],
    mut f: impl FnMut(&mut [T]),
) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        buf.copy_from_slice(input);
        let t = Instant::now();
        for _ in 0..inner {
            f(black_box(&mut *buf));
        }
        best = best.min(t.elapsed().as_secs_f64() / inner as f64);
    }
    best * 1e6
}

fn to64(x: &[Complex]) -> Vec<Complex64> {
    x.iter().map(|&(re, im)| Complex64::new(re, im)).collect()
}

fn max_difference(a: &[Complex], b: &[Complex64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a.0 - b.re).abs().max((a.1 - b.im).abs()))
        .fold(0.0, f64::max)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reps = args
        .iter()
        .position(|a| a == "--reps")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(200);
    let mut planner = FftPlanner::<f64>::new();
    println!("kernel                                   own [us]  rustfft [us]  own / rustfft");

    // Whirl estimate: the 16 short transforms of the decomposition.
    let input = signal(WHIRL_M);
    let input64 = to64(&input);
    let twiddles = twiddle_table(WHIRL_M);
    let (mut own, mut other) = (input.clone(), input64.clone());
    let short = planner.plan_fft_forward(WHIRL_L);
    let mut scratch = vec![Complex64::default(); short.get_inplace_scratch_len()];
    let t_own = best_us(reps, 20, &input, &mut own, |b| whirl_own(b, &twiddles));
    let t_rust = best_us(reps, 20, &input64, &mut other, |b| {
        whirl_rustfft_batched(b, short.as_ref(), &mut scratch)
    });
    own.copy_from_slice(&input);
    whirl_own(&mut own, &twiddles);
    other.copy_from_slice(&input64);
    whirl_rustfft_batched(&mut other, short.as_ref(), &mut scratch);
    let diff = max_difference(&own, &other);
    println!(
        "whirl: 16 x {WHIRL_L} points                {t_own:9.2}  {t_rust:12.2}  {:13.2}  (max |diff| {diff:.1e})",
        t_own / t_rust
    );
    let whole = planner.plan_fft_forward(WHIRL_M);
    let mut scratch_whole = vec![Complex64::default(); whole.get_inplace_scratch_len()];
    let t_whole = best_us(reps, 20, &input64, &mut other, |b| {
        whirl_rustfft_whole(b, whole.as_ref(), &mut scratch_whole)
    });
    println!("whirl: rustfft on all {WHIRL_M} points (no recombination)       {t_whole:9.2}");

    // The whole whirl estimate as the FMU calls it (own FFT inside).
    let n = 1000;
    let mut ring = SampleRing::new(n, 2);
    for &(x, y) in &signal(n) {
        ring.push(&[x, y]);
    }
    let mut est = WhirlEstimator::new(n, WhirlSearch::default());
    let ratio = whirl_estimate(&mut est, &ring);
    let mut unused = [0u8; 1];
    let t_est = best_us(reps, 5, &[0u8], &mut unused, |_| {
        black_box(whirl_estimate(&mut est, black_box(&ring)));
    });
    println!(
        "whirl: whole estimate with rustfft (ratio {ratio:.3}) {t_est:9.2}   (own 16 x 128 would add {:.2})",
        t_own - t_rust
    );

    // Study spectra.
    for size in [4096usize, 16384, 32768] {
        let input = signal(size);
        let input64 = to64(&input);
        let fft = planner.plan_fft_forward(size);
        let mut scratch = vec![Complex64::default(); fft.get_inplace_scratch_len()];
        let table = twiddle_table(size);
        let (mut own, mut other) = (input.clone(), input64.clone());
        let inner = (65536 / size).max(1);
        let t_own = best_us(reps, inner, &input, &mut own, study_own);
        let t_tab = best_us(reps, inner, &input, &mut own, |b| {
            study_own_tabulated(b, &table)
        });
        let t_rust = best_us(reps, inner, &input64, &mut other, |b| {
            study_rustfft(b, fft.as_ref(), &mut scratch)
        });
        own.copy_from_slice(&input);
        study_own(&mut own);
        other.copy_from_slice(&input64);
        study_rustfft(&mut other, fft.as_ref(), &mut scratch);
        let diff = max_difference(&own, &other);
        println!(
            "study: {size:5} points (recurrence twiddles) {t_own:9.2}  {t_rust:12.2}  {:13.2}  (max |diff| {diff:.1e})",
            t_own / t_rust
        );
        println!(
            "study: {size:5} points (tabulated twiddles)  {t_tab:9.2}  {t_rust:12.2}  {:13.2}",
            t_tab / t_rust
        );
    }
}
