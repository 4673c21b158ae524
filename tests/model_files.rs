//! Model-file parser: the reference model's SI values, TOML/JSON equivalence and error messages
//! (the mutation fuzzer is in `model_file_fuzz.rs`).

use turborotor::model::*;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

macro_rules! assert_rel {
    ($a:expr, $b:expr, $rel:expr) => {{
        let (a, b) = ($a, $b);
        assert!(
            close(a, b, $rel),
            "{} = {a:e}, expected {b:e}",
            stringify!($a)
        );
    }};
}

#[test]
fn reference_model_has_hand_checked_si_values() {
    let m = reference_model();
    assert_eq!(m.name, "reference-turbo");
    assert_eq!(m.shaft.len(), 9);
    assert_eq!(m.station_positions().len(), 45);
    assert_rel!(m.shaft[0].length, 0.029718, 1e-12); // 1.17 in
    assert_rel!(m.shaft[0].outer_diameter, 0.00635, 1e-12); // 0.25 in
    assert_eq!(m.shaft[0].inner_diameter, 0.0);
    assert_eq!(m.shaft[0].stiffness_diameter, m.shaft[0].outer_diameter);
    assert_eq!(m.shaft[0].elements, 10);
    let total: f64 = m.shaft.iter().map(|s| s.length).sum();
    assert_rel!(total, 5.00 * 0.0254, 1e-12);
    let steel = &m.shaft[3].material;
    assert_eq!(steel.name, "steel");
    assert_rel!(steel.youngs_modulus, 30e6 * 6894.757293168361, 1e-12);
    assert_rel!(steel.shear_modulus, 11.5e6 * 6894.757293168361, 1e-12);
    assert_rel!(steel.density, 0.283 * 27679.904710203125, 1e-12); // lb/in^3 = 27679.9047 kg/m^3

    let wheel = m
        .disks
        .iter()
        .find(|d| d.name == "compressor_wheel")
        .unwrap();
    assert_rel!(wheel.mass, 0.147871, 1e-5); // 0.326 lb
    assert_rel!(wheel.z, 1.17 * 0.0254, 1e-12);
    assert_rel!(
        wheel.polar_inertia,
        0.092 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    );
    assert_eq!(wheel.gyroscopic_factor, 0.8);
    let nut = &m.disks[0];
    assert_eq!(nut.z, 0.0);
    assert_eq!(nut.gyroscopic_factor, 1.0);

    assert_eq!(m.bearings.len(), 2);
    let BearingKind::FloatingBush(fb) = &m.bearings[0].kind else {
        panic!("compressor bearing kind")
    };
    assert_eq!(m.bearings[0].name, "compressor_bearing");
    assert_rel!(m.bearings[0].z, 2.10 * 0.0254, 1e-12);
    assert_rel!(fb.inner_clearance, 25.4e-6, 1e-12); // Cdi 2 mil diametral
    assert_rel!(fb.outer_clearance, 50.8e-6, 1e-12); // Cdo 4 mil diametral
    assert_rel!(fb.inner_viscosity, 4.82e-3, 1e-12);
    assert_rel!(fb.outer_viscosity, 11.58e-3, 1e-12);
    assert_rel!(fb.journal_diameter, 10.668e-3, 1e-12);
    assert_rel!(fb.ring_outer_diameter, 14.224e-3, 1e-12);
    assert_rel!(fb.ring_mass, 4.605e-3, 1e-3); // file comment: 4.605 g
    assert_rel!(
        fb.ring_polar_inertia,
        0.000624 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    ); // 1.826e-7
    assert_eq!(fb.ring_speed, RingSpeed::Ratio(0.20));
    assert!(!fb.seized);
    let BearingKind::FloatingBush(tb) = &m.bearings[1].kind else {
        panic!("turbine bearing kind")
    };
    assert_rel!(tb.ring_mass, 14.118e-3, 1e-3);
    assert_rel!(
        tb.ring_polar_inertia,
        0.002337 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    );

    assert_eq!(m.unbalances.len(), 2);
    assert_rel!(m.unbalances[0].magnitude, 3.6004e-6, 1e-4); // 0.005 oz*in
    assert_eq!(m.unbalances[0].phase, 0.0);
    assert_rel!(m.unbalances[1].phase, std::f64::consts::FRAC_PI_2, 1e-15);
    assert_eq!(m.alford.len(), 2);
    assert_rel!(m.alford[0].law.k, 17512.7, 1e-5); // 100 lbf/in
    assert_eq!(m.regions.len(), 3);
    assert_rel!(m.regions[2].to, 0.127, 1e-12);
    assert_eq!(m.probes.len(), 5);
    // every located component sits exactly on a station
    for z in m
        .disks
        .iter()
        .map(|d| d.z)
        .chain(m.probes.iter().map(|p| p.z))
        .chain(m.bearings.iter().map(|b| b.z))
    {
        assert!(m.station_index(z).is_some(), "z = {z}");
    }
}

