//! Hand-written argument parsing: `--name value`, `--name=value` and flags, checked against the
//! subcommand's option table, plus typed readers for quantities with units, counts and sweeps.

use super::error::CliError;
use turborotor::units::{parse_quantity, Quantity, UnitError};

/// One option a subcommand accepts.
#[derive(Debug, Clone, Copy)]
pub struct OptionSpec {
    /// Long name without the dashes.
    pub name: &'static str,
    /// Placeholder for the value in help (None = a flag without value).
    pub value: Option<&'static str>,
    /// Default shown in help (empty = none).
    pub default: &'static str,
    pub help: &'static str,
}

/// Parsed options of one subcommand invocation.
#[derive(Debug, Clone, Default)]
pub struct ParsedArgs {
    pub command: String,
    values: Vec<(&'static str, String)>,
    flags: Vec<&'static str>,
}

impl ParsedArgs {
    /// Parse `args` (everything after the subcommand name) against `specs`.
    pub fn parse(
        command: &str,
        specs: &[OptionSpec],
        args: &[String],
    ) -> Result<ParsedArgs, CliError> {
        let mut parsed = ParsedArgs {
            command: command.to_string(),
            ..Default::default()
        };
        let mut i = 0;
        while i < args.len() {
            let arg = &args[i];
            let Some(body) = arg.strip_prefix("--") else {
                return Err(CliError::Usage(format!(
                    "unexpected argument '{arg}' for '{command}': options start with '--' (see 'turborotor {command} --help')"
                )));
            };
            let (name, inline) = match body.split_once('=') {
                Some((n, v)) => (n, Some(v.to_string())),
                None => (body, None),
            };
            let Some(spec) = specs.iter().find(|s| s.name == name) else {
                return Err(CliError::Usage(format!(
                    "unknown option '--{name}' for '{command}' (see 'turborotor {command} --help')"
                )));
            };
            if parsed.values.iter().any(|(n, _)| *n == spec.name)
                || parsed.flags.contains(&spec.name)
            {
                return Err(CliError::Usage(format!(
                    "option '--{name}' given more than once"
                )));
            }
            match spec.value {
                None => {
                    if inline.is_some() {
                        return Err(CliError::Usage(format!(
                            "option '--{name}' is a flag and takes no value"
                        )));
                    }
                    parsed.flags.push(spec.name);
                }
                Some(hint) => {
                    let value = match inline {
                        Some(v) => v,
                        None => {
                            i += 1;
                            match args.get(i) {
                                Some(v) if !v.starts_with("--") => v.clone(),
                                _ => {
                                    return Err(CliError::Usage(format!(
                                        "option '--{name}' needs a value: --{name} {hint}"
                                    )))
                                }
                            }
                        }
                    };
                    parsed.values.push((spec.name, value));
                }
            }
            i += 1;
        }
        Ok(parsed)
    }

    pub fn flag(&self, name: &str) -> bool {
        self.flags.contains(&name)
    }

    pub fn value(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }
}

fn invalid(option: &str, value: &str, expected: &str) -> CliError {
    CliError::Usage(format!(
        "invalid value '{value}' for '--{option}': {expected}"
    ))
}

/// A quantity with unit, checked against an inclusive lower bound (`lower_exclusive` makes it
/// strict) and returned in SI.
pub fn quantity(
    option: &str,
    text: &str,
    expected: Quantity,
    min: f64,
    lower_exclusive: bool,
    example: &str,
) -> Result<f64, CliError> {
    let value = parse_quantity(text, expected)
        .map_err(|e| invalid(option, text, &unit_problem(&e, expected, example)))?;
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
        return Err(invalid(
            option,
            text,
            &format!(
                "expected {expected} {relation} {min} {} such as {example}",
                expected.si_unit()
            ),
        ));
    }
    Ok(value)
}

/// The units parser's explanation, plus what is expected when it does not say so itself.
fn unit_problem(error: &UnitError, expected: Quantity, example: &str) -> String {
    match error {
        UnitError::MissingUnit { .. } | UnitError::DimensionMismatch { .. } => error.to_string(),
        _ => format!("{error}; expected {expected} such as {example}"),
    }
}

/// A whole number in [min, max].
pub fn count(option: &str, text: &str, min: usize, max: usize) -> Result<usize, CliError> {
    match text.trim().parse::<usize>() {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => Err(invalid(
            option,
            text,
            &format!("expected a whole number from {min} to {max}"),
        )),
    }
}

/// Spacing of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    Linear,
    Logarithmic,
}

