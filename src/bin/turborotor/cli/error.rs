//! The CLI's error type and its exit codes.

use std::fmt;

/// Exit code for bad command-line input or a bad model file.
pub const EXIT_USAGE: i32 = 2;
/// Exit code for a failure while running (analysis error, file cannot be written, feature missing).
pub const EXIT_FAILURE: i32 = 1;

#[derive(Debug, Clone, PartialEq)]
pub enum CliError {
    /// Bad arguments: unknown option, missing or malformed value. Exit code 2.
    Usage(String),
    /// The model file cannot be read or is invalid. Exit code 2.
    Model(String),
    /// The analysis failed on valid input. Exit code 1.
    Analysis(String),
    /// Writing an output file failed. Exit code 1.
    Output(String),
    /// The subcommand exists but this build does not contain the analysis behind it. Exit code 1.
    Unavailable(String),
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage(_) | CliError::Model(_) => EXIT_USAGE,
            CliError::Analysis(_) | CliError::Output(_) | CliError::Unavailable(_) => EXIT_FAILURE,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(m) => f.write_str(m),
            CliError::Model(m) => write!(f, "model: {m}"),
            CliError::Analysis(m) => write!(f, "analysis failed: {m}"),
            CliError::Output(m) => f.write_str(m),
            CliError::Unavailable(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for CliError {}
