//! Calls into the analysis layer and converts its results into the CLI's report rows.

use super::commands::{
    CampbellOptions, CriticalSpeedsOptions, CsmapOptions, EigenOptions, EquilibriumCliOptions,
    Report, StabilityMapOptions,
};
use super::error::CliError;
use super::progress::Progress;
use super::report::{
    campbell_report, critical_speeds_report, csmap_report, eigen_report, CampbellRow,
    CriticalSpeedRow, CrossingRow, Direction, EigenRow, EnergyFractions, WheelMotion,
};
use super::stability_report::{equilibrium_report, stability_map_report};
use turborotor::analysis::{
    all_bearings_linear, campbell_with, critical_speed_map,
    critical_speeds as analysis_critical_speeds, damped_modes, linear_system_at_speed,
    linear_system_of_model, stability_map as analysis_stability_map, static_equilibrium,
    wheel_phase, AnalysisError, CampbellOptions as AnalysisCampbellOptions, DampedMode,
    EigenOptions as AnalysisEigenOptions, EnergySplit, EquilibriumOptions, FilmSweepModel,
    LinearSystem, RotorEquilibrium, StabilityOptions, StationShape, WhirlDirection,
};
use turborotor::fe::Rotor;
use turborotor::model::RotorModel;

fn assemble(model: &RotorModel) -> Result<Rotor, CliError> {
    Rotor::assemble(model).map_err(|e| CliError::Model(e.to_string()))
}

fn analysis_error(e: AnalysisError) -> CliError {
    CliError::Analysis(e.to_string())
}

fn energy_fractions(e: &EnergySplit) -> EnergyFractions {
    EnergyFractions {
        shaft: e.shaft,
        regions: e.regions.clone(),
        bearings: e.bearings.clone(),
    }
}

pub fn critical_speeds(
    model: &RotorModel,
    options: &CriticalSpeedsOptions,
) -> Result<Report, CliError> {
    let rotor = assemble(model)?;
    let result = analysis_critical_speeds(&rotor, options.bearing_stiffness, options.modes)
        .map_err(analysis_error)?;
    let rows: Vec<CriticalSpeedRow> = result
        .modes
        .iter()
        .map(|m| CriticalSpeedRow {
            rad_s: m.speed_rad_s,
            energy: energy_fractions(&m.energy),
            shape: m.shape.iter().map(|p| (p.z, p.displacement)).collect(),
        })
        .collect();
    Ok(critical_speeds_report(
        model,
        result.bearing_stiffness,
        &rows,
    ))
}

pub fn csmap(model: &RotorModel, options: &CsmapOptions) -> Result<Report, CliError> {
    let rotor = assemble(model)?;
    let (k_min, k_max) = (
        options.stiffness[0],
        options.stiffness[options.stiffness.len() - 1],
    );
    let map = critical_speed_map(&rotor, k_min, k_max, options.stiffness.len(), options.modes)
        .map_err(analysis_error)?;
    let stiffness: Vec<f64> = map.iter().map(|p| p.bearing_stiffness).collect();
    let speeds: Vec<Vec<f64>> = map.iter().map(|p| p.speeds_rad_s.clone()).collect();
    Ok(csmap_report(model, &stiffness, &speeds))
}

fn direction(d: WhirlDirection) -> Direction {
    match d {
        WhirlDirection::Forward => Direction::Forward,
        WhirlDirection::Backward => Direction::Backward,
        WhirlDirection::Mixed => Direction::Mixed,
        WhirlDirection::Unclassified => Direction::Unclassified,
    }
}

/// Shaft deflection of a complex mode as one signed curve for the plot: each station's (x, y)
/// motion projected on that of the station moving most (sign = in or out of phase with it).
fn signed_shaft_shape(shape: &[StationShape]) -> Vec<(f64, f64)> {
    let shaft: Vec<&StationShape> = shape.iter().filter(|s| s.body == "shaft").collect();
    let power = |s: &StationShape| s.x.norm_sqr() + s.y.norm_sqr();
    let Some(reference) = shaft
        .iter()
        .copied()
        .max_by(|a, b| power(a).total_cmp(&power(b)))
    else {
        return Vec::new();
    };
    let norm = power(reference).sqrt();
    if norm == 0.0 {
        return Vec::new();
    }
    shaft
        .iter()
        .map(|s| {
            (
                s.z,
                ((s.x * reference.x.conj()).re + (s.y * reference.y.conj()).re) / norm,
            )
        })
        .collect()
}

