//! Validation of the bearing layer against validation.md (S1, S2, S5, S6, S7, S10) and physics.md
//! invariants.

use turborotor::bearing::{Film, FilmKinematics, FilmOptions};

fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300) || (a - b).abs() <= 1e-300
}

fn assert_rel(label: &str, got: f64, want: f64, tol: f64) {
    assert!(
        rel_close(got, want, tol),
        "{label}: got {got:.12e}, want {want:.12e} (rel tol {tol:e})"
    );
}

/// validation.md S2 film.
fn s2_film() -> Film {
    Film::new(4e-3, 5e-3, 10e-6, 0.01).unwrap()
}

struct S2Row {
    x: f64,
    y: f64,
    vx: f64,
    vy: f64,
    wj: f64,
    wb: f64,
    fx: f64,
    fy: f64,
    ti: f64,
    to: f64,
}

#[rustfmt::skip]
const S2: [S2Row; 8] = [
    S2Row { x: 0.0, y: -0.5, vx: 0.0, vy: 0.0, wj: 10000.0, wb: 0.0, fx: 3.022998940e+02, fy: 2.222222222e+02, ti: -2.397238160e-02, to: 2.246088213e-02 },
    S2Row { x: 0.3, y: -0.4, vx: 0.0, vy: 0.0, wj: 10000.0, wb: 2000.0, fx: 1.302078983e+02, fy: 4.309892570e+02, ti: -1.948020517e-02, to: 1.766640581e-02 },
    S2Row { x: 0.3, y: -0.4, vx: 2.0e-2, vy: -1.0e-2, wj: 10000.0, wb: 2000.0, fx: -2.714551782e+02, fy: 9.542554565e+02, ti: -1.946177832e-02, to: 1.768483266e-02 },
    S2Row { x: -0.6, y: 0.2, vx: -3.0e-2, vy: 5.0e-2, wj: 15000.0, wb: 3000.0, fx: 3.843275463e+03, fy: -3.660575711e+03, ti: -3.828683190e-02, to: 2.400992856e-02 },
    S2Row { x: 0.0, y: 0.0, vx: 1.0e-2, vy: 0.0, wj: 0.0, wb: 0.0, fx: -7.853981634e+01, fy: 0.0, ti: 0.0, to: 0.0 },
    S2Row { x: 0.7, y: 0.0, vx: 0.0, vy: 0.0, wj: 0.0, wb: 0.0, fx: 0.0, fy: 0.0, ti: 0.0, to: 0.0 },
    S2Row { x: 0.5, y: 0.5, vx: 0.0, vy: -4.0e-2, wj: 0.0, wb: 1000.0, fx: -1.650628492e+02, fy: 1.680697662e+02, ti: 2.010613542e-03, to: -3.676276619e-03 },
    S2Row { x: 0.0, y: 0.9, vx: 0.0, vy: 0.0, wj: -8000.0, wb: 0.0, fx: 3.413987925e+03, fy: -8.975069252e+03, ti: 5.226436181e-02, to: -2.153847049e-02 },
];

fn s2_kin(r: &S2Row) -> FilmKinematics {
    let c = 10e-6;
    FilmKinematics {
        x: r.x * c,
        y: r.y * c,
        vx: r.vx,
        vy: r.vy,
        omega_inner: r.wj,
        omega_outer: r.wb,
    }
}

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

/// A spread of states used by the invariant tests (S2 rows plus extra ones).
fn invariant_states() -> Vec<FilmKinematics> {
    let mut v: Vec<FilmKinematics> = S2.iter().map(s2_kin).collect();
    let c = 10e-6;
    for &(x, y, vx, vy, wi, wo) in &[
        (0.2, 0.1, 0.01, 0.02, 5000.0, -300.0),
        (-0.35, -0.6, -0.02, 0.004, -7000.0, 2000.0),
        (0.8, -0.3, 0.0, 0.0, 12000.0, 4000.0),
        (0.05, 0.0, 0.0, 0.03, 900.0, 0.0),
        (0.0, -0.93, 0.001, -0.002, 20000.0, 6000.0),
    ] {
        v.push(FilmKinematics {
            x: x * c,
            y: y * c,
            vx,
            vy,
            omega_inner: wi,
            omega_outer: wo,
        });
    }
    v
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

/// Compare with a value printed to `decimals` decimals: within half a unit of the last digit.
fn assert_printed(label: &str, got: f64, printed: f64, decimals: i32) {
    let half = 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9);
    assert!(
        (got - printed).abs() <= half,
        "{label}: got {got:.6}, printed {printed}"
    );
}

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

