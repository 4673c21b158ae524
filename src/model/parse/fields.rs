//! The value readers every table is built with: typed fields with path-qualified errors,
//! quantities checked against their range, duplicate-name detection and entry paths.

use super::show::{format_number, si_shown};
use super::{Builder, ModelError, ModelErrorKind, Result, MAX_ELEMENTS_PER_SECTION};
use crate::model::raw::QText;
use crate::units::{self, Quantity, UnitError};
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use std::collections::HashSet;

/// Allowed range of a number, for checks and messages.
#[derive(Clone, Copy)]
pub(super) enum Range {
    Positive,
    NonNegative,
    Any,
}

impl Range {
    fn admits(self, x: f64) -> bool {
        match self {
            Range::Positive => x > 0.0,
            Range::NonNegative => x >= 0.0,
            Range::Any => true,
        }
    }

    fn describe(self) -> &'static str {
        match self {
            Range::Positive => "must be > 0",
            Range::NonNegative => "must be >= 0",
            Range::Any => "",
        }
    }
}

impl Builder<'_> {
    pub(super) fn err(
        &self,
        kind: ModelErrorKind,
        path: &str,
        detail: impl AsRef<str>,
    ) -> ModelError {
        ModelError::new(kind, self.source, path, detail)
    }

    /// Deserialize one table, turning serde's messages into path-qualified ones.
    pub(super) fn table<T: DeserializeOwned>(&self, value: &Value, path: &str) -> Result<T> {
        if !value.is_object() {
            return Err(self.err(
                ModelErrorKind::Schema,
                path,
                format!("expected a table, found {}", value_kind(value)),
            ));
        }
        serde_json::from_value(value.clone()).map_err(|e| {
            let msg = e.to_string();
            if let Some(rest) = msg.strip_prefix("unknown field ") {
                let (key, allowed) = rest.split_once(", expected ").unwrap_or((rest, ""));
                let allowed = allowed.strip_prefix("one of ").unwrap_or(allowed);
                self.err(
                    ModelErrorKind::UnknownKey,
                    path,
                    format!("unknown key {key} in table {path} (allowed keys: {allowed})"),
                )
            } else if let Some(rest) = msg.strip_prefix("missing field ") {
                self.err(
                    ModelErrorKind::Schema,
                    path,
                    format!("missing required key {rest}"),
                )
            } else {
                self.err(ModelErrorKind::Schema, path, msg)
            }
        })
    }

    /// Convert a quantity and check its range.
    pub(super) fn quantity(
        &self,
        path: &str,
        text: &QText,
        expected: Quantity,
        range: Range,
    ) -> Result<f64> {
        let value = match text {
            QText::Number(x) if !expected.is_dimensionless() => {
                let e = UnitError::MissingUnit {
                    text: format_number(*x),
                    expected,
                };
                return Err(self.err(ModelErrorKind::Unit, path, e.to_string()));
            }
            QText::Number(x) => *x,
            QText::Text(t) => units::parse_quantity(t, expected)
                .map_err(|e| self.err(ModelErrorKind::Unit, path, e.to_string()))?,
            other => {
                let expected_text = format!(
                    "{} as a string with its unit, such as \"{}\"",
                    expected.description(),
                    units::example(expected)
                );
                return Err(self.type_error(path, &expected_text, other));
            }
        };
        if !value.is_finite() {
            return Err(self.err(ModelErrorKind::Range, path, "value must be finite"));
        }
        if !range.admits(value) {
            return Err(self.err(
                ModelErrorKind::Range,
                path,
                format!(
                    "{} = {} {}",
                    text.shown(),
                    si_shown(value, expected),
                    range.describe()
                ),
            ));
        }
        Ok(value)
    }

    pub(super) fn opt_quantity(
        &self,
        path: &str,
        text: &Option<QText>,
        expected: Quantity,
        range: Range,
        default: f64,
    ) -> Result<f64> {
        match text {
            Some(t) => self.quantity(path, t, expected, range),
            None => Ok(default),
        }
    }

    /// A dimensionless number inside an open or closed interval.
    pub(super) fn number_in(
        &self,
        path: &str,
        x: &QText,
        lo: f64,
        hi: f64,
        open: (bool, bool),
    ) -> Result<f64> {
        let x = self.number(path, x)?;
        let ok_lo = if open.0 { x > lo } else { x >= lo };
        let ok_hi = if open.1 { x < hi } else { x <= hi };
        if x.is_finite() && ok_lo && ok_hi {
            Ok(x)
        } else {
            let l = if open.0 { '(' } else { '[' };
            let h = if open.1 { ')' } else { ']' };
            Err(self.err(
                ModelErrorKind::Range,
                path,
                format!(
                    "{} is outside the allowed range {l}{lo}, {hi}{h}",
                    format_number(x)
                ),
            ))
        }
    }

    pub(super) fn type_error(&self, path: &str, expected: &str, found: &QText) -> ModelError {
        self.err(
            ModelErrorKind::Schema,
            path,
            format!(
                "expected {expected}, found {} {}",
                found.kind(),
                found.shown()
            ),
        )
    }

    /// A dimensionless number (a bare number, or a string holding one).
    pub(super) fn number(&self, path: &str, v: &QText) -> Result<f64> {
        match v {
            QText::Number(x) => Ok(*x),
            QText::Text(t) => units::parse_quantity(t, Quantity::Dimensionless)
                .map_err(|e| self.err(ModelErrorKind::Unit, path, e.to_string())),
            _ => Err(self.type_error(path, "a number", v)),
        }
    }

    pub(super) fn string(&self, path: &str, v: &QText) -> Result<String> {
        match v {
            QText::Text(t) => Ok(t.clone()),
            _ => Err(self.type_error(path, "a string", v)),
        }
    }

    pub(super) fn boolean(&self, path: &str, v: &QText) -> Result<bool> {
        match v {
            QText::Bool(b) => Ok(*b),
            _ => Err(self.type_error(path, "true or false", v)),
        }
    }

    /// A whole number of shaft elements.
    pub(super) fn elements(&self, path: &str, v: &QText) -> Result<usize> {
        let QText::Number(x) = v else {
            return Err(self.type_error(path, "a whole number", v));
        };
        if x.fract() == 0.0 && *x >= 1.0 && *x <= MAX_ELEMENTS_PER_SECTION as f64 {
            Ok(*x as usize)
        } else {
            Err(self.err(
                ModelErrorKind::Range,
                path,
                format!(
                    "{x} elements: must be a whole number from 1 to {MAX_ELEMENTS_PER_SECTION}"
                ),
            ))
        }
    }

    /// A quantity inside [lo, hi] (SI), with `allowed` the range as shown in the message.
    pub(super) fn quantity_in(
        &self,
        path: &str,
        text: &QText,
        expected: Quantity,
        (lo, hi): (f64, f64),
        allowed: &str,
    ) -> Result<f64> {
        let x = self.quantity(path, text, expected, Range::Any)?;
        if (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(self.err(
                ModelErrorKind::Range,
                path,
                format!(
                    "{} = {} is outside the allowed range {allowed}",
                    text.shown(),
                    si_shown(x, expected)
                ),
            ))
        }
    }
}

