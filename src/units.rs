//! Quantities with units: parsing "0.25 in", "100 lbf/in", "4.82 mPa*s" into SI values with
//! dimension checks.
//!
//! A quantity text is a number followed by a unit expression: `30e6 psi`, `0.283 lb/in^3`,
//! `100000rpm` (the space is optional), `3 kN*s/m`, `lbf-s/in` style hyphen products. Unit
//! expressions are factors joined by `*`, `.`, `·` or `-` (multiplication) and `/` (division,
//! left-associative: `a/b*c` = `(a/b)*c`, `a/b/c` = `a/(b*c)`), each factor optionally raised to an
//! integer power (`in^3`, `s^-1`), with parentheses for grouping (`J/(kg*K)`) and `1` as a factor
//! (`1/s`). Units come from an explicit table (no automatic SI prefixes, so `mm` is a millimetre and
//! `Pa` a pascal without any guessing); see [`unit_names`].
//!
//! Dimensions are exponent vectors over mass, length, time, temperature and plane angle. Angle is
//! dimensionless in SI but tracked so that:
//! * an [`Quantity::Angle`] needs an angle unit (`deg`, `rad`, `rev`),
//! * [`Quantity::AngularSpeed`] (SI value in rad/s) accepts `rad/s`, `rpm`, `cpm`, `rps`, `Hz`,
//!   `1/s`: cycle units count one revolution as 2 pi rad, so `1 Hz` = `60 rpm` = 2 pi rad/s, and a
//!   bare `1/s` is taken as rad/s;
//! * [`Quantity::Frequency`] (SI value in Hz, cycles per second) accepts the same units: `Hz`,
//!   `cpm`, `rpm` give cycles, `rad/s` is divided by 2 pi, a bare `1/s` counts as Hz.
//!
//! Temperatures with an offset (`degC`, `degF`, `degR`, `°C`, `°F`) are accepted only as the whole
//! unit of a [`Quantity::Temperature`] (SI value in K); `K` may also appear inside compound units.

use std::f64::consts::PI;
use std::fmt;

/// Kinds of physical quantity a caller can ask for. The SI unit of the returned value is given by
/// [`Quantity::si_unit`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    Length,
    Area,
    Mass,
    Time,
    Density,
    /// Pressure, stress and elastic moduli \[Pa\].
    Pressure,
    Force,
    Torque,
    Energy,
    Power,
    Velocity,
    Acceleration,
    /// Translational stiffness \[N/m\].
    Stiffness,
    /// Translational damping \[N s/m\].
    Damping,
    /// Dynamic viscosity \[Pa s\].
    Viscosity,
    /// Kinematic viscosity \[m^2/s\] (oil catalogue values in cSt).
    KinematicViscosity,
    /// Thermal expansion coefficient \[1/K\] (oil density law).
    ThermalExpansion,
    /// Moment of inertia \[kg m^2\].
    Inertia,
    /// Unbalance, mass times eccentricity \[kg m\].
    Unbalance,
    /// Rotational speed \[rad/s\].
    AngularSpeed,
    /// Plane angle \[rad\].
    Angle,
    /// Absolute temperature \[K\].
    Temperature,
    /// Frequency in cycles per second \[Hz\].
    Frequency,
    Dimensionless,
}

/// Every quantity, in the order used to name the dimension of a unit in error messages.
const ALL_QUANTITIES: [Quantity; 24] = [
    Quantity::Length,
    Quantity::Area,
    Quantity::Mass,
    Quantity::Time,
    Quantity::Density,
    Quantity::Pressure,
    Quantity::Force,
    Quantity::Torque,
    Quantity::Energy,
    Quantity::Power,
    Quantity::Velocity,
    Quantity::Acceleration,
    Quantity::Stiffness,
    Quantity::Damping,
    Quantity::Viscosity,
    Quantity::KinematicViscosity,
    Quantity::ThermalExpansion,
    Quantity::Inertia,
    Quantity::Unbalance,
    Quantity::AngularSpeed,
    Quantity::Angle,
    Quantity::Temperature,
    Quantity::Frequency,
    Quantity::Dimensionless,
];