/// validation.md S6 geometry. The table gives only mu_o/mu_i; the loaded columns were generated
/// with (mu_i, mu_o) = (0.01, 0.01), (0.006, 0.012), (0.005, 0.015) Pa s. These absolute values
/// were identified by fitting mu_i to one RSR per ratio; all other loaded values of each row
/// (RSR at the other loads, eps_i, eps_o, Couette-only column) are then independent checks.
fn s6_bush(mu_ratio: f64) -> FloatingBush {
    let mu_i = if mu_ratio == 1.0 {
        0.01
    } else if mu_ratio == 2.0 {
        0.006
    } else if mu_ratio == 3.0 {
        0.005
    } else {
        0.01
    };
    FloatingBush {
        journal_diameter: 8e-3,
        inner_length: 5e-3,
        inner_clearance: 10e-6,
        ring_outer_diameter: 13e-3,
        outer_length: 5e-3,
        outer_clearance: 25e-6,
        ring_mass: 5e-3,
        ring_polar_inertia: 1e-7,
        inner_viscosity: mu_i,
        outer_viscosity: mu_i * mu_ratio,
        ring_speed: RingSpeed::TorqueBalance,
        seized: false,
    }
}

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

// ---------------------------------------------------------------------------------------------
// S7: two films in series

use nalgebra::{Complex, Matrix4, Vector4};

fn s7_films() -> (coef::Coefficients, coef::Coefficients) {
    // Each film linearised about its own static relative position (S6 bush at 50 N).
    let b = FloatingBushBearing::from_model(&s6_bush(2.0)).unwrap();
    let wj = 150_000.0 * PI / 30.0;
    let eq = b
        .static_equilibrium(50.0, 0.0, wj, &FilmOptions::default())
        .unwrap();
    (eq.inner.unwrap().coefficients, eq.outer.coefficients)
}

#[test]
fn s7_series_impedance_equals_explicit_ring_dof_model() {
    let (ci, co) = s7_films();
    let m_r = 5e-3;
    for &s in &[
        Complex::new(0.0, 2000.0),
        Complex::new(-300.0, 9000.0),
        Complex::new(0.0, -5000.0),
        Complex::new(50.0, 0.0),
    ] {
        let z = coef::series_impedance(&ci, &co, m_r, s).unwrap();
        let zi = coef::impedance(&ci, s);
        let zo = coef::impedance(&co, s);
        // Explicit model on (journal x, y; ring x, y): [[Z_i, -Z_i], [-Z_i, Z_i + Z_o + m s^2 I]].
        let mut d = Matrix4::<Complex<f64>>::zeros();
        for i in 0..2 {
            for j in 0..2 {
                d[(i, j)] = zi[i][j];
                d[(i, j + 2)] = -zi[i][j];
                d[(i + 2, j)] = -zi[i][j];
                d[(i + 2, j + 2)] = zi[i][j] + zo[i][j];
            }
            d[(i + 2, i + 2)] += s * s * m_r;
        }
        let lu = d.lu();
        for k in 0..2 {
            // Unit force on the journal, none on the ring: journal displacement x_j, then Z_eff x_j = f.
            let mut f = Vector4::<Complex<f64>>::zeros();
            f[k] = Complex::new(1.0, 0.0);
            let x = lu.solve(&f).unwrap();
            for i in 0..2 {
                let back = z[i][0] * x[0] + z[i][1] * x[1];
                let want = if i == k { 1.0 } else { 0.0 };
                assert!(
                    (back - Complex::new(want, 0.0)).norm() < 1e-10,
                    "s {s}: {back}"
                );
            }
        }
        // m_r = 0 reduces to Z_i (Z_i + Z_o)^-1 Z_o.
        let z0 = coef::series_impedance(&ci, &co, 0.0, s).unwrap();
        let sum = [
            [zi[0][0] + zo[0][0], zi[0][1] + zo[0][1]],
            [zi[1][0] + zo[1][0], zi[1][1] + zo[1][1]],
        ];
        let det = sum[0][0] * sum[1][1] - sum[0][1] * sum[1][0];
        let inv = [
            [sum[1][1] / det, -sum[0][1] / det],
            [-sum[1][0] / det, sum[0][0] / det],
        ];
        let scale = z0[0][0].norm() + z0[1][1].norm() + z0[0][1].norm();
        for i in 0..2 {
            for j in 0..2 {
                let mut want = Complex::new(0.0, 0.0);
                for a in 0..2 {
                    for b in 0..2 {
                        want += zi[i][a] * inv[a][b] * zo[b][j];
                    }
                }
                assert!((z0[i][j] - want).norm() <= 1e-10 * scale);
            }
        }
    }
}

