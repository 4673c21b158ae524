//! The nonlinear unbalance response by harmonic balance on a circular forward orbit (see the
//! module documentation of `unbalance_response`).

use faer::linalg::solvers::Solve;
use faer::Mat;

use super::complex::C64;
use super::{BearingOrbit, ProbeOrbit, SolveStatus, UnbalanceResponseOptions, M_PER_MIL};
use crate::analysis::AnalysisError;
use crate::bearing::coefficients::Coefficients;
use crate::bearing::{Film, FilmKinematics, FilmOptions, FilmResponse, LinearTable};
use crate::fe::Rotor;
use crate::model::RotorModel;
use crate::system::assembly::{
    stamp_cross_coupling, starting_ring_speed_ratio, AlfordCoupling, RingLayout, Support,
    SupportElement,
};
use crate::system::Assembly;

/// The harmonic-balance problem of a model: build once, solve at any speed.
#[derive(Debug, Clone)]
pub struct HarmonicBalance {
    pub(super) rotor: Rotor,
    /// Shaft matrices, the mass with the seized rings; the Alford couplings apart (their
    /// stiffness follows the speed).
    pub(super) stiffness: Mat<f64>,
    pub(super) mass: Mat<f64>,
    alford: Vec<AlfordCoupling>,
    /// Free rings: Re U_r at `ring` (Im follows), the spin (torque-balance mode) after all rings.
    pub(super) supports: Vec<Support>,
    /// (station, magnitude, phase) of every unbalance, already scaled.
    unbalances: Vec<(usize, f64, f64)>,
    /// Complex shaft unknowns (2 per station: U, Phi).
    pub(super) n_c: usize,
    /// Real unknowns.
    pub(super) n: usize,
    film: FilmOptions,
    max_iterations: usize,
    tolerance: f64,
}

/// A solution of the harmonic balance at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicSolution {
    pub speed: f64,
    /// Real unknowns: [Re, Im] of U and Phi per station, of U_r per free ring, then ring spins.
    pub unknowns: Vec<f64>,
    pub status: SolveStatus,
    pub iterations: usize,
    /// Largest force residual over the total unbalance force.
    pub residual: f64,
}

/// Film kinematics of a pure synchronous whirl of the relative position r.
fn whirl(r: C64, omega: f64, omega_inner: f64, omega_outer: f64) -> FilmKinematics {
    FilmKinematics {
        x: r.re,
        y: r.im,
        vx: -omega * r.im,
        vy: omega * r.re,
        omega_inner,
        omega_outer,
    }
}

/// Film force P and its derivatives along the whirl: rows (Fx, Fy, T_inner, T_outer), columns
/// (Re r, Im r, omega_inner, omega_outer).
fn whirl_jacobian(
    film: &Film,
    k: &FilmKinematics,
    omega: f64,
    opts: &FilmOptions,
) -> [[f64; 4]; 4] {
    let j = film.full_jacobian(k, opts);
    let mut out = [[0.0; 4]; 4];
    for r in 0..4 {
        out[r] = [
            j[r][0] + omega * j[r][3],
            j[r][1] - omega * j[r][2],
            j[r][4],
            j[r][5],
        ];
    }
    out
}

