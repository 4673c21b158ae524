//! Model files (TOML or JSON, every quantity with its unit) -> validated `RotorModel` in SI.

mod parse;
mod raw;
mod types;
pub mod viscosity;

pub use parse::{
    load_model_file, parse_model_str, reference_model, ModelError, ModelErrorKind, ModelFormat,
    MAX_ELEMENTS_PER_SECTION, MAX_ELEMENTS_TOTAL, OIL_DENSITY_EXPANSION_MAX, OIL_DENSITY_RANGE,
    OIL_TEMPERATURE_RANGE_C, OIL_VISCOSITY_RANGE_CST, REFERENCE_TURBO_TOML,
};
pub use types::*;
