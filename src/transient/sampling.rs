//! States on a uniform time grid without landing the integrator on it. Landing on every sample
//! would cut the integrator's steps to the sample interval and make the solution depend on the
//! sampling (and cost steps); the sampler instead interpolates inside the accepted steps: the
//! positions by cubic Hermite with their velocities (q' = v exactly), the other states linearly
//! (their error is of the order of the integrator's own local error).

use super::simulator::{SimError, Simulator};
use crate::ode::integrator::OdeSystem;

/// Collects the states at the times k * interval (k = 1, 2, ...) that a run passes.
#[derive(Debug, Clone)]
pub struct UniformSampler {
    interval: f64,
    /// Index k of the next grid time.
    next: u64,
    /// Number of leading position states (their derivatives are the next as many states).
    positions: usize,
    /// The last accepted step's end.
    prev_t: f64,
    prev_y: Vec<f64>,
    /// The states of the last `advance` (`len` of them are current; the rest are reused buffers).
    states: Vec<(f64, Vec<f64>)>,
    len: usize,
}

impl UniformSampler {
    /// A sampler on the grid k * interval from the simulator's current time on (exclusive).
    pub fn new(sim: &Simulator, interval: f64) -> Result<Self, SimError> {
        if !(interval.is_finite() && interval > 0.0) {
            return Err(SimError::InvalidInput {
                field: "sample interval".into(),
                value: interval,
                expected: "a finite interval > 0 s".into(),
            });
        }
        let t = sim.time();
        let mut next = (t / interval).floor().max(0.0) as u64;
        while next as f64 * interval <= t {
            next += 1;
        }
        Ok(UniformSampler {
            interval,
            next,
            positions: sim.system().second_order_states(),
            prev_t: t,
            prev_y: sim.state().y.clone(),
            states: Vec::new(),
            len: 0,
        })
    }

    /// Integrate to `t_end`, with the shaft speed held or, given `speed_end`, ramping linearly to
    /// it, and return the states (time, state) at the grid times in (current time, t_end].
    pub fn advance(
        &mut self,
        sim: &mut Simulator,
        t_end: f64,
        speed_end: Option<f64>,
    ) -> Result<&[(f64, Vec<f64>)], SimError> {
        self.len = 0;
        self.prev_t = sim.time();
        self.prev_y.clone_from(&sim.state().y);
        let mut on_step = |t: f64, y: &[f64]| self.take_step(t, y);
        match speed_end {
            None => sim.advance_to_observed(t_end, f64::INFINITY, &mut on_step)?,
            Some(w) => sim.advance_ramp_to_observed(t_end, w, f64::INFINITY, &mut on_step)?,
        }
        // A grid time that rounding put a hair beyond the end belongs to this call.
        if self.next as f64 * self.interval <= t_end + 1e-9 * self.interval {
            let y = sim.state().y.clone();
            self.push(self.next as f64 * self.interval, &y);
            self.next += 1;
        }
        Ok(&self.states[..self.len])
    }

    /// An accepted step from (prev_t, prev_y) to (t, y): the grid times inside it.
    fn take_step(&mut self, t: f64, y: &[f64]) {
        let (ta, h) = (self.prev_t, t - self.prev_t);
        loop {
            let tk = self.next as f64 * self.interval;
            if tk > t || h <= 0.0 {
                break;
            }
            let s = ((tk - ta) / h).clamp(0.0, 1.0);
            let mut yk = self.buffer(y.len());
            interpolate(&self.prev_y, y, h, s, self.positions, &mut yk);
            self.store(tk, yk);
            self.next += 1;
        }
        self.prev_t = t;
        self.prev_y.copy_from_slice(y);
    }

    fn push(&mut self, t: f64, y: &[f64]) {
        let mut yk = self.buffer(y.len());
        yk.copy_from_slice(y);
        self.store(t, yk);
    }

    /// A reused state vector of length n.
    fn buffer(&mut self, n: usize) -> Vec<f64> {
        let mut v = match self.states.get_mut(self.len) {
            Some((_, v)) => std::mem::take(v),
            None => Vec::new(),
        };
        v.resize(n, 0.0);
        v
    }

    fn store(&mut self, t: f64, y: Vec<f64>) {
        if self.len < self.states.len() {
            self.states[self.len] = (t, y);
        } else {
            self.states.push((t, y));
        }
        self.len += 1;
    }
}

/// The state at s in [0, 1] of a step of length h from `a` to `b`: positions (the first `nq`
/// entries, with velocities the next `nq`) by cubic Hermite, everything else linearly.
fn interpolate(a: &[f64], b: &[f64], h: f64, s: f64, nq: usize, out: &mut [f64]) {
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = (s3 - 2.0 * s2 + s) * h;
    let h01 = 3.0 * s2 - 2.0 * s3;
    let h11 = (s3 - s2) * h;
    for i in 0..out.len() {
        out[i] = if i < nq {
            h00 * a[i] + h10 * a[nq + i] + h01 * b[i] + h11 * b[nq + i]
        } else {
            a[i] + s * (b[i] - a[i])
        };
    }
}

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn hermite_positions_are_exact_for_cubics_and_the_rest_linear() {
        // q(t) = t^3 - t, v = 3 t^2 - 1 over [1, 1.5]; a third state linear in t.
        let q = |t: f64| t * t * t - t;
        let v = |t: f64| 3.0 * t * t - 1.0;
        let (ta, h) = (1.0, 0.5);
        let a = [q(ta), v(ta), 2.0 * ta];
        let b = [q(ta + h), v(ta + h), 2.0 * (ta + h)];
        let mut out = [0.0; 3];
        for s in [0.0, 0.25, 0.6, 1.0] {
            interpolate(&a, &b, h, s, 1, &mut out);
            let t = ta + s * h;
            assert!((out[0] - q(t)).abs() < 1e-14, "{s}: {} vs {}", out[0], q(t));
            assert!((out[2] - 2.0 * t).abs() < 1e-14);
        }
    }
}
