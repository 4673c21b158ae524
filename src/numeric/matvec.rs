//! Column sweeps y += s A x for the small column-major matrices of the time-stepping loop (the
//! reduced rotor's M^-1 K and M^-1 G, the cached inverse of the rotor part of the iteration
//! matrix, the bearing load columns).
//!
//! At the turbo's size (16 rows) these sweeps are most of the cost of a right-hand side and of
//! a Rosenbrock solve. Written column by column into a slice, the compiler keeps y in memory and
//! spends more instructions loading and storing it than multiplying. Here a block of 16 rows is
//! held in registers through all columns, in two accumulators (even and odd columns). On x86-64 CPUs with AVX2 and FMA (chosen at run time,
//! so the FMU stays portable to any x86-64) the block is four 4-wide fused multiply-adds per
//! column; elsewhere the same blocking runs in plain arithmetic.
//!
//! The result is a function of the inputs and of the CPU's feature set: fused and unfused
//! multiply-adds round differently in the last bit, so two machines may disagree there; one
//! machine always reproduces itself (which is what restored FMU states rely on).

/// Rows held in registers per block.
const BLOCK: usize = 16;

/// y += s A x, A column-major with `y.len()` rows and `x.len()` columns.
#[inline]
pub fn add_scaled_columns(y: &mut [f64], a: &[f64], x: &[f64], s: f64) {
    assert_eq!(
        a.len(),
        y.len() * x.len(),
        "add_scaled_columns: A must be y.len() x x.len()"
    );
    #[cfg(target_arch = "x86_64")]
    {
        if fused_available() {
            // SAFETY: the CPU supports AVX2 and FMA (checked at run time just above).
            unsafe { sweep_avx2_fma(y, a, x, s) };
            return;
        }
    }
    sweep::<false>(y, a, x, s);
}

/// Whether this CPU runs the fused AVX2 + FMA sweep (cached by the standard library).
#[cfg(target_arch = "x86_64")]
#[inline]
fn fused_available() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn sweep_avx2_fma(y: &mut [f64], a: &[f64], x: &[f64], s: f64) {
    sweep::<true>(y, a, x, s);
}

#[inline(always)]
fn madd<const FUSED: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FUSED {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// The blocked sweep: rows in blocks of 16 held in a local array (registers) through all
/// columns, then the remaining rows the same way one by one.
#[inline(always)]
fn sweep<const FUSED: bool>(y: &mut [f64], a: &[f64], x: &[f64], s: f64) {
    let n = y.len();
    let mut start = 0;
    while start + BLOCK <= n {
        // Two accumulators, even and odd columns: each multiply-add waits for the previous
        // one into the same accumulator, and two independent chains keep the FMA units busy.
        let mut even = [0.0; BLOCK];
        let mut odd = [0.0; BLOCK];
        even.copy_from_slice(&y[start..start + BLOCK]);
        let mut pairs = x.chunks_exact(2);
        let mut c = 0;
        for pair in &mut pairs {
            let (xe, xo) = (s * pair[0], s * pair[1]);
            let ce = &a[c * n + start..c * n + start + BLOCK];
            let co = &a[(c + 1) * n + start..(c + 1) * n + start + BLOCK];
            for (((ae, ao), &ve), &vo) in even.iter_mut().zip(odd.iter_mut()).zip(ce).zip(co) {
                *ae = madd::<FUSED>(ve, xe, *ae);
                *ao = madd::<FUSED>(vo, xo, *ao);
            }
            c += 2;
        }
        if let [xl] = pairs.remainder() {
            let xl = s * xl;
            let cl = &a[c * n + start..c * n + start + BLOCK];
            for (ae, &vl) in even.iter_mut().zip(cl) {
                *ae = madd::<FUSED>(vl, xl, *ae);
            }
        }
        for ((yi, e), o) in y[start..start + BLOCK].iter_mut().zip(&even).zip(&odd) {
            *yi = e + o;
        }
        start += BLOCK;
    }
    for (r, yr) in y.iter_mut().enumerate().skip(start) {
        let mut acc = *yr;
        for (c, &xc) in x.iter().enumerate() {
            acc = madd::<FUSED>(a[c * n + r], s * xc, acc);
        }
        *yr = acc;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference(y: &[f64], a: &[f64], x: &[f64], s: f64) -> Vec<f64> {
        let n = y.len();
        (0..n)
            .map(|r| y[r] + s * (0..x.len()).map(|c| a[c * n + r] * x[c]).sum::<f64>())
            .collect()
    }

    #[test]
    fn sweeps_match_the_plain_product_for_every_shape() {
        // Below, at and above one block, with and without a remainder; zero columns.
        for (n, m) in [
            (1, 3),
            (5, 2),
            (16, 16),
            (16, 4),
            (20, 16),
            (33, 7),
            (16, 0),
        ] {
            let a: Vec<f64> = (0..n * m)
                .map(|i| ((i * 37 % 23) as f64 - 11.0) * 0.37)
                .collect();
            let x: Vec<f64> = (0..m).map(|i| ((i * 13 % 7) as f64 - 3.0) * 1.1).collect();
            let y0: Vec<f64> = (0..n).map(|i| (i as f64 - 2.5) * 0.9).collect();
            for s in [1.0, -0.3] {
                let mut y = y0.clone();
                add_scaled_columns(&mut y, &a, &x, s);
                let want = reference(&y0, &a, &x, s);
                for (r, (got, want)) in y.iter().zip(&want).enumerate() {
                    let scale: f64 = 1.0 + (0..m).map(|c| (a[c * n + r] * x[c]).abs()).sum::<f64>();
                    assert!(
                        (got - want).abs() <= 1e-14 * scale,
                        "n {n}, m {m}, s {s}, row {r}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn plain_and_fused_sweeps_agree_to_rounding() {
        let (n, m) = (16, 16);
        let a: Vec<f64> = (0..n * m).map(|i| (i as f64 * 0.731).sin()).collect();
        let x: Vec<f64> = (0..m).map(|i| (i as f64 * 1.37).cos()).collect();
        let mut plain = vec![0.25; n];
        let mut fused = plain.clone();
        sweep::<false>(&mut plain, &a, &x, 0.7);
        sweep::<true>(&mut fused, &a, &x, 0.7);
        for (p, f) in plain.iter().zip(&fused) {
            assert!((p - f).abs() <= 1e-14, "{p} vs {f}");
        }
    }

    #[test]
    #[should_panic(expected = "A must be")]
    fn a_mismatched_matrix_is_refused() {
        add_scaled_columns(&mut [0.0; 4], &[1.0; 7], &[1.0; 2], 1.0);
    }
}
