//! `transient` and `runup`: the nonlinear simulator run through `turborotor::study`, reported as a
//! table, JSON (docs/cli.md) and SVG. No physics and no signal processing here.

use clap::Args;
use serde_json::{json, Value};

use super::args::{quantity_parser, sweep_parser, Given, Spacing, Sweep};
use super::commands::{load_model, CommonArgs, Report};
use super::error::CliError;
use super::overrides::ModelOverrides;
use super::progress::Progress;
use super::simulated;
use super::table::{fixed, Align, Table};
use crate::plot::{panels_svg, Axis, Colour, Dash, Figure, LegendPosition, LineSeries, Waterfall};
use turborotor::model::RotorModel;
use turborotor::results::AnalysisOptions;
use turborotor::study::{
    run_constant_speed_with_progress, run_up_with_progress, LineSummary, RunSettings, RunSummary,
    RunupResult, RunupSettings, SpeedProfile, StartPoint, Study, StudyError, TransientRun,
    MIN_REVOLUTIONS, M_PER_MIL,
};
use turborotor::transient::{SimSettings, MAX_SHAFT_SPEED};
use turborotor::units::Quantity;

const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;
const DURATION_RANGE: (f64, f64) = (1e-3, 5.0);
const SAMPLE_RANGE: (f64, f64) = (1e-7, 1e-3);
/// Fewest samples per revolution at the (top) speed.
const SAMPLES_PER_REV: f64 = 8.0;
/// Runs shorter than this many simulated seconds show no progress bar (they end in moments).
const PROGRESS_FROM_DURATION: f64 = 0.2;

fn time(text: &str) -> Result<Given, String> {
    let g = quantity_parser(Quantity::Time, 0.0, true, "0.1s")(text)?;
    if !(DURATION_RANGE.0..=DURATION_RANGE.1).contains(&g.si) {
        return Err(format!(
            "expected a time from {} to {}",
            seconds(DURATION_RANGE.0),
            seconds(DURATION_RANGE.1)
        ));
    }
    Ok(g)
}

fn sample_time(text: &str) -> Result<Given, String> {
    let g = quantity_parser(Quantity::Time, 0.0, true, "10us")(text)?;
    if !(SAMPLE_RANGE.0..=SAMPLE_RANGE.1).contains(&g.si) {
        return Err(format!(
            "expected a time from {} to {}",
            seconds(SAMPLE_RANGE.0),
            seconds(SAMPLE_RANGE.1)
        ));
    }
    Ok(g)
}

/// `--study NAME`: a preset of the source paper, or `none` (the model as given, the default).
pub fn study_name(text: &str) -> Result<StudyChoice, String> {
    if text == "none" {
        return Ok(StudyChoice(None));
    }
    Study::from_name(text)
        .map(|s| StudyChoice(Some(s)))
        .ok_or_else(|| format!("expected none or one of {}", Study::names()))
}

/// The preset chosen with `--study` (None: the model as given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StudyChoice(pub Option<Study>);

fn start_point(text: &str) -> Result<StartPoint, String> {
    match text {
        "centred" | "centered" => Ok(StartPoint::Centred),
        "equilibrium" => Ok(StartPoint::StaticEquilibrium),
        _ => Err("expected centred or equilibrium".into()),
    }
}

fn profile(text: &str) -> Result<SpeedProfile, String> {
    match text {
        "stepped" => Ok(SpeedProfile::Stepped),
        "ramp" => Ok(SpeedProfile::Ramp),
        _ => Err("expected stepped or ramp".into()),
    }
}

fn file_name(text: &str) -> Result<String, String> {
    if text.is_empty() {
        Err("expected a file name".into())
    } else {
        Ok(text.to_string())
    }
}

pub const STUDY_HELP: &str = "source-paper preset applied to the model before the overrides: none (the model as given), baseline, clearance-3-6, seized-compressor, seized-turbine, balanced (what each changes: docs/cli.md)";

