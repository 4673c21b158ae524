//! Settling of the slowest states: a transient with torque-balance rings counts as settled only
//! when the ring spins have settled as well as the orbits, and its bearing means are taken over
//! the settled window, so a settled run agrees with a run four times as long.

#[path = "support/cli.rs"]
mod cli;

use cli::turborotor;

fn transient(duration: &str) -> serde_json::Value {
    let (code, out, err) = turborotor(&[
        "transient",
        "--ring-speed",
        "torque-balance",
        "--duration",
        duration,
        "--sample",
        "50us",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).expect("JSON report")
}

fn ring_ratios(run: &serde_json::Value) -> Vec<f64> {
    run["bearings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["ring_speed_ratio_mean"].as_f64().unwrap())
        .collect()
}

#[test]
fn a_short_torque_balance_run_says_its_rings_have_not_settled_and_how_long_to_run() {
    // At 0.2 s the orbits are stationary, but the turbine ring is still spinning up.
    let short = transient("0.2s");
    assert_eq!(short["limit_cycle_reached"], true);
    assert_eq!(short["ring_spins_settled"], false);
    assert_eq!(short["settled"], false);
    let suggested = short["suggested_duration_s"].as_f64().unwrap();
    assert!(suggested > 0.2, "{suggested}");

    // At the suggested duration the run settles, and its ring ratios are those of a run four
    // times as long within 1 %.
    let settled = transient(&format!("{suggested}s"));
    assert_eq!(settled["settled"], true, "{}", settled["bearings"]);
    assert!(settled["suggested_duration_s"].is_null());
    for b in settled["bearings"].as_array().unwrap() {
        assert_eq!(b["ring_spin"]["settled"], true, "{b}");
    }
    let long = transient(&format!("{}s", 4.0 * suggested));
    assert_eq!(long["settled"], true);
    for (a, b) in ring_ratios(&settled).iter().zip(ring_ratios(&long)) {
        assert!(
            (a - b).abs() <= 0.01 * b,
            "{a} against {b} four times as long"
        );
    }
    // The bearing window starts where the last ring settled, not at the orbits' settle time.
    assert!(
        settled["analysed_from_s"].as_f64().unwrap()
            >= settled["bearings"][1]["ring_spin"]["settle_time_s"]
                .as_f64()
                .unwrap()
    );
}

#[test]
fn prescribed_rings_have_no_spin_to_settle() {
    let (code, out, err) = turborotor(&["transient", "--duration", "0.05s", "--json"]);
    assert_eq!(code, 0, "{err}");
    let run: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(run["ring_spins_settled"], true);
    for b in run["bearings"].as_array().unwrap() {
        assert!(b["ring_spin"].is_null(), "{b}");
    }
}
