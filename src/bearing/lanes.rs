//! Plain arithmetic on one f64 or on N f64 lanes, so that the film's closed forms are written
//! once and evaluated either for one film or for several films at once: `Lanes<N>` is portable
//! (the compiler vectorises its lane loops, not always well), `Avx4` holds four lanes in one AVX
//! register by explicit intrinsics, for code compiled with AVX.
//!
//! Every lane operation applies the f64 operation lane by lane and nothing is fused, so lane i
//! of an N-lane evaluation is bit for bit the scalar evaluation of lane i's inputs. Branches
//! become `select`s; rare cases (contact, a centred film) are taken only `if any(mask)`.
//!
//! The arctangent is our own: libm's `atan2` is a scalar call that does not vectorise and cost
//! about a sixth of a film evaluation.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The operations the film needs, on one value (`f64`) or on lanes (`Lanes<N>`).
pub(crate) trait Plain:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// One flag per lane.
    type Mask: Copy;
    fn splat(v: f64) -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// The magnitude of `self` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    fn gt(self, o: Self) -> Self::Mask;
    fn lt(self, o: Self) -> Self::Mask;
    fn eq(self, o: Self) -> Self::Mask;
    /// Lane by lane: `a` where `m`, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Lane by lane: mask `a` where `m`, else mask `b`.
    fn select_mask(m: Self::Mask, a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn any(m: Self::Mask) -> bool;
    /// Lane i from `f(i)`, for each lane.
    fn gather(f: impl FnMut(usize) -> f64) -> Self;
    fn lane(self, i: usize) -> f64;
    fn mask_lane(m: Self::Mask, i: usize) -> bool;
}

