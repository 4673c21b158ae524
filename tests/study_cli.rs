//! The paper studies on the nonlinear transient of the reference turbocharger, through the library
//! and through the `turborotor transient` / `runup` commands: structural properties that wrong
//! code cannot pass, JSON consistent with the table, and bad input named with its range.

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::{expect_usage_error, turborotor};
use turborotor::model::reference_model;
use turborotor::results::Whirl;
use turborotor::study::{run_constant_speed, RunSettings, StartPoint, Study, M_PER_MIL};
use turborotor::transient::SimSettings;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn run(study: Study, duration: f64) -> turborotor::study::TransientRun {
    run_from(study, duration, StartPoint::Centred)
}

fn run_from(study: Study, duration: f64, start: StartPoint) -> turborotor::study::TransientRun {
    let model = study.apply(&reference_model()).unwrap();
    run_constant_speed(
        &model,
        &RunSettings {
            speed: 100_000.0 * RPM,
            duration,
            sample: 1e-5,
            sim: SimSettings {
                ..Default::default()
            },
            analysis: Default::default(),
            start,
        },
    )
    .unwrap()
}

/// Without unbalance nothing forces a 1x line: what remains is self-excited film whirl. A film's
/// destabilising tangential force drives forward whirl only while the whirl is slower than the
/// mean angular velocity of its fluid (physics.md 0: w_e = w_bar - phi_dot > 0); the fastest
/// film is the inner one, w_bar = (1 + RSR)/2 = 0.6 of running speed with the prescribed ring
/// speed ratio 0.2. So each probe's dominant line must be forward with 0 < order < 0.6; the
/// lower bound 0.05 keeps it clear of drift (it is above 8 resolution bins of the 0.1 s run).
#[test]
fn balanced_rotor_whirls_forward_below_the_inner_film_fluid_speed() {
    let r = run(Study::Balanced, 0.1);
    for p in &r.summary.probes {
        let top = p.dominant_frequencies.first().expect("a whirl line");
        assert_eq!(top.direction, Whirl::Forward, "{}: {top:?}", p.name);
        assert!(top.order > 0.05 && top.order < 0.6, "{}: {top:?}", p.name);
        assert!(
            p.dominant_frequencies
                .iter()
                .all(|l| (l.order - 1.0).abs() > 0.03),
            "{}: no 1x line without unbalance: {:?}",
            p.name,
            p.dominant_frequencies
        );
        let sub = p.subsynchronous.expect("sub-synchronous line");
        assert_eq!(sub.frequency_hz, top.frequency_hz);
        // A whirling orbit, bounded well inside the bearing clearances (2 mil radial outer film).
        assert!(
            p.pp_mil > 0.1 && p.pp_mil < 20.0,
            "{}: {}",
            p.name,
            p.pp_mil
        );
    }
    for b in &r.summary.bearings {
        assert!(b.max_inner_eccentricity < 1.0 && b.max_outer_eccentricity < 1.0);
    }
}

