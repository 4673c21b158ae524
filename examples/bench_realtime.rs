//! Real-time benchmark of FMU-style stepping on the reference turbo at 100,000 rpm, both bushes
//! nonlinear with the ring spin from the torque balance, gravity, two-plane unbalance and Alford.
//!
//! Every case runs the same experiment: start at rest-centred, step with a fixed communication
//! interval (like an FMU master) through a warm-up that lets the start-up transient settle into
//! the limit cycle, then a measured window. Reported per case: real-time factor over the window
//! (simulated / wall), and the errors against the tight reference (24 modes, explicit DP5,
//! rtol 1e-8, dynamic ring) of
//!   * peak-to-peak x at the compressor-nut probe over the window,
//!   * dominant subsynchronous whirl frequency (library line search on x + i y at the nut; "none"
//!     when no line below 0.95 x running speed reaches 3 % of the strongest),
//!   * mean ring speed ratio of each bearing,
//!   * mean total friction power.
//!
//! cargo run --release --example bench_realtime [-- warmup_s window_s]
//! (defaults 0.3 s warm-up, which lets the ring spin settle (time constant ~40 ms), and a 0.2 s
//! window; the whole run takes a few minutes on a loaded 2-core machine). Cases are run three
//! times (`BENCH_REPS`) and the fastest wall time is kept. `BENCH_COMM_STEP=1e-4` changes the communication interval;
//! `BENCH_EXPLORE=1` adds a fixed-step and tolerance sweep; `BENCH_QUICK=1` keeps only the
//! explicit baseline (the ratio baseline) and the FMU's settings.

// The experiment and the tight reference are shared with the test that pins the default row's
// errors (`tests/regime_accuracy.rs`, reference `tests/reference/bench-realtime.json`).
#[path = "../tests/support/regime.rs"]
mod regime;

use std::time::Instant;
use turborotor::model::RotorModel;
use turborotor::results::{dominant_subsynchronous, whirl_lines, LineOptions};
use turborotor::transient::{SimSettings, Simulator, SolverKind};

