//! Loads the packaged FMU with an independent importer, the `fmi` crate (FMI 2.0 import side),
//! and runs a short co-simulation: instantiate as Co-Simulation, initialize, step, read outputs.
//! Run `cargo run --release --features packager --bin package-fmu` first (scripts/test.sh does).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::Causality;
use fmi::traits::FmiImport;
use std::path::PathBuf;

fn fmu_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/TurboRotor.fmu")
}

#[test]
fn fmi_crate_imports_and_steps_the_fmu() {
    let path = fmu_path();
    assert!(
        path.exists(),
        "{} is missing: run `cargo run --release --features packager --bin package-fmu` first (scripts/test.sh does it before cargo test)",
        path.display()
    );
    let import: Fmi2Import = fmi::import::from_path(&path).expect("the fmi crate reads the FMU");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, turborotor::fmi::model_description::guid());
    let cs = md.co_simulation.as_ref().expect("a Co-Simulation FMU");
    assert_eq!(
        cs.can_interpolate_inputs,
        Some(true),
        "fmi2SetRealInputDerivatives is provided"
    );

    let outputs: Vec<(String, u32)> = md
        .get_model_variables()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    assert_eq!(
        outputs.len(),
        55,
        "10 probe + 15 running p-p + 20 bearing + total friction + 4 whirl outputs + shaft angle, running speed, acceleration, net torque, rub torque"
    );
    let output_vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    let speed_vr = md
        .get_model_variables()
        .find(|v| v.name == "shaft.speed")
        .expect("shaft.speed is declared")
        .value_reference;

    let mut instance = import
        .instantiate_cs("fmi-crate-test", false, true)
        .expect("fmi2Instantiate succeeds");
    assert_eq!(Common::get_version(&instance), "2.0");
    Common::setup_experiment(&mut instance, Some(1e-6), 0.0, Some(1e-3)).expect("setup");
    Common::enter_initialization_mode(&mut instance).expect("enter init");
    Common::set_real(&mut instance, &[speed_vr], &[9000.0]).expect("set shaft speed");
    Common::exit_initialization_mode(&mut instance).expect("exit init");

    let h = 2.5e-4;
    let mut values = vec![f64::NAN; output_vrs.len()];
    for k in 0..4 {
        let t = k as f64 * h;
        instance
            .do_step(t, h, true)
            .unwrap_or_else(|e| panic!("fmi2DoStep at t = {t}: {e:?}"));
        Common::get_real(&mut instance, &output_vrs, &mut values).expect("get outputs");
        for ((name, _), v) in outputs.iter().zip(&values) {
            assert!(v.is_finite(), "{name} = {v} at t = {}", t + h);
        }
    }
    // The rotor angle integrates the held speed: 9000 rad/s over 1 ms.
    let angle = outputs
        .iter()
        .position(|(name, _)| name == "shaft.angle")
        .expect("shaft.angle is an output");
    assert!((values[angle] - 9.0).abs() < 1e-11, "{}", values[angle]);
    let running = outputs
        .iter()
        .position(|(name, _)| name == "shaft.running_speed")
        .expect("shaft.running_speed is an output");
    assert_eq!(
        values[running], 9000.0,
        "the prescribed speed runs the rotor"
    );
    let mut speed = [0.0];
    Common::get_real(&mut instance, &[speed_vr], &mut speed).expect("get input");
    assert_eq!(speed[0], 9000.0);
    assert!((instance.last_successful_time().expect("status") - 1e-3).abs() < 1e-15);
    // The step past stopTime is refused.
    assert!(instance.do_step(1e-3, h, true).is_err());
    Common::terminate(&mut instance).ok();
}
