//! Analytic Jacobian df/dy of the rotor-bearing system for the implicit integrator.
//!
//! The modal rotor part is constant (M^-1 K, M^-1 G); the bearings enter through their physical
//! journal DOFs, so each film Jacobian (`FloatingBushBearing::full_jacobian`,
//! `Film::force_jacobian`) is scattered into the journal columns of the boundary rows. With the
//! quasi-static ring the ring velocity is an implicit function v_r(z) of the other states, and its
//! derivative -(dR/dv_r)^-1 dR/dz (R = the ring force balance) is folded in by the chain rule.

use super::assembly::SupportElement;
use super::SystemError;
use super::{BearingSlot, RingSpin, RotorBearingSystem};
use crate::bearing::film::FilmKinematics;

impl RotorBearingSystem {
    /// Row-major n x n Jacobian at (t, y) into `jac`.
    pub(crate) fn assemble_jacobian(
        &self,
        t: f64,
        y: &[f64],
        jac: &mut [f64],
    ) -> Result<(), SystemError> {
        let n = self.n_state;
        let nr = self.nr;
        let (omega, omega_dot) = self.speed_at(t);
        jac.fill(0.0);
        for r in 0..nr {
            jac[r * n + nr + r] = 1.0;
            let row = &mut jac[(nr + r) * n..(nr + r + 1) * n];
            let (rk, rg) = (
                &self.a_k[r * nr..(r + 1) * nr],
                &self.a_g[r * nr..(r + 1) * nr],
            );
            for c in 0..nr {
                row[c] = -rk[c] - omega_dot * rg[c];
                row[nr + c] = -omega * rg[c];
            }
            for a in &self.alford {
                let k = a.law.stiffness(omega);
                let (kx, ky) = (k * a.col_x[r], k * a.col_y[r]);
                for c in 0..nr {
                    row[c] += ky * a.row_x[c] - kx * a.row_y[c];
                }
            }
        }
        for (ib, b) in self.bearings.iter().enumerate() {
            self.bearing_jacobian(ib, b, y, omega, jac)?;
        }
        for rb in &self.rubs {
            let f = self.rub_force(rb, y, omega);
            if f.penetration <= 0.0 {
                continue;
            }
            // d acc / d q_c = col_x (dFx/dx row_x_c + dFx/dy row_y_c) + col_y (dFy/dx ...), and
            // likewise for the velocities.
            for c in 0..nr {
                let (tx, ty) = (rb.row_x[c], rb.row_y[c]);
                let dq = [
                    f.jacobian[0][0] * tx + f.jacobian[0][1] * ty,
                    f.jacobian[1][0] * tx + f.jacobian[1][1] * ty,
                ];
                let dv = [
                    f.jacobian[0][2] * tx + f.jacobian[0][3] * ty,
                    f.jacobian[1][2] * tx + f.jacobian[1][3] * ty,
                ];
                for r in 0..nr {
                    let row = (nr + r) * n;
                    jac[row + c] += rb.col_x[r] * dq[0] + rb.col_y[r] * dq[1];
                    jac[row + nr + c] += rb.col_x[r] * dv[0] + rb.col_y[r] * dv[1];
                }
            }
        }
        let theta = crate::numeric::elementary::sin_cos(y[self.theta]);
        for u in &self.unbalances {
            let (s, c) = u.angle(theta);
            let dfx = u.magnitude * (-omega * omega * s + omega_dot * c);
            let dfy = u.magnitude * (omega * omega * c + omega_dot * s);
            for r in 0..nr {
                jac[(nr + r) * n + self.theta] += u.col_x[r] * dfx + u.col_y[r] * dfy;
            }
        }
        Ok(())
    }

    /// Add the journal force derivatives `dfx`, `dfy` with respect to state `col`.
    #[inline]
    fn scatter_journal(&self, ib: usize, jac: &mut [f64], col: usize, dfx: f64, dfy: f64) {
        let (n, nr) = (self.n_state, self.nr);
        let (cx, cy) = (&self.boundary_cols[2 * ib], &self.boundary_cols[2 * ib + 1]);
        for r in 0..nr {
            jac[(nr + r) * n + col] += cx[r] * dfx + cy[r] * dfy;
        }
    }

