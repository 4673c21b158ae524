//! Typed value parsers for clap: quantities with units (through `turborotor::units`), whole
//! numbers in a range and `start:stop:count` sweeps. Each returns a message that names the
//! expected form; clap adds the option and the value.

use turborotor::units::{parse_quantity, Quantity, UnitError};

/// A quantity as given on the command line: its SI value and the text (for later messages that
/// depend on other options, e.g. a sampling interval against the speed).
#[derive(Debug, Clone, PartialEq)]
pub struct Given {
    pub si: f64,
    pub text: String,
}

/// A sweep as given: its SI values from start to stop inclusive, and the text.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub values: Vec<f64>,
    pub text: String,
}

/// Spacing of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    Linear,
    Logarithmic,
}

/// The SI value of `text`, checked against a lower bound (`lower_exclusive` makes it strict).
pub fn quantity(
    text: &str,
    expected: Quantity,
    min: f64,
    lower_exclusive: bool,
    example: &str,
) -> Result<f64, String> {
    let value = parse_quantity(text, expected).map_err(|e| unit_problem(&e, expected, example))?;
    let in_range = if lower_exclusive {
        value > min
    } else {
        value >= min
    };
    if !in_range {
        let relation = if lower_exclusive {
            "greater than"
        } else {
            "at least"
        };
        return Err(format!(
            "expected {expected} {relation} {min} {} such as {example}",
            expected.si_unit()
        ));
    }
    Ok(value)
}

/// A clap value parser for a quantity (see [`quantity`]).
pub fn quantity_parser(
    expected: Quantity,
    min: f64,
    lower_exclusive: bool,
    example: &'static str,
) -> impl Fn(&str) -> Result<Given, String> + Clone + Send + Sync + 'static {
    move |text: &str| {
        quantity(text, expected, min, lower_exclusive, example).map(|si| Given {
            si,
            text: text.to_string(),
        })
    }
}

/// The units parser's explanation, plus what is expected when it does not say so itself.
fn unit_problem(error: &UnitError, expected: Quantity, example: &str) -> String {
    match error {
        UnitError::MissingUnit { .. } | UnitError::DimensionMismatch { .. } => error.to_string(),
        _ => format!("{error}; expected {expected} such as {example}"),
    }
}

/// A whole number in [min, max].
pub fn count(text: &str, min: usize, max: usize) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => Err(format!("expected a whole number from {min} to {max}")),
    }
}

/// A clap value parser for a whole number in [min, max].
pub fn count_parser(
    min: usize,
    max: usize,
) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync + 'static {
    move |text: &str| count(text, min, max)
}

/// A plain number in [min, max] (a factor such as a scale).
pub fn factor_parser(
    min: f64,
    max: f64,
    meaning: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text: &str| match text.trim().parse::<f64>() {
        Ok(k) if k.is_finite() && (min..=max).contains(&k) => Ok(k),
        _ => Err(format!("expected a number from {min} to {max} ({meaning})")),
    }
}

/// A sweep `start:stop:count` of a quantity. Linear sweeps need 0 <= start < stop; logarithmic
/// ones 0 < start < stop.
pub fn sweep(
    text: &str,
    expected: Quantity,
    spacing: Spacing,
    example: &str,
    max_count: usize,
) -> Result<Vec<f64>, String> {
    let form = format!("expected start:stop:count such as {example}");
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(form);
    }
    let parse = |t: &str| parse_quantity(t, expected).map_err(|e| format!("{e}; {form}"));
    let start = parse(parts[0])?;
    let stop = parse(parts[1])?;
    let n = count(parts[2], 2, max_count).map_err(|_| {
        format!(
            "the count '{}' must be a whole number from 2 to {max_count}; {form}",
            parts[2]
        )
    })?;
    let lowest_ok = match spacing {
        Spacing::Linear => start >= 0.0,
        Spacing::Logarithmic => start > 0.0,
    };
    if !lowest_ok {
        let rule = if spacing == Spacing::Linear {
            "must not be negative"
        } else {
            "must be positive (logarithmic sweep)"
        };
        return Err(format!("the start {rule}; {form}"));
    }
    if stop <= start {
        return Err(format!("the stop must be greater than the start; {form}"));
    }
    Ok((0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            match spacing {
                Spacing::Linear => start + (stop - start) * t,
                Spacing::Logarithmic => (start.ln() + (stop.ln() - start.ln()) * t).exp(),
            }
        })
        .collect())
}

