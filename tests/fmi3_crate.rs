//! Loads the packaged FMI 3.0 FMU with an independent importer, the `fmi` crate (FMI 3.0 import
//! side, which binds every function the standard's headers declare), and runs a short
//! co-simulation: instantiate as Co-Simulation, initialize, step, read outputs. (The
//! crate's importer does not offer the FMU-state functions; fmu-tests/test_fmi3.py covers them.) Run `cargo run --release --features packager --bin package-fmu` first (scripts/test.sh
//! does).

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::{AbstractVariableTrait, Causality};
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use std::path::PathBuf;

fn fmu_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/TurboRotor-fmi3.fmu")
}

/// A copy of the FMU whose description the fmi crate's parser accepts. fmi-schema 0.8 refuses
/// attributes it does not know, and it does not know some the FMI 3.0 schema defines: `unit` and
/// `displayUnit` of Float64 variables and of Float64Type (fmi3Variable.xsd, fmi3Type.xsd), and it
/// spells the kelvin exponent of `<BaseUnit>` `k` where fmi3Unit.xsd has `K`. The copy drops the
/// units and respells the exponent; everything else, the binary included, is the FMU's.
/// (fmpy reads and validates the FMU as packaged: fmu-tests/test_fmi3.py.)
fn for_fmi_schema(fmu: &std::path::Path) -> PathBuf {
    use std::io::{Read, Write};
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).expect("open the FMU"))
        .expect("the FMU is a zip archive");
    let copy =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("TurboRotor-fmi3-for-fmi-schema.fmu");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&copy).expect("create the copy"));
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("an entry");
        let name = entry.name().expect("an entry name").to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read an entry");
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).expect("UTF-8 description");
            assert!(
                xml.contains(" K=\""),
                "the description has a kelvin exponent"
            );
            let xml = strip_attribute(&strip_attribute(&xml, "unit"), "displayUnit");
            bytes = xml.replace(" K=\"", " k=\"").into_bytes();
        }
        let options = zip::write::SimpleFileOptions::default()
            .unix_permissions(entry.unix_mode().unwrap_or(0o644));
        out.start_file(name.as_str(), options)
            .expect("write an entry");
        out.write_all(&bytes).expect("write an entry");
    }
    out.finish().expect("finish the copy");
    copy
}

/// `xml` without every ` name="..."` attribute.
fn strip_attribute(xml: &str, name: &str) -> String {
    let key = format!(" {name}=\"");
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(at) = rest.find(&key) {
        out.push_str(&rest[..at]);
        let value = &rest[at + key.len()..];
        let end = value.find('"').expect("a closed attribute value");
        rest = &value[end + 1..];
    }
    out.push_str(rest);
    out
}

#[test]
fn fmi_crate_imports_and_steps_the_fmi3_fmu() {
    let path = fmu_path();
    assert!(
        path.exists(),
        "{} is missing: run `cargo run --release --features packager --bin package-fmu` first (scripts/test.sh does it before cargo test)",
        path.display()
    );
    let import: Fmi3Import =
        fmi::import::from_path(for_fmi_schema(&path)).expect("the fmi crate reads the FMU");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(
        md.instantiation_token,
        turborotor::fmi::fmi3::model_description::instantiation_token()
    );
    assert!(md.co_simulation.is_some(), "a Co-Simulation FMU");
    assert!(md.model_exchange.is_none() && md.scheduled_execution.is_none());

    let outputs: Vec<(String, u32)> = md
        .model_variables
        .float64()
        .into_iter()
        .filter(|v| v.causality() == Causality::Output)
        .map(|v| (v.name().to_string(), v.value_reference()))
        .collect();
    assert_eq!(outputs.len(), 55, "the same 55 outputs as the FMI 2.0 FMU");
    assert_eq!(md.model_structure.outputs().count(), 55);
    let vr = |name: &str| {
        md.model_variables
            .find_by_name(name)
            .unwrap_or_else(|| panic!("{name} is declared"))
            .value_reference()
    };
    let (speed_vr, free_shaft_vr) = (vr("shaft.speed"), vr("free_shaft"));
    let output_vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();

    let mut instance = import
        .instantiate_cs("fmi-crate-test", false, true, false, false, &[])
        .expect("fmi3InstantiateCoSimulation succeeds");
    assert_eq!(instance.get_version(), "3.0");
    instance
        .enter_initialization_mode(Some(1e-6), 0.0, Some(1e-3))
        .expect("enter init");
    instance
        .set_float64(&[speed_vr], &[9000.0])
        .expect("set shaft speed");
    let mut free = [true];
    instance
        .get_boolean(&[free_shaft_vr], &mut free)
        .expect("get a Boolean parameter");
    assert_eq!(free, [false]);
    instance.exit_initialization_mode().expect("exit init");

    let h = 2.5e-4;
    let mut values = vec![f64::NAN; output_vrs.len()];
    for k in 0..4 {
        let t = k as f64 * h;
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        instance
            .do_step(
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .unwrap_or_else(|e| panic!("fmi3DoStep at t = {t}: {e:?}"));
        assert!(!event && !terminate && !early);
        assert_eq!(last, t + h);
        instance
            .get_float64(&output_vrs, &mut values)
            .expect("get outputs");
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
    // The step past stopTime is refused.
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    assert!(instance
        .do_step(
            1e-3,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last
        )
        .is_err());
    assert_eq!(last, 1e-3, "lastSuccessfulTime after a refused step");
    instance.terminate().expect("terminate");
}
