//! Fluid films and bearings: short-bearing (Ocvirk) films with half-Sommerfeld cavitation, floating bushes, plain journals, linear coefficients.

pub mod coefficients;
mod error;
pub mod film;
mod integrals;

pub use error::{BearingError, FilmError};
pub use film::{Film, FilmKinematics, FilmOptions, FilmResponse};
