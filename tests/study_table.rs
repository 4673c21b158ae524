//! The README's study table pinned twice: every printed figure is what
//! `turborotor transient --study NAME --duration 0.2s` prints (to half a unit in its last
//! digit), and the CLI's default settings are within the documented accuracy of the converged
//! reference of each study (`tests/reference/study-NAME.json`,
//! `cargo run --release --example regenerate_study_references`).

#[path = "support/cli.rs"]
mod cli_support;
#[path = "support/study_table.rs"]
mod study_table;

use cli_support::turborotor;
use study_table::{figures, load_reference, rel, StudyFigures, DURATION_S, RPM, SAMPLE_S, STUDIES};

/// The figures of the CLI run the README's table comes from.
fn cli_figures(study: &str) -> StudyFigures {
    let (code, out, err) = turborotor(&[
        "transient",
        "--study",
        study,
        "--duration",
        "0.2s",
        "--json",
    ]);
    assert_eq!(code, 0, "{study}: {err}");
    figures(&serde_json::from_str(&out).expect("JSON"))
}

/// A printed number and half a unit of its last digit.
fn printed(text: &str) -> (f64, f64) {
    let t = text.trim();
    let value: f64 = t.parse().unwrap_or_else(|_| panic!("not a number: {t:?}"));
    let decimals = t.split_once('.').map_or(0, |(_, d)| d.len());
    (value, 0.5 * 10f64.powi(-(decimals as i32)))
}

/// The number in front of `unit` in `cell` ("364 W" -> 364 W).
fn before<'a>(cell: &'a str, unit: &str) -> &'a str {
    let end = cell
        .find(unit)
        .unwrap_or_else(|| panic!("{unit:?} in {cell:?}"));
    cell[..end]
        .trim()
        .rsplit([' ', '(', ','])
        .next()
        .expect("number")
}

/// The README's row of `study`, as its cells.
fn readme_row(readme: &str, study: &str) -> Vec<String> {
    let line = readme
        .lines()
        .find(|l| l.starts_with(&format!("| `{study}`")))
        .unwrap_or_else(|| panic!("README has no row for {study}"));
    line.split('|').map(|c| c.trim().to_string()).collect()
}

fn assert_printed(what: &str, cell: &str, actual: f64, scale: f64) {
    let (shown, half) = printed(cell);
    assert!(
        (actual / scale - shown).abs() <= half * (1.0 + 1e-9),
        "{what}: README {cell:?}, the CLI gives {actual}"
    );
}

#[test]
fn the_readme_study_table_is_what_the_cli_prints() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    for study in STUDIES {
        let f = cli_figures(study);
        let row = readme_row(&readme, study);
        // Cells: "", name, nut pp, 1x, sub-synchronous line, friction, limit cycle, "".
        let what = |c: &str| format!("{study} {c}");
        assert_printed(&what("pp"), &row[2], f.nut_pp_mil, 1.0);
        match f.one_x_mil {
            Some(a) => assert_printed(&what("1x"), &row[3], a, 1.0),
            None => assert_eq!(row[3], "-", "{study}: README shows a 1x line"),
        }
        let sub = &row[4];
        match (f.sub_order, f.sub_amplitude_mil) {
            (Some(order), Some(amp)) => {
                let direction = if order > 0.0 { "forward" } else { "backward" };
                assert!(sub.contains(direction), "{study}: {sub}");
                assert_printed(&what("sub order"), before(sub, "x "), order.abs(), 1.0);
                assert_printed(&what("sub amplitude"), before(sub, " mil"), amp, 1.0);
            }
            _ => assert!(
                sub.starts_with("none"),
                "{study}: README shows a line: {sub}"
            ),
        }
        match (f.rub_peak_n, f.rub_friction_w, f.rub_contact_fraction) {
            (Some(peak), Some(power), Some(contact)) => {
                assert_printed(&what("rub peak"), before(sub, " N peak"), peak, 1.0);
                assert_printed(
                    &what("rub friction"),
                    before(sub, " kW friction"),
                    power,
                    1e3,
                );
                assert!(
                    sub.contains("all the time") == (contact > 0.995),
                    "{study}: {sub}"
                );
            }
            _ => assert!(!sub.contains("rub"), "{study}: README shows a rub: {sub}"),
        }
        assert_printed(&what("friction"), before(&row[5], " W"), f.friction_w, 1.0);
        let lc = f
            .limit_cycle_rev
            .unwrap_or_else(|| panic!("{study}: no limit cycle"));
        assert_printed(&what("limit cycle"), before(&row[6], " rev"), lc, 1.0);
    }
}

