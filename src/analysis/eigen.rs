//! Damped complex eigen-analysis of a linear system at a speed (physics.md F): whirl frequency,
//! log decrement, damping ratio, whirl direction, complex mode shapes, strain-energy split.

use crate::numeric::linalg::{congruence_eigen, CongruenceError};
use faer::{c64, Mat, Side};

use super::energy::{energy_split, EnergySplit};
use super::linear::LinearSystem;
use super::AnalysisError;
use crate::fe::Dof;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WhirlDirection {
    Forward,
    Backward,
    /// Significant stations disagree.
    Mixed,
    /// Degenerate pair (arbitrary eigenvector basis) or planar motion everywhere.
    Unclassified,
}

/// Complex mode shape at one body/station.
#[derive(Debug, Clone, PartialEq)]
pub struct StationShape {
    pub body: String,
    pub station: usize,
    pub z: f64,
    pub x: c64,
    pub y: c64,
    /// Zero for bodies without tilt DOFs.
    pub alpha: c64,
    pub beta: c64,
    /// |X + iY|/2 and |X - iY|/2 of the translation.
    pub forward_amplitude: f64,
    pub backward_amplitude: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct DampedMode {
    /// lambda = sigma + i omega_d with omega_d > 0.
    pub eigenvalue: c64,
    /// Damped natural (whirl) frequency omega_d [rad/s].
    pub whirl_rad_s: f64,
    pub whirl_cpm: f64,
    /// |lambda| [rad/s].
    pub natural_rad_s: f64,
    pub log_dec: f64,
    pub damping_ratio: f64,
    pub direction: WhirlDirection,
    /// Shapes at every station of every body with (x, y) DOFs (normalised: largest translation = 1
    /// with phase 0). Empty if shapes were not requested.
    pub shape: Vec<StationShape>,
    /// Displacement eigenvector over all DOFs, same normalisation.
    pub vector: Vec<c64>,
    pub energy: EnergySplit,
}

#[derive(Debug, Clone, PartialEq)]
pub struct DampedModes {
    pub speed_rad_s: f64,
    /// Modes with omega_d > 0, ascending in whirl frequency.
    pub modes: Vec<DampedMode>,
    /// Real (non-oscillating) eigenvalues, e.g. overdamped or rigid-body modes.
    pub real_eigenvalues: Vec<f64>,
}

/// Reduction of the system to its lowest undamped, non-rotating modes (of M and the symmetric
/// part of the total stiffness) before the complex eigen solve.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    /// n_dof x n_modes, mass-normalised.
    pub vectors: Mat<f64>,
    /// Undamped natural frequencies of the kept modes [rad/s] (negative for negative eigenvalues).
    pub frequencies: Vec<f64>,
}

impl ModalBasis {
    /// The lowest `n_modes` modes of the system (n_modes clamped to n_dof).
    pub fn new(sys: &LinearSystem, n_modes: usize) -> Result<ModalBasis, AnalysisError> {
        let k = sys.total_stiffness();
        let n = k.nrows();
        let ksym = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
        let (w2, v) = generalized_symmetric(&ksym, &sys.mass)?;
        let m = n_modes.min(n);
        let vectors = Mat::from_fn(n, m, |i, j| v[(i, j)]);
        let frequencies = w2[..m]
            .iter()
            .map(|&x| x.signum() * x.abs().sqrt())
            .collect();
        Ok(ModalBasis {
            vectors,
            frequencies,
        })
    }
}

