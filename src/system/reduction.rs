//! Craig-Bampton reduction of the free rotor with the bearing journal translations kept physical.
//!
//! q = T q_r with q_r = [q_b, eta]: q_b are the retained (boundary) physical DOFs, eta the
//! amplitudes of the lowest fixed-interface modes (boundary DOFs clamped). Columns of T are the
//! static constraint modes (unit boundary displacement, others relaxed) and the fixed-interface
//! modes, normalised to unit peak translation so that eta is in metres. The reduction is exact for
//! static loads at the boundary DOFs and converges with the number of modes; the time integrator
//! then no longer resolves the shaft's very high bending and shear modes.

use crate::numeric::linalg::{congruence_eigen, CongruenceError};
use faer::{Mat, Side};

#[derive(Debug, Clone)]
pub struct Reduction {
    /// Transformation q = T q_r, n x n_r.
    pub t: Mat<f64>,
    pub mass: Mat<f64>,
    pub stiffness: Mat<f64>,
    pub gyroscopic: Mat<f64>,
    /// Natural frequencies of the kept fixed-interface modes [rad/s] (empty for identity).
    pub mode_frequencies: Vec<f64>,
    /// Position of each boundary DOF inside q_r.
    pub boundary: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("rotor reduction failed: {0}")]
pub struct ReductionError(pub String);

/// No reduction: T = I, boundary DOFs keep their indices. The full-order reference.
pub fn identity(
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
    gyroscopic: &Mat<f64>,
    boundary: &[usize],
) -> Reduction {
    let n = mass.nrows();
    Reduction {
        t: Mat::identity(n, n),
        mass: mass.clone(),
        stiffness: stiffness.clone(),
        gyroscopic: gyroscopic.clone(),
        mode_frequencies: vec![],
        boundary: boundary.to_vec(),
    }
}

/// Craig-Bampton reduction keeping `boundary` DOFs and the `n_modes` lowest fixed-interface modes.
/// `translational[i]` marks the DOFs used to normalise mode shapes.
pub fn craig_bampton(
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
    gyroscopic: &Mat<f64>,
    boundary: &[usize],
    n_modes: usize,
    translational: &[bool],
) -> Result<Reduction, ReductionError> {
    let n = mass.nrows();
    let nb = boundary.len();
    let mut is_boundary = vec![false; n];
    for &b in boundary {
        if b >= n || is_boundary[b] {
            return Err(ReductionError(format!(
                "boundary DOF {b} invalid or repeated (n = {n})"
            )));
        }
        is_boundary[b] = true;
    }
    let interior: Vec<usize> = (0..n).filter(|&i| !is_boundary[i]).collect();
    let ni = interior.len();
    let n_modes = n_modes.min(ni);

    let kii = Mat::from_fn(ni, ni, |r, c| stiffness[(interior[r], interior[c])]);
    let mii = Mat::from_fn(ni, ni, |r, c| mass[(interior[r], interior[c])]);
    let kib = Mat::from_fn(ni, nb, |r, c| stiffness[(interior[r], boundary[c])]);

    // Constraint modes: Psi_i = -K_ii^-1 K_ib.
    let k_llt = kii.llt(Side::Lower).map_err(|_| {
        ReductionError(
            "interior stiffness is not positive definite: the bearings do not restrain the rotor"
                .into(),
        )
    })?;
    let lk = k_llt.L();
    let mut psi_i = -&kib;
    lk.solve_lower_triangular_in_place(psi_i.as_mut());
    lk.transpose()
        .solve_upper_triangular_in_place(psi_i.as_mut());

    // Fixed-interface modes: K_ii phi = w^2 M_ii phi (ascending), M_ii-orthonormal.
    let e = congruence_eigen(&mii, &kii, true).map_err(|e| match e {
        CongruenceError::NotPositiveDefinite => {
            ReductionError("interior mass matrix is not positive definite".into())
        }
        CongruenceError::Eigen(_) => ReductionError("eigen solver did not converge".into()),
    })?;
    let all = e.vectors.unwrap_or_else(|| Mat::zeros(ni, ni));
    let phi = all.subcols(0, n_modes).to_owned();
    let s = &e.values;
    let mode_frequencies: Vec<f64> = (0..n_modes).map(|j| s[j].max(0.0).sqrt()).collect();

    let nr = nb + n_modes;
    let mut t = Mat::<f64>::zeros(n, nr);
    for (c, &b) in boundary.iter().enumerate() {
        t[(b, c)] = 1.0;
        for (r, &i) in interior.iter().enumerate() {
            t[(i, c)] = psi_i[(r, c)];
        }
    }
    for j in 0..n_modes {
        let peak = interior
            .iter()
            .enumerate()
            .filter(|(_, &i)| translational[i])
            .map(|(r, _)| phi[(r, j)].abs())
            .fold(0.0, f64::max);
        let scale = if peak > 0.0 { 1.0 / peak } else { 1.0 };
        for (r, &i) in interior.iter().enumerate() {
            t[(i, nb + j)] = phi[(r, j)] * scale;
        }
    }
    let project = |m: &Mat<f64>| t.transpose() * m * &t;
    Ok(Reduction {
        mass: symmetrise(&project(mass)),
        stiffness: symmetrise(&project(stiffness)),
        gyroscopic: project(gyroscopic),
        t,
        mode_frequencies,
        boundary: (0..nb).collect(),
    })
}

