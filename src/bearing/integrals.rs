//! Booker-type integrals of the short-bearing pi-film (physics.md A.4, (A6)).
//!
//! J_lm(eps, theta1) = integral over (theta1, theta1 + pi) of sin^l(T) cos^m(T) / (1 + eps cos T)^3,
//! for (l, m) = (2, 0), (1, 1), (0, 2). The antiderivatives are the continuous, eps -> 0 regular
//! forms of (A6). The code is generic over a tiny scalar trait so that the same expressions also
//! give the exact partial derivative with respect to eps (forward-mode dual numbers), which the
//! analytic force Jacobian needs. Everything is `Copy`, monomorphised, allocation free.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The few operations the integrals need.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn cst(v: f64) -> Self;
    fn sqrt(self) -> Self;
    fn atan2(self, x: Self) -> Self;
    fn scale(self, k: f64) -> Self;
    /// 1 / self: one division, which products then share (divisions are the slow operation
    /// of these closed forms).
    fn recip(self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
    #[inline(always)]
    fn scale(self, k: f64) -> Self {
        self * k
    }
    #[inline(always)]
    fn recip(self) -> Self {
        1.0 / self
    }
}

/// Value and first derivative with respect to one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual {
    pub v: f64,
    pub d: f64,
}

impl Add for Dual {
    type Output = Dual;
    #[inline(always)]
    fn add(self, o: Dual) -> Dual {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}
impl Sub for Dual {
    type Output = Dual;
    #[inline(always)]
    fn sub(self, o: Dual) -> Dual {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}
impl Mul for Dual {
    type Output = Dual;
    #[inline(always)]
    fn mul(self, o: Dual) -> Dual {
        Dual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}
impl Div for Dual {
    type Output = Dual;
    #[inline(always)]
    fn div(self, o: Dual) -> Dual {
        let q = self.v / o.v;
        Dual {
            v: q,
            d: (self.d - q * o.d) / o.v,
        }
    }
}
impl Neg for Dual {
    type Output = Dual;
    #[inline(always)]
    fn neg(self) -> Dual {
        Dual {
            v: -self.v,
            d: -self.d,
        }
    }
}
impl Real for Dual {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        Dual { v, d: 0.0 }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        Dual {
            v: r,
            d: 0.5 * self.d / r,
        }
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        let r2 = self.v * self.v + x.v * x.v;
        Dual {
            v: self.v.atan2(x.v),
            d: (x.v * self.d - self.v * x.d) / r2,
        }
    }
    #[inline(always)]
    fn scale(self, k: f64) -> Self {
        Dual {
            v: self.v * k,
            d: self.d * k,
        }
    }
    #[inline(always)]
    fn recip(self) -> Self {
        let r = 1.0 / self.v;
        Dual {
            v: r,
            d: -self.d * r * r,
        }
    }
}

/// Antiderivatives (I20, I11, I02) at angle theta (given by its sine and cosine) without the
/// K1 part, which the caller takes in closed form over the half circle.
#[inline(always)]
fn antiderivative_parts<T: Real>(eps: T, one_m_e2: T, sin_t: f64, cos_t: f64) -> [T; 3] {
    let one = T::cst(1.0);
    let inv_d = (one + eps.scale(cos_t)).recip();
    let inv_d2 = inv_d * inv_d;
    let i20_rest = -((eps + T::cst(cos_t)).scale(sin_t) * inv_d2);
    let i11 = inv_d2.scale(-0.5 * cos_t * cos_t);
    let i02_rest = -(eps.scale(3.0 * sin_t) * inv_d) + one_m_e2.scale(sin_t * cos_t) * inv_d2;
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
pub(crate) fn booker_j<T: Real>(eps: T, sin_t1: f64, cos_t1: f64) -> [T; 3] {
    booker_j_and_root(eps, sin_t1, cos_t1).0
}

/// `booker_j` and sqrt(1 - eps^2), which the caller's Couette torque needs too (computed as
/// `((1 - eps) (1 + eps)).sqrt()`, so a caller that takes it itself gets the same bits).
#[inline(always)]
pub(crate) fn booker_j_and_root<T: Real>(eps: T, sin_t1: f64, cos_t1: f64) -> ([T; 3], T) {
    let one = T::cst(1.0);
    let one_m_e2 = (one - eps) * (one + eps);
    let s = one_m_e2.sqrt();
    let beta = eps / (one + s);
    let lo = antiderivative_parts(eps, one_m_e2, sin_t1, cos_t1);
    let hi = antiderivative_parts(eps, one_m_e2, -sin_t1, -cos_t1);
    let dk1 = (T::cst(std::f64::consts::PI)
        + beta.scale(2.0 * sin_t1).atan2(one - beta * beta).scale(2.0))
        / s;
    let half_inv = one_m_e2.recip().scale(0.5);
    let j20 = (dk1 + (hi[0] - lo[0])) * half_inv;
    let j11 = hi[1] - lo[1];
    let j02 =
        ((one + (eps * eps).scale(2.0)) * dk1 + (hi[2] - lo[2])) * half_inv * half_inv.scale(2.0);
    ([j20, j11, j02], s)
}

/// J integrals and their partial derivatives with respect to eps at fixed theta1.
#[inline(always)]
pub(crate) fn booker_j_with_eps_derivative(
    eps: f64,
    sin_t1: f64,
    cos_t1: f64,
) -> ([f64; 3], [f64; 3], f64) {
    let (j, s) = booker_j_and_root(Dual { v: eps, d: 1.0 }, sin_t1, cos_t1);
    ([j[0].v, j[1].v, j[2].v], [j[0].d, j[1].d, j[2].d], s.v)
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
                let j: [f64; 3] = booker_j(eps, t1.sin(), t1.cos());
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
                let (_, dj, _) = booker_j_with_eps_derivative(eps, t1.sin(), t1.cos());
                let h = 1e-6;
                let p: [f64; 3] = booker_j(eps + h, t1.sin(), t1.cos());
                let m: [f64; 3] = booker_j(eps - h, t1.sin(), t1.cos());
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
