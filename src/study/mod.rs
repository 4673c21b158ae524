//! Runs of the nonlinear simulator summarised with the results layer: a constant-speed transient
//! (`run`), the source paper's study presets (`presets`) and a stepped run-up with short-time
//! spectra (`runup`). Physics comes from `transient`; signal processing from `results`.

mod presets;
mod run;
mod runup;
mod series;

pub use presets::{Study, PAPER_UNBALANCE};
pub use run::{
    run_constant_speed, run_constant_speed_with_progress, BearingSummary, LineSummary,
    ProbeSummary, RingSpinSettling, RubSummary, RunSettings, RunSummary, StartPoint, TransientRun,
    MIN_REVOLUTIONS, RING_SETTLED_FRACTION, RING_SETTLE_BAND,
};
pub use runup::{
    run_up, run_up_with_progress, RunupBlock, RunupResult, RunupSettings, SpeedProfile,
    MIN_BLOCK_REVOLUTIONS,
};
pub use series::{BearingSeries, RubSeries, TimeSeries};

use crate::results::ResultsError;
use crate::transient::SimError;

/// Metres per mil.
pub const M_PER_MIL: f64 = 25.4e-6;
/// N per lbf.
pub const N_PER_LBF: f64 = 4.448_221_615_260_5;

/// Error of a study run; the layers' errors below are kept as sources.
#[derive(Debug, Clone, thiserror::Error)]
pub enum StudyError {
    /// A run setting is out of range: (field, value, allowed range).
    #[error("{field} = {value} is out of range: expected {expected}")]
    InvalidInput {
        field: String,
        value: f64,
        expected: String,
    },
    /// The model does not suit the study.
    #[error("{0}")]
    Model(String),
    /// The FE rotor cannot be assembled.
    #[error("{0}")]
    Rotor(#[from] crate::fe::FeError),
    /// The simulator failed.
    #[error("simulation: {0}")]
    Simulation(#[from] SimError),
    /// The results layer rejected the record.
    #[error("results: {0}")]
    Results(#[from] ResultsError),
}
