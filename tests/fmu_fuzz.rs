//! Fuzzed FMI call sequences on the C functions (proptest, fixed seeds: every run draws the same
//! sequences). Any function in any state, valid and invalid value references, NaN / Inf / huge /
//! negative values, NULL arrays where the signature has a length. Checked after every call:
//! nothing panics (a caught panic is logged as "internal error (panic)" and fails the test);
//! every fmi2Error comes with a logged message; a call outside the FMI 2.0 state machine
//! (section 4.2.4) returns fmi2Error; successful fmi2GetReal values are finite; serialized states
//! with a flipped bit or truncated are refused. A second property: for random legal sequences a
//! state saved, serialized and restored in a fresh instance continues bit for bit.
//!
//! Step sizes stay at or below 3e-4 s (and the relative tolerance drawn in range at or above
//! 1e-5) so that the thousands of sequences finish in seconds; longer steps are exercised by the
//! other FMU tests.

mod fmu_harness;

use fmu_harness::*;
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::ffi::CString;
use turborotor::fmi::bindings::*;
use turborotor::fmi::exports::*;
use turborotor::fmi::variables::{BaseType, Causality, Variable, VARIABLES};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
}
use Phase::*;

#[derive(Debug, Clone)]
enum Point {
    Exact,
    Ulps(i64),
    Relative(f64),
    Wrong(f64),
}

#[derive(Debug, Clone, Copy)]
enum Corruption {
    None,
    FlipBit(usize),
    Truncate(usize),
}

#[derive(Debug, Clone)]
enum Op {
    Setup {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    Step {
        point: Point,
        h: f64,
    },
    SetReal(Vec<(u32, f64)>),
    GetReal(Vec<u32>),
    SetBoolean(Vec<(u32, bool)>),
    GetBoolean(Vec<u32>),
    SetString(u32, Option<&'static str>),
    GetString(Vec<u32>),
    Integer(u32, bool),
    NullArray(u8),
    InputDerivative(u32, i32, f64),
    Save,
    Restore(usize),
    FreeState(usize),
    Serialize(usize, Corruption),
    DebugLogging(bool),
    Status(u32),
    RealStatus(u32),
    Unsupported(u8),
}

fn vrs_of(base: BaseType) -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.base_type == base)
        .map(|v| v.value_reference)
        .collect()
}

fn variable(base: BaseType, vr: u32) -> Option<&'static Variable> {
    VARIABLES
        .iter()
        .find(|v| v.base_type == base && v.value_reference == vr)
}

fn special() -> impl Strategy<Value = f64> {
    select(vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        -1.0,
        0.0,
        -0.0,
        f64::from_bits(1),
        f64::MIN_POSITIVE,
        f64::MAX,
    ])
}

/// A value for variable `vr`: special, anywhere, or inside the variable's range.
fn real_for(vr: u32) -> BoxedStrategy<f64> {
    let (lo, hi) = match variable(BaseType::Real, vr) {
        Some(v) => {
            let lo = v.min.unwrap_or(-1e6).max(-1e6);
            let mut hi = v.max.unwrap_or(1e6).min(1e6);
            if v.name == "solver.relative_tolerance" {
                return prop_oneof![special(), 1e-5..1e-2f64].boxed();
            }
            if hi <= lo {
                hi = lo + 1.0;
            }
            (lo, hi)
        }
        None => (-1e6, 1e6),
    };
    prop_oneof![1 => special(), 1 => -1e6..1e6f64, 3 => lo..hi].boxed()
}

fn real_vr() -> impl Strategy<Value = u32> {
    prop_oneof![6 => select(vrs_of(BaseType::Real)), 1 => any::<u32>()]
}

fn boolean_vr() -> impl Strategy<Value = u32> {
    prop_oneof![4 => select(vrs_of(BaseType::Boolean)), 1 => any::<u32>()]
}

fn string_vr() -> impl Strategy<Value = u32> {
    prop_oneof![4 => select(vrs_of(BaseType::String)), 1 => any::<u32>()]
}