fn example_path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/models")
        .join(name)
}

#[test]
fn json_twin_and_example_copy_give_the_identical_model() {
    let reference = reference_model();
    let json = load_model_file(&example_path("reference-turbo.json")).unwrap();
    assert_eq!(json, reference);
    let toml = load_model_file(&example_path("reference-turbo.toml")).unwrap();
    assert_eq!(toml, reference);
}

#[test]
fn other_example_models_parse_with_their_features() {
    let m = load_model_file(&example_path("uniform-shaft-linear.toml")).unwrap();
    assert_eq!(m.station_positions().len(), 13);
    let steel = &m.shaft[0].material;
    assert_rel!(steel.shear_modulus, 211e9 / 2.6, 1e-12); // from poisson_ratio = 0.3
    assert_rel!(steel.poisson_ratio(), 0.3, 1e-12);
    let BearingKind::Linear(lb) = &m.bearings[1].kind else {
        panic!("linear")
    };
    assert_eq!(lb.table.len(), 1);
    assert_eq!(lb.table[0].k, [[1e7, 0.0], [0.0, 1e7]]);
    assert_eq!(lb.table[0].c, [[500.0, 0.0], [0.0, 500.0]]);
    assert_rel!(m.unbalances[0].magnitude, 1e-5, 1e-12); // 10 g*mm

    let m = load_model_file(&example_path("plain-journal-rotor.toml")).unwrap();
    let hub = &m.shaft[1];
    assert_rel!(hub.outer_diameter, 0.18, 1e-12);
    assert_rel!(hub.inner_diameter, 0.04, 1e-12);
    assert_rel!(hub.stiffness_diameter, 0.10, 1e-12);
    let BearingKind::PlainJournal(pj) = &m.bearings[0].kind else {
        panic!("plain journal")
    };
    assert_eq!((pj.diameter, pj.length, pj.viscosity), (0.1, 0.03, 0.1));
    assert_rel!(pj.clearance, 1e-4, 1e-12);
    let BearingKind::Linear(lb) = &m.bearings[1].kind else {
        panic!("linear table")
    };
    assert_eq!(lb.table.len(), 2);
    assert_rel!(
        lb.table[1].speed,
        3000.0 * std::f64::consts::PI / 30.0,
        1e-12
    );
    assert_eq!(lb.table[0].k[1][0], -4e6);
    assert_eq!(lb.table[0].c[0][1], 0.0);
    assert_rel!(m.unbalances[0].phase, std::f64::consts::FRAC_PI_4, 1e-12);
}

/// Replace the first occurrence of `from` in the reference text (which must exist).
fn edited(from: &str, to: &str) -> String {
    assert!(
        REFERENCE_TURBO_TOML.contains(from),
        "reference text lacks {from:?}"
    );
    REFERENCE_TURBO_TOML.replacen(from, to, 1)
}