    /// One bearing's local Jacobian at y: rows [F_journal x, y, F_ring x, y, T_ring, T_journal],
    /// columns [x_j, y_j, vx_j, vy_j, x_r, y_r, vx_r, vy_r, Omega_r] (a plain or linear bearing
    /// fills the journal block only). With the quasi-static ring it is taken at the ring
    /// velocity that balances the films. Shared by the dense and the structured Jacobian.
    pub(super) fn bearing_local_jacobian(
        &self,
        ib: usize,
        b: &BearingSlot,
        y: &[f64],
        omega: f64,
    ) -> Result<[[f64; 9]; 6], SystemError> {
        let (journal, mut ring_body, wr) = self.bush_state(b, y, omega);
        let out;
        match &b.element {
            SupportElement::FloatingBush { bush, .. } => {
                if self.quasi_static_ring {
                    let (v, _) = self.quasi_static_ring_velocity(
                        bush,
                        &journal,
                        &ring_body,
                        omega,
                        wr,
                        self.ring_guess[ib],
                    )?;
                    (ring_body.vx, ring_body.vy) = (v[0], v[1]);
                }
                out = bush.full_jacobian(&journal, &ring_body, omega, wr, &self.film_options);
            }
            SupportElement::Film(film) => {
                let j = film.full_jacobian(
                    &FilmKinematics {
                        x: journal.x,
                        y: journal.y,
                        vx: journal.vx,
                        vy: journal.vy,
                        omega_inner: omega,
                        omega_outer: 0.0,
                    },
                    &self.film_options,
                );
                out = super::rhs::plain_local_jacobian(&j);
            }
            SupportElement::Linear(_) => {
                out = super::rhs::linear_local_jacobian(&b.linear_k, &b.linear_c)
            }
        }
        Ok(out)
    }

