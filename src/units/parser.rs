//! Reading a quantity text: the leading number, the unit expression (recursive descent over
//! products, quotients, powers and parentheses) and the dimension check against the quantity asked
//! for.

use super::error::UnitError;
use super::quantity::{Dim, Quantity};
use super::table::{lookup, UNITS};
use std::f64::consts::PI;

/// A parsed unit expression: SI value = factor * (number + offset).
#[derive(Debug, Clone, Copy)]
pub(super) struct Unit {
    pub(super) factor: f64,
    pub(super) dim: Dim,
    pub(super) offset: Option<f64>,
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

pub(super) fn parse_unit(text: &str, unit_text: &str) -> Result<Unit, UnitError> {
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
pub(super) fn number_to_si(number: f64, unit: Unit, expected: Quantity) -> f64 {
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

pub(super) fn check_dimension(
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