impl Quantity {
    /// Human description with article, for messages: "a length", "a stiffness (force/length)".
    pub fn description(self) -> &'static str {
        match self {
            Quantity::Length => "a length",
            Quantity::Area => "an area",
            Quantity::Mass => "a mass",
            Quantity::Time => "a time",
            Quantity::Density => "a density (mass/length^3)",
            Quantity::Pressure => "a pressure or modulus (force/length^2)",
            Quantity::Force => "a force",
            Quantity::Torque => "a torque (force*length)",
            Quantity::Energy => "an energy",
            Quantity::Power => "a power",
            Quantity::Velocity => "a velocity",
            Quantity::Acceleration => "an acceleration",
            Quantity::Stiffness => "a stiffness (force/length)",
            Quantity::Damping => "a damping coefficient (force*time/length)",
            Quantity::Viscosity => "a dynamic viscosity (pressure*time)",
            Quantity::KinematicViscosity => "a kinematic viscosity (length^2/time)",
            Quantity::ThermalExpansion => "a thermal expansion coefficient (1/temperature)",
            Quantity::Inertia => "a moment of inertia (mass*length^2)",
            Quantity::Unbalance => "an unbalance (mass*length)",
            Quantity::AngularSpeed => "a rotational speed",
            Quantity::Angle => "an angle",
            Quantity::Temperature => "a temperature",
            Quantity::Frequency => "a frequency",
            Quantity::Dimensionless => "a dimensionless number",
        }
    }

    /// The SI unit of values returned by [`parse_quantity`] for this quantity.
    pub fn si_unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Area => "m^2",
            Quantity::Mass => "kg",
            Quantity::Time => "s",
            Quantity::Density => "kg/m^3",
            Quantity::Pressure => "Pa",
            Quantity::Force => "N",
            Quantity::Torque => "N*m",
            Quantity::Energy => "J",
            Quantity::Power => "W",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s^2",
            Quantity::Stiffness => "N/m",
            Quantity::Damping => "N*s/m",
            Quantity::Viscosity => "Pa*s",
            Quantity::KinematicViscosity => "m^2/s",
            Quantity::ThermalExpansion => "1/K",
            Quantity::Inertia => "kg*m^2",
            Quantity::Unbalance => "kg*m",
            Quantity::AngularSpeed => "rad/s",
            Quantity::Angle => "rad",
            Quantity::Temperature => "K",
            Quantity::Frequency => "Hz",
            Quantity::Dimensionless => "",
        }
    }

    /// Physical dimension (angle handled separately by [`Quantity::accepts`]).
    fn dimension(self) -> Dim {
        let d = |m, l, t, k| Dim {
            mass: m,
            length: l,
            time: t,
            temperature: k,
            angle: 0,
        };
        match self {
            Quantity::Length => d(0, 1, 0, 0),
            Quantity::Area => d(0, 2, 0, 0),
            Quantity::Mass => d(1, 0, 0, 0),
            Quantity::Time => d(0, 0, 1, 0),
            Quantity::Density => d(1, -3, 0, 0),
            Quantity::Pressure => d(1, -1, -2, 0),
            Quantity::Force => d(1, 1, -2, 0),
            Quantity::Torque | Quantity::Energy => d(1, 2, -2, 0),
            Quantity::Power => d(1, 2, -3, 0),
            Quantity::Velocity => d(0, 1, -1, 0),
            Quantity::Acceleration => d(0, 1, -2, 0),
            Quantity::Stiffness => d(1, 0, -2, 0),
            Quantity::Damping => d(1, 0, -1, 0),
            Quantity::Viscosity => d(1, -1, -1, 0),
            Quantity::KinematicViscosity => d(0, 2, -1, 0),
            Quantity::ThermalExpansion => d(0, 0, 0, -1),
            Quantity::Inertia => d(1, 2, 0, 0),
            Quantity::Unbalance => d(1, 1, 0, 0),
            Quantity::AngularSpeed | Quantity::Frequency => d(0, 0, -1, 0),
            Quantity::Angle => Dim {
                angle: 1,
                ..Dim::NONE
            },
            Quantity::Temperature => d(0, 0, 0, 1),
            Quantity::Dimensionless => Dim::NONE,
        }
    }

    /// Whether a unit of dimension `dim` can express this quantity.
    fn accepts(self, dim: Dim) -> bool {
        let mut want = self.dimension();
        match self {
            // rad/s, rpm, Hz (angle 1) and a bare 1/s (angle 0) all work.
            Quantity::AngularSpeed | Quantity::Frequency => {
                want.angle = dim.angle;
                dim.angle <= 1 && dim.angle >= 0 && dim == want
            }
            // Everything else must match exactly, angle included: "deg" is not a ratio.
            _ => dim == want,
        }
    }

    /// Whether a bare number (no unit) is acceptable for this quantity.
    pub fn is_dimensionless(self) -> bool {
        self == Quantity::Dimensionless
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

/// Exponents of the base dimensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
struct Dim {
    mass: i32,
    length: i32,
    time: i32,
    temperature: i32,
    angle: i32,
}

impl Dim {
    const NONE: Dim = Dim {
        mass: 0,
        length: 0,
        time: 0,
        temperature: 0,
        angle: 0,
    };

    fn mul(self, o: Dim) -> Dim {
        Dim {
            mass: self.mass + o.mass,
            length: self.length + o.length,
            time: self.time + o.time,
            temperature: self.temperature + o.temperature,
            angle: self.angle + o.angle,
        }
    }

    fn pow(self, n: i32) -> Dim {
        Dim {
            mass: self.mass * n,
            length: self.length * n,
            time: self.time * n,
            temperature: self.temperature * n,
            angle: self.angle * n,
        }
    }

    fn inv(self) -> Dim {
        self.pow(-1)
    }

    /// Describe a dimension for messages: the named quantity if one matches exactly, otherwise the
    /// SI base-unit formula.
    fn describe(self) -> String {
        if let Some(q) = ALL_QUANTITIES.iter().find(|q| q.dimension() == self) {
            return match q {
                Quantity::AngularSpeed | Quantity::Frequency => {
                    "a rotational speed or frequency".to_string()
                }
                Quantity::Torque | Quantity::Energy => "a torque or energy".to_string(),
                _ => q.description().to_string(),
            };
        }
        if self.time == -1
            && self.angle == 1
            && (Dim {
                angle: 0,
                time: 0,
                ..self
            }) == Dim::NONE
        {
            return "a rotational speed or frequency".to_string();
        }
        let mut parts = Vec::new();
        for (name, e) in [
            ("kg", self.mass),
            ("m", self.length),
            ("s", self.time),
            ("K", self.temperature),
            ("rad", self.angle),
        ] {
            match e {
                0 => {}
                1 => parts.push(name.to_string()),
                _ => parts.push(format!("{name}^{e}")),
            }
        }
        format!("dimension {}", parts.join("*"))
    }
}

/// What went wrong while reading a quantity. Every variant keeps the offending text.
#[derive(Debug, Clone, PartialEq)]
pub enum UnitError {
    /// Nothing but white space.
    Empty { expected: Quantity },
    /// The text does not start with a number.
    MissingNumber { text: String },
    /// A number without a unit where a dimensional quantity is expected.
    MissingUnit { text: String, expected: Quantity },
    /// A unit name that is not in the table.
    UnknownUnit { text: String, unit: String },
    /// The unit expression does not follow the grammar.
    Syntax { text: String, message: String },
    /// The unit has the wrong dimension.
    DimensionMismatch {
        text: String,
        unit: String,
        found: String,
        expected: Quantity,
    },
    /// degC / degF / degR inside a compound unit or raised to a power.
    OffsetUnitInCompound { text: String, unit: String },
    /// The value is infinite or NaN (or overflows on conversion).
    NotFinite { text: String },
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UnitError::Empty { expected } => {
                write!(
                    f,
                    "empty quantity, expected {expected} such as {}",
                    example(*expected)
                )
            }
            UnitError::MissingNumber { text } => {
                write!(
                    f,
                    "'{text}' does not start with a number (write e.g. \"0.25 in\")"
                )
            }
            UnitError::MissingUnit { text, expected } => write!(
                f,
                "'{text}' has no unit: {expected} requires a unit, e.g. \"{}\"",
                example(*expected)
            ),
            UnitError::UnknownUnit { text, unit } => {
                write!(f, "'{text}': unknown unit '{unit}'")?;
                let near = similar_units(unit);
                if !near.is_empty() {
                    write!(f, " (did you mean {}?)", near.join(" or "))?;
                }
                write!(f, "; accepted units: {}", unit_names().join(", "))
            }
            UnitError::Syntax { text, message } => write!(f, "'{text}': {message}"),
            UnitError::DimensionMismatch {
                text,
                unit,
                found,
                expected,
            } => {
                write!(
                    f,
                    "'{text}' is {found} (unit '{unit}'), expected {expected}"
                )?;
                if !expected.si_unit().is_empty() {
                    write!(f, " such as \"{}\"", example(*expected))?;
                }
                Ok(())
            }
            UnitError::OffsetUnitInCompound { text, unit } => write!(
                f,
                "'{text}': '{unit}' has an offset and may only be used alone as the unit of a \
                 temperature (use K or degR inside compound units)"
            ),
            UnitError::NotFinite { text } => write!(f, "'{text}' is not a finite number"),
        }
    }
}