/// The unbalance forces a forward 1x line: with 0.005 oz*in at each wheel it dominates every
/// probe, within 1 % of the running speed; the orbit settles to it.
#[test]
fn baseline_has_a_forward_1x_line_at_every_probe() {
    let r = run(Study::Baseline, 0.1);
    let s = &r.summary;
    for p in &s.probes {
        let top = p.dominant_frequencies.first().expect("a whirl line");
        assert_eq!(top.direction, Whirl::Forward, "{}: {top:?}", p.name);
        assert!(
            (top.frequency_hz / s.running_hz - 1.0).abs() < 0.01,
            "{}: {top:?}",
            p.name
        );
        // A forward circle of radius a has a diameter of 2a; the orbit's pp is at least that
        // of its dominant line less what the other (weaker) lines can take away.
        let others: f64 = p.dominant_frequencies[1..]
            .iter()
            .map(|l| l.amplitude_m)
            .sum();
        assert!(
            p.pp_m >= 2.0 * (top.amplitude_m - others) * 0.99,
            "{}",
            p.name
        );
        assert!(
            p.pp_m <= 2.0 * (top.amplitude_m + others) * 1.06,
            "{}: {} vs {top:?}",
            p.name,
            p.pp_m
        );
        assert!((p.pp_mil * M_PER_MIL - p.pp_m).abs() < 1e-15);
        assert!(
            p.settled && p.limit_cycle.reached,
            "{}: {:?}",
            p.name,
            p.limit_cycle
        );
    }
    assert!(s.limit_cycle_reached);
    let total: f64 = s.bearings.iter().map(|b| b.friction_power_mean_w).sum();
    assert!((total / s.total_friction_power_mean_w - 1.0).abs() < 1e-9);
    // The unbalance loads the bearings: more transmitted force than the balanced rotor's.
    let balanced = run(Study::Balanced, 0.05);
    for (b, c) in s.bearings.iter().zip(&balanced.summary.bearings) {
        assert!(b.max_force_n > c.max_force_n, "{b:?} vs {c:?}");
    }
}

