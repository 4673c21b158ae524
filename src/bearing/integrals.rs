//! Booker-type integrals of the short-bearing pi-film (physics.md A.4, (A6)).
//!
//! J_lm(eps, theta1) = integral over (theta1, theta1 + pi) of sin^l(T) cos^m(T) / (1 + eps cos T)^3,
//! for (l, m) = (2, 0), (1, 1), (0, 2). The antiderivatives are the continuous, eps -> 0 regular
//! forms of (A6). The code is generic over a tiny scalar trait so that the same expressions also
//! give the exact partial derivative with respect to eps (forward-mode dual numbers), which the
//! analytic force Jacobian needs. Everything is `Copy`, monomorphised, allocation free.

use super::lanes::{atan2_right, Plain};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The few operations the integrals need, on plain values (one f64 or lanes) or dual numbers
/// of them. `P` is the plain type: the angle's sine and cosine are plain.
pub(crate) trait Real<P: Plain>:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn cst(v: P) -> Self;
    fn sqrt(self) -> Self;
    /// atan2(self, x) for x > 0.
    fn atan2_right(self, x: Self) -> Self;
    fn scale(self, k: P) -> Self;
    /// 1 / self: one division, which products then share (divisions are the slow operation
    /// of these closed forms).
    fn recip(self) -> Self;
}

impl<P: Plain> Real<P> for P {
    #[inline(always)]
    fn cst(v: P) -> Self {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Plain::sqrt(self)
    }
    #[inline(always)]
    fn atan2_right(self, x: Self) -> Self {
        atan2_right(self, x)
    }
    #[inline(always)]
    fn scale(self, k: P) -> Self {
        self * k
    }
    #[inline(always)]
    fn recip(self) -> Self {
        P::splat(1.0) / self
    }
}

/// Value and first derivative with respect to one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual<P> {
    pub v: P,
    pub d: P,
}

