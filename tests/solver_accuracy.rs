//! Accuracy of the fast solver settings on the reference turbo at 100,000 rpm (both bushes with
//! torque-balance ring spin, gravity, two-plane unbalance, Alford), against an explicit
//! Dormand-Prince run at rtol 1e-8 on the same reduced model, over a short window after the
//! start-up transient. Compared: peak-to-peak x at the compressor nut, dominant subsynchronous
//! whirl frequency, mean ring speed ratios and mean friction power. The longer benchmark with a
//! 24-mode reference is `examples/bench_realtime.rs`.

use turborotor::model::{reference_model, BearingKind, RingSpeed, RotorModel};
use turborotor::transient::{SimSettings, Simulator, SolverKind};

const COMM: f64 = 5e-5;
const WARMUP: f64 = 0.02;
const WINDOW: f64 = 0.02;

fn model() -> RotorModel {
    let mut m = reference_model();
    for b in &mut m.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
        }
    }
    m
}

#[derive(Debug)]
struct Summary {
    pp: f64,
    whirl: f64,
    rsr: [f64; 2],
    power: f64,
}

fn spectrum(nut: &[(f64, f64)], f: f64) -> f64 {
    let n = nut.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (k, &(x, y)) in nut.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / n).cos();
        let (s, c) = (-2.0 * std::f64::consts::PI * f * k as f64 * COMM).sin_cos();
        re += w * (x * c - y * s);
        im += w * (x * s + y * c);
    }
    (re * re + im * im).sqrt()
}

fn run(settings: &SimSettings) -> Summary {
    let omega = 100_000.0 * std::f64::consts::PI / 30.0;
    let f_sync = 100_000.0 / 60.0;
    let mut sim = Simulator::new(&model(), settings, 0.0).unwrap();
    sim.set_shaft_speed(omega).unwrap();
    let (n_warm, n_win) = (
        (WARMUP / COMM).round() as usize,
        (WINDOW / COMM).round() as usize,
    );
    let (mut nut, mut rsr, mut power) = (vec![], [0.0; 2], 0.0);
    for k in 1..=n_warm + n_win {
        sim.advance_to(k as f64 * COMM).unwrap();
        if k > n_warm {
            let o = sim.outputs();
            nut.push((o.probes[0].x, o.probes[0].y));
            rsr[0] += o.bearings[0].ring_speed_ratio / n_win as f64;
            rsr[1] += o.bearings[1].ring_speed_ratio / n_win as f64;
            power += o.total_friction_power / n_win as f64;
        }
    }
    let hi = nut.iter().map(|p| p.0).fold(f64::MIN, f64::max);
    let lo = nut.iter().map(|p| p.0).fold(f64::MAX, f64::min);
    // Largest interior local maximum of the forward spectrum between 0.05 and 0.9 x synchronous.
    let (mut best, mut whirl) = (0.0, 0.0);
    let mut f = 0.05 * f_sync;
    let (mut prev2, mut prev1) = (f64::MAX, spectrum(&nut, f));
    while f < 0.9 * f_sync {
        let a = spectrum(&nut, f + 5.0);
        if prev1 > prev2 && prev1 >= a && prev1 > best {
            (best, whirl) = (prev1, f);
        }
        (prev2, prev1) = (prev1, a);
        f += 5.0;
    }
    let (mut a, mut b) = (whirl - 5.0, whirl + 5.0);
    for _ in 0..30 {
        let (c, d) = (b - 0.618 * (b - a), a + 0.618 * (b - a));
        if spectrum(&nut, c) > spectrum(&nut, d) {
            b = d;
        } else {
            a = c;
        }
    }
    Summary {
        pp: hi - lo,
        whirl: 0.5 * (a + b),
        rsr,
        power,
    }
}

fn tight() -> Summary {
    run(&SimSettings {
        solver: SolverKind::Explicit,
        relative_tolerance: 1e-8,
        ..SimSettings::default()
    })
}

/// Largest relative deviations [p-p, whirl, RSR (worst bearing), power].
fn deviations(a: &Summary, r: &Summary) -> [f64; 4] {
    let d = |x: f64, y: f64| (x / y - 1.0).abs();
    [
        d(a.pp, r.pp),
        d(a.whirl, r.whirl),
        d(a.rsr[0], r.rsr[0]).max(d(a.rsr[1], r.rsr[1])),
        d(a.power, r.power),
    ]
}

#[test]
fn default_fixed_cost_and_fourth_order_settings_match_the_tight_explicit_solution() {
    let reference = tight();
    assert!(reference.pp > 1e-6 && reference.pp < 1e-3, "{reference:?}");
    assert!(
        reference.whirl.abs() > 50.0,
        "subsynchronous whirl present: {reference:?}"
    );
    for (label, settings) in [
        ("default", SimSettings::default()),
        ("fixed cost", SimSettings::fixed_cost()),
        (
            "Rosenbrock 4(3)",
            SimSettings {
                solver: SolverKind::Rosenbrock4,
                ..SimSettings::default()
            },
        ),
    ] {
        let s = run(&settings);
        let dev = deviations(&s, &reference);
        assert!(
            dev.iter().all(|&e| e < 0.02),
            "{label}: deviations [p-p, whirl, RSR, power] {dev:?}\n{s:?}\nvs {reference:?}"
        );
    }
}

/// The massless ring drops the ring inertia (m_r Omega^2 is comparable to the film stiffness at
/// 100,000 rpm), so it is an approximation: p-p within 10 %, whirl within 5 %, ring speeds and
/// friction power within 2 % here.
#[test]
fn quasi_static_ring_approximates_the_dynamic_ring() {
    let dynamic = run(&SimSettings::default());
    for solver in [SolverKind::Rosenbrock, SolverKind::Explicit] {
        let qs = run(&SimSettings {
            quasi_static_ring: true,
            solver,
            ..SimSettings::default()
        });
        let dev = deviations(&qs, &dynamic);
        assert!(
            dev[0] < 0.10 && dev[1] < 0.05 && dev[2] < 0.02 && dev[3] < 0.02,
            "{solver:?}: deviations [p-p, whirl, RSR, power] {dev:?}\n{qs:?}\nvs {dynamic:?}"
        );
    }
}
