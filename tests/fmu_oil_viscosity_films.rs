//! The FMU's `oil.supply_temperature` on films given by a viscosity in a model file that has an
//! `[oil]`: such a film's viscosity is scaled by mu(supply) / mu(90 degC) of the model's oil, while
//! a film given by a temperature runs at that temperature plus the supply's change
//! (`turborotor::transient::OilLaw`).
//!
//! The FMU's `Instance`, driven from Rust like a master (50 us communication steps at 100,000
//! rpm), with the supply 30 K above 90 degC, against a library `Simulator` of the same model file
//! without its oil and with every film viscosity written as the law gives it, computed here from
//! the model's oil (`Oil::dynamic_viscosity`): every probe position, every bearing output and the
//! total friction power at every communication point: bit for bit where every film is given by a
//! viscosity (the FMU and the library multiply the same viscosity by the same ratio, 0.5337 for
//! this oil), within 1e-12 with the turbine's films given by temperatures in the same file (they
//! agree bit for bit too). The same comparison at the nominal supply, against the model as
//! written, shows that the two paths are the same integration (bit for bit).

use std::f64::consts::PI;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use turborotor::fmi::instance::{apply_parameters, bearing_layout, Instance, Parameters};
use turborotor::fmi::logging::Logger;
use turborotor::fmi::variables::{BaseType, BearingQuantity, BearingSlot, Binding, VARIABLES};
use turborotor::model::{load_model_file, BearingKind, RotorModel};
use turborotor::transient::{SimOutputs, SimSettings, Simulator, NOMINAL_SUPPLY_TEMPERATURE};

