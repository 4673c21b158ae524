//! Model files (TOML or JSON, one schema) -> validated `RotorModel` in SI units.
//!
//! The text is first read into a generic JSON value (TOML is deserialized into the same value
//! type), then every table is deserialized on its own into a `raw` struct that denies unknown keys.
//! Doing it table by table is what lets every message name the field path
//! (`shaft[3].outer_diameter`, `bearing[compressor_bearing].inner_clearance_diametral`).
//! Quantities are converted with [`crate::units`] and checked here; the format is documented in
//! `docs/model-file.md`.

use super::raw::{
    QText, RawAlford, RawDisk, RawFloatingBush, RawHeader, RawLinear, RawLinearRow, RawMaterial,
    RawOil, RawPlainJournal, RawProbe, RawRegion, RawRub, RawShaft, RawUnbalance,
};
use super::types::*;
use crate::model::viscosity::WaltherOil;
use crate::units::{self, Quantity, UnitError};
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use std::collections::{BTreeMap, HashSet};

/// The reference turbocharger model, embedded in the library.
pub const REFERENCE_TURBO_TOML: &str = include_str!("../../resources/reference-turbo.toml");

/// Largest number of elements accepted in one shaft section and in the whole rotor (a guard
/// against typos such as `elements = 1000000` that would exhaust memory downstream).
pub const MAX_ELEMENTS_PER_SECTION: usize = 1000;
pub const MAX_ELEMENTS_TOTAL: usize = 5000;

/// Oil catalogue and film temperatures accepted [degC]. Outside this the two-point Walther fit is
/// an extrapolation beyond any engine-oil data (and 300 degC is past mineral oils' flash point),
/// so a value there is far more likely a typo or a wrong unit than a real operating point.
pub const OIL_TEMPERATURE_RANGE_C: (f64, f64) = (-40.0, 300.0);
/// Catalogue kinematic viscosities accepted [cSt]: ASTM D341's offset 0.7 holds from 2 cSt.
pub const OIL_VISCOSITY_RANGE_CST: (f64, f64) = (2.0, 1e5);
/// Oil density at 15 degC accepted [kg/m^3] (catches kg/m^3 vs g/cm^3 slips).
pub const OIL_DENSITY_RANGE: (f64, f64) = (500.0, 2000.0);
/// Largest density expansion coefficient accepted [1/K]: keeps rho(T) > 0 up to 300 degC with a
/// wide margin (mineral oils are near 6.5e-4).
pub const OIL_DENSITY_EXPANSION_MAX: f64 = 2e-3;
const KELVIN: f64 = 273.15;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelFormat {
    Toml,
    Json,
}

/// What class of problem a [`ModelError`] reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelErrorKind {
    /// The file could not be read.
    Io,
    /// Not valid TOML/JSON.
    Syntax,
    /// A key that the schema does not know.
    UnknownKey,
    /// A required key is missing, or a value has the wrong type.
    Schema,
    /// A quantity could not be read: no unit, unknown unit, wrong dimension, malformed text.
    Unit,
    /// A value outside its allowed range, or inconsistent with another value.
    Range,
    /// A component is not at a station of the shaft mesh.
    Station,
    /// A name refers to nothing (unknown material, unknown bearing type).
    Reference,
    /// Two entries of one table share a name.
    Duplicate,
    /// Keys that exclude each other were both given, or neither of a required pair.
    Conflict,
}

/// A model-file error. `message` is the full text (source, field path, value, allowed range);
/// `Display` prints it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    pub message: String,
    /// File name (or other source name) given to the parser.
    pub source_name: String,
    /// Field path such as `shaft[3].outer_diameter`; empty for file-level errors.
    pub path: String,
    pub kind: ModelErrorKind,
}

