//! The FMU's running outputs (fed from the integrator's own accepted steps at 1 ms communication
//! steps, resampled by cubic Hermite interpolation onto the 20 us grid) against an independent
//! computation: a library `Simulator` of the same model and settings that lands every 2 us. On
//! the same 20 us grid its probe positions give the p-p amplitudes and orbit diameters over the
//! same trailing window by brute force, and a direct Hann-windowed DTFT the whirl lines. Both
//! runs use a tight tolerance (1e-4), so that what differs is the sampling path (knots at the
//! integrator's steps vs landing on every grid point): p-p within 1 % (measured <= 0.6 %), the
//! diameter within that plus the 0.86 % bound of the 12-direction fan, the 1x and sub-synchronous
//! amplitudes within 2 % (measured 0.1 %), the whirl frequency within 1 %. A second test checks
//! the step observer itself: every accepted step seen, none longer than the cap, and an
//! uncapped observed run bit-identical to a plain one.

use std::f64::consts::{PI, TAU};
use std::ffi::CString;
use std::path::PathBuf;
use turborotor::fmi::instance::{apply_parameters, bearing_layout, Instance, Parameters};
use turborotor::fmi::logging::Logger;
use turborotor::fmi::variables::{BaseType, VARIABLES};
use turborotor::model::load_model_file;
use turborotor::transient::{SimSettings, Simulator, SolverKind};

const SPEED: f64 = 100_000.0 * PI / 30.0;
const WINDOW: f64 = 0.02;
const FINE: f64 = 2e-6;
const PROBES: usize = 5;
/// Both runs at a tight tolerance, so that their trajectories agree far below the tolerances
/// below (the start-up orbit is large and sensitive): what is compared is the sampling.
const RTOL: f64 = 1e-4;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources")
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name && v.base_type == BaseType::Real)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// The FMU's outputs `names` after each of `ends` (1 ms communication steps from 0).
fn fmu_outputs(ends: &[f64], names: &[String]) -> Vec<Vec<f64>> {
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        CString::new("t").unwrap(),
        false,
    );
    let mut fmu = Instance::new(logger, Ok(resources())).unwrap();
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    fmu.set_real(
        &[vr("shaft.speed"), vr("solver.relative_tolerance")],
        &[SPEED, RTOL],
    )
    .unwrap();
    fmu.exit_initialization_mode().unwrap();
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let h = 1e-3;
    let mut out = vec![];
    let mut k = 0;
    for &end in ends {
        while (k as f64) * h < end - 1e-12 {
            fmu.do_step(k as f64 * h, h).unwrap();
            k += 1;
        }
        let mut values = vec![0.0; vrs.len()];
        fmu.get_real(&vrs, &mut values).unwrap();
        out.push(values);
    }
    out
}

/// Probe positions every `FINE` seconds from a library run of the FMU's model (default
/// parameters applied) with the FMU's default settings: rows of (t, [x, y] per probe).
fn fine_reference(t_end: f64) -> Vec<(f64, Vec<(f64, f64)>)> {
    let model = load_model_file(&resources().join("reference-turbo.toml")).unwrap();
    let layout = bearing_layout(&model).unwrap();
    let model = apply_parameters(&model, layout, &Parameters::default()).unwrap();
    let settings = SimSettings {
        relative_tolerance: RTOL,
        ..SimSettings::default()
    };
    let mut sim = Simulator::new(&model, &settings, 0.0).unwrap();
    sim.set_shaft_speed(SPEED).unwrap();
    let n = (t_end / FINE).round() as usize;
    let mut rows = Vec::with_capacity(n);
    for k in 1..=n {
        let t = k as f64 * FINE;
        sim.advance_to(t).unwrap();
        let p = sim.outputs().probes[..PROBES]
            .iter()
            .map(|p| (p.x, p.y))
            .collect();
        rows.push((t, p));
    }
    rows
}

fn ptp(v: impl Iterator<Item = f64>) -> f64 {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    hi - lo
}

