//! The rotor-bearing system: FE rotor (optionally Craig-Bampton reduced) + nonlinear bearings +
//! unbalance + Alford cross-coupling + gravity, as a first-order ODE y' = f(t, y).
//!
//! State layout: [q_r (n_r), q_r' (n_r), per floating bush: ring x, y, x', y' (and ring spin in
//! torque-balance mode), rotor angle theta]. With `quasi_static_ring` the ring velocity is solved
//! from the film force balance at every evaluation and the x', y' slots stay zero. The shaft
//! speed Omega(t) = omega + omega_dot (t - t0) is an input set by the caller.
//!
//! Files: `assembly` (the machine, shared with the analyses), `build` (the reduced matrices and
//! state layout), `rhs` (f(t, y) and the bearing forces), `ring_newton` (the quasi-static ring),
//! `jacobian` and `iteration_matrix` (the implicit integrators' matrices), `state` (speed,
//! initial and static states, error scales), `viscosity` (oil viscosity scaling), `reports`
//! (bearing, rub and probe outputs).

pub mod assembly;
mod build;
mod iteration_matrix;
mod jacobian;
pub mod reduction;
mod reports;
pub use reports::SpinLoss;
mod rhs;
mod ring_newton;
pub mod rub;
mod state;
mod viscosity;

pub use assembly::{Assembly, Support, SupportElement, SupportKind};

use crate::bearing::film::FilmOptions;

#[derive(Debug, Clone, PartialEq)]
pub struct SystemOptions {
    /// Gravity along -y [m/s^2].
    pub gravity: f64,
    /// Fixed-interface modes kept by the Craig-Bampton reduction; None = full-order FE model.
    pub modes: Option<usize>,
    pub film: FilmOptions,
    /// Massless floating rings: the ring velocity solves the inner/outer film force balance (plus
    /// the ring weight) instead of following Newton's law, which removes the stiff ring mode.
    /// Ring positions (and spins) stay states; the ring velocity slots of the state stay zero.
    pub quasi_static_ring: bool,
    /// Let the implicit integrator factor the dense reduced iteration matrix instead of solving
    /// it through the rotor-bearing structure (`iteration_matrix`): for comparisons only.
    pub dense_iteration_matrix: bool,
}

impl Default for SystemOptions {
    fn default() -> Self {
        SystemOptions {
            gravity: 9.80665,
            modes: Some(DEFAULT_MODES),
            film: FilmOptions::default(),
            quasi_static_ring: false,
            dense_iteration_matrix: false,
        }
    }
}

/// Fixed-interface modes kept by default (the reference turbo's 12th is far above 10x top speed).
pub const DEFAULT_MODES: usize = 12;

/// Longest error-controlled implicit step with a dynamic floating ring [s]. Longer steps pass
/// the Rosenbrock-W error estimate while their ring-velocity error biases the whirl orbit, and
/// through the inner film's eccentricity the ring spin: on a rigid rotor whose inner film whirls
/// at e = 0.9, 100 us steps left the ring speed 17 % low after 40 % rejected steps, 50 us steps
/// 7 % low; 35 us steps hold every regime-matrix figure within 0.1 % with no rejection
/// (tests/regime_accuracy.rs). The reference turbo's steps are shorter anyway.
pub const FLOATING_RING_MAX_STEP: f64 = 35e-6;

