//! Fluid films and bearings: short-bearing (Ocvirk) films with half-Sommerfeld cavitation,
//! floating bushes, plain journals, linear coefficients.
//!
//! * [`film`]: one short pi-film. `Film::response` (forces, torques, power, contact flags) and
//!   `Film::force_jacobian` / `Film::full_jacobian` (analytic) are the hot-path calls: closed
//!   forms, f64 scalars, no allocation, no dynamic dispatch.
//! * [`floating_bush`]: the floating-bush element (two films in series through a spinning ring),
//!   its Jacobians, the seized mode, the ring speed ratio and the static equilibrium.
//! * [`plain`]: plain journal bearing; [`linear`]: speed-tabulated linear bearings and
//!   `BearingElement`, built from any `model::BearingKind`.
//! * [`coefficients`]: closed-form short-bearing coefficients, static relations, Lund's threshold,
//!   linearisation from the analytic Jacobian, series-film impedance.
//! * [`viscosity`]: Walther / ASTM D341 viscosity and the density law.
//! * [`long`]: optional long-bearing (Sommerfeld) Guembel film; [`thermal`]: optional lumped
//!   film temperatures of a floating bush.

pub mod coefficients;
mod error;
pub mod film;
pub mod floating_bush;
mod integrals;
mod lanes;
pub mod linear;
pub mod long;
pub mod plain;
pub mod thermal;

pub use error::{BearingError, FilmError};
pub use film::{Film, FilmKinematics, FilmOptions, FilmResponse};
pub use floating_bush::{
    BodyState, BushEquilibrium, BushResponse, FloatingBushBearing, RingSpeedMode,
};
pub use linear::{BearingElement, LinearTable};
pub use plain::PlainBearing;
