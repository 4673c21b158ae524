//! The subcommands: option tables, help text, and the runners that turn analysis results into a
//! table, JSON and a plot. No physics here: every number comes from `turborotor::analysis`.

use super::args::{count, quantity, sweep, OptionSpec, ParsedArgs, Spacing};
use super::error::CliError;
use super::overrides::{self, INNER_CLEARANCE, OUTER_CLEARANCE, RING_SPEED, SEIZE};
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

/// A subcommand.
pub struct Command {
    pub name: &'static str,
    pub summary: &'static str,
    pub description: &'static str,
    pub options: &'static [OptionSpec],
    pub run: fn(&ParsedArgs) -> Result<Report, CliError>,
}

const MODES_MAX: usize = 40;

const CRITICAL_SPEEDS_OPTIONS: [OptionSpec; 2] = [
    OptionSpec {
        name: "bearing-stiffness",
        value: Some("STIFFNESS"),
        default: "25000lbf/in",
        help: "isotropic stiffness of every bearing, replacing the model's bearings",
    },
    OptionSpec {
        name: "modes",
        value: Some("N"),
        default: "3",
        help: "number of critical speeds (1 to 40)",
    },
];

const CSMAP_OPTIONS: [OptionSpec; 2] = [
    OptionSpec {
        name: "stiffness-range",
        value: Some("START:STOP:COUNT"),
        default: "1e4lbf/in:1e7lbf/in:31",
        help: "logarithmic sweep of the bearing stiffness (COUNT 2 to 501)",
    },
    OptionSpec {
        name: "modes",
        value: Some("N"),
        default: "4",
        help: "number of critical speeds per stiffness (1 to 40)",
    },
];

const SPEED_OPTION: OptionSpec = OptionSpec {
    name: "speed",
    value: Some("SPEED"),
    default: "100000rpm",
    help: "rotor speed (> 0 for fluid-film bearings)",
};

const SPEEDS_OPTION: OptionSpec = OptionSpec {
    name: "speeds",
    value: Some("START:STOP:COUNT"),
    default: "10000rpm:150000rpm:29",
    help: "linear sweep of the rotor speed (COUNT 2 to 1001; START > 0 for fluid-film bearings)",
};

const EIGEN_OPTIONS: [OptionSpec; 6] = [
    SPEED_OPTION,
    OptionSpec {
        name: "modes",
        value: Some("N"),
        default: "8",
        help: "number of modes listed, lowest whirl frequency first (1 to 40)",
    },
    INNER_CLEARANCE,
    OUTER_CLEARANCE,
    RING_SPEED,
    SEIZE,
];

const CAMPBELL_OPTIONS: [OptionSpec; 6] = [
    SPEEDS_OPTION,
    OptionSpec {
        name: "modes",
        value: Some("N"),
        default: "6",
        help: "number of modes tracked, lowest whirl frequency first (1 to 40)",
    },
    INNER_CLEARANCE,
    OUTER_CLEARANCE,
    RING_SPEED,
    SEIZE,
];

const STABILITY_MAP_OPTIONS: [OptionSpec; 6] = [
    SPEEDS_OPTION,
    OptionSpec {
        name: "modes",
        value: Some("N"),
        default: "8",
        help: "number of modes per speed, lowest whirl frequency first (1 to 40)",
    },
    INNER_CLEARANCE,
    OUTER_CLEARANCE,
    RING_SPEED,
    SEIZE,
];

const EQUILIBRIUM_OPTIONS: [OptionSpec; 5] = [
    SPEED_OPTION,
    INNER_CLEARANCE,
    OUTER_CLEARANCE,
    RING_SPEED,
    SEIZE,
];

