//! The functions an FMI 3.0 FMU exports: the common ones, Co-Simulation, and the Model Exchange,
//! Scheduled Execution, clock, event and configuration-mode functions every FMI 3.0 binary must
//! provide. TurboRotor is a Co-Simulation FMU without event mode, clocks or intermediate update:
//! fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution return NULL with a logged
//! reason, and the other functions of those interfaces return fmi3Error with a logged reason.
//!
//! Every entry point runs under `c_api::guarded` (NULL and tag check, panic guard, one logged
//! message per error) on the same `Instance` as FMI 2.0. `fmi3Instance` is a boxed instance,
//! `fmi3FMUState` a boxed saved state.

use super::bindings::*;
use super::model_description::instantiation_token;
use super::table_references;
use crate::fmi::c_api::{self, input_slice, output_slice, Instantiation, FMI3_TAG};
use crate::fmi::error::FmuError;
use crate::fmi::instance::Instance;
use crate::fmi::logging::Logger;
use crate::fmi::model_description::MODEL_IDENTIFIER;
use crate::fmi::variables::BaseType;
use std::ffi::c_char;
use std::path::PathBuf;

const OK: fmi3Status = fmi3Status::fmi3OK;

/// Run `body` on the FMI 3.0 instance behind `c` (see `c_api::guarded`).
fn with_instance(
    c: fmi3Instance,
    function: &'static str,
    body: impl FnOnce(&mut Instance) -> Result<fmi3Status, FmuError>,
) -> fmi3Status {
    c_api::guarded(c, FMI3_TAG, function, body)
}

/// fmi3Error with "not supported: `what`" logged.
fn unsupported(c: fmi3Instance, function: &'static str, what: &str) -> fmi3Status {
    with_instance(c, function, |_| {
        Err(FmuError::Unsupported(what.to_string()))
    })
}

/// FMI 3.0 passes the number of values beside the number of value references; every variable
/// of this FMU is a scalar, so the two must agree.
fn check_counts(n_value_references: usize, n_values: usize) -> Result<(), FmuError> {
    if n_values == n_value_references {
        return Ok(());
    }
    Err(FmuError::InvalidValue {
        name: "nValues".into(),
        value: n_values.to_string(),
        expected: format!(
            "nValueReferences = {n_value_references} (every variable of this FMU is a scalar)"
        ),
    })
}

// ---- inquiry ------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// `categories` must point to `n_categories` C strings (or be NULL when `n_categories` is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance(c, "fmi3SetDebugLogging", |inst| {
        let categories = input_slice(categories, n_categories, "categories")?;
        c_api::set_debug_logging(inst, logging_on != 0, categories)?;
        Ok(OK)
    })
}

// ---- life cycle ---------------------------------------------------------------------------------

/// The resources directory from fmi3's resourcePath (a directory path, not a URI).
unsafe fn resource_dir(resource_path: fmi3String) -> Result<Result<PathBuf, String>, String> {
    if resource_path.is_null() {
        return Ok(Err("resourcePath was NULL".into()));
    }
    let path = c_api::c_text(resource_path, "resourcePath").map_err(|e| e.to_string())?;
    let dir = PathBuf::from(&path);
    Ok(if dir.is_dir() {
        Ok(dir)
    } else {
        Err(format!("resourcePath '{path}' is not a directory"))
    })
}

fn logger_for(
    log_message: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
) -> impl Fn(std::ffi::CString, bool) -> Logger {
    move |name, on| Logger::fmi3(log_message, environment, name, on)
}

/// Model Exchange is not provided: NULL, with the reason logged.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateModelExchange",
        "Model Exchange",
        instance_name,
        instantiation_token,
        logging_on,
        logger_for(log_message, instance_environment),
    )
}

/// Scheduled Execution is not provided: NULL, with the reason logged.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        "Scheduled Execution",
        instance_name,
        instantiation_token,
        logging_on,
        logger_for(log_message, instance_environment),
    )
}

