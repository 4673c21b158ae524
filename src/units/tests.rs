use super::*;

fn q(text: &str, expected: Quantity) -> f64 {
    parse_quantity(text, expected).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300)
}

macro_rules! assert_close {
    ($a:expr, $b:expr) => {{
        let (a, b) = ($a, $b);
        assert!(close(a, b), "{} = {a:e}, expected {b:e}", stringify!($a));
    }};
}

#[test]
fn us_customary_definitions() {
    assert_close!(q("1 in", Quantity::Length), 0.0254);
    assert_close!(q("1 ft", Quantity::Length), 12.0 * 0.0254);
    assert_close!(q("1 mil", Quantity::Length), 25.4e-6);
    assert_close!(q("1000 mil", Quantity::Length), q("1 in", Quantity::Length));
    assert_close!(q("1 lb", Quantity::Mass), 0.45359237);
    assert_close!(q("16 oz", Quantity::Mass), 0.45359237);
    assert_close!(q("1 lbf", Quantity::Force), 4.4482216152605);
    assert_close!(
        q("1 psi", Quantity::Pressure),
        4.4482216152605 / 0.0254_f64.powi(2)
    );
    assert_close!(
        q("1 reyn", Quantity::Viscosity),
        4.4482216152605 / 0.0254_f64.powi(2)
    );
    assert_close!(
        q("1 lbf*s/in^2", Quantity::Viscosity),
        q("1 reyn", Quantity::Viscosity)
    );
    assert_close!(
        q("1 slug", Quantity::Mass),
        q("1 lbf*s^2/ft", Quantity::Mass)
    );
    // physics.md section 0 rounded values
    assert!((q("1 lbf/in", Quantity::Stiffness) - 175.127).abs() < 1e-3);
    assert!((q("1 oz*in", Quantity::Unbalance) - 7.20078e-4).abs() < 1e-9);
    assert!((q("1 reyn", Quantity::Viscosity) - 6894.76).abs() < 1e-2);
    assert_close!(
        q("1 lb*in^2", Quantity::Inertia),
        0.45359237 * 0.0254 * 0.0254
    );
    assert_close!(
        q("0.283 lb/in^3", Quantity::Density),
        0.283 * 0.45359237 / 0.0254_f64.powi(3)
    );
    assert_close!(q("2.0 mil", Quantity::Length), 50.8e-6);
    assert_close!(
        q("0.005 oz*in", Quantity::Unbalance),
        0.005 * 0.45359237 / 16.0 * 0.0254
    );
    assert_close!(q("1 lbf*s/in", Quantity::Damping), 4.4482216152605 / 0.0254);
    assert_close!(q("1 lbf-s/in", Quantity::Damping), 4.4482216152605 / 0.0254);
    assert_close!(
        q("1 oz-in", Quantity::Unbalance),
        q("1 oz*in", Quantity::Unbalance)
    );
    assert_close!(
        q("1 lb-in^2", Quantity::Inertia),
        q("1 lb*in^2", Quantity::Inertia)
    );
    assert_close!(q("30e6 psi", Quantity::Pressure), 30e6 * PSI);
    assert_close!(q("30 Msi", Quantity::Pressure), 30e6 * PSI);
}

