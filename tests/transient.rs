//! Nonlinear transient checked against independent computations: the full-order static solution
//! under gravity, the full-order frequency-domain unbalance response, and convergence of the
//! reduced floating-bush model with modes and tolerance.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use turborotor::fe::{Dof, Rotor};
use turborotor::model::{
    reference_model, Bearing, BearingKind, LinearBearing, LinearCoefficients, RotorModel,
};
use turborotor::transient::{SimSettings, Simulator, SolverKind};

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
fn full_order_unbalance_response(
    model: &RotorModel,
    omega: f64,
    probe_station: usize,
) -> (c64, c64) {
    let rotor = Rotor::assemble(model).unwrap();
    let n = rotor.n_dof();
    let mut z = Mat::<c64>::from_fn(n, n, |r, c| {
        c64::new(
            rotor.stiffness[(r, c)] - omega * omega * rotor.mass[(r, c)],
            omega * omega * rotor.gyroscopic[(r, c)],
        )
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
        z[(ix, iy)] += c64::new(a.law.stiffness(omega), 0.0);
        z[(iy, ix)] -= c64::new(a.law.stiffness(omega), 0.0);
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
    (
        q[(rotor.dof(probe_station, Dof::X), 0)],
        q[(rotor.dof(probe_station, Dof::Y), 0)],
    )
}

#[test]
fn gravity_sag_matches_full_order_static_solution() {
    let model = linear_model();
    let mut sim = Simulator::new(
        &model,
        &SimSettings {
            relative_tolerance: 1e-8,
            ..SimSettings::default()
        },
        0.0,
    )
    .unwrap();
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
        k[(ix, iy)] += a.law.stiffness(0.0);
        k[(iy, ix)] -= a.law.stiffness(0.0);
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
        assert!(
            (out.y / y_ref - 1.0).abs() < 2e-3,
            "probe {}: y {} vs {}",
            p.name,
            out.y,
            y_ref
        );
        assert!(
            (out.x - x_ref).abs() < 2e-3 * y_ref.abs(),
            "probe {}: x {} vs {}",
            p.name,
            out.x,
            x_ref
        );
    }
}

#[test]
fn unbalance_orbit_matches_full_order_frequency_response() {
    let model = linear_model();
    let omega = 60_000.0 * std::f64::consts::PI / 30.0;
    let mut sim = Simulator::new(
        &model,
        &SimSettings {
            gravity: 0.0,
            relative_tolerance: 1e-8,
            ..SimSettings::default()
        },
        0.0,
    )
    .unwrap();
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
        assert!(
            (amp_sim / amp_ref - 1.0).abs() < 5e-3,
            "probe {}: {amp_sim} vs {amp_ref}",
            p.name
        );
    }
}

/// Peak-to-peak x of the compressor nut over the second half of a run, plus final outputs.
fn reference_run(settings: &SimSettings, t_end: f64) -> (f64, turborotor::transient::SimOutputs) {
    let model = reference_model();
    let mut sim = Simulator::new(&model, settings, 0.0).unwrap();
    sim.set_shaft_speed(100_000.0 * std::f64::consts::PI / 30.0)
        .unwrap();
    let (mut hi, mut lo) = (f64::MIN, f64::MAX);
    let n = 400;
    for k in 1..=n {
        sim.advance_to(t_end * k as f64 / n as f64).unwrap();
        if k > n / 2 {
            let x = sim.outputs().probes[0].x;
            hi = hi.max(x);
            lo = lo.min(x);
        }
    }
    (hi - lo, sim.outputs().clone())
}

#[test]
fn floating_bush_transient_converges_in_tolerance_and_modes() {
    let t_end = 0.008;
    let (pp_default, out_default) = reference_run(&SimSettings::default(), t_end);
    let (pp_tight, out_tight) = reference_run(
        &SimSettings {
            modes: Some(24),
            relative_tolerance: 1e-8,
            ..SimSettings::default()
        },
        t_end,
    );
    assert!(
        pp_default > 1e-6 && pp_default < 1e-3,
        "plausible orbit size {pp_default}"
    );
    assert!(
        (pp_default / pp_tight - 1.0).abs() < 0.01,
        "p-p {pp_default} vs {pp_tight}"
    );
    let (p0, p1) = (
        out_default.total_friction_power,
        out_tight.total_friction_power,
    );
    assert!(
        p0 > 0.0 && (p0 / p1 - 1.0).abs() < 0.01,
        "friction {p0} vs {p1}"
    );
    for (a, b) in out_default.bearings.iter().zip(&out_tight.bearings) {
        assert!(
            (a.outer_eccentricity - b.outer_eccentricity).abs() < 0.01,
            "{a:?} vs {b:?}"
        );
        assert!(
            a.inner_eccentricity < 1.0 && a.outer_eccentricity < 1.0,
            "no contact: {a:?}"
        );
    }
}