#[test]
fn transient_cli_json_matches_the_table_and_writes_csv_and_plot() {
    let dir = std::env::temp_dir().join(format!("turborotor-study-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, csv) = (dir.join("t.svg"), dir.join("t.csv"));
    let args = [
        "transient",
        "--duration",
        "0.03s",
        "--speed",
        "100000rpm",
        "--study",
        "baseline",
    ];
    let mut with_json: Vec<&str> = args.to_vec();
    let (svg_s, csv_s) = (svg.to_str().unwrap(), csv.to_str().unwrap());
    with_json.extend(["--json", "--plot", svg_s, "--csv", csv_s]);
    let (code, out, err) = turborotor(&with_json);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).expect("JSON on stdout");
    assert_eq!(j["study"], "baseline");
    assert_eq!(j["start"], "centred");
    let probes = j["probes"].as_array().unwrap();
    assert_eq!(probes.len(), 5);
    for p in probes {
        for key in [
            "pp_mil",
            "pp_m",
            "x_pp_mil",
            "y_pp_mil",
            "settle_time_s",
            "settle_revolutions",
        ] {
            assert!(p[key].is_number(), "{key} in {p}");
        }
        let (mil, m) = (p["pp_mil"].as_f64().unwrap(), p["pp_m"].as_f64().unwrap());
        assert!((mil * 25.4e-6 - m).abs() < 1e-12 * m.max(1e-9));
        for l in p["dominant_frequencies"].as_array().unwrap() {
            let d = l["direction"].as_str().unwrap();
            let f = l["frequency_hz"].as_f64().unwrap();
            assert!(
                (d == "forward") == (f > 0.0) && (d == "backward") == (f < 0.0),
                "{l}"
            );
            assert!((l["frequency_cpm"].as_f64().unwrap() - 60.0 * f).abs() < 1e-9 * f.abs());
        }
    }
    for b in j["bearings"].as_array().unwrap() {
        for key in [
            "ring_speed_ratio_mean",
            "max_force_n",
            "max_force_lbf",
            "friction_power_mean_w",
        ] {
            assert!(b[key].is_number(), "{key} in {b}");
        }
    }
    assert!(j["total_friction_power_mean_w"].is_number() && j["dominant_frequencies"].is_array());
    // The table prints the same numbers.
    let (code, text, _) = turborotor(&args);
    assert_eq!(code, 0);
    for p in probes {
        let name = p["name"].as_str().unwrap();
        let row = text
            .lines()
            .find(|l| l.starts_with(name))
            .expect("probe row");
        assert!(
            row.contains(&format!("{:.3}", p["pp_mil"].as_f64().unwrap())),
            "{row}"
        );
    }
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.starts_with("<svg") && svg_text.matches("Orbit at").count() == 5);
    let csv_text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = csv_text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("time_s,speed_rpm,compressor_nut.x_m"));
    assert_eq!(lines.count(), 3001, "0.03 s at 10 us plus t = 0");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn runup_json_has_a_1x_line_per_block() {
    let (code, out, err) = turborotor(&[
        "runup",
        "--speeds",
        "60000rpm:100000rpm:3",
        "--duration",
        "0.06s",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    let blocks = j["blocks"].as_array().unwrap();
    assert_eq!(blocks.len(), 3);
    for (b, rpm) in blocks.iter().zip([60000.0, 80000.0, 100000.0]) {
        assert!((b["speed_rpm"].as_f64().unwrap() - rpm).abs() < 1e-6);
        let sync = &b["synchronous"];
        assert!((sync["order"].as_f64().unwrap() - 1.0).abs() < 0.01, "{b}");
        assert_eq!(sync["direction"], "forward");
    }
    assert_eq!(j["profile"], "stepped");
}

/// On one continuous ramp each block still shows its 1x line at the block's mean speed (the
/// line is smeared over the speed change inside the block, 1/4 of a block step here).
#[test]
fn runup_on_a_ramp_tracks_1x_at_the_block_mean_speed() {
    let (code, out, err) = turborotor(&[
        "runup",
        "--speeds",
        "60000rpm:100000rpm:3",
        "--duration",
        "0.06s",
        "--profile",
        "ramp",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["profile"], "ramp");
    let blocks = j["blocks"].as_array().unwrap();
    assert_eq!(blocks.len(), 3);
    let mut last = 0.0;
    for b in blocks {
        let rpm = b["speed_rpm"].as_f64().unwrap();
        assert!(rpm > last && (60000.0..=100000.0).contains(&rpm), "{b}");
        last = rpm;
        let sync = &b["synchronous"];
        assert!((sync["order"].as_f64().unwrap() - 1.0).abs() < 0.02, "{b}");
        assert_eq!(sync["direction"], "forward");
    }
    expect_usage_error(
        &["runup", "--profile", "jump"],
        &["'--profile <PROFILE>'", "'jump'", "stepped or ramp"],
    );
}

#[test]
fn bad_transient_and_runup_input_names_option_value_and_range() {
    expect_usage_error(
        &["transient", "--duration", "10s"],
        &["'--duration <TIME>'", "'10s'", "from 1 ms to 5 s"],
    );
    expect_usage_error(
        &["transient", "--duration", "0.1"],
        &["'--duration <TIME>'", "unit"],
    );
    expect_usage_error(
        &["transient", "--duration", "2ms"],
        &["'--duration <TIME>'", "'2ms'", "at least 24"],
    );
    expect_usage_error(
        &["transient", "--speed", "0rpm"],
        &["'--speed <SPEED>'", "'0rpm'", "greater than 0"],
    );
    expect_usage_error(
        &["transient", "--speed", "600000rpm"],
        &["'--speed <SPEED>'", "at most 477465 rpm"],
    );
    expect_usage_error(
        &["transient", "--sample", "100us"],
        &["'--sample <TIME>'", "'100us'", "8 samples per revolution"],
    );
    expect_usage_error(
        &["transient", "--sample", "0.01us"],
        &["'--sample <TIME>'", "from 0.1 us to 1 ms"],
    );
    expect_usage_error(
        &["transient", "--study", "frozen"],
        &["'--study <NAME>'", "'frozen'", "baseline, clearance-3-6"],
    );
    expect_usage_error(
        &["transient", "--csv"],
        &["a value is required for '--csv <FILE>'"],
    );
    expect_usage_error(
        &["transient", "--start", "spinning"],
        &["'--start <POINT>'", "'spinning'", "centred or equilibrium"],
    );
    expect_usage_error(
        &["runup", "--speeds", "100000rpm:50000rpm:3"],
        &["'--speeds <START:STOP:BLOCKS>'", "greater than the start"],
    );
    expect_usage_error(
        &["runup", "--speeds", "0rpm:50000rpm:3"],
        &["'--speeds <START:STOP:BLOCKS>'", "above 0"],
    );
    expect_usage_error(
        &["runup", "--speeds", "10000rpm:50000rpm:500"],
        &["'--speeds <START:STOP:BLOCKS>'", "2 to 200"],
    );
    expect_usage_error(
        &["runup", "--duration", "20ms"],
        &[
            "'--duration <TIME>'",
            "'20ms'",
            "analysed revolutions per block",
        ],
    );
    // A model that does not suit the paper's studies is a model error (exit 2), named.
    let dir = std::env::temp_dir().join(format!("turborotor-study-model-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/resources/reference-turbo.toml"
    ))
    .unwrap();
    let cut = text
        .find("[[bearing]]\nname = \"turbine_bearing\"")
        .unwrap();
    let one_bearing =
        format!("{}", &text[..cut]) + &text[text.find("# Two-plane unbalance").unwrap()..];
    let path = dir.join("one.toml");
    std::fs::write(&path, one_bearing).unwrap();
    expect_usage_error(
        &[
            "transient",
            "--model",
            path.to_str().unwrap(),
            "--study",
            "baseline",
        ],
        &["study 'baseline'", "two floating-bush"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Started from the static equilibrium instead of the centred rotor, the baseline settles on the
/// same unbalance orbit (the start only shortens the transient), and the JSON says where it began.
#[test]
fn equilibrium_start_settles_on_the_same_orbit() {
    let centred = run_from(Study::Baseline, 0.1, StartPoint::Centred);
    let placed = run_from(Study::Baseline, 0.1, StartPoint::StaticEquilibrium);
    for (a, b) in centred.summary.probes.iter().zip(&placed.summary.probes) {
        let d = (a.pp_m / b.pp_m - 1.0).abs();
        assert!(d < 0.02, "{}: pp {} vs {} m", a.name, a.pp_m, b.pp_m);
    }
    let (code, out, err) = turborotor(&[
        "transient",
        "--duration",
        "0.02s",
        "--start",
        "equilibrium",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["start"], "static-equilibrium");
}

/// The seized compressor bush: without a housing the overhung compressor end whirls without
/// bound (a linear instability the films at the journals cannot limit); with the reference
/// model's wheel-tip rubs the wheel orbit stays within the clearance (plus 5 %: the penalty
/// penetration and the analysis of a bouncing orbit), and the rub reports its contact.
#[test]
fn seized_compressor_whirl_is_bounded_by_the_wheel_rub() {
    let with_rub = Study::SeizedCompressor.apply(&reference_model()).unwrap();
    let mut no_rub = with_rub.clone();
    no_rub.rubs.clear();
    let settings = RunSettings {
        speed: 100_000.0 * RPM,
        duration: 0.05,
        sample: 1e-5,
        sim: SimSettings::default(),
        analysis: Default::default(),
        start: StartPoint::Centred,
    };
    let clearance = with_rub.rubs[0].clearance;
    let wheel = |run: &turborotor::study::TransientRun| {
        let i = run
            .summary
            .probes
            .iter()
            .position(|p| p.name == "compressor_wheel")
            .unwrap();
        run.summary.probes[i].pp_m / 2.0
    };
    let free = run_constant_speed(&no_rub, &settings).unwrap();
    let rubbing = run_constant_speed(&with_rub, &settings).unwrap();
    assert!(
        wheel(&free) > 2.0 * clearance,
        "free wheel radius {} m",
        wheel(&free)
    );
    let r = &rubbing.summary.rubs[0];
    assert!(r.contact_fraction > 0.0 && r.max_force_n > 0.0, "{r:?}");
    // Within the clearance plus a few percent: the penetration, and the orbit analysis of a
    // bouncing contact. (Rubbing is sensitive to rounding: light continuous contact and
    // intermittent bouncing both occur, depending on the last bits of the start-up.)
    assert!(
        wheel(&rubbing) < 1.05 * clearance,
        "wheel radius {} m vs clearance {clearance} m, penetration {} m",
        wheel(&rubbing),
        r.max_penetration_m
    );
    assert!(r.max_penetration_m < 0.05 * clearance, "{r:?}");
}

/// Without --study the model file runs as written: its own clearances and unbalances are
/// simulated and named in the JSON; --study baseline swaps in the preset's.
#[test]
fn transient_runs_the_model_file_as_written_unless_a_preset_is_asked_for() {
    let dir = std::env::temp_dir().join(format!("turborotor-as-given-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/resources/reference-turbo.toml"
    ))
    .unwrap()
    .replace(
        "inner_clearance_diametral = \"2.0 mil\"",
        "inner_clearance_diametral = \"2.5 mil\"",
    )
    .replace("magnitude = \"0.005 oz*in\"", "magnitude = \"0.003 oz*in\"");
    let path = dir.join("own.toml");
    std::fs::write(&path, text).unwrap();
    let model = path.to_str().unwrap();
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "transient",
            "--model",
            model,
            "--duration",
            "0.015s",
            "--json",
        ];
        args.extend_from_slice(extra);
        let (code, out, err) = turborotor(&args);
        assert_eq!(code, 0, "{err}");
        assert!(err.is_empty(), "no progress bar without a terminal: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let as_given = run(&[]);
    assert!(as_given["study"].is_null());
    let preset = run(&["--study", "baseline"]);
    assert_eq!(preset["study"], "baseline");
    for (j, inner_mil, oz_in) in [(&as_given, 2.5, 0.003), (&preset, 2.0, 0.005)] {
        let s = &j["simulated"];
        for b in s["bearings"].as_array().unwrap() {
            let d = b["inner_diametral_clearance_mil"].as_f64().unwrap();
            assert!((d - inner_mil).abs() < 1e-9, "{b}");
        }
        let u = s["unbalances"].as_array().unwrap();
        assert_eq!(u.len(), 2);
        for u in u {
            assert!(
                (u["magnitude_oz_in"].as_f64().unwrap() / oz_in - 1.0).abs() < 1e-6,
                "{u}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The default stepping on a seized bush with a rubbing wheel against a converged run (Rosenbrock
/// 4(3) at rtol 1e-5, ten times tighter than the default there): the same contact regime (the
/// wheel rubs all the time after the start-up), peak rub force and bearing friction within 2 %,
/// nut p-p within 3 %. Looser stepping (rtol 3e-4) lands in an intermittent-contact regime with a
/// tenfold peak force, which this would catch.
#[test]
fn seized_compressor_rub_at_the_default_settings_matches_a_converged_run() {
    let model = Study::SeizedCompressor.apply(&reference_model()).unwrap();
    let run_with = |sim: SimSettings| {
        run_constant_speed(
            &model,
            &RunSettings {
                speed: 100_000.0 * RPM,
                duration: 0.2,
                sample: 1e-5,
                sim,
                analysis: Default::default(),
                start: StartPoint::Centred,
            },
        )
        .unwrap()
        .summary
    };
    let default = run_with(SimSettings::default());
    let converged = run_with(SimSettings {
        solver: turborotor::transient::SolverKind::Rosenbrock4,
        relative_tolerance: 1e-5,
        ..SimSettings::default()
    });
    let (d, c) = (&default.rubs[0], &converged.rubs[0]);
    assert!(c.contact_fraction > 0.9, "converged {c:?}");
    assert!(
        (d.contact_fraction - c.contact_fraction).abs() < 0.05,
        "{d:?} vs {c:?}"
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(rel(d.max_force_n, c.max_force_n) < 0.02, "{d:?} vs {c:?}");
    let friction = rel(
        default.total_friction_power_mean_w,
        converged.total_friction_power_mean_w,
    );
    assert!(friction < 0.02, "bearing friction {friction}");
    let pp = rel(default.probes[0].pp_m, converged.probes[0].pp_m);
    assert!(pp < 0.03, "nut p-p {pp}");
}
