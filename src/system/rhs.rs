//! The right-hand side f(t, y): shaft, bearing films, rings, rubs and unbalances, and the
//! `OdeSystem` the integrators see.

use super::assembly::SupportElement;
use super::SystemError;
use super::{rub, BearingReport, BearingSlot, RingSpin, RotorBearingSystem, RubSlot};
use crate::bearing::film::FilmKinematics;
use crate::bearing::floating_bush::{BodyState, BushResponse, FloatingBushBearing};
use crate::numeric::matvec::add_scaled_columns;
use crate::ode::integrator::StateKind;

impl crate::ode::integrator::OdeSystem for RotorBearingSystem {
    type Error = SystemError;
    fn dim(&self) -> usize {
        self.n_state
    }

    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut [f64]) -> Result<bool, SystemError> {
        self.assemble_jacobian(t, y, jac)?;
        Ok(true)
    }

    fn second_order_states(&self) -> usize {
        self.nr
    }

    fn structured_jacobian(&mut self, t: f64, y: &[f64]) -> Result<bool, SystemError> {
        self.structured_jacobian_at(t, y)
    }

    fn structured_factor(&mut self, hd: f64) -> bool {
        self.structured_factor_for(hd)
    }

    fn structured_solve(&mut self, b: &mut [f64]) {
        self.structured_solve_in_place(b)
    }

    /// Autonomous at constant speed; under a speed ramp, forward differences in t (the speed
    /// enters through the unbalance, the gyroscopic forces and the film spins).
    fn time_derivative(
        &mut self,
        t: f64,
        y: &[f64],
        f: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, SystemError> {
        if self.omega_dot == 0.0 {
            return Ok(false);
        }
        // A step that changes the speed by about 1e-7 of itself (or 1e-3 rad/s from rest).
        let dt = (1e-7 * self.omega.abs().max(1e4) / self.omega_dot.abs()).min(1e-6);
        // (The quasi-static ring's warm start moves along; it is only a Newton start.)
        self.rhs(t + dt, y, dfdt)?;
        for (d, f0) in dfdt.iter_mut().zip(f) {
            *d = (*d - f0) / dt;
        }
        Ok(true)
    }

    /// With a dynamic floating ring, `FLOATING_RING_MAX_STEP`; else no limit.
    fn max_step(&self) -> f64 {
        let dynamic_ring = !self.quasi_static_ring
            && self
                .bearings
                .iter()
                .any(|b| matches!(b.element, SupportElement::FloatingBush { .. }));
        if dynamic_ring {
            super::FLOATING_RING_MAX_STEP
        } else {
            f64::INFINITY
        }
    }

    /// q_r' = v_r; ring x' = v_x, y' = v_y (dynamic ring only: the quasi-static ring velocity
    /// is a function of the state); the rotor angle is a clock (theta' = Omega(t)).
    fn state_kind(&self, i: usize) -> StateKind {
        if i < self.nr {
            return StateKind::Position {
                velocity: self.nr + i,
            };
        }
        if i == self.theta {
            return StateKind::Clock;
        }
        if !self.quasi_static_ring {
            for b in &self.bearings {
                if let SupportElement::FloatingBush { ring, .. } = &b.element {
                    if i == *ring || i == ring + 1 {
                        return StateKind::Position { velocity: i + 2 };
                    }
                }
            }
        }
        StateKind::General
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), SystemError> {
        self.evaluate_rhs(t, y, dy, false)
    }

    /// The Rosenbrock schemes evaluate f at the next step's start: the films' Jacobians come
    /// with it for little more than the films' cost (shared polar state and J integrals).
    fn rhs_preparing_jacobian(
        &mut self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
    ) -> Result<(), SystemError> {
        let prepare = !(self.quasi_static_ring || self.dense_iteration_matrix);
        self.evaluate_rhs(t, y, dy, prepare)
    }
}

