//! The `turborotor` command-line tool: subcommands, option parsing, tables, JSON and plots.
//!
//! `run` takes the arguments after the program name and writes to the given streams, so tests can
//! drive it without a process. Exit codes: 0 success, 2 bad input (arguments or model file),
//! 1 failure while running.

mod args;
mod commands;
mod error;
mod overrides;
mod report;
mod stability_report;
mod study;
mod table;
mod unbalance_report;
mod wiring;

use std::io::Write;

pub use args::{count, quantity, sweep, OptionSpec, ParsedArgs, Spacing};
pub use commands::{Command, Report, COMMANDS};
pub use error::{CliError, EXIT_FAILURE, EXIT_USAGE};
pub use report::{
    campbell_report, critical_speeds_report, csmap_report, eigen_report, CampbellRow,
    CriticalSpeedRow, CrossingRow, Direction, EigenRow, EnergyFractions, WheelMotion,
};
pub use study::{runup_options, transient_options, RunupOptions, TransientOptions};
pub use table::{fixed, percent, Align, Table};
pub use unbalance_report::{unbalance_options, UnbalanceCliOptions};

/// Options every subcommand accepts.
pub const COMMON_OPTIONS: [OptionSpec; 3] = [
    OptionSpec {
        name: "model",
        value: Some("FILE"),
        default: "embedded reference turbocharger",
        help: "rotor model file, TOML (.toml) or JSON (.json), every quantity with its unit",
    },
    OptionSpec {
        name: "json",
        value: None,
        default: "",
        help: "print machine-readable JSON on stdout instead of the table",
    },
    OptionSpec {
        name: "plot",
        value: Some("FILE.svg"),
        default: "",
        help: "also write an SVG plot to FILE.svg",
    },
];

fn general_help() -> String {
    let mut s = format!(
        "turborotor {} - rotor dynamics of a turbocharger on floating-bush bearings\n\n\
         Usage: turborotor <COMMAND> [OPTIONS]\n       turborotor <COMMAND> --help\n\nCommands:\n",
        env!("CARGO_PKG_VERSION")
    );
    let width = COMMANDS.iter().map(|c| c.name.len()).max().unwrap_or(0);
    for c in COMMANDS {
        s.push_str(&format!("  {:width$}  {}\n", c.name, c.summary));
    }
    s.push_str(
        "\nQuantities carry units, e.g. --speed 100000rpm, --bearing-stiffness 25000lbf/in.\n\
         Exit codes: 0 success, 2 bad arguments or model file, 1 failure while running.\n",
    );
    s
}

fn command_help(c: &Command) -> String {
    let mut s = format!(
        "turborotor {} - {}\n\nUsage: turborotor {} [OPTIONS]\n\n{}\n\nOptions:\n",
        c.name, c.summary, c.name, c.description
    );
    let specs: Vec<&OptionSpec> = c.options.iter().chain(COMMON_OPTIONS.iter()).collect();
    let left = |o: &OptionSpec| match o.value {
        Some(v) => format!("--{} {}", o.name, v),
        None => format!("--{}", o.name),
    };
    let width = specs
        .iter()
        .map(|o| left(o).len())
        .max()
        .unwrap_or(0)
        .max("--help".len());
    for o in specs {
        s.push_str(&format!("  {:width$}  {}", left(o), o.help));
        if !o.default.is_empty() {
            s.push_str(&format!(" [default: {}]", o.default));
        }
        s.push('\n');
    }
    s.push_str(&format!("  {:width$}  print this help\n", "--help"));
    s
}

