//! Accuracy of the default stepping across the regime matrix (`tests/support/regime.rs`), against
//! the project's own converged runs stored in `tests/reference/*.json`
//! (`cargo run --release --example regenerate_references` rebuilds them), and the rigid-rotor
//! validation case against its pinned converged result and an independent implementation.

#[path = "support/regime.rs"]
mod regime;

use regime::{case, errors, load_reference, run, ERROR_NAMES};
use turborotor::transient::{SimSettings, SolverKind};

/// The default settings' errors published in docs/performance.md ("Accuracy across regimes"), in
/// percent (None: "-", a prescribed ring), by case name.
fn published_errors(name: &str) -> [Option<f64>; 4] {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/performance.md"))
        .expect("docs/performance.md");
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
    let row = text
        .lines()
        .skip_while(|l| !l.starts_with("| case | default: errors |"))
        .find(|l| l.starts_with(&format!("| {} |", label(name))))
        .unwrap_or_else(|| panic!("docs/performance.md has no row for {name}"));
    let cell = row.split('|').nth(2).expect("errors cell");
    let figures: Vec<Option<f64>> = cell
        .trim()
        .trim_end_matches("(*)")
        .trim()
        .trim_end_matches('%')
        .split('/')
        .map(|f| f.trim().parse().ok())
        .collect();
    figures.try_into().expect("four errors")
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