fn set_real_pair() -> impl Strategy<Value = (u32, f64)> {
    real_vr().prop_flat_map(|vr| real_for(vr).prop_map(move |x| (vr, x)))
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 1e-5..3e-4f64,
        1 => (-18.0..-4.0f64).prop_map(|e| 10f64.powf(e)),
        1 => select(vec![0.0, -1e-4, f64::NAN, f64::INFINITY, 11.0, 1e300]),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    prop_oneof![
        6 => Just(Point::Exact),
        1 => (-4i64..=4).prop_map(Point::Ulps),
        1 => (-2e-12..2e-12f64).prop_map(Point::Relative),
        1 => prop_oneof![1e-6..1.0f64, -1.0..-1e-6f64].prop_map(Point::Wrong),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        2 => (
            proptest::option::of(prop_oneof![special(), 1e-6..1e-2f64]),
            prop_oneof![4 => Just(0.0), 1 => special(), 1 => -1.0..1.0f64],
            proptest::option::of(prop_oneof![special(), 1e-3..1.0f64]),
        )
            .prop_map(|(tolerance, start, stop)| Op::Setup { tolerance, start, stop }),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        8 => (point(), step_size()).prop_map(|(point, h)| Op::Step { point, h }),
        5 => proptest::collection::vec(set_real_pair(), 0..3).prop_map(Op::SetReal),
        3 => proptest::collection::vec(real_vr(), 0..4).prop_map(Op::GetReal),
        1 => proptest::collection::vec((boolean_vr(), any::<bool>()), 0..3).prop_map(Op::SetBoolean),
        1 => proptest::collection::vec(boolean_vr(), 0..3).prop_map(Op::GetBoolean),
        1 => (string_vr(), select(vec![
                Some("reference-turbo.toml"), Some(""), Some("missing.toml"), None,
            ]))
            .prop_map(|(vr, s)| Op::SetString(vr, s)),
        1 => proptest::collection::vec(string_vr(), 0..2).prop_map(Op::GetString),
        1 => (any::<u32>(), any::<bool>()).prop_map(|(vr, set)| Op::Integer(vr, set)),
        1 => (0u8..6).prop_map(Op::NullArray),
        2 => (real_vr(), -1i32..4, prop_oneof![special(), -1e5..1e5f64])
            .prop_map(|(vr, order, x)| Op::InputDerivative(vr, order, x)),
        2 => Just(Op::Save),
        2 => (0usize..4).prop_map(Op::Restore),
        1 => (0usize..4).prop_map(Op::FreeState),
        2 => (0usize..4, prop_oneof![
                Just(Corruption::None),
                any::<usize>().prop_map(Corruption::FlipBit),
                any::<usize>().prop_map(Corruption::Truncate),
            ])
            .prop_map(|(i, c)| Op::Serialize(i, c)),
        1 => any::<bool>().prop_map(Op::DebugLogging),
        1 => (0u32..6).prop_map(Op::Status),
        1 => (0u32..6).prop_map(Op::RealStatus),
        1 => (0u8..3).prop_map(Op::Unsupported),
    ]
}

/// What the test knows of the instance (its own model of the state machine).
struct Model {
    phase: Phase,
    time: f64,
    stop: Option<f64>,
    /// Saved states: handle, phase and time when saved.
    saved: Vec<(fmi2FMUstate, Phase, f64)>,
}

fn settable(phase: Phase, v: &Variable) -> bool {
    match (phase, v.causality) {
        (Instantiated | Initialization, Causality::Parameter | Causality::Input) => true,
        (StepComplete, Causality::Input) => true,
        _ => false,
    }
}

fn in_range(v: &Variable, x: f64) -> bool {
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    x.is_finite()
        && if v.open_interval {
            x > lo && x < hi
        } else {
            x >= lo && x <= hi
        }
}

fn fail(what: String) -> TestCaseError {
    TestCaseError::fail(what)
}

