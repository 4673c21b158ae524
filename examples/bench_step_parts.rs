//! What one Rosenbrock step of the FMU-style stepping is made of, part by part: the right-hand
//! side (plain, and with the bearing Jacobians prepared alongside), the structured Jacobian
//! (served from the prepared one, and evaluated afresh), the factorisation of W for a cached
//! step size, one structured solve, and one film evaluation with and without its Jacobian.
//! Each part is timed in a loop at a state on the limit cycle (the reference turbo at 100,000
//! rpm with torque-balance rings, after 0.2 s of 50 us communication steps); best of five loops.
//! A default W23 step is about: 1 plain + 1 prepared right-hand side, 1 prepared Jacobian,
//! 1 factorisation, 3 solves, plus the step's own vector arithmetic.
//!
//! cargo run --release --example bench_step_parts

use std::hint::black_box;
use std::time::Instant;
use turborotor::bearing::film::{Film, FilmKinematics, FilmOptions};
use turborotor::model::{reference_model, BearingKind, RingSpeed};
use turborotor::ode::integrator::OdeSystem;
use turborotor::transient::{SimSettings, Simulator};

/// Best time per call of `f` over five loops of `n` calls [ns].
fn time<F: FnMut(usize)>(name: &str, n: usize, mut f: F) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for i in 0..n {
            f(i);
        }
        best = best.min(t.elapsed().as_secs_f64() / n as f64);
    }
    println!("{name:42} {:8.1} ns", best * 1e9);
    best * 1e9
}

fn main() -> Result<(), String> {
    let mut model = reference_model();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
        }
    }
    let mut sim =
        Simulator::new(&model, &SimSettings::default(), 0.0).map_err(|e| e.to_string())?;
    sim.set_shaft_speed(100_000.0 * std::f64::consts::PI / 30.0)
        .map_err(|e| e.to_string())?;
    for k in 1..=4000 {
        sim.advance_to(k as f64 * 5e-5).map_err(|e| e.to_string())?;
    }
    let mut sys = sim.system().clone();
    let t = sim.time();
    let y = sim.state().y.clone();
    let n = y.len();
    let mut dy = vec![0.0; n];
    // Two nearby states, alternated, so that nothing is served from a previous call.
    let mut y_alt = y.clone();
    y_alt[0] *= 1.0 + 1e-9;
    let states = [y.clone(), y_alt];
    let rhs = time("right-hand side", 20_000, |i| {
        sys.rhs(t, black_box(&states[i % 2]), &mut dy).unwrap_or(());
    });
    let prep = time("right-hand side + bearing Jacobians", 20_000, |i| {
        sys.rhs_preparing_jacobian(t, black_box(&states[i % 2]), &mut dy)
            .unwrap_or(());
    });
    sys.rhs_preparing_jacobian(t, &y, &mut dy)
        .map_err(|e| e.to_string())?;
    let jac = time("structured Jacobian, prepared", 20_000, |_| {
        black_box(sys.structured_jacobian(t, black_box(&y)).unwrap_or(false));
    });
    time("structured Jacobian, afresh", 20_000, |i| {
        black_box(
            sys.structured_jacobian(t, black_box(&states[1 - i % 2]))
                .unwrap_or(false),
        );
    });
    sys.structured_jacobian(t, &y).map_err(|e| e.to_string())?;
    let factor = time("factorisation of W (cached step)", 20_000, |_| {
        black_box(sys.structured_factor(black_box(6e-6)));
    });
    let mut b = dy.clone();
    let solve = time("structured solve", 20_000, |_| {
        b.copy_from_slice(&dy);
        sys.structured_solve(black_box(&mut b));
    });
    println!(
        "{:42} {:8.1} ns (1 + 1 right-hand sides, 1 Jacobian, 1 factorisation, 3 solves)",
        "sum for one W23 step",
        rhs + prep + jac + factor + 3.0 * solve
    );
    let film = Film::new(0.005, 0.004, 20e-6, 0.01).map_err(|e| e.to_string())?;
    let opts = FilmOptions::default();
    let kin = |i: usize| FilmKinematics {
        x: 6e-6 + 1e-12 * (i % 7) as f64,
        y: -8e-6,
        vx: 0.05,
        vy: -0.02,
        omega_inner: 10000.0,
        omega_outer: 3000.0,
    };
    time("one film: response", 100_000, |i| {
        black_box(film.response(black_box(&kin(i)), &opts));
    });
    time("one film: response and Jacobian", 100_000, |i| {
        black_box(film.response_with_jacobian(black_box(&kin(i)), &opts));
    });
    Ok(())
}
