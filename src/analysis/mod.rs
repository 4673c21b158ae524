//! Linear analyses: critical speeds with strain energy, critical speed map, damped eigenvalues,
//! Campbell diagram, whole-rotor static equilibrium on fluid films and its linearisation.

mod campbell;
mod critical;
mod eigen;
mod energy;
mod equilibrium;
mod film_sweep;
mod linear;
mod linearise;
mod stability;
mod unbalance_response;

pub use campbell::{
    campbell, campbell_with, crossings, Campbell, CampbellMode, CampbellOptions, CampbellPoint,
    Crossing,
};
pub use critical::{
    critical_speed_map, critical_speeds, CriticalSpeed, CriticalSpeedMapPoint, CriticalSpeeds,
    PlanarStation,
};
pub use eigen::{
    damped_modes, damped_modes_reduced, generalized_symmetric, state_matrix,
    undamped_natural_frequencies, wheel_phase, DampedMode, DampedModes, EigenOptions, ModalBasis,
    ReducedSystem, StationShape, WheelPhase, WhirlDirection,
};
pub use energy::{energy_split, EnergySplit};
pub use equilibrium::{
    static_equilibrium, static_equilibrium_condensed, static_equilibrium_from,
    static_equilibrium_of, BearingEquilibrium, EquilibriumOptions, FilmState, RotorEquilibrium,
    StaticCondensation, SupportKind,
};
pub use film_sweep::{FilmSweepModel, DEFAULT_SWEEP_MODES};
pub use linear::{
    interpolate_linear_bearing, isotropic_bearing_system, linear_system_at_speed,
    BearingCoefficients, DofLabel, EnergyGroup, EnergyTerm, LinearSystem, LinearSystemBuilder,
};
pub use linearise::{
    all_bearings_linear, linear_system_at_equilibrium, linear_system_of_assembly,
    linear_system_of_model, ring_body,
};
pub use stability::{
    stability_map, stability_transitions, StabilityMap, StabilityOptions, StabilityPoint,
    StabilityTransition,
};
pub use unbalance_response::{
    ellipse_max_radius, linear_unbalance_amplitudes, unbalance_response, BearingOrbit,
    DeflectedShape, HarmonicBalance, HarmonicSolution, LinearBearingResponse, LinearPoint,
    LinearReference, NonlinearPoint, ProbeOrbit, ShapeAt, SolveStatus, UnbalanceResponse,
    UnbalanceResponseOptions, UnbalanceResponsePoint, C64,
};

/// Error of the analysis layer: the system cannot be built, or an analysis fails (no convergence,
/// a singular matrix, an argument out of range).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The FE rotor cannot be assembled.
    #[error("{0}")]
    Rotor(#[from] crate::fe::FeError),
    /// The rotor-bearing system cannot be built or evaluated.
    #[error("{0}")]
    System(#[from] crate::system::SystemError),
    /// The analysis itself failed; the message says where and why.
    #[error("{0}")]
    Failed(String),
}

impl AnalysisError {
    /// An analysis failure with its reason.
    pub fn new(message: String) -> Self {
        AnalysisError::Failed(message)
    }
}