/// Error of the system layer: the model cannot be assembled into a system, an argument is out of
/// range, or the right-hand side cannot be evaluated at a state.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SystemError {
    /// The FE rotor cannot be assembled.
    #[error("{0}")]
    Rotor(#[from] crate::fe::FeError),
    /// A bearing's data are invalid.
    #[error("bearing '{name}': {source}")]
    Bearing {
        name: String,
        #[source]
        source: crate::bearing::BearingError,
    },
    /// The component-mode reduction failed.
    #[error("{0}")]
    Reduction(#[from] reduction::ReductionError),
    /// The model does not make a system (no bearings, two bearings at one station...).
    #[error("{0}")]
    Model(String),
    /// An argument is out of its allowed range.
    #[error("{0}")]
    InvalidInput(String),
    /// f(t, y) cannot be evaluated at this state (kept allocation-free: it ends integrator steps).
    #[error("{0}")]
    Evaluation(&'static str),
}

/// How a free ring spins.
#[derive(Debug, Clone, Copy)]
enum RingSpin {
    Ratio(f64),
    /// Ring spin is the state at this offset.
    State(usize),
}

#[derive(Debug, Clone)]
struct BearingSlot {
    name: String,
    /// Positions of the journal x and y inside q_r.
    jx: usize,
    jy: usize,
    /// Ring offsets into the state (`SupportElement::FloatingBush`).
    element: SupportElement,
    /// The free ring's spin (Ratio(1) without a ring).
    spin: RingSpin,
    /// A linear bearing's coefficients at the current speed (`set_speed`).
    linear_k: [[f64; 2]; 2],
    linear_c: [[f64; 2]; 2],
    /// Film viscosities as built, [inner, outer] (a plain film is "inner", a seized bush's film
    /// "outer"): `set_viscosity_scales` scales from these.
    base_viscosity: [f64; 2],
    /// A seized floating bush (its Plain film is the outer one).
    seized_bush: bool,
}

/// An Alford coupling as the right-hand side applies it: a point force at its station,
/// F = k(Omega) [-(y - y_ref), x - x_ref] (F = -K (q - q_ref), K = [[0, k], [-k, 0]]). Its
/// columns are in `load_cols` after the unbalances'.
#[derive(Debug, Clone)]
struct AlfordSlot {
    law: crate::model::AlfordLaw,
    /// Rows of T giving the physical x and y at the station.
    row_x: Vec<f64>,
    row_y: Vec<f64>,
    /// M_r^-1 T^T e_x and e_y at the station.
    col_x: Vec<f64>,
    col_y: Vec<f64>,
    /// FE station index.
    station: usize,
    /// The station displacement (x, y) the coupling acts about [m]: zero when it acts on the
    /// static offset, else the static equilibrium's (`set_alford_reference`).
    reference: [f64; 2],
    acts_on_static_offset: bool,
}

impl AlfordSlot {
    /// The force on the rotor at reduced coordinates q and speed omega.
    #[inline]
    fn force(&self, q: &[f64], omega: f64) -> [f64; 2] {
        let k = self.law.stiffness(omega);
        let (mut x, mut y) = (-self.reference[0], -self.reference[1]);
        for ((qc, rx), ry) in q.iter().zip(&self.row_x).zip(&self.row_y) {
            x += rx * qc;
            y += ry * qc;
        }
        [-k * y, k * x]
    }
}

#[derive(Debug, Clone)]
struct UnbalanceSlot {
    /// M_r^-1 T^T e_x and e_y at the unbalance station.
    col_x: Vec<f64>,
    col_y: Vec<f64>,
    magnitude: f64,
    /// sin and cos of the phase angle.
    phase_sin_cos: (f64, f64),
}

impl UnbalanceSlot {
    /// sin and cos of theta + phase from those of the rotor angle theta.
    #[inline(always)]
    fn angle(&self, (s0, c0): (f64, f64)) -> (f64, f64) {
        let (sp, cp) = self.phase_sin_cos;
        (s0 * cp + c0 * sp, c0 * cp - s0 * sp)
    }
}

/// A rotor-to-housing rub at a station.
#[derive(Debug, Clone)]
struct RubSlot {
    /// Rows of T giving the physical x and y at the station.
    row_x: Vec<f64>,
    row_y: Vec<f64>,
    /// The same rows interleaved, [x_0, y_0, x_1, y_1, ...]: both dots in one pass.
    rows_xy: Vec<f64>,
    /// M_r^-1 T^T e_x and e_y at the station.
    col_x: Vec<f64>,
    col_y: Vec<f64>,
    contact: rub::RubContact,
}

/// What one rub does at a state (for outputs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RubReport {
    /// Contact force on the rotor [N].
    pub force: [f64; 2],
    pub penetration: f64,
    pub friction_power: f64,
    /// Friction torque the rub puts on the spinning rotor, as a loss (>= 0 for positive spin)
    /// [N m].
    pub friction_torque: f64,
}

/// What one bearing does at a state (for outputs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BearingReport {
    pub ring_speed: f64,
    pub inner_eccentricity: f64,
    pub outer_eccentricity: f64,
    pub inner_min_film: f64,
    pub outer_min_film: f64,
    /// Force on the housing [N].
    pub housing_force: [f64; 2],
    /// Force on the journal [N].
    pub journal_force: [f64; 2],
    pub friction_power: f64,
    /// Drag torque of the films on the shaft (about +z; negative for positive spin) [N m].
    pub shaft_torque: f64,
    pub in_contact: bool,
}