/// Eigenvalues (ascending) and M-normalised vectors of K v = w2 M v, M symmetric positive definite.
///
/// FE rotors have a huge spread of frequencies (tiny rotary inertias of short elements), so the
/// plain M-Cholesky form loses the low eigenvalues to round-off of order eps * w_max^2. When K is
/// positive definite we solve the reverse problem M v = mu K v instead (mu = 1/w2, low modes
/// dominant and accurate); otherwise we shift: (K + s M) with s = the first-pass lowest flexible
/// eigenvalue, which keeps rigid-body zeros accurate to about eps * s.
pub fn generalized_symmetric(
    k: &Mat<f64>,
    m: &Mat<f64>,
) -> Result<(Vec<f64>, Mat<f64>), AnalysisError> {
    if let Ok(r) = reverse_shifted(k, m, 0.0) {
        return Ok(r);
    }
    let (w2, _) = cholesky_form(k, m)?;
    let wmax = w2.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    let shift = w2
        .iter()
        .copied()
        .find(|&x| x > 1e-6 * wmax)
        .unwrap_or(wmax.max(1.0));
    match reverse_shifted(k, m, shift) {
        Ok(r) => Ok(r),
        Err(_) => cholesky_form(k, m),
    }
}

/// (M) v = mu (K + s M) v with K + s M positive definite; w2 = 1/mu - s.
fn reverse_shifted(
    k: &Mat<f64>,
    m: &Mat<f64>,
    shift: f64,
) -> Result<(Vec<f64>, Mat<f64>), AnalysisError> {
    let n = k.nrows();
    let ks = Mat::from_fn(n, n, |i, j| {
        0.5 * (k[(i, j)] + k[(j, i)]) + shift * m[(i, j)]
    });
    let e = congruence_eigen(&ks, m, true).map_err(|e| match e {
        CongruenceError::NotPositiveDefinite => {
            AnalysisError::new("stiffness not positive definite".into())
        }
        CongruenceError::Eigen(m) => {
            AnalysisError::new(format!("symmetric eigen solver failed: {m}"))
        }
    })?;
    let s = &e.values;
    // mu > 0 for every mode of a positive definite M; descending mu = ascending w2.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| s[b].partial_cmp(&s[a]).unwrap_or(std::cmp::Ordering::Equal));
    if order.iter().any(|&i| s[i] <= 0.0) {
        return Err(AnalysisError::new(
            "mass matrix is not positive definite (every DOF needs mass or inertia)".into(),
        ));
    }
    let w2: Vec<f64> = order.iter().map(|&i| 1.0 / s[i] - shift).collect();
    let vectors = e.vectors.unwrap_or_else(|| Mat::zeros(n, n));
    let mut v = Mat::from_fn(n, n, |i, j| vectors[(i, order[j])]);
    // (K + sM)-normalised -> M-normalised: v^T M v = mu.
    for (j, &i) in order.iter().enumerate() {
        let f = 1.0 / s[i].sqrt();
        for r in 0..n {
            v[(r, j)] *= f;
        }
    }
    Ok((w2, v))
}

fn cholesky_form(k: &Mat<f64>, m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), AnalysisError> {
    let n = k.nrows();
    let e = congruence_eigen(m, k, true).map_err(|e| match e {
        CongruenceError::NotPositiveDefinite => AnalysisError::new(
            "mass matrix is not positive definite (every DOF needs mass or inertia)".into(),
        ),
        CongruenceError::Eigen(m) => {
            AnalysisError::new(format!("symmetric eigen solver failed: {m}"))
        }
    })?;
    Ok((e.values, e.vectors.unwrap_or_else(|| Mat::zeros(n, n))))
}

/// Undamped natural frequencies [rad/s] of K v = w^2 M v with the DOFs `fixed` removed (ascending;
/// tiny negative round-off of rigid-body modes is reported as a negative frequency).
pub fn undamped_natural_frequencies(
    m: &Mat<f64>,
    k: &Mat<f64>,
    fixed: &[usize],
) -> Result<Vec<f64>, AnalysisError> {
    let free: Vec<usize> = (0..m.nrows()).filter(|i| !fixed.contains(i)).collect();
    let nf = free.len();
    let mf = Mat::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
    let kf = Mat::from_fn(nf, nf, |i, j| k[(free[i], free[j])]);
    let (w2, _) = generalized_symmetric(&kf, &mf)?;
    Ok(w2.iter().map(|&x| x.signum() * x.abs().sqrt()).collect())
}