#[derive(Args, Debug, Clone)]
pub struct TransientArgs {
    /// constant shaft speed, above 0 and at most 477465 rpm (50000 rad/s)
    #[arg(long, allow_hyphen_values = true, value_name = "SPEED", default_value = "100000rpm",
          value_parser = quantity_parser(Quantity::AngularSpeed, 0.0, true, "100000rpm"))]
    pub speed: Given,
    /// simulated time from the start point, 1 ms to 5 s (at least 24 revolutions)
    #[arg(long, allow_hyphen_values = true, value_name = "TIME", default_value = "0.1s", value_parser = time)]
    pub duration: Given,
    /// initial state: centred (straight shaft, centred journals and rings) or equilibrium (the static equilibrium on the films at the speed)
    #[arg(long, value_name = "POINT", default_value = "centred", value_parser = start_point)]
    pub start: StartPoint,
    /// sampling interval, 0.1 us to 1 ms and at least 8 samples per revolution
    #[arg(long, allow_hyphen_values = true, value_name = "TIME", default_value = "10us", value_parser = sample_time)]
    pub sample: Given,
    #[arg(long, value_name = "NAME", default_value = "none", value_parser = study_name, help = STUDY_HELP)]
    pub study: StudyChoice,
    /// also write the sampled time series (probes and bearings, SI units) to FILE
    #[arg(long, value_name = "FILE", value_parser = file_name)]
    pub csv: Option<String>,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct RunupArgs {
    /// speed steps, one constant-speed block each (BLOCKS 2 to 200)
    #[arg(long, allow_hyphen_values = true, value_name = "START:STOP:BLOCKS", default_value = "10000rpm:130000rpm:13",
          value_parser = sweep_parser(Quantity::AngularSpeed, Spacing::Linear, "10000rpm:130000rpm:13", 200))]
    pub speeds: Sweep,
    /// total simulated time, split evenly over the blocks, 1 ms to 5 s
    #[arg(long, allow_hyphen_values = true, value_name = "TIME", default_value = "0.5s", value_parser = time)]
    pub duration: Given,
    /// sampling interval, 0.1 us to 1 ms and at least 8 samples per revolution at the top speed
    #[arg(long, allow_hyphen_values = true, value_name = "TIME", default_value = "10us", value_parser = sample_time)]
    pub sample: Given,
    #[arg(long, value_name = "NAME", default_value = "none", value_parser = study_name, help = STUDY_HELP)]
    pub study: StudyChoice,
    /// stepped (constant speed per block, a step between blocks) or ramp (one linear ramp over the duration, blocks labelled with their mean speed)
    #[arg(long, value_name = "PROFILE", default_value = "stepped", value_parser = profile)]
    pub profile: SpeedProfile,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

fn invalid(option: &str, value: &str, expected: &str) -> CliError {
    CliError::Usage(format!(
        "invalid value '{value}' for '--{option}': {expected}"
    ))
}

fn seconds(v: f64) -> String {
    // Three decimals of the unit shown: enough to act on, without float noise.
    let r = |x: f64| (x * 1e3).round() / 1e3;
    if v >= 1.0 {
        format!("{} s", r(v))
    } else if v >= 1e-3 {
        format!("{} ms", r(v * 1e3))
    } else {
        format!("{} us", r(v * 1e6))
    }
}

/// The model as given, or with the preset, then the overrides.
fn simulated_model(
    common: &CommonArgs,
    study: StudyChoice,
    overrides: &ModelOverrides,
) -> Result<RotorModel, CliError> {
    let mut model = load_model(common)?;
    if let Some(s) = study.0 {
        model = s
            .apply(&model)
            .map_err(|e| CliError::Model(e.to_string()))?;
    }
    overrides.apply(model, false)
}

fn sample_vs_speed(sample: &Given, top_speed: f64) -> Result<(), CliError> {
    let longest = 2.0 * std::f64::consts::PI / top_speed / SAMPLES_PER_REV;
    if sample.si > longest {
        return Err(invalid(
            "sample <TIME>",
            &sample.text,
            &format!(
                "expected at most {} ({SAMPLES_PER_REV} samples per revolution at {:.0} rpm)",
                seconds(longest),
                top_speed / RAD_S_PER_RPM
            ),
        ));
    }
    Ok(())
}

