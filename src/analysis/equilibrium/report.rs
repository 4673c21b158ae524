//! The equilibrium as reported: positions, loads and every film's linearised coefficients.

use super::problem::Problem;
use super::{BearingEquilibrium, FilmState, RotorEquilibrium};
use crate::bearing::{Film, FilmKinematics, FilmOptions, FilmResponse};
use crate::system::assembly::SupportElement;

impl Problem<'_> {
    pub(super) fn report(&self, u: Vec<f64>, iterations: usize, residual: f64) -> RotorEquilibrium {
        let mut bearings = Vec::with_capacity(self.supports.len());
        let mut total = 0.0;
        for s in &self.supports {
            let e = self.evaluate(s, &u);
            let journal = self.journal(s, &u);
            let ring = s.ring().map(|i| [u[i], u[i + 1]]);
            let mut b = BearingEquilibrium {
                name: s.name.clone(),
                station: s.station,
                kind: s.kind,
                journal,
                ring,
                ring_speed: None,
                ring_speed_ratio: None,
                load: [-e.journal_force[0], -e.journal_force[1]],
                housing_force: e.housing_force,
                inner: None,
                outer: None,
                linear_stiffness: None,
                linear_damping: None,
                friction_power: 0.0,
            };
            match &s.element {
                SupportElement::FloatingBush { bush, .. } => {
                    let wr = self.ring_speed(s, &u);
                    let rg = ring.unwrap_or([0.0; 2]);
                    b.ring_speed = Some(wr);
                    b.ring_speed_ratio = Some(wr / self.speed);
                    let rel = [journal[0] - rg[0], journal[1] - rg[1]];
                    b.inner = e.inner.map(|resp| {
                        film_state(&bush.inner, rel, self.speed, wr, &resp, &self.film)
                    });
                    b.outer = e
                        .outer
                        .map(|resp| film_state(&bush.outer, rg, wr, 0.0, &resp, &self.film));
                }
                SupportElement::Film(f) => {
                    b.inner = e
                        .inner
                        .map(|resp| film_state(f, journal, self.speed, 0.0, &resp, &self.film));
                }
                SupportElement::Linear(table) => {
                    let co = table.coefficients_at(self.speed);
                    b.linear_stiffness = Some(co.k);
                    b.linear_damping = Some(co.c);
                }
            }
            b.friction_power = b.inner.map_or(0.0, |f| f.friction_power)
                + b.outer.map_or(0.0, |f| f.friction_power);
            total += b.friction_power;
            bearings.push(b);
        }
        RotorEquilibrium {
            speed_rad_s: self.speed,
            gravity: self.gravity,
            station_z: self.rotor.station_z.clone(),
            displacement: u[..self.n_fe].to_vec(),
            bearings,
            total_friction_power: total,
            iterations,
            residual,
        }
    }
}

fn film_state(
    film: &Film,
    position: [f64; 2],
    omega_inner: f64,
    omega_outer: f64,
    resp: &FilmResponse,
    opts: &FilmOptions,
) -> FilmState {
    let kin = FilmKinematics {
        x: position[0],
        y: position[1],
        vx: 0.0,
        vy: 0.0,
        omega_inner,
        omega_outer,
    };
    let j = film.force_jacobian(&kin, opts);
    let k = [[-j[0][0], -j[0][1]], [-j[1][0], -j[1][1]]];
    let c = [[-j[0][2], -j[0][3]], [-j[1][2], -j[1][3]]];
    // Load on the film = -F; attitude from the load direction to the line of centres, measured in
    // the sense of the mean spin.
    let load_angle = (-resp.fy).atan2(-resp.fx);
    let position_angle = position[1].atan2(position[0]);
    let mut att = position_angle - load_angle;
    while att > std::f64::consts::PI {
        att -= 2.0 * std::f64::consts::PI;
    }
    while att <= -std::f64::consts::PI {
        att += 2.0 * std::f64::consts::PI;
    }
    if omega_inner + omega_outer < 0.0 {
        att = -att;
    }
    FilmState {
        eccentricity_ratio: resp.eccentricity_ratio,
        attitude_angle: att,
        position,
        min_film_thickness: resp.min_thickness,
        force: [resp.fx, resp.fy],
        friction_power: resp.power_loss,
        stiffness: k,
        damping: c,
        beyond_film_range: resp.clamped || resp.in_contact,
    }
}
