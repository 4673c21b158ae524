//! Rebuilds `tests/reference/study-NAME.json` for the source paper's five studies as the README's
//! table runs them (`tests/support/study_table.rs`): Rosenbrock 4(3) at rtol 1e-6, stored beside
//! the same run at 1e-5 so that the file shows how far the figures still moved.
//!
//! cargo run --release --example regenerate_study_references [-- STUDY ...]

#[path = "../tests/support/regeneration.rs"]
mod regeneration;
#[path = "../tests/support/study_table.rs"]
mod study_table;

use regeneration::{commit, ros4};
use study_table::{
    reference_path, rel, run_study, StudyReference, DURATION_S, RPM, SAMPLE_S, STUDIES,
};

fn main() {
    let only: Vec<String> = std::env::args().skip(1).collect();
    let commit = commit();
    for study in STUDIES {
        if !only.is_empty() && !only.iter().any(|n| n == study) {
            continue;
        }
        let (previous, settings) = (ros4(1e-5), ros4(1e-6));
        let a = run_study(study, previous.clone());
        let b = run_study(study, settings.clone());
        println!(
            "{study}: rtol 1e-5 -> 1e-6 moves p-p {:.3} %, 1x {:.3} %, sub {:.3} %, friction {:.3} %; {b:?}",
            100.0 * rel(Some(a.nut_pp_mil), Some(b.nut_pp_mil)),
            100.0 * rel(a.one_x_mil, b.one_x_mil),
            100.0 * rel(a.sub_amplitude_mil, b.sub_amplitude_mil),
            100.0 * rel(Some(a.friction_w), Some(b.friction_w)),
        );
        let reference = StudyReference {
            study: study.into(),
            command: format!(
                "cargo run --release --example regenerate_study_references -- {study}"
            ),
            commit: commit.clone(),
            rpm: RPM,
            duration_s: DURATION_S,
            sample_s: SAMPLE_S,
            settings,
            figures: b,
            previous,
            previous_figures: a,
        };
        let path = reference_path(study);
        let text = serde_json::to_string_pretty(&reference).expect("serialise") + "\n";
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}