impl ModelError {
    fn new(kind: ModelErrorKind, source_name: &str, path: &str, detail: impl AsRef<str>) -> Self {
        let message = if path.is_empty() {
            format!("{source_name}: {}", detail.as_ref())
        } else {
            format!("{source_name}: {path}: {}", detail.as_ref())
        };
        ModelError {
            message,
            source_name: source_name.to_string(),
            path: path.to_string(),
            kind,
        }
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

type Result<T> = std::result::Result<T, ModelError>;

/// Parse a model from text. `source_name` is used in error messages (usually the file name).
pub fn parse_model_str(text: &str, format: ModelFormat, source_name: &str) -> Result<RotorModel> {
    let root: Value = match format {
        ModelFormat::Toml => toml::from_str(text).map_err(|e| {
            ModelError::new(
                ModelErrorKind::Syntax,
                source_name,
                "",
                format!("invalid TOML: {e}"),
            )
        })?,
        ModelFormat::Json => serde_json::from_str(text).map_err(|e| {
            ModelError::new(
                ModelErrorKind::Syntax,
                source_name,
                "",
                format!("invalid JSON: {e}"),
            )
        })?,
    };
    Builder {
        source: source_name,
    }
    .build(&root)
}

/// Read a model file; `.json` files are JSON, everything else TOML.
pub fn load_model_file(path: &std::path::Path) -> Result<RotorModel> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| ModelError::new(ModelErrorKind::Io, &name, "", format!("cannot read: {e}")))?;
    let format = if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    {
        ModelFormat::Json
    } else {
        ModelFormat::Toml
    };
    parse_model_str(&text, format, &name)
}

/// The embedded reference turbocharger (`resources/reference-turbo.toml`).
pub fn reference_model() -> RotorModel {
    parse_model_str(
        REFERENCE_TURBO_TOML,
        ModelFormat::Toml,
        "reference-turbo.toml",
    )
    .expect("embedded reference model is valid (checked by tests)")
}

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
const BEARING_TYPES: [&str; 3] = ["floating_bush", "plain_journal", "linear"];

/// Allowed range of a number, for checks and messages.
#[derive(Clone, Copy)]
enum Range {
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

struct Builder<'a> {
    source: &'a str,
}

impl<'a> Builder<'a> {
    fn err(&self, kind: ModelErrorKind, path: &str, detail: impl AsRef<str>) -> ModelError {
        ModelError::new(kind, self.source, path, detail)
    }

