//! Bearing overrides shared by the linear-analysis commands: the clearance studies of the source
//! paper (diametral inner / outer clearances), seized bushes, and the ring-speed mode.

use super::args::{quantity, OptionSpec, ParsedArgs};
use super::error::CliError;
use turborotor::model::{BearingKind, RingSpeed, RotorModel};
use turborotor::units::Quantity;

pub const INNER_CLEARANCE: OptionSpec = OptionSpec {
    name: "inner-clearance",
    value: Some("CLEARANCE|NAME=CLEARANCE,.."),
    default: "model value",
    help: "DIAMETRAL inner-film clearance of every floating bush (or of the named ones), e.g. 3mil",
};
pub const OUTER_CLEARANCE: OptionSpec = OptionSpec {
    name: "outer-clearance",
    value: Some("CLEARANCE|NAME=CLEARANCE,.."),
    default: "model value",
    help: "DIAMETRAL outer-film clearance of every floating bush (or of the named ones), e.g. 6mil",
};
pub const RING_SPEED: OptionSpec = OptionSpec {
    name: "ring-speed",
    value: Some("RATIO|torque-balance"),
    default: "model value",
    help: "ring speed of every floating bush: a ratio of shaft speed in (0, 1], or torque-balance",
};
pub const SEIZE: OptionSpec = OptionSpec {
    name: "seize",
    value: Some("NAME,..|all|none"),
    default: "model value",
    help: "floating bushes whose ring is seized to the shaft (plain bearings on the outer film)",
};

fn usage(option: &str, value: &str, expected: &str) -> CliError {
    CliError::Usage(format!(
        "invalid value '{value}' for '--{option}': {expected}"
    ))
}

fn bush_names(model: &RotorModel) -> Vec<String> {
    model
        .bearings
        .iter()
        .filter(|b| matches!(b.kind, BearingKind::FloatingBush(_)))
        .map(|b| b.name.clone())
        .collect()
}

/// `VALUE` (every bush) or `NAME=VALUE,NAME=VALUE` -> (bearing name, text) pairs.
fn per_bush<'a>(
    option: &str,
    text: &'a str,
    names: &[String],
) -> Result<Vec<(String, &'a str)>, CliError> {
    if !text.contains('=') {
        return Ok(names.iter().map(|n| (n.clone(), text)).collect());
    }
    let mut out = vec![];
    for part in text.split(',') {
        let Some((name, value)) = part.split_once('=') else {
            return Err(usage(
                option,
                text,
                "expected VALUE or NAME=VALUE,NAME=VALUE",
            ));
        };
        let name = name.trim();
        if !names.iter().any(|n| n == name) {
            return Err(usage(
                option,
                text,
                &format!(
                    "no floating bush named '{name}' (floating bushes: {})",
                    names.join(", ")
                ),
            ));
        }
        out.push((name.to_string(), value.trim()));
    }
    Ok(out)
}

fn bushes_required(option: &str, text: &str, names: &[String]) -> Result<(), CliError> {
    if names.is_empty() {
        Err(usage(
            option,
            text,
            "the model has no floating-bush bearings",
        ))
    } else {
        Ok(())
    }
}

fn set_clearance(
    model: &mut RotorModel,
    parsed: &ParsedArgs,
    option: &str,
    inner: bool,
) -> Result<(), CliError> {
    let Some(text) = parsed.value(option) else {
        return Ok(());
    };
    let names = bush_names(model);
    bushes_required(option, text, &names)?;
    for (name, value) in per_bush(option, text, &names)? {
        let diametral = quantity(option, value, Quantity::Length, 0.0, true, "3mil")?;
        if diametral > 0.01 {
            return Err(usage(
                option,
                value,
                "expected a diametral clearance below 10 mm (typical: 1 to 10 mil)",
            ));
        }
        for b in model.bearings.iter_mut().filter(|b| b.name == name) {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                if inner {
                    fb.inner_clearance = 0.5 * diametral;
                } else {
                    fb.outer_clearance = 0.5 * diametral;
                }
            }
        }
    }
    Ok(())
}

/// The model with `--inner-clearance`, `--outer-clearance`, `--ring-speed` and `--seize` applied.
pub fn apply(mut model: RotorModel, parsed: &ParsedArgs) -> Result<RotorModel, CliError> {
    set_clearance(&mut model, parsed, "inner-clearance", true)?;
    set_clearance(&mut model, parsed, "outer-clearance", false)?;
    let names = bush_names(&model);
    if let Some(text) = parsed.value("ring-speed") {
        bushes_required("ring-speed", text, &names)?;
        let mode = if text.trim() == "torque-balance" {
            RingSpeed::TorqueBalance
        } else {
            match text.trim().parse::<f64>() {
                Ok(r) if r > 0.0 && r <= 1.0 => RingSpeed::Ratio(r),
                _ => {
                    return Err(usage(
                        "ring-speed",
                        text,
                        "expected a ratio 0 < r <= 1 such as 0.2, or torque-balance",
                    ))
                }
            }
        };
        for b in &mut model.bearings {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                fb.ring_speed = mode.clone();
            }
        }
    }
    if let Some(text) = parsed.value("seize") {
        bushes_required("seize", text, &names)?;
        let list: Vec<String> = match text.trim() {
            "all" => names.clone(),
            "none" => vec![],
            t => t.split(',').map(|s| s.trim().to_string()).collect(),
        };
        if let Some(bad) = list.iter().find(|n| !names.contains(n)) {
            return Err(usage(
                "seize",
                text,
                &format!(
                    "no floating bush named '{bad}' (floating bushes: {}; or all, none)",
                    names.join(", ")
                ),
            ));
        }
        for b in &mut model.bearings {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                fb.seized = list.contains(&b.name);
            }
        }
    }
    Ok(model)
}
