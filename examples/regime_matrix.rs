//! The regime matrix: every case of `tests/support/regime.rs` run at several settings, with the
//! real-time factor, the step counts and the four errors (worst torque-balance ring speed ratio,
//! orbit p-p, whirl ratio, friction power) against the converged references in
//! `tests/reference/*.json` (or, with `REGIME_AGAINST=NAME`, against the run at the setting NAME).
//!
//! cargo run --release --example regime_matrix [-- SETTING ...] [-- --cases a,b]
//! SETTING is `default`, `fixed` (the fixed-cost mode), or `w23:RTOL`, `ros4:RTOL`, `dp5:RTOL`;
//! without arguments `default` and `fixed`. The wall times depend on the host's load (the machine
//! may be shared): compare the step counts, or RTFs of the same run.

#[path = "../tests/support/regime.rs"]
mod regime;

use regime::{cases, errors, load_reference, reference_path, run};
use turborotor::transient::{SimSettings, SolverKind};

/// A setting by its short name (see the module comment).
pub fn parse_setting(s: &str) -> Option<SimSettings> {
    if s == "default" {
        return Some(SimSettings::default());
    }
    if s == "fixed" {
        return Some(SimSettings::fixed_cost());
    }
    let (kind, rtol) = s.split_once(':')?;
    let rtol: f64 = rtol.parse().ok()?;
    let solver = match kind {
        "w23" => SolverKind::Rosenbrock,
        "ros4" => SolverKind::Rosenbrock4,
        "dp5" => SolverKind::Explicit,
        _ => return None,
    };
    Some(SimSettings {
        solver,
        relative_tolerance: rtol,
        ..SimSettings::default()
    })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut names: Vec<String> = vec![];
    let mut only: Option<Vec<String>> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--cases" {
            only = it.next().map(|s| s.split(',').map(String::from).collect());
        } else {
            names.push(a.clone());
        }
    }
    if names.is_empty() {
        names = vec!["default".into(), "fixed".into()];
    }
    let settings: Vec<(String, SimSettings)> = names
        .iter()
        .map(|n| {
            let s = parse_setting(n).unwrap_or_else(|| panic!("unknown setting {n}"));
            (n.clone(), s)
        })
        .collect();
    let against = std::env::var("REGIME_AGAINST").ok();
    println!("| case | setting | RTF | steps (rejected) | ring ratio | orbit p-p | whirl ratio | friction | ring err | p-p err | whirl err | friction err |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for case in cases() {
        if let Some(o) = &only {
            if !o.iter().any(|n| n == case.name) {
                continue;
            }
        }
        let reference = match &against {
            Some(n) => run(
                &case,
                &parse_setting(n).expect("REGIME_AGAINST names a setting"),
            )
            .ok(),
            None if reference_path(case.name).exists() => Some(load_reference(case.name).figures),
            None => None,
        };
        for (label, s) in &settings {
            let f = match run(&case, s) {
                Ok(f) => f,
                Err(e) => {
                    println!("| {} | {label} | failed: {e} |", case.name);
                    continue;
                }
            };
            let rsr: Vec<String> = f
                .ring_speed_ratio
                .iter()
                .map(|r| r.map_or("-".into(), |r| format!("{r:.4}")))
                .collect();
            let err = reference.as_ref().map(|r| errors(&f, r));
            let e = |i: usize| err.map_or("-".into(), |e| format!("{:.2} %", 100.0 * e[i]));
            println!(
                "| {} | {label} | {:.2} | {} ({}) | {} | {:.3} um | {} | {:.2} W | {} | {} | {} | {} |",
                case.name,
                (case.warmup + case.window) / f.wall_seconds,
                f.steps,
                f.rejected,
                rsr.join(" / "),
                f.orbit_pp * 1e6,
                f.whirl_ratio.map_or("none".into(), |w| format!("{w:.4}")),
                f.friction_power,
                e(0),
                e(1),
                e(2),
                e(3)
            );
        }
    }
}
