//! Logging through the importer's callback. Messages are passed as the argument of a "%s" format
//! so that `%` in paths never reaches the importer's printf. Error messages are always reported
//! (category logStatusError); the other categories follow loggingOn / fmi2SetDebugLogging.
//!
//! The shared core words its messages with the FMI 2.0 names (functions, states, types); a logger
//! of an FMI 3.0 instance renames them (`fmi3_wording`) before they reach the importer.

use super::bindings::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use super::fmi3::bindings::{fmi3LogMessageCallback, fmi3Status};
use std::ffi::CString;

/// Log categories declared in modelDescription.xml: (name, description).
pub static LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: a call returned fmi2Error (always reported)",
    ),
    ("logStatusWarning", "Warnings: a call returned fmi2Warning"),
    (
        "logEvents",
        "Life-cycle events: instantiation, initialization, parameters applied",
    ),
    (
        "logCalls",
        "Every FMI function call with its arguments (verbose)",
    ),
];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    StatusError = 0,
    StatusWarning = 1,
    Events = 2,
    Calls = 3,
}

impl Category {
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

/// The importer's callback: FMI 2.0's printf-style logger or FMI 3.0's message callback.
#[derive(Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// FMI 2.0 wording to FMI 3.0 wording: function names (fmi2* to fmi3*, FMUstate to FMUState),
/// fmi2SetupExperiment's arguments now given to fmi3EnterInitializationMode, the state
/// StepComplete now called Step Mode, the base type Real now Float64.
pub fn fmi3_wording(message: &str) -> String {
    if !message.contains("fmi2")
        && !message.contains("FMI 2.0")
        && !message.contains("StepComplete")
        && !message.contains("type Real")
    {
        return message.to_string();
    }
    message
        .replace("fmi2SetupExperiment", "fmi3EnterInitializationMode")
        .replace("FMUstate", "FMUState")
        .replace("fmi2DeSerialize", "fmi3Deserialize")
        .replace("fmi2GetReal", "fmi3GetFloat64")
        .replace("fmi2SetReal", "fmi3SetFloat64")
        .replace("fmi2", "fmi3")
        .replace("FMI 2.0.4", "FMI 3.0")
        .replace("FMI 2.0", "FMI 3.0")
        .replace("StepComplete", "StepMode")
        .replace("type Real", "type Float64")
}

/// The importer's logger, its environment pointer and the copied instance name.
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 4],
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name,
            logging_on,
            // logCalls is verbose: off until fmi2SetDebugLogging asks for it. With loggingOn
            // false, fmi2SetDebugLogging(true, [c]) enables category c only.
            enabled: [true, logging_on, logging_on, false],
        }
    }

    /// The logger of an FMI 3.0 instance: `callback` is its logMessage function.
    pub fn fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            ..Logger::new(None, environment, instance_name, logging_on)
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: no categories = all; unknown names are an error.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(i) => indices.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown log category '{name}'; declared: {}",
                        known.join(", ")
                    ));
                }
            }
        }
        if indices.is_empty() {
            self.logging_on = on;
            self.enabled = [on; 4];
        } else {
            for i in indices {
                self.enabled[i] = on;
            }
            if on {
                self.logging_on = true;
            }
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        category == Category::StatusError || (self.logging_on && self.enabled[category as usize])
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let category_name = CString::new(category.name()).unwrap_or_default();
        let c_text = |text: &str| CString::new(text.replace('\0', "\\0")).unwrap_or_default();
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                let text = c_text(message);
                // SAFETY: the callback is the importer's logger (checked non-NULL at
                // instantiation); all strings are NUL-terminated and outlive the call; "%s"
                // consumes exactly one char*.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status,
                        category_name.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let text = c_text(&fmi3_wording(message));
                // SAFETY: as above; FMI 3.0's callback takes the message itself (no format).
                // The status values of both standards agree (OK 0 ... Fatal 4).
                unsafe {
                    callback(
                        self.environment,
                        fmi3Status(status.0),
                        category_name.as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Status::fmi2Error, Category::StatusError, message);
    }

    pub fn event(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, Category::Events, message);
    }
}
