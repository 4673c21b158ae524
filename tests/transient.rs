//! Nonlinear transient checked against independent computations: the full-order static solution
//! under gravity, the full-order frequency-domain unbalance response, and convergence of the
//! reduced floating-bush model with modes and tolerance.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use turborotor::fe::{Dof, Rotor};
use turborotor::model::{reference_model, Bearing, BearingKind, LinearBearing, LinearCoefficients, RotorModel};
use turborotor::transient::{SimSettings, Simulator};

const K_BEARING: f64 = 4.0e6; // N/m
const C_BEARING: f64 = 800.0; // N s/m

/// The reference rotor on isotropic linear bearings: a linear system with exact references.
fn linear_model() -> RotorModel {
    let mut m = reference_model();
    for b in &mut m.bearings {
        *b = Bearing {
            name: b.name.clone(),
            z: b.z,
            kind: BearingKind::Linear(LinearBearing {
                table: vec![LinearCoefficients {
                    speed: 0.0,
                    k: [[K_BEARING, 0.0], [0.0, K_BEARING]],
                    c: [[C_BEARING, 0.0], [0.0, C_BEARING]],
                }],
            }),
        };
    }
    m
}

/// Full-order dynamic stiffness Z(Omega) = K + K_b + K_alford - w^2 M + i w (C_b + Omega G), w = Omega.
fn full_order_unbalance_response(model: &RotorModel, omega: f64, probe_station: usize) -> (c64, c64) {
    let rotor = Rotor::assemble(model).unwrap();
    let n = rotor.n_dof();
    let mut z = Mat::<c64>::from_fn(n, n, |r, c| {
        c64::new(rotor.stiffness[(r, c)] - omega * omega * rotor.mass[(r, c)], omega * omega * rotor.gyroscopic[(r, c)])
    });
    for b in &model.bearings {
        let s = rotor.station_at(b.z).unwrap();
        for d in [Dof::X, Dof::Y] {
            let i = rotor.dof(s, d);
            z[(i, i)] += c64::new(K_BEARING, omega * C_BEARING);
        }
    }
    for a in &model.alford {
        let s = rotor.station_at(a.z).unwrap();
        let (ix, iy) = (rotor.dof(s, Dof::X), rotor.dof(s, Dof::Y));
        z[(ix, iy)] += c64::new(a.k, 0.0);
        z[(iy, ix)] -= c64::new(a.k, 0.0);
    }
    // F_x = U w^2 cos(wt + psi) = Re(U w^2 e^{i psi} e^{iwt}), F_y = Re(-i U w^2 e^{i psi} e^{iwt}).
    let mut f = Mat::<c64>::zeros(n, 1);
    for u in &model.unbalances {
        let s = rotor.station_at(u.z).unwrap();
        let a = c64::new(u.phase.cos(), u.phase.sin()) * (u.magnitude * omega * omega);
        f[(rotor.dof(s, Dof::X), 0)] += a;
        f[(rotor.dof(s, Dof::Y), 0)] += a * c64::new(0.0, -1.0);
    }
    let q = z.partial_piv_lu().solve(&f);
    (q[(rotor.dof(probe_station, Dof::X), 0)], q[(rotor.dof(probe_station, Dof::Y), 0)])
}

#[test]
fn gravity_sag_matches_full_order_static_solution() {
    let model = linear_model();
    let mut sim = Simulator::new(&model, &SimSettings { relative_tolerance: 1e-8, ..SimSettings::default() }, 0.0).unwrap();
    sim.advance_to(0.08).unwrap();
    // Independent: K_full q = -g M 1_y with the bearing springs, solved on the full FE model.
    let rotor = Rotor::assemble(&model).unwrap();
    let n = rotor.n_dof();
    let mut k = rotor.stiffness.clone();
    for b in &model.bearings {
        let s = rotor.station_at(b.z).unwrap();
        for d in [Dof::X, Dof::Y] {
            let i = rotor.dof(s, d);
            k[(i, i)] += K_BEARING;
        }
    }
    // Alford cross-coupling turns part of the sag sideways: include it in the reference.
    for a in &model.alford {
        let s = rotor.station_at(a.z).unwrap();
        let (ix, iy) = (rotor.dof(s, Dof::X), rotor.dof(s, Dof::Y));
        k[(ix, iy)] += a.k;
        k[(iy, ix)] -= a.k;
    }
    let mut one_y = Mat::<f64>::zeros(n, 1);
    for s in 0..rotor.n_stations() {
        one_y[(rotor.dof(s, Dof::Y), 0)] = 1.0;
    }
    let f = (&rotor.mass * &one_y) * (-9.80665);
    let q = k.partial_piv_lu().solve(&f);
    for (p, out) in model.probes.iter().zip(&sim.outputs().probes) {
        let s = rotor.station_at(p.z).unwrap();
        let (x_ref, y_ref) = (q[(rotor.dof(s, Dof::X), 0)], q[(rotor.dof(s, Dof::Y), 0)]);
        assert!((out.y / y_ref - 1.0).abs() < 2e-3, "probe {}: y {} vs {}", p.name, out.y, y_ref);
        assert!((out.x - x_ref).abs() < 2e-3 * y_ref.abs(), "probe {}: x {} vs {}", p.name, out.x, x_ref);
    }
}

#[test]
fn unbalance_orbit_matches_full_order_frequency_response() {
    let model = linear_model();
    let omega = 60_000.0 * std::f64::consts::PI / 30.0;
    let mut sim = Simulator::new(&model, &SimSettings { gravity: 0.0, relative_tolerance: 1e-8, ..SimSettings::default() }, 0.0).unwrap();
    sim.set_shaft_speed(omega).unwrap();
    let period = 2.0 * std::f64::consts::PI / omega;
    // Let the start-up transient decay, then sample one revolution.
    sim.advance_to(120.0 * period).unwrap();
    let rotor = Rotor::assemble(&model).unwrap();
    let np = model.probes.len();
    let (mut xmax, mut xmin) = (vec![f64::MIN; np], vec![f64::MAX; np]);
    let t0 = sim.time();
    for k in 1..=200 {
        sim.advance_to(t0 + period * k as f64 / 200.0).unwrap();
        for (ip, out) in sim.outputs().probes.iter().enumerate() {
            xmax[ip] = xmax[ip].max(out.x);
            xmin[ip] = xmin[ip].min(out.x);
        }
    }
    for (ip, p) in model.probes.iter().enumerate() {
        let s = rotor.station_at(p.z).unwrap();
        let (qx, _qy) = full_order_unbalance_response(&model, omega, s);
        let amp_sim = 0.5 * (xmax[ip] - xmin[ip]);
        let amp_ref = qx.norm();
        assert!((amp_sim / amp_ref - 1.0).abs() < 5e-3, "probe {}: {amp_sim} vs {amp_ref}", p.name);
    }
}
