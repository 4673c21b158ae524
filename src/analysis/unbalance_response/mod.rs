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

//!
//! Files: `harmonic_balance` (the nonlinear model), `linear_response` (the linear model),
//! `complex` (complex arithmetic); here the options, the results and the speed sweep.

mod complex;
mod harmonic_balance;
mod linear_response;
#[cfg(test)]
mod tests;

use serde::Serialize;

pub use complex::C64;
pub use harmonic_balance::{HarmonicBalance, HarmonicSolution};
pub use linear_response::{ellipse_max_radius, linear_unbalance_amplitudes};

use super::equilibrium::{EquilibriumOptions, StaticCondensation};
use super::AnalysisError;
use crate::bearing::FilmOptions;
use crate::fe::Rotor;
use crate::model::RotorModel;
use crate::system::Assembly;
use linear_response::LinearSweep;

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
    let rotor = Rotor::assemble(model)?;
    let assembly = Assembly::new(model, &rotor)?;
    let hb = HarmonicBalance::from_assembly(rotor, &assembly, opts)?;
    let gravity = match opts.linear {
        LinearReference::Centred => 0.0,
        _ => opts.gravity,
    };
    let mut linear = LinearSweep {
        rotor: &hb.rotor,
        assembly: &assembly,
        opts: EquilibriumOptions {
            gravity,
            film: opts.film,
            ..Default::default()
        },
        scale: opts.unbalance_scale,
        previous: None,
        condensation: StaticCondensation::new(&hb.rotor, &assembly, 0.0),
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
                Err(e) => (None, Some(e.to_string())),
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