/// The structured iteration matrix (cached rotor part, ring elimination, a 24-bit step key) is
/// an exact rearrangement of the dense reduced LU: both give the same trajectory through the
/// start-up transient of the floating-bush turbo, to far below the integration error. Both the
/// W23 default and Ros4 (which needs the exact Jacobian) are compared.
#[test]
fn structured_and_dense_iteration_matrices_give_the_same_trajectory() {
    for solver in [SolverKind::Rosenbrock, SolverKind::Rosenbrock4] {
        let run = |dense: bool| {
            let settings = SimSettings {
                solver,
                dense_iteration_matrix: dense,
                ..SimSettings::default()
            };
            let mut sim = Simulator::new(&reference_model(), &settings, 0.0).unwrap();
            sim.set_shaft_speed(100_000.0 * std::f64::consts::PI / 30.0)
                .unwrap();
            let mut nut = vec![];
            for k in 1..=100 {
                sim.advance_to(k as f64 * 5e-5).unwrap();
                nut.push((sim.outputs().probes[0].x, sim.outputs().probes[0].y));
            }
            (nut, sim.state().control.accepted)
        };
        let ((a, steps_a), (b, steps_b)) = (run(false), run(true));
        let size = a.iter().map(|p| p.0.hypot(p.1)).fold(0.0, f64::max);
        let diff = a
            .iter()
            .zip(&b)
            .map(|(p, q)| (p.0 - q.0).hypot(p.1 - q.1))
            .fold(0.0, f64::max);
        assert!(size > 1e-5, "{solver:?}: the orbit grows ({size})");
        assert!(
            diff < 1e-6 * size,
            "{solver:?}: structured vs dense differ by {diff} on an orbit of {size}"
        );
        assert_eq!(steps_a, steps_b, "{solver:?}: same step sequence");
    }
}

#[test]
fn snapshot_restore_continues_bit_for_bit_and_bad_inputs_are_rejected() {
    let model = reference_model();
    let settings = SimSettings::default();
    let mut a = Simulator::new(&model, &settings, 0.0).unwrap();
    a.set_shaft_speed(9000.0).unwrap();
    a.advance_to(1e-3).unwrap();
    let snap = a.state().clone();
    a.advance_to(2e-3).unwrap();
    let mut b = Simulator::new(&model, &settings, 0.0).unwrap();
    b.restore(&snap).unwrap();
    b.advance_to(2e-3).unwrap();
    assert_eq!(a.state(), b.state());

    for bad in [f64::NAN, f64::INFINITY, -1.0, 1e6] {
        let e = a.set_shaft_speed(bad).unwrap_err().to_string();
        assert!(e.contains("shaft_speed") && e.contains("rad/s"), "{e}");
    }
    let t = a.time();
    for bad in [t - 1e-3, f64::NAN, t + 3.2e7] {
        let e = a.advance_to(bad).unwrap_err().to_string();
        assert!(e.contains("t_end"), "{e}");
    }
    assert_eq!(a.time(), t, "a rejected call changes nothing");
    let e = Simulator::new(
        &model,
        &SimSettings {
            relative_tolerance: 0.0,
            ..settings.clone()
        },
        0.0,
    )
    .err()
    .unwrap();
    assert!(e.to_string().contains("relative_tolerance"), "{e}");
}

#[test]
fn seized_bush_runs_as_plain_bearing_with_ring_at_shaft_speed() {
    let mut model = reference_model();
    if let BearingKind::FloatingBush(fb) = &mut model.bearings[1].kind {
        fb.seized = true;
    }
    let mut sim = Simulator::new(&model, &SimSettings::default(), 0.0).unwrap();
    let w = 60_000.0 * std::f64::consts::PI / 30.0;
    sim.set_shaft_speed(w).unwrap();
    sim.advance_to(3e-3).unwrap();
    let tb = sim.outputs().bearings[1];
    assert_eq!(tb.ring_speed_ratio, 1.0);
    assert_eq!(tb.inner_eccentricity, 0.0);
    assert!(
        tb.outer_eccentricity > 0.0 && tb.outer_eccentricity < 1.0,
        "{tb:?}"
    );
    assert!((sim.outputs().bearings[0].ring_speed_ratio - 0.2).abs() < 1e-12);
}

