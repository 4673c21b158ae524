//! The rotor-bearing system: FE rotor (optionally Craig-Bampton reduced) + nonlinear bearings +
//! unbalance + Alford cross-coupling + gravity, as a first-order ODE y' = f(t, y).
//!
//! State layout: [q_r (n_r), q_r' (n_r), per floating bush: ring x, y, x', y' (and ring spin in
//! torque-balance mode), rotor angle theta]. With `quasi_static_ring` the ring velocity is solved
//! from the film force balance at every evaluation and the x', y' slots stay zero. The shaft speed Omega(t) = omega + omega_dot (t - t0)
//! is an input set by the caller.

mod iteration_matrix;
mod jacobian;
pub mod reduction;
pub mod rub;

use crate::bearing::film::{Film, FilmKinematics, FilmOptions};
use crate::bearing::floating_bush::{BodyState, BushResponse, FloatingBushBearing};
use crate::bearing::linear::LinearTable;
use crate::fe::{Dof, Rotor};
use crate::matvec::add_scaled_columns;
use crate::model::{BearingKind, RingSpeed, RotorModel};
use crate::transient::integrator::StateKind;
use faer::Mat;
use reduction::Reduction;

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

#[derive(Debug, Clone, PartialEq)]
pub struct SystemError(pub String);

impl std::fmt::Display for SystemError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for SystemError {}

#[derive(Debug, Clone)]
enum BearingElement {
    /// Ring free: inner film journal-ring, outer film ring-housing. `ring` = state offset.
    FloatingBush {
        bush: FloatingBushBearing,
        ring: usize,
        spin: RingSpin,
    },
    /// Plain film between journal and housing (also a seized floating bush).
    Plain { film: Film },
    Linear {
        table: LinearTable,
        k: [[f64; 2]; 2],
        c: [[f64; 2]; 2],
    },
}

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
    element: BearingElement,
    /// Film viscosities as built, [inner, outer] (a plain film is "inner", a seized bush's film
    /// "outer"): `set_viscosity_scales` scales from these.
    base_viscosity: [f64; 2],
    /// A seized floating bush (its Plain film is the outer one).
    seized_bush: bool,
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
    /// Drag torque of the films on the shaft (about +z) [N m].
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
    /// Row-major n_r x n_r: M^-1 K (incl. Alford) and M^-1 G.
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
    rubs: Vec<RubSlot>,
    /// Rows of T giving the physical x and y of every probe.
    probe_rows: Vec<(Vec<f64>, Vec<f64>)>,
    theta: usize,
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

/// Newton iterations allowed for the quasi-static ring force balance.
const RING_NEWTON_MAX: usize = 30;
/// Residual of the ring force balance accepted, relative to the film force magnitudes.
const RING_NEWTON_RTOL: f64 = 1e-10;
/// Absolute floor of that residual [N] (centred rings carry almost no force).
const RING_NEWTON_ATOL: f64 = 1e-12;

/// The map q_r = F d of a static FE displacement d onto the reduced coordinates: boundary
/// coordinates take the boundary DOFs exactly (q_B = d_B), the other coordinates the M-weighted
/// least-squares fit of the remainder, q_I = (Phi^T M Phi)^-1 Phi^T M (d - Psi d_B), with Psi and
/// Phi the columns of T belonging to B and I. For T = I this is q = d.
fn static_fit(
    t: &Mat<f64>,
    mass: &Mat<f64>,
    boundary_dofs: &[usize],
    boundary_coords: &[usize],
) -> Result<Vec<f64>, SystemError> {
    let (n, nr) = (t.nrows(), t.ncols());
    let interior: Vec<usize> = (0..nr).filter(|c| !boundary_coords.contains(c)).collect();
    let mut fit = Mat::<f64>::zeros(nr, n);
    for (&c, &d) in boundary_coords.iter().zip(boundary_dofs) {
        fit[(c, d)] = 1.0;
    }
    if !interior.is_empty() {
        let phi = Mat::from_fn(n, interior.len(), |i, k| t[(i, interior[k])]);
        let mphi = mass * &phi;
        let gram = phi.transpose() * &mphi;
        let llt = gram.llt(faer::Side::Lower).map_err(|_| {
            SystemError("the reduced basis is not independent in the mass norm".into())
        })?;
        use faer::linalg::solvers::Solve;
        // G = (Phi^T M Phi)^-1 Phi^T M, then F_I = G (I - Psi S_B).
        let g = llt.solve(&mphi.transpose().to_owned());
        for (k, &c) in interior.iter().enumerate() {
            for j in 0..n {
                fit[(c, j)] = g[(k, j)];
            }
            for (&bc, &bd) in boundary_coords.iter().zip(boundary_dofs) {
                let g_psi: f64 = (0..n).map(|i| g[(k, i)] * t[(i, bc)]).sum();
                fit[(c, bd)] -= g_psi;
            }
        }
    }
    Ok(row_major(&fit))
}

fn row_major(m: &Mat<f64>) -> Vec<f64> {
    let mut v = Vec::with_capacity(m.nrows() * m.ncols());
    for r in 0..m.nrows() {
        for c in 0..m.ncols() {
            v.push(m[(r, c)]);
        }
    }
    v
}

