//! The subcommands' arguments (clap derive) and the runners that turn analysis results into a
//! table, JSON and a plot. No physics here: every number comes from `turborotor::analysis`.

use clap::{Args, Parser, Subcommand};

use super::args::{count_parser, quantity_parser, sweep_parser, Given, Spacing, Sweep};
use super::error::CliError;
use super::overrides::ModelOverrides;
use super::simulated;
use super::study::{RunupArgs, TransientArgs};
use super::unbalance_report::UnbalanceArgs;
use super::wiring;
use turborotor::model::{parse_model_str, ModelFormat, RotorModel, REFERENCE_TURBO_TOML};
use turborotor::units::Quantity;

/// What a subcommand produced.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// Human-readable table(s) for stdout.
    pub text: String,
    /// Machine-readable results (stable schema, see docs/cli.md).
    pub json: serde_json::Value,
    /// SVG document for `--plot`.
    pub plot: Option<String>,
}

const MODES_MAX: usize = 40;

const GENERAL_NOTES: &str =
    "Quantities carry units, e.g. --speed 100000rpm, --bearing-stiffness 25000lbf/in.\n\
Exit codes: 0 success, 2 bad arguments or model file, 1 failure while running.";

/// The command line.
#[derive(Parser, Debug)]
#[command(
    name = "turborotor",
    version,
    about = "rotor dynamics of a turbocharger on floating-bush bearings",
    after_help = GENERAL_NOTES,
    arg_required_else_help = true,
    subcommand_required = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: CommandArgs,
}

#[derive(Subcommand, Debug)]
pub enum CommandArgs {
    /// undamped critical speeds, strain-energy distribution and mode shapes
    #[command(
        long_about = "undamped critical speeds, strain-energy distribution and mode shapes\n\n\
        Synchronous forward critical speeds of the rotor with every bearing replaced by an isotropic,\n\
        undamped spring of the given stiffness; for each mode the potential-energy split between\n\
        shaft (and its regions) and bearings, and the mode shape."
    )]
    CriticalSpeeds(CriticalSpeedsArgs),
    /// critical speed map: critical speeds against bearing stiffness
    #[command(
        long_about = "critical speed map: critical speeds against bearing stiffness\n\n\
        Undamped critical speeds for a logarithmic sweep of the (isotropic) bearing stiffness."
    )]
    Csmap(CsmapArgs),
    /// damped eigenvalues at one speed: whirl frequency, log decrement, whirl direction
    #[command(
        long_about = "damped eigenvalues at one speed: whirl frequency, log decrement, whirl direction\n\n\
        Complex eigenvalues of the rotor-bearing system linearised at one speed, with the\n\
        floating-bush rings as degrees of freedom. Log dec < 0 means unstable."
    )]
    Eigen(EigenArgs),
    /// Campbell diagram: whirl frequencies and log decrements over a speed sweep, 1x crossings
    #[command(
        long_about = "Campbell diagram: whirl frequencies and log decrements over a speed sweep, 1x crossings\n\n\
        Damped eigenvalues over a speed sweep; the plot colours each mode by its log decrement\n\
        (red = unstable) and marks where modes cross the synchronous 1x line."
    )]
    Campbell(CampbellArgs),
    /// log decrements of the lowest modes against speed, and the onset speed of instability
    #[command(
        long_about = "log decrements of the lowest modes against speed, and the onset speed of instability\n\n\
        At each speed of the sweep: static equilibrium on the bearings, films linearised there\n\
        (floating-bush rings as DOFs), damped modes; the least stable mode and where the rotor\n\
        loses or regains linear stability. Clearance and seized-bush studies via the options."
    )]
    StabilityMap(StabilityMapArgs),
    /// static equilibrium on the bearings at a speed: eccentricities, ring speeds, loads, film coefficients
    #[command(
        long_about = "static equilibrium on the bearings at a speed: eccentricities, ring speeds, loads, film coefficients\n\n\
        Whole-rotor static equilibrium under gravity: shaft deflection, journal and ring positions\n\
        in their films (eccentricity ratio, attitude angle, minimum film), ring speed ratio,\n\
        bearing loads, friction power per film, and each film's linearised K and C."
    )]
    Equilibrium(EquilibriumArgs),
    /// nonlinear transient at constant speed: orbits, whirl spectra, bearing loads, limit cycle
    #[command(
        long_about = "nonlinear transient at constant speed: orbits, whirl spectra, bearing loads, limit cycle\n\n\
        Time integration of the rotor in its floating-bush bearings from the centred position (or\n\
        the static equilibrium, --start equilibrium) at a constant speed, for the model as given\n\
        (or one of the source paper's studies, --study). The start-up transient is detected\n\
        and excluded; pp is the maximum orbit diameter (widest peak-to-peak over all probe angles).\n\
        Whirl frequencies are signed: + forward, - backward. Seized studies take a few times longer."
    )]
    Transient(TransientArgs),
    /// stepped run-up: short-time whirl spectra over speed (waterfall), 1x and sub-synchronous lines
    #[command(
        long_about = "stepped run-up: short-time whirl spectra over speed (waterfall), 1x and sub-synchronous lines\n\n\
        The shaft speed is stepped through constant-speed blocks; each block's last 75 % gives a\n\
        whirl spectrum of the probe nearest the compressor end. The plot is a waterfall."
    )]
    Runup(RunupArgs),
    /// nonlinear and linear synchronous unbalance response against speed: orbits, film eccentricities, transmitted forces
    #[command(
        long_about = "nonlinear and linear synchronous unbalance response against speed: orbits, film eccentricities, transmitted forces\n\n\
        Nonlinear: every station, journal and ring on a synchronous circular forward orbit (harmonic\n\
        balance, exact without gravity), films evaluated on the whirling orbit, ring speeds\n\
        prescribed or from the torque balance, damped Newton continued along the speed sweep;\n\
        speeds where it fails or a film leaves its range are flagged. Linear: films linearised at\n\
        the static equilibrium (or centred), complex solve. pp is the maximum orbit diameter."
    )]
    UnbalanceResponse(UnbalanceArgs),
    /// write a shell completion script for turborotor to stdout
    Completions {
        /// the shell the script is for
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// write the manual page (roff, for man -l) to stdout
    Man,
}

