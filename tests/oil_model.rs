//! Oil viscosity from film temperatures in model files: the `[oil]` table (Walther law and density
//! law), `inner_temperature` / `outer_temperature` / `temperature` in bearings, the recorded
//! `film_temperatures`, and the errors.

use turborotor::model::*;

const KELVIN: f64 = 273.15;

/// validation.md S6 oil: Walther fit to nu40 = 60 cSt and nu100 = 10 cSt. No density_expansion,
/// so the default 6.5e-4 1/K applies.
const S6_OIL: &str = "[oil]
name = \"S6\"
viscosity_1 = \"60 cSt\"
temperature_1 = \"40 degC\"
viscosity_2 = \"10 cSt\"
temperature_2 = \"100 degC\"
density_15c = \"870 kg/m^3\"
";

const COMPRESSOR_VISCOSITIES: &str = "inner_viscosity = \"4.820 mPa*s\"      # 0.6991 micro-reyn
outer_viscosity = \"11.580 mPa*s\"     # 1.6795 micro-reyn";

fn example_path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/models")
        .join(name)
}

/// The reference model with `oil` inserted at the top (before `[model]`, so that it is a top-level
/// key) and the compressor bearing's two viscosity lines replaced by `films`.
fn with_oil(oil: &str, films: &str) -> String {
    assert!(REFERENCE_TURBO_TOML.contains(COMPRESSOR_VISCOSITIES));
    REFERENCE_TURBO_TOML
        .replacen(COMPRESSOR_VISCOSITIES, films, 1)
        .replacen("[model]", &format!("{oil}\n[model]"), 1)
}

fn parse(text: &str) -> RotorModel {
    parse_model_str(text, ModelFormat::Toml, "oil.toml").unwrap_or_else(|e| panic!("{e}"))
}

fn compressor(m: &RotorModel) -> &FloatingBush {
    match &m.bearings[0].kind {
        BearingKind::FloatingBush(fb) => fb,
        other => panic!("compressor bearing is {other:?}"),
    }
}

fn expect_error(text: &str, kind: ModelErrorKind, path: &str, needles: &[&str]) -> ModelError {
    let e = parse_model_str(text, ModelFormat::Toml, "oil.toml")
        .expect_err("the model must be rejected");
    assert_eq!(e.kind, kind, "{e}");
    assert_eq!(e.path, path, "{e}");
    assert!(e.message.starts_with("oil.toml: "), "{e}");
    assert!(e.message.contains(path), "{e}");
    for n in needles {
        assert!(e.message.contains(n), "message lacks {n:?}: {e}");
    }
    e
}

#[test]
fn s6_thermal_viscosity_ratios_through_a_model_file() {
    // validation.md S6: inner/outer film temperatures 120/100, 140/105, 160/110 degC give
    // mu_o/mu_i = 1.50, 1.89, 2.27 (Walther nu, rho = rho_15 [1 - 6.5e-4 (T - 15 degC)]).
    for (ti, to, ratio) in [(120, 100, "1.50"), (140, 105, "1.89"), (160, 110, "2.27")] {
        let films = format!("inner_temperature = \"{ti} degC\"\nouter_temperature = \"{to} degC\"");
        let m = parse(&with_oil(S6_OIL, &films));
        let fb = compressor(&m);
        let got = fb.outer_viscosity / fb.inner_viscosity;
        assert_eq!(
            format!("{got:.2}"),
            ratio,
            "{ti}/{to} degC: mu_o/mu_i = {got}"
        );
        assert!(fb.inner_viscosity < fb.outer_viscosity);
        let oil = m.oil.as_ref().expect("oil recorded");
        assert_eq!(oil.density_expansion, DEFAULT_DENSITY_EXPANSION);
        assert_eq!(DEFAULT_DENSITY_EXPANSION, 6.5e-4);
        assert_eq!(
            m.film_temperatures,
            vec![FilmTemperatures {
                bearing: "compressor_bearing".into(),
                inner: Some(ti as f64 + KELVIN),
                outer: Some(to as f64 + KELVIN),
            }]
        );
    }
}

