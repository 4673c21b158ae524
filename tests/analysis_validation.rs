//! Linear analyses against analytic and published values (validation.md S8, S9) and the
//! reference-turbo critical speeds of an independent FE code (resources/reference-turbo.toml).

mod support;

use faer::{c64, Mat};
use std::f64::consts::PI;
use support::*;
use turborotor::analysis::*;
use turborotor::fe::*;

const RPM: f64 = PI / 30.0;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

// ---------------------------------------------------------------- S8: rigid disk on springs

fn s8_system() -> LinearSystem {
    let n = 4;
    let mut m = Mat::<f64>::zeros(n, n);
    let mut k = Mat::<f64>::zeros(n, n);
    let mut g = Mat::<f64>::zeros(n, n);
    for (i, (mi, ki)) in [(1.0, 1e4), (1.0, 1e4), (0.01, 100.0), (0.01, 100.0)]
        .into_iter()
        .enumerate()
    {
        m[(i, i)] = mi;
        k[(i, i)] = ki;
    }
    let d = disk_matrices(1.0, 0.01, 0.02, 1.0);
    for i in 0..4 {
        for j in 0..4 {
            g[(i, j)] = d.gyroscopic[i][j];
        }
    }
    let labels = [Dof::X, Dof::Y, Dof::Alpha, Dof::Beta]
        .into_iter()
        .map(|d| DofLabel {
            body: "disk".into(),
            station: Some(0),
            dof: d,
        })
        .collect();
    let mut b = LinearSystemBuilder::from_matrices(m, k, g, labels, vec![0.0]).unwrap();
    b.add_bearing(
        "translation",
        [0, 1],
        [[0.0, 0.0], [0.0, 0.0]],
        [[2.0, 0.0], [0.0, 2.0]],
    )
    .unwrap();
    b.add_coupling(
        EnergyGroup::Other {
            name: "tilt".into(),
        },
        [2, 3],
        None,
        [[0.0, 0.0], [0.0, 0.0]],
        [[0.01, 0.0], [0.0, 0.01]],
    )
    .unwrap();
    b.add_cross_coupling(0, 100.0).unwrap();
    b.build()
}

#[test]
fn s8_rigid_disk_conventions() {
    let sys = s8_system();
    let modes = damped_modes(&sys, 300.0, EigenOptions::default())
        .unwrap()
        .modes;
    assert_eq!(modes.len(), 4);
    // Ascending: backward tilt 16.228, translations 99.996 (x2), forward tilt 616.228.
    let bt = &modes[0];
    let ft = &modes[3];
    assert!(
        rel(bt.whirl_rad_s, 16.228) < 1e-4 && rel(ft.whirl_rad_s, 616.228) < 1e-5,
        "{} {}",
        bt.whirl_rad_s,
        ft.whirl_rad_s
    );
    // Analytic undamped roots of Id w^2 -/+ Ip Omega w - k_t = 0.
    let (id, ip, om, kt): (f64, f64, f64, f64) = (0.01, 0.02, 300.0, 100.0);
    let wf = (ip * om + ((ip * om).powi(2) + 4.0 * id * kt).sqrt()) / (2.0 * id);
    let wb = (-ip * om + ((ip * om).powi(2) + 4.0 * id * kt).sqrt()) / (2.0 * id);
    assert!(rel(ft.whirl_rad_s, wf) < 1e-5 && rel(bt.whirl_rad_s, wb) < 1e-4);
    assert_eq!(ft.direction, WhirlDirection::Forward);
    assert_eq!(bt.direction, WhirlDirection::Backward);
    assert!(
        (ft.log_dec - 0.00993).abs() < 1e-5 && (bt.log_dec - 0.00993).abs() < 1e-5,
        "{} {}",
        ft.log_dec,
        bt.log_dec
    );
    let (t1, t2) = (&modes[1], &modes[2]);
    assert!(rel(t1.whirl_rad_s, 99.996) < 1e-5 && rel(t2.whirl_rad_s, 99.996) < 1e-5);
    let (fwd, bwd) = if t1.direction == WhirlDirection::Forward {
        (t1, t2)
    } else {
        (t2, t1)
    };
    assert_eq!(fwd.direction, WhirlDirection::Forward);
    assert_eq!(bwd.direction, WhirlDirection::Backward);
    assert!(
        (fwd.log_dec - 0.03142).abs() < 1e-5 && (bwd.log_dec - 0.09425).abs() < 1e-5,
        "{} {}",
        fwd.log_dec,
        bwd.log_dec
    );
    // Direction test Im(conj(X) Y) < 0 for forward, and the log dec / damping ratio relation.
    let s = &fwd.shape[0];
    assert!((s.x.conj() * s.y).im < 0.0 && s.forward_amplitude > s.backward_amplitude);
    for m in &modes {
        let z = m.damping_ratio;
        assert!((m.log_dec - 2.0 * PI * z / (1.0 - z * z).sqrt()).abs() < 1e-12);
    }
}

