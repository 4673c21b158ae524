//! The library side of `fmu-tests/bench_fmu.py`: the same experiment as the FMU benchmark (the
//! reference turbo at 100,000 rpm from rest, default simulator settings, `advance_to` at every
//! communication point) timed directly on `Simulator`, for communication steps of 50 us and 1 ms.
//! Prints one line per step size: `library h=<s> simulated=<s> wall=<s> rtf=<x>`, and the same
//! for the FMU's `Instance` driven directly from Rust (`instance h=...`: doStep plus getReal of
//! every output, without fmpy), which separates the FMU's own overhead (running outputs, extra
//! landing points) from the master's.
//!
//! cargo run --release --example bench_fmu_library [-- simulated_seconds [library|instance]]
//! (default 10 s simulated, about a second of wall time per run; the second argument runs one
//! side only, for profiling; library and instance runs alternate, best of `BENCH_REPEATS` each,
//! default 5; `BENCH_H` picks one communication step size)

use std::ffi::CString;
use std::path::PathBuf;
use std::time::Instant;
use turborotor::fmi::instance::Instance;
use turborotor::fmi::logging::Logger;
use turborotor::fmi::variables::{BaseType, Causality, VARIABLES};
use turborotor::model::reference_model;
use turborotor::transient::{SimSettings, Simulator};

fn main() {
    let t_end: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10.0);
    let only = std::env::args().nth(2).unwrap_or_default();
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let model = reference_model();
    // BENCH_H=<s>: one communication step size only.
    let steps: Vec<f64> = match std::env::var("BENCH_H").ok().and_then(|s| s.parse().ok()) {
        Some(h) => vec![h],
        None => vec![5e-5, 1e-3],
    };
    for h in steps {
        // Library and instance runs alternate, so that both see the same machine load; the
        // fastest of each is kept (the machine is shared).
        let (mut library_best, mut instance_best) = (f64::INFINITY, f64::INFINITY);
        let (mut library_steps, mut instance_steps, mut checksum) = (0, 0, 0.0);
        for _ in 0..repeats {
            if only != "instance" {
                let (wall, steps, x) = exit_on_error(time_library(&model, h, t_end));
                library_best = library_best.min(wall);
                (library_steps, checksum) = (steps, x);
            }
            if only != "library" {
                let (wall, steps) = exit_on_error(time_instance(h, t_end));
                instance_best = instance_best.min(wall);
                instance_steps = steps;
            }
        }
        if only != "instance" {
            println!(
                "library h={h} simulated={t_end} wall={library_best:.4} rtf={:.4} steps={library_steps} (checksum {checksum:.3e})",
                t_end / library_best
            );
        }
        if only != "library" {
            println!(
                "instance h={h} simulated={t_end} wall={instance_best:.4} rtf={:.4} steps={instance_steps}",
                t_end / instance_best
            );
        }
        if only.is_empty() {
            println!(
                "instance / library h={h}: {:.3} (best of {repeats} each)",
                library_best / instance_best
            );
        }
    }
}

fn exit_on_error<T>(r: Result<T, String>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    })
}

/// Wall time of `t_end` simulated by the library at 100,000 rpm with `advance_to` at every
/// communication point `h`, its integrator steps and a checksum of probe 1's x.
fn time_library(
    model: &turborotor::model::RotorModel,
    h: f64,
    t_end: f64,
) -> Result<(f64, u64, f64), String> {
    let mut sim = Simulator::new(model, &SimSettings::default(), 0.0)
        .map_err(|e| format!("cannot build the simulator: {e}"))?;
    sim.set_shaft_speed(100_000.0 * std::f64::consts::PI / 30.0)
        .map_err(|e| e.to_string())?;
    let n = (t_end / h).round() as usize;
    let mut checksum = 0.0;
    let start = Instant::now();
    for k in 1..=n {
        sim.advance_to(k as f64 * h)
            .map_err(|e| format!("step {k}: {e}"))?;
        checksum += sim.outputs().probes[0].x;
    }
    let wall = start.elapsed().as_secs_f64();
    Ok((wall, sim.state().control.accepted, checksum))
}

/// Wall time of `t_end` simulated through an FMU instance at 100,000 rpm with steps `h`, and the
/// integrator steps it took.
fn time_instance(h: f64, t_end: f64) -> Result<(f64, u64), String> {
    let resources = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources");
    let name = CString::new("bench").map_err(|e| e.to_string())?;
    let logger = Logger::new(None, std::ptr::null_mut(), name, false);
    let mut fmu = Instance::new(logger, Ok(resources)).map_err(|e| e.to_string())?;
    fmu.setup_experiment(None, 0.0, None)
        .map_err(|e| e.to_string())?;
    fmu.enter_initialization_mode().map_err(|e| e.to_string())?;
    fmu.set_real(&[1], &[100_000.0 * std::f64::consts::PI / 30.0])
        .map_err(|e| e.to_string())?;
    fmu.exit_initialization_mode().map_err(|e| e.to_string())?;
    let outputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type == BaseType::Real)
        .map(|v| v.value_reference)
        .collect();
    let mut values = vec![0.0; outputs.len()];
    let n = (t_end / h).round() as usize;
    let start = Instant::now();
    for k in 0..n {
        fmu.do_step(k as f64 * h, h).map_err(|e| e.to_string())?;
        fmu.get_real(&outputs, &mut values)
            .map_err(|e| e.to_string())?;
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = fmu.snapshot().simulator.map_or(0, |s| s.control.accepted);
    Ok((wall, steps))
}
