//! Rebuilds `tests/reference/<case>.json` for every case of the regime matrix
//! (`tests/support/regime.rs`): the project's own converged run, Rosenbrock 4(3) at rtol 1e-6,
//! checked against the same at 1e-5 (the relative change of each figure is stored as
//! `convergence`; the tolerance sequence default, 1e-4, 1e-5, 1e-6 is printed with
//! `REGIME_SEQUENCE=1`).
//!
//! Also `tests/reference/bench-realtime.json`: the experiment of `examples/bench_realtime.rs`
//! with the benchmark's own tight reference (24 modes, explicit Dormand-Prince 5(4), rtol 1e-8),
//! checked against the same at rtol 1e-7 (`REGIME_SEQUENCE=1` also prints the default and the
//! run at rtol 1e-9).
//!
//! cargo run --release --example regenerate_references [-- CASE ...]
//! (CASE: a regime case or `bench-realtime`)

#[path = "../tests/support/regeneration.rs"]
mod regeneration;
#[path = "../tests/support/regime.rs"]
mod regime;

use regeneration::{commit, ros4};
use regime::{
    bench_realtime_case, bench_realtime_reference, cases, errors, reference_path, run, Reference,
    BENCH_REALTIME_REFERENCE_RTOL,
};
use turborotor::transient::SimSettings;

fn main() {
    let only: Vec<String> = std::env::args().skip(1).collect();
    let commit = commit();
    let sequence = std::env::var_os("REGIME_SEQUENCE").is_some();
    // (case, converged settings, the run 10x looser that confirms them, further settings printed
    // with REGIME_SEQUENCE)
    let mut jobs: Vec<_> = cases()
        .into_iter()
        .map(|c| {
            (
                c,
                ros4(1e-6),
                ros4(1e-5),
                vec![
                    ("default", SimSettings::default()),
                    ("ros4 1e-4", ros4(1e-4)),
                ],
            )
        })
        .collect();
    jobs.push((
        bench_realtime_case(),
        bench_realtime_reference(BENCH_REALTIME_REFERENCE_RTOL),
        bench_realtime_reference(1e-7),
        vec![
            ("default", SimSettings::default()),
            ("rtol 1e-9", bench_realtime_reference(1e-9)),
        ],
    ));
    for (case, settings, previous, extra) in jobs {
        if !only.is_empty() && !only.iter().any(|n| n == case.name) {
            continue;
        }
        if sequence {
            for (label, s) in extra {
                let f = run(&case, &s).expect("run");
                println!("{} {label}: {:?}", case.name, f);
            }
        }
        let a = run(&case, &previous).unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let b = run(&case, &settings).unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let convergence = errors(&a, &b);
        println!(
            "{}: rtol {:e} -> {:e} changes [ring, p-p, whirl, friction] by {:.4?} %; {:?}",
            case.name,
            previous.relative_tolerance,
            settings.relative_tolerance,
            convergence.map(|e| 100.0 * e),
            b
        );
        let reference = Reference {
            case: case.name.into(),
            description: case.description.into(),
            command: format!(
                "cargo run --release --example regenerate_references -- {}",
                case.name
            ),
            commit: commit.clone(),
            settings,
            previous,
            rpm: case.rpm,
            warmup_s: case.warmup,
            window_s: case.window,
            comm_step_s: case.comm,
            figures: b,
            convergence,
        };
        let path = reference_path(case.name);
        std::fs::create_dir_all(path.parent().expect("tests/reference")).expect("mkdir");
        let text = serde_json::to_string_pretty(&reference).expect("serialise") + "\n";
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}
