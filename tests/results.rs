//! The results layer on synthetic orbits whose answers are known in closed form: whirl lines
//! (frequency, direction, amplitude), the end of a decaying start-up transient, orbit size and
//! the limit-cycle state.

use std::f64::consts::PI;
use turborotor::results::{analyse_orbit, orbit_size, AnalysisOptions, OrbitState, Whirl};

const RUNNING_HZ: f64 = 1000.0;
const DT: f64 = 1.0 / 40_000.0; // 40 samples per revolution

/// Samples of z(t) = x + i y over `duration`.
fn record(duration: f64, z: impl Fn(f64) -> (f64, f64)) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = (duration / DT).round() as usize + 1;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * DT).collect();
    let (x, y) = t.iter().map(|&t| z(t)).unzip();
    (t, x, y)
}

fn phasor(r: f64, f: f64, phase: f64, t: f64) -> (f64, f64) {
    let a = 2.0 * PI * f * t + phase;
    (r * a.cos(), r * a.sin())
}

#[test]
fn pure_circle_pp_is_exact_and_settled_from_the_start() {
    let r = 2.5e-5;
    // Offset centre, as gravity sag would give: pp does not depend on it.
    let (t, x, y) = record(0.05, |t| {
        let (a, b) = phasor(r, RUNNING_HZ, 0.4, t);
        (a + 3e-6, b - 8e-6)
    });
    let a = analyse_orbit(&t, &x, &y, RUNNING_HZ, &AnalysisOptions::default()).unwrap();
    assert!(a.settling.settled);
    assert_eq!(
        a.settling.start_index,
        t.len() % ((a.window_revolutions * 40) as usize)
    );
    assert!(
        (a.orbit.max_diameter - 2.0 * r).abs() < 1e-12 * r,
        "{:?}",
        a.orbit
    );
    // x and y pp need samples at the extremes, which a phase of 0.4 rad misses by at most half
    // a sample: 2r cos(pi/40) <= pp <= 2r. The diameter above needs only opposite samples.
    for pp in [a.orbit.x_pp, a.orbit.y_pp] {
        assert!(
            pp <= 2.0 * r * (1.0 + 1e-12) && pp >= 2.0 * r * (PI / 40.0).cos(),
            "{pp}"
        );
    }
    let (t0, x0, y0) = record(0.05, |t| phasor(r, RUNNING_HZ, 0.0, t));
    let b = analyse_orbit(&t0, &x0, &y0, RUNNING_HZ, &AnalysisOptions::default()).unwrap();
    assert!(
        (b.orbit.x_pp - 2.0 * r).abs() < 1e-12 * r && (b.orbit.y_pp - 2.0 * r).abs() < 1e-12 * r
    );
    assert_eq!(a.lines.len(), 1);
    assert_eq!(a.lines[0].direction, Whirl::Forward);
    assert!((a.lines[0].frequency_hz - RUNNING_HZ).abs() < 1e-6 * RUNNING_HZ);
    assert!((a.lines[0].amplitude / r - 1.0).abs() < 1e-4);
    assert!(a.subsynchronous.is_none());
    assert_eq!(a.limit_cycle.state, OrbitState::Stationary);
    // Direct check of the orbit size routine too.
    let o = orbit_size(&x[..2000], &y[..2000]); // 50 whole revolutions
    assert!((o.centre.0 - 3e-6).abs() < 1e-9 && (o.centre.1 + 8e-6).abs() < 1e-9);
}

#[test]
fn decaying_spiral_settles_where_the_excess_diameter_meets_the_tolerance() {
    // z = (r + B exp(-t/tau)) exp(i Omega t): a window starting at t0 has diameter
    // 2 (r + B exp(-t0/tau)) (its largest radius, at its start, against a nearly opposite
    // point half a revolution later), so the diameter test |D - 2r| <= tol 2r first holds for
    // the window starting just after t* = tau ln(B / (tol r)).
    let (r, b, tau) = (1.0e-5, 3.0e-5, 0.02);
    let (t, x, y) = record(0.4, |t| {
        phasor(r + b * (-t / tau).exp(), RUNNING_HZ, 0.0, t)
    });
    let opts = AnalysisOptions::default();
    let a = analyse_orbit(&t, &x, &y, RUNNING_HZ, &opts).unwrap();
    let t_star = tau * (b / (opts.tolerance * r)).ln();
    let window = a.window_revolutions as f64 / RUNNING_HZ;
    assert!(a.settling.settled);
    assert!(
        a.settling.settle_time >= t_star - window * 0.05
            && a.settling.settle_time <= t_star + window + DT,
        "settle {} s vs analytic {t_star} s (window {window} s)",
        a.settling.settle_time
    );
    assert!((a.settle_revolutions - a.settling.settle_time * RUNNING_HZ).abs() < 1e-9);
    // After the transient the orbit is within the tolerance of the final circle.
    assert!(
        a.orbit.max_diameter >= 2.0 * r && a.orbit.max_diameter <= 2.0 * r * (1.0 + opts.tolerance)
    );
    assert_eq!(a.limit_cycle.state, OrbitState::Stationary);
    assert!(a.limit_cycle.reached);
}

