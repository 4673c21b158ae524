use turborotor::analysis::*;
use turborotor::fe::Rotor;
use turborotor::model::reference_model;
fn main() {
    let model = reference_model();
    let rotor = Rotor::assemble(&model).unwrap();
    for rpm in [10000.0, 50000.0, 100000.0, 150000.0] {
        let w = rpm * std::f64::consts::PI / 30.0;
        let t = std::time::Instant::now();
        let eq = static_equilibrium(&rotor, &model, w, &EquilibriumOptions::default()).unwrap();
        println!("{rpm} rpm: {} it, res {:.2e}, {:?}", eq.iterations, eq.residual, t.elapsed());
        for b in &eq.bearings {
            println!("  {} load {:?} rsr {:?} inner eps {:.4} att {:.1} outer eps {:.4} att {:.1} P {:.1} W",
              b.name, b.load, b.ring_speed_ratio, b.inner.unwrap().eccentricity_ratio, b.inner.unwrap().attitude_angle.to_degrees(),
              b.outer.map(|f| f.eccentricity_ratio).unwrap_or(0.0), b.outer.map(|f| f.attitude_angle.to_degrees()).unwrap_or(0.0), b.friction_power);
        }
        let sys = linear_system_at_equilibrium(&rotor, &model, &eq).unwrap();
        let dm = damped_modes(&sys, w, EigenOptions { n_modes: 8, shapes: true }).unwrap();
        for m in &dm.modes { println!("    whirl {:.0} cpm ({:.3}x) logdec {:.3} {:?}", m.whirl_cpm, m.whirl_rad_s / w, m.log_dec, m.direction); }
    }
}
