//! The whole model from the file's tables: the top-level keys, materials, the shaft and its
//! stations, and the components placed at those stations.

use super::fields::{entry_path, list, value_kind, Names, Range};
use super::show::{in_users_unit, si_shown};
use super::{Builder, ModelErrorKind, Result, MAX_ELEMENTS_TOTAL};
use crate::model::raw::{
    QText, RawAlford, RawDisk, RawHeader, RawMaterial, RawProbe, RawRegion, RawRub, RawShaft,
    RawUnbalance,
};
use crate::model::types::*;
use crate::units::Quantity;
use serde_json::Value;
use std::collections::{BTreeMap, HashSet};

const TOP_LEVEL_KEYS: [&str; 11] = [
    "model",
    "material",
    "oil",
    "shaft",
    "disk",
    "region",
    "probe",
    "bearing",
    "unbalance",
    "alford",
    "rub",
];
/// Friction coefficient of a rub when the file gives none (dry steel on aluminium, about 0.2).
const DEFAULT_RUB_FRICTION: f64 = 0.2;
/// Largest Alford speed exponent accepted (the stage torque goes with about speed squared).
const MAX_ALFORD_EXPONENT: f64 = 4.0;

impl Builder<'_> {
    pub(super) fn build(&self, root: &Value) -> Result<RotorModel> {
        let Some(top) = root.as_object() else {
            return Err(self.err(
                ModelErrorKind::Schema,
                "",
                "the file must be a table of tables",
            ));
        };
        for key in top.keys() {
            if !TOP_LEVEL_KEYS.contains(&key.as_str()) {
                return Err(self.err(
                    ModelErrorKind::UnknownKey,
                    key,
                    format!(
                        "unknown key `{key}` at the top level (allowed: {})",
                        TOP_LEVEL_KEYS.join(", ")
                    ),
                ));
            }
        }
        let header: RawHeader = match top.get("model") {
            Some(v) => self.table(v, "model")?,
            None => {
                return Err(self.err(
                    ModelErrorKind::Schema,
                    "model",
                    "missing [model] table with `name`",
                ))
            }
        };
        let materials = self.materials(top.get("material"))?;
        let oil = match top.get("oil") {
            Some(v) => Some(self.oil(v)?),
            None => None,
        };
        let shaft = self.shaft(&list(top, "shaft", self)?, &materials)?;
        let mut model = RotorModel {
            name: self.string("model.name", &header.name)?,
            description: match &header.description {
                Some(d) => self.string("model.description", d)?,
                None => String::new(),
            },
            shaft,
            disks: vec![],
            bearings: vec![],
            unbalances: vec![],
            alford: vec![],
            regions: vec![],
            probes: vec![],
            oil: oil.as_ref().map(|(o, _)| o.clone()),
            film_temperatures: vec![],
            rubs: vec![],
        };
        let stations = model.station_positions();
        let total = *stations.last().unwrap_or(&0.0);

        let mut names = Names::default();
        for (i, v) in list(top, "disk", self)?.iter().enumerate() {
            let path = entry_path("disk", i, v);
            let raw: RawDisk = self.table(v, &path)?;
            let name = self.string(&format!("{path}.name"), &raw.name)?;
            names.check(self, "disk", &name, &path)?;
            let z = self.station(&model, &stations, &format!("{path}.z"), &raw.z)?;
            let mass = self.quantity(
                &format!("{path}.mass"),
                &raw.mass,
                Quantity::Mass,
                Range::Positive,
            )?;
            let polar_inertia = self.opt_quantity(
                &format!("{path}.polar_inertia"),
                &raw.polar_inertia,
                Quantity::Inertia,
                Range::NonNegative,
                0.0,
            )?;
            let transverse_inertia = self.opt_quantity(
                &format!("{path}.transverse_inertia"),
                &raw.transverse_inertia,
                Quantity::Inertia,
                Range::NonNegative,
                0.0,
            )?;
            let gyroscopic_factor = match raw.gyroscopic_factor {
                Some(g) => self.number_in(
                    &format!("{path}.gyroscopic_factor"),
                    &g,
                    0.0,
                    1.0,
                    (false, false),
                )?,
                None => 1.0,
            };
            model.disks.push(Disk {
                name,
                z,
                mass,
                polar_inertia,
                transverse_inertia,
                gyroscopic_factor,
            });
        }

        for (i, v) in list(top, "region", self)?.iter().enumerate() {
            let path = entry_path("region", i, v);
            let raw: RawRegion = self.table(v, &path)?;
            let name = self.string(&format!("{path}.name"), &raw.name)?;
            names.check(self, "region", &name, &path)?;
            let tol = (1e-6 * total).max(1e-9);
            let from = self.quantity(
                &format!("{path}.from"),
                &raw.from,
                Quantity::Length,
                Range::Any,
            )?;
            let to = self.quantity(&format!("{path}.to"), &raw.to, Quantity::Length, Range::Any)?;
            for (key, z, text) in [("from", from, &raw.from), ("to", to, &raw.to)] {
                if z < -tol || z > total + tol {
                    return Err(self.err(
                        ModelErrorKind::Range,
                        &format!("{path}.{key}"),
                        format!(
                            "{} = {} is outside the shaft, which spans 0 to {}",
                            text.shown(),
                            si_shown(z, Quantity::Length),
                            in_users_unit(total, text)
                        ),
                    ));
                }
            }
            if from >= to {
                return Err(self.err(
                    ModelErrorKind::Range,
                    &path,
                    format!(
                        "from = {} must be less than to = {}",
                        raw.from.shown(),
                        raw.to.shown()
                    ),
                ));
            }
            model.regions.push(Region {
                name,
                from: from.max(0.0),
                to: to.min(total),
            });
        }

        for (i, v) in list(top, "probe", self)?.iter().enumerate() {
            let path = entry_path("probe", i, v);
            let raw: RawProbe = self.table(v, &path)?;
            let name = self.string(&format!("{path}.name"), &raw.name)?;
            names.check(self, "probe", &name, &path)?;
            let z = self.station(&model, &stations, &format!("{path}.z"), &raw.z)?;
            model.probes.push(Probe { name, z });
        }

        for (i, v) in list(top, "bearing", self)?.iter().enumerate() {
            let path = entry_path("bearing", i, v);
            let walther = oil.as_ref().map(|(_, w)| w);
            let (bearing, temperatures) = self.bearing(v, &path, &model, &stations, walther)?;
            names.check(self, "bearing", &bearing.name, &path)?;
            if temperatures.0.is_some() || temperatures.1.is_some() {
                model.film_temperatures.push(FilmTemperatures {
                    bearing: bearing.name.clone(),
                    inner: temperatures.0,
                    outer: temperatures.1,
                });
            }
            model.bearings.push(bearing);
        }

        for (i, v) in list(top, "unbalance", self)?.iter().enumerate() {
            let path = format!("unbalance[{}]", i + 1);
            let raw: RawUnbalance = self.table(v, &path)?;
            let z = self.station(&model, &stations, &format!("{path}.z"), &raw.z)?;
            let magnitude = self.quantity(
                &format!("{path}.magnitude"),
                &raw.magnitude,
                Quantity::Unbalance,
                Range::NonNegative,
            )?;
            let phase = self.opt_quantity(
                &format!("{path}.phase"),
                &raw.phase,
                Quantity::Angle,
                Range::Any,
                0.0,
            )?;
            model.unbalances.push(Unbalance {
                z,
                magnitude,
                phase,
            });
        }

        for (i, v) in list(top, "alford", self)?.iter().enumerate() {
            let path = format!("alford[{}]", i + 1);
            let raw: RawAlford = self.table(v, &path)?;
            let z = self.station(&model, &stations, &format!("{path}.z"), &raw.z)?;
            let k = self.quantity(
                &format!("{path}.k"),
                &raw.k,
                Quantity::Stiffness,
                Range::Any,
            )?;
            let reference_speed = match &raw.reference_speed {
                Some(t) => Some(self.quantity(
                    &format!("{path}.reference_speed"),
                    t,
                    Quantity::AngularSpeed,
                    Range::Positive,
                )?),
                None => None,
            };
            let exponent = match (&raw.exponent, reference_speed) {
                (Some(t), Some(_)) => self.number_in(
                    &format!("{path}.exponent"),
                    t,
                    0.0,
                    MAX_ALFORD_EXPONENT,
                    (false, false),
                )?,
                (Some(_), None) => {
                    return Err(self.err(
                        ModelErrorKind::Schema,
                        &format!("{path}.exponent"),
                        "an exponent needs a reference_speed (k = k_ref |speed / reference_speed|^exponent); without one k is constant",
                    ))
                }
                (None, Some(_)) => AlfordLaw::DEFAULT_EXPONENT,
                (None, None) => 0.0,
            };
            let acts_on_static_offset = match &raw.acts_on_static_offset {
                Some(t) => self.boolean(&format!("{path}.acts_on_static_offset"), t)?,
                None => true,
            };
            model.alford.push(Alford {
                z,
                law: AlfordLaw {
                    k,
                    reference_speed,
                    exponent,
                },
                acts_on_static_offset,
            });
        }

        for (i, v) in list(top, "rub", self)?.iter().enumerate() {
            let path = entry_path("rub", i, v);
            let raw: RawRub = self.table(v, &path)?;
            let name = self.string(&format!("{path}.name"), &raw.name)?;
            names.check(self, "rub", &name, &path)?;
            let z = self.station(&model, &stations, &format!("{path}.z"), &raw.z)?;
            let clearance = self.quantity(
                &format!("{path}.radial_clearance"),
                &raw.radial_clearance,
                Quantity::Length,
                Range::Positive,
            )?;
            let radius = self.quantity(
                &format!("{path}.radius"),
                &raw.radius,
                Quantity::Length,
                Range::Positive,
            )?;
            let contact_stiffness = self.opt_quantity(
                &format!("{path}.contact_stiffness"),
                &raw.contact_stiffness,
                Quantity::Stiffness,
                Range::Positive,
                DEFAULT_CONTACT_STIFFNESS,
            )?;
            let friction_coefficient = self.opt_quantity(
                &format!("{path}.friction_coefficient"),
                &raw.friction_coefficient,
                Quantity::Dimensionless,
                Range::NonNegative,
                DEFAULT_RUB_FRICTION,
            )?;
            model.rubs.push(Rub {
                name,
                z,
                clearance,
                radius,
                contact_stiffness,
                friction_coefficient,
            });
        }
        Ok(model)
    }

    pub(super) fn materials(&self, value: Option<&Value>) -> Result<BTreeMap<String, Material>> {
        let mut out = BTreeMap::new();
        let Some(value) = value else { return Ok(out) };
        let Some(map) = value.as_object() else {
            return Err(self.err(
                ModelErrorKind::Schema,
                "material",
                format!(
                    "expected a table of named materials ([material.steel]), found {}",
                    value_kind(value)
                ),
            ));
        };
        for (name, v) in map {
            let path = format!("material.{name}");
            let raw: RawMaterial = self.table(v, &path)?;
            let e = self.quantity(
                &format!("{path}.youngs_modulus"),
                &raw.youngs_modulus,
                Quantity::Pressure,
                Range::Positive,
            )?;
            let density = self.quantity(
                &format!("{path}.density"),
                &raw.density,
                Quantity::Density,
                Range::Positive,
            )?;
            let g = match (&raw.shear_modulus, &raw.poisson_ratio) {
                (Some(g), None) => {
                    let gp = format!("{path}.shear_modulus");
                    let g = self.quantity(&gp, g, Quantity::Pressure, Range::Positive)?;
                    let nu = e / (2.0 * g) - 1.0;
                    if !(nu > -1.0 && nu < 0.5) {
                        return Err(self.err(
                            ModelErrorKind::Range,
                            &gp,
                            format!(
                                "E = {} and G = {} give Poisson's ratio E/(2G) - 1 = {nu:.4}, \
                                 outside the allowed range (-1, 0.5): G must be greater than E/3",
                                raw.youngs_modulus.shown(),
                                raw.shear_modulus
                                    .as_ref()
                                    .map(QText::shown)
                                    .unwrap_or_default()
                            ),
                        ));
                    }
                    g
                }
                (None, Some(nu)) => {
                    let nu = self.number_in(
                        &format!("{path}.poisson_ratio"),
                        nu,
                        -1.0,
                        0.5,
                        (true, true),
                    )?;
                    e / (2.0 * (1.0 + nu))
                }
                (Some(_), Some(_)) => {
                    return Err(self.err(
                        ModelErrorKind::Conflict,
                        &path,
                        "give either shear_modulus or poisson_ratio, not both",
                    ))
                }
                (None, None) => {
                    return Err(self.err(
                        ModelErrorKind::Conflict,
                        &path,
                        "missing shear_modulus or poisson_ratio (give one of them)",
                    ))
                }
            };
            out.insert(
                name.clone(),
                Material {
                    name: name.clone(),
                    youngs_modulus: e,
                    shear_modulus: g,
                    density,
                },
            );
        }
        Ok(out)
    }

    pub(super) fn shaft(
        &self,
        entries: &[Value],
        materials: &BTreeMap<String, Material>,
    ) -> Result<Vec<ShaftSection>> {
        if entries.is_empty() {
            return Err(self.err(
                ModelErrorKind::Schema,
                "shaft",
                "the model has no [[shaft]] sections; at least one is required",
            ));
        }
        let mut sections = Vec::with_capacity(entries.len());
        let mut labels = HashSet::new();
        let mut total_elements = 0usize;
        for (i, v) in entries.iter().enumerate() {
            let path = format!("shaft[{}]", i + 1);
            let raw: RawShaft = self.table(v, &path)?;
            let label = match &raw.label {
                Some(l) => self.string(&format!("{path}.label"), l)?,
                None => format!("section_{}", i + 1),
            };
            let elements = self.elements(&format!("{path}.elements"), &raw.elements)?;
            let material_name = self.string(&format!("{path}.material"), &raw.material)?;
            if !labels.insert(label.clone()) {
                return Err(self.err(
                    ModelErrorKind::Duplicate,
                    &format!("{path}.label"),
                    format!("label \"{label}\" is used by an earlier shaft section"),
                ));
            }
            let length = self.quantity(
                &format!("{path}.length"),
                &raw.length,
                Quantity::Length,
                Range::Positive,
            )?;
            let outer = self.quantity(
                &format!("{path}.outer_diameter"),
                &raw.outer_diameter,
                Quantity::Length,
                Range::Positive,
            )?;
            let inner = self.opt_quantity(
                &format!("{path}.inner_diameter"),
                &raw.inner_diameter,
                Quantity::Length,
                Range::NonNegative,
                0.0,
            )?;
            if inner >= outer {
                return Err(self.err(
                    ModelErrorKind::Range,
                    &format!("{path}.inner_diameter"),
                    format!(
                        "{} must be smaller than outer_diameter = {}",
                        raw.inner_diameter
                            .as_ref()
                            .map(QText::shown)
                            .unwrap_or_default(),
                        raw.outer_diameter.shown()
                    ),
                ));
            }
            let stiffness = self.opt_quantity(
                &format!("{path}.stiffness_diameter"),
                &raw.stiffness_diameter,
                Quantity::Length,
                Range::Positive,
                outer,
            )?;
            if !(stiffness > inner && stiffness <= outer * (1.0 + 1e-12)) {
                return Err(self.err(
                    ModelErrorKind::Range,
                    &format!("{path}.stiffness_diameter"),
                    format!(
                        "{} must lie in (inner_diameter, outer_diameter] = ({}, {}]",
                        raw.stiffness_diameter
                            .as_ref()
                            .map(QText::shown)
                            .unwrap_or_default(),
                        si_shown(inner, Quantity::Length),
                        si_shown(outer, Quantity::Length)
                    ),
                ));
            }
            total_elements += elements;
            if total_elements > MAX_ELEMENTS_TOTAL {
                return Err(self.err(
                    ModelErrorKind::Range,
                    &format!("{path}.elements"),
                    format!("the rotor would have more than {MAX_ELEMENTS_TOTAL} elements"),
                ));
            }
            let material = materials.get(&material_name).cloned().ok_or_else(|| {
                let known: Vec<&str> = materials.keys().map(String::as_str).collect();
                self.err(
                    ModelErrorKind::Reference,
                    &format!("{path}.material"),
                    format!(
                        "unknown material \"{}\" (defined materials: {})",
                        material_name,
                        if known.is_empty() {
                            "none".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                )
            })?;
            sections.push(ShaftSection {
                label,
                length,
                outer_diameter: outer,
                inner_diameter: inner,
                stiffness_diameter: stiffness.min(outer),
                material,
                elements,
            });
        }
        Ok(sections)
    }

    /// Convert an axial position and snap it to its station; the error lists the nearest stations.
    pub(super) fn station(
        &self,
        model: &RotorModel,
        stations: &[f64],
        path: &str,
        text: &QText,
    ) -> Result<f64> {
        let z = self.quantity(path, text, Quantity::Length, Range::Any)?;
        match model.station_index(z) {
            Some(i) => Ok(stations[i]),
            None => {
                let mut order: Vec<usize> = (0..stations.len()).collect();
                order.sort_by(|&a, &b| (stations[a] - z).abs().total_cmp(&(stations[b] - z).abs()));
                let nearest: Vec<String> = order
                    .iter()
                    .take(2)
                    .map(|&i| format!("station {} at {}", i + 1, in_users_unit(stations[i], text)))
                    .collect();
                Err(self.err(
                    ModelErrorKind::Station,
                    path,
                    format!(
                        "{} = {} is not at a station of the shaft mesh; nearest: {}",
                        text.shown(),
                        si_shown(z, Quantity::Length),
                        nearest.join(", ")
                    ),
                ))
            }
        }
    }
}