#[test]
fn forward_1x_and_backward_04x_with_a_start_transient() {
    // Stationary part: forward 1x circle r1 and backward 0.4x circle r2. Start-up transient: a
    // forward 0.7x component decaying with tau, gone (< 1e-9 of r1) well before the record ends.
    let (r1, r2, b, tau) = (2.0e-5, 0.8e-5, 4.0e-5, 0.015);
    let (t, x, y) = record(0.4, |t| {
        let p = phasor(r1, RUNNING_HZ, 0.3, t);
        let q = phasor(r2, -0.4 * RUNNING_HZ, 1.2, t);
        let s = phasor(b * (-t / tau).exp(), 0.7 * RUNNING_HZ, 2.0, t);
        (p.0 + q.0 + s.0, p.1 + q.1 + s.1)
    });
    let opts = AnalysisOptions::default();
    let a = analyse_orbit(&t, &x, &y, RUNNING_HZ, &opts).unwrap();
    assert_eq!(
        a.lines.len(),
        2,
        "the transient's 0.7x line is excluded: {:?}",
        a.lines
    );
    let (l1, l2) = (a.lines[0], a.lines[1]);
    assert_eq!(l1.direction, Whirl::Forward);
    assert!((l1.order(RUNNING_HZ) - 1.0).abs() < 1e-4, "{l1:?}");
    assert!((l1.amplitude / r1 - 1.0).abs() < 0.01, "{l1:?}");
    assert_eq!(l2.direction, Whirl::Backward);
    assert!((l2.order(RUNNING_HZ) + 0.4).abs() < 1e-4, "{l2:?}");
    assert!((l2.amplitude / r2 - 1.0).abs() < 0.01, "{l2:?}");
    let sub = a.subsynchronous.expect("sub-synchronous line");
    assert_eq!(sub.direction, Whirl::Backward);
    // Window: 2 periods of the slowest line (0.4x) = 5 revolutions.
    assert_eq!(a.window_revolutions, 5);
    // Settle bounds in closed form. Upper: the window diameter exceeds the stationary one by
    // at most 2 B exp(-t0/tau), so every window starting after
    // t_hi = tau ln(2B / (tol D)) passes. Lower: the window RMS radius is
    // sqrt(r1^2 + r2^2 + mean a^2); it fails while a(t0 + W) > R sqrt((1 + tol)^2 - 1).
    let d = a.settling.reference_diameter;
    let big_r = (r1 * r1 + r2 * r2).sqrt();
    let w = 5.0 / RUNNING_HZ;
    let t_hi = tau * (2.0 * b / (opts.tolerance * d)).ln() + w;
    let t_lo = tau * (b / (big_r * ((1.0 + opts.tolerance).powi(2) - 1.0).sqrt())).ln() - 2.0 * w;
    let ts = a.settling.settle_time;
    assert!(
        ts >= t_lo && ts <= t_hi,
        "settle {ts} s outside [{t_lo}, {t_hi}] s"
    );
    // pp after the transient: close to the rosette's widest span, never more than 2 (r1 + r2)
    // plus what the tolerance lets through.
    let pp = a.orbit.max_diameter;
    assert!(
        pp <= 2.0 * (r1 + r2) * (1.0 + opts.tolerance) && pp >= 2.0 * (r1 + r2) * 0.95,
        "pp {pp}"
    );
    assert!(a.limit_cycle.reached);
    assert!((a.limit_cycle.after_revolutions.unwrap() - ts * RUNNING_HZ).abs() < 1e-9);
}

#[test]
fn growing_and_decaying_orbits_are_not_limit_cycles() {
    for (rate, state) in [(8.0, OrbitState::Growing), (-8.0, OrbitState::Decaying)] {
        let (t, x, y) = record(0.2, |t| {
            phasor(1e-5 * (rate * t).exp(), 0.3 * RUNNING_HZ, 0.0, t)
        });
        let a = analyse_orbit(&t, &x, &y, RUNNING_HZ, &AnalysisOptions::default()).unwrap();
        assert_eq!(a.limit_cycle.state, state, "rate {rate}");
        assert!(!a.limit_cycle.reached && a.limit_cycle.after_revolutions.is_none());
        // ln growth `rate` per second = rate / 1000 per revolution.
        assert!(
            (a.limit_cycle.growth_per_revolution - rate / RUNNING_HZ).abs() < 1e-3,
            "{:?}",
            a.limit_cycle
        );
    }
    // Too short a record is an error, not a guess.
    let (t, x, y) = record(0.004, |t| phasor(1e-5, RUNNING_HZ, 0.0, t));
    let e = analyse_orbit(&t, &x, &y, RUNNING_HZ, &AnalysisOptions::default()).unwrap_err();
    assert!(e.to_string().contains("revolutions"), "{e}");
}
