//! Accuracy of the default stepping across the regime matrix (`tests/support/regime.rs`), against
//! the project's own converged runs stored in `tests/reference/*.json`
//! (`cargo run --release --example regenerate_references` rebuilds them), the default row of the
//! `bench_realtime` table against that benchmark's own tight reference, and the rigid-rotor
//! validation case against its pinned converged result and an independent implementation.

#[path = "support/regime.rs"]
mod regime;

use regime::{
    bench_realtime_case, bench_realtime_reference, case, cases, errors, load_reference, run,
    BENCH_REALTIME, BENCH_REALTIME_REFERENCE_RTOL, ERROR_NAMES,
};
use turborotor::transient::{SimSettings, SolverKind};

/// The cell of `column` in the row of case `name` of the table in docs/performance.md
/// ("Accuracy across regimes").
fn published_cell(name: &str, column: &str) -> String {
    let text = performance_page();
    let label = |name: &str| -> String {
        let kind = if name.ends_with("-ratio") {
            "ratio 0.2"
        } else {
            "torque balance"
        };
        match name {
            "rigid-rotor" => "rigid rotor, 3 kg".into(),
            "rigid-rotor-light" => "rigid rotor, 0.5 kg (light)".into(),
            "rigid-rotor-heavy" => "rigid rotor, 12 kg (heavy)".into(),
            n if n.starts_with("turbo-baseline") => format!("turbo baseline, {kind}"),
            n if n.starts_with("turbo-clearance-3-6") => format!("turbo 3/6 mil, {kind}"),
            n if n.starts_with("turbo-seized-turbine") => format!("turbo seized turbine, {kind}"),
            n if n.starts_with("turbo-balanced") => format!("turbo balanced, {kind}"),
            n => panic!("no published row for {n}"),
        }
    };
    let mut table = table_lines(&text, "| case | default: errors |");
    let header = cells(table.next().expect("docs/performance.md: the regime table"));
    let index = header
        .iter()
        .position(|h| h == column)
        .unwrap_or_else(|| panic!("regime table: no column {column:?} in {header:?}"));
    let row = table
        .find(|l| l.starts_with(&format!("| {} |", label(name))))
        .unwrap_or_else(|| panic!("docs/performance.md has no row for {name}"));
    cells(row)[index].clone()
}

/// Four errors "a / b / c / d %" in percent (None: "-", a prescribed ring); None when the cell
/// is not a list of errors (a failed run).
fn four_errors(cell: &str) -> Option<[Option<f64>; 4]> {
    let figures: Vec<&str> = cell
        .trim()
        .trim_end_matches("(*)")
        .trim()
        .trim_end_matches('%')
        .split('/')
        .map(str::trim)
        .collect();
    if figures.len() != 4 {
        return None;
    }
    let parsed: Option<Vec<Option<f64>>> = figures
        .iter()
        .map(|f| match *f {
            "-" => Some(None),
            f => f.parse().ok().map(Some),
        })
        .collect();
    parsed?.try_into().ok()
}

/// The default settings' errors published in docs/performance.md ("Accuracy across regimes"), in
/// percent (None: "-", a prescribed ring), by case name.
fn published_errors(name: &str) -> [Option<f64>; 4] {
    let cell = published_cell(name, "default: errors");
    four_errors(&cell).unwrap_or_else(|| panic!("{name}: {cell:?} is not four errors"))
}

/// The lines of the markdown table whose header starts with `header`, header first.
fn table_lines<'a>(text: &'a str, header: &str) -> impl Iterator<Item = &'a str> {
    let header = header.to_string();
    text.lines()
        .skip_while(move |l| !l.starts_with(&header))
        .take_while(|l| l.starts_with('|'))
}

/// The trimmed cells of a markdown table row.
fn cells(line: &str) -> Vec<String> {
    line.trim()
        .trim_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

fn performance_page() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/performance.md"))
        .expect("docs/performance.md")
}

/// A published error: a percentage, or "none in either" (no sub-synchronous line in the run nor
/// in the reference).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Published {
    Percent(f64),
    NoLineInEither,
}

fn percent(cell: &str) -> f64 {
    cell.trim()
        .trim_end_matches('%')
        .trim()
        .parse()
        .unwrap_or_else(|e| panic!("{cell:?} is not a percentage: {e}"))
}