fn study_error(e: StudyError) -> CliError {
    match e {
        StudyError::Model(m) => CliError::Model(m),
        other => CliError::Analysis(other.to_string()),
    }
}

/// Options of `transient`, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientOptions {
    pub speed: f64,
    pub duration: f64,
    pub sample: f64,
    pub study: Option<Study>,
    pub csv: Option<String>,
    pub start: StartPoint,
}

pub fn transient_options(a: &TransientArgs) -> Result<TransientOptions, CliError> {
    let speed = a.speed.si;
    if speed > MAX_SHAFT_SPEED {
        return Err(invalid(
            "speed <SPEED>",
            &a.speed.text,
            &format!(
                "expected a speed above 0 and at most {:.0} rpm",
                MAX_SHAFT_SPEED / RAD_S_PER_RPM
            ),
        ));
    }
    let duration = a.duration.si;
    let revs = duration * speed / (2.0 * std::f64::consts::PI);
    if revs < MIN_REVOLUTIONS {
        return Err(invalid(
            "duration <TIME>",
            &a.duration.text,
            &format!(
                "{revs:.1} revolutions at {:.0} rpm; the start-up analysis needs at least {MIN_REVOLUTIONS} ({:.4} s)",
                speed / RAD_S_PER_RPM,
                MIN_REVOLUTIONS * 2.0 * std::f64::consts::PI / speed
            ),
        ));
    }
    sample_vs_speed(&a.sample, speed)?;
    Ok(TransientOptions {
        speed,
        duration,
        sample: a.sample.si,
        study: a.study.0,
        csv: a.csv.clone(),
        start: a.start,
    })
}

pub fn run_transient(a: &TransientArgs) -> Result<Report, CliError> {
    let o = transient_options(a)?;
    let model = simulated_model(&a.common, a.study, &a.overrides)?;
    let progress = Progress::new(
        a.common.progress() && o.duration >= PROGRESS_FROM_DURATION,
        "transient",
    );
    let started = std::time::Instant::now();
    let run = run_constant_speed_with_progress(
        &model,
        &RunSettings {
            speed: o.speed,
            duration: o.duration,
            sample: o.sample,
            sim: SimSettings {
                ..Default::default()
            },
            analysis: AnalysisOptions::default(),
            start: o.start,
        },
        &mut |f: f64| progress.set(f),
    )
    .map_err(study_error)?;
    let wall = started.elapsed().as_secs_f64();
    drop(progress);
    if let Some(path) = &o.csv {
        std::fs::write(path, run.series.to_csv()).map_err(|e| {
            CliError::Output(format!("cannot write the time series to '{path}': {e}"))
        })?;
    }
    let mut report = transient_report(&run, &model, o.study);
    report.text.push_str(&real_time_line(o.duration, wall));
    Ok(report)
}

fn line_cell(l: &LineSummary) -> String {
    format!(
        "{:.3}x {} {:.3} mil",
        l.order,
        if l.order >= 0.0 { "F" } else { "B" },
        l.amplitude_mil
    )
}

/// "study 'NAME' (what it is)" or "the model as given".
fn study_label(study: Option<Study>) -> String {
    match study {
        Some(s) => format!("study '{}' ({})", s.name(), s.description()),
        None => "the model as given".into(),
    }
}

fn study_short(study: Option<Study>) -> String {
    study.map_or("model as given".into(), |s| format!("study {}", s.name()))
}

