//! The FMI layer's error type. Every variant becomes an fmi2Error return plus one logged message
//! prefixed with the name of the FMI function.

use super::instance::Phase;
use super::variables::BaseType;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum FmuError {
    /// The call is not allowed in the instance's current state.
    WrongState {
        phase: Phase,
        allowed: &'static str,
        /// In the Error state: what failed.
        failure: Option<String>,
    },
    /// A pointer argument is NULL although its length is not zero.
    NullArgument(&'static str),
    UnknownValueReference {
        base_type: BaseType,
        value_reference: u32,
    },
    /// A value outside its allowed range (also NaN / Inf).
    InvalidValue {
        name: String,
        value: String,
        expected: String,
    },
    /// The variable cannot be set in this state.
    NotSettable { name: &'static str, reason: String },
    /// The capability is not provided by this FMU.
    Unsupported(String),
    /// The rotor model cannot be loaded or does not fit the FMU.
    Model(String),
    /// The simulator failed.
    Simulation(String),
    /// A saved or serialized FMU state is unusable.
    State(String),
}

impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FmuError::WrongState {
                phase,
                allowed,
                failure,
            } => {
                write!(f, "not allowed in state {phase:?}; allowed in: {allowed}")?;
                match failure {
                    Some(why) => write!(
                        f,
                        ". The instance is in the Error state because {why}; FMI 2.0.4 then allows only fmi2FreeInstance, fmi2Reset, fmi2SetFMUstate (a state saved before), the FMU-state functions and fmi2Get* (values for debugging)"
                    ),
                    None => Ok(()),
                }
            }
            FmuError::NullArgument(arg) => write!(f, "argument '{arg}' is NULL"),
            FmuError::UnknownValueReference {
                base_type,
                value_reference,
            } => {
                write!(
                    f,
                    "unknown value reference #r{value_reference}# for type {base_type:?}"
                )
            }
            FmuError::InvalidValue {
                name,
                value,
                expected,
            } => {
                write!(f, "{name} = {value} is invalid: expected {expected}")
            }
            FmuError::NotSettable { name, reason } => write!(f, "cannot set {name}: {reason}"),
            FmuError::Unsupported(what) => write!(f, "not supported: {what}"),
            FmuError::Model(m) => write!(f, "model error: {m}"),
            FmuError::Simulation(m) => write!(f, "simulation failed: {m}"),
            FmuError::State(m) => write!(f, "FMU state error: {m}"),
        }
    }
}

impl std::error::Error for FmuError {}