impl RotorBearingSystem {
    pub fn new(model: &RotorModel, opts: &SystemOptions) -> Result<Self, SystemError> {
        let rotor = Rotor::assemble(model).map_err(|e| SystemError(e.to_string()))?;
        let n = rotor.n_dof();
        let mut mass = rotor.mass.clone();
        let mut stiffness = rotor.stiffness.clone();
        let gyro = rotor.gyroscopic.clone();
        if model.bearings.is_empty() {
            return Err(SystemError(format!(
                "model '{}' has no bearings: the rotor is unsupported",
                model.name
            )));
        }

        // Bearing stations become the boundary DOFs of the reduction.
        let mut boundary = vec![];
        let mut stations = vec![];
        for b in &model.bearings {
            let s = rotor.station_at(b.z).ok_or_else(|| {
                SystemError(format!(
                    "bearing '{}' at z = {} m is not at a station",
                    b.name, b.z
                ))
            })?;
            if stations.contains(&s) {
                return Err(SystemError(format!(
                    "bearing '{}' shares station {s} with another bearing",
                    b.name
                )));
            }
            stations.push(s);
            boundary.push(rotor.dof(s, Dof::X));
            boundary.push(rotor.dof(s, Dof::Y));
            // A seized ring moves with the journal: its mass joins the journal node.
            if let BearingKind::FloatingBush(fb) = &b.kind {
                if fb.seized {
                    for d in [Dof::X, Dof::Y] {
                        let i = rotor.dof(s, d);
                        mass[(i, i)] += fb.ring_mass;
                    }
                }
            }
        }
        // Alford cross-coupling K = [[0, k], [-k, 0]] joins the (non-symmetric) stiffness after
        // reduction; keep it apart so the reduction sees the symmetric shaft only.
        let mut alford = Mat::<f64>::zeros(n, n);
        for a in &model.alford {
            let s = rotor.station_at(a.z).ok_or_else(|| {
                SystemError(format!(
                    "Alford coupling at z = {} m is not at a station",
                    a.z
                ))
            })?;
            let (ix, iy) = (rotor.dof(s, Dof::X), rotor.dof(s, Dof::Y));
            alford[(ix, iy)] += a.k;
            alford[(iy, ix)] -= a.k;
        }
        // Rigid shaft + bearings: nothing else to do to K here (bearings are nonlinear forces).
        let _ = &mut stiffness;

        let translational: Vec<bool> = (0..n).map(|i| i % 4 < 2).collect();
        let red: Reduction = match opts.modes {
            Some(m) => {
                reduction::craig_bampton(&mass, &stiffness, &gyro, &boundary, m, &translational)
                    .map_err(|e| SystemError(e.to_string()))?
            }
            None => reduction::identity(&mass, &stiffness, &gyro, &boundary),
        };
        let nr = red.t.ncols();
        let t = &red.t;
        let static_fit = static_fit(t, &mass, &boundary, &red.boundary)?;
        let k_total = &red.stiffness + t.transpose() * &alford * t;
        let m_llt = red
            .mass
            .llt(faer::Side::Lower)
            .map_err(|_| SystemError("reduced mass matrix is not positive definite".into()))?;
        use faer::linalg::solvers::Solve;
        let a_k = m_llt.solve(&k_total);
        let a_g = m_llt.solve(&red.gyroscopic);
        // Gravity: f = -g M 1_y (consistent mass) in physical coordinates.
        let mut one_y = Mat::<f64>::zeros(n, 1);
        for s in 0..rotor.n_stations() {
            one_y[(rotor.dof(s, Dof::Y), 0)] = 1.0;
        }
        let f_grav = (&mass * &one_y) * (-opts.gravity);
        let a_grav = m_llt.solve(&(t.transpose() * &f_grav));
        // M_r^-1 T^T e for a unit load along physical DOF `dof`: how a force there accelerates
        // the reduced coordinates (bearing journals, unbalances, rubs).
        let load_column = |dof: usize| -> Vec<f64> {
            let e = Mat::<f64>::from_fn(nr, 1, |c, _| t[(dof, c)]);
            let sol = m_llt.solve(&e);
            (0..nr).map(|r| sol[(r, 0)]).collect()
        };
        let boundary_cols: Vec<Vec<f64>> = boundary.iter().map(|&d| load_column(d)).collect();

        let mut n_state = 2 * nr;
        let mut bearings = vec![];
        for (ib, b) in model.bearings.iter().enumerate() {
            let (jx, jy) = (red.boundary[2 * ib], red.boundary[2 * ib + 1]);
            let element = match &b.kind {
                BearingKind::FloatingBush(fb) => {
                    let bush = FloatingBushBearing::from_model(fb)
                        .map_err(|e| SystemError(format!("bearing '{}': {e}", b.name)))?;
                    if fb.seized {
                        // A seized ring turns the bush into a plain bearing with the outer film.
                        BearingElement::Plain { film: bush.outer }
                    } else {
                        let ring = n_state;
                        n_state += 4;
                        let spin = match fb.ring_speed {
                            RingSpeed::Ratio(r) => RingSpin::Ratio(r),
                            RingSpeed::TorqueBalance => {
                                n_state += 1;
                                RingSpin::State(ring + 4)
                            }
                        };
                        BearingElement::FloatingBush { bush, ring, spin }
                    }
                }
                BearingKind::PlainJournal(p) => BearingElement::Plain {
                    film: Film {
                        radius: p.diameter / 2.0,
                        length: p.length,
                        clearance: p.clearance,
                        viscosity: p.viscosity,
                    },
                },
                BearingKind::Linear(lb) => {
                    let table = LinearTable::from_model(lb)
                        .map_err(|e| SystemError(format!("bearing '{}': {e}", b.name)))?;
                    let co = table.coefficients_at(0.0);
                    BearingElement::Linear {
                        table,
                        k: co.k,
                        c: co.c,
                    }
                }
            };
            let base_viscosity = match &element {
                BearingElement::FloatingBush { bush, .. } => {
                    [bush.inner.viscosity, bush.outer.viscosity]
                }
                BearingElement::Plain { film } => [film.viscosity, film.viscosity],
                BearingElement::Linear { .. } => [0.0, 0.0],
            };
            let seized_bush = matches!(&b.kind, BearingKind::FloatingBush(fb) if fb.seized);
            bearings.push(BearingSlot {
                name: b.name.clone(),
                jx,
                jy,
                element,
                base_viscosity,
                seized_bush,
            });
        }
        let theta = n_state;
        n_state += 1;

        let t_row = |dof: usize| -> Vec<f64> { (0..nr).map(|c| t[(dof, c)]).collect() };
        let mut unbalances = vec![];
        for u in &model.unbalances {
            let s = rotor.station_at(u.z).ok_or_else(|| {
                SystemError(format!("unbalance at z = {} m is not at a station", u.z))
            })?;
            unbalances.push(UnbalanceSlot {
                col_x: load_column(rotor.dof(s, Dof::X)),
                col_y: load_column(rotor.dof(s, Dof::Y)),
                magnitude: u.magnitude,
                phase_sin_cos: u.phase.sin_cos(),
            });
        }
        let mut rubs = vec![];
        for rb in &model.rubs {
            let s = rotor.station_at(rb.z).ok_or_else(|| {
                SystemError(format!(
                    "rub '{}' at z = {} m is not at a station",
                    rb.name, rb.z
                ))
            })?;
            let (row_x, row_y) = (t_row(rotor.dof(s, Dof::X)), t_row(rotor.dof(s, Dof::Y)));
            let rows_xy = row_x
                .iter()
                .zip(&row_y)
                .flat_map(|(&a, &b)| [a, b])
                .collect();
            rubs.push(RubSlot {
                row_x,
                row_y,
                rows_xy,
                col_x: load_column(rotor.dof(s, Dof::X)),
                col_y: load_column(rotor.dof(s, Dof::Y)),
                contact: rub::RubContact {
                    clearance: rb.clearance,
                    radius: rb.radius,
                    stiffness: rb.contact_stiffness,
                    friction: rb.friction_coefficient,
                    regularisation_speed: opts.film.friction_regularisation_speed,
                },
            });
        }
        let mut probe_rows = vec![];
        for p in &model.probes {
            let s = rotor.station_at(p.z).ok_or_else(|| {
                SystemError(format!(
                    "probe '{}' at z = {} m is not at a station",
                    p.name, p.z
                ))
            })?;
            probe_rows.push((t_row(rotor.dof(s, Dof::X)), t_row(rotor.dof(s, Dof::Y))));
        }

        let load_cols: Vec<f64> = boundary_cols
            .iter()
            .flatten()
            .chain(
                unbalances
                    .iter()
                    .flat_map(|u| u.col_x.iter().chain(&u.col_y)),
            )
            .copied()
            .collect();
        let load_weights = vec![0.0; boundary_cols.len() + 2 * unbalances.len()];
        let mut sys = RotorBearingSystem {
            nr,
            n_state,
            n_fe: n,
            static_fit,
            a_k: row_major(&a_k),
            a_g: row_major(&a_g),
            a_k_cols: row_major(&a_k.transpose().to_owned()),
            a_g_cols: row_major(&a_g.transpose().to_owned()),
            a_grav: (0..nr).map(|r| a_grav[(r, 0)]).collect(),
            boundary_cols,
            bearings,
            unbalances,
            rubs,
            probe_rows,
            theta,
            gravity: opts.gravity,
            film_options: opts.film,
            omega: 0.0,
            omega_dot: 0.0,
            t0: 0.0,
            acc: vec![0.0; nr],
            gyro_rate: vec![0.0; nr],
            load_cols,
            load_weights,
            prepared: PreparedJacobian {
                valid: false,
                omega: 0.0,
                y: vec![0.0; n_state],
                local: vec![[[0.0; 9]; 6]; model.bearings.len()],
                reports: vec![BearingReport::default(); model.bearings.len()],
                theta_sin_cos: (0.0, 1.0),
                rub_contact: false,
            },
            quasi_static_ring: opts.quasi_static_ring,
            dense_iteration_matrix: opts.dense_iteration_matrix,
            ring_guess: vec![[0.0; 2]; model.bearings.len()],
            pair_starts: vec![false; model.bearings.len()],
            mode_frequencies: red.mode_frequencies.clone(),
            iteration: Default::default(),
        };
        sys.iteration = iteration_matrix::IterationMatrix::new(&sys);
        if !sys.quasi_static_ring {
            let bush = |b: &BearingSlot| matches!(b.element, BearingElement::FloatingBush { .. });
            let mut ib = 0;
            while ib + 1 < sys.bearings.len() {
                if bush(&sys.bearings[ib]) && bush(&sys.bearings[ib + 1]) {
                    sys.pair_starts[ib] = true;
                    ib += 2;
                } else {
                    ib += 1;
                }
            }
        }
        Ok(sys)
    }

