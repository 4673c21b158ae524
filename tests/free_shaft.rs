//! Free-shaft mode of the simulator (the shaft speed from the spin torque balance
//! I_p dOmega/dt = T_turbine - T_compressor - T_bearings - T_rubs): the polar moment, the energy
//! balance of a spool-up, the friction run-down, and a free run driven by the torque a
//! prescribed run needs.

use turborotor::fe::Rotor;
use turborotor::model::reference_model;
use turborotor::transient::running::RunningOutputs;
use turborotor::transient::{
    FreeShaftLines, InputLine, InputLines, SimSettings, Simulator, MAX_SHAFT_SPEED,
};

fn line(value: f64, slope: f64) -> InputLine {
    InputLine {
        value,
        slope,
        min: -1e3,
        max: 1e3,
    }
}

fn held(value: f64) -> InputLine {
    InputLine {
        value,
        slope: 0.0,
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    }
}

fn free_lines(turbine: InputLine, compressor: InputLine) -> FreeShaftLines {
    FreeShaftLines {
        turbine_torque: turbine,
        compressor_torque: compressor,
        oil_supply_temperature: held(turborotor::transient::NOMINAL_SUPPLY_TEMPERATURE),
        viscosity_scale: held(1.0),
    }
}

fn simulator(speed: f64) -> Simulator {
    let mut sim = Simulator::new(&reference_model(), &SimSettings::default(), 0.0).unwrap();
    sim.set_shaft_speed(speed).unwrap();
    sim
}

/// The loss torque T_bearings + T_rubs at the simulator's state, from its outputs.
fn loss_torque(sim: &Simulator) -> f64 {
    let o = sim.outputs();
    o.bearings.iter().map(|b| b.friction_torque).sum::<f64>()
        + o.rubs.iter().map(|r| r.friction_torque).sum::<f64>()
}

fn advance_free(sim: &mut Simulator, t: f64, lines: &FreeShaftLines) {
    sim.advance_free_to(t, lines, &RunningOutputs::max_knot_interval, &mut |_, _| {})
        .unwrap();
}

#[test]
fn the_polar_moment_is_the_shafts_and_the_disks_in_full() {
    let model = reference_model();
    let rotor = Rotor::assemble(&model).unwrap();
    let mut want = 0.0;
    for s in &model.shaft {
        let j = std::f64::consts::PI * (s.outer_diameter.powi(4) - s.inner_diameter.powi(4)) / 32.0;
        want += s.material.density * j * s.length;
    }
    want += model.disks.iter().map(|d| d.polar_inertia).sum::<f64>();
    assert!((rotor.polar_moment - want).abs() < 1e-12 * want);
    // Independent of the gyroscopic factor.
    let mut scaled = model.clone();
    for d in &mut scaled.disks {
        d.gyroscopic_factor = 0.25;
    }
    let r2 = Rotor::assemble(&scaled).unwrap();
    assert_eq!(r2.polar_moment, rotor.polar_moment);
    let sim = simulator(1000.0);
    assert_eq!(sim.system().polar_moment(), rotor.polar_moment);
    println!("polar moment {:.6e} kg m^2", rotor.polar_moment);
}

/// A spool-up from 6,000 rad/s: turbine torque stepping up, compressor torque k Omega^2 fed back
/// from the last communication point (as a master does). Over the run,
/// integral (T_t - T_c) Omega dt - integral (T_bearings + T_rubs) Omega dt = Delta (I_p Omega^2 / 2)
/// within 0.5 % of the kinetic-energy change, every integral a trapezoid over the
/// communication points (0.2 ms, coarser than the simulator's pieces).
#[test]
fn energy_balance_of_a_spool_up() {
    let mut sim = simulator(6000.0);
    let ip = sim.system().polar_moment();
    let (h, steps) = (2e-4, 750);
    let k = 8e-9; // compressor torque coefficient [N m s^2]
    let turbine = |t: f64| if t < 0.01 { 0.3 } else { 1.0 };
    let mut w = sim.state().shaft_speed;
    let e0 = 0.5 * ip * w * w;
    let (mut drive_energy, mut loss_energy) = (0.0, 0.0);
    let mut p_loss = loss_torque(&sim) * w;
    for n in 0..steps {
        let t = n as f64 * h;
        let lines = free_lines(held(turbine(t)), held(k * w * w));
        let drive = lines.turbine_torque.value - lines.compressor_torque.value;
        advance_free(&mut sim, t + h, &lines);
        let w1 = sim.state().shaft_speed;
        // The drive torque is held over the step (the master's inputs).
        drive_energy += 0.5 * h * drive * (w + w1);
        let p_loss1 = loss_torque(&sim) * w1;
        loss_energy += 0.5 * h * (p_loss + p_loss1);
        p_loss = p_loss1;
        w = w1;
    }
    let de = 0.5 * ip * w * w - e0;
    let balance = drive_energy - loss_energy;
    let error = (balance - de) / de;
    println!(
        "speed 6000 -> {w:.1} rad/s; drive {drive_energy:.3} J, bearing and rub losses {loss_energy:.3} J, \
         kinetic energy change {de:.3} J; balance error {:.4} %",
        100.0 * error
    );
    assert!(w > 6500.0, "the shaft must spool up: {w}");
    assert!(
        error.abs() < 5e-3,
        "energy balance off by {:.3} %",
        100.0 * error
    );
}