    fn bearing_jacobian(
        &self,
        ib: usize,
        b: &BearingSlot,
        y: &[f64],
        omega: f64,
        jac: &mut [f64],
    ) -> Result<(), SystemError> {
        let (n, nr) = (self.n_state, self.nr);
        let journal_cols = [b.jx, b.jy, nr + b.jx, nr + b.jy];
        let j = self.bearing_local_jacobian(ib, b, y, omega)?;
        match &b.element {
            SupportElement::FloatingBush { bush, ring, .. } => {
                let r = *ring;
                let spin_col = match b.spin {
                    RingSpin::State(i) => Some(i),
                    RingSpin::Ratio(_) => None,
                };
                // Jacobian columns [x_j, y_j, vx_j, vy_j, x_r, y_r, (vx_r, vy_r,) Omega_r] -> states.
                let mut cols: [(usize, Option<usize>); 9] = [(0, None); 9];
                for (k, &c) in journal_cols.iter().enumerate() {
                    cols[k] = (k, Some(c));
                }
                cols[4] = (4, Some(r));
                cols[5] = (5, Some(r + 1));
                cols[6] = (6, Some(r + 2));
                cols[7] = (7, Some(r + 3));
                cols[8] = (8, spin_col);
                if self.quasi_static_ring {
                    // dv_r/dz = -M^-1 dR/dz with M = dR/dv_r (ring force rows, ring velocity cols).
                    let (a, bb, c, d) = (j[2][6], j[2][7], j[3][6], j[3][7]);
                    let det = a * d - bb * c;
                    if !(det.is_finite() && det != 0.0) {
                        return Err(SystemError::Evaluation(
                            "quasi-static ring: singular film damping",
                        ));
                    }
                    for &(k, state) in cols.iter().filter(|(k, _)| *k != 6 && *k != 7) {
                        let Some(col) = state else { continue };
                        let (gx, gy) = (j[2][k], j[3][k]);
                        let dvx = -(d * gx - bb * gy) / det;
                        let dvy = -(a * gy - c * gx) / det;
                        let dfx = j[0][k] + j[0][6] * dvx + j[0][7] * dvy;
                        let dfy = j[1][k] + j[1][6] * dvx + j[1][7] * dvy;
                        self.scatter_journal(ib, jac, col, dfx, dfy);
                        jac[r * n + col] += dvx;
                        jac[(r + 1) * n + col] += dvy;
                        if let Some(i) = spin_col {
                            jac[i * n + col] +=
                                (j[4][k] + j[4][6] * dvx + j[4][7] * dvy) / bush.ring_polar_inertia;
                        }
                    }
                } else {
                    jac[r * n + r + 2] = 1.0;
                    jac[(r + 1) * n + r + 3] = 1.0;
                    for &(k, state) in &cols {
                        let Some(col) = state else { continue };
                        self.scatter_journal(ib, jac, col, j[0][k], j[1][k]);
                        jac[(r + 2) * n + col] += j[2][k] / bush.ring_mass;
                        jac[(r + 3) * n + col] += j[3][k] / bush.ring_mass;
                        if let Some(i) = spin_col {
                            jac[i * n + col] += j[4][k] / bush.ring_polar_inertia;
                        }
                    }
                }
            }
            SupportElement::Film(_) | SupportElement::Linear(_) => {
                for (k, &col) in journal_cols.iter().enumerate() {
                    self.scatter_journal(ib, jac, col, j[0][k], j[1][k]);
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::{RotorBearingSystem, SystemOptions};
    use crate::model::{reference_model, BearingKind, RingSpeed};
    use crate::ode::integrator::OdeSystem;

    /// Analytic Jacobian against central differences of the right-hand side at an eccentric,
    /// moving state, with dynamic and quasi-static rings and both ring-speed modes.
    #[test]
    fn analytic_jacobian_matches_finite_differences() {
        for (quasi_static, torque_balance, rubbing) in [
            (false, true, false),
            (true, true, false),
            (false, false, false),
            (false, true, true),
        ] {
            let mut model = reference_model();
            // A rub clearance below the displacement set below puts the wheels in contact.
            for r in &mut model.rubs {
                if rubbing {
                    r.clearance = 1e-6;
                }
            }
            assert!(!rubbing || !model.rubs.is_empty());
            if torque_balance {
                for b in &mut model.bearings {
                    if let BearingKind::FloatingBush(fb) = &mut b.kind {
                        fb.ring_speed = RingSpeed::TorqueBalance;
                    }
                }
            }
            let opts = SystemOptions {
                quasi_static_ring: quasi_static,
                ..SystemOptions::default()
            };
            let mut sys = RotorBearingSystem::new(&model, &opts).unwrap();
            let omega = 9000.0;
            sys.set_speed(omega, 50.0, 0.0);
            let n = sys.state_len();
            let nr = sys.nr;
            let mut y = sys.initial_state();
            // Journals off centre and moving, rings off centre and moving.
            for (k, b) in sys.bearings.clone().iter().enumerate() {
                y[b.jx] = 9e-6 + 2e-6 * k as f64;
                y[b.jy] = -12e-6;
                y[nr + b.jx] = 0.02;
                y[nr + b.jy] = -0.03;
                if let super::SupportElement::FloatingBush { ring, .. } = &b.element {
                    y[*ring] = 15e-6;
                    y[ring + 1] = -20e-6;
                    if !quasi_static {
                        y[ring + 2] = 0.01;
                        y[ring + 3] = 0.015;
                    }
                }
            }
            y[sys.theta] = 0.7;
            let t = 1e-3;
            if rubbing {
                for i in 0..sys.rub_count() {
                    assert!(
                        sys.rub_report(i, t, &y).penetration > 0.0,
                        "rub {i} not in contact"
                    );
                }
            }
            let mut f0 = vec![0.0; n];
            sys.rhs(t, &y, &mut f0).unwrap();
            let mut jac = vec![0.0; n * n];
            assert!(sys.jacobian(t, &y, &mut jac).unwrap());
            let scales = sys.error_scales(omega);
            let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
            for c in 0..n {
                let h = 1e-6 * scales[c];
                let mut yp = y.clone();
                yp[c] += h;
                sys.rhs(t, &yp, &mut fp).unwrap();
                yp[c] -= 2.0 * h;
                sys.rhs(t, &yp, &mut fm).unwrap();
                for r in 0..n {
                    let fd = (fp[r] - fm[r]) / (2.0 * h);
                    let an = jac[r * n + c];
                    // Compare in units of the row's largest entry times the column scale.
                    let row_max = (0..n)
                        .map(|k| (jac[r * n + k] * scales[k]).abs())
                        .fold(1e-300, f64::max);
                    assert!(
                        ((an - fd) * scales[c]).abs() < 1e-5 * row_max,
                        "qs {quasi_static}, tb {torque_balance}, rub {rubbing}: J[{r}][{c}] analytic {an} vs fd {fd}"
                    );
                }
            }
        }
    }
}