unsafe fn refuse_interface(
    function: &'static str,
    interface: &'static str,
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: fmi3Boolean,
    logger: impl Fn(std::ffi::CString, bool) -> Logger,
) -> fmi3Instance {
    let request = Instantiation {
        function,
        tag: FMI3_TAG,
        instance_name,
        logging_on: logging_on != 0,
        token_name: "instantiationToken",
        token,
        expected_token: instantiation_token(),
    };
    c_api::instantiate(request, logger, || {
        Err(format!(
            "{MODEL_IDENTIFIER} does not provide {interface}: it is a Co-Simulation FMU only (fmi3InstantiateCoSimulation)"
        ))
    })
}

/// A NULL `logMessage` is accepted: the instance then logs nothing.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated; `required_intermediate_variables` must hold
/// `n_required_intermediate_variables` value references.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let request = Instantiation {
        function: "fmi3InstantiateCoSimulation",
        tag: FMI3_TAG,
        instance_name,
        logging_on: logging_on != 0,
        token_name: "instantiationToken",
        token: instantiation_token,
        expected_token: super::model_description::instantiation_token(),
    };
    c_api::instantiate(
        request,
        logger_for(log_message, instance_environment),
        || {
            if event_mode_used != 0 {
                return Err(
                    "eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\")"
                        .into(),
                );
            }
            if early_return_allowed != 0 {
                return Err("earlyReturnAllowed = true, but this FMU never returns early (canReturnEarlyAfterIntermediateUpdate=\"false\")".into());
            }
            if n_required_intermediate_variables != 0 {
                return Err(format!(
                    "nRequiredIntermediateVariables = {n_required_intermediate_variables}, but this FMU provides no intermediate update (providesIntermediateUpdate=\"false\")"
                ));
            }
            resource_dir(resource_path)
        },
    )
}

/// # Safety
/// `c` must be NULL or an instance from fmi3InstantiateCoSimulation that was not freed yet.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    c_api::free_instance(c, FMI3_TAG);
}

/// FMI 3.0 gives the experiment here (FMI 2.0's fmi2SetupExperiment and
/// fmi2EnterInitializationMode in one call).
///
/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    with_instance(c, "fmi3EnterInitializationMode", |inst| {
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )?;
        inst.enter_initialization_mode()?;
        Ok(OK)
    })
}

/// Co-Simulation without event mode: to Step Mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    with_instance(c, "fmi3ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()?;
        inst.logger.event("initialization done: Step Mode");
        Ok(OK)
    })
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    with_instance(c, "fmi3Terminate", |inst| inst.terminate().map(|_| OK))
}

/// # Safety
/// `c` must be NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    with_instance(c, "fmi3Reset", |inst| {
        inst.reset();
        inst.logger.event("reset to the instantiated state");
        Ok(OK)
    })
}

// ---- variable access ----------------------------------------------------------------------------

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3GetFloat64", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = input_slice(vr, nvr, "valueReferences")?;
        let out = output_slice(values, nvr, "values")?;
        // Float64 value references are the table's own.
        inst.get_real(vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3SetFloat64", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = input_slice(vr, nvr, "valueReferences")?;
        let values = input_slice(values, nvr, "values")?;
        inst.set_real(vrs, values)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3GetBoolean", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = table_references(BaseType::Boolean, input_slice(vr, nvr, "valueReferences")?)?;
        let out = output_slice(values, nvr, "values")?;
        c_api::get_booleans(inst, &vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3SetBoolean", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = table_references(BaseType::Boolean, input_slice(vr, nvr, "valueReferences")?)?;
        let values = input_slice(values, nvr, "values")?;
        c_api::set_booleans(inst, &vrs, values)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3GetString", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = table_references(BaseType::String, input_slice(vr, nvr, "valueReferences")?)?;
        let out = output_slice(values, nvr, "values")?;
        // Valid until the next call on this instance.
        c_api::get_strings(inst, &vrs, out)?;
        Ok(OK)
    })
}

/// # Safety
/// Arrays must hold `nvr` and `n_values` elements (or be NULL when the count is 0); strings
/// NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    with_instance(c, "fmi3SetString", |inst| {
        check_counts(nvr, n_values)?;
        let vrs = table_references(BaseType::String, input_slice(vr, nvr, "valueReferences")?)?;
        let values = c_api::c_texts(input_slice(values, nvr, "values")?, "values[i]")?;
        inst.set_string(&vrs, &values)?;
        Ok(OK)
    })
}