/// Parse an edited reference model, expecting an error of `kind` at `path` whose message contains
/// every one of `needles`.
fn expect_error(text: &str, kind: ModelErrorKind, path: &str, needles: &[&str]) -> ModelError {
    let e = parse_model_str(text, ModelFormat::Toml, "edited.toml")
        .expect_err("edited model must be rejected");
    assert_eq!(e.kind, kind, "{e}");
    assert_eq!(e.path, path, "{e}");
    assert!(e.message.starts_with("edited.toml: "), "{e}");
    assert!(e.message.contains(path), "{e}");
    for n in needles {
        assert!(e.message.contains(n), "message lacks {n:?}: {e}");
    }
    e
}

#[test]
fn range_errors_name_field_value_and_allowed_range() {
    use ModelErrorKind::Range;
    let s4 = "shaft[4].outer_diameter";
    expect_error(
        &edited(
            "outer_diameter = \"0.42 in\"",
            "outer_diameter = \"-0.42 in\"",
        ),
        Range,
        s4,
        &["\"-0.42 in\"", "-0.010668 m", "must be > 0"],
    );
    expect_error(
        &edited("length = \"1.17 in\"", "length = \"0 in\""),
        Range,
        "shaft[1].length",
        &["\"0 in\"", "must be > 0"],
    );
    let e = expect_error(
        &edited(
            "label = \"compressor_stub_nose\"",
            "label = \"compressor_stub_nose\"\ninner_diameter = \"0.25 in\"",
        ),
        Range,
        "shaft[1].inner_diameter",
        &["\"0.25 in\"", "smaller than outer_diameter"],
    );
    assert!(e.message.contains("outer_diameter = \"0.25 in\""), "{e}");
    expect_error(
        &edited(
            "label = \"compressor_stub_nose\"",
            "label = \"compressor_stub_nose\"\nstiffness_diameter = \"0.3 in\"",
        ),
        Range,
        "shaft[1].stiffness_diameter",
        &[
            "\"0.3 in\"",
            "(inner_diameter, outer_diameter]",
            "0.00635 m",
        ],
    );
    expect_error(
        &edited("label = \"compressor_stub_nose\"", "label = \"compressor_stub_nose\"\ninner_diameter = \"0.1 in\"\nstiffness_diameter = \"0.1 in\""),
        Range,
        "shaft[1].stiffness_diameter",
        &["(inner_diameter, outer_diameter]"],
    );
    expect_error(
        &edited("elements = 10", "elements = 0"),
        Range,
        "shaft[1].elements",
        &["0 elements", "from 1 to"],
    );
    expect_error(
        &edited("elements = 10", "elements = 100000"),
        Range,
        "shaft[1].elements",
        &["100000"],
    );
    expect_error(
        &edited("mass = \"0.326 lb\"", "mass = \"0 lb\""),
        Range,
        "disk[compressor_wheel].mass",
        &["\"0 lb\"", "> 0"],
    );
    expect_error(
        &edited(
            "polar_inertia = \"0.092 lb*in^2\"",
            "polar_inertia = \"-0.092 lb*in^2\"",
        ),
        Range,
        "disk[compressor_wheel].polar_inertia",
        &[">= 0"],
    );
    expect_error(
        &edited("gyroscopic_factor = 0.8\n", "gyroscopic_factor = 1.5\n"),
        Range,
        "disk[compressor_wheel].gyroscopic_factor",
        &["1.5", "[0, 1]"],
    );
    expect_error(
        &edited(
            "inner_viscosity = \"4.820 mPa*s\"",
            "inner_viscosity = \"0 mPa*s\"",
        ),
        Range,
        "bearing[compressor_bearing].inner_viscosity",
        &["\"0 mPa*s\"", "> 0"],
    );
    expect_error(
        &edited(
            "inner_clearance_diametral = \"2.0 mil\"",
            "inner_clearance_diametral = \"-2.0 mil\"",
        ),
        Range,
        "bearing[compressor_bearing].inner_clearance_diametral",
        &["\"-2.0 mil\"", "> 0"],
    );
    expect_error(
        &edited("ring_speed_ratio = 0.20", "ring_speed_ratio = 1.2"),
        Range,
        "bearing[compressor_bearing].ring_speed_ratio",
        &["1.2", "(0, 1)"],
    );
    expect_error(
        &edited("ring_speed_ratio = 0.20", "ring_speed_ratio = 0"),
        Range,
        "bearing[compressor_bearing].ring_speed_ratio",
        &["(0, 1)"],
    );
    expect_error(
        &edited(
            "ring_outer_diameter = \"0.5600 in\"",
            "ring_outer_diameter = \"0.4 in\"",
        ),
        Range,
        "bearing[compressor_bearing].ring_outer_diameter",
        &["larger than journal_diameter"],
    );
    expect_error(
        &edited(
            "magnitude = \"0.005 oz*in\"",
            "magnitude = \"-0.005 oz*in\"",
        ),
        Range,
        "unbalance[1].magnitude",
        &[">= 0"],
    );
    expect_error(
        &edited("to = \"5.00 in\"", "to = \"5.5 in\""),
        Range,
        "region[turbine_overhang].to",
        &["\"5.5 in\"", "outside the shaft", "0 to 5 in"],
    );
    expect_error(
        &edited("from = \"0.0 in\"", "from = \"-1 in\""),
        Range,
        "region[compressor_overhang].from",
        &["outside the shaft"],
    );
    expect_error(
        &edited("to = \"3.92 in\"", "to = \"2.10 in\""),
        Range,
        "region[between_bearings]",
        &["must be less than", "\"2.10 in\""],
    );
    // Poisson's ratio from E and G: 30/(2*9) - 1 = 0.667
    expect_error(
        &edited(
            "shear_modulus = \"11.5e6 psi\"",
            "shear_modulus = \"9e6 psi\"",
        ),
        Range,
        "material.steel.shear_modulus",
        &["0.6667", "(-1, 0.5)", "\"30e6 psi\"", "\"9e6 psi\""],
    );
    expect_error(
        &edited("shear_modulus = \"11.5e6 psi\"", "poisson_ratio = 0.5"),
        Range,
        "material.steel.poisson_ratio",
        &["0.5", "(-1, 0.5)"],
    );
}

