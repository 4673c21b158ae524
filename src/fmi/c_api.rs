//! The C boundary shared by the FMI 2.0 exports (`exports`) and the FMI 3.0 exports
//! (`fmi3::exports`): the instance handle, the guard every entry point runs its body under
//! (NULL and tag checks, `catch_unwind`, one logged message per error), C arrays and strings,
//! instantiation, and the FMU-state handles. Each standard's exports only adapt their arguments
//! and status codes to these.

use super::bindings::fmi2Status;
use super::error::FmuError;
use super::fmi3::bindings::fmi3Status;
use super::fmu_state::{self, SavedState};
use super::instance::{Instance, InstanceState, StepStatus};
use super::logging::{Category, Logger};
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// The status codes a standard's functions return.
pub trait StatusCode: Copy {
    const OK: Self;
    const WARNING: Self;
    const DISCARD: Self;
    const ERROR: Self;
}

impl StatusCode for fmi2Status {
    const OK: Self = fmi2Status::fmi2OK;
    const WARNING: Self = fmi2Status::fmi2Warning;
    const DISCARD: Self = fmi2Status::fmi2Discard;
    const ERROR: Self = fmi2Status::fmi2Error;
}

impl StatusCode for fmi3Status {
    const OK: Self = fmi3Status::fmi3OK;
    const WARNING: Self = fmi3Status::fmi3Warning;
    const DISCARD: Self = fmi3Status::fmi3Discard;
    const ERROR: Self = fmi3Status::fmi3Error;
}

/// The status of a successful step: a held input is a warning (logged by the instance).
pub fn step_status<S: StatusCode>(status: StepStatus) -> S {
    match status {
        StepStatus::Completed => S::OK,
        StepStatus::InputClamped => S::WARNING,
    }
}

/// Tag stored first in every FMI 2.0 instance: a cheap check against foreign or freed pointers.
pub const FMI2_TAG: u64 = 0x5452_424f_524f_544f;
/// Tag of an FMI 3.0 instance: a handle of one standard is refused by the other's functions.
pub const FMI3_TAG: u64 = 0x5452_424f_524f_5433;

/// What an instance handle (`fmi2Component`, `fmi3Instance`) points to.
pub struct Component {
    tag: u64,
    instance: Instance,
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// Run `body` on the instance behind `c`: NULL and tag check, panic guard, error logging.
pub fn guarded<S: StatusCode>(
    c: *mut c_void,
    tag: u64,
    function: &'static str,
    body: impl FnOnce(&mut Instance) -> Result<S, FmuError>,
) -> S {
    if c.is_null() {
        return S::ERROR; // no instance, hence no logger to report to
    }
    // SAFETY: a non-NULL handle is, per the FMI contract, a pointer returned by this standard's
    // instantiate function and not yet freed; the tag check catches the most common misuse.
    let component = unsafe { &mut *(c as *mut Component) };
    if component.tag != tag {
        return S::ERROR;
    }
    let instance = &mut component.instance;
    instance.logger.log(
        fmi2Status::fmi2OK,
        Category::Calls,
        &format!("{function} called"),
    );
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(Ok(status)) => status,
        Ok(Err(e)) => {
            instance.logger.error(&format!("{function}: {e}"));
            S::ERROR
        }
        Err(payload) => {
            let message = format!(
                "{function}: internal error (panic): {}",
                panic_text(&*payload)
            );
            instance.logger.error(&message);
            instance.fail(message);
            S::ERROR
        }
    }
}

/// What an instantiate function was asked for.
pub struct Instantiation {
    /// The exported function's name (prefix of every message).
    pub function: &'static str,
    pub tag: u64,
    pub instance_name: *const c_char,
    pub logging_on: bool,
    /// Name of the token argument ("fmuGUID", "instantiationToken") and the expected token.
    pub token_name: &'static str,
    pub token: *const c_char,
    pub expected_token: String,
}

/// Instantiate: the importer's logger from `logger(name, logging_on)`, the standard's own
/// checks in `checks` (it returns the resources directory, or why there is none, or a refusal),
/// the token compared, the instance built. NULL with a logged reason when refused.
///
/// # Safety
/// `request`'s strings must be NULL or NUL-terminated.
pub unsafe fn instantiate(
    request: Instantiation,
    logger: impl Fn(CString, bool) -> Logger,
    checks: impl FnOnce() -> Result<Result<PathBuf, String>, String>,
) -> *mut c_void {
    let name_text = if request.instance_name.is_null() {
        None
    } else {
        Some(CStr::from_ptr(request.instance_name).to_owned())
    };
    let shown_name = name_text.clone().unwrap_or_else(|| c"?".to_owned());
    let early_logger = logger(shown_name, true);
    let function = request.function;
    let fail = |message: String| {
        early_logger.error(&format!("{function}: {message}"));
        std::ptr::null_mut()
    };
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Component>, String> {
        let name = match &name_text {
            Some(n) if !n.to_bytes().is_empty() => n.clone(),
            _ => return Err("instanceName is NULL or empty".into()),
        };
        let resource_dir = checks()?;
        let expected = &request.expected_token;
        let given = c_text(request.token, request.token_name).map_err(|e| e.to_string())?;
        if given != *expected {
            return Err(format!(
                "{} '{given}' does not match this binary's '{expected}'",
                request.token_name
            ));
        }
        let instance = Instance::new(logger(name, request.logging_on), resource_dir)
            .map_err(|e| e.to_string())?;
        instance
            .logger
            .event(&format!("instantiated ({} {expected})", request.token_name));
        Ok(Box::new(Component {
            tag: request.tag,
            instance,
        }))
    }));
    match result {
        Ok(Ok(component)) => Box::into_raw(component) as *mut c_void,
        Ok(Err(message)) => fail(message),
        Err(payload) => fail(format!("internal error (panic): {}", panic_text(&*payload))),
    }
}

