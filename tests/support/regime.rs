//! The regime matrix of the accuracy checks: operating cases from mild to hard whirl, each run the
//! way an FMU master runs it (fixed communication interval, start at rest-centred, a warm-up that
//! lets the start-up transient and the ring spin settle, then a measured window), and the four
//! figures that are compared against a converged run of the same equations:
//!   * mean ring speed ratio of every torque-balance ring (prescribed rings are not compared),
//!   * orbit size: peak-to-peak x at the case's first probe over the window,
//!   * whirl ratio: dominant sub-synchronous line of x + i y at that probe / running frequency
//!     (library line search; None when no line below 0.95 x running reaches 3 % of the strongest),
//!   * mean total friction power.
//!
//! Shared by `tests/regime_accuracy.rs` (default settings against `tests/reference/*.json`),
//! `examples/regenerate_references.rs` (the converged runs) and `examples/bench_realtime.rs` (its
//! experiment and tight reference, `bench_realtime_case` and `bench_realtime_reference`) via
//! `#[path]`.
#![allow(dead_code)]

use serde::{Deserialize, Serialize};
use std::time::Instant;
use turborotor::model::{load_model_file, reference_model, BearingKind, RingSpeed, RotorModel};
use turborotor::results::{dominant_subsynchronous, whirl_lines, LineOptions};
use turborotor::study::Study;
use turborotor::transient::{SimSettings, Simulator, SolverKind};

/// One operating case.
pub struct Case {
    pub name: &'static str,
    pub description: &'static str,
    pub model: RotorModel,
    pub rpm: f64,
    /// Warm-up excluded from the figures [s].
    pub warmup: f64,
    /// Measured window [s].
    pub window: f64,
    /// Communication interval (and orbit sampling) [s].
    pub comm: f64,
}

/// The four compared figures of one run, plus its cost.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Figures {
    /// Mean ring speed ratio per bearing (None: prescribed ratio or seized, not compared).
    pub ring_speed_ratio: Vec<Option<f64>>,
    /// Peak-to-peak x at the first probe [m].
    pub orbit_pp: f64,
    /// Dominant sub-synchronous whirl frequency / running frequency (None: no such line).
    pub whirl_ratio: Option<f64>,
    /// Mean total friction power [W].
    pub friction_power: f64,
    /// Accepted and rejected steps over warm-up and window.
    pub steps: u64,
    pub rejected: u64,
    /// Wall time of the whole run [s] (host-dependent; not compared).
    #[serde(default)]
    pub wall_seconds: f64,
}

/// Relative errors of a run against a reference, as fractions: worst ring ratio, orbit, whirl,
/// friction. A whirl line in one run only counts as an error of 1 (100 %).
pub fn errors(a: &Figures, r: &Figures) -> [f64; 4] {
    let d = |x: f64, y: f64| (x / y - 1.0).abs();
    let ring = a
        .ring_speed_ratio
        .iter()
        .zip(&r.ring_speed_ratio)
        .filter_map(|(x, y)| Some(d((*x)?, (*y)?)))
        .fold(0.0, f64::max);
    let whirl = match (a.whirl_ratio, r.whirl_ratio) {
        (Some(x), Some(y)) => d(x, y),
        (None, None) => 0.0,
        _ => 1.0,
    };
    [
        ring,
        d(a.orbit_pp, r.orbit_pp),
        whirl,
        d(a.friction_power, r.friction_power),
    ]
}

pub const ERROR_NAMES: [&str; 4] = ["ring speed ratio", "orbit p-p", "whirl ratio", "friction"];

fn with_ring_speed(mut m: RotorModel, torque_balance: bool) -> RotorModel {
    if torque_balance {
        for b in &mut m.bearings {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                fb.ring_speed = RingSpeed::TorqueBalance;
            }
        }
    }
    m
}

pub fn rigid_rotor_path() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/models/rigid-rotor-floating-bush.toml")
}