/// Run one call, check its status against the model, update the model.
fn apply(fmu: &mut Fmu, m: &mut Model, op: &Op) -> Result<(), TestCaseError> {
    let phase = m.phase;
    // `expect`: Some(true) = must succeed, Some(false) = must be fmi2Error, None = either.
    let (status, expect): (fmi2Status, Option<bool>) = unsafe {
        match op {
            Op::Setup {
                tolerance,
                start,
                stop,
            } => {
                let s = fmi2SetupExperiment(
                    fmu.c,
                    tolerance.is_some() as i32,
                    tolerance.unwrap_or(0.0),
                    *start,
                    stop.is_some() as i32,
                    stop.unwrap_or(0.0),
                );
                let valid = start.is_finite()
                    && stop.is_none_or(|t| t.is_finite() && t >= *start)
                    && tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
                if s == OK {
                    m.time = *start;
                    m.stop = *stop;
                }
                (s, Some(phase == Instantiated && valid))
            }
            Op::Enter => {
                let s = fmi2EnterInitializationMode(fmu.c);
                if s == OK {
                    m.phase = Initialization;
                }
                (s, Some(phase == Instantiated))
            }
            Op::Exit => {
                let s = fmi2ExitInitializationMode(fmu.c);
                if s == OK {
                    m.phase = StepComplete;
                }
                (s, (phase != Initialization).then_some(false))
            }
            Op::Terminate => {
                let s = fmi2Terminate(fmu.c);
                if s == OK {
                    m.phase = Terminated;
                }
                (s, Some(phase == StepComplete))
            }
            Op::Reset => {
                let s = fmi2Reset(fmu.c);
                m.phase = Instantiated;
                m.time = 0.0;
                m.stop = None;
                (s, Some(true))
            }
            Op::Step { point, h } => {
                let t = m.time;
                let cp = match point {
                    Point::Exact => t,
                    Point::Ulps(k) if t > 0.0 => f64::from_bits((t.to_bits() as i64 + k) as u64),
                    Point::Ulps(_) => t,
                    Point::Relative(r) => t * (1.0 + r),
                    Point::Wrong(d) => t + d,
                };
                let s = fmi2DoStep(fmu.c, cp, *h, 0);
                let t_end = cp + h;
                let args_ok = h.is_finite()
                    && *h > 0.0
                    && !matches!(point, Point::Wrong(_))
                    && m.stop
                        .is_none_or(|stop| t_end <= stop + 1e-9 * stop.abs().max(1.0));
                if phase != StepComplete || !args_ok {
                    (s, Some(false))
                } else if *h > 10.0 {
                    m.phase = Error; // longer than the simulator's max_advance: a failed step
                    (s, Some(false))
                } else {
                    if s == OK || s == WARNING {
                        m.time = t_end;
                    } else if s == ERROR {
                        m.phase = Error;
                    }
                    (s, None)
                }
            }
            Op::SetReal(pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0).collect();
                let xs: Vec<f64> = pairs.iter().map(|p| p.1).collect();
                let s = fmi2SetReal(fmu.c, vrs.as_ptr(), vrs.len(), xs.as_ptr());
                let valid = pairs.iter().all(|&(vr, x)| {
                    variable(BaseType::Real, vr)
                        .is_some_and(|v| settable(phase, v) && in_range(v, x))
                });
                let state_ok = matches!(phase, Instantiated | Initialization | StepComplete);
                (s, Some(valid && (state_ok || pairs.is_empty())))
            }
            Op::GetReal(vrs) => {
                let mut out = vec![f64::NAN; vrs.len()];
                let s = fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                if s == OK && out.iter().any(|x| !x.is_finite()) {
                    return Err(fail(format!(
                        "fmi2GetReal OK with non-finite values {out:?}"
                    )));
                }
                let readable = matches!(phase, Initialization | StepComplete | Terminated | Error);
                let known = vrs.iter().all(|vr| variable(BaseType::Real, *vr).is_some());
                (
                    s,
                    if !(readable && known) {
                        Some(false)
                    } else {
                        None
                    },
                )
            }
            Op::SetBoolean(pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0).collect();
                let bs: Vec<i32> = pairs.iter().map(|p| p.1 as i32).collect();
                let s = fmi2SetBoolean(fmu.c, vrs.as_ptr(), vrs.len(), bs.as_ptr());
                let valid = pairs.iter().all(|&(vr, _)| {
                    variable(BaseType::Boolean, vr).is_some_and(|v| settable(phase, v))
                });
                let state_ok = matches!(phase, Instantiated | Initialization | StepComplete);
                (s, Some(valid && (state_ok || pairs.is_empty())))
            }
            Op::GetBoolean(vrs) => {
                let mut out = vec![0i32; vrs.len()];
                let s = fmi2GetBoolean(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                let readable = matches!(phase, Initialization | StepComplete | Terminated | Error);
                let known = vrs
                    .iter()
                    .all(|vr| variable(BaseType::Boolean, *vr).is_some());
                // A calculated parameter needs the model, which may fail to load (as outputs).
                let needs_model = vrs.iter().any(|vr| {
                    variable(BaseType::Boolean, *vr)
                        .is_some_and(|v| v.causality == Causality::CalculatedParameter)
                });
                let expected = match (readable && known, needs_model) {
                    (false, _) => Some(false),
                    (true, true) => None,
                    (true, false) => Some(true),
                };
                (s, expected)
            }
            Op::SetString(vr, text) => {
                let owned = text.map(|t| CString::new(t).unwrap());
                let ptrs = [owned.as_ref().map_or(std::ptr::null(), |c| c.as_ptr())];
                let s = fmi2SetString(fmu.c, [*vr].as_ptr(), 1, ptrs.as_ptr());
                let valid = text.is_some()
                    && variable(BaseType::String, *vr).is_some_and(|v| settable(phase, v));
                (s, Some(valid))
            }
            Op::GetString(vrs) => {
                let mut out = vec![std::ptr::null(); vrs.len()];
                let s = fmi2GetString(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                if s == OK && out.iter().any(|p| p.is_null()) {
                    return Err(fail("fmi2GetString OK with a NULL string".into()));
                }
                let readable = matches!(phase, Initialization | StepComplete | Terminated | Error);
                let known = vrs
                    .iter()
                    .all(|vr| variable(BaseType::String, *vr).is_some());
                (s, Some(readable && known))
            }
            Op::Integer(vr, set) => {
                let mut x = [7i32];
                let s = if *set {
                    fmi2SetInteger(fmu.c, [*vr].as_ptr(), 1, x.as_ptr())
                } else {
                    fmi2GetInteger(fmu.c, [*vr].as_ptr(), 1, x.as_mut_ptr())
                };
                (s, Some(false))
            }
            Op::NullArray(which) => {
                let vr = [vr("shaft.speed")];
                let s = match which {
                    0 => fmi2GetReal(fmu.c, std::ptr::null(), 1, [0.0].as_mut_ptr()),
                    1 => fmi2GetReal(fmu.c, vr.as_ptr(), 1, std::ptr::null_mut()),
                    2 => fmi2SetReal(fmu.c, vr.as_ptr(), 1, std::ptr::null()),
                    3 => fmi2SetBoolean(fmu.c, std::ptr::null(), 1, [1].as_ptr()),
                    4 => fmi2SetString(fmu.c, vr.as_ptr(), 1, std::ptr::null()),
                    _ => fmi2SetRealInputDerivatives(
                        fmu.c,
                        vr.as_ptr(),
                        1,
                        std::ptr::null(),
                        [1.0].as_ptr(),
                    ),
                };
                (s, Some(false))
            }
            Op::InputDerivative(vr, order, x) => {
                let s = fmi2SetRealInputDerivatives(
                    fmu.c,
                    [*vr].as_ptr(),
                    1,
                    [*order].as_ptr(),
                    [*x].as_ptr(),
                );
                let valid = variable(BaseType::Real, *vr)
                    .is_some_and(|v| v.causality == Causality::Input && settable(phase, v))
                    && *order >= 1
                    && x.is_finite();
                if valid && *order >= 2 && s != WARNING {
                    return Err(fail(format!(
                        "order {order} ignored without a warning: {s:?}"
                    )));
                }
                (s, Some(valid))
            }
            Op::Save => {
                let mut state: fmi2FMUstate = std::ptr::null_mut();
                let s = fmi2GetFMUstate(fmu.c, &mut state);
                if s == OK {
                    if m.saved.len() >= 4 {
                        let (mut old, _, _) = m.saved.remove(0);
                        if fmi2FreeFMUstate(fmu.c, &mut old) != OK {
                            return Err(fail("fmi2FreeFMUstate of a live state failed".into()));
                        }
                    }
                    m.saved.push((state, phase, m.time));
                }
                (s, Some(true))
            }
            Op::Restore(i) => match m.saved.get(*i).copied() {
                Some((state, saved_phase, time)) => {
                    let s = fmi2SetFMUstate(fmu.c, state);
                    if s == OK {
                        m.phase = saved_phase;
                        m.time = time;
                    }
                    (s, Some(true))
                }
                None => (fmi2SetFMUstate(fmu.c, std::ptr::null_mut()), Some(false)),
            },
            Op::FreeState(i) => {
                if *i < m.saved.len() {
                    let (mut state, _, _) = m.saved.remove(*i);
                    let s = fmi2FreeFMUstate(fmu.c, &mut state);
                    (s, Some(s == OK && state.is_null()))
                } else {
                    let mut none: fmi2FMUstate = std::ptr::null_mut();
                    (fmi2FreeFMUstate(fmu.c, &mut none), Some(true))
                }
            }
            Op::Serialize(i, corruption) => {
                let Some(&(state, _, _)) = m.saved.get(*i) else {
                    let mut size = 0usize;
                    return check(
                        fmu,
                        fmi2SerializedFMUstateSize(fmu.c, std::ptr::null_mut(), &mut size),
                        Some(false),
                        op,
                        phase,
                    );
                };
                let (s, mut bytes) = fmu.serialize(state);
                check(fmu, s, Some(true), op, phase)?;
                let intact = match *corruption {
                    Corruption::None => true,
                    Corruption::FlipBit(k) => {
                        let bit = k % (8 * bytes.len());
                        bytes[bit / 8] ^= 1 << (bit % 8);
                        false
                    }
                    Corruption::Truncate(k) => {
                        bytes.truncate(k % bytes.len());
                        false
                    }
                };
                let mut decoded: fmi2FMUstate = std::ptr::null_mut();
                let s = fmu.deserialize(&bytes, &mut decoded);
                if !decoded.is_null() {
                    fmi2FreeFMUstate(fmu.c, &mut decoded);
                }
                (s, Some(intact))
            }
            Op::DebugLogging(on) => (
                fmi2SetDebugLogging(fmu.c, *on as i32, 0, std::ptr::null()),
                Some(true),
            ),
            Op::Status(kind) => {
                let mut v = fmi2Status::fmi2OK;
                let s = fmi2GetStatus(fmu.c, fmi2StatusKind(*kind), &mut v);
                let ok_phase = matches!(phase, StepComplete | Terminated);
                (s, (!ok_phase).then_some(false))
            }
            Op::RealStatus(kind) => {
                let mut v = f64::NAN;
                let s = fmi2GetRealStatus(fmu.c, fmi2StatusKind(*kind), &mut v);
                if s == OK && !v.is_finite() {
                    return Err(fail("fmi2GetRealStatus OK with a non-finite time".into()));
                }
                let ok_phase = matches!(phase, StepComplete | Terminated);
                (s, (!ok_phase).then_some(false))
            }
            Op::Unsupported(which) => {
                let s = match which {
                    0 => fmi2CancelStep(fmu.c),
                    1 => fmi2GetDirectionalDerivative(
                        fmu.c,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        std::ptr::null_mut(),
                    ),
                    _ => fmi2GetRealOutputDerivatives(
                        fmu.c,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        std::ptr::null_mut(),
                    ),
                };
                (s, Some(false))
            }
        }
    };
    check(fmu, status, expect, op, phase)
}

