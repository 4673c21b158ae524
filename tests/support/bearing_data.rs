//! Shared data and checks of the bearing validation tests: the S2 film and its spot states, the
//! S6 floating bush, and comparisons to a relative tolerance or to printed digits.
#![allow(dead_code)]

use turborotor::bearing::{Film, FilmKinematics};
use turborotor::model::{FloatingBush, RingSpeed};

pub fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300) || (a - b).abs() <= 1e-300
}

pub fn assert_rel(label: &str, got: f64, want: f64, tol: f64) {
    assert!(
        rel_close(got, want, tol),
        "{label}: got {got:.12e}, want {want:.12e} (rel tol {tol:e})"
    );
}

/// validation.md S2 film.
pub fn s2_film() -> Film {
    Film::new(4e-3, 5e-3, 10e-6, 0.01).unwrap()
}

pub struct S2Row {
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub wj: f64,
    pub wb: f64,
    pub fx: f64,
    pub fy: f64,
    pub ti: f64,
    pub to: f64,
}

#[rustfmt::skip]
pub const S2: [S2Row; 8] = [
    S2Row { x: 0.0, y: -0.5, vx: 0.0, vy: 0.0, wj: 10000.0, wb: 0.0, fx: 3.022998940e+02, fy: 2.222222222e+02, ti: -2.397238160e-02, to: 2.246088213e-02 },
    S2Row { x: 0.3, y: -0.4, vx: 0.0, vy: 0.0, wj: 10000.0, wb: 2000.0, fx: 1.302078983e+02, fy: 4.309892570e+02, ti: -1.948020517e-02, to: 1.766640581e-02 },
    S2Row { x: 0.3, y: -0.4, vx: 2.0e-2, vy: -1.0e-2, wj: 10000.0, wb: 2000.0, fx: -2.714551782e+02, fy: 9.542554565e+02, ti: -1.946177832e-02, to: 1.768483266e-02 },
    S2Row { x: -0.6, y: 0.2, vx: -3.0e-2, vy: 5.0e-2, wj: 15000.0, wb: 3000.0, fx: 3.843275463e+03, fy: -3.660575711e+03, ti: -3.828683190e-02, to: 2.400992856e-02 },
    S2Row { x: 0.0, y: 0.0, vx: 1.0e-2, vy: 0.0, wj: 0.0, wb: 0.0, fx: -7.853981634e+01, fy: 0.0, ti: 0.0, to: 0.0 },
    S2Row { x: 0.7, y: 0.0, vx: 0.0, vy: 0.0, wj: 0.0, wb: 0.0, fx: 0.0, fy: 0.0, ti: 0.0, to: 0.0 },
    S2Row { x: 0.5, y: 0.5, vx: 0.0, vy: -4.0e-2, wj: 0.0, wb: 1000.0, fx: -1.650628492e+02, fy: 1.680697662e+02, ti: 2.010613542e-03, to: -3.676276619e-03 },
    S2Row { x: 0.0, y: 0.9, vx: 0.0, vy: 0.0, wj: -8000.0, wb: 0.0, fx: 3.413987925e+03, fy: -8.975069252e+03, ti: 5.226436181e-02, to: -2.153847049e-02 },
];

pub fn s2_kin(r: &S2Row) -> FilmKinematics {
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

/// A spread of states used by the invariant tests (S2 rows plus extra ones).
pub fn invariant_states() -> Vec<FilmKinematics> {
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

/// Compare with a value printed to `decimals` decimals: within half a unit of the last digit.
pub fn assert_printed(label: &str, got: f64, printed: f64, decimals: i32) {
    let half = 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9);
    assert!(
        (got - printed).abs() <= half,
        "{label}: got {got:.6}, printed {printed}"
    );
}

/// validation.md S6 geometry. The table gives only mu_o/mu_i; the loaded columns were generated
/// with (mu_i, mu_o) = (0.01, 0.01), (0.006, 0.012), (0.005, 0.015) Pa s. These absolute values
/// were identified by fitting mu_i to one RSR per ratio; all other loaded values of each row
/// (RSR at the other loads, eps_i, eps_o, Couette-only column) are then independent checks.
pub fn s6_bush(mu_ratio: f64) -> FloatingBush {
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