fn model_path(text: &str) -> Result<String, String> {
    let lower = text.to_ascii_lowercase();
    if lower.ends_with(".toml") || lower.ends_with(".json") {
        Ok(text.to_string())
    } else {
        Err("expected a file name ending in .toml or .json".into())
    }
}

fn plot_path(text: &str) -> Result<String, String> {
    crate::plot::FigureFormat::from_path(std::path::Path::new(text))
        .map(|_| text.to_string())
        .map_err(|e| e.to_string())
}

/// Options every subcommand accepts.
#[derive(Args, Debug, Clone, Default, PartialEq)]
pub struct CommonArgs {
    /// rotor model file, TOML (.toml) or JSON (.json), every quantity with its unit [default: embedded reference turbocharger]
    #[arg(long, value_name = "FILE", value_parser = model_path)]
    pub model: Option<String>,
    /// print machine-readable JSON on stdout instead of the table
    #[arg(long)]
    pub json: bool,
    /// also write the plot to FILE.svg or FILE.png (format from the extension)
    #[arg(long, value_name = "FILE.svg|FILE.png", value_parser = plot_path)]
    pub plot: Option<String>,
    /// no progress bar on stderr (there is none either with --json or when stderr is not a terminal)
    #[arg(long, short)]
    pub quiet: bool,
}

impl CommonArgs {
    /// Whether long runs show a progress bar.
    pub fn progress(&self) -> bool {
        !self.quiet && !self.json
    }
}

#[derive(Args, Debug, Clone)]
pub struct CriticalSpeedsArgs {
    /// isotropic stiffness of every bearing, replacing the model's bearings
    #[arg(long, allow_hyphen_values = true, value_name = "STIFFNESS", default_value = "25000lbf/in",
          value_parser = quantity_parser(Quantity::Stiffness, 0.0, true, "25000lbf/in"))]
    pub bearing_stiffness: Given,
    /// number of critical speeds (1 to 40)
    #[arg(long, value_name = "N", default_value = "3", value_parser = count_parser(1, MODES_MAX))]
    pub modes: usize,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct CsmapArgs {
    /// logarithmic sweep of the bearing stiffness (COUNT 2 to 501)
    #[arg(long, allow_hyphen_values = true, value_name = "START:STOP:COUNT", default_value = "1e4lbf/in:1e7lbf/in:31",
          value_parser = sweep_parser(Quantity::Stiffness, Spacing::Logarithmic, "1e4lbf/in:1e7lbf/in:31", 501))]
    pub stiffness_range: Sweep,
    /// number of critical speeds per stiffness (1 to 40)
    #[arg(long, value_name = "N", default_value = "4", value_parser = count_parser(1, MODES_MAX))]
    pub modes: usize,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct EigenArgs {
    /// rotor speed (> 0 for fluid-film bearings)
    #[arg(long, allow_hyphen_values = true, value_name = "SPEED", default_value = "100000rpm",
          value_parser = quantity_parser(Quantity::AngularSpeed, 0.0, false, "100000rpm"))]
    pub speed: Given,
    /// number of modes listed, lowest whirl frequency first (1 to 40)
    #[arg(long, value_name = "N", default_value = "8", value_parser = count_parser(1, MODES_MAX))]
    pub modes: usize,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct CampbellArgs {
    /// linear sweep of the rotor speed (COUNT 2 to 1001; START > 0 for fluid-film bearings)
    #[arg(long, allow_hyphen_values = true, value_name = "START:STOP:COUNT", default_value = "10000rpm:150000rpm:29",
          value_parser = sweep_parser(Quantity::AngularSpeed, Spacing::Linear, "10000rpm:150000rpm:29", 1001))]
    pub speeds: Sweep,
    /// number of modes tracked, lowest whirl frequency first (1 to 40)
    #[arg(long, value_name = "N", default_value = "6", value_parser = count_parser(1, MODES_MAX))]
    pub modes: usize,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct StabilityMapArgs {
    /// linear sweep of the rotor speed (COUNT 2 to 1001; START > 0 for fluid-film bearings)
    #[arg(long, allow_hyphen_values = true, value_name = "START:STOP:COUNT", default_value = "10000rpm:150000rpm:29",
          value_parser = sweep_parser(Quantity::AngularSpeed, Spacing::Linear, "10000rpm:150000rpm:29", 1001))]
    pub speeds: Sweep,
    /// number of modes per speed, lowest whirl frequency first (1 to 40)
    #[arg(long, value_name = "N", default_value = "8", value_parser = count_parser(1, MODES_MAX))]
    pub modes: usize,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Args, Debug, Clone)]
