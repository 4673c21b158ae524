//! The starting point of the Newton: the load split, or a previous solution.

use faer::linalg::solvers::Solve;
use faer::Mat;

use super::problem::{err, Problem};
use super::RotorEquilibrium;
use crate::analysis::AnalysisError;
use crate::bearing::coefficients::static_operating_point;
use crate::fe::Dof;
use crate::system::assembly::SupportElement;

impl Problem<'_> {
    /// Starting point: the load split of the rotor on stiff springs, each film placed at its own
    /// closed-form static point under its share, the shaft bent to meet those journal positions.
    pub(super) fn initial_guess(&self) -> Result<Vec<f64>, AnalysisError> {
        let n_fe = self.n_fe;
        let solve = |k: &Mat<f64>, f: &[f64]| -> Result<Vec<f64>, AnalysisError> {
            let rhs = Mat::from_fn(n_fe, 1, |i, _| f[i]);
            let x = k.partial_piv_lu().solve(&rhs);
            let v: Vec<f64> = (0..n_fe).map(|i| x[(i, 0)]).collect();
            if v.iter().all(|x| x.is_finite()) {
                Ok(v)
            } else {
                Err(err(
                    "static load split failed: the rotor is not supported by its bearings".into(),
                ))
            }
        };
        const SPRING: f64 = 1e7;
        let mut k_split = self.rotor.stiffness.clone();
        for s in &self.supports {
            let i = self.rotor.dof(s.station, Dof::X);
            match &s.element {
                SupportElement::Linear(table) => {
                    let k = table.coefficients_at(self.speed).k;
                    for a in 0..2 {
                        for b in 0..2 {
                            k_split[(i + a, i + b)] += k[a][b];
                        }
                    }
                }
                _ => {
                    k_split[(i, i)] += SPRING;
                    k_split[(i + 1, i + 1)] += SPRING;
                }
            }
        }
        let q_split = solve(&k_split, &self.gravity_load)?;

        let mut u = vec![0.0; self.n];
        // Pin each film journal at its own static point; linear supports keep their stiffness.
        const PIN: f64 = 1e12;
        let mut k_pin = k_split;
        let mut f_pin = self.gravity_load.clone();
        for s in &self.supports {
            let i = self.rotor.dof(s.station, Dof::X);
            if matches!(s.element, SupportElement::Linear(_)) {
                continue;
            }
            let load = SPRING * -q_split[i + 1];
            let journal: [f64; 2] = match &s.element {
                SupportElement::FloatingBush {
                    bush: b, ring: r, ..
                } => {
                    let ring_weight = self.gravity * b.ring_mass;
                    let guess = if load > 0.0 {
                        b.static_equilibrium(load, ring_weight, self.speed, &self.film)
                            .ok()
                    } else {
                        None
                    };
                    let r = *r;
                    match guess {
                        Some(g) => {
                            u[r] = g.ring[0];
                            u[r + 1] = g.ring[1];
                            if let Some(si) = s.spin() {
                                u[si] = g.ring_speed;
                            }
                            g.journal
                        }
                        None => {
                            if let Some(si) = s.spin() {
                                u[si] = b.concentric_ring_speed_ratio() * self.speed;
                            }
                            [0.0, 0.0]
                        }
                    }
                }
                SupportElement::Film(f) => {
                    if load > 0.0 {
                        static_operating_point(f, load, self.speed, 0.0)
                            .map(|p| [p.x, p.y])
                            .unwrap_or([0.0, 0.0])
                    } else {
                        [0.0, 0.0]
                    }
                }
                SupportElement::Linear(_) => [0.0, 0.0],
            };
            // K - SPRING (undo the split spring) + PIN.
            k_pin[(i, i)] += PIN - SPRING;
            k_pin[(i + 1, i + 1)] += PIN - SPRING;
            f_pin[i] += PIN * journal[0];
            f_pin[i + 1] += PIN * journal[1];
        }
        let q = solve(&k_pin, &f_pin)?;
        u[..n_fe].copy_from_slice(&q);
        Ok(u)
    }

    /// Unknowns of a previous solution of the same model (None if it does not fit).
    pub(super) fn unknowns_of(&self, eq: &RotorEquilibrium) -> Option<Vec<f64>> {
        if eq.displacement.len() != self.n_fe || eq.bearings.len() != self.supports.len() {
            return None;
        }
        let mut u = vec![0.0; self.n];
        u[..self.n_fe].copy_from_slice(&eq.displacement);
        for (s, b) in self.supports.iter().zip(&eq.bearings) {
            if let (Some(i), Some(r)) = (s.ring(), b.ring) {
                u[i] = r[0];
                u[i + 1] = r[1];
            }
            if let Some(i) = s.spin() {
                // Keep the ring speed ratio when the shaft speed changes.
                u[i] = b.ring_speed_ratio? * self.speed;
            }
        }
        self.admissible(&u).then_some(u)
    }
}