impl RotorBearingSystem {
    /// f(t, y); with `prepare` also the bearings' local Jacobians, kept in `self.prepared`.
    pub(super) fn evaluate_rhs(
        &mut self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
        prepare: bool,
    ) -> Result<(), SystemError> {
        let nr = self.nr;
        self.prepared.valid = false;
        let mut local = std::mem::take(&mut self.prepared.local);
        let (omega, omega_dot) = self.speed_at(t);
        let (q, v) = (&y[..nr], &y[nr..2 * nr]);
        let mut acc = std::mem::take(&mut self.acc);
        // acc = M^-1 (f_grav - (K + Omega' G) q - Omega G q'), column by column (vectorises);
        // the point loads (journals, unbalances, Alford) follow in one sweep.
        acc.copy_from_slice(&self.a_grav);
        let mut gyro = std::mem::take(&mut self.gyro_rate);
        for ((g, &qc), &vc) in gyro.iter_mut().zip(q).zip(v) {
            *g = omega * vc + omega_dot * qc;
        }
        add_scaled_columns(&mut acc, &self.a_k_cols, q, -1.0);
        add_scaled_columns(&mut acc, &self.a_g_cols, &gyro, -1.0);
        self.gyro_rate = gyro;
        let mut w = std::mem::take(&mut self.load_weights);
        let mut ib = 0;
        while ib < self.bearings.len() {
            let pair = if self.pair_starts[ib] {
                let jac = if prepare { Some(&mut local[..]) } else { None };
                self.bush_pair_forces(ib, y, dy, jac, omega)
            } else {
                None
            };
            if let Some(reps) = pair {
                for (i, rep) in (ib..ib + 2).zip(reps) {
                    if prepare {
                        self.prepared.reports[i] = rep;
                    }
                    [w[2 * i], w[2 * i + 1]] = rep.journal_force;
                }
                ib += 2;
                continue;
            }
            let b = &self.bearings[ib];
            let mut guess = self.ring_guess[ib];
            let jac = if prepare { local.get_mut(ib) } else { None };
            let rep = self.bearing_forces(b, y, Some(&mut *dy), jac, omega, &mut guess);
            let rep = match rep {
                Ok(rep) => rep,
                Err(e) => {
                    self.acc = acc;
                    self.prepared.local = local;
                    self.load_weights = w;
                    return Err(e);
                }
            };
            self.ring_guess[ib] = guess;
            if prepare {
                self.prepared.reports[ib] = rep;
            }
            [w[2 * ib], w[2 * ib + 1]] = rep.journal_force;
            ib += 1;
        }
        let mut rub_contact = false;
        for rb in &self.rubs {
            let f = self.rub_force(rb, y, omega);
            if f.penetration > 0.0 {
                rub_contact = true;
                for r in 0..nr {
                    acc[r] += rb.col_x[r] * f.force[0] + rb.col_y[r] * f.force[1];
                }
            }
        }
        let theta = crate::numeric::elementary::sin_cos(y[self.theta]);
        self.prepared.theta_sin_cos = theta;
        self.prepared.rub_contact = rub_contact;
        let nb2 = 2 * self.bearings.len();
        for (iu, u) in self.unbalances.iter().enumerate() {
            // Physics.md D1: F = U (Omega^2 [cos, sin] + Omega' [sin, -cos]).
            let (s, c) = u.angle(theta);
            w[nb2 + 2 * iu] = u.magnitude * (omega * omega * c + omega_dot * s);
            w[nb2 + 2 * iu + 1] = u.magnitude * (omega * omega * s - omega_dot * c);
        }
        let na = nb2 + 2 * self.unbalances.len();
        for (ia, a) in self.alford.iter().enumerate() {
            [w[na + 2 * ia], w[na + 2 * ia + 1]] = a.force(q, omega);
        }
        add_scaled_columns(&mut acc, &self.load_cols, &w, 1.0);
        self.load_weights = w;
        dy[..nr].copy_from_slice(v);
        dy[nr..2 * nr].copy_from_slice(&acc);
        dy[self.theta] = omega;
        self.acc = acc;
        self.prepared.local = local;
        // A fold rather than a short-circuiting search: it vectorises.
        if dy.iter().fold(true, |ok, d| ok & d.is_finite()) {
            if prepare {
                self.prepared.y.copy_from_slice(y);
                self.prepared.omega = omega;
                self.prepared.valid = true;
            }
            Ok(())
        } else {
            Err(SystemError::Evaluation(
                "the state derivative became non-finite",
            ))
        }
    }
}