/// Get and set functions of the types this FMU has no variables of: fmi3OK for no value
/// references, else fmi3Error naming the first; only the value references are read.
macro_rules! no_variables_of_type {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) => $type_name:literal;)*) => {$(
        /// # Safety
        /// `vr` must hold `nvr` elements (or be NULL when `nvr` is 0).
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            $($arg: $ty),*
        ) -> fmi3Status {
            with_instance(c, stringify!($name), |_| {
                c_api::no_variables($type_name, input_slice(vr, nvr, "valueReferences")?)?;
                Ok(OK)
            })
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32(_values: *mut fmi3Float32, _n_values: usize) => "Float32";
    fmi3SetFloat32(_values: *const fmi3Float32, _n_values: usize) => "Float32";
    fmi3GetInt8(_values: *mut fmi3Int8, _n_values: usize) => "Int8";
    fmi3SetInt8(_values: *const fmi3Int8, _n_values: usize) => "Int8";
    fmi3GetUInt8(_values: *mut fmi3UInt8, _n_values: usize) => "UInt8";
    fmi3SetUInt8(_values: *const fmi3UInt8, _n_values: usize) => "UInt8";
    fmi3GetInt16(_values: *mut fmi3Int16, _n_values: usize) => "Int16";
    fmi3SetInt16(_values: *const fmi3Int16, _n_values: usize) => "Int16";
    fmi3GetUInt16(_values: *mut fmi3UInt16, _n_values: usize) => "UInt16";
    fmi3SetUInt16(_values: *const fmi3UInt16, _n_values: usize) => "UInt16";
    fmi3GetInt32(_values: *mut fmi3Int32, _n_values: usize) => "Int32";
    fmi3SetInt32(_values: *const fmi3Int32, _n_values: usize) => "Int32";
    fmi3GetUInt32(_values: *mut fmi3UInt32, _n_values: usize) => "UInt32";
    fmi3SetUInt32(_values: *const fmi3UInt32, _n_values: usize) => "UInt32";
    fmi3GetInt64(_values: *mut fmi3Int64, _n_values: usize) => "Int64";
    fmi3SetInt64(_values: *const fmi3Int64, _n_values: usize) => "Int64";
    fmi3GetUInt64(_values: *mut fmi3UInt64, _n_values: usize) => "UInt64";
    fmi3SetUInt64(_values: *const fmi3UInt64, _n_values: usize) => "UInt64";
    fmi3GetBinary(_sizes: *mut usize, _values: *mut fmi3Binary, _n_values: usize) => "Binary";
    fmi3SetBinary(_sizes: *const usize, _values: *const fmi3Binary, _n_values: usize) => "Binary";
    fmi3GetClock(_values: *mut fmi3Clock) => "Clock";
    fmi3SetClock(_values: *const fmi3Clock) => "Clock";
}

// ---- variable dependencies ----------------------------------------------------------------------

const NO_PER_ELEMENT_DEPENDENCIES: &str = "per-element dependencies (providesPerElementDependencies=\"false\"; the model description's ModelStructure lists the dependencies)";

// ---- FMU state ----------------------------------------------------------------------------------

/// # Safety
/// `state` must point to NULL or to a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance(c, "fmi3GetFMUState", |inst| {
        c_api::get_fmu_state(inst, state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must be a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with_instance(c, "fmi3SetFMUState", |inst| {
        c_api::set_fmu_state(inst, state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must point to NULL or to a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance(c, "fmi3FreeFMUState", |_| {
        c_api::free_fmu_state(state)?;
        Ok(OK)
    })
}

/// # Safety
/// `state` must be a live state of this FMU; `size` a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with_instance(c, "fmi3SerializedFMUStateSize", |_| {
        c_api::serialized_size(state, &instantiation_token(), size)?;
        Ok(OK)
    })
}

/// # Safety
/// `serialized` must hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    state: fmi3FMUState,
    serialized: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with_instance(c, "fmi3SerializeFMUState", |_| {
        let token = instantiation_token();
        c_api::serialize(
            state,
            &token,
            serialized,
            size,
            "fmi3SerializedFMUStateSize",
        )?;
        Ok(OK)
    })
}