/// Run the CLI; returns the process exit code.
pub fn run(args: &[String], stdout: &mut dyn Write, stderr: &mut dyn Write) -> i32 {
    let Some(first) = args.first() else {
        let _ = write!(stderr, "{}", general_help());
        return EXIT_USAGE;
    };
    match first.as_str() {
        "--help" | "-h" | "help" => {
            if let Some(name) = args.get(1) {
                if let Some(c) = COMMANDS.iter().find(|c| c.name == name) {
                    let _ = write!(stdout, "{}", command_help(c));
                    return 0;
                }
                let _ = writeln!(
                    stderr,
                    "error: unknown command '{name}' (commands: {})",
                    command_names()
                );
                return EXIT_USAGE;
            }
            let _ = write!(stdout, "{}", general_help());
            return 0;
        }
        "--version" | "-V" => {
            let _ = writeln!(stdout, "turborotor {}", env!("CARGO_PKG_VERSION"));
            return 0;
        }
        _ => {}
    }
    let Some(command) = COMMANDS.iter().find(|c| c.name == first) else {
        let _ = writeln!(
            stderr,
            "error: unknown command '{first}' (commands: {}; see 'turborotor --help')",
            command_names()
        );
        return EXIT_USAGE;
    };
    let rest = &args[1..];
    if rest.iter().any(|a| a == "--help" || a == "-h") {
        let _ = write!(stdout, "{}", command_help(command));
        return 0;
    }
    match run_command(command, rest) {
        Ok((report, json)) => {
            let written = if json {
                serde_json::to_string_pretty(&report.json)
                    .map_err(|e| e.to_string())
                    .and_then(|t| writeln!(stdout, "{t}").map_err(|e| e.to_string()))
            } else {
                write!(stdout, "{}", report.text).map_err(|e| e.to_string())
            };
            match written {
                Ok(()) => 0,
                Err(e) => {
                    let _ = writeln!(stderr, "error: cannot write the results: {e}");
                    EXIT_FAILURE
                }
            }
        }
        Err(e) => {
            let _ = writeln!(stderr, "error: {e}");
            e.exit_code()
        }
    }
}

fn command_names() -> String {
    COMMANDS
        .iter()
        .map(|c| c.name)
        .collect::<Vec<_>>()
        .join(", ")
}

fn run_command(command: &Command, rest: &[String]) -> Result<(Report, bool), CliError> {
    let specs: Vec<OptionSpec> = command
        .options
        .iter()
        .chain(COMMON_OPTIONS.iter())
        .copied()
        .collect();
    let parsed = ParsedArgs::parse(command.name, &specs, rest)?;
    let plot_path = match parsed.value("plot") {
        Some(p) if p.to_ascii_lowercase().ends_with(".svg") => Some(std::path::PathBuf::from(p)),
        Some(p) => {
            return Err(CliError::Usage(format!(
                "invalid value '{p}' for '--plot': expected a file name ending in .svg"
            )))
        }
        None => None,
    };
    let report = (command.run)(&parsed)?;
    if let Some(path) = plot_path {
        let svg = report
            .plot
            .as_ref()
            .ok_or_else(|| CliError::Unavailable(format!("'{}' has no plot", command.name)))?;
        std::fs::write(&path, svg).map_err(|e| {
            CliError::Output(format!("cannot write plot to '{}': {e}", path.display()))
        })?;
    }
    Ok((report, parsed.flag("json")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn call(args: &[&str]) -> (i32, String, String) {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let code = run(&args, &mut out, &mut err);
        (
            code,
            String::from_utf8(out).unwrap(),
            String::from_utf8(err).unwrap(),
        )
    }

    #[test]
    fn help_lists_every_command_and_option() {
        let (code, out, _) = call(&["--help"]);
        assert_eq!(code, 0);
        for c in COMMANDS {
            assert!(out.contains(c.name));
            let (code, help, _) = call(&[c.name, "--help"]);
            assert_eq!(code, 0);
            for o in c.options.iter().chain(COMMON_OPTIONS.iter()) {
                assert!(
                    help.contains(&format!("--{}", o.name)),
                    "{} help lacks --{}",
                    c.name,
                    o.name
                );
            }
        }
    }

    #[test]
    fn usage_errors_exit_with_2_and_nothing_on_stdout() {
        for args in [
            vec![],
            vec!["frobnicate"],
            vec!["eigen", "--bogus"],
            vec!["eigen", "--plot", "out.png"],
            vec!["help", "nope"],
        ] {
            let (code, out, err) = call(&args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert!(out.is_empty(), "{args:?} printed on stdout: {out}");
            assert!(!err.is_empty());
        }
    }
}
