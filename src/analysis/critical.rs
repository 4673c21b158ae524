//! Undamped synchronous forward critical speeds on isotropic bearings, with planar mode shapes and
//! potential-energy distribution; and the critical speed map (criticals vs bearing stiffness).
//!
//! In the complex coordinate w = u + i v (u the x-z plane (x, beta), v the y-z plane (y, -alpha))
//! the isotropic rotor obeys M w'' - i Omega G_p w' + K w = 0, where G_p is the plane form of the
//! gyroscopic coupling (G_p = 2 M_r for elements, Ip for disks). Forward circular whirl
//! w = W e^{i omega t} at omega = Omega gives the real symmetric problem
//! K W = omega^2 (M - G_p) W. M - G_p is indefinite when disks have Ip > Id, so we solve
//! (M - G_p) W = mu K W with K positive definite and keep mu = 1/omega^2 > 0.

use crate::numeric::linalg::{congruence_eigen, CongruenceError};
use faer::{c64, Mat};

use super::energy::{energy_split, EnergySplit};
use super::linear::isotropic_bearing_system;
use super::AnalysisError;
use crate::fe::{Rotor, StationBearing};

/// Planar mode shape at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarStation {
    pub z: f64,
    /// Lateral displacement (normalised: largest |displacement| = 1, positive).
    pub displacement: f64,
    /// Slope dw/dz [1/m] in the same normalisation.
    pub slope: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeed {
    pub speed_rad_s: f64,
    pub rpm: f64,
    pub shape: Vec<PlanarStation>,
    pub energy: EnergySplit,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeeds {
    /// Bearing stiffness used at every bearing [N/m].
    pub bearing_stiffness: f64,
    pub bearings: Vec<StationBearing>,
    /// Ascending.
    pub modes: Vec<CriticalSpeed>,
}

/// Plane DOF map: plane index 2s -> (x, y) of station s, 2s + 1 -> (beta, alpha).
fn plane_dofs(n_st: usize) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let mut xs = Vec::with_capacity(2 * n_st);
    let mut ys = Vec::with_capacity(2 * n_st);
    let mut sign = Vec::with_capacity(2 * n_st);
    for s in 0..n_st {
        xs.extend_from_slice(&[4 * s, 4 * s + 3]);
        ys.extend_from_slice(&[4 * s + 1, 4 * s + 2]);
        sign.extend_from_slice(&[1.0, -1.0]);
    }
    (xs, ys, sign)
}

/// Plane matrices (K with bearings, M - G_p) of the rotor on isotropic bearings k.
fn synchronous_plane(rotor: &Rotor, k: f64) -> (Mat<f64>, Mat<f64>) {
    let n_st = rotor.n_stations();
    let (xs, ys, sign) = plane_dofs(n_st);
    let n = xs.len();
    let mut kp = Mat::from_fn(n, n, |i, j| rotor.stiffness[(xs[i], xs[j])]);
    for b in &rotor.bearings {
        kp[(2 * b.station, 2 * b.station)] += k;
    }
    let bp = Mat::from_fn(n, n, |i, j| {
        rotor.mass[(xs[i], xs[j])] - rotor.gyroscopic[(xs[i], ys[j])] * sign[j]
    });
    (kp, bp)
}

/// Eigenvalues mu (descending) and vectors of (B) W = mu K W, K symmetric positive definite.
fn reverse_symmetric_eigen(
    kp: &Mat<f64>,
    bp: &Mat<f64>,
    want_vectors: bool,
) -> Result<(Vec<f64>, Option<Mat<f64>>), AnalysisError> {
    let e = congruence_eigen(kp, bp, want_vectors).map_err(|e| match e {
        CongruenceError::NotPositiveDefinite => AnalysisError::new("stiffness with bearings is not positive definite: the rotor needs bearings that restrain both translation and tilt (bearing stiffness > 0 at >= 2 stations)".to_string()),
        CongruenceError::Eigen(m) => AnalysisError::new(format!("symmetric eigen solver failed: {m}")),
    })?;
    let s = &e.values;
    let mut order: Vec<usize> = (0..s.len()).collect();
    order.sort_by(|&a, &b| s[b].partial_cmp(&s[a]).unwrap_or(std::cmp::Ordering::Equal));
    let mu: Vec<f64> = order.iter().map(|&i| s[i]).collect();
    let vectors = e
        .vectors
        .map(|v| Mat::from_fn(v.nrows(), v.ncols(), |i, j| v[(i, order[j])]));
    Ok((mu, vectors))
}

