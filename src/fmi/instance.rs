//! One FMU instance: the plain-data `InstanceState` (what fmi2GetFMUstate saves and
//! fmi2SerializeFMUstate writes), the FMI 2.0 Co-Simulation state machine (life cycle, steps,
//! FMU states) and the simulator it drives. Variable access is in `access`, the parameters and
//! their mapping onto the model in `parameters`. No physics here: the oil-temperature law, the
//! input lines and the running outputs are the transient layer's.

use super::bindings::fmi2Status;
use super::error::FmuError;
use super::logging::{Category, Logger};
pub use super::parameters::{
    apply_parameters, bearing_layout, BearingLayout, DerivativeOutcome, Experiment,
    InputDerivatives, Parameters,
};
use super::parameters::{real_start, ModelInEffect};
use super::variables::{self, BaseType, Setting, Variable};
use crate::model::{load_model_file, RotorModel};
use crate::transient::running::{RunningOutputs, RunningSettings, RunningState};
use crate::transient::{
    FreeShaftLines, InputLine, InputLines, SimError, SimSettings, SimState, Simulator,
};
use serde::{Deserialize, Serialize};
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// File name of the default model inside the FMU's resources directory.
pub const DEFAULT_MODEL_FILE: &str = "reference-turbo.toml";

/// States of FMI 2.0 section 4.2.4 that this FMU can be in (it never returns fmi2Discard or
/// fmi2Pending, so stepFailed / stepCanceled do not occur).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// After a failed step or an internal error: only Reset, FreeInstance, SetFMUstate and Get.
    Error,
}

/// What a successful fmi2DoStep reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    Completed,
    /// The shaft speed line left the input's range inside the step and was held at the bound
    /// (logged; fmi2DoStep returns fmi2Warning).
    InputClamped,
}

/// Everything that defines the instance's behaviour from now on. Plain data: a saved FMU state is
/// a clone; its serialization is position-independent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InstanceState {
    pub phase: Phase,
    pub parameters: Parameters,
    /// Input `shaft.speed` [rad/s].
    pub shaft_speed: f64,
    /// Input `oil.supply_temperature` [K].
    pub oil_supply_temperature: f64,
    /// Input `oil.viscosity_scale` [-].
    pub viscosity_scale: f64,
    /// Inputs `turbine.torque` and `compressor.torque` [N m] (free-shaft mode).
    #[serde(default)]
    pub turbine_torque: f64,
    #[serde(default)]
    pub compressor_torque: f64,
    /// First time derivatives of the continuous inputs (fmi2SetRealInputDerivatives).
    #[serde(default)]
    pub input_derivatives: InputDerivatives,
    pub experiment: Experiment,
    /// Current communication time (the master's, adopted at every step).
    pub time: f64,
    pub last_successful_time: f64,
    /// The simulator's state; filled when a snapshot is taken after initialization.
    pub simulator: Option<SimState>,
    /// The running outputs' samples; filled with `simulator`.
    #[serde(default)]
    pub running: Option<RunningState>,
}

impl Default for InstanceState {
    fn default() -> Self {
        InstanceState {
            phase: Phase::Instantiated,
            parameters: Parameters::default(),
            shaft_speed: real_start(Setting::ShaftSpeed),
            oil_supply_temperature: real_start(Setting::OilSupplyTemperature),
            viscosity_scale: real_start(Setting::ViscosityScale),
            turbine_torque: real_start(Setting::TurbineTorque),
            compressor_torque: real_start(Setting::CompressorTorque),
            input_derivatives: InputDerivatives::default(),
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            simulator: None,
            running: None,
        }
    }
}

/// What the live simulator was built from; a different key means "rebuild".
#[derive(Debug, Clone, PartialEq)]
struct BuildKey {
    parameters: Parameters,
    experiment: Experiment,
}

pub(super) struct LiveSimulator {
    key: BuildKey,
    pub(super) layout: BearingLayout,
    /// The model's settings the simulator runs with (the calculated parameters).
    pub(super) in_effect: ModelInEffect,
    pub(super) simulator: Simulator,
    pub(super) running: RunningOutputs,
}

