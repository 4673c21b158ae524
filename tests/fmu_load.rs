//! Load: 1,000 instantiate / initialise / step / free cycles leave resident memory flat (growth
//! under 2 MB after a warm-up), and two instances stepping in two threads at once give exactly
//! their solo runs.

mod fmu_harness;

use fmu_harness::*;

/// Resident set size of this process [bytes] (Linux /proc).
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: usize = statm
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .expect("resident pages");
    pages * 4096
}

fn cycle(speed: f64) {
    let mut fmu = Fmu::new("cycle");
    unsafe {
        use turborotor::fmi::exports::*;
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
    }
    assert_eq!(fmu.set_real(&[vr("shaft.speed")], &[speed]), OK);
    assert_eq!(
        unsafe { turborotor::fmi::exports::fmi2ExitInitializationMode(fmu.c) },
        OK
    );
    assert_eq!(fmu.do_step(0.0, 1e-4), OK);
    let (s, v) = fmu.get_real(&real_outputs());
    assert_eq!(s, OK);
    assert!(v.iter().all(|x| x.is_finite()));
    assert_eq!(fmu.terminate(), OK);
}

#[test]
fn a_thousand_instantiate_step_free_cycles_keep_resident_memory_flat() {
    for k in 0..50 {
        cycle(8000.0 + k as f64);
    }
    let before = resident_bytes();
    let start = std::time::Instant::now();
    for k in 0..1000 {
        cycle(8000.0 + k as f64);
    }
    let after = resident_bytes();
    let grown = after as f64 - before as f64;
    eprintln!(
        "1000 cycles in {:.1} s: resident {:.1} MB -> {:.1} MB (growth {:.3} MB)",
        start.elapsed().as_secs_f64(),
        before as f64 / 1e6,
        after as f64 / 1e6,
        grown / 1e6
    );
    assert!(grown < 2e6, "resident memory grew by {grown} bytes");
}

/// `n` steps of `h` at shaft speed `speed` with an oil ramp; the bits of every output after each.
fn run(speed: f64, supply_slope: f64, n: usize) -> Vec<u64> {
    let mut fmu = Fmu::new("thread");
    unsafe {
        use turborotor::fmi::exports::*;
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
    }
    assert_eq!(fmu.set_real(&[vr("shaft.speed")], &[speed]), OK);
    unsafe {
        use turborotor::fmi::exports::*;
        assert_eq!(fmi2ExitInitializationMode(fmu.c), OK);
        let supply = [vr("oil.supply_temperature")];
        assert_eq!(
            fmi2SetRealInputDerivatives(
                fmu.c,
                supply.as_ptr(),
                1,
                [1].as_ptr(),
                [supply_slope].as_ptr()
            ),
            OK
        );
    }
    let outputs = real_outputs();
    let h = 2e-4;
    let mut bits = vec![];
    for k in 0..n {
        assert_eq!(fmu.do_step(k as f64 * h, h), OK);
        bits.extend(fmu.get_real(&outputs).1.iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn two_instances_in_two_threads_equal_their_solo_runs_bit_for_bit() {
    let n = 100;
    let solo = [run(9000.0, 200.0, n), run(12000.0, -100.0, n)];
    let a = std::thread::spawn(move || run(9000.0, 200.0, n));
    let b = std::thread::spawn(move || run(12000.0, -100.0, n));
    let together = [a.join().unwrap(), b.join().unwrap()];
    assert_ne!(solo[0], solo[1]);
    assert!(
        solo[0] == together[0],
        "instance 1 differs when run beside instance 2"
    );
    assert!(
        solo[1] == together[1],
        "instance 2 differs when run beside instance 1"
    );
}
