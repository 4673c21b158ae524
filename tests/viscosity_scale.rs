//! Film viscosity scales set on a built system or simulator (the FMU's oil inputs) are the same as
//! building from a model whose viscosities are multiplied by the scales: bit-identical forces,
//! Jacobian and trajectories.

use turborotor::model::{reference_model, BearingKind, RotorModel};
use turborotor::ode::integrator::OdeSystem;
use turborotor::system::{RotorBearingSystem, SystemOptions};
use turborotor::transient::{SimSettings, Simulator};

/// Per bearing (inner, outer) scales.
const SCALES: [(f64, f64); 2] = [(0.37, 1.9), (2.6, 0.55)];

fn scaled_model(model: &RotorModel) -> RotorModel {
    let mut m = model.clone();
    for (b, (si, so)) in m.bearings.iter_mut().zip(SCALES) {
        match &mut b.kind {
            BearingKind::FloatingBush(fb) => {
                fb.inner_viscosity *= si;
                fb.outer_viscosity *= so;
            }
            other => panic!("reference bearings are floating bushes: {other:?}"),
        }
    }
    m
}

/// A displaced, moving state (journals off centre, rings elsewhere, rotor turned).
fn test_state(sys: &RotorBearingSystem) -> Vec<f64> {
    let n = sys.state_len();
    (0..n)
        .map(|i| 4e-6 * ((i as f64 * 1.7).sin() + 0.3) * if i >= n / 2 { 300.0 } else { 1.0 })
        .collect()
}

fn check(model: &RotorModel) {
    let opts = SystemOptions::default();
    let mut scaled = RotorBearingSystem::new(model, &opts).unwrap();
    for (i, (si, so)) in SCALES.iter().enumerate() {
        scaled.set_viscosity_scales(i, *si, *so).unwrap();
    }
    let mut built = RotorBearingSystem::new(&scaled_model(model), &opts).unwrap();
    let mut plain = RotorBearingSystem::new(model, &opts).unwrap();
    for s in [&mut scaled, &mut built, &mut plain] {
        s.set_speed(10_000.0, 0.0, 0.0);
    }
    let y = test_state(&scaled);
    for i in 0..2 {
        let a = scaled.bearing_report(i, 0.0, &y).unwrap();
        let b = built.bearing_report(i, 0.0, &y).unwrap();
        assert_eq!(a, b, "bearing {i}");
        // Not vacuous: the scales change the forces.
        let c = plain.bearing_report(i, 0.0, &y).unwrap();
        assert_ne!(a.journal_force, c.journal_force);
    }
    let n = scaled.state_len();
    let (mut da, mut db) = (vec![0.0; n], vec![0.0; n]);
    scaled.rhs(0.0, &y, &mut da).unwrap();
    built.rhs(0.0, &y, &mut db).unwrap();
    assert_eq!(da, db);
    let (mut ja, mut jb) = (vec![0.0; n * n], vec![0.0; n * n]);
    scaled.jacobian(0.0, &y, &mut ja).unwrap();
    built.jacobian(0.0, &y, &mut jb).unwrap();
    assert_eq!(ja, jb);
    // Scale 1 restores the model.
    for i in 0..2 {
        scaled.set_viscosity_scales(i, 1.0, 1.0).unwrap();
        assert_eq!(
            scaled.bearing_report(i, 0.0, &y).unwrap(),
            plain.bearing_report(i, 0.0, &y).unwrap()
        );
    }
}

#[test]
fn scaled_system_equals_system_built_with_scaled_viscosities() {
    check(&reference_model());
    // A seized bush: its plain film is the outer one and takes the outer scale.
    let mut seized = reference_model();
    if let BearingKind::FloatingBush(fb) = &mut seized.bearings[1].kind {
        fb.seized = true;
    }
    check(&seized);
}

#[test]
fn simulator_with_scales_follows_the_scaled_model_bit_for_bit() {
    let model = reference_model();
    let settings = SimSettings::default();
    let mut a = Simulator::new(&model, &settings, 0.0).unwrap();
    let mut b = Simulator::new(&scaled_model(&model), &settings, 0.0).unwrap();
    for (i, (si, so)) in SCALES.iter().enumerate() {
        a.set_viscosity_scales(i, *si, *so).unwrap();
    }
    for s in [&mut a, &mut b] {
        s.set_shaft_speed(10_000.0).unwrap();
        for k in 1..=20 {
            s.advance_to(k as f64 * 5e-5).unwrap();
        }
    }
    assert_eq!(a.state().y, b.state().y);
    assert_eq!(a.outputs(), b.outputs());
    // Bad scales are refused with the field named, and change nothing.
    let before = a.outputs().clone();
    let e = a.set_viscosity_scales(0, f64::NAN, 1.0).unwrap_err();
    assert!(e.to_string().contains("inner viscosity scale"), "{e}");
    assert!(a.set_viscosity_scales(0, 1.0, 0.0).is_err());
    assert!(a.set_viscosity_scales(5, 1.0, 1.0).is_err());
    assert_eq!(a.outputs(), &before);
}
