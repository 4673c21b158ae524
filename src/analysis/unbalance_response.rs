//! Synchronous unbalance response against speed: the nonlinear response of the rotor on its
//! fluid films by harmonic balance, with the linear response beside it.
//!
//! # Nonlinear model (harmonic balance on a circular forward orbit)
//!
//! Every shaft station, journal and floating ring is assumed to move on a synchronous circular
//! forward orbit about the bearing centre: x + i y = U e^{i Omega t}, and likewise for the
//! slopes, dx/dz + i dy/dz = Phi e^{i Omega t} (beta = dx/dz, alpha = -dy/dz, so
//! beta = Re(Phi e^{i Omega t}), alpha = Re(i Phi e^{i Omega t})). The shaft is axisymmetric,
//! the unbalance forces rotate forward, the Alford coupling [[0, k], [-k, 0]] is rotation
//! invariant and a short film with fixed-direction spins gives a force that only depends on the
//! relative position in a frame turning with the orbit. So in the frame rotating with the shaft
//! the whole problem is static and the circular orbit is an exact periodic solution of the
//! nonlinear equations of motion, not an approximation.
//!
//! * Shaft: with q = Re(T V e^{i Omega t}) (T maps (U, Phi) per station onto (x, y, alpha, beta)
//!   as (1, -i, i Phi, Phi)), M q'' + Omega G q' + K q = f gives
//!   (K - Omega^2 M + i Omega^2 G) T V = F. The y and alpha rows are -i and +i times the x and
//!   beta rows for an axisymmetric rotor, so the x and beta rows alone form the square complex
//!   system Z_c V = F_unbalance + F_films (Z_c built from the rotor's own M, K, G and Alford
//!   matrices, so their sign conventions carry over; a unit test checks the row identity).
//! * Unbalance m e at phase phi: F_x + i F_y = m e Omega^2 e^{i phi} (physics.md D1).
//! * Films: a film whose inner member sits at r relative to its outer member moves with velocity
//!   i Omega r (pure whirl at Omega, the spins fixed), so its force P = F_x + i F_y at t = 0 is
//!   `Film::response` at (x, y) = (Re r, Im r), (vx, vy) = (-Omega Im r, Omega Re r); at any other
//!   instant it is the same force rotated. The Newton Jacobian is `Film::full_jacobian` through
//!   the chain rule dP/d(Re r) = J_x + Omega J_vy, dP/d(Im r) = J_y - Omega J_vx.
//! * Floating ring: translation U_r with -m_r Omega^2 U_r = P_outer(U_r) - P_inner(U_j - U_r).
//!   Its spin is prescribed (ratio x Omega) or, in torque-balance mode, an unknown set by zero
//!   net film torque on the ring (constant on a circular orbit). A seized ring moves with the
//!   journal (its mass joins the journal) and the outer film acts between journal and housing.
//! * Isotropic linear bearings enter as P = -((k_xx - i k_xy) + i Omega (c_xx - i c_xy)) U;
//!   anisotropic ones break the circular orbit and are rejected.
//!
//! Gravity is left out of the nonlinear model: a circular orbit about the bearing centre has no
//! static offset, so the static load and the synchronous response cannot both be carried by one
//! harmonic. The result says so (`UnbalanceResponse::nonlinear_gravity`). The real and imaginary
//! parts of all amplitudes plus the torque-balance ring speeds are solved by damped Newton with
//! the analytic film Jacobians and continued along the speed sweep (previous solution as start;
//! the first start is zero, whose first Newton step is the centred linear response). A speed is
//! flagged, with no amplitudes, when the Newton fails or a film is beyond its pressure model
//! (eccentricity ratio above the film's clamp or metal contact).
//!
//! # Linear model
//!
//! At each speed the films are linearised at the static equilibrium under gravity
//! (`linear_system_at_equilibrium`, ring translations as DOFs), or optionally about the centred
//! position with gravity off (the small-unbalance limit of the nonlinear model), and
//! (K + i Omega (C + Omega G) - Omega^2 M) Q = F is solved for the complex amplitude of every
//! DOF, q = Re(Q e^{i Omega t}). The orbit of a station is an ellipse with forward and backward
//! parts U+ = (Q_x + i Q_y) / 2, U- = (conj Q_x + i conj Q_y) / 2; its largest radius is
//! |U+| + |U-|, the maximum orbit diameter 2 (|U+| + |U-|). The transmitted force is the dynamic
//! force of the outer (or only) film on the housing, largest amplitude |F+| + |F-|.