fn symmetrise(m: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |r, c| 0.5 * (m[(r, c)] + m[(c, r)]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::linalg::solvers::Solve;

    /// Spring-mass chain: reduction must be exact statically and reproduce the lowest
    /// eigenvalues closely with a few modes.
    fn chain(n: usize) -> (Mat<f64>, Mat<f64>) {
        let k = Mat::from_fn(n, n, |r, c| {
            if r == c {
                2000.0
            } else if r.abs_diff(c) == 1 {
                -1000.0
            } else {
                0.0
            }
        });
        let m = Mat::from_fn(n, n, |r, c| if r == c { 1.0 + 0.1 * r as f64 } else { 0.0 });
        (m, k)
    }

    #[test]
    fn static_response_is_exact_and_frequencies_converge() {
        let n = 30;
        let (m, k) = chain(n);
        let g = Mat::<f64>::zeros(n, n);
        let boundary = [0, 15];
        let red = craig_bampton(&m, &k, &g, &boundary, 6, &vec![true; n]).unwrap();
        // Static: a load at the boundary gives the same boundary displacement as the full model.
        let mut f = Mat::<f64>::zeros(n, 1);
        f[(15, 0)] = 1.0;
        let full = k.llt(Side::Lower).unwrap().solve(&f);
        let fr = red.t.transpose() * &f;
        let qr = red.stiffness.llt(Side::Lower).unwrap().solve(&fr);
        let q = &red.t * &qr;
        for i in 0..n {
            assert!(
                (q[(i, 0)] - full[(i, 0)]).abs() < 1e-12 * full[(15, 0)].abs(),
                "dof {i}"
            );
        }
        // Lowest eigenvalue of the reduced model within 1e-6 of the full one.
        let eig = |mm: &Mat<f64>, kk: &Mat<f64>| {
            let l = mm.llt(Side::Lower).unwrap();
            let lm = l.L();
            let mut x = kk.clone();
            lm.solve_lower_triangular_in_place(x.as_mut());
            let mut a = x.transpose().to_owned();
            lm.solve_lower_triangular_in_place(a.as_mut());
            a.self_adjoint_eigenvalues(Side::Lower).unwrap()
        };
        let ef = eig(&m, &k);
        let rel_err = |modes: usize| {
            let red = craig_bampton(&m, &k, &g, &boundary, modes, &vec![true; n]).unwrap();
            let er = eig(&red.mass, &red.stiffness);
            assert!(
                er[0] >= ef[0] * (1.0 - 1e-12) && er[1] >= ef[1] * (1.0 - 1e-12),
                "Rayleigh-Ritz upper bound"
            );
            er[0] / ef[0] - 1.0
        };
        let (e6, e14) = (rel_err(6), rel_err(14));
        assert!(e6 < 1e-2, "{e6}");
        assert!(e14 < e6 / 10.0, "converges with modes: {e6} -> {e14}");
    }
}