/// Names already used per table, for duplicate detection.
#[derive(Default)]
pub(super) struct Names {
    seen: HashSet<(&'static str, String)>,
}

impl Names {
    pub(super) fn check(
        &mut self,
        b: &Builder,
        table: &'static str,
        name: &str,
        path: &str,
    ) -> Result<()> {
        if name.trim().is_empty() {
            return Err(b.err(
                ModelErrorKind::Schema,
                &format!("{path}.name"),
                "name must not be empty",
            ));
        }
        if !self.seen.insert((table, name.to_string())) {
            return Err(b.err(
                ModelErrorKind::Duplicate,
                &format!("{path}.name"),
                format!(
                    "duplicate {table} name \"{name}\" (names must be unique within [[{table}]])"
                ),
            ));
        }
        Ok(())
    }
}

/// The array under a top-level key (absent = empty).
pub(super) fn list(top: &Map<String, Value>, key: &str, b: &Builder) -> Result<Vec<Value>> {
    match top.get(key) {
        None => Ok(vec![]),
        Some(Value::Array(items)) => Ok(items.clone()),
        Some(other) => Err(b.err(
            ModelErrorKind::Schema,
            key,
            format!(
                "expected an array of tables ([[{key}]]), found {}",
                value_kind(other)
            ),
        )),
    }
}

/// `table[name]` when the entry has a usable name, else `table[position]` (1-based).
pub(super) fn entry_path(table: &str, index: usize, value: &Value) -> String {
    match value.get("name").and_then(Value::as_str) {
        Some(n) if !n.is_empty() && n.len() <= 64 && !n.contains(['[', ']', '\n']) => {
            format!("{table}[{n}]")
        }
        _ => format!("{table}[{}]", index + 1),
    }
}

pub(super) fn value_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "nothing (null)",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "a table",
    }
}
