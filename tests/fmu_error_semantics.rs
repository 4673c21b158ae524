//! What the FMU allows after a failed step (FMI 2.0.4 section 2.1.3 and the Co-Simulation state
//! table of section 4.2.4): the instance is in the Error state; fmi2FreeInstance, fmi2Reset (then
//! a new initialization), fmi2SetFMUstate of a state saved before, the FMU-state functions,
//! fmi2SetDebugLogging and fmi2Get* (values for debugging) are allowed; everything else
//! (fmi2Terminate included) returns fmi2Error and logs why, naming the failure. Each sequence
//! runs under a counting allocator: repeating it leaves no memory behind (the linear algebra runs
//! sequentially here, so that no worker thread's caches enter the count).

mod fmu_harness;

use fmu_harness::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};
use turborotor::fmi::bindings::fmi2FMUstate;
use turborotor::fmi::exports::*;

struct LiveBytes;

/// Bytes allocated minus bytes freed, all threads.
static LIVE: AtomicIsize = AtomicIsize::new(0);

fn add(bytes: isize) {
    LIVE.fetch_add(bytes, Ordering::SeqCst);
}

fn live() -> isize {
    LIVE.load(Ordering::SeqCst)
}

unsafe impl GlobalAlloc for LiveBytes {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as isize);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add(-(layout.size() as isize));
        System.dealloc(ptr, layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as isize);
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        add(new_size as isize - layout.size() as isize);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: LiveBytes = LiveBytes;

const H: f64 = 1e-4;
/// Longer than the simulator's max_advance (10 s): the step fails before integrating.
const FAILING_STEP: f64 = 11.0;

/// `n` steps of `H` from `t`, all Real outputs after each.
fn run(fmu: &mut Fmu, t: f64, n: usize) -> Vec<f64> {
    let outputs = real_outputs();
    let mut all = vec![];
    for k in 0..n {
        assert_eq!(
            fmu.do_step(t + k as f64 * H, H),
            OK,
            "{:?}",
            fmu.take_errors()
        );
        let (s, v) = fmu.get_real(&outputs);
        assert_eq!(s, OK);
        all.extend(v);
    }
    all
}

/// An initialised instance stepped to 2 H, then a step that fails.
fn failed_instance() -> Fmu {
    let mut fmu = Fmu::new("failing");
    assert_eq!(fmu.init(None), OK);
    run(&mut fmu, 0.0, 2);
    assert_eq!(fmu.do_step(2.0 * H, FAILING_STEP), ERROR);
    let errors = fmu.take_errors();
    assert!(
        errors
            .iter()
            .any(|m| m.contains("fmi2DoStep") && m.contains("max_advance")),
        "{errors:?}"
    );
    fmu
}

fn assert_refused(fmu: &Fmu, status: turborotor::fmi::bindings::fmi2Status, function: &str) {
    assert_eq!(status, ERROR, "{function} after a failed step");
    let errors = fmu.take_errors();
    assert!(
        errors.iter().any(|m| m.starts_with(function)
            && m.contains("Error state because fmi2DoStep failed")
            && m.contains("max_advance")),
        "{function}: {errors:?}"
    );
}

fn terminate_is_refused_with_the_reason_then_free() {
    let mut fmu = failed_instance();
    let s = fmu.terminate();
    assert_refused(&fmu, s, "fmi2Terminate");
}

fn free_right_after_the_failure() {
    drop(failed_instance());
}

fn reset_then_reinitialise_runs_like_a_fresh_instance() {
    let mut fmu = failed_instance();
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.init(None), OK);
    let again = run(&mut fmu, 0.0, 3);
    let mut fresh = Fmu::new("fresh");
    assert_eq!(fresh.init(None), OK);
    assert_eq!(again, run(&mut fresh, 0.0, 3));
    assert_eq!(fmu.terminate(), OK);
}

