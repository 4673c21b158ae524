//! Generic integrators of first-order systems y' = f(t, y): the `OdeSystem` trait, explicit
//! Dormand-Prince 5(4), the linearly implicit Rosenbrock family and their step control. Nothing
//! here knows rotors or bearings: the domain enters only through `OdeSystem`.

pub mod integrator;
pub mod rosenbrock;

pub use integrator::{DormandPrince, IntegrationError, OdeSystem, StateKind, StepControl};
pub use rosenbrock::{Method, Rosenbrock};
