//! Progress of long runs on stderr (indicatif): shown only when asked for (not `--quiet`, not
//! `--json`) and when stderr is a terminal, so pipes, files and tests see nothing.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// Steps of the bar: fractions of a run are shown in per mille.
const STEPS: u64 = 1000;

/// A progress bar over one run, hidden unless enabled and stderr is a terminal.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    pub fn new(enabled: bool, what: &str) -> Progress {
        let bar = if enabled && std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(STEPS);
            if let Ok(style) = ProgressStyle::with_template(
                "{msg} [{bar:40}] {percent:>3} % {elapsed} (eta {eta})",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_message(what.to_string());
            bar
        } else {
            ProgressBar::hidden()
        };
        Progress { bar }
    }

    /// Record that `fraction` (0 to 1) of the run is done.
    pub fn set(&self, fraction: f64) {
        self.bar
            .set_position((fraction.clamp(0.0, 1.0) * STEPS as f64).round() as u64);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
