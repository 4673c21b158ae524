//! Unit tests of the harmonic balance.

use super::harmonic_balance::HarmonicBalance;
use super::*;
use crate::model::reference_model;
use crate::model::{BearingKind, RingSpeed};
use crate::system::SupportElement;

/// The y and alpha rows of (K - w^2 M + i w^2 G) T V are -i and +i times the x and beta rows
/// for any V: the axisymmetry that makes the x/beta rows a complete system.
#[test]
fn circular_orbit_rows_are_consistent() {
    let model = reference_model();
    let hb = HarmonicBalance::new(&model, &UnbalanceResponseOptions::default()).unwrap();
    let rotor = &hb.rotor;
    let nd = rotor.n_dof();
    let w: f64 = 9000.0;
    let v: Vec<C64> = (0..hb.n_c)
        .map(|i| C64::new((i as f64 * 0.7).sin(), (i as f64 * 1.3).cos()))
        .collect();
    let t = |col: usize| -> C64 {
        let st = col / 4;
        match col % 4 {
            0 => v[2 * st],
            1 => C64::new(0.0, -1.0).mul(v[2 * st]),
            2 => C64::new(0.0, 1.0).mul(v[2 * st + 1]),
            _ => v[2 * st + 1],
        }
    };
    let q: Vec<C64> = (0..nd).map(t).collect();
    let row = |r: usize| -> C64 {
        (0..nd).fold(C64::default(), |acc, c| {
            let z = C64::new(
                hb.stiffness[(r, c)] - w * w * hb.mass[(r, c)],
                w * w * rotor.gyroscopic[(r, c)],
            );
            acc.add(z.mul(q[c]))
        })
    };
    let mut size = 0.0_f64;
    let mut worst = 0.0_f64;
    for s in 0..rotor.n_stations() {
        let (x, y, a, b) = (row(4 * s), row(4 * s + 1), row(4 * s + 2), row(4 * s + 3));
        let ey = y.add(C64::new(0.0, -1.0).mul(x).scale(-1.0)).abs();
        let ea = a.add(C64::new(0.0, 1.0).mul(b).scale(-1.0)).abs();
        worst = worst.max(ey).max(ea);
        size = size.max(x.abs()).max(b.abs());
    }
    assert!(worst <= 1e-9 * size, "worst {worst:e} of {size:e}");
}

fn torque_balance_model() -> RotorModel {
    let mut model = reference_model();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
        }
    }
    model
}

/// The analytic Jacobian (films through the whirl chain rule, ring translations, ring spins)
/// equals central differences of the residual at a converged large-orbit point.
#[test]
fn jacobian_matches_finite_differences() {
    let model = torque_balance_model();
    let hb = HarmonicBalance::new(&model, &UnbalanceResponseOptions::default()).unwrap();
    let w = 90000.0 * std::f64::consts::PI / 30.0;
    let sol = hb.solve(w, hb.start(None, w)).unwrap();
    assert_eq!(sol.status, SolveStatus::Converged);
    let zc = hb.shaft_matrix(w);
    let n = hb.n;
    let mut jac = Vec::new();
    hb.residual(&sol.unknowns, w, &zc, Some(&mut jac));
    let mut worst = 0.0_f64;
    for c in 0..n {
        let h = if c >= 2 * hb.n_c
            && hb
                .supports
                .iter()
                .any(|s| matches!(s.element, SupportElement::FloatingBush { spin: Some(i), .. } if i == c))
        {
            1e-6 * w
        } else {
            1e-6 * sol.unknowns[c].abs().max(1e-9)
        };
        let mut up = sol.unknowns.clone();
        let mut dn = sol.unknowns.clone();
        up[c] += h;
        dn[c] -= h;
        let ru = hb.residual(&up, w, &zc, None);
        let rd = hb.residual(&dn, w, &zc, None);
        let col_size = (0..n).map(|r| jac[r * n + c].abs()).fold(1e-300, f64::max);
        for r in 0..n {
            let fd = (ru[r] - rd[r]) / (2.0 * h);
            worst = worst.max((fd - jac[r * n + c]).abs() / col_size);
        }
    }
    assert!(
        worst < 1e-5,
        "worst column-relative Jacobian error {worst:e}"
    );
}

/// Small orbits: the torque-balance ring speed tends to the concentric ratio (physics.md B3),
/// and the Newton converges in a few steps (a wrong spin Jacobian would need many).
#[test]
fn torque_balance_tends_to_the_concentric_ratio() {
    let model = torque_balance_model();
    let opts = UnbalanceResponseOptions {
        unbalance_scale: 1e-4,
        ..Default::default()
    };
    let hb = HarmonicBalance::new(&model, &opts).unwrap();
    let w = 60000.0 * std::f64::consts::PI / 30.0;
    let sol = hb.solve(w, hb.start(None, w)).unwrap();
    assert_eq!(sol.status, SolveStatus::Converged);
    assert!(sol.iterations <= 5, "{} iterations", sol.iterations);
    for (s, b) in hb.supports.iter().zip(hb.bearing_orbits(&sol)) {
        let SupportElement::FloatingBush { bush, .. } = &s.element else {
            panic!("not a bush")
        };
        let ratio = b.ring_speed_ratio.unwrap();
        let concentric = bush.concentric_ring_speed_ratio();
        assert!(
            (ratio - concentric).abs() < 1e-4 * concentric,
            "{ratio} vs {concentric}"
        );
    }
}
