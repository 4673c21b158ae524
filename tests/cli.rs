//! The `turborotor` binary, run as a process: help, exit codes and error messages for bad input.
//! Nothing on stdout on error; no panics (a panic would exit with 101).

use std::process::Command;

fn turborotor(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_turborotor"))
        .args(args)
        .output()
        .expect("run turborotor");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `args`, expects exit code 2, empty stdout and every fragment in stderr.
fn expect_usage_error(args: &[&str], fragments: &[&str]) {
    let (code, out, err) = turborotor(args);
    assert_eq!(code, 2, "{args:?}: exit {code}, stderr: {err}");
    assert!(out.is_empty(), "{args:?} wrote to stdout: {out}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for f in fragments {
        assert!(err.contains(f), "{args:?}: stderr lacks {f:?}: {err}");
    }
}

#[test]
fn help_and_version_succeed() {
    let (code, out, _) = turborotor(&["--help"]);
    assert_eq!(code, 0);
    for name in ["critical-speeds", "csmap", "eigen", "campbell"] {
        assert!(out.contains(name));
        let (code, help, _) = turborotor(&[name, "--help"]);
        assert_eq!(code, 0, "{name} --help");
        assert!(
            help.contains(&format!("Usage: turborotor {name}"))
                && help.contains("--json")
                && help.contains("--plot FILE.svg")
        );
    }
    let (code, help, _) = turborotor(&["help", "eigen"]);
    assert_eq!(code, 0);
    assert!(help.contains("--speed SPEED") && help.contains("[default: 100000rpm]"));
    let (code, out, _) = turborotor(&["--version"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("turborotor "));
}

#[test]
fn no_command_prints_usage_and_exits_2() {
    let (code, out, err) = turborotor(&[]);
    assert_eq!(code, 2);
    assert!(out.is_empty() && err.contains("Usage: turborotor <COMMAND>"));
}

#[test]
fn unknown_commands_and_options_are_named() {
    expect_usage_error(
        &["critical-speed"],
        &["unknown command 'critical-speed'", "critical-speeds"],
    );
    expect_usage_error(
        &["eigen", "--sped", "1rpm"],
        &[
            "unknown option '--sped' for 'eigen'",
            "turborotor eigen --help",
        ],
    );
    expect_usage_error(
        &["eigen", "100000rpm"],
        &["unexpected argument '100000rpm'"],
    );
    expect_usage_error(
        &["eigen", "--speed"],
        &["'--speed' needs a value", "--speed SPEED"],
    );
    expect_usage_error(
        &["eigen", "--json", "--json"],
        &["'--json' given more than once"],
    );
}

#[test]
fn quantities_need_units_of_the_right_dimension() {
    expect_usage_error(
        &["eigen", "--speed", "100000"],
        &["invalid value '100000' for '--speed'", "no unit", "rpm"],
    );
    expect_usage_error(
        &["eigen", "--speed", "100000in"],
        &[
            "invalid value '100000in' for '--speed'",
            "length",
            "rotational speed",
        ],
    );
    expect_usage_error(
        &["eigen", "--speed=-5rpm"],
        &["invalid value '-5rpm' for '--speed'", "at least 0"],
    );
    expect_usage_error(
        &["eigen", "--speed", "fast"],
        &["invalid value 'fast' for '--speed'", "such as 100000rpm"],
    );
    expect_usage_error(
        &["critical-speeds", "--bearing-stiffness", "25000lbf"],
        &[
            "invalid value '25000lbf' for '--bearing-stiffness'",
            "force",
            "stiffness",
        ],
    );
    expect_usage_error(
        &["critical-speeds", "--bearing-stiffness", "0lbf/in"],
        &["'--bearing-stiffness'", "greater than 0"],
    );
}

#[test]
fn counts_and_sweeps_are_checked() {
    expect_usage_error(
        &["eigen", "--modes", "0"],
        &["invalid value '0' for '--modes'", "from 1 to 40"],
    );
    expect_usage_error(
        &["campbell", "--modes", "many"],
        &["invalid value 'many' for '--modes'"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "0rpm:150000rpm"],
        &["'--speeds'", "start:stop:count", "0rpm:150000rpm:31"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "150000rpm:0rpm:11"],
        &["'--speeds'", "greater than the start"],
    );
    expect_usage_error(
        &["campbell", "--speeds", "0rpm:150000rpm:100000"],
        &["count '100000'", "2 to 1001"],
    );
    expect_usage_error(
        &["csmap", "--stiffness-range", "0lbf/in:1e7lbf/in:31"],
        &["'--stiffness-range'", "must be positive"],
    );
    expect_usage_error(
        &["csmap", "--stiffness-range", "1e4lbf/in:1e7in:31"],
        &["'--stiffness-range'", "length"],
    );
}

#[test]
fn model_and_plot_files_are_checked() {
    expect_usage_error(
        &["eigen", "--model", "rotor.yaml"],
        &["'--model'", ".toml or .json"],
    );
    expect_usage_error(
        &["eigen", "--model", "no/such/rotor.toml"],
        &["cannot read model file 'no/such/rotor.toml'"],
    );
    expect_usage_error(
        &["campbell", "--plot", "campbell.png"],
        &["'--plot'", "ending in .svg"],
    );
    let dir = std::env::temp_dir().join(format!("turborotor-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "[model]\nname = \"broken\"\n[[shaft]]\nlength = \"1 lbf\"\n",
    )
    .unwrap();
    let (code, out, err) = turborotor(&["critical-speeds", "--model", bad.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(err.contains("bad.toml"), "the error names the file: {err}");
    let _ = std::fs::remove_dir_all(&dir);
}
