//! Release-mode benchmark of the nonlinear transient on the reference turbo at 100,000 rpm.
//! Prints the real-time factor (simulated time / wall time) and the accuracy of the default
//! settings against a tighter, larger reference run measured in the same process.
//!
//! cargo run --release --example bench_transient [-- simulated_seconds]

use std::time::Instant;
use turborotor::model::reference_model;
use turborotor::transient::{SimSettings, Simulator};

fn run(settings: &SimSettings, t_end: f64, rpm: f64) -> (f64, Vec<f64>, turborotor::transient::SimOutputs, u64) {
    let model = reference_model();
    let mut sim = Simulator::new(&model, settings, 0.0).expect("model builds");
    sim.set_shaft_speed(rpm * std::f64::consts::PI / 30.0).unwrap();
    let n = 200;
    let start = Instant::now();
    let mut nut_x = vec![];
    for k in 1..=n {
        sim.advance_to(t_end * k as f64 / n as f64).expect("integrates");
        nut_x.push(sim.outputs().probes[0].x);
    }
    let wall = start.elapsed().as_secs_f64();
    (wall, nut_x, sim.outputs().clone(), sim.state().control.accepted)
}

fn main() {
    let t_end: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.02);
    let rpm = 100_000.0;
    for (label, settings) in [
        ("default (12 modes, rtol 1e-6)", SimSettings::default()),
        ("tight (24 modes, rtol 1e-8)", SimSettings { modes: Some(24), relative_tolerance: 1e-8, ..SimSettings::default() }),
    ] {
        let (wall, nut, out, steps) = run(&settings, t_end, rpm);
        let half = &nut[nut.len() / 2..];
        let pp = half.iter().cloned().fold(f64::MIN, f64::max) - half.iter().cloned().fold(f64::MAX, f64::min);
        println!(
            "{label}: {t_end} s simulated in {wall:.3} s wall, real-time factor {:.4}, {steps} steps; nut x p-p (2nd half) {:.4} mil; RSR {:.4}/{:.4}; eps_o {:.3}/{:.3}; friction {:.1} W",
            t_end / wall,
            pp / 25.4e-6,
            out.bearings[0].ring_speed_ratio,
            out.bearings[1].ring_speed_ratio,
            out.bearings[0].outer_eccentricity,
            out.bearings[1].outer_eccentricity,
            out.total_friction_power
        );
    }
}