/// |Hann-windowed DTFT| / window sum of the mean-free z = x + i y at `f` [Hz].
fn line_amplitude(z: &[(f64, f64)], dt: f64, f: f64) -> f64 {
    let n = z.len();
    let (mx, my) = z.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (mx / n as f64, my / n as f64);
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for (k, &(x, y)) in z.iter().enumerate() {
        let w = 0.5 - 0.5 * (TAU * (k as f64 + 0.5) / n as f64).cos();
        let a = -TAU * f * k as f64 * dt;
        let (c, s) = (a.cos(), a.sin());
        let (zx, zy) = (x - mx, y - my);
        re += w * (zx * c - zy * s);
        im += w * (zx * s + zy * c);
        wsum += w;
    }
    (re * re + im * im).sqrt() / wsum
}

#[test]
fn running_outputs_match_a_finely_sampled_library_run() {
    let ends = [0.03, 0.05];
    let mut names = vec![];
    for k in 1..=PROBES {
        for q in ["pp_x", "pp_y", "orbit_diameter"] {
            names.push(format!("probe[{k}].{q}"));
        }
    }
    for q in ["frequency", "amplitude", "synchronous_amplitude"] {
        names.push(format!("whirl.{q}"));
    }
    let fmu = fmu_outputs(&ends, &names);
    let fine = fine_reference(ends[1]);
    let running_hz = SPEED / TAU;
    for (e, &t_end) in ends.iter().enumerate() {
        let window: Vec<&(f64, Vec<(f64, f64)>)> = fine
            .iter()
            .filter(|(t, _)| *t > t_end - WINDOW + 1e-9 && *t <= t_end + 1e-12)
            .collect();
        assert_eq!(window.len(), (WINDOW / FINE).round() as usize);
        let out = |name: &str| fmu[e][names.iter().position(|n| n == name).unwrap()];
        // The FMU's 20 us sample grid: every 10th fine sample, the last at t_end.
        let grid: Vec<&(f64, Vec<(f64, f64)>)> =
            window.iter().skip(9).step_by(10).copied().collect();
        for k in 0..PROBES {
            let x = || grid.iter().map(|(_, p)| p[k].0);
            let y = || grid.iter().map(|(_, p)| p[k].1);
            let (pp_x, pp_y) = (ptp(x()), ptp(y()));
            // Between grid points the orbit reaches a little farther (2 us samples).
            let fine_x = ptp(window.iter().map(|(_, p)| p[k].0));
            // Largest distance between two grid samples.
            let z: Vec<(f64, f64)> = grid.iter().map(|(_, p)| p[k]).collect();
            let mut diameter: f64 = 0.0;
            for a in &z {
                for b in &z {
                    diameter = diameter.max((a.0 - b.0).hypot(a.1 - b.1));
                }
            }
            let name = |q: &str| format!("probe[{}].{q}", k + 1);
            let (fx, fy, fd) = (
                out(&name("pp_x")),
                out(&name("pp_y")),
                out(&name("orbit_diameter")),
            );
            eprintln!(
                "t = {t_end} probe {}: pp_x {fx:.4e} / {pp_x:.4e}, pp_y {fy:.4e} / {pp_y:.4e}, diameter {fd:.4e} / {diameter:.4e}",
                k + 1
            );
            assert!(pp_x > 1e-6, "probe {} barely moves: {pp_x}", k + 1);
            assert!(
                (fx - pp_x).abs() <= 0.01 * pp_x,
                "t = {t_end} probe {}",
                k + 1
            );
            assert!(
                (fy - pp_y).abs() <= 0.01 * pp_y,
                "t = {t_end} probe {}",
                k + 1
            );
            assert!(
                fx <= fine_x * 1.01 && fx >= fine_x * 0.95,
                "{fx} vs {fine_x}"
            );
            assert!(
                fd >= diameter * (1.0 - 0.0086 - 0.01) && fd <= diameter * 1.01,
                "t = {t_end} probe {}: {fd} vs {diameter}",
                k + 1
            );
        }
        // Whirl at probe 1: estimates refresh every quarter window (5 ms) from the first full
        // window at 20 ms on, so both ends hold an estimate of exactly this window.
        let z: Vec<(f64, f64)> = grid.iter().map(|(_, p)| p[0]).collect();
        let dt = 10.0 * FINE;
        let sync = line_amplitude(&z, dt, running_hz);
        let f_sub = out("whirl.frequency");
        let (a_sub, a_sync) = (out("whirl.amplitude"), out("whirl.synchronous_amplitude"));
        eprintln!("t = {t_end} whirl: sync {a_sync:.4e} / {sync:.4e}, sub {f_sub} Hz {a_sub:.4e}");
        assert!((a_sync - sync).abs() <= 0.02 * sync, "{a_sync} vs {sync}");
        // The strongest forward line of the reference in the searched band (lobe clear of DC
        // and 1x), on a 2 Hz grid.
        let lobe = 2.0 / WINDOW;
        let (f_lo, f_hi) = (
            (0.05 * running_hz).max(lobe),
            (0.95 * running_hz).min(running_hz - lobe),
        );
        let mut best = (0.0, 0.0);
        let mut f = f_lo;
        while f <= f_hi {
            let a = line_amplitude(&z, dt, f);
            if a > best.1 {
                best = (f, a);
            }
            f += 2.0;
        }
        eprintln!("reference line {:.1} Hz amplitude {:.4e}", best.0, best.1);
        if f_sub > 0.0 {
            assert!(
                (f_sub - best.0).abs() <= 0.01 * best.0,
                "{f_sub} vs {}",
                best.0
            );
            assert!(
                (a_sub - best.1).abs() <= 0.02 * best.1,
                "{a_sub} vs {}",
                best.1
            );
        } else {
            // No line above the threshold (10 % of 1x) in the FMU: none in the reference either.
            assert!(best.1 < 0.1 * sync * 1.05, "{} vs {sync}", best.1);
        }
    }
}

