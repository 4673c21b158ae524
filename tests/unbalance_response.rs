//! Synchronous unbalance response (harmonic balance on a circular forward orbit, and the linear
//! response beside it): the small-unbalance limit against the linear response about the centred
//! films, the harmonic solution against a converged nonlinear transient, the film nonlinearity,
//! and the `turborotor unbalance-response` command.

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::{expect_usage_error, turborotor};
use turborotor::analysis::{
    unbalance_response, HarmonicBalance, LinearReference, SolveStatus, UnbalanceResponseOptions,
};
use turborotor::model::{reference_model, BearingKind, RingSpeed, RotorModel};
use turborotor::transient::{SimSettings, Simulator};

const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;

fn rpm(list: &[f64]) -> Vec<f64> {
    list.iter().map(|r| r * RAD_S_PER_RPM).collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// Largest relative difference nonlinear vs centred-linear over the probes' pp and the
/// transmitted forces, per speed, at `scale` times the paper's unbalance without gravity.
fn small_unbalance_deviation(model: &RotorModel, speeds: &[f64], scale: f64) -> Vec<f64> {
    let opts = UnbalanceResponseOptions {
        unbalance_scale: scale,
        linear: LinearReference::Centred,
        ..Default::default()
    };
    let r = unbalance_response(model, speeds, &opts).unwrap();
    assert_eq!(r.linear_gravity, 0.0);
    r.points
        .iter()
        .map(|p| {
            assert_eq!(
                p.nonlinear.status,
                SolveStatus::Converged,
                "{}",
                p.speed_rpm
            );
            let lin = p.linear.as_ref().unwrap();
            assert_eq!(lin.probes.len(), model.probes.len());
            assert_eq!(p.nonlinear.probes.len(), model.probes.len());
            let mut worst = 0.0_f64;
            for (n, l) in p.nonlinear.probes.iter().zip(&lin.probes) {
                assert!(n.radius > 0.0 && (n.pp_mil * 25.4e-6 - n.pp).abs() < 1e-15);
                worst = worst.max(rel(n.pp, l.pp));
            }
            for (n, l) in p.nonlinear.bearings.iter().zip(&lin.bearings) {
                worst = worst.max(rel(n.transmitted_force, l.transmitted_force));
            }
            worst
        })
        .collect()
}

/// Small unbalance, no gravity: the nonlinear orbits tend to the linear response about the centred
/// films (eps = 0 coefficients), probe amplitudes and transmitted forces. The linear side is the
/// real-DOF linear system (rings as DOFs) of the linearisation module solved as a complex system,
/// so a wrong sign of the gyroscopic, Alford or ring terms in the harmonic balance fails here. The
/// pi-film's nonlinearity is first order in the eccentricity (the cavitated half breaks the
/// symmetry), so the deviation falls in proportion to the unbalance: at 1e-3 of the paper's it is
/// up to ~2e-3 near the resonances, at 1e-5 below 1e-4.
#[test]
fn small_unbalance_limit_is_the_centred_linear_response() {
    let model = reference_model();
    assert!(model.bearings.iter().all(|b| matches!(
        &b.kind,
        BearingKind::FloatingBush(fb) if matches!(fb.ring_speed, RingSpeed::Ratio(_)) && !fb.seized
    )));
    let speeds = rpm(&[20000.0, 60000.0, 90000.0, 130000.0]);
    let milli = small_unbalance_deviation(&model, &speeds, 1e-3);
    let tiny = small_unbalance_deviation(&model, &speeds, 1e-5);
    for ((s, m), t) in speeds.iter().zip(&milli).zip(&tiny) {
        let at = s / RAD_S_PER_RPM;
        assert!(*m < 3e-3, "{at} rpm, scale 1e-3: deviation {m:e}");
        assert!(*t < 1e-4, "{at} rpm, scale 1e-5: deviation {t:e}");
        // First order in the unbalance: 100 times smaller for 100 times less unbalance.
        let ratio = m / t;
        assert!((70.0..140.0).contains(&ratio), "{at} rpm: ratio {ratio}");
    }
    // Away from the resonances the brief's 1e-3 bound holds at 1e-3 of the paper's unbalance.
    assert!(milli[0] < 1e-3 && milli[1] < 1e-3, "{milli:?}");
}

/// On isotropic linear bearings (with cross-coupled stiffness and damping) the harmonic balance
/// is linear, and must reproduce the real-DOF linear response (rotor + bearings from the tables,
/// complex solve) to rounding at every probe and in the bearing force: this checks the complex
/// circular-orbit form of the shaft (gyroscopics, tilts, Alford) with no film involved.
#[test]
fn isotropic_linear_bearings_reproduce_the_linear_response() {
    use turborotor::model::{LinearBearing, LinearCoefficients};
    let mut model = reference_model();
    for b in &mut model.bearings {
        b.kind = BearingKind::Linear(LinearBearing {
            table: vec![LinearCoefficients {
                speed: 0.0,
                k: [[2.0e6, 3.0e5], [-3.0e5, 2.0e6]],
                c: [[150.0, 20.0], [-20.0, 150.0]],
            }],
        });
    }
    let speeds = rpm(&[20000.0, 70000.0, 120000.0]);
    let r = unbalance_response(
        &model,
        &speeds,
        &UnbalanceResponseOptions {
            linear: LinearReference::Centred,
            ..Default::default()
        },
    )
    .unwrap();
    for p in &r.points {
        assert_eq!(p.nonlinear.status, SolveStatus::Converged);
        let lin = p.linear.as_ref().unwrap();
        for (n, l) in p.nonlinear.probes.iter().zip(&lin.probes) {
            assert!(
                rel(n.pp, l.pp) < 1e-8,
                "{} rpm {}: {:e} vs {:e}",
                p.speed_rpm,
                n.name,
                n.pp,
                l.pp
            );
        }
        for (n, l) in p.nonlinear.bearings.iter().zip(&lin.bearings) {
            assert!(rel(n.transmitted_force, l.transmitted_force) < 1e-8);
        }
    }
    // An anisotropic bearing breaks the circular orbit and is refused by name.
    let mut aniso = model.clone();
    if let BearingKind::Linear(lb) = &mut aniso.bearings[0].kind {
        lb.table[0].k[1][1] = 1.0e6;
    }
    let e = unbalance_response(&aniso, &speeds, &UnbalanceResponseOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains(&aniso.bearings[0].name) && e.to_string().contains("isotropic"),
        "{e}"
    );
}

/// The reference turbo with both bushes seized (plain bearings with the outer film) and five times
/// the paper's unbalance settles, without gravity, to a synchronous circular orbit at 50,000 rpm.
/// The nonlinear transient run to steady state gives the orbit radius at every probe; the
/// harmonic solution must agree within 1.5 % (the transient uses the Craig-Bampton rotor and a
/// 1e-4 integration tolerance).
#[test]
fn harmonic_solution_matches_the_settled_transient() {
    let mut model: RotorModel = reference_model();
    for b in &mut model.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.seized = true;
        }
    }
    for u in &mut model.unbalances {
        u.magnitude *= 5.0;
    }
    let w = 50000.0 * RAD_S_PER_RPM;
    let r = unbalance_response(
        &model,
        &[w],
        &UnbalanceResponseOptions {
            linear: LinearReference::Off,
            ..Default::default()
        },
    )
    .unwrap();
    let p = &r.points[0].nonlinear;
    assert_eq!(p.status, SolveStatus::Converged);
    // Well away from the centred film: a genuinely nonlinear operating point.
    assert!(p.bearings[0].outer_eccentricity.unwrap() > 0.5);

    let mut sim = Simulator::new(
        &model,
        &SimSettings {
            gravity: 0.0,
            relative_tolerance: 1e-4,
            ..Default::default()
        },
        0.0,
    )
    .unwrap();
    sim.set_shaft_speed(w).unwrap();
    let period = 2.0 * std::f64::consts::PI / w;
    let samples_per_rev = 16;
    let revs = 600;
    let window = 40;
    let mut radius: Vec<Vec<f64>> = vec![vec![]; model.probes.len()];
    for k in 1..=revs * samples_per_rev {
        sim.advance_to(k as f64 * period / samples_per_rev as f64)
            .unwrap();
        if k > (revs - window) * samples_per_rev {
            for (i, pr) in sim.outputs().probes.iter().enumerate() {
                radius[i].push((pr.x * pr.x + pr.y * pr.y).sqrt());
            }
        }
    }
    for (i, hb) in p.probes.iter().enumerate() {
        let max = radius[i].iter().cloned().fold(0.0, f64::max);
        let min = radius[i].iter().cloned().fold(f64::INFINITY, f64::min);
        // Settled: a circle (constant radius) over the last 40 revolutions.
        assert!(
            (max - min) / max < 0.01,
            "probe {}: radius {min:e}..{max:e} m",
            hb.name
        );
        let mean = 0.5 * (max + min);
        assert!(
            rel(hb.radius, mean) < 0.015,
            "probe {}: harmonic {:e} m, transient {mean:e} m",
            hb.name,
            hb.radius
        );
    }
}