#[test]
fn unit_errors_say_what_is_wrong() {
    use ModelErrorKind::Unit;
    expect_error(
        &edited("length = \"1.17 in\"", "length = 1.17"),
        Unit,
        "shaft[1].length",
        &["'1.17' has no unit", "requires a unit"],
    );
    expect_error(
        &edited("length = \"1.17 in\"", "length = \"1.17 inches\""),
        Unit,
        "shaft[1].length",
        &["unknown unit 'inches'"],
    );
    expect_error(
        &edited("length = \"1.17 in\"", "length = \"1.17 lbf\""),
        Unit,
        "shaft[1].length",
        &["'1.17 lbf' is a force", "expected a length"],
    );
    expect_error(
        &edited("k = \"100 lbf/in\"", "k = \"100 lbf\""),
        Unit,
        "alford[1].k",
        &["is a force", "expected a stiffness"],
    );
    expect_error(
        &edited("phase = \"90 deg\"", "phase = 90"),
        Unit,
        "unbalance[2].phase",
        &["requires a unit"],
    );
    expect_error(
        &edited("density = \"0.283 lb/in^3\"", "density = \"0.283 lb/in^\""),
        Unit,
        "material.steel.density",
        &["exponent"],
    );
}

#[test]
fn station_errors_list_the_nearest_stations() {
    use ModelErrorKind::Station;
    // compressor wheel at 1.18 in, between station 11 (1.17 in) and 12 (1.2867 in)
    expect_error(
        &edited("z = \"1.17 in\"\nmass", "z = \"1.18 in\"\nmass"),
        Station,
        "disk[compressor_wheel].z",
        &[
            "\"1.18 in\"",
            "not at a station",
            "station 11 at 1.17 in",
            "station 12 at 1.286667 in",
        ],
    );
    expect_error(
        &edited("z = \"2.10 in\"\ntype", "z = \"2.11 in\"\ntype"),
        Station,
        "bearing[compressor_bearing].z",
        &["station 20 at 2.1 in", "station 21 at 2.19 in"],
    );
    expect_error(
        &edited("z = \"3.92 in\"\n[[probe]]", "z = \"3.93 in\"\n[[probe]]"),
        Station,
        "probe[turbine_journal].z",
        &["nearest"],
    );
    expect_error(
        &edited("z = \"1.17 in\"\nmagnitude", "z = \"1.2 in\"\nmagnitude"),
        Station,
        "unbalance[1].z",
        &["nearest"],
    );
    expect_error(
        &edited("z = \"4.70 in\"\nk = ", "z = \"6 in\"\nk = "),
        Station,
        "alford[2].z",
        &["station 45 at 5 in"],
    );
    // metric input: the nearest stations are shown in the unit the user wrote
    expect_error(
        &edited("z = \"1.17 in\"\nmass", "z = \"30 mm\"\nmass"),
        Station,
        "disk[compressor_wheel].z",
        &["station 11 at 29.718 mm"],
    );
}

