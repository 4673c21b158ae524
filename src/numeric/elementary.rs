//! Elementary functions that the time-stepping loop evaluates itself instead of calling libm:
//! sine and cosine of the rotor angle (every right-hand side) and the step controller's
//! inverse cube root (every step). The libm calls cost 3 % and 1.5 % of a step; these are plain
//! arithmetic, a few nanoseconds, and give the same bits on every machine.

use std::f64::consts::FRAC_2_PI;

/// pi/2 split in three: the first two with 22 significant bits, so that k * P1 and k * P2 are
/// exact for |k| < 2^31, the third the rest (the sum is pi/2 within 1e-31).
const PIO2_1: f64 = 1.570_796_012_878_418;
const PIO2_2: f64 = 3.139_164_164_167_596e-7;
const PIO2_3: f64 = 6.223_372_171_896_613e-14;

/// Largest |x| reduced here (k < 2^30); beyond it, and for non-finite x, libm.
const REDUCTION_LIMIT: f64 = 1e9;

/// Taylor coefficients of (sin r - r) / r^3 and (cos r - 1 + r^2 / 2) / r^4 in s = r^2 up to
/// r^17 and r^18: on |r| <= pi/4 the first omitted terms are below 1e-19, so the results are
/// limited by f64 rounding. Highest degree first.
const SIN_POLY: [f64; 8] = [
    1.0 / 355_687_428_096_000.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 39_916_800.0,
    1.0 / 362_880.0,
    -1.0 / 5_040.0,
    1.0 / 120.0,
    -1.0 / 6.0,
];
const COS_POLY: [f64; 8] = [
    -1.0 / 6_402_373_705_728_000.0,
    1.0 / 20_922_789_888_000.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 479_001_600.0,
    -1.0 / 3_628_800.0,
    1.0 / 40_320.0,
    -1.0 / 720.0,
    1.0 / 24.0,
];

#[inline(always)]
fn horner(p: &[f64], s: f64) -> f64 {
    p.iter().fold(0.0, |acc, &c| acc * s + c)
}

/// (sin x, cos x), within about 1e-16 absolutely of libm for |x| <= 1e9 (the rotor angle of
/// more than a day at 100,000 rpm); libm's `sin_cos` beyond.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() <= REDUCTION_LIMIT) {
        return x.sin_cos();
    }
    // x = k pi/2 + r, |r| <= pi/4 (Cody-Waite: every product with the split is exact).
    let k = (x * FRAC_2_PI).round();
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let s = r * r;
    let sin = r + r * s * horner(&SIN_POLY, s);
    let cos = (1.0 - 0.5 * s) + s * s * horner(&COS_POLY, s);
    match (k as i64) & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// x^(-1/3) for the step-size controller, within 1e-15 relative for x in [1e-6, 1e6] (larger
/// and smaller x are taken at those bounds: the controller clamps its factor long before).
#[inline]
pub fn inverse_cube_root(x: f64) -> f64 {
    let x = x.clamp(1e-6, 1e6);
    // Exponent divided by -3 in the bit pattern (about 10 % off), then Newton's iteration
    // y <- y (4 - x y^3) / 3, which doubles the correct digits each time.
    let mut y = f64::from_bits(0x5540_0000_0000_0000 - x.to_bits() / 3);
    for _ in 0..5 {
        y *= (4.0 - x * y * y * y) * (1.0 / 3.0);
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_and_cosine_match_libm() {
        let mut worst: f64 = 0.0;
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..400_000 {
            // Magnitudes from 1e-9 to 1e9, both signs, and the quadrant boundaries.
            let x = if i % 4 == 0 {
                let k = (uniform() * 1e6).floor() - 5e5;
                k * std::f64::consts::FRAC_PI_2 * (1.0 + (uniform() - 0.5) * 1e-15)
            } else {
                (uniform() - 0.5) * 2.0 * 10f64.powf(uniform() * 18.0 - 9.0)
            };
            let (s, c) = sin_cos(x);
            let (ls, lc) = x.sin_cos();
            worst = worst.max((s - ls).abs()).max((c - lc).abs());
        }
        assert!(worst <= 4e-16, "worst absolute difference {worst:e}");
        // Beyond the reduction range, and non-finite: libm's answers.
        for x in [2e9, -3e12, f64::INFINITY, f64::NAN] {
            let (s, c) = sin_cos(x);
            let (ls, lc) = x.sin_cos();
            assert!(s.to_bits() == ls.to_bits() && c.to_bits() == lc.to_bits());
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn inverse_cube_root_is_accurate_and_clamped() {
        for &x in &[
            1e-6, 3.7e-4, 0.01, 0.5, 0.999, 1.0, 2.0, 8.0, 27.0, 1234.5, 1e6,
        ] {
            let want = 1.0 / f64::cbrt(x);
            let got = inverse_cube_root(x);
            assert!((got - want).abs() <= 1e-15 * want, "{x}: {got} vs {want}");
        }
        assert_eq!(inverse_cube_root(1e-300), inverse_cube_root(1e-6));
        assert_eq!(inverse_cube_root(1e300), inverse_cube_root(1e6));
    }
}