/// Every name in the unit table against its definition, written out independently.
#[test]
fn every_table_unit_matches_its_definition() {
    use Quantity::*;
    let lbf = 0.45359237 * 9.80665;
    let inch = 0.0254;
    let expected: &[(&str, Quantity, f64)] = &[
        ("m", Length, 1.0),
        ("km", Length, 1000.0),
        ("cm", Length, 0.01),
        ("mm", Length, 0.001),
        ("um", Length, 1e-6),
        ("µm", Length, 1e-6),
        ("μm", Length, 1e-6),
        ("micron", Length, 1e-6),
        ("nm", Length, 1e-9),
        ("in", Length, inch),
        ("inch", Length, inch),
        ("ft", Length, 12.0 * inch),
        ("mil", Length, inch / 1000.0),
        ("thou", Length, inch / 1000.0),
        ("kg", Mass, 1.0),
        ("g", Mass, 1e-3),
        ("mg", Mass, 1e-6),
        ("lb", Mass, 0.45359237),
        ("lbm", Mass, 0.45359237),
        ("oz", Mass, 0.45359237 / 16.0),
        ("slug", Mass, lbf / (12.0 * inch)),
        ("s", Time, 1.0),
        ("sec", Time, 1.0),
        ("ms", Time, 1e-3),
        ("us", Time, 1e-6),
        ("µs", Time, 1e-6),
        ("μs", Time, 1e-6),
        ("min", Time, 60.0),
        ("h", Time, 3600.0),
        ("hr", Time, 3600.0),
        ("N", Force, 1.0),
        ("mN", Force, 1e-3),
        ("kN", Force, 1e3),
        ("MN", Force, 1e6),
        ("lbf", Force, 4.4482216152605),
        ("ozf", Force, 4.4482216152605 / 16.0),
        ("kgf", Force, 9.80665),
        ("Pa", Pressure, 1.0),
        ("kPa", Pressure, 1e3),
        ("MPa", Pressure, 1e6),
        ("GPa", Pressure, 1e9),
        ("mPa", Pressure, 1e-3),
        ("bar", Pressure, 1e5),
        ("psi", Pressure, lbf / (inch * inch)),
        ("ksi", Pressure, 1e3 * lbf / (inch * inch)),
        ("Msi", Pressure, 1e6 * lbf / (inch * inch)),
        ("J", Energy, 1.0),
        ("kJ", Energy, 1e3),
        ("W", Power, 1.0),
        ("kW", Power, 1e3),
        ("hp", Power, 550.0 * lbf * 12.0 * inch),
        ("P", Viscosity, 0.1),
        ("poise", Viscosity, 0.1),
        ("cP", Viscosity, 1e-3),
        ("cp", Viscosity, 1e-3),
        ("centipoise", Viscosity, 1e-3),
        ("reyn", Viscosity, lbf / (inch * inch)),
        ("ureyn", Viscosity, 1e-6 * lbf / (inch * inch)),
        ("µreyn", Viscosity, 1e-6 * lbf / (inch * inch)),
        ("μreyn", Viscosity, 1e-6 * lbf / (inch * inch)),
        ("microreyn", Viscosity, 1e-6 * lbf / (inch * inch)),
        ("micro-reyn", Viscosity, 1e-6 * lbf / (inch * inch)),
        ("cSt", KinematicViscosity, 1e-6),
        ("centistokes", KinematicViscosity, 1e-6),
        ("St", KinematicViscosity, 1e-4),
        ("stokes", KinematicViscosity, 1e-4),
        ("rad", Angle, 1.0),
        ("deg", Angle, PI / 180.0),
        ("°", Angle, PI / 180.0),
        ("rev", Angle, 2.0 * PI),
        ("cycle", Angle, 2.0 * PI),
        ("cyc", Angle, 2.0 * PI),
        ("turn", Angle, 2.0 * PI),
        ("rpm", AngularSpeed, 2.0 * PI / 60.0),
        ("RPM", AngularSpeed, 2.0 * PI / 60.0),
        ("cpm", AngularSpeed, 2.0 * PI / 60.0),
        ("CPM", AngularSpeed, 2.0 * PI / 60.0),
        ("rps", AngularSpeed, 2.0 * PI),
        ("Hz", AngularSpeed, 2.0 * PI),
        ("kHz", AngularSpeed, 2000.0 * PI),
        ("K", Temperature, 1.0),
        ("degR", Temperature, 5.0 / 9.0),
        ("°R", Temperature, 5.0 / 9.0),
        ("degC", Temperature, 274.15),
        ("°C", Temperature, 274.15),
        ("degF", Temperature, (1.0 + 459.67) * 5.0 / 9.0),
        ("°F", Temperature, (1.0 + 459.67) * 5.0 / 9.0),
    ];
    let names = unit_names();
    assert_eq!(
        names.len(),
        expected.len(),
        "every table name is listed here"
    );
    for (name, quantity, si) in expected {
        assert!(names.contains(name), "{name} not in the table");
        let got = q(&format!("1 {name}"), *quantity);
        assert!(
            (got - si).abs() <= 1e-14 * si.abs(),
            "1 {name} = {got:e}, expected {si:e}"
        );
    }
}

