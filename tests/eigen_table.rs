//! The linear figures the product publishes, pinned: the README's eigen table and the eigen
//! study table of docs/cli.md against the CLI runs they come from (half a unit in every printed
//! digit), the CLI's eigenvalues against the library at the same point, and the stability map's
//! points and onset against full-order eigenvalues at the same speeds.

#[path = "support/cli.rs"]
mod cli_support;

use cli_support::turborotor;
use serde_json::Value;
use turborotor::analysis::{
    damped_modes, linear_system_of_model, EigenOptions, EquilibriumOptions,
};
use turborotor::fe::Rotor;
use turborotor::model::reference_model;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.push("--json");
    let (code, out, err) = turborotor(&all);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("JSON")
}

fn doc(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// `shown` (as printed) holds `actual` to half a unit of its last digit.
fn assert_printed(what: &str, shown: &str, actual: f64) {
    let value: f64 = shown
        .parse()
        .unwrap_or_else(|_| panic!("{what}: not a number {shown:?}"));
    let decimals = shown.split_once('.').map_or(0, |(_, d)| d.len());
    let half = 0.5 * 10f64.powi(-(decimals as i32));
    assert!(
        (actual - value).abs() <= half * (1.0 + 1e-9),
        "{what}: printed {shown}, the CLI gives {actual}"
    );
}

/// "conical" or "in phase", as the tables print a mode's wheel motion.
fn wheels(mode: &Value) -> &'static str {
    if mode["wheels"]["conical"].as_bool().unwrap() {
        "conical"
    } else {
        "in phase"
    }
}

#[test]
fn the_readme_eigen_table_is_what_the_cli_prints() {
    let readme = doc("README.md");
    let block: Vec<&str> = readme
        .lines()
        .skip_while(|l| *l != "$ turborotor eigen --modes 6")
        .take_while(|l| *l != "```")
        .collect();
    let rows: Vec<Vec<&str>> = block
        .iter()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|t| t.len() >= 8 && t[0].parse::<usize>().is_ok())
        .collect();
    assert_eq!(rows.len(), 6, "the README's eigen table: {block:#?}");
    let v = json(&["eigen", "--modes", "6"]);
    let modes = v["modes"].as_array().unwrap();
    for (row, m) in rows.iter().zip(modes) {
        let what = |c: &str| format!("mode {} {c}", row[0]);
        assert_printed(&what("cpm"), row[1], m["whirl_cpm"].as_f64().unwrap());
        assert_printed(&what("Hz"), row[2], m["whirl_hz"].as_f64().unwrap());
        assert_printed(&what("log dec"), row[3], m["log_dec"].as_f64().unwrap());
        assert_printed(
            &what("damping ratio"),
            row[4],
            m["damping_ratio"].as_f64().unwrap(),
        );
        assert_eq!(
            row[5],
            m["direction"].as_str().unwrap(),
            "{}",
            what("direction")
        );
        let rest = row[6..].join(" ");
        assert!(rest.starts_with(wheels(m)), "{}: {rest}", what("wheels"));
        let stable = if m["stable"].as_bool().unwrap() {
            "stable"
        } else {
            "UNSTABLE"
        };
        assert!(rest.ends_with(stable), "{}: {rest}", what("stability"));
    }
    // The equilibrium lines under the table.
    for b in ["compressor_bearing", "turbine_bearing"] {
        let line = block
            .iter()
            .find(|l| l.trim_start().starts_with(&format!("{b}:")))
            .unwrap_or_else(|| panic!("no equilibrium line for {b}"));
        let eq = &v["equilibrium"][b];
        let numbers: Vec<&str> = line
            .split([' ', ','])
            .filter(|t| t.parse::<f64>().is_ok())
            .collect();
        assert_eq!(numbers.len(), 3, "{line}");
        assert_printed(b, numbers[0], eq["inner_eccentricity"].as_f64().unwrap());
        assert_printed(b, numbers[1], eq["outer_eccentricity"].as_f64().unwrap());
        assert_printed(b, numbers[2], eq["ring_speed_ratio"].as_f64().unwrap());
    }
}

