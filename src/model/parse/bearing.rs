//! Bearing entries: floating-bush, plain-journal and linear bearings with their clearances and
//! coefficient tables.

use super::fields::{value_kind, Range};
use super::{Builder, ModelErrorKind, Result};
use crate::model::raw::{
    QText, RawCoefficients, RawFloatingBush, RawLinear, RawLinearRow, RawPlainJournal,
};
use crate::model::types::*;
use crate::model::viscosity::WaltherOil;
use crate::units::Quantity;
use serde_json::{Map, Value};

const BEARING_TYPES: [&str; 3] = ["floating_bush", "plain_journal", "linear"];

impl Builder<'_> {
    /// A bearing, and the (inner, outer) film temperatures [K] of the films whose viscosity came
    /// from the oil.
    pub(super) fn bearing(
        &self,
        value: &Value,
        path: &str,
        model: &RotorModel,
        stations: &[f64],
        oil: Option<&WaltherOil>,
    ) -> Result<(Bearing, (Option<f64>, Option<f64>))> {
        let Some(map) = value.as_object() else {
            return Err(self.err(
                ModelErrorKind::Schema,
                path,
                format!("expected a table, found {}", value_kind(value)),
            ));
        };
        let kind = match map.get("type") {
            Some(Value::String(s)) => s.clone(),
            Some(other) => {
                return Err(self.err(
                    ModelErrorKind::Schema,
                    &format!("{path}.type"),
                    format!(
                        "expected a string, one of {}; found {}",
                        BEARING_TYPES.join(", "),
                        value_kind(other)
                    ),
                ))
            }
            None => {
                return Err(self.err(
                    ModelErrorKind::Schema,
                    path,
                    format!(
                        "missing required key `type` (one of {})",
                        BEARING_TYPES.join(", ")
                    ),
                ))
            }
        };
        let mut rest: Map<String, Value> = map.clone();
        rest.remove("type");
        let rest = Value::Object(rest);
        let p = |key: &str| format!("{path}.{key}");
        match kind.as_str() {
            "floating_bush" => {
                let raw: RawFloatingBush = self.table(&rest, path)?;
                let name = self.string(&p("name"), &raw.name)?;
                let z = self.station(model, stations, &p("z"), &raw.z)?;
                let len =
                    |k: &str, t: &QText| self.quantity(&p(k), t, Quantity::Length, Range::Positive);
                let journal_diameter = len("journal_diameter", &raw.journal_diameter)?;
                let inner_length = len("inner_length", &raw.inner_length)?;
                let inner_clearance = self.clearance(
                    path,
                    "inner_clearance",
                    &raw.inner_clearance_radial,
                    &raw.inner_clearance_diametral,
                )?;
                let ring_outer_diameter = len("ring_outer_diameter", &raw.ring_outer_diameter)?;
                if ring_outer_diameter <= journal_diameter {
                    return Err(self.err(
                        ModelErrorKind::Range,
                        &p("ring_outer_diameter"),
                        format!(
                            "{} must be larger than journal_diameter = {}",
                            raw.ring_outer_diameter.shown(),
                            raw.journal_diameter.shown()
                        ),
                    ));
                }
                let outer_length = len("outer_length", &raw.outer_length)?;
                let outer_clearance = self.clearance(
                    path,
                    "outer_clearance",
                    &raw.outer_clearance_radial,
                    &raw.outer_clearance_diametral,
                )?;
                let ring_mass = self.quantity(
                    &p("ring_mass"),
                    &raw.ring_mass,
                    Quantity::Mass,
                    Range::Positive,
                )?;
                let ring_polar_inertia = self.quantity(
                    &p("ring_polar_inertia"),
                    &raw.ring_polar_inertia,
                    Quantity::Inertia,
                    Range::Positive,
                )?;
                let (inner_viscosity, inner_temperature) = self.film_viscosity(
                    path,
                    "inner_",
                    &raw.inner_viscosity,
                    &raw.inner_temperature,
                    oil,
                )?;
                let (outer_viscosity, outer_temperature) = self.film_viscosity(
                    path,
                    "outer_",
                    &raw.outer_viscosity,
                    &raw.outer_temperature,
                    oil,
                )?;
                let mode = match &raw.ring_speed {
                    Some(t) => Some(self.string(&p("ring_speed"), t)?),
                    None => None,
                };
                let ring_speed = match (mode.as_deref(), &raw.ring_speed_ratio) {
                    (Some("ratio") | None, Some(r)) => RingSpeed::Ratio(self.number_in(
                        &p("ring_speed_ratio"),
                        r,
                        0.0,
                        1.0,
                        (true, true),
                    )?),
                    (Some("ratio"), None) => {
                        return Err(self.err(
                            ModelErrorKind::Conflict,
                            path,
                            "ring_speed = \"ratio\" needs ring_speed_ratio (a number in (0, 1))",
                        ))
                    }
                    (Some("torque_balance"), None) => RingSpeed::TorqueBalance,
                    (Some("torque_balance"), Some(_)) => {
                        return Err(self.err(
                            ModelErrorKind::Conflict,
                            &p("ring_speed_ratio"),
                            "ring_speed_ratio applies only to ring_speed = \"ratio\"; remove it for \
                             \"torque_balance\"",
                        ))
                    }
                    (None, None) => {
                        return Err(self.err(
                            ModelErrorKind::Schema,
                            path,
                            "missing ring_speed (\"ratio\" with ring_speed_ratio, or \"torque_balance\")",
                        ))
                    }
                    (Some(other), _) => {
                        return Err(self.err(
                            ModelErrorKind::Reference,
                            &p("ring_speed"),
                            format!("unknown ring_speed \"{other}\" (allowed: \"ratio\", \"torque_balance\")"),
                        ))
                    }
                };
                let seized = match &raw.seized {
                    Some(v) => self.boolean(&p("seized"), v)?,
                    None => false,
                };
                let bearing = Bearing {
                    name,
                    z,
                    kind: BearingKind::FloatingBush(FloatingBush {
                        journal_diameter,
                        inner_length,
                        inner_clearance,
                        ring_outer_diameter,
                        outer_length,
                        outer_clearance,
                        ring_mass,
                        ring_polar_inertia,
                        inner_viscosity,
                        outer_viscosity,
                        ring_speed,
                        seized,
                    }),
                };
                Ok((bearing, (inner_temperature, outer_temperature)))
            }
            "plain_journal" => {
                let raw: RawPlainJournal = self.table(&rest, path)?;
                let name = self.string(&p("name"), &raw.name)?;
                let z = self.station(model, stations, &p("z"), &raw.z)?;
                let diameter = self.quantity(
                    &p("diameter"),
                    &raw.diameter,
                    Quantity::Length,
                    Range::Positive,
                )?;
                let length =
                    self.quantity(&p("length"), &raw.length, Quantity::Length, Range::Positive)?;
                let clearance = self.clearance(
                    path,
                    "clearance",
                    &raw.clearance_radial,
                    &raw.clearance_diametral,
                )?;
                let (viscosity, temperature) =
                    self.film_viscosity(path, "", &raw.viscosity, &raw.temperature, oil)?;
                let bearing = Bearing {
                    name,
                    z,
                    kind: BearingKind::PlainJournal(PlainJournal {
                        diameter,
                        length,
                        clearance,
                        viscosity,
                    }),
                };
                Ok((bearing, (temperature, None)))
            }
            "linear" => {
                let raw: RawLinear = self.table(&rest, path)?;
                let name = self.string(&p("name"), &raw.name)?;
                let z = self.station(model, stations, &p("z"), &raw.z)?;
                let constant = raw.coefficients().any();
                let table = match (&raw.table, constant) {
                    (Some(_), true) => return Err(self.err(
                        ModelErrorKind::Conflict,
                        path,
                        "give either constant coefficients (kxx ... cyy) or a `table`, not both",
                    )),
                    (None, _) => vec![self.coefficients(path, 0.0, &raw.coefficients())?],
                    (Some(rows), false) => {
                        let Some(rows) = rows.as_array() else {
                            return Err(self.err(
                                ModelErrorKind::Schema,
                                &p("table"),
                                format!(
                                    "expected an array of rows like [{{speed = \"1000 rpm\", kxx = \"1e7 N/m\"}}], found {}",
                                    value_kind(rows)
                                ),
                            ));
                        };
                        if rows.is_empty() {
                            return Err(self.err(
                                ModelErrorKind::Schema,
                                &p("table"),
                                "the table has no rows",
                            ));
                        }
                        let mut out: Vec<LinearCoefficients> = Vec::with_capacity(rows.len());
                        for (i, row) in rows.iter().enumerate() {
                            let rp = format!("{path}.table[{}]", i + 1);
                            let r: RawLinearRow = self.table(row, &rp)?;
                            let speed = self.quantity(
                                &format!("{rp}.speed"),
                                &r.speed,
                                Quantity::AngularSpeed,
                                Range::NonNegative,
                            )?;
                            if let Some(prev) = out.last() {
                                if speed <= prev.speed {
                                    return Err(self.err(
                                        ModelErrorKind::Range,
                                        &format!("{rp}.speed"),
                                        format!(
                                            "{} must be greater than the previous row's speed (rows in \
                                             increasing speed order)",
                                            r.speed.shown()
                                        ),
                                    ));
                                }
                            }
                            out.push(self.coefficients(&rp, speed, &r.coefficients())?);
                        }
                        out
                    }
                };
                let bearing = Bearing {
                    name,
                    z,
                    kind: BearingKind::Linear(LinearBearing { table }),
                };
                Ok((bearing, (None, None)))
            }
            other => Err(self.err(
                ModelErrorKind::Reference,
                &format!("{path}.type"),
                format!(
                    "unknown bearing type \"{other}\" (allowed: {})",
                    BEARING_TYPES.join(", ")
                ),
            )),
        }
    }

    pub(super) fn coefficients(
        &self,
        path: &str,
        speed: f64,
        c: &RawCoefficients,
    ) -> Result<LinearCoefficients> {
        let k = |key: &str, t: &Option<QText>| {
            self.opt_quantity(
                &format!("{path}.{key}"),
                t,
                Quantity::Stiffness,
                Range::Any,
                0.0,
            )
        };
        let d = |key: &str, t: &Option<QText>| {
            self.opt_quantity(
                &format!("{path}.{key}"),
                t,
                Quantity::Damping,
                Range::Any,
                0.0,
            )
        };
        Ok(LinearCoefficients {
            speed,
            k: [
                [k("kxx", &c.kxx)?, k("kxy", &c.kxy)?],
                [k("kyx", &c.kyx)?, k("kyy", &c.kyy)?],
            ],
            c: [
                [d("cxx", &c.cxx)?, d("cxy", &c.cxy)?],
                [d("cyx", &c.cyx)?, d("cyy", &c.cyy)?],
            ],
        })
    }

    /// A radial clearance given as `{base}_radial` or `{base}_diametral` (exactly one).
    pub(super) fn clearance(
        &self,
        path: &str,
        base: &str,
        radial: &Option<QText>,
        diametral: &Option<QText>,
    ) -> Result<f64> {
        match (radial, diametral) {
            (Some(r), None) => self.quantity(
                &format!("{path}.{base}_radial"),
                r,
                Quantity::Length,
                Range::Positive,
            ),
            (None, Some(d)) => Ok(0.5
                * self.quantity(
                    &format!("{path}.{base}_diametral"),
                    d,
                    Quantity::Length,
                    Range::Positive,
                )?),
            (Some(_), Some(_)) => Err(self.err(
                ModelErrorKind::Conflict,
                path,
                format!("give either {base}_radial or {base}_diametral, not both"),
            )),
            (None, None) => Err(self.err(
                ModelErrorKind::Conflict,
                path,
                format!("missing {base}_radial or {base}_diametral (give one of them)"),
            )),
        }
    }
}