pub fn transient_report(run: &TransientRun, model: &RotorModel, study: Option<Study>) -> Report {
    let s: &RunSummary = &run.summary;
    let mut text = format!(
        "Transient of '{}', {}, {:.0} rpm from the {}: {} s simulated ({:.1} revolutions), sampled every {}\n\n",
        s.model,
        study_label(study),
        s.speed_rpm,
        match s.start {
            StartPoint::Centred => "centred rotor",
            StartPoint::StaticEquilibrium => "static equilibrium",
        },
        s.duration_s,
        s.revolutions,
        seconds(s.sample_s)
    );
    text.push_str(&simulated::text(model));
    text.push('\n');
    text.push_str("Probes after the start-up transient (pp = maximum orbit diameter, the widest peak-to-peak):\n");
    let mut t = Table::new(&[
        ("probe", Align::Left),
        ("pp mil", Align::Right),
        ("x pp mil", Align::Right),
        ("y pp mil", Align::Right),
        ("settled at rev", Align::Right),
        ("orbit", Align::Left),
        ("dominant line", Align::Left),
        ("sub-synchronous", Align::Left),
    ]);
    for p in &s.probes {
        t.row(vec![
            p.name.clone(),
            fixed(p.pp_mil, 3),
            fixed(p.x_pp_mil, 3),
            fixed(p.y_pp_mil, 3),
            if p.settled {
                fixed(p.settle_revolutions, 1)
            } else {
                "not settled".into()
            },
            serde_json::to_value(p.limit_cycle.state)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default(),
            p.dominant_frequencies
                .first()
                .map(line_cell)
                .unwrap_or("-".into()),
            p.subsynchronous
                .as_ref()
                .map(line_cell)
                .unwrap_or("-".into()),
        ]);
    }
    text.push_str(&t.render());
    text.push_str(&format!(
        "\nBearings from {:.4} s (the latest settle time of the probes and of the torque-balance ring spins):\n",
        s.analysed_from_s
    ));
    let mut b = Table::new(&[
        ("bearing", Align::Left),
        ("ring speed ratio", Align::Right),
        ("max force lbf", Align::Right),
        ("max force N", Align::Right),
        ("friction W", Align::Right),
        ("min film in/out um", Align::Right),
        ("max eps in/out", Align::Right),
    ]);
    for r in &s.bearings {
        b.row(vec![
            r.name.clone(),
            fixed(r.ring_speed_ratio_mean, 4),
            fixed(r.max_force_lbf, 2),
            fixed(r.max_force_n, 1),
            fixed(r.friction_power_mean_w, 1),
            format!(
                "{} / {}",
                fixed(r.min_inner_film_m * 1e6, 2),
                fixed(r.min_outer_film_m * 1e6, 2)
            ),
            format!(
                "{} / {}",
                fixed(r.max_inner_eccentricity, 3),
                fixed(r.max_outer_eccentricity, 3)
            ),
        ]);
    }
    text.push_str(&b.render());
    text.push_str(&format!(
        "total friction power {:.1} W\n",
        s.total_friction_power_mean_w
    ));
    for r in &s.rubs {
        text.push_str(&format!(
            "rub '{}': in contact {:.1} % of the time, max force {:.1} N ({:.2} lbf), max penetration {:.2} um, friction {:.1} W\n",
            r.name,
            100.0 * r.contact_fraction,
            r.max_force_n,
            r.max_force_lbf,
            1e6 * r.max_penetration_m,
            r.friction_power_mean_w
        ));
    }
    text.push_str(&match s.limit_cycle_revolutions {
        Some(n) if s.limit_cycle_reached => {
            format!(
                "Stationary orbit (limit cycle) reached at every probe after {n:.1} revolutions\n"
            )
        }
        _ => "Stationary orbit NOT reached at every probe within the run (see the orbit column)\n"
            .into(),
    });
    for r in &s.bearings {
        if let Some(spin) = r.ring_spin {
            text.push_str(&format!(
                "Ring spin of '{}' {} (within {:.1} % of its final ratio from {:.4} s on; mean drift {:.2} % across the window)\n",
                r.name,
                if spin.settled { "settled" } else { "NOT settled" },
                100.0 * turborotor::study::RING_SETTLE_BAND,
                spin.settle_time_s,
                100.0 * spin.drift
            ));
        }
    }
    if let Some(d) = s.suggested_duration_s {
        text.push_str(&format!(
            "The run is too short to settle: try --duration {d}s or longer\n"
        ));
    }
    text.push_str(&format!(
        "\nWhirl lines at {} (+ forward, - backward):\n",
        s.reference_probe
    ));
    let mut l = Table::new(&[
        ("#", Align::Right),
        ("Hz", Align::Right),
        ("cpm", Align::Right),
        ("order", Align::Right),
        ("direction", Align::Left),
        ("amplitude mil", Align::Right),
    ]);
    for (i, line) in s.dominant_frequencies.iter().enumerate() {
        l.row(vec![
            (i + 1).to_string(),
            fixed(line.frequency_hz, 1),
            fixed(line.frequency_cpm, 0),
            fixed(line.order, 4),
            line.direction.name().to_string(),
            fixed(line.amplitude_mil, 4),
        ]);
    }
    text.push_str(&l.render());

    let mut json = serde_json::to_value(s).unwrap_or(Value::Null);
    if let Some(map) = json.as_object_mut() {
        map.insert("study".into(), json!(study.map(Study::name)));
        map.insert(
            "study_description".into(),
            json!(study.map(Study::description)),
        );
        map.insert("simulated".into(), simulated::json(model));
    }
    Report {
        text,
        json,
        plot: Some(transient_plot(run, study)),
    }
}

