//! Outputs at a state: bearing, rub and probe reports, and the quasi-static ring warm starts.

use super::SystemError;
use super::{BearingReport, RotorBearingSystem, RubReport};

/// The torques that brake the shaft's spin (`RotorBearingSystem::spin_loss_torque`) [N m].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SpinLoss {
    /// Sum over the bearings of the films' drag torque on the journals.
    pub bearings: f64,
    /// Sum over the rubs of the friction torque.
    pub rubs: f64,
}

impl SpinLoss {
    pub fn total(&self) -> f64 {
        self.bearings + self.rubs
    }
}

impl RotorBearingSystem {
    /// Report of bearing `i` at state y and time t.
    pub fn bearing_report(
        &self,
        i: usize,
        t: f64,
        y: &[f64],
    ) -> Result<BearingReport, SystemError> {
        let (omega, _) = self.speed_at(t);
        if self.prepared.at(omega, y).is_some() {
            if let Some(rep) = self.prepared.reports.get(i) {
                return Ok(*rep);
            }
        }
        let mut guess = self.ring_guess[i];
        self.bearing_forces(&self.bearings[i], y, None, None, omega, &mut guess)
    }

    pub fn bearing_count(&self) -> usize {
        self.bearings.len()
    }

    /// Whether a floating bush runs with its ring seized (a plain bearing on its outer film).
    pub fn has_seized_bush(&self) -> bool {
        self.bearings.iter().any(|b| b.seized_bush)
    }

    /// Bearing reports at state y and time t.
    pub fn bearing_reports(&self, t: f64, y: &[f64]) -> Result<Vec<BearingReport>, SystemError> {
        (0..self.bearings.len())
            .map(|i| self.bearing_report(i, t, y))
            .collect()
    }

    /// Quasi-static ring warm starts, flat (vx, vy) per bearing (part of the simulation state).
    pub fn ring_guess(&self) -> impl Iterator<Item = f64> + '_ {
        self.ring_guess.iter().flat_map(|g| g.iter().copied())
    }

    /// Restore the warm starts from `ring_guess` output; a wrong length resets them to zero.
    pub fn set_ring_guess(&mut self, flat: &[f64]) {
        let ok = flat.len() == 2 * self.ring_guess.len();
        for (i, g) in self.ring_guess.iter_mut().enumerate() {
            *g = if ok {
                [flat[2 * i], flat[2 * i + 1]]
            } else {
                [0.0; 2]
            };
        }
    }

    pub fn probe_count(&self) -> usize {
        self.probe_rows.len()
    }

    /// Physical (x, y) of probe `i`.
    pub fn probe_position(&self, i: usize, y: &[f64]) -> (f64, f64) {
        let (rx, ry) = &self.probe_rows[i];
        let (mut px, mut py) = (0.0, 0.0);
        for c in 0..self.nr {
            px += rx[c] * y[c];
            py += ry[c] * y[c];
        }
        (px, py)
    }

    pub fn rub_count(&self) -> usize {
        self.rubs.len()
    }

    /// Report of rub `i` at state y and time t.
    pub fn rub_report(&self, i: usize, t: f64, y: &[f64]) -> RubReport {
        let f = self.rub_force(&self.rubs[i], y, self.speed_at(t).0);
        RubReport {
            force: f.force,
            penetration: f.penetration,
            friction_power: f.power,
            friction_torque: f.torque,
        }
    }

    /// The torque that brakes the shaft's spin at state y and time t [N m] (positive for
    /// positive spin): the films' drag on the journals (the inner films of the floating bushes,
    /// with their rings spinning as configured) and the rubs' friction torques. Allocates
    /// nothing; a bearing that cannot be evaluated is an error.
    pub fn spin_loss_torque(&self, t: f64, y: &[f64]) -> Result<SpinLoss, SystemError> {
        let mut loss = SpinLoss::default();
        for i in 0..self.bearings.len() {
            loss.bearings -= self.bearing_report(i, t, y)?.shaft_torque;
        }
        let omega = self.speed_at(t).0;
        for rb in &self.rubs {
            loss.rubs += self.rub_force(rb, y, omega).torque;
        }
        Ok(loss)
    }

    /// Physical (x, y) of every probe.
    pub fn probe_positions(&self, y: &[f64]) -> Vec<(f64, f64)> {
        (0..self.probe_rows.len())
            .map(|i| self.probe_position(i, y))
            .collect()
    }
}