/// One row of the `bench_realtime` table: its setting and published errors.
struct BenchRow {
    setting: String,
    pp: Published,
    whirl: Published,
    /// Compressor, turbine bearing.
    rings: [Published; 2],
    friction: Published,
}

/// The rows of the `bench_realtime` table of docs/performance.md ("Transient and FMU stepping:
/// bench_realtime"), their errors found by the table's column headers.
fn published_bench_realtime_rows() -> Vec<BenchRow> {
    let text = performance_page();
    let mut rows = table_lines(&text, "| setting | RTF |");
    let header = cells(
        rows.next()
            .expect("docs/performance.md: the bench_realtime table"),
    );
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("bench_realtime table: no column {name:?} in {header:?}"))
    };
    let (setting, pp, whirl, ring, friction) = (
        column("setting"),
        column("p-p"),
        column("whirl"),
        column("ring speed ratios"),
        column("friction"),
    );
    rows.filter(|l| !l.starts_with("|---"))
        .map(|l| {
            let row = cells(l);
            let whirl = match row[whirl].as_str() {
                "none in either" => Published::NoLineInEither,
                w => Published::Percent(percent(w)),
            };
            let rings: Vec<Published> = row[ring]
                .split('/')
                .map(|r| Published::Percent(percent(r)))
                .collect();
            BenchRow {
                setting: row[setting].trim_matches('*').to_string(),
                pp: Published::Percent(percent(&row[pp])),
                whirl,
                rings: rings.try_into().expect("two ring speed ratios"),
                friction: Published::Percent(percent(&row[friction])),
            }
        })
        .collect()
}

/// The settings a row of the `bench_realtime` table names (as `examples/bench_realtime.rs` runs
/// them). A row the test does not know fails it.
fn bench_realtime_row_settings(setting: &str) -> SimSettings {
    let explicit = SimSettings {
        solver: SolverKind::Explicit,
        relative_tolerance: 3e-3,
        quasi_static_ring: false,
        ..SimSettings::default()
    };
    match setting {
        "explicit DP5, 12 modes, rtol 3e-3, dynamic ring" => explicit,
        "quasi-static ring, DP5, rtol 3e-3" => SimSettings {
            quasi_static_ring: true,
            ..explicit
        },
        "default: Rosenbrock-W 2(3), 12 modes, rtol 3e-3" => SimSettings::default(),
        "default with the dense iteration matrix" => SimSettings {
            dense_iteration_matrix: true,
            ..SimSettings::default()
        },
        "Rosenbrock 4(3), rtol 3e-3" => SimSettings {
            solver: SolverKind::Rosenbrock4,
            ..SimSettings::default()
        },
        "Rosenbrock-W 2(3), 24 modes, rtol 3e-3" => SimSettings {
            modes: Some(24),
            ..SimSettings::default()
        },
        "accurate: Rosenbrock-W 2(3), rtol 1e-3" => SimSettings {
            relative_tolerance: 1e-3,
            ..SimSettings::default()
        },
        "fixed cost: Rosenbrock 4(3), equal steps <= 25 us" => SimSettings::fixed_cost(),
        other => panic!("bench_realtime table: no settings known for the row {other:?}"),
    }
}

const BENCH_DEFAULT_ROW: &str = "default: Rosenbrock-W 2(3), 12 modes, rtol 3e-3";