/// At most `max` evenly spread points of (x, y).
fn decimate(x: &[f64], y: &[f64], max: usize) -> (Vec<f64>, Vec<f64>) {
    let n = x.len().min(y.len());
    let step = n.div_ceil(max.max(1)).max(1);
    (
        x[..n].iter().step_by(step).copied().collect(),
        y[..n].iter().step_by(step).copied().collect(),
    )
}

fn transient_plot(run: &TransientRun, study: Option<Study>) -> String {
    let s = &run.summary;
    let ser = &run.series;
    let mut figures = Vec::new();
    for (i, p) in s.probes.iter().enumerate() {
        let a = &run.analyses[i];
        let from = a.settling.start_index;
        let to_mil = |v: &[f64]| v.iter().map(|m| m / M_PER_MIL).collect::<Vec<f64>>();
        let (x, y) = (to_mil(&ser.probe_x[i]), to_mil(&ser.probe_y[i]));
        let (lo_x, hi_x) = x[from..]
            .iter()
            .fold((f64::MAX, f64::MIN), |a, &v| (a.0.min(v), a.1.max(v)));
        let (lo_y, hi_y) = y[from..]
            .iter()
            .fold((f64::MAX, f64::MIN), |a, &v| (a.0.min(v), a.1.max(v)));
        // Same span on both axes so the orbit's shape is not distorted.
        let half = 0.6 * (hi_x - lo_x).max(hi_y - lo_y).max(1e-6);
        let (cx, cy) = (0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y));
        let mut f = Figure::new(
            &format!("Orbit at {}", p.name),
            Axis::linear("x", "mil").with_range(cx - half, cx + half),
            Axis::linear("y", "mil").with_range(cy - half, cy + half),
        )
        .size(420.0, 400.0)
        .subtitle(&format!(
            "pp {:.3} mil after {:.0} rev",
            p.pp_mil, p.settle_revolutions
        ))
        .legend(LegendPosition::Hidden);
        let (tx, ty) = decimate(&x[..=from], &y[..=from], 1500);
        f.line(
            LineSeries::new("start-up", tx, ty)
                .colour(Colour(200, 200, 200))
                .width(0.6),
        );
        let (ox, oy) = decimate(&x[from..], &y[from..], 4000);
        f.line(
            LineSeries::new("orbit", ox, oy)
                .colour(Colour(20, 60, 150))
                .width(0.8),
        );
        figures.push(f);
    }
    let running = s.running_hz;
    let f_max = 1.5
        * s.probes
            .iter()
            .flat_map(|p| p.dominant_frequencies.iter().map(|l| l.frequency_hz.abs()))
            .fold(running, f64::max);
    let mut spec = Figure::new(
        "Whirl spectrum (z = x + iy)",
        Axis::linear("Frequency (+ forward, - backward)", "Hz").with_range(-f_max, f_max),
        Axis::linear("Amplitude", "mil"),
    )
    .size(420.0, 400.0)
    .subtitle("after the start-up transient, Hann window")
    .legend(LegendPosition::TopLeft);
    for (i, p) in s.probes.iter().enumerate() {
        let from = run.analyses[i].spectrum_start_index;
        if let Ok(sp) = turborotor::results::whirl_spectrum(
            &ser.probe_x[i][from..],
            &ser.probe_y[i][from..],
            s.sample_s,
        ) {
            let (f, a): (Vec<f64>, Vec<f64>) = sp
                .frequency_hz
                .iter()
                .zip(&sp.amplitude)
                .filter(|(f, _)| f.abs() <= f_max)
                .map(|(f, a)| (*f, a / M_PER_MIL))
                .unzip();
            spec.line(LineSeries::new(&p.name, f, a).width(1.0));
        }
    }
    spec.vline(running, "1x", Colour::DARK_GREY, Dash::Dashed);
    spec.vline(-running, "-1x", Colour::DARK_GREY, Dash::Dotted);
    figures.push(spec);
    panels_svg(
        &format!(
            "{}: {}, {:.0} rpm, {} s",
            s.model,
            study_short(study),
            s.speed_rpm,
            s.duration_s
        ),
        &figures,
        3,
    )
}