#[test]
fn the_step_observer_sees_every_accepted_step_and_the_cap_holds() {
    for solver in [
        SolverKind::Auto,
        SolverKind::Explicit,
        SolverKind::Rosenbrock4,
        SolverKind::FixedStep { max_step: 2.5e-5 },
    ] {
        observe(&SimSettings {
            solver,
            ..SimSettings::default()
        });
    }
}

fn observe(settings: &SimSettings) {
    let model = turborotor::model::reference_model();
    let (span, count) = (1e-3, 3);
    let run = |cap: f64| {
        let mut sim = Simulator::new(&model, settings, 0.0).unwrap();
        sim.set_shaft_speed(SPEED).unwrap();
        let mut seen: Vec<(f64, Vec<f64>)> = vec![];
        for k in 1..=count {
            let t_end = k as f64 * span;
            let before = sim.state().control.accepted;
            let first = seen.len();
            sim.advance_to_observed(t_end, cap, &mut |t, y| seen.push((t, y.to_vec())))
                .unwrap();
            assert_eq!(
                (seen.len() - first) as u64,
                sim.state().control.accepted - before,
                "{:?}",
                settings.solver
            );
            let (t_last, y_last) = seen.last().unwrap();
            assert_eq!(*t_last, t_end);
            assert_eq!(y_last, &sim.state().y);
        }
        (sim, seen)
    };
    let (observed, seen) = run(f64::INFINITY);
    let mut plain = Simulator::new(&model, settings, 0.0).unwrap();
    plain.set_shaft_speed(SPEED).unwrap();
    for k in 1..=count {
        plain.advance_to(k as f64 * span).unwrap();
    }
    assert_eq!(plain.state(), observed.state(), "observing changed the run");
    let longest =
        |seen: &[(f64, Vec<f64>)]| seen.windows(2).map(|w| w[1].0 - w[0].0).fold(0.0, f64::max);
    // A cap at half the median natural step binds: more steps, none longer than the cap.
    let mut steps: Vec<f64> = seen.windows(2).map(|w| w[1].0 - w[0].0).collect();
    steps.sort_by(f64::total_cmp);
    let cap = 0.5 * steps[steps.len() / 2];
    let (_, capped) = run(cap);
    assert!(capped.len() > seen.len(), "{:?}", settings.solver);
    assert!(
        longest(&capped) <= cap * (1.0 + 1e-9),
        "{} > {cap}",
        longest(&capped)
    );
    let mut sim = Simulator::new(&model, settings, 0.0).unwrap();
    assert!(sim.advance_to_observed(1e-3, 0.0, &mut |_, _| {}).is_err());
}
