//! Model files (TOML or JSON, one schema) -> validated `RotorModel` in SI units.
//!
//! The text is first read into a generic JSON value (TOML is deserialized into the same value
//! type), then every table is deserialized on its own into a `raw` struct that denies unknown keys.
//! Doing it table by table is what lets every message name the field path
//! (`shaft[3].outer_diameter`, `bearing[compressor_bearing].inner_clearance_diametral`).
//! Quantities are converted with [`crate::units`] and checked here; the format is documented in
//! `docs/model-file.md`.

mod bearing;
mod fields;
mod oil;
mod rotor;
mod show;

use super::types::RotorModel;
use serde_json::Value;

/// The reference turbocharger model, embedded in the library.
pub const REFERENCE_TURBO_TOML: &str = include_str!("../../../resources/reference-turbo.toml");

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
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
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

/// The reader of one model text: every message names `source`.
struct Builder<'a> {
    source: &'a str,
}

#[cfg(test)]
mod tests;
