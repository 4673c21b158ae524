//! Results of a transient run, from sampled probe signals: start-up transient detection, orbit
//! size after it, whirl spectra of z = x + i y (forward/backward), dominant and sub-synchronous
//! lines, and limit-cycle detection.
//!
//! Signal processing only: no physics, no simulator, no FMI. Inputs are plain uniformly sampled
//! records (time [s], x and y [m]); the running speed enters only to express frequencies as
//! orders and to size windows in revolutions.

mod fft;
mod limit_cycle;
mod orbit;
mod probe;
mod settle;
mod spectrum;
pub mod streaming;

pub use fft::{
    dtft_moments, dtft_peak, fft_forward, fft_in_place, hann, next_power_of_two, twiddle_table,
    Complex, Complex64,
};
pub use limit_cycle::{classify, LimitCycle, OrbitState};
pub use orbit::{max_diameter, orbit_size, OrbitSize};
pub use probe::{analyse_orbit, AnalysisOptions, OrbitAnalysis};
pub use settle::{detect_settling, rms_radius, SettleOptions, Settling, WindowSize};
pub use spectrum::{
    dominant_subsynchronous, whirl_lines, whirl_spectrum, LineOptions, Spectrum, Whirl, WhirlLine,
};

/// Bad input to a results routine: what was wrong and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultsError {
    pub what: String,
    pub detail: String,
}

impl ResultsError {
    pub(crate) fn invalid(what: &str, detail: String) -> ResultsError {
        ResultsError {
            what: what.to_string(),
            detail,
        }
    }
}

impl std::fmt::Display for ResultsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.what, self.detail)
    }
}

impl std::error::Error for ResultsError {}