impl std::error::Error for UnitError {}

/// A short example of a valid text for a quantity, for error messages.
pub fn example(q: Quantity) -> &'static str {
    match q {
        Quantity::Length => "0.25 in",
        Quantity::Area => "2 in^2",
        Quantity::Mass => "0.326 lb",
        Quantity::Time => "0.1 s",
        Quantity::Density => "0.283 lb/in^3",
        Quantity::Pressure => "30e6 psi",
        Quantity::Force => "10 lbf",
        Quantity::Torque => "2 N*m",
        Quantity::Energy => "1 J",
        Quantity::Power => "100 W",
        Quantity::Velocity => "10 m/s",
        Quantity::Acceleration => "9.81 m/s^2",
        Quantity::Stiffness => "25000 lbf/in",
        Quantity::Damping => "3 lbf*s/in",
        Quantity::Viscosity => "4.82 mPa*s",
        Quantity::KinematicViscosity => "60 cSt",
        Quantity::ThermalExpansion => "6.5e-4 1/K",
        Quantity::Inertia => "0.092 lb*in^2",
        Quantity::Unbalance => "0.005 oz*in",
        Quantity::AngularSpeed => "100000 rpm",
        Quantity::Angle => "90 deg",
        Quantity::Temperature => "250 degF",
        Quantity::Frequency => "50 Hz",
        Quantity::Dimensionless => "0.2",
    }
}