    /// Deserialize one table, turning serde's messages into path-qualified ones.
    fn table<T: DeserializeOwned>(&self, value: &Value, path: &str) -> Result<T> {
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
    fn quantity(&self, path: &str, text: &QText, expected: Quantity, range: Range) -> Result<f64> {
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

    fn opt_quantity(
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
    fn number_in(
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

    fn type_error(&self, path: &str, expected: &str, found: &QText) -> ModelError {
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
    fn number(&self, path: &str, v: &QText) -> Result<f64> {
        match v {
            QText::Number(x) => Ok(*x),
            QText::Text(t) => units::parse_quantity(t, Quantity::Dimensionless)
                .map_err(|e| self.err(ModelErrorKind::Unit, path, e.to_string())),
            _ => Err(self.type_error(path, "a number", v)),
        }
    }

    fn string(&self, path: &str, v: &QText) -> Result<String> {
        match v {
            QText::Text(t) => Ok(t.clone()),
            _ => Err(self.type_error(path, "a string", v)),
        }
    }

    fn boolean(&self, path: &str, v: &QText) -> Result<bool> {
        match v {
            QText::Bool(b) => Ok(*b),
            _ => Err(self.type_error(path, "true or false", v)),
        }
    }

    /// A whole number of shaft elements.
    fn elements(&self, path: &str, v: &QText) -> Result<usize> {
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

    fn build(&self, root: &Value) -> Result<RotorModel> {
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
            model.alford.push(Alford { z, k });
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

    fn materials(&self, value: Option<&Value>) -> Result<BTreeMap<String, Material>> {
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

    fn shaft(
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
    fn station(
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

    /// A bearing, and the (inner, outer) film temperatures [K] of the films whose viscosity came
    /// from the oil.
    fn bearing(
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

    fn coefficients(
        &self,
        path: &str,
        speed: f64,
        c: &super::raw::RawCoefficients,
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

    /// A quantity inside [lo, hi] (SI), with `allowed` the range as shown in the message.
    fn quantity_in(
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

    /// An oil or film temperature [K] inside [`OIL_TEMPERATURE_RANGE_C`].
    fn oil_temperature(&self, path: &str, text: &QText) -> Result<f64> {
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
    fn oil(&self, value: &Value) -> Result<(Oil, WaltherOil)> {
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
    fn film_viscosity(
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

    /// A radial clearance given as `{base}_radial` or `{base}_diametral` (exactly one).
    fn clearance(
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

/// Names already used per table, for duplicate detection.
#[derive(Default)]
struct Names {
    seen: HashSet<(&'static str, String)>,
}

impl Names {
    fn check(&mut self, b: &Builder, table: &'static str, name: &str, path: &str) -> Result<()> {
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
fn list(top: &Map<String, Value>, key: &str, b: &Builder) -> Result<Vec<Value>> {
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
fn entry_path(table: &str, index: usize, value: &Value) -> String {
    match value.get("name").and_then(Value::as_str) {
        Some(n) if !n.is_empty() && n.len() <= 64 && !n.contains(['[', ']', '\n']) => {
            format!("{table}[{n}]")
        }
        _ => format!("{table}[{}]", index + 1),
    }
}

fn value_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "nothing (null)",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "a table",
    }
}

fn format_number(x: f64) -> String {
    format!("{x}")
}

/// "0.00635 m" style SI rendering with 6 significant digits.
fn si_shown(value: f64, q: Quantity) -> String {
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
fn in_users_unit(z: f64, like: &QText) -> String {
    if let QText::Text(t) = like {
        if let Ok((_, unit)) = units::split_number_unit(t) {
            if let Ok(v) = units::from_si(z, Quantity::Length, unit) {
                return format!("{} {unit}", trim_number(v));
            }
        }
    }
    si_shown(z, Quantity::Length)
}

fn trim_number(v: f64) -> String {
    let s = trim_decimals(format!("{v:.6}"));
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Drop trailing zeros after a decimal point ("2.100000" -> "2.1", "100" stays).
fn trim_decimals(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn si_values_are_shown_with_six_significant_digits() {
        assert_eq!(si_shown(0.00635, Quantity::Length), "0.00635 m");
        assert_eq!(si_shown(-0.010668, Quantity::Length), "-0.010668 m");
        assert_eq!(si_shown(100000.0, Quantity::Length), "100000 m");
        assert_eq!(si_shown(0.0, Quantity::Mass), "0 kg");
        assert_eq!(si_shown(25.4e-6, Quantity::Length), "2.540000e-5 m");
        assert_eq!(si_shown(0.2, Quantity::Dimensionless), "0.2");
        assert_eq!(trim_number(1.2866666666), "1.286667");
        assert_eq!(trim_number(-1e-9), "0");
    }

    #[test]
    fn positions_are_shown_in_the_users_unit() {
        let inch = QText::Text("1.18 in".into());
        assert_eq!(in_users_unit(0.029718, &inch), "1.17 in");
        let mm = QText::Text("30mm".into());
        assert_eq!(in_users_unit(0.029718, &mm), "29.718 mm");
        assert_eq!(in_users_unit(0.029718, &QText::Number(1.0)), "0.029718 m");
    }

    #[test]
    fn entry_paths_use_names_when_usable() {
        let named: Value = serde_json::json!({"name": "turbine_wheel"});
        assert_eq!(entry_path("disk", 3, &named), "disk[turbine_wheel]");
        let unnamed: Value = serde_json::json!({"z": "1 in"});
        assert_eq!(entry_path("disk", 3, &unnamed), "disk[4]");
        let odd: Value = serde_json::json!({"name": "a]b"});
        assert_eq!(entry_path("probe", 0, &odd), "probe[1]");
    }

    #[test]
    fn reference_model_parses() {
        let m = reference_model();
        assert_eq!(m.station_positions().len(), 45);
        assert_eq!(m.bearings.len(), 2);
    }
}
