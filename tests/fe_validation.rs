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

/// Validation data S9: the closed-form Timoshenko element of Friswell et al. (2010), section 5.4
/// (translational and rotary mass, stiffness with phi = 12 E I / (kappa G A L^2), gyroscopic
/// matrix), written out as full 8x8 matrices in the DOF order [x1, y1, a1, b1, x2, y2, a2, b2]
/// (a = -dy/dz, b = +dx/dz, ROSS's lateral order), with Cowper's kappa.
struct ClosedFormElement {
    mass: [[f64; 8]; 8],
    stiffness: [[f64; 8]; 8],
    gyroscopic: [[f64; 8]; 8],
    phi: f64,
}

fn closed_form_timoshenko(sec: &Section, l: f64) -> ClosedFormElement {
    use std::f64::consts::PI;
    let (d_o, d_i, d_s) = (
        sec.outer_diameter,
        sec.inner_diameter,
        sec.stiffness_diameter,
    );
    let (e, g, rho) = (sec.youngs_modulus, sec.shear_modulus, sec.density);
    // Mass from the outer and inner diameters, bending and shear from the stiffness diameter.
    let area = PI / 4.0 * (d_o * d_o - d_i * d_i);
    let ie = PI / 64.0 * (d_o.powi(4) - d_i.powi(4));
    let area_s = PI / 4.0 * (d_s * d_s - d_i * d_i);
    let i_s = PI / 64.0 * (d_s.powi(4) - d_i.powi(4));
    let nu = e / (2.0 * g) - 1.0;
    let r2 = (d_i / d_s).powi(2);
    let kappa = 6.0 * (1.0 + nu) * (1.0 + r2).powi(2)
        / ((7.0 + 6.0 * nu) * (1.0 + r2).powi(2) + (20.0 + 12.0 * nu) * r2);
    let phi = 12.0 * e * i_s / (kappa * g * area_s * l * l);
    let p2 = phi * phi;
    let l2 = l * l;

    let (m01, m02, m03) = (
        156.0 + 294.0 * phi + 140.0 * p2,
        (22.0 + 38.5 * phi + 17.5 * p2) * l,
        54.0 + 126.0 * phi + 70.0 * p2,
    );
    let (m04, m05, m06) = (
        (13.0 + 31.5 * phi + 17.5 * p2) * l,
        (4.0 + 7.0 * phi + 3.5 * p2) * l2,
        (3.0 + 7.0 * phi + 3.5 * p2) * l2,
    );
    let mt = [
        [m01, 0.0, 0.0, m02, m03, 0.0, 0.0, -m04],
        [0.0, m01, -m02, 0.0, 0.0, m03, m04, 0.0],
        [0.0, -m02, m05, 0.0, 0.0, -m04, -m06, 0.0],
        [m02, 0.0, 0.0, m05, m04, 0.0, 0.0, -m06],
        [m03, 0.0, 0.0, m04, m01, 0.0, 0.0, -m02],
        [0.0, m03, -m04, 0.0, 0.0, m01, m02, 0.0],
        [0.0, m04, -m06, 0.0, 0.0, m02, m05, 0.0],
        [-m04, 0.0, 0.0, -m06, -m02, 0.0, 0.0, m05],
    ];
    let ct = rho * area * l / (420.0 * (1.0 + phi).powi(2));

    let (r1, r2c) = (36.0, (3.0 - 15.0 * phi) * l);
    let (r3, r4) = (
        (4.0 + 5.0 * phi + 10.0 * p2) * l2,
        (-1.0 - 5.0 * phi + 5.0 * p2) * l2,
    );
    let mr = [
        [r1, 0.0, 0.0, r2c, -r1, 0.0, 0.0, r2c],
        [0.0, r1, -r2c, 0.0, 0.0, -r1, -r2c, 0.0],
        [0.0, -r2c, r3, 0.0, 0.0, r2c, r4, 0.0],
        [r2c, 0.0, 0.0, r3, -r2c, 0.0, 0.0, r4],
        [-r1, 0.0, 0.0, -r2c, r1, 0.0, 0.0, -r2c],
        [0.0, -r1, r2c, 0.0, 0.0, r1, r2c, 0.0],
        [0.0, -r2c, r4, 0.0, 0.0, r2c, r3, 0.0],
        [r2c, 0.0, 0.0, r4, -r2c, 0.0, 0.0, r3],
    ];
    let cr = rho * ie / (30.0 * l * (1.0 + phi).powi(2));

    let (k1, k2, k3, k4) = (12.0, 6.0 * l, (4.0 + phi) * l2, (2.0 - phi) * l2);
    let k = [
        [k1, 0.0, 0.0, k2, -k1, 0.0, 0.0, k2],
        [0.0, k1, -k2, 0.0, 0.0, -k1, -k2, 0.0],
        [0.0, -k2, k3, 0.0, 0.0, k2, k4, 0.0],
        [k2, 0.0, 0.0, k3, -k2, 0.0, 0.0, k4],
        [-k1, 0.0, 0.0, -k2, k1, 0.0, 0.0, -k2],
        [0.0, -k1, k2, 0.0, 0.0, k1, k2, 0.0],
        [0.0, -k2, k4, 0.0, 0.0, k2, k3, 0.0],
        [k2, 0.0, 0.0, k4, -k2, 0.0, 0.0, k3],
    ];
    let ck = e * i_s / (l.powi(3) * (1.0 + phi));

    // Gyroscopic: the polar inertia 2 Ie couples the planes.
    let gm = [
        [0.0, r1, -r2c, 0.0, 0.0, -r1, -r2c, 0.0],
        [-r1, 0.0, 0.0, -r2c, r1, 0.0, 0.0, -r2c],
        [r2c, 0.0, 0.0, r3, -r2c, 0.0, 0.0, r4],
        [0.0, r2c, -r3, 0.0, 0.0, -r2c, -r4, 0.0],
        [0.0, -r1, r2c, 0.0, 0.0, r1, r2c, 0.0],
        [r1, 0.0, 0.0, r2c, -r1, 0.0, 0.0, r2c],
        [r2c, 0.0, 0.0, r4, -r2c, 0.0, 0.0, r3],
        [0.0, r2c, -r4, 0.0, 0.0, -r2c, -r3, 0.0],
    ];
    let cg = rho * ie / (15.0 * l * (1.0 + phi).powi(2));

    let mut out = ClosedFormElement {
        mass: [[0.0; 8]; 8],
        stiffness: [[0.0; 8]; 8],
        gyroscopic: [[0.0; 8]; 8],
        phi,
    };
    for i in 0..8 {
        for j in 0..8 {
            out.mass[i][j] = ct * mt[i][j] + cr * mr[i][j];
            out.stiffness[i][j] = ck * k[i][j];
            out.gyroscopic[i][j] = cg * gm[i][j];
        }
    }
    out
}