// ------------------------------------------------------------------------------------------------
// Unit table

/// Exact definitions of the US customary units (NIST SP 811, international yard and pound).
pub const INCH: f64 = 0.0254;
pub const FOOT: f64 = 0.3048;
pub const MIL: f64 = 25.4e-6;
pub const POUND_MASS: f64 = 0.45359237;
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// 1 lbf = 1 lb * standard gravity = 4.4482216152605 N.
pub const POUND_FORCE: f64 = POUND_MASS * STANDARD_GRAVITY;
pub const OUNCE_MASS: f64 = POUND_MASS / 16.0;
/// 1 psi = 1 lbf/in^2.
pub const PSI: f64 = POUND_FORCE / (INCH * INCH);
/// 1 reyn = 1 lbf s/in^2.
pub const REYN: f64 = PSI;
/// rpm to rad/s.
pub const RPM: f64 = PI / 30.0;

/// One entry of the unit table.
struct UnitDef {
    names: &'static [&'static str],
    factor: f64,
    dim: Dim,
    /// For offset temperatures: SI = factor * (value + offset).
    offset: Option<f64>,
}

const fn dim(mass: i32, length: i32, time: i32, temperature: i32, angle: i32) -> Dim {
    Dim {
        mass,
        length,
        time,
        temperature,
        angle,
    }
}