impl<P: Plain> Add for Dual<P> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}
impl<P: Plain> Sub for Dual<P> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}
impl<P: Plain> Mul for Dual<P> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Dual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}
impl<P: Plain> Div for Dual<P> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        // One division: the value and the derivative share 1 / o.
        let r = P::splat(1.0) / o.v;
        let q = self.v * r;
        Dual {
            v: q,
            d: (self.d - q * o.d) * r,
        }
    }
}
impl<P: Plain> Neg for Dual<P> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Dual {
            v: -self.v,
            d: -self.d,
        }
    }
}
impl<P: Plain> Real<P> for Dual<P> {
    #[inline(always)]
    fn cst(v: P) -> Self {
        Dual {
            v,
            d: P::splat(0.0),
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        Dual {
            v: r,
            d: P::splat(0.5) * self.d / r,
        }
    }
    #[inline(always)]
    fn atan2_right(self, x: Self) -> Self {
        let r2 = self.v * self.v + x.v * x.v;
        Dual {
            v: atan2_right(self.v, x.v),
            d: (x.v * self.d - self.v * x.d) / r2,
        }
    }
    #[inline(always)]
    fn scale(self, k: P) -> Self {
        Dual {
            v: self.v * k,
            d: self.d * k,
        }
    }
    #[inline(always)]
    fn recip(self) -> Self {
        let r = P::splat(1.0) / self.v;
        Dual {
            v: r,
            d: -self.d * r * r,
        }
    }
}

/// Antiderivatives (I20, I11, I02) at angle theta (given by its sine and cosine) without the
/// K1 part, which the caller takes in closed form over the half circle; `inv_d` is
/// 1 / (1 + eps cos theta).
#[inline(always)]
fn antiderivative_parts<P: Plain, T: Real<P>>(
    eps: T,
    one_m_e2: T,
    inv_d: T,
    sin_t: P,
    cos_t: P,
) -> [T; 3] {
    let inv_d2 = inv_d * inv_d;
    let i20_rest = -((eps + T::cst(cos_t)).scale(sin_t) * inv_d2);
    let i11 = inv_d2.scale(P::splat(-0.5) * cos_t * cos_t);
    let i02_rest =
        -(eps.scale(P::splat(3.0) * sin_t) * inv_d) + one_m_e2.scale(sin_t * cos_t) * inv_d2;
    [i20_rest, i11, i02_rest]
}

/// J20, J11, J02 over the half circle (theta1, theta1 + pi), theta1 given by its sine and
/// cosine. Requires 0 <= eps < 1.
///
/// K1 = (theta - 2 atan2(beta sin, 1 + beta cos)) / s with beta = eps / (1 + s) < 1; over the
/// half circle the two atan2 terms combine into one, atan2(-2 beta sin1, 1 - beta^2) (both
/// arguments of the originals have positive x, so no branch is crossed), which leaves a single
/// transcendental call per evaluation.
#[cfg(test)]
#[inline(always)]
pub(crate) fn booker_j(eps: f64, sin_t1: f64, cos_t1: f64) -> [f64; 3] {
    booker_j_and_root(eps, sin_t1, cos_t1).0
}

/// `booker_j`, sqrt(1 - eps^2) and its reciprocal, which the caller's Couette torque needs too.
///
/// Divisions are the slow operations here, so the few there are get shared: 1 / (1 - eps^2)
/// gives 1 / sqrt(1 - eps^2) = sqrt(1 - eps^2) / (1 - eps^2), and the two ends' 1 / (1 +- eps
/// cos theta1) come from one reciprocal of their product (at least 1 - eps^2, so well
/// conditioned).
#[inline(always)]
pub(crate) fn booker_j_and_root<P: Plain, T: Real<P>>(
    eps: T,
    sin_t1: P,
    cos_t1: P,
) -> ([T; 3], T, T) {
    let one = T::cst(P::splat(1.0));
    let one_m_e2 = (one - eps) * (one + eps);
    let s = one_m_e2.sqrt();
    let inv_1me2 = one_m_e2.recip();
    let inv_s = s * inv_1me2;
    let beta = eps / (one + s);
    let (d_lo, d_hi) = (one + eps.scale(cos_t1), one - eps.scale(cos_t1));
    let inv_prod = (d_lo * d_hi).recip();
    let lo = antiderivative_parts(eps, one_m_e2, d_hi * inv_prod, sin_t1, cos_t1);
    let hi = antiderivative_parts(eps, one_m_e2, d_lo * inv_prod, -sin_t1, -cos_t1);
    let dk1 = (T::cst(P::splat(std::f64::consts::PI))
        + beta
            .scale(P::splat(2.0) * sin_t1)
            .atan2_right(one - beta * beta)
            .scale(P::splat(2.0)))
        * inv_s;
    let half_inv = inv_1me2.scale(P::splat(0.5));
    let j20 = (dk1 + (hi[0] - lo[0])) * half_inv;
    let j11 = hi[1] - lo[1];
    let j02 = ((one + (eps * eps).scale(P::splat(2.0))) * dk1 + (hi[2] - lo[2]))
        * half_inv
        * half_inv.scale(P::splat(2.0));
    ([j20, j11, j02], s, inv_s)
}

/// J integrals, their partial derivatives with respect to eps at fixed theta1, and
/// sqrt(1 - eps^2) and its reciprocal.
#[inline(always)]
pub(crate) fn booker_j_with_eps_derivative<P: Plain>(
    eps: P,
    sin_t1: P,
    cos_t1: P,
) -> ([P; 3], [P; 3], P, P) {
    let (j, s, inv_s) = booker_j_and_root(
        Dual {
            v: eps,
            d: P::splat(1.0),
        },
        sin_t1,
        cos_t1,
    );
    (
        [j[0].v, j[1].v, j[2].v],
        [j[0].d, j[1].d, j[2].d],
        s.v,
        inv_s.v,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Gauss-Legendre (5 points) quadrature of the defining integrals.
    fn quadrature(eps: f64, theta1: f64) -> [f64; 3] {
        let nodes = [
            (0.0, 128.0 / 225.0),
            (-0.5384693101056831, 0.47862867049936647),
            (0.5384693101056831, 0.47862867049936647),
            (-0.906179845938664, 0.23692688505618908),
            (0.906179845938664, 0.23692688505618908),
        ];
        let n = 400;
        let h = std::f64::consts::PI / n as f64;
        let mut acc = [0.0; 3];
        for k in 0..n {
            let mid = theta1 + (k as f64 + 0.5) * h;
            for &(x, w) in &nodes {
                let t = mid + 0.5 * h * x;
                let d = 1.0 + eps * t.cos();
                let d3 = d * d * d;
                acc[0] += 0.5 * h * w * t.sin() * t.sin() / d3;
                acc[1] += 0.5 * h * w * t.sin() * t.cos() / d3;
                acc[2] += 0.5 * h * w * t.cos() * t.cos() / d3;
            }
        }
        acc
    }

    #[test]
    fn closed_forms_match_quadrature() {
        for &eps in &[0.0, 1e-9, 0.1, 0.5, 0.8, 0.95] {
            for &t1 in &[-2.0f64, -0.3, 0.0, 0.7, 1.5707963, 2.9, 4.0, 6.0] {
                let j = booker_j(eps, t1.sin(), t1.cos());
                let q = quadrature(eps, t1);
                for i in 0..3 {
                    let scale = q[i].abs().max(1.0);
                    assert!(
                        (j[i] - q[i]).abs() < 1e-10 * scale,
                        "eps {eps} t1 {t1} i {i}: {} vs {}",
                        j[i],
                        q[i]
                    );
                }
            }
        }
    }

    #[test]
    fn eps_derivative_matches_central_difference() {
        for &eps in &[0.05, 0.3, 0.6, 0.9] {
            for &t1 in &[-1.0f64, 0.2, 2.0, 3.5] {
                let (_, dj, _, _) = booker_j_with_eps_derivative(eps, t1.sin(), t1.cos());
                let h = 1e-6;
                let p = booker_j(eps + h, t1.sin(), t1.cos());
                let m = booker_j(eps - h, t1.sin(), t1.cos());
                for i in 0..3 {
                    let fd = (p[i] - m[i]) / (2.0 * h);
                    assert!(
                        (dj[i] - fd).abs() < 1e-6 * fd.abs().max(1.0),
                        "{eps} {t1} {i}: {} vs {fd}",
                        dj[i]
                    );
                }
            }
        }
    }
}