/// The rows of the `bench_realtime` table (docs/performance.md) that `select` picks, each run on
/// the benchmark's experiment against its tight reference (24 modes, explicit Dormand-Prince
/// 5(4), rtol 1e-8; `tests/reference/bench-realtime.json`). Fails when the p-p, either ring speed
/// ratio or the friction power is off by more than the published error plus 0.1 percentage
/// point, or when the run or the reference has a sub-synchronous line where the row says there is
/// none in either. Returns the number of rows checked.
fn check_bench_realtime_rows(select: impl Fn(&str) -> bool) -> usize {
    let reference = load_reference(BENCH_REALTIME);
    let c = bench_realtime_case();
    assert_eq!(
        (c.rpm, c.warmup, c.window, c.comm_step()),
        (
            reference.rpm,
            reference.warmup_s,
            reference.window_s,
            reference.comm_step_s
        ),
        "the bench_realtime experiment changed since its reference was made; regenerate it"
    );
    let tight = bench_realtime_reference(BENCH_REALTIME_REFERENCE_RTOL);
    assert_eq!(
        (
            reference.settings.modes,
            reference.settings.solver,
            reference.settings.quasi_static_ring,
            reference.settings.relative_tolerance
        ),
        (
            tight.modes,
            tight.solver,
            tight.quasi_static_ring,
            tight.relative_tolerance
        ),
        "the reference is not the benchmark's tight reference: {:?}",
        reference.settings
    );
    // Converged: the run 10x looser moves no figure by 0.01 %.
    assert!(
        reference.convergence.iter().all(|&e| e < 1e-4),
        "reference not converged: {:?} between {:?} and {:?}",
        reference.convergence,
        reference.previous,
        reference.settings
    );
    let r = &reference.figures;
    let d = |x: f64, y: f64| 100.0 * (x / y - 1.0).abs();
    let mut failures = vec![];
    let rows: Vec<BenchRow> = published_bench_realtime_rows()
        .into_iter()
        .filter(|row| select(&row.setting))
        .collect();
    for row in &rows {
        let name = &row.setting;
        let f =
            run(&c, &bench_realtime_row_settings(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let ring = |i: usize| {
            d(
                f.ring_speed_ratio[i].unwrap(),
                r.ring_speed_ratio[i].unwrap(),
            )
        };
        for (what, err, published) in [
            ("p-p", d(f.orbit_pp, r.orbit_pp), row.pp),
            ("compressor ring speed ratio", ring(0), row.rings[0]),
            ("turbine ring speed ratio", ring(1), row.rings[1]),
            (
                "friction",
                d(f.friction_power, r.friction_power),
                row.friction,
            ),
        ] {
            let Published::Percent(p) = published else {
                panic!("{name}: {what}: published {published:?}")
            };
            println!("{name}: {what} {err:.3} % off the reference, published {p} %");
            if !(err <= p + 0.1) {
                failures.push(format!("{name}: {what} {err:.3} % off, published {p} %"));
            }
        }
        match (row.whirl, f.whirl_ratio, r.whirl_ratio) {
            (Published::NoLineInEither, None, None) => {}
            (Published::Percent(p), Some(a), Some(b)) if d(a, b) <= p + 0.1 => {}
            (published, a, b) => failures.push(format!(
                "{name}: whirl ratio {a:?} against {b:?}, published {published:?}"
            )),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}\nreference {r:?}");
    rows.len()
}

/// The default row of the `bench_realtime` table against the benchmark's tight reference.
#[test]
fn the_bench_realtime_default_row_holds_against_the_benchmarks_tight_reference() {
    assert_eq!(check_bench_realtime_rows(|s| s == BENCH_DEFAULT_ROW), 1);
}

/// Every other row of the `bench_realtime` table (explicit and quasi-static baselines, dense
/// iteration matrix, Rosenbrock 4(3), 24 modes, accurate, fixed cost) against the same reference.
#[test]
fn the_other_bench_realtime_rows_hold_against_the_benchmarks_tight_reference() {
    assert_eq!(check_bench_realtime_rows(|s| s != BENCH_DEFAULT_ROW), 7);
}

/// Default settings against the reference of each case: every figure within `limit`, and within
/// 0.1 percentage point of the error the performance page publishes for it.
fn check_default(names: &[&str], limit: f64) {
    let mut failures = vec![];
    for name in names {
        let reference = load_reference(name);
        let c = case(name);
        assert_eq!(
            (c.rpm, c.warmup, c.window, c.comm_step()),
            (
                reference.rpm,
                reference.warmup_s,
                reference.window_s,
                reference.comm_step_s
            ),
            "{name}: the case changed since its reference was made; regenerate it"
        );
        let f = run(&c, &SimSettings::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let e = errors(&f, &reference.figures);
        for ((err, what), published) in e.iter().zip(ERROR_NAMES).zip(published_errors(name)) {
            if !(*err <= limit) {
                failures.push(format!("{name}: {what} {:.2} % off", 100.0 * err));
            }
            if let Some(p) = published {
                if !(100.0 * err <= p + 0.1) {
                    failures.push(format!(
                        "{name}: {what} {:.3} % off, published {p} %",
                        100.0 * err
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The reference turbo in the source paper's studies, prescribed and torque-balance rings (the
/// seized-turbine study below).
#[test]
fn default_stepping_holds_2_percent_on_the_reference_turbo_studies() {
    check_default(
        &[
            "turbo-baseline-ratio",
            "turbo-baseline-torque",
            "turbo-clearance-3-6-ratio",
            "turbo-clearance-3-6-torque",
            "turbo-balanced-ratio",
            "turbo-balanced-torque",
        ],
        0.02,
    );
}

/// The rigid rotor at three loads: the inner film whirling hard (3 and 0.5 kg per bearing,
/// where steps longer than `FLOATING_RING_MAX_STEP` left the ring speed 15-17 % low) and a
/// heavy static load (12 kg).
#[test]
fn default_stepping_holds_2_percent_on_the_rigid_rotor_at_three_loads() {
    check_default(
        &["rigid-rotor", "rigid-rotor-light", "rigid-rotor-heavy"],
        0.02,
    );
}

/// With the turbine bush seized (a plain bearing on the outer film) the default takes
/// Rosenbrock 4(3) at rtol 1e-4 (`SimSettings::for_system`): the Rosenbrock-W default was 21-24 %
/// low in friction there (docs/performance.md, "Accuracy across regimes").
#[test]
fn default_stepping_holds_2_percent_with_the_turbine_bush_seized() {
    check_default(
        &["turbo-seized-turbine-ratio", "turbo-seized-turbine-torque"],
        0.02,
    );
}

/// The fixed-cost mode (Rosenbrock 4(3), equal steps <= 25 us) on every case of the regime
/// matrix against the column docs/performance.md publishes for it: every error at most the
/// published one plus 0.1 percentage point, and a failed run where the column says the run
/// diverges or fails (the seized turbine).
#[test]
fn fixed_cost_mode_holds_its_published_errors_across_regimes() {
    let mut failures = vec![];
    for c in cases() {
        let name = c.name;
        let cell = published_cell(name, "fixed cost: errors");
        let result = run(&c, &SimSettings::fixed_cost());
        match (four_errors(&cell), result) {
            (Some(published), Ok(f)) => {
                let e = errors(&f, &load_reference(name).figures);
                for ((err, what), p) in e.iter().zip(ERROR_NAMES).zip(published) {
                    let p = p.unwrap_or(0.0);
                    if !(100.0 * err <= p + 0.1) {
                        failures.push(format!(
                            "{name}: {what} {:.3} % off, published {p} %",
                            100.0 * err
                        ));
                    }
                }
            }
            (None, Err(_)) if cell.starts_with("diverges") || cell.starts_with("fails") => {}
            (None, Ok(f)) => failures.push(format!("{name}: published {cell:?}, ran: {f:?}")),
            (_, Err(e)) => failures.push(format!("{name}: published {cell:?}, failed: {e}")),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Validation: the rigid rotor of `examples/models/rigid-rotor-floating-bush.toml` at 20,000 rpm.
/// The project's converged result is pinned (a run 10x looser than the reference must agree to
/// 0.3 %), and it agrees with an independent implementation of the same equations (stiff
/// implicit integration at rtol 1e-7 from two initial states: ring speed ratio 0.289, whirl
/// 0.640 of the shaft speed) to the three digits that implementation reported.
#[test]
fn rigid_rotor_converged_result_is_pinned_and_matches_an_independent_implementation() {
    let reference = load_reference("rigid-rotor");
    let r = &reference.figures;
    let ring: Vec<f64> = r
        .ring_speed_ratio
        .iter()
        .map(|x| x.expect("torque balance"))
        .collect();
    let whirl = r.whirl_ratio.expect("the rigid rotor whirls");
    for x in &ring {
        assert!((x - 0.289).abs() < 0.0015, "ring speed ratio {x} vs 0.289");
    }
    assert!(
        (whirl - 0.640).abs() < 0.0015,
        "whirl ratio {whirl} vs 0.640"
    );
    let c = case("rigid-rotor");
    let f = run(
        &c,
        &SimSettings {
            solver: SolverKind::Rosenbrock4,
            relative_tolerance: 1e-5,
            ..SimSettings::default()
        },
    )
    .unwrap();
    let e = errors(&f, r);
    assert!(
        e.iter().all(|&e| e < 0.003),
        "errors {e:?}\n{f:?}\nvs {r:?}"
    );
}
