//! Fluid films and bearings: short-bearing (Ocvirk) films with half-Sommerfeld cavitation, floating bushes, plain journals, linear coefficients.

pub mod coefficients;
mod error;
pub mod film;
pub mod floating_bush;
mod integrals;
pub mod long;
pub mod plain;
pub mod viscosity;

pub use error::{BearingError, FilmError};
pub use film::{Film, FilmKinematics, FilmOptions, FilmResponse};
pub use floating_bush::{
    BodyState, BushEquilibrium, BushResponse, FloatingBushBearing, RingSpeedMode,
};
pub use plain::PlainBearing;