/// The running outputs for the parameters, named as the FMU's parameters when refused.
fn running_outputs(p: &Parameters, simulator: &Simulator) -> Result<RunningOutputs, FmuError> {
    let settings = RunningSettings {
        window: p.pp_window,
        sample_interval: p.sample_interval,
        whirl_threshold: p.whirl_threshold,
    };
    RunningOutputs::new(&settings, simulator).map_err(|e| FmuError::InvalidValue {
        name: "outputs.pp_window / outputs.sample_interval".into(),
        value: format!("{} s / {} s", p.pp_window, p.sample_interval),
        expected: e.to_string(),
    })
}

/// The line of a continuous input `v` from `value` with `slope`, within the input's range.
fn input_line(v: &Variable, value: f64, slope: f64) -> InputLine {
    InputLine {
        value,
        slope,
        min: v.min.unwrap_or(f64::NEG_INFINITY),
        max: v.max.unwrap_or(f64::INFINITY),
    }
}

fn simulation(e: SimError) -> FmuError {
    FmuError::Simulation(e.to_string())
}

pub struct Instance {
    pub logger: Logger,
    resource_dir: Option<PathBuf>,
    /// Why `resource_dir` is None (shown when a model must be read from the resources).
    resource_problem: String,
    pub state: InstanceState,
    pub(super) live: Option<LiveSimulator>,
    /// Last model file read: (model_file parameter, parsed model).
    model_cache: Option<(String, RotorModel)>,
    /// Strings handed out by fmi2GetString stay valid until the next call on this instance.
    pub string_buffer: Vec<CString>,
    /// Why the instance is in the Error state (named in every refused call after it).
    failure: Option<String>,
}

/// Time comparison tolerance for the stop time.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Relative part of the communication-point tolerance: a master's time that differs from the
/// FMU's by at most this times the larger magnitude (or `POINT_ULPS` units in the last place) is
/// the same time, rounded differently (accumulated `t += h`, `t0 + k h`, decimal round trips).
pub const POINT_RELATIVE_TOLERANCE: f64 = 4e-12;
pub const POINT_ULPS: f64 = 4.0;

/// How far a `currentCommunicationPoint` may be from the FMU's time `t` and still be snapped.
pub fn communication_point_tolerance(t: f64, current: f64) -> f64 {
    let scale = t.abs().max(current.abs());
    let ulp = if scale > 0.0 {
        f64::from_bits(scale.to_bits() + 1) - scale
    } else {
        f64::from_bits(1)
    };
    (POINT_RELATIVE_TOLERANCE * scale).max(POINT_ULPS * ulp)
}

impl Instance {
    /// A new instance; reads and checks the default model so that a missing or unreadable
    /// resources directory is reported by fmi2Instantiate.
    pub fn new(logger: Logger, resource_dir: Result<PathBuf, String>) -> Result<Self, FmuError> {
        let (resource_dir, resource_problem) = match resource_dir {
            Ok(dir) => (Some(dir), String::new()),
            Err(problem) => (None, problem),
        };
        let mut instance = Instance {
            logger,
            resource_dir,
            resource_problem,
            state: InstanceState::default(),
            live: None,
            model_cache: None,
            string_buffer: Vec::new(),
            failure: None,
        };
        // Build the variable tables now: stepping and variable access must not allocate.
        variables::find(BaseType::Real, 0);
        variables::continuous_inputs();
        let model_file = instance.state.parameters.model_file.clone();
        let model = instance.model(&model_file)?;
        bearing_layout(&model)?;
        Ok(instance)
    }

    /// Refuse a call outside `phases` (FMI 2.0.4 section 4.2.4), naming the earlier failure
    /// when the instance is in the Error state.
    pub(super) fn allowed(&self, phases: &[Phase], text: &'static str) -> Result<(), FmuError> {
        let phase = self.state.phase;
        if phases.contains(&phase) {
            return Ok(());
        }
        Err(FmuError::WrongState {
            phase,
            allowed: text,
            failure: match phase {
                Phase::Error => Some(self.failure.clone().unwrap_or_else(|| {
                    "an earlier call failed (state restored in the Error state)".into()
                })),
                _ => None,
            },
        })
    }

