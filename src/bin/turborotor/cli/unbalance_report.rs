//! `unbalance-response`: the nonlinear (harmonic balance) and linear synchronous unbalance response
//! over a speed sweep from `turborotor::analysis`, reported as tables, JSON (docs/cli.md), CSV and
//! SVG. Option parsing, formatting and unit conversion only.

use clap::Args;
use serde_json::{json, Value};

use super::args::{quantity_parser, sweep_parser, Given, Spacing, Sweep};
use super::commands::{load_model, CommonArgs, Report};
use super::error::CliError;
use super::overrides::ModelOverrides;
use super::report::{num, rpm};
use super::simulated;
use super::study::{StudyChoice, STUDY_HELP};
use super::table::{fixed, Align, Table};
use crate::plot::{palette, panels_svg, Axis, Dash, Figure, LegendPosition, LineSeries, Marker};
use turborotor::analysis::{
    unbalance_response, BearingOrbit, LinearReference, ProbeOrbit, ShapeAt, SolveStatus,
    UnbalanceResponse, UnbalanceResponseOptions,
};
use turborotor::model::RotorModel;
use turborotor::study::{Study, M_PER_MIL};
use turborotor::units::Quantity;

fn linear_reference(text: &str) -> Result<LinearReference, String> {
    match text {
        "equilibrium" => Ok(LinearReference::StaticEquilibrium),
        "centred" | "centered" => Ok(LinearReference::Centred),
        "off" => Ok(LinearReference::Off),
        _ => Err("expected equilibrium, centred or off".into()),
    }
}

fn file_name(text: &str) -> Result<String, String> {
    if text.is_empty() {
        Err("expected a file name".into())
    } else {
        Ok(text.to_string())
    }
}

#[derive(Args, Debug, Clone)]
pub struct UnbalanceArgs {
    /// linear speed sweep (START > 0, COUNT 2 to 1001); the nonlinear solution is continued along it
    #[arg(long, allow_hyphen_values = true, value_name = "START:STOP:COUNT", default_value = "10000rpm:150000rpm:29",
          value_parser = sweep_parser(Quantity::AngularSpeed, Spacing::Linear, "10000rpm:150000rpm:29", 1001))]
    pub speeds: Sweep,
    #[arg(long, value_name = "NAME", default_value = "none", value_parser = super::study::study_name, help = STUDY_HELP)]
    pub study: StudyChoice,
    /// speed of the deflected shape (orbit radius and phase along the shaft) [default: speed of the largest nonlinear response]
    #[arg(long, allow_hyphen_values = true, value_name = "SPEED",
          value_parser = quantity_parser(Quantity::AngularSpeed, 0.0, true, "100000rpm"))]
    pub shape_speed: Option<Given>,
    /// linear response beside the nonlinear one: films linearised at the static equilibrium under gravity, about the centred films without gravity, or none
    #[arg(long, value_name = "equilibrium|centred|off", default_value = "equilibrium", value_parser = linear_reference)]
    pub linear: LinearReference,
    /// also write the per-speed results (SI units) to FILE
    #[arg(long, value_name = "FILE", value_parser = file_name)]
    pub csv: Option<String>,
    /// gravity of the linear model's static equilibrium (the nonlinear model has none)
    #[arg(long, allow_hyphen_values = true, value_name = "ACCELERATION", default_value = "9.80665m/s^2",
          value_parser = quantity_parser(Quantity::Acceleration, 0.0, false, "9.81m/s^2"))]
    pub gravity: Given,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Options of `unbalance-response`, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceCliOptions {
    pub speeds: Vec<f64>,
    pub study: Option<Study>,
    pub unbalance_scale: f64,
    pub shape: ShapeAt,
    pub linear: LinearReference,
    pub csv: Option<String>,
    pub gravity: f64,
}

