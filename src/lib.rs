//! TurboRotor: rotor dynamics of a turbocharger on floating-bush bearings.
//!
//! Layers, top to bottom (data flows one way): `model` (files with units -> SI plain data),
//! `fe` (Timoshenko rotor), `bearing` (fluid films, floating bushes), `system` (one assembly of
//! the machine, the nonlinear state-space), `ode` (generic integrators, no domain imports),
//! `analysis` (critical speeds, eigenvalues), `transient` (the simulator), `results`
//! (signal processing of sampled runs: start-up transient, orbit size, whirl spectra, limit
//! cycles) and `study` (runs of the simulator summarised with `results`).
//! `fmi` adapts the simulator to FMI 2.0 Co-Simulation and owns no physics. The command-line tool
//! and its SVG figures live with the `turborotor` binary (`src/bin/turborotor/`), so the FMU's
//! cdylib carries neither.

pub mod analysis;
pub mod bearing;
pub mod fe;
pub mod fmi;
pub mod model;
mod numeric;
pub mod ode;
pub mod results;
pub mod study;
pub mod system;
pub mod transient;
pub mod units;