// ---------------------------------------------------------------- S9: Friswell 5.9.1 / 5.9.5

fn friswell_modes(speed_rpm: f64, c: f64) -> Vec<DampedMode> {
    let model = friswell_591(1e6, c);
    let rotor = Rotor::assemble(&model).unwrap();
    let sys = linear_system_at_speed(&rotor, &model, speed_rpm * RPM, &[]).unwrap();
    damped_modes(
        &sys,
        speed_rpm * RPM,
        EigenOptions {
            n_modes: 6,
            shapes: true,
        },
    )
    .unwrap()
    .modes
}

#[test]
fn friswell_591_natural_frequencies() {
    for (rpm, expect) in [
        (0.0, [86.66, 86.66, 274.31, 274.31, 716.78]),
        (4000.0, [85.39, 87.80, 251.78, 294.71, 600.18]),
    ] {
        let modes = friswell_modes(rpm, 0.0);
        for (m, e) in modes.iter().zip(expect) {
            assert!(
                rel(m.whirl_rad_s, e) < 1e-3,
                "{rpm} rpm: {} vs {e}",
                m.whirl_rad_s
            );
        }
        if rpm > 0.0 {
            // The gyroscopic split: lower member backward, upper forward.
            assert_eq!(modes[0].direction, WhirlDirection::Backward);
            assert_eq!(modes[1].direction, WhirlDirection::Forward);
            assert_eq!(modes[2].direction, WhirlDirection::Backward);
            assert_eq!(modes[3].direction, WhirlDirection::Forward);
        } else {
            assert_eq!(modes[0].direction, WhirlDirection::Unclassified);
        }
    }
}

#[test]
fn friswell_595_damped_bearings() {
    let modes = friswell_modes(0.0, 3000.0);
    let wn = [13.91, 13.91, 48.18, 48.18, 137.06, 137.06];
    let wd = [13.89, 13.89, 46.54, 46.54, 103.22, 103.22];
    for (i, m) in modes.iter().enumerate() {
        assert!(
            rel(m.natural_rad_s / (2.0 * PI), wn[i]) < 1e-2,
            "mode {i}: wn {}",
            m.natural_rad_s / (2.0 * PI)
        );
        assert!(
            rel(m.whirl_rad_s / (2.0 * PI), wd[i]) < 1e-2,
            "mode {i}: wd {}",
            m.whirl_rad_s / (2.0 * PI)
        );
    }
}

// ---------------------------------------------------------------- S9: uniform shafts

/// One-plane Euler-Bernoulli assembly without rotary inertia (the textbook beam).
fn eb_plane(l: f64, d: f64, n: usize) -> (Mat<f64>, Mat<f64>, f64, f64) {
    let mat = friswell_steel();
    let sec = Section::plain(d, 0.0, mat.youngs_modulus, mat.shear_modulus, mat.density);
    let le = l / n as f64;
    let ei = mat.youngs_modulus * sec.stiffness_inertia();
    let ra = mat.density * sec.mass_area();
    let p = plane_matrices(ei, ra, 0.0, le, 0.0);
    let nd = 2 * (n + 1);
    let mut k = Mat::<f64>::zeros(nd, nd);
    let mut m = Mat::<f64>::zeros(nd, nd);
    for e in 0..n {
        for i in 0..4 {
            for j in 0..4 {
                k[(2 * e + i, 2 * e + j)] += p.stiffness[i][j];
                m[(2 * e + i, 2 * e + j)] += p.translational_mass[i][j];
            }
        }
    }
    (m, k, ei, ra)
}