/// Complex coefficient P = -z U of an isotropic linear bearing, or an error if anisotropic.
fn linear_impedance(name: &str, table: &LinearTable, speed: f64) -> Result<C64, AnalysisError> {
    let Coefficients { k, c } = table.coefficients_at(speed);
    let iso = |m: [[f64; 2]; 2]| {
        let s = m
            .iter()
            .flatten()
            .map(|v| v.abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        (m[0][0] - m[1][1]).abs() <= 1e-9 * s && (m[0][1] + m[1][0]).abs() <= 1e-9 * s
    };
    if !(iso(k) && iso(c)) {
        return Err(AnalysisError::new(format!(
            "bearing '{name}': linear coefficients are not isotropic (k_xx = k_yy, k_xy = -k_yx, \
             same for c), so the synchronous orbit is not circular; the harmonic balance needs \
             axisymmetric bearings"
        )));
    }
    Ok(C64::new(
        k[0][0] + speed * c[0][1],
        -k[0][1] + speed * c[0][0],
    ))
}

impl HarmonicBalance {
    /// The harmonic balance of `model` (its FE rotor and assembly built here).
    pub fn new(
        model: &RotorModel,
        opts: &UnbalanceResponseOptions,
    ) -> Result<HarmonicBalance, AnalysisError> {
        let rotor = Rotor::assemble(model)?;
        let assembly = Assembly::new(model, &rotor)?;
        Self::from_assembly(rotor, &assembly, opts)
    }

    /// The harmonic balance of the machine `assembly` on `rotor`.
    pub fn from_assembly(
        rotor: Rotor,
        assembly: &Assembly,
        opts: &UnbalanceResponseOptions,
    ) -> Result<HarmonicBalance, AnalysisError> {
        if !(opts.unbalance_scale.is_finite() && opts.unbalance_scale >= 0.0) {
            return Err(AnalysisError::new(format!(
                "unbalance_scale = {} is out of range: expected a finite value >= 0",
                opts.unbalance_scale
            )));
        }
        opts.film
            .validate()
            .map_err(|e| AnalysisError::new(e.to_string()))?;
        if assembly.supports.is_empty() {
            return Err(AnalysisError::new(format!(
                "model '{}' has no bearings: the rotor is unsupported",
                assembly.name
            )));
        }
        let n_c = 2 * rotor.n_stations();
        let stiffness = rotor.stiffness.clone();
        let mut mass = rotor.mass.clone();
        assembly.add_journal_masses(&mut mass);
        let (supports, n) = assembly.place_rings(RingLayout {
            base: 2 * n_c,
            ring_len: 2,
            spins_last: true,
        });
        for s in &supports {
            if let SupportElement::Linear(table) = &s.element {
                // Every row must be isotropic (interpolation keeps that).
                linear_impedance(&s.name, table, 0.0)?;
                for &w in table.speeds() {
                    linear_impedance(&s.name, table, w)?;
                }
            }
        }
        let unbalances = assembly
            .unbalances
            .iter()
            .map(|u| (u.station, u.magnitude * opts.unbalance_scale, u.phase))
            .collect();
        Ok(HarmonicBalance {
            rotor,
            stiffness,
            mass,
            alford: assembly.alford.clone(),
            supports,
            unbalances,
            n_c,
            n,
            film: opts.film,
            max_iterations: opts.max_iterations.max(1),
            tolerance: opts.tolerance,
        })
    }

    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }

    /// Number of real unknowns.
    pub fn unknown_count(&self) -> usize {
        self.n
    }

    /// Complex shaft matrix Z_c = S (K - Omega^2 M + i Omega^2 G) T (x and beta rows).
    pub(super) fn shaft_matrix(&self, omega: f64) -> Vec<C64> {
        let nc = self.n_c;
        let nd = self.rotor.n_dof();
        let g = &self.rotor.gyroscopic;
        let w2 = omega * omega;
        let mut stiffness = self.stiffness.clone();
        for a in &self.alford {
            stamp_cross_coupling(&mut stiffness, 4 * a.station, a.stiffness(omega));
        }
        let mut z = vec![C64::default(); nc * nc];
        for s_row in 0..nc / 2 {
            for (a_off, row) in [(0, 4 * s_row), (1, 4 * s_row + 3)] {
                let a = 2 * s_row + a_off;
                for col in 0..nd {
                    let zr = stiffness[(row, col)] - w2 * self.mass[(row, col)];
                    let zi = w2 * g[(row, col)];
                    if zr == 0.0 && zi == 0.0 {
                        continue;
                    }
                    let zrc = C64::new(zr, zi);
                    // T: x -> (1) U, y -> (-i) U, alpha -> (i) Phi, beta -> (1) Phi.
                    let st = col / 4;
                    let (b, t) = match col % 4 {
                        0 => (2 * st, C64::new(1.0, 0.0)),
                        1 => (2 * st, C64::new(0.0, -1.0)),
                        2 => (2 * st + 1, C64::new(0.0, 1.0)),
                        _ => (2 * st + 1, C64::new(1.0, 0.0)),
                    };
                    z[a * nc + b] = z[a * nc + b].add(zrc.mul(t));
                }
            }
        }
        z
    }

    fn total_unbalance_force(&self, omega: f64) -> f64 {
        self.unbalances.iter().map(|u| u.1.abs()).sum::<f64>() * omega * omega
    }

    fn complex_at(u: &[f64], i: usize) -> C64 {
        C64::new(u[i], u[i + 1])
    }

    /// Journal amplitude of a station.
    fn station_amplitude(&self, u: &[f64], station: usize) -> C64 {
        Self::complex_at(u, 4 * station)
    }

    fn ring_speed(&self, u: &[f64], e: &SupportElement, omega: f64) -> f64 {
        match e {
            SupportElement::FloatingBush { spin: Some(i), .. } => u[*i],
            SupportElement::FloatingBush { bush, .. } => starting_ring_speed_ratio(bush) * omega,
            _ => omega,
        }
    }

    /// Residual (and optionally its Jacobian, row-major n x n) at the unknowns u.
    pub(super) fn residual(
        &self,
        u: &[f64],
        omega: f64,
        zc: &[C64],
        mut jac: Option<&mut Vec<f64>>,
    ) -> Vec<f64> {
        let n = self.n;
        let nc = self.n_c;
        let mut r = vec![0.0; n];
        if let Some(j) = jac.as_deref_mut() {
            j.clear();
            j.resize(n * n, 0.0);
        }
        // Shaft: Z_c V - F_unbalance - F_films.
        for a in 0..nc {
            let mut acc = C64::default();
            for b in 0..nc {
                let z = zc[a * nc + b];
                if z.re == 0.0 && z.im == 0.0 {
                    continue;
                }
                acc = acc.add(z.mul(Self::complex_at(u, 2 * b)));
                if let Some(j) = jac.as_deref_mut() {
                    let (ra, rb) = (2 * a, 2 * b);
                    j[ra * n + rb] += z.re;
                    j[ra * n + rb + 1] -= z.im;
                    j[(ra + 1) * n + rb] += z.im;
                    j[(ra + 1) * n + rb + 1] += z.re;
                }
            }
            r[2 * a] = acc.re;
            r[2 * a + 1] = acc.im;
        }
        let w2 = omega * omega;
        for &(st, m, ph) in &self.unbalances {
            let (s, c) = ph.sin_cos();
            r[4 * st] -= m * w2 * c;
            r[4 * st + 1] -= m * w2 * s;
        }
        for s in &self.supports {
            let jr = 4 * s.station;
            let uj = Self::complex_at(u, jr);
            match &s.element {
                SupportElement::Film(f) => {
                    let k = whirl(uj, omega, omega, 0.0);
                    let p = f.response(&k, &self.film);
                    r[jr] -= p.fx;
                    r[jr + 1] -= p.fy;
                    if let Some(j) = jac.as_deref_mut() {
                        let d = whirl_jacobian(f, &k, omega, &self.film);
                        for row in 0..2 {
                            for col in 0..2 {
                                j[(jr + row) * n + jr + col] -= d[row][col];
                            }
                        }
                    }
                }
                SupportElement::Linear(table) => {
                    // P = -z U; residual -P = z U.
                    let z = linear_impedance(&s.name, table, omega).unwrap_or_default();
                    let p = z.mul(uj);
                    r[jr] += p.re;
                    r[jr + 1] += p.im;
                    if let Some(j) = jac.as_deref_mut() {
                        j[jr * n + jr] += z.re;
                        j[jr * n + jr + 1] -= z.im;
                        j[(jr + 1) * n + jr] += z.im;
                        j[(jr + 1) * n + jr + 1] += z.re;
                    }
                }
                SupportElement::FloatingBush { bush, ring, spin } => {
                    let wr = self.ring_speed(u, &s.element, omega);
                    let ur = Self::complex_at(u, *ring);
                    let rel = uj.add(ur.scale(-1.0));
                    let ki = whirl(rel, omega, omega, wr);
                    let ko = whirl(ur, omega, wr, 0.0);
                    let pi = bush.inner.response(&ki, &self.film);
                    let po = bush.outer.response(&ko, &self.film);
                    r[jr] -= pi.fx;
                    r[jr + 1] -= pi.fy;
                    // Ring: -m_r Omega^2 U_r - (P_o - P_i) = 0.
                    let mr = bush.ring_mass;
                    r[*ring] = -mr * w2 * ur.re - (po.fx - pi.fx);
                    r[*ring + 1] = -mr * w2 * ur.im - (po.fy - pi.fy);
                    if let Some(si) = spin {
                        r[*si] = pi.torque_outer + po.torque_inner;
                    }
                    if let Some(j) = jac.as_deref_mut() {
                        let di = whirl_jacobian(&bush.inner, &ki, omega, &self.film);
                        let d_o = whirl_jacobian(&bush.outer, &ko, omega, &self.film);
                        let rg = *ring;
                        for row in 0..2 {
                            for col in 0..2 {
                                // d(-P_i)/d U_j, d(-P_i)/d U_r.
                                j[(jr + row) * n + jr + col] -= di[row][col];
                                j[(jr + row) * n + rg + col] += di[row][col];
                                // Ring rows: -(P_o - P_i).
                                j[(rg + row) * n + jr + col] += di[row][col];
                                j[(rg + row) * n + rg + col] -= d_o[row][col] + di[row][col];
                            }
                            j[(rg + row) * n + rg + row] -= mr * w2;
                        }
                        if let Some(si) = spin {
                            let si = *si;
                            for row in 0..2 {
                                // Inner film: omega_outer = Omega_r; outer film: omega_inner.
                                j[(jr + row) * n + si] -= di[row][3];
                                j[(rg + row) * n + si] -= d_o[row][2] - di[row][3];
                            }
                            for col in 0..2 {
                                j[si * n + jr + col] += di[3][col];
                                j[si * n + rg + col] += -di[3][col] + d_o[2][col];
                            }
                            j[si * n + si] += di[3][3] + d_o[2][2];
                        }
                    }
                }
            }
        }
        r
    }

    /// Largest scaled residual: forces over the total unbalance force, moments over that force
    /// times the rotor length, torques over the centred drag torque.
    fn scaled_norm(&self, r: &[f64], omega: f64) -> f64 {
        let f_scale = self.total_unbalance_force(omega).max(1e-300);
        let m_scale = f_scale * self.rotor.length().max(1e-3);
        let mut worst = 0.0_f64;
        for (i, v) in r.iter().enumerate() {
            let scale = if i < 2 * self.n_c {
                if (i / 2) % 2 == 0 {
                    f_scale
                } else {
                    m_scale
                }
            } else {
                match self.supports.iter().find_map(|s| match &s.element {
                    SupportElement::FloatingBush {
                        bush,
                        spin: Some(si),
                        ..
                    } if *si == i => Some(bush.inner.couette_coefficient() * omega.abs()),
                    _ => None,
                }) {
                    Some(t) => t.max(1e-300),
                    None => f_scale,
                }
            };
            worst = worst.max(v.abs() / scale);
        }
        if worst.is_finite() {
            worst
        } else {
            f64::INFINITY
        }
    }

    /// Films state: (no contact anywhere, every eccentricity within the pressure model).
    fn film_check(&self, u: &[f64], omega: f64) -> (bool, bool) {
        let mut responses: Vec<FilmResponse> = Vec::with_capacity(2 * self.supports.len());
        let mut admissible = true;
        for s in &self.supports {
            let uj = self.station_amplitude(u, s.station);
            match &s.element {
                SupportElement::Film(f) => {
                    responses.push(f.response(&whirl(uj, omega, omega, 0.0), &self.film))
                }
                SupportElement::FloatingBush { bush, ring, .. } => {
                    let wr = self.ring_speed(u, &s.element, omega);
                    if !(wr.is_finite() && wr * omega.signum() > 0.0 && wr.abs() <= omega.abs()) {
                        admissible = false;
                    }
                    let ur = Self::complex_at(u, *ring);
                    let rel = uj.add(ur.scale(-1.0));
                    responses.push(
                        bush.inner
                            .response(&whirl(rel, omega, omega, wr), &self.film),
                    );
                    responses.push(bush.outer.response(&whirl(ur, omega, wr, 0.0), &self.film));
                }
                SupportElement::Linear(_) => {}
            }
        }
        let contact = responses
            .iter()
            .any(|r| r.in_contact || !r.eccentricity_ratio.is_finite());
        let in_range = responses.iter().all(|r| !(r.clamped || r.in_contact));
        (admissible && !contact, in_range)
    }

    /// Unknowns of `previous` carried to `speed` (ring spins keep their ratio), or the zero
    /// orbit with the rings at their prescribed or concentric speed ratio.
    pub fn start(&self, previous: Option<&HarmonicSolution>, speed: f64) -> Vec<f64> {
        let mut u = match previous {
            Some(p) if p.unknowns.len() == self.n => p.unknowns.clone(),
            _ => vec![0.0; self.n],
        };
        for s in &self.supports {
            if let SupportElement::FloatingBush {
                bush,
                spin: Some(si),
                ..
            } = &s.element
            {
                let ratio = starting_ring_speed_ratio(bush);
                u[*si] = match previous {
                    Some(p) if p.unknowns.len() == self.n && p.speed != 0.0 => {
                        p.unknowns[*si] / p.speed * speed
                    }
                    _ => ratio * speed,
                };
            }
        }
        u
    }

    /// Damped Newton from `start` at `speed` [rad/s].
    pub fn solve(&self, speed: f64, start: Vec<f64>) -> Result<HarmonicSolution, AnalysisError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(AnalysisError::new(format!(
                "speed = {speed} rad/s is out of range: expected > 0 for fluid-film bearings"
            )));
        }
        if start.len() != self.n {
            return Err(AnalysisError::new(format!(
                "start vector has {} unknowns, the problem {}",
                start.len(),
                self.n
            )));
        }
        let n = self.n;
        let zc = self.shaft_matrix(speed);
        let zero_force = self.total_unbalance_force(speed) == 0.0;
        // No unbalance: the rotor stays centred, the rings at their concentric speed.
        let mut u = if zero_force {
            self.start(None, speed)
        } else {
            start
        };
        let mut jac = Vec::new();
        let mut r = self.residual(&u, speed, &zc, Some(&mut jac));
        let mut norm = self.scaled_norm(&r, speed);
        let mut iterations = 0;
        while iterations < self.max_iterations && !(norm <= self.tolerance) && !zero_force {
            iterations += 1;
            let a = Mat::from_fn(n, n, |i, k| jac[i * n + k]);
            let rhs = Mat::from_fn(n, 1, |i, _| -r[i]);
            let dx = a.partial_piv_lu().solve(&rhs);
            let step: Vec<f64> = (0..n).map(|i| dx[(i, 0)]).collect();
            if !step.iter().all(|v| v.is_finite()) {
                break;
            }
            let mut lambda = 1.0;
            let mut accepted = false;
            for _ in 0..40 {
                let trial: Vec<f64> = u.iter().zip(&step).map(|(a, d)| a + lambda * d).collect();
                if self.film_check(&trial, speed).0 {
                    let rt = self.residual(&trial, speed, &zc, None);
                    let nt = self.scaled_norm(&rt, speed);
                    if nt < norm || nt <= self.tolerance {
                        u = trial;
                        accepted = true;
                        break;
                    }
                }
                lambda *= 0.5;
            }
            if !accepted {
                break;
            }
            r = self.residual(&u, speed, &zc, Some(&mut jac));
            norm = self.scaled_norm(&r, speed);
        }
        let converged = zero_force || norm <= self.tolerance;
        let status = if !converged {
            SolveStatus::NoConvergence
        } else if self.film_check(&u, speed).1 {
            SolveStatus::Converged
        } else {
            SolveStatus::BeyondFilmRange
        };
        Ok(HarmonicSolution {
            speed,
            unknowns: u,
            status,
            iterations,
            residual: if zero_force { 0.0 } else { norm },
        })
    }

    /// Largest force-balance residual of a solution over the total unbalance force, recomputed
    /// from scratch (films, ring balance and shaft rows).
    pub fn force_residual(&self, sol: &HarmonicSolution) -> f64 {
        let zc = self.shaft_matrix(sol.speed);
        let r = self.residual(&sol.unknowns, sol.speed, &zc, None);
        self.scaled_norm(&r, sol.speed)
    }

    /// Complex orbit amplitude x + i y of every station.
    pub fn station_orbits(&self, sol: &HarmonicSolution) -> Vec<C64> {
        (0..self.rotor.n_stations())
            .map(|s| self.station_amplitude(&sol.unknowns, s))
            .collect()
    }

    /// Probe orbits of a solution.
    pub fn probe_orbits(&self, sol: &HarmonicSolution) -> Vec<ProbeOrbit> {
        self.rotor
            .probes
            .iter()
            .map(|p| {
                let a = self.station_amplitude(&sol.unknowns, p.station);
                orbit(&p.name, self.rotor.station_z[p.station], a.abs(), a.arg())
            })
            .collect()
    }

    /// Bearing quantities of a solution.
    pub fn bearing_orbits(&self, sol: &HarmonicSolution) -> Vec<BearingOrbit> {
        let (u, omega) = (&sol.unknowns, sol.speed);
        self.supports
            .iter()
            .map(|s| {
                let uj = self.station_amplitude(u, s.station);
                let mut b = BearingOrbit {
                    name: s.name.clone(),
                    inner_eccentricity: None,
                    outer_eccentricity: None,
                    ring_speed_ratio: None,
                    transmitted_force: 0.0,
                    friction_power: 0.0,
                    beyond_film_range: false,
                };
                match &s.element {
                    SupportElement::Film(f) => {
                        let p = f.response(&whirl(uj, omega, omega, 0.0), &self.film);
                        b.outer_eccentricity = Some(p.eccentricity_ratio);
                        b.transmitted_force = (p.fx * p.fx + p.fy * p.fy).sqrt();
                        b.friction_power = p.power_loss;
                        b.beyond_film_range = p.clamped || p.in_contact;
                    }
                    SupportElement::FloatingBush { bush, ring, .. } => {
                        let wr = self.ring_speed(u, &s.element, omega);
                        let ur = Self::complex_at(u, *ring);
                        let rel = uj.add(ur.scale(-1.0));
                        let pi = bush
                            .inner
                            .response(&whirl(rel, omega, omega, wr), &self.film);
                        let po = bush.outer.response(&whirl(ur, omega, wr, 0.0), &self.film);
                        b.inner_eccentricity = Some(pi.eccentricity_ratio);
                        b.outer_eccentricity = Some(po.eccentricity_ratio);
                        b.ring_speed_ratio = Some(wr / omega);
                        b.transmitted_force = (po.fx * po.fx + po.fy * po.fy).sqrt();
                        b.friction_power = pi.power_loss + po.power_loss;
                        b.beyond_film_range =
                            pi.clamped || pi.in_contact || po.clamped || po.in_contact;
                    }
                    SupportElement::Linear(table) => {
                        let z = linear_impedance(&s.name, table, omega).unwrap_or_default();
                        b.transmitted_force = z.mul(uj).abs();
                    }
                }
                b
            })
            .collect()
    }
}

pub(super) fn orbit(name: &str, z: f64, radius: f64, phase: f64) -> ProbeOrbit {
    ProbeOrbit {
        name: name.to_string(),
        z,
        radius,
        pp: 2.0 * radius,
        pp_mil: 2.0 * radius / M_PER_MIL,
        phase,
    }
}