impl RotorBearingSystem {
    pub(super) fn ring_speed(&self, spin: RingSpin, y: &[f64], omega: f64) -> f64 {
        match spin {
            RingSpin::Ratio(r) => r * omega,
            RingSpin::State(i) => y[i],
        }
    }

    /// Evaluate one bearing; returns its report (journal force included) and writes the ring
    /// derivatives into `dy`. `guess` is the quasi-static ring's Newton warm start (updated).
    /// Forces of bearing b at y; writes its ring's derivatives into `dy` and, with `jac`, its
    /// local Jacobian (what `bearing_local_jacobian` returns, not for the quasi-static ring).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn bearing_forces(
        &self,
        b: &BearingSlot,
        y: &[f64],
        dy: Option<&mut [f64]>,
        jac: Option<&mut [[f64; 9]; 6]>,
        omega: f64,
        guess: &mut [f64; 2],
    ) -> Result<BearingReport, SystemError> {
        let nr = self.nr;
        let (xj, yj, vxj, vyj) = (y[b.jx], y[b.jy], y[nr + b.jx], y[nr + b.jy]);
        let mut rep = BearingReport::default();
        match &b.element {
            SupportElement::FloatingBush { bush, ring, .. } => {
                let (journal, mut ring_body, wr) = self.bush_state(b, y, omega);
                let res = if self.quasi_static_ring {
                    let (v, res) = self.quasi_static_ring_velocity(
                        bush, &journal, &ring_body, omega, wr, *guess,
                    )?;
                    *guess = v;
                    (ring_body.vx, ring_body.vy) = (v[0], v[1]);
                    res
                } else if let Some(jac) = jac {
                    let (res, j) = bush.response_with_jacobian(
                        &journal,
                        &ring_body,
                        omega,
                        wr,
                        &self.film_options,
                    );
                    *jac = j;
                    res
                } else {
                    bush.response(&journal, &ring_body, omega, wr, &self.film_options)
                };
                if let Some(dy) = dy {
                    self.ring_derivatives(bush, *ring, b.spin, &ring_body, &res, dy);
                }
                rep = bush_report(wr, &res);
            }
            SupportElement::Film(film) => {
                let k = FilmKinematics {
                    x: xj,
                    y: yj,
                    vx: vxj,
                    vy: vyj,
                    omega_inner: omega,
                    omega_outer: 0.0,
                };
                let f = match jac {
                    Some(jac) => {
                        let (f, j) = film.response_with_jacobian(&k, &self.film_options);
                        *jac = plain_local_jacobian(&j);
                        f
                    }
                    None => film.response(&k, &self.film_options),
                };
                rep.ring_speed = omega;
                rep.outer_eccentricity = f.eccentricity_ratio;
                rep.outer_min_film = f.min_thickness;
                rep.journal_force = [f.fx, f.fy];
                rep.housing_force = [-f.fx, -f.fy];
                rep.friction_power = f.power_loss;
                rep.shaft_torque = f.torque_inner;
                rep.in_contact = f.in_contact;
            }
            SupportElement::Linear(_) => {
                let (k, c) = (&b.linear_k, &b.linear_c);
                if let Some(jac) = jac {
                    *jac = linear_local_jacobian(k, c);
                }
                let fx = -(k[0][0] * xj + k[0][1] * yj + c[0][0] * vxj + c[0][1] * vyj);
                let fy = -(k[1][0] * xj + k[1][1] * yj + c[1][0] * vxj + c[1][1] * vyj);
                rep.journal_force = [fx, fy];
                rep.housing_force = [-fx, -fy];
                // Power dissipated by the damping part.
                rep.friction_power =
                    c[0][0] * vxj * vxj + (c[0][1] + c[1][0]) * vxj * vyj + c[1][1] * vyj * vyj;
            }
        }
        Ok(rep)
    }

    /// Journal state of bearing `b` at y; for a floating bush also its ring's state and speed
    /// (else a resting ring and the shaft speed).
    #[inline(always)]
    pub(super) fn bush_state(
        &self,
        b: &BearingSlot,
        y: &[f64],
        omega: f64,
    ) -> (BodyState, BodyState, f64) {
        let nr = self.nr;
        let journal = BodyState {
            x: y[b.jx],
            y: y[b.jy],
            vx: y[nr + b.jx],
            vy: y[nr + b.jy],
        };
        let (ring, wr) = match &b.element {
            SupportElement::FloatingBush { ring, .. } => {
                let r = *ring;
                let body = BodyState {
                    x: y[r],
                    y: y[r + 1],
                    vx: y[r + 2],
                    vy: y[r + 3],
                };
                (body, self.ring_speed(b.spin, y, omega))
            }
            _ => (BodyState::default(), omega),
        };
        (journal, ring, wr)
    }

    /// The ring's state derivatives from the bush response (position rates, film force and
    /// gravity, torque balance).
    #[inline(always)]
    pub(super) fn ring_derivatives(
        &self,
        bush: &FloatingBushBearing,
        r: usize,
        spin: RingSpin,
        ring_body: &BodyState,
        res: &BushResponse,
        dy: &mut [f64],
    ) {
        dy[r] = ring_body.vx;
        dy[r + 1] = ring_body.vy;
        if self.quasi_static_ring {
            dy[r + 2] = 0.0;
            dy[r + 3] = 0.0;
        } else {
            dy[r + 2] = res.ring_force[0] / bush.ring_mass;
            dy[r + 3] = res.ring_force[1] / bush.ring_mass - self.gravity;
        }
        if let RingSpin::State(i) = spin {
            dy[i] = res.ring_torque / bush.ring_polar_inertia;
        }
    }

    /// Bearings `ib` and `ib + 1` (a pair, `pair_starts`): both bushes' films in one four-lane
    /// evaluation, bit for bit what `bearing_forces` gives each; with `jac` also their local
    /// Jacobians. None (nothing evaluated) unless both are floating bushes.
    pub(super) fn bush_pair_forces(
        &self,
        ib: usize,
        y: &[f64],
        dy: &mut [f64],
        jac: Option<&mut [[[f64; 9]; 6]]>,
        omega: f64,
    ) -> Option<[BearingReport; 2]> {
        let slots = [&self.bearings[ib], &self.bearings[ib + 1]];
        let (s0, s1) = (
            self.bush_state(slots[0], y, omega),
            self.bush_state(slots[1], y, omega),
        );
        let (Some(b0), Some(b1)) = (bush_of(slots[0]), bush_of(slots[1])) else {
            return None;
        };
        let states = [(&s0.0, &s0.1, omega, s0.2), (&s1.0, &s1.1, omega, s1.2)];
        let res = match jac {
            Some(local) => {
                let (a, b) = local.split_at_mut(ib + 1);
                FloatingBushBearing::response_with_jacobian_pair(
                    [b0.0, b1.0],
                    states,
                    &self.film_options,
                    [&mut a[ib], &mut b[0]],
                )
            }
            None => FloatingBushBearing::response_pair([b0.0, b1.0], states, &self.film_options),
        };
        self.ring_derivatives(b0.0, b0.1, b0.2, &s0.1, &res[0], dy);
        self.ring_derivatives(b1.0, b1.1, b1.2, &s1.1, &res[1], dy);
        Some([bush_report(s0.2, &res[0]), bush_report(s1.2, &res[1])])
    }

    /// Contact force of rub `rb` at state y.
    pub(super) fn rub_force(&self, rb: &RubSlot, y: &[f64], omega: f64) -> rub::RubForce {
        let nr = self.nr;
        let (q, v) = (&y[..nr], &y[nr..2 * nr]);
        let (x, yy) = pair_dot(&rb.rows_xy, q);
        let c = rb.contact.clearance;
        if x * x + yy * yy <= c * c {
            // Clear of the housing: the velocities are not needed.
            return rub::RubForce::default();
        }
        let (vx, vy) = pair_dot(&rb.rows_xy, v);
        rb.contact.force(x, yy, vx, vy, omega)
    }
}

