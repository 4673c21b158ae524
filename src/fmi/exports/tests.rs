use super::*;
use std::ffi::{CStr, CString};

use std::sync::Mutex;

#[test]
fn all_34_functions_are_exported() {
    assert_eq!(EXPORTED_FUNCTIONS.len(), 34);
}

/// Messages logged to `test_logger`: the environment pointer is a `Mutex<Vec<String>>`.
type Sink = Mutex<Vec<(fmi2Status, String)>>;

/// Our messages are always "%s" + one string, so a fixed-argument logger receives them
/// correctly (stable Rust cannot define C-variadic functions).
unsafe extern "C" fn test_logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    format: fmi2String,
    text: fmi2String,
) {
    assert_eq!(CStr::from_ptr(format).to_bytes(), b"%s");
    let sink = &*(env as *const Sink);
    sink.lock()
        .unwrap()
        .push((status, CStr::from_ptr(text).to_string_lossy().into_owned()));
}

fn instantiate(sink: &Sink, guid_text: &str) -> fmi2Component {
    let logger: unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        fmi2String,
    ) = test_logger;
    let callbacks = fmi2CallbackFunctions {
        // SAFETY: see test_logger; x86-64 and aarch64 pass these six pointer-sized
        // arguments identically for variadic and fixed-argument callees.
        logger: Some(unsafe { std::mem::transmute(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const Sink as *mut _,
    };
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let uri = CString::new(format!("file://{}", resources.display())).unwrap();
    let name = CString::new("unit").unwrap();
    let guid = CString::new(guid_text).unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            0,
            0,
        )
    }
}

#[test]
fn instantiate_initialize_step_and_save_state_through_the_c_api() {
    let sink: Sink = Mutex::new(Vec::new());
    let c = instantiate(&sink, &guid());
    assert!(!c.is_null(), "{:?}", sink.lock().unwrap());
    unsafe {
        assert_eq!(
            fmi2DoStep(c, 0.0, 1e-4, 1),
            ERROR,
            "DoStep before initialization"
        );
        assert!(sink
            .lock()
            .unwrap()
            .iter()
            .any(|(s, m)| *s == ERROR && m.contains("fmi2DoStep")));
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 1e-3), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        let speed_vr = [1u32];
        assert_eq!(
            fmi2SetReal(c, speed_vr.as_ptr(), 1, [f64::NAN].as_ptr()),
            ERROR
        );
        assert_eq!(fmi2SetReal(c, speed_vr.as_ptr(), 1, [9000.0].as_ptr()), OK);
        assert_eq!(
            fmi2ExitInitializationMode(c),
            OK,
            "{:?}",
            sink.lock().unwrap()
        );
        assert_eq!(
            fmi2DoStep(c, 0.0, 1e-4, 1),
            OK,
            "{:?}",
            sink.lock().unwrap()
        );
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size),
            OK
        );
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut copy),
            OK
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size - 1, &mut copy),
            ERROR
        );
        assert_eq!(fmi2DoStep(c, 1e-4, 1e-4, 1), OK);
        assert_eq!(fmi2SetFMUstate(c, copy), OK);
        let mut t = [0.0];
        assert_eq!(fmi2GetReal(c, [0u32].as_ptr(), 1, t.as_mut_ptr()), OK);
        assert_eq!(t[0], 1e-4);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), OK);
        assert!(state.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut copy), OK);
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn wrong_guid_returns_null_after_logging() {
    let sink: Sink = Mutex::new(Vec::new());
    assert!(instantiate(&sink, "not-the-guid").is_null());
    assert!(sink
        .lock()
        .unwrap()
        .iter()
        .any(|(s, m)| *s == ERROR && m.contains("GUID")));
}