#[test]
fn schema_errors_name_key_and_table() {
    use ModelErrorKind::*;
    expect_error(
        &edited(
            "label = \"compressor_stub_nose\"",
            "label = \"compressor_stub_nose\"\ncolour = \"red\"",
        ),
        UnknownKey,
        "shaft[1]",
        &[
            "unknown key `colour` in table shaft[1]",
            "allowed keys",
            "`outer_diameter`",
        ],
    );
    expect_error(
        &edited(
            "ring_speed_ratio = 0.20",
            "ring_speed_ratio = 0.20\nring_sped = \"ratio\"",
        ),
        UnknownKey,
        "bearing[compressor_bearing]",
        &["`ring_sped`"],
    );
    expect_error(
        &edited("[model]", "[modle]\nname = \"x\"\n[model]"),
        UnknownKey,
        "modle",
        &["`modle` at the top level"],
    );
    expect_error(
        &edited("youngs_modulus", "young_modulus"),
        UnknownKey,
        "material.steel",
        &["`young_modulus`"],
    );
    expect_error(
        &edited("outer_diameter = \"0.25 in\"\n", ""),
        Schema,
        "shaft[1]",
        &["missing required key `outer_diameter`"],
    );
    expect_error(
        &edited("elements = 10", "elements = 2.5"),
        Range,
        "shaft[1].elements",
        &["2.5", "whole number"],
    );
    expect_error(
        &edited("elements = 10", "elements = \"10\""),
        Schema,
        "shaft[1].elements",
        &["expected a whole number", "found a string \"10\""],
    );
    expect_error(
        &edited("mass = \"0.326 lb\"", "mass = true"),
        Schema,
        "disk[compressor_wheel].mass",
        &[
            "expected a mass as a string with its unit",
            "found a boolean true",
        ],
    );
    expect_error(
        &edited("name = \"compressor_wheel\"", "name = 7"),
        Schema,
        "disk[2].name",
        &["expected a string, found a number 7"],
    );
    expect_error(
        &edited(
            "ring_speed_ratio = 0.20",
            "ring_speed_ratio = 0.20\nseized = \"no\"",
        ),
        Schema,
        "bearing[compressor_bearing].seized",
        &["true or false"],
    );
    expect_error(
        &edited("ring_speed_ratio = 0.20", "ring_speed_ratio = [0.2]"),
        Schema,
        "bearing[compressor_bearing].ring_speed_ratio",
        &["expected a number, found an array"],
    );
    let e = parse_model_str(
        "{\"model\": {\"name\": \"x\"}, \"shaft\": 3}",
        ModelFormat::Json,
        "s.json",
    )
    .unwrap_err();
    assert_eq!((e.kind, e.path.as_str()), (Schema, "shaft"), "{e}");
    assert!(
        e.message
            .contains("expected an array of tables ([[shaft]]), found a number"),
        "{e}"
    );
    expect_error(
        &edited("type = \"floating_bush\"", "type = \"ball\""),
        Reference,
        "bearing[compressor_bearing].type",
        &["\"ball\"", "floating_bush, plain_journal, linear"],
    );
    expect_error(
        &edited("material = \"steel\"", "material = \"titanium\""),
        Reference,
        "shaft[1].material",
        &["\"titanium\"", "defined materials: steel"],
    );
    expect_error(
        &edited("ring_speed = \"ratio\" ", "ring_speed = \"fixed\" "),
        Reference,
        "bearing[compressor_bearing].ring_speed",
        &["\"fixed\"", "torque_balance"],
    );
    expect_error(
        &edited("name = \"thrust_collar\"", "name = \"compressor_nut\""),
        Duplicate,
        "disk[compressor_nut].name",
        &["duplicate disk name \"compressor_nut\""],
    );
    expect_error(
        &edited(
            "inner_clearance_diametral = \"2.0 mil\"",
            "inner_clearance_diametral = \"2.0 mil\"\ninner_clearance_radial = \"1 mil\"",
        ),
        Conflict,
        "bearing[compressor_bearing]",
        &["inner_clearance_radial or inner_clearance_diametral, not both"],
    );
    expect_error(
        &edited("inner_clearance_diametral = \"2.0 mil\"", ""),
        Conflict,
        "bearing[compressor_bearing]",
        &["missing inner_clearance_radial or inner_clearance_diametral"],
    );
    expect_error(
        &edited(
            "ring_speed = \"ratio\" ",
            "ring_speed = \"torque_balance\" ",
        ),
        Conflict,
        "bearing[compressor_bearing].ring_speed_ratio",
        &["only to ring_speed = \"ratio\""],
    );
    expect_error(
        &edited(
            "shear_modulus = \"11.5e6 psi\"",
            "shear_modulus = \"11.5e6 psi\"\npoisson_ratio = 0.3",
        ),
        Conflict,
        "material.steel",
        &["not both"],
    );
    let e = parse_model_str(
        "[model]\nname = \"x\"\n[[shaft]\n",
        ModelFormat::Toml,
        "broken.toml",
    )
    .unwrap_err();
    assert_eq!(e.kind, Syntax);
    assert!(e.message.starts_with("broken.toml: invalid TOML"), "{e}");
    let e = parse_model_str(
        "{\"model\": {\"name\": \"x\"}, \"shaft\": []}",
        ModelFormat::Json,
        "empty.json",
    )
    .unwrap_err();
    assert_eq!((e.kind, e.path.as_str()), (Schema, "shaft"), "{e}");
    // JSON with a repeated key: the last value wins (documented in docs/model-file.md)
    let json = std::fs::read_to_string(example_path("reference-turbo.json")).unwrap();
    let twice = json.replacen("\"elements\": 10", "\"elements\": 10, \"elements\": 5", 1);
    let m = parse_model_str(&twice, ModelFormat::Json, "dup.json").unwrap();
    assert_eq!(m.shaft[0].elements, 5);
    let e = parse_model_str(
        "{\"model\": {\"name\": \"x\"},",
        ModelFormat::Json,
        "cut.json",
    )
    .unwrap_err();
    assert_eq!(e.kind, Syntax, "{e}");
    let e = load_model_file(std::path::Path::new("no/such/model.toml")).unwrap_err();
    assert_eq!(e.kind, Io, "{e}");
    assert!(
        e.message.starts_with("no/such/model.toml: cannot read"),
        "{e}"
    );
}

