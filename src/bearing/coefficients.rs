//! Linearised short-bearing coefficients and static relations (physics.md A.7, C.1, C.2, C.4).
//!
//! Frame: x horizontal, y up; the static load on the journal acts along -y (the film pushes +y)
//! and the rotation is x -> y. Linear model F = F0 - K dq - C dq' on the journal.
//! Dimensionless values: Kbar = K C / W, Bbar = B C Omega / W, where Omega = Omega_j + Omega_b
//! (= 2 wbar) so that a rotating sleeve is covered; for a fixed sleeve Omega is the journal speed.

use super::error::{check, BearingError};
use super::film::{Film, FilmKinematics, FilmOptions};
use nalgebra::Complex;
use std::f64::consts::PI;

/// 2x2 matrix, row-major [[xx, xy], [yx, yy]].
pub type Mat2 = [[f64; 2]; 2];

/// Dimensionless stiffness and damping of a plain short bearing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DimensionlessCoefficients {
    /// Kbar = K C / W.
    pub k: Mat2,
    /// Bbar = B C Omega / W.
    pub b: Mat2,
}

/// Dimensional coefficients, F = F0 - K dq - C dq'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Stiffness [N/m].
    pub k: Mat2,
    /// Damping [N s/m].
    pub c: Mat2,
}

fn check_eps(eps: f64) -> Result<(), BearingError> {
    check(
        "eccentricity_ratio",
        eps,
        eps > 0.0 && eps < 1.0,
        "0 < eps < 1",
    )
}

/// Ocvirk (modified Sommerfeld) number S_s = D Omega mu L^3 / (8 W C^2) of the short bearing at
/// eccentricity ratio eps: 1/S_s = eps sqrt(16 eps^2 + pi^2 (1 - eps^2)) / (1 - eps^2)^2.
pub fn ocvirk_number(eps: f64) -> Result<f64, BearingError> {
    check_eps(eps)?;
    let q = 1.0 - eps * eps;
    Ok(q * q / (eps * (16.0 * eps * eps + PI * PI * q).sqrt()))
}

/// Raimondi-Boyd Sommerfeld number S = (S_s / pi) (D / L)^2 of the short bearing.
pub fn sommerfeld_number(eps: f64, length_over_diameter: f64) -> Result<f64, BearingError> {
    check(
        "length_over_diameter",
        length_over_diameter,
        length_over_diameter > 0.0,
        "L/D > 0",
    )?;
    Ok(ocvirk_number(eps)? / PI / (length_over_diameter * length_over_diameter))
}

/// Attitude angle between the load line and the line of centres [rad]:
/// tan(att) = pi sqrt(1 - eps^2) / (4 eps).
pub fn attitude_angle(eps: f64) -> Result<f64, BearingError> {
    check_eps(eps)?;
    Ok((PI * (1.0 - eps * eps).sqrt()).atan2(4.0 * eps))
}

/// Eccentricity ratio for a given Ocvirk number: the root in (0, 1) of the quartic in u = eps^2
/// u^4 - 4u^3 + (6 - S_s^2 (16 - pi^2)) u^2 - (4 + pi^2 S_s^2) u + 1 = 0, evaluated in the
/// well-conditioned form (1 - u)^4 - S_s^2 u (pi^2 + (16 - pi^2) u). The polynomial is +1 at u = 0
/// and -16 S_s^2 at u = 1 and the root is unique, so bisection is exact to rounding.
pub fn eccentricity_from_ocvirk(ocvirk: f64) -> Result<f64, BearingError> {
    check("ocvirk_number", ocvirk, ocvirk > 0.0, "S_s > 0")?;
    let s2 = ocvirk * ocvirk;
    let f = |u: f64| (1.0 - u).powi(4) - s2 * u * (PI * PI + (16.0 - PI * PI) * u);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((0.5 * (lo + hi)).sqrt())
}

