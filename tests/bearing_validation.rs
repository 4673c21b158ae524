//! Validation of the bearing layer against validation.md (S1, S2, S5, S6) and physics.md
//! invariants: single films, their coefficients and contact, and the floating-bush element.
//! Films in series, the oil law, the full Jacobians and the composite models are in
//! `bearing_models_validation.rs`.

#[path = "support/bearing_data.rs"]
mod bearing_data;

use bearing_data::*;
use turborotor::bearing::{Film, FilmKinematics, FilmOptions};

/// Printed values have 10 significant digits: compare at 1e-9 relative, absolute for zeros.
fn assert_s2(label: &str, got: f64, want: f64, abs_floor: f64) {
    assert!(
        (got - want).abs() <= 1e-9 * want.abs() + abs_floor,
        "{label}: got {got:.12e}, want {want:.12e}"
    );
}

#[test]
fn s2_spot_values_all_rows() {
    let film = s2_film();
    let opts = FilmOptions::default();
    for (i, r) in S2.iter().enumerate() {
        let out = film.response(&s2_kin(r), &opts);
        assert_s2(&format!("row {} Fx", i + 1), out.fx, r.fx, 1e-12);
        assert_s2(&format!("row {} Fy", i + 1), out.fy, r.fy, 1e-12);
        assert_s2(
            &format!("row {} T_inner", i + 1),
            out.torque_inner,
            r.ti,
            1e-16,
        );
        assert_s2(
            &format!("row {} T_outer", i + 1),
            out.torque_outer,
            r.to,
            1e-16,
        );
        assert!(!out.clamped && !out.in_contact);
    }
}

#[test]
fn s2_torque_identity() {
    let film = s2_film();
    let opts = FilmOptions::default();
    for k in invariant_states() {
        let out = film.response(&k, &opts);
        let e = k.x.hypot(k.y);
        let sum = out.torque_inner + out.torque_outer + e * out.tangential_force;
        let scale = out.torque_inner.abs() + out.torque_outer.abs() + 1e-12;
        assert!(
            sum.abs() <= 1e-12 * scale,
            "identity residual {sum:e} at {k:?}"
        );
    }
}

#[test]
fn s2_only_the_spin_sum_matters_for_the_force() {
    let film = s2_film();
    let opts = FilmOptions::default();
    for k in invariant_states() {
        let a = film.response(&k, &opts);
        for &d in &[1234.5, -5000.0] {
            let k2 = FilmKinematics {
                omega_inner: k.omega_inner + d,
                omega_outer: k.omega_outer - d,
                ..k
            };
            let b = film.response(&k2, &opts);
            let s = a.fx.hypot(a.fy).max(1e-9);
            assert!(
                (a.fx - b.fx).abs() <= 1e-12 * s && (a.fy - b.fy).abs() <= 1e-12 * s,
                "{k:?}"
            );
        }
    }
}

#[test]
fn s2_steady_fixed_sleeve_closed_forms() {
    let film = s2_film();
    let opts = FilmOptions::default();
    let (mu, r, l, c) = (film.viscosity, film.radius, film.length, film.clearance);
    let omega = 9000.0;
    for &eps in &[1e-6, 0.05, 0.2, 0.5, 0.7, 0.9, 0.98] {
        for &ang in &[0.0, 1.0, -2.5] {
            let k = FilmKinematics {
                x: eps * c * f64::cos(ang),
                y: eps * c * f64::sin(ang),
                vx: 0.0,
                vy: 0.0,
                omega_inner: omega,
                omega_outer: 0.0,
            };
            let out = film.response(&k, &opts);
            let q = 1.0 - eps * eps;
            let fr = -mu * omega * r * l.powi(3) * eps * eps / (c * c * q * q);
            let ft = PI * mu * omega * r * l.powi(3) * eps / (4.0 * c * c * q.powf(1.5));
            let w = mu * omega * r * l.powi(3) / (4.0 * c * c)
                * eps
                * (16.0 * eps * eps + PI * PI * q).sqrt()
                / (q * q);
            assert_rel("F_r", out.radial_force, fr, 1e-10);
            assert_rel("F_t", out.tangential_force, ft, 1e-10);
            assert_rel("W", out.fx.hypot(out.fy), w, 1e-10);
        }
    }
}

use std::f64::consts::PI;