use faer::linalg::solvers::Solve;
use faer::Mat;
use serde::Serialize;

use super::equilibrium::{
    static_equilibrium_condensed, EquilibriumOptions, RotorEquilibrium, StaticCondensation,
    SupportKind,
};
use super::linear::{interpolate_linear_bearing, LinearSystem};
use super::linearise::{linear_system_at_equilibrium, ring_body};
use super::AnalysisError;
use crate::bearing::{Film, FilmKinematics, FilmOptions, FilmResponse, FloatingBushBearing};
use crate::fe::{Dof, Rotor};
use crate::model::{BearingKind, RingSpeed, RotorModel};

/// Metres per mil.
const M_PER_MIL: f64 = 25.4e-6;

/// Which linear response is computed beside the nonlinear one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LinearReference {
    /// Films linearised at the static equilibrium under gravity.
    StaticEquilibrium,
    /// Films linearised about the centred position, gravity off (small-unbalance limit of the
    /// nonlinear model).
    Centred,
    /// No linear response.
    Off,
}

/// Settings of the unbalance-response sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceResponseOptions {
    pub film: FilmOptions,
    /// Factor on every unbalance of the model (>= 0).
    pub unbalance_scale: f64,
    /// Gravity of the linear static equilibrium [m/s^2] (the nonlinear model has none).
    pub gravity: f64,
    pub linear: LinearReference,
    /// Where the deflected shape is computed.
    pub shape: ShapeAt,
    /// Newton iterations per speed.
    pub max_iterations: usize,
    /// Converged when every force residual is below this fraction of the total unbalance force
    /// (moments: times the rotor length; ring torques: of the centred drag torque).
    pub tolerance: f64,
}

impl Default for UnbalanceResponseOptions {
    fn default() -> Self {
        UnbalanceResponseOptions {
            film: FilmOptions::default(),
            unbalance_scale: 1.0,
            gravity: 9.80665,
            linear: LinearReference::StaticEquilibrium,
            shape: ShapeAt::None,
            max_iterations: 60,
            tolerance: 1e-10,
        }
    }
}

/// Speed of the deflected shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeAt {
    None,
    /// At this speed [rad/s, > 0].
    Speed(f64),
    /// At the sweep speed with the largest converged nonlinear probe amplitude.
    LargestResponse,
}

/// Outcome of the nonlinear solve at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    Converged,
    /// Damped Newton did not reach the tolerance.
    NoConvergence,
    /// Converged, but a film is beyond its pressure model (eccentricity clamp or contact).
    BeyondFilmRange,
}

/// Orbit of one probe.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProbeOrbit {
    pub name: String,
    pub z: f64,
    /// Largest orbit radius [m] (nonlinear: the circle's radius).
    pub radius: f64,
    /// Maximum orbit diameter (peak to peak) [m] and [mil].
    pub pp: f64,
    pub pp_mil: f64,
    /// Phase of the forward orbit at t = 0 relative to the rotor angle [rad].
    pub phase: f64,
}

/// One bearing on the nonlinear orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingOrbit {
    pub name: String,
    /// Journal-to-ring film eccentricity ratio (free floating bush only).
    pub inner_eccentricity: Option<f64>,
    /// Film to the housing: outer film of a bush, the film of a seized bush or plain journal.
    pub outer_eccentricity: Option<f64>,
    /// Ring speed / shaft speed (free floating bush only).
    pub ring_speed_ratio: Option<f64>,
    /// Amplitude of the rotating force on the housing [N].
    pub transmitted_force: f64,
    /// Dissipated power of the films [W].
    pub friction_power: f64,
    /// A film beyond its pressure model (clamped eccentricity or contact).
    pub beyond_film_range: bool,
}

/// The nonlinear response at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NonlinearPoint {
    pub status: SolveStatus,
    pub iterations: usize,
    /// Largest force residual over the total unbalance force at the end of the solve.
    pub residual: f64,
    /// Probe orbits (empty unless converged within the film range).
    pub probes: Vec<ProbeOrbit>,
    pub bearings: Vec<BearingOrbit>,
}

/// One bearing of the linear response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearBearingResponse {
    pub name: String,
    /// Largest dynamic force amplitude on the housing [N].
    pub transmitted_force: f64,
}

