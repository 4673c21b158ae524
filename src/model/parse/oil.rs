//! The `[oil]` table, its fitted viscosity law, and film viscosities given directly or through
//! the oil at a film temperature.

use super::fields::Range;
use super::show::{si_shown, trim_number};
use super::{
    Builder, ModelErrorKind, Result, OIL_DENSITY_EXPANSION_MAX, OIL_DENSITY_RANGE,
    OIL_TEMPERATURE_RANGE_C, OIL_VISCOSITY_RANGE_CST,
};
use crate::model::raw::{QText, RawOil};
use crate::model::types::*;
use crate::model::viscosity::WaltherOil;
use crate::units::Quantity;
use serde_json::Value;

const KELVIN: f64 = 273.15;

impl Builder<'_> {
    /// An oil or film temperature [K] inside [`OIL_TEMPERATURE_RANGE_C`].
    pub(super) fn oil_temperature(&self, path: &str, text: &QText) -> Result<f64> {
        let (lo, hi) = OIL_TEMPERATURE_RANGE_C;
        self.quantity_in(
            path,
            text,
            Quantity::Temperature,
            (lo + KELVIN, hi + KELVIN),
            &format!(
                "{lo} to {hi} degC ({} to {} K)",
                trim_number(lo + KELVIN),
                trim_number(hi + KELVIN)
            ),
        )
    }

    /// The `[oil]` table and its fitted viscosity law.
    pub(super) fn oil(&self, value: &Value) -> Result<(Oil, WaltherOil)> {
        let raw: RawOil = self.table(value, "oil")?;
        let name = self.string("oil.name", &raw.name)?;
        if name.trim().is_empty() {
            return Err(self.err(ModelErrorKind::Schema, "oil.name", "name must not be empty"));
        }
        let (vlo, vhi) = OIL_VISCOSITY_RANGE_CST;
        let viscosity = |key: &str, t: &QText| {
            self.quantity_in(
                &format!("oil.{key}"),
                t,
                Quantity::KinematicViscosity,
                (vlo * 1e-6, vhi * 1e-6),
                &format!("{vlo} to {vhi} cSt"),
            )
        };
        let t1 = self.oil_temperature("oil.temperature_1", &raw.temperature_1)?;
        let nu1 = viscosity("viscosity_1", &raw.viscosity_1)?;
        let t2 = self.oil_temperature("oil.temperature_2", &raw.temperature_2)?;
        let nu2 = viscosity("viscosity_2", &raw.viscosity_2)?;
        let (dlo, dhi) = OIL_DENSITY_RANGE;
        let density_15c = self.quantity_in(
            "oil.density_15c",
            &raw.density_15c,
            Quantity::Density,
            OIL_DENSITY_RANGE,
            &format!("{dlo} to {dhi} kg/m^3"),
        )?;
        let density_expansion = match &raw.density_expansion {
            Some(t) => self.quantity_in(
                "oil.density_expansion",
                t,
                Quantity::ThermalExpansion,
                (0.0, OIL_DENSITY_EXPANSION_MAX),
                &format!("0 to {OIL_DENSITY_EXPANSION_MAX} 1/K"),
            )?,
            None => DEFAULT_DENSITY_EXPANSION,
        };
        // Points closer than 1 K make the fitted slope meaningless (and equal ones have none).
        if (t1 - t2).abs() < 1.0 {
            return Err(self.err(
                ModelErrorKind::Range,
                "oil.temperature_2",
                format!(
                    "{} is within 1 K of temperature_1 = {}; the two catalogue points need \
                     different temperatures (typically 40 and 100 degC)",
                    raw.temperature_2.shown(),
                    raw.temperature_1.shown()
                ),
            ));
        }
        // Walther's law is monotonic: a viscosity that does not fall with temperature has no fit.
        if (nu1 - nu2) * (t2 - t1) <= 0.0 {
            return Err(self.err(
                ModelErrorKind::Range,
                "oil.viscosity_2",
                format!(
                    "viscosity_1 = {} at temperature_1 = {} and viscosity_2 = {} at \
                     temperature_2 = {}: the viscosity must fall as the temperature rises",
                    raw.viscosity_1.shown(),
                    raw.temperature_1.shown(),
                    raw.viscosity_2.shown(),
                    raw.temperature_2.shown()
                ),
            ));
        }
        let walther = WaltherOil::fit(
            t1 - KELVIN,
            nu1 * 1e6,
            t2 - KELVIN,
            nu2 * 1e6,
            density_15c,
            density_expansion,
        )
        .map_err(|e| {
            self.err(
                ModelErrorKind::Range,
                "oil",
                format!("cannot fit the oil: {e}"),
            )
        })?;
        let oil = Oil {
            name,
            points: [
                ViscosityPoint {
                    temperature: t1,
                    kinematic_viscosity: nu1,
                },
                ViscosityPoint {
                    temperature: t2,
                    kinematic_viscosity: nu2,
                },
            ],
            density_15c,
            density_expansion,
        };
        Ok((oil, walther))
    }

    /// A film's dynamic viscosity from `{prefix}viscosity` or, with the file's oil,
    /// `{prefix}temperature` (exactly one); also the temperature [K] when that was given.
    pub(super) fn film_viscosity(
        &self,
        path: &str,
        prefix: &str,
        viscosity: &Option<QText>,
        temperature: &Option<QText>,
        oil: Option<&WaltherOil>,
    ) -> Result<(f64, Option<f64>)> {
        let vkey = format!("{prefix}viscosity");
        let tkey = format!("{prefix}temperature");
        match (viscosity, temperature) {
            (Some(v), None) => Ok((
                self.quantity(
                    &format!("{path}.{vkey}"),
                    v,
                    Quantity::Viscosity,
                    Range::Positive,
                )?,
                None,
            )),
            (None, Some(t)) => {
                let tpath = format!("{path}.{tkey}");
                let Some(oil) = oil else {
                    return Err(self.err(
                        ModelErrorKind::Conflict,
                        &tpath,
                        format!(
                            "{} needs an [oil] table to compute the viscosity from (or give \
                             {vkey} directly)",
                            t.shown()
                        ),
                    ));
                };
                let kelvin = self.oil_temperature(&tpath, t)?;
                let mu = oil.dynamic_viscosity(kelvin - KELVIN);
                // Cannot fail for a validated oil inside the temperature range; kept as a guard.
                if !(mu.is_finite() && mu > 0.0) {
                    return Err(self.err(
                        ModelErrorKind::Range,
                        &tpath,
                        format!(
                            "{} gives the viscosity {} (must be finite and > 0)",
                            t.shown(),
                            si_shown(mu, Quantity::Viscosity)
                        ),
                    ));
                }
                Ok((mu, Some(kelvin)))
            }
            (Some(_), Some(_)) => Err(self.err(
                ModelErrorKind::Conflict,
                path,
                format!("give either {vkey} or {tkey}, not both"),
            )),
            (None, None) => Err(self.err(
                ModelErrorKind::Conflict,
                path,
                format!(
                    "missing {vkey} or {tkey} (give one of them; a temperature needs an [oil] \
                     table)"
                ),
            )),
        }
    }
}
