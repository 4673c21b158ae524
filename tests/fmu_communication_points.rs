//! Communication points as real masters produce them: accumulated `t += h` that drifts from the
//! FMU's time by rounding, steps far below the integrator's resolution (down to the smallest
//! positive double), and a genuinely wrong point, which is refused naming both times.

mod fmu_harness;

use fmu_harness::*;

/// The reproduction of the accumulating importer: 100 x doStep(t, 1e-4); t += 1e-4, then
/// doStep(t, 0.01 - t), whose step is about 5e-18 s.
#[test]
fn an_accumulating_master_reaches_its_stop_time() {
    let mut fmu = Fmu::new("accumulating");
    assert_eq!(fmu.init(Some(0.01)), OK);
    let mut t = 0.0f64;
    for _ in 0..100 {
        assert_eq!(fmu.do_step(t, 1e-4), OK, "{:?}", fmu.take_errors());
        t += 1e-4;
    }
    let last = 0.01 - t;
    assert!(
        last > 0.0 && last < 1e-16,
        "the drift this test is about: {last:e}"
    );
    assert_eq!(fmu.do_step(t, last), OK, "{:?}", fmu.take_errors());
    let (s, time) = fmu.get_real(&[vr("time")]);
    assert_eq!((s, time[0]), (OK, t + last));
    let (s, values) = fmu.get_real(&real_outputs());
    assert_eq!(s, OK);
    assert!(values.iter().all(|v| v.is_finite()));
    assert_eq!(fmu.terminate(), OK);
}

#[test]
fn the_smallest_positive_step_advances_time_exactly_without_integrating() {
    let tiny = f64::from_bits(1); // 4.9e-324 s
    let mut fmu = Fmu::new("tiny");
    assert_eq!(fmu.init(None), OK);
    assert_eq!(fmu.do_step(0.0, tiny), OK, "{:?}", fmu.take_errors());
    assert_eq!(fmu.get_real(&[vr("time")]).1[0], tiny);
    assert_eq!(fmu.do_step(tiny, 1e-4), OK);
    let t = tiny + 1e-4;
    let before = fmu.get_real(&real_outputs()).1;
    for h in [tiny, 1e-300, 1e-18, 1e-13] {
        let (_, now) = fmu.get_real(&[vr("time")]);
        assert_eq!(
            fmu.do_step(now[0], h),
            OK,
            "h = {h:e}: {:?}",
            fmu.take_errors()
        );
        assert_eq!(fmu.get_real(&[vr("time")]).1[0], now[0] + h);
    }
    // Held: the outputs are those of the last integrated time.
    assert_eq!(fmu.get_real(&real_outputs()).1, before);
    let (_, now) = fmu.get_real(&[vr("time")]);
    assert!(now[0] - t < 2e-13);
    assert_eq!(fmu.do_step(now[0], 1e-4), OK);
    assert_ne!(fmu.get_real(&real_outputs()).1, before);
}

#[test]
fn points_off_by_rounding_are_snapped_and_wrong_ones_refused_naming_both_times() {
    let mut fmu = Fmu::new("snap");
    assert_eq!(fmu.init(None), OK);
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(fmu.do_step(t, 1e-4), OK);
        t += 1e-4;
    }
    let time = fmu.get_real(&[vr("time")]).1[0];
    // A few ulps and a relative 3e-12 off: the master's time is adopted.
    let ulps = f64::from_bits(time.to_bits() + 3);
    assert_eq!(fmu.do_step(ulps, 1e-4), OK, "{:?}", fmu.take_errors());
    assert_eq!(fmu.get_real(&[vr("time")]).1[0], ulps + 1e-4);
    let now = ulps + 1e-4;
    let relative = now * (1.0 - 3e-12);
    assert_eq!(fmu.do_step(relative, 1e-4), OK, "{:?}", fmu.take_errors());
    assert_eq!(fmu.get_real(&[vr("time")]).1[0], relative + 1e-4);
    // 1e-9 s off is not rounding.
    let now = relative + 1e-4;
    let wrong = now + 1e-9;
    assert_eq!(fmu.do_step(wrong, 1e-4), ERROR);
    let errors = fmu.take_errors();
    assert!(
        errors
            .iter()
            .any(|m| m.contains("currentCommunicationPoint")
                && m.contains(&format!("{wrong}"))
                && m.contains(&format!("{now}"))),
        "{errors:?}"
    );
    // The refused call changed nothing: the right point still steps.
    assert_eq!(fmu.do_step(now, 1e-4), OK);
}

/// splitmix64: a seeded, reproducible stream.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Step sizes log-uniform in [1e-18, 1e-2] s, `n` of them.
fn steps(seed: u64, n: usize) -> Vec<f64> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| 10f64.powf(-18.0 + 16.0 * rng.uniform()))
        .collect()
}

/// Correctly rounded prefix sums (Neumaier's compensated summation).
fn exact_points(h: &[f64]) -> Vec<f64> {
    let (mut sum, mut c) = (0.0f64, 0.0f64);
    let mut points = vec![0.0];
    for &x in h {
        let t = sum + x;
        c += if sum.abs() >= x.abs() {
            (sum - t) + x
        } else {
            (x - t) + sum
        };
        sum = t;
        points.push(sum + c);
    }
    points
}

/// Run the points `t_k` with steps `h_k`; the outputs at the end.
fn run_points(points: &[f64], h: &[f64]) -> Vec<f64> {
    let mut fmu = Fmu::new("random");
    assert_eq!(fmu.init(None), OK);
    for (&t, &h) in points.iter().zip(h) {
        assert_eq!(
            fmu.do_step(t, h),
            OK,
            "t = {t:e}, h = {h:e}: {:?}",
            fmu.take_errors()
        );
    }
    let (s, v) = fmu.get_real(&real_outputs());
    assert_eq!(s, OK);
    v
}

#[test]
fn random_accumulated_steps_match_an_exact_time_run_within_rounding() {
    let mut worst = 0.0f64;
    for seed in 1..=6u64 {
        let h = steps(seed, 60);
        // The accumulating master.
        let mut accumulated = vec![];
        let mut t = 0.0;
        for &x in &h {
            accumulated.push(t);
            t += x;
        }
        let a = run_points(&accumulated, &h);
        // The exact master: correctly rounded points, steps between them (zero ones skipped).
        let p = exact_points(&h);
        let (mut points, mut hs) = (vec![], vec![]);
        for w in p.windows(2) {
            if w[1] > w[0] {
                points.push(w[0]);
                hs.push(w[1] - w[0]);
            }
        }
        let b = run_points(&points, &hs);
        for (x, y) in a.iter().zip(&b) {
            let scale = x.abs().max(y.abs());
            let d = (x - y).abs();
            if scale > 0.0 {
                worst = worst.max(d / scale);
            }
            assert!(d <= 1e-9 * scale + 1e-18, "seed {seed}: {x:e} vs {y:e}");
        }
    }
    eprintln!("largest relative difference accumulated vs exact points: {worst:e}");
}