/// The rigid rotor of `examples/models/` with `mass` [kg] per bearing instead of 3 kg.
fn rigid_rotor(mass: f64) -> RotorModel {
    let mut m = load_model_file(&rigid_rotor_path()).expect("the rigid-rotor model file loads");
    for d in &mut m.disks {
        d.mass = mass;
    }
    m
}

fn turbo(study: Study, torque_balance: bool) -> RotorModel {
    let m = study
        .apply(&reference_model())
        .expect("the paper's studies apply to the reference turbo");
    with_ring_speed(m, torque_balance)
}

/// Every case of the matrix, in table order.
pub fn cases() -> Vec<Case> {
    let turbo_case = |name, description, study, tb| Case {
        name,
        description,
        model: turbo(study, tb),
        rpm: 100_000.0,
        warmup: 0.3,
        window: 0.2,
        comm: 5e-5,
    };
    let rigid_case = |name, description, mass| Case {
        name,
        description,
        model: rigid_rotor(mass),
        rpm: 20_000.0,
        warmup: 0.3,
        window: 0.3,
        comm: 1e-4,
    };
    vec![
        turbo_case(
            "turbo-baseline-ratio",
            "reference turbo, baseline study, rings at the prescribed ratio 0.2",
            Study::Baseline,
            false,
        ),
        turbo_case(
            "turbo-baseline-torque",
            "reference turbo, baseline study, torque-balance rings",
            Study::Baseline,
            true,
        ),
        turbo_case(
            "turbo-clearance-3-6-ratio",
            "reference turbo, 3/6 mil clearances, prescribed rings",
            Study::Clearance3x6,
            false,
        ),
        turbo_case(
            "turbo-clearance-3-6-torque",
            "reference turbo, 3/6 mil clearances, torque-balance rings",
            Study::Clearance3x6,
            true,
        ),
        turbo_case(
            "turbo-seized-turbine-ratio",
            "reference turbo, turbine bush seized, prescribed compressor ring",
            Study::SeizedTurbine,
            false,
        ),
        turbo_case(
            "turbo-seized-turbine-torque",
            "reference turbo, turbine bush seized, torque-balance compressor ring",
            Study::SeizedTurbine,
            true,
        ),
        turbo_case(
            "turbo-balanced-ratio",
            "reference turbo without unbalance, prescribed rings",
            Study::Balanced,
            false,
        ),
        turbo_case(
            "turbo-balanced-torque",
            "reference turbo without unbalance, torque-balance rings",
            Study::Balanced,
            true,
        ),
        rigid_case(
            "rigid-rotor",
            "rigid rotor, 3 kg per bearing, torque-balance rings (inner film near e = 0.9)",
            3.0,
        ),
        rigid_case(
            "rigid-rotor-light",
            "light load: the rigid rotor with 0.5 kg per bearing",
            0.5,
        ),
        rigid_case(
            "rigid-rotor-heavy",
            "heavy load: the rigid rotor with 12 kg per bearing",
            12.0,
        ),
    ]
}

/// Name of the `bench_realtime` experiment's reference file (`tests/reference/bench-realtime.json`).
pub const BENCH_REALTIME: &str = "bench-realtime";

/// The experiment of `examples/bench_realtime.rs`: the reference turbo with the ring spin of
/// both bushes from the films' torque balance, at 100,000 rpm, started centred, 0.3 s warm-up,
/// 0.2 s window, 50 us communication step. Not a case of the regime matrix (`cases`): its
/// reference is the benchmark's own (`bench_realtime_reference`), not Rosenbrock 4(3) on 12 modes.
pub fn bench_realtime_case() -> Case {
    Case {
        name: BENCH_REALTIME,
        description: "the bench_realtime experiment: reference turbo, torque-balance rings, \
                      100,000 rpm, 0.3 s warm-up, 0.2 s window, 50 us communication step; \
                      reference at the benchmark's own tight settings (24 modes, explicit \
                      Dormand-Prince 5(4), rtol 1e-8)",
        model: with_ring_speed(reference_model(), true),
        rpm: 100_000.0,
        warmup: 0.3,
        window: 0.2,
        comm: 5e-5,
    }
}