fn eigen_row(m: &DampedMode) -> EigenRow {
    EigenRow {
        real_per_s: Some(m.eigenvalue.re),
        whirl_rad_s: m.whirl_rad_s,
        log_dec: m.log_dec,
        damping_ratio: m.damping_ratio,
        direction: direction(m.direction),
        shape: signed_shaft_shape(&m.shape),
        wheels: None,
    }
}

/// The linear system of the model at `speed`: linear bearings from their tables, fluid-film
/// bearings linearised about the whole-rotor static equilibrium (rings as DOFs).
/// Fixed-interface shaft modes of the speed sweeps on fluid films (Craig-Bampton with the journals
/// physical); see `analysis::DEFAULT_SWEEP_MODES`.
const FILM_SWEEP_MODES: usize = turborotor::analysis::DEFAULT_SWEEP_MODES;

fn linear_system(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
) -> Result<(LinearSystem, Option<RotorEquilibrium>), CliError> {
    linear_system_of_model(rotor, model, speed, &EquilibriumOptions::default())
        .map_err(analysis_error)
}

/// Fluid films carry no load at rest: their linearisation needs a positive speed.
fn check_film_speed(model: &RotorModel, option: &str, speed: f64) -> Result<(), CliError> {
    if all_bearings_linear(model) || speed > 0.0 {
        return Ok(());
    }
    Err(CliError::Usage(format!(
        "invalid value for '--{option}': {speed} rad/s; the model's fluid-film bearings need speeds greater than 0 \
         (a film has no load capacity at rest), e.g. 10000rpm"
    )))
}

/// Stations of the outermost wheels (first and last disk along the shaft), if there are two.
fn wheel_stations(rotor: &Rotor) -> Option<(usize, usize)> {
    let first = rotor.disks.iter().map(|d| d.station).min()?;
    let last = rotor.disks.iter().map(|d| d.station).max()?;
    (first != last).then_some((first, last))
}

fn wheel_motion(m: &DampedMode, wheels: Option<(usize, usize)>) -> Option<WheelMotion> {
    let (a, b) = wheels?;
    wheel_phase(m, a, b).map(|w| WheelMotion {
        in_phase: w.in_phase,
        relative_phase_deg: w.relative_phase_deg,
        amplitude_ratio: w.amplitude_ratio,
    })
}

/// Ring speed ratios and film eccentricities at the equilibrium, for the eigen report.
fn equilibrium_summary(eq: &RotorEquilibrium) -> (String, serde_json::Value) {
    let mut text = String::from("\nStatic equilibrium the films are linearised about:\n");
    let mut map = serde_json::Map::new();
    for b in &eq.bearings {
        let ecc = |f: Option<turborotor::analysis::FilmState>| f.map(|f| f.eccentricity_ratio);
        text.push_str(&format!(
            "  {}: inner eccentricity {}, outer eccentricity {}, ring speed ratio {}\n",
            b.name,
            ecc(b.inner).map_or("-".into(), |v| format!("{v:.4}")),
            ecc(b.outer).map_or("-".into(), |v| format!("{v:.4}")),
            b.ring_speed_ratio.map_or("-".into(), |v| format!("{v:.4}")),
        ));
        map.insert(
            b.name.clone(),
            serde_json::json!({
                "inner_eccentricity": ecc(b.inner),
                "outer_eccentricity": ecc(b.outer),
                "ring_speed_ratio": b.ring_speed_ratio,
                "friction_power_w": b.friction_power,
            }),
        );
    }
    (text, serde_json::Value::Object(map))
}