#[derive(Debug, Clone)]
pub struct RotorBearingSystem {
    nr: usize,
    n_state: usize,
    /// FE DOFs of the unreduced rotor.
    n_fe: usize,
    /// Row-major n_r x n_fe map of a static FE displacement onto the reduced coordinates
    /// (`state_at_rest`).
    static_fit: Vec<f64>,
    /// Row-major n_r x n_r: M^-1 K (the shaft; Alford is in `alford`) and M^-1 G.
    a_k: Vec<f64>,
    a_g: Vec<f64>,
    /// The same, column-major (the right-hand side's column sweeps).
    a_k_cols: Vec<f64>,
    a_g_cols: Vec<f64>,
    /// M^-1 f_gravity.
    a_grav: Vec<f64>,
    /// Column b of M^-1 for each boundary entry b (row-major by boundary index).
    boundary_cols: Vec<Vec<f64>>,
    bearings: Vec<BearingSlot>,
    unbalances: Vec<UnbalanceSlot>,
    alford: Vec<AlfordSlot>,
    rubs: Vec<RubSlot>,
    /// Rows of T giving the physical x and y of every probe.
    probe_rows: Vec<(Vec<f64>, Vec<f64>)>,
    theta: usize,
    /// Polar moment of inertia of the rotor [kg m^2] (`Rotor::polar_moment`).
    polar_moment: f64,
    gravity: f64,
    film_options: FilmOptions,
    omega: f64,
    omega_dot: f64,
    t0: f64,
    acc: Vec<f64>,
    /// Scratch of the right-hand side: Omega q' + Omega' q, the gyroscopic columns' weights.
    gyro_rate: Vec<f64>,
    /// The load columns of the right-hand side in one column-major block: the journals'
    /// (x, y of each bearing, as `boundary_cols`) then the unbalances' (x, y of each), so that
    /// all bearing and unbalance forces enter in one sweep. `load_weights` is its scratch.
    load_cols: Vec<f64>,
    load_weights: Vec<f64>,
    /// Bearing Jacobians evaluated alongside a right-hand side (`rhs_preparing_jacobian`).
    prepared: PreparedJacobian,
    quasi_static_ring: bool,
    dense_iteration_matrix: bool,
    /// Quasi-static ring: last ring velocity (x, y) per bearing, the Newton warm start.
    ring_guess: Vec<[f64; 2]>,
    /// `pair_starts[b]`: bearings b and b + 1 are floating bushes with dynamic rings, whose
    /// four films the right-hand side evaluates at once (four SIMD lanes).
    pair_starts: Vec<bool>,
    pub mode_frequencies: Vec<f64>,
    /// Structured Rosenbrock iteration matrix (`iteration_matrix`).
    iteration: iteration_matrix::IterationMatrix,
}

/// The bearings' local Jacobians (`bearing_local_jacobian`) and reports at one (Omega, y),
/// evaluated with the films of a right-hand side, for the next `structured_jacobian` and the
/// outputs at that point. They are bit for bit what a separate evaluation gives, so using them
/// changes no result.
#[derive(Debug, Clone)]
struct PreparedJacobian {
    valid: bool,
    omega: f64,
    y: Vec<f64>,
    local: Vec<[[f64; 9]; 6]>,
    /// The bearing reports of the same evaluation (the outputs at a landing point reuse them).
    reports: Vec<BearingReport>,
    /// sin and cos of the rotor angle there (the unbalance column of J).
    theta_sin_cos: (f64, f64),
    /// Whether a rub was in contact there.
    rub_contact: bool,
}

impl PreparedJacobian {
    /// The local Jacobians if they were evaluated at exactly (omega, y).
    fn at(&self, omega: f64, y: &[f64]) -> Option<&[[[f64; 9]; 6]]> {
        let same = self.valid
            && self.omega.to_bits() == omega.to_bits()
            && self
                .y
                .iter()
                .zip(y)
                .all(|(a, b)| a.to_bits() == b.to_bits());
        same.then_some(&self.local[..])
    }
}

impl RotorBearingSystem {
    pub fn state_len(&self) -> usize {
        self.n_state
    }
    pub fn reduced_dofs(&self) -> usize {
        self.nr
    }
    /// Polar moment of inertia of the rotor about its axis [kg m^2]: shaft and disks at full
    /// value, independent of the disks' gyroscopic factor (`Rotor::polar_moment`).
    pub fn polar_moment(&self) -> f64 {
        self.polar_moment
    }
    pub fn bearing_names(&self) -> Vec<String> {
        self.bearings.iter().map(|b| b.name.clone()).collect()
    }
}