/// # Safety
/// `serialized` must hold `size` bytes; `state` point to NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serialized: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(c, "fmi3DeserializeFMUState", |_| {
        c_api::deserialize(serialized, size, &instantiation_token(), state)?;
        Ok(OK)
    })
}

// ---- partial derivatives ------------------------------------------------------------------------

// ---- configuration mode, clocks, discrete states ------------------------------------------------

const NO_CONFIGURATION: &str = "configuration mode: this FMU has no structural parameters";
const NO_CLOCKS: &str = "clocks: this FMU has no Clock variables";
const NO_EVENTS: &str = "event mode and discrete-state updates (hasEventMode=\"false\", providesEvaluateDiscreteStates=\"false\")";

// ---- Model Exchange -----------------------------------------------------------------------------

const NO_MODEL_EXCHANGE: &str =
    "Model Exchange functions: this is a Co-Simulation instance (the FMU provides no Model Exchange)";

// ---- Co-Simulation ------------------------------------------------------------------------------

/// One communication step; never an event, an early return or a request to terminate.
///
/// # Safety
/// The output pointers must be valid.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    with_instance(c, "fmi3DoStep", |inst| {
        for (ptr, name) in [
            (event_handling_needed, "eventHandlingNeeded"),
            (terminate_simulation, "terminateSimulation"),
            (early_return, "earlyReturn"),
        ] {
            if ptr.is_null() {
                return Err(FmuError::NullArgument(name));
            }
            *ptr = 0;
        }
        if last_successful_time.is_null() {
            return Err(FmuError::NullArgument("lastSuccessfulTime"));
        }
        let result = inst.do_step(current_communication_point, communication_step_size);
        *last_successful_time = inst.state.last_successful_time;
        Ok(c_api::step_status(result?))
    })
}

// ---- what this FMU does not provide ----------------------------------------------------------

