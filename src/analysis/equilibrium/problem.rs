//! The static problem: unknowns, residual, Jacobian and the damped Newton.

use faer::linalg::solvers::Solve;
use faer::Mat;

use super::condensation::{structural_stiffness, StaticCondensation};
use super::{EquilibriumOptions, RotorEquilibrium};
use crate::analysis::AnalysisError;
use crate::bearing::{BodyState, FilmKinematics, FilmOptions, FilmResponse, RingSpeedMode};
use crate::fe::{Dof, Rotor};
use crate::system::assembly::{Assembly, RingLayout, Support, SupportElement};

/// Forces and their derivatives of one support at the current unknowns.
pub(super) struct Evaluation {
    pub(super) journal_force: [f64; 2],
    pub(super) ring_force: [f64; 2],
    pub(super) ring_torque: f64,
    /// Rows [F_jx, F_jy, F_rx, F_ry, T_ring]; columns [x_j, y_j, x_r, y_r, Omega_r].
    pub(super) jacobian: [[f64; 5]; 5],
    pub(super) inner: Option<FilmResponse>,
    pub(super) outer: Option<FilmResponse>,
    pub(super) housing_force: [f64; 2],
}

/// Unknowns: the FE displacements, then per free ring its (x, y) and, in torque-balance mode,
/// its spin.
pub(super) struct Problem<'a> {
    pub(super) rotor: &'a Rotor,
    pub(super) assembly: &'a Assembly,
    pub(super) supports: Vec<Support>,
    /// K + K_alford (the couplings acting on the static offset, at the speed) over the FE DOFs.
    pub(super) stiffness: Mat<f64>,
    /// Its nonzero entries per row (the beam stiffness is banded): the residual's K u.
    stiffness_rows: Vec<Vec<(usize, f64)>>,
    pub(super) gravity_load: Vec<f64>,
    pub(super) n_fe: usize,
    pub(super) n: usize,
    pub(super) speed: f64,
    pub(super) gravity: f64,
    pub(super) film: FilmOptions,
    force_scale: f64,
    moment_scale: f64,
    torque_scale: f64,
}

pub(super) fn err(msg: String) -> AnalysisError {
    AnalysisError::new(msg)
}

fn still(x: f64, y: f64) -> BodyState {
    BodyState {
        x,
        y,
        vx: 0.0,
        vy: 0.0,
    }
}