fn assert_entrywise(what: &str, got: &[[f64; 8]; 8], want: &[[f64; 8]; 8], rel: f64) {
    for i in 0..8 {
        for j in 0..8 {
            let (g, w) = (got[i][j], want[i][j]);
            assert!(
                (g - w).abs() <= rel * w.abs(),
                "{what}[{i}][{j}] = {g:e}, closed form {w:e}"
            );
        }
    }
}

#[test]
fn s9_element_matrices_equal_the_closed_form_timoshenko_element() {
    let hollow_hub = Section {
        outer_diameter: 0.06,
        inner_diameter: 0.02,
        stiffness_diameter: 0.05,
        ..s9_section()
    };
    for (sec, l) in [(s9_section(), 0.25), (hollow_hub, 0.04)] {
        let e = timoshenko_element(&sec, l);
        let want = closed_form_timoshenko(&sec, l);
        assert!((e.phi - want.phi).abs() <= 1e-12 * want.phi);
        assert_entrywise("M", &e.mass, &want.mass, 1e-12);
        assert_entrywise("K", &e.stiffness, &want.stiffness, 1e-12);
        assert_entrywise("G", &e.gyroscopic, &want.gyroscopic, 1e-12);
    }
}

/// Validation data S9: ROSS's printed 8x8 lateral matrices of the S9 element (M, K / 1e7 and
/// G x 1e3, 5 decimals; `ross/tests/test_shaft_element.py`), to half a unit in the last digit.
#[test]
fn s9_element_matrices_match_ross_printed_values() {
    #[rustfmt::skip]
    let m_ross: [[f64; 8]; 8] = [
        [ 1.42051,  0.0,      0.0,      0.04932,  0.49635,  0.0,      0.0,     -0.03055],
        [ 0.0,      1.42051, -0.04932,  0.0,      0.0,      0.49635,  0.03055,  0.0    ],
        [ 0.0,     -0.04932,  0.00231,  0.0,      0.0,     -0.03055, -0.00178,  0.0    ],
        [ 0.04932,  0.0,      0.0,      0.00231,  0.03055,  0.0,      0.0,     -0.00178],
        [ 0.49635,  0.0,      0.0,      0.03055,  1.42051,  0.0,      0.0,     -0.04932],
        [ 0.0,      0.49635, -0.03055,  0.0,      0.0,      1.42051,  0.04932,  0.0    ],
        [ 0.0,      0.03055, -0.00178,  0.0,      0.0,      0.04932,  0.00231,  0.0    ],
        [-0.03055,  0.0,      0.0,     -0.00178, -0.04932,  0.0,      0.0,      0.00231],
    ];
    #[rustfmt::skip]
    let k_ross: [[f64; 8]; 8] = [
        [ 4.56964,  0.0,      0.0,      0.57121, -4.56964,  0.0,      0.0,      0.57121],
        [ 0.0,      4.56964, -0.57121,  0.0,      0.0,     -4.56964, -0.57121,  0.0    ],
        [ 0.0,     -0.57121,  0.09729,  0.0,      0.0,      0.57121,  0.04551,  0.0    ],
        [ 0.57121,  0.0,      0.0,      0.09729, -0.57121,  0.0,      0.0,      0.04551],
        [-4.56964,  0.0,      0.0,     -0.57121,  4.56964,  0.0,      0.0,     -0.57121],
        [ 0.0,     -4.56964,  0.57121,  0.0,      0.0,      4.56964,  0.57121,  0.0    ],
        [ 0.0,     -0.57121,  0.04551,  0.0,      0.0,      0.57121,  0.09729,  0.0    ],
        [ 0.57121,  0.0,      0.0,      0.04551, -0.57121,  0.0,      0.0,      0.09729],
    ];
    #[rustfmt::skip]
    let g_ross: [[f64; 8]; 8] = [
        [  0.0,      19.43344, -0.22681,  0.0,      0.0,    -19.43344, -0.22681,  0.0    ],
        [-19.43344,   0.0,      0.0,     -0.22681, 19.43344,  0.0,      0.0,     -0.22681],
        [  0.22681,   0.0,      0.0,      0.1524,  -0.22681,  0.0,      0.0,     -0.04727],
        [  0.0,       0.22681, -0.1524,   0.0,      0.0,     -0.22681,  0.04727,  0.0    ],
        [  0.0,     -19.43344,  0.22681,  0.0,      0.0,     19.43344,  0.22681,  0.0    ],
        [ 19.43344,   0.0,      0.0,      0.22681, -19.43344, 0.0,      0.0,      0.22681],
        [  0.22681,   0.0,      0.0,     -0.04727, -0.22681,  0.0,      0.0,      0.1524 ],
        [  0.0,       0.22681,  0.04727,  0.0,      0.0,     -0.22681, -0.1524,   0.0    ],
    ];
    let e = timoshenko_element(&s9_section(), 0.25);
    for i in 0..8 {
        for j in 0..8 {
            for (what, got, printed) in [
                ("M", e.mass[i][j], m_ross[i][j]),
                ("K / 1e7", e.stiffness[i][j] / 1e7, k_ross[i][j]),
                ("G x 1e3", e.gyroscopic[i][j] * 1e3, g_ross[i][j]),
            ] {
                assert!(
                    (got - printed).abs() <= 5e-6,
                    "{what}[{i}][{j}] = {got}, ROSS prints {printed}"
                );
            }
        }
    }
}