const SPEED: f64 = 100_000.0 * PI / 30.0;
const H: f64 = 5e-5;
const STEPS: usize = 600;
/// The supply 30 K above the nominal 90 degC.
const RISE: f64 = 30.0;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The FMU's default model (`resources/reference-turbo.toml`, every film given by a viscosity)
/// with the `[oil]` of `examples/models/reference-turbo-oil-temperature.toml` appended; with
/// `turbine_temperatures`, the turbine bearing's films given by those temperatures instead.
fn model_text(turbine_temperatures: Option<(&str, &str)>) -> String {
    let reference = std::fs::read_to_string(repo().join("resources/reference-turbo.toml")).unwrap();
    let oil_model = std::fs::read_to_string(
        repo().join("examples/models/reference-turbo-oil-temperature.toml"),
    )
    .unwrap();
    let oil: String = oil_model
        .lines()
        .skip_while(|l| *l != "[oil]")
        .take_while(|l| !l.trim().is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(
        oil.contains("viscosity_1") && oil.contains("temperature_2"),
        "{oil}"
    );
    assert!(!reference.contains("[oil]"));
    let mut text = reference;
    if let Some((inner, outer)) = turbine_temperatures {
        let turbine = text
            .find("name = \"turbine_bearing\"")
            .expect("turbine bearing");
        let (head, tail) = text.split_at(turbine);
        let mut tail = tail.to_string();
        for (film, t) in [("inner", inner), ("outer", outer)] {
            let start = tail
                .find(&format!("{film}_viscosity = "))
                .unwrap_or_else(|| panic!("turbine {film}_viscosity"));
            let end = start + tail[start..].find('\n').unwrap();
            tail.replace_range(start..end, &format!("{film}_temperature = \"{t}\""));
        }
        text = format!("{head}{tail}");
    }
    format!("{text}\n{oil}")
}

fn write_model(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("turborotor-oil-films-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name && v.base_type == BaseType::Real)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// The FMU's outputs compared: every probe coordinate, every bearing quantity, total friction.
fn compared() -> Vec<(&'static str, u32, Binding)> {
    VARIABLES
        .iter()
        .filter(|v| {
            v.base_type == BaseType::Real
                && matches!(
                    v.binding,
                    Binding::Probe { .. } | Binding::Bearing(..) | Binding::TotalFrictionPower
                )
        })
        .map(|v| (v.name, v.value_reference, v.binding))
        .collect()
}

/// The FMU with `model` and the supply at `supply` [K]: the compared outputs after every step.
fn fmu_run(model: &Path, supply: f64) -> Vec<Vec<f64>> {
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        CString::new("oil").unwrap(),
        false,
    );
    let mut fmu = Instance::new(logger, Ok(repo().join("resources"))).unwrap();
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    fmu.set_string(&[vr_string("model_file")], &[model.display().to_string()])
        .unwrap();
    fmu.set_real(
        &[vr("shaft.speed"), vr("oil.supply_temperature")],
        &[SPEED, supply],
    )
    .unwrap();
    fmu.exit_initialization_mode().unwrap();
    let vrs: Vec<u32> = compared().iter().map(|c| c.1).collect();
    (0..STEPS)
        .map(|k| {
            fmu.do_step(k as f64 * H, H).unwrap();
            let mut values = vec![0.0; vrs.len()];
            fmu.get_real(&vrs, &mut values).unwrap();
            values
        })
        .collect()
}

fn vr_string(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name && v.base_type == BaseType::String)
        .unwrap_or_else(|| panic!("no string variable {name}"))
        .value_reference
}

/// The value of an FMU output `binding` in the library's outputs.
fn library_value(o: &SimOutputs, index: [usize; 2], binding: Binding) -> f64 {
    match binding {
        Binding::Probe { index, vertical } => {
            let p = &o.probes[index];
            if vertical {
                p.y
            } else {
                p.x
            }
        }
        Binding::Bearing(slot, q) => {
            let b = &o.bearings[index[match slot {
                BearingSlot::Compressor => 0,
                BearingSlot::Turbine => 1,
            }]];
            match q {
                BearingQuantity::RingSpeed => b.ring_speed,
                BearingQuantity::RingSpeedRatio => b.ring_speed_ratio,
                BearingQuantity::InnerEccentricity => b.inner_eccentricity,
                BearingQuantity::OuterEccentricity => b.outer_eccentricity,
                BearingQuantity::InnerMinFilm => b.inner_min_film,
                BearingQuantity::OuterMinFilm => b.outer_min_film,
                BearingQuantity::ForceX => b.force_x,
                BearingQuantity::ForceY => b.force_y,
                BearingQuantity::FrictionPower => b.friction_power,
                BearingQuantity::FrictionTorque => b.friction_torque,
            }
        }
        Binding::TotalFrictionPower => o.total_friction_power,
        other => unreachable!("{other:?} is not compared"),
    }
}

/// The library run of `model` (the FMU's parameters at their start values applied, its solver
/// settings) with plain `advance_to` at every communication point.
fn library_run(model: &RotorModel) -> Vec<Vec<f64>> {
    let layout = bearing_layout(model).unwrap();
    let p = Parameters::default();
    let model = apply_parameters(model, layout, &p).unwrap();
    let settings = SimSettings {
        gravity: p.gravity,
        relative_tolerance: p.relative_tolerance,
        ..SimSettings::default()
    };
    let mut sim = Simulator::new(&model, &settings, 0.0).unwrap();
    sim.set_shaft_speed(SPEED).unwrap();
    let bindings: Vec<Binding> = compared().iter().map(|c| c.2).collect();
    (0..STEPS)
        .map(|k| {
            // The FMU's communication points: the current one plus the step.
            sim.advance_to(k as f64 * H + H).unwrap();
            let o = sim.outputs();
            bindings
                .iter()
                .map(|&b| library_value(o, layout.index, b))
                .collect()
        })
        .collect()
}

/// Largest relative difference between two runs over every output and step, and where.
fn worst(a: &[Vec<f64>], b: &[Vec<f64>]) -> (f64, String) {
    let names = compared();
    let mut w = (0.0, String::new());
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        for ((x, y), c) in ra.iter().zip(rb).zip(&names) {
            let d = if x == y {
                0.0
            } else {
                (x - y).abs() / x.abs().max(y.abs())
            };
            if d > w.0 || !d.is_finite() {
                w = (d, format!("{} at step {}: {x} vs {y}", c.0, k + 1));
            }
        }
    }
    w
}

/// The model as written, without its oil: every film at its file viscosity, no oil law.
fn without_oil(model: &RotorModel) -> RotorModel {
    let mut m = model.clone();
    m.oil = None;
    m.film_temperatures.clear();
    m
}

