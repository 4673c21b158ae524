//! Timing of the linear analyses on the reference turbocharger (run with `--release`):
//! a 100-speed Campbell diagram (isotropic linear bearings 25,000 lbf/in with damping, Alford
//! cross-coupling at both wheels) full-order and modally reduced, the critical speeds, and the
//! floating-bush turbo's Campbell diagram with the static equilibrium and film linearisation redone
//! at each speed.
//! Usage: cargo run --release --example bench_linear [path/to/model.toml]

use std::time::Instant;
use turborotor::analysis::*;
use turborotor::fe::Rotor;
use turborotor::model::RotorModel;

// Hand-built copy of the reference model, used while the model parser is unavailable.
#[path = "../tests/support/mod.rs"]
mod support;

const LBF_PER_IN: f64 = 175.126835;

fn load() -> Result<RotorModel, String> {
    match std::env::args().nth(1) {
        Some(p) => {
            turborotor::model::load_model_file(std::path::Path::new(&p)).map_err(|e| e.to_string())
        }
        None => Ok(turborotor::model::parse_model_str(
            turborotor::model::REFERENCE_TURBO_TOML,
            turborotor::model::ModelFormat::Toml,
            "reference-turbo.toml",
        )
        .unwrap_or_else(|_| support::reference_turbo(25_000.0 * LBF_PER_IN))),
    }
}

