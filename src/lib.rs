//! TurboRotor: rotor dynamics of a turbocharger on floating-bush bearings.
//!
//! Layers, top to bottom (data flows one way): `model` (files with units -> SI plain data),
//! `fe` (Timoshenko rotor), `bearing` (fluid films, floating bushes), `system` (nonlinear
//! state-space), `analysis` (critical speeds, eigenvalues), `transient` (time integration), `results`
//! (signal processing of sampled runs: start-up transient, orbit size, whirl spectra, limit
//! cycles) and `study` (runs of the simulator summarised with `results`).
//! `fmi` adapts the simulator to FMI 2.0 Co-Simulation and owns no physics. The command-line tool
//! and its SVG figures live with the `turborotor` binary (`src/bin/turborotor/`), so the FMU's
//! cdylib carries neither.

pub mod analysis;
pub mod bearing;
pub mod elementary;
pub mod fe;
pub mod fmi;
pub mod linalg;
pub mod matvec;
pub mod model;
pub mod results;
pub mod study;
pub mod system;
pub mod transient;
pub mod units;