fn check(
    fmu: &Fmu,
    status: fmi2Status,
    expect: Option<bool>,
    op: &Op,
    phase: Phase,
) -> Result<(), TestCaseError> {
    let log = fmu.take_log();
    if let Some((_, _, m)) = log.iter().find(|(_, _, m)| m.contains("panic")) {
        return Err(fail(format!("{op:?} in {phase:?} panicked: {m}")));
    }
    if ![OK, WARNING, DISCARD, ERROR].contains(&status) {
        return Err(fail(format!("{op:?} in {phase:?} returned {status:?}")));
    }
    if status == ERROR && !log.iter().any(|(s, _, m)| *s == ERROR && !m.is_empty()) {
        return Err(fail(format!(
            "{op:?} in {phase:?}: fmi2Error without a logged reason"
        )));
    }
    match expect {
        Some(true) if !(status == OK || status == WARNING) => Err(fail(format!(
            "{op:?} in {phase:?} should succeed, returned {status:?}: {log:?}"
        ))),
        Some(false) if status != ERROR => Err(fail(format!(
            "{op:?} in {phase:?} should be refused, returned {status:?}"
        ))),
        _ => Ok(()),
    }
}

/// Every sequence on a fresh instance; states are freed at the end.
fn run_sequence(ops: &[Op]) -> Result<(), TestCaseError> {
    let mut fmu = Fmu::new("fuzz");
    let mut m = Model {
        phase: Instantiated,
        time: 0.0,
        stop: None,
        saved: vec![],
    };
    let result = ops.iter().try_for_each(|op| apply(&mut fmu, &mut m, op));
    for (mut state, _, _) in m.saved.drain(..) {
        unsafe { fmi2FreeFMUstate(fmu.c, &mut state) };
    }
    result
}

