//! PROVISIONAL: API of the simulator the FMU drives. The physics body is being written; until it
//! lands `advance_to` only advances time. Signatures are the contract for the FMI layer.

use crate::model::RotorModel;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimSettings {
    /// Gravitational acceleration along -y [m/s^2].
    pub gravity: f64,
    /// Relative tolerance of the error-controlled integrator.
    pub relative_tolerance: f64,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            gravity: 9.80665,
            relative_tolerance: 1e-6,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// An argument is out of its allowed range: (what, value, allowed range).
    InvalidInput {
        field: String,
        value: f64,
        expected: String,
    },
    /// The model cannot be simulated (missing bearings, etc.).
    Model(String),
    /// The integrator failed (step size underflow, non-finite state, film contact...).
    Solver(String),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::InvalidInput {
                field,
                value,
                expected,
            } => {
                write!(f, "{field} = {value} is out of range: expected {expected}")
            }
            SimError::Model(m) => write!(f, "model error: {m}"),
            SimError::Solver(m) => write!(f, "solver error: {m}"),
        }
    }
}
impl std::error::Error for SimError {}

/// Motion of one probe station.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ProbeOutput {
    /// Horizontal displacement [m].
    pub x: f64,
    /// Vertical displacement [m].
    pub y: f64,
}

/// Quantities of one bearing.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BearingOutput {
    /// Ring spin [rad/s].
    pub ring_speed: f64,
    /// Ring speed / shaft speed [-] (0 when the shaft is at rest).
    pub ring_speed_ratio: f64,
    /// Inner film eccentricity ratio [-].
    pub inner_eccentricity: f64,
    /// Outer film eccentricity ratio [-].
    pub outer_eccentricity: f64,
    /// Minimum inner film thickness [m].
    pub inner_min_film: f64,
    /// Minimum outer film thickness [m].
    pub outer_min_film: f64,
    /// Force transmitted to the housing, x [N].
    pub force_x: f64,
    /// Force transmitted to the housing, y [N].
    pub force_y: f64,
    /// Friction power dissipated in both films [W].
    pub friction_power: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SimOutputs {
    /// One per model probe, in model order.
    pub probes: Vec<ProbeOutput>,
    /// One per model bearing, in model order.
    pub bearings: Vec<BearingOutput>,
    /// Sum of the bearings' friction power [W].
    pub total_friction_power: f64,
}

/// Everything that evolves in time. Plain data: a snapshot is a clone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    pub time: f64,
    /// Prescribed shaft speed [rad/s].
    pub shaft_speed: f64,
    pub outputs: SimOutputs,
}

pub struct Simulator {
    state: SimState,
}

impl Simulator {
    /// Build the simulator for a model. The initial time is `start_time`.
    pub fn new(
        model: &RotorModel,
        _settings: &SimSettings,
        start_time: f64,
    ) -> Result<Self, SimError> {
        let outputs = SimOutputs {
            probes: vec![ProbeOutput::default(); model.probes.len()],
            bearings: vec![BearingOutput::default(); model.bearings.len()],
            total_friction_power: 0.0,
        };
        Ok(Simulator {
            state: SimState {
                time: start_time,
                shaft_speed: 0.0,
                outputs,
            },
        })
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Set the shaft speed [rad/s] used from now on. Must be finite, 0 <= speed <= 50,000 rad/s.
    pub fn set_shaft_speed(&mut self, speed: f64) -> Result<(), SimError> {
        if !speed.is_finite() || !(0.0..=MAX_SHAFT_SPEED).contains(&speed) {
            return Err(SimError::InvalidInput {
                field: "shaft_speed".into(),
                value: speed,
                expected: format!("a finite speed in [0, {MAX_SHAFT_SPEED}] rad/s"),
            });
        }
        self.state.shaft_speed = speed;
        Ok(())
    }

    /// Integrate from the current time to `t_end` (> current time), landing exactly on it.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        if !t_end.is_finite() || t_end < self.state.time {
            return Err(SimError::InvalidInput {
                field: "t_end".into(),
                value: t_end,
                expected: format!("a finite time >= {}", self.state.time),
            });
        }
        self.state.time = t_end;
        Ok(())
    }

    pub fn outputs(&self) -> &SimOutputs {
        &self.state.outputs
    }

    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// Restore a snapshot taken from a simulator of the same model.
    pub fn restore(&mut self, state: &SimState) -> Result<(), SimError> {
        if state.outputs.probes.len() != self.state.outputs.probes.len()
            || state.outputs.bearings.len() != self.state.outputs.bearings.len()
        {
            return Err(SimError::Model(
                "snapshot does not belong to this model".into(),
            ));
        }
        self.state = state.clone();
        Ok(())
    }
}

/// Upper bound of the shaft speed input [rad/s] (about 477,000 rpm).
pub const MAX_SHAFT_SPEED: f64 = 50_000.0;