/// (row_x . z, row_y . z) from the rows interleaved [x_0, y_0, x_1, y_1, ...]: one pass, in
/// four partial sums per component (a single running sum is one long chain of dependent
/// additions).
#[inline(always)]
fn pair_dot(xy: &[f64], z: &[f64]) -> (f64, f64) {
    let mut acc = [0.0f64; 8];
    let (rows, zs) = (xy.chunks_exact(8), z.chunks_exact(4));
    let (rows_rest, zs_rest) = (rows.remainder(), zs.remainder());
    for (r8, z4) in rows.zip(zs) {
        for k in 0..8 {
            acc[k] += r8[k] * z4[k / 2];
        }
    }
    let mut tail = [0.0; 2];
    for (r2, &zk) in rows_rest.chunks_exact(2).zip(zs_rest) {
        tail[0] += r2[0] * zk;
        tail[1] += r2[1] * zk;
    }
    (
        (acc[0] + acc[2]) + (acc[4] + acc[6]) + tail[0],
        (acc[1] + acc[3]) + (acc[5] + acc[7]) + tail[1],
    )
}

/// The bush, ring offset and ring spin of a floating-bush slot.
fn bush_of(b: &BearingSlot) -> Option<(&FloatingBushBearing, usize, RingSpin)> {
    match &b.element {
        SupportElement::FloatingBush { bush, ring, .. } => Some((bush, *ring, b.spin)),
        _ => None,
    }
}

