//! One set of model overrides for every command that builds a model: ring speed, diametral
//! clearances, seized bushes, unbalance and Alford scales, oil supply temperature and viscosity
//! scale. The same names, units and checks on every command (docs/cli.md, "Model overrides").

use clap::Args;

use super::args::{factor_parser, quantity, quantity_parser, Given};
use super::error::CliError;
use turborotor::model::{BearingKind, RingSpeed, RotorModel};
use turborotor::transient::{OilLaw, NOMINAL_SUPPLY_TEMPERATURE};
use turborotor::units::Quantity;

/// Largest unbalance or Alford scale (the FMU's `unbalance_scale` / `alford_scale` range).
const SCALE_MAX: f64 = 1e3;
/// Range of the viscosity scale (the FMU's `oil.viscosity_scale`).
const VISCOSITY_SCALE_RANGE: (f64, f64) = (0.01, 100.0);
/// Range of the oil supply temperature [K] (the FMU's `oil.supply_temperature`: -50 to 200 degC).
const SUPPLY_TEMPERATURE_RANGE: (f64, f64) = (223.15, 473.15);
/// Largest diametral clearance accepted [m].
const CLEARANCE_MAX: f64 = 0.01;

/// A diametral clearance for every floating bush or per named bush.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearances {
    /// (bearing name, or None for every bush; diametral clearance [m]).
    pub values: Vec<(Option<String>, f64)>,
    pub text: String,
}

fn clearance_value(text: &str) -> Result<f64, String> {
    let d = quantity(text, Quantity::Length, 0.0, true, "3mil")?;
    if d > CLEARANCE_MAX {
        return Err(format!(
            "'{text}': expected a diametral clearance below 10 mm (typical: 1 to 10 mil)"
        ));
    }
    Ok(d)
}

fn parse_clearances(text: &str) -> Result<Clearances, String> {
    let values = if text.contains('=') {
        text.split(',')
            .map(|part| {
                let (name, value) = part
                    .split_once('=')
                    .ok_or_else(|| "expected VALUE or NAME=VALUE,NAME=VALUE".to_string())?;
                Ok((
                    Some(name.trim().to_string()),
                    clearance_value(value.trim())?,
                ))
            })
            .collect::<Result<Vec<_>, String>>()?
    } else {
        vec![(None, clearance_value(text.trim())?)]
    };
    Ok(Clearances {
        values,
        text: text.to_string(),
    })
}

fn parse_ring_speed(text: &str) -> Result<RingSpeed, String> {
    let t = text.trim();
    if t == "torque-balance" {
        return Ok(RingSpeed::TorqueBalance);
    }
    match t.parse::<f64>() {
        Ok(r) if r > 0.0 && r <= 1.0 => Ok(RingSpeed::Ratio(r)),
        _ => Err("expected a ratio 0 < r <= 1 such as 0.2, or torque-balance".into()),
    }
}

fn supply_temperature(text: &str) -> Result<Given, String> {
    let g = quantity_parser(Quantity::Temperature, 0.0, true, "90degC")(text)?;
    let (lo, hi) = SUPPLY_TEMPERATURE_RANGE;
    if !(lo..=hi).contains(&g.si) {
        return Err("expected a temperature from -50degC to 200degC such as 90degC".into());
    }
    Ok(g)
}

/// Model overrides, applied in this order after any `--study` preset.
#[derive(Args, Debug, Clone, Default, PartialEq)]
#[command(next_help_heading = "Model overrides (default: the model file's values)")]
pub struct ModelOverrides {
    /// Ring speed of every floating bush: a ratio of shaft speed in (0, 1], or torque-balance
    /// (FMU: *.ring_speed_ratio, *.ring_torque_balance)
    #[arg(long, allow_hyphen_values = true, value_name = "RATIO|torque-balance", value_parser = parse_ring_speed)]
    pub ring_speed: Option<RingSpeed>,
    /// DIAMETRAL inner-film clearance of every floating bush (or of the named ones), e.g. 3mil
    /// (FMU: *.inner_clearance, radial)
    #[arg(long, allow_hyphen_values = true, value_name = "CLEARANCE|NAME=CLEARANCE,..", value_parser = parse_clearances)]
    pub inner_clearance: Option<Clearances>,
    /// DIAMETRAL outer-film clearance of every floating bush (or of the named ones), e.g. 6mil
    /// (FMU: *.outer_clearance, radial)
    #[arg(long, allow_hyphen_values = true, value_name = "CLEARANCE|NAME=CLEARANCE,..", value_parser = parse_clearances)]
    pub outer_clearance: Option<Clearances>,
    /// Floating bushes whose ring is seized to the shaft (plain bearings on the outer film)
    /// (FMU: *.seized)
    #[arg(long, value_name = "NAME,..|all|none")]
    pub seize: Option<String>,
    /// Factor on every unbalance of the model, 0 to 1000 (FMU: unbalance_scale)
    #[arg(long, allow_hyphen_values = true, value_name = "K", value_parser = factor_parser(0.0, SCALE_MAX, "factor on every unbalance of the model"))]
    pub unbalance_scale: Option<f64>,
    /// Factor on every Alford cross-coupling stiffness of the model, 0 to 1000 (FMU: alford_scale)
    #[arg(long, allow_hyphen_values = true, value_name = "K", value_parser = factor_parser(0.0, SCALE_MAX, "factor on every Alford stiffness of the model"))]
    pub alford_scale: Option<f64>,
    /// Oil supply temperature, -50 to 200 degC; needs an [oil] in the model: films given by a
    /// temperature keep their rise over the 90 degC nominal supply and take the oil's Walther
    /// viscosity there, films given by a viscosity scale by mu(supply) / mu(90 degC)
    /// (FMU: oil.supply_temperature)
    #[arg(long, allow_hyphen_values = true, value_name = "TEMPERATURE", value_parser = supply_temperature)]
    pub oil_temperature: Option<Given>,
    /// Factor on every film viscosity (after the oil temperature), 0.01 to 100
    /// (FMU: oil.viscosity_scale)
    #[arg(long, allow_hyphen_values = true, value_name = "K", value_parser = factor_parser(VISCOSITY_SCALE_RANGE.0, VISCOSITY_SCALE_RANGE.1, "factor on every film viscosity"))]
    pub viscosity_scale: Option<f64>,
}