#[test]
fn si_units_and_prefixes() {
    assert_close!(q("1 mm", Quantity::Length), 1e-3);
    assert_close!(q("1 um", Quantity::Length), 1e-6);
    assert_close!(q("1 µm", Quantity::Length), 1e-6);
    assert_close!(q("1 g", Quantity::Mass), 1e-3);
    assert_close!(q("2 MPa", Quantity::Pressure), 2e6);
    assert_close!(q("200 GPa", Quantity::Pressure), 200e9);
    assert_close!(q("4.820 mPa*s", Quantity::Viscosity), 4.82e-3);
    assert_close!(q("4.82 cP", Quantity::Viscosity), 4.82e-3);
    assert_close!(q("3 kN*s/m", Quantity::Damping), 3000.0);
    assert_close!(q("3 kg*m^2", Quantity::Inertia), 3.0);
    assert_close!(q("5 N/m", Quantity::Stiffness), 5.0);
    assert_close!(q("7850 kg/m^3", Quantity::Density), 7850.0);
    assert_close!(q("7.85 g/(cm^3)", Quantity::Density), 7850.0);
    assert_close!(q("1 N.m", Quantity::Torque), 1.0);
    assert_close!(
        q("2 (lbf*s)/in", Quantity::Damping),
        2.0 * POUND_FORCE / INCH
    );
    assert_close!(q("9.81 m/s^2", Quantity::Acceleration), 9.81);
    assert_close!(q("9.81 m*s^-2", Quantity::Acceleration), 9.81);
    assert_close!(q("9.81 m*s^(-2)", Quantity::Acceleration), 9.81);
    assert_close!(q("1 J/(kg*K)*kg*K", Quantity::Energy), 1.0);
    assert_close!(q("1 kJ", Quantity::Energy), 1e3);
    assert_close!(q("1 hp", Quantity::Power), 745.6998715822702);
    assert_close!(q("2 ms", Quantity::Time), 2e-3);
}

#[test]
fn speeds_and_frequencies() {
    assert_close!(
        q("100000 rpm", Quantity::AngularSpeed),
        100000.0 * PI / 30.0
    );
    assert_close!(q("100000rpm", Quantity::AngularSpeed), 100000.0 * PI / 30.0);
    assert_close!(q("60 cpm", Quantity::AngularSpeed), 2.0 * PI);
    assert_close!(q("1 Hz", Quantity::AngularSpeed), 2.0 * PI);
    assert_close!(q("1 rps", Quantity::AngularSpeed), 2.0 * PI);
    assert_close!(q("10 rad/s", Quantity::AngularSpeed), 10.0);
    assert_close!(q("10 1/s", Quantity::AngularSpeed), 10.0);
    assert_close!(q("10 /s", Quantity::AngularSpeed), 10.0);
    assert_close!(q("50 Hz", Quantity::Frequency), 50.0);
    assert_close!(q("3000 cpm", Quantity::Frequency), 50.0);
    assert_close!(q("3000 rpm", Quantity::Frequency), 50.0);
    assert_close!(q("100 rad/s", Quantity::Frequency), 100.0 / (2.0 * PI));
    assert_close!(q("5 1/s", Quantity::Frequency), 5.0);
}

#[test]
fn angles_and_temperatures() {
    assert_close!(q("90 deg", Quantity::Angle), PI / 2.0);
    assert_close!(q("0 deg", Quantity::Angle), 0.0);
    assert_close!(q("1 rad", Quantity::Angle), 1.0);
    assert_close!(q("0.5 rev", Quantity::Angle), PI);
    assert_close!(q("20 degC", Quantity::Temperature), 293.15);
    assert_close!(q("20 °C", Quantity::Temperature), 293.15);
    assert_close!(
        q("250 degF", Quantity::Temperature),
        (250.0 + 459.67) * 5.0 / 9.0
    );
    assert_close!(q("32 degF", Quantity::Temperature), 273.15);
    assert_close!(
        q("-40 degF", Quantity::Temperature),
        q("-40 degC", Quantity::Temperature)
    );
    assert_close!(q("300 K", Quantity::Temperature), 300.0);
    assert_close!(q("540 degR", Quantity::Temperature), 300.0);
}

#[test]
fn viscosity_reyn_variants() {
    let r = 1.2e-6 * REYN;
    assert_close!(q("1.2 ureyn", Quantity::Viscosity), r);
    assert_close!(q("1.2 micro-reyn", Quantity::Viscosity), r);
    assert_close!(q("1.2 microreyn", Quantity::Viscosity), r);
    assert_close!(q("1.2 µreyn", Quantity::Viscosity), r);
    assert_close!(q("1.2e-6 reyn", Quantity::Viscosity), r);
    // reference file comment: 4.820 mPa*s = 0.6991 micro-reyn
    assert!((4.82e-3 / (1e-6 * REYN) - 0.6991).abs() < 1e-4);
}

