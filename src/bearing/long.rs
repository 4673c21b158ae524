//! Optional long-bearing (Sommerfeld, L/D >~ 2) film with Guembel truncation (physics.md A.6).
//!
//! The full-Sommerfeld pressure of (A7) needs an additive datum; it is fixed by **p = 0 at the
//! maximum film (Theta = 0)**, a modelling choice (authors differ). With the squeeze bracket
//! written non-singularly,
//!
//! p = 6 mu (R/C)^2 / D^2 [ 2 eps omega_e sin T (2 + eps cos T) / (2 + eps^2)
//!                          + eps_dot (1 - cos T)(2 + eps (1 + cos T)) / (1 + eps)^2 ],
//!
//! negative pressures are set to zero and F = R L integral of p+ (cos T e_r + sin T e_t) dT.
//! The bracket is a trigonometric polynomial of degree 2, so it has at most four zeros; they are
//! located by sampling (96 points) and bisection, and each positive arc is integrated by
//! composite Gauss-Legendre quadrature. Short-bearing theory (`film`) remains the primary model.

use super::film::{Film, FilmKinematics};
use std::f64::consts::PI;

/// Force of the long film on the inner member.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LongFilmForce {
    pub fx: f64,
    pub fy: f64,
    /// Line-of-centres components.
    pub radial_force: f64,
    pub tangential_force: f64,
}

/// Closed form for eps_dot = 0 (rotation/whirl), per mu R L (R/C)^2:
/// f_r = -24 |omega_e| eps^2 / ((2 + eps^2)(1 - eps^2)), f_t = 12 pi omega_e eps / ((2 + eps^2) sqrt(1 - eps^2)).
pub fn long_rotation_forces(eps: f64, omega_e: f64) -> (f64, f64) {
    let q = 1.0 - eps * eps;
    (
        -24.0 * omega_e.abs() * eps * eps / ((2.0 + eps * eps) * q),
        12.0 * PI * omega_e * eps / ((2.0 + eps * eps) * q.sqrt()),
    )
}

/// Closed form for pure squeeze eps_dot > 0 with the datum p(0) = 0, per mu R L (R/C)^2:
/// f_r = -12 pi eps_dot / (1 - eps^2)^1.5 (zero for eps_dot <= 0).
pub fn long_squeeze_force(eps: f64, eps_dot: f64) -> f64 {
    if eps_dot <= 0.0 {
        0.0
    } else {
        -12.0 * PI * eps_dot / (1.0 - eps * eps).powf(1.5)
    }
}

const GL8: [(f64, f64); 8] = [
    (-0.9602898564975363, 0.10122853629037626),
    (-0.7966664774136267, 0.22238103445337448),
    (-0.525532409916329, 0.31370664587788727),
    (-0.1834346424956498, 0.362683783378362),
    (0.1834346424956498, 0.362683783378362),
    (0.525532409916329, 0.31370664587788727),
    (0.7966664774136267, 0.22238103445337448),
    (0.9602898564975363, 0.10122853629037626),
];

/// Long-bearing Guembel film force at a relative state. `max_eccentricity_ratio` bounds eps
/// (the long film diverges as (1 - eps^2)^-3/2); there is no contact model here.
pub fn long_film_force(
    film: &Film,
    k: &FilmKinematics,
    max_eccentricity_ratio: f64,
) -> LongFilmForce {
    let c = film.clearance;
    let e = (k.x * k.x + k.y * k.y).sqrt();
    let eps_true = e / c;
    let (cos, sin) = if eps_true >= 1e-12 {
        (k.x / e, k.y / e)
    } else {
        let v = (k.vx * k.vx + k.vy * k.vy).sqrt();
        if v > 0.0 {
            (k.vx / v, k.vy / v)
        } else {
            (1.0, 0.0)
        }
    };
    let eps = eps_true.min(max_eccentricity_ratio);
    let vr = k.vx * cos + k.vy * sin;
    let vt = -k.vx * sin + k.vy * cos;
    let a = vr / c; // eps_dot
    let b = eps * 0.5 * (k.omega_inner + k.omega_outer) - vt / c; // eps omega_e
    let rot = 2.0 * b / (2.0 + eps * eps);
    let sq = a / ((1.0 + eps) * (1.0 + eps));
    // Bracket g(T) (without 1/D^2 > 0): its sign is the sign of p.
    let g = |t: f64| {
        let (s, co) = t.sin_cos();
        rot * s * (2.0 + eps * co) + sq * (1.0 - co) * (2.0 + eps * (1.0 + co))
    };
    let n = 96;
    let h = 2.0 * PI / n as f64;
    let mut fr = 0.0;
    let mut ft = 0.0;
    let mut integrate = |lo: f64, hi: f64| {
        let panels = 8;
        let w = (hi - lo) / panels as f64;
        for p in 0..panels {
            let mid = lo + (p as f64 + 0.5) * w;
            for &(x, wt) in &GL8 {
                let t = mid + 0.5 * w * x;
                let (s, co) = t.sin_cos();
                let d = 1.0 + eps * co;
                let p_val = g(t).max(0.0) / (d * d);
                fr += 0.5 * w * wt * p_val * co;
                ft += 0.5 * w * wt * p_val * s;
            }
        }
    };
    // Sign changes between staggered samples (the datum zero at T = 0 is never a sample),
    // refined by bisection; at most four zeros exist.
    let mut roots = [0.0f64; 8];
    let mut count = 0;
    let sample = |i: usize| g((i as f64 + 0.5) * h);
    for i in 0..n {
        let (lo, hi) = ((i as f64 + 0.5) * h, (i as f64 + 1.5) * h);
        let glo = sample(i);
        if (glo > 0.0) != (sample(i + 1) > 0.0) && count < roots.len() {
            let (mut l, mut r) = (lo, hi);
            for _ in 0..60 {
                let mid = 0.5 * (l + r);
                if (g(mid) > 0.0) == (glo > 0.0) {
                    l = mid;
                } else {
                    r = mid;
                }
            }
            roots[count] = 0.5 * (l + r);
            count += 1;
        }
    }
    if count == 0 {
        if sample(0) > 0.0 {
            integrate(0.0, 2.0 * PI);
        }
    } else {
        for j in 0..count {
            let lo = roots[j];
            let hi = if j + 1 < count {
                roots[j + 1]
            } else {
                roots[0] + 2.0 * PI
            };
            if g(0.5 * (lo + hi)) > 0.0 {
                integrate(lo, hi);
            }
        }
    }
    let scale = 6.0 * film.viscosity * film.radius * film.length * (film.radius / c).powi(2);
    fr *= scale;
    ft *= scale;
    LongFilmForce {
        fx: fr * cos - ft * sin,
        fy: fr * sin + ft * cos,
        radial_force: fr,
        tangential_force: ft,
    }
}
