//! The shaft speed, the initial and static states and the error scales of the state.

use super::assembly::SupportElement;
use super::{RingSpin, RotorBearingSystem, SystemError};

impl RotorBearingSystem {
    /// Shaft speed from time t0 on: Omega(t) = omega + omega_dot (t - t0).
    pub fn set_speed(&mut self, omega: f64, omega_dot: f64, t0: f64) {
        // Re-anchoring a constant speed (every communication step does) changes nothing.
        let same = omega == self.omega
            && omega_dot == self.omega_dot
            && (omega_dot == 0.0 || t0 == self.t0);
        if !same {
            self.prepared.valid = false;
        }
        self.omega = omega;
        self.omega_dot = omega_dot;
        self.t0 = t0;
        for b in &mut self.bearings {
            if let SupportElement::Linear(table) = &b.element {
                let co = table.coefficients_at(omega);
                (b.linear_k, b.linear_c) = (co.k, co.c);
            }
        }
    }

    pub(super) fn speed_at(&self, t: f64) -> (f64, f64) {
        (self.omega + self.omega_dot * (t - self.t0), self.omega_dot)
    }

    /// Initial state: shaft straight and centred, rings centred, ring spin from the concentric
    /// torque balance (physics.md B3), rotor angle 0.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.n_state];
        for b in &self.bearings {
            if let (SupportElement::FloatingBush { bush, .. }, RingSpin::State(i)) =
                (&b.element, b.spin)
            {
                y[i] = bush.concentric_ring_speed_ratio() * self.omega;
            }
        }
        y
    }

    /// State at rest at a static point: `displacement` is the FE displacement (4 per station, as
    /// `analysis::static_equilibrium` reports it), `rings` the ring centres and `ring_speeds` the
    /// ring spins per bearing (None: centred, and the concentric torque balance). Velocities are
    /// zero, the rotor angle 0. With a reduced rotor the journals are placed exactly and the
    /// fixed-interface modes take the mass-weighted best fit of the rest of the deflection.
    pub fn state_at_rest(
        &self,
        displacement: &[f64],
        rings: &[Option<[f64; 2]>],
        ring_speeds: &[Option<f64>],
    ) -> Result<Vec<f64>, SystemError> {
        let nb = self.bearings.len();
        if displacement.len() != self.n_fe || rings.len() != nb || ring_speeds.len() != nb {
            return Err(SystemError::InvalidInput(format!(
                "static state: {} displacements, {} rings, {} ring speeds; expected {}, {nb}, {nb}",
                displacement.len(),
                rings.len(),
                ring_speeds.len(),
                self.n_fe
            )));
        }
        if let Some(v) = displacement
            .iter()
            .chain(rings.iter().flatten().flatten())
            .chain(ring_speeds.iter().flatten())
            .find(|v| !v.is_finite())
        {
            return Err(SystemError::InvalidInput(format!(
                "static state: non-finite value {v}"
            )));
        }
        let mut y = self.initial_state();
        for (r, q) in y[..self.nr].iter_mut().enumerate() {
            let row = &self.static_fit[r * self.n_fe..(r + 1) * self.n_fe];
            *q = row.iter().zip(displacement).map(|(a, d)| a * d).sum();
        }
        for (ib, b) in self.bearings.iter().enumerate() {
            if let SupportElement::FloatingBush { ring, .. } = &b.element {
                if let Some([x, yy]) = rings[ib] {
                    (y[*ring], y[ring + 1]) = (x, yy);
                }
                if let (RingSpin::State(i), Some(w)) = (b.spin, ring_speeds[ib]) {
                    y[i] = w;
                }
            }
        }
        Ok(y)
    }

    /// Absolute error scales per state component: positions ~ smallest clearance, velocities ~
    /// clearance x speed, spins ~ speed.
    pub fn error_scales(&self, omega_ref: f64) -> Vec<f64> {
        let mut s = vec![0.0; self.n_state];
        self.error_scales_into(omega_ref, &mut s);
        s
    }

    /// `error_scales` into `s` (length `state_len()`), allocation free: speed changes in the
    /// step loop use it.
    pub fn error_scales_into(&self, omega_ref: f64, s: &mut [f64]) {
        let c_min = self
            .bearings
            .iter()
            .map(|b| match &b.element {
                SupportElement::FloatingBush { bush, .. } => {
                    bush.inner.clearance.min(bush.outer.clearance)
                }
                SupportElement::Film(film) => film.clearance,
                SupportElement::Linear(_) => 25e-6,
            })
            .fold(f64::INFINITY, f64::min);
        let w = omega_ref.max(1000.0);
        s.fill(c_min);
        for v in &mut s[self.nr..2 * self.nr] {
            *v = c_min * w;
        }
        for b in &self.bearings {
            if let SupportElement::FloatingBush { ring, .. } = &b.element {
                s[ring + 2] = c_min * w;
                s[ring + 3] = c_min * w;
                if let RingSpin::State(i) = b.spin {
                    s[i] = w;
                }
            }
        }
        s[self.theta] = 1.0;
    }

    pub fn speed(&self, t: f64) -> f64 {
        self.speed_at(t).0
    }

    /// Let every Alford coupling that does not act on the static offset act about the static
    /// FE displacement `displacement` (its station's x and y there): a run started from the
    /// static equilibrium then feels the coupling on its motion about that point only. Couplings
    /// that act on the static offset keep acting on the whole displacement.
    pub fn set_alford_reference(&mut self, displacement: &[f64]) -> Result<(), SystemError> {
        self.check_alford_reference(displacement)?;
        for a in self.alford.iter_mut().filter(|a| !a.acts_on_static_offset) {
            a.reference = [displacement[4 * a.station], displacement[4 * a.station + 1]];
        }
        self.prepared.valid = false;
        Ok(())
    }

    fn check_alford_reference(&self, displacement: &[f64]) -> Result<(), SystemError> {
        if displacement.len() != self.n_fe {
            return Err(SystemError::InvalidInput(format!(
                "static displacement: {} values, expected {}",
                displacement.len(),
                self.n_fe
            )));
        }
        Ok(())
    }
}