impl<'a> Problem<'a> {
    pub(super) fn new(
        rotor: &'a Rotor,
        assembly: &'a Assembly,
        speed: f64,
        opts: &EquilibriumOptions,
    ) -> Result<Self, AnalysisError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(err(format!(
                "speed = {speed} rad/s: a static equilibrium on fluid films needs speed > 0 (rotation x -> y)"
            )));
        }
        if !(opts.gravity.is_finite() && opts.gravity >= 0.0) {
            return Err(err(format!(
                "gravity = {} m/s^2: expected a finite value >= 0",
                opts.gravity
            )));
        }
        opts.film
            .validate()
            .map_err(|e| err(format!("film options: {e}")))?;
        let n_fe = rotor.n_dof();
        let (supports, n) = assembly.place_rings(RingLayout {
            base: n_fe,
            ring_len: 2,
            spins_last: false,
        });
        for s in &supports {
            if let Some(RingSpeedMode::Ratio(r)) = s.bush().map(|b| b.ring_speed) {
                if r <= 0.0 {
                    return Err(err(format!(
                        "bearing '{}': ring speed ratio = {r}: a static equilibrium needs a ratio in (0, 1] (a still ring has no outer-film load capacity)",
                        s.name
                    )));
                }
            }
        }
        if supports.is_empty() {
            return Err(err(format!(
                "model '{}' has no bearings: the rotor has no static equilibrium",
                assembly.name
            )));
        }

        let stiffness = structural_stiffness(rotor, assembly, speed);
        // Gravity on the consistent mass (plus seized rings, which move with their journals):
        // f = -g M 1_y, 1_y the rigid translation along y.
        let mut gravity_load = vec![0.0; n_fe];
        for i in 0..n_fe {
            let mut m_y = 0.0;
            for s in 0..rotor.n_stations() {
                m_y += rotor.mass[(i, rotor.dof(s, Dof::Y))];
            }
            gravity_load[i] = -opts.gravity * m_y;
        }
        for s in &supports {
            if s.journal_mass != 0.0 {
                gravity_load[rotor.dof(s.station, Dof::Y)] -= opts.gravity * s.journal_mass;
            }
        }
        let weight = -gravity_load
            .iter()
            .enumerate()
            .filter(|(i, _)| i % 4 == 1)
            .map(|(_, f)| f)
            .sum::<f64>()
            + supports
                .iter()
                .filter(|s| s.ring().is_some())
                .map(|s| opts.gravity * s.ring_mass())
                .sum::<f64>();
        // Scales for the convergence test: weight, or (weightless) a film's centred force scale.
        let mut film_force = 0.0_f64;
        let mut film_torque = 0.0_f64;
        for s in &supports {
            let f = match &s.element {
                SupportElement::FloatingBush { bush, .. } => Some(bush.inner),
                SupportElement::Film(f) => Some(*f),
                SupportElement::Linear(_) => None,
            };
            if let Some(f) = f {
                film_force = film_force.max(f.force_scale() * speed);
                film_torque = film_torque.max(f.couette_coefficient() * speed);
            }
        }
        let force_scale = if weight > 0.0 {
            weight
        } else {
            (1e-6 * film_force).max(1e-9)
        };
        let stiffness_rows = (0..n_fe)
            .map(|i| {
                (0..n_fe)
                    .filter(|&j| stiffness[(i, j)] != 0.0)
                    .map(|j| (j, stiffness[(i, j)]))
                    .collect()
            })
            .collect();
        Ok(Problem {
            rotor,
            assembly,
            supports,
            stiffness,
            stiffness_rows,
            gravity_load,
            n_fe,
            n,
            speed,
            gravity: opts.gravity,
            film: opts.film,
            force_scale,
            moment_scale: force_scale * rotor.length().max(1e-3),
            torque_scale: film_torque.max(1e-12),
        })
    }

    pub(super) fn ring_speed(&self, s: &Support, u: &[f64]) -> f64 {
        match (&s.element, s.spin()) {
            (_, Some(i)) => u[i],
            (SupportElement::FloatingBush { bush: b, .. }, None) => match b.ring_speed {
                RingSpeedMode::Ratio(r) => r * self.speed,
                RingSpeedMode::TorqueBalance => 0.0,
            },
            _ => 0.0,
        }
    }

    pub(super) fn journal(&self, s: &Support, u: &[f64]) -> [f64; 2] {
        let i = self.rotor.dof(s.station, Dof::X);
        [u[i], u[i + 1]]
    }

    pub(super) fn evaluate(&self, s: &Support, u: &[f64]) -> Evaluation {
        let [xj, yj] = self.journal(s, u);
        let mut jac = [[0.0; 5]; 5];
        match &s.element {
            SupportElement::FloatingBush {
                bush: b, ring: r, ..
            } => {
                let r = *r;
                let (xr, yr) = (u[r], u[r + 1]);
                let wr = self.ring_speed(s, u);
                let (j, ring) = (still(xj, yj), still(xr, yr));
                let resp = b.response(&j, &ring, self.speed, wr, &self.film);
                // Rows [Fjx, Fjy, Frx, Fry, T_ring, T_journal]; columns
                // [xj, yj, vxj, vyj, xr, yr, vxr, vyr, Omega_r].
                let full = b.full_jacobian(&j, &ring, self.speed, wr, &self.film);
                for (row, full_row) in jac.iter_mut().zip(full.iter()) {
                    *row = [
                        full_row[0],
                        full_row[1],
                        full_row[4],
                        full_row[5],
                        full_row[8],
                    ];
                }
                Evaluation {
                    journal_force: resp.journal_force,
                    ring_force: resp.ring_force,
                    ring_torque: resp.ring_torque,
                    jacobian: jac,
                    inner: Some(resp.inner),
                    outer: Some(resp.outer),
                    housing_force: resp.housing_force,
                }
            }
            SupportElement::Film(f) => {
                let kin = FilmKinematics {
                    x: xj,
                    y: yj,
                    vx: 0.0,
                    vy: 0.0,
                    omega_inner: self.speed,
                    omega_outer: 0.0,
                };
                let resp = f.response(&kin, &self.film);
                let fj = f.force_jacobian(&kin, &self.film);
                for r in 0..2 {
                    jac[r][0] = fj[r][0];
                    jac[r][1] = fj[r][1];
                }
                Evaluation {
                    journal_force: [resp.fx, resp.fy],
                    ring_force: [0.0; 2],
                    ring_torque: 0.0,
                    jacobian: jac,
                    inner: Some(resp),
                    outer: None,
                    housing_force: [-resp.fx, -resp.fy],
                }
            }
            SupportElement::Linear(table) => {
                let k = table.coefficients_at(self.speed).k;
                let f = [
                    -(k[0][0] * xj + k[0][1] * yj),
                    -(k[1][0] * xj + k[1][1] * yj),
                ];
                for r in 0..2 {
                    jac[r][0] = -k[r][0];
                    jac[r][1] = -k[r][1];
                }
                Evaluation {
                    journal_force: f,
                    ring_force: [0.0; 2],
                    ring_torque: 0.0,
                    jacobian: jac,
                    inner: None,
                    outer: None,
                    housing_force: [-f[0], -f[1]],
                }
            }
        }
    }

    /// Residual, and the Jacobian if asked.
    /// The Jacobian's constant part: K + K_alford on the FE block, zero elsewhere. `residual`
    /// updates only the film entries of a matrix that starts from this.
    pub(super) fn base_jacobian(&self) -> Mat<f64> {
        let n_fe = self.n_fe;
        Mat::from_fn(self.n, self.n, |a, b| {
            if a < n_fe && b < n_fe {
                self.stiffness[(a, b)]
            } else {
                0.0
            }
        })
    }

    /// Unknown indices a support's film Jacobian touches (None: not an unknown here).
    pub(super) fn support_unknowns(&self, s: &Support) -> [Option<usize>; 5] {
        let jx = self.rotor.dof(s.station, Dof::X);
        [
            Some(jx),
            Some(jx + 1),
            s.ring(),
            s.ring().map(|i| i + 1),
            s.spin(),
        ]
    }

    /// Residual at u; with `jacobian` (which must hold `base_jacobian` plus the film entries of
    /// an earlier call) its film entries are replaced by those at u.
    pub(super) fn residual(&self, u: &[f64], jacobian: Option<&mut Mat<f64>>) -> Vec<f64> {
        let n_fe = self.n_fe;
        let mut r = vec![0.0; self.n];
        for (i, row) in self.stiffness_rows.iter().enumerate() {
            let mut acc = -self.gravity_load[i];
            for &(j, k) in row {
                acc += k * u[j];
            }
            r[i] = acc;
        }
        let mut jac = jacobian;
        if let Some(j) = jac.as_deref_mut() {
            // Back to the constant part on every entry a film wrote.
            for s in &self.supports {
                let idx = self.support_unknowns(s);
                for a in idx.iter().flatten() {
                    for b in idx.iter().flatten() {
                        j[(*a, *b)] = if *a < n_fe && *b < n_fe {
                            self.stiffness[(*a, *b)]
                        } else {
                            0.0
                        };
                    }
                }
            }
        }
        for s in &self.supports {
            let e = self.evaluate(s, u);
            let jx = self.rotor.dof(s.station, Dof::X);
            r[jx] -= e.journal_force[0];
            r[jx + 1] -= e.journal_force[1];
            if let Some(ri) = s.ring() {
                r[ri] = e.ring_force[0];
                r[ri + 1] = e.ring_force[1] - self.gravity * s.ring_mass();
            }
            if let Some(si) = s.spin() {
                r[si] = e.ring_torque;
            }
            if let Some(j) = jac.as_deref_mut() {
                let cols = self.support_unknowns(s);
                // Residual rows: journal rows carry -F_journal, ring rows +F_ring, spin +T.
                let rows = [
                    (Some(jx), -1.0),
                    (Some(jx + 1), -1.0),
                    (s.ring(), 1.0),
                    (s.ring().map(|i| i + 1), 1.0),
                    (s.spin(), 1.0),
                ];
                for (a, &(row, sign)) in rows.iter().enumerate() {
                    let Some(row) = row else { continue };
                    for (b, col) in cols.iter().enumerate() {
                        if let Some(col) = col {
                            j[(row, *col)] += sign * e.jacobian[a][b];
                        }
                    }
                }
            }
        }
        r
    }

    pub(super) fn scaled_norm(&self, r: &[f64]) -> f64 {
        let mut worst = 0.0_f64;
        for (i, v) in r.iter().enumerate() {
            let scale = if i < self.n_fe {
                if i % 4 < 2 {
                    self.force_scale
                } else {
                    self.moment_scale
                }
            } else if self.supports.iter().any(|s| s.spin() == Some(i)) {
                self.torque_scale
            } else {
                self.force_scale
            };
            worst = worst.max((v / scale).abs());
        }
        if worst.is_finite() {
            worst
        } else {
            f64::INFINITY
        }
    }

    /// Whether every film stays inside its pressure model and every ring spin in (0, Omega].
    pub(super) fn admissible(&self, u: &[f64]) -> bool {
        const LIMIT: f64 = 0.99;
        self.supports.iter().all(|s| {
            let [xj, yj] = self.journal(s, u);
            match &s.element {
                SupportElement::FloatingBush {
                    bush: b, ring: r, ..
                } => {
                    let (xr, yr) = (u[*r], u[r + 1]);
                    let wr = self.ring_speed(s, u);
                    let ei = ((xj - xr).powi(2) + (yj - yr).powi(2)).sqrt() / b.inner.clearance;
                    let eo = (xr * xr + yr * yr).sqrt() / b.outer.clearance;
                    ei < LIMIT && eo < LIMIT && wr > 0.0 && wr <= self.speed
                }
                SupportElement::Film(f) => (xj * xj + yj * yj).sqrt() / f.clearance < LIMIT,
                SupportElement::Linear(_) => true,
            }
        })
    }

    /// Newton step J du = -r by block elimination of the interior FE DOFs (J_ii = K_ii, and the
    /// films do not reach the interior).
    pub(super) fn condensed_step(
        &self,
        c: &StaticCondensation,
        jac: &Mat<f64>,
        r: &[f64],
    ) -> Vec<f64> {
        let (ni, nb) = (c.interior.len(), c.boundary.len());
        let extra: Vec<usize> = (self.n_fe..self.n).collect();
        let small: Vec<usize> = c.boundary.iter().copied().chain(extra).collect();
        let m = small.len();
        // y = K_ii^-1 r_i.
        let ri = Mat::from_fn(ni, 1, |k, _| r[c.interior[k]]);
        let y = c.lu.solve(&ri);
        let a = Mat::from_fn(m, m, |p, q| {
            let v = jac[(small[p], small[q])];
            if p < nb && q < nb {
                v - c.kbi_x[(p, q)]
            } else {
                v
            }
        });
        let mut rhs = Mat::from_fn(m, 1, |p, _| -r[small[p]]);
        // K_bi y, the interior residual carried to the journals.
        for p in 0..nb {
            let row = c.boundary[p];
            let mut acc = 0.0;
            for (k, &col) in c.interior.iter().enumerate() {
                acc += self.stiffness[(row, col)] * y[(k, 0)];
            }
            rhs[(p, 0)] += acc;
        }
        let z = a.partial_piv_lu().solve(&rhs);
        let mut du = vec![0.0; self.n];
        for (p, &idx) in small.iter().enumerate() {
            du[idx] = z[(p, 0)];
        }
        for (k, &row) in c.interior.iter().enumerate() {
            let mut v = -y[(k, 0)];
            for q in 0..nb {
                v -= c.x[(k, q)] * z[(q, 0)];
            }
            du[row] = v;
        }
        du
    }

    pub(super) fn solve(
        &self,
        opts: &EquilibriumOptions,
        start: Option<&RotorEquilibrium>,
        condensation: Option<&StaticCondensation>,
    ) -> Result<(Vec<f64>, usize, f64), AnalysisError> {
        let own;
        let condensation = match condensation.filter(|c| c.fits(self.n_fe, self.speed)) {
            Some(c) => Some(c),
            None => {
                own = StaticCondensation::new(self.rotor, self.assembly, self.speed);
                own.as_ref()
            }
        };
        let mut u = match start.and_then(|eq| self.unknowns_of(eq)) {
            Some(u) => u,
            None => self.initial_guess()?,
        };
        let mut jac = self.base_jacobian();
        let mut r = self.residual(&u, Some(&mut jac));
        let mut norm = self.scaled_norm(&r);
        for it in 0..opts.max_iterations {
            if norm < opts.tolerance {
                return Ok((u, it, norm));
            }
            let du = match condensation {
                Some(c) => self.condensed_step(c, &jac, &r),
                None => {
                    let rhs = Mat::from_fn(self.n, 1, |i, _| -r[i]);
                    let d = jac.partial_piv_lu().solve(&rhs);
                    (0..self.n).map(|i| d[(i, 0)]).collect()
                }
            };
            if !du.iter().all(|v| v.is_finite()) {
                break;
            }
            // Backtrack until the films stay in range and the residual falls.
            let mut lambda = 1.0;
            let mut accepted = None;
            for _ in 0..40 {
                let trial: Vec<f64> = (0..self.n).map(|i| u[i] + lambda * du[i]).collect();
                if self.admissible(&trial) {
                    let rt = self.residual(&trial, None);
                    let nt = self.scaled_norm(&rt);
                    if nt < (1.0 - 1e-4 * lambda) * norm || nt < opts.tolerance {
                        accepted = Some((trial, rt, nt));
                        break;
                    }
                }
                lambda *= 0.5;
            }
            let Some((trial, _, nt)) = accepted else {
                break;
            };
            u = trial;
            r = self.residual(&u, Some(&mut jac));
            norm = nt;
        }
        if norm < opts.tolerance {
            return Ok((u, opts.max_iterations, norm));
        }
        Err(err(format!(
            "static equilibrium at {:.1} rpm did not converge: scaled residual {norm:.3e} (tolerance {:.1e}); \
             the films may be overloaded (eccentricity near 1) or the speed too low for the load",
            self.speed * 60.0 / (2.0 * std::f64::consts::PI),
            opts.tolerance
        )))
    }
}