#[test]
fn viscosity_at_a_catalogue_point_is_density_times_catalogue_value() {
    let films = "inner_temperature = \"40 degC\"\nouter_temperature = \"100 degC\"";
    let m = parse(&with_oil(S6_OIL, films));
    let fb = compressor(&m);
    let rho = |t: f64| 870.0 * (1.0 - 6.5e-4 * (t - 15.0));
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(
        rel(fb.inner_viscosity, rho(40.0) * 60e-6) < 1e-12,
        "{}",
        fb.inner_viscosity
    );
    assert!(
        rel(fb.outer_viscosity, rho(100.0) * 10e-6) < 1e-12,
        "{}",
        fb.outer_viscosity
    );

    // The oil is stored in SI: kelvin and m^2/s.
    let oil = m.oil.as_ref().unwrap();
    assert_eq!(oil.name, "S6");
    assert!(rel(oil.points[0].temperature, 313.15) < 1e-15);
    assert!(rel(oil.points[0].kinematic_viscosity, 60e-6) < 1e-15);
    assert!(rel(oil.points[1].temperature, 373.15) < 1e-15);
    assert!(rel(oil.points[1].kinematic_viscosity, 10e-6) < 1e-15);
    assert_eq!(oil.density_15c, 870.0);

    // Any temperature or kinematic-viscosity unit gives the same model.
    let other_units = S6_OIL
        .replace("\"60 cSt\"", "\"0.6 St\"")
        .replace("\"10 cSt\"", "\"10 mm^2/s\"")
        .replace("\"40 degC\"", "\"104 degF\"")
        .replace("\"100 degC\"", "\"373.15 K\"");
    let films_f = "inner_temperature = \"104 degF\"\nouter_temperature = \"373.15 K\"";
    let m2 = parse(&with_oil(&other_units, films_f));
    let fb2 = compressor(&m2);
    assert!(rel(fb2.inner_viscosity, fb.inner_viscosity) < 1e-12);
    assert!(rel(fb2.outer_viscosity, fb.outer_viscosity) < 1e-12);
}

#[test]
fn stored_temperatures_recompute_the_stored_viscosities() {
    // What a later oil-temperature input will do: refit from `oil`, evaluate at the recorded
    // temperatures, and get the parser's viscosities back.
    let m = load_model_file(&example_path("reference-turbo-oil-temperature.toml")).unwrap();
    let oil = m.oil.as_ref().expect("example has an oil");
    assert_eq!(m.film_temperatures.len(), 2);
    for ft in &m.film_temperatures {
        let b = m.bearings.iter().find(|b| b.name == ft.bearing).unwrap();
        let BearingKind::FloatingBush(fb) = &b.kind else {
            panic!("floating bush")
        };
        let (ti, to) = (ft.inner.unwrap(), ft.outer.unwrap());
        assert_eq!(oil.dynamic_viscosity(ti).unwrap(), fb.inner_viscosity);
        assert_eq!(oil.dynamic_viscosity(to).unwrap(), fb.outer_viscosity);
    }
}

