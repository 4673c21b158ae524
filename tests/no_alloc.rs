//! Steady stepping allocates nothing: a counting global allocator wraps the system allocator, and
//! after a warm-up the simulator (every solver) and the FMU instance (`do_step` plus output reads,
//! the path `fmi2DoStep`/`fmi2GetReal` take) are driven for many communication steps with the
//! counter watched. The FMU part runs past one full trailing window, so the running outputs
//! (p-p, orbit diameters, whirl estimates) are fed and estimated inside the counted steps, and
//! changes the oil inputs (film viscosities reset in place) while counting, then ramps them with
//! input derivatives; last, FMU steps ramp the shaft speed with its input derivative.

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use turborotor::fmi::instance::Instance;
use turborotor::fmi::logging::Logger;
use turborotor::fmi::variables::{self, BaseType, Causality, Setting, VARIABLES};
use turborotor::model::{reference_model, BearingKind, RingSpeed};
use turborotor::transient::{SimSettings, Simulator, SolverKind};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` (the test harness runs other tests on other threads: this binary has
/// a single test so the count is ours).
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    f();
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

/// An initialised FMU instance on the default model (resources directory, default parameters)
/// and the value references of all its Real outputs.
fn fmu_instance(name: &str) -> (Instance, Vec<u32>) {
    fmu_instance_with(name, |_| {})
}

/// As `fmu_instance`, with `configure` run in initialization mode (parameters, start inputs).
fn fmu_instance_with(name: &str, configure: impl FnOnce(&mut Instance)) -> (Instance, Vec<u32>) {
    let resources = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources");
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        CString::new(name).unwrap(),
        false,
    );
    let mut fmu = Instance::new(logger, Ok(resources)).unwrap();
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    configure(&mut fmu);
    fmu.exit_initialization_mode().unwrap();
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type == BaseType::Real)
        .map(|v| v.value_reference)
        .collect();
    (fmu, outputs)
}

#[test]
fn steady_stepping_allocates_nothing() {
    // The counter sees allocations at all (else the test below would be vacuous).
    let probe = allocations_in(|| drop(std::hint::black_box(vec![1u8; 64])));
    assert!(probe >= 1, "the counting allocator is not installed");
    let comm = 5e-5;
    // Simulator level, every solver, dynamic and quasi-static rings, torque-balance ring spin.
    let mut model = reference_model();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
        }
    }
    let cases = [
        SimSettings::default(),
        SimSettings::fixed_cost(),
        SimSettings {
            solver: SolverKind::Rosenbrock4,
            ..SimSettings::default()
        },
        SimSettings {
            solver: SolverKind::Explicit,
            relative_tolerance: 1e-6,
            ..SimSettings::default()
        },
        SimSettings {
            quasi_static_ring: true,
            ..SimSettings::default()
        },
    ];
    for settings in &cases {
        let mut sim = Simulator::new(&model, settings, 0.0).unwrap();
        sim.set_shaft_speed(10_000.0).unwrap();
        for k in 1..=40 {
            sim.advance_to(k as f64 * comm).unwrap();
        }
        let mut sum = 0.0;
        let n = allocations_in(|| {
            for k in 41..=100 {
                sim.advance_to(k as f64 * comm).unwrap();
                sum += sim.outputs().probes[0].x + sim.outputs().total_friction_power;
            }
        });
        assert!(sum.is_finite());
        assert_eq!(n, 0, "{settings:?}: {n} allocations in 60 steps");
    }

    // FMU instance: the default model from the resources directory, default parameters.
    let (mut fmu, outputs) = fmu_instance("no_alloc");
    let mut values = vec![0.0; outputs.len()];
    let vr = |setting: Setting| variables::setting_variable(setting).value_reference;
    let oil_inputs = [
        vr(Setting::OilSupplyTemperature),
        vr(Setting::ViscosityScale),
    ];
    let mut t = 0.0;
    for _ in 0..40 {
        fmu.do_step(t, comm).unwrap();
        t += comm;
        fmu.get_real(&outputs, &mut values).unwrap();
    }
    // 0.02 s default window: 600 steps of 50 us fill it and take several whirl estimates; a
    // 1 ms step (20 landing points) and oil input changes run in the counted stretch too.
    let mut steps = 0;
    let n = allocations_in(|| {
        for k in 0..600 {
            if k == 300 {
                fmu.set_real(&oil_inputs[..1], &[380.0]).unwrap();
            }
            if k == 400 {
                fmu.set_real(&oil_inputs[1..], &[1.3]).unwrap();
            }
            let h = if k == 500 { 1e-3 } else { comm };
            fmu.do_step(t, h).unwrap();
            t += h;
            steps += 1;
            fmu.get_real(&outputs, &mut values).unwrap();
        }
    });
    assert!(values.iter().all(|v| v.is_finite()));
    assert_eq!(steps, 600);
    assert_eq!(
        n, 0,
        "FMU: {n} allocations in 600 doStep + getReal calls (with oil input changes)"
    );
    // Input derivatives (fmi2SetRealInputDerivatives) of the oil inputs: the film viscosities
    // move piecewise over the landing points of every step; derivatives are set, changed and
    // cleared while counting (a zero speed derivative included), through a 1 ms step. Speed
    // ramps follow in `ramping_fmu_steps_allocate_nothing`.
    let speed = vr(Setting::ShaftSpeed);
    let ramp_inputs = [speed, oil_inputs[0], oil_inputs[1]];
    fmu.set_real_input_derivatives(&ramp_inputs, &[1, 1, 1], &[0.0, 50.0, -1.0])
        .unwrap();
    for _ in 0..20 {
        fmu.do_step(t, comm).unwrap();
        t += comm;
    }
    let mut ramp_steps = 0;
    let oil_before = fmu.state.oil_supply_temperature;
    let ramp_allocations = allocations_in(|| {
        for k in 0..200 {
            if k == 50 {
                fmu.set_real_input_derivatives(&ramp_inputs[1..2], &[1], &[-80.0])
                    .unwrap();
            }
            if k == 100 {
                fmu.set_real(&ramp_inputs[1..2], &[375.0]).unwrap();
            }
            if k == 150 {
                fmu.set_real_input_derivatives(&ramp_inputs, &[1, 1, 1], &[0.0, 0.0, 2.0])
                    .unwrap();
            }
            let h = if k == 120 { 1e-3 } else { comm };
            fmu.do_step(t, h).unwrap();
            t += h;
            ramp_steps += 1;
            fmu.get_real(&outputs, &mut values).unwrap();
        }
    });
    assert_eq!(ramp_steps, 200);
    assert!(values.iter().all(|v| v.is_finite()));
    assert_ne!(
        fmu.state.oil_supply_temperature, oil_before,
        "the oil input ramped"
    );
    assert_eq!(
        ramp_allocations, 0,
        "FMU: {ramp_allocations} allocations in 200 doStep + getReal calls with oil input derivatives"
    );
    // The running outputs were live: the p-p of probe 1 x is positive and the window full.
    let pp = variables::VARIABLES
        .iter()
        .find(|v| v.name == "probe[1].pp_x")
        .unwrap()
        .value_reference;
    let mut x = [0.0];
    fmu.get_real(&[pp], &mut x).unwrap();
    assert!(x[0] > 0.0, "p-p {}", x[0]);

    ramping_fmu_steps_allocate_nothing();
    free_shaft_fmu_steps_allocate_nothing();
}

/// FMU steps with a shaft speed derivative: every landing point is a `Simulator::advance_ramp_to`
/// ending in a speed change (error scales refreshed in place). Called from the single test above,
/// so that no other test thread counts with it.
fn ramping_fmu_steps_allocate_nothing() {
    let (mut fmu, outputs) = fmu_instance("ramp");
    let mut values = vec![0.0; outputs.len()];
    let speed = variables::setting_variable(Setting::ShaftSpeed).value_reference;
    let comm = 5e-5;
    let mut t = 0.0;
    fmu.set_real_input_derivatives(&[speed], &[1], &[2.0e4])
        .unwrap();
    for _ in 0..40 {
        fmu.do_step(t, comm).unwrap();
        t += comm;
    }
    let speed_before = fmu.state.shaft_speed;
    let n = allocations_in(|| {
        for k in 0..200 {
            if k == 50 {
                fmu.set_real_input_derivatives(&[speed], &[1], &[-3.0e4])
                    .unwrap();
            }
            if k == 100 {
                fmu.set_real(&[speed], &[11_000.0]).unwrap();
            }
            let h = if k == 120 { 1e-3 } else { comm };
            fmu.do_step(t, h).unwrap();
            t += h;
            fmu.get_real(&outputs, &mut values).unwrap();
        }
    });
    assert!(values.iter().all(|v| v.is_finite()));
    assert_ne!(fmu.state.shaft_speed, speed_before, "the speed ramped");
    assert_eq!(
        n, 0,
        "FMU: {n} allocations in 200 ramping doStep + getReal calls"
    );
}

/// FMU steps in free-shaft mode: the speed from the torque balance, torques set between steps and
/// ramped with a derivative. Called from the single test above.
fn free_shaft_fmu_steps_allocate_nothing() {
    let vr = |setting: Setting| variables::setting_variable(setting).value_reference;
    let (mut fmu, outputs) = fmu_instance_with("free", |fmu| {
        fmu.set_boolean(&[vr(Setting::FreeShaft)], &[true]).unwrap();
        fmu.set_real(&[vr(Setting::TurbineTorque)], &[0.4]).unwrap();
    });
    let mut values = vec![0.0; outputs.len()];
    let comm = 1e-4;
    let mut t = 0.0;
    for _ in 0..40 {
        fmu.do_step(t, comm).unwrap();
        t += comm;
    }
    let (turbine, compressor) = (vr(Setting::TurbineTorque), vr(Setting::CompressorTorque));
    let speed = variables::VARIABLES
        .iter()
        .find(|v| v.name == "shaft.running_speed")
        .unwrap()
        .value_reference;
    let mut before = [0.0];
    fmu.get_real(&[speed], &mut before).unwrap();
    let n = allocations_in(|| {
        for k in 0..200 {
            if k == 50 {
                fmu.set_real_input_derivatives(&[turbine], &[1], &[20.0])
                    .unwrap();
            }
            if k % 10 == 0 {
                fmu.set_real(&[compressor], &[1e-3 * k as f64]).unwrap();
            }
            fmu.do_step(t, comm).unwrap();
            t += comm;
            fmu.get_real(&outputs, &mut values).unwrap();
        }
    });
    let mut after = [0.0];
    fmu.get_real(&[speed], &mut after).unwrap();
    assert!(values.iter().all(|v| v.is_finite()));
    assert!(
        after[0] > before[0],
        "the shaft spooled up: {before:?} -> {after:?}"
    );
    assert_eq!(
        n, 0,
        "FMU: {n} allocations in 200 free-shaft doStep + getReal calls"
    );
}
