use super::*;
use crate::fmi::fmi3::value_reference;
use std::ffi::{CStr, CString};
use std::sync::Mutex;

#[test]
fn all_75_functions_are_exported() {
    assert_eq!(EXPORTED_FUNCTIONS.len(), 75);
}

/// Messages logged to `test_logger`: the environment pointer is a `Mutex<Vec<..>>`.
type Sink = Mutex<Vec<(fmi3Status, String)>>;

unsafe extern "C" fn test_logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    let sink = &*(env as *const Sink);
    sink.lock().unwrap().push((
        status,
        CStr::from_ptr(message).to_string_lossy().into_owned(),
    ));
}

fn instantiate(sink: &Sink, token: &str, event_mode_used: bool) -> fmi3Instance {
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let path = CString::new(format!("{}/", resources.display())).unwrap();
    let name = CString::new("unit").unwrap();
    let token = CString::new(token).unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            0,
            event_mode_used as u8,
            0,
            std::ptr::null(),
            0,
            sink as *const Sink as *mut _,
            Some(test_logger),
            None,
        )
    }
}

fn logged(sink: &Sink, status: fmi3Status, text: &str) -> bool {
    sink.lock()
        .unwrap()
        .iter()
        .any(|(s, m)| *s == status && m.contains(text))
}

const ERROR: fmi3Status = fmi3Status::fmi3Error;

#[test]
fn refused_instantiations_log_why() {
    let sink: Sink = Mutex::new(Vec::new());
    assert!(instantiate(&sink, "wrong", false).is_null());
    assert!(logged(&sink, ERROR, "instantiationToken 'wrong'"));
    assert!(instantiate(&sink, &instantiation_token(), true).is_null());
    assert!(logged(&sink, ERROR, "eventModeUsed"));
    let name = CString::new("me").unwrap();
    let token = CString::new(instantiation_token()).unwrap();
    let env = &sink as *const Sink as *mut _;
    let me = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            env,
            Some(test_logger),
        )
    };
    assert!(me.is_null());
    assert!(logged(&sink, ERROR, "does not provide Model Exchange"));
    let se = unsafe {
        fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            env,
            Some(test_logger),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    assert!(logged(&sink, ERROR, "does not provide Scheduled Execution"));
}