/// At the paper's unbalance (no gravity) the films stiffen as the orbit grows: the resonance of
/// the overhung compressor end bends to higher speed, so the nonlinear peak lies well above the
/// centred-linear one, and sweeping up and down gives two distinct converged orbits at the same
/// speed (a jump), which no linear model has. Every solution balances its forces to 1e-8 of the
/// unbalance force, recomputed independently of the Newton's own residual.
#[test]
fn film_stiffening_bends_the_resonance_and_gives_a_jump() {
    let model = reference_model();
    let up: Vec<f64> = rpm(&(0..=18)
        .map(|i| 60000.0 + 5000.0 * i as f64)
        .collect::<Vec<_>>());
    let opts = UnbalanceResponseOptions {
        linear: LinearReference::Centred,
        ..Default::default()
    };
    let r_up = unbalance_response(&model, &up, &opts).unwrap();
    let down: Vec<f64> = up.iter().rev().copied().collect();
    let r_down = unbalance_response(
        &model,
        &down,
        &UnbalanceResponseOptions {
            linear: LinearReference::Off,
            ..opts.clone()
        },
    )
    .unwrap();
    let nut = |p: &turborotor::analysis::UnbalanceResponsePoint| {
        assert_eq!(
            p.nonlinear.status,
            SolveStatus::Converged,
            "{}",
            p.speed_rpm
        );
        p.nonlinear.probes[0].pp
    };
    let peak = |v: Vec<(f64, f64)>| {
        v.into_iter()
            .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
    };
    let (nl_speed, nl_pp) = peak(r_up.points.iter().map(|p| (p.speed_rpm, nut(p))).collect());
    let (lin_speed, lin_pp) = peak(
        r_up.points
            .iter()
            .map(|p| (p.speed_rpm, p.linear.as_ref().unwrap().probes[0].pp))
            .collect(),
    );
    assert!(
        nl_speed >= lin_speed + 15000.0 && nl_pp > 1.5 * lin_pp,
        "nonlinear peak {nl_pp:e} m at {nl_speed} rpm, linear {lin_pp:e} m at {lin_speed} rpm"
    );
    // Same speed, two orbits: the up-sweep rides the upper branch past the down-sweep's.
    let at = |r: &turborotor::analysis::UnbalanceResponse, s: f64| {
        nut(r
            .points
            .iter()
            .find(|p| (p.speed_rpm - s).abs() < 1e-6)
            .unwrap())
    };
    let (a, b) = (at(&r_up, nl_speed), at(&r_down, nl_speed));
    assert!(
        a > 2.0 * b,
        "{nl_speed} rpm: up-sweep {a:e} m, down-sweep {b:e} m"
    );

    // Force balance of the upper-branch solution, recomputed.
    let hb = HarmonicBalance::new(&model, &opts).unwrap();
    let w = nl_speed * RAD_S_PER_RPM;
    let mut sol = None;
    for &s in up.iter().filter(|&&s| s <= w + 1e-9) {
        let start = hb.start(sol.as_ref(), s);
        sol = Some(hb.solve(s, start).unwrap());
    }
    let sol = sol.unwrap();
    assert_eq!(sol.status, SolveStatus::Converged);
    let orbit = hb.probe_orbits(&sol)[0].pp;
    assert!(rel(orbit, a) < 1e-9);
    let residual = hb.force_residual(&sol);
    assert!(
        residual < 1e-8,
        "force residual {residual:e} of the unbalance force"
    );
    // The residual check can fail: a perturbed orbit is far from balanced.
    let mut bad = sol.clone();
    bad.unknowns[0] *= 1.01;
    assert!(hb.force_residual(&bad) > 1e-4);
}