const LEN: Dim = dim(0, 1, 0, 0, 0);
const MASS: Dim = dim(1, 0, 0, 0, 0);
const TIME: Dim = dim(0, 0, 1, 0, 0);
const FORCE: Dim = dim(1, 1, -2, 0, 0);
const PRESSURE: Dim = dim(1, -1, -2, 0, 0);
const ENERGY: Dim = dim(1, 2, -2, 0, 0);
const POWER: Dim = dim(1, 2, -3, 0, 0);
const VISCOSITY: Dim = dim(1, -1, -1, 0, 0);
const KINEMATIC_VISCOSITY: Dim = dim(0, 2, -1, 0, 0);
const ANGLE: Dim = dim(0, 0, 0, 0, 1);
const TURN_RATE: Dim = dim(0, 0, -1, 0, 1);
const TEMP: Dim = dim(0, 0, 0, 1, 0);

const fn u(names: &'static [&'static str], factor: f64, dim: Dim) -> UnitDef {
    UnitDef {
        names,
        factor,
        dim,
        offset: None,
    }
}

const UNITS: &[UnitDef] = &[
    // length
    u(&["m"], 1.0, LEN),
    u(&["km"], 1e3, LEN),
    u(&["cm"], 1e-2, LEN),
    u(&["mm"], 1e-3, LEN),
    u(&["um", "µm", "μm", "micron"], 1e-6, LEN),
    u(&["nm"], 1e-9, LEN),
    u(&["in", "inch"], INCH, LEN),
    u(&["ft"], FOOT, LEN),
    u(&["mil", "thou"], MIL, LEN),
    // mass
    u(&["kg"], 1.0, MASS),
    u(&["g"], 1e-3, MASS),
    u(&["mg"], 1e-6, MASS),
    u(&["lb", "lbm"], POUND_MASS, MASS),
    u(&["oz"], OUNCE_MASS, MASS),
    u(&["slug"], POUND_FORCE / FOOT, MASS),
    // time
    u(&["s", "sec"], 1.0, TIME),
    u(&["ms"], 1e-3, TIME),
    u(&["us", "µs", "μs"], 1e-6, TIME),
    u(&["min"], 60.0, TIME),
    u(&["h", "hr"], 3600.0, TIME),
    // force
    u(&["N"], 1.0, FORCE),
    u(&["mN"], 1e-3, FORCE),
    u(&["kN"], 1e3, FORCE),
    u(&["MN"], 1e6, FORCE),
    u(&["lbf"], POUND_FORCE, FORCE),
    u(&["ozf"], POUND_FORCE / 16.0, FORCE),
    u(&["kgf"], STANDARD_GRAVITY, FORCE),
    // pressure, stress, modulus
    u(&["Pa"], 1.0, PRESSURE),
    u(&["kPa"], 1e3, PRESSURE),
    u(&["MPa"], 1e6, PRESSURE),
    u(&["GPa"], 1e9, PRESSURE),
    u(&["mPa"], 1e-3, PRESSURE),
    u(&["bar"], 1e5, PRESSURE),
    u(&["psi"], PSI, PRESSURE),
    u(&["ksi"], 1e3 * PSI, PRESSURE),
    u(&["Msi"], 1e6 * PSI, PRESSURE),
    // energy, power
    u(&["J"], 1.0, ENERGY),
    u(&["kJ"], 1e3, ENERGY),
    u(&["W"], 1.0, POWER),
    u(&["kW"], 1e3, POWER),
    u(&["hp"], 550.0 * POUND_FORCE * FOOT, POWER),
    // viscosity
    u(&["P", "poise"], 0.1, VISCOSITY),
    u(&["cP", "cp", "centipoise"], 1e-3, VISCOSITY),
    u(&["reyn"], REYN, VISCOSITY),
    u(
        &["ureyn", "µreyn", "μreyn", "microreyn", "micro-reyn"],
        1e-6 * REYN,
        VISCOSITY,
    ),
    // kinematic viscosity (oil catalogues quote cSt = mm^2/s)
    u(&["cSt", "centistokes"], 1e-6, KINEMATIC_VISCOSITY),
    u(&["St", "stokes"], 1e-4, KINEMATIC_VISCOSITY),
    // angle
    u(&["rad"], 1.0, ANGLE),
    u(&["deg", "°"], PI / 180.0, ANGLE),
    u(&["rev", "cycle", "cyc", "turn"], 2.0 * PI, ANGLE),
    // rotational speed and frequency: one cycle = 2 pi rad
    u(&["rpm", "RPM", "cpm", "CPM"], RPM, TURN_RATE),
    u(&["rps"], 2.0 * PI, TURN_RATE),
    u(&["Hz"], 2.0 * PI, TURN_RATE),
    u(&["kHz"], 2.0 * PI * 1e3, TURN_RATE),
    // temperature
    u(&["K"], 1.0, TEMP),
    u(&["degR", "°R"], 5.0 / 9.0, TEMP),
    UnitDef {
        names: &["degC", "°C"],
        factor: 1.0,
        dim: TEMP,
        offset: Some(273.15),
    },
    UnitDef {
        names: &["degF", "°F"],
        factor: 5.0 / 9.0,
        dim: TEMP,
        offset: Some(459.67),
    },
];

