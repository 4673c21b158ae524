//! A minimal FMI 2.0 importer over the FMU's C functions, linked from the library (the same
//! `extern "C"` entry points the packaged `TurboRotor.so` exports): instantiate with a logger
//! that records every message per instance, call, free on drop.
//!
//! The logger is a C variadic function; the FMU always calls it with the format "%s" and one
//! string argument, which on the 64-bit Linux calling conventions (x86-64 System V, AArch64
//! AAPCS64) arrives exactly where a six-argument non-variadic function expects it.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;
use turborotor::fmi::bindings::*;
use turborotor::fmi::exports::*;
use turborotor::fmi::model_description::guid;
use turborotor::fmi::variables::{BaseType, Causality, VARIABLES};

pub const OK: fmi2Status = fmi2Status::fmi2OK;
pub const WARNING: fmi2Status = fmi2Status::fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status::fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// What the logger saw: (status, category, message).
pub type Log = Mutex<Vec<(fmi2Status, String, String)>>;

unsafe extern "C" fn record(
    environment: fmi2ComponentEnvironment,
    _instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    _format: fmi2String,
    text: *const c_char,
) {
    let log = &*(environment as *const Log);
    let read = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    if let Ok(mut log) = log.lock() {
        log.push((status, read(category), read(text)));
    }
}

pub fn resource_uri() -> CString {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources");
    let path = dir
        .to_str()
        .expect("UTF-8 path")
        .replace('%', "%25")
        .replace(' ', "%20");
    CString::new(format!("file://{path}")).unwrap()
}

pub fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// Value references of every Real output.
pub fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type == BaseType::Real)
        .map(|v| v.value_reference)
        .collect()
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

// The instance is used from one thread at a time (moved into a worker thread whole).
unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name).expect("fmi2Instantiate returned NULL")
    }

    pub fn try_new(name: &str) -> Option<Fmu> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        // SAFETY: see the module comment on the logger's signature.
        let logger: fmi2CallbackLogger = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    *const c_char,
                ),
                fmi2CallbackLogger,
            >(record)
        };
        let callbacks = fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid()).unwrap();
        let uri = resource_uri();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        (!c.is_null()).then_some(Fmu { c, log })
    }

    /// Setup (no stop time unless given), enter and exit initialization.
    pub fn init(&mut self, stop: Option<f64>) -> fmi2Status {
        unsafe {
            let s = fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                0.0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            );
            if s != OK {
                return s;
            }
            let s = fmi2EnterInitializationMode(self.c);
            if s != OK {
                return s;
            }
            fmi2ExitInitializationMode(self.c)
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn terminate(&mut self) -> fmi2Status {
        unsafe { fmi2Terminate(self.c) }
    }

    pub fn reset(&mut self) -> fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }

    pub fn get_state(&mut self, state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2GetFMUstate(self.c, state) }
    }

    pub fn set_state(&mut self, state: fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2SetFMUstate(self.c, state) }
    }

    pub fn free_state(&mut self, state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2FreeFMUstate(self.c, state) }
    }

    pub fn serialize(&mut self, state: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let mut size = 0usize;
        let s = unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) };
        if s != OK {
            return (s, vec![]);
        }
        let mut bytes = vec![0u8; size];
        let s = unsafe {
            fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size)
        };
        (s, bytes)
    }

    pub fn deserialize(&mut self, bytes: &[u8], state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                state,
            )
        }
    }

    /// Every message logged so far, emptied.
    pub fn take_log(&self) -> Vec<(fmi2Status, String, String)> {
        std::mem::take(&mut *self.log.lock().unwrap())
    }

    /// Error messages logged so far (emptied with the rest of the log).
    pub fn take_errors(&self) -> Vec<String> {
        self.take_log()
            .into_iter()
            .filter(|(s, _, _)| *s == ERROR)
            .map(|(_, _, m)| m)
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}