    /// Enter the Error state (a failed step, an internal error); `reason` is named by every
    /// call refused from now on until fmi2Reset or fmi2SetFMUstate.
    pub fn fail(&mut self, reason: String) {
        self.state.phase = Phase::Error;
        self.failure = Some(reason);
    }

    fn model_path(&self, model_file: &str) -> Result<PathBuf, FmuError> {
        let relative = if model_file.is_empty() {
            Path::new(DEFAULT_MODEL_FILE)
        } else if Path::new(model_file).is_absolute() {
            return Ok(PathBuf::from(model_file));
        } else {
            Path::new(model_file)
        };
        match &self.resource_dir {
            Some(dir) => Ok(dir.join(relative)),
            None => Err(FmuError::Model(format!(
                "model_file = '{model_file}' is read from the FMU's resources directory, but {}",
                self.resource_problem
            ))),
        }
    }

    /// The parsed model for a `model_file` value (cached for the last file).
    fn model(&mut self, model_file: &str) -> Result<RotorModel, FmuError> {
        if let Some((file, model)) = &self.model_cache {
            if file == model_file {
                return Ok(model.clone());
            }
        }
        let path = self.model_path(model_file)?;
        let model = load_model_file(&path).map_err(|e| FmuError::Model(e.to_string()))?;
        self.model_cache = Some((model_file.to_string(), model.clone()));
        Ok(model)
    }

    fn build_key(&self) -> BuildKey {
        BuildKey {
            parameters: self.state.parameters.clone(),
            experiment: self.state.experiment.clone(),
        }
    }

    fn settings(&self) -> SimSettings {
        let p = &self.state.parameters;
        let tolerance = match self.state.experiment.tolerance {
            Some(t) if t > 0.0 && t.is_finite() => t.min(p.relative_tolerance),
            _ => p.relative_tolerance,
        };
        SimSettings {
            gravity: p.gravity,
            relative_tolerance: tolerance,
            ..SimSettings::default()
        }
    }

    /// Build the simulator from the current parameters unless the live one was built from them.
    /// A rebuilt simulator starts at the experiment's start time.
    pub(super) fn ensure_simulator(&mut self) -> Result<&mut LiveSimulator, FmuError> {
        // Compare in place: building the key clones strings, which doStep must not do.
        let stale = self.live.as_ref().is_none_or(|live| {
            live.key.parameters != self.state.parameters
                || live.key.experiment != self.state.experiment
        });
        if stale {
            let key = self.build_key();
            self.live = None;
            let model = self.model(&key.parameters.model_file)?;
            let layout = bearing_layout(&model)?;
            let model = apply_parameters(&model, layout, &key.parameters)?;
            let mut in_effect = ModelInEffect::of(&model, layout);
            let settings = self.settings();
            let mut simulator = Simulator::new(&model, &settings, key.experiment.start_time)
                .map_err(|e| FmuError::Model(e.to_string()))?;
            in_effect.polar_moment = simulator.system().polar_moment();
            // Free-shaft mode starts at its start speed; else the input's speed.
            let speed = if key.parameters.free_shaft {
                key.parameters.start_speed
            } else {
                self.state.shaft_speed
            };
            simulator
                .set_shaft_speed(speed)
                .map_err(|e| FmuError::Simulation(e.to_string()))?;
            let running = running_outputs(&key.parameters, &simulator)?;
            simulator
                .set_oil(
                    self.state.oil_supply_temperature,
                    self.state.viscosity_scale,
                )
                .map_err(simulation)?;
            self.logger.event(&format!(
                "simulator built for model '{}' ({} bearings, {} probes) at t = {}",
                model.name,
                model.bearings.len(),
                model.probes.len(),
                key.experiment.start_time
            ));
            let live = LiveSimulator {
                key,
                layout,
                in_effect,
                simulator,
                running,
            };
            self.live = Some(live);
        }
        self.live
            .as_mut()
            .ok_or_else(|| FmuError::Simulation("the simulator could not be built".into()))
    }