/// Options of the damped eigen solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenOptions {
    /// Keep at most this many modes (lowest whirl frequencies).
    pub n_modes: usize,
    /// Compute mode shapes, directions and energies (otherwise only eigenvalues + log dec).
    pub shapes: bool,
}

impl Default for EigenOptions {
    fn default() -> Self {
        EigenOptions {
            n_modes: usize::MAX,
            shapes: true,
        }
    }
}

/// First-order state matrix A = [[0, I], [-M^-1 K, -M^-1 (C + Omega G)]] (K = K + K_extra).
pub fn state_matrix(sys: &LinearSystem, speed: f64) -> Result<Mat<f64>, AnalysisError> {
    let n = sys.n_dof();
    let k = sys.total_stiffness();
    let d = Mat::from_fn(n, n, |i, j| {
        sys.damping[(i, j)] + speed * sys.gyroscopic[(i, j)]
    });
    let llt = sys.mass.llt(Side::Lower).map_err(|_| {
        AnalysisError::new(
            "mass matrix is not positive definite (every DOF needs mass or inertia)".into(),
        )
    })?;
    let mk = faer::linalg::solvers::Solve::solve(&llt, &k);
    let md = faer::linalg::solvers::Solve::solve(&llt, &d);
    Ok(assemble_state(n, &mk, &md))
}

fn assemble_state(n: usize, mk: &Mat<f64>, md: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(2 * n, 2 * n, |i, j| {
        if i < n {
            if j == i + n {
                1.0
            } else {
                0.0
            }
        } else if j < n {
            -mk[(i - n, j)]
        } else {
            -md[(i - n, j - n)]
        }
    })
}

/// Damped modes of the full system at `speed` [rad/s].
pub fn damped_modes(
    sys: &LinearSystem,
    speed: f64,
    opts: EigenOptions,
) -> Result<DampedModes, AnalysisError> {
    let n = sys.n_dof();
    let k = sys.total_stiffness();
    let d = Mat::from_fn(n, n, |i, j| {
        sys.damping[(i, j)] + speed * sys.gyroscopic[(i, j)]
    });
    solve_pencil(sys, speed, &sys.mass, &d, &k, None, opts)
}

/// Damped modes computed in the modal subspace `basis` (much faster; accurate for the modes well
/// below the highest kept undamped frequency). Shapes are expanded to all DOFs.
pub fn damped_modes_reduced(
    sys: &LinearSystem,
    basis: &ModalBasis,
    speed: f64,
    opts: EigenOptions,
) -> Result<DampedModes, AnalysisError> {
    ReducedSystem::new(sys, basis).damped_modes(sys, speed, opts)
}

/// The system projected once onto a modal basis; solving at a speed then costs one small eigen
/// problem (used by Campbell diagrams).
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    pub basis: Mat<f64>,
    pub mass: Mat<f64>,
    pub damping: Mat<f64>,
    pub stiffness: Mat<f64>,
    pub gyroscopic: Mat<f64>,
}

impl ReducedSystem {
    pub fn new(sys: &LinearSystem, basis: &ModalBasis) -> ReducedSystem {
        let p = &basis.vectors;
        let pt = p.transpose();
        let k = sys.total_stiffness();
        ReducedSystem {
            mass: pt * (&sys.mass * p),
            damping: pt * (&sys.damping * p),
            stiffness: pt * (&k * p),
            gyroscopic: pt * (&sys.gyroscopic * p),
            basis: p.clone(),
        }
    }

