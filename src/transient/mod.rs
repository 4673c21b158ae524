//! Time integration of the nonlinear rotor-bearing system.
//!
//! `Simulator` is the shape an FMU `doStep` needs: construct from a model and settings, set the
//! shaft speed, `advance_to(t)`, read `outputs()`. All evolving state lives in the plain-data
//! `SimState`, so a snapshot is a clone and serialization is serde.
//!
//! Beside it: `oil` (the oil-temperature law of the films, `Simulator::set_oil`), `inputs`
//! (inputs along straight lines over an interval, `Simulator::advance_inputs_to`) and `running`
//! (trailing-window p-p amplitudes, orbit diameters and whirl, fed from the step observer) and
//! `sampling` (states on a uniform grid, interpolated inside the integrator's steps).

mod free_shaft;
mod inputs;
mod oil;
pub mod running;
mod sampling;
mod simulator;

pub use free_shaft::{FreeShaftLines, FreeShaftReached, ShaftBalance};
pub use inputs::{InputLine, InputLines, InputsReached};
pub use oil::{OilLaw, NOMINAL_SUPPLY_TEMPERATURE};
pub use sampling::UniformSampler;

pub use simulator::{
    BearingOutput, OutputEvaluator, ProbeOutput, RubOutput, SimError, SimOutputs, SimSettings,
    SimState, Simulator, SolverKind, AUTO_IMPLICIT_RTOL, DEFAULT_RELATIVE_TOLERANCE,
    FIXED_COST_STEP, MAX_SHAFT_SPEED, TIME_RESOLUTION,
};