#[test]
fn s2_centred_squeeze_and_pure_squeeze() {
    let film = s2_film();
    let opts = FilmOptions::default();
    let (mu, r, l, c) = (film.viscosity, film.radius, film.length, film.clearance);
    let c0 = 0.5 * PI * mu * r * l.powi(3) / c.powi(3);
    for &(vx, vy) in &[(0.01, 0.0), (-0.02, 0.03), (0.0, -0.005)] {
        for &(x, y) in &[(0.0, 0.0), (1e-19, -2e-19)] {
            let out = film.response(
                &FilmKinematics {
                    x,
                    y,
                    vx,
                    vy,
                    omega_inner: 0.0,
                    omega_outer: 0.0,
                },
                &opts,
            );
            assert_rel("Fx", out.fx, -c0 * vx, 1e-9);
            assert_rel("Fy", out.fy, -c0 * vy, 1e-9);
        }
    }
    // Pure radial squeeze at eps > 0 (physics.md A.4): positive region is the closing half.
    for &eps in &[0.1, 0.5, 0.85] {
        let edot_c = 0.02; // m/s, away from the centre
        let k = FilmKinematics {
            x: 0.0,
            y: eps * c,
            vx: 0.0,
            vy: edot_c,
            omega_inner: 0.0,
            omega_outer: 0.0,
        };
        let out = film.response(&k, &opts);
        let edot = edot_c / c;
        let q = 1.0 - eps * eps;
        let want = -(mu * r * l.powi(3) / (c * c))
            * edot
            * ((1.0 + 2.0 * eps * eps) * (PI + 2.0 * eps.asin()) / q.sqrt() + 6.0 * eps)
            / (2.0 * q * q);
        assert_rel("squeeze F_r", out.radial_force, want, 1e-10);
        assert!(out.tangential_force.abs() < 1e-10 * want.abs());
    }
}

