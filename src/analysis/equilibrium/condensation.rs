//! The FE rotor condensed onto its journals (the films act there only).

use faer::linalg::solvers::Solve;
use faer::Mat;

use crate::fe::{Dof, Rotor};
use crate::system::Assembly;

/// Shaft stiffness plus the Alford cross-coupling that acts on the static offset, at `speed`
/// [rad/s]: K + K_alford (FE DOFs).
pub(super) fn structural_stiffness(rotor: &Rotor, assembly: &Assembly, speed: f64) -> Mat<f64> {
    let mut k = rotor.stiffness.clone();
    assembly.stamp_static_alford(&mut k, speed);
    k
}

/// Whether the static stiffness changes with speed (a speed-dependent Alford coupling acting on
/// the static offset).
fn static_stiffness_depends_on_speed(assembly: &Assembly) -> bool {
    assembly
        .alford
        .iter()
        .any(|a| a.acts_on_static_offset && a.law.depends_on_speed())
}

/// The FE rotor condensed onto its journals: the films act only on the journal DOFs, so the
/// interior DOFs follow exactly from K_ii q_i = f_i - K_ib q_b. Factorised once (once per speed
/// with a speed-dependent Alford coupling), it turns each Newton step into a solve on the
/// journals and rings only.
#[derive(Debug, Clone)]
pub struct StaticCondensation {
    /// FE indices of the journal x, y DOFs (bearing order) and of all other DOFs.
    pub(super) boundary: Vec<usize>,
    pub(super) interior: Vec<usize>,
    pub(super) lu: faer::linalg::solvers::PartialPivLu<f64>,
    /// K_ii^-1 K_ib and K_bi K_ii^-1 K_ib.
    pub(super) x: Mat<f64>,
    pub(super) kbi_x: Mat<f64>,
    /// The speed it holds at, or None at every speed.
    speed: Option<f64>,
}

impl StaticCondensation {
    /// None when the journals do not hold the rotor (fewer than two bearing stations).
    /// At `speed` [rad/s] (the stiffness of every speed when no coupling depends on it).
    pub fn new(rotor: &Rotor, assembly: &Assembly, speed: f64) -> Option<StaticCondensation> {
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
        let k = structural_stiffness(rotor, assembly, speed);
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
            speed: static_stiffness_depends_on_speed(assembly).then_some(speed),
        })
    }

    pub(super) fn fits(&self, n_fe: usize, speed: f64) -> bool {
        self.boundary.len() + self.interior.len() == n_fe && self.speed.is_none_or(|s| s == speed)
    }
}
