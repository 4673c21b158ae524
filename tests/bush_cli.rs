//! `eigen`, `campbell`, `stability-map` and `equilibrium` on the default floating-bush turbocharger,
//! and the bearing overrides of the clearance and seized-bush studies.

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::{expect_usage_error, turborotor};

use serde_json::Value;

fn json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.push("--json");
    let (code, out, err) = turborotor(&all);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("valid JSON")
}

const MIL: f64 = 25.4e-6;

#[test]
fn eigen_on_the_floating_bush_turbo_reports_wheel_phase_and_the_equilibrium() {
    let v = json(&["eigen", "--speed", "100000rpm", "--modes", "8"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    let mut conical = 0;
    for m in modes {
        let w = &m["wheels"];
        let motion = w["motion"].as_str().unwrap();
        assert!(motion == "in_phase" || motion == "out_of_phase");
        assert_eq!(w["conical"].as_bool().unwrap(), motion == "out_of_phase");
        let phase = w["relative_phase_deg"].as_f64().unwrap().abs();
        assert_eq!(phase > 90.0, motion == "out_of_phase", "{m}");
        conical += usize::from(motion == "out_of_phase");
        // The reported figures obey the eigen conventions (physics.md F) among themselves:
        // log dec = -2 pi sigma / omega_d, damping ratio = -sigma / |lambda|.
        let (sigma, wd) = (
            m["real_part_per_s"].as_f64().unwrap(),
            m["whirl_rad_s"].as_f64().unwrap(),
        );
        let log_dec = m["log_dec"].as_f64().unwrap();
        assert!(
            (log_dec + 2.0 * std::f64::consts::PI * sigma / wd).abs()
                < 1e-12 * log_dec.abs().max(1.0)
        );
        let zeta = m["damping_ratio"].as_f64().unwrap();
        assert!((zeta + sigma / sigma.hypot(wd)).abs() < 1e-12);
    }
    // The README's eigen table, to half a unit in its printed digits (whirl cpm, log dec).
    for (i, cpm, log_dec) in [
        (1, 9510.0, -1.0332),
        (2, 10119.0, -0.3414),
        (3, 12925.0, 0.3850),
        (5, 16652.0, -1.8892),
    ] {
        let m = &modes[i];
        assert!((m["whirl_cpm"].as_f64().unwrap() - cpm).abs() <= 0.5, "{m}");
        assert!(
            (m["log_dec"].as_f64().unwrap() - log_dec).abs() <= 5e-5,
            "{m}"
        );
    }
    assert!(
        conical > 0,
        "the turbo has conical modes among its lowest eight"
    );
    // At least one forward mode is unstable at 100,000 rpm: the floating-bush turbo is linearly
    // unstable and runs in a limit cycle.
    assert!(modes
        .iter()
        .any(|m| m["direction"] == "forward" && !m["stable"].as_bool().unwrap()));
    let eq = &v["equilibrium"];
    for b in ["compressor_bearing", "turbine_bearing"] {
        assert!((eq[b]["ring_speed_ratio"].as_f64().unwrap() - 0.2).abs() < 1e-12);
        let ei = eq[b]["inner_eccentricity"].as_f64().unwrap();
        assert!(ei > 0.0 && ei < 0.5, "{b}: {ei}");
    }
}

#[test]
fn equilibrium_reflects_diametral_clearance_overrides_and_seized_bushes() {
    let base = json(&["equilibrium", "--speed", "100000rpm"]);
    let study = json(&[
        "equilibrium",
        "--speed",
        "100000rpm",
        "--inner-clearance",
        "3mil",
        "--outer-clearance",
        "turbine_bearing=6mil",
    ]);
    for (v, ci, co_turbine) in [(&base, 1.0, 2.0), (&study, 1.5, 3.0)] {
        let bearings = v["bearings"].as_array().unwrap();
        for b in bearings {
            let inner = &b["inner"];
            let e = inner["eccentricity_ratio"].as_f64().unwrap();
            let h = inner["min_film_thickness"].as_f64().unwrap();
            // h_min = C (1 - eps) with the RADIAL clearance = diametral / 2.
            assert!((h / (1.0 - e) - ci * MIL).abs() < 1e-9 * MIL, "{b}");
            if b["name"] == "turbine_bearing" {
                let outer = &b["outer"];
                let e = outer["eccentricity_ratio"].as_f64().unwrap();
                let h = outer["min_film_thickness"].as_f64().unwrap();
                assert!((h / (1.0 - e) - co_turbine * MIL).abs() < 1e-9 * MIL);
            }
        }
    }
    let seized = json(&["equilibrium", "--seize", "turbine_bearing"]);
    let kinds: Vec<&str> = seized["bearings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["floating_bush", "seized_bush"]);
    assert!(seized["bearings"][1]["outer"].is_null());
}

#[test]
fn stability_map_and_campbell_run_on_the_default_model() {
    let v = json(&[
        "stability-map",
        "--speeds",
        "20000rpm:120000rpm:6",
        "--modes",
        "6",
    ]);
    // The points' figures against full-order eigenvalues: tests/eigen_table.rs.
    assert_eq!(v["points"].as_array().unwrap().len(), 6);
    // Unstable from the first speed: the onset is reported as the sweep's first speed.
    assert_eq!(v["onset_speed_rpm"].as_f64().unwrap(), 20000.0);
    let c = json(&[
        "campbell",
        "--speeds",
        "20000rpm:120000rpm:3",
        "--modes",
        "4",
    ]);
    assert_eq!(c["points"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_overrides_and_speeds_name_the_option_and_the_range() {
    expect_usage_error(
        &["eigen", "--inner-clearance", "3"],
        &["--inner-clearance", "unit"],
    );
    expect_usage_error(
        &["eigen", "--inner-clearance", "-3mil"],
        &["--inner-clearance", "greater than 0"],
    );
    expect_usage_error(
        &["eigen", "--outer-clearance", "1in"],
        &["--outer-clearance", "below 10 mm"],
    );
    expect_usage_error(
        &["equilibrium", "--outer-clearance", "pump_bearing=6mil"],
        &["pump_bearing", "compressor_bearing, turbine_bearing"],
    );
    expect_usage_error(
        &["stability-map", "--seize", "compressor"],
        &["--seize", "compressor_bearing"],
    );
    expect_usage_error(
        &["eigen", "--ring-speed", "1.5"],
        &["--ring-speed", "0 < r <= 1"],
    );
    expect_usage_error(
        &["eigen", "--speed", "0rpm"],
        &["--speed", "greater than 0"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "0rpm:100000rpm:5"],
        &["--speeds", "greater than 0"],
    );
    expect_usage_error(&["equilibrium", "--speed", "0rpm"], &["--speed"]);
}

/// The commands that build a bearing model, each with quick settings.
const MODEL_COMMANDS: [(&str, &[&str]); 7] = [
    ("eigen", &["--modes", "2"]),
    (
        "campbell",
        &["--speeds", "60000rpm:100000rpm:2", "--modes", "2"],
    ),
    (
        "stability-map",
        &["--speeds", "60000rpm:100000rpm:2", "--modes", "2"],
    ),
    ("equilibrium", &[]),
    ("transient", &["--duration", "0.015s"]),
    (
        "runup",
        &["--speeds", "80000rpm:100000rpm:2", "--duration", "0.016s"],
    ),
    (
        "unbalance-response",
        &["--speeds", "60000rpm:100000rpm:2", "--linear", "off"],
    ),
];

const OIL_MODEL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/models/reference-turbo-oil-temperature.toml"
);

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// Every override reaches every command: the JSON's `simulated` model shows each one applied, the
/// oil temperature through the model's Walther law.
#[test]
fn every_override_reaches_every_command() {
    let given = turborotor::model::load_model_file(std::path::Path::new(OIL_MODEL)).unwrap();
    let oil = given.oil.clone().unwrap();
    // 110 degC supply = 20 K above the nominal 90 degC: every film keeps its rise over the supply.
    let film = |bearing: &str, inner: bool| -> f64 {
        let f = given
            .film_temperatures
            .iter()
            .find(|f| f.bearing == bearing)
            .unwrap();
        let t = if inner { f.inner } else { f.outer }.unwrap();
        oil.dynamic_viscosity(t + 20.0).unwrap()
    };
    let overrides = [
        "--model",
        OIL_MODEL,
        "--ring-speed",
        "torque-balance",
        "--inner-clearance",
        "3mil",
        "--outer-clearance",
        "turbine_bearing=6mil",
        "--seize",
        "compressor_bearing",
        "--unbalance-scale",
        "2",
        "--alford-scale",
        "0.5",
        "--oil-temperature",
        "110degC",
        "--viscosity-scale",
        "1.5",
    ];
    for (command, settings) in MODEL_COMMANDS {
        let mut args = vec![command];
        args.extend_from_slice(settings);
        args.extend_from_slice(&overrides);
        let v = json(&args);
        let s = &v["simulated"];
        let b = s["bearings"].as_array().unwrap();
        assert_eq!(b.len(), 2, "{command}");
        assert_eq!(b[0]["seized"], true, "{command}");
        assert_eq!(b[1]["seized"], false, "{command}");
        assert_eq!(b[1]["ring_speed"], "torque_balance", "{command}");
        for (bearing, outer_mil) in [(&b[0], 4.0), (&b[1], 6.0)] {
            let f = |k: &str| bearing[k].as_f64().unwrap();
            assert!(
                close(f("inner_diametral_clearance_mil"), 3.0, 1e-9),
                "{command}"
            );
            assert!(
                close(f("outer_diametral_clearance_mil"), outer_mil, 1e-9),
                "{command}"
            );
            let name = bearing["name"].as_str().unwrap();
            assert!(
                close(f("inner_viscosity_pa_s"), 1.5 * film(name, true), 1e-12),
                "{command}"
            );
            assert!(
                close(f("outer_viscosity_pa_s"), 1.5 * film(name, false), 1e-12),
                "{command}"
            );
        }
        // The unbalance response applies (and reports) the unbalance scale itself.
        let scale = if command == "unbalance-response" {
            assert_eq!(v["unbalance_scale"].as_f64(), Some(2.0));
            1.0
        } else {
            2.0
        };
        for (u, m) in s["unbalances"]
            .as_array()
            .unwrap()
            .iter()
            .zip(&given.unbalances)
        {
            assert!(close(
                u["magnitude_kg_m"].as_f64().unwrap(),
                scale * m.magnitude,
                1e-12
            ));
        }
        for (a, m) in s["alford"].as_array().unwrap().iter().zip(&given.alford) {
            assert!(close(
                a["k_n_per_m"].as_f64().unwrap(),
                0.5 * m.law.k,
                1e-12
            ));
        }
    }
}

/// Without overrides every command analyses the model file as written.
#[test]
fn without_overrides_the_model_file_holds() {
    let given = turborotor::model::load_model_file(std::path::Path::new(OIL_MODEL)).unwrap();
    for (command, settings) in MODEL_COMMANDS {
        if command == "runup" || command == "transient" {
            continue; // the study tests cover these (study_cli.rs)
        }
        let mut args = vec![command, "--model", OIL_MODEL];
        args.extend_from_slice(settings);
        let v = json(&args);
        let b = v["simulated"]["bearings"].as_array().unwrap();
        for (j, m) in b.iter().zip(&given.bearings) {
            let turborotor::model::BearingKind::FloatingBush(fb) = &m.kind else {
                panic!()
            };
            assert_eq!(j["seized"], false);
            assert_eq!(j["ring_speed"]["ratio"].as_f64(), Some(0.2));
            assert_eq!(j["inner_clearance_m"].as_f64(), Some(fb.inner_clearance));
            assert_eq!(j["outer_viscosity_pa_s"].as_f64(), Some(fb.outer_viscosity));
        }
    }
}

/// Bad override values give the same clear error on every command (exit 2, nothing on stdout).
#[test]
fn bad_overrides_are_refused_alike_on_every_command() {
    let cases: [(&[&str], &[&str]); 11] = [
        (
            &["--ring-speed", "1.5"],
            &["'1.5'", "--ring-speed", "0 < r <= 1"],
        ),
        (&["--ring-speed", "fast"], &["'fast'", "torque-balance"]),
        (
            &["--inner-clearance", "3"],
            &["'3'", "--inner-clearance", "unit"],
        ),
        (
            &["--outer-clearance", "1in"],
            &["--outer-clearance", "below 10 mm"],
        ),
        (
            &["--inner-clearance", "pump_bearing=3mil"],
            &["pump_bearing", "compressor_bearing, turbine_bearing"],
        ),
        (
            &["--seize", "compressor"],
            &["--seize", "compressor_bearing"],
        ),
        (
            &["--unbalance-scale", "-1"],
            &["'-1'", "--unbalance-scale", "from 0 to 1000"],
        ),
        (
            &["--alford-scale", "2000"],
            &["'2000'", "--alford-scale", "from 0 to 1000"],
        ),
        (
            &["--oil-temperature", "500degC"],
            &["'500degC'", "--oil-temperature", "-50degC to 200degC"],
        ),
        (
            &["--oil-temperature", "90"],
            &["'90'", "--oil-temperature", "unit"],
        ),
        (
            &["--viscosity-scale", "0"],
            &["'0'", "--viscosity-scale", "from 0.01 to 100"],
        ),
    ];
    for (command, _) in MODEL_COMMANDS {
        for (args, fragments) in cases {
            let mut all = vec![command];
            all.extend_from_slice(args);
            expect_usage_error(&all, fragments);
        }
        // The reference model has no [oil]: the supply temperature cannot act, and says so.
        expect_usage_error(
            &[command, "--oil-temperature", "100degC"],
            &["--oil-temperature", "no [oil] section", "--viscosity-scale"],
        );
    }
}

#[test]
fn equilibrium_at_2000_rpm_carries_the_rotor_weight() {
    // The reference turbo's Alford coupling scales with speed squared: at 2,000 rpm it is
    // 4e-4 of its 100,000 rpm value and the journals carry the weight as statics says.
    let rotor = turborotor::fe::Rotor::assemble(&turborotor::model::reference_model()).unwrap();
    let n = rotor.n_stations();
    let weight = 9.80665
        * (0..n)
            .map(|s| {
                (0..n)
                    .map(|t| rotor.mass[(4 * s + 1, 4 * t + 1)])
                    .sum::<f64>()
            })
            .sum::<f64>();
    let v = json(&["equilibrium", "--speed", "2000rpm"]);
    let (mut sx, mut sy) = (0.0, 0.0);
    for b in v["bearings"].as_array().unwrap() {
        sx += b["load"][0].as_f64().unwrap();
        sy += b["load"][1].as_f64().unwrap();
    }
    assert!(
        (sy + weight).abs() < 1e-3 * weight,
        "loads {sy} N, weight {weight} N"
    );
    assert!(sx.abs() < 1e-3 * weight, "sideways {sx} N");
}
