//! The Alford cross-coupling against speed, k = k_ref |Omega / Omega_ref|^n: the law itself, the
//! static equilibrium it leaves (the journal loads of statics at low speed, the constant
//! coupling's results at the reference speed), the switch that keeps it off the static offset,
//! and the transient model's right-hand side under a speed ramp against a constant coupling of
//! the same stiffness.

use std::f64::consts::PI;

use turborotor::analysis::{static_equilibrium, EquilibriumOptions, RotorEquilibrium};
use turborotor::fe::Rotor;
use turborotor::model::*;
use turborotor::ode::integrator::OdeSystem;
use turborotor::system::{RotorBearingSystem, SystemOptions};

const RPM: f64 = PI / 30.0;
const G: f64 = 9.80665;

/// Weight of the rotor (shaft and wheels; the rings are carried by the outer films) [N].
fn rotor_weight(rotor: &Rotor) -> f64 {
    let n = rotor.n_stations();
    G * (0..n)
        .map(|s| {
            (0..n)
                .map(|t| rotor.mass[(4 * s + 1, 4 * t + 1)])
                .sum::<f64>()
        })
        .sum::<f64>()
}

fn equilibrium(model: &RotorModel, rpm: f64) -> (Rotor, RotorEquilibrium) {
    let rotor = Rotor::assemble(model).unwrap();
    let eq = static_equilibrium(&rotor, model, rpm * RPM, &EquilibriumOptions::default()).unwrap();
    (rotor, eq)
}

/// Sum of the journal loads (x, y) [N].
fn load_sum(eq: &RotorEquilibrium) -> [f64; 2] {
    let mut s = [0.0; 2];
    for b in &eq.bearings {
        s[0] += b.load[0];
        s[1] += b.load[1];
    }
    s
}

fn with_constant_alford(mut model: RotorModel) -> RotorModel {
    for a in &mut model.alford {
        a.law = AlfordLaw::constant(a.law.k);
    }
    model
}

fn without_alford(mut model: RotorModel) -> RotorModel {
    model.alford.clear();
    model
}

#[test]
fn the_reference_turbo_scales_its_coupling_with_speed_squared() {
    let model = reference_model();
    assert_eq!(model.alford.len(), 2);
    let k_ref = 100.0 * 4.4482216152605 / 0.0254;
    for a in &model.alford {
        let law = a.law;
        assert!((law.k - k_ref).abs() < 1e-9 * k_ref, "k_ref {}", law.k);
        assert_eq!(law.exponent, 2.0);
        assert!((law.reference_speed.unwrap() - 100_000.0 * RPM).abs() < 1e-9);
        assert!(a.acts_on_static_offset);
        assert!((law.stiffness(100_000.0 * RPM) - law.k).abs() < 1e-12 * law.k);
        assert!((law.stiffness(50_000.0 * RPM) - law.k / 4.0).abs() < 1e-12 * law.k);
        assert!((law.stiffness(-200_000.0 * RPM) - 4.0 * law.k).abs() < 1e-12 * law.k);
        assert_eq!(law.stiffness(0.0), 0.0);
    }
    let constant = AlfordLaw::constant(3.0e4);
    assert_eq!(constant.stiffness(0.0), 3.0e4);
    assert_eq!(constant.stiffness(1.0e4), 3.0e4);
    let cubic = AlfordLaw {
        k: 1.0e4,
        reference_speed: Some(1000.0),
        exponent: 3.0,
    };
    assert!((cubic.stiffness(500.0) - 1.25e3).abs() < 1e-9);
}

/// The model file with the reference turbo's first `[[alford]]` entry edited.
fn model_with_alford(entry: &str) -> Result<RotorModel, ModelError> {
    let text = REFERENCE_TURBO_TOML.replacen(
        "[[alford]]\nz = \"1.17 in\"\nk = \"100 lbf/in\"\nreference_speed = \"100000 rpm\"\n",
        &format!("[[alford]]\nz = \"1.17 in\"\nk = \"100 lbf/in\"\n{entry}"),
        1,
    );
    assert_ne!(text, REFERENCE_TURBO_TOML, "the reference's entry moved");
    parse_model_str(&text, ModelFormat::Toml, "edited.toml")
}