impl Plain for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: Self, b: Self) -> Self {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn select_mask(m: bool, a: bool, b: bool) -> bool {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn gather(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn mask_lane(m: bool, _: usize) -> bool {
        m
    }
}

/// N f64 values operated on lane by lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes<const N: usize>(pub [f64; N]);

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Lanes(self.0.map(f))
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Lanes(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f64, f64) -> bool) -> [bool; N] {
        std::array::from_fn(|i| f(self.0[i], o.0[i]))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> $tr for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<const N: usize> Plain for Lanes<N> {
    type Mask = [bool; N];
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lanes([v; N])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        self.zip(sign, f64::copysign)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> [bool; N] {
        self.test(o, |a, b| a > b)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> [bool; N] {
        self.test(o, |a, b| a < b)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> [bool; N] {
        self.test(o, |a, b| a == b)
    }
    #[inline(always)]
    fn select(m: [bool; N], a: Self, b: Self) -> Self {
        Lanes(std::array::from_fn(|i| if m[i] { a.0[i] } else { b.0[i] }))
    }
    #[inline(always)]
    fn and(a: [bool; N], b: [bool; N]) -> [bool; N] {
        std::array::from_fn(|i| a[i] & b[i])
    }
    #[inline(always)]
    fn select_mask(m: [bool; N], a: [bool; N], b: [bool; N]) -> [bool; N] {
        std::array::from_fn(|i| if m[i] { a[i] } else { b[i] })
    }
    #[inline(always)]
    fn any(m: [bool; N]) -> bool {
        m.iter().fold(false, |acc, &b| acc | b)
    }
    #[inline(always)]
    fn gather(f: impl FnMut(usize) -> f64) -> Self {
        Lanes(std::array::from_fn(f))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn mask_lane(m: [bool; N], i: usize) -> bool {
        m[i]
    }
}

/// Whether this CPU has the 256-bit registers that hold four f64 lanes (cached by the standard
/// library). Without them the same code runs in two 128-bit halves, with the same bits: no
/// operation is fused in either.
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) fn wide_lanes_available() -> bool {
    std::arch::is_x86_feature_detected!("avx")
}

/// Four f64 lanes in one 256-bit AVX register, for code compiled with AVX enabled (the
/// `#[target_feature(enable = "avx")]` callers of the films): the same operations as
/// `Lanes<4>`, lane by lane, so the same bits, but in the registers the compiler would
/// otherwise not always choose (left alone, it packed pairs of one film's x and y instead).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub(crate) struct Avx4(std::arch::x86_64::__m256d);

#[cfg(target_arch = "x86_64")]
mod avx4 {
    use super::{Avx4, Plain};
    use std::arch::x86_64::*;
    use std::ops::{Add, Div, Mul, Neg, Sub};

    // SAFETY (every block below): `Avx4` values exist only inside functions compiled with
    // AVX enabled, which are called only after `wide_lanes_available()`.
    macro_rules! avx_op {
        ($tr:ident, $f:ident, $intr:ident) => {
            impl $tr for Avx4 {
                type Output = Self;
                #[inline(always)]
                fn $f(self, o: Self) -> Self {
                    Avx4(unsafe { $intr(self.0, o.0) })
                }
            }
        };
    }
    avx_op!(Add, add, _mm256_add_pd);
    avx_op!(Sub, sub, _mm256_sub_pd);
    avx_op!(Mul, mul, _mm256_mul_pd);
    avx_op!(Div, div, _mm256_div_pd);

    impl Neg for Avx4 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            Avx4(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)) })
        }
    }

    impl Plain for Avx4 {
        type Mask = __m256d;
        #[inline(always)]
        fn splat(v: f64) -> Self {
            Avx4(unsafe { _mm256_set1_pd(v) })
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            Avx4(unsafe { _mm256_sqrt_pd(self.0) })
        }
        #[inline(always)]
        fn abs(self) -> Self {
            Avx4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
        }
        #[inline(always)]
        fn copysign(self, sign: Self) -> Self {
            unsafe {
                let s = _mm256_set1_pd(-0.0);
                Avx4(_mm256_or_pd(
                    _mm256_andnot_pd(s, self.0),
                    _mm256_and_pd(s, sign.0),
                ))
            }
        }
        #[inline(always)]
        fn gt(self, o: Self) -> __m256d {
            unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn lt(self, o: Self) -> __m256d {
            unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn eq(self, o: Self) -> __m256d {
            unsafe { _mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, o.0) }
        }
        #[inline(always)]
        fn select(m: __m256d, a: Self, b: Self) -> Self {
            Avx4(unsafe { _mm256_blendv_pd(b.0, a.0, m) })
        }
        #[inline(always)]
        fn and(a: __m256d, b: __m256d) -> __m256d {
            unsafe { _mm256_and_pd(a, b) }
        }
        #[inline(always)]
        fn select_mask(m: __m256d, a: __m256d, b: __m256d) -> __m256d {
            unsafe { _mm256_blendv_pd(b, a, m) }
        }
        #[inline(always)]
        fn any(m: __m256d) -> bool {
            unsafe { _mm256_movemask_pd(m) != 0 }
        }
        #[inline(always)]
        fn gather(mut f: impl FnMut(usize) -> f64) -> Self {
            let v = [f(0), f(1), f(2), f(3)];
            Avx4(unsafe { _mm256_loadu_pd(v.as_ptr()) })
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f64 {
            let mut v = [0.0; 4];
            unsafe { _mm256_storeu_pd(v.as_mut_ptr(), self.0) };
            v[i]
        }
        #[inline(always)]
        fn mask_lane(m: __m256d, i: usize) -> bool {
            unsafe { (_mm256_movemask_pd(m) >> i) & 1 != 0 }
        }
    }
}

/// tan(pi / 8): above it the argument is reduced by atan z = pi/4 + atan((z - 1) / (z + 1)).
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;

/// atan(w) = w + w s P(s), s = w^2, on |w| <= tan(pi/8): P fitted in the Chebyshev sense to
/// (atan(w) - w) / w^3 over s in [0, tan^2(pi/8)] at 50 digits (relative error of the fit about
/// 5e-18, so the result is limited by f64 rounding: within 2.2 ulp of atan2 over a million
/// points, tested against libm below). Highest degree first.
const ATAN_POLY: [f64; 11] = [
    -0.019_176_887_119_062_26,
    0.039_231_658_295_587_19,
    -0.050_854_497_379_402_6,
    0.058_581_489_128_022_1,
    -0.066_645_114_479_381_48,
    0.076_921_831_908_260_87,
    -0.090_909_045_781_239_03,
    0.111_111_110_152_563_61,
    -0.142_857_142_846_665_42,
    0.199_999_999_999_955_2,
    -0.333_333_333_333_333_3,
];

/// atan2(y, x) for x >= 0 (the right half plane, which is all the J integrals need), without a
/// libm call and without branches: one division, an 11-term polynomial. atan2(0, 0) = 0.
#[inline(always)]
pub(crate) fn atan2_right<P: Plain>(y: P, x: P) -> P {
    let ay = y.abs();
    let big = ay.gt(x);
    let (num, den) = (P::select(big, x, ay), P::select(big, ay, x));
    let reduce = num.gt(P::splat(TAN_PI_8) * den);
    let top = P::select(reduce, num - den, num);
    let bottom = P::select(reduce, num + den, den);
    let zero = bottom.eq(P::splat(0.0));
    let w = top / P::select(zero, P::splat(1.0), bottom);
    let s = w * w;
    let mut p = P::splat(ATAN_POLY[0]);
    for &c in &ATAN_POLY[1..] {
        p = p * s + P::splat(c);
    }
    let mut r = w + w * (s * p);
    r = P::select(reduce, P::splat(std::f64::consts::FRAC_PI_4) + r, r);
    r = P::select(big, P::splat(std::f64::consts::FRAC_PI_2) - r, r);
    r.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of b.
    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (b.abs().next_up() - b.abs())
    }

    #[test]
    fn arctangent_is_within_three_ulp_of_libm_on_the_right_half_plane() {
        // A deterministic spread of directions and magnitudes, both signs of y, x >= 0.
        let mut worst: f64 = 0.0;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..1_000_000 {
            let angle = (uniform() - 0.5) * std::f64::consts::PI;
            let r = 10f64.powf(uniform() * 24.0 - 12.0);
            let (y, x) = if i % 3 == 0 {
                // Near the reduction boundaries and the axes.
                let t = [TAN_PI_8, 1.0, 1e-9, 1e9][i % 4] * (1.0 + (uniform() - 0.5) * 1e-6);
                (t * r, r)
            } else {
                (r * angle.sin(), r * angle.cos())
            };
            let ours = atan2_right(y, x);
            let libm = y.atan2(x);
            if libm != 0.0 {
                worst = worst.max(ulps(ours, libm));
            }
        }
        assert!(worst <= 3.0, "worst {worst} ulp");
    }

    #[test]
    fn arctangent_edges() {
        assert_eq!(atan2_right(0.0, 0.0), 0.0);
        assert_eq!(atan2_right(0.0, 1.0), 0.0);
        assert!(atan2_right(-0.0, 1.0).is_sign_negative());
        assert_eq!(atan2_right(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2_right(-1.0, 0.0), -std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2_right(1.0, 1.0), std::f64::consts::FRAC_PI_4);
        assert_eq!(atan2_right(1e-300, 1.0), 1e-300);
    }

    #[test]
    fn lanes_are_bit_for_bit_the_scalar_evaluation() {
        let ys = [0.3, -2.0, 1e-7, 0.41421356];
        let xs = [1.0, 0.5, 3.0, 1.0];
        let lanes = atan2_right(Lanes(ys), Lanes(xs));
        for i in 0..4 {
            assert_eq!(lanes.0[i].to_bits(), atan2_right(ys[i], xs[i]).to_bits());
        }
        let m = Lanes(ys).gt(Lanes(xs));
        assert_eq!(m, [false, false, false, false]);
        assert!(Lanes::<4>::any(Lanes(xs).gt(Lanes(ys))));
    }
}