#[test]
fn s7_centred_films_in_series_combine_like_springs() {
    // Centred films: Z_k = c0_k (s I + wbar_k J), J = [[0, 1], [-1, 0]]; these commute, so with
    // m_r = 0 the series impedance is z_i z_o / (z_i + z_o) in the algebra a I + b J (J^2 = -I).
    let b = FloatingBushBearing::from_model(&s6_bush(1.0)).unwrap();
    let (wj, wr) = (15000.0, 5000.0);
    let ci = coef::centred_coefficients(&b.inner, wj, wr);
    let co = coef::centred_coefficients(&b.outer, wr, 0.0);
    type P = (Complex<f64>, Complex<f64>); // a I + b J
    let mul = |x: P, y: P| -> P { (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0) };
    let inv = |x: P| -> P {
        let n = x.0 * x.0 + x.1 * x.1;
        (x.0 / n, -x.1 / n)
    };
    for &s in &[Complex::new(0.0, 3000.0), Complex::new(-100.0, 12000.0)] {
        let zi: P = (s * ci.c[0][0], Complex::new(ci.k[0][1], 0.0));
        let zo: P = (s * co.c[0][0], Complex::new(co.k[0][1], 0.0));
        let want = mul(mul(zi, zo), inv((zi.0 + zo.0, zi.1 + zo.1)));
        let z = coef::series_impedance(&ci, &co, 0.0, s).unwrap();
        let scale = want.0.norm() + want.1.norm();
        assert!(
            (z[0][0] - want.0).norm() <= 1e-10 * scale
                && (z[1][1] - want.0).norm() <= 1e-10 * scale
        );
        assert!(
            (z[0][1] - want.1).norm() <= 1e-10 * scale
                && (z[1][0] + want.1).norm() <= 1e-10 * scale
        );
    }
    // The analytic Jacobian of each centred film gives the same coefficients.
    let lin = coef::linearise(
        &b.inner,
        &FilmKinematics {
            omega_inner: wj,
            omega_outer: wr,
            ..Default::default()
        },
        &FilmOptions::default(),
    );
    assert_rel("centred K_xy", lin.k[0][1], ci.k[0][1], 1e-6);
    assert_rel("centred C_xx", lin.c[0][0], ci.c[0][0], 1e-9);
}

// ---------------------------------------------------------------------------------------------
// S10 Walther fit and the S6 thermal column

use turborotor::model::viscosity::{WaltherOil, DEFAULT_DENSITY_EXPANSION};