#[test]
fn s2_power_loss_equals_mechanical_power_removed() {
    let film = s2_film();
    let opts = FilmOptions::default();
    for k in invariant_states() {
        let out = film.response(&k, &opts);
        let delivered = out.fx * k.vx
            + out.fy * k.vy
            + out.torque_inner * k.omega_inner
            + out.torque_outer * k.omega_outer;
        let scale = out.power_loss.abs()
            + (out.fx * k.vx).abs()
            + (out.torque_inner * k.omega_inner).abs()
            + 1e-12;
        assert!(
            (out.power_loss + delivered).abs() <= 1e-11 * scale,
            "{k:?}: {} vs {}",
            out.power_loss,
            -delivered
        );
        assert!(out.power_loss >= 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// Analytic Jacobian vs central finite differences

fn fd_jacobian(film: &Film, k: &FilmKinematics, opts: &FilmOptions) -> [[f64; 4]; 2] {
    let hp = 1e-5 * film.clearance;
    let hv = 1e-5
        * (k.vx.hypot(k.vy) + film.clearance * (k.omega_inner.abs() + k.omega_outer.abs()))
            .max(1e-6);
    let mut j = [[0.0; 4]; 2];
    for col in 0..4 {
        let h = if col < 2 { hp } else { hv };
        let shift = |d: f64| {
            let mut q = *k;
            match col {
                0 => q.x += d,
                1 => q.y += d,
                2 => q.vx += d,
                _ => q.vy += d,
            }
            film.response(&q, opts)
        };
        let p = shift(h);
        let m = shift(-h);
        j[0][col] = (p.fx - m.fx) / (2.0 * h);
        j[1][col] = (p.fy - m.fy) / (2.0 * h);
    }
    j
}

fn assert_jacobian(film: &Film, k: &FilmKinematics, opts: &FilmOptions, tol: f64) {
    let an = film.force_jacobian(k, opts);
    let fd = fd_jacobian(film, k, opts);
    // Compare each block (position, velocity) relative to its largest entry.
    for (lo, hi) in [(0, 2), (2, 4)] {
        let mut big = 0.0f64;
        for r in 0..2 {
            for c in lo..hi {
                big = big.max(fd[r][c].abs());
            }
        }
        for r in 0..2 {
            for c in lo..hi {
                assert!(
                    (an[r][c] - fd[r][c]).abs() <= tol * big + 1e-9,
                    "J[{r}][{c}] analytic {} vs FD {} at {k:?}",
                    an[r][c],
                    fd[r][c]
                );
            }
        }
    }
}

#[test]
fn analytic_jacobian_matches_central_differences() {
    let film = s2_film();
    let opts = FilmOptions::default();
    for k in invariant_states() {
        if k.vx == 0.0 && k.vy == 0.0 && k.omega_inner + k.omega_outer == 0.0 {
            continue; // no pressure at all: F is not differentiable there (half-film flips)
        }
        assert_jacobian(&film, &k, &opts, 1e-6);
    }
    // Pressure-term and centred states, clamped and in-contact states away from the kinks.
    let c = film.clearance;
    for &(x, y, vx, vy, wi, wo) in &[
        (0.997, 0.01, 0.01, -0.02, 10000.0, 1000.0),
        (-0.2, 1.01, 0.02, 0.01, 10000.0, 1000.0),
        (0.7, 0.75, -0.01, 0.0, 3000.0, -1000.0),
    ] {
        let k = FilmKinematics {
            x: x * c,
            y: y * c,
            vx,
            vy,
            omega_inner: wi,
            omega_outer: wo,
        };
        assert_jacobian(&film, &k, &opts, 1e-6);
    }
}

/// validation.md S7: centred short film C = c0 I, K = c0 wbar [[0, 1], [-1, 0]]. At the centre
/// the force is C1 but not C2 (F_r ~ e^2), so it is compared with the analytic limit instead of FD.
#[test]
fn s7_centred_film_jacobian_limit() {
    let film = s2_film();
    let opts = FilmOptions::default();
    let c0 = film.centred_damping();
    for &(x, y, wi, wo) in &[
        (0.0, 0.0, 10000.0, 0.0),
        (3e-15, -1e-15, 10000.0, 2000.0),
        (0.0, 0.0, -4000.0, 1000.0),
    ] {
        let k = FilmKinematics {
            x,
            y,
            vx: 0.0,
            vy: 0.0,
            omega_inner: wi,
            omega_outer: wo,
        };
        let j = film.force_jacobian(&k, &opts);
        let wbar = 0.5 * (wi + wo);
        let kxy = c0 * wbar;
        let want = [[0.0, -kxy, -c0, 0.0], [kxy, 0.0, 0.0, -c0]];
        for r in 0..2 {
            for col in 0..4 {
                let s = if col < 2 { kxy.abs() } else { c0 };
                assert!(
                    (j[r][col] - want[r][col]).abs() <= 1e-6 * s,
                    "J[{r}][{col}] = {} want {}",
                    j[r][col],
                    want[r][col]
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Near-contact model

fn at_ratio(film: &Film, ratio: f64, ang: f64, vx: f64, vy: f64) -> FilmKinematics {
    let e = ratio * film.clearance;
    FilmKinematics {
        x: e * ang.cos(),
        y: e * ang.sin(),
        vx,
        vy,
        omega_inner: 10000.0,
        omega_outer: 2000.0,
    }
}

fn all_finite(r: &turborotor::bearing::FilmResponse) -> bool {
    [
        r.fx,
        r.fy,
        r.radial_force,
        r.tangential_force,
        r.torque_inner,
        r.torque_outer,
        r.couette_torque,
        r.power_loss,
        r.min_thickness,
    ]
    .iter()
    .all(|v| v.is_finite())
}

#[test]
fn contact_model_is_finite_continuous_and_repelling() {
    let film = s2_film();
    let opts = FilmOptions::default();
    let em = opts.max_eccentricity_ratio;
    for &(ang, vx, vy) in &[(-1.2, 0.0, 0.0), (0.4, 0.01, -0.02), (2.8, -0.03, 0.0)] {
        // Continuity across both switching points.
        for &limit in &[em, 1.0] {
            let below = film.response(&at_ratio(&film, limit - 1e-10, ang, vx, vy), &opts);
            let at = film.response(&at_ratio(&film, limit, ang, vx, vy), &opts);
            let above = film.response(&at_ratio(&film, limit + 1e-10, ang, vx, vy), &opts);
            for r in [&below, &at, &above] {
                assert!(all_finite(r));
            }
            let s = at.fx.hypot(at.fy);
            for r in [&below, &above] {
                assert!(
                    (r.fx - at.fx).hypot(r.fy - at.fy) <= 1e-6 * s,
                    "jump at {limit}: {below:?} {above:?}"
                );
                assert!((r.torque_inner - at.torque_inner).abs() <= 1e-6 * at.torque_inner.abs());
            }
            assert!(!below.clamped && above.clamped || limit == 1.0);
            assert!(!below.in_contact && (limit < 1.0 || above.in_contact));
        }
        // Deep into contact: finite, repelling, growing with penetration, identity still exact.
        let mut last = 0.0;
        for &ratio in &[1.0001, 1.01, 1.1, 2.0, 10.0, 1e4] {
            let k = at_ratio(&film, ratio, ang, vx, vy);
            let r = film.response(&k, &opts);
            assert!(all_finite(&r) && r.in_contact && r.clamped);
            assert!(r.radial_force < 0.0, "not repelling at {ratio}");
            assert!(-r.radial_force > last);
            last = -r.radial_force;
            assert_eq!(r.min_thickness, 0.0);
            let e = k.x.hypot(k.y);
            assert!((r.penetration - (e - film.clearance)).abs() <= 1e-12 * e);
            let sum = r.torque_inner + r.torque_outer + e * r.tangential_force;
            assert!(
                sum.abs()
                    <= 1e-9
                        * (r.torque_inner.abs()
                            + r.torque_outer.abs()
                            + e * r.tangential_force.abs())
            );
            assert!(r.power_loss >= 0.0);
        }
    }
}

#[test]
fn contact_friction_opposes_slip() {
    let film = s2_film();
    let opts = FilmOptions {
        contact_friction: 0.3,
        ..FilmOptions::default()
    };
    let c = film.clearance;
    // Journal spinning forward, sleeve fixed, rubbing at the bottom: friction on the journal is -e_t.
    let k = FilmKinematics {
        x: 0.0,
        y: -1.02 * c,
        vx: 0.0,
        vy: 0.0,
        omega_inner: 10000.0,
        omega_outer: 0.0,
    };
    let with = film.response(&k, &opts);
    let without = film.response(
        &k,
        &FilmOptions {
            contact_friction: 0.0,
            ..opts
        },
    );
    let normal = opts.contact_stiffness * 0.02 * c;
    let friction = with.tangential_force - without.tangential_force;
    let slip = film.radius * 10000.0;
    let g = slip / slip.hypot(opts.friction_regularisation_speed);
    assert_rel("rub friction", friction, -0.3 * normal * g, 1e-12);
    // It brakes the journal spin and drives the sleeve.
    assert!(with.torque_inner < without.torque_inner);
    assert!(with.torque_outer > without.torque_outer);
    assert!(with.power_loss > without.power_loss);
}

#[test]
fn film_rejects_bad_parameters_with_a_message() {
    let err = Film::new(4e-3, 5e-3, -1e-6, 0.01).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("clearance") && msg.contains("-0.000001"),
        "{msg}"
    );
    assert!(Film::new(f64::NAN, 5e-3, 1e-6, 0.01).is_err());
    let bad = FilmOptions {
        max_eccentricity_ratio: 1.0,
        ..FilmOptions::default()
    };
    assert!(bad
        .validate()
        .unwrap_err()
        .to_string()
        .contains("max_eccentricity_ratio"));
    assert!(FilmOptions::default().validate().is_ok());
}

// ---------------------------------------------------------------------------------------------
// S1: short plain bearing static relations and coefficients

use turborotor::bearing::coefficients as coef;

#[rustfmt::skip]
const S1: [[f64; 10]; 9] = [
    [0.1, 3.1101, 82.708, 2.531, 9.758, -10.381, 1.328, 19.790, -2.532, 20.487],
    [0.2, 1.4489, 75.431, 2.485, 4.520, -5.763, 1.498, 9.587, -2.492, 10.980],
    [0.3, 0.8551, 68.178, 2.413, 2.625, -4.482, 1.795, 6.061, -2.427, 8.153],
    [0.4, 0.5355, 60.940, 2.319, 1.571, -4.048, 2.249, 4.216, -2.343, 7.022],
    [0.5, 0.3332, 53.680, 2.210, 0.858, -3.977, 2.923, 3.054, -2.245, 6.615],
    [0.6, 0.1964, 46.321, 2.092, 0.307, -4.138, 3.951, 2.239, -2.138, 6.651],
    [0.7, 0.1036, 38.704, 1.970, -0.173, -4.535, 5.659, 1.624, -2.027, 7.099],
    [0.8, 0.0436, 30.500, 1.848, -0.674, -5.326, 9.042, 1.128, -1.915, 8.177],
    [0.9, 0.0104, 20.826, 1.729, -1.421, -7.264, 19.096, 0.687, -1.806, 10.998],
];

#[test]
fn s1_table_closed_forms_to_printed_precision() {
    for row in &S1 {
        let eps = row[0];
        let ss = coef::ocvirk_number(eps).unwrap();
        assert_printed("S_s", ss, row[1], 4);
        assert_printed(
            "attitude",
            coef::attitude_angle(eps).unwrap().to_degrees(),
            row[2],
            3,
        );
        let bar = coef::short_bearing_coefficients(eps).unwrap();
        let got = [
            bar.k[0][0],
            bar.k[0][1],
            bar.k[1][0],
            bar.k[1][1],
            bar.b[0][0],
            bar.b[0][1],
            bar.b[1][1],
        ];
        for (i, g) in got.iter().enumerate() {
            assert_printed(&format!("eps {eps} coefficient {i}"), *g, row[3 + i], 3);
        }
        assert_eq!(bar.b[0][1], bar.b[1][0]);
        // The quartic inverts the Ocvirk number.
        assert_rel(
            "eps from S_s",
            coef::eccentricity_from_ocvirk(ss).unwrap(),
            eps,
            1e-12,
        );
        // Raimondi-Boyd number at L/D = 1/2 (validation.md S4 Ocvirk column: S = 4 S_s / pi).
        assert_rel(
            "S",
            coef::sommerfeld_number(eps, 0.5).unwrap(),
            4.0 * ss / PI,
            1e-14,
        );
    }
    // Lund load frame example at eps = 0.5.
    let bar = coef::short_bearing_coefficients(0.5).unwrap();
    let k = coef::to_load_frame(&bar.k);
    let b = coef::to_load_frame(&bar.b);
    let want_k = [[2.9233, 3.9766], [-0.8577, 2.2099]];
    let want_b = [[6.6148, 2.245], [2.245, 3.0539]];
    for i in 0..2 {
        for j in 0..2 {
            assert_printed("K'", k[i][j], want_k[i][j], 4);
            let dec = if want_b[i][j] == 2.245 { 3 } else { 4 };
            assert_printed("B'", b[i][j], want_b[i][j], dec);
        }
    }
}

fn s1_nonlinear_check(film: &Film, load: f64, omega_j: f64, omega_b: f64) {
    let op = coef::static_operating_point(film, load, omega_j, omega_b).unwrap();
    let kin = FilmKinematics {
        x: op.x,
        y: op.y,
        vx: 0.0,
        vy: 0.0,
        omega_inner: omega_j,
        omega_outer: omega_b,
    };
    let opts = FilmOptions::default();
    let out = film.response(&kin, &opts);
    // The nonlinear film carries the load at the closed-form position.
    assert!(out.fx.abs() <= 1e-9 * load, "Fx = {}", out.fx);
    assert_rel("Fy = W", out.fy, load, 1e-9);
    // Analytic linearisation equals the closed form; FD of the nonlinear forces to 1e-6.
    let lin = coef::linearise(film, &kin, &opts);
    let fd = fd_jacobian(film, &kin, &opts);
    let kn = op.coefficients.k[0][0]
        .abs()
        .max(op.coefficients.k[1][1].abs());
    let cn = op.coefficients.c[0][0]
        .abs()
        .max(op.coefficients.c[1][1].abs());
    for i in 0..2 {
        for j in 0..2 {
            let (k, c) = (op.coefficients.k[i][j], op.coefficients.c[i][j]);
            assert!(
                (lin.k[i][j] - k).abs() <= 1e-9 * kn,
                "K{i}{j} {} vs {k}",
                lin.k[i][j]
            );
            assert!(
                (lin.c[i][j] - c).abs() <= 1e-9 * cn,
                "C{i}{j} {} vs {c}",
                lin.c[i][j]
            );
            assert!(
                (-fd[i][j] - k).abs() <= 1e-6 * kn,
                "FD K{i}{j} {} vs {k}",
                -fd[i][j]
            );
            assert!(
                (-fd[i][j + 2] - c).abs() <= 1e-6 * cn,
                "FD C{i}{j} {} vs {c}",
                -fd[i][j + 2]
            );
        }
    }
}

#[test]
fn s1_friswell_551_worked_case() {
    let film = Film::new(0.05, 0.03, 0.1e-3, 0.1).unwrap();
    let omega = 1500.0 * PI / 30.0;
    let op = coef::static_operating_point(&film, 525.0, omega, 0.0).unwrap();
    assert_printed("eps", op.eccentricity_ratio, 0.26630, 5);
    assert_printed("attitude", op.attitude.to_degrees(), 70.620, 3);
    let ross = [[12.807959e6, 16.393593e6], [-25.060393e6, 8.815302e6]];
    let damping = [[232.90e3, -81.92e3], [-81.92e3, 294.91e3]];
    for i in 0..2 {
        for j in 0..2 {
            assert_rel("K vs ROSS", op.coefficients.k[i][j], ross[i][j], 1e-6);
            assert!(
                (op.coefficients.c[i][j] - damping[i][j]).abs() <= 0.005e3 + 1e-9,
                "C{i}{j}"
            );
        }
    }
    s1_nonlinear_check(&film, 525.0, omega, 0.0);
}

#[test]
fn s1_nonlinear_forces_reproduce_closed_forms_over_the_table() {
    let film = s2_film();
    for row in &S1 {
        // Choose the load that gives this eps at 10 krpm-ish, fixed and rotating sleeve.
        for &(wj, wb) in &[(1000.0, 0.0), (800.0, 300.0)] {
            let ss = coef::ocvirk_number(row[0]).unwrap();
            let load = 2.0 * film.radius * (wj + wb) * film.viscosity * film.length.powi(3)
                / (8.0 * ss * film.clearance * film.clearance);
            s1_nonlinear_check(&film, load, wj, wb);
            let op = coef::static_operating_point(&film, load, wj, wb).unwrap();
            assert_rel("eps", op.eccentricity_ratio, row[0], 1e-12);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// S5: Lund threshold of a rigid rotor on plain short bearings

#[test]
fn s5_lund_threshold_table() {
    let eps = [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75];
    let speed = [
        2.75815, 2.74128, 2.68141, 2.60579, 2.54457, 2.54173, 2.70098, 3.62782, 9.74413,
    ];
    let gamma = [
        0.50075, 0.50294, 0.51056, 0.51942, 0.52381, 0.51464, 0.47396, 0.34457, 0.12668,
    ];
    for i in 0..eps.len() {
        let bar = coef::short_bearing_coefficients(eps[i]).unwrap();
        let th = coef::lund_threshold(&bar);
        // The table is printed to 5 decimals.
        assert_printed("threshold speed", th.threshold_speed.unwrap(), speed[i], 5);
        assert_printed("whirl ratio", th.whirl_ratio.unwrap(), gamma[i], 5);
        // Independent check: at the threshold, s = i gamma Omega is a root of
        // det(Kbar - (gamma Omega_hat)^2 I + i gamma Bbar) = 0 (rigid rotor, mass W/g per bearing).
        let g = th.whirl_ratio.unwrap();
        let w2 = (g * th.threshold_speed.unwrap()).powi(2);
        let (k, b) = (bar.k, bar.b);
        let a = [[k[0][0] - w2, k[0][1]], [k[1][0], k[1][1] - w2]];
        let im = [[g * b[0][0], g * b[0][1]], [g * b[1][0], g * b[1][1]]];
        let re_det =
            a[0][0] * a[1][1] - im[0][0] * im[1][1] - (a[0][1] * a[1][0] - im[0][1] * im[1][0]);
        let im_det =
            a[0][0] * im[1][1] + im[0][0] * a[1][1] - (a[0][1] * im[1][0] + im[0][1] * a[1][0]);
        let scale = (k[0][0].abs() + w2 + g * b[0][0]) * (k[1][1].abs() + w2 + g * b[1][1]);
        assert!(
            re_det.abs() <= 1e-10 * scale && im_det.abs() <= 1e-10 * scale,
            "det {re_det} {im_det}"
        );
    }
}

#[test]
fn s5_stable_above_0756_and_half_frequency_whirl_limit() {
    let lim = coef::stability_limit_eccentricity().unwrap();
    assert_printed("stability limit", lim, 0.7560, 4);
    let above = coef::lund_threshold(&coef::short_bearing_coefficients(lim + 1e-3).unwrap());
    assert!(above.gamma_squared < 0.0 && above.threshold_speed.is_none());
    let below = coef::lund_threshold(&coef::short_bearing_coefficients(lim - 1e-3).unwrap());
    assert!(below.threshold_speed.is_some());
    // Half-frequency whirl as eps -> 0 (error O(eps)).
    for &eps in &[1e-3, 1e-4] {
        let th = coef::lund_threshold(&coef::short_bearing_coefficients(eps).unwrap());
        assert!(
            (th.whirl_ratio.unwrap() - 0.5).abs() < 20.0 * eps,
            "{eps}: {:?}",
            th.whirl_ratio
        );
    }
}

/// validation.md S7: the dimensional (C1) at eps -> 0 equals the centred film.
#[test]
fn s7_closed_forms_tend_to_the_centred_film() {
    let film = s2_film();
    let (wj, wb) = (9000.0, 1000.0);
    let centred = coef::centred_coefficients(&film, wj, wb);
    let ss = coef::ocvirk_number(1e-6).unwrap();
    let load = 2.0 * film.radius * (wj + wb) * film.viscosity * film.length.powi(3)
        / (8.0 * ss * film.clearance.powi(2));
    let op = coef::static_operating_point(&film, load, wj, wb).unwrap();
    let k = op.coefficients.k;
    let c = op.coefficients.c;
    let kxy = centred.k[0][1];
    let c0 = centred.c[0][0];
    assert_rel("K_uv", k[0][1], kxy, 1e-6);
    assert_rel("K_vu", k[1][0], -kxy, 1e-6);
    assert_rel("B_uu", c[0][0], c0, 1e-6);
    assert_rel("B_vv", c[1][1], c0, 1e-6);
    assert!(k[0][0].abs() < 1e-5 * kxy && k[1][1].abs() < 1e-5 * kxy && c[0][1].abs() < 1e-5 * c0);
}

// ---------------------------------------------------------------------------------------------
// S6: ring speed ratio, floating-bush element and its static equilibrium

use turborotor::bearing::{BodyState, FloatingBushBearing};
use turborotor::model::{FloatingBush, RingSpeed};

#[test]
fn s6_concentric_rsr_formula_equals_zero_load_torque_balance() {
    let opts = FilmOptions::default();
    for &(ratio, want) in &[(1.0, 0.368133), (2.0, 0.225590), (3.0, 0.162622)] {
        let b = FloatingBushBearing::from_model(&s6_bush(ratio)).unwrap();
        let rsr = b.concentric_ring_speed_ratio();
        assert_printed("RSR formula", rsr, want, 6);
        let wj = 150_000.0 * PI / 30.0;
        let centred = BodyState::default();
        let wr = b
            .balanced_ring_speed(&centred, &centred, wj, &opts)
            .unwrap();
        assert_rel("zero-load torque balance", wr / wj, rsr, 1e-12);
    }
}

#[test]
fn s6_loaded_torque_balance() {
    let wj = 150_000.0 * PI / 30.0;
    // (mu_o/mu_i, W, RSR, Some((eps_i, eps_o)) printed to 3 decimals)
    #[rustfmt::skip]
    let rows: [(f64, f64, f64, Option<(f64, f64)>); 9] = [
        (1.0, 5.0, 0.36726, Some((0.006, 0.084))), (1.0, 20.0, 0.35750, None), (1.0, 50.0, 0.33360, Some((0.060, 0.496))),
        (2.0, 5.0, 0.22441, None), (2.0, 20.0, 0.21310, None), (2.0, 50.0, 0.19132, Some((0.110, 0.568))),
        (3.0, 5.0, 0.16150, None), (3.0, 20.0, 0.15145, None), (3.0, 50.0, 0.13378, Some((0.137, 0.593))),
    ];
    let opts = FilmOptions::default();
    for &(ratio, load, rsr, eps) in &rows {
        let b = FloatingBushBearing::from_model(&s6_bush(ratio)).unwrap();
        let eq = b.static_equilibrium(load, 0.0, wj, &opts).unwrap();
        assert!(
            (eq.ring_speed_ratio - rsr).abs() <= 1e-5,
            "mu ratio {ratio}, W {load}: RSR {} vs {rsr}",
            eq.ring_speed_ratio
        );
        if let Some((ei, eo)) = eps {
            assert_printed("eps_i", eq.inner.unwrap().eccentricity_ratio, ei, 3);
            assert_printed("eps_o", eq.outer.eccentricity_ratio, eo, 3);
        }
        // The nonlinear element is in equilibrium there: journal force = W up, ring force = 0,
        // ring torque = 0, housing receives W down.
        let j = BodyState {
            x: eq.journal[0],
            y: eq.journal[1],
            vx: 0.0,
            vy: 0.0,
        };
        let r = BodyState {
            x: eq.ring[0],
            y: eq.ring[1],
            vx: 0.0,
            vy: 0.0,
        };
        let out = b.response(&j, &r, wj, eq.ring_speed, &opts);
        assert!(
            out.journal_force[0].abs() < 1e-9 * load
                && (out.journal_force[1] - load).abs() < 1e-9 * load
        );
        assert!(out.ring_force[0].abs() < 1e-9 * load && out.ring_force[1].abs() < 1e-9 * load);
        assert!((out.housing_force[1] + load).abs() < 1e-9 * load);
        let tscale = out.inner.couette_torque.abs();
        assert!(
            out.ring_torque.abs() < 1e-9 * tscale,
            "ring torque {}",
            out.ring_torque
        );
        // Friction power = -T_j Omega_j equals the total dissipation at a steady state.
        assert_rel("power", out.power_loss, -out.journal_torque * wj, 1e-9);
    }
    // Couette-only torque column (W = 50 N).
    let couette_only = FilmOptions {
        pressure_torque: false,
        ..FilmOptions::default()
    };
    for &(ratio, rsr) in &[(1.0, 0.33669), (2.0, 0.19474), (3.0, 0.13680)] {
        let b = FloatingBushBearing::from_model(&s6_bush(ratio)).unwrap();
        let eq = b.static_equilibrium(50.0, 0.0, wj, &couette_only).unwrap();
        assert!(
            (eq.ring_speed_ratio - rsr).abs() <= 1e-5,
            "Couette-only {ratio}: {}",
            eq.ring_speed_ratio
        );
    }
}

#[test]
fn s6_nowald_geometry() {
    let fb = FloatingBush {
        journal_diameter: 25e-3,
        inner_length: 20e-3,
        inner_clearance: 50e-6,
        ring_outer_diameter: 40e-3,
        outer_length: 20e-3,
        outer_clearance: 70e-6,
        ring_mass: 0.05,
        ring_polar_inertia: 1e-5,
        inner_viscosity: 0.01,
        outer_viscosity: 0.02,
        ring_speed: RingSpeed::Ratio(0.2),
        seized: false,
    };
    let b = FloatingBushBearing::from_model(&fb).unwrap();
    assert_printed("Nowald RSR", b.concentric_ring_speed_ratio(), 0.1460, 4);
    assert_eq!(b.prescribed_ring_speed(1000.0), Some(200.0));
}

#[test]
fn floating_bush_element_kinematics_and_jacobian() {
    let b = FloatingBushBearing::from_model(&s6_bush(2.0)).unwrap();
    let opts = FilmOptions::default();
    let j = BodyState {
        x: 3e-6,
        y: -9e-6,
        vx: 0.02,
        vy: -0.01,
    };
    let r = BodyState {
        x: -2e-6,
        y: -8e-6,
        vx: 0.005,
        vy: 0.01,
    };
    let (wj, wr) = (15000.0, 3500.0);
    let out = b.response(&j, &r, wj, wr, &opts);
    // Newton's third law through the ring; the films are evaluated on the right relative states.
    let fi = b.inner.response(
        &FilmKinematics {
            x: j.x - r.x,
            y: j.y - r.y,
            vx: j.vx - r.vx,
            vy: j.vy - r.vy,
            omega_inner: wj,
            omega_outer: wr,
        },
        &opts,
    );
    let fo = b.outer.response(
        &FilmKinematics {
            x: r.x,
            y: r.y,
            vx: r.vx,
            vy: r.vy,
            omega_inner: wr,
            omega_outer: 0.0,
        },
        &opts,
    );
    assert_eq!(out.journal_force, [fi.fx, fi.fy]);
    assert_eq!(out.ring_force, [fo.fx - fi.fx, fo.fy - fi.fy]);
    assert_eq!(out.housing_force, [-fo.fx, -fo.fy]);
    // (B2): ring torque = inner film torque on its outer member + outer film torque on its inner member.
    assert_eq!(out.ring_torque, fi.torque_outer + fo.torque_inner);
    let b2 = b.inner.couette_coefficient() * (wj - wr)
        / (1.0 - fi.eccentricity_ratio.powi(2)).sqrt()
        - 0.5 * (fi.eccentricity_ratio * b.inner.clearance) * fi.tangential_force
        - b.outer.couette_coefficient() * wr / (1.0 - fo.eccentricity_ratio.powi(2)).sqrt()
        - 0.5 * (fo.eccentricity_ratio * b.outer.clearance) * fo.tangential_force;
    assert_rel("B2", out.ring_torque, b2, 1e-12);
    // Assembled Jacobian vs central differences of the element.
    let jac = b.force_jacobian(&j, &r, wj, wr, &opts);
    let mut state = [j.x, j.y, j.vx, j.vy, r.x, r.y, r.vx, r.vy];
    for col in 0..8 {
        let h = if col % 4 < 2 { 1e-11 } else { 1e-7 };
        let eval = |s: &[f64; 8]| {
            let o = b.response(
                &BodyState {
                    x: s[0],
                    y: s[1],
                    vx: s[2],
                    vy: s[3],
                },
                &BodyState {
                    x: s[4],
                    y: s[5],
                    vx: s[6],
                    vy: s[7],
                },
                wj,
                wr,
                &opts,
            );
            [
                o.journal_force[0],
                o.journal_force[1],
                o.ring_force[0],
                o.ring_force[1],
            ]
        };
        state[col] += h;
        let p = eval(&state);
        state[col] -= 2.0 * h;
        let m = eval(&state);
        state[col] += h;
        for row in 0..4 {
            let fd = (p[row] - m[row]) / (2.0 * h);
            let scale = jac[row]
                .iter()
                .enumerate()
                .filter(|(c, _)| c % 4 / 2 == col % 4 / 2)
                .map(|(_, v)| v.abs())
                .fold(0.0, f64::max);
            assert!(
                (jac[row][col] - fd).abs() <= 1e-6 * scale,
                "J[{row}][{col}] {} vs {fd}",
                jac[row][col]
            );
        }
    }
}

#[test]
fn seized_bush_is_a_plain_bearing_with_the_outer_film() {
    let mut fb = s6_bush(1.0);
    fb.seized = true;
    let b = FloatingBushBearing::from_model(&fb).unwrap();
    assert_eq!(b.seized_extra_mass(), fb.ring_mass);
    assert!(!b.has_ring_dofs());
    let plain = turborotor::bearing::PlainBearing::from_model(&turborotor::model::PlainJournal {
        diameter: fb.ring_outer_diameter,
        length: fb.outer_length,
        clearance: fb.outer_clearance,
        viscosity: fb.outer_viscosity,
    })
    .unwrap();
    let opts = FilmOptions::default();
    let j = BodyState {
        x: 4e-6,
        y: -12e-6,
        vx: 0.01,
        vy: 0.0,
    };
    let junk = BodyState {
        x: 1.0,
        y: 1.0,
        vx: 1.0,
        vy: 1.0,
    };
    let out = b.response(&j, &junk, 12000.0, 777.0, &opts);
    let p = plain.response(j.x, j.y, j.vx, j.vy, 12000.0, &opts);
    assert_eq!(out.journal_force, [p.fx, p.fy]);
    assert_eq!(out.journal_torque, p.torque_inner);
    assert_eq!(out.ring_force, [0.0, 0.0]);
    let eq = b.static_equilibrium(20.0, 0.5, 12000.0, &opts).unwrap();
    let peq = plain.static_equilibrium(20.5, 12000.0).unwrap();
    assert_eq!(eq.journal, [peq.x, peq.y]);
    assert_eq!(eq.ring_speed_ratio, 1.0);
}