#[test]
fn kinematic_viscosity_and_thermal_expansion() {
    assert_close!(q("60 cSt", Quantity::KinematicViscosity), 60e-6);
    assert_close!(q("0.6 St", Quantity::KinematicViscosity), 60e-6);
    assert_close!(q("60 mm^2/s", Quantity::KinematicViscosity), 60e-6);
    assert_close!(q("6e-5 m^2/s", Quantity::KinematicViscosity), 60e-6);
    assert_close!(q("1 in^2/s", Quantity::KinematicViscosity), 0.0254 * 0.0254);
    assert_close!(q("6.5e-4 1/K", Quantity::ThermalExpansion), 6.5e-4);
    assert_close!(q("6.5e-4 K^-1", Quantity::ThermalExpansion), 6.5e-4);
    assert_close!(q("5e-4 1/degR", Quantity::ThermalExpansion), 9e-4);
    assert_close!(
        from_si(60e-6, Quantity::KinematicViscosity, "cSt").unwrap(),
        60.0
    );
    // A dynamic viscosity is not a kinematic one, and the message says which is which.
    let m = parse_quantity("10 cP", Quantity::KinematicViscosity)
        .unwrap_err()
        .to_string();
    assert!(m.contains("is a dynamic viscosity"), "{m}");
    assert!(m.contains("expected a kinematic viscosity"), "{m}");
    assert!(m.contains("\"60 cSt\""), "{m}");
    let m = parse_quantity("60 cSt", Quantity::Viscosity)
        .unwrap_err()
        .to_string();
    assert!(m.contains("is a kinematic viscosity"), "{m}");
    assert!(parse_quantity("60", Quantity::KinematicViscosity).is_err());
    assert!(parse_quantity("60 mm^2", Quantity::KinematicViscosity).is_err());
    // degC has an offset, so a "per degC" coefficient must be written per K
    assert!(matches!(
        parse_quantity("6.5e-4 1/degC", Quantity::ThermalExpansion),
        Err(UnitError::OffsetUnitInCompound { .. })
    ));
}

#[test]
fn number_forms() {
    assert_close!(
        q("25000lbf/in", Quantity::Stiffness),
        25000.0 * POUND_FORCE / INCH
    );
    assert_close!(q("  -1.5e-3 m ", Quantity::Length), -1.5e-3);
    assert_close!(q("+.5 in", Quantity::Length), 0.0127);
    assert_close!(q("2. in", Quantity::Length), 0.0508);
    assert_close!(q("1E3 mm", Quantity::Length), 1.0);
    assert_close!(q("0.2", Quantity::Dimensionless), 0.2);
    assert_close!(q("2 in / in", Quantity::Dimensionless), 2.0);
}

#[test]
fn dimension_mismatch_messages() {
    let e = parse_quantity("100 lbf", Quantity::Length).unwrap_err();
    assert!(matches!(e, UnitError::DimensionMismatch { .. }));
    let m = e.to_string();
    assert!(
        m.starts_with("'100 lbf' is a force (unit 'lbf'), expected a length"),
        "{m}"
    );
    let m = parse_quantity("3 kg*s", Quantity::Length)
        .unwrap_err()
        .to_string();
    assert!(m.contains("dimension kg*s"), "{m}");
    let m = parse_quantity("10 deg", Quantity::Length)
        .unwrap_err()
        .to_string();
    assert!(m.contains("is an angle"), "{m}");
    assert!(parse_quantity("1 deg", Quantity::Dimensionless).is_err());
    assert!(parse_quantity("1 rpm", Quantity::Angle).is_err());
    assert!(parse_quantity("1 rad^2/s", Quantity::AngularSpeed).is_err());
    let m = parse_quantity("100 rpm", Quantity::Length)
        .unwrap_err()
        .to_string();
    assert!(m.contains("rotational speed or frequency"), "{m}");
}