#[test]
fn example_oil_model_is_the_reference_apart_from_viscosities() {
    let m = load_model_file(&example_path("reference-turbo-oil-temperature.toml")).unwrap();
    let oil = m.oil.clone().expect("example has an oil");
    assert_eq!(oil.name, "5W-30-like");
    assert_eq!(oil.density_15c, 855.0);
    assert_eq!(oil.density_expansion, 6.5e-4);
    let t = |c: f64| Some(c + KELVIN);
    assert_eq!(
        m.film_temperatures,
        vec![
            FilmTemperatures {
                bearing: "compressor_bearing".into(),
                inner: t(130.0),
                outer: t(110.0),
            },
            FilmTemperatures {
                bearing: "turbine_bearing".into(),
                inner: t(150.0),
                outer: t(120.0),
            },
        ]
    );
    // The viscosities the file's comments quote [mPa s], to the 4 digits given there.
    let expected = [(4.999, 7.214), (3.657, 5.959)];
    let reference = reference_model();
    let mut restored = m.clone();
    for (i, b) in restored.bearings.iter_mut().enumerate() {
        let BearingKind::FloatingBush(fb) = &mut b.kind else {
            panic!("floating bush")
        };
        let (mi, mo) = expected[i];
        assert!(
            (fb.inner_viscosity * 1e3 - mi).abs() < 6e-4,
            "{}",
            fb.inner_viscosity
        );
        assert!(
            (fb.outer_viscosity * 1e3 - mo).abs() < 6e-4,
            "{}",
            fb.outer_viscosity
        );
        assert!(fb.outer_viscosity > fb.inner_viscosity, "inner film hotter");
        let BearingKind::FloatingBush(rb) = &reference.bearings[i].kind else {
            panic!("reference floating bush")
        };
        fb.inner_viscosity = rb.inner_viscosity;
        fb.outer_viscosity = rb.outer_viscosity;
    }
    restored.name = reference.name.clone();
    restored.description = reference.description.clone();
    restored.oil = None;
    restored.film_temperatures = vec![];
    assert_eq!(restored, reference);

    // The same tree written as JSON gives the identical model.
    let text =
        std::fs::read_to_string(example_path("reference-turbo-oil-temperature.toml")).unwrap();
    let tree: serde_json::Value = toml::from_str(&text).unwrap();
    let json = serde_json::to_string_pretty(&tree).unwrap();
    let from_json = parse_model_str(&json, ModelFormat::Json, "oil.json").unwrap();
    assert_eq!(from_json, m);
}

#[test]
fn reference_model_is_unchanged_and_old_serialized_models_still_load() {
    let m = reference_model();
    assert_eq!(m.oil, None);
    assert!(m.film_temperatures.is_empty());
    let fb = compressor(&m);
    assert!((fb.inner_viscosity / 4.820e-3 - 1.0).abs() < 1e-15);
    assert!((fb.outer_viscosity / 11.580e-3 - 1.0).abs() < 1e-15);
    // A model serialized before `oil` and `film_temperatures` existed deserializes (serde default).
    let mut tree = serde_json::to_value(&m).unwrap();
    let obj = tree.as_object_mut().unwrap();
    assert!(obj.remove("oil").is_some() && obj.remove("film_temperatures").is_some());
    let back: RotorModel = serde_json::from_value(tree).unwrap();
    assert_eq!(back, m);
}

#[test]
fn mixed_films_and_plain_journals() {
    // Inner film direct, outer from temperature: only the outer temperature is recorded.
    let films = "inner_viscosity = \"4.820 mPa*s\"\nouter_temperature = \"100 degC\"";
    let m = parse(&with_oil(S6_OIL, films));
    assert_eq!(
        compressor(&m).inner_viscosity,
        compressor(&reference_model()).inner_viscosity
    );
    assert_eq!(m.film_temperatures[0].inner, None);
    assert_eq!(m.film_temperatures[0].outer, Some(100.0 + KELVIN));

    // An [oil] nobody uses is kept and changes nothing else.
    let m = parse(&with_oil(S6_OIL, COMPRESSOR_VISCOSITIES));
    assert!(m.oil.is_some() && m.film_temperatures.is_empty());
    assert_eq!(compressor(&m), compressor(&reference_model()));

    // Plain journal: `temperature` instead of `viscosity`.
    let text = std::fs::read_to_string(example_path("plain-journal-rotor.toml")).unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("viscosity = "))
        .expect("plain journal viscosity line")
        .to_string();
    let edited = format!(
        "{S6_OIL}\n{}",
        text.replacen(&line, "temperature = \"100 degC\"", 1)
    );
    let m = parse(&edited);
    let BearingKind::PlainJournal(pj) = &m.bearings[0].kind else {
        panic!("plain journal")
    };
    let rho100 = 870.0 * (1.0 - 6.5e-4 * 85.0);
    assert!((pj.viscosity - rho100 * 10e-6).abs() < 1e-12 * pj.viscosity);
    assert_eq!(
        m.film_temperatures,
        vec![FilmTemperatures {
            bearing: m.bearings[0].name.clone(),
            inner: Some(100.0 + KELVIN),
            outer: None,
        }]
    );
    let both = format!(
        "{S6_OIL}\n{}",
        text.replacen(&line, &format!("{line}\ntemperature = \"100 degC\""), 1)
    );
    let path = format!("bearing[{}]", m.bearings[0].name);
    expect_error(
        &both,
        ModelErrorKind::Conflict,
        &path,
        &["give either viscosity or temperature, not both"],
    );
    let neither = text.replacen(&line, "", 1);
    expect_error(
        &neither,
        ModelErrorKind::Conflict,
        &path,
        &["missing viscosity or temperature"],
    );
    let no_oil = text.replacen(&line, "temperature = \"100 degC\"", 1);
    expect_error(
        &no_oil,
        ModelErrorKind::Conflict,
        &format!("{path}.temperature"),
        &[
            "\"100 degC\"",
            "needs an [oil] table",
            "or give viscosity directly",
        ],
    );
}