pub fn unbalance_options(a: &UnbalanceArgs) -> Result<UnbalanceCliOptions, CliError> {
    if a.speeds.values[0] <= 0.0 {
        return Err(CliError::Usage(format!(
            "invalid value '{}' for '--speeds <START:STOP:COUNT>': the start must be greater than 0 (a film has no load capacity at rest), e.g. 10000rpm:150000rpm:29",
            a.speeds.text
        )));
    }
    Ok(UnbalanceCliOptions {
        speeds: a.speeds.values.clone(),
        study: a.study.0,
        unbalance_scale: a.overrides.unbalance_scale.unwrap_or(1.0),
        shape: a
            .shape_speed
            .as_ref()
            .map_or(ShapeAt::LargestResponse, |g| ShapeAt::Speed(g.si)),
        linear: a.linear,
        csv: a.csv.clone(),
        gravity: a.gravity.si,
    })
}

pub fn run_unbalance_response(a: &UnbalanceArgs) -> Result<Report, CliError> {
    let o = unbalance_options(a)?;
    let mut model = load_model(&a.common)?;
    if let Some(study) = o.study {
        model = study
            .apply(&model)
            .map_err(|e| CliError::Model(e.to_string()))?;
    }
    // The unbalance scale is the analysis's own option (it reports it).
    let model = a.overrides.apply(model, true)?;
    if model.unbalances.is_empty() {
        return Err(CliError::Model(format!(
            "model '{}' has no unbalance: add [[unbalance]] entries or use --study baseline",
            model.name
        )));
    }
    let result = unbalance_response(
        &model,
        &o.speeds,
        &UnbalanceResponseOptions {
            unbalance_scale: o.unbalance_scale,
            gravity: o.gravity,
            linear: o.linear,
            shape: o.shape,
            ..Default::default()
        },
    )
    .map_err(|e| CliError::Analysis(e.to_string()))?;
    if let Some(path) = &o.csv {
        std::fs::write(path, csv(&model, &result))
            .map_err(|e| CliError::Output(format!("cannot write CSV to '{path}': {e}")))?;
    }
    Ok(unbalance_report(&model, &result, o.study))
}

fn status_name(s: SolveStatus) -> &'static str {
    match s {
        SolveStatus::Converged => "converged",
        SolveStatus::NoConvergence => "no convergence",
        SolveStatus::BeyondFilmRange => "beyond film range",
    }
}

fn status_key(s: SolveStatus) -> &'static str {
    match s {
        SolveStatus::Converged => "converged",
        SolveStatus::NoConvergence => "no_convergence",
        SolveStatus::BeyondFilmRange => "beyond_film_range",
    }
}

fn linear_name(l: LinearReference) -> &'static str {
    match l {
        LinearReference::StaticEquilibrium => "static equilibrium",
        LinearReference::Centred => "centred films, no gravity",
        LinearReference::Off => "off",
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| fixed(v, digits))
}

fn probe_json(p: &ProbeOrbit) -> Value {
    json!({
        "name": p.name,
        "z": num(p.z),
        "radius": num(p.radius),
        "pp": num(p.pp),
        "pp_mil": num(p.pp_mil),
        "phase": num(p.phase),
    })
}

fn bearing_json(b: &BearingOrbit) -> Value {
    json!({
        "name": b.name,
        "inner_eccentricity": b.inner_eccentricity.map(num),
        "outer_eccentricity": b.outer_eccentricity.map(num),
        "ring_speed_ratio": b.ring_speed_ratio.map(num),
        "transmitted_force": num(b.transmitted_force),
        "friction_power": num(b.friction_power),
        "beyond_film_range": b.beyond_film_range,
    })
}