pub const COMMANDS: [Command; 9] = [
    Command {
        name: "critical-speeds",
        summary: "undamped critical speeds, strain-energy distribution and mode shapes",
        description: "Synchronous forward critical speeds of the rotor with every bearing replaced by an isotropic,\n\
                      undamped spring of the given stiffness; for each mode the potential-energy split between\n\
                      shaft (and its regions) and bearings, and the mode shape.",
        options: &CRITICAL_SPEEDS_OPTIONS,
        run: run_critical_speeds,
    },
    Command {
        name: "csmap",
        summary: "critical speed map: critical speeds against bearing stiffness",
        description: "Undamped critical speeds for a logarithmic sweep of the (isotropic) bearing stiffness.",
        options: &CSMAP_OPTIONS,
        run: run_csmap,
    },
    Command {
        name: "eigen",
        summary: "damped eigenvalues at one speed: whirl frequency, log decrement, whirl direction",
        description: "Complex eigenvalues of the rotor-bearing system linearised at one speed, with the\n\
                      floating-bush rings as degrees of freedom. Log dec < 0 means unstable.",
        options: &EIGEN_OPTIONS,
        run: run_eigen,
    },
    Command {
        name: "campbell",
        summary: "Campbell diagram: whirl frequencies and log decrements over a speed sweep, 1x crossings",
        description: "Damped eigenvalues over a speed sweep; the plot colours each mode by its log decrement\n\
                      (red = unstable) and marks where modes cross the synchronous 1x line.",
        options: &CAMPBELL_OPTIONS,
        run: run_campbell,
    },
    Command {
        name: "stability-map",
        summary: "log decrements of the lowest modes against speed, and the onset speed of instability",
        description: "At each speed of the sweep: static equilibrium on the bearings, films linearised there\n\
                      (floating-bush rings as DOFs), damped modes; the least stable mode and where the rotor\n\
                      loses or regains linear stability. Clearance and seized-bush studies via the options.",
        options: &STABILITY_MAP_OPTIONS,
        run: run_stability_map,
    },
    Command {
        name: "equilibrium",
        summary: "static equilibrium on the bearings at a speed: eccentricities, ring speeds, loads, film coefficients",
        description: "Whole-rotor static equilibrium under gravity: shaft deflection, journal and ring positions\n\
                      in their films (eccentricity ratio, attitude angle, minimum film), ring speed ratio,\n\
                      bearing loads, friction power per film, and each film's linearised K and C.",
        options: &EQUILIBRIUM_OPTIONS,
        run: run_equilibrium,
    },
    Command {
        name: "transient",
        summary: "nonlinear transient at constant speed: orbits, whirl spectra, bearing loads, limit cycle",
        description: "Time integration of the rotor in its floating-bush bearings from the centred position (or\n\
                      the static equilibrium, --start equilibrium) at a constant speed, for one of the source\n\
                      paper's studies. The start-up transient is detected\n\
                      and excluded; pp is the maximum orbit diameter (widest peak-to-peak over all probe angles).\n\
                      Whirl frequencies are signed: + forward, - backward. Seized studies run much slower.",
        options: &super::study::TRANSIENT_OPTIONS,
        run: super::study::run_transient,
    },
    Command {
        name: "runup",
        summary: "stepped run-up: short-time whirl spectra over speed (waterfall), 1x and sub-synchronous lines",
        description: "The shaft speed is stepped through constant-speed blocks; each block's last 75 % gives a\n\
                      whirl spectrum of the probe nearest the compressor end. The plot is a waterfall.",
        options: &super::study::RUNUP_OPTIONS,
        run: super::study::run_runup,
    },
    Command {
        name: "unbalance-response",
        summary: "nonlinear and linear synchronous unbalance response against speed: orbits, film eccentricities, transmitted forces",
        description: "Nonlinear: every station, journal and ring on a synchronous circular forward orbit (harmonic\n\
                      balance, exact without gravity), films evaluated on the whirling orbit, ring speeds\n\
                      prescribed or from the torque balance, damped Newton continued along the speed sweep;\n\
                      speeds where it fails or a film leaves its range are flagged. Linear: films linearised at\n\
                      the static equilibrium (or centred), complex solve. pp is the maximum orbit diameter.",
        options: &super::unbalance_report::UNBALANCE_RESPONSE_OPTIONS,
        run: super::unbalance_report::run_unbalance_response,
    },
];

/// The model of `--model FILE` (format from the extension), or the embedded reference turbocharger.
pub fn load_model(parsed: &ParsedArgs) -> Result<RotorModel, CliError> {
    match parsed.value("model") {
        None => parse_model_str(
            REFERENCE_TURBO_TOML,
            ModelFormat::Toml,
            "embedded reference-turbo.toml",
        )
        .map_err(|e| CliError::Model(e.to_string())),
        Some(path) => {
            let lower = path.to_ascii_lowercase();
            let format = if lower.ends_with(".json") {
                ModelFormat::Json
            } else if lower.ends_with(".toml") {
                ModelFormat::Toml
            } else {
                return Err(CliError::Usage(format!("invalid value '{path}' for '--model': expected a file name ending in .toml or .json")));
            };
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::Model(format!("cannot read model file '{path}': {e}")))?;
            parse_model_str(&text, format, path).map_err(|e| CliError::Model(e.to_string()))
        }
    }
}

fn option_or<'a>(parsed: &'a ParsedArgs, name: &str, default: &'a str) -> &'a str {
    parsed.value(name).unwrap_or(default)
}

/// Options of `critical-speeds`, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedsOptions {
    pub bearing_stiffness: f64,
    pub modes: usize,
}

