//! Whole-rotor static equilibrium on fluid films and its linearisation (issue 4), against closed
//! forms (physics.md C.1, validation.md S1), the loaded ring-speed table (S6), Lund's threshold and
//! the half-frequency whirl limit (S5), global force balance, and an independent computation: the
//! nonlinear transient model's right-hand side (its fixed point and its finite-difference
//! Jacobian's eigenvalues).

use std::f64::consts::PI;

use faer::linalg::solvers::Solve;

use turborotor::analysis::{
    damped_modes, linear_system_at_equilibrium, stability_map, static_equilibrium, EigenOptions,
    EquilibriumOptions, StabilityOptions, SupportKind,
};
use turborotor::bearing::coefficients::{
    lund_threshold, short_bearing_coefficients, static_operating_point,
};
use turborotor::bearing::floating_bush::BodyState;
use turborotor::bearing::{Film, FloatingBushBearing};
use turborotor::fe::Rotor;
use turborotor::model::*;
use turborotor::ode::integrator::OdeSystem;
use turborotor::system::{RotorBearingSystem, SystemOptions};

const STEEL_DENSITY: f64 = 7800.0;

fn steel() -> Material {
    Material {
        name: "steel".into(),
        youngs_modulus: 2.0e11,
        shear_modulus: 7.7e10,
        density: STEEL_DENSITY,
    }
}

/// A short, stiff (practically rigid) uniform rotor, length `l`, diameter `d`, 4 elements, with
/// the two bearings `kind` at its ends. Symmetric: each bearing carries half the weight.
fn rigid_rotor(l: f64, d: f64, kind: BearingKind) -> RotorModel {
    RotorModel {
        name: "rigid".into(),
        description: String::new(),
        shaft: vec![ShaftSection {
            label: "shaft".into(),
            length: l,
            outer_diameter: d,
            inner_diameter: 0.0,
            stiffness_diameter: d,
            material: steel(),
            elements: 4,
        }],
        disks: vec![],
        bearings: vec![
            Bearing {
                name: "left".into(),
                z: 0.0,
                kind: kind.clone(),
            },
            Bearing {
                name: "right".into(),
                z: l,
                kind,
            },
        ],
        unbalances: vec![],
        alford: vec![],
        regions: vec![],
        probes: vec![],
        oil: None,
        film_temperatures: vec![],
        rubs: vec![],
    }
}

