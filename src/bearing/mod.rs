//! Fluid films and bearings: short-bearing (Ocvirk) films with half-Sommerfeld cavitation, floating bushes, plain journals, linear coefficients.

pub mod film;
mod integrals;

pub use film::{Film, FilmError, FilmKinematics, FilmOptions, FilmResponse};
