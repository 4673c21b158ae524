//! The `turborotor` command-line tool: subcommands (clap), tables, JSON and plots.
//!
//! `run` takes the arguments after the program name and writes to the given streams, so tests can
//! drive it without a process. Exit codes: 0 success, 2 bad input (arguments or model file),
//! 1 failure while running.

mod args;
mod commands;
mod error;
mod overrides;
mod progress;
mod report;
mod simulated;
mod stability_report;
mod study;
mod table;
mod unbalance_report;
mod wiring;

use std::io::Write;

use clap::{CommandFactory, Parser};

use commands::{Cli, CommandArgs, CommonArgs, Report};
use error::{CliError, EXIT_FAILURE};

/// Run the CLI; returns the process exit code.
pub fn run(args: &[String], stdout: &mut dyn Write, stderr: &mut dyn Write) -> i32 {
    let argv = std::iter::once("turborotor".to_string()).chain(args.iter().cloned());
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => {
            let text = e.render().to_string();
            let code = e.exit_code();
            let _ = if e.use_stderr() {
                write!(stderr, "{text}")
            } else {
                write!(stdout, "{text}")
            };
            return code;
        }
    };
    let (result, common) = match cli.command {
        CommandArgs::Completions { shell } => {
            let mut command = Cli::command();
            clap_complete::generate(shell, &mut command, "turborotor", stdout);
            return 0;
        }
        CommandArgs::Man => {
            return match clap_mangen::Man::new(Cli::command()).render(stdout) {
                Ok(()) => 0,
                Err(e) => {
                    let _ = writeln!(stderr, "error: cannot write the manual page: {e}");
                    EXIT_FAILURE
                }
            };
        }
        CommandArgs::CriticalSpeeds(a) => (commands::run_critical_speeds(&a), a.common),
        CommandArgs::Csmap(a) => (commands::run_csmap(&a), a.common),
        CommandArgs::Eigen(a) => (commands::run_eigen(&a), a.common),
        CommandArgs::Campbell(a) => (commands::run_campbell(&a), a.common),
        CommandArgs::StabilityMap(a) => (commands::run_stability_map(&a), a.common),
        CommandArgs::Equilibrium(a) => (commands::run_equilibrium(&a), a.common),
        CommandArgs::Transient(a) => (study::run_transient(&a), a.common),
        CommandArgs::Runup(a) => (study::run_runup(&a), a.common),
        CommandArgs::UnbalanceResponse(a) => {
            (unbalance_report::run_unbalance_response(&a), a.common)
        }
    };
    match result.and_then(|report| write_plot(&report, &common).map(|()| report)) {
        Ok(report) => {
            let written = if common.json {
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

fn write_plot(report: &Report, common: &CommonArgs) -> Result<(), CliError> {
    let Some(path) = &common.plot else {
        return Ok(());
    };
    let svg = report
        .plot
        .as_ref()
        .ok_or_else(|| CliError::Unavailable("this command has no plot".into()))?;
    crate::plot::write_figure(std::path::Path::new(path), svg)
        .map_err(|e| CliError::Output(e.to_string()))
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
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn help_lists_every_command_and_option() {
        let (code, out, _) = call(&["--help"]);
        assert_eq!(code, 0);
        let command = Cli::command();
        for c in command.get_subcommands() {
            let name = c.get_name();
            assert!(out.contains(name), "{name}");
            let (code, help, _) = call(&[name, "--help"]);
            assert_eq!(code, 0, "{name}");
            for a in c.get_arguments() {
                if let Some(long) = a.get_long() {
                    assert!(
                        help.contains(&format!("--{long}")),
                        "{name} help lacks --{long}"
                    );
                }
            }
        }
    }

    #[test]
    fn usage_errors_exit_with_2_and_nothing_on_stdout() {
        for args in [
            vec![],
            vec!["frobnicate"],
            vec!["eigen", "--bogus"],
            vec!["eigen", "--plot", "out.pdf"],
            vec!["help", "nope"],
            vec!["completions", "tcsh"],
        ] {
            let (code, out, err) = call(&args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert!(out.is_empty(), "{args:?} printed on stdout: {out}");
            assert!(!err.is_empty());
        }
    }

    #[test]
    fn typos_get_a_suggestion() {
        let (code, out, err) = call(&["transient", "--duratoin", "1s"]);
        assert_eq!(code, 2);
        assert!(out.is_empty());
        assert!(
            err.contains("'--duratoin'") && err.contains("--duration"),
            "{err}"
        );
    }

    #[test]
    fn completions_and_the_manual_page_are_written() {
        for (shell, mark) in [
            ("bash", "complete"),
            ("zsh", "#compdef turborotor"),
            ("fish", "complete -c turborotor"),
        ] {
            let (code, out, err) = call(&["completions", shell]);
            assert_eq!(code, 0, "{err}");
            assert!(
                out.contains(mark) && out.contains("stability-map") && out.contains("ring-speed"),
                "{shell}"
            );
        }
        let (code, out, err) = call(&["man"]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains(".TH turborotor") && out.contains("unbalance\\-response"));
    }
}
