//! The massless (quasi-static) ring: its velocity from the film force balance.

use super::RotorBearingSystem;
use super::SystemError;
use crate::bearing::floating_bush::{BodyState, BushResponse, FloatingBushBearing};

/// Newton iterations allowed for the quasi-static ring force balance.
const RING_NEWTON_MAX: usize = 30;
/// Residual of the ring force balance accepted, relative to the film force magnitudes.
const RING_NEWTON_RTOL: f64 = 1e-10;
/// Absolute floor of that residual [N] (centred rings carry almost no force).
const RING_NEWTON_ATOL: f64 = 1e-12;

impl RotorBearingSystem {
    /// Massless ring: the ring velocity v_r with F_outer(x_r, v_r) - F_inner(x_j - x_r, v_j - v_r)
    /// - m_r g e_y = 0, by Newton on the analytic 2x2 Jacobian (the film damping blocks, so it is
    /// never singular while the films carry load), from `guess`. The residual is tested before
    /// each update, so a converged guess is returned unchanged: evaluation from a restored warm
    /// start reproduces the original bit for bit.
    pub(super) fn quasi_static_ring_velocity(
        &self,
        bush: &FloatingBushBearing,
        journal: &BodyState,
        ring: &BodyState,
        omega: f64,
        ring_speed: f64,
        guess: [f64; 2],
    ) -> Result<([f64; 2], BushResponse), SystemError> {
        let opts = &self.film_options;
        let weight = bush.ring_mass * self.gravity;
        let mut body = *ring;
        let mut v = guess;
        for _ in 0..RING_NEWTON_MAX {
            (body.vx, body.vy) = (v[0], v[1]);
            let res = bush.response(journal, &body, omega, ring_speed, opts);
            let (rx, ry) = (res.ring_force[0], res.ring_force[1] - weight);
            let size = res.inner.fx.abs()
                + res.inner.fy.abs()
                + res.outer.fx.abs()
                + res.outer.fy.abs()
                + weight;
            if rx.abs() + ry.abs() <= RING_NEWTON_RTOL * size + RING_NEWTON_ATOL {
                return Ok((v, res));
            }
            let j = bush.force_jacobian(journal, &body, omega, ring_speed, opts);
            let (a, b, c, d) = (j[2][6], j[2][7], j[3][6], j[3][7]);
            let det = a * d - b * c;
            if !(det.is_finite() && det != 0.0) {
                break;
            }
            v[0] -= (d * rx - b * ry) / det;
            v[1] -= (a * ry - c * rx) / det;
            if !(v[0].is_finite() && v[1].is_finite()) {
                break;
            }
        }
        Err(SystemError::Evaluation(
            "the quasi-static ring force balance did not converge",
        ))
    }
}