    pub fn state_len(&self) -> usize {
        self.n_state
    }
    pub fn reduced_dofs(&self) -> usize {
        self.nr
    }
    pub fn bearing_names(&self) -> Vec<String> {
        self.bearings.iter().map(|b| b.name.clone()).collect()
    }

    /// Shaft speed from time t0 on: Omega(t) = omega + omega_dot (t - t0).
    pub fn set_speed(&mut self, omega: f64, omega_dot: f64, t0: f64) {
        // Re-anchoring a constant speed (every communication step does) changes nothing.
        let same = omega == self.omega
            && omega_dot == self.omega_dot
            && (omega_dot == 0.0 || t0 == self.t0);
        if !same {
            self.prepared.valid = false;
        }
        self.omega = omega;
        self.omega_dot = omega_dot;
        self.t0 = t0;
        for b in &mut self.bearings {
            if let BearingElement::Linear { table, k, c } = &mut b.element {
                let co = table.coefficients_at(omega);
                (*k, *c) = (co.k, co.c);
            }
        }
    }

    /// Film viscosities of bearing `i` from now on: the built (model) viscosities times `inner`
    /// and `outer` (a plain journal's film takes `inner`, a seized bush's film `outer`; linear
    /// bearings have no film). Forces and Jacobian read the film viscosity, so both follow.
    /// Scales must be finite and > 0. Allocates nothing.
    pub fn set_viscosity_scales(
        &mut self,
        i: usize,
        inner: f64,
        outer: f64,
    ) -> Result<(), SystemError> {
        for (what, s) in [("inner", inner), ("outer", outer)] {
            if !(s.is_finite() && s > 0.0) {
                return Err(SystemError(format!(
                    "{what} viscosity scale = {s} is invalid: expected a finite value > 0"
                )));
            }
        }
        let n = self.bearings.len();
        let b = self.bearings.get_mut(i).ok_or_else(|| {
            SystemError(format!(
                "bearing index {i} is out of range: the system has {n} bearings"
            ))
        })?;
        let [mu_i, mu_o] = b.base_viscosity;
        // Only a change discards the prepared bearing Jacobians (an FMU sets the oil every step).
        let mut set = |v: &mut f64, new: f64| {
            if *v != new {
                *v = new;
                self.prepared.valid = false;
            }
        };
        match &mut b.element {
            BearingElement::FloatingBush { bush, .. } => {
                set(&mut bush.inner.viscosity, mu_i * inner);
                set(&mut bush.outer.viscosity, mu_o * outer);
            }
            BearingElement::Plain { film } => {
                let mu = if b.seized_bush {
                    mu_o * outer
                } else {
                    mu_i * inner
                };
                set(&mut film.viscosity, mu);
            }
            BearingElement::Linear { .. } => {}
        }
        Ok(())
    }