#[test]
fn film_temperature_errors() {
    use ModelErrorKind::*;
    let cb = "bearing[compressor_bearing]";
    // A temperature without an [oil] table.
    expect_error(
        &with_oil(
            "",
            "inner_temperature = \"120 degC\"\nouter_viscosity = \"11.58 mPa*s\"",
        ),
        Conflict,
        &format!("{cb}.inner_temperature"),
        &["\"120 degC\"", "needs an [oil] table", "inner_viscosity"],
    );
    // Both, and neither.
    expect_error(
        &with_oil(
            S6_OIL,
            "inner_temperature = \"120 degC\"\ninner_viscosity = \"5 mPa*s\"\nouter_temperature = \"100 degC\"",
        ),
        Conflict,
        cb,
        &["give either inner_viscosity or inner_temperature, not both"],
    );
    expect_error(
        &with_oil(S6_OIL, "inner_temperature = \"120 degC\""),
        Conflict,
        cb,
        &["missing outer_viscosity or outer_temperature"],
    );
    // Outside the sane range, in any unit.
    expect_error(
        &with_oil(
            S6_OIL,
            "inner_temperature = \"350 degC\"\nouter_temperature = \"100 degC\"",
        ),
        Range,
        &format!("{cb}.inner_temperature"),
        &[
            "\"350 degC\"",
            "623.15 K",
            "outside the allowed range -40 to 300 degC (233.15 to 573.15 K)",
        ],
    );
    expect_error(
        &with_oil(
            S6_OIL,
            "inner_temperature = \"120 degC\"\nouter_temperature = \"-50 degF\"",
        ),
        Range,
        &format!("{cb}.outer_temperature"),
        &["\"-50 degF\"", "-40 to 300 degC"],
    );
    // Not a temperature, or no unit.
    expect_error(
        &with_oil(
            S6_OIL,
            "inner_temperature = \"120 cSt\"\nouter_temperature = \"100 degC\"",
        ),
        Unit,
        &format!("{cb}.inner_temperature"),
        &["expected a temperature"],
    );
    expect_error(
        &with_oil(
            S6_OIL,
            "inner_temperature = 120\nouter_temperature = \"100 degC\"",
        ),
        Unit,
        &format!("{cb}.inner_temperature"),
        &["has no unit"],
    );
    // The boundaries themselves are allowed.
    parse(&with_oil(
        S6_OIL,
        "inner_temperature = \"300 degC\"\nouter_temperature = \"-40 degC\"",
    ));
}

