//! Timoshenko element and rotor assembly against analytic limits (validation.md S9).

mod support;

use support::*;
use turborotor::fe::*;
use turborotor::model::*;

fn s9_section() -> Section {
    Section::plain(0.05, 0.0, 211e9, 81.2e9, 7810.0)
}

#[test]
fn s9_element_shear_parameter() {
    let e = timoshenko_element(&s9_section(), 0.25);
    assert!((e.phi - 0.08795566).abs() < 1e-8, "phi = {}", e.phi);
}

#[test]
fn element_rigid_body_modes_have_no_strain() {
    let sec = Section {
        outer_diameter: 0.06,
        inner_diameter: 0.02,
        stiffness_diameter: 0.05,
        ..s9_section()
    };
    let l = 0.2;
    let e = timoshenko_element(&sec, l);
    // x-translation, y-translation, rotation in x-z (x = z, beta = 1), rotation in y-z (y = z, alpha = -1).
    let modes: [[f64; 8]; 4] = [
        [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, l, 0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0, 0.0, 0.0, l, -1.0, 0.0],
    ];
    let scale = e
        .stiffness
        .iter()
        .flatten()
        .fold(0.0f64, |a, &b| a.max(b.abs()));
    for r in modes {
        for i in 0..8 {
            let f: f64 = (0..8).map(|j| e.stiffness[i][j] * r[j]).sum();
            assert!(
                f.abs() < 1e-12 * scale,
                "rigid mode {r:?} gives force {f} at {i}"
            );
        }
    }
}

#[test]
fn euler_bernoulli_limit() {
    // phi ~ (d/L)^2 -> 0 for a slender element: the stiffness tends to the classic Euler-Bernoulli
    // matrix and phi = 0 gives exactly it and the consistent mass + rotary inertia.
    let sec = s9_section();
    let l: f64 = 25.0;
    let tim = timoshenko_element(&sec, l);
    assert!((tim.phi - 0.08795566 * (0.25f64 / 25.0).powi(2)).abs() < 1e-12);
    let eb = element_with_phi(&sec, l, 0.0);
    let ei = 211e9 * sec.stiffness_inertia();
    let k_eb = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
    ];
    let xp = [0, 3, 4, 7];
    for i in 0..4 {
        for j in 0..4 {
            let expect = ei / l.powi(3) * k_eb[i][j];
            assert!((eb.stiffness[xp[i]][xp[j]] - expect).abs() < 1e-9 * ei / l.powi(3));
            assert!(
                (tim.stiffness[xp[i]][xp[j]] - expect).abs()
                    < 2e-5 * ei / l.powi(3) * (1.0 + (k_eb[i][j] as f64).abs())
            );
        }
    }
    // Consistent EB mass (rho A L/420)*[[156, 22L, 54, -13L], ...] plus rotary inertia.
    let ra = 7810.0 * sec.mass_area() * l / 420.0;
    let ri = 7810.0 * sec.mass_inertia() / (30.0 * l);
    let m_eb = [
        [156.0 * ra + 36.0 * ri, 22.0 * l * ra + 3.0 * l * ri],
        [
            22.0 * l * ra + 3.0 * l * ri,
            4.0 * l * l * ra + 4.0 * l * l * ri,
        ],
    ];
    for i in 0..2 {
        for j in 0..2 {
            assert!((eb.mass[xp[i]][xp[j]] - m_eb[i][j]).abs() < 1e-12 * m_eb[0][0]);
        }
    }
}

fn hollow_model(n: usize) -> RotorModel {
    let mut m = uniform_shaft(0.8, 0.06, n, friswell_steel());
    m.shaft[0].inner_diameter = 0.02;
    m.shaft[0].stiffness_diameter = 0.05;
    m
}

#[test]
fn cantilever_tip_deflection_with_shear_is_exact() {
    // Timoshenko elements reproduce the static cantilever exactly: d = PL^3/(3EI) + PL/(kappa G A),
    // using the stiffness section (bore 20 mm, stiffness diameter 50 mm, mass diameter 60 mm).
    for n in [1usize, 3, 8] {
        let model = hollow_model(n);
        let rotor = Rotor::assemble(&model).unwrap();
        let sec = Section {
            outer_diameter: 0.06,
            inner_diameter: 0.02,
            stiffness_diameter: 0.05,
            youngs_modulus: 211e9,
            shear_modulus: 81.2e9,
            density: 7810.0,
        };
        // Short, stubby beam so that shear matters (L/d = 16 here; shear adds about 1 %).
        let l: f64 = 0.8;
        let p = 1000.0;
        let free: Vec<usize> = (4..rotor.n_dof()).collect();
        let nf = free.len();
        let k = faer::Mat::<f64>::from_fn(nf, nf, |i, j| rotor.stiffness[(free[i], free[j])]);
        let mut f = faer::Mat::<f64>::zeros(nf, 1);
        let tip_x = rotor.dof(rotor.n_stations() - 1, Dof::X) - 4;
        f[(tip_x, 0)] = p;
        let lu = k.partial_piv_lu();
        let u = faer::linalg::solvers::Solve::solve(&lu, &f);
        let ei = 211e9 * sec.stiffness_inertia();
        let kga = sec.shear_factor() * 81.2e9 * sec.stiffness_area();
        let expect = p * l.powi(3) / (3.0 * ei) + p * l / kga;
        let got = u[(tip_x, 0)];
        assert!(
            ((got - expect) / expect).abs() < 1e-10,
            "n = {n}: {got} vs {expect}"
        );
        // Tip slope beta = +dx/dz = P L^2/(2 EI) (shear does not rotate the section).
        let tip_b = rotor.dof(rotor.n_stations() - 1, Dof::Beta) - 4;
        let slope = p * l * l / (2.0 * ei);
        assert!(((u[(tip_b, 0)] - slope) / slope).abs() < 1e-10);
        // A y force gives the same deflection and alpha = -dy/dz = -slope.
        let mut fy = faer::Mat::<f64>::zeros(nf, 1);
        fy[(tip_x + 1, 0)] = p;
        let uy = faer::linalg::solvers::Solve::solve(&lu, &fy);
        assert!(((uy[(tip_x + 1, 0)] - expect) / expect).abs() < 1e-10);
        assert!(((uy[(tip_b - 1, 0)] + slope) / slope).abs() < 1e-10);
    }
}