/// Options of `runup`, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct RunupOptions {
    pub speeds: Vec<f64>,
    pub duration: f64,
    pub sample: f64,
    pub study: Option<Study>,
    pub profile: SpeedProfile,
}

pub fn runup_options(a: &RunupArgs) -> Result<RunupOptions, CliError> {
    let speeds = a.speeds.values.clone();
    let (lo, hi) = (speeds[0], speeds[speeds.len() - 1]);
    if lo <= 0.0 || hi > MAX_SHAFT_SPEED {
        return Err(invalid(
            "speeds <START:STOP:BLOCKS>",
            &a.speeds.text,
            &format!(
                "expected speeds above 0 and at most {:.0} rpm",
                MAX_SHAFT_SPEED / RAD_S_PER_RPM
            ),
        ));
    }
    let duration = a.duration.si;
    sample_vs_speed(&a.sample, hi)?;
    let block = duration / speeds.len() as f64;
    let revs = block * 0.75 * lo / (2.0 * std::f64::consts::PI);
    if revs < turborotor::study::MIN_BLOCK_REVOLUTIONS {
        let need =
            turborotor::study::MIN_BLOCK_REVOLUTIONS * 2.0 * std::f64::consts::PI / lo / 0.75
                * speeds.len() as f64;
        return Err(invalid(
            "duration <TIME>",
            &a.duration.text,
            &format!(
                "{revs:.1} analysed revolutions per block at {:.0} rpm; at least {} are needed ({need:.3} s with {} blocks)",
                lo / RAD_S_PER_RPM,
                turborotor::study::MIN_BLOCK_REVOLUTIONS,
                speeds.len()
            ),
        ));
    }
    Ok(RunupOptions {
        speeds,
        duration,
        sample: a.sample.si,
        study: a.study.0,
        profile: a.profile,
    })
}

pub fn run_runup(a: &RunupArgs) -> Result<Report, CliError> {
    let o = runup_options(a)?;
    let model = simulated_model(&a.common, a.study, &a.overrides)?;
    let progress = Progress::new(a.common.progress(), "runup");
    let started = std::time::Instant::now();
    let result = run_up_with_progress(
        &model,
        &RunupSettings {
            start_speed: o.speeds[0],
            end_speed: o.speeds[o.speeds.len() - 1],
            duration: o.duration,
            blocks: o.speeds.len(),
            sample: o.sample,
            skip_fraction: 0.25,
            sim: SimSettings {
                ..Default::default()
            },
            lines: Default::default(),
            profile: o.profile,
        },
        &mut |f: f64| progress.set(f),
    )
    .map_err(study_error)?;
    let wall = started.elapsed().as_secs_f64();
    drop(progress);
    let mut report = runup_report(&result, &model, o.study);
    report.text.push_str(&real_time_line(o.duration, wall));
    Ok(report)
}

/// The run's wall time and real-time factor, for the end of a report.
fn real_time_line(simulated: f64, wall: f64) -> String {
    format!(
        "\nComputed in {wall:.2} s of wall time: {:.1}x real time (integration and analysis)\n",
        simulated / wall.max(1e-9)
    )
}

