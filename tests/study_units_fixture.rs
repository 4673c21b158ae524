//! The unit parser against the shared table of quantities that the Python study package's parser
//! (python/turborotor_studies) is checked against too, so both read study and model files alike.

use turborotor::units::{parse_quantity, Quantity};

const FIXTURE: &str = include_str!("../python/turborotor_studies/tests/data/quantities.tsv");

fn quantity(name: &str) -> Quantity {
    use Quantity::*;
    match name {
        "Length" => Length,
        "Area" => Area,
        "Mass" => Mass,
        "Time" => Time,
        "Density" => Density,
        "Pressure" => Pressure,
        "Force" => Force,
        "Torque" => Torque,
        "Energy" => Energy,
        "Power" => Power,
        "Velocity" => Velocity,
        "Acceleration" => Acceleration,
        "Stiffness" => Stiffness,
        "Damping" => Damping,
        "Viscosity" => Viscosity,
        "KinematicViscosity" => KinematicViscosity,
        "ThermalExpansion" => ThermalExpansion,
        "Inertia" => Inertia,
        "Unbalance" => Unbalance,
        "AngularSpeed" => AngularSpeed,
        "Angle" => Angle,
        "Temperature" => Temperature,
        "Frequency" => Frequency,
        "Dimensionless" => Dimensionless,
        other => panic!("fixture names an unknown quantity '{other}'"),
    }
}

#[test]
fn rust_parser_matches_the_shared_quantity_table() {
    let mut checked = 0;
    for line in FIXTURE.lines().skip_while(|l| l.starts_with('#')).skip(1) {
        let fields: Vec<&str> = line.split('\t').collect();
        assert_eq!(fields.len(), 3, "fixture line {line:?}");
        let (text, q, expected) = (fields[0], quantity(fields[1]), fields[2]);
        let got = parse_quantity(text, q);
        if let Some(kind) = expected.strip_prefix("error:") {
            let err = got.expect_err(&format!("{text:?} as {q:?} must be an error"));
            let debug = format!("{err:?}");
            assert!(
                debug.starts_with(kind),
                "{text:?} as {q:?}: expected {kind}, got {debug}"
            );
        } else {
            let want: f64 = expected.parse().unwrap();
            let value = got.unwrap_or_else(|e| panic!("{text:?} as {q:?}: {e}"));
            assert!(
                (value - want).abs() <= 1e-12 * want.abs(),
                "{text:?} as {q:?}: {value:e}, expected {want:e}"
            );
        }
        checked += 1;
    }
    assert!(checked > 100, "only {checked} fixture rows");
}