fn lookup(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|d| d.names.contains(&name))
}

/// Table names that differ from `name` only by letter case or a plural ending ("inches", "lbs",
/// "Hz" for "hz"), quoted, for "did you mean" hints.
fn similar_units(name: &str) -> Vec<String> {
    let lower = name.to_lowercase();
    let stems = [
        lower.clone(),
        lower.strip_suffix("es").unwrap_or(&lower).to_string(),
        lower.strip_suffix('s').unwrap_or(&lower).to_string(),
    ];
    let mut out: Vec<String> = Vec::new();
    for n in unit_names() {
        if n != name && stems.iter().any(|s| *s == n.to_lowercase()) {
            let quoted = format!("'{n}'");
            if !out.contains(&quoted) {
                out.push(quoted);
            }
        }
    }
    out
}

/// All accepted unit names, in table order.
pub fn unit_names() -> Vec<&'static str> {
    UNITS.iter().flat_map(|d| d.names.iter().copied()).collect()
}

// ------------------------------------------------------------------------------------------------
// Parsing

/// A parsed unit expression: SI value = factor * (number + offset).
#[derive(Debug, Clone, Copy)]
struct Unit {
    factor: f64,
    dim: Dim,
    offset: Option<f64>,
}

/// Split a quantity text into its leading number and the (trimmed) unit text after it.
pub fn split_number_unit(text: &str) -> Result<(f64, &str), UnitError> {
    let s = text.trim();
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut n_digits = i - digits_start;
    if i < b.len() && b[i] == b'.' {
        let frac_start = i + 1;
        let mut j = frac_start;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        // A '.' not followed by a digit after an integer is still a decimal point ("2. in").
        if n_digits > 0 || j > frac_start {
            n_digits += j - frac_start;
            i = j;
        }
    }
    if n_digits == 0 {
        return Err(UnitError::MissingNumber {
            text: text.trim().to_string(),
        });
    }
    // Exponent only when digits follow, so "2 e" is not mistaken for one.
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            i = j;
        }
    }
    let number: f64 = s[..i].parse().map_err(|_| UnitError::MissingNumber {
        text: text.trim().to_string(),
    })?;
    if !number.is_finite() {
        return Err(UnitError::NotFinite {
            text: text.trim().to_string(),
        });
    }
    Ok((number, s[i..].trim()))
}

/// Recursive-descent parser over the characters of a unit expression.
struct UnitParser<'a> {
    text: &'a str,
    chars: Vec<char>,
    pos: usize,
}

const MAX_EXPONENT: i32 = 12;
const MAX_DEPTH: usize = 8;

impl<'a> UnitParser<'a> {
    fn syntax(&self, message: impl Into<String>) -> UnitError {
        UnitError::Syntax {
            text: self.text.trim().to_string(),
            message: message.into(),
        }
    }