/// Free an instance of this standard (NULL and foreign handles are ignored).
///
/// # Safety
/// `c` must be NULL or an instance that was not freed yet.
pub unsafe fn free_instance(c: *mut c_void, tag: u64) {
    if c.is_null() {
        return;
    }
    let component = c as *mut Component;
    if (*component).tag != tag {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        (*component).tag = 0;
        drop(Box::from_raw(component));
    }));
}

/// A slice from a C array; NULL is only allowed for an empty array.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` elements.
pub unsafe fn input_slice<'a, T>(
    ptr: *const T,
    n: usize,
    name: &'static str,
) -> Result<&'a [T], FmuError> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(FmuError::NullArgument(name))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

/// # Safety
/// A non-NULL `ptr` must point to `n` writable elements.
pub unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    n: usize,
    name: &'static str,
) -> Result<&'a mut [T], FmuError> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(FmuError::NullArgument(name))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// A C string argument as UTF-8.
///
/// # Safety
/// `ptr` must be NULL or NUL-terminated.
pub unsafe fn c_text(ptr: *const c_char, name: &'static str) -> Result<String, FmuError> {
    if ptr.is_null() {
        return Err(FmuError::NullArgument(name));
    }
    CStr::from_ptr(ptr)
        .to_str()
        .map(str::to_owned)
        .map_err(|_| FmuError::InvalidValue {
            name: name.into(),
            value: "(bytes)".into(),
            expected: "a UTF-8 string".into(),
        })
}

/// C strings copied (the caller's strings are only valid during the call).
///
/// # Safety
/// Every pointer must be NULL or NUL-terminated.
pub unsafe fn c_texts(
    values: &[*const c_char],
    name: &'static str,
) -> Result<Vec<String>, FmuError> {
    values.iter().map(|p| c_text(*p, name)).collect()
}

/// fmi2SetDebugLogging / fmi3SetDebugLogging.
///
/// # Safety
/// Every pointer in `categories` must be NULL or NUL-terminated.
pub unsafe fn set_debug_logging(
    inst: &mut Instance,
    logging_on: bool,
    categories: &[*const c_char],
) -> Result<(), FmuError> {
    let names = c_texts(categories, "categories[i]")?;
    inst.logger
        .set_debug_logging(logging_on, &names)
        .map_err(|m| FmuError::InvalidValue {
            name: "categories".into(),
            value: names.join(","),
            expected: m,
        })
}

/// Refuse value references of a base type this FMU has no variables of.
pub fn no_variables(type_name: &str, vrs: &[u32]) -> Result<(), FmuError> {
    match vrs.first() {
        Some(first) => Err(FmuError::Unsupported(format!(
            "{type_name} value reference #r{first}#: this FMU has no {type_name} variables"
        ))),
        None => Ok(()),
    }
}

/// Boolean values out, in the standard's C representation.
pub fn get_booleans<T: From<bool>>(
    inst: &mut Instance,
    vrs: &[u32],
    out: &mut [T],
) -> Result<(), FmuError> {
    let mut values = vec![false; vrs.len()];
    inst.get_boolean(vrs, &mut values)?;
    for (o, b) in out.iter_mut().zip(values) {
        *o = T::from(b);
    }
    Ok(())
}

/// Boolean values in: any non-zero value is true.
pub fn set_booleans<T: Copy + Default + PartialEq>(
    inst: &mut Instance,
    vrs: &[u32],
    values: &[T],
) -> Result<(), FmuError> {
    let values: Vec<bool> = values.iter().map(|b| *b != T::default()).collect();
    inst.set_boolean(vrs, &values)
}

/// String values out: valid until the next call on this instance.
pub fn get_strings(
    inst: &mut Instance,
    vrs: &[u32],
    out: &mut [*const c_char],
) -> Result<(), FmuError> {
    let texts = inst.get_string(vrs)?;
    inst.string_buffer = texts
        .into_iter()
        .map(|t| CString::new(t).unwrap_or_default())
        .collect();
    for (o, s) in out.iter_mut().zip(&inst.string_buffer) {
        *o = s.as_ptr();
    }
    Ok(())
}