pub fn unbalance_report(model: &RotorModel, r: &UnbalanceResponse, study: Option<Study>) -> Report {
    let study_text = study.map_or(String::new(), |s| format!(", study {}", s.name()));
    let mut text = format!(
        "Synchronous unbalance response of '{}'{study_text}, unbalance x {}\n\
         nonlinear: harmonic balance on the circular forward orbit, no gravity; linear: {}\n\
         pp = maximum orbit diameter [mil], nonlinear / linear\n\n",
        model.name,
        r.unbalance_scale,
        linear_name(r.linear_reference),
    );
    text.push_str(&simulated::text(model));
    text.push('\n');
    let probes: Vec<String> = model.probes.iter().map(|p| p.name.clone()).collect();
    let headers: Vec<String> = probes.iter().map(|n| format!("{n} pp")).collect();
    let mut columns = vec![("speed rpm", Align::Right), ("nonlinear", Align::Left)];
    columns.extend(headers.iter().map(|h| (h.as_str(), Align::Right)));
    let mut t = Table::new(&columns);
    for p in &r.points {
        let mut cells = vec![
            fixed(p.speed_rpm, 0),
            status_name(p.nonlinear.status).into(),
        ];
        for i in 0..probes.len() {
            let nl = p.nonlinear.probes.get(i).map(|o| o.pp_mil);
            let lin = p
                .linear
                .as_ref()
                .and_then(|l| l.probes.get(i))
                .map(|o| o.pp_mil);
            cells.push(format!("{} / {}", opt(nl, 3), opt(lin, 3)));
        }
        t.row(cells);
    }
    text.push_str(&t.render());

    let bearings: Vec<String> = model.bearings.iter().map(|b| b.name.clone()).collect();
    text.push_str(
        "\nBearings on the nonlinear orbit: eccentricity ratio inner/outer film, ring speed ratio,\n\
         force to the housing [N] nonlinear / linear, friction power [W]\n",
    );
    let bh: Vec<String> = bearings
        .iter()
        .flat_map(|n| {
            [
                format!("{n} ecc"),
                format!("{n} RSR"),
                format!("{n} force"),
                format!("{n} W"),
            ]
        })
        .collect();
    let mut columns = vec![("speed rpm", Align::Right)];
    columns.extend(bh.iter().map(|h| (h.as_str(), Align::Right)));
    let mut t = Table::new(&columns);
    for p in &r.points {
        let mut cells = vec![fixed(p.speed_rpm, 0)];
        for i in 0..bearings.len() {
            let b = p.nonlinear.bearings.get(i);
            let lin = p
                .linear
                .as_ref()
                .and_then(|l| l.bearings.get(i))
                .map(|b| b.transmitted_force);
            cells.push(match b {
                Some(b) => format!(
                    "{}/{}",
                    opt(b.inner_eccentricity, 3),
                    opt(b.outer_eccentricity, 3)
                ),
                None => "-".into(),
            });
            cells.push(opt(b.and_then(|b| b.ring_speed_ratio), 3));
            cells.push(format!(
                "{} / {}",
                opt(b.map(|b| b.transmitted_force), 1),
                opt(lin, 1)
            ));
            cells.push(opt(b.map(|b| b.friction_power), 1));
        }
        t.row(cells);
    }
    text.push_str(&t.render());
    let failed: Vec<String> = r
        .points
        .iter()
        .filter(|p| p.nonlinear.status != SolveStatus::Converged)
        .map(|p| {
            format!(
                "{:.0} rpm ({})",
                p.speed_rpm,
                status_name(p.nonlinear.status)
            )
        })
        .collect();
    if !failed.is_empty() {
        text.push_str(&format!(
            "\nwarning: no nonlinear amplitudes at {}\n",
            failed.join(", ")
        ));
    }
    for p in r.points.iter().filter(|p| p.linear_error.is_some()) {
        text.push_str(&format!(
            "warning: linear response failed at {:.0} rpm: {}\n",
            p.speed_rpm,
            p.linear_error.as_deref().unwrap_or("")
        ));
    }
    if let Some(s) = &r.shape {
        text.push_str(&format!(
            "\nDeflected shape at {:.0} rpm: nonlinear {}",
            rpm(s.speed_rad_s),
            status_name(s.status)
        ));
        if let Some((i, rmax)) = s
            .radius
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
        {
            text.push_str(&format!(
                ", largest orbit radius {:.3} mil at z = {:.1} mm",
                rmax / M_PER_MIL,
                s.station_z[i] * 1e3
            ));
        }
        text.push('\n');
    }

    let json = json!({
        "model": model.name,
        "study": study.map(|s| s.name()),
        "simulated": simulated::json(model),
        "unbalance_scale": num(r.unbalance_scale),
        "nonlinear_model": "harmonic balance, circular synchronous forward orbit",
        "nonlinear_gravity": num(r.nonlinear_gravity),
        "linear_reference": match r.linear_reference {
            LinearReference::StaticEquilibrium => "static_equilibrium",
            LinearReference::Centred => "centred",
            LinearReference::Off => "off",
        },
        "linear_gravity": num(r.linear_gravity),
        "units": {"length": "m", "pp_mil": "mil", "force": "N", "power": "W", "angle": "rad",
                  "speed": "rad/s"},
        "points": r.points.iter().map(|p| json!({
            "speed_rpm": num(p.speed_rpm),
            "speed_rad_s": num(p.speed_rad_s),
            "nonlinear": {
                "status": status_key(p.nonlinear.status),
                "converged": p.nonlinear.status == SolveStatus::Converged,
                "iterations": p.nonlinear.iterations,
                "residual": num(p.nonlinear.residual),
                "probes": p.nonlinear.probes.iter().map(probe_json).collect::<Vec<_>>(),
                "bearings": p.nonlinear.bearings.iter().map(bearing_json).collect::<Vec<_>>(),
            },
            "linear": p.linear.as_ref().map(|l| json!({
                "probes": l.probes.iter().map(probe_json).collect::<Vec<_>>(),
                "bearings": l.bearings.iter().map(|b| json!({
                    "name": b.name,
                    "transmitted_force": num(b.transmitted_force),
                })).collect::<Vec<_>>(),
            })),
            "linear_error": p.linear_error,
        })).collect::<Vec<_>>(),
        "shape": r.shape.as_ref().map(|s| json!({
            "speed_rpm": num(rpm(s.speed_rad_s)),
            "speed_rad_s": num(s.speed_rad_s),
            "status": status_key(s.status),
            "station_z": s.station_z.iter().copied().map(num).collect::<Vec<_>>(),
            "radius": s.radius.iter().copied().map(num).collect::<Vec<_>>(),
            "phase": s.phase.iter().copied().map(num).collect::<Vec<_>>(),
            "linear_radius": s.linear_radius.iter().copied().map(num).collect::<Vec<_>>(),
        })),
    });

    Report {
        text,
        json,
        plot: Some(plot(model, r)),
    }
}

