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

mod error;
mod parser;
mod quantity;
mod table;

pub use error::UnitError;
pub use parser::split_number_unit;
pub use quantity::{example, Quantity};
pub use table::{
    unit_names, FOOT, INCH, MIL, OUNCE_MASS, POUND_FORCE, POUND_MASS, PSI, REYN, RPM,
    STANDARD_GRAVITY,
};

use parser::{check_dimension, number_to_si, parse_unit};
use std::f64::consts::PI;
#[cfg(test)]
use {quantity::ALL_QUANTITIES, table::UNITS};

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

#[cfg(test)]
mod tests;