/// What a floating bush reports from its response at ring speed `wr`.
#[inline(always)]
fn bush_report(wr: f64, res: &BushResponse) -> BearingReport {
    let (fi, fo) = (&res.inner, &res.outer);
    BearingReport {
        ring_speed: wr,
        inner_eccentricity: fi.eccentricity_ratio,
        outer_eccentricity: fo.eccentricity_ratio,
        inner_min_film: fi.min_thickness,
        outer_min_film: fo.min_thickness,
        journal_force: res.journal_force,
        housing_force: res.housing_force,
        friction_power: res.power_loss,
        shaft_torque: res.journal_torque,
        in_contact: fi.in_contact || fo.in_contact,
    }
}

/// A plain journal's local Jacobian (the journal block) from its film's full Jacobian.
pub(super) fn plain_local_jacobian(j: &[[f64; 6]; 4]) -> [[f64; 9]; 6] {
    let mut out = [[0.0; 9]; 6];
    for r in 0..2 {
        out[r][..4].copy_from_slice(&j[r][..4]);
    }
    out
}

/// A linear bearing's local Jacobian: -K and -C in the journal block.
pub(super) fn linear_local_jacobian(k: &[[f64; 2]; 2], c: &[[f64; 2]; 2]) -> [[f64; 9]; 6] {
    let mut out = [[0.0; 9]; 6];
    for r in 0..2 {
        out[r][..4].copy_from_slice(&[-k[r][0], -k[r][1], -c[r][0], -c[r][1]]);
    }
    out
}
