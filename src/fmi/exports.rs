//! The 34 functions of the FMI 2.0 common and Co-Simulation C API.
//!
//! Every entry point checks its pointers, runs its body under `catch_unwind` (a panic must never
//! unwind into the importer) and turns errors into `fmi2Error` plus one logged message that names
//! the function. Unsupported capabilities return `fmi2Error` with a message. The instance is the
//! only state: `fmi2Component` is a `Box<Instance>`, `fmi2FMUstate` a `Box<SavedState>`.

use super::bindings::*;
use super::c_api::{self, input_slice, output_slice, Instantiation, FMI2_TAG};
use super::error::FmuError;
use super::instance::{DerivativeOutcome, Instance};
use super::logging::{Category, Logger};
use super::model_description::{guid, MODEL_IDENTIFIER};
use super::resource_uri::resource_dir_from_uri;
use std::ffi::c_char;

const OK: fmi2Status = fmi2Status::fmi2OK;
const DISCARD: fmi2Status = fmi2Status::fmi2Discard;
#[cfg_attr(not(test), allow(dead_code))]
const ERROR: fmi2Status = fmi2Status::fmi2Error;
const WARNING: fmi2Status = fmi2Status::fmi2Warning;

/// Run `body` on the FMI 2.0 instance behind `c` (see `c_api::guarded`).
fn with_instance(
    c: fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Instance) -> Result<fmi2Status, FmuError>,
) -> fmi2Status {
    c_api::guarded(c, FMI2_TAG, function, body)
}

// ---- inquiry ------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// `categories` must point to `n_categories` C strings (or be NULL when `n_categories` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        let categories = input_slice(categories, n_categories, "categories")?;
        c_api::set_debug_logging(inst, logging_on != 0, categories)?;
        Ok(OK)
    })
}

// ---- life cycle ---------------------------------------------------------------------------------

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` NULL or a valid struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // Copy the callbacks: the caller's struct is only valid during this call.
    let callbacks: fmi2CallbackFunctions = *functions;
    if callbacks.logger.is_none() {
        return std::ptr::null_mut();
    }
    let request = Instantiation {
        function: "fmi2Instantiate",
        tag: FMI2_TAG,
        instance_name,
        logging_on: logging_on != 0,
        token_name: "fmuGUID",
        token: fmu_guid,
        expected_token: guid(),
    };
    let logger = |name, on| Logger::new(callbacks.logger, callbacks.componentEnvironment, name, on);
    c_api::instantiate(request, logger, || {
        if fmu_type != fmi2Type::fmi2CoSimulation {
            return Err(format!(
                "fmuType = {} is not supported: {MODEL_IDENTIFIER} is a Co-Simulation FMU only (fmi2CoSimulation = 1)",
                fmu_type.0
            ));
        }
        Ok(if fmu_resource_location.is_null() {
            Err("fmuResourceLocation was NULL".into())
        } else {
            let uri = c_api::c_text(fmu_resource_location, "fmuResourceLocation")
                .map_err(|e| e.to_string())?;
            resource_dir_from_uri(&uri).map_err(|e| e.to_string())
        })
    })
}

/// # Safety
/// `c` must be NULL or an instance from fmi2Instantiate that was not freed yet.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    c_api::free_instance(c, FMI2_TAG);
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )?;
        Ok(OK)
    })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode().map(|_| OK)
    })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()?;
        inst.logger.event("initialization done");
        Ok(OK)
    })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", |inst| inst.terminate().map(|_| OK))
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", |inst| {
        inst.reset();
        inst.logger.event("reset to the instantiated state");
        Ok(OK)
    })
}

// ---- variable access ----------------------------------------------------------------------------

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetReal", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let out = output_slice(value, nvr, "value")?;
        inst.get_real(vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, "fmi2GetInteger", |_inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        output_slice(value, nvr, "value")?;
        c_api::no_variables("Integer", vrs)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2GetBoolean", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let out = output_slice(value, nvr, "value")?;
        c_api::get_booleans(inst, vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetString", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let out = output_slice(value, nvr, "value")?;
        // Valid until the next call on this instance (FMI 2.0 section 2.1.7).
        c_api::get_strings(inst, vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetReal", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let values = input_slice(value, nvr, "value")?;
        inst.set_real(vrs, values)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance(c, "fmi2SetInteger", |_inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        input_slice(value, nvr, "value")?;
        c_api::no_variables("Integer", vrs)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2SetBoolean", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let values = input_slice(value, nvr, "value")?;
        c_api::set_booleans(inst, vrs, values)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` elements (or be NULL when `nvr` is 0); strings NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetString", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        // Copied: the caller's strings are only valid during the call.
        let values = c_api::c_texts(input_slice(value, nvr, "value")?, "value[i]")?;
        inst.set_string(vrs, &values)?;
        Ok(OK)
    })
}

// ---- FMU state ----------------------------------------------------------------------------------

/// # Safety
/// `state` must point to NULL or to a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, "fmi2GetFMUstate", |inst| {
        c_api::get_fmu_state(inst, state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must be a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance(c, "fmi2SetFMUstate", |inst| {
        c_api::set_fmu_state(inst, state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must point to NULL or to a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, "fmi2FreeFMUstate", |_inst| {
        c_api::free_fmu_state(state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must be a live state of this FMU; `size` a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializedFMUstateSize", |_inst| {
        c_api::serialized_size(state, &guid(), size)?;
        Ok(OK)
    })
}

/// # Safety
/// `serialized` must hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializeFMUstate", |_inst| {
        let out = serialized as *mut u8;
        c_api::serialize(state, &guid(), out, size, "fmi2SerializedFMUstateSize")?;
        Ok(OK)
    })
}