    fn speed_at(&self, t: f64) -> (f64, f64) {
        (self.omega + self.omega_dot * (t - self.t0), self.omega_dot)
    }

    /// Initial state: shaft straight and centred, rings centred, ring spin from the concentric
    /// torque balance (physics.md B3), rotor angle 0.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.n_state];
        for b in &self.bearings {
            if let BearingElement::FloatingBush {
                bush,
                spin: RingSpin::State(i),
                ..
            } = &b.element
            {
                y[*i] = bush.concentric_ring_speed_ratio() * self.omega;
            }
        }
        y
    }

    /// State at rest at a static point: `displacement` is the FE displacement (4 per station, as
    /// `analysis::static_equilibrium` reports it), `rings` the ring centres and `ring_speeds` the
    /// ring spins per bearing (None: centred, and the concentric torque balance). Velocities are
    /// zero, the rotor angle 0. With a reduced rotor the journals are placed exactly and the
    /// fixed-interface modes take the mass-weighted best fit of the rest of the deflection.
    pub fn state_at_rest(
        &self,
        displacement: &[f64],
        rings: &[Option<[f64; 2]>],
        ring_speeds: &[Option<f64>],
    ) -> Result<Vec<f64>, SystemError> {
        let nb = self.bearings.len();
        if displacement.len() != self.n_fe || rings.len() != nb || ring_speeds.len() != nb {
            return Err(SystemError(format!(
                "static state: {} displacements, {} rings, {} ring speeds; expected {}, {nb}, {nb}",
                displacement.len(),
                rings.len(),
                ring_speeds.len(),
                self.n_fe
            )));
        }
        if let Some(v) = displacement
            .iter()
            .chain(rings.iter().flatten().flatten())
            .chain(ring_speeds.iter().flatten())
            .find(|v| !v.is_finite())
        {
            return Err(SystemError(format!("static state: non-finite value {v}")));
        }
        let mut y = self.initial_state();
        for (r, q) in y[..self.nr].iter_mut().enumerate() {
            let row = &self.static_fit[r * self.n_fe..(r + 1) * self.n_fe];
            *q = row.iter().zip(displacement).map(|(a, d)| a * d).sum();
        }
        for (ib, b) in self.bearings.iter().enumerate() {
            if let BearingElement::FloatingBush { ring, spin, .. } = &b.element {
                if let Some([x, yy]) = rings[ib] {
                    (y[*ring], y[ring + 1]) = (x, yy);
                }
                if let (RingSpin::State(i), Some(w)) = (spin, ring_speeds[ib]) {
                    y[*i] = w;
                }
            }
        }
        Ok(y)
    }

    /// Absolute error scales per state component: positions ~ smallest clearance, velocities ~
    /// clearance x speed, spins ~ speed.
    pub fn error_scales(&self, omega_ref: f64) -> Vec<f64> {
        let mut s = vec![0.0; self.n_state];
        self.error_scales_into(omega_ref, &mut s);
        s
    }

    /// `error_scales` into `s` (length `state_len()`), allocation free: speed changes in the
    /// step loop use it.
    pub fn error_scales_into(&self, omega_ref: f64, s: &mut [f64]) {
        let c_min = self
            .bearings
            .iter()
            .map(|b| match &b.element {
                BearingElement::FloatingBush { bush, .. } => {
                    bush.inner.clearance.min(bush.outer.clearance)
                }
                BearingElement::Plain { film } => film.clearance,
                BearingElement::Linear { .. } => 25e-6,
            })
            .fold(f64::INFINITY, f64::min);
        let w = omega_ref.max(1000.0);
        s.fill(c_min);
        for v in &mut s[self.nr..2 * self.nr] {
            *v = c_min * w;
        }
        for b in &self.bearings {
            if let BearingElement::FloatingBush { ring, spin, .. } = &b.element {
                s[ring + 2] = c_min * w;
                s[ring + 3] = c_min * w;
                if let RingSpin::State(i) = spin {
                    s[*i] = w;
                }
            }
        }
        s[self.theta] = 1.0;
    }

    fn ring_speed(&self, spin: RingSpin, y: &[f64], omega: f64) -> f64 {
        match spin {
            RingSpin::Ratio(r) => r * omega,
            RingSpin::State(i) => y[i],
        }
    }

    /// Evaluate one bearing; returns its report (journal force included) and writes the ring
    /// derivatives into `dy`. `guess` is the quasi-static ring's Newton warm start (updated).
    /// Forces of bearing b at y; writes its ring's derivatives into `dy` and, with `jac`, its
    /// local Jacobian (what `bearing_local_jacobian` returns, not for the quasi-static ring).
    #[allow(clippy::too_many_arguments)]
    fn bearing_forces(
        &self,
        b: &BearingSlot,
        y: &[f64],
        dy: Option<&mut [f64]>,
        jac: Option<&mut [[f64; 9]; 6]>,
        omega: f64,
        guess: &mut [f64; 2],
    ) -> Result<BearingReport, String> {
        let nr = self.nr;
        let (xj, yj, vxj, vyj) = (y[b.jx], y[b.jy], y[nr + b.jx], y[nr + b.jy]);
        let mut rep = BearingReport::default();
        match &b.element {
            BearingElement::FloatingBush { bush, ring, spin } => {
                let (journal, mut ring_body, wr) = self.bush_state(b, y, omega);
                let res = if self.quasi_static_ring {
                    let (v, res) = self.quasi_static_ring_velocity(
                        bush, &journal, &ring_body, omega, wr, *guess,
                    )?;
                    *guess = v;
                    (ring_body.vx, ring_body.vy) = (v[0], v[1]);
                    res
                } else if let Some(jac) = jac {
                    let (res, j) = bush.response_with_jacobian(
                        &journal,
                        &ring_body,
                        omega,
                        wr,
                        &self.film_options,
                    );
                    *jac = j;
                    res
                } else {
                    bush.response(&journal, &ring_body, omega, wr, &self.film_options)
                };
                if let Some(dy) = dy {
                    self.ring_derivatives(bush, *ring, *spin, &ring_body, &res, dy);
                }
                rep = bush_report(wr, &res);
            }
            BearingElement::Plain { film } => {
                let k = FilmKinematics {
                    x: xj,
                    y: yj,
                    vx: vxj,
                    vy: vyj,
                    omega_inner: omega,
                    omega_outer: 0.0,
                };
                let f = match jac {
                    Some(jac) => {
                        let (f, j) = film.response_with_jacobian(&k, &self.film_options);
                        *jac = plain_local_jacobian(&j);
                        f
                    }
                    None => film.response(&k, &self.film_options),
                };
                rep.ring_speed = omega;
                rep.outer_eccentricity = f.eccentricity_ratio;
                rep.outer_min_film = f.min_thickness;
                rep.journal_force = [f.fx, f.fy];
                rep.housing_force = [-f.fx, -f.fy];
                rep.friction_power = f.power_loss;
                rep.shaft_torque = f.torque_inner;
                rep.in_contact = f.in_contact;
            }
            BearingElement::Linear { k, c, .. } => {
                if let Some(jac) = jac {
                    *jac = linear_local_jacobian(k, c);
                }
                let fx = -(k[0][0] * xj + k[0][1] * yj + c[0][0] * vxj + c[0][1] * vyj);
                let fy = -(k[1][0] * xj + k[1][1] * yj + c[1][0] * vxj + c[1][1] * vyj);
                rep.journal_force = [fx, fy];
                rep.housing_force = [-fx, -fy];
                // Power dissipated by the damping part.
                rep.friction_power =
                    c[0][0] * vxj * vxj + (c[0][1] + c[1][0]) * vxj * vyj + c[1][1] * vyj * vyj;
            }
        }
        Ok(rep)
    }

    /// Journal state of bearing `b` at y; for a floating bush also its ring's state and speed
    /// (else a resting ring and the shaft speed).
    #[inline(always)]
    fn bush_state(&self, b: &BearingSlot, y: &[f64], omega: f64) -> (BodyState, BodyState, f64) {
        let nr = self.nr;
        let journal = BodyState {
            x: y[b.jx],
            y: y[b.jy],
            vx: y[nr + b.jx],
            vy: y[nr + b.jy],
        };
        let (ring, wr) = match &b.element {
            BearingElement::FloatingBush { ring, spin, .. } => {
                let r = *ring;
                let body = BodyState {
                    x: y[r],
                    y: y[r + 1],
                    vx: y[r + 2],
                    vy: y[r + 3],
                };
                (body, self.ring_speed(*spin, y, omega))
            }
            _ => (BodyState::default(), omega),
        };
        (journal, ring, wr)
    }

    /// The ring's state derivatives from the bush response (position rates, film force and
    /// gravity, torque balance).
    #[inline(always)]
    fn ring_derivatives(
        &self,
        bush: &FloatingBushBearing,
        r: usize,
        spin: RingSpin,
        ring_body: &BodyState,
        res: &BushResponse,
        dy: &mut [f64],
    ) {
        dy[r] = ring_body.vx;
        dy[r + 1] = ring_body.vy;
        if self.quasi_static_ring {
            dy[r + 2] = 0.0;
            dy[r + 3] = 0.0;
        } else {
            dy[r + 2] = res.ring_force[0] / bush.ring_mass;
            dy[r + 3] = res.ring_force[1] / bush.ring_mass - self.gravity;
        }
        if let RingSpin::State(i) = spin {
            dy[i] = res.ring_torque / bush.ring_polar_inertia;
        }
    }

    /// Bearings `ib` and `ib + 1` (a pair, `pair_starts`): both bushes' films in one four-lane
    /// evaluation, bit for bit what `bearing_forces` gives each; with `jac` also their local
    /// Jacobians. None (nothing evaluated) unless both are floating bushes.
    fn bush_pair_forces(
        &self,
        ib: usize,
        y: &[f64],
        dy: &mut [f64],
        jac: Option<&mut [[[f64; 9]; 6]]>,
        omega: f64,
    ) -> Option<[BearingReport; 2]> {
        let slots = [&self.bearings[ib], &self.bearings[ib + 1]];
        let (s0, s1) = (
            self.bush_state(slots[0], y, omega),
            self.bush_state(slots[1], y, omega),
        );
        let (Some(b0), Some(b1)) = (bush_of(slots[0]), bush_of(slots[1])) else {
            return None;
        };
        let states = [(&s0.0, &s0.1, omega, s0.2), (&s1.0, &s1.1, omega, s1.2)];
        let res = match jac {
            Some(local) => {
                let (a, b) = local.split_at_mut(ib + 1);
                FloatingBushBearing::response_with_jacobian_pair(
                    [b0.0, b1.0],
                    states,
                    &self.film_options,
                    [&mut a[ib], &mut b[0]],
                )
            }
            None => FloatingBushBearing::response_pair([b0.0, b1.0], states, &self.film_options),
        };
        self.ring_derivatives(b0.0, b0.1, b0.2, &s0.1, &res[0], dy);
        self.ring_derivatives(b1.0, b1.1, b1.2, &s1.1, &res[1], dy);
        Some([bush_report(s0.2, &res[0]), bush_report(s1.2, &res[1])])
    }

    /// Massless ring: the ring velocity v_r with F_outer(x_r, v_r) - F_inner(x_j - x_r, v_j - v_r)
    /// - m_r g e_y = 0, by Newton on the analytic 2x2 Jacobian (the film damping blocks, so it is
    /// never singular while the films carry load), from `guess`. The residual is tested before
    /// each update, so a converged guess is returned unchanged: evaluation from a restored warm
    /// start reproduces the original bit for bit.
    fn quasi_static_ring_velocity(
        &self,
        bush: &FloatingBushBearing,
        journal: &BodyState,
        ring: &BodyState,
        omega: f64,
        ring_speed: f64,
        guess: [f64; 2],
    ) -> Result<([f64; 2], BushResponse), String> {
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
        Err("the quasi-static ring force balance did not converge".into())
    }

    /// Report of bearing `i` at state y and time t.
    pub fn bearing_report(&self, i: usize, t: f64, y: &[f64]) -> Result<BearingReport, String> {
        let (omega, _) = self.speed_at(t);
        if self.prepared.at(omega, y).is_some() {
            if let Some(rep) = self.prepared.reports.get(i) {
                return Ok(*rep);
            }
        }
        let mut guess = self.ring_guess[i];
        self.bearing_forces(&self.bearings[i], y, None, None, omega, &mut guess)
    }

    pub fn bearing_count(&self) -> usize {
        self.bearings.len()
    }

    /// Bearing reports at state y and time t.
    pub fn bearing_reports(&self, t: f64, y: &[f64]) -> Result<Vec<BearingReport>, String> {
        (0..self.bearings.len())
            .map(|i| self.bearing_report(i, t, y))
            .collect()
    }

    /// Quasi-static ring warm starts, flat (vx, vy) per bearing (part of the simulation state).
    pub fn ring_guess(&self) -> impl Iterator<Item = f64> + '_ {
        self.ring_guess.iter().flat_map(|g| g.iter().copied())
    }

    /// Restore the warm starts from `ring_guess` output; a wrong length resets them to zero.
    pub fn set_ring_guess(&mut self, flat: &[f64]) {
        let ok = flat.len() == 2 * self.ring_guess.len();
        for (i, g) in self.ring_guess.iter_mut().enumerate() {
            *g = if ok {
                [flat[2 * i], flat[2 * i + 1]]
            } else {
                [0.0; 2]
            };
        }
    }

    pub fn probe_count(&self) -> usize {
        self.probe_rows.len()
    }

    /// Physical (x, y) of probe `i`.
    pub fn probe_position(&self, i: usize, y: &[f64]) -> (f64, f64) {
        let (rx, ry) = &self.probe_rows[i];
        let (mut px, mut py) = (0.0, 0.0);
        for c in 0..self.nr {
            px += rx[c] * y[c];
            py += ry[c] * y[c];
        }
        (px, py)
    }

    /// Contact force of rub `rb` at state y.
    fn rub_force(&self, rb: &RubSlot, y: &[f64], omega: f64) -> rub::RubForce {
        let nr = self.nr;
        let (q, v) = (&y[..nr], &y[nr..2 * nr]);
        let (x, yy) = pair_dot(&rb.rows_xy, q);
        let c = rb.contact.clearance;
        if x * x + yy * yy <= c * c {
            // Clear of the housing: the velocities are not needed.
            return rub::RubForce::default();
        }
        let (vx, vy) = pair_dot(&rb.rows_xy, v);
        rb.contact.force(x, yy, vx, vy, omega)
    }

    pub fn rub_count(&self) -> usize {
        self.rubs.len()
    }

    /// Report of rub `i` at state y and time t.
    pub fn rub_report(&self, i: usize, t: f64, y: &[f64]) -> RubReport {
        let f = self.rub_force(&self.rubs[i], y, self.speed_at(t).0);
        RubReport {
            force: f.force,
            penetration: f.penetration,
            friction_power: f.power,
        }
    }

    /// Physical (x, y) of every probe.
    pub fn probe_positions(&self, y: &[f64]) -> Vec<(f64, f64)> {
        (0..self.probe_rows.len())
            .map(|i| self.probe_position(i, y))
            .collect()
    }

    pub fn speed(&self, t: f64) -> f64 {
        self.speed_at(t).0
    }
}