#[test]
fn the_eigen_study_table_of_the_cli_guide_is_what_the_cli_prints() {
    let guide = doc("docs/cli.md");
    let rows: Vec<Vec<String>> = guide
        .lines()
        .skip_while(|l| !l.starts_with("The paper's studies at 100,000 rpm (lowest eight modes)"))
        .filter(|l| l.starts_with("| ") && l.contains("`eigen"))
        .map(|l| l.split('|').map(|c| c.trim().to_string()).collect())
        .collect();
    assert_eq!(rows.len(), 4, "the eigen study table of docs/cli.md");
    for row in rows {
        // Cells: "", study, `command`, unstable modes, least stable mode, "".
        let command = row[2].trim_matches('`');
        let mut args: Vec<&str> = command.split_whitespace().collect();
        args.extend(["--modes", "8"]);
        let v = json(&args);
        let modes = v["modes"].as_array().unwrap();
        let unstable = modes
            .iter()
            .filter(|m| !m["stable"].as_bool().unwrap())
            .count();
        assert_eq!(row[3], unstable.to_string(), "{command}: unstable modes");
        let least = modes
            .iter()
            .min_by(|a, b| {
                a["log_dec"]
                    .as_f64()
                    .unwrap()
                    .total_cmp(&b["log_dec"].as_f64().unwrap())
            })
            .unwrap();
        // "16652 cpm, forward, conical, log dec -1.889"
        let cells: Vec<&str> = row[4].split(", ").collect();
        assert_eq!(cells.len(), 4, "{}", row[4]);
        assert_printed(
            command,
            cells[0].trim_end_matches(" cpm"),
            least["whirl_cpm"].as_f64().unwrap(),
        );
        assert_eq!(cells[1], least["direction"].as_str().unwrap(), "{command}");
        assert_eq!(cells[2], wheels(least), "{command}");
        assert_printed(
            command,
            cells[3].trim_start_matches("log dec "),
            least["log_dec"].as_f64().unwrap(),
        );
    }
}

#[test]
fn the_cli_eigenvalues_are_the_librarys_at_the_same_point() {
    let model = reference_model();
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = 100_000.0 * RPM;
    let (sys, _) =
        linear_system_of_model(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
    let lib = damped_modes(
        &sys,
        speed,
        EigenOptions {
            n_modes: 8,
            shapes: false,
        },
    )
    .unwrap();
    let v = json(&["eigen", "--modes", "8"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), lib.modes.len());
    for (m, l) in modes.iter().zip(&lib.modes) {
        let (sigma, wd) = (
            m["real_part_per_s"].as_f64().unwrap(),
            m["whirl_rad_s"].as_f64().unwrap(),
        );
        let scale = sigma.hypot(wd);
        assert!(
            (sigma - l.eigenvalue.re).abs() < 1e-10 * scale,
            "{m} vs {l:?}"
        );
        assert!(
            (wd - l.eigenvalue.im.abs()).abs() < 1e-10 * scale,
            "{m} vs {l:?}"
        );
        // Stability is the sign of the real part of the library's eigenvalue.
        assert_eq!(m["stable"].as_bool().unwrap(), l.eigenvalue.re < 0.0, "{m}");
    }
}

/// Least log dec of the full-order linearisation at `rpm`.
fn full_order_least_log_dec(rpm: f64) -> f64 {
    let model = reference_model();
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = rpm * RPM;
    let (sys, _) =
        linear_system_of_model(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
    let modes = damped_modes(
        &sys,
        speed,
        EigenOptions {
            n_modes: 6,
            shapes: false,
        },
    )
    .unwrap();
    modes
        .modes
        .iter()
        .map(|m| m.log_dec)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_stability_map_is_the_full_order_eigenvalues_over_speed() {
    let v = json(&[
        "stability-map",
        "--speeds",
        "5000rpm:30000rpm:6",
        "--modes",
        "6",
    ]);
    for p in v["points"].as_array().unwrap() {
        let rpm = p["speed_rpm"].as_f64().unwrap();
        // The map runs on the 12-mode reduced basis: within 1e-2 of the full order's log dec.
        let (map, full) = (
            p["min_log_dec"].as_f64().unwrap(),
            full_order_least_log_dec(rpm),
        );
        assert!(
            (map - full).abs() < 1e-2 * full.abs().max(1.0),
            "{rpm} rpm: map {map}, full order {full}"
        );
    }
    // The onset, bisected on the reduced model: stable 0.2 % below it and unstable 0.2 % above
    // it by the full order (the sweep's 5,000 rpm grid alone put it 5 % high).
    let onset = v["onset_speed_rpm"]
        .as_f64()
        .expect("an onset in the sweep");
    assert!(
        full_order_least_log_dec(0.998 * onset) > 0.0,
        "below the onset {onset} rpm"
    );
    assert!(
        full_order_least_log_dec(1.002 * onset) < 0.0,
        "above the onset {onset} rpm"
    );
}