#[test]
fn bearing_variants_and_options() {
    // seized ring, torque-balance ring speed, radial clearances
    let text = edited(
        "inner_clearance_diametral = \"2.0 mil\"",
        "inner_clearance_radial = \"1.0 mil\"\nseized = true",
    )
    .replacen(
        "ring_speed = \"ratio\" ",
        "ring_speed = \"torque_balance\" ",
        1,
    )
    .replacen("ring_speed_ratio = 0.20\n", "\n", 1);
    let m = parse_model_str(&text, ModelFormat::Toml, "variant.toml").unwrap();
    let BearingKind::FloatingBush(fb) = &m.bearings[0].kind else {
        panic!()
    };
    assert_eq!(fb.ring_speed, RingSpeed::TorqueBalance);
    assert!(fb.seized);
    assert_rel!(fb.inner_clearance, 25.4e-6, 1e-12);

    // linear table rows out of order, and constants mixed with a table
    let base = "[model]\nname = \"t\"\n[material.s]\nyoungs_modulus = \"200 GPa\"\npoisson_ratio = 0.3\ndensity = \"7800 kg/m^3\"\n\
                [[shaft]]\nlength = \"1 m\"\nouter_diameter = \"20 mm\"\nmaterial = \"s\"\nelements = 2\n[[bearing]]\nname = \"b\"\nz = \"0 m\"\ntype = \"linear\"\n";
    let rows = "table = [{speed = \"2000 rpm\", kxx = \"1 N/m\"}, {speed = \"1000 rpm\", kxx = \"2 N/m\"}]\n";
    expect_error(
        &format!("{base}{rows}").replace("edited", "x"),
        ModelErrorKind::Range,
        "bearing[b].table[2].speed",
        &["previous row"],
    );
    let mixed = format!("{base}kxx = \"1 N/m\"\ntable = [{{speed = \"0 rpm\"}}]\n");
    expect_error(
        &mixed,
        ModelErrorKind::Conflict,
        "bearing[b]",
        &["not both"],
    );
    let bad_row = format!("{base}table = [{{speed = \"0 rpm\", kzz = \"1 N/m\"}}]\n");
    expect_error(
        &bad_row,
        ModelErrorKind::UnknownKey,
        "bearing[b].table[1]",
        &["`kzz`"],
    );
    let damping_unit = format!("{base}cxx = \"1 N/m\"\n");
    expect_error(
        &damping_unit,
        ModelErrorKind::Unit,
        "bearing[b].cxx",
        &["expected a damping coefficient"],
    );
    let m = parse_model_str(
        &format!("{base}kxy = \"25000lbf/in\"\n"),
        ModelFormat::Toml,
        "ok.toml",
    )
    .unwrap();
    let BearingKind::Linear(lb) = &m.bearings[0].kind else {
        panic!()
    };
    assert_rel!(lb.table[0].k[0][1], 25000.0 * 175.126835246, 1e-9);
    assert_eq!(m.shaft[0].label, "section_1");
}

