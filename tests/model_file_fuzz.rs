//! Mutation fuzzing of the model-file parser: random edits of the example models in TOML and JSON
//! never panic it, every accepted model satisfies what validation promises, random strings never
//! panic the unit parser, and deep nesting is refused instead of overflowing the stack.

use turborotor::model::*;

fn example_path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/models")
        .join(name)
}

/// Small deterministic PRNG (xorshift64*), so the fuzz test is reproducible without dependencies.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const FRAGMENTS: &[&str] = &[
    "\"",
    "'",
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    "=",
    ",",
    "\n",
    " ",
    "#",
    "-",
    "+",
    ".",
    "e",
    "^",
    "*",
    "/",
    "(",
    ")",
    "0",
    "1",
    "9",
    "nan",
    "inf",
    "-inf",
    "1e999",
    "1e-999",
    "true",
    "\u{b5}",
    "\u{b0}C",
    "\u{0}",
    "\"0 in\"",
    "\"-1 in\"",
    "\"1e308 in\"",
    "\"5 lbf\"",
    "\"2 mil\"",
    "\"1 in^12\"",
    "\"1 (((in\"",
    "\"1 degC/s\"",
    "\"\"",
    "18446744073709551616",
    "-0",
    "[[shaft]]\n",
    "[[disk]]\n",
    "[[bearing]]\n",
    "[material.x]\n",
    "elements = 0\n",
    "elements = 1000\n",
    "type = \"linear\"\n",
    "type = \"plain_journal\"\n",
    "table = [{speed = \"1 rpm\"}]\n",
    "table = 3\n",
    "z = \"5 in\"\n",
    "seized = 1\n",
    "ring_speed = \"torque_balance\"\n",
    "inner_diameter = \"0.3 in\"\n",
    "poisson_ratio = 0.3\n",
    "1970-01-01T00:00:00Z",
    "name = \"compressor_nut\"\n",
];

const QUANTITY_WORDS: &[&str] = &[
    "in",
    "mil",
    "lb",
    "lbf",
    "psi",
    "oz*in",
    "lb*in^2",
    "lbf/in",
    "rpm",
    "deg",
    "mPa*s",
    "ureyn",
    "micro-reyn",
    "degF",
    "K",
    "Hz",
    "kg*m^2",
    "N*s/m",
    "s-1",
    "lbf-s/in",
    "^",
    "^-",
    "(",
    "1/",
    "/",
    "*",
    "-",
    ".",
    "..",
    "e",
    "E5",
    "furlong",
    "\u{3bc}m",
    "°",
    "° C",
];

/// One random edit of the text (on characters, so the result stays valid UTF-8).
fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    match rng.below(8) {
        0 => {
            // overwrite a character
            if !chars.is_empty() {
                let i = rng.below(chars.len());
                let f: Vec<char> = rng.pick(FRAGMENTS).chars().collect();
                chars[i] = *f.first().unwrap_or(&'x');
            }
        }
        1 => {
            // delete a span
            if !chars.is_empty() {
                let i = rng.below(chars.len());
                let n = 1 + rng.below(40);
                chars.drain(i..(i + n).min(chars.len()));
            }
        }
        2 => {
            // insert a fragment
            let i = rng.below(chars.len() + 1);
            let f = rng.pick(FRAGMENTS);
            chars.splice(i..i, f.chars());
        }
        3 | 4 => {
            // rewrite the inside of a quoted value with random quantity-like text
            let quotes: Vec<usize> = (0..chars.len()).filter(|&i| chars[i] == '"').collect();
            if quotes.len() >= 2 {
                let k = rng.below(quotes.len() - 1);
                let (a, b) = (quotes[k] + 1, quotes[k + 1]);
                let mut s = String::new();
                for _ in 0..1 + rng.below(4) {
                    match rng.below(3) {
                        0 => s.push_str(&format!("{}", rng.next() as i64 as f64 / 1e12)),
                        1 => s.push_str(rng.pick(QUANTITY_WORDS)),
                        _ => s.push(' '),
                    }
                }
                chars.splice(a..b, s.chars());
            }
        }
        5 => {
            // duplicate, delete or swap whole lines
            let mut lines: Vec<String> = chars
                .iter()
                .collect::<String>()
                .lines()
                .map(String::from)
                .collect();
            if !lines.is_empty() {
                let i = rng.below(lines.len());
                let j = rng.below(lines.len());
                match rng.below(3) {
                    0 => {
                        let l = lines[i].clone();
                        lines.insert(j, l)
                    }
                    1 => {
                        lines.remove(i);
                    }
                    _ => lines.swap(i, j),
                }
            }
            chars = lines.join("\n").chars().collect();
        }
        6 => {
            // truncate
            let n = rng.below(chars.len() + 1);
            chars.truncate(n);
        }
        _ => {
            // replace a number (digits) with an extreme or odd one
            let digits: Vec<usize> = (0..chars.len())
                .filter(|&i| chars[i].is_ascii_digit())
                .collect();
            if !digits.is_empty() {
                let i = digits[rng.below(digits.len())];
                let f = rng.pick(&["0", "-1", "1e999", "1e-320", "999999999999", "0.5", "2"]);
                chars.splice(i..i + 1, f.chars());
            }
        }
    }
    chars.into_iter().collect()
}