pub fn critical_speeds_options(parsed: &ParsedArgs) -> Result<CriticalSpeedsOptions, CliError> {
    Ok(CriticalSpeedsOptions {
        bearing_stiffness: quantity(
            "bearing-stiffness",
            option_or(parsed, "bearing-stiffness", "25000lbf/in"),
            Quantity::Stiffness,
            0.0,
            true,
            "25000lbf/in",
        )?,
        modes: count("modes", option_or(parsed, "modes", "3"), 1, MODES_MAX)?,
    })
}

#[derive(Debug, Clone, PartialEq)]
pub struct CsmapOptions {
    pub stiffness: Vec<f64>,
    pub modes: usize,
}

pub fn csmap_options(parsed: &ParsedArgs) -> Result<CsmapOptions, CliError> {
    Ok(CsmapOptions {
        stiffness: sweep(
            "stiffness-range",
            option_or(parsed, "stiffness-range", "1e4lbf/in:1e7lbf/in:31"),
            Quantity::Stiffness,
            Spacing::Logarithmic,
            "1e4lbf/in:1e7lbf/in:31",
            501,
        )?,
        modes: count("modes", option_or(parsed, "modes", "4"), 1, MODES_MAX)?,
    })
}

#[derive(Debug, Clone, PartialEq)]
pub struct EigenOptions {
    pub speed: f64,
    pub modes: usize,
}

pub fn eigen_options(parsed: &ParsedArgs) -> Result<EigenOptions, CliError> {
    Ok(EigenOptions {
        speed: quantity(
            "speed",
            option_or(parsed, "speed", "100000rpm"),
            Quantity::AngularSpeed,
            0.0,
            false,
            "100000rpm",
        )?,
        modes: count("modes", option_or(parsed, "modes", "8"), 1, MODES_MAX)?,
    })
}

#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    pub speeds: Vec<f64>,
    pub modes: usize,
}

pub fn campbell_options(parsed: &ParsedArgs) -> Result<CampbellOptions, CliError> {
    Ok(CampbellOptions {
        speeds: sweep(
            "speeds",
            option_or(parsed, "speeds", "10000rpm:150000rpm:29"),
            Quantity::AngularSpeed,
            Spacing::Linear,
            "10000rpm:150000rpm:29",
            1001,
        )?,
        modes: count("modes", option_or(parsed, "modes", "6"), 1, MODES_MAX)?,
    })
}

fn run_critical_speeds(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = critical_speeds_options(parsed)?;
    let model = load_model(parsed)?;
    wiring::critical_speeds(&model, &options)
}

fn run_csmap(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = csmap_options(parsed)?;
    let model = load_model(parsed)?;
    wiring::csmap(&model, &options)
}

/// The model of `--model` with the bearing overrides applied.
fn study_model(parsed: &ParsedArgs) -> Result<RotorModel, CliError> {
    overrides::apply(load_model(parsed)?, parsed)
}

fn run_eigen(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = eigen_options(parsed)?;
    let model = study_model(parsed)?;
    wiring::eigen(&model, &options)
}

fn run_campbell(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = campbell_options(parsed)?;
    let model = study_model(parsed)?;
    wiring::campbell(&model, &options)
}

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMapOptions {
    pub speeds: Vec<f64>,
    pub modes: usize,
}

pub fn stability_map_options(parsed: &ParsedArgs) -> Result<StabilityMapOptions, CliError> {
    Ok(StabilityMapOptions {
        speeds: sweep(
            "speeds",
            option_or(parsed, "speeds", "10000rpm:150000rpm:29"),
            Quantity::AngularSpeed,
            Spacing::Linear,
            "10000rpm:150000rpm:29",
            1001,
        )?,
        modes: count("modes", option_or(parsed, "modes", "8"), 1, MODES_MAX)?,
    })
}

#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumCliOptions {
    pub speed: f64,
}

pub fn equilibrium_options(parsed: &ParsedArgs) -> Result<EquilibriumCliOptions, CliError> {
    Ok(EquilibriumCliOptions {
        speed: quantity(
            "speed",
            option_or(parsed, "speed", "100000rpm"),
            Quantity::AngularSpeed,
            0.0,
            true,
            "100000rpm",
        )?,
    })
}

fn run_stability_map(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = stability_map_options(parsed)?;
    let model = study_model(parsed)?;
    wiring::stability_map(&model, &options)
}

fn run_equilibrium(parsed: &ParsedArgs) -> Result<Report, CliError> {
    let options = equilibrium_options(parsed)?;
    let model = study_model(parsed)?;
    wiring::equilibrium(&model, &options)
}