#[test]
fn s10_walther_fit_reproduces_inputs_and_constants() {
    let oil = WaltherOil::fit(40.0, 60.0, 100.0, 10.0, 870.0, DEFAULT_DENSITY_EXPANSION).unwrap();
    assert_printed("A", oil.a, 8.0737, 4);
    assert_printed("B", oil.b, 3.1343, 4);
    assert_rel("nu(40)", oil.kinematic_viscosity_cst(40.0), 60.0, 1e-9);
    assert_rel("nu(100)", oil.kinematic_viscosity_cst(100.0), 10.0, 1e-9);
    // Monotonic fall, density law, mu = rho nu.
    assert!(oil.kinematic_viscosity_cst(120.0) < 10.0 && oil.kinematic_viscosity_cst(20.0) > 60.0);
    assert_rel("rho(15)", oil.density(15.0), 870.0, 1e-15);
    assert_rel("rho(115)", oil.density(115.0), 870.0 * (1.0 - 0.065), 1e-15);
    assert_rel(
        "mu(100)",
        oil.dynamic_viscosity(100.0),
        oil.density(100.0) * 10.0e-6,
        1e-9,
    );
}

#[test]
fn s6_thermal_column_via_walther() {
    let oil = WaltherOil::fit(40.0, 60.0, 100.0, 10.0, 870.0, DEFAULT_DENSITY_EXPANSION).unwrap();
    for &((ti, to), ratio, rsr) in &[
        ((120.0, 100.0), 1.50, 0.280),
        ((140.0, 105.0), 1.89, 0.236),
        ((160.0, 110.0), 2.27, 0.204),
    ] {
        let mu_i = oil.dynamic_viscosity(ti);
        let mu_o = oil.dynamic_viscosity(to);
        assert_printed("mu_o/mu_i", mu_o / mu_i, ratio, 2);
        let mut fb = s6_bush(1.0);
        fb.inner_viscosity = mu_i;
        fb.outer_viscosity = mu_o;
        let b = FloatingBushBearing::from_model(&fb).unwrap();
        assert_printed("thermal RSR", b.concentric_ring_speed_ratio(), rsr, 3);
    }
}

/// Full film Jacobian (forces and torques w.r.t. state and both spins) vs central differences.
#[test]
fn full_film_jacobian_matches_central_differences() {
    let film = s2_film();
    let c = film.clearance;
    let mut states = invariant_states();
    states.retain(|k| !(k.vx == 0.0 && k.vy == 0.0 && k.omega_inner + k.omega_outer == 0.0));
    for &(x, y, vx, vy, wi, wo) in &[
        (0.997, 0.01, 0.01, -0.02, 10000.0, 1000.0),
        (-0.2, 1.01, 0.02, 0.01, 10000.0, 1000.0),
    ] {
        states.push(FilmKinematics {
            x: x * c,
            y: y * c,
            vx,
            vy,
            omega_inner: wi,
            omega_outer: wo,
        });
    }
    for opts in [
        FilmOptions::default(),
        FilmOptions {
            pressure_torque: false,
            contact_friction: 0.3,
            ..FilmOptions::default()
        },
    ] {
        for k in &states {
            let an = film.full_jacobian(k, &opts);
            let vs = k.vx.hypot(k.vy) + c * (k.omega_inner.abs() + k.omega_outer.abs());
            let ws = k.omega_inner.abs() + k.omega_outer.abs() + 100.0;
            let steps = [
                1e-5 * c,
                1e-5 * c,
                1e-5 * vs,
                1e-5 * vs,
                1e-6 * ws,
                1e-6 * ws,
            ];
            let mut fd = [[0.0; 6]; 4];
            for col in 0..6 {
                let eval = |d: f64| {
                    let mut q = *k;
                    match col {
                        0 => q.x += d,
                        1 => q.y += d,
                        2 => q.vx += d,
                        3 => q.vy += d,
                        4 => q.omega_inner += d,
                        _ => q.omega_outer += d,
                    }
                    let r = film.response(&q, &opts);
                    [r.fx, r.fy, r.torque_inner, r.torque_outer]
                };
                let (p, m) = (eval(steps[col]), eval(-steps[col]));
                for row in 0..4 {
                    fd[row][col] = (p[row] - m[row]) / (2.0 * steps[col]);
                }
            }
            for row in 0..4 {
                for col in 0..6 {
                    // Scale: the largest |entry * step size| of the row, per unit of that step.
                    let big = (0..6)
                        .map(|cc| (fd[row][cc] * steps[cc]).abs())
                        .fold(0.0, f64::max)
                        / steps[col];
                    assert!(
                        (an[row][col] - fd[row][col]).abs() <= 1e-6 * big + 1e-12,
                        "J[{row}][{col}] analytic {} vs FD {} at {k:?}",
                        an[row][col],
                        fd[row][col]
                    );
                }
            }
        }
    }
}