/// Properties every accepted model must have (what validation promises downstream code).
fn assert_valid(m: &RotorModel, input: &str) {
    let ctx = || format!("accepted model violates a guarantee; input:\n{input}");
    assert!(!m.shaft.is_empty(), "{}", ctx());
    for s in &m.shaft {
        assert!(s.length > 0.0 && s.length.is_finite(), "{}", ctx());
        assert!(
            s.elements >= 1 && s.elements <= MAX_ELEMENTS_PER_SECTION,
            "{}",
            ctx()
        );
        assert!(
            s.inner_diameter >= 0.0 && s.inner_diameter < s.stiffness_diameter,
            "{}",
            ctx()
        );
        assert!(
            s.stiffness_diameter <= s.outer_diameter && s.outer_diameter.is_finite(),
            "{}",
            ctx()
        );
        let nu = s.material.poisson_ratio();
        assert!(
            nu > -1.0 && nu < 0.5 && s.material.density > 0.0,
            "{}",
            ctx()
        );
        assert!(
            s.material.youngs_modulus > 0.0 && s.material.youngs_modulus.is_finite(),
            "{}",
            ctx()
        );
    }
    let at_station = |z: f64| m.station_index(z).is_some();
    for d in &m.disks {
        assert!(
            at_station(d.z)
                && d.mass > 0.0
                && d.polar_inertia >= 0.0
                && d.transverse_inertia >= 0.0,
            "{}",
            ctx()
        );
        assert!((0.0..=1.0).contains(&d.gyroscopic_factor), "{}", ctx());
    }
    for b in &m.bearings {
        assert!(at_station(b.z), "{}", ctx());
        match &b.kind {
            BearingKind::FloatingBush(f) => {
                for v in [
                    f.journal_diameter,
                    f.inner_length,
                    f.inner_clearance,
                    f.ring_outer_diameter,
                    f.outer_length,
                    f.outer_clearance,
                    f.ring_mass,
                    f.ring_polar_inertia,
                    f.inner_viscosity,
                    f.outer_viscosity,
                ] {
                    assert!(v > 0.0 && v.is_finite(), "{}", ctx());
                }
                if let RingSpeed::Ratio(r) = f.ring_speed {
                    assert!(r > 0.0 && r < 1.0, "{}", ctx());
                }
            }
            BearingKind::PlainJournal(p) => {
                for v in [p.diameter, p.length, p.clearance, p.viscosity] {
                    assert!(v > 0.0 && v.is_finite(), "{}", ctx());
                }
            }
            BearingKind::Linear(l) => {
                assert!(!l.table.is_empty(), "{}", ctx());
                assert!(
                    l.table.windows(2).all(|w| w[0].speed < w[1].speed),
                    "{}",
                    ctx()
                );
                for row in &l.table {
                    assert!(
                        row.k
                            .iter()
                            .chain(row.c.iter())
                            .flatten()
                            .all(|v| v.is_finite()),
                        "{}",
                        ctx()
                    );
                }
            }
        }
    }
    for u in &m.unbalances {
        assert!(
            at_station(u.z) && u.magnitude >= 0.0 && u.phase.is_finite(),
            "{}",
            ctx()
        );
    }
    for a in &m.alford {
        assert!(at_station(a.z) && a.law.k.is_finite(), "{}", ctx());
    }
    for r in &m.regions {
        assert!(r.from < r.to, "{}", ctx());
    }
    for p in &m.probes {
        assert!(at_station(p.z), "{}", ctx());
    }
}