/// A speed ramp (30,000 -> 60,000 rpm in 20 ms, unbalance with its speed-change terms): the
/// Rosenbrock solutions (with their df/dt terms) converge to a tight explicit solution as the
/// tolerance tightens; the rotor angle is the exact integral of the linear speed profile.
#[test]
fn speed_ramp_agrees_across_solvers_and_integrates_the_angle_exactly() {
    use turborotor::transient::SolverKind;
    let rpm = std::f64::consts::PI / 30.0;
    let (w0, w1, span) = (30_000.0 * rpm, 60_000.0 * rpm, 0.02);
    let run = |settings: SimSettings| {
        let mut sim = Simulator::new(&reference_model(), &settings, 0.0).unwrap();
        sim.set_shaft_speed(w0).unwrap();
        sim.advance_to(0.01).unwrap();
        // Ramped in communication steps, like an FMU master with interpolated input.
        let n = 40;
        for k in 1..=n {
            let t = 0.01 + span * k as f64 / n as f64;
            sim.advance_ramp_to(t, w0 + (w1 - w0) * k as f64 / n as f64)
                .unwrap();
        }
        let theta = *sim.state().y.last().unwrap();
        (sim.outputs().clone(), theta)
    };
    let (reference, theta_ref) = run(SimSettings {
        solver: SolverKind::Explicit,
        relative_tolerance: 1e-9,
        ..SimSettings::default()
    });
    let exact_theta = w0 * 0.01 + 0.5 * (w0 + w1) * span;
    assert!(
        (theta_ref / exact_theta - 1.0).abs() < 1e-9,
        "{theta_ref} vs {exact_theta}"
    );
    let scale = reference
        .probes
        .iter()
        .map(|p| p.x.hypot(p.y))
        .fold(0.0, f64::max);
    // Instantaneous states of a start-up transient are phase sensitive: compare at tolerances
    // tight enough to converge (the default ones keep the orbit measures, not the phase).
    for (solver, rtol, bound) in [
        (SolverKind::Rosenbrock, 1e-4, 0.02),
        (SolverKind::Rosenbrock4, 1e-4, 2e-3),
        (SolverKind::Rosenbrock4, 1e-5, 2e-4),
    ] {
        let (out, theta) = run(SimSettings {
            solver,
            relative_tolerance: rtol,
            ..SimSettings::default()
        });
        assert!(
            (theta / exact_theta - 1.0).abs() < 1e-9,
            "{solver:?}: angle {theta}"
        );
        for (a, b) in out.probes.iter().zip(&reference.probes) {
            let d = (a.x - b.x).hypot(a.y - b.y);
            assert!(
                d < bound * scale,
                "{solver:?} rtol {rtol}: probe off by {d} m (scale {scale} m)"
            );
        }
        // The films' state along the ramp (the ring speed is prescribed, so its ratio would
        // only repeat the model): friction power and inner-film eccentricity.
        for (a, b) in out.bearings.iter().zip(&reference.bearings) {
            let friction = (a.friction_power / b.friction_power - 1.0).abs();
            let eps = (a.inner_eccentricity - b.inner_eccentricity).abs();
            assert!(
                friction < bound && eps < bound,
                "{solver:?} rtol {rtol}: friction {} vs {} W, inner eps {} vs {}",
                a.friction_power,
                b.friction_power,
                a.inner_eccentricity,
                b.inner_eccentricity
            );
        }
    }
}

/// The generalised force the right-hand side applies at the zero state of a full-order system
/// with gravity off: every other term (shaft, bearings, gyroscopic, Alford) vanishes there, so
/// M * (the state's acceleration) is the unbalances' load vector. Returns it with the rotor's
/// DOF map. The rotor angle is the last state (no ring states on linear bearings).
fn unbalance_load_vector(
    model: &RotorModel,
    omega: f64,
    omega_dot: f64,
    t: f64,
    theta: f64,
) -> (Rotor, Vec<f64>) {
    use turborotor::ode::OdeSystem;
    use turborotor::system::{RotorBearingSystem, SystemOptions};
    let opts = SystemOptions {
        gravity: 0.0,
        modes: None,
        ..SystemOptions::default()
    };
    let mut sys = RotorBearingSystem::new(model, &opts).unwrap();
    let rotor = Rotor::assemble(model).unwrap();
    let n = rotor.n_dof();
    assert_eq!(sys.state_len(), 2 * n + 1);
    sys.set_speed(omega, omega_dot, 0.0);
    let mut y = vec![0.0; 2 * n + 1];
    y[2 * n] = theta;
    let mut dy = vec![0.0; 2 * n + 1];
    sys.rhs(t, &y, &mut dy).unwrap();
    // The rotor angle's rate is the prescribed speed: the last state is the angle.
    assert!((dy[2 * n] - (omega + omega_dot * t)).abs() <= 1e-12 * omega);
    let acc = &dy[n..2 * n];
    let f = (0..n)
        .map(|r| (0..n).map(|c| rotor.mass[(r, c)] * acc[c]).sum())
        .collect();
    (rotor, f)
}

