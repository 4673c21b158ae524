//! Rotor-to-housing rub contact at a station (wheel tip or seal against its housing).
//!
//! With e = (x, y) the rotor centre relative to the housing, r = |e|, n = e / r and
//! t = (-n_y, n_x) (the direction of positive spin at the contact point), nothing acts while
//! r <= C. Beyond it, with penetration d = r - C:
//! * normal penalty force  F_n = -k d n,
//! * Coulomb friction      F_f = -mu k d g(s) t, where s = v . t + Omega R is the slip speed of
//!   the rotor surface over the housing at the contact point and g(s) = s / sqrt(s^2 + s_reg^2)
//!   a smooth signum (the force stays continuous in the velocity, as in the film rub model, whose
//!   regularisation speed `FilmOptions::friction_regularisation_speed` it shares).
//!
//! Friction on a forward-spinning rotor pushes it backwards along t: the classical driver of
//! backward dry-friction whirl. The dissipated power is mu k d g(s) s >= 0.

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubContact {
    /// Radial clearance [m].
    pub clearance: f64,
    /// Rotor radius at the contact [m].
    pub radius: f64,
    /// Penalty stiffness [N/m].
    pub stiffness: f64,
    pub friction: f64,
    /// Slip speed of the smooth signum [m/s].
    pub regularisation_speed: f64,
}

/// Contact force on the rotor and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RubForce {
    pub force: [f64; 2],
    /// d force / d (x, y, vx, vy).
    pub jacobian: [[f64; 4]; 2],
    /// Penetration beyond the clearance [m] (0 out of contact).
    pub penetration: f64,
    /// Friction power [W].
    pub power: f64,
    /// Friction torque on the spinning rotor as a loss, mu k d g(s) R [N m] (>= 0 for forward
    /// slip; its power with the spin alone, torque x Omega, leaves out the whirl's share of the
    /// slip).
    pub torque: f64,
}

impl RubContact {
    /// Force at position (x, y) and velocity (vx, vy) with the rotor spinning at `omega`.
    pub fn force(&self, x: f64, y: f64, vx: f64, vy: f64, omega: f64) -> RubForce {
        let r = (x * x + y * y).sqrt();
        if r <= self.clearance {
            return RubForce::default();
        }
        let (k, mu, reg) = (self.stiffness, self.friction, self.regularisation_speed);
        let d = r - self.clearance;
        let n = [x / r, y / r];
        let t = [-n[1], n[0]];
        let s = vx * t[0] + vy * t[1] + omega * self.radius;
        let root = (s * s + reg * reg).sqrt();
        let g = s / root;
        let dg = reg * reg / (root * root * root);
        let force = [
            -k * d * n[0] - mu * k * d * g * t[0],
            -k * d * n[1] - mu * k * d * g * t[1],
        ];
        // dn/de = (I - n n^T) / r, dt/de = R90 dn/de with R90 = [[0, -1], [1, 0]].
        let mut dn = [[0.0; 2]; 2];
        for a in 0..2 {
            for b in 0..2 {
                dn[a][b] = (f64::from(u8::from(a == b)) - n[a] * n[b]) / r;
            }
        }
        let dt = [[-dn[1][0], -dn[1][1]], [dn[0][0], dn[0][1]]];
        // ds/de = v^T dt/de, ds/dv = t.
        let ds_de = [vx * dt[0][0] + vy * dt[1][0], vx * dt[0][1] + vy * dt[1][1]];
        let mut jacobian = [[0.0; 4]; 2];
        for a in 0..2 {
            for b in 0..2 {
                // d(-k d n_a)/de_b = -k (n_b n_a + d dn_ab)
                let normal = -k * (n[b] * n[a] + d * dn[a][b]);
                // d(-mu k d g t_a)/de_b
                let friction =
                    -mu * k * (n[b] * g * t[a] + d * dg * ds_de[b] * t[a] + d * g * dt[a][b]);
                jacobian[a][b] = normal + friction;
                jacobian[a][2 + b] = -mu * k * d * dg * t[b] * t[a];
            }
        }
        RubForce {
            force,
            jacobian,
            penetration: d,
            power: mu * k * d * g * s,
            torque: mu * k * d * g * self.radius,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contact() -> RubContact {
        RubContact {
            clearance: 2e-4,
            radius: 0.02,
            stiffness: 1e8,
            friction: 0.2,
            regularisation_speed: 1e-3,
        }
    }

    #[test]
    fn free_inside_the_clearance_and_penalty_beyond() {
        let c = contact();
        assert_eq!(c.force(1e-4, -1e-4, 0.3, 0.1, 1e4), RubForce::default());
        // At rest (no spin, no motion) only the normal spring acts: k d along -n.
        let f = c.force(0.0, 2.5e-4, 0.0, 0.0, 0.0);
        assert!(
            (f.force[1] + 1e8 * 5e-5).abs() < 1e-6 && f.force[0].abs() < 1e-9,
            "{f:?}"
        );
        // Spinning forward: friction k mu d opposes the surface speed (along -t = +x at the top).
        let f = c.force(0.0, 2.5e-4, 0.0, 0.0, 1e4);
        let expected = 0.2 * 1e8 * 5e-5 * (200.0 / (200.0f64.powi(2) + 1e-6).sqrt());
        assert!((f.force[0] - expected).abs() < 1e-9 * expected, "{f:?}");
        assert!((f.power - expected * 200.0).abs() < 1e-9 * f.power);
    }

    #[test]
    fn jacobian_matches_central_differences() {
        let c = contact();
        let s0 = [1.7e-4, -1.9e-4, 0.4, -0.25];
        for omega in [0.0, 3.0, 1e4] {
            // A slow spin puts the slip speed inside the regularisation band too.
            let s = if omega == 3.0 {
                [1.7e-4, -1.9e-4, 1e-4, 2e-4]
            } else {
                s0
            };
            let f0 = c.force(s[0], s[1], s[2], s[3], omega);
            assert!(f0.penetration > 0.0);
            for j in 0..4 {
                let h = if j < 2 { 1e-10 } else { 1e-7 };
                let (mut p, mut m) = (s, s);
                p[j] += h;
                m[j] -= h;
                let fp = c.force(p[0], p[1], p[2], p[3], omega);
                let fm = c.force(m[0], m[1], m[2], m[3], omega);
                for i in 0..2 {
                    let fd = (fp.force[i] - fm.force[i]) / (2.0 * h);
                    let an = f0.jacobian[i][j];
                    let scale = f0.jacobian[i]
                        .iter()
                        .map(|v| v.abs())
                        .fold(1e-300, f64::max);
                    assert!(
                        (fd - an).abs() < 1e-5 * scale,
                        "omega {omega}: J[{i}][{j}] {an} vs {fd}"
                    );
                }
            }
        }
    }
}