    /// Damped modes at `speed`; `sys` must be the system the reduction was built from.
    pub fn damped_modes(
        &self,
        sys: &LinearSystem,
        speed: f64,
        opts: EigenOptions,
    ) -> Result<DampedModes, AnalysisError> {
        let m = self.mass.nrows();
        let d = Mat::from_fn(m, m, |i, j| {
            self.damping[(i, j)] + speed * self.gyroscopic[(i, j)]
        });
        solve_pencil(
            sys,
            speed,
            &self.mass,
            &d,
            &self.stiffness,
            Some(&self.basis),
            opts,
        )
    }
}

/// Eigenvalues and displacement eigenvectors of lambda^2 M + lambda D + K.
///
/// Preferred: the inverse of the state matrix, A^-1 = [[-K^-1 D, -K^-1 M], [I, 0]] with
/// eigenvalues 1/lambda. The low modes are then dominant and keep full relative accuracy, whereas
/// A itself carries the (huge) top frequencies of the FE mesh. Falls back to A when K is singular
/// (free rotor).
fn pencil_eigen(
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
    vectors: bool,
    speed: f64,
) -> Result<(Vec<c64>, Option<Mat<c64>>), AnalysisError> {
    let n = m.nrows();
    let fail = |e: faer::linalg::evd::EvdError| {
        AnalysisError::new(format!("eigen solver failed at speed {speed} rad/s: {e:?}"))
    };
    let lu = k.partial_piv_lu();
    let u = lu.U();
    let (mut pmin, mut pmax) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        pmin = pmin.min(u[(i, i)].abs());
        pmax = pmax.max(u[(i, i)].abs());
    }
    let invertible = n > 0 && pmin.is_finite() && pmin > 1e-13 * pmax;
    let (a, inverse) = if invertible {
        let kd = faer::linalg::solvers::Solve::solve(&lu, d);
        let km = faer::linalg::solvers::Solve::solve(&lu, m);
        let b = Mat::from_fn(2 * n, 2 * n, |i, j| {
            if i < n {
                if j < n {
                    -kd[(i, j)]
                } else {
                    -km[(i, j - n)]
                }
            } else if j == i - n {
                1.0
            } else {
                0.0
            }
        });
        (b, true)
    } else {
        let llt = m.llt(Side::Lower).map_err(|_| {
            AnalysisError::new(
                "mass matrix is not positive definite (every DOF needs mass or inertia)".into(),
            )
        })?;
        let mk = faer::linalg::solvers::Solve::solve(&llt, k);
        let md = faer::linalg::solvers::Solve::solve(&llt, d);
        (assemble_state(n, &mk, &md), false)
    };
    let (mut vals, vecs) = if vectors {
        let e = a.eigen().map_err(fail)?;
        let s = e.S();
        let vals: Vec<c64> = (0..2 * n).map(|i| s[i]).collect();
        let u = e.U();
        // Displacement part: the top half in both forms ([q; lambda q]).
        (vals, Some(Mat::from_fn(n, 2 * n, |i, j| u[(i, j)])))
    } else {
        (a.eigenvalues().map_err(fail)?, None)
    };
    if inverse {
        for v in vals.iter_mut() {
            // mu = 0 only for massless directions: report as an infinite real eigenvalue.
            *v = if v.norm() > 0.0 {
                c64::new(1.0, 0.0) / *v
            } else {
                c64::new(f64::INFINITY, 0.0)
            };
        }
    }
    Ok((vals, vecs))
}