fn restoring_a_state_saved_before_continues_bit_for_bit() {
    let mut fmu = Fmu::new("restore");
    assert_eq!(fmu.init(None), OK);
    run(&mut fmu, 0.0, 2);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut saved), OK);
    let reference = run(&mut fmu, 2.0 * H, 3);
    assert_eq!(fmu.set_state(saved), OK);
    assert_eq!(fmu.do_step(2.0 * H, FAILING_STEP), ERROR);
    fmu.take_errors();
    assert_eq!(fmu.set_state(saved), OK);
    assert_eq!(run(&mut fmu, 2.0 * H, 3), reference);
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(fmu.free_state(&mut saved), OK);
    assert!(saved.is_null());
}

fn get_is_allowed_for_debugging() {
    let mut fmu = failed_instance();
    let (s, values) = fmu.get_real(&real_outputs());
    assert_eq!(s, OK);
    assert!(values.iter().all(|v| v.is_finite()));
    let (s, t) = fmu.get_real(&[vr("time")]);
    assert_eq!(
        (s, t[0]),
        (OK, 2.0 * H),
        "the time of the last completed step"
    );
    let mut b = [0i32];
    let seized = [vr("compressor_bearing.seized")];
    assert_eq!(
        unsafe { fmi2GetBoolean(fmu.c, seized.as_ptr(), 1, b.as_mut_ptr()) },
        OK
    );
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 0, std::ptr::null()) },
        OK
    );
}

fn stepping_setting_and_initialising_are_refused() {
    let mut fmu = failed_instance();
    let s = fmu.do_step(2.0 * H, H);
    assert_refused(&fmu, s, "fmi2DoStep");
    let s = fmu.set_real(&[vr("shaft.speed")], &[1000.0]);
    assert_refused(&fmu, s, "fmi2SetReal");
    let s = unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) };
    assert_refused(&fmu, s, "fmi2SetupExperiment");
    let s = unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_refused(&fmu, s, "fmi2EnterInitializationMode");
    let s = unsafe { fmi2ExitInitializationMode(fmu.c) };
    assert_refused(&fmu, s, "fmi2ExitInitializationMode");
    let mut t = 0.0;
    let kind = turborotor::fmi::bindings::fmi2StatusKind::fmi2LastSuccessfulTime;
    let s = unsafe { fmi2GetRealStatus(fmu.c, kind, &mut t) };
    assert_refused(&fmu, s, "fmi2GetRealStatus");
}

fn a_state_saved_in_the_error_state_restores_the_error_state() {
    let mut fmu = failed_instance();
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut saved), OK);
    let (s, bytes) = fmu.serialize(saved);
    assert_eq!(s, OK);
    assert_eq!(fmu.free_state(&mut saved), OK);
    let mut other = Fmu::new("other");
    assert_eq!(other.init(None), OK);
    let mut decoded: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(other.deserialize(&bytes, &mut decoded), OK);
    assert_eq!(other.set_state(decoded), OK);
    assert_eq!(other.do_step(2.0 * H, H), ERROR);
    let errors = other.take_errors();
    assert!(
        errors.iter().any(|m| m.contains("Error state")),
        "{errors:?}"
    );
    assert_eq!(other.free_state(&mut decoded), OK);
    // fmi2Reset leaves it, as in the failed instance itself.
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.init(None), OK);
    run(&mut fmu, 0.0, 1);
}

#[test]
fn after_a_failed_step_each_sequence_gets_the_status_the_standard_prescribes_without_leaking() {
    let sequences: [(&str, fn()); 7] = [
        (
            "terminate, free",
            terminate_is_refused_with_the_reason_then_free,
        ),
        ("free", free_right_after_the_failure),
        (
            "reset, re-initialise",
            reset_then_reinitialise_runs_like_a_fresh_instance,
        ),
        (
            "set FMU state",
            restoring_a_state_saved_before_continues_bit_for_bit,
        ),
        ("get", get_is_allowed_for_debugging),
        (
            "step, set, initialise",
            stepping_setting_and_initialising_are_refused,
        ),
        (
            "state saved in Error",
            a_state_saved_in_the_error_state_restores_the_error_state,
        ),
    ];
    faer::set_global_parallelism(faer::Par::Seq);
    for (name, sequence) in sequences {
        sequence(); // warm-up: lazily built tables stay
        let before = live();
        for _ in 0..3 {
            sequence();
        }
        let grown = live() - before;
        assert!(grown <= 0, "sequence '{name}' left {grown} bytes allocated");
    }
}