#[test]
fn model_files_give_the_law_and_reject_bad_values_by_name() {
    let m = model_with_alford("").unwrap();
    assert_eq!(m.alford[0].law.reference_speed, None);
    assert_eq!(m.alford[0].law.stiffness(0.0), m.alford[0].law.k);
    let m = model_with_alford(
        "reference_speed = \"1000 rad/s\"\nexponent = 1.5\nacts_on_static_offset = false\n",
    )
    .unwrap();
    let a = &m.alford[0];
    assert_eq!(a.law.reference_speed, Some(1000.0));
    assert_eq!(a.law.exponent, 1.5);
    assert!(!a.acts_on_static_offset);
    for (entry, field, says) in [
        (
            "exponent = 2\n",
            "alford[1].exponent",
            "needs a reference_speed",
        ),
        (
            "reference_speed = \"-5 rpm\"\n",
            "alford[1].reference_speed",
            "-5 rpm",
        ),
        (
            "reference_speed = \"100000 rpm\"\nexponent = 7\n",
            "alford[1].exponent",
            "[0, 4]",
        ),
        (
            "reference_speed = \"100000 m\"\n",
            "alford[1].reference_speed",
            "rotational speed",
        ),
        (
            "acts_on_static_offset = \"no\"\n",
            "alford[1].acts_on_static_offset",
            "true or false",
        ),
        ("reference = \"1 rpm\"\n", "alford[1]", "reference"),
    ] {
        let e = model_with_alford(entry).expect_err(entry).to_string();
        assert!(e.contains(field) && e.contains(says), "{entry}: {e}");
    }
}

#[test]
fn at_2000_rpm_the_journal_loads_are_those_of_statics_and_carry_the_weight() {
    let model = reference_model();
    let (rotor, eq) = equilibrium(&model, 2000.0);
    let weight = rotor_weight(&rotor);
    let [sx, sy] = load_sum(&eq);
    // The films carry the weight (the load on the rotor is -weight along y).
    assert!(
        (sy + weight).abs() < 1e-3 * weight,
        "sum {sy} N, weight {weight} N"
    );
    assert!(sx.abs() < 1e-3 * weight, "sideways {sx} N");
    let (_, statics) = equilibrium(&without_alford(model.clone()), 2000.0);
    for (b, s) in eq.bearings.iter().zip(&statics.bearings) {
        let (l, ls) = (b.load[0].hypot(b.load[1]), s.load[0].hypot(s.load[1]));
        assert!((l - ls).abs() < 1e-3 * ls, "{}: {l} vs {ls} N", b.name);
    }
    // The constant coupling of the same k_ref lifts the rotor by a fifth of its weight: the
    // comparison above would see it.
    let (_, lifted) = equilibrium(&with_constant_alford(model), 2000.0);
    let [_, ly] = load_sum(&lifted);
    assert!(
        (ly + weight).abs() > 0.1 * weight,
        "constant coupling: {ly} N"
    );
}

#[test]
fn at_the_reference_speed_the_equilibrium_is_the_constant_couplings() {
    let model = reference_model();
    let (_, scaled) = equilibrium(&model, 100_000.0);
    let (_, constant) = equilibrium(&with_constant_alford(model), 100_000.0);
    for (a, b) in scaled.displacement.iter().zip(&constant.displacement) {
        assert!((a - b).abs() < 1e-12 * 25e-6, "{a} vs {b}");
    }
    for (a, b) in scaled.bearings.iter().zip(&constant.bearings) {
        for i in 0..2 {
            assert!(
                (a.load[i] - b.load[i]).abs() < 1e-9,
                "{}: {:?} vs {:?}",
                a.name,
                a.load,
                b.load
            );
        }
    }
}