// ---- FMU state ----------------------------------------------------------------------------------

/// A saved-state handle from the importer, checked.
unsafe fn saved_state<'a>(state: *mut c_void) -> Result<&'a mut SavedState, FmuError> {
    if state.is_null() {
        return Err(FmuError::NullArgument("FMUstate"));
    }
    let saved = &mut *(state as *mut SavedState);
    if !saved.is_valid() {
        return Err(FmuError::State(
            "the FMUstate handle is not a live state of this FMU".into(),
        ));
    }
    Ok(saved)
}

/// Store `state` in `*target`: overwrite the state it points to, or allocate a new one.
unsafe fn store_state(target: *mut *mut c_void, state: InstanceState) -> Result<(), FmuError> {
    if target.is_null() {
        return Err(FmuError::NullArgument("FMUstate"));
    }
    if (*target).is_null() {
        *target = Box::into_raw(Box::new(SavedState::new(state))) as *mut c_void;
    } else {
        saved_state(*target)?.state = state;
    }
    Ok(())
}

/// GetFMUstate: the instance's state into `*target` (a new handle when it is NULL).
///
/// # Safety
/// `target` must be NULL or point to NULL or to a live state of this FMU.
pub unsafe fn get_fmu_state(inst: &Instance, target: *mut *mut c_void) -> Result<(), FmuError> {
    store_state(target, inst.snapshot())
}

/// SetFMUstate.
///
/// # Safety
/// `state` must be NULL or a live state of this FMU.
pub unsafe fn set_fmu_state(inst: &mut Instance, state: *mut c_void) -> Result<(), FmuError> {
    let snapshot = saved_state(state)?.state.clone();
    inst.restore(&snapshot)
}

/// FreeFMUstate: frees `*target` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `target` must be NULL or point to NULL or to a live state of this FMU.
pub unsafe fn free_fmu_state(target: *mut *mut c_void) -> Result<(), FmuError> {
    if target.is_null() {
        return Err(FmuError::NullArgument("FMUstate"));
    }
    if (*target).is_null() {
        return Ok(());
    }
    let saved = saved_state(*target)?;
    saved.invalidate();
    drop(Box::from_raw(saved as *mut SavedState));
    *target = std::ptr::null_mut();
    Ok(())
}

/// SerializedFMUstateSize; `token` is the GUID or instantiation token the header carries.
///
/// # Safety
/// `state` must be NULL or a live state; `size` NULL or valid.
pub unsafe fn serialized_size(
    state: *mut c_void,
    token: &str,
    size: *mut usize,
) -> Result<(), FmuError> {
    if size.is_null() {
        return Err(FmuError::NullArgument("size"));
    }
    *size = fmu_state::serialize(&saved_state(state)?.state, token)?.len();
    Ok(())
}

/// SerializeFMUstate into `size` bytes at `out`; `size_function` is named when they are too few.
///
/// # Safety
/// `state` must be NULL or a live state; `out` must hold `size` bytes.
pub unsafe fn serialize(
    state: *mut c_void,
    token: &str,
    out: *mut u8,
    size: usize,
    size_function: &str,
) -> Result<(), FmuError> {
    let bytes = fmu_state::serialize(&saved_state(state)?.state, token)?;
    if size < bytes.len() {
        return Err(FmuError::InvalidValue {
            name: "size".into(),
            value: size.to_string(),
            expected: format!(">= {} (see {size_function})", bytes.len()),
        });
    }
    output_slice(out, bytes.len(), "serializedState")?.copy_from_slice(&bytes);
    Ok(())
}

/// DeSerializeFMUstate: `size` bytes at `bytes` into `*target`.
///
/// # Safety
/// `bytes` must hold `size` bytes; `target` be NULL or point to NULL or a live state.
pub unsafe fn deserialize(
    bytes: *const u8,
    size: usize,
    token: &str,
    target: *mut *mut c_void,
) -> Result<(), FmuError> {
    if target.is_null() {
        return Err(FmuError::NullArgument("FMUstate"));
    }
    let bytes = input_slice(bytes, size, "serializedState")?;
    store_state(target, fmu_state::deserialize(bytes, token)?)
}

/// A compile-time check of every export against the header's function type (`const _:
/// fmiXTYPE = Some(fmiX);` does not compile when the signatures differ), and the list of the
/// exported names as `EXPORTED_FUNCTIONS`.
macro_rules! assert_signatures {
    ($($name:ident : $ty:ident),* $(,)?) => {
        $(const _: $ty = Some($name);)*
        /// Names of all exported functions of this standard.
        pub const EXPORTED_FUNCTIONS: &[&str] = &[$(stringify!($name)),*];
    };
}
pub(crate) use assert_signatures;