fn fuzz(seed: u64, base: &str, format: ModelFormat, iterations: usize) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut accepted, mut rejected) = (0, 0);
    for _ in 0..iterations {
        let mut text = base.to_string();
        for _ in 0..1 + rng.below(4) {
            text = mutate(&text, &mut rng);
        }
        let result = std::panic::catch_unwind(|| parse_model_str(&text, format, "fuzz"));
        match result {
            Err(_) => panic!("parser panicked on input:\n{text}"),
            Ok(Ok(model)) => {
                assert_valid(&model, &text);
                accepted += 1;
            }
            Ok(Err(e)) => {
                assert!(e.message.starts_with("fuzz: "), "{e}");
                rejected += 1;
            }
        }
    }
    (accepted, rejected)
}

#[test]
fn fuzzed_model_files_never_panic_and_accepted_ones_are_valid() {
    let (a, r) = fuzz(
        0x5eed_1234_abcd_0001,
        REFERENCE_TURBO_TOML,
        ModelFormat::Toml,
        2000,
    );
    // The mutations must exercise both outcomes, or the test is not testing anything.
    assert!(a > 100 && r > 1000, "accepted {a}, rejected {r}");
    let json = std::fs::read_to_string(example_path("reference-turbo.json")).unwrap();
    let (a, r) = fuzz(0x5eed_1234_abcd_0002, &json, ModelFormat::Json, 700);
    // JSON is less forgiving of edits than TOML: fewer mutants stay valid.
    assert!(a > 10 && r > 350, "accepted {a}, rejected {r}");
    let plain = std::fs::read_to_string(example_path("plain-journal-rotor.toml")).unwrap();
    fuzz(0x5eed_1234_abcd_0003, &plain, ModelFormat::Toml, 600);
    // Oil table and film temperatures (the parser computes viscosities from them).
    let oil =
        std::fs::read_to_string(example_path("reference-turbo-oil-temperature.toml")).unwrap();
    let (a, r) = fuzz(0x5eed_1234_abcd_0004, &oil, ModelFormat::Toml, 600);
    assert!(a > 20 && r > 200, "accepted {a}, rejected {r}");
}

#[test]
fn random_strings_never_panic_the_unit_parser() {
    use turborotor::units::{parse_quantity, Quantity};
    let mut rng = Rng(0xfeed_beef_0000_0042);
    let kinds = [
        Quantity::Length,
        Quantity::AngularSpeed,
        Quantity::Frequency,
        Quantity::Temperature,
        Quantity::Dimensionless,
        Quantity::Viscosity,
        Quantity::Angle,
    ];
    for _ in 0..20000 {
        let mut s = String::new();
        for _ in 0..rng.below(6) {
            match rng.below(4) {
                0 => s.push_str(&format!("{}", (rng.next() % 2000) as f64 / 7.0 - 100.0)),
                1 | 2 => s.push_str(rng.pick(QUANTITY_WORDS)),
                _ => s.push_str(rng.pick(FRAGMENTS)),
            }
        }
        let q = kinds[rng.below(kinds.len())];
        let r = std::panic::catch_unwind(|| parse_quantity(&s, q));
        match r {
            Err(_) => panic!("unit parser panicked on {s:?}"),
            Ok(Ok(v)) => assert!(v.is_finite(), "{s:?} -> {v}"),
            Ok(Err(e)) => assert!(!e.to_string().is_empty()),
        }
    }
}

#[test]
fn deeply_nested_input_is_rejected_not_overflowing_the_stack() {
    let n = 100_000;
    let arrays = format!("a = {}{}", "[".repeat(n), "]".repeat(n));
    let tables = format!("a = {}1{}", "{b=".repeat(n), "}".repeat(n));
    for text in [arrays, tables] {
        let e = parse_model_str(&text, ModelFormat::Toml, "deep.toml").unwrap_err();
        assert_eq!(e.kind, ModelErrorKind::Syntax, "{e}");
    }
    let json = format!("{}{}", "[".repeat(n), "]".repeat(n));
    let e = parse_model_str(&json, ModelFormat::Json, "deep.json").unwrap_err();
    assert_eq!(e.kind, ModelErrorKind::Syntax, "{e}");
    let e = parse_model_str("[1, 2]", ModelFormat::Json, "array.json").unwrap_err();
    assert_eq!(e.kind, ModelErrorKind::Schema, "{e}");
}