/// Accuracy of the default settings against the converged run: 2 % on the orbit and line
/// radii, 1 % on the whirl order, the bearings' friction and the rub, and the settle point
/// within 35 revolutions (it is where a slowly decaying envelope crosses a threshold, judged on
/// 4-revolution windows: a small error moves it by several windows).
#[test]
fn the_default_settings_reach_the_converged_study_figures() {
    let mut failures = vec![];
    for study in STUDIES {
        let r = load_reference(study);
        assert_eq!(
            (r.rpm, r.duration_s, r.sample_s),
            (RPM, DURATION_S, SAMPLE_S),
            "{study}: the case changed since its reference was made; regenerate it"
        );
        let (d, c) = (cli_figures(study), &r.figures);
        let mut check = |what: &str, err: f64, limit: f64| {
            if !(err <= limit) {
                failures.push(format!(
                    "{study}: {what} {:.3} % off (limit {} %)",
                    100.0 * err,
                    100.0 * limit
                ));
            }
        };
        check("nut p-p", rel(Some(d.nut_pp_mil), Some(c.nut_pp_mil)), 0.02);
        check("1x", rel(d.one_x_mil, c.one_x_mil), 0.02);
        check("sub order", rel(d.sub_order, c.sub_order), 0.01);
        check(
            "sub amplitude",
            rel(d.sub_amplitude_mil, c.sub_amplitude_mil),
            0.02,
        );
        check(
            "friction",
            rel(Some(d.friction_w), Some(c.friction_w)),
            0.01,
        );
        check("rub peak", rel(d.rub_peak_n, c.rub_peak_n), 0.01);
        check(
            "rub friction",
            rel(d.rub_friction_w, c.rub_friction_w),
            0.01,
        );
        match (d.rub_contact_fraction, c.rub_contact_fraction) {
            (Some(a), Some(b)) => check("contact fraction", (a - b).abs(), 0.02),
            (a, b) => check("rub contact", rel(a, b), 0.0),
        }
        match (d.limit_cycle_rev, c.limit_cycle_rev) {
            (Some(a), Some(b)) if (a - b).abs() <= 35.0 => {}
            (a, b) => failures.push(format!(
                "{study}: limit cycle after {a:?} rev, converged {b:?} rev"
            )),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The references are converged: rtol 1e-5 and 1e-6 agree to 0.05 % on every figure.
#[test]
fn the_study_references_are_converged() {
    for study in STUDIES {
        let r = load_reference(study);
        let (a, b) = (&r.previous_figures, &r.figures);
        for (what, err) in [
            ("p-p", rel(Some(a.nut_pp_mil), Some(b.nut_pp_mil))),
            ("1x", rel(a.one_x_mil, b.one_x_mil)),
            ("sub order", rel(a.sub_order, b.sub_order)),
            (
                "sub amplitude",
                rel(a.sub_amplitude_mil, b.sub_amplitude_mil),
            ),
            ("friction", rel(Some(a.friction_w), Some(b.friction_w))),
            ("rub peak", rel(a.rub_peak_n, b.rub_peak_n)),
        ] {
            assert!(
                err < 5e-4,
                "{study} {what}: {:.4} % between rtol 1e-5 and 1e-6",
                100.0 * err
            );
        }
        assert!(
            r.settings.relative_tolerance <= 1e-6,
            "{study}: {:?}",
            r.settings
        );
    }
}