#[test]
fn malformed_texts() {
    use UnitError::*;
    let err = |t: &str, q: Quantity| parse_quantity(t, q).unwrap_err();
    assert!(matches!(err("", Quantity::Length), Empty { .. }));
    assert!(matches!(err("in", Quantity::Length), MissingNumber { .. }));
    assert!(matches!(err("1.17", Quantity::Length), MissingUnit { .. }));
    assert!(err("1.17", Quantity::Length)
        .to_string()
        .contains("requires a unit"));
    assert!(
        matches!(err("1 furlong", Quantity::Length), UnknownUnit { ref unit, .. } if unit == "furlong")
    );
    assert!(matches!(err("1 Mm", Quantity::Length), UnknownUnit { .. }));
    let hint = |t: &str| err(t, Quantity::Length).to_string();
    assert!(
        hint("1 inches").contains("(did you mean 'inch'?)"),
        "{}",
        hint("1 inches")
    );
    assert!(hint("1 mils").contains("(did you mean 'mil'?)"));
    assert!(hint("1 MM").contains("(did you mean 'mm'?)"));
    let m = parse_quantity("1 mpa", Quantity::Pressure)
        .unwrap_err()
        .to_string();
    assert!(m.contains("did you mean 'MPa' or 'mPa'?"), "{m}");
    assert!(!hint("1 furlong").contains("did you mean"));
    assert!(matches!(err("1 in^", Quantity::Area), Syntax { .. }));
    assert!(matches!(err("1 in^x", Quantity::Area), Syntax { .. }));
    assert!(matches!(err("1 in^99", Quantity::Area), Syntax { .. }));
    assert!(matches!(err("1 lbf/", Quantity::Force), Syntax { .. }));
    assert!(matches!(err("1 lbf**in", Quantity::Torque), Syntax { .. }));
    assert!(matches!(err("1 (in", Quantity::Length), Syntax { .. }));
    assert!(matches!(err("1 in)", Quantity::Length), Syntax { .. }));
    assert!(matches!(err("1 in in", Quantity::Area), Syntax { .. }));
    assert!(matches!(err("1 in 2", Quantity::Length), Syntax { .. }));
    assert!(matches!(err("1 s-1", Quantity::Frequency), Syntax { .. }));
    assert!(matches!(err("1 lbf-", Quantity::Force), Syntax { .. }));
    assert!(matches!(
        err("1e999 in", Quantity::Length),
        NotFinite { .. }
    ));
    assert!(matches!(
        err("1e300 GPa", Quantity::Pressure),
        NotFinite { .. }
    ));
    assert!(matches!(
        err("20 degC/s", Quantity::Temperature),
        OffsetUnitInCompound { .. }
    ));
    assert!(matches!(
        err("20 degC^2", Quantity::Temperature),
        OffsetUnitInCompound { .. }
    ));
    assert!(matches!(
        err("nan in", Quantity::Length),
        MissingNumber { .. }
    ));
    let deep = format!("1 {}m{}", "(".repeat(40), ")".repeat(40));
    assert!(matches!(err(&deep, Quantity::Length), Syntax { .. }));
}

#[test]
fn round_trips_through_every_unit() {
    // Every table unit converts to SI and back to the same number.
    for def in UNITS {
        let quantity = ALL_QUANTITIES
            .iter()
            .copied()
            .find(|q| q.accepts(def.dim))
            .unwrap_or_else(|| panic!("no quantity for {:?}", def.names));
        for name in def.names {
            for x in [0.0, 1.0, -2.5, 123.456, 1e-7] {
                let si = q(&format!("{x} {name}"), quantity);
                let back = from_si(si, quantity, name).unwrap();
                assert!(
                    (back - x).abs() <= 1e-12 * x.abs().max(1.0),
                    "{x} {name} -> {si} -> {back}"
                );
            }
        }
    }
    assert_close!(from_si(0.0254, Quantity::Length, "in").unwrap(), 1.0);
    assert_close!(
        from_si(273.15, Quantity::Temperature, "degF").unwrap(),
        32.0
    );
    assert_close!(from_si(50.0, Quantity::Frequency, "rpm").unwrap(), 3000.0);
    assert!(from_si(1.0, Quantity::Length, "lbf").is_err());
}

#[test]
fn format_si_uses_si_units() {
    assert_eq!(format_si(0.029718, Quantity::Length), "0.029718 m");
    assert_eq!(format_si(0.2, Quantity::Dimensionless), "0.2");
    assert_eq!(format_si(1.0, Quantity::Damping), "1 N*s/m");
}