#[test]
fn simply_supported_euler_bernoulli() {
    let (l, n) = (1.0, 40);
    let (m, k, ei, ra) = eb_plane(l, 0.05, n);
    let w = undamped_natural_frequencies(&m, &k, &[0, 2 * n]).unwrap();
    for i in 1..=4 {
        let exact = (i as f64 * PI / l).powi(2) * (ei / ra).sqrt();
        assert!(
            rel(w[i - 1], exact) < 1e-5,
            "n = {i}: {} vs {exact}",
            w[i - 1]
        );
    }
}

#[test]
fn simply_supported_timoshenko_exact_frequency_equation() {
    // L/d = 10 so that shear and rotary inertia matter (about 1 % on mode 1).
    let (l, d, n) = (1.0, 0.1, 40);
    let mat = friswell_steel();
    let rotor = Rotor::assemble(&uniform_shaft(l, d, n, mat.clone())).unwrap();
    let sec = Section::plain(d, 0.0, mat.youngs_modulus, mat.shear_modulus, mat.density);
    let fixed: Vec<usize> = vec![0, 1, 4 * n, 4 * n + 1];
    let w = undamped_natural_frequencies(&rotor.mass, &rotor.stiffness, &fixed).unwrap();
    let (e, g, rho) = (mat.youngs_modulus, mat.shear_modulus, mat.density);
    let (a, i_, kap) = (sec.mass_area(), sec.stiffness_inertia(), sec.shear_factor());
    for mode in 1..=4 {
        let kk = mode as f64 * PI / l;
        // rho^2 I/(kappa G) w^4 - (rho I k^2 (1 + E/(kappa G)) + rho A) w^2 + E I k^4 = 0, lower root.
        let qa = rho * rho * i_ / (kap * g);
        let qb = -(rho * i_ * kk * kk * (1.0 + e / (kap * g)) + rho * a);
        let qc = e * i_ * kk.powi(4);
        let w2 = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let exact = w2.sqrt();
        let eb = kk * kk * (e * i_ / (rho * a)).sqrt();
        let tol = if mode == 1 { 1e-5 } else { 1e-3 };
        // Each frequency appears in both planes.
        for got in [w[2 * mode - 2], w[2 * mode - 1]] {
            assert!(
                rel(got, exact) < tol,
                "mode {mode}: {got} vs {exact} (EB {eb})"
            );
        }
        assert!(rel(exact, eb) > 0.005, "test must be sensitive to shear");
    }
}

#[test]
fn free_free_rigid_body_modes_and_first_flexible() {
    let (l, d, n) = (1.0, 0.05, 40);
    let rotor = Rotor::assemble(&uniform_shaft(l, d, n, friswell_steel())).unwrap();
    let w = undamped_natural_frequencies(&rotor.mass, &rotor.stiffness, &[]).unwrap();
    for r in &w[..4] {
        assert!(r.abs() < 1e-5 * w[4], "rigid-body mode {r} vs {}", w[4]);
    }
    assert!(w[4] > 0.9 * w[5] && w[4] < 1.1e0 * w[5]);
    let (m, k, ei, ra) = eb_plane(l, d, n);
    let w = undamped_natural_frequencies(&m, &k, &[]).unwrap();
    assert!(w[0].abs() < 1e-5 * w[2] && w[1].abs() < 1e-5 * w[2]);
    let exact = (4.730040745f64 / l).powi(2) * (ei / ra).sqrt();
    assert!(rel(w[2], exact) < 1e-5, "{} vs {exact}", w[2]);
}

// ---------------------------------------------------------------- reference turbo criticals

const K_REF: f64 = 25_000.0 * LBF_PER_IN;

