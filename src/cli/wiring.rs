//! Calls into the analysis layer. This build has no analysis layer yet, so every subcommand that
//! needs one stops with a clear "not available" error after its options and model were checked;
//! it never prints made-up results.

use super::commands::{CampbellOptions, CriticalSpeedsOptions, CsmapOptions, EigenOptions, Report};
use super::error::CliError;
use crate::model::RotorModel;

fn unavailable(command: &str, what: &str) -> CliError {
    CliError::Unavailable(format!("'{command}' is not available in this build: the {what} analysis is not part of it yet (no results are printed)"))
}

pub fn critical_speeds(
    _model: &RotorModel,
    _options: &CriticalSpeedsOptions,
) -> Result<Report, CliError> {
    Err(unavailable("critical-speeds", "undamped critical speed"))
}

pub fn csmap(_model: &RotorModel, _options: &CsmapOptions) -> Result<Report, CliError> {
    Err(unavailable("csmap", "critical speed map"))
}

pub fn eigen(_model: &RotorModel, _options: &EigenOptions) -> Result<Report, CliError> {
    Err(unavailable("eigen", "damped eigenvalue"))
}

pub fn campbell(_model: &RotorModel, _options: &CampbellOptions) -> Result<Report, CliError> {
    Err(unavailable("campbell", "Campbell diagram"))
}