/// Functions that answer fmi3Error with "not supported: `what`" logged; nothing but the instance
/// is dereferenced.
macro_rules! unsupported_functions {
    ($($(#[$doc:meta])* $name:ident($($arg:ident: $ty:ty),* $(,)?) => $what:expr;)*) => {$(
        $(#[$doc])*
        /// # Safety
        /// `c` must be NULL or a live instance; nothing else is dereferenced.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            unsupported(c, stringify!($name), $what)
        }
    )*};
}

unsupported_functions! {
    fmi3EnterEventMode()
        => "event mode (hasEventMode=\"false\"; instantiated with eventModeUsed = false)";
    fmi3GetNumberOfVariableDependencies(
        _value_reference: fmi3ValueReference,
        _n_dependencies: *mut usize,
    ) => NO_PER_ELEMENT_DEPENDENCIES;
    fmi3GetVariableDependencies(
        _dependent: fmi3ValueReference,
        _element_indices_of_dependent: *mut usize,
        _independents: *mut fmi3ValueReference,
        _element_indices_of_independents: *mut usize,
        _dependency_kinds: *mut fmi3DependencyKind,
        _n_dependencies: usize,
    ) => NO_PER_ELEMENT_DEPENDENCIES;
    fmi3GetDirectionalDerivative(
        _unknowns: *const fmi3ValueReference,
        _n_unknowns: usize,
        _knowns: *const fmi3ValueReference,
        _n_knowns: usize,
        _seed: *const fmi3Float64,
        _n_seed: usize,
        _sensitivity: *mut fmi3Float64,
        _n_sensitivity: usize,
    ) => "directional derivatives (providesDirectionalDerivatives=\"false\")";
    fmi3GetAdjointDerivative(
        _unknowns: *const fmi3ValueReference,
        _n_unknowns: usize,
        _knowns: *const fmi3ValueReference,
        _n_knowns: usize,
        _seed: *const fmi3Float64,
        _n_seed: usize,
        _sensitivity: *mut fmi3Float64,
        _n_sensitivity: usize,
    ) => "adjoint derivatives (providesAdjointDerivatives=\"false\")";
    fmi3EnterConfigurationMode() => NO_CONFIGURATION;
    fmi3ExitConfigurationMode() => NO_CONFIGURATION;
    fmi3GetIntervalDecimal(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _intervals: *mut fmi3Float64,
        _qualifiers: *mut fmi3IntervalQualifier,
    ) => NO_CLOCKS;
    fmi3GetIntervalFraction(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64,
        _qualifiers: *mut fmi3IntervalQualifier,
    ) => NO_CLOCKS;
    fmi3GetShiftDecimal(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _shifts: *mut fmi3Float64,
    ) => NO_CLOCKS;
    fmi3GetShiftFraction(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64,
    ) => NO_CLOCKS;
    fmi3SetIntervalDecimal(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _intervals: *const fmi3Float64,
    ) => NO_CLOCKS;
    fmi3SetIntervalFraction(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64,
    ) => NO_CLOCKS;
    fmi3SetShiftDecimal(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _shifts: *const fmi3Float64,
    ) => NO_CLOCKS;
    fmi3SetShiftFraction(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64,
    ) => NO_CLOCKS;
    fmi3EvaluateDiscreteStates() => NO_EVENTS;
    fmi3UpdateDiscreteStates(
        _discrete_states_need_update: *mut fmi3Boolean,
        _terminate_simulation: *mut fmi3Boolean,
        _nominals_of_continuous_states_changed: *mut fmi3Boolean,
        _values_of_continuous_states_changed: *mut fmi3Boolean,
        _next_event_time_defined: *mut fmi3Boolean,
        _next_event_time: *mut fmi3Float64,
    ) => NO_EVENTS;
    fmi3EnterContinuousTimeMode() => NO_MODEL_EXCHANGE;
    fmi3CompletedIntegratorStep(
        _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
        _enter_event_mode: *mut fmi3Boolean,
        _terminate_simulation: *mut fmi3Boolean,
    ) => NO_MODEL_EXCHANGE;
    fmi3SetTime(_time: fmi3Float64) => NO_MODEL_EXCHANGE;
    fmi3SetContinuousStates(
        _continuous_states: *const fmi3Float64,
        _n_continuous_states: usize,
    ) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStateDerivatives(
        _derivatives: *mut fmi3Float64,
        _n_continuous_states: usize,
    ) => NO_MODEL_EXCHANGE;
    fmi3GetEventIndicators(
        _event_indicators: *mut fmi3Float64,
        _n_event_indicators: usize,
    ) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStates(
        _continuous_states: *mut fmi3Float64,
        _n_continuous_states: usize,
    ) => NO_MODEL_EXCHANGE;
    fmi3GetNominalsOfContinuousStates(
        _nominals: *mut fmi3Float64,
        _n_continuous_states: usize,
    ) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfEventIndicators(_n_event_indicators: *mut usize) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfContinuousStates(_n_continuous_states: *mut usize) => NO_MODEL_EXCHANGE;
    /// Step Mode is entered from Event Mode, which this FMU does not have.
    ///
    fmi3EnterStepMode()
        => "leaving event mode (hasEventMode=\"false\"): fmi3ExitInitializationMode enters Step Mode";
    fmi3GetOutputDerivatives(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _orders: *const fmi3Int32,
        _values: *mut fmi3Float64,
        _n_values: usize,
    ) => "output derivatives (maxOutputDerivativeOrder=\"0\")";
    fmi3ActivateModelPartition(
        _clock_reference: fmi3ValueReference,
        _activation_time: fmi3Float64,
    ) => "Scheduled Execution: this is a Co-Simulation instance";
}

// ---- compile-time check of every export against the header's function types -----------------

c_api::assert_signatures! {
    fmi3GetVersion: fmi3GetVersionTYPE,
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3Reset: fmi3ResetTYPE,
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3GetBinary: fmi3GetBinaryTYPE,
    fmi3SetBinary: fmi3SetBinaryTYPE,
    fmi3GetClock: fmi3GetClockTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    fmi3GetFMUState: fmi3GetFMUStateTYPE,
    fmi3SetFMUState: fmi3SetFMUStateTYPE,
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    fmi3SetTime: fmi3SetTimeTYPE,
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    fmi3DoStep: fmi3DoStepTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
}

#[cfg(test)]
mod tests;