#[test]
fn reference_turbo_critical_speeds_and_energies() {
    assert!(rel(K_REF, 4.378e6) < 1e-3);
    let rotor = Rotor::assemble(&reference_turbo(K_REF)).unwrap();
    let cs = critical_speeds(&rotor, K_REF, 3).unwrap();
    assert_eq!(cs.bearings.len(), 2);
    let expect_rpm = [18_999.0, 23_866.0, 103_159.0];
    // (shaft, compressor bearing, turbine bearing) in %.
    let expect_energy = [[15.3, 30.4, 54.3], [63.9, 18.6, 17.5], [80.8, 18.4, 0.9]];
    for (i, m) in cs.modes.iter().enumerate() {
        // To half a unit in the last printed digit (as `critical-speeds` prints them).
        assert!(
            (m.rpm - expect_rpm[i]).abs() <= 0.5,
            "mode {i}: {} rpm vs {}",
            m.rpm,
            expect_rpm[i]
        );
        let e = &m.energy;
        let got = [
            100.0 * e.shaft,
            100.0 * e.bearing("compressor_bearing").unwrap(),
            100.0 * e.bearing("turbine_bearing").unwrap(),
        ];
        for j in 0..3 {
            assert!(
                (got[j] - expect_energy[i][j]).abs() <= 0.05 + 1e-9,
                "mode {i}: energy {got:?} vs {:?}",
                expect_energy[i]
            );
        }
        assert!((e.sum() - 1.0).abs() < 1e-12);
        let regions: f64 = e.regions.iter().map(|r| r.1).sum();
        assert!((regions - e.shaft).abs() < 1e-12);
        assert!((e.elements.iter().sum::<f64>() - e.shaft).abs() < 1e-12);
    }
    // Mode shapes: wheels out of phase in mode 1, in phase in mode 2.
    let wheel = |m: &CriticalSpeed, st: usize| m.shape[st].displacement;
    let (cw, tw) = (10, 43);
    assert!(wheel(&cs.modes[0], cw) * wheel(&cs.modes[0], tw) < 0.0);
    assert!(wheel(&cs.modes[1], cw) * wheel(&cs.modes[1], tw) > 0.0);
    // Mode 3: the compressor overhang holds nearly all shaft strain energy.
    let e3 = &cs.modes[2].energy;
    assert!(e3.region("compressor_overhang").unwrap() / e3.shaft > 0.94);
}

#[test]
fn critical_speeds_are_fixed_points_of_the_damped_eigen_whirl() {
    let rotor = Rotor::assemble(&reference_turbo(K_REF)).unwrap();
    let cs = critical_speeds(&rotor, K_REF, 3).unwrap();
    let sys = isotropic_bearing_system(&rotor, K_REF, 0.0, None).unwrap();
    for c in &cs.modes {
        let dm = damped_modes(&sys, c.speed_rad_s, EigenOptions::default()).unwrap();
        // Undamped and conservative: every mode must come out neutral (tests solver accuracy).
        for m in dm.modes.iter().take(10) {
            assert!(
                m.log_dec.abs() < 1e-6,
                "undamped mode at {} rad/s has log dec {}",
                m.whirl_rad_s,
                m.log_dec
            );
        }
        let best = dm
            .modes
            .iter()
            .filter(|m| m.direction == WhirlDirection::Forward)
            .map(|m| rel(m.whirl_rad_s, c.speed_rad_s))
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 1e-8,
            "no forward whirl at Omega = {} rad/s (closest rel {best})",
            c.speed_rad_s
        );
    }
}

#[test]
fn reference_turbo_mesh_convergence() {
    let coarse =
        critical_speeds(&Rotor::assemble(&reference_turbo(K_REF)).unwrap(), K_REF, 3).unwrap();
    let fine = critical_speeds(
        &Rotor::assemble(&reference_turbo_refined(3, K_REF, 0.0)).unwrap(),
        K_REF,
        3,
    )
    .unwrap();
    for (a, b) in coarse.modes.iter().zip(&fine.modes) {
        assert!(rel(a.rpm, b.rpm) < 0.005, "{} vs {}", a.rpm, b.rpm);
    }
}

