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
