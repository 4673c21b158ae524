//! The FE rotor condensed onto its journals (the films act there only).

use faer::linalg::solvers::Solve;
use faer::Mat;

use crate::fe::{Dof, Rotor};
use crate::system::Assembly;

/// Shaft stiffness plus the Alford cross-coupling, K + K_alford (FE DOFs). A constant coupling:
/// the speed does not enter.
pub(super) fn structural_stiffness(rotor: &Rotor, assembly: &Assembly) -> Mat<f64> {
    let mut k = rotor.stiffness.clone();
    assembly.stamp_alford(&mut k, 0.0);
    k
}

/// The FE rotor condensed onto its journals: the films act only on the journal DOFs, so the
/// interior DOFs follow exactly from K_ii q_i = f_i - K_ib q_b. Factorised once (it does not depend
/// on speed), it turns each Newton step into a solve on the journals and rings only.
#[derive(Debug, Clone)]
pub struct StaticCondensation {
    /// FE indices of the journal x, y DOFs (bearing order) and of all other DOFs.
    pub(super) boundary: Vec<usize>,
    pub(super) interior: Vec<usize>,
    pub(super) lu: faer::linalg::solvers::PartialPivLu<f64>,
    /// K_ii^-1 K_ib and K_bi K_ii^-1 K_ib.
    pub(super) x: Mat<f64>,
    pub(super) kbi_x: Mat<f64>,
}

impl StaticCondensation {
    /// None when the journals do not hold the rotor (fewer than two bearing stations).
    pub fn new(rotor: &Rotor, assembly: &Assembly) -> Option<StaticCondensation> {
        let n = rotor.n_dof();
        let mut boundary = vec![];
        for sb in &rotor.bearings {
            let i = rotor.dof(sb.station, Dof::X);
            if boundary.contains(&i) {
                return None;
            }
            boundary.push(i);
            boundary.push(i + 1);
        }
        let interior: Vec<usize> = (0..n).filter(|i| !boundary.contains(i)).collect();
        let (ni, nb) = (interior.len(), boundary.len());
        if nb < 4 || ni == 0 {
            return None;
        }
        let k = structural_stiffness(rotor, assembly);
        let kii = Mat::from_fn(ni, ni, |r, c| k[(interior[r], interior[c])]);
        let kib = Mat::from_fn(ni, nb, |r, c| k[(interior[r], boundary[c])]);
        let kbi = Mat::from_fn(nb, ni, |r, c| k[(boundary[r], interior[c])]);
        let lu = kii.partial_piv_lu();
        let u = lu.U();
        let (mut pmin, mut pmax) = (f64::INFINITY, 0.0_f64);
        for i in 0..ni {
            pmin = pmin.min(u[(i, i)].abs());
            pmax = pmax.max(u[(i, i)].abs());
        }
        if !(pmin.is_finite() && pmin > 1e-13 * pmax) {
            return None;
        }
        let x = lu.solve(&kib);
        let kbi_x = &kbi * &x;
        Some(StaticCondensation {
            boundary,
            interior,
            lu,
            x,
            kbi_x,
        })
    }

    pub(super) fn fits(&self, n_fe: usize) -> bool {
        self.boundary.len() + self.interior.len() == n_fe
    }
}