#[test]
fn critical_speed_map_is_consistent() {
    let rotor = Rotor::assemble(&reference_turbo(K_REF)).unwrap();
    let map = critical_speed_map(&rotor, 1e5, 1e9, 9, 3).unwrap();
    assert_eq!(map.len(), 9);
    for w in map.windows(2) {
        for (a, b) in w[0].speeds_rad_s.iter().zip(&w[1].speeds_rad_s) {
            assert!(b >= a, "criticals must not fall with bearing stiffness");
        }
    }
    let direct = critical_speeds(&rotor, map[4].bearing_stiffness, 3).unwrap();
    for (a, b) in map[4].speeds_rad_s.iter().zip(&direct.modes) {
        assert!(rel(*a, b.speed_rad_s) < 1e-12);
    }
}

// ---------------------------------------------------------------- damped eigen on the turbo

fn turbo_system() -> (Rotor, LinearSystem) {
    let model = reference_turbo_refined(1, K_REF, 200.0);
    let rotor = Rotor::assemble(&model).unwrap();
    let sys = linear_system_at_speed(&rotor, &model, 100_000.0 * RPM, &[]).unwrap();
    (rotor, sys)
}

#[test]
fn eigen_residuals_and_energy_sums() {
    let (_, sys) = turbo_system();
    let speed = 100_000.0 * RPM;
    let a = state_matrix(&sys, speed).unwrap();
    let dm = damped_modes(
        &sys,
        speed,
        EigenOptions {
            n_modes: 12,
            shapes: true,
        },
    )
    .unwrap();
    let n = sys.n_dof();
    let anorm = (0..2 * n)
        .map(|i| (0..2 * n).map(|j| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    for m in &dm.modes {
        let lam = m.eigenvalue;
        let v: Vec<c64> = m
            .vector
            .iter()
            .copied()
            .chain(m.vector.iter().map(|x| *x * lam))
            .collect();
        let mut res = 0.0f64;
        for i in 0..2 * n {
            let mut s = -lam * v[i];
            for j in 0..2 * n {
                s += v[j] * a[(i, j)];
            }
            res = res.max(s.norm());
        }
        let vn = v.iter().map(|x| x.norm()).fold(0.0, f64::max);
        assert!(
            res < 1e-9 * anorm * vn,
            "residual {res} (|A| {anorm}, |v| {vn})"
        );
        assert!((m.energy.sum() - 1.0).abs() < 1e-10);
    }
}

#[test]
fn reduced_eigen_matches_full() {
    let (_, sys) = turbo_system();
    let speed = 100_000.0 * RPM;
    let full = damped_modes(
        &sys,
        speed,
        EigenOptions {
            n_modes: 6,
            shapes: true,
        },
    )
    .unwrap();
    let basis = ModalBasis::new(&sys, 40).unwrap();
    let red = damped_modes_reduced(
        &sys,
        &basis,
        speed,
        EigenOptions {
            n_modes: 6,
            shapes: true,
        },
    )
    .unwrap();
    for (a, b) in full.modes.iter().zip(&red.modes) {
        assert!(
            rel(b.whirl_rad_s, a.whirl_rad_s) < 1e-4,
            "{} vs {}",
            b.whirl_rad_s,
            a.whirl_rad_s
        );
        assert!(
            (b.log_dec - a.log_dec).abs() < 1e-3 * a.log_dec.abs().max(0.01),
            "{} vs {}",
            b.log_dec,
            a.log_dec
        );
        assert_eq!(a.direction, b.direction);
    }
}

#[test]
fn alford_destabilises_forward_modes() {
    let model = reference_turbo_refined(1, K_REF, 200.0);
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = 50_000.0 * RPM;
    let with = isotropic_bearing_system(&rotor, K_REF, 200.0, Some(speed)).unwrap();
    let without = isotropic_bearing_system(&rotor, K_REF, 200.0, None).unwrap();
    let a = damped_modes(
        &with,
        speed,
        EigenOptions {
            n_modes: 4,
            shapes: true,
        },
    )
    .unwrap();
    let b = damped_modes(
        &without,
        speed,
        EigenOptions {
            n_modes: 4,
            shapes: true,
        },
    )
    .unwrap();
    for (x, y) in a.modes.iter().zip(&b.modes) {
        assert_eq!(x.direction, y.direction);
        match x.direction {
            WhirlDirection::Forward => assert!(x.log_dec < y.log_dec),
            WhirlDirection::Backward => assert!(x.log_dec > y.log_dec),
            _ => {}
        }
    }
}

#[test]
fn campbell_synchronous_crossings_match_critical_speeds() {
    let rotor = Rotor::assemble(&reference_turbo(K_REF)).unwrap();
    let cs = critical_speeds(&rotor, K_REF, 2).unwrap();
    let sys = isotropic_bearing_system(&rotor, K_REF, 0.0, None).unwrap();
    let speeds: Vec<f64> = (0..=60).map(|i| 1000.0 * RPM * i as f64).collect();
    let opts = CampbellOptions {
        n_modes: 6,
        reduction_modes: Some(40),
        directions: true,
        orders: vec![1.0, 2.0],
    };
    let c = campbell(&sys, &speeds, &opts).unwrap();
    assert_eq!(c.points.len(), speeds.len());
    let fwd: Vec<&Crossing> = c
        .crossings
        .iter()
        .filter(|x| x.order == 1.0 && x.direction == WhirlDirection::Forward)
        .collect();
    for crit in &cs.modes {
        let best = fwd
            .iter()
            .map(|x| rel(x.speed_rad_s, crit.speed_rad_s))
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 2e-3,
            "critical {} rpm not found among forward 1x crossings",
            crit.rpm
        );
    }
    // A 2x crossing of the first mode lies at roughly half its frequency.
    assert!(c
        .crossings
        .iter()
        .any(|x| x.order == 2.0 && (x.whirl_rad_s - 2.0 * x.speed_rad_s).abs() < 1e-9));
}

#[test]
fn builder_errors_and_interpolation() {
    let mut model = reference_turbo(K_REF);
    if let turborotor::model::BearingKind::Linear(lb) = &mut model.bearings[0].kind {
        lb.table.push(turborotor::model::LinearCoefficients {
            speed: 1000.0,
            k: [[3.0 * K_REF, 0.0], [0.0, 3.0 * K_REF]],
            c: [[0.0; 2]; 2],
        });
        let (k, _) = interpolate_linear_bearing(lb, 250.0).unwrap();
        assert!(rel(k[0][0], 1.5 * K_REF) < 1e-12);
        let (k, _) = interpolate_linear_bearing(lb, 5000.0).unwrap();
        assert!(rel(k[1][1], 3.0 * K_REF) < 1e-12);
    }
    let rotor = Rotor::assemble(&model).unwrap();
    let sys = linear_system_at_speed(&rotor, &model, 500.0, &[]).unwrap();
    let x = rotor.dof(rotor.bearings[0].station, Dof::X);
    assert!(rel(sys.extra_stiffness[(x, x)], 2.0 * K_REF) < 1e-12);
    model.bearings[1].kind =
        turborotor::model::BearingKind::PlainJournal(turborotor::model::PlainJournal {
            diameter: 0.01,
            length: 0.005,
            clearance: 2e-5,
            viscosity: 0.01,
        });
    let err = linear_system_at_speed(&rotor, &model, 500.0, &[]).unwrap_err();
    assert!(err.to_string().contains("turbine_bearing"), "{err}");
    let ext = BearingCoefficients {
        name: "turbine_bearing".into(),
        k: [[K_REF, 0.0], [0.0, K_REF]],
        c: [[0.0; 2]; 2],
    };
    assert!(linear_system_at_speed(&rotor, &model, 500.0, &[ext]).is_ok());
}

#[test]
fn parsed_reference_model_matches_the_hand_built_copy() {
    // The model file (parsed) and the hand-built copy must give the same rotor and criticals.
    let parsed = turborotor::model::reference_model();
    let a = critical_speeds(&Rotor::assemble(&parsed).unwrap(), K_REF, 3).unwrap();
    let b = critical_speeds(&Rotor::assemble(&reference_turbo(K_REF)).unwrap(), K_REF, 3).unwrap();
    assert_eq!(
        a.bearings.iter().map(|x| x.station).collect::<Vec<_>>(),
        b.bearings.iter().map(|x| x.station).collect::<Vec<_>>()
    );
    for (x, y) in a.modes.iter().zip(&b.modes) {
        assert!(rel(x.rpm, y.rpm) < 1e-6, "{} vs {}", x.rpm, y.rpm);
    }
}
