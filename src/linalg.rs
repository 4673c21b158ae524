//! Small dense linear-algebra helpers shared by the analyses and the rotor reduction.

use faer::{Mat, Side};

/// Why `congruence_eigen` failed.
#[derive(Debug, Clone, PartialEq)]
pub enum CongruenceError {
    /// The metric matrix P has no Cholesky factor.
    NotPositiveDefinite,
    /// The symmetric eigen solver did not converge.
    Eigen(String),
}

/// Eigenpairs of the symmetric-definite pencil B v = mu P v.
pub struct CongruenceEigen {
    /// Eigenvalues in the solver's order (ascending).
    pub values: Vec<f64>,
    /// Eigenvectors V = L^-T U (P-orthonormal: V^T P V = I), columns in the order of `values`.
    pub vectors: Option<Mat<f64>>,
}

/// B v = mu P v for symmetric B and symmetric positive definite P = L L^T, as the standard
/// problem of C = L^-1 B L^-T (symmetrised against round-off), the one congruence transform
/// behind the undamped modes, the critical speeds and the fixed-interface modes.
pub fn congruence_eigen(
    p: &Mat<f64>,
    b: &Mat<f64>,
    want_vectors: bool,
) -> Result<CongruenceEigen, CongruenceError> {
    let n = p.nrows();
    let llt = p
        .llt(Side::Lower)
        .map_err(|_| CongruenceError::NotPositiveDefinite)?;
    let l = llt.L();
    // C = L^-1 (L^-1 B)^T, using the symmetry of B.
    let mut x = b.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut c = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(c.as_mut());
    let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let evd = c
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| CongruenceError::Eigen(format!("{e:?}")))?;
    let values: Vec<f64> = (0..n).map(|i| evd.S()[i]).collect();
    let vectors = want_vectors.then(|| {
        let mut v = evd.U().to_owned();
        l.transpose().solve_upper_triangular_in_place(v.as_mut());
        v
    });
    Ok(CongruenceEigen { values, vectors })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3x3 pencil with known eigenpairs: B = P diag(1, 2, 5) for P = S S^T.
    #[test]
    fn pencil_eigenpairs_are_exact_and_p_orthonormal() {
        let s = Mat::from_fn(3, 3, |i, j| {
            [[2.0, 0.0, 0.0], [0.5, 1.5, 0.0], [0.3, -0.2, 1.0]][i][j]
        });
        let p = &s * s.transpose();
        // B = P Q diag(mu) Q^-1 with Q = S^-T makes B symmetric: B = S diag(mu) S^T.
        let d = Mat::from_fn(3, 3, |i, j| if i == j { [1.0, 2.0, 5.0][i] } else { 0.0 });
        let b = &s * &d * s.transpose();
        let e = congruence_eigen(&p, &b, true).unwrap();
        for (got, want) in e.values.iter().zip([1.0, 2.0, 5.0]) {
            assert!((got - want).abs() < 1e-12, "{:?}", e.values);
        }
        let v = e.vectors.unwrap();
        let vtpv = v.transpose() * &p * &v;
        let bv = &b * &v;
        let pv = &p * &v;
        for i in 0..3 {
            for j in 0..3 {
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((vtpv[(i, j)] - id).abs() < 1e-12);
                assert!((bv[(i, j)] - e.values[j] * pv[(i, j)]).abs() < 1e-11);
            }
        }
        assert_eq!(
            congruence_eigen(&(-&p), &b, false).err(),
            Some(CongruenceError::NotPositiveDefinite)
        );
    }
}