/// Sequences of 1 to 20 random calls on a fresh instance, some after a legal initialization.
fn sequence() -> impl Strategy<Value = Vec<Op>> {
    // Initialising builds the simulator (the costly part of a sequence): one sequence in six
    // starts initialised, the others reach initialization by chance or not at all.
    let head = prop_oneof![
        5 => Just(vec![]),
        1 => Just(vec![
            Op::Setup { tolerance: None, start: 0.0, stop: None },
            Op::Enter,
            Op::Exit,
        ]),
    ];
    (head, proptest::collection::vec(op(), 1..21)).prop_map(|(mut h, t)| {
        h.extend(t);
        h
    })
}

fn runner(cases: u32, seed: u64) -> TestRunner {
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        max_shrink_iters: 200,
        ..Config::default()
    })
}

#[test]
fn random_call_sequences_never_crash_and_refuse_what_the_state_machine_forbids() {
    let start = std::time::Instant::now();
    let mut runner = runner(5000, 0x5452_464d_5546_5a31);
    let result = runner.run(&sequence(), |ops| run_sequence(&ops));
    eprintln!(
        "5000 fuzzed sequences in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// A legal run: speed and oil inputs, steps of mixed length, optional input derivatives.
#[derive(Debug, Clone)]
struct LegalRun {
    speed: f64,
    supply: f64,
    before: Vec<(f64, Option<f64>)>,
    after: Vec<f64>,
}

fn legal_run() -> impl Strategy<Value = LegalRun> {
    let step = prop_oneof![4 => 2e-5..2e-4f64, 1 => (-18.0..-6.0f64).prop_map(|e| 10f64.powf(e))];
    (
        4000.0..12000.0f64,
        330.0..400.0f64,
        proptest::collection::vec((step.clone(), proptest::option::of(-2e5..2e5f64)), 1..5),
        proptest::collection::vec(step, 1..4),
    )
        .prop_map(|(speed, supply, before, after)| LegalRun {
            speed,
            supply,
            before,
            after,
        })
}

fn continue_run(fmu: &mut Fmu, mut t: f64, steps: &[f64]) -> Result<Vec<u64>, TestCaseError> {
    let outputs = real_outputs();
    let mut bits = vec![];
    for &h in steps {
        let s = fmu.do_step(t, h);
        if s != OK && s != WARNING {
            return Err(fail(format!(
                "step at {t} of {h}: {s:?} {:?}",
                fmu.take_errors()
            )));
        }
        t += h;
        let (s, v) = fmu.get_real(&outputs);
        if s != OK {
            return Err(fail(format!("get after step: {s:?}")));
        }
        bits.extend(v.iter().map(|x| x.to_bits()));
    }
    Ok(bits)
}

fn restore_in_a_fresh_instance(run: &LegalRun) -> Result<(), TestCaseError> {
    let mut fmu = Fmu::new("original");
    let (speed, supply) = (vr("shaft.speed"), vr("oil.supply_temperature"));
    unsafe {
        fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(fmu.c);
    }
    prop_assert_eq!(fmu.set_real(&[speed, supply], &[run.speed, run.supply]), OK);
    prop_assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
    let mut t = 0.0;
    for &(h, slope) in &run.before {
        if let Some(du) = slope {
            let s = unsafe {
                fmi2SetRealInputDerivatives(fmu.c, [speed].as_ptr(), 1, [1].as_ptr(), [du].as_ptr())
            };
            prop_assert_eq!(s, OK);
        }
        continue_run(&mut fmu, t, &[h])?;
        t += h;
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    prop_assert_eq!(fmu.get_state(&mut state), OK);
    let (s, bytes) = fmu.serialize(state);
    prop_assert_eq!(s, OK);
    prop_assert_eq!(fmu.free_state(&mut state), OK);
    let first = continue_run(&mut fmu, t, &run.after)?;
    let mut fresh = Fmu::new("fresh");
    let mut decoded: fmi2FMUstate = std::ptr::null_mut();
    prop_assert_eq!(fresh.deserialize(&bytes, &mut decoded), OK);
    prop_assert_eq!(fresh.set_state(decoded), OK);
    prop_assert_eq!(fresh.free_state(&mut decoded), OK);
    let second = continue_run(&mut fresh, t, &run.after)?;
    prop_assert!(first == second, "the restored instance differs");
    Ok(())
}

#[test]
fn a_serialized_state_restored_in_a_fresh_instance_continues_bit_for_bit() {
    let mut runner = runner(60, 0x5452_464d_5553_5431);
    if let Err(e) = runner.run(&legal_run(), |run| restore_in_a_fresh_instance(&run)) {
        panic!("{e}");
    }
}
