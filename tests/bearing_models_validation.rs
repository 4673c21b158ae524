//! Validation of the bearing layer's composite models against validation.md (S3, S6, S7, S10):
//! two films in series, the Walther oil law, the full film and floating-bush Jacobians against
//! central differences, the whirl onset of a rigid rotor, the long bearing, the thermal bush and
//! the rub contact law.

#[path = "support/bearing_data.rs"]
mod bearing_data;

use bearing_data::*;
use std::f64::consts::PI;
use turborotor::bearing::coefficients as coef;
use turborotor::bearing::{BodyState, Film, FilmKinematics, FilmOptions, FloatingBushBearing};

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