#[test]
fn oil_table_errors() {
    use ModelErrorKind::*;
    let films = "inner_temperature = \"120 degC\"\nouter_temperature = \"100 degC\"";
    let oil = |from: &str, to: &str| {
        assert!(S6_OIL.contains(from), "{from}");
        with_oil(&S6_OIL.replacen(from, to, 1), films)
    };
    // A fit that fails: viscosity rising with temperature, or equal at both points.
    expect_error(
        &oil("\"10 cSt\"", "\"70 cSt\""),
        Range,
        "oil.viscosity_2",
        &[
            "\"60 cSt\"",
            "\"40 degC\"",
            "\"70 cSt\"",
            "\"100 degC\"",
            "must fall as the temperature rises",
        ],
    );
    expect_error(
        &oil("\"10 cSt\"", "\"60 cSt\""),
        Range,
        "oil.viscosity_2",
        &["must fall as the temperature rises"],
    );
    expect_error(
        &oil("\"100 degC\"", "\"104.5 degF\""),
        Range,
        "oil.temperature_2",
        &[
            "\"104.5 degF\"",
            "within 1 K of temperature_1 = \"40 degC\"",
        ],
    );
    // Points in either order are fine.
    let swapped = S6_OIL
        .replace("\"60 cSt\"", "\"X\"")
        .replace("\"10 cSt\"", "\"60 cSt\"")
        .replace("\"X\"", "\"10 cSt\"")
        .replace("\"40 degC\"", "\"Y\"")
        .replace("\"100 degC\"", "\"40 degC\"")
        .replace("\"Y\"", "\"100 degC\"");
    let a = parse(&with_oil(S6_OIL, films));
    let b = parse(&with_oil(&swapped, films));
    let rel = |x: f64, y: f64| (x - y).abs() / y;
    assert!(
        rel(
            compressor(&a).inner_viscosity,
            compressor(&b).inner_viscosity
        ) < 1e-12
    );
    // Ranges of the catalogue values.
    expect_error(
        &oil("\"40 degC\"", "\"-41 degC\""),
        Range,
        "oil.temperature_1",
        &["\"-41 degC\"", "232.15 K", "-40 to 300 degC"],
    );
    expect_error(
        &oil("\"10 cSt\"", "\"1 cSt\""),
        Range,
        "oil.viscosity_2",
        &[
            "\"1 cSt\"",
            "1.000000e-6 m^2/s",
            "outside the allowed range 2 to 100000 cSt",
        ],
    );
    expect_error(
        &oil("\"870 kg/m^3\"", "\"0.87 kg/m^3\""),
        Range,
        "oil.density_15c",
        &[
            "\"0.87 kg/m^3\"",
            "outside the allowed range 500 to 2000 kg/m^3",
        ],
    );
    let alpha = |v: &str| {
        with_oil(
            &S6_OIL.replacen(
                "density_15c",
                &format!("density_expansion = {v}\ndensity_15c"),
                1,
            ),
            films,
        )
    };
    expect_error(
        &alpha("\"0.01 1/K\""),
        Range,
        "oil.density_expansion",
        &["\"0.01 1/K\"", "outside the allowed range 0 to 0.002 1/K"],
    );
    expect_error(
        &alpha("6.5e-4"),
        Unit,
        "oil.density_expansion",
        &["has no unit"],
    );
    expect_error(
        &alpha("\"6.5e-4 1/degC\""),
        Unit,
        "oil.density_expansion",
        &["use K or degR inside compound units"],
    );
    let m = parse(&alpha("\"5e-4 1/K\""));
    assert_eq!(m.oil.unwrap().density_expansion, 5e-4);
    // Units: a dynamic viscosity is not a kinematic one.
    expect_error(
        &oil("\"60 cSt\"", "\"60 cP\""),
        Unit,
        "oil.viscosity_1",
        &["is a dynamic viscosity", "expected a kinematic viscosity"],
    );
    // Schema: unknown and missing keys, wrong value kinds.
    expect_error(
        &oil("name = \"S6\"", "name = \"S6\"\ngrade = \"5W-30\""),
        UnknownKey,
        "oil",
        &["unknown key `grade` in table oil", "`density_15c`"],
    );
    expect_error(
        &oil("density_15c = \"870 kg/m^3\"\n", ""),
        Schema,
        "oil",
        &["missing required key `density_15c`"],
    );
    expect_error(
        &oil("name = \"S6\"", "name = \"\""),
        Schema,
        "oil.name",
        &["must not be empty"],
    );
    expect_error(
        &with_oil("oil = \"5W-30\"", films),
        Schema,
        "oil",
        &["expected a table"],
    );
}
