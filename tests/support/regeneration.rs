//! What the reference-regeneration examples share: the converged solver settings and the commit
//! each reference file records.

use turborotor::transient::{SimSettings, SolverKind};

/// Rosenbrock 4(3) at `rtol`: the method of every converged reference.
pub fn ros4(rtol: f64) -> SimSettings {
    SimSettings {
        solver: SolverKind::Rosenbrock4,
        relative_tolerance: rtol,
        ..SimSettings::default()
    }
}

/// The checked-out commit, marked when tracked files have uncommitted changes.
pub fn commit() -> String {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let id = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dirty =
        git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    if dirty {
        format!("{id} (with uncommitted changes)")
    } else {
        id
    }
}
