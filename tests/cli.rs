//! The `turborotor` binary, run as a process: help, exit codes and error messages for bad input.
//! Nothing on stdout on error; no panics (a panic would exit with 101).

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::{expect_usage_error, turborotor};

#[test]
fn help_and_version_succeed() {
    let (code, out, _) = turborotor(&["--help"]);
    assert_eq!(code, 0);
    for name in ["critical-speeds", "csmap", "eigen", "campbell"] {
        assert!(out.contains(name));
        let (code, help, _) = turborotor(&[name, "--help"]);
        assert_eq!(code, 0, "{name} --help");
        assert!(
            help.contains(&format!("Usage: turborotor {name}"))
                && help.contains("--json")
                && help.contains("--plot <FILE.svg|FILE.png>")
                && help.contains("--quiet")
        );
    }
    let (code, help, _) = turborotor(&["help", "eigen"]);
    assert_eq!(code, 0);
    assert!(help.contains("--speed <SPEED>") && help.contains("[default: 100000rpm]"));
    for option in [
        "--ring-speed",
        "--inner-clearance",
        "--outer-clearance",
        "--seize",
        "--unbalance-scale",
        "--alford-scale",
        "--oil-temperature",
        "--viscosity-scale",
    ] {
        assert!(help.contains(option), "eigen help lacks {option}");
    }
    let (code, out, _) = turborotor(&["--version"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("turborotor "));
}

#[test]
fn no_command_prints_usage_and_exits_2() {
    let (code, out, err) = turborotor(&[]);
    assert_eq!(code, 2);
    assert!(out.is_empty() && err.contains("Usage: turborotor <COMMAND>"));
}

#[test]
fn unknown_commands_and_options_are_named() {
    expect_usage_error(
        &["critical-speed"],
        &[
            "unrecognized subcommand 'critical-speed'",
            "'critical-speeds'",
        ],
    );
    expect_usage_error(
        &["eigen", "--sped", "1rpm"],
        &[
            "unexpected argument '--sped'",
            "a similar argument exists: '--speed'",
            "Usage: turborotor eigen",
        ],
    );
    expect_usage_error(
        &["eigen", "100000rpm"],
        &["unexpected argument '100000rpm'"],
    );
    expect_usage_error(
        &["eigen", "--speed"],
        &["a value is required for '--speed <SPEED>'"],
    );
    expect_usage_error(
        &["eigen", "--json", "--json"],
        &["the argument '--json' cannot be used multiple times"],
    );
    expect_usage_error(
        &["transient", "--duratoin", "1s"],
        &["unexpected argument '--duratoin'", "'--duration'"],
    );
}

#[test]
fn completion_scripts_and_the_manual_page() {
    for (shell, mark) in [
        ("bash", "complete -F"),
        ("zsh", "#compdef turborotor"),
        ("fish", "complete -c turborotor"),
    ] {
        let (code, out, err) = turborotor(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(
            out.contains(mark) && out.contains("unbalance-response") && out.contains("duration"),
            "{shell}"
        );
    }
    expect_usage_error(&["completions", "cmd"], &["invalid value 'cmd'", "bash"]);
    let (code, out, _) = turborotor(&["man"]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with(".ie") || out.contains(".TH turborotor"),
        "{out}"
    );
}

#[test]
fn quantities_need_units_of_the_right_dimension() {
    expect_usage_error(
        &["eigen", "--speed", "100000"],
        &[
            "invalid value '100000' for '--speed <SPEED>'",
            "no unit",
            "rpm",
        ],
    );
    expect_usage_error(
        &["eigen", "--speed", "100000in"],
        &[
            "invalid value '100000in' for '--speed <SPEED>'",
            "length",
            "rotational speed",
        ],
    );
    expect_usage_error(
        &["eigen", "--speed=-5rpm"],
        &["invalid value '-5rpm' for '--speed <SPEED>'", "at least 0"],
    );
    expect_usage_error(
        &["eigen", "--speed", "fast"],
        &[
            "invalid value 'fast' for '--speed <SPEED>'",
            "such as 100000rpm",
        ],
    );
    expect_usage_error(
        &["critical-speeds", "--bearing-stiffness", "25000lbf"],
        &[
            "invalid value '25000lbf' for '--bearing-stiffness <STIFFNESS>'",
            "force",
            "stiffness",
        ],
    );
    expect_usage_error(
        &["critical-speeds", "--bearing-stiffness", "0lbf/in"],
        &["'--bearing-stiffness <STIFFNESS>'", "greater than 0"],
    );
}

#[test]
fn counts_and_sweeps_are_checked() {
    expect_usage_error(
        &["eigen", "--modes", "0"],
        &["invalid value '0' for '--modes <N>'", "from 1 to 40"],
    );
    expect_usage_error(
        &["campbell", "--modes", "many"],
        &["invalid value 'many' for '--modes <N>'"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "0rpm:150000rpm"],
        &[
            "'--speeds <START:STOP:COUNT>'",
            "start:stop:count",
            "10000rpm:150000rpm:29",
        ],
    );
    expect_usage_error(
        &["campbell", "--speeds", "150000rpm:0rpm:11"],
        &["'--speeds <START:STOP:COUNT>'", "greater than the start"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "0rpm:150000rpm:100000"],
        &["count '100000'", "2 to 1001"],
    );
    expect_usage_error(
        &["csmap", "--stiffness-range", "0lbf/in:1e7lbf/in:31"],
        &["'--stiffness-range <START:STOP:COUNT>'", "must be positive"],
    );
    expect_usage_error(
        &["csmap", "--stiffness-range", "1e4lbf/in:1e7in:31"],
        &["'--stiffness-range <START:STOP:COUNT>'", "length"],
    );
}

#[test]
fn model_and_plot_files_are_checked() {
    expect_usage_error(
        &["eigen", "--model", "rotor.yaml"],
        &["'--model <FILE>'", ".toml or .json"],
    );
    expect_usage_error(
        &["eigen", "--model", "no/such/rotor.toml"],
        &["cannot read model file 'no/such/rotor.toml'"],
    );
    expect_usage_error(
        &["campbell", "--plot", "campbell.pdf"],
        &["'--plot <FILE.svg|FILE.png>'", "ending in .svg or .png"],
    );
    let dir = std::env::temp_dir().join(format!("turborotor-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "[model]\nname = \"broken\"\n[[shaft]]\nlength = \"1 lbf\"\n",
    )
    .unwrap();
    let (code, out, err) = turborotor(&["critical-speeds", "--model", bad.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(err.contains("bad.toml"), "the error names the file: {err}");
    let _ = std::fs::remove_dir_all(&dir);
}

// ------------------------------------------------------------------------------------------------
// Subcommands wired to the analysis layer, end to end through the binary.

fn json_of(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = turborotor(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out)
        .unwrap_or_else(|e| panic!("{args:?}: stdout is not JSON ({e}): {out}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("turborotor-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The reference turbocharger's header quotes an independent FE code: 18,999 / 23,866 /
/// 103,159 rpm and energy splits (shaft / compressor bearing / turbine bearing) of 15/30/54,
/// 64/19/17 and 81/18/1 % at 25,000 lbf/in per bearing.
#[test]
fn critical_speeds_of_the_reference_turbocharger() {
    let j = json_of(&["critical-speeds", "--json"]);
    assert!((f(&j["bearing_stiffness_n_per_m"]) - 25000.0 * 4.4482216152605 / 0.0254).abs() < 1e-3);
    let modes = j["critical_speeds"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let expected = [
        (18999.0, [15.0, 30.0, 54.0]),
        (23866.0, [64.0, 19.0, 17.0]),
        (103159.0, [81.0, 18.0, 1.0]),
    ];
    for (m, (rpm, split)) in modes.iter().zip(expected) {
        assert!(
            (f(&m["rpm"]) / rpm - 1.0).abs() < 5e-4,
            "{} rpm vs {rpm}",
            m["rpm"]
        );
        assert!((f(&m["rad_s"]) - f(&m["rpm"]) * std::f64::consts::PI / 30.0).abs() < 1e-9);
        let e = &m["energy"];
        let got = [
            f(&e["shaft"]),
            f(&e["bearings"]["compressor_bearing"]),
            f(&e["bearings"]["turbine_bearing"]),
        ];
        for (g, x) in got.iter().zip(split) {
            assert!((100.0 * g - x).abs() <= 1.0, "energy {got:?} vs {split:?}");
        }
        assert!(
            (got.iter().sum::<f64>() - 1.0).abs() < 1e-9,
            "fractions sum to 1"
        );
        let regions: f64 = e["regions"].as_object().unwrap().values().map(f).sum();
        assert!(
            (regions - got[0]).abs() < 1e-9,
            "regions split the shaft energy"
        );
        assert_eq!(
            m["shape"].as_array().unwrap().len(),
            45,
            "one shape point per station"
        );
    }
}

#[test]
fn critical_speed_map_starts_at_the_critical_speeds_and_rises_with_stiffness() {
    let cs = json_of(&["critical-speeds", "--json", "--modes", "3"]);
    let map = json_of(&[
        "csmap",
        "--json",
        "--stiffness-range",
        "25000lbf/in:2.5e6lbf/in:5",
        "--modes",
        "3",
    ]);
    let k = map["stiffness_n_per_m"].as_array().unwrap();
    assert_eq!(k.len(), 5);
    assert!((f(&k[0]) / f(&cs["bearing_stiffness_n_per_m"]) - 1.0).abs() < 1e-12);
    let rows = map["critical_speeds_rpm"].as_array().unwrap();
    for (m, c) in cs["critical_speeds"].as_array().unwrap().iter().enumerate() {
        assert!((f(&rows[0][m]) / f(&c["rpm"]) - 1.0).abs() < 1e-9);
        // Stiffer bearings never lower a critical speed (Rayleigh).
        for w in rows.windows(2) {
            assert!(f(&w[1][m]) >= f(&w[0][m]) * (1.0 - 1e-12));
        }
    }
}

/// Friswell et al. (2010) Example 5.9.1 (validation.md): 1.5 m x 50 mm shaft, 6 elements, disks
/// 70 mm thick at 0.5 m (280/50 mm) and 1.0 m (350/50 mm), 1 MN/m undamped bearings.
fn friswell_model(dir: &std::path::Path) -> std::path::PathBuf {
    let (m1, ip1, id1) = turborotor::fe::hollow_cylinder(7810.0, 0.07, 0.28, 0.05);
    let (m2, ip2, id2) = turborotor::fe::hollow_cylinder(7810.0, 0.07, 0.35, 0.05);
    let text = format!(
        r#"[model]
name = "friswell-5.9.1"
[material.steel]
youngs_modulus = "211 GPa"
shear_modulus = "81.2 GPa"
density = "7810 kg/m^3"
[[shaft]]
label = "shaft"
length = "1.5 m"
outer_diameter = "50 mm"
material = "steel"
elements = 6
[[disk]]
name = "disk1"
z = "0.5 m"
mass = "{m1} kg"
polar_inertia = "{ip1} kg*m^2"
transverse_inertia = "{id1} kg*m^2"
[[disk]]
name = "disk2"
z = "1.0 m"
mass = "{m2} kg"
polar_inertia = "{ip2} kg*m^2"
transverse_inertia = "{id2} kg*m^2"
[[bearing]]
name = "left"
z = "0 m"
type = "linear"
kxx = "1e6 N/m"
kyy = "1e6 N/m"
[[bearing]]
name = "right"
z = "1.5 m"
type = "linear"
kxx = "1e6 N/m"
kyy = "1e6 N/m"
"#
    );
    let path = dir.join("friswell.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn eigen_reproduces_friswell_example_5_9_1_at_4000_rpm() {
    let dir = scratch_dir("eigen");
    let model = friswell_model(&dir);
    let j = json_of(&[
        "eigen",
        "--json",
        "--model",
        model.to_str().unwrap(),
        "--speed",
        "4000rpm",
        "--modes",
        "5",
    ]);
    assert!((f(&j["speed_rpm"]) - 4000.0).abs() < 1e-9);
    let modes = j["modes"].as_array().unwrap();
    for (m, expected) in modes.iter().zip([85.39, 87.80, 251.78, 294.71, 600.18]) {
        assert!(
            (f(&m["whirl_rad_s"]) / expected - 1.0).abs() < 1e-3,
            "{} vs {expected}",
            m["whirl_rad_s"]
        );
        assert!(
            (f(&m["whirl_cpm"]) - f(&m["whirl_rad_s"]) * 30.0 / std::f64::consts::PI).abs() < 1e-6
        );
        assert!(
            f(&m["log_dec"]).abs() < 1e-6,
            "undamped, no cross-coupling: log dec {}",
            m["log_dec"]
        );
    }
    // Gyroscopic splitting: the lower mode of each pair whirls backward, the upper forward.
    assert_eq!(modes[0]["direction"], "backward");
    assert_eq!(modes[1]["direction"], "forward");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn campbell_sweep_matches_eigen_and_finds_the_1x_crossings() {
    let dir = scratch_dir("campbell");
    let model = friswell_model(&dir);
    let plot = dir.join("campbell.svg");
    let (m, p) = (model.to_str().unwrap(), plot.to_str().unwrap());
    let j = json_of(&[
        "campbell",
        "--json",
        "--model",
        m,
        "--speeds",
        "0rpm:4000rpm:11",
        "--modes",
        "4",
        "--plot",
        p,
    ]);
    let points = j["points"].as_array().unwrap();
    assert_eq!(points.len(), 11);
    assert_eq!(j["speeds_rpm"].as_array().unwrap().len(), 11);
    let last = &points[10];
    for (m, expected) in last["modes"]
        .as_array()
        .unwrap()
        .iter()
        .zip([85.39, 87.80, 251.78, 294.71])
    {
        assert!((f(&m["whirl_rad_s"]) / expected - 1.0).abs() < 1e-3);
    }
    // The first two modes (about 86 rad/s = 820 rpm) cross 1x inside 0..4000 rpm, where whirl = speed.
    let crossings = j["crossings_1x"].as_array().unwrap();
    assert!(crossings.len() >= 2, "{crossings:?}");
    for c in crossings {
        let (s, w) = (f(&c["speed_rpm"]), f(&c["whirl_cpm"]));
        assert!(
            (w / s - 1.0).abs() < 1e-2,
            "crossing at {s} rpm whirls at {w} cpm"
        );
    }
    let svg = std::fs::read_to_string(&plot).expect("plot written");
    assert!(
        svg.starts_with("<svg")
            && svg.trim_end().ends_with("</svg>")
            && svg.contains("Campbell diagram")
    );
    let _ = std::fs::remove_dir_all(&dir);
}
