//! Model-file parser: the reference model's SI values, TOML/JSON equivalence, error messages and a
//! mutation fuzzer that checks the parser never panics.

use turborotor::model::*;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

macro_rules! assert_rel {
    ($a:expr, $b:expr, $rel:expr) => {{
        let (a, b) = ($a, $b);
        assert!(
            close(a, b, $rel),
            "{} = {a:e}, expected {b:e}",
            stringify!($a)
        );
    }};
}

#[test]
fn reference_model_has_hand_checked_si_values() {
    let m = reference_model();
    assert_eq!(m.name, "reference-turbo");
    assert_eq!(m.shaft.len(), 9);
    assert_eq!(m.station_positions().len(), 45);
    assert_rel!(m.shaft[0].length, 0.029718, 1e-12); // 1.17 in
    assert_rel!(m.shaft[0].outer_diameter, 0.00635, 1e-12); // 0.25 in
    assert_eq!(m.shaft[0].inner_diameter, 0.0);
    assert_eq!(m.shaft[0].stiffness_diameter, m.shaft[0].outer_diameter);
    assert_eq!(m.shaft[0].elements, 10);
    let total: f64 = m.shaft.iter().map(|s| s.length).sum();
    assert_rel!(total, 5.00 * 0.0254, 1e-12);
    let steel = &m.shaft[3].material;
    assert_eq!(steel.name, "steel");
    assert_rel!(steel.youngs_modulus, 30e6 * 6894.757293168361, 1e-12);
    assert_rel!(steel.shear_modulus, 11.5e6 * 6894.757293168361, 1e-12);
    assert_rel!(steel.density, 0.283 * 27679.904710203125, 1e-12); // lb/in^3 = 27679.9047 kg/m^3

    let wheel = m
        .disks
        .iter()
        .find(|d| d.name == "compressor_wheel")
        .unwrap();
    assert_rel!(wheel.mass, 0.147871, 1e-5); // 0.326 lb
    assert_rel!(wheel.z, 1.17 * 0.0254, 1e-12);
    assert_rel!(
        wheel.polar_inertia,
        0.092 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    );
    assert_eq!(wheel.gyroscopic_factor, 0.8);
    let nut = &m.disks[0];
    assert_eq!(nut.z, 0.0);
    assert_eq!(nut.gyroscopic_factor, 1.0);

    assert_eq!(m.bearings.len(), 2);
    let BearingKind::FloatingBush(fb) = &m.bearings[0].kind else {
        panic!("compressor bearing kind")
    };
    assert_eq!(m.bearings[0].name, "compressor_bearing");
    assert_rel!(m.bearings[0].z, 2.10 * 0.0254, 1e-12);
    assert_rel!(fb.inner_clearance, 25.4e-6, 1e-12); // Cdi 2 mil diametral
    assert_rel!(fb.outer_clearance, 50.8e-6, 1e-12); // Cdo 4 mil diametral
    assert_rel!(fb.inner_viscosity, 4.82e-3, 1e-12);
    assert_rel!(fb.outer_viscosity, 11.58e-3, 1e-12);
    assert_rel!(fb.journal_diameter, 10.668e-3, 1e-12);
    assert_rel!(fb.ring_outer_diameter, 14.224e-3, 1e-12);
    assert_rel!(fb.ring_mass, 4.605e-3, 1e-3); // file comment: 4.605 g
    assert_rel!(
        fb.ring_polar_inertia,
        0.000624 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    ); // 1.826e-7
    assert_eq!(fb.ring_speed, RingSpeed::Ratio(0.20));
    assert!(!fb.seized);
    let BearingKind::FloatingBush(tb) = &m.bearings[1].kind else {
        panic!("turbine bearing kind")
    };
    assert_rel!(tb.ring_mass, 14.118e-3, 1e-3);
    assert_rel!(
        tb.ring_polar_inertia,
        0.002337 * 0.45359237 * 0.0254 * 0.0254,
        1e-12
    );

    assert_eq!(m.unbalances.len(), 2);
    assert_rel!(m.unbalances[0].magnitude, 3.6004e-6, 1e-4); // 0.005 oz*in
    assert_eq!(m.unbalances[0].phase, 0.0);
    assert_rel!(m.unbalances[1].phase, std::f64::consts::FRAC_PI_2, 1e-15);
    assert_eq!(m.alford.len(), 2);
    assert_rel!(m.alford[0].k, 17512.7, 1e-5); // 100 lbf/in
    assert_eq!(m.regions.len(), 3);
    assert_rel!(m.regions[2].to, 0.127, 1e-12);
    assert_eq!(m.probes.len(), 5);
    // every located component sits exactly on a station
    for z in m
        .disks
        .iter()
        .map(|d| d.z)
        .chain(m.probes.iter().map(|p| p.z))
        .chain(m.bearings.iter().map(|b| b.z))
    {
        assert!(m.station_index(z).is_some(), "z = {z}");
    }
}