/// The films as the oil law sets them at `supply`: a film given by a viscosity scaled by
/// mu(supply) / mu(90 degC), a film given by a temperature T at mu(T + supply - 90 degC); the oil
/// removed. Also returns the viscosity films' scale.
fn films_at_supply(model: &RotorModel, supply: f64) -> (RotorModel, f64) {
    let oil = model.oil.as_ref().expect("the model has an [oil]");
    let mu = |t: f64| oil.dynamic_viscosity(t).unwrap();
    let ratio = mu(supply) / mu(NOMINAL_SUPPLY_TEMPERATURE);
    let rise = supply - NOMINAL_SUPPLY_TEMPERATURE;
    let mut m = without_oil(model);
    for b in &mut m.bearings {
        let temperatures = model.film_temperatures.iter().find(|f| f.bearing == b.name);
        let BearingKind::FloatingBush(fb) = &mut b.kind else {
            panic!("{}: the FMU's bearings are floating bushes", b.name)
        };
        let by_temperature = |k: usize| temperatures.and_then(|f| [f.inner, f.outer][k]);
        for (k, viscosity) in [&mut fb.inner_viscosity, &mut fb.outer_viscosity]
            .into_iter()
            .enumerate()
        {
            *viscosity = match by_temperature(k) {
                Some(t) => mu(t + rise),
                None => *viscosity * ratio,
            };
        }
    }
    (m, ratio)
}

/// Runs the comparison on the model `text`; returns the largest relative difference between the
/// FMU at the hotter supply and the library with the films at that supply.
fn check(name: &str, text: &str, viscosity_films: usize) -> f64 {
    let path = write_model(name, text);
    let model = load_model_file(&path).unwrap();
    let given_by_temperature: usize = model
        .film_temperatures
        .iter()
        .map(|f| f.inner.is_some() as usize + f.outer.is_some() as usize)
        .sum();
    assert_eq!(4 - given_by_temperature, viscosity_films, "{name}");
    let supply = NOMINAL_SUPPLY_TEMPERATURE + RISE;

    // Control: at the nominal supply the FMU is the library run of the model as written.
    let nominal = fmu_run(&path, NOMINAL_SUPPLY_TEMPERATURE);
    let (d, at) = worst(&nominal, &library_run(&without_oil(&model)));
    assert!(
        d == 0.0,
        "{name}: nominal supply, FMU vs library: {d:e} ({at})"
    );

    let hot = fmu_run(&path, supply);
    let (scaled, ratio) = films_at_supply(&model, supply);
    // Not vacuous: 30 K hotter oil is much thinner, and the run differs from the nominal one.
    assert!(
        ratio > 0.4 && ratio < 0.7,
        "{name}: mu(120 degC) / mu(90 degC) = {ratio}"
    );
    let f = compared()
        .iter()
        .position(|c| c.0 == "total_friction_power")
        .unwrap();
    assert!(
        hot[STEPS - 1][f] < 0.9 * nominal[STEPS - 1][f],
        "{name}: friction {} W hot vs {} W nominal",
        hot[STEPS - 1][f],
        nominal[STEPS - 1][f]
    );
    let (d, at) = worst(&hot, &library_run(&scaled));
    println!(
        "{name}: viscosity films scaled by {ratio:.6}; FMU vs library, largest relative difference {d:e} ({at})"
    );
    assert!(d <= 1e-12, "{name}: FMU vs library: {d:e} ({at})");
    std::fs::remove_file(&path).ok();
    d
}

/// Every film given by a viscosity: each scales by mu(120 degC) / mu(90 degC).
#[test]
fn supply_temperature_scales_films_given_by_a_viscosity_by_the_oils_viscosity_ratio() {
    let d = check("viscosities.toml", &model_text(None), 4);
    // Same products, same integration: bit for bit.
    assert_eq!(d, 0.0);
}

/// The compressor bearing's films given by viscosities, the turbine bearing's by temperatures in
/// the same file: each film follows its own law.
#[test]
fn viscosity_and_temperature_films_in_one_model_each_follow_their_law() {
    check("mixed.toml", &model_text(Some(("150 degC", "120 degC"))), 2);
}