/// Physics.md D1 / validation data S10: the unbalance force is the reaction of the unbalance
/// mass's acceleration, F = -m d^2/dt^2 (e [cos(theta + phase), sin(theta + phase)]) with
/// theta(t) = theta0 + Omega0 t + Omega' t^2 / 2. The reference differentiates the mass position
/// by a central second difference in time; the speed ramp is steep enough (Omega' comparable to
/// Omega^2: Omega' / Omega^2 = 1.1, 0.63 and 0.33 at the three instants).
#[test]
fn unbalance_force_under_a_speed_ramp_is_the_reaction_of_the_mass_acceleration() {
    let mut model = linear_model();
    let (u, phase) = (3.6e-6, 0.7); // kg m, rad
    let z = model.unbalances[0].z;
    model.unbalances = vec![turborotor::model::Unbalance {
        z,
        magnitude: u,
        phase,
    }];
    let (omega0, omega_dot, theta0) = (300.0, 1.0e5, 0.3);
    let angle = |t: f64| theta0 + omega0 * t + 0.5 * omega_dot * t * t + phase;
    for t in [0.0, 1.0e-3, 2.5e-3] {
        let (rotor, f) = unbalance_load_vector(
            &model,
            omega0,
            omega_dot,
            t,
            theta0 + omega0 * t + 0.5 * omega_dot * t * t,
        );
        let h = 1.0e-6;
        let second = |p: &dyn Fn(f64) -> f64| (p(t + h) - 2.0 * p(t) + p(t - h)) / (h * h);
        let want = [
            -u * second(&|s| angle(s).cos()),
            -u * second(&|s| angle(s).sin()),
        ];
        let scale = want[0].hypot(want[1]);
        let s = rotor.station_at(z).unwrap();
        let (ix, iy) = (rotor.dof(s, Dof::X), rotor.dof(s, Dof::Y));
        for (got, want) in [(f[ix], want[0]), (f[iy], want[1])] {
            assert!(
                (got - want).abs() <= 1e-6 * scale,
                "t = {t}: force {got} N, mass acceleration gives {want} N"
            );
        }
        // The Omega' part is a real share of the force at these instants.
        let omega = omega0 + omega_dot * t;
        assert!(u * omega_dot > 0.3 * u * omega * omega);
        for (i, fi) in f.iter().enumerate() {
            if i != ix && i != iy {
                assert!(fi.abs() <= 1e-9 * scale, "DOF {i} carries {fi} N");
            }
        }
    }
}

/// Validation data S10: the reference unbalance 0.005 oz in (U[kg m] = U[oz in] x 7.20078e-4)
/// gives a rotating load of 134.3 lbf (597.3 N) at 123,000 rpm and 133.8 lbf at 122,800 rpm, at
/// the compressor and at the turbine wheel, 90 degrees apart; checked to half a unit in the last
/// printed digit.
#[test]
fn reference_unbalance_is_a_134_3_lbf_rotating_load_at_123000_rpm() {
    let model = linear_model();
    assert_eq!(model.unbalances.len(), 2);
    let oz_in = 0.028349523125 * 0.0254;
    for u in &model.unbalances {
        assert!((u.magnitude - 0.005 * oz_in).abs() <= 1e-12 * u.magnitude);
    }
    let lbf = 4.4482216152605;
    for (rpm, want_lbf, want_n) in [(123_000.0, 134.3, Some(597.3)), (122_800.0, 133.8, None)] {
        let omega = rpm * std::f64::consts::PI / 30.0;
        let theta = 0.4;
        let (rotor, f) = unbalance_load_vector(&model, omega, 0.0, 0.0, theta);
        let mut directions = vec![];
        for u in &model.unbalances {
            let s = rotor.station_at(u.z).unwrap();
            let (fx, fy) = (f[rotor.dof(s, Dof::X)], f[rotor.dof(s, Dof::Y)]);
            let load = fx.hypot(fy);
            assert!(
                (load / lbf - want_lbf).abs() <= 0.05,
                "{rpm} rpm: {} lbf",
                load / lbf
            );
            if let Some(n) = want_n {
                assert!((load - n).abs() <= 0.05, "{rpm} rpm: {load} N");
            }
            directions.push(fy.atan2(fx));
        }
        // The load points along the mass: theta + phase.
        let wrap = |a: f64| (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI);
        assert!((wrap(directions[0] - theta) - std::f64::consts::PI).abs() < 1e-9);
        assert!(
            (wrap(directions[1] - theta - std::f64::consts::FRAC_PI_2) - std::f64::consts::PI)
                .abs()
                < 1e-9
        );
    }
}