    fn skip_ws(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn expr(&mut self, depth: usize) -> Result<Unit, UnitError> {
        if depth > MAX_DEPTH {
            return Err(self.syntax("unit expression nested too deeply"));
        }
        let first = self.term(depth)?;
        self.chain(first, depth)
    }

    /// Apply `* term` / `/ term` operations to `acc` until the end or a closing parenthesis.
    fn chain(&mut self, mut acc: Unit, depth: usize) -> Result<Unit, UnitError> {
        loop {
            self.skip_ws();
            let Some(c) = self.peek() else { break };
            let divide = match c {
                '/' => true,
                '*' | '.' | '·' => false,
                // hyphen products ("lbf-s/in") only between names, so "s-1" is not s*1
                '-' if self
                    .chars
                    .get(self.pos + 1)
                    .is_some_and(|&n| is_name_char(n) || n == '(') =>
                {
                    false
                }
                ')' if depth > 0 => break,
                _ => {
                    return Err(self.syntax(format!(
                        "unexpected '{c}' in unit; join units with '*' or '/'"
                    )))
                }
            };
            self.pos += 1;
            let rhs = self.term(depth)?;
            acc = combine(acc, rhs, divide, self)?;
        }
        Ok(acc)
    }

    fn term(&mut self, depth: usize) -> Result<Unit, UnitError> {
        self.skip_ws();
        let base = match self.peek() {
            Some('(') => {
                self.pos += 1;
                let inner = self.expr(depth + 1)?;
                self.skip_ws();
                if self.peek() != Some(')') {
                    return Err(self.syntax("missing ')' in unit"));
                }
                self.pos += 1;
                inner
            }
            Some('1') => {
                self.pos += 1;
                Unit {
                    factor: 1.0,
                    dim: Dim::NONE,
                    offset: None,
                }
            }
            Some(c) if is_name_char(c) => self.name()?,
            Some(c) => return Err(self.syntax(format!("expected a unit name, found '{c}'"))),
            None => return Err(self.syntax("unit expression ends after an operator")),
        };
        self.skip_ws();
        if self.peek() == Some('^') {
            self.pos += 1;
            let n = self.exponent()?;
            if base.offset.is_some() {
                return Err(UnitError::OffsetUnitInCompound {
                    text: self.text.trim().to_string(),
                    unit: offset_unit_name(self.text),
                });
            }
            return Ok(Unit {
                factor: base.factor.powi(n),
                dim: base.dim.pow(n),
                offset: None,
            });
        }
        Ok(base)
    }

    fn exponent(&mut self) -> Result<i32, UnitError> {
        self.skip_ws();
        let paren = self.peek() == Some('(');
        if paren {
            self.pos += 1;
        }
        let start = self.pos;
        if matches!(self.peek(), Some('-') | Some('+')) {
            self.pos += 1;
        }
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        let s: String = self.chars[start..self.pos].iter().collect();
        let n: i32 = s
            .parse()
            .map_err(|_| self.syntax("exponent after '^' must be an integer such as ^2 or ^-1"))?;
        if paren {
            if self.peek() != Some(')') {
                return Err(self.syntax("missing ')' after exponent"));
            }
            self.pos += 1;
        }
        if n.abs() > MAX_EXPONENT {
            return Err(self.syntax(format!(
                "exponent {n} is out of range (at most {MAX_EXPONENT})"
            )));
        }
        Ok(n)
    }

    fn name(&mut self) -> Result<Unit, UnitError> {
        let start = self.pos;
        while self.peek().is_some_and(is_name_char) {
            self.pos += 1;
        }
        let mut name: String = self.chars[start..self.pos].iter().collect();
        // "micro-reyn": a hyphenated name in the table wins over hyphen-as-product ("lbf-s").
        if self.peek() == Some('-') {
            let mut j = self.pos + 1;
            while j < self.chars.len() && is_name_char(self.chars[j]) {
                j += 1;
            }
            let joined: String = self.chars[start..j].iter().collect();
            if j > self.pos + 1 && lookup(&joined).is_some() {
                name = joined;
                self.pos = j;
            }
        }
        let def = lookup(&name).ok_or_else(|| UnitError::UnknownUnit {
            text: self.text.trim().to_string(),
            unit: name.clone(),
        })?;
        Ok(Unit {
            factor: def.factor,
            dim: def.dim,
            offset: def.offset,
        })
    }
}

fn is_name_char(c: char) -> bool {
    c.is_alphabetic() || c == '_' || c == '°' || c == 'µ'
}

fn combine(a: Unit, b: Unit, divide: bool, p: &UnitParser) -> Result<Unit, UnitError> {
    if a.offset.is_some() || b.offset.is_some() {
        return Err(UnitError::OffsetUnitInCompound {
            text: p.text.trim().to_string(),
            unit: offset_unit_name(p.text),
        });
    }
    Ok(if divide {
        Unit {
            factor: a.factor / b.factor,
            dim: a.dim.mul(b.dim.inv()),
            offset: None,
        }
    } else {
        Unit {
            factor: a.factor * b.factor,
            dim: a.dim.mul(b.dim),
            offset: None,
        }
    })
}

/// The first offset-temperature name found in a text (for the error message).
fn offset_unit_name(text: &str) -> String {
    for def in UNITS.iter().filter(|d| d.offset.is_some()) {
        for n in def.names {
            if text.contains(n) {
                return n.to_string();
            }
        }
    }
    text.trim().to_string()
}

fn parse_unit(text: &str, unit_text: &str) -> Result<Unit, UnitError> {
    let mut p = UnitParser {
        text,
        chars: unit_text.chars().collect(),
        pos: 0,
    };
    // A leading '/' ("10 /s") divides the number by what follows.
    p.skip_ws();
    let unit = if p.peek() == Some('/') {
        let one = Unit {
            factor: 1.0,
            dim: Dim::NONE,
            offset: None,
        };
        p.chain(one, 0)?
    } else {
        p.expr(0)?
    };
    p.skip_ws();
    if let Some(c) = p.peek() {
        return Err(p.syntax(format!("unexpected '{c}' in unit")));
    }
    Ok(unit)
}

/// Convert a number in a unit with the given dimension into the SI value of `expected`.
fn number_to_si(number: f64, unit: Unit, expected: Quantity) -> f64 {
    let si = match unit.offset {
        Some(off) => unit.factor * (number + off),
        None => unit.factor * number,
    };
    if expected == Quantity::Frequency && unit.dim.angle == 1 {
        si / (2.0 * PI)
    } else {
        si
    }
}

fn check_dimension(
    text: &str,
    unit_text: &str,
    unit: Unit,
    expected: Quantity,
) -> Result<(), UnitError> {
    if expected.accepts(unit.dim) {
        Ok(())
    } else {
        Err(UnitError::DimensionMismatch {
            text: text.trim().to_string(),
            unit: unit_text.to_string(),
            found: unit.dim.describe(),
            expected,
        })
    }
}

/// Parse a quantity text ("0.25 in", "100000rpm", "20 degC") into the SI value of `expected`
/// (see [`Quantity::si_unit`]). Dimensionless quantities take a bare number; every other quantity
/// needs a unit of the right dimension.
pub fn parse_quantity(text: &str, expected: Quantity) -> Result<f64, UnitError> {
    if text.trim().is_empty() {
        return Err(UnitError::Empty { expected });
    }
    let (number, unit_text) = split_number_unit(text)?;
    if unit_text.is_empty() {
        return if expected.is_dimensionless() {
            Ok(number)
        } else {
            Err(UnitError::MissingUnit {
                text: text.trim().to_string(),
                expected,
            })
        };
    }
    let unit = parse_unit(text, unit_text)?;
    check_dimension(text, unit_text, unit, expected)?;
    let si = number_to_si(number, unit, expected);
    if si.is_finite() {
        Ok(si)
    } else {
        Err(UnitError::NotFinite {
            text: text.trim().to_string(),
        })
    }
}

/// Convert an SI value of `quantity` into `unit` (the inverse of [`parse_quantity`]): e.g.
/// `from_si(0.0254, Quantity::Length, "in") == Ok(1.0)`.
pub fn from_si(value: f64, quantity: Quantity, unit: &str) -> Result<f64, UnitError> {
    let u = parse_unit(unit, unit.trim())?;
    check_dimension(unit, unit.trim(), u, quantity)?;
    let si = if quantity == Quantity::Frequency && u.dim.angle == 1 {
        value * 2.0 * PI
    } else {
        value
    };
    Ok(match u.offset {
        Some(off) => si / u.factor - off,
        None => si / u.factor,
    })
}

/// Format an SI value with its SI unit, e.g. "0.029718 m".
pub fn format_si(value: f64, quantity: Quantity) -> String {
    let unit = quantity.si_unit();
    if unit.is_empty() {
        format!("{value}")
    } else {
        format!("{value} {unit}")
    }
}

// ------------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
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
}