/// Rubs: the reference's two wheel-tip rubs in SI, defaults for the optional fields, and range
/// errors that name the field.
#[test]
fn rubs_parse_with_units_and_defaults_and_reject_bad_values() {
    let m = reference_model();
    assert_eq!(m.rubs.len(), 2);
    let c = &m.rubs[0];
    assert_eq!(c.name, "compressor_wheel_tip");
    assert!(close(c.z, 1.17 * 0.0254, 1e-12));
    assert!(close(c.clearance, 12.0 * 25.4e-6, 1e-12));
    assert!(close(c.radius, 0.9 * 0.0254, 1e-12));
    assert!(close(c.friction_coefficient, 0.2, 1e-12));
    // Not given: the film contact model's penalty stiffness.
    assert!(close(
        c.contact_stiffness,
        turborotor::bearing::film::FilmOptions::default().contact_stiffness,
        1e-12
    ));
    expect_error(
        &edited(
            "radial_clearance = \"12 mil\"",
            "radial_clearance = \"-12 mil\"",
        ),
        ModelErrorKind::Range,
        "rub[compressor_wheel_tip].radial_clearance",
        &["\"-12 mil\"", "must be > 0"],
    );
    expect_error(
        &edited("friction_coefficient = 0.2", "friction_coefficient = -0.1"),
        ModelErrorKind::Range,
        "rub[compressor_wheel_tip].friction_coefficient",
        &["must be >= 0"],
    );
}