/// Closed-form dimensionless coefficients of the short pi-film bearing (Friswell et al. 2010,
/// p.177), physics.md (C1).
pub fn short_bearing_coefficients(eps: f64) -> Result<DimensionlessCoefficients, BearingError> {
    check_eps(eps)?;
    let e2 = eps * eps;
    let q = 1.0 - e2;
    let sq = q.sqrt();
    let pi2 = PI * PI;
    let h0 = 1.0 / (pi2 * q + 16.0 * e2).powf(1.5);
    let kuu = 4.0 * h0 * (pi2 * (2.0 - e2) + 16.0 * e2);
    let kuv = h0 * PI * (pi2 * q * q - 16.0 * e2 * e2) / (eps * sq);
    let kvu = -h0 * PI * (pi2 * q * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (eps * sq);
    let kvv = 4.0 * h0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / q);
    let buu = 2.0 * PI * h0 * sq * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / eps;
    let buv = -8.0 * h0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2);
    let bvv = 2.0 * PI * h0 * (pi2 * q * q + 48.0 * e2) / (eps * sq);
    Ok(DimensionlessCoefficients {
        k: [[kuu, kuv], [kvu, kvv]],
        b: [[buu, buv], [buv, bvv]],
    })
}

/// Rotate a matrix into Lund's load frame (x' along the load, y' 90 deg ahead):
/// M' = T M T^T with T = [[0, -1], [1, 0]].
pub fn to_load_frame(m: &Mat2) -> Mat2 {
    // T M T^T for T = [[0,-1],[1,0]]: [[m_yy, -m_yx], [-m_xy, m_xx]].
    [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]]
}

/// Static operating point of a plain short bearing under a load W on the journal along -y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticOperatingPoint {
    /// Ocvirk number with Omega = Omega_j + Omega_b.
    pub ocvirk_number: f64,
    pub eccentricity_ratio: f64,
    /// Attitude angle [rad].
    pub attitude: f64,
    /// Journal-centre position relative to the sleeve centre [m].
    pub x: f64,
    pub y: f64,
    /// Dimensional coefficients from the closed forms (C1).
    pub coefficients: Coefficients,
}

/// Closed-form static equilibrium and coefficients of a plain short bearing (physics.md A.7, C.1,
/// C.2). `omega_journal + omega_sleeve` must be > 0 (rotation x -> y); `load` > 0 acts along -y.
pub fn static_operating_point(
    film: &Film,
    load: f64,
    omega_journal: f64,
    omega_sleeve: f64,
) -> Result<StaticOperatingPoint, BearingError> {
    film.validate()?;
    check("load", load, load > 0.0, "W > 0 N")?;
    let omega = omega_journal + omega_sleeve;
    check(
        "omega_journal + omega_sleeve",
        omega,
        omega > 0.0,
        "> 0 rad/s (rotation x -> y)",
    )?;
    let d = 2.0 * film.radius;
    let c = film.clearance;
    let ocvirk = d * omega * film.viscosity * film.length.powi(3) / (8.0 * load * c * c);
    let eps = eccentricity_from_ocvirk(ocvirk)?;
    let att = attitude_angle(eps)?;
    let bar = short_bearing_coefficients(eps)?;
    // The journal sits at -pi/2 + att from +x: displaced from the load line in the rotation sense.
    let ang = -0.5 * PI + att;
    let mut k = bar.k;
    let mut cc = bar.b;
    for i in 0..2 {
        for j in 0..2 {
            k[i][j] *= load / c;
            cc[i][j] *= load / (c * omega);
        }
    }
    Ok(StaticOperatingPoint {
        ocvirk_number: ocvirk,
        eccentricity_ratio: eps,
        attitude: att,
        x: eps * c * ang.cos(),
        y: eps * c * ang.sin(),
        coefficients: Coefficients { k, c: cc },
    })
}

/// Coefficients of a centred (unloaded) film: K = c0 wbar [[0, 1], [-1, 0]], C = c0 I with
/// c0 = (pi/2) mu R L^3 / C^3 and wbar = (Omega_in + Omega_out)/2 (physics.md C.1).
pub fn centred_coefficients(film: &Film, omega_inner: f64, omega_outer: f64) -> Coefficients {
    let c0 = film.centred_damping();
    let kxy = c0 * 0.5 * (omega_inner + omega_outer);
    Coefficients {
        k: [[0.0, kxy], [-kxy, 0.0]],
        c: [[c0, 0.0], [0.0, c0]],
    }
}

/// Linear coefficients of a film at any operating point from the analytic Jacobian:
/// K = -dF/dq, C = -dF/dq' (q the relative position of the inner member).
pub fn linearise(film: &Film, kin: &FilmKinematics, opts: &FilmOptions) -> Coefficients {
    let j = film.force_jacobian(kin, opts);
    Coefficients {
        k: [[-j[0][0], -j[0][1]], [-j[1][0], -j[1][1]]],
        c: [[-j[0][2], -j[0][3]], [-j[1][2], -j[1][3]]],
    }
}