fn solve_pencil(
    sys: &LinearSystem,
    speed: f64,
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
    basis: Option<&Mat<f64>>,
    opts: EigenOptions,
) -> Result<DampedModes, AnalysisError> {
    let nq = m.nrows();
    let (values, vectors) = pencil_eigen(m, d, k, opts.shapes, speed)?;
    let scale = values
        .iter()
        .filter(|v| v.re.is_finite())
        .map(|v| v.norm())
        .fold(0.0, f64::max)
        .max(1e-300);
    let mut osc: Vec<usize> = Vec::new();
    let mut real_eigenvalues = Vec::new();
    for (i, v) in values.iter().enumerate() {
        if v.im > 1e-12 * scale {
            osc.push(i);
        } else if v.im.abs() <= 1e-12 * scale {
            real_eigenvalues.push(v.re);
        }
    }
    osc.sort_by(|&i, &j| {
        values[i]
            .im
            .partial_cmp(&values[j].im)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    osc.truncate(opts.n_modes);
    let region_names: Vec<String> = regions_in(sys);
    let mut modes = Vec::with_capacity(osc.len());
    for (rank, &i) in osc.iter().enumerate() {
        let lam = values[i];
        let wd = lam.im;
        let mut mode = DampedMode {
            eigenvalue: lam,
            whirl_rad_s: wd,
            whirl_cpm: wd * 60.0 / (2.0 * std::f64::consts::PI),
            natural_rad_s: lam.norm(),
            log_dec: -2.0 * std::f64::consts::PI * lam.re / wd,
            damping_ratio: -lam.re / lam.norm(),
            direction: WhirlDirection::Unclassified,
            shape: Vec::new(),
            vector: Vec::new(),
            energy: EnergySplit::default(),
        };
        if let Some(u) = &vectors {
            let top: Vec<c64> = (0..nq).map(|r| u[(r, i)]).collect();
            let mut phi = match basis {
                Some(p) => (0..p.nrows())
                    .map(|r| (0..nq).fold(c64::new(0.0, 0.0), |acc, c| acc + top[c] * p[(r, c)]))
                    .collect(),
                None => top,
            };
            normalise(sys, &mut phi);
            mode.shape = station_shapes(sys, &phi);
            let degenerate = osc
                .iter()
                .enumerate()
                .any(|(r2, &j)| r2 != rank && (values[j] - lam).norm() <= 1e-6 * lam.norm());
            mode.direction = if degenerate {
                WhirlDirection::Unclassified
            } else {
                classify(sys, &mode.shape)
            };
            mode.energy = energy_split(&sys.energy_terms, &phi, &region_names);
            mode.vector = phi;
        }
        modes.push(mode);
    }
    Ok(DampedModes {
        speed_rad_s: speed,
        modes,
        real_eigenvalues,
    })
}

fn regions_in(sys: &LinearSystem) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for t in &sys.energy_terms {
        if let super::linear::EnergyGroup::ShaftElement {
            region: Some(r), ..
        } = &t.group
        {
            if !out.contains(r) {
                out.push(r.clone());
            }
        }
    }
    out
}

/// Scale so that the largest translational component is 1 with phase 0.
fn normalise(sys: &LinearSystem, phi: &mut [c64]) {
    let mut best = c64::new(0.0, 0.0);
    for (i, l) in sys.dofs.iter().enumerate() {
        if matches!(l.dof, Dof::X | Dof::Y) && phi[i].norm() > best.norm() {
            best = phi[i];
        }
    }
    if best.norm() == 0.0 {
        best =
            phi.iter().copied().fold(
                c64::new(0.0, 0.0),
                |a, b| if b.norm() > a.norm() { b } else { a },
            );
    }
    if best.norm() > 0.0 {
        let s = best.conj() / (best.norm() * best.norm());
        for v in phi.iter_mut() {
            *v *= s;
        }
    }
}

fn station_shapes(sys: &LinearSystem, phi: &[c64]) -> Vec<StationShape> {
    let mut out: Vec<StationShape> = Vec::new();
    let zero = c64::new(0.0, 0.0);
    for (i, l) in sys.dofs.iter().enumerate() {
        let Some(st) = l.station else { continue };
        let idx = match out.iter().position(|s| s.body == l.body && s.station == st) {
            Some(p) => p,
            None => {
                out.push(StationShape {
                    body: l.body.clone(),
                    station: st,
                    z: sys.station_z.get(st).copied().unwrap_or(f64::NAN),
                    x: zero,
                    y: zero,
                    alpha: zero,
                    beta: zero,
                    forward_amplitude: 0.0,
                    backward_amplitude: 0.0,
                });
                out.len() - 1
            }
        };
        let s = &mut out[idx];
        match l.dof {
            Dof::X => s.x = phi[i],
            Dof::Y => s.y = phi[i],
            Dof::Alpha => s.alpha = phi[i],
            Dof::Beta => s.beta = phi[i],
        }
    }
    let i = c64::new(0.0, 1.0);
    for s in &mut out {
        s.forward_amplitude = (s.x + i * s.y).norm() / 2.0;
        s.backward_amplitude = (s.x - i * s.y).norm() / 2.0;
    }
    out
}

/// Forward iff Im(conj(X) Y) < 0 (equivalently |X + iY| > |X - iY|) at every significant station;
/// tilts use the slopes (dx/dz, dy/dz) = (beta, -alpha), weighted by the shaft length.
fn classify(sys: &LinearSystem, shapes: &[StationShape]) -> WhirlDirection {
    let length = match (sys.station_z.first(), sys.station_z.last()) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => 1.0,
    };
    let i = c64::new(0.0, 1.0);
    let mut items: Vec<(f64, f64)> = Vec::new(); // (amplitude, ellipticity)
    for s in shapes {
        for (x, y, w) in [(s.x, s.y, 1.0), (s.beta, -s.alpha, length)] {
            let f = (x + i * y).norm();
            let b = (x - i * y).norm();
            if f + b > 0.0 {
                items.push((w * (f + b), (f - b) / (f + b)));
            }
        }
    }
    let amax = items.iter().map(|t| t.0).fold(0.0, f64::max);
    let (mut fwd, mut bwd) = (false, false);
    for (a, e) in items {
        if a < 1e-2 * amax {
            continue;
        }
        if e > 1e-3 {
            fwd = true;
        } else if e < -1e-3 {
            bwd = true;
        }
    }
    match (fwd, bwd) {
        (true, false) => WhirlDirection::Forward,
        (false, true) => WhirlDirection::Backward,
        (true, true) => WhirlDirection::Mixed,
        (false, false) => WhirlDirection::Unclassified,
    }
}