fn plot(model: &RotorModel, r: &UnbalanceResponse) -> String {
    let mut amp = Figure::new(
        "Unbalance response",
        Axis::linear("Rotor speed", "rpm"),
        Axis::linear("Max orbit diameter pp", "mil"),
    )
    .subtitle("solid: nonlinear (harmonic balance); dashed: linear")
    .legend(LegendPosition::TopLeft);
    for (i, probe) in model.probes.iter().enumerate() {
        let (x, y): (Vec<f64>, Vec<f64>) = r
            .points
            .iter()
            .filter_map(|p| p.nonlinear.probes.get(i).map(|o| (p.speed_rpm, o.pp_mil)))
            .unzip();
        if !x.is_empty() {
            amp.line(
                LineSeries::new(&probe.name, x, y)
                    .colour(palette(i))
                    .marker(Marker::Circle, 3.0),
            );
        }
        let (x, y): (Vec<f64>, Vec<f64>) = r
            .points
            .iter()
            .filter_map(|p| {
                p.linear
                    .as_ref()
                    .and_then(|l| l.probes.get(i))
                    .map(|o| (p.speed_rpm, o.pp_mil))
            })
            .unzip();
        if !x.is_empty() {
            amp.line(
                LineSeries::new(&format!("{} linear", probe.name), x, y)
                    .colour(palette(i))
                    .dash(Dash::Dashed),
            );
        }
    }
    let mut figures = vec![amp];
    if let Some(s) = &r.shape {
        let mut fig = Figure::new(
            "Deflected shape",
            Axis::linear("Axial position", "mm"),
            Axis::linear("Orbit radius", "mil"),
        )
        .subtitle(&format!("{:.0} rpm", rpm(s.speed_rad_s)))
        .legend(LegendPosition::TopRight);
        let z: Vec<f64> = s.station_z.iter().map(|z| z * 1e3).collect();
        if !s.radius.is_empty() {
            fig.line(
                LineSeries::new(
                    "nonlinear",
                    z.clone(),
                    s.radius.iter().map(|v| v / M_PER_MIL).collect(),
                )
                .colour(palette(0))
                .marker(Marker::Circle, 3.0),
            );
        }
        if !s.linear_radius.is_empty() {
            fig.line(
                LineSeries::new(
                    "linear",
                    z.clone(),
                    s.linear_radius.iter().map(|v| v / M_PER_MIL).collect(),
                )
                .colour(palette(1))
                .dash(Dash::Dashed),
            );
        }
        if !s.phase.is_empty() {
            let mut ph = Figure::new(
                "Orbit phase",
                Axis::linear("Axial position", "mm"),
                Axis::linear("Phase (nonlinear)", "deg"),
            )
            .subtitle(&format!(
                "{:.0} rpm, relative to the rotor angle",
                rpm(s.speed_rad_s)
            ));
            ph.line(LineSeries::new("phase", z, unwrapped_degrees(&s.phase)).colour(palette(2)));
            figures.push(fig);
            figures.push(ph);
        } else {
            figures.push(fig);
        }
    }
    panels_svg(
        &format!("{}: synchronous unbalance response", model.name),
        &figures,
        figures.len().min(3),
    )
}