pub struct EquilibriumArgs {
    /// rotor speed (> 0 for fluid-film bearings)
    #[arg(long, allow_hyphen_values = true, value_name = "SPEED", default_value = "100000rpm",
          value_parser = quantity_parser(Quantity::AngularSpeed, 0.0, true, "100000rpm"))]
    pub speed: Given,
    #[command(flatten)]
    pub overrides: ModelOverrides,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// The model of `--model FILE` (format from the extension), or the embedded reference turbocharger.
pub fn load_model(common: &CommonArgs) -> Result<RotorModel, CliError> {
    match &common.model {
        None => parse_model_str(
            REFERENCE_TURBO_TOML,
            ModelFormat::Toml,
            "embedded reference-turbo.toml",
        )
        .map_err(|e| CliError::Model(e.to_string())),
        Some(path) => {
            let format = if path.to_ascii_lowercase().ends_with(".json") {
                ModelFormat::Json
            } else {
                ModelFormat::Toml
            };
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::Model(format!("cannot read model file '{path}': {e}")))?;
            parse_model_str(&text, format, path).map_err(|e| CliError::Model(e.to_string()))
        }
    }
}

/// Options of `critical-speeds`, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedsOptions {
    pub bearing_stiffness: f64,
    pub modes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CsmapOptions {
    pub stiffness: Vec<f64>,
    pub modes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct EigenOptions {
    pub speed: f64,
    pub modes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    pub speeds: Vec<f64>,
    pub modes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMapOptions {
    pub speeds: Vec<f64>,
    pub modes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumCliOptions {
    pub speed: f64,
}

pub fn run_critical_speeds(a: &CriticalSpeedsArgs) -> Result<Report, CliError> {
    let model = load_model(&a.common)?;
    wiring::critical_speeds(
        &model,
        &CriticalSpeedsOptions {
            bearing_stiffness: a.bearing_stiffness.si,
            modes: a.modes,
        },
    )
}

pub fn run_csmap(a: &CsmapArgs) -> Result<Report, CliError> {
    let model = load_model(&a.common)?;
    wiring::csmap(
        &model,
        &CsmapOptions {
            stiffness: a.stiffness_range.values.clone(),
            modes: a.modes,
        },
    )
}

/// The model of `--model` with the overrides applied.
fn overridden_model(common: &CommonArgs, o: &ModelOverrides) -> Result<RotorModel, CliError> {
    o.apply(load_model(common)?, false)
}

/// The report with the analysed model's bearings, unbalances and Alford stiffnesses in its JSON.
fn with_model(mut report: Report, model: &RotorModel) -> Report {
    if let Some(map) = report.json.as_object_mut() {
        map.insert("simulated".into(), simulated::json(model));
    }
    report
}

pub fn run_eigen(a: &EigenArgs) -> Result<Report, CliError> {
    let model = overridden_model(&a.common, &a.overrides)?;
    wiring::eigen(
        &model,
        &EigenOptions {
            speed: a.speed.si,
            modes: a.modes,
        },
    )
    .map(|r| with_model(r, &model))
}

pub fn run_campbell(a: &CampbellArgs) -> Result<Report, CliError> {
    let model = overridden_model(&a.common, &a.overrides)?;
    wiring::campbell(
        &model,
        &CampbellOptions {
            speeds: a.speeds.values.clone(),
            modes: a.modes,
        },
        a.common.progress(),
    )
    .map(|r| with_model(r, &model))
}

pub fn run_stability_map(a: &StabilityMapArgs) -> Result<Report, CliError> {
    let model = overridden_model(&a.common, &a.overrides)?;
    wiring::stability_map(
        &model,
        &StabilityMapOptions {
            speeds: a.speeds.values.clone(),
            modes: a.modes,
        },
    )
    .map(|r| with_model(r, &model))
}

pub fn run_equilibrium(a: &EquilibriumArgs) -> Result<Report, CliError> {
    let model = overridden_model(&a.common, &a.overrides)?;
    wiring::equilibrium(&model, &EquilibriumCliOptions { speed: a.speed.si })
        .map(|r| with_model(r, &model))
}