/// Rigid symmetric rotor on two identical bearings (mass m per bearing, W = m g): Lund's stability
/// threshold (physics.md C.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LundThreshold {
    /// Equivalent stiffness K_eq (dimensionless).
    pub k_eq: f64,
    /// gamma^2 = (whirl ratio at onset)^2; <= 0 means stable at all speeds.
    pub gamma_squared: f64,
    /// Whirl ratio nu / Omega at onset (None when stable at all speeds).
    pub whirl_ratio: Option<f64>,
    /// Omega_th sqrt(C / g) (None when stable at all speeds).
    pub threshold_speed: Option<f64>,
}

/// Lund's threshold from dimensionless coefficients.
pub fn lund_threshold(bar: &DimensionlessCoefficients) -> LundThreshold {
    let k = &bar.k;
    let b = &bar.b;
    let k_eq = (k[0][0] * b[1][1] + k[1][1] * b[0][0] - k[0][1] * b[1][0] - k[1][0] * b[0][1])
        / (b[0][0] + b[1][1]);
    let gamma_squared = ((k_eq - k[0][0]) * (k_eq - k[1][1]) - k[0][1] * k[1][0])
        / (b[0][0] * b[1][1] - b[0][1] * b[1][0]);
    if gamma_squared > 0.0 && k_eq > 0.0 {
        let g = gamma_squared.sqrt();
        LundThreshold {
            k_eq,
            gamma_squared,
            whirl_ratio: Some(g),
            threshold_speed: Some(k_eq.sqrt() / g),
        }
    } else {
        LundThreshold {
            k_eq,
            gamma_squared,
            whirl_ratio: None,
            threshold_speed: None,
        }
    }
}

/// The eccentricity ratio above which the rigid rotor on short plain bearings is stable at all
/// speeds (gamma^2 = 0; about 0.756), by bisection of gamma^2(eps) on (0.5, 0.9).
pub fn stability_limit_eccentricity() -> Result<f64, BearingError> {
    let g2 = |eps: f64| short_bearing_coefficients(eps).map(|b| lund_threshold(&b).gamma_squared);
    let (mut lo, mut hi) = (0.5f64, 0.9f64);
    if !(g2(lo)? > 0.0 && g2(hi)? < 0.0) {
        return Err(BearingError::NoConvergence {
            what: "stability limit bracket",
            iterations: 0,
            residual: g2(lo)?,
        });
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g2(mid)? > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Complex 2x2 matrix, row-major.
pub type CMat2 = [[Complex<f64>; 2]; 2];

/// Dynamic stiffness Z = K + s C of a film at Laplace variable s.
pub fn impedance(coeffs: &Coefficients, s: Complex<f64>) -> CMat2 {
    let mut z = [[Complex::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            z[i][j] = Complex::new(coeffs.k[i][j], 0.0) + s * coeffs.c[i][j];
        }
    }
    z
}

fn cmul(a: &CMat2, b: &CMat2) -> CMat2 {
    let mut r = [[Complex::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    r
}

fn cinv(a: &CMat2) -> Option<CMat2> {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    if det.norm() == 0.0 || !det.norm().is_finite() {
        return None;
    }
    Some([
        [a[1][1] / det, -a[0][1] / det],
        [-a[1][0] / det, a[0][0] / det],
    ])
}

/// Two films in series through a ring of mass m_r (physics.md C.3, (C2)): the force on the journal
/// is -Z_eff x_j with Z_eff = Z_i - Z_i (Z_i + Z_o + m_r s^2 I)^-1 Z_i. None if the ring block is
/// singular at this s. For eigen-analysis keep the ring DOFs explicitly instead (Z_eff depends on s).
pub fn series_impedance(
    inner: &Coefficients,
    outer: &Coefficients,
    ring_mass: f64,
    s: Complex<f64>,
) -> Option<CMat2> {
    let zi = impedance(inner, s);
    let zo = impedance(outer, s);
    let ms2 = s * s * ring_mass;
    let mut ring = [[Complex::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            ring[i][j] = zi[i][j] + zo[i][j];
        }
        ring[i][i] += ms2;
    }
    let corr = cmul(&zi, &cmul(&cinv(&ring)?, &zi));
    let mut z = zi;
    for i in 0..2 {
        for j in 0..2 {
            z[i][j] -= corr[i][j];
        }
    }
    Some(z)
}