#[test]
fn floating_bush_full_jacobian_matches_central_differences() {
    let b = FloatingBushBearing::from_model(&s6_bush(2.0)).unwrap();
    let opts = FilmOptions::default();
    let (wj, wr0) = (15000.0, 3500.0);
    let mut state = [3e-6, -9e-6, 0.02, -0.01, -2e-6, -8e-6, 0.005, 0.01, wr0];
    let jac = b.full_jacobian(
        &BodyState {
            x: state[0],
            y: state[1],
            vx: state[2],
            vy: state[3],
        },
        &BodyState {
            x: state[4],
            y: state[5],
            vx: state[6],
            vy: state[7],
        },
        wj,
        wr0,
        &opts,
    );
    let eval = |s: &[f64; 9]| {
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
            s[8],
            &opts,
        );
        [
            o.journal_force[0],
            o.journal_force[1],
            o.ring_force[0],
            o.ring_force[1],
            o.ring_torque,
            o.journal_torque,
        ]
    };
    let steps = [1e-11, 1e-11, 1e-7, 1e-7, 1e-11, 1e-11, 1e-7, 1e-7, 1e-2];
    let mut fd = [[0.0; 9]; 6];
    for col in 0..9 {
        state[col] += steps[col];
        let p = eval(&state);
        state[col] -= 2.0 * steps[col];
        let m = eval(&state);
        state[col] += steps[col];
        for row in 0..6 {
            fd[row][col] = (p[row] - m[row]) / (2.0 * steps[col]);
        }
    }
    for row in 0..6 {
        let big = |col: usize| {
            (0..9)
                .map(|cc| (fd[row][cc] * steps[cc]).abs())
                .fold(0.0, f64::max)
                / steps[col]
        };
        for col in 0..9 {
            assert!(
                (jac[row][col] - fd[row][col]).abs() <= 1e-6 * big(col),
                "J[{row}][{col}] {} vs {}",
                jac[row][col],
                fd[row][col]
            );
        }
    }
    // Force block agrees with force_jacobian.
    let fj = b.force_jacobian(
        &BodyState {
            x: state[0],
            y: state[1],
            vx: state[2],
            vy: state[3],
        },
        &BodyState {
            x: state[4],
            y: state[5],
            vx: state[6],
            vy: state[7],
        },
        wj,
        wr0,
        &opts,
    );
    for row in 0..4 {
        for col in 0..8 {
            assert!((fj[row][col] - jac[row][col]).abs() <= 1e-13 * jac[row][col].abs());
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Rigid rotor on plain short bearings: eigenvalues (independent of Lund's formulas)

/// Eigenvalues (per unit of dimensionless time Omega t) of a rigid symmetric rotor on two plain
/// bearings: Omega_hat^2 x'' + Bbar x' + Kbar x = 0 with Omega_hat = Omega sqrt(C/g).
fn rigid_rotor_eigenvalues(eps: f64, omega_hat: f64) -> Vec<Complex<f64>> {
    let bar = coef::short_bearing_coefficients(eps).unwrap();
    let m = omega_hat * omega_hat;
    let mut a = Matrix4::<f64>::zeros();
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            a[(2 + i, j)] = -bar.k[i][j] / m;
            a[(2 + i, 2 + j)] = -bar.b[i][j] / m;
        }
    }
    a.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn rigid_rotor_onset_of_whirl_from_eigenvalues() {
    for &eps in &[0.05, 0.3, 0.6, 0.7] {
        let th = coef::lund_threshold(&coef::short_bearing_coefficients(eps).unwrap());
        let w_th = th.threshold_speed.unwrap();
        let max_re = |w: f64| {
            rigid_rotor_eigenvalues(eps, w)
                .iter()
                .map(|l| l.re)
                .fold(f64::MIN, f64::max)
        };
        assert!(
            max_re(0.99 * w_th) < 0.0,
            "eps {eps}: unstable below threshold"
        );
        assert!(
            max_re(1.01 * w_th) > 0.0,
            "eps {eps}: stable above threshold"
        );
        // At the threshold the critical eigenvalue is on the imaginary axis at the whirl ratio.
        let ev = rigid_rotor_eigenvalues(eps, w_th);
        let crit = ev
            .iter()
            .filter(|l| l.im > 0.0)
            .max_by(|a, b| a.re.partial_cmp(&b.re).unwrap())
            .unwrap();
        assert!(crit.re.abs() < 1e-9 * crit.im, "eps {eps}: {crit}");
        assert_rel("whirl ratio", crit.im, th.whirl_ratio.unwrap(), 1e-8);
    }
    // Lightly loaded limit: the unstable whirl is at half the running speed.
    let eps = 1e-3;
    let th = coef::lund_threshold(&coef::short_bearing_coefficients(eps).unwrap());
    let ev = rigid_rotor_eigenvalues(eps, th.threshold_speed.unwrap());
    let crit = ev
        .iter()
        .filter(|l| l.im > 0.0)
        .max_by(|a, b| a.re.partial_cmp(&b.re).unwrap())
        .unwrap();
    assert!((crit.im - 0.5).abs() < 0.01, "whirl ratio {}", crit.im);
}

// ---------------------------------------------------------------------------------------------
// S3 (optional model): long bearing, Guembel film

use turborotor::bearing::long::{long_film_force, long_rotation_forces, long_squeeze_force};

#[test]
fn s3_long_bearing_closed_forms_and_quadrature() {
    let (fr, ft) = long_rotation_forces(0.5, 1.0);
    assert_printed("f_r", fr, -3.555556, 6);
    assert_printed("f_t", ft, 9.673597, 6);
    let film = Film::new(0.02, 0.08, 40e-6, 0.02).unwrap();
    let (c, r) = (film.clearance, film.radius);
    let unit = film.viscosity * r * film.length * (r / c).powi(2);
    for &eps in &[0.1, 0.5, 0.8] {
        for &ang in &[0.3, -2.0] {
            let pos = |vx: f64, vy: f64, wi: f64, wo: f64| FilmKinematics {
                x: eps * c * f64::cos(ang),
                y: eps * c * f64::sin(ang),
                vx,
                vy,
                omega_inner: wi,
                omega_outer: wo,
            };
            // Rotation, both signs of omega_e, rotating sleeve.
            for &(wi, wo) in &[(3000.0, 0.0), (-2500.0, 700.0)] {
                let f = long_film_force(&film, &pos(0.0, 0.0, wi, wo), 0.999);
                let (fr, ft) = long_rotation_forces(eps, 0.5 * (wi + wo));
                assert_rel("long F_r", f.radial_force, fr * unit, 1e-9);
                assert_rel("long F_t", f.tangential_force, ft * unit, 1e-9);
            }
            // Pure squeeze outwards (whole film positive) and inwards (no force with this datum).
            let v = 0.01;
            let (vx, vy) = (v * f64::cos(ang), v * f64::sin(ang));
            let out = long_film_force(&film, &pos(vx, vy, 0.0, 0.0), 0.999);
            assert_rel(
                "long squeeze",
                out.radial_force,
                long_squeeze_force(eps, v / c) * unit,
                1e-9,
            );
            assert!(out.tangential_force.abs() < 1e-9 * out.radial_force.abs());
            let inward = long_film_force(&film, &pos(-vx, -vy, 0.0, 0.0), 0.999);
            assert!(inward.fx.abs() + inward.fy.abs() < 1e-9 * out.radial_force.abs());
        }
    }
    // Mixed squeeze and rotation: finite and continuous in the squeeze rate.
    let k = FilmKinematics {
        x: 0.4 * c,
        y: 0.0,
        vx: 0.005,
        vy: 0.002,
        omega_inner: 2000.0,
        omega_outer: 0.0,
    };
    let f1 = long_film_force(&film, &k, 0.999);
    let f2 = long_film_force(
        &film,
        &FilmKinematics {
            vx: 0.005 + 1e-9,
            ..k
        },
        0.999,
    );
    assert!(f1.fx.is_finite() && (f1.fx - f2.fx).abs() < 1e-6 * f1.fx.abs().max(f1.fy.abs()));
    // Brute-force midpoint integration of the truncated (A7) pressure as an independent check.
    let eps: f64 = 0.4;
    let (a, b) = (0.005 / c, eps * 1000.0 - 0.002 / c);
    let n = 200_000;
    let (mut fr, mut ft) = (0.0, 0.0);
    for i in 0..n {
        let t = (i as f64 + 0.5) * 2.0 * PI / n as f64;
        let d = 1.0 + eps * t.cos();
        let p = 6.0
            * (2.0 * b * t.sin() * (2.0 + eps * t.cos()) / ((2.0 + eps * eps) * d * d)
                + (a / eps) * (1.0 / (d * d) - 1.0 / ((1.0 + eps) * (1.0 + eps))));
        fr += p.max(0.0) * t.cos() * 2.0 * PI / n as f64;
        ft += p.max(0.0) * t.sin() * 2.0 * PI / n as f64;
    }
    let s = fr.hypot(ft);
    assert!(
        (f1.radial_force / unit - fr).abs() < 1e-7 * s
            && (f1.tangential_force / unit - ft).abs() < 1e-7 * s
    );
}

// ---------------------------------------------------------------------------------------------
// Optional lumped thermal model (physics.md E): consistency and limits

use turborotor::bearing::thermal::{FilmHeat, ThermalBush};

fn thermal_model(kappa: f64) -> ThermalBush {
    ThermalBush {
        oil: WaltherOil::fit(40.0, 60.0, 100.0, 10.0, 870.0, DEFAULT_DENSITY_EXPANSION).unwrap(),
        specific_heat: 2000.0,
        inner: FilmHeat {
            heat_fraction: kappa,
            feed_pressure: 3e5,
        },
        outer: FilmHeat {
            heat_fraction: kappa,
            feed_pressure: 3e5,
        },
    }
}

#[test]
fn thermal_bush_fixed_point_energy_balance_and_limits() {
    let bush = FloatingBushBearing::from_model(&s6_bush(1.0)).unwrap();
    let opts = FilmOptions::default();
    let wj = 150_000.0 * PI / 30.0;
    let supply = 90.0;
    let th = thermal_model(0.5);
    let sol = th.solve(&bush, 10.0, 0.0, wj, supply, &opts).unwrap();
    // The converged temperatures satisfy each film's energy balance (physics.md E), written out
    // here from the geometry: T = T_s + kappa P / (rho(T) c_p Q) with the Couette dissipation
    // P = 2 pi mu R^3 L dOmega^2 / (C sqrt(1 - eps^2)) and Q the larger of the side leakage
    // 2 eps C L R |wbar| and the groove feed 2 pi R C^3 p (1 + 1.5 eps^2) / (3 mu L).
    let eq = &sol.equilibrium;
    let geometry = s6_bush(1.0);
    let balance = |heat: &FilmHeat,
                   radius: f64,
                   length: f64,
                   clearance: f64,
                   eps: f64,
                   w_in: f64,
                   w_out: f64,
                   t: f64| {
        let mu = th.oil.dynamic_viscosity(t);
        let power = 2.0 * PI * mu * radius.powi(3) * length * (w_in - w_out).powi(2)
            / (clearance * (1.0 - eps * eps).sqrt());
        let side = 2.0 * eps * clearance * length * radius * (0.5 * (w_in + w_out)).abs();
        let feed =
            2.0 * PI * radius * clearance.powi(3) * heat.feed_pressure * (1.0 + 1.5 * eps * eps)
                / (3.0 * mu * length);
        let rise =
            heat.heat_fraction * power / (th.oil.density(t) * th.specific_heat * side.max(feed));
        (t - supply - rise).abs() / rise
    };
    let ri = balance(
        &th.inner,
        0.5 * geometry.journal_diameter,
        geometry.inner_length,
        geometry.inner_clearance,
        eq.inner.unwrap().eccentricity_ratio,
        wj,
        eq.ring_speed,
        sol.inner_temperature,
    );
    let ro = balance(
        &th.outer,
        0.5 * geometry.ring_outer_diameter,
        geometry.outer_length,
        geometry.outer_clearance,
        eq.outer.eccentricity_ratio,
        eq.ring_speed,
        0.0,
        sol.outer_temperature,
    );
    assert!(
        ri < 1e-9 && ro < 1e-9,
        "relative energy-balance errors {ri} {ro}"
    );
    assert!(
        (sol.inner_viscosity / th.oil.dynamic_viscosity(sol.inner_temperature) - 1.0).abs() < 1e-14
    );
    // The expected qualitative result: hotter inner film, so mu_o/mu_i > 1 and a lower RSR than
    // the isothermal bush at the supply temperature.
    assert!(sol.inner_temperature > sol.outer_temperature && sol.outer_temperature > supply);
    let mut iso = bush;
    iso.inner.viscosity = th.oil.dynamic_viscosity(supply);
    iso.outer.viscosity = iso.inner.viscosity;
    let iso_eq = iso.static_equilibrium(10.0, 0.0, wj, &opts).unwrap();
    assert!(eq.ring_speed_ratio < iso_eq.ring_speed_ratio);
    // kappa = 0: isothermal at the supply temperature.
    let cold = thermal_model(0.0)
        .solve(&bush, 10.0, 0.0, wj, supply, &opts)
        .unwrap();
    assert_eq!(cold.inner_temperature, supply);
    assert_rel(
        "isothermal RSR",
        cold.equilibrium.ring_speed_ratio,
        iso_eq.ring_speed_ratio,
        1e-12,
    );
}

// ---------------------------------------------------------------- rub contact law

use turborotor::system::rub::RubContact;

/// The wheel-tip rub at a general contact state (off the axes, whirling and spinning), against
/// the penalty law written out in polar form here: normal force -k d along the line of centres,
/// Coulomb friction mu k d g(s) against the slip s = v.t + Omega R (g the smooth signum), and a
/// dissipated power equal to the friction force's work on the slip, with nothing from the normal
/// force.
#[test]
fn rub_penalty_law_and_power_at_a_contact_state() {
    let c = RubContact {
        clearance: 3.05e-4,
        radius: 0.028,
        stiffness: 2e8,
        friction: 0.25,
        regularisation_speed: 1e-3,
    };
    let (phi, r) = (2.3_f64, 3.3e-4);
    let (x, y) = (r * phi.cos(), r * phi.sin());
    let (vx, vy) = (-1.7, 0.9);
    let omega = 9000.0;
    let f = c.force(x, y, vx, vy, omega);
    let d = r - c.clearance;
    let (n, t) = ([phi.cos(), phi.sin()], [-phi.sin(), phi.cos()]);
    let slip = vx * t[0] + vy * t[1] + omega * c.radius;
    let g = slip / (slip * slip + c.regularisation_speed.powi(2)).sqrt();
    let normal = -c.stiffness * d;
    let friction = -c.friction * c.stiffness * d * g;
    for a in 0..2 {
        let expect = normal * n[a] + friction * t[a];
        assert!(
            (f.force[a] - expect).abs() < 1e-12 * c.stiffness * d,
            "{a}: {f:?}"
        );
    }
    assert!((f.penetration - d).abs() < 1e-18);
    // Power: the friction force's work rate on the slip velocity s t (sign: dissipated).
    let along_t = f.force[0] * t[0] + f.force[1] * t[1];
    assert!((f.power + along_t * slip).abs() < 1e-12 * f.power, "{f:?}");
    assert!(f.power > 0.0);
    // Out of contact: nothing acts.
    let inside = c.force(
        0.9 * c.clearance * phi.cos(),
        0.9 * c.clearance * phi.sin(),
        vx,
        vy,
        omega,
    );
    assert_eq!(inside.force, [0.0, 0.0]);
    assert_eq!(inside.power, 0.0);
}