/// # Safety
/// `serialized` must hold `size` bytes; `state` point to NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, "fmi2DeSerializeFMUstate", |_inst| {
        c_api::deserialize(serialized as *const u8, size, &guid(), state)?;
        Ok(OK)
    })
}

// ---- derivatives (input derivatives only) -----------------------------------------------------------------

/// # Safety
/// Any arguments; nothing is dereferenced except the instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown_refs: *const fmi2ValueReference,
    _n_unknown: usize,
    _known_refs: *const fmi2ValueReference,
    _n_known: usize,
    _known_seeds: *const fmi2Real,
    _unknown_sensitivities: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetDirectionalDerivative", |_| {
        Err(FmuError::Unsupported(
            "directional derivatives (providesDirectionalDerivative=\"false\")".into(),
        ))
    })
}

/// # Safety
/// `vr`, `order` and `value` must hold `nvr` elements (or be NULL with `nvr` = 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetRealInputDerivatives", |inst| {
        let vrs = input_slice(vr, nvr, "vr")?;
        let orders = input_slice(order, nvr, "order")?;
        let values = input_slice(value, nvr, "value")?;
        match inst.set_real_input_derivatives(vrs, orders, values)? {
            DerivativeOutcome::Applied => Ok(OK),
            DerivativeOutcome::HigherOrdersIgnored {
                ignored,
                first: (vr, order),
            } => {
                let name = super::variables::find(super::variables::BaseType::Real, vr)
                    .map_or("?", |v| v.name);
                inst.logger.log(
                    WARNING,
                    Category::StatusWarning,
                    &format!(
                        "fmi2SetRealInputDerivatives: {ignored} derivative(s) of order >= 2 ignored (first: order {order} of {name}); the inputs are extrapolated linearly with their first derivatives"
                    ),
                );
                Ok(WARNING)
            }
        }
    })
}

/// # Safety
/// Any arguments; nothing is dereferenced except the instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealOutputDerivatives", |_| {
        Err(FmuError::Unsupported(
            "output derivatives (maxOutputDerivativeOrder=\"0\")".into(),
        ))
    })
}

// ---- stepping -----------------------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", |inst| {
        let status = inst.do_step(current_communication_point, communication_step_size)?;
        Ok(c_api::step_status(status))
    })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2CancelStep", |_| {
        Err(FmuError::Unsupported(
            "asynchronous steps (canRunAsynchronuously=\"false\"): there is nothing to cancel"
                .into(),
        ))
    })
}

fn status_kind_name(kind: fmi2StatusKind) -> String {
    match kind {
        fmi2StatusKind::fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        fmi2StatusKind::fmi2PendingStatus => "fmi2PendingStatus".into(),
        fmi2StatusKind::fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        fmi2StatusKind::fmi2Terminated => "fmi2Terminated".into(),
        other => format!("unknown status kind {}", other.0),
    }
}

/// Discard = "this status is not available" (FMI 2.0 section 4.2.3); logged as a warning.
fn not_available(inst: &Instance, function: &str, kind: fmi2StatusKind) -> fmi2Status {
    inst.logger.log(
        fmi2Status::fmi2Warning,
        Category::StatusWarning,
        &format!(
            "{function}: {} is not available from this FMU (no asynchronous steps)",
            status_kind_name(kind)
        ),
    );
    DISCARD
}

/// # Safety
/// `value` must be a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, "fmi2GetStatus", |inst| {
        inst.check_status_query()?;
        if value.is_null() {
            return Err(FmuError::NullArgument("value"));
        }
        Ok(not_available(inst, "fmi2GetStatus", kind))
    })
}

/// # Safety
/// `value` must be a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealStatus", |inst| {
        inst.check_status_query()?;
        if value.is_null() {
            return Err(FmuError::NullArgument("value"));
        }
        if kind == fmi2StatusKind::fmi2LastSuccessfulTime {
            *value = inst.state.last_successful_time;
            return Ok(OK);
        }
        Ok(not_available(inst, "fmi2GetRealStatus", kind))
    })
}

/// # Safety
/// `value` must be a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, "fmi2GetIntegerStatus", |inst| {
        inst.check_status_query()?;
        if value.is_null() {
            return Err(FmuError::NullArgument("value"));
        }
        Ok(not_available(inst, "fmi2GetIntegerStatus", kind))
    })
}

/// # Safety
/// `value` must be a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2GetBooleanStatus", |inst| {
        inst.check_status_query()?;
        if value.is_null() {
            return Err(FmuError::NullArgument("value"));
        }
        if kind == fmi2StatusKind::fmi2Terminated {
            // The FMU never asks the master to stop the simulation.
            *value = 0;
            return Ok(OK);
        }
        Ok(not_available(inst, "fmi2GetBooleanStatus", kind))
    })
}

/// # Safety
/// `value` must be a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetStringStatus", |inst| {
        inst.check_status_query()?;
        if value.is_null() {
            return Err(FmuError::NullArgument("value"));
        }
        Ok(not_available(inst, "fmi2GetStringStatus", kind))
    })
}

// ---- compile-time check of every export against the header's function types -----------------

c_api::assert_signatures! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

#[cfg(test)]
mod tests;
