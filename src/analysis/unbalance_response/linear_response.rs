//! The linear unbalance response: the films linearised at the static equilibrium (or centred),
//! the complex amplitudes of every DOF, the orbit ellipses and transmitted forces.

use faer::linalg::solvers::Solve;
use faer::Mat;

use super::complex::C64;
use super::harmonic_balance::orbit;
use super::{LinearBearingResponse, LinearPoint};
use crate::analysis::equilibrium::{
    static_equilibrium_of, EquilibriumOptions, RotorEquilibrium, StaticCondensation, SupportKind,
};
use crate::analysis::linear::LinearSystem;
use crate::analysis::linearise::{linear_system_of_assembly, ring_body};
use crate::analysis::AnalysisError;
use crate::fe::{Dof, Rotor};
use crate::system::Assembly;

/// Complex solution of (K + i Omega (C + Omega G) - Omega^2 M) Q = F for the unbalance forcing
/// of `rotor` (magnitudes times `scale`), by the real 2n x 2n block system.
pub fn linear_unbalance_amplitudes(
    sys: &LinearSystem,
    rotor: &Rotor,
    speed: f64,
    scale: f64,
) -> Result<Vec<C64>, AnalysisError> {
    let n = sys.n_dof();
    let k = sys.total_stiffness();
    let w = speed;
    let re = |i: usize, j: usize| k[(i, j)] - w * w * sys.mass[(i, j)];
    let im = |i: usize, j: usize| w * sys.damping[(i, j)] + w * w * sys.gyroscopic[(i, j)];
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| {
        let (bi, bj) = (i / n, j / n);
        let (ii, jj) = (i % n, j % n);
        match (bi, bj) {
            (0, 0) | (1, 1) => re(ii, jj),
            (0, 1) => -im(ii, jj),
            _ => im(ii, jj),
        }
    });
    let mut f = Mat::<f64>::zeros(2 * n, 1);
    for u in &rotor.unbalances {
        let m = u.magnitude * scale * w * w;
        let (s, c) = u.phase.sin_cos();
        let (ix, iy) = (rotor.dof(u.station, Dof::X), rotor.dof(u.station, Dof::Y));
        // F_x = m w^2 e^{i phi}, F_y = -i m w^2 e^{i phi}.
        f[(ix, 0)] += m * c;
        f[(n + ix, 0)] += m * s;
        f[(iy, 0)] += m * s;
        f[(n + iy, 0)] -= m * c;
    }
    let x = a.partial_piv_lu().solve(&f);
    let q: Vec<C64> = (0..n).map(|i| C64::new(x[(i, 0)], x[(n + i, 0)])).collect();
    if q.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        Ok(q)
    } else {
        Err(AnalysisError::new(format!(
            "the linear unbalance response is singular at {speed} rad/s"
        )))
    }
}

/// Largest radius |U+| + |U-| of the ellipse with x, y amplitudes qx, qy.
pub fn ellipse_max_radius(qx: C64, qy: C64) -> f64 {
    let i = C64::new(0.0, 1.0);
    let fwd = qx.add(i.mul(qy)).scale(0.5);
    let bwd = qx.conj().add(i.mul(qy.conj())).scale(0.5);
    fwd.abs() + bwd.abs()
}

/// Dynamic force amplitude on the housing of a film with coefficients K, C moving by (qx, qy).
fn film_force_amplitude(k: [[f64; 2]; 2], c: [[f64; 2]; 2], w: f64, q: [C64; 2]) -> f64 {
    let f = |row: usize| {
        (0..2).fold(C64::default(), |acc, col| {
            acc.add(C64::new(k[row][col], w * c[row][col]).mul(q[col]))
        })
    };
    ellipse_max_radius(f(0), f(1))
}

/// The linear response of the machine `assembly` at `speed` about `eq`.
fn linear_point(
    rotor: &Rotor,
    assembly: &Assembly,
    eq: &RotorEquilibrium,
    speed: f64,
    scale: f64,
) -> Result<(LinearPoint, Vec<f64>), AnalysisError> {
    let sys = linear_system_of_assembly(rotor, assembly, eq)?;
    let q = linear_unbalance_amplitudes(&sys, rotor, speed, scale)?;
    let at = |s: usize| ellipse_max_radius(q[rotor.dof(s, Dof::X)], q[rotor.dof(s, Dof::Y)]);
    let probes = rotor
        .probes
        .iter()
        .map(|p| {
            let (qx, qy) = (
                q[rotor.dof(p.station, Dof::X)],
                q[rotor.dof(p.station, Dof::Y)],
            );
            let i = C64::new(0.0, 1.0);
            let fwd = qx.add(i.mul(qy)).scale(0.5);
            orbit(
                &p.name,
                rotor.station_z[p.station],
                at(p.station),
                fwd.arg(),
            )
        })
        .collect();
    let mut bearings = vec![];
    for (sb, be) in rotor.bearings.iter().zip(&eq.bearings) {
        let journal = [
            q[rotor.dof(sb.station, Dof::X)],
            q[rotor.dof(sb.station, Dof::Y)],
        ];
        let force = match be.kind {
            SupportKind::FloatingBush => {
                let body = ring_body(&sb.name);
                let (Some(rx), Some(ry)) = (
                    sys.find_dof(&body, sb.station, Dof::X),
                    sys.find_dof(&body, sb.station, Dof::Y),
                ) else {
                    return Err(AnalysisError::new(format!(
                        "bearing '{}': the linear system has no ring DOFs",
                        sb.name
                    )));
                };
                let o = be.outer.ok_or_else(|| {
                    AnalysisError::new(format!("bearing '{}': no outer film", sb.name))
                })?;
                film_force_amplitude(o.stiffness, o.damping, speed, [q[rx], q[ry]])
            }
            SupportKind::PlainJournal | SupportKind::SeizedBush => {
                let f = be
                    .inner
                    .ok_or_else(|| AnalysisError::new(format!("bearing '{}': no film", sb.name)))?;
                film_force_amplitude(f.stiffness, f.damping, speed, journal)
            }
            SupportKind::Linear => {
                let (Some(k), Some(c)) = (be.linear_stiffness, be.linear_damping) else {
                    return Err(AnalysisError::new(format!(
                        "bearing '{}': no coefficients",
                        sb.name
                    )));
                };
                film_force_amplitude(k, c, speed, journal)
            }
        };
        bearings.push(LinearBearingResponse {
            name: sb.name.clone(),
            transmitted_force: force,
        });
    }
    let shape = (0..rotor.n_stations()).map(at).collect();
    Ok((LinearPoint { probes, bearings }, shape))
}

/// Linear-response machinery of a sweep: the equilibrium of the previous speed is the start of
/// the next.
pub(super) struct LinearSweep<'a> {
    pub(super) rotor: &'a Rotor,
    pub(super) assembly: &'a Assembly,
    pub(super) opts: EquilibriumOptions,
    pub(super) scale: f64,
    pub(super) previous: Option<RotorEquilibrium>,
    pub(super) condensation: Option<StaticCondensation>,
}

impl LinearSweep<'_> {
    pub(super) fn at(&mut self, speed: f64) -> Result<(LinearPoint, Vec<f64>), AnalysisError> {
        let eq = static_equilibrium_of(
            self.rotor,
            self.assembly,
            speed,
            &self.opts,
            self.previous.as_ref(),
            self.condensation.as_ref(),
        )?;
        let out = linear_point(self.rotor, self.assembly, &eq, speed, self.scale);
        self.previous = Some(eq);
        out
    }
}
