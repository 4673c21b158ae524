//! How numbers appear in messages: SI values to six significant digits and positions in the
//! unit the file used.

use crate::model::raw::QText;
use crate::units::{self, Quantity};

pub(super) fn format_number(x: f64) -> String {
    format!("{x}")
}

/// "0.00635 m" style SI rendering with 6 significant digits.
pub(super) fn si_shown(value: f64, q: Quantity) -> String {
    let unit = q.si_unit();
    // Plain notation for moderate magnitudes, scientific otherwise.
    let v = if value == 0.0 {
        "0".to_string()
    } else if value.abs() >= 1e-3 && value.abs() < 1e6 {
        let digits = 6 - (value.abs().log10().floor() as i32 + 1);
        trim_decimals(format!("{:.*}", digits.clamp(0, 9) as usize, value))
    } else {
        format!("{value:.6e}")
    };
    if unit.is_empty() {
        v
    } else {
        format!("{v} {unit}")
    }
}

/// Render an SI length in the unit the user wrote in `like` (falls back to metres).
pub(super) fn in_users_unit(z: f64, like: &QText) -> String {
    if let QText::Text(t) = like {
        if let Ok((_, unit)) = units::split_number_unit(t) {
            if let Ok(v) = units::from_si(z, Quantity::Length, unit) {
                return format!("{} {unit}", trim_number(v));
            }
        }
    }
    si_shown(z, Quantity::Length)
}

pub(super) fn trim_number(v: f64) -> String {
    let s = trim_decimals(format!("{v:.6}"));
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Drop trailing zeros after a decimal point ("2.100000" -> "2.1", "100" stays).
pub(super) fn trim_decimals(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}