/// Relative tolerance of the `bench_realtime` benchmark's tight reference.
pub const BENCH_REALTIME_REFERENCE_RTOL: f64 = 1e-8;

/// The `bench_realtime` benchmark's tight reference at `rtol`: 24 shaft modes, explicit
/// Dormand-Prince 5(4), dynamic ring (the benchmark runs it at `BENCH_REALTIME_REFERENCE_RTOL`).
pub fn bench_realtime_reference(rtol: f64) -> SimSettings {
    SimSettings {
        modes: Some(24),
        relative_tolerance: rtol,
        solver: SolverKind::Explicit,
        quasi_static_ring: false,
        ..SimSettings::default()
    }
}

impl Case {
    pub fn comm_step(&self) -> f64 {
        self.comm
    }
}

pub fn case(name: &str) -> Case {
    cases()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no regime case named {name}"))
}

/// Run `case` with `settings` and measure its figures.
pub fn run(case: &Case, settings: &SimSettings) -> Result<Figures, String> {
    let start = Instant::now();
    let omega = case.rpm * std::f64::consts::PI / 30.0;
    let mut sim = Simulator::new(&case.model, settings, 0.0).map_err(|e| e.to_string())?;
    sim.set_shaft_speed(omega).map_err(|e| e.to_string())?;
    let n_warm = (case.warmup / case.comm).round() as usize;
    let n_win = (case.window / case.comm).round() as usize;
    let compared: Vec<bool> = case
        .model
        .bearings
        .iter()
        .map(|b| match &b.kind {
            BearingKind::FloatingBush(fb) => {
                !fb.seized && fb.ring_speed == RingSpeed::TorqueBalance
            }
            _ => false,
        })
        .collect();
    let (mut x, mut y) = (Vec::with_capacity(n_win), Vec::with_capacity(n_win));
    let mut rsr = vec![0.0; compared.len()];
    let mut power = 0.0;
    for k in 1..=n_warm + n_win {
        sim.advance_to(k as f64 * case.comm)
            .map_err(|e| e.to_string())?;
        if k > n_warm {
            let o = sim.outputs();
            x.push(o.probes[0].x);
            y.push(o.probes[0].y);
            for (s, b) in rsr.iter_mut().zip(&o.bearings) {
                *s += b.ring_speed_ratio / n_win as f64;
            }
            power += o.total_friction_power / n_win as f64;
        }
    }
    let hi = x.iter().copied().fold(f64::MIN, f64::max);
    let lo = x.iter().copied().fold(f64::MAX, f64::min);
    let f_sync = case.rpm / 60.0;
    let whirl = whirl_lines(&x, &y, case.comm, &LineOptions::default())
        .ok()
        .and_then(|lines| dominant_subsynchronous(&lines, f_sync, 0.95))
        .map(|l| l.frequency_hz / f_sync);
    let control = sim.state().control;
    Ok(Figures {
        ring_speed_ratio: rsr
            .iter()
            .zip(&compared)
            .map(|(&r, &c)| c.then_some(r))
            .collect(),
        orbit_pp: hi - lo,
        whirl_ratio: whirl,
        friction_power: power,
        steps: control.accepted,
        rejected: control.rejected,
        wall_seconds: start.elapsed().as_secs_f64(),
    })
}

/// A converged reference as stored in `tests/reference/<case>.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Reference {
    pub case: String,
    pub description: String,
    /// How the file was produced.
    pub command: String,
    pub commit: String,
    /// The settings of the converged run, and of the run 10x looser that it confirms.
    pub settings: SimSettings,
    pub previous: SimSettings,
    pub rpm: f64,
    pub warmup_s: f64,
    pub window_s: f64,
    pub comm_step_s: f64,
    pub figures: Figures,
    /// Relative change of each figure (ring ratio, orbit, whirl, friction) from `previous` to
    /// `settings`: how far from converged the reference can be.
    pub convergence: [f64; 4],
}

pub fn reference_path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/reference")
        .join(format!("{name}.json"))
}

pub fn load_reference(name: &str) -> Reference {
    let path = reference_path(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (cargo run --release --example regenerate_references)",
            path.display()
        )
    });
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}