/// A sweep `start:stop:count` of a quantity, returned as SI values from start to stop inclusive.
/// Linear sweeps need 0 <= start < stop; logarithmic ones 0 < start < stop.
pub fn sweep(
    option: &str,
    text: &str,
    expected: Quantity,
    spacing: Spacing,
    example: &str,
    max_count: usize,
) -> Result<Vec<f64>, CliError> {
    let form = format!("expected start:stop:count such as {example}");
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(invalid(option, text, &form));
    }
    let parse = |t: &str| {
        parse_quantity(t, expected).map_err(|e| invalid(option, text, &format!("{e}; {form}")))
    };
    let start = parse(parts[0])?;
    let stop = parse(parts[1])?;
    let n = count(option, parts[2], 2, max_count).map_err(|_| {
        invalid(
            option,
            text,
            &format!(
                "the count '{}' must be a whole number from 2 to {max_count}; {form}",
                parts[2]
            ),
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
        return Err(invalid(option, text, &format!("the start {rule}; {form}")));
    }
    if stop <= start {
        return Err(invalid(
            option,
            text,
            &format!("the stop must be greater than the start; {form}"),
        ));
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

#[cfg(test)]
mod tests {
    use super::*;

    const SPECS: [OptionSpec; 3] = [
        OptionSpec {
            name: "speed",
            value: Some("SPEED"),
            default: "100000rpm",
            help: "",
        },
        OptionSpec {
            name: "json",
            value: None,
            default: "",
            help: "",
        },
        OptionSpec {
            name: "modes",
            value: Some("N"),
            default: "6",
            help: "",
        },
    ];

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn parses_values_inline_values_and_flags() {
        let p = ParsedArgs::parse(
            "eigen",
            &SPECS,
            &args(&["--speed", "90000rpm", "--json", "--modes=4"]),
        )
        .unwrap();
        assert_eq!(p.value("speed"), Some("90000rpm"));
        assert_eq!(p.value("modes"), Some("4"));
        assert!(p.flag("json"));
    }

    #[test]
    fn rejects_unknown_repeated_and_valueless_options() {
        let err = |a: &[&str]| {
            ParsedArgs::parse("eigen", &SPECS, &args(a))
                .unwrap_err()
                .to_string()
        };
        assert!(err(&["--sped", "1rpm"]).contains("unknown option '--sped' for 'eigen'"));
        assert!(err(&["--speed"]).contains("'--speed' needs a value: --speed SPEED"));
        assert!(err(&["--speed", "--json"]).contains("needs a value"));
        assert!(err(&["--json", "--json"]).contains("more than once"));
        assert!(err(&["--json=yes"]).contains("takes no value"));
        assert!(err(&["speed"]).contains("unexpected argument 'speed'"));
    }

    #[test]
    fn counts_are_range_checked() {
        assert_eq!(count("modes", "8", 1, 50), Ok(8));
        for bad in ["0", "51", "-1", "2.5", "many", ""] {
            let e = count("modes", bad, 1, 50).unwrap_err().to_string();
            assert!(
                e.contains(&format!("'{bad}'")) && e.contains("from 1 to 50"),
                "{e}"
            );
        }
    }

    #[test]
    fn quantities_name_option_value_and_expected_form() {
        let rad_s = quantity(
            "speed",
            "60rpm",
            Quantity::AngularSpeed,
            0.0,
            false,
            "100000rpm",
        )
        .unwrap();
        assert!((rad_s - 2.0 * std::f64::consts::PI).abs() < 1e-12);
        let e = quantity(
            "speed",
            "100000",
            Quantity::AngularSpeed,
            0.0,
            false,
            "100000rpm",
        )
        .unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("'--speed'") && text.contains("'100000'") && text.contains("rpm"),
            "{text}"
        );
        assert_eq!(e.exit_code(), 2);
        let e = quantity(
            "speed",
            "-5rpm",
            Quantity::AngularSpeed,
            0.0,
            false,
            "100000rpm",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("at least 0"), "{e}");
        let e = quantity(
            "bearing-stiffness",
            "25000lbf",
            Quantity::Stiffness,
            0.0,
            true,
            "25000lbf/in",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("'--bearing-stiffness'") && e.contains("lbf/in") && e.contains("stiffness"),
            "{e}"
        );
        let e = quantity(
            "speed",
            "1e5rpmm",
            Quantity::AngularSpeed,
            0.0,
            false,
            "100000rpm",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("'rpmm'") && e.contains("such as 100000rpm"),
            "{e}"
        );
    }

    #[test]
    fn sweeps_are_linear_or_logarithmic_and_inclusive() {
        let s = sweep(
            "speeds",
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
            "stiffness-range",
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
            sweep(
                "speeds",
                t,
                Quantity::AngularSpeed,
                sp,
                "0rpm:150000rpm:61",
                2001,
            )
            .unwrap_err()
            .to_string()
        };
        assert!(e("0rpm:150000rpm", Spacing::Linear).contains("start:stop:count"));
        assert!(e("0rpm:150000rpm:1", Spacing::Linear).contains("count '1'"));
        assert!(e("0rpm:150000rpm:x", Spacing::Linear).contains("count 'x'"));
        assert!(e("150000rpm:0rpm:5", Spacing::Linear).contains("greater than the start"));
        assert!(e("0rpm:10rpm:5", Spacing::Logarithmic).contains("must be positive"));
        assert!(e("-1rpm:10rpm:5", Spacing::Linear).contains("must not be negative"));
        assert!(e("0in:1in:5", Spacing::Linear).contains("'--speeds'"));
    }
}
