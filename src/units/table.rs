//! The unit table: exact US customary definitions and every accepted unit name with its SI
//! factor, dimension and temperature offset.

use super::quantity::Dim;
use std::f64::consts::PI;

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
pub(super) struct UnitDef {
    pub(super) names: &'static [&'static str],
    pub(super) factor: f64,
    pub(super) dim: Dim,
    /// For offset temperatures: SI = factor * (value + offset).
    pub(super) offset: Option<f64>,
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

pub(super) const UNITS: &[UnitDef] = &[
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

pub(super) fn lookup(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|d| d.names.contains(&name))
}

/// Table names that differ from `name` only by letter case or a plural ending ("inches", "lbs",
/// "Hz" for "hz"), quoted, for "did you mean" hints.
pub(super) fn similar_units(name: &str) -> Vec<String> {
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
