//! The README's study table: the source paper's five studies as
//! `turborotor transient --study NAME --duration 0.2s` runs them (100,000 rpm, centred start,
//! 10 us samples), the figures of one run read from its JSON summary, and the converged
//! reference file of each study, `tests/reference/study-NAME.json`.
//!
//! Shared by `tests/study_table.rs` and `examples/regenerate_study_references.rs` via `#[path]`.
#![allow(dead_code)]

use serde::{Deserialize, Serialize};
use serde_json::Value;
use turborotor::model::reference_model;
use turborotor::study::{run_constant_speed, RunSettings, StartPoint, Study};
use turborotor::transient::SimSettings;

pub const STUDIES: [&str; 5] = [
    "baseline",
    "clearance-3-6",
    "seized-compressor",
    "seized-turbine",
    "balanced",
];
pub const RPM: f64 = 100_000.0;
pub const DURATION_S: f64 = 0.2;
pub const SAMPLE_S: f64 = 1e-5;

/// The table's figures of one run (None: the run has no such line or rub).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyFigures {
    /// Orbit p-p at the compressor nut [mil].
    pub nut_pp_mil: f64,
    /// Radius of the forward 1x line at the nut [mil].
    pub one_x_mil: Option<f64>,
    /// The dominant sub-synchronous line: order (signed) and radius [mil].
    pub sub_order: Option<f64>,
    pub sub_amplitude_mil: Option<f64>,
    /// Mean friction power of the bearings [W].
    pub friction_w: f64,
    /// Revolutions until the orbit settled (None: it did not).
    pub limit_cycle_rev: Option<f64>,
    /// The compressor-wheel rub: peak force [N], mean friction power [W], fraction of time in
    /// contact (None without contact).
    pub rub_peak_n: Option<f64>,
    pub rub_friction_w: Option<f64>,
    pub rub_contact_fraction: Option<f64>,
}

/// The figures of a run from its JSON summary (the CLI's `--json`, or a library `RunSummary`
/// serialised: the same keys).
pub fn figures(summary: &Value) -> StudyFigures {
    let f = |v: &Value| v.as_f64();
    let nut = &summary["probes"][0];
    let one_x = nut["dominant_frequencies"]
        .as_array()
        .expect("lines")
        .iter()
        .find(|l| (l["order"].as_f64().unwrap() - 1.0).abs() < 0.01)
        .and_then(|l| f(&l["amplitude_mil"]));
    let sub = &summary["subsynchronous"];
    let rub = summary["rubs"]
        .as_array()
        .expect("rubs")
        .iter()
        .find(|r| r["contact_fraction"].as_f64().unwrap() > 0.0);
    StudyFigures {
        nut_pp_mil: f(&nut["pp_mil"]).expect("pp"),
        one_x_mil: one_x,
        sub_order: f(&sub["order"]),
        sub_amplitude_mil: f(&sub["amplitude_mil"]),
        friction_w: f(&summary["total_friction_power_mean_w"]).expect("friction"),
        limit_cycle_rev: f(&summary["limit_cycle_revolutions"]),
        rub_peak_n: rub.and_then(|r| f(&r["max_force_n"])),
        rub_friction_w: rub.and_then(|r| f(&r["friction_power_mean_w"])),
        rub_contact_fraction: rub.and_then(|r| f(&r["contact_fraction"])),
    }
}

/// A study run through the library with `sim`, as the CLI runs it.
pub fn run_study(name: &str, sim: SimSettings) -> StudyFigures {
    let study = Study::from_name(name).expect("a study preset");
    let model = study.apply(&reference_model()).expect("preset applies");
    let run = run_constant_speed(
        &model,
        &RunSettings {
            speed: RPM * std::f64::consts::PI / 30.0,
            duration: DURATION_S,
            sample: SAMPLE_S,
            sim,
            analysis: Default::default(),
            start: StartPoint::Centred,
        },
    )
    .unwrap_or_else(|e| panic!("{name}: {e}"));
    figures(&serde_json::to_value(&run.summary).expect("summary as JSON"))
}

/// A converged reference of one study.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StudyReference {
    pub study: String,
    pub command: String,
    pub commit: String,
    pub rpm: f64,
    pub duration_s: f64,
    pub sample_s: f64,
    pub settings: SimSettings,
    pub figures: StudyFigures,
    /// The same run at the previous, looser tolerance (how far it had still moved).
    pub previous: SimSettings,
    pub previous_figures: StudyFigures,
}

pub fn reference_path(study: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/reference")
        .join(format!("study-{study}.json"))
}

pub fn load_reference(study: &str) -> StudyReference {
    let path = reference_path(study);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; regenerate it", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Relative difference of two optional figures: 0 when both are absent, infinite when one is.
pub fn rel(a: Option<f64>, b: Option<f64>) -> f64 {
    match (a, b) {
        (None, None) => 0.0,
        (Some(a), Some(b)) => ((a - b) / b).abs(),
        _ => f64::INFINITY,
    }
}