/// The linear response at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearPoint {
    pub probes: Vec<ProbeOrbit>,
    pub bearings: Vec<LinearBearingResponse>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnbalanceResponsePoint {
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    pub nonlinear: NonlinearPoint,
    /// None when switched off or failed at this speed (see `linear_error`).
    pub linear: Option<LinearPoint>,
    /// Why the linear response failed at this speed (e.g. no static equilibrium).
    pub linear_error: Option<String>,
}

/// Deflected shape (orbit radius and phase at every station) at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeflectedShape {
    pub speed_rad_s: f64,
    pub status: SolveStatus,
    pub station_z: Vec<f64>,
    /// Nonlinear orbit radius [m] and phase [rad] at every station (empty unless converged).
    pub radius: Vec<f64>,
    pub phase: Vec<f64>,
    /// Linear largest orbit radius at every station (empty when off or failed).
    pub linear_radius: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnbalanceResponse {
    pub points: Vec<UnbalanceResponsePoint>,
    pub shape: Option<DeflectedShape>,
    pub linear_reference: LinearReference,
    pub unbalance_scale: f64,
    /// Gravity of the nonlinear model (always 0: a circular orbit has no static offset).
    pub nonlinear_gravity: f64,
    /// Gravity of the linear model's static equilibrium [m/s^2].
    pub linear_gravity: f64,
}

/// Complex number as (re, im).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct C64 {
    pub re: f64,
    pub im: f64,
}