/// No drive torque: the shaft runs down on its friction, and the speed lost equals the integral
/// of the loss torque over I_p (trapezoid over 0.2 ms communication points) within 0.5 %.
#[test]
fn friction_run_down_matches_the_integral_of_the_friction_torque() {
    let w0 = 9000.0;
    let mut sim = simulator(w0);
    let ip = sim.system().polar_moment();
    let h = 2e-4;
    let mut torque_integral = 0.0;
    let mut loss = loss_torque(&sim);
    let zero = free_lines(held(0.0), held(0.0));
    for n in 0..1000 {
        advance_free(&mut sim, (n + 1) as f64 * h, &zero);
        let l1 = loss_torque(&sim);
        torque_integral += 0.5 * h * (loss + l1);
        loss = l1;
    }
    let w1 = sim.state().shaft_speed;
    let lost = w0 - w1;
    let want = torque_integral / ip;
    let error = (lost - want) / want;
    println!(
        "run-down {w0} -> {w1:.2} rad/s in 0.2 s: lost {lost:.3} rad/s, integral of the friction torque / I_p {want:.3} rad/s, error {:.4} %",
        100.0 * error
    );
    assert!(lost > 10.0, "{lost}");
    assert!(error.abs() < 5e-3, "{:.3} %", 100.0 * error);
    // The acceleration output is the balance at the end.
    let a = sim.state().shaft.acceleration;
    assert!(
        (a + loss / ip).abs() < 1e-9 * a.abs(),
        "{a} vs {}",
        -loss / ip
    );
}

/// A prescribed speed ramp 6,000 -> 9,000 rad/s over 0.1 s; the turbine torque it needs at each
/// 0.1 ms communication point is I_p rate + T_bearings + T_rubs there. A free run fed with that
/// torque (linear between the points) follows the prescribed speed within 0.1 %.
#[test]
fn a_free_run_fed_the_needed_torque_reproduces_the_prescribed_speed() {
    let (w0, w1, duration, h): (f64, f64, f64, f64) = (6000.0, 9000.0, 0.1, 1e-4);
    let rate = (w1 - w0) / duration;
    let steps = (duration / h).round() as usize;
    let mut prescribed = simulator(w0);
    let ip = prescribed.system().polar_moment();
    let mut needed = vec![ip * rate + loss_torque(&prescribed)];
    let mut speeds = vec![w0];
    for n in 0..steps {
        let t = n as f64 * h;
        let lines = InputLines {
            shaft_speed: InputLine {
                value: w0 + rate * t,
                slope: rate,
                min: 0.0,
                max: MAX_SHAFT_SPEED,
            },
            oil_supply_temperature: held(turborotor::transient::NOMINAL_SUPPLY_TEMPERATURE),
            viscosity_scale: held(1.0),
        };
        prescribed
            .advance_inputs_to(
                t + h,
                &lines,
                &RunningOutputs::max_knot_interval,
                &mut |_, _| {},
            )
            .unwrap();
        assert!((prescribed.state().shaft.acceleration - rate).abs() < 1e-9 * rate);
        needed.push(ip * rate + loss_torque(&prescribed));
        speeds.push(prescribed.state().shaft_speed);
    }
    let mut free = simulator(w0);
    let mut worst: f64 = 0.0;
    for n in 0..steps {
        let t = n as f64 * h;
        let slope = (needed[n + 1] - needed[n]) / h;
        advance_free(
            &mut free,
            t + h,
            &free_lines(line(needed[n], slope), held(0.0)),
        );
        let e = (free.state().shaft_speed - speeds[n + 1]) / speeds[n + 1];
        worst = worst.max(e.abs());
    }
    println!(
        "prescribed {w0} -> {w1} rad/s in {duration} s; needed torque {:.4} .. {:.4} N m; free run's largest speed deviation {:.5} %",
        needed[0],
        needed[steps],
        100.0 * worst
    );
    assert!(worst < 1e-3, "{:.4} %", 100.0 * worst);
}

#[test]
fn bad_torques_and_a_speed_leaving_the_range_are_errors() {
    let mut sim = simulator(3000.0);
    let nan = free_lines(held(f64::NAN), held(0.0));
    let e = sim
        .advance_free_to(
            1e-3,
            &nan,
            &RunningOutputs::max_knot_interval,
            &mut |_, _| {},
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("turbine torque") && e.contains("NaN"), "{e}");
    assert_eq!(sim.time(), 0.0);
    // A large braking torque stops the shaft: an error naming the speed, never NaN.
    let brake = free_lines(held(0.0), held(50.0));
    let e = sim
        .advance_free_to(
            0.01,
            &brake,
            &RunningOutputs::max_knot_interval,
            &mut |_, _| {},
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("outside the valid range"), "{e}");
    assert!(sim.state().shaft_speed > 0.0);
    assert!(sim.state().y.iter().all(|v| v.is_finite()));
}