#[test]
fn a_coupling_off_the_static_offset_leaves_the_loads_of_statics() {
    let mut model = with_constant_alford(reference_model());
    for a in &mut model.alford {
        a.acts_on_static_offset = false;
    }
    let (rotor, eq) = equilibrium(&model, 100_000.0);
    let (_, statics) = equilibrium(&without_alford(model.clone()), 100_000.0);
    let weight = rotor_weight(&rotor);
    for (a, b) in eq.bearings.iter().zip(&statics.bearings) {
        for i in 0..2 {
            assert!((a.load[i] - b.load[i]).abs() < 1e-9 * weight);
        }
    }
    // Started from that equilibrium, the balanced transient model is at rest there: the
    // coupling acts on the motion about it only.
    model.unbalances.clear();
    let mut sys = RotorBearingSystem::new(
        &model,
        &SystemOptions {
            modes: None,
            ..SystemOptions::default()
        },
    )
    .unwrap();
    sys.set_speed(100_000.0 * RPM, 0.0, 0.0);
    let rings: Vec<_> = eq.bearings.iter().map(|b| b.ring).collect();
    let spins: Vec<_> = eq.bearings.iter().map(|b| b.ring_speed).collect();
    let y = sys.state_at_rest(&eq.displacement, &rings, &spins).unwrap();
    let n = sys.reduced_dofs();
    let mut f = vec![0.0; sys.state_len()];
    let worst = |sys: &mut RotorBearingSystem, f: &mut Vec<f64>| {
        sys.rhs(0.0, &y, f).unwrap();
        f[n..2 * n].iter().fold(0.0_f64, |m, a| m.max(a.abs()))
    };
    let before = worst(&mut sys, &mut f);
    sys.set_alford_reference(&eq.displacement).unwrap();
    let after = worst(&mut sys, &mut f);
    // Accelerations relative to g: the coupling on the whole offset pushes the rotor, about
    // the offset it does not.
    assert!(
        before > 1e-3 * G,
        "about the bearing centres: {before} m/s^2"
    );
    assert!(after < 1e-6 * G, "about the equilibrium: {after} m/s^2");
}

#[test]
fn during_a_ramp_the_right_hand_side_and_jacobian_use_the_coupling_at_the_current_speed() {
    let model = reference_model();
    let opts = SystemOptions::default();
    let mut scaled = RotorBearingSystem::new(&model, &opts).unwrap();
    // A ramp from 40,000 rpm at 2e5 rpm/s, looked at 0.1 s later (60,000 rpm).
    let (w0, wd, t) = (40_000.0 * RPM, 2.0e5 * RPM, 0.1);
    let w = w0 + wd * t;
    scaled.set_speed(w0, wd, 0.0);
    let mut constant_model = with_constant_alford(model.clone());
    for a in &mut constant_model.alford {
        a.law.k *= (w / (100_000.0 * RPM)).powi(2);
    }
    let mut constant = RotorBearingSystem::new(&constant_model, &opts).unwrap();
    constant.set_speed(w0, wd, 0.0);
    // A displaced, moving state.
    let mut y = scaled.initial_state();
    let n = scaled.reduced_dofs();
    for (i, v) in y.iter_mut().enumerate().take(2 * n) {
        *v = 2e-6 * ((i as f64) * 0.7).sin() * if i < n { 1.0 } else { 300.0 };
    }
    let dim = scaled.state_len();
    let (mut fa, mut fb) = (vec![0.0; dim], vec![0.0; dim]);
    scaled.rhs(t, &y, &mut fa).unwrap();
    constant.rhs(t, &y, &mut fb).unwrap();
    let scale = fb.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (i, (a, b)) in fa.iter().zip(&fb).enumerate() {
        assert!((a - b).abs() < 1e-12 * scale, "state {i}: {a} vs {b}");
    }
    // And the same coupling without it differs: the test sees the coupling.
    let mut bare = RotorBearingSystem::new(&without_alford(model), &opts).unwrap();
    bare.set_speed(w0, wd, 0.0);
    let mut fc = vec![0.0; dim];
    bare.rhs(t, &y, &mut fc).unwrap();
    let diff = fa
        .iter()
        .zip(&fc)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(diff > 1e-6 * scale, "the coupling changes nothing: {diff}");
    let (mut ja, mut jb) = (vec![0.0; dim * dim], vec![0.0; dim * dim]);
    scaled.jacobian(t, &y, &mut ja).unwrap();
    constant.jacobian(t, &y, &mut jb).unwrap();
    let jscale = jb.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (a, b) in ja.iter().zip(&jb) {
        assert!((a - b).abs() < 1e-12 * jscale, "{a} vs {b}");
    }
}
