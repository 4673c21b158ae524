//! Static equilibrium of the whole FE rotor on its bearings at a speed (physics.md C.2): the
//! shaft's static deflection under gravity, every journal and ring position in its films and, in
//! torque-balance mode, the ring speeds, solved together by damped Newton with the analytic film
//! Jacobians. The result carries each film's linearised coefficients at that point (C.1, C.3).
//!
//! Unknowns: the FE displacements q (all DOFs), the (x, y) of every free ring, and the spin of
//! every ring in torque-balance mode. Residuals: (K + K_alford) q - f_gravity - sum E^T F_journal,
//! the net force on each ring (films + weight), and the net ring torque (B2).

//!
//! Files: `problem` (unknowns, residual, Jacobian and the damped Newton), `start` (the starting
//! point), `condensation` (the rotor condensed onto its journals), `report` (the result with each
//! film's coefficients).

mod condensation;
mod problem;
mod report;
mod start;

use serde::Serialize;

pub use crate::system::assembly::SupportKind;
pub use condensation::StaticCondensation;

use super::AnalysisError;
use crate::bearing::FilmOptions;
use crate::fe::Rotor;
use crate::model::RotorModel;
use crate::system::Assembly;
use problem::Problem;

/// Settings of the static solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumOptions {
    /// Gravity along -y [m/s^2].
    pub gravity: f64,
    pub film: FilmOptions,
    /// Newton iterations before giving up.
    pub max_iterations: usize,
    /// Converged when every residual, relative to the rotor weight (forces), weight x rotor
    /// length (moments) or the centred drag torque (ring torques), is below this.
    pub tolerance: f64,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        EquilibriumOptions {
            gravity: 9.80665,
            film: FilmOptions::default(),
            max_iterations: 100,
            tolerance: 1e-10,
        }
    }
}

/// One film at the static point: inner member relative to the outer member.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FilmState {
    pub eccentricity_ratio: f64,
    /// Angle from the load the inner member puts on the film to its line of centres, positive in
    /// the sense of the mean film spin [rad].
    pub attitude_angle: f64,
    /// Inner-member centre relative to the outer member [m].
    pub position: [f64; 2],
    pub min_film_thickness: f64,
    /// Film force on the inner member [N].
    pub force: [f64; 2],
    /// Dissipated power [W].
    pub friction_power: f64,
    /// F = -K d - C d' for a small relative motion d about the static point [N/m], [N s/m].
    pub stiffness: [[f64; 2]; 2],
    pub damping: [[f64; 2]; 2],
    /// Pressure evaluated at the eccentricity clamp or metal contact active: the point is beyond
    /// the film model's range.
    pub beyond_film_range: bool,
}

/// One bearing at the static point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingEquilibrium {
    pub name: String,
    pub station: usize,
    pub kind: SupportKind,
    /// Journal centre relative to the housing [m].
    pub journal: [f64; 2],
    /// Ring centre relative to the housing [m] (free floating bush only).
    pub ring: Option<[f64; 2]>,
    /// Ring spin [rad/s] and its ratio to the shaft speed (free floating bush only).
    pub ring_speed: Option<f64>,
    pub ring_speed_ratio: Option<f64>,
    /// Static load the journal puts on the bearing (minus the film force on the journal) [N].
    pub load: [f64; 2],
    /// Force the housing receives [N].
    pub housing_force: [f64; 2],
    /// Journal-to-ring film (free bush) or the only film (plain, seized).
    pub inner: Option<FilmState>,
    /// Ring-to-housing film (free bush only).
    pub outer: Option<FilmState>,
    /// Coefficients of a linear bearing at the speed.
    pub linear_stiffness: Option<[[f64; 2]; 2]>,
    pub linear_damping: Option<[[f64; 2]; 2]>,
    /// Sum of the films' dissipation [W].
    pub friction_power: f64,
}

/// The rotor at its static point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RotorEquilibrium {
    pub speed_rad_s: f64,
    pub gravity: f64,
    /// Axial position of every shaft station [m].
    pub station_z: Vec<f64>,
    /// Static FE displacement of every DOF (4 per station: x, y, alpha, beta) [m, rad].
    pub displacement: Vec<f64>,
    pub bearings: Vec<BearingEquilibrium>,
    pub total_friction_power: f64,
    pub iterations: usize,
    /// Largest scaled residual at the solution.
    pub residual: f64,
}

impl RotorEquilibrium {
    /// Static (x, y) of the shaft at `station`.
    pub fn shaft_position(&self, station: usize) -> Option<[f64; 2]> {
        let i = 4 * station;
        Some([*self.displacement.get(i)?, *self.displacement.get(i + 1)?])
    }
}

/// Static equilibrium of `rotor` (assembled from `model`) on its bearings at `speed` [rad/s].
pub fn static_equilibrium(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
    opts: &EquilibriumOptions,
) -> Result<RotorEquilibrium, AnalysisError> {
    static_equilibrium_from(rotor, model, speed, opts, None)
}

/// As [`static_equilibrium`], starting Newton from `start` (e.g. the previous speed of a sweep) when
/// it belongs to the same model and lies inside the films; otherwise from the load split.
pub fn static_equilibrium_from(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
    opts: &EquilibriumOptions,
    start: Option<&RotorEquilibrium>,
) -> Result<RotorEquilibrium, AnalysisError> {
    static_equilibrium_condensed(rotor, model, speed, opts, start, None)
}

/// As [`static_equilibrium_from`] with the rotor's journal condensation factorised beforehand
/// (speed sweeps); None factorises it here.
pub fn static_equilibrium_condensed(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
    opts: &EquilibriumOptions,
    start: Option<&RotorEquilibrium>,
    condensation: Option<&StaticCondensation>,
) -> Result<RotorEquilibrium, AnalysisError> {
    let assembly = Assembly::new(model, rotor)?;
    static_equilibrium_of(rotor, &assembly, speed, opts, start, condensation)
}

/// The static equilibrium of the machine `assembly` on `rotor` at `speed` [rad/s], from `start`
/// and with `condensation` as in [`static_equilibrium_condensed`].
pub fn static_equilibrium_of(
    rotor: &Rotor,
    assembly: &Assembly,
    speed: f64,
    opts: &EquilibriumOptions,
    start: Option<&RotorEquilibrium>,
    condensation: Option<&StaticCondensation>,
) -> Result<RotorEquilibrium, AnalysisError> {
    let p = Problem::new(rotor, assembly, speed, opts)?;
    let (u, iterations, residual) = p.solve(opts, start, condensation)?;
    Ok(p.report(u, iterations, residual))
}