/// A plain journal's local Jacobian (the journal block) from its film's full Jacobian.
/// (row_x . z, row_y . z) from the rows interleaved [x_0, y_0, x_1, y_1, ...]: one pass, in
/// four partial sums per component (a single running sum is one long chain of dependent
/// additions).
#[inline(always)]
fn pair_dot(xy: &[f64], z: &[f64]) -> (f64, f64) {
    let mut acc = [0.0f64; 8];
    let (rows, zs) = (xy.chunks_exact(8), z.chunks_exact(4));
    let (rows_rest, zs_rest) = (rows.remainder(), zs.remainder());
    for (r8, z4) in rows.zip(zs) {
        for k in 0..8 {
            acc[k] += r8[k] * z4[k / 2];
        }
    }
    let mut tail = [0.0; 2];
    for (r2, &zk) in rows_rest.chunks_exact(2).zip(zs_rest) {
        tail[0] += r2[0] * zk;
        tail[1] += r2[1] * zk;
    }
    (
        (acc[0] + acc[2]) + (acc[4] + acc[6]) + tail[0],
        (acc[1] + acc[3]) + (acc[5] + acc[7]) + tail[1],
    )
}

/// The bush, ring offset and ring spin of a floating-bush slot.
fn bush_of(b: &BearingSlot) -> Option<(&FloatingBushBearing, usize, RingSpin)> {
    match &b.element {
        BearingElement::FloatingBush { bush, ring, spin } => Some((bush, *ring, *spin)),
        _ => None,
    }
}