#[test]
fn assembled_mass_inertia_and_polar_sums() {
    let mut model = hollow_model(7);
    model.disks.push(Disk {
        name: "d".into(),
        z: 0.8 * 3.0 / 7.0,
        mass: 3.0,
        polar_inertia: 0.05,
        transverse_inertia: 0.03,
        gyroscopic_factor: 0.8,
    });
    let rotor = Rotor::assemble(&model).unwrap();
    let n = rotor.n_dof();
    let rho = 7810.0;
    let l = 0.8;
    let a = std::f64::consts::PI * (0.06f64.powi(2) - 0.02f64.powi(2)) / 4.0;
    let i_d = std::f64::consts::PI * (0.06f64.powi(4) - 0.02f64.powi(4)) / 64.0;
    let zc = 0.3;
    let zd = model.disks[0].z;
    let quad = |u: &[f64], m: &faer::Mat<f64>, v: &[f64]| -> f64 {
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                s += u[i] * m[(i, j)] * v[j];
            }
        }
        s
    };
    let mut tx = vec![0.0; n];
    let mut rx = vec![0.0; n];
    let mut ry = vec![0.0; n];
    for (s, &z) in rotor.station_z.iter().enumerate() {
        tx[rotor.dof(s, Dof::X)] = 1.0;
        rx[rotor.dof(s, Dof::X)] = z - zc;
        rx[rotor.dof(s, Dof::Beta)] = 1.0;
        ry[rotor.dof(s, Dof::Y)] = z - zc;
        ry[rotor.dof(s, Dof::Alpha)] = -1.0;
    }
    let mass = quad(&tx, &rotor.mass, &tx);
    assert!((mass - (rho * a * l + 3.0)).abs() < 1e-12 * mass);
    let it = quad(&rx, &rotor.mass, &rx);
    let expect_it = rho * a * l * (l * l / 12.0 + (l / 2.0 - zc).powi(2))
        + rho * i_d * l
        + 0.03
        + 3.0 * (zd - zc).powi(2);
    assert!(
        (it - expect_it).abs() < 1e-12 * expect_it,
        "{it} vs {expect_it}"
    );
    let ity = quad(&ry, &rotor.mass, &ry);
    assert!((ity - expect_it).abs() < 1e-12 * expect_it);
    // Polar inertia seen by the gyroscopic matrix: rho Ip L + factor * Ip_disk.
    let ip = quad(&rx, &rotor.gyroscopic, &ry);
    let expect_ip = rho * 2.0 * i_d * l + 0.8 * 0.05;
    assert!(
        (ip - expect_ip).abs() < 1e-12 * expect_ip,
        "{ip} vs {expect_ip}"
    );
    // Symmetry and skew symmetry of the assembly.
    for i in 0..n {
        for j in 0..n {
            assert_eq!(rotor.mass[(i, j)], rotor.mass[(j, i)]);
            assert_eq!(rotor.stiffness[(i, j)], rotor.stiffness[(j, i)]);
            assert_eq!(rotor.gyroscopic[(i, j)], -rotor.gyroscopic[(j, i)]);
        }
    }
}

#[test]
fn reference_turbo_stations_and_items() {
    let model = reference_turbo(4.378e6);
    let rotor = Rotor::assemble(&model).unwrap();
    assert_eq!(rotor.n_stations(), 45);
    assert_eq!(rotor.elements.len(), 44);
    assert_eq!(rotor.n_dof(), 180);
    assert_eq!(rotor.station_at(1.17 * IN), Some(10));
    let wheel = rotor
        .disks
        .iter()
        .find(|d| d.name == "turbine_wheel")
        .unwrap();
    assert_eq!(wheel.station, rotor.station_at(4.70 * IN).unwrap());
    assert_eq!(
        rotor.bearings.iter().map(|b| b.station).collect::<Vec<_>>(),
        vec![19, 35]
    );
    assert_eq!(rotor.dof(19, Dof::Beta), 79);
    for (i, e) in rotor.elements.iter().enumerate() {
        assert_eq!(e.left_station, i);
        assert!((e.length - (rotor.station_z[i + 1] - rotor.station_z[i])).abs() < 1e-15);
    }
}

#[test]
fn error_names_the_item_not_at_a_station() {
    let mut model = reference_turbo(4.378e6);
    model.disks[3].z = 4.71 * IN;
    let err = Rotor::assemble(&model).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("disk 'turbine_wheel'")
            && text.contains("not at a station")
            && text.contains("nearest stations"),
        "{text}"
    );
    let mut model = reference_turbo(4.378e6);
    model.shaft[4].stiffness_diameter = 0.5 * model.shaft[4].inner_diameter;
    let text = Rotor::assemble(&model).unwrap_err().to_string();
    assert!(
        text.contains("mid_shaft") && text.contains("stiffness_diameter"),
        "{text}"
    );
}
