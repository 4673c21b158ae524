//! Model files (TOML or JSON, every quantity with its unit) -> validated `RotorModel` in SI.

mod parse;
mod types;

pub use parse::{load_model_file, parse_model_str, reference_model, ModelError, ModelFormat, REFERENCE_TURBO_TOML};
pub use types::*;