/// Phase along the shaft in degrees without the +-180 deg jumps (continuous for the plot).
fn unwrapped_degrees(phase: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(phase.len());
    for &p in phase {
        let mut d = p.to_degrees();
        if let Some(&prev) = out.last() {
            d += 360.0 * ((prev - d) / 360.0).round();
        }
        out.push(d);
    }
    out
}

/// Per-speed results as CSV, SI units (pp in m, forces in N, power in W).
fn csv(model: &RotorModel, r: &UnbalanceResponse) -> String {
    let mut head = vec!["speed_rpm".to_string(), "status".to_string()];
    for p in &model.probes {
        head.push(format!("{}_pp_nonlinear_m", p.name));
        head.push(format!("{}_pp_linear_m", p.name));
    }
    for b in &model.bearings {
        for k in [
            "inner_eccentricity",
            "outer_eccentricity",
            "ring_speed_ratio",
            "force_nonlinear_n",
            "force_linear_n",
            "friction_power_w",
        ] {
            head.push(format!("{}_{k}", b.name));
        }
    }
    let cell = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
    let mut out = head.join(",");
    out.push('\n');
    for p in &r.points {
        let mut row = vec![
            format!("{}", p.speed_rpm),
            status_key(p.nonlinear.status).into(),
        ];
        for i in 0..model.probes.len() {
            row.push(cell(p.nonlinear.probes.get(i).map(|o| o.pp)));
            row.push(cell(
                p.linear
                    .as_ref()
                    .and_then(|l| l.probes.get(i))
                    .map(|o| o.pp),
            ));
        }
        for i in 0..model.bearings.len() {
            let b = p.nonlinear.bearings.get(i);
            row.push(cell(b.and_then(|b| b.inner_eccentricity)));
            row.push(cell(b.and_then(|b| b.outer_eccentricity)));
            row.push(cell(b.and_then(|b| b.ring_speed_ratio)));
            row.push(cell(b.map(|b| b.transmitted_force)));
            row.push(cell(
                p.linear
                    .as_ref()
                    .and_then(|l| l.bearings.get(i))
                    .map(|b| b.transmitted_force),
            ));
            row.push(cell(b.map(|b| b.friction_power)));
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}
