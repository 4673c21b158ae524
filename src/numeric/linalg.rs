//! Small dense linear-algebra helpers shared by the analyses, the rotor reduction and the
//! implicit integrator.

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

/// LU with partial pivoting of the row-major m x m matrix `a` in place (unit-lower L below the
/// diagonal, U on and above it), row swaps in `piv`. False when a pivot is zero or not finite.
/// Allocation free: for the small systems of the integrator's step loop.
pub fn lu_factor_in_place(a: &mut [f64], m: usize, piv: &mut [usize]) -> bool {
    // The interface systems of the time-stepping loop are 2 per bearing: with a literal size
    // the compiler unrolls the loops (the same operations, so the same bits).
    match m {
        2 => lu_factor_sized(a, 2, piv),
        4 => lu_factor_sized(a, 4, piv),
        6 => lu_factor_sized(a, 6, piv),
        _ => lu_factor_sized(a, m, piv),
    }
}

#[inline(always)]
fn lu_factor_sized(a: &mut [f64], m: usize, piv: &mut [usize]) -> bool {
    for k in 0..m {
        let mut p = k;
        let mut best = a[k * m + k].abs();
        for r in k + 1..m {
            let v = a[r * m + k].abs();
            if v > best {
                (best, p) = (v, r);
            }
        }
        if !(best > 0.0 && best.is_finite()) {
            return false;
        }
        piv[k] = p;
        if p != k {
            for c in 0..m {
                a.swap(k * m + c, p * m + c);
            }
        }
        let inv = 1.0 / a[k * m + k];
        for r in k + 1..m {
            let l = a[r * m + k] * inv;
            a[r * m + k] = l;
            if l != 0.0 {
                let (top, bottom) = a.split_at_mut(r * m);
                let src = &top[k * m + k + 1..k * m + m];
                for (x, s) in bottom[k + 1..m].iter_mut().zip(src) {
                    *x -= l * s;
                }
            }
        }
    }
    true
}

/// Solve A x = b in place with the factors of `lu_factor_in_place`.
pub fn lu_solve_in_place(lu: &[f64], m: usize, piv: &[usize], x: &mut [f64]) {
    lu_substitute(lu, m, piv, x, |r, s| s / lu[r * m + r]);
}

/// The reciprocals of U's diagonal after `lu_factor_in_place`, for `lu_solve_in_place_recip`.
pub fn lu_inverse_diagonal(lu: &[f64], m: usize, inv_diag: &mut [f64]) {
    for (k, d) in inv_diag.iter_mut().enumerate().take(m) {
        *d = 1.0 / lu[k * m + k];
    }
}

/// `lu_solve_in_place` with U's diagonal given by its reciprocals (`lu_inverse_diagonal`): no
/// division on the back-substitution's critical path, for systems solved several times per
/// factorisation.
pub fn lu_solve_in_place_recip(
    lu: &[f64],
    m: usize,
    piv: &[usize],
    inv_diag: &[f64],
    x: &mut [f64],
) {
    lu_substitute(lu, m, piv, x, |r, s| s * inv_diag[r]);
}

/// Row swaps, forward and back substitution; `divide(r, s)` is s / U[r][r].
#[inline(always)]
fn lu_substitute(
    lu: &[f64],
    m: usize,
    piv: &[usize],
    x: &mut [f64],
    divide: impl Fn(usize, f64) -> f64,
) {
    // Literal sizes unroll (see `lu_factor_in_place`).
    match m {
        2 => lu_substitute_sized(lu, 2, piv, x, divide),
        4 => lu_substitute_sized(lu, 4, piv, x, divide),
        6 => lu_substitute_sized(lu, 6, piv, x, divide),
        _ => lu_substitute_sized(lu, m, piv, x, divide),
    }
}

#[inline(always)]
fn lu_substitute_sized(
    lu: &[f64],
    m: usize,
    piv: &[usize],
    x: &mut [f64],
    divide: impl Fn(usize, f64) -> f64,
) {
    for k in 0..m {
        x.swap(k, piv[k]);
    }
    for r in 1..m {
        let row = &lu[r * m..r * m + r];
        let mut s = x[r];
        for (l, v) in row.iter().zip(&x[..r]) {
            s -= l * v;
        }
        x[r] = s;
    }
    for r in (0..m).rev() {
        let row = &lu[r * m..(r + 1) * m];
        let mut s = x[r];
        for c in r + 1..m {
            s -= row[c] * x[c];
        }
        x[r] = divide(r, s);
    }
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

    #[test]
    fn lu_solves_a_system_that_needs_pivoting() {
        // A zero leading pivot forces a row swap.
        let a0 = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, -1.0, 4.0];
        let x_true = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for r in 0..3 {
            b[r] = (0..3).map(|c| a0[r * 3 + c] * x_true[c]).sum();
        }
        let (mut a, mut piv) = (a0, [0; 3]);
        assert!(lu_factor_in_place(&mut a, 3, &mut piv));
        let mut b2 = b;
        lu_solve_in_place(&a, 3, &piv, &mut b);
        for (x, t) in b.iter().zip(x_true) {
            assert!((x - t).abs() < 1e-14, "{b:?}");
        }
        // The same with the reciprocal diagonal.
        let mut inv_diag = [0.0; 3];
        lu_inverse_diagonal(&a, 3, &mut inv_diag);
        lu_solve_in_place_recip(&a, 3, &piv, &inv_diag, &mut b2);
        for (x, t) in b2.iter().zip(x_true) {
            assert!((x - t).abs() < 1e-14, "{b2:?}");
        }
        let mut singular = [1.0, 2.0, 2.0, 4.0];
        assert!(!lu_factor_in_place(&mut singular, 2, &mut [0; 2]));
    }
}