fn best_of<T>(n: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..n {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(r);
    }
    (best, out.expect("n >= 1"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    faer::set_global_parallelism(faer::Par::Seq);
    let model = load()?;
    let rotor = Rotor::assemble(&model)?;
    let k = 25_000.0 * LBF_PER_IN;
    let c = 200.0;
    let rpm = std::f64::consts::PI / 30.0;
    // The Alford coupling as at 100,000 rpm, held over the sweep.
    let sys = isotropic_bearing_system(&rotor, k, c, Some(100_000.0 * rpm))?;
    let speeds: Vec<f64> = (0..100)
        .map(|i| (1000.0 + 1500.0 * i as f64) * rpm)
        .collect();
    println!(
        "model '{}': {} stations, {} DOFs (state size {})",
        model.name,
        rotor.n_stations(),
        sys.n_dof(),
        2 * sys.n_dof()
    );

    let (t_one, _) = best_of(3, || {
        damped_modes(
            &sys,
            speeds[50],
            EigenOptions {
                n_modes: 8,
                shapes: true,
            },
        )
    });
    let (t_one_vals, _) = best_of(3, || {
        damped_modes(
            &sys,
            speeds[50],
            EigenOptions {
                n_modes: 8,
                shapes: false,
            },
        )
    });
    println!(
        "single full eigen solve: {:.2} ms with vectors, {:.2} ms eigenvalues only",
        1e3 * t_one,
        1e3 * t_one_vals
    );

    let full_opts = CampbellOptions {
        n_modes: 8,
        reduction_modes: None,
        directions: true,
        orders: vec![1.0],
    };
    let (t_full, full) = best_of(1, || campbell(&sys, &speeds, &full_opts));
    let full = full?;
    println!(
        "Campbell, 100 speeds, full order: {:.3} s ({:.1} x single solve)",
        t_full,
        t_full / t_one
    );

    for m in [24usize, 40] {
        let opts = CampbellOptions {
            n_modes: 8,
            reduction_modes: Some(m),
            directions: true,
            orders: vec![1.0],
        };
        let (t_red, red) = best_of(3, || campbell(&sys, &speeds, &opts));
        let red = red?;
        let mut worst_f = 0.0f64;
        let mut worst_d = 0.0f64;
        for (a, b) in full.points.iter().zip(&red.points) {
            for (x, y) in a.modes.iter().take(6).zip(&b.modes) {
                worst_f = worst_f.max(((x.whirl_rad_s - y.whirl_rad_s) / x.whirl_rad_s).abs());
                worst_d = worst_d.max((x.log_dec - y.log_dec).abs());
            }
        }
        println!(
            "Campbell, 100 speeds, reduced to {m} modes: {:.4} s ({:.2} x single full solve, {:.1} x faster than full); lowest 6 modes: max rel whirl error {:.1e}, max |d log dec| {:.1e}",
            t_red,
            t_red / t_one,
            t_full / t_red,
            worst_f,
            worst_d
        );
    }

    let opts = CampbellOptions {
        n_modes: 8,
        reduction_modes: Some(24),
        directions: false,
        orders: vec![1.0],
    };
    let (t_vals, _) = best_of(3, || campbell(&sys, &speeds, &opts));
    println!(
        "Campbell, 100 speeds, reduced to 24 modes, eigenvalues only (no directions): {:.4} s",
        t_vals
    );
    let basis = ModalBasis::new(&sys, 24)?;
    let (t_basis, _) = best_of(3, || ModalBasis::new(&sys, 24));
    let reduced = ReducedSystem::new(&sys, &basis);
    let (t_red1, _) = best_of(5, || {
        reduced.damped_modes(
            &sys,
            speeds[50],
            EigenOptions {
                n_modes: 8,
                shapes: true,
            },
        )
    });
    println!(
        "  of which: modal basis {:.2} ms once, one reduced solve {:.3} ms",
        1e3 * t_basis,
        1e3 * t_red1
    );

    let (t_cs, cs) = best_of(5, || critical_speeds(&rotor, k, 3));
    let cs = cs?;
    let list: Vec<String> = cs.modes.iter().map(|m| format!("{:.0}", m.rpm)).collect();
    println!(
        "critical speeds (k = 25,000 lbf/in): {} rpm in {:.2} ms ({:.2} x single full eigen solve)",
        list.join(" / "),
        1e3 * t_cs,
        t_cs / t_one
    );
    let (t_map, _) = best_of(3, || critical_speed_map(&rotor, 1e5, 1e9, 50, 4));
    println!("critical speed map, 50 stiffnesses: {:.1} ms", 1e3 * t_map);
    for x in full.crossings.iter().take(6) {
        println!(
            "  1x crossing: {:.0} rpm, log dec {:.4}, {:?}",
            x.speed_rad_s / rpm,
            x.log_dec,
            x.direction
        );
    }
    floating_bush_campbell()
}

/// The floating-bush reference turbo: equilibrium, linearisation and a 100-speed Campbell diagram
/// with the equilibrium redone at every speed, full order and in modal bases.
fn floating_bush_campbell() -> Result<(), Box<dyn std::error::Error>> {
    let model = turborotor::model::reference_model();
    let rotor = Rotor::assemble(&model)?;
    let rpm = std::f64::consts::PI / 30.0;
    let speeds: Vec<f64> = (0..100)
        .map(|i| (10000.0 + 1400.0 * i as f64) * rpm)
        .collect();
    let eo = EquilibriumOptions::default();
    let (t_eq, _) = best_of(5, || static_equilibrium(&rotor, &model, speeds[50], &eo));
    let (t_one, _) = best_of(3, || -> Result<DampedModes, AnalysisError> {
        let (sys, _) = linear_system_of_model(&rotor, &model, speeds[50], &eo)?;
        damped_modes(
            &sys,
            speeds[50],
            EigenOptions {
                n_modes: 8,
                shapes: true,
            },
        )
    });
    println!(
        "model '{}': {} FE DOFs + 4 ring DOFs; equilibrium {:.2} ms; equilibrium + linearisation + full eigen {:.2} ms",
        model.name,
        rotor.n_dof(),
        1e3 * t_eq,
        1e3 * t_one
    );
    let system_at = |w: f64| linear_system_of_model(&rotor, &model, w, &eo).map(|(s, _)| s);
    let mut results = vec![];
    let mut results_time = vec![];
    for red in [None, Some(24), Some(40)] {
        let opts = CampbellOptions {
            n_modes: 8,
            reduction_modes: red,
            directions: true,
            orders: vec![1.0],
        };
        let (t, c) = best_of(1, || campbell_with(system_at, &speeds, &opts));
        let c = c?;
        results_time.push(t);
        println!(
            "Campbell 100 speeds, {}: {:.3} s ({:.1} x one equilibrium + eigen)",
            red.map_or("full order".to_string(), |m| format!("modal basis of {m}")),
            t,
            t / t_one
        );
        results.push(c);
    }
    for m in [8usize, 12, 16, 24] {
        let sweep = FilmSweepModel::new(&rotor, &model, m)?;
        let opts = CampbellOptions {
            n_modes: 8,
            reduction_modes: None,
            directions: true,
            orders: vec![1.0],
        };
        let (t, c) = best_of(3, || sweep.campbell(&speeds, &eo, &opts));
        let (c, _) = c?;
        println!(
            "Campbell 100 speeds, Craig-Bampton basis ({} journal DOFs + {m} fixed-interface modes + rings = {} coordinates): {:.3} s ({:.1} x faster than full order)",
            2 * rotor.bearings.len(),
            sweep.reduced_dofs(),
            t,
            results_time[0] / t
        );
        results.push(c);
    }
    for (k, c) in results.iter().enumerate().skip(1) {
        let mut worst_f = 0.0f64;
        let mut worst_d = 0.0f64;
        for (a, b) in results[0].points.iter().zip(&c.points) {
            for (x, y) in a.modes.iter().take(6).zip(&b.modes) {
                worst_f = worst_f.max(((x.whirl_rad_s - y.whirl_rad_s) / x.whirl_rad_s).abs());
                worst_d = worst_d.max((x.log_dec - y.log_dec).abs());
            }
        }
        println!("  variant {k}: lowest 6 modes max rel whirl error {worst_f:.1e}, max |d log dec| {worst_d:.1e}");
    }
    Ok(())
}