pub fn runup_report(r: &RunupResult, model: &RotorModel, study: Option<Study>) -> Report {
    let mut text = format!(
        "Run-up of '{}', {}: {} {} over {} s, spectra at {} (last 75 % of each block)\n\n",
        r.model,
        study_label(study),
        r.blocks.len(),
        match r.profile {
            SpeedProfile::Stepped => "constant-speed blocks",
            SpeedProfile::Ramp => "blocks of one linear ramp (speeds: block means)",
        },
        r.duration_s,
        r.probe
    );
    text.push_str(&simulated::text(model));
    text.push('\n');
    let mut t = Table::new(&[
        ("speed rpm", Align::Right),
        ("1x mil", Align::Right),
        ("sub-sync order", Align::Right),
        ("sub-sync cpm", Align::Right),
        ("direction", Align::Left),
        ("sub-sync mil", Align::Right),
        ("lines", Align::Right),
    ]);
    for b in &r.blocks {
        let (order, cpm, dir, amp) = match &b.subsynchronous {
            Some(l) => (
                fixed(l.order, 3),
                fixed(l.frequency_cpm.abs(), 0),
                l.direction.name().to_string(),
                fixed(l.amplitude_mil, 3),
            ),
            None => ("-".into(), "-".into(), "-".into(), "-".into()),
        };
        t.row(vec![
            fixed(b.speed_rpm, 0),
            b.synchronous
                .map_or("-".into(), |l| fixed(l.amplitude_mil, 3)),
            order,
            cpm,
            dir,
            amp,
            b.lines.len().to_string(),
        ]);
    }
    text.push_str(&t.render());
    let mut json = serde_json::to_value(r).unwrap_or(Value::Null);
    if let Some(map) = json.as_object_mut() {
        map.insert("study".into(), json!(study.map(Study::name)));
        map.insert("simulated".into(), simulated::json(model));
    }
    Report {
        text,
        json,
        plot: Some(runup_plot(r, study)),
    }
}

fn runup_plot(r: &RunupResult, study: Option<Study>) -> String {
    let top_hz =
        r.blocks.iter().map(|b| b.speed_rad_s).fold(0.0, f64::max) / (2.0 * std::f64::consts::PI);
    let f_max = 1.3 * top_hz;
    let keep: Vec<usize> = (0..r.frequency_hz.len())
        .filter(|&k| r.frequency_hz[k].abs() <= f_max)
        .collect();
    let x: Vec<f64> = keep.iter().map(|&k| r.frequency_hz[k]).collect();
    let rows: Vec<(f64, Vec<f64>)> = r
        .blocks
        .iter()
        .map(|b| {
            (
                b.speed_rpm,
                keep.iter()
                    .map(|&k| b.amplitude.get(k).map_or(f64::NAN, |a| a / M_PER_MIL))
                    .collect(),
            )
        })
        .collect();
    let mut fig = Figure::new(
        &format!("Run-up waterfall at {}", r.probe),
        Axis::linear("Whirl frequency (+ forward, - backward)", "Hz").with_range(-f_max, f_max),
        Axis::linear(
            "Shaft speed (trace baseline); trace height = amplitude",
            "rpm",
        ),
    )
    .subtitle(&format!(
        "{}, {}; dashed: 1x and 0.5x",
        r.model,
        study_short(study)
    ))
    .legend(LegendPosition::TopLeft);
    fig.waterfall(Waterfall::new(x, rows, 2.5));
    let speeds: Vec<f64> = r.blocks.iter().map(|b| b.speed_rpm).collect();
    let hz: Vec<f64> = r
        .blocks
        .iter()
        .map(|b| b.speed_rad_s / (2.0 * std::f64::consts::PI))
        .collect();
    fig.line(
        LineSeries::new("1x", hz.clone(), speeds.clone())
            .colour(Colour(200, 40, 40))
            .dash(Dash::Dashed),
    );
    fig.line(
        LineSeries::new("0.5x", hz.iter().map(|h| 0.5 * h).collect(), speeds)
            .colour(Colour(40, 140, 40))
            .dash(Dash::Dashed),
    );
    fig.to_svg()
}