pub fn eigen(model: &RotorModel, options: &EigenOptions) -> Result<Report, CliError> {
    check_film_speed(model, "speed <SPEED>", options.speed)?;
    let rotor = assemble(model)?;
    let (sys, eq) = linear_system(&rotor, model, options.speed)?;
    let wheels = wheel_stations(&rotor);
    let modes = damped_modes(
        &sys,
        options.speed,
        AnalysisEigenOptions {
            n_modes: options.modes,
            shapes: true,
        },
    )
    .map_err(analysis_error)?;
    let rows: Vec<EigenRow> = modes
        .modes
        .iter()
        .map(|m| EigenRow {
            wheels: wheel_motion(m, wheels),
            ..eigen_row(m)
        })
        .collect();
    let mut report = eigen_report(model, options.speed, &rows);
    if let Some(eq) = eq {
        let (text, json) = equilibrium_summary(&eq);
        report.text.push_str(&text);
        if let Some(map) = report.json.as_object_mut() {
            map.insert("equilibrium".into(), json);
        }
    }
    Ok(report)
}

pub fn campbell(
    model: &RotorModel,
    options: &CampbellOptions,
    show_progress: bool,
) -> Result<Report, CliError> {
    let rotor = assemble(model)?;
    let analysis_options = AnalysisCampbellOptions {
        n_modes: options.modes,
        reduction_modes: None,
        directions: true,
        orders: vec![1.0],
    };
    check_film_speed(model, "speeds <START:STOP:COUNT>", options.speeds[0])?;
    let result = if all_bearings_linear(model) {
        let progress = Progress::new(show_progress && options.speeds.len() >= 50, "campbell");
        let mut done = 0usize;
        campbell_with(
            |w| {
                done += 1;
                progress.set(done as f64 / options.speeds.len() as f64);
                linear_system_at_speed(&rotor, model, w, &[])
            },
            &options.speeds,
            &analysis_options,
        )
    } else {
        FilmSweepModel::new(&rotor, model, FILM_SWEEP_MODES).and_then(|s| {
            s.campbell(
                &options.speeds,
                &EquilibriumOptions::default(),
                &analysis_options,
            )
            .map(|(c, _)| c)
        })
    }
    .map_err(analysis_error)?;
    let rows: Vec<CampbellRow> = result
        .points
        .iter()
        .map(|p| CampbellRow {
            speed_rad_s: p.speed_rad_s,
            modes: p
                .modes
                .iter()
                .map(|m| EigenRow {
                    real_per_s: None,
                    whirl_rad_s: m.whirl_rad_s,
                    log_dec: m.log_dec,
                    damping_ratio: m.damping_ratio,
                    direction: direction(m.direction),
                    shape: Vec::new(),
                    wheels: None,
                })
                .collect(),
        })
        .collect();
    let crossings: Vec<CrossingRow> = result
        .crossings
        .iter()
        .filter(|c| (c.order - 1.0).abs() < 1e-12)
        .map(|c| CrossingRow {
            mode_index: c.mode_index,
            speed_rad_s: c.speed_rad_s,
            whirl_rad_s: c.whirl_rad_s,
            log_dec: c.log_dec,
            direction: direction(c.direction),
        })
        .collect();
    Ok(campbell_report(model, &rows, &crossings))
}

pub fn equilibrium(
    model: &RotorModel,
    options: &EquilibriumCliOptions,
) -> Result<Report, CliError> {
    check_film_speed(model, "speed <SPEED>", options.speed)?;
    if options.speed <= 0.0 {
        return Err(CliError::Usage(format!(
            "invalid value for '--speed': {} rad/s; expected a speed greater than 0",
            options.speed
        )));
    }
    let rotor = assemble(model)?;
    let eq = static_equilibrium(&rotor, model, options.speed, &EquilibriumOptions::default())
        .map_err(analysis_error)?;
    Ok(equilibrium_report(model, &eq))
}

pub fn stability_map(
    model: &RotorModel,
    options: &StabilityMapOptions,
) -> Result<Report, CliError> {
    check_film_speed(model, "speeds <START:STOP:COUNT>", options.speeds[0])?;
    let rotor = assemble(model)?;
    let map = analysis_stability_map(
        &rotor,
        model,
        &options.speeds,
        &StabilityOptions {
            n_modes: options.modes,
            reduction_modes: (!all_bearings_linear(model)).then_some(FILM_SWEEP_MODES),
            ..StabilityOptions::default()
        },
    )
    .map_err(analysis_error)?;
    let directions: Vec<Vec<Direction>> = map
        .points
        .iter()
        .map(|p| p.modes.iter().map(|m| direction(m.direction)).collect())
        .collect();
    Ok(stability_map_report(model, &map, &directions))
}