/// Communication interval of the master [s] (`BENCH_COMM_STEP` overrides; the nut orbit is
/// sampled at this interval, so keep it at most about 1/10 of a revolution).
fn comm_step() -> f64 {
    std::env::var("BENCH_COMM_STEP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(regime::bench_realtime_case().comm)
}

fn model() -> RotorModel {
    regime::bench_realtime_case().model
}

struct Run {
    wall: f64,
    steps: u64,
    rejected: u64,
    /// Nut probe x, y at every communication point of the window.
    nut: Vec<(f64, f64)>,
    rsr: Vec<f64>,
    power: f64,
}

fn run(settings: &SimSettings, warmup: f64, window: f64, omega: f64) -> Result<Run, String> {
    let comm = comm_step();
    let model = model();
    let mut sim = Simulator::new(&model, settings, 0.0).map_err(|e| e.to_string())?;
    sim.set_shaft_speed(omega).map_err(|e| e.to_string())?;
    let n_warm = (warmup / comm).round() as usize;
    let n_win = (window / comm).round() as usize;
    for k in 1..=n_warm {
        sim.advance_to(k as f64 * comm).map_err(|e| e.to_string())?;
    }
    let (acc0, rej0) = (sim.state().control.accepted, sim.state().control.rejected);
    let nb = sim.outputs().bearings.len();
    let (mut nut, mut rsr, mut power) = (Vec::with_capacity(n_win), vec![0.0; nb], 0.0);
    let start = Instant::now();
    for k in 1..=n_win {
        sim.advance_to((n_warm + k) as f64 * comm)
            .map_err(|e| e.to_string())?;
        let out = sim.outputs();
        nut.push((out.probes[0].x, out.probes[0].y));
        for (s, b) in rsr.iter_mut().zip(&out.bearings) {
            *s += b.ring_speed_ratio;
        }
        power += out.total_friction_power;
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = sim.state().control.accepted - acc0;
    let rejected = sim.state().control.rejected - rej0;
    Ok(Run {
        wall,
        steps,
        rejected,
        nut,
        rsr: rsr.iter().map(|s| s / n_win as f64).collect(),
        power: power / n_win as f64,
    })
}

fn peak_to_peak(nut: &[(f64, f64)]) -> f64 {
    let hi = nut.iter().map(|p| p.0).fold(f64::MIN, f64::max);
    let lo = nut.iter().map(|p| p.0).fold(f64::MAX, f64::min);
    hi - lo
}

/// Dominant forward or backward subsynchronous line (below 0.95 x running speed, at least 3 % of
/// the strongest line) of x + i y at the nut, by the library's own line search; None when the
/// orbit has no such line.
fn subsynchronous_frequency(nut: &[(f64, f64)], f_sync: f64) -> Option<f64> {
    let (x, y): (Vec<f64>, Vec<f64>) = nut.iter().copied().unzip();
    let lines = whirl_lines(&x, &y, comm_step(), &LineOptions::default()).ok()?;
    dominant_subsynchronous(&lines, f_sync, 0.95).map(|l| l.frequency_hz)
}

struct Metrics {
    pp: f64,
    whirl: Option<f64>,
    rsr: Vec<f64>,
    power: f64,
}

fn metrics(r: &Run, f_sync: f64) -> Metrics {
    Metrics {
        pp: peak_to_peak(&r.nut),
        whirl: subsynchronous_frequency(&r.nut, f_sync),
        rsr: r.rsr.clone(),
        power: r.power,
    }
}

fn whirl_text(w: Option<f64>) -> String {
    w.map_or("none".into(), |f| format!("{f:.1} Hz"))
}

fn whirl_error(w: Option<f64>, reference: Option<f64>) -> String {
    match (w, reference) {
        (Some(a), Some(b)) => format!("{:.2} %", rel(a, b)),
        (None, None) => "0 % (no line in either)".into(),
        _ => "differs: a line in one run only".into(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0).abs()
}

fn main() {
    let arg = |i: usize, d: f64| -> f64 {
        std::env::args()
            .nth(i)
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let experiment = regime::bench_realtime_case();
    let (warmup, window) = (arg(1, experiment.warmup), arg(2, experiment.window));
    let rpm = experiment.rpm;
    let omega = rpm * std::f64::consts::PI / 30.0;
    let f_sync = rpm / 60.0;
    println!("reference turbo, {rpm} rpm, torque-balance ring spin, comm step {} s, warm-up {warmup} s, window {window} s", comm_step());
    // Other work on the machine slows every case; the load average says how busy it was.
    if let Ok(load) = std::fs::read_to_string("/proc/loadavg") {
        println!(
            "load average at start (1, 5, 15 min): {}",
            load.split_whitespace()
                .take(3)
                .collect::<Vec<_>>()
                .join(" ")
        );
    }

    let reference = regime::bench_realtime_reference(regime::BENCH_REALTIME_REFERENCE_RTOL);
    let t = Instant::now();
    let r = run(&reference, warmup, window, omega).expect("reference integrates");
    let m_ref = metrics(&r, f_sync);
    println!(
        "reference (24 modes, DP5, rtol 1e-8, dynamic ring): total {:.1} s wall, window RTF {:.4}; p-p {:.4} mil, subsynchronous whirl {}, RSR {:.4}/{:.4}, friction {:.2} W",
        t.elapsed().as_secs_f64(),
        window / r.wall,
        m_ref.pp / 25.4e-6,
        whirl_text(m_ref.whirl),
        m_ref.rsr[0],
        m_ref.rsr[1],
        m_ref.power
    );

    // The explicit baseline at the default tolerance (its steps are held by the stiff ring's
    // stability, not by the tolerance).
    let explicit = SimSettings {
        solver: SolverKind::Explicit,
        relative_tolerance: 3e-3,
        quasi_static_ring: false,
        ..SimSettings::default()
    };
    let cases: Vec<(&str, SimSettings)> = vec![
        (
            "explicit baseline (12 modes, DP5, rtol 3e-3, dynamic ring)",
            explicit.clone(),
        ),
        (
            "quasi-static ring (explicit DP5, rtol 3e-3)",
            SimSettings {
                quasi_static_ring: true,
                ..explicit.clone()
            },
        ),
        (
            "default (12 modes, Rosenbrock-W 2(3), rtol 3e-3, dynamic ring)",
            SimSettings::default(),
        ),
        (
            "default with the dense iteration matrix (LU of the reduced 22-unknown W every step)",
            SimSettings {
                dense_iteration_matrix: true,
                ..SimSettings::default()
            },
        ),
        (
            "Rosenbrock 4(3), rtol 3e-3",
            SimSettings {
                solver: SolverKind::Rosenbrock4,
                ..SimSettings::default()
            },
        ),
        (
            "Rosenbrock-W 2(3), 24 modes, rtol 3e-3",
            SimSettings {
                modes: Some(24),
                ..SimSettings::default()
            },
        ),
        (
            "accurate (Rosenbrock-W 2(3), rtol 1e-3)",
            SimSettings {
                relative_tolerance: 1e-3,
                ..SimSettings::default()
            },
        ),
        (
            "fixed cost (Rosenbrock 4(3), equal steps <= 25 us, no rejection)",
            SimSettings::fixed_cost(),
        ),
    ];
    let mut cases = cases;
    if std::env::var_os("BENCH_QUICK").is_some() {
        // The explicit baseline (the ratio baseline) and the FMU's settings: default (structured and
        // dense iteration matrix), accurate, fixed cost.
        cases.retain(|(label, _)| {
            ["default", "accurate", "fixed cost", "explicit baseline"]
                .iter()
                .any(|k| label.starts_with(k))
        });
    }
    if std::env::var_os("BENCH_EXPLORE").is_some() {
        for (reuse, rtol) in [(1, 1e-3), (2, 1e-3), (1, 3e-3), (1, 1e-2)] {
            cases.push((
                Box::leak(
                    format!("explore: rosenbrock, reuse {reuse}, rtol {rtol:e}").into_boxed_str(),
                ),
                SimSettings {
                    relative_tolerance: rtol,
                    jacobian_reuse: reuse,
                    ..SimSettings::default()
                },
            ));
        }
        for h in [1.6667e-5, 3.3333e-5, 5e-5] {
            cases.push((
                Box::leak(format!("explore: fixed step {h:e}").into_boxed_str()),
                SimSettings {
                    solver: SolverKind::FixedStep { max_step: h },
                    ..SimSettings::default()
                },
            ));
        }
        cases.push((
            "explore: Rosenbrock 4(3), rtol 1e-2",
            SimSettings {
                solver: SolverKind::Rosenbrock4,
                relative_tolerance: 1e-2,
                ..SimSettings::default()
            },
        ));
    }
    let reps: usize = std::env::var("BENCH_REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    let mut baseline_wall = None;
    for (label, s) in &cases {
        // Best of `BENCH_REPS` (default 3): the machine is shared.
        let mut best: Option<Run> = None;
        for _ in 0..reps {
            match run(s, warmup, window, omega) {
                Ok(r) => {
                    if best.as_ref().is_none_or(|b| r.wall < b.wall) {
                        best = Some(r);
                    }
                }
                Err(e) => {
                    println!("{label}: failed: {e}");
                    break;
                }
            }
        }
        let Some(r) = best else { continue };
        let m = metrics(&r, f_sync);
        let base = *baseline_wall.get_or_insert(r.wall);
        println!(
            "{label}: RTF {:.3} (x{:.1} vs explicit baseline), {} steps ({} rejected) in window; errors vs reference: p-p {:.2} %, whirl {} ({}), RSR {:.2} % / {:.2} %, friction {:.2} %",
            window / r.wall,
            base / r.wall,
            r.steps,
            r.rejected,
            rel(m.pp, m_ref.pp),
            whirl_error(m.whirl, m_ref.whirl),
            whirl_text(m.whirl),
            rel(m.rsr[0], m_ref.rsr[0]),
            rel(m.rsr[1], m_ref.rsr[1]),
            rel(m.power, m_ref.power)
        );
    }
}