    /// The live simulator for fmi2DoStep. Parameters and the experiment are fixed once
    /// initialization is over (the setters refuse them; fmi2SetFMUstate and fmi2Reset rebuild or
    /// drop the simulator), so in StepComplete a live simulator is current without comparing
    /// its key (a string comparison per step).
    fn stepping_simulator(&mut self) -> Result<&mut LiveSimulator, FmuError> {
        let current = self.state.phase == Phase::StepComplete && self.live.is_some();
        if !current {
            return self.ensure_simulator();
        }
        debug_assert!(self.live.as_ref().is_some_and(|live| {
            live.key.parameters == self.state.parameters
                && live.key.experiment == self.state.experiment
        }));
        self.live
            .as_mut()
            .ok_or_else(|| FmuError::Simulation("no simulator".into()))
    }

    // ---- life cycle ------------------------------------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        self.allowed(&[Phase::Instantiated], "Instantiated")?;
        if !start.is_finite() {
            return Err(FmuError::InvalidValue {
                name: "startTime".into(),
                value: start.to_string(),
                expected: "a finite time".into(),
            });
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(FmuError::InvalidValue {
                    name: "stopTime".into(),
                    value: stop.to_string(),
                    expected: format!("a finite time >= startTime = {start}"),
                });
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(FmuError::InvalidValue {
                    name: "tolerance".into(),
                    value: tol.to_string(),
                    expected: "a finite value > 0".into(),
                });
            }
        }
        self.state.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        self.state.time = start;
        self.state.last_successful_time = start;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.allowed(&[Phase::Instantiated], "Instantiated")?;
        self.state.phase = Phase::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.allowed(&[Phase::InitializationMode], "InitializationMode")?;
        self.ensure_simulator()?;
        self.state.time = self.state.experiment.start_time;
        self.state.last_successful_time = self.state.time;
        self.state.phase = Phase::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), FmuError> {
        self.allowed(&[Phase::StepComplete], "StepComplete")?;
        self.state.phase = Phase::Terminated;
        Ok(())
    }

    /// Back to the freshly instantiated state with every start value restored.
    pub fn reset(&mut self) {
        self.state = InstanceState::default();
        self.live = None;
        self.string_buffer.clear();
        self.failure = None;
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<StepStatus, FmuError> {
        self.allowed(&[Phase::StepComplete], "StepComplete")?;
        if !(h.is_finite() && h > 0.0) {
            return Err(FmuError::InvalidValue {
                name: "communicationStepSize".into(),
                value: h.to_string(),
                expected: "a finite step > 0".into(),
            });
        }
        let time = self.state.time;
        let tolerance = communication_point_tolerance(time, current);
        if !current.is_finite() || (current - time).abs() > tolerance {
            return Err(FmuError::InvalidValue {
                name: "currentCommunicationPoint".into(),
                value: format!("{current} s"),
                expected: format!(
                    "the FMU's time {time} s (they differ by {:e} s; rounding tolerance {tolerance:e} s); use fmi2SetFMUstate to go back in time",
                    (current - time).abs()
                ),
            });
        }
        let t_end = current + h;
        if let Some(stop) = self.state.experiment.stop_time {
            if t_end > stop + time_tolerance(stop) {
                return Err(FmuError::InvalidValue {
                    name: "currentCommunicationPoint + communicationStepSize".into(),
                    value: t_end.to_string(),
                    expected: format!("<= stopTime = {stop} given in fmi2SetupExperiment"),
                });
            }
        }
        let slopes = self.state.input_derivatives;
        if self.state.parameters.free_shaft {
            return self.do_free_step(current, t_end);
        }
        let [speed_var, ..] = *variables::continuous_inputs();
        let (oil_supply_temperature, viscosity_scale) = self.oil_lines();
        let lines = InputLines {
            shaft_speed: input_line(speed_var, self.state.shaft_speed, slopes.shaft_speed),
            oil_supply_temperature,
            viscosity_scale,
        };
        // Integrator steps no longer than the running outputs' resampler allows (at the higher
        // end of a speed ramp); every accepted step is a knot of the resampler.
        let reached = self.integrate(current, t_end, |sim, knot| {
            let r =
                sim.advance_inputs_to(t_end, &lines, &RunningOutputs::max_knot_interval, knot)?;
            Ok((r.integrated, r))
        })?;
        // Below the simulator's time resolution nothing was integrated: the FMU's time still
        // advances exactly, and the interval is integrated with the next step beyond it.
        self.state.shaft_speed = reached.shaft_speed;
        self.state.oil_supply_temperature = reached.oil_supply_temperature;
        self.state.viscosity_scale = reached.viscosity_scale;
        self.state.time = t_end;
        self.state.last_successful_time = t_end;
        if let Some(at) = reached.speed_held_from {
            self.logger.log(
                fmi2Status::fmi2Warning,
                Category::StatusWarning,
                &format!(
                    "fmi2DoStep: shaft.speed extrapolated with its derivative {} rad/s2 reached the bound {} rad/s of its range [{}, {}] at t = {at}; held there to t = {t_end}",
                    slopes.shaft_speed,
                    reached.shaft_speed,
                    lines.shaft_speed.min,
                    lines.shaft_speed.max,
                ),
            );
            return Ok(StepStatus::InputClamped);
        }
        Ok(StepStatus::Completed)
    }

    /// The oil inputs' lines over the step from the current time.
    fn oil_lines(&self) -> (InputLine, InputLine) {
        let slopes = self.state.input_derivatives;
        let [_, supply_var, scale_var, _, _] = *variables::continuous_inputs();
        (
            input_line(
                supply_var,
                self.state.oil_supply_temperature,
                slopes.oil_supply_temperature,
            ),
            input_line(
                scale_var,
                self.state.viscosity_scale,
                slopes.viscosity_scale,
            ),
        )
    }

    /// Run `advance` on the live simulator with every accepted step fed to the running outputs
    /// (it returns whether it integrated, and what it reached); a failure puts the instance in
    /// the Error state with the reason logged.
    fn integrate<R>(
        &mut self,
        current: f64,
        t_end: f64,
        advance: impl FnOnce(&mut Simulator, &mut dyn FnMut(f64, &[f64])) -> Result<(bool, R), SimError>,
    ) -> Result<R, FmuError> {
        let live = self.stepping_simulator()?;
        let running = &mut live.running;
        match advance(&mut live.simulator, &mut |t: f64, y: &[f64]| {
            running.knot(t, y)
        }) {
            Ok((integrated, reached)) => {
                if integrated {
                    live.running.finish_step(live.simulator.state().shaft_speed);
                }
                Ok(reached)
            }
            Err(e) => {
                let message = format!("step from t = {current} to {t_end}: {e}");
                self.fail(format!("fmi2DoStep failed: {message}"));
                Err(FmuError::Simulation(message))
            }
        }
    }

    /// fmi2DoStep in free-shaft mode: the speed from the torque balance (the library's
    /// `Simulator::advance_free_to`); a speed leaving its range or a failed integration puts the
    /// instance in the Error state with the reason logged by the caller.
    fn do_free_step(&mut self, current: f64, t_end: f64) -> Result<StepStatus, FmuError> {
        let slopes = self.state.input_derivatives;
        let [_, _, _, turbine_var, compressor_var] = *variables::continuous_inputs();
        let (oil_supply_temperature, viscosity_scale) = self.oil_lines();
        let lines = FreeShaftLines {
            turbine_torque: input_line(
                turbine_var,
                self.state.turbine_torque,
                slopes.turbine_torque,
            ),
            compressor_torque: input_line(
                compressor_var,
                self.state.compressor_torque,
                slopes.compressor_torque,
            ),
            oil_supply_temperature,
            viscosity_scale,
        };
        let reached = self.integrate(current, t_end, |sim, knot| {
            let r = sim.advance_free_to(t_end, &lines, &RunningOutputs::max_knot_interval, knot)?;
            Ok((r.integrated, r))
        })?;
        self.state.turbine_torque = reached.turbine_torque;
        self.state.compressor_torque = reached.compressor_torque;
        self.state.oil_supply_temperature = reached.oil_supply_temperature;
        self.state.viscosity_scale = reached.viscosity_scale;
        self.state.time = t_end;
        self.state.last_successful_time = t_end;
        Ok(StepStatus::Completed)
    }

    // ---- FMU state -------------------------------------------------------------------------

    pub fn snapshot(&self) -> InstanceState {
        let mut snapshot = self.state.clone();
        let live = match self.state.phase {
            Phase::StepComplete | Phase::Terminated | Phase::Error => self.live.as_ref(),
            Phase::Instantiated | Phase::InitializationMode => None,
        };
        snapshot.simulator = live.map(|live| live.simulator.state().clone());
        snapshot.running = live.map(|live| live.running.state().clone());
        snapshot
    }

    pub fn restore(&mut self, snapshot: &InstanceState) -> Result<(), FmuError> {
        let previous = std::mem::replace(&mut self.state, snapshot.clone());
        self.state.simulator = None;
        self.state.running = None;
        let (supply, scale) = (snapshot.oil_supply_temperature, snapshot.viscosity_scale);
        if let Some(sim_state) = &snapshot.simulator {
            let rebuilt = self.ensure_simulator().and_then(|live| {
                live.simulator
                    .restore(sim_state)
                    .map_err(|e| FmuError::State(e.to_string()))?;
                live.simulator.set_oil(supply, scale).map_err(simulation)?;
                match &snapshot.running {
                    Some(running) => live
                        .running
                        .restore(running)
                        .map_err(|e| FmuError::State(e.to_string())),
                    // A state without running outputs: a fresh window from here.
                    None => {
                        live.running = running_outputs(&live.key.parameters, &live.simulator)?;
                        Ok(())
                    }
                }
            });
            if let Err(e) = rebuilt {
                self.state = previous;
                self.live = None;
                return Err(e);
            }
        } else if matches!(snapshot.phase, Phase::StepComplete | Phase::Terminated) {
            self.state = previous;
            return Err(FmuError::State(
                "the state was saved after initialization but holds no simulator state".into(),
            ));
        }
        if self.state.phase != Phase::Error {
            self.failure = None;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::VARIABLES;

    fn initialized_instance(speed: f64) -> Instance {
        let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        let logger = Logger::new(
            None,
            std::ptr::null_mut(),
            CString::new("t").unwrap(),
            false,
        );
        let mut fmu = Instance::new(logger, Ok(resources)).unwrap();
        fmu.setup_experiment(None, 0.0, None).unwrap();
        fmu.enter_initialization_mode().unwrap();
        fmu.set_real(&[vr(Setting::ShaftSpeed)], &[speed]).unwrap();
        fmu.exit_initialization_mode().unwrap();
        fmu
    }

    fn vr(setting: Setting) -> u32 {
        variables::setting_variable(setting).value_reference
    }

    fn output(fmu: &mut Instance, name: &str) -> f64 {
        let v = VARIABLES.iter().find(|v| v.name == name).unwrap();
        let mut x = [f64::NAN];
        fmu.get_real(&[v.value_reference], &mut x).unwrap();
        x[0]
    }

    #[test]
    fn a_speed_derivative_ramps_the_speed_inside_the_step() {
        let (u0, du, h) = (9000.0, 4.0e5, 1e-3);
        let mut fmu = initialized_instance(u0);
        fmu.do_step(0.0, h).unwrap();
        // Held step: the angle grows by u0 h; the prescribed ring runs at 0.2 u0.
        let theta1 = output(&mut fmu, "shaft.angle");
        assert!((theta1 - u0 * h).abs() < 1e-12 * u0 * h, "{theta1}");
        let speed = vr(Setting::ShaftSpeed);
        let outcome = fmu
            .set_real_input_derivatives(&[speed], &[1], &[du])
            .unwrap();
        assert_eq!(outcome, DerivativeOutcome::Applied);
        assert_eq!(fmu.do_step(h, h).unwrap(), StepStatus::Completed);
        let theta2 = output(&mut fmu, "shaft.angle");
        let want = u0 * h + 0.5 * du * h * h;
        assert!(
            (theta2 - theta1 - want).abs() < 1e-12 * want,
            "{} vs {want}",
            theta2 - theta1
        );
        let ring = output(&mut fmu, "compressor_bearing.ring_speed");
        assert!((ring - 0.2 * (u0 + du * h)).abs() < 1e-9, "{ring}");
        // The input moved along its line; the next step continues it.
        assert_eq!(output(&mut fmu, "shaft.speed"), u0 + du * h);
        fmu.do_step(2.0 * h, h).unwrap();
        let theta3 = output(&mut fmu, "shaft.angle");
        let want = (u0 + du * h) * h + 0.5 * du * h * h;
        assert!((theta3 - theta2 - want).abs() < 1e-12 * want);
    }

    #[test]
    fn a_speed_line_leaving_the_range_is_held_at_the_bound() {
        let (u0, du, h) = (100.0, -1.0e6, 1e-3);
        let mut fmu = initialized_instance(u0);
        let speed = vr(Setting::ShaftSpeed);
        fmu.set_real_input_derivatives(&[speed], &[1], &[du])
            .unwrap();
        assert_eq!(fmu.do_step(0.0, h).unwrap(), StepStatus::InputClamped);
        // Ramp to 0 at t = u0 / |du| = 0.1 ms, then at rest: angle u0^2 / (2 |du|).
        let theta = output(&mut fmu, "shaft.angle");
        let want = u0 * u0 / (2.0 * du.abs());
        assert!((theta - want).abs() < 1e-12, "{theta} vs {want}");
        assert_eq!(output(&mut fmu, "shaft.speed"), 0.0);
    }

    #[test]
    fn bad_derivative_calls_are_refused_and_change_nothing() {
        let mut fmu = initialized_instance(9000.0);
        let speed = vr(Setting::ShaftSpeed);
        let scale = vr(Setting::ViscosityScale);
        let before = fmu.state.input_derivatives;
        let err = |r: Result<DerivativeOutcome, FmuError>| r.unwrap_err().to_string();
        let e = err(fmu.set_real_input_derivatives(&[scale, speed], &[1, 1], &[0.5, f64::NAN]));
        assert!(e.contains("shaft.speed") && e.contains("NaN"), "{e}");
        let e = err(fmu.set_real_input_derivatives(&[speed], &[0], &[1.0]));
        assert!(e.contains("order") && e.contains("shaft.speed"), "{e}");
        let e = err(fmu.set_real_input_derivatives(&[vr(Setting::Gravity)], &[1], &[1.0]));
        assert!(e.contains("gravity"), "{e}");
        let e = err(fmu.set_real_input_derivatives(&[9999], &[1], &[1.0]));
        assert!(e.contains("9999"), "{e}");
        assert_eq!(fmu.state.input_derivatives, before);
        // Order 2 is ignored, order 1 beside it taken.
        let outcome = fmu
            .set_real_input_derivatives(&[speed, speed], &[2, 1], &[7.0, 3.0])
            .unwrap();
        assert_eq!(
            outcome,
            DerivativeOutcome::HigherOrdersIgnored {
                ignored: 1,
                first: (speed, 2)
            }
        );
        assert_eq!(fmu.state.input_derivatives.shaft_speed, 3.0);
        fmu.reset();
        assert!(fmu.state.input_derivatives.is_zero());
    }

    #[test]
    fn a_restored_state_keeps_its_derivatives_and_continues_bit_for_bit() {
        let h = 5e-4;
        let mut fmu = initialized_instance(9000.0);
        let (speed, supply) = (vr(Setting::ShaftSpeed), vr(Setting::OilSupplyTemperature));
        fmu.set_real_input_derivatives(&[speed, supply], &[1, 1], &[2.0e5, 500.0])
            .unwrap();
        fmu.do_step(0.0, h).unwrap();
        let saved = fmu.snapshot();
        let run = |fmu: &mut Instance| -> Vec<f64> {
            let mut t = fmu.state.time;
            let mut out = vec![];
            for _ in 0..3 {
                fmu.do_step(t, h).unwrap();
                t += h;
                for name in ["shaft.angle", "probe[2].x", "total_friction_power"] {
                    out.push(output(fmu, name));
                }
            }
            out
        };
        let first = run(&mut fmu);
        fmu.set_real_input_derivatives(&[speed], &[1], &[0.0])
            .unwrap();
        fmu.restore(&saved).unwrap();
        assert_eq!(fmu.state.input_derivatives.shaft_speed, 2.0e5);
        assert_eq!(run(&mut fmu), first);
        // Through serialization, into a fresh instance.
        let bytes = super::super::fmu_state::serialize(&saved, "g").unwrap();
        let decoded = super::super::fmu_state::deserialize(&bytes, "g").unwrap();
        let mut other = initialized_instance(1000.0);
        other.restore(&decoded).unwrap();
        assert_eq!(run(&mut other), first);
    }
}