impl C64 {
    pub fn new(re: f64, im: f64) -> C64 {
        C64 { re, im }
    }
    pub fn abs(self) -> f64 {
        (self.re * self.re + self.im * self.im).sqrt()
    }
    pub fn arg(self) -> f64 {
        self.im.atan2(self.re)
    }
    fn mul(self, o: C64) -> C64 {
        C64::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn conj(self) -> C64 {
        C64::new(self.re, -self.im)
    }
    fn add(self, o: C64) -> C64 {
        C64::new(self.re + o.re, self.im + o.im)
    }
    fn scale(self, s: f64) -> C64 {
        C64::new(self.re * s, self.im * s)
    }
}

/// What a support is in the harmonic balance.
#[derive(Debug, Clone)]
enum Element {
    /// Free ring: `ring` = unknown index of Re U_r (Im follows), `spin` = unknown of Omega_r.
    Bush {
        bush: FloatingBushBearing,
        ring: usize,
        spin: Option<usize>,
        ratio: f64,
    },
    /// Plain journal or seized bush (outer film): journal spins at Omega, the sleeve is fixed.
    Film(Film),
    /// Isotropic linear bearing at the current speed (k_xx, k_xy, c_xx, c_xy).
    Linear(crate::model::LinearBearing),
}

#[derive(Debug, Clone)]
struct Support {
    name: String,
    station: usize,
    element: Element,
}

/// The harmonic-balance problem of a model: build once, solve at any speed.
#[derive(Debug, Clone)]
pub struct HarmonicBalance {
    rotor: Rotor,
    /// Shaft matrices incl. Alford and seized-ring masses.
    stiffness: Mat<f64>,
    mass: Mat<f64>,
    supports: Vec<Support>,
    /// (station, magnitude, phase) of every unbalance, already scaled.
    unbalances: Vec<(usize, f64, f64)>,
    /// Complex shaft unknowns (2 per station: U, Phi).
    n_c: usize,
    /// Real unknowns.
    n: usize,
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
fn linear_impedance(
    name: &str,
    lb: &crate::model::LinearBearing,
    speed: f64,
) -> Result<C64, AnalysisError> {
    let (k, c) = interpolate_linear_bearing(lb, speed)
        .ok_or_else(|| AnalysisError::new(format!("bearing '{name}': empty coefficient table")))?;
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
    pub fn new(
        model: &RotorModel,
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
        let rotor = Rotor::assemble(model)?;
        if rotor.bearings.is_empty() {
            return Err(AnalysisError::new(format!(
                "model '{}' has no bearings: the rotor is unsupported",
                model.name
            )));
        }
        let n_c = 2 * rotor.n_stations();
        let mut n = 2 * n_c;
        let mut stiffness = rotor.stiffness.clone();
        let mut mass = rotor.mass.clone();
        for a in &rotor.alford {
            let (ix, iy) = (rotor.dof(a.station, Dof::X), rotor.dof(a.station, Dof::Y));
            stiffness[(ix, iy)] += a.k;
            stiffness[(iy, ix)] -= a.k;
        }
        let mut supports = vec![];
        for sb in &rotor.bearings {
            let mb = model.bearings.get(sb.model_index).ok_or_else(|| {
                AnalysisError::new(format!("bearing '{}': not in the model", sb.name))
            })?;
            let element = match &mb.kind {
                BearingKind::FloatingBush(fb) => {
                    let bush = FloatingBushBearing::from_model(fb)
                        .map_err(|e| AnalysisError::new(format!("bearing '{}': {e}", sb.name)))?;
                    if fb.seized {
                        for d in [Dof::X, Dof::Y] {
                            let i = rotor.dof(sb.station, d);
                            mass[(i, i)] += fb.ring_mass;
                        }
                        Element::Film(bush.outer)
                    } else {
                        let ring = n;
                        n += 2;
                        let ratio = match fb.ring_speed {
                            RingSpeed::Ratio(r) => r,
                            RingSpeed::TorqueBalance => bush.concentric_ring_speed_ratio(),
                        };
                        Element::Bush {
                            bush,
                            ring,
                            spin: None,
                            ratio,
                        }
                    }
                }
                BearingKind::PlainJournal(p) => Element::Film(
                    Film::new(0.5 * p.diameter, p.length, p.clearance, p.viscosity)
                        .map_err(|e| AnalysisError::new(format!("bearing '{}': {e}", sb.name)))?,
                ),
                BearingKind::Linear(lb) => {
                    // Every row must be isotropic (interpolation keeps that).
                    linear_impedance(&sb.name, lb, 0.0)?;
                    for row in &lb.table {
                        linear_impedance(&sb.name, lb, row.speed)?;
                    }
                    Element::Linear(lb.clone())
                }
            };
            supports.push(Support {
                name: sb.name.clone(),
                station: sb.station,
                element,
            });
        }
        // Ring spins come last.
        for (s, mb) in supports.iter_mut().zip(rotor.bearings.iter()) {
            if let Element::Bush { spin, .. } = &mut s.element {
                if let Some(BearingKind::FloatingBush(fb)) =
                    model.bearings.get(mb.model_index).map(|b| &b.kind)
                {
                    if fb.ring_speed == RingSpeed::TorqueBalance {
                        *spin = Some(n);
                        n += 1;
                    }
                }
            }
        }
        let unbalances = rotor
            .unbalances
            .iter()
            .map(|u| (u.station, u.magnitude * opts.unbalance_scale, u.phase))
            .collect();
        Ok(HarmonicBalance {
            rotor,
            stiffness,
            mass,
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
    fn shaft_matrix(&self, omega: f64) -> Vec<C64> {
        let nc = self.n_c;
        let nd = self.rotor.n_dof();
        let g = &self.rotor.gyroscopic;
        let w2 = omega * omega;
        let mut z = vec![C64::default(); nc * nc];
        for s_row in 0..nc / 2 {
            for (a_off, row) in [(0, 4 * s_row), (1, 4 * s_row + 3)] {
                let a = 2 * s_row + a_off;
                for col in 0..nd {
                    let zr = self.stiffness[(row, col)] - w2 * self.mass[(row, col)];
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

    fn ring_speed(&self, u: &[f64], e: &Element, omega: f64) -> f64 {
        match e {
            Element::Bush { spin: Some(i), .. } => u[*i],
            Element::Bush { ratio, .. } => ratio * omega,
            _ => omega,
        }
    }

    /// Residual (and optionally its Jacobian, row-major n x n) at the unknowns u.
    fn residual(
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
                Element::Film(f) => {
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
                Element::Linear(lb) => {
                    // P = -z U; residual -P = z U.
                    let z = linear_impedance(&s.name, lb, omega).unwrap_or_default();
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
                Element::Bush {
                    bush, ring, spin, ..
                } => {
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
                    Element::Bush {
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
                Element::Film(f) => {
                    responses.push(f.response(&whirl(uj, omega, omega, 0.0), &self.film))
                }
                Element::Bush { bush, ring, .. } => {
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
                Element::Linear(_) => {}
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
            if let Element::Bush {
                spin: Some(si),
                ratio,
                ..
            } = &s.element
            {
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
                    Element::Film(f) => {
                        let p = f.response(&whirl(uj, omega, omega, 0.0), &self.film);
                        b.outer_eccentricity = Some(p.eccentricity_ratio);
                        b.transmitted_force = (p.fx * p.fx + p.fy * p.fy).sqrt();
                        b.friction_power = p.power_loss;
                        b.beyond_film_range = p.clamped || p.in_contact;
                    }
                    Element::Bush { bush, ring, .. } => {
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
                    Element::Linear(lb) => {
                        let z = linear_impedance(&s.name, lb, omega).unwrap_or_default();
                        b.transmitted_force = z.mul(uj).abs();
                    }
                }
                b
            })
            .collect()
    }
}

fn orbit(name: &str, z: f64, radius: f64, phase: f64) -> ProbeOrbit {
    ProbeOrbit {
        name: name.to_string(),
        z,
        radius,
        pp: 2.0 * radius,
        pp_mil: 2.0 * radius / M_PER_MIL,
        phase,
    }
}

/// Complex solution of (K + i Omega (C + Omega G) - Omega^2 M) Q = F for the unbalance forcing
/// of `rotor` (magnitudes times `scale`), by the real 2n x 2n block system.
pub fn linear_unbalance_amplitudes(
    sys: &LinearSystem,
    rotor: &Rotor,
    speed: f64,
    scale: f64,
) -> Result<Vec<C64>, AnalysisError> {
    let n = sys.n_dof();
    let k = sys.total_stiffness();
    let w = speed;
    let re = |i: usize, j: usize| k[(i, j)] - w * w * sys.mass[(i, j)];
    let im = |i: usize, j: usize| w * sys.damping[(i, j)] + w * w * sys.gyroscopic[(i, j)];
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| {
        let (bi, bj) = (i / n, j / n);
        let (ii, jj) = (i % n, j % n);
        match (bi, bj) {
            (0, 0) | (1, 1) => re(ii, jj),
            (0, 1) => -im(ii, jj),
            _ => im(ii, jj),
        }
    });
    let mut f = Mat::<f64>::zeros(2 * n, 1);
    for u in &rotor.unbalances {
        let m = u.magnitude * scale * w * w;
        let (s, c) = u.phase.sin_cos();
        let (ix, iy) = (rotor.dof(u.station, Dof::X), rotor.dof(u.station, Dof::Y));
        // F_x = m w^2 e^{i phi}, F_y = -i m w^2 e^{i phi}.
        f[(ix, 0)] += m * c;
        f[(n + ix, 0)] += m * s;
        f[(iy, 0)] += m * s;
        f[(n + iy, 0)] -= m * c;
    }
    let x = a.partial_piv_lu().solve(&f);
    let q: Vec<C64> = (0..n).map(|i| C64::new(x[(i, 0)], x[(n + i, 0)])).collect();
    if q.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        Ok(q)
    } else {
        Err(AnalysisError::new(format!(
            "the linear unbalance response is singular at {speed} rad/s"
        )))
    }
}

/// Largest radius |U+| + |U-| of the ellipse with x, y amplitudes qx, qy.
pub fn ellipse_max_radius(qx: C64, qy: C64) -> f64 {
    let i = C64::new(0.0, 1.0);
    let fwd = qx.add(i.mul(qy)).scale(0.5);
    let bwd = qx.conj().add(i.mul(qy.conj())).scale(0.5);
    fwd.abs() + bwd.abs()
}

/// Dynamic force amplitude on the housing of a film with coefficients K, C moving by (qx, qy).
fn film_force_amplitude(k: [[f64; 2]; 2], c: [[f64; 2]; 2], w: f64, q: [C64; 2]) -> f64 {
    let f = |row: usize| {
        (0..2).fold(C64::default(), |acc, col| {
            acc.add(C64::new(k[row][col], w * c[row][col]).mul(q[col]))
        })
    };
    ellipse_max_radius(f(0), f(1))
}

/// The linear response of `model` at `speed` about `eq`.
fn linear_point(
    rotor: &Rotor,
    model: &RotorModel,
    eq: &RotorEquilibrium,
    speed: f64,
    scale: f64,
) -> Result<(LinearPoint, Vec<f64>), AnalysisError> {
    let sys = linear_system_at_equilibrium(rotor, model, eq)?;
    let q = linear_unbalance_amplitudes(&sys, rotor, speed, scale)?;
    let at = |s: usize| ellipse_max_radius(q[rotor.dof(s, Dof::X)], q[rotor.dof(s, Dof::Y)]);
    let probes = rotor
        .probes
        .iter()
        .map(|p| {
            let (qx, qy) = (
                q[rotor.dof(p.station, Dof::X)],
                q[rotor.dof(p.station, Dof::Y)],
            );
            let i = C64::new(0.0, 1.0);
            let fwd = qx.add(i.mul(qy)).scale(0.5);
            orbit(
                &p.name,
                rotor.station_z[p.station],
                at(p.station),
                fwd.arg(),
            )
        })
        .collect();
    let mut bearings = vec![];
    for (sb, be) in rotor.bearings.iter().zip(&eq.bearings) {
        let journal = [
            q[rotor.dof(sb.station, Dof::X)],
            q[rotor.dof(sb.station, Dof::Y)],
        ];
        let force = match be.kind {
            SupportKind::FloatingBush => {
                let body = ring_body(&sb.name);
                let (Some(rx), Some(ry)) = (
                    sys.find_dof(&body, sb.station, Dof::X),
                    sys.find_dof(&body, sb.station, Dof::Y),
                ) else {
                    return Err(AnalysisError::new(format!(
                        "bearing '{}': the linear system has no ring DOFs",
                        sb.name
                    )));
                };
                let o = be.outer.ok_or_else(|| {
                    AnalysisError::new(format!("bearing '{}': no outer film", sb.name))
                })?;
                film_force_amplitude(o.stiffness, o.damping, speed, [q[rx], q[ry]])
            }
            SupportKind::PlainJournal | SupportKind::SeizedBush => {
                let f = be
                    .inner
                    .ok_or_else(|| AnalysisError::new(format!("bearing '{}': no film", sb.name)))?;
                film_force_amplitude(f.stiffness, f.damping, speed, journal)
            }
            SupportKind::Linear => {
                let (Some(k), Some(c)) = (be.linear_stiffness, be.linear_damping) else {
                    return Err(AnalysisError::new(format!(
                        "bearing '{}': no coefficients",
                        sb.name
                    )));
                };
                film_force_amplitude(k, c, speed, journal)
            }
        };
        bearings.push(LinearBearingResponse {
            name: sb.name.clone(),
            transmitted_force: force,
        });
    }
    let shape = (0..rotor.n_stations()).map(at).collect();
    Ok((LinearPoint { probes, bearings }, shape))
}

/// Linear-response machinery of a sweep: the equilibrium of the previous speed is the start of
/// the next.
struct LinearSweep<'a> {
    rotor: &'a Rotor,
    model: &'a RotorModel,
    opts: EquilibriumOptions,
    scale: f64,
    previous: Option<RotorEquilibrium>,
    condensation: Option<StaticCondensation>,
}

impl LinearSweep<'_> {
    fn at(&mut self, speed: f64) -> Result<(LinearPoint, Vec<f64>), AnalysisError> {
        let eq = static_equilibrium_condensed(
            self.rotor,
            self.model,
            speed,
            &self.opts,
            self.previous.as_ref(),
            self.condensation.as_ref(),
        )?;
        let out = linear_point(self.rotor, self.model, &eq, speed, self.scale);
        self.previous = Some(eq);
        out
    }
}

/// Nonlinear (harmonic balance) and linear synchronous unbalance response of `model` at every
/// speed of `speeds` [rad/s, > 0], continued along the list.
pub fn unbalance_response(
    model: &RotorModel,
    speeds: &[f64],
    opts: &UnbalanceResponseOptions,
) -> Result<UnbalanceResponse, AnalysisError> {
    if speeds.is_empty() {
        return Err(AnalysisError::new(
            "speeds: expected at least one speed".into(),
        ));
    }
    if let Some(&w) = speeds.iter().find(|w| !(w.is_finite() && **w > 0.0)) {
        return Err(AnalysisError::new(format!(
            "speed = {w} rad/s is out of range: expected > 0 for fluid-film bearings"
        )));
    }
    if let ShapeAt::Speed(w) = opts.shape {
        if !(w.is_finite() && w > 0.0) {
            return Err(AnalysisError::new(format!(
                "shape_speed = {w} rad/s is out of range: expected > 0"
            )));
        }
    }
    let hb = HarmonicBalance::new(model, opts)?;
    let gravity = match opts.linear {
        LinearReference::Centred => 0.0,
        _ => opts.gravity,
    };
    let mut linear = LinearSweep {
        rotor: &hb.rotor,
        model,
        opts: EquilibriumOptions {
            gravity,
            film: opts.film,
            ..Default::default()
        },
        scale: opts.unbalance_scale,
        previous: None,
        condensation: StaticCondensation::new(&hb.rotor),
    };
    let mut points = Vec::with_capacity(speeds.len());
    let mut solutions: Vec<HarmonicSolution> = Vec::with_capacity(speeds.len());
    let mut last_good: Option<HarmonicSolution> = None;
    for &w in speeds {
        let mut sol = hb.solve(w, hb.start(last_good.as_ref(), w))?;
        if sol.status == SolveStatus::NoConvergence && last_good.is_some() {
            // Retry from the centred rotor (the first step is the centred linear response).
            let retry = hb.solve(w, hb.start(None, w))?;
            if retry.status != SolveStatus::NoConvergence {
                sol = retry;
            }
        }
        if sol.status != SolveStatus::NoConvergence {
            last_good = Some(sol.clone());
        }
        let good = sol.status == SolveStatus::Converged;
        let nonlinear = NonlinearPoint {
            status: sol.status,
            iterations: sol.iterations,
            residual: sol.residual,
            probes: if good { hb.probe_orbits(&sol) } else { vec![] },
            bearings: if good {
                hb.bearing_orbits(&sol)
            } else {
                vec![]
            },
        };
        let (lin, linear_error) = match opts.linear {
            LinearReference::Off => (None, None),
            _ => match linear.at(w) {
                Ok(p) => (Some(p.0), None),
                Err(e) => (None, Some(e.message)),
            },
        };
        points.push(UnbalanceResponsePoint {
            speed_rad_s: w,
            speed_rpm: w * 30.0 / std::f64::consts::PI,
            nonlinear,
            linear: lin,
            linear_error,
        });
        solutions.push(sol);
    }
    let shape_speed = match opts.shape {
        ShapeAt::None => None,
        ShapeAt::Speed(w) => Some(w),
        ShapeAt::LargestResponse => points
            .iter()
            .filter(|p| !p.nonlinear.probes.is_empty())
            .map(|p| {
                let pp = p.nonlinear.probes.iter().map(|o| o.pp).fold(0.0, f64::max);
                (p.speed_rad_s, pp)
            })
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(w, _)| w),
    };
    let shape = match shape_speed {
        None => None,
        Some(w) => {
            // Continue from the nearest sweep speed that converged.
            let nearest = solutions
                .iter()
                .filter(|s| s.status != SolveStatus::NoConvergence)
                .min_by(|a, b| (a.speed - w).abs().total_cmp(&(b.speed - w).abs()));
            let mut sol = hb.solve(w, hb.start(nearest, w))?;
            if sol.status == SolveStatus::NoConvergence {
                sol = hb.solve(w, hb.start(None, w))?;
            }
            let good = sol.status == SolveStatus::Converged;
            let orbits = hb.station_orbits(&sol);
            let linear_radius = match opts.linear {
                LinearReference::Off => vec![],
                _ => {
                    linear.previous = None;
                    linear.at(w).map(|p| p.1).unwrap_or_default()
                }
            };
            Some(DeflectedShape {
                speed_rad_s: w,
                status: sol.status,
                station_z: hb.rotor.station_z.clone(),
                radius: if good {
                    orbits.iter().map(|c| c.abs()).collect()
                } else {
                    vec![]
                },
                phase: if good {
                    orbits.iter().map(|c| c.arg()).collect()
                } else {
                    vec![]
                },
                linear_radius,
            })
        }
    };
    Ok(UnbalanceResponse {
        points,
        shape,
        linear_reference: opts.linear,
        unbalance_scale: opts.unbalance_scale,
        nonlinear_gravity: 0.0,
        linear_gravity: gravity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::reference_model;

    /// The y and alpha rows of (K - w^2 M + i w^2 G) T V are -i and +i times the x and beta rows
    /// for any V: the axisymmetry that makes the x/beta rows a complete system.
    #[test]
    fn circular_orbit_rows_are_consistent() {
        let model = reference_model();
        let hb = HarmonicBalance::new(&model, &UnbalanceResponseOptions::default()).unwrap();
        let rotor = &hb.rotor;
        let nd = rotor.n_dof();
        let w: f64 = 9000.0;
        let v: Vec<C64> = (0..hb.n_c)
            .map(|i| C64::new((i as f64 * 0.7).sin(), (i as f64 * 1.3).cos()))
            .collect();
        let t = |col: usize| -> C64 {
            let st = col / 4;
            match col % 4 {
                0 => v[2 * st],
                1 => C64::new(0.0, -1.0).mul(v[2 * st]),
                2 => C64::new(0.0, 1.0).mul(v[2 * st + 1]),
                _ => v[2 * st + 1],
            }
        };
        let q: Vec<C64> = (0..nd).map(t).collect();
        let row = |r: usize| -> C64 {
            (0..nd).fold(C64::default(), |acc, c| {
                let z = C64::new(
                    hb.stiffness[(r, c)] - w * w * hb.mass[(r, c)],
                    w * w * rotor.gyroscopic[(r, c)],
                );
                acc.add(z.mul(q[c]))
            })
        };
        let mut size = 0.0_f64;
        let mut worst = 0.0_f64;
        for s in 0..rotor.n_stations() {
            let (x, y, a, b) = (row(4 * s), row(4 * s + 1), row(4 * s + 2), row(4 * s + 3));
            let ey = y.add(C64::new(0.0, -1.0).mul(x).scale(-1.0)).abs();
            let ea = a.add(C64::new(0.0, 1.0).mul(b).scale(-1.0)).abs();
            worst = worst.max(ey).max(ea);
            size = size.max(x.abs()).max(b.abs());
        }
        assert!(worst <= 1e-9 * size, "worst {worst:e} of {size:e}");
    }

    fn torque_balance_model() -> RotorModel {
        let mut model = reference_model();
        for b in &mut model.bearings {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                fb.ring_speed = RingSpeed::TorqueBalance;
            }
        }
        model
    }

    /// The analytic Jacobian (films through the whirl chain rule, ring translations, ring spins)
    /// equals central differences of the residual at a converged large-orbit point.
    #[test]
    fn jacobian_matches_finite_differences() {
        let model = torque_balance_model();
        let hb = HarmonicBalance::new(&model, &UnbalanceResponseOptions::default()).unwrap();
        let w = 90000.0 * std::f64::consts::PI / 30.0;
        let sol = hb.solve(w, hb.start(None, w)).unwrap();
        assert_eq!(sol.status, SolveStatus::Converged);
        let zc = hb.shaft_matrix(w);
        let n = hb.n;
        let mut jac = Vec::new();
        hb.residual(&sol.unknowns, w, &zc, Some(&mut jac));
        let mut worst = 0.0_f64;
        for c in 0..n {
            let h = if c >= 2 * hb.n_c
                && hb
                    .supports
                    .iter()
                    .any(|s| matches!(s.element, Element::Bush { spin: Some(i), .. } if i == c))
            {
                1e-6 * w
            } else {
                1e-6 * sol.unknowns[c].abs().max(1e-9)
            };
            let mut up = sol.unknowns.clone();
            let mut dn = sol.unknowns.clone();
            up[c] += h;
            dn[c] -= h;
            let ru = hb.residual(&up, w, &zc, None);
            let rd = hb.residual(&dn, w, &zc, None);
            let col_size = (0..n).map(|r| jac[r * n + c].abs()).fold(1e-300, f64::max);
            for r in 0..n {
                let fd = (ru[r] - rd[r]) / (2.0 * h);
                worst = worst.max((fd - jac[r * n + c]).abs() / col_size);
            }
        }
        assert!(
            worst < 1e-5,
            "worst column-relative Jacobian error {worst:e}"
        );
    }

    /// Small orbits: the torque-balance ring speed tends to the concentric ratio (physics.md B3),
    /// and the Newton converges in a few steps (a wrong spin Jacobian would need many).
    #[test]
    fn torque_balance_tends_to_the_concentric_ratio() {
        let model = torque_balance_model();
        let opts = UnbalanceResponseOptions {
            unbalance_scale: 1e-4,
            ..Default::default()
        };
        let hb = HarmonicBalance::new(&model, &opts).unwrap();
        let w = 60000.0 * std::f64::consts::PI / 30.0;
        let sol = hb.solve(w, hb.start(None, w)).unwrap();
        assert_eq!(sol.status, SolveStatus::Converged);
        assert!(sol.iterations <= 5, "{} iterations", sol.iterations);
        for (s, b) in hb.supports.iter().zip(hb.bearing_orbits(&sol)) {
            let Element::Bush { bush, .. } = &s.element else {
                panic!("not a bush")
            };
            let ratio = b.ring_speed_ratio.unwrap();
            let concentric = bush.concentric_ring_speed_ratio();
            assert!(
                (ratio - concentric).abs() < 1e-4 * concentric,
                "{ratio} vs {concentric}"
            );
        }
    }
}