/// How two shaft stations (the compressor and turbine wheels) move relative to each other in a
/// mode: together (cylindrical, translatory) or against each other (conical, pivoting).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPhase {
    pub in_phase: bool,
    /// Phase of station b's (x, y) motion relative to station a's, in (-180, 180] degrees.
    pub relative_phase_deg: f64,
    /// |motion at b| / |motion at a|.
    pub amplitude_ratio: f64,
}

/// Wheel phase of `mode` between shaft stations `a` and `b`; None when the mode has no shapes or
/// either station barely moves (below 1e-6 of the largest translation).
pub fn wheel_phase(mode: &DampedMode, a: usize, b: usize) -> Option<WheelPhase> {
    let at = |s: usize| {
        mode.shape
            .iter()
            .find(|p| p.body == "shaft" && p.station == s)
    };
    let (pa, pb) = (at(a)?, at(b)?);
    let na = (pa.x.norm_sqr() + pa.y.norm_sqr()).sqrt();
    let nb = (pb.x.norm_sqr() + pb.y.norm_sqr()).sqrt();
    let largest = mode
        .shape
        .iter()
        .map(|p| (p.x.norm_sqr() + p.y.norm_sqr()).sqrt())
        .fold(0.0, f64::max);
    if na <= 1e-6 * largest || nb <= 1e-6 * largest {
        return None;
    }
    // Hermitian inner product of the two (x, y) motions: its phase is the mean phase lag.
    let p = pb.x * pa.x.conj() + pb.y * pa.y.conj();
    let deg = p.im.atan2(p.re).to_degrees();
    Some(WheelPhase {
        in_phase: p.re > 0.0,
        relative_phase_deg: if deg <= -180.0 { 180.0 } else { deg },
        amplitude_ratio: nb / na,
    })
}