/// The option as clap shows it in its own messages, with its value name.
fn shown(option: &str) -> String {
    let value = match option {
        "inner-clearance" | "outer-clearance" => "CLEARANCE|NAME=CLEARANCE,..",
        "ring-speed" => "RATIO|torque-balance",
        "seize" => "NAME,..|all|none",
        "oil-temperature" => "TEMPERATURE",
        _ => "K",
    };
    format!("--{option} <{value}>")
}

fn usage(option: &str, value: &str, expected: &str) -> CliError {
    CliError::Usage(format!(
        "invalid value '{value}' for '{}': {expected}",
        shown(option)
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

fn set_clearances(
    model: &mut RotorModel,
    option: &str,
    given: &Clearances,
    inner: bool,
) -> Result<(), CliError> {
    let names = bush_names(model);
    bushes_required(option, &given.text, &names)?;
    for (name, diametral) in &given.values {
        if let Some(n) = name {
            if !names.contains(n) {
                return Err(usage(
                    option,
                    &given.text,
                    &format!(
                        "no floating bush named '{n}' (floating bushes: {})",
                        names.join(", ")
                    ),
                ));
            }
        }
        for b in model
            .bearings
            .iter_mut()
            .filter(|b| name.as_ref().is_none_or(|n| *n == b.name))
        {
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

fn seize(model: &mut RotorModel, text: &str) -> Result<(), CliError> {
    let names = bush_names(model);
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
    Ok(())
}

/// The film viscosities at the oil supply temperature: the transient layer's oil law
/// (`OilLaw`, the one the FMU's `oil.supply_temperature` input follows) applied to the model.
fn set_oil_temperature(model: &mut RotorModel, given: &Given) -> Result<(), CliError> {
    if model.oil.is_none() {
        return Err(usage(
            "oil-temperature",
            &given.text,
            &format!(
                "model '{}' has no [oil] section, so its film viscosities do not depend on the supply temperature (use --viscosity-scale)",
                model.name
            ),
        ));
    }
    let law =
        OilLaw::new(model).map_err(|e| usage("oil-temperature", &given.text, &e.to_string()))?;
    for (i, b) in model.bearings.iter_mut().enumerate() {
        let scales = law.scales(i, given.si, 1.0);
        if !scales.iter().all(|s| s.is_finite() && *s > 0.0) {
            return Err(usage(
                "oil-temperature",
                &given.text,
                "the model's oil gives no finite viscosity there",
            ));
        }
        match &mut b.kind {
            BearingKind::FloatingBush(fb) => {
                fb.inner_viscosity *= scales[0];
                fb.outer_viscosity *= scales[1];
            }
            BearingKind::PlainJournal(pj) => pj.viscosity *= scales[0],
            BearingKind::Linear(_) => {}
        }
    }
    let rise = given.si - NOMINAL_SUPPLY_TEMPERATURE;
    for f in &mut model.film_temperatures {
        f.inner = f.inner.map(|t| t + rise);
        f.outer = f.outer.map(|t| t + rise);
    }
    Ok(())
}

fn scale_viscosities(model: &mut RotorModel, k: f64) {
    for b in &mut model.bearings {
        match &mut b.kind {
            BearingKind::FloatingBush(fb) => {
                fb.inner_viscosity *= k;
                fb.outer_viscosity *= k;
            }
            BearingKind::PlainJournal(pj) => pj.viscosity *= k,
            BearingKind::Linear(_) => {}
        }
    }
}

impl ModelOverrides {
    /// The model with every given override applied. `unbalance_scale_in_analysis` leaves the
    /// unbalance scale to the caller (the unbalance response takes it as an analysis option).
    pub fn apply(
        &self,
        mut model: RotorModel,
        unbalance_scale_in_analysis: bool,
    ) -> Result<RotorModel, CliError> {
        if let Some(c) = &self.inner_clearance {
            set_clearances(&mut model, "inner-clearance", c, true)?;
        }
        if let Some(c) = &self.outer_clearance {
            set_clearances(&mut model, "outer-clearance", c, false)?;
        }
        if let Some(mode) = &self.ring_speed {
            let names = bush_names(&model);
            let text = match mode {
                RingSpeed::Ratio(r) => r.to_string(),
                RingSpeed::TorqueBalance => "torque-balance".into(),
            };
            bushes_required("ring-speed", &text, &names)?;
            for b in &mut model.bearings {
                if let BearingKind::FloatingBush(fb) = &mut b.kind {
                    fb.ring_speed = mode.clone();
                }
            }
        }
        if let Some(text) = &self.seize {
            seize(&mut model, text)?;
        }
        if let (Some(k), false) = (self.unbalance_scale, unbalance_scale_in_analysis) {
            for u in &mut model.unbalances {
                u.magnitude *= k;
            }
        }
        if let Some(k) = self.alford_scale {
            for a in &mut model.alford {
                a.law.k *= k;
            }
        }
        if let Some(t) = &self.oil_temperature {
            set_oil_temperature(&mut model, t)?;
        }
        if let Some(k) = self.viscosity_scale {
            scale_viscosities(&mut model, k);
        }
        Ok(model)
    }
}
