//! Running the `turborotor` binary from integration tests.
#![allow(dead_code)]

use std::process::Command;

/// Exit code, stdout and stderr of `turborotor args`.
pub fn turborotor(args: &[&str]) -> (i32, String, String) {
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
pub fn expect_usage_error(args: &[&str], fragments: &[&str]) {
    let (code, out, err) = turborotor(args);
    assert_eq!(code, 2, "{args:?}: exit {code}, stderr: {err}");
    assert!(out.is_empty(), "{args:?} wrote to stdout: {out}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for f in fragments {
        assert!(err.contains(f), "{args:?}: stderr lacks {f:?}: {err}");
    }
}