#[test]
fn initialize_step_save_and_restore_through_the_c_api() {
    let sink: Sink = Mutex::new(Vec::new());
    let c = instantiate(&sink, &instantiation_token(), false);
    assert!(!c.is_null(), "{:?}", sink.lock().unwrap());
    let speed_vr =
        crate::fmi::variables::setting_variable(crate::fmi::variables::Setting::ShaftSpeed)
            .value_reference;
    let angle_vr = crate::fmi::variables::VARIABLES
        .iter()
        .find(|v| v.name == "shaft.angle")
        .unwrap()
        .value_reference;
    let (mut terminate, mut early, mut last) = (1u8, 1u8, f64::NAN);
    unsafe {
        let step = |c, t: f64, h: f64, last: &mut f64| {
            let (mut event, mut terminate, mut early) = (1u8, 1u8, 1u8);
            let status = fmi3DoStep(c, t, h, 1, &mut event, &mut terminate, &mut early, last);
            assert_eq!((event, terminate, early), (0, 0, 0));
            status
        };
        assert_eq!(
            step(c, 0.0, 1e-4, &mut last),
            ERROR,
            "DoStep before initialization"
        );
        assert!(logged(
            &sink,
            ERROR,
            "fmi3DoStep: not allowed in state Instantiated"
        ));
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1e-3), OK);
        assert_eq!(fmi3SetFloat64(c, &speed_vr, 1, &9000.0, 1), OK);
        assert_eq!(fmi3SetFloat64(c, &speed_vr, 1, &9000.0, 2), ERROR);
        assert!(logged(&sink, ERROR, "nValues = 2"));
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        assert_eq!(step(c, 0.0, 5e-4, &mut last), OK);
        assert_eq!(last, 5e-4);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), OK);
        assert_eq!(step(c, 5e-4, 5e-4, &mut last), OK);
        let mut angle = [0.0];
        assert_eq!(fmi3GetFloat64(c, &angle_vr, 1, angle.as_mut_ptr(), 1), OK);
        assert!((angle[0] - 9.0).abs() < 1e-11, "{}", angle[0]);
        // Past stopTime: refused, lastSuccessfulTime stays.
        assert_eq!(step(c, 1e-3, 5e-4, &mut last), ERROR);
        assert_eq!(last, 1e-3);
        assert!(logged(&sink, ERROR, "given in fmi3EnterInitializationMode"));
        // Serialized and back.
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(c, state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
            OK
        );
        let mut decoded: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut decoded),
            OK
        );
        assert_eq!(fmi3SetFMUState(c, decoded), OK);
        assert_eq!(step(c, 5e-4, 5e-4, &mut last), OK);
        let mut again = [0.0];
        assert_eq!(fmi3GetFloat64(c, &angle_vr, 1, again.as_mut_ptr(), 1), OK);
        assert_eq!(again, angle, "restored state continues bit for bit");
        // Event mode, ME and clock functions are refused with a reason.
        assert_eq!(fmi3EnterEventMode(c), ERROR);
        assert!(logged(&sink, ERROR, "hasEventMode"));
        assert_eq!(fmi3SetTime(c, 0.0), ERROR);
        assert_eq!(
            fmi3GetIntervalDecimal(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        // Null output pointers of fmi3DoStep.
        assert_eq!(
            fmi3DoStep(
                c,
                1e-3,
                1e-4,
                1,
                std::ptr::null_mut(),
                &mut terminate,
                &mut early,
                &mut last
            ),
            ERROR
        );
        assert!(logged(&sink, ERROR, "'eventHandlingNeeded' is NULL"));
        assert_eq!(fmi3FreeFMUState(c, &mut state), OK);
        assert_eq!(fmi3FreeFMUState(c, &mut decoded), OK);
        assert!(state.is_null() && decoded.is_null());
        assert_eq!(fmi3Terminate(c), OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn boolean_and_string_value_references_are_moved_up() {
    let sink: Sink = Mutex::new(Vec::new());
    let c = instantiate(&sink, &instantiation_token(), false);
    let model_file = crate::fmi::variables::VARIABLES
        .iter()
        .find(|v| v.name == "model_file")
        .unwrap();
    let seized = crate::fmi::variables::VARIABLES
        .iter()
        .find(|v| v.name == "compressor_bearing.seized")
        .unwrap();
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        let mut text: fmi3String = std::ptr::null();
        let vr = value_reference(model_file);
        assert_eq!(fmi3GetString(c, &vr, 1, &mut text, 1), OK);
        assert!(!text.is_null());
        // The FMI 2.0 number of a String variable is not an FMI 3.0 value reference.
        assert_eq!(
            fmi3GetString(c, &model_file.value_reference, 1, &mut text, 1),
            ERROR
        );
        let mut b = 7u8;
        let vr = value_reference(seized);
        assert_eq!(fmi3GetBoolean(c, &vr, 1, &mut b, 1), OK);
        assert_eq!(b, 0);
        assert_eq!(
            fmi3GetBoolean(c, &seized.value_reference, 1, &mut b, 1),
            ERROR
        );
        assert!(logged(
            &sink,
            ERROR,
            &format!("#r{}#", seized.value_reference)
        ));
        assert_eq!(fmi3GetInt32(c, &vr, 1, std::ptr::null_mut(), 1), ERROR);
        assert!(logged(&sink, ERROR, "no Int32 variables"));
        assert_eq!(
            fmi3GetInt32(c, std::ptr::null(), 0, std::ptr::null_mut(), 0),
            OK
        );
        fmi3FreeInstance(c);
    }
}

#[test]
fn a_null_log_message_callback_is_accepted_and_logs_nothing() {
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let path = CString::new(format!("{}/", resources.display())).unwrap();
    let name = CString::new("silent").unwrap();
    let token = CString::new(instantiation_token()).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            1,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        // An error with nobody to tell: still fmi3Error, no crash.
        assert_eq!(fmi3ExitInitializationMode(c), ERROR);
        fmi3FreeInstance(c);
    }
}
