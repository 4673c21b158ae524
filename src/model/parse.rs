//! PROVISIONAL skeleton: the parser is being written.
use super::RotorModel;

pub const REFERENCE_TURBO_TOML: &str = include_str!("../../resources/reference-turbo.toml");

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelFormat {
    Toml,
    Json,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    pub message: String,
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}
impl std::error::Error for ModelError {}

pub fn parse_model_str(_text: &str, _format: ModelFormat, source: &str) -> Result<RotorModel, ModelError> {
    Err(ModelError { message: format!("{source}: parser not yet available") })
}

pub fn load_model_file(path: &std::path::Path) -> Result<RotorModel, ModelError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| ModelError { message: format!("{}: cannot read: {e}", path.display()) })?;
    let format = if path.extension().is_some_and(|e| e == "json") { ModelFormat::Json } else { ModelFormat::Toml };
    parse_model_str(&text, format, &path.display().to_string())
}

pub fn reference_model() -> RotorModel {
    parse_model_str(REFERENCE_TURBO_TOML, ModelFormat::Toml, "reference-turbo.toml").expect("embedded reference model is valid")
}
