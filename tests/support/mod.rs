//! Test models built by hand (the reference turbocharger from resources/reference-turbo.toml, and
//! uniform shafts), so the FE and analysis tests do not depend on the model-file parser.
#![allow(dead_code)]

use turborotor::model::*;

pub const IN: f64 = 0.0254;
pub const LB: f64 = 0.45359237;
pub const PSI: f64 = 6894.757293168;
pub const LB_PER_IN3: f64 = 27679.9047102;
pub const LB_IN2: f64 = 2.9263965e-4;
pub const LBF_PER_IN: f64 = 175.126835;

/// The reference turbo's Alford coupling: `k` at 100,000 rpm, scaled with speed squared.
pub fn scaled_alford(z: f64, k: f64) -> Alford {
    Alford {
        z,
        law: AlfordLaw {
            k,
            reference_speed: Some(100_000.0 * std::f64::consts::PI / 30.0),
            exponent: 2.0,
        },
        acts_on_static_offset: true,
    }
}

pub fn steel_psi() -> Material {
    Material {
        name: "steel".into(),
        youngs_modulus: 30e6 * PSI,
        shear_modulus: 11.5e6 * PSI,
        density: 0.283 * LB_PER_IN3,
    }
}

fn section(
    label: &str,
    length_in: f64,
    od_in: f64,
    elements: usize,
    material: &Material,
) -> ShaftSection {
    ShaftSection {
        label: label.into(),
        length: length_in * IN,
        outer_diameter: od_in * IN,
        inner_diameter: 0.0,
        stiffness_diameter: od_in * IN,
        material: material.clone(),
        elements,
    }
}

fn disk(name: &str, z_in: f64, mass_lb: f64, ip: f64, id: f64, gyro: f64) -> Disk {
    Disk {
        name: name.into(),
        z: z_in * IN,
        mass: mass_lb * LB,
        polar_inertia: ip * LB_IN2,
        transverse_inertia: id * LB_IN2,
        gyroscopic_factor: gyro,
    }
}

pub fn linear_bearing(name: &str, z: f64, k: f64, c: f64) -> Bearing {
    Bearing {
        name: name.into(),
        z,
        kind: BearingKind::Linear(LinearBearing {
            table: vec![LinearCoefficients {
                speed: 0.0,
                k: [[k, 0.0], [0.0, k]],
                c: [[c, 0.0], [0.0, c]],
            }],
        }),
    }
}