fn check_k(k: f64) -> Result<(), AnalysisError> {
    if k.is_finite() && k > 0.0 {
        Ok(())
    } else {
        Err(AnalysisError::new(format!(
            "bearing stiffness k = {k} N/m must be finite and > 0"
        )))
    }
}

/// The first `n_modes` synchronous forward critical speeds with every bearing replaced by the
/// isotropic stiffness `k` [N/m] (no damping, no cross-coupling).
pub fn critical_speeds(
    rotor: &Rotor,
    k: f64,
    n_modes: usize,
) -> Result<CriticalSpeeds, AnalysisError> {
    check_k(k)?;
    let (kp, bp) = synchronous_plane(rotor, k);
    let (mu, w) = reverse_symmetric_eigen(&kp, &bp, true)?;
    let w = w.ok_or_else(|| AnalysisError::new("internal: no eigenvectors".into()))?;
    let sys = isotropic_bearing_system(rotor, k, 0.0, None)?;
    let region_names: Vec<String> = rotor.regions.iter().map(|r| r.name.clone()).collect();
    let n_st = rotor.n_stations();
    let mut modes = Vec::new();
    for (j, &m) in mu.iter().enumerate() {
        if modes.len() >= n_modes || m <= 0.0 {
            break;
        }
        let omega = 1.0 / m.sqrt();
        // Normalise: largest |displacement| = 1 and positive.
        let mut vmax = 0.0f64;
        for s in 0..n_st {
            let v = w[(2 * s, j)];
            if v.abs() > vmax.abs() {
                vmax = v;
            }
        }
        let scale = if vmax != 0.0 { 1.0 / vmax } else { 1.0 };
        let shape: Vec<PlanarStation> = (0..n_st)
            .map(|s| PlanarStation {
                z: rotor.station_z[s],
                displacement: w[(2 * s, j)] * scale,
                slope: w[(2 * s + 1, j)] * scale,
            })
            .collect();
        // Energy with the mode placed in the x-z plane of the full DOF vector (beta = slope).
        let mut phi = vec![c64::new(0.0, 0.0); rotor.n_dof()];
        for s in 0..n_st {
            phi[4 * s] = c64::new(shape[s].displacement, 0.0);
            phi[4 * s + 3] = c64::new(shape[s].slope, 0.0);
        }
        let energy = energy_split(&sys.energy_terms, &phi, &region_names);
        modes.push(CriticalSpeed {
            speed_rad_s: omega,
            rpm: omega * 30.0 / std::f64::consts::PI,
            shape,
            energy,
        });
    }
    Ok(CriticalSpeeds {
        bearing_stiffness: k,
        bearings: rotor.bearings.clone(),
        modes,
    })
}

/// One point of the critical speed map.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedMapPoint {
    pub bearing_stiffness: f64,
    /// First critical speeds [rad/s], ascending (fewer if the rotor has fewer forward criticals).
    pub speeds_rad_s: Vec<f64>,
}

/// First `n_modes` synchronous forward criticals vs bearing stiffness on a log sweep of
/// `n_points` from `k_min` to `k_max` [N/m].
pub fn critical_speed_map(
    rotor: &Rotor,
    k_min: f64,
    k_max: f64,
    n_points: usize,
    n_modes: usize,
) -> Result<Vec<CriticalSpeedMapPoint>, AnalysisError> {
    check_k(k_min)?;
    check_k(k_max)?;
    if n_points < 2 || k_max <= k_min {
        return Err(AnalysisError::new(format!(
            "critical speed map needs n_points >= 2 (got {n_points}) and k_max > k_min (got {k_min} .. {k_max} N/m)"
        )));
    }
    let mut out = Vec::with_capacity(n_points);
    for i in 0..n_points {
        let k = k_min * (k_max / k_min).powf(i as f64 / (n_points - 1) as f64);
        let (kp, bp) = synchronous_plane(rotor, k);
        let (mu, _) = reverse_symmetric_eigen(&kp, &bp, false)?;
        let speeds_rad_s = mu
            .iter()
            .take_while(|&&m| m > 0.0)
            .take(n_modes)
            .map(|&m| 1.0 / m.sqrt())
            .collect();
        out.push(CriticalSpeedMapPoint {
            bearing_stiffness: k,
            speeds_rad_s,
        });
    }
    Ok(out)
}