/// `unbalance-response --json`: per speed the nonlinear status, probe orbits and bearing quantities,
/// the linear response beside them, numbers consistent with the library, CSV and SVG written; bad
/// input named with its option and range.
#[test]
fn cli_json_has_every_field_and_bad_input_is_named() {
    let dir = std::env::temp_dir().join(format!("turborotor-unb-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("unb.csv"), dir.join("unb.svg"));
    let (code, out, err) = turborotor(&[
        "unbalance-response",
        "--json",
        "--speeds",
        "40000rpm:100000rpm:4",
        "--shape-speed",
        "90000rpm",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["nonlinear_gravity"], 0.0);
    assert_eq!(v["linear_reference"], "static_equilibrium");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    let model = reference_model();
    let lib = unbalance_response(
        &model,
        &rpm(&[40000.0, 60000.0, 80000.0, 100000.0]),
        &UnbalanceResponseOptions {
            linear: LinearReference::Off,
            ..Default::default()
        },
    )
    .unwrap();
    for (p, l) in points.iter().zip(&lib.points) {
        assert!((p["speed_rpm"].as_f64().unwrap() - l.speed_rpm).abs() < 1e-6);
        let nl = &p["nonlinear"];
        assert_eq!(nl["status"], "converged");
        assert_eq!(nl["converged"], true);
        assert!(nl["residual"].as_f64().unwrap() < 1e-8);
        let probes = nl["probes"].as_array().unwrap();
        assert_eq!(probes.len(), model.probes.len());
        for (jp, lp) in probes.iter().zip(&l.nonlinear.probes) {
            assert_eq!(jp["name"], lp.name.as_str());
            for key in ["z", "radius", "pp", "pp_mil", "phase"] {
                assert!(jp[key].is_number(), "{key}");
            }
            assert!(rel(jp["pp"].as_f64().unwrap(), lp.pp) < 1e-8);
            assert!(
                rel(
                    jp["pp_mil"].as_f64().unwrap(),
                    jp["pp"].as_f64().unwrap() / 25.4e-6
                ) < 1e-12
            );
        }
        for b in nl["bearings"].as_array().unwrap() {
            for key in [
                "inner_eccentricity",
                "outer_eccentricity",
                "ring_speed_ratio",
                "transmitted_force",
                "friction_power",
            ] {
                assert!(b[key].as_f64().unwrap() >= 0.0, "{key}");
            }
            assert_eq!(b["beyond_film_range"], false);
        }
        let lin = &p["linear"];
        assert_eq!(lin["probes"].as_array().unwrap().len(), model.probes.len());
        assert!(lin["bearings"][0]["transmitted_force"].as_f64().unwrap() > 0.0);
    }
    let shape = &v["shape"];
    assert!((shape["speed_rpm"].as_f64().unwrap() - 90000.0).abs() < 1e-6);
    let n_st = model.station_positions().len();
    for key in ["station_z", "radius", "phase", "linear_radius"] {
        assert_eq!(shape[key].as_array().unwrap().len(), n_st, "{key}");
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 5);
    assert!(text.starts_with("speed_rpm,status,compressor_nut_pp_nonlinear_m"));
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.contains("Deflected shape"));
    std::fs::remove_dir_all(&dir).ok();

    expect_usage_error(
        &["unbalance-response", "--speeds", "5:1:0"],
        &["'--speeds", "unit"],
    );
    expect_usage_error(
        &["unbalance-response", "--speeds", "5rpm:1rpm:0"],
        &["'--speeds", "from 2 to 1001"],
    );
    expect_usage_error(
        &["unbalance-response", "--speeds", "100rpm:10rpm:5"],
        &["'--speeds", "stop must be greater than the start"],
    );
    expect_usage_error(
        &["unbalance-response", "--speeds", "0rpm:100rpm:5"],
        &["'--speeds", "greater than 0"],
    );
    expect_usage_error(
        &["unbalance-response", "--unbalance-scale", "-1"],
        &["'--unbalance-scale", "from 0 to 1000"],
    );
    expect_usage_error(
        &["unbalance-response", "--linear", "sideways"],
        &["'--linear", "equilibrium, centred or off"],
    );
    expect_usage_error(
        &["unbalance-response", "--study", "nope"],
        &["'--study", "baseline"],
    );
}
