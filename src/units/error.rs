//! The error of reading a quantity text.

use super::quantity::{example, Quantity};
use super::table::{similar_units, unit_names};
use std::fmt;

/// What went wrong while reading a quantity. Every variant keeps the offending text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// Nothing but white space.
    #[error("empty quantity, expected {expected} such as {}", example(*expected))]
    Empty { expected: Quantity },
    /// The text does not start with a number.
    #[error("'{text}' does not start with a number (write e.g. \"0.25 in\")")]
    MissingNumber { text: String },
    /// A number without a unit where a dimensional quantity is expected.
    #[error("'{text}' has no unit: {expected} requires a unit, e.g. \"{}\"", example(*expected))]
    MissingUnit { text: String, expected: Quantity },
    /// A unit name that is not in the table.
    #[error(fmt = unknown_unit)]
    UnknownUnit { text: String, unit: String },
    /// The unit expression does not follow the grammar.
    #[error("'{text}': {message}")]
    Syntax { text: String, message: String },
    /// The unit has the wrong dimension.
    #[error(fmt = dimension_mismatch)]
    DimensionMismatch {
        text: String,
        unit: String,
        found: String,
        expected: Quantity,
    },
    /// degC / degF / degR inside a compound unit or raised to a power.
    #[error(
        "'{text}': '{unit}' has an offset and may only be used alone as the unit of a \
         temperature (use K or degR inside compound units)"
    )]
    OffsetUnitInCompound { text: String, unit: String },
    /// The value is infinite or NaN (or overflows on conversion).
    #[error("'{text}' is not a finite number")]
    NotFinite { text: String },
}

/// `UnknownUnit`'s message: the unit, close table names if any, then every accepted name.
fn unknown_unit(text: &str, unit: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    write!(f, "'{text}': unknown unit '{unit}'")?;
    let near = similar_units(unit);
    if !near.is_empty() {
        write!(f, " (did you mean {}?)", near.join(" or "))?;
    }
    write!(f, "; accepted units: {}", unit_names().join(", "))
}

/// `DimensionMismatch`'s message, with an example of the quantity when it has a unit.
fn dimension_mismatch(
    text: &str,
    unit: &str,
    found: &str,
    expected: &Quantity,
    f: &mut fmt::Formatter<'_>,
) -> fmt::Result {
    write!(
        f,
        "'{text}' is {found} (unit '{unit}'), expected {expected}"
    )?;
    if !expected.si_unit().is_empty() {
        write!(f, " such as \"{}\"", example(*expected))?;
    }
    Ok(())
}
