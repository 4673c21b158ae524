//! Calls into the analysis layer and converts its results into the CLI's report rows.

use super::commands::{CampbellOptions, CriticalSpeedsOptions, CsmapOptions, EigenOptions, Report};
use super::error::CliError;
use super::report::{
    campbell_report, critical_speeds_report, csmap_report, eigen_report, CampbellRow,
    CriticalSpeedRow, CrossingRow, Direction, EigenRow, EnergyFractions,
};
use crate::analysis::{
    campbell_with, critical_speed_map, critical_speeds as analysis_critical_speeds, damped_modes,
    linear_system_at_speed, AnalysisError, CampbellOptions as AnalysisCampbellOptions, DampedMode,
    EigenOptions as AnalysisEigenOptions, EnergySplit, LinearSystem, StationShape, WhirlDirection,
};
use crate::fe::Rotor;
use crate::model::{BearingKind, RotorModel};

fn unavailable(command: &str, what: &str) -> CliError {
    CliError::Unavailable(format!(
        "'{command}' is not available in this build: {what} (no results are printed)"
    ))
}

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
    }
}

/// The linear system of a model whose bearings are all linear (tabulated K, C) at `speed`.
/// Floating-bush and plain journal bearings need their films linearised about the static
/// equilibrium, which this build's analysis layer does not provide.
fn linear_system(
    command: &str,
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
) -> Result<LinearSystem, CliError> {
    if let Some(b) = model
        .bearings
        .iter()
        .find(|b| !matches!(b.kind, BearingKind::Linear(_)))
    {
        return Err(unavailable(
            command,
            &format!(
                "bearing '{}' is a fluid-film bearing, and linearised fluid-film (floating-bush) coefficients are not part of it yet; \
                 models with linear bearings (type = \"linear\") work",
                b.name
            ),
        ));
    }
    linear_system_at_speed(rotor, model, speed, &[]).map_err(analysis_error)
}

pub fn eigen(model: &RotorModel, options: &EigenOptions) -> Result<Report, CliError> {
    let rotor = assemble(model)?;
    let sys = linear_system("eigen", &rotor, model, options.speed)?;
    let modes = damped_modes(
        &sys,
        options.speed,
        AnalysisEigenOptions {
            n_modes: options.modes,
            shapes: true,
        },
    )
    .map_err(analysis_error)?;
    let rows: Vec<EigenRow> = modes.modes.iter().map(eigen_row).collect();
    Ok(eigen_report(model, options.speed, &rows))
}

pub fn campbell(model: &RotorModel, options: &CampbellOptions) -> Result<Report, CliError> {
    let rotor = assemble(model)?;
    let analysis_options = AnalysisCampbellOptions {
        n_modes: options.modes,
        reduction_modes: None,
        directions: true,
        orders: vec![1.0],
    };
    // Check the bearings once, before the sweep.
    linear_system("campbell", &rotor, model, options.speeds[0])?;
    let result = campbell_with(
        |w| linear_system_at_speed(&rotor, model, w, &[]),
        &options.speeds,
        &analysis_options,
    )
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