fn shaft_mass(l: f64, d: f64) -> f64 {
    STEEL_DENSITY * PI * d * d / 4.0 * l
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

const PLAIN: PlainJournal = PlainJournal {
    diameter: 0.03,
    length: 0.01,
    clearance: 25e-6,
    viscosity: 0.01,
};

#[test]
fn plain_bearings_reproduce_the_closed_form_operating_point_and_coefficients() {
    let (l, d) = (0.1, 0.04);
    let model = rigid_rotor(l, d, BearingKind::PlainJournal(PLAIN));
    let rotor = Rotor::assemble(&model).unwrap();
    let g = 9.80665;
    let w = 0.5 * shaft_mass(l, d) * g;
    let film = Film::new(
        0.5 * PLAIN.diameter,
        PLAIN.length,
        PLAIN.clearance,
        PLAIN.viscosity,
    )
    .unwrap();
    for rpm in [3000.0, 10000.0, 30000.0] {
        let speed = rpm * PI / 30.0;
        let eq = static_equilibrium(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
        let closed = static_operating_point(&film, w, speed, 0.0).unwrap();
        for b in &eq.bearings {
            assert_eq!(b.kind, SupportKind::PlainJournal);
            let f = b.inner.unwrap();
            assert!(
                rel(b.load[1], -w) < 1e-9,
                "{rpm} rpm: load {:?} vs W {w}",
                b.load
            );
            assert!(rel(f.eccentricity_ratio, closed.eccentricity_ratio) < 1e-8);
            assert!((f.attitude_angle - closed.attitude).abs() < 1e-8);
            assert!((b.journal[0] - closed.x).abs() < 1e-8 * PLAIN.clearance);
            assert!((b.journal[1] - closed.y).abs() < 1e-8 * PLAIN.clearance);
            // Linearised K and C (analytic film Jacobian) against the closed forms (C1).
            let scale_k = w / PLAIN.clearance;
            let scale_c = scale_k / speed;
            for i in 0..2 {
                for j in 0..2 {
                    let (k, kc) = (f.stiffness[i][j], closed.coefficients.k[i][j]);
                    let (c, cc) = (f.damping[i][j], closed.coefficients.c[i][j]);
                    assert!(
                        (k - kc).abs() < 1e-7 * scale_k,
                        "{rpm} rpm K{i}{j}: {k} vs {kc}"
                    );
                    assert!(
                        (c - cc).abs() < 1e-7 * scale_c,
                        "{rpm} rpm C{i}{j}: {c} vs {cc}"
                    );
                }
            }
        }
    }
}

/// validation.md S6 geometry (mu_i = mu_o = 0.01 Pa s), torque-balance ring speed.
fn s6_bush() -> FloatingBush {
    FloatingBush {
        journal_diameter: 8e-3,
        inner_length: 5e-3,
        inner_clearance: 10e-6,
        ring_outer_diameter: 13e-3,
        outer_length: 5e-3,
        outer_clearance: 25e-6,
        // S6 leaves the ring weight out: a negligible ring mass.
        ring_mass: 1e-12,
        ring_polar_inertia: 1e-7,
        inner_viscosity: 0.01,
        outer_viscosity: 0.01,
        ring_speed: RingSpeed::TorqueBalance,
        seized: false,
    }
}

#[test]
fn floating_bush_rotor_reproduces_the_loaded_ring_speed_table() {
    let (l, d) = (0.05, 0.008);
    let model = rigid_rotor(l, d, BearingKind::FloatingBush(s6_bush()));
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = 150_000.0 * PI / 30.0;
    // (W per bearing [N], RSR, (eps_i, eps_o) printed to 3 decimals)
    for (w, rsr, eps) in [
        (5.0, 0.36726, Some((0.006, 0.084))),
        (20.0, 0.35750, None),
        (50.0, 0.33360, Some((0.060, 0.496))),
    ] {
        let gravity = 2.0 * w / shaft_mass(l, d);
        let opts = EquilibriumOptions {
            gravity,
            ..EquilibriumOptions::default()
        };
        let eq = static_equilibrium(&rotor, &model, speed, &opts).unwrap();
        for b in &eq.bearings {
            assert_eq!(b.kind, SupportKind::FloatingBush);
            let r = b.ring_speed_ratio.unwrap();
            assert!((r - rsr).abs() <= 1e-5, "W {w}: RSR {r} vs {rsr}");
            assert!(rel(-b.load[1], w) < 1e-8);
            let (fi, fo) = (b.inner.unwrap(), b.outer.unwrap());
            if let Some((ei, eo)) = eps {
                assert!(
                    (fi.eccentricity_ratio - ei).abs() <= 5e-4,
                    "eps_i {}",
                    fi.eccentricity_ratio
                );
                assert!(
                    (fo.eccentricity_ratio - eo).abs() <= 5e-4,
                    "eps_o {}",
                    fo.eccentricity_ratio
                );
            }
            // Power of both films = shaft drag power: with the ring in torque balance the films'
            // torques on it cancel, so all dissipated power is what the journal's drag torque
            // takes from the shaft. The drag torque comes from a fresh film evaluation here.
            let bush = FloatingBushBearing::from_model(&s6_bush()).unwrap();
            let at = |p: [f64; 2]| BodyState {
                x: p[0],
                y: p[1],
                ..BodyState::default()
            };
            let resp = bush.response(
                &at(b.journal),
                &at(b.ring.unwrap()),
                speed,
                b.ring_speed.unwrap(),
                &opts.film,
            );
            let drag_power = -resp.journal_torque * speed;
            assert!(
                rel(b.friction_power, drag_power) < 1e-9,
                "W {w}: film power {} vs shaft drag power {drag_power}",
                b.friction_power
            );
            assert!(rel(resp.power_loss, drag_power) < 1e-9);
        }
        // The single-bush nested solve (closed-form film positions) agrees to solver precision.
        let single = FloatingBushBearing::from_model(&s6_bush())
            .unwrap()
            .static_equilibrium(w, 0.0, speed, &Default::default())
            .unwrap();
        let b = &eq.bearings[0];
        assert!(rel(b.ring_speed.unwrap(), single.ring_speed) < 1e-8);
        let ring = b.ring.unwrap();
        for i in 0..2 {
            assert!((ring[i] - single.ring[i]).abs() < 1e-6 * 25e-6);
            assert!((b.journal[i] - single.journal[i]).abs() < 1e-6 * 25e-6);
        }
    }
}

fn reference() -> RotorModel {
    reference_model()
}

#[test]
fn reference_turbo_equilibrium_balances_weight_and_alford_forces() {
    let model = reference();
    let rotor = Rotor::assemble(&model).unwrap();
    let g = 9.80665;
    let shaft_weight = g
        * (0..rotor.n_stations())
            .map(|s| {
                (0..rotor.n_stations())
                    .map(|t| rotor.mass[(4 * s + 1, 4 * t + 1)])
                    .sum::<f64>()
            })
            .sum::<f64>();
    for rpm in [20000.0, 100000.0] {
        let speed = rpm * PI / 30.0;
        let eq = static_equilibrium(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
        // Alford force on the rotor at its static displacement: F = -[[0, k], [-k, 0]] q.
        let (mut ax, mut ay) = (0.0, 0.0);
        for a in &rotor.alford {
            let p = eq.shaft_position(a.station).unwrap();
            ax -= a.law.stiffness(speed) * p[1];
            ay += a.law.stiffness(speed) * p[0];
        }
        let lx: f64 = eq.bearings.iter().map(|b| b.load[0]).sum();
        let ly: f64 = eq.bearings.iter().map(|b| b.load[1]).sum();
        assert!((lx - ax).abs() < 1e-9 * shaft_weight, "x: {lx} vs {ax}");
        assert!(
            (ly - (ay - shaft_weight)).abs() < 1e-9 * shaft_weight,
            "y: {ly}"
        );
        // The housing carries the journal load plus the ring weight.
        for (b, mb) in eq.bearings.iter().zip(&model.bearings) {
            let BearingKind::FloatingBush(fb) = &mb.kind else {
                panic!("reference bearings are floating bushes")
            };
            assert!((b.housing_force[1] - (b.load[1] - g * fb.ring_mass)).abs() < 1e-9);
            assert!((b.ring_speed_ratio.unwrap() - 0.2).abs() < 1e-15);
        }
        assert!(eq.iterations < 20);
    }
}

/// State of the full-order transient model at the equilibrium (prescribed ring-speed ratio).
fn transient_state(
    sys: &RotorBearingSystem,
    eq: &turborotor::analysis::RotorEquilibrium,
) -> Vec<f64> {
    let n = eq.displacement.len();
    let mut y = vec![0.0; sys.state_len()];
    y[..n].copy_from_slice(&eq.displacement);
    let mut ring = 2 * n;
    for b in &eq.bearings {
        if let Some(r) = b.ring {
            y[ring] = r[0];
            y[ring + 1] = r[1];
            ring += 4;
        }
    }
    y
}

#[test]
fn equilibrium_is_a_fixed_point_and_the_linear_model_matches_the_transient_jacobian() {
    // Balanced: the static point is a fixed point of the transient model only without unbalance.
    let mut model = reference();
    model.unbalances.clear();
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = 100_000.0 * PI / 30.0;
    let eq = static_equilibrium(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
    let mut sys = RotorBearingSystem::new(
        &model,
        &SystemOptions {
            modes: None,
            ..SystemOptions::default()
        },
    )
    .unwrap();
    sys.set_speed(speed, 0.0, 0.0);
    let y0 = transient_state(&sys, &eq);
    let dim = sys.state_len();
    let mut f0 = vec![0.0; dim];
    sys.rhs(0.0, &y0, &mut f0).unwrap();
    // Accelerations at the static point vanish (relative to g), ring accelerations too.
    let n = eq.displacement.len();
    // Velocities are zero; the residual force M a of the shaft and m_r a of the rings vanish
    // relative to the weight.
    assert!(f0[..n].iter().all(|v| *v == 0.0));
    let weight = 9.80665
        * (0..n)
            .step_by(4)
            .map(|i| {
                (0..n)
                    .step_by(4)
                    .map(|j| rotor.mass[(i + 1, j + 1)])
                    .sum::<f64>()
            })
            .sum::<f64>();
    let mut worst = 0.0_f64;
    for i in 0..n {
        let force: f64 = (0..n).map(|j| rotor.mass[(i, j)] * f0[n + j]).sum();
        worst = worst.max(force.abs());
    }
    let mut ring = 2 * n;
    for mb in &model.bearings {
        if let BearingKind::FloatingBush(fb) = &mb.kind {
            worst = worst
                .max(fb.ring_mass * f0[ring + 2].abs())
                .max(fb.ring_mass * f0[ring + 3].abs());
            ring += 4;
        }
    }
    assert!(
        worst < 1e-8 * weight,
        "largest residual force at the equilibrium {worst} N (weight {weight} N)"
    );

    // Finite-difference Jacobian of the transient model (rotor angle excluded).
    let m = dim - 1;
    let mut a = faer::Mat::<f64>::zeros(m, m);
    let (mut fp, mut fm) = (vec![0.0; dim], vec![0.0; dim]);
    for j in 0..m {
        let h = if j < n || (j >= 2 * n && (j - 2 * n) % 4 < 2) {
            1e-9
        } else {
            1e-6
        };
        let mut y = y0.clone();
        y[j] += h;
        sys.rhs(0.0, &y, &mut fp).unwrap();
        y[j] -= 2.0 * h;
        sys.rhs(0.0, &y, &mut fm).unwrap();
        for i in 0..m {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let lin = linear_system_at_equilibrium(&rotor, &model, &eq).unwrap();
    let modes = damped_modes(
        &lin,
        speed,
        EigenOptions {
            n_modes: 6,
            shapes: false,
        },
    )
    .unwrap();
    // The low modes keep their accuracy in the eigenvalues 1/lambda of A^-1 (A carries the FE
    // mesh's huge top frequencies); both state orderings differ, so compare spectra.
    let inv = a.partial_piv_lu().solve(&faer::Mat::<f64>::identity(m, m));
    let ev_fd: Vec<faer::c64> = inv
        .eigenvalues()
        .unwrap()
        .iter()
        .map(|mu| faer::c64::new(1.0, 0.0) / *mu)
        .collect();
    for md in &modes.modes {
        let lam = md.eigenvalue;
        let nearest = ev_fd
            .iter()
            .map(|e| (e - lam).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-4 * lam.norm(),
            "mode at {} rad/s, log dec {}: nearest transient eigenvalue {nearest} away",
            md.whirl_rad_s,
            md.log_dec
        );
    }
}

#[test]
fn rigid_rotor_on_plain_bearings_loses_stability_at_lunds_threshold_with_half_frequency_whirl() {
    let (l, d) = (0.1, 0.04);
    let model = rigid_rotor(l, d, BearingKind::PlainJournal(PLAIN));
    let rotor = Rotor::assemble(&model).unwrap();
    for gravity in [9.80665, 0.5] {
        let opts = StabilityOptions {
            n_modes: 6,
            equilibrium: EquilibriumOptions {
                gravity,
                ..EquilibriumOptions::default()
            },
            ..StabilityOptions::default()
        };
        let c = PLAIN.clearance;
        let unit = (gravity / c).sqrt();
        // Coarse sweep, then bisection of the onset on the least stable log dec.
        let speeds: Vec<f64> = (1..=40).map(|i| unit * 0.2 * i as f64).collect();
        let map = stability_map(&rotor, &model, &speeds, &opts).unwrap();
        let onset = map.transitions.iter().find(|t| t.onset).expect("an onset");
        let step = speeds[1] - speeds[0];
        let (mut lo, mut hi) = (onset.speed_rad_s - step, onset.speed_rad_s + step);
        let min_dec = |w: f64| {
            stability_map(&rotor, &model, &[w], &opts).unwrap().points[0]
                .min_log_dec()
                .unwrap()
        };
        assert!(min_dec(lo) > 0.0 && min_dec(hi) < 0.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if min_dec(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let w_th = 0.5 * (lo + hi);
        let point = &stability_map(&rotor, &model, &[w_th], &opts)
            .unwrap()
            .points[0];
        let whirl_ratio = point.modes[point.least_stable.unwrap()].whirl_rad_s / w_th;
        let eq = static_equilibrium(&rotor, &model, w_th, &opts.equilibrium).unwrap();
        let eps = eq.bearings[0].inner.unwrap().eccentricity_ratio;
        let lund = lund_threshold(&short_bearing_coefficients(eps).unwrap());
        let want = lund.threshold_speed.unwrap();
        let got = w_th * (c / gravity).sqrt();
        assert!(
            rel(got, want) < 2e-3,
            "g {gravity}: eps {eps}: threshold {got} vs Lund {want}"
        );
        assert!(
            rel(whirl_ratio, lund.whirl_ratio.unwrap()) < 2e-3,
            "whirl ratio {whirl_ratio} vs {:?}",
            lund.whirl_ratio
        );
        if gravity < 1.0 {
            // Lightly loaded: eccentricity near zero, whirl at half the running speed.
            assert!(eps < 0.05, "eps {eps}");
            assert!(
                (whirl_ratio - 0.5).abs() < 0.01,
                "whirl ratio {whirl_ratio}"
            );
        }
    }
}

#[test]
fn seized_bush_is_linearised_as_a_plain_bearing_on_the_outer_film_with_the_ring_mass() {
    let mut model = reference();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            if b.name == "compressor_bearing" {
                fb.seized = true;
            }
        }
    }
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = 100_000.0 * PI / 30.0;
    let eq = static_equilibrium(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
    let seized = &eq.bearings[0];
    assert_eq!(seized.kind, SupportKind::SeizedBush);
    assert!(seized.ring.is_none() && seized.outer.is_none());
    let BearingKind::FloatingBush(fb) = &model.bearings[0].kind else {
        panic!()
    };
    // The film is the outer film, with the journal spinning at shaft speed.
    let f = seized.inner.unwrap();
    let e = (f.position[0].hypot(f.position[1])) / fb.outer_clearance;
    assert!(rel(f.eccentricity_ratio, e) < 1e-12);
    let lin = linear_system_at_equilibrium(&rotor, &model, &eq).unwrap();
    let free = linear_system_at_equilibrium(
        &rotor,
        &reference(),
        &static_equilibrium(&rotor, &reference(), speed, &EquilibriumOptions::default()).unwrap(),
    )
    .unwrap();
    // One ring (2 DOFs) fewer; the seized ring's mass joins the journal.
    assert_eq!(lin.n_dof() + 2, free.n_dof());
    let jx = 4 * rotor.bearings[0].station;
    assert!((lin.mass[(jx, jx)] - rotor.mass[(jx, jx)] - fb.ring_mass).abs() < 1e-15);
}

#[test]
fn craig_bampton_sweep_matches_the_full_order_modes() {
    use turborotor::analysis::{FilmSweepModel, DEFAULT_SWEEP_MODES};
    let model = reference();
    let rotor = Rotor::assemble(&model).unwrap();
    let eo = EquilibriumOptions::default();
    let sweep = FilmSweepModel::new(&rotor, &model, DEFAULT_SWEEP_MODES).unwrap();
    for rpm in [30000.0, 100000.0] {
        let speed = rpm * PI / 30.0;
        let eq = static_equilibrium(&rotor, &model, speed, &eo).unwrap();
        let full = damped_modes(
            &linear_system_at_equilibrium(&rotor, &model, &eq).unwrap(),
            speed,
            EigenOptions {
                n_modes: 12,
                shapes: true,
            },
        )
        .unwrap();
        let (red, _) = sweep
            .modes_at(
                speed,
                &eo,
                EigenOptions {
                    n_modes: 8,
                    shapes: true,
                },
            )
            .unwrap();
        // The lowest six modes (up to about 1.2x the highest 100,000 rpm whirl of interest).
        for m in red.modes.iter().take(6) {
            let best = full
                .modes
                .iter()
                .min_by(|a, b| {
                    (a.eigenvalue - m.eigenvalue)
                        .norm()
                        .total_cmp(&(b.eigenvalue - m.eigenvalue).norm())
                })
                .unwrap();
            let err = (best.eigenvalue - m.eigenvalue).norm() / m.eigenvalue.norm();
            assert!(
                err < 2e-3,
                "{rpm} rpm: {:?} vs {:?}",
                m.eigenvalue,
                best.eigenvalue
            );
            assert_eq!(m.direction, best.direction);
        }
    }
}

/// The static equilibrium placed into the reduced (Craig-Bampton, default 12 modes) transient
/// model is a fixed point of it: a balanced rotor started there stays there, the films keep their
/// equilibrium eccentricities and the rings their torque-balance speeds; started centred, the
/// same rotor is far from it.
#[test]
fn static_equilibrium_start_is_a_fixed_point_of_the_reduced_transient() {
    use turborotor::model::RingSpeed;
    use turborotor::transient::{SimSettings, Simulator};
    let mut model = reference();
    model.unbalances.clear();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
        }
    }
    let rotor = Rotor::assemble(&model).unwrap();
    let speed = RPM_TEST * PI / 30.0;
    let eq = static_equilibrium(&rotor, &model, speed, &EquilibriumOptions::default()).unwrap();
    let rings: Vec<_> = eq.bearings.iter().map(|b| b.ring).collect();
    let spins: Vec<_> = eq.bearings.iter().map(|b| b.ring_speed).collect();
    let deviation = |sim: &Simulator| -> f64 {
        let mut worst = 0.0_f64;
        for (o, b) in sim.outputs().bearings.iter().zip(&eq.bearings) {
            worst = worst
                .max((o.inner_eccentricity - b.inner.unwrap().eccentricity_ratio).abs())
                .max((o.outer_eccentricity - b.outer.unwrap().eccentricity_ratio).abs())
                .max((o.ring_speed_ratio - b.ring_speed_ratio.unwrap()).abs());
        }
        worst
    };
    let mut placed = Simulator::new(&model, &SimSettings::default(), 0.0).unwrap();
    placed.set_shaft_speed(speed).unwrap();
    placed
        .place_at_rest(&eq.displacement, &rings, &spins)
        .unwrap();
    let mut centred = Simulator::new(&model, &SimSettings::default(), 0.0).unwrap();
    centred.set_shaft_speed(speed).unwrap();
    let mut worst_placed = deviation(&placed);
    let mut least_centred = f64::INFINITY;
    for k in 1..=40 {
        let t = k as f64 * 5e-5;
        placed.advance_to(t).unwrap();
        centred.advance_to(t).unwrap();
        worst_placed = worst_placed.max(deviation(&placed));
        least_centred = least_centred.min(deviation(&centred));
    }

    assert!(
        worst_placed < 1e-3,
        "started at the equilibrium, drifted by {worst_placed}"
    );
    assert!(
        least_centred > 0.05,
        "started centred, came within {least_centred}"
    );
}
/// Below the linear stability threshold of the reference turbo (2,564 rpm).
const RPM_TEST: f64 = 2000.0;