/// What a floating bush reports from its response at ring speed `wr`.
#[inline(always)]
fn bush_report(wr: f64, res: &BushResponse) -> BearingReport {
    let (fi, fo) = (&res.inner, &res.outer);
    BearingReport {
        ring_speed: wr,
        inner_eccentricity: fi.eccentricity_ratio,
        outer_eccentricity: fo.eccentricity_ratio,
        inner_min_film: fi.min_thickness,
        outer_min_film: fo.min_thickness,
        journal_force: res.journal_force,
        housing_force: res.housing_force,
        friction_power: res.power_loss,
        shaft_torque: res.journal_torque,
        in_contact: fi.in_contact || fo.in_contact,
    }
}

fn plain_local_jacobian(j: &[[f64; 6]; 4]) -> [[f64; 9]; 6] {
    let mut out = [[0.0; 9]; 6];
    for r in 0..2 {
        out[r][..4].copy_from_slice(&j[r][..4]);
    }
    out
}

/// A linear bearing's local Jacobian: -K and -C in the journal block.
fn linear_local_jacobian(k: &[[f64; 2]; 2], c: &[[f64; 2]; 2]) -> [[f64; 9]; 6] {
    let mut out = [[0.0; 9]; 6];
    for r in 0..2 {
        out[r][..4].copy_from_slice(&[-k[r][0], -k[r][1], -c[r][0], -c[r][1]]);
    }
    out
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

impl crate::transient::integrator::OdeSystem for RotorBearingSystem {
    fn dim(&self) -> usize {
        self.n_state
    }

    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut [f64]) -> Result<bool, String> {
        self.assemble_jacobian(t, y, jac)?;
        Ok(true)
    }

    fn second_order_states(&self) -> usize {
        self.nr
    }

    fn structured_jacobian(&mut self, t: f64, y: &[f64]) -> Result<bool, String> {
        self.structured_jacobian_at(t, y)
    }

    fn structured_factor(&mut self, hd: f64) -> bool {
        self.structured_factor_for(hd)
    }

    fn structured_solve(&mut self, b: &mut [f64]) {
        self.structured_solve_in_place(b)
    }

    /// Autonomous at constant speed; under a speed ramp, forward differences in t (the speed
    /// enters through the unbalance, the gyroscopic forces and the film spins).
    fn time_derivative(
        &mut self,
        t: f64,
        y: &[f64],
        f: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, String> {
        if self.omega_dot == 0.0 {
            return Ok(false);
        }
        // A step that changes the speed by about 1e-7 of itself (or 1e-3 rad/s from rest).
        let dt = (1e-7 * self.omega.abs().max(1e4) / self.omega_dot.abs()).min(1e-6);
        // (The quasi-static ring's warm start moves along; it is only a Newton start.)
        self.rhs(t + dt, y, dfdt)?;
        for (d, f0) in dfdt.iter_mut().zip(f) {
            *d = (*d - f0) / dt;
        }
        Ok(true)
    }

    /// With a dynamic floating ring, `FLOATING_RING_MAX_STEP`; else no limit.
    fn max_step(&self) -> f64 {
        let dynamic_ring = !self.quasi_static_ring
            && self
                .bearings
                .iter()
                .any(|b| matches!(b.element, BearingElement::FloatingBush { .. }));
        if dynamic_ring {
            FLOATING_RING_MAX_STEP
        } else {
            f64::INFINITY
        }
    }

    /// q_r' = v_r; ring x' = v_x, y' = v_y (dynamic ring only: the quasi-static ring velocity
    /// is a function of the state); the rotor angle is a clock (theta' = Omega(t)).
    fn state_kind(&self, i: usize) -> StateKind {
        if i < self.nr {
            return StateKind::Position {
                velocity: self.nr + i,
            };
        }
        if i == self.theta {
            return StateKind::Clock;
        }
        if !self.quasi_static_ring {
            for b in &self.bearings {
                if let BearingElement::FloatingBush { ring, .. } = &b.element {
                    if i == *ring || i == ring + 1 {
                        return StateKind::Position { velocity: i + 2 };
                    }
                }
            }
        }
        StateKind::General
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        self.evaluate_rhs(t, y, dy, false)
    }

    /// The Rosenbrock schemes evaluate f at the next step's start: the films' Jacobians come
    /// with it for little more than the films' cost (shared polar state and J integrals).
    fn rhs_preparing_jacobian(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let prepare = !(self.quasi_static_ring || self.dense_iteration_matrix);
        self.evaluate_rhs(t, y, dy, prepare)
    }
}

impl RotorBearingSystem {
    /// f(t, y); with `prepare` also the bearings' local Jacobians, kept in `self.prepared`.
    fn evaluate_rhs(
        &mut self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
        prepare: bool,
    ) -> Result<(), String> {
        let nr = self.nr;
        self.prepared.valid = false;
        let mut local = std::mem::take(&mut self.prepared.local);
        let (omega, omega_dot) = self.speed_at(t);
        let (q, v) = (&y[..nr], &y[nr..2 * nr]);
        let mut acc = std::mem::take(&mut self.acc);
        // acc = M^-1 (f_grav - (K + Omega' G) q - Omega G q'), column by column (vectorises).
        acc.copy_from_slice(&self.a_grav);
        let mut gyro = std::mem::take(&mut self.gyro_rate);
        for ((g, &qc), &vc) in gyro.iter_mut().zip(q).zip(v) {
            *g = omega * vc + omega_dot * qc;
        }
        add_scaled_columns(&mut acc, &self.a_k_cols, q, -1.0);
        add_scaled_columns(&mut acc, &self.a_g_cols, &gyro, -1.0);
        self.gyro_rate = gyro;
        let mut w = std::mem::take(&mut self.load_weights);
        let mut ib = 0;
        while ib < self.bearings.len() {
            let pair = if self.pair_starts[ib] {
                let jac = if prepare { Some(&mut local[..]) } else { None };
                self.bush_pair_forces(ib, y, dy, jac, omega)
            } else {
                None
            };
            if let Some(reps) = pair {
                for (i, rep) in (ib..ib + 2).zip(reps) {
                    if prepare {
                        self.prepared.reports[i] = rep;
                    }
                    [w[2 * i], w[2 * i + 1]] = rep.journal_force;
                }
                ib += 2;
                continue;
            }
            let b = &self.bearings[ib];
            let mut guess = self.ring_guess[ib];
            let jac = if prepare { local.get_mut(ib) } else { None };
            let rep = self.bearing_forces(b, y, Some(&mut *dy), jac, omega, &mut guess);
            let rep = match rep {
                Ok(rep) => rep,
                Err(e) => {
                    self.acc = acc;
                    self.prepared.local = local;
                    self.load_weights = w;
                    return Err(e);
                }
            };
            self.ring_guess[ib] = guess;
            if prepare {
                self.prepared.reports[ib] = rep;
            }
            [w[2 * ib], w[2 * ib + 1]] = rep.journal_force;
            ib += 1;
        }
        let mut rub_contact = false;
        for rb in &self.rubs {
            let f = self.rub_force(rb, y, omega);
            if f.penetration > 0.0 {
                rub_contact = true;
                for r in 0..nr {
                    acc[r] += rb.col_x[r] * f.force[0] + rb.col_y[r] * f.force[1];
                }
            }
        }
        let theta = crate::elementary::sin_cos(y[self.theta]);
        self.prepared.theta_sin_cos = theta;
        self.prepared.rub_contact = rub_contact;
        let nb2 = 2 * self.bearings.len();
        for (iu, u) in self.unbalances.iter().enumerate() {
            // Physics.md D1: F = U (Omega^2 [cos, sin] + Omega' [sin, -cos]).
            let (s, c) = u.angle(theta);
            w[nb2 + 2 * iu] = u.magnitude * (omega * omega * c + omega_dot * s);
            w[nb2 + 2 * iu + 1] = u.magnitude * (omega * omega * s - omega_dot * c);
        }
        add_scaled_columns(&mut acc, &self.load_cols, &w, 1.0);
        self.load_weights = w;
        dy[..nr].copy_from_slice(v);
        dy[nr..2 * nr].copy_from_slice(&acc);
        dy[self.theta] = omega;
        self.acc = acc;
        self.prepared.local = local;
        // A fold rather than a short-circuiting search: it vectorises.
        if dy.iter().fold(true, |ok, d| ok & d.is_finite()) {
            if prepare {
                self.prepared.y.copy_from_slice(y);
                self.prepared.omega = omega;
                self.prepared.valid = true;
            }
            Ok(())
        } else {
            Err("the state derivative became non-finite".into())
        }
    }
}