/// The reference turbocharger with the mesh multiplied by `refine` (1 = the file's 44 elements).
/// Bearings are linear, isotropic `k` [N/m] with damping `c` [N s/m] (the file's floating bushes are
/// replaced; critical-speed analyses replace them anyway).
pub fn reference_turbo_refined(refine: usize, k: f64, c: f64) -> RotorModel {
    let s = steel_psi();
    let sections = [
        ("compressor_stub_nose", 1.17, 0.25, 10),
        ("compressor_stub_hub", 0.35, 0.25, 3),
        ("collar_stub", 0.40, 0.25, 4),
        ("compressor_journal", 0.36, 0.42, 4),
        ("mid_shaft", 1.46, 0.28, 12),
        ("turbine_journal", 0.36, 0.42, 4),
        ("seal_heat_dam", 0.35, 0.46, 3),
        ("turbine_hub_inner", 0.25, 0.55, 2),
        ("turbine_hub_outer", 0.30, 0.55, 2),
    ];
    RotorModel {
        name: "reference-turbo".into(),
        description: "hand-built copy of resources/reference-turbo.toml".into(),
        shaft: sections
            .iter()
            .map(|&(l, len, od, n)| section(l, len, od, n * refine, &s))
            .collect(),
        disks: vec![
            disk("compressor_nut", 0.0, 0.015, 0.0004, 0.0003, 1.0),
            disk("compressor_wheel", 1.17, 0.326, 0.092, 0.061, 0.8),
            disk("thrust_collar", 1.72, 0.030, 0.0015, 0.0010, 1.0),
            disk("turbine_wheel", 4.70, 0.676, 0.292, 0.161, 1.0),
        ],
        bearings: vec![
            linear_bearing("compressor_bearing", 2.10 * IN, k, c),
            linear_bearing("turbine_bearing", 3.92 * IN, k, c),
        ],
        unbalances: vec![
            Unbalance {
                z: 1.17 * IN,
                magnitude: 0.005 * 7.20078e-4,
                phase: 0.0,
            },
            Unbalance {
                z: 4.70 * IN,
                magnitude: 0.005 * 7.20078e-4,
                phase: std::f64::consts::FRAC_PI_2,
            },
        ],
        alford: vec![
            scaled_alford(1.17 * IN, 100.0 * LBF_PER_IN),
            scaled_alford(4.70 * IN, 100.0 * LBF_PER_IN),
        ],
        regions: vec![
            Region {
                name: "compressor_overhang".into(),
                from: 0.0,
                to: 2.10 * IN,
            },
            Region {
                name: "between_bearings".into(),
                from: 2.10 * IN,
                to: 3.92 * IN,
            },
            Region {
                name: "turbine_overhang".into(),
                from: 3.92 * IN,
                to: 5.00 * IN,
            },
        ],
        probes: vec![
            Probe {
                name: "compressor_wheel".into(),
                z: 1.17 * IN,
            },
            Probe {
                name: "turbine_wheel".into(),
                z: 4.70 * IN,
            },
        ],
        oil: None,
        film_temperatures: vec![],
        rubs: vec![],
    }
}

pub fn reference_turbo(k: f64) -> RotorModel {
    reference_turbo_refined(1, k, 0.0)
}

/// Uniform solid shaft of `n` elements, no disks, no bearings.
pub fn uniform_shaft(length: f64, diameter: f64, n: usize, material: Material) -> RotorModel {
    RotorModel {
        name: "uniform".into(),
        description: String::new(),
        shaft: vec![ShaftSection {
            label: "shaft".into(),
            length,
            outer_diameter: diameter,
            inner_diameter: 0.0,
            stiffness_diameter: diameter,
            material,
            elements: n,
        }],
        disks: vec![],
        bearings: vec![],
        unbalances: vec![],
        alford: vec![],
        regions: vec![],
        probes: vec![],
        oil: None,
        film_temperatures: vec![],
        rubs: vec![],
    }
}

pub fn friswell_steel() -> Material {
    Material {
        name: "steel".into(),
        youngs_modulus: 211e9,
        shear_modulus: 81.2e9,
        density: 7810.0,
    }
}

/// Friswell et al. (2010) Example 5.9.1: 1.5 m shaft, d = 50 mm, 6 elements, two disks, isotropic
/// bearings `k` with damping `c` at both ends.
pub fn friswell_591(k: f64, c: f64) -> RotorModel {
    let mut m = uniform_shaft(1.5, 0.05, 6, friswell_steel());
    let (m1, ip1, id1) = turborotor::fe::hollow_cylinder(7810.0, 0.07, 0.28, 0.05);
    let (m2, ip2, id2) = turborotor::fe::hollow_cylinder(7810.0, 0.07, 0.35, 0.05);
    m.disks = vec![
        Disk {
            name: "disk1".into(),
            z: 0.5,
            mass: m1,
            polar_inertia: ip1,
            transverse_inertia: id1,
            gyroscopic_factor: 1.0,
        },
        Disk {
            name: "disk2".into(),
            z: 1.0,
            mass: m2,
            polar_inertia: ip2,
            transverse_inertia: id2,
            gyroscopic_factor: 1.0,
        },
    ];
    m.bearings = vec![
        linear_bearing("left", 0.0, k, c),
        linear_bearing("right", 1.5, k, c),
    ];
    m
}
