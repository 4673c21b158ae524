//! Building the system: the (reduced) rotor matrices, the load columns of bearings, unbalances
//! and rubs, and the state layout.

use faer::Mat;

use super::assembly::{Assembly, RingLayout, SupportElement, SupportKind};
use super::reduction::{self, Reduction};
use super::{
    iteration_matrix, rub, AlfordSlot, BearingReport, BearingSlot, PreparedJacobian, RingSpin,
    RotorBearingSystem, RubSlot, SystemError, SystemOptions, UnbalanceSlot,
};
use crate::bearing::RingSpeedMode;
use crate::fe::{Dof, Rotor};
use crate::model::RotorModel;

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
            SystemError::Model("the reduced basis is not independent in the mass norm".into())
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
    /// The system of `model`: its FE rotor and assembly, then [`RotorBearingSystem::from_assembly`].
    pub fn new(model: &RotorModel, opts: &SystemOptions) -> Result<Self, SystemError> {
        let (rotor, assembly) = Assembly::of_model(model)?;
        Self::from_assembly(&rotor, &assembly, opts)
    }

    /// The system of the machine `assembly` on the FE rotor `rotor` it was assembled on.
    pub fn from_assembly(
        rotor: &Rotor,
        assembly: &Assembly,
        opts: &SystemOptions,
    ) -> Result<Self, SystemError> {
        let n = rotor.n_dof();
        let mut mass = rotor.mass.clone();
        let stiffness = &rotor.stiffness;
        let gyro = &rotor.gyroscopic;
        if assembly.supports.is_empty() {
            return Err(SystemError::Model(format!(
                "model '{}' has no bearings: the rotor is unsupported",
                assembly.name
            )));
        }

        // Bearing stations become the boundary DOFs of the reduction.
        let mut boundary = vec![];
        let mut stations = vec![];
        for b in &assembly.supports {
            let s = b.station;
            if stations.contains(&s) {
                return Err(SystemError::Model(format!(
                    "bearing '{}' shares station {s} with another bearing",
                    b.name
                )));
            }
            stations.push(s);
            boundary.push(rotor.dof(s, Dof::X));
            boundary.push(rotor.dof(s, Dof::Y));
        }
        // A seized ring moves with the journal: its mass joins the journal node.
        assembly.add_journal_masses(&mut mass);

        let translational: Vec<bool> = (0..n).map(|i| i % 4 < 2).collect();
        let red: Reduction = match opts.modes {
            Some(m) => {
                reduction::craig_bampton(&mass, stiffness, gyro, &boundary, m, &translational)?
            }
            None => reduction::identity(&mass, stiffness, gyro, &boundary),
        };
        let nr = red.t.ncols();
        let t = &red.t;
        let static_fit = static_fit(t, &mass, &boundary, &red.boundary)?;
        // The Alford couplings change with speed: point forces of the right-hand side
        // (`AlfordSlot`), not part of M^-1 K.
        let k_total = &red.stiffness;
        let m_llt = red.mass.llt(faer::Side::Lower).map_err(|_| {
            SystemError::Model("reduced mass matrix is not positive definite".into())
        })?;
        use faer::linalg::solvers::Solve;
        let a_k = m_llt.solve(k_total);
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

        let (supports, ring_end) = assembly.place_rings(RingLayout {
            base: 2 * nr,
            ring_len: 4,
            spins_last: false,
        });
        let mut n_state = ring_end;
        let mut bearings = vec![];
        for (ib, b) in supports.into_iter().enumerate() {
            let (jx, jy) = (red.boundary[2 * ib], red.boundary[2 * ib + 1]);
            let (spin, base_viscosity, linear) = match &b.element {
                SupportElement::FloatingBush { bush, spin, .. } => {
                    let spin = match (spin, bush.ring_speed) {
                        (Some(i), _) => RingSpin::State(*i),
                        (None, RingSpeedMode::Ratio(r)) => RingSpin::Ratio(r),
                        (None, RingSpeedMode::TorqueBalance) => {
                            return Err(SystemError::Model(format!(
                                "bearing '{}': torque-balance ring without a spin state",
                                b.name
                            )))
                        }
                    };
                    (spin, [bush.inner.viscosity, bush.outer.viscosity], None)
                }
                SupportElement::Film(film) => {
                    (RingSpin::Ratio(1.0), [film.viscosity, film.viscosity], None)
                }
                SupportElement::Linear(table) => (
                    RingSpin::Ratio(1.0),
                    [0.0, 0.0],
                    Some(table.coefficients_at(0.0)),
                ),
            };
            let (linear_k, linear_c) =
                linear.map_or(([[0.0; 2]; 2], [[0.0; 2]; 2]), |co| (co.k, co.c));
            bearings.push(BearingSlot {
                name: b.name,
                jx,
                jy,
                seized_bush: b.kind == SupportKind::SeizedBush,
                element: b.element,
                spin,
                linear_k,
                linear_c,
                base_viscosity,
            });
        }
        let theta = n_state;
        n_state += 1;

        let t_row = |dof: usize| -> Vec<f64> { (0..nr).map(|c| t[(dof, c)]).collect() };
        let station_cols = |s: usize| {
            (
                load_column(rotor.dof(s, Dof::X)),
                load_column(rotor.dof(s, Dof::Y)),
            )
        };
        let unbalances: Vec<UnbalanceSlot> = assembly
            .unbalances
            .iter()
            .map(|u| {
                let (col_x, col_y) = station_cols(u.station);
                UnbalanceSlot {
                    col_x,
                    col_y,
                    magnitude: u.magnitude,
                    phase_sin_cos: u.phase.sin_cos(),
                }
            })
            .collect();
        let alford: Vec<AlfordSlot> = assembly
            .alford
            .iter()
            .map(|a| {
                let s = a.station;
                let (col_x, col_y) = station_cols(s);
                AlfordSlot {
                    law: a.law,
                    row_x: t_row(rotor.dof(s, Dof::X)),
                    row_y: t_row(rotor.dof(s, Dof::Y)),
                    col_x,
                    col_y,
                    station: s,
                    reference: [0.0; 2],
                    acts_on_static_offset: a.acts_on_static_offset,
                }
            })
            .collect();
        let rubs = assembly
            .rubs
            .iter()
            .map(|rb| {
                let s = rb.station;
                let (row_x, row_y) = (t_row(rotor.dof(s, Dof::X)), t_row(rotor.dof(s, Dof::Y)));
                let rows_xy = row_x
                    .iter()
                    .zip(&row_y)
                    .flat_map(|(&a, &b)| [a, b])
                    .collect();
                let (col_x, col_y) = station_cols(s);
                RubSlot {
                    row_x,
                    row_y,
                    rows_xy,
                    col_x,
                    col_y,
                    contact: rub::RubContact {
                        clearance: rb.clearance,
                        radius: rb.radius,
                        stiffness: rb.contact_stiffness,
                        friction: rb.friction_coefficient,
                        regularisation_speed: opts.film.friction_regularisation_speed,
                    },
                }
            })
            .collect();
        let probe_rows = assembly
            .probes
            .iter()
            .map(|p| {
                (
                    t_row(rotor.dof(p.station, Dof::X)),
                    t_row(rotor.dof(p.station, Dof::Y)),
                )
            })
            .collect();

        let load_cols: Vec<f64> = boundary_cols
            .iter()
            .flatten()
            .chain(
                unbalances
                    .iter()
                    .flat_map(|u| u.col_x.iter().chain(&u.col_y)),
            )
            .chain(alford.iter().flat_map(|a| a.col_x.iter().chain(&a.col_y)))
            .copied()
            .collect();
        let load_weights = vec![0.0; boundary_cols.len() + 2 * unbalances.len() + 2 * alford.len()];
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
            alford,
            rubs,
            probe_rows,
            theta,
            polar_moment: rotor.polar_moment,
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
                local: vec![[[0.0; 9]; 6]; assembly.supports.len()],
                reports: vec![BearingReport::default(); assembly.supports.len()],
                theta_sin_cos: (0.0, 1.0),
                rub_contact: false,
            },
            quasi_static_ring: opts.quasi_static_ring,
            dense_iteration_matrix: opts.dense_iteration_matrix,
            ring_guess: vec![[0.0; 2]; assembly.supports.len()],
            pair_starts: vec![false; assembly.supports.len()],
            mode_frequencies: red.mode_frequencies.clone(),
            iteration: Default::default(),
        };
        sys.iteration = iteration_matrix::IterationMatrix::new(&sys);
        if !sys.quasi_static_ring {
            let bush = |b: &BearingSlot| matches!(b.element, SupportElement::FloatingBush { .. });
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
}