/// A clap value parser for a sweep (see [`sweep`]).
pub fn sweep_parser(
    expected: Quantity,
    spacing: Spacing,
    example: &'static str,
    max_count: usize,
) -> impl Fn(&str) -> Result<Sweep, String> + Clone + Send + Sync + 'static {
    move |text: &str| {
        sweep(text, expected, spacing, example, max_count).map(|values| Sweep {
            values,
            text: text.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_range_checked() {
        assert_eq!(count("8", 1, 50), Ok(8));
        for bad in ["0", "51", "-1", "2.5", "many", ""] {
            let e = count(bad, 1, 50).unwrap_err();
            assert!(e.contains("from 1 to 50"), "{e}");
        }
    }

    #[test]
    fn quantities_name_the_expected_form() {
        let rad_s = quantity("60rpm", Quantity::AngularSpeed, 0.0, false, "100000rpm").unwrap();
        assert!((rad_s - 2.0 * std::f64::consts::PI).abs() < 1e-12);
        let e = quantity("100000", Quantity::AngularSpeed, 0.0, false, "100000rpm").unwrap_err();
        assert!(e.contains("rpm"), "{e}");
        let e = quantity("-5rpm", Quantity::AngularSpeed, 0.0, false, "100000rpm").unwrap_err();
        assert!(e.contains("at least 0"), "{e}");
        let e = quantity("25000lbf", Quantity::Stiffness, 0.0, true, "25000lbf/in").unwrap_err();
        assert!(e.contains("lbf/in") && e.contains("stiffness"), "{e}");
        let e = quantity("1e5rpmm", Quantity::AngularSpeed, 0.0, false, "100000rpm").unwrap_err();
        assert!(
            e.contains("'rpmm'") && e.contains("such as 100000rpm"),
            "{e}"
        );
    }

    #[test]
    fn factors_are_range_checked() {
        let p = factor_parser(0.0, 1000.0, "factor");
        assert_eq!(p("2.5"), Ok(2.5));
        for bad in ["-1", "1001", "NaN", "inf", "x", ""] {
            assert!(p(bad).unwrap_err().contains("from 0 to 1000"), "{bad}");
        }
    }

    #[test]
    fn sweeps_are_linear_or_logarithmic_and_inclusive() {
        let s = sweep(
            "0rpm:150000rpm:61",
            Quantity::AngularSpeed,
            Spacing::Linear,
            "0rpm:150000rpm:61",
            2001,
        )
        .unwrap();
        assert_eq!(s.len(), 61);
        assert_eq!(s[0], 0.0);
        assert!((s[60] - 150000.0 * std::f64::consts::PI / 30.0).abs() < 1e-9);
        let k = sweep(
            "1e4N/m:1e7N/m:4",
            Quantity::Stiffness,
            Spacing::Logarithmic,
            "",
            501,
        )
        .unwrap();
        for (v, e) in k.iter().zip([1e4, 1e5, 1e6, 1e7]) {
            assert!((v / e - 1.0).abs() < 1e-12, "{v} vs {e}");
        }
    }

    #[test]
    fn bad_sweeps_are_explained() {
        let e = |t: &str, sp| {
            sweep(t, Quantity::AngularSpeed, sp, "0rpm:150000rpm:61", 2001).unwrap_err()
        };
        assert!(e("0rpm:150000rpm", Spacing::Linear).contains("start:stop:count"));
        assert!(e("0rpm:150000rpm:1", Spacing::Linear).contains("count '1'"));
        assert!(e("0rpm:150000rpm:x", Spacing::Linear).contains("count 'x'"));
        assert!(e("150000rpm:0rpm:5", Spacing::Linear).contains("greater than the start"));
        assert!(e("0rpm:10rpm:5", Spacing::Logarithmic).contains("must be positive"));
        assert!(e("-1rpm:10rpm:5", Spacing::Linear).contains("must not be negative"));
        assert!(e("0in:1in:5", Spacing::Linear).contains("length"));
    }
}
