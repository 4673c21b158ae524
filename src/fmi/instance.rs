//! One FMU instance: the plain-data `InstanceState` (what fmi2GetFMUstate saves and
//! fmi2SerializeFMUstate writes), the FMI 2.0 Co-Simulation state machine, the variable access
//! driven by `variables::VARIABLES`, and the mapping of parameters onto the `RotorModel` before
//! the `Simulator` is built. No physics here: everything numerical is the simulator's.

use super::bindings::fmi2Status;
use super::error::FmuError;
use super::logging::{Category, Logger};
use super::running_outputs::{PeakToPeak, RunningOutputs, RunningSettings, RunningState};
use super::variables::{
    self, BaseType, BearingQuantity, BearingSlot, Binding, Causality, PeakToPeakKind, Setting,
    Start, Variable, WhirlQuantity, NOMINAL_SUPPLY_TEMPERATURE, PROBE_COUNT,
};
use crate::bearing::viscosity::WaltherOil;
use crate::model::{load_model_file, BearingKind, RingSpeed, RotorModel};
use crate::transient::{BearingOutput, SimOutputs, SimSettings, SimState, Simulator};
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

/// Parameter values (one field per parameter row of the variable table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub model_file: String,
    pub gravity: f64,
    pub relative_tolerance: f64,
    /// [compressor, turbine].
    pub seized: [bool; 2],
    pub ring_speed_ratio: [f64; 2],
    pub ring_torque_balance: [bool; 2],
    /// Radial clearances [m] per slot; 0 keeps the model's.
    pub inner_clearance: [f64; 2],
    pub outer_clearance: [f64; 2],
    /// Added to the phases of the model's first two unbalances [rad].
    pub unbalance_phase_shift: [f64; 2],
    pub alford_scale: f64,
    pub unbalance_scale: f64,
    /// Running outputs: trailing window [s], sample interval [s], whirl line threshold.
    pub pp_window: f64,
    pub sample_interval: f64,
    pub whirl_threshold: f64,
}

fn slot_index(slot: BearingSlot) -> usize {
    match slot {
        BearingSlot::Compressor => 0,
        BearingSlot::Turbine => 1,
    }
}

fn real_start(setting: Setting) -> f64 {
    match variables::setting_variable(setting).start {
        Start::Real(x) => x,
        other => unreachable!("Real setting {setting:?} has start {other:?}"),
    }
}

fn boolean_start(setting: Setting) -> bool {
    match variables::setting_variable(setting).start {
        Start::Boolean(b) => b,
        other => unreachable!("Boolean setting {setting:?} has start {other:?}"),
    }
}

impl Default for Parameters {
    /// The start values of the variable table.
    fn default() -> Self {
        let model_file = match variables::setting_variable(Setting::ModelFile).start {
            Start::String(s) => s.to_string(),
            _ => String::new(),
        };
        Parameters {
            model_file,
            gravity: real_start(Setting::Gravity),
            relative_tolerance: real_start(Setting::RelativeTolerance),
            seized: [
                boolean_start(Setting::Seized(BearingSlot::Compressor)),
                boolean_start(Setting::Seized(BearingSlot::Turbine)),
            ],
            ring_speed_ratio: [
                real_start(Setting::RingSpeedRatio(BearingSlot::Compressor)),
                real_start(Setting::RingSpeedRatio(BearingSlot::Turbine)),
            ],
            ring_torque_balance: [
                boolean_start(Setting::RingTorqueBalance(BearingSlot::Compressor)),
                boolean_start(Setting::RingTorqueBalance(BearingSlot::Turbine)),
            ],
            inner_clearance: [
                real_start(Setting::InnerClearance(BearingSlot::Compressor)),
                real_start(Setting::InnerClearance(BearingSlot::Turbine)),
            ],
            outer_clearance: [
                real_start(Setting::OuterClearance(BearingSlot::Compressor)),
                real_start(Setting::OuterClearance(BearingSlot::Turbine)),
            ],
            unbalance_phase_shift: [
                real_start(Setting::UnbalancePhaseShift(0)),
                real_start(Setting::UnbalancePhaseShift(1)),
            ],
            alford_scale: real_start(Setting::AlfordScale),
            unbalance_scale: real_start(Setting::UnbalanceScale),
            pp_window: real_start(Setting::RunningWindow),
            sample_interval: real_start(Setting::SampleInterval),
            whirl_threshold: real_start(Setting::WhirlThreshold),
        }
    }
}

/// What fmi2SetupExperiment said.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// First time derivatives of the continuous Real inputs [unit/s], set by
/// fmi2SetRealInputDerivatives. Each one stays in effect until it is set again (or fmi2Reset);
/// fmi2SetReal of the input moves the start of its line, not its slope. Over a step from the
/// FMU's time t0 an input follows u(t) = u(t0) + du (t - t0), clamped to the input's range, and
/// its value at the end of the step becomes the input's value.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputDerivatives {
    pub shaft_speed: f64,
    pub oil_supply_temperature: f64,
    pub viscosity_scale: f64,
}

impl InputDerivatives {
    pub fn is_zero(&self) -> bool {
        self.shaft_speed == 0.0 && self.oil_supply_temperature == 0.0 && self.viscosity_scale == 0.0
    }
}

/// How fmi2SetRealInputDerivatives went when it did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DerivativeOutcome {
    /// Every derivative was taken.
    Applied,
    /// Some were of order >= 2 and are ignored (the extrapolation is linear); the others were
    /// taken. `ignored` counts them; the first is (value reference, order).
    HigherOrdersIgnored { ignored: usize, first: (u32, i32) },
}

/// The input `v` at time offset `dt` along the line `value + slope dt`, clamped to its range.
fn extrapolate(v: &Variable, value: f64, slope: f64, dt: f64) -> f64 {
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    (value + slope * dt).clamp(lo, hi)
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
            input_derivatives: InputDerivatives::default(),
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            simulator: None,
            running: None,
        }
    }
}

/// Indices of the compressor and turbine bearings in `RotorModel::bearings`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BearingLayout {
    pub index: [usize; 2],
}

/// Check that a model fits the FMU's outputs: exactly two floating-bush bearings (compressor =
/// the one nearer z = 0) and at least `PROBE_COUNT` probes.
pub fn bearing_layout(model: &RotorModel) -> Result<BearingLayout, FmuError> {
    let name = &model.name;
    if model.bearings.len() != 2 {
        return Err(FmuError::Model(format!(
            "model '{name}' has {} bearings; the FMU needs exactly 2 floating-bush bearings (compressor and turbine)",
            model.bearings.len()
        )));
    }
    for b in &model.bearings {
        if !matches!(b.kind, BearingKind::FloatingBush(_)) {
            return Err(FmuError::Model(format!(
                "bearing '{}' of model '{name}' is not a floating-bush bearing; the FMU needs two floating-bush bearings",
                b.name
            )));
        }
    }
    if model.probes.len() < PROBE_COUNT {
        return Err(FmuError::Model(format!(
            "model '{name}' has {} probes; the FMU reports probe[1..{PROBE_COUNT}] and needs at least {PROBE_COUNT}",
            model.probes.len()
        )));
    }
    let (a, b) = (&model.bearings[0], &model.bearings[1]);
    if !(a.z.is_finite() && b.z.is_finite()) || a.z == b.z {
        return Err(FmuError::Model(format!(
            "bearings '{}' (z = {} m) and '{}' (z = {} m) of model '{name}' must be at distinct axial positions",
            a.name, a.z, b.name, b.z
        )));
    }
    Ok(BearingLayout {
        index: if a.z < b.z { [0, 1] } else { [1, 0] },
    })
}

/// The model with the FMU parameters applied.
pub fn apply_parameters(
    model: &RotorModel,
    layout: BearingLayout,
    p: &Parameters,
) -> Result<RotorModel, FmuError> {
    let mut model = model.clone();
    // `bearing_layout` has checked that both slots are floating bushes.
    for slot in 0..2 {
        if let BearingKind::FloatingBush(fb) = &mut model.bearings[layout.index[slot]].kind {
            fb.seized = p.seized[slot];
            fb.ring_speed = if p.ring_torque_balance[slot] {
                RingSpeed::TorqueBalance
            } else {
                RingSpeed::Ratio(p.ring_speed_ratio[slot])
            };
            if p.inner_clearance[slot] > 0.0 {
                fb.inner_clearance = p.inner_clearance[slot];
            }
            if p.outer_clearance[slot] > 0.0 {
                fb.outer_clearance = p.outer_clearance[slot];
            }
        }
    }
    for a in &mut model.alford {
        a.k *= p.alford_scale;
    }
    for u in &mut model.unbalances {
        u.magnitude *= p.unbalance_scale;
    }
    for (k, &shift) in p.unbalance_phase_shift.iter().enumerate() {
        match model.unbalances.get_mut(k) {
            Some(u) => u.phase += shift,
            None if shift != 0.0 => {
                return Err(FmuError::InvalidValue {
                    name: format!("unbalance[{}].phase_shift", k + 1),
                    value: format!("{shift} rad"),
                    expected: format!(
                        "0: model '{}' has {} unbalance(s)",
                        model.name,
                        model.unbalances.len()
                    ),
                })
            }
            None => {}
        }
    }
    Ok(model)
}

/// How a film's viscosity follows the oil inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
enum FilmLaw {
    /// The model gives the film temperature [K] (at the nominal supply temperature).
    Temperature(f64),
    /// The model gives the viscosity directly.
    Viscosity,
}

/// The film viscosity scales of the model's two bearings as functions of the oil inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct ViscosityLaw {
    oil: Option<WaltherOil>,
    /// Per model bearing: [inner, outer] (a plain journal's one film is inner).
    films: [[FilmLaw; 2]; 2],
}

impl ViscosityLaw {
    /// From the model's `oil` and `film_temperatures` (films matched by bearing name).
    pub fn new(model: &RotorModel) -> Result<Self, FmuError> {
        let oil = match &model.oil {
            Some(o) => Some(o.walther().map_err(|e| {
                FmuError::Model(format!("oil '{}' of model '{}': {e}", o.name, model.name))
            })?),
            None => None,
        };
        let mut films = [[FilmLaw::Viscosity; 2]; 2];
        for ft in &model.film_temperatures {
            if let Some(i) = model.bearings.iter().position(|b| b.name == ft.bearing) {
                if i < 2 {
                    for (k, t) in [ft.inner, ft.outer].into_iter().enumerate() {
                        if let Some(t) = t {
                            films[i][k] = FilmLaw::Temperature(t);
                        }
                    }
                }
            }
        }
        Ok(ViscosityLaw { oil, films })
    }

    /// Viscosity scales [bearing][inner, outer] at supply temperature `supply` [K] and the
    /// viscosity scale input `scale`: with an oil, a film given by temperature T runs at
    /// T + (supply - nominal) and scales by mu(that) / mu(T); a film given by viscosity scales by
    /// mu(supply) / mu(nominal); everything times `scale`. Without an oil: `scale`.
    pub fn scales(&self, supply: f64, scale: f64) -> [[f64; 2]; 2] {
        const C: f64 = 273.15;
        let Some(oil) = &self.oil else {
            return [[scale; 2]; 2];
        };
        let rise = supply - NOMINAL_SUPPLY_TEMPERATURE;
        let direct = oil.dynamic_viscosity(supply - C)
            / oil.dynamic_viscosity(NOMINAL_SUPPLY_TEMPERATURE - C);
        self.films.map(|bearing| {
            bearing.map(|law| match law {
                FilmLaw::Temperature(t) => {
                    scale * oil.dynamic_viscosity(t + rise - C) / oil.dynamic_viscosity(t - C)
                }
                FilmLaw::Viscosity => scale * direct,
            })
        })
    }
}

/// What the live simulator was built from; a different key means "rebuild".
#[derive(Debug, Clone, PartialEq)]
struct BuildKey {
    parameters: Parameters,
    experiment: Experiment,
}

struct LiveSimulator {
    key: BuildKey,
    layout: BearingLayout,
    simulator: Simulator,
    running: RunningOutputs,
    viscosity: ViscosityLaw,
    /// Oil inputs (supply temperature, viscosity scale) the film viscosities were set from.
    applied_oil: (f64, f64),
}

impl LiveSimulator {
    /// Set the film viscosities from the oil inputs unless they were set from these already.
    /// All scales are checked before any is applied. Allocates nothing on success.
    fn apply_oil(&mut self, supply: f64, scale: f64, force: bool) -> Result<(), FmuError> {
        if !force && self.applied_oil == (supply, scale) {
            return Ok(());
        }
        let scales = self.viscosity.scales(supply, scale);
        if let Some(bad) = scales
            .iter()
            .flatten()
            .find(|s| !(s.is_finite() && **s > 0.0))
        {
            return Err(FmuError::InvalidValue {
                name: "oil.supply_temperature".into(),
                value: supply.to_string(),
                expected: format!(
                    "a temperature at which the model's oil gives a finite film viscosity (scale {bad})"
                ),
            });
        }
        for (i, [inner, outer]) in scales.into_iter().enumerate() {
            self.simulator
                .set_viscosity_scales(i, inner, outer)
                .map_err(|e| FmuError::Simulation(e.to_string()))?;
        }
        self.applied_oil = (supply, scale);
        Ok(())
    }
}

pub struct Instance {
    pub logger: Logger,
    resource_dir: Option<PathBuf>,
    /// Why `resource_dir` is None (shown when a model must be read from the resources).
    resource_problem: String,
    pub state: InstanceState,
    live: Option<LiveSimulator>,
    /// Last model file read: (model_file parameter, parsed model).
    model_cache: Option<(String, RotorModel)>,
    /// Strings handed out by fmi2GetString stay valid until the next call on this instance.
    pub string_buffer: Vec<CString>,
}

fn allowed(phase: Phase, phases: &[Phase], text: &'static str) -> Result<(), FmuError> {
    if phases.contains(&phase) {
        Ok(())
    } else {
        Err(FmuError::WrongState {
            phase,
            allowed: text,
        })
    }
}

/// Time comparison tolerance for communication points.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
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
        };
        // Build the variable tables now: stepping and variable access must not allocate.
        variables::find(BaseType::Real, 0);
        variables::continuous_inputs();
        let model_file = instance.state.parameters.model_file.clone();
        let model = instance.model(&model_file)?;
        bearing_layout(&model)?;
        Ok(instance)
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
    fn ensure_simulator(&mut self) -> Result<&mut LiveSimulator, FmuError> {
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
            let settings = self.settings();
            let mut simulator = Simulator::new(&model, &settings, key.experiment.start_time)
                .map_err(|e| FmuError::Model(e.to_string()))?;
            simulator
                .set_shaft_speed(self.state.shaft_speed)
                .map_err(|e| FmuError::Simulation(e.to_string()))?;
            let running = RunningOutputs::new(
                &RunningSettings {
                    window: key.parameters.pp_window,
                    sample_interval: key.parameters.sample_interval,
                    whirl_threshold: key.parameters.whirl_threshold,
                },
                &simulator,
            )?;
            let viscosity = ViscosityLaw::new(&model)?;
            self.logger.event(&format!(
                "simulator built for model '{}' ({} bearings, {} probes) at t = {}",
                model.name,
                model.bearings.len(),
                model.probes.len(),
                key.experiment.start_time
            ));
            let mut live = LiveSimulator {
                key,
                layout,
                simulator,
                running,
                viscosity,
                applied_oil: (f64::NAN, f64::NAN),
            };
            live.apply_oil(
                self.state.oil_supply_temperature,
                self.state.viscosity_scale,
                true,
            )?;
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
        allowed(self.state.phase, &[Phase::Instantiated], "Instantiated")?;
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
        allowed(self.state.phase, &[Phase::Instantiated], "Instantiated")?;
        self.state.phase = Phase::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        allowed(
            self.state.phase,
            &[Phase::InitializationMode],
            "InitializationMode",
        )?;
        self.ensure_simulator()?;
        self.state.time = self.state.experiment.start_time;
        self.state.last_successful_time = self.state.time;
        self.state.phase = Phase::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), FmuError> {
        allowed(self.state.phase, &[Phase::StepComplete], "StepComplete")?;
        self.state.phase = Phase::Terminated;
        Ok(())
    }

    /// Back to the freshly instantiated state with every start value restored.
    pub fn reset(&mut self) {
        self.state = InstanceState::default();
        self.live = None;
        self.string_buffer.clear();
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<StepStatus, FmuError> {
        allowed(self.state.phase, &[Phase::StepComplete], "StepComplete")?;
        if !(h.is_finite() && h > 0.0) {
            return Err(FmuError::InvalidValue {
                name: "communicationStepSize".into(),
                value: h.to_string(),
                expected: "a finite step > 0".into(),
            });
        }
        let time = self.state.time;
        if !current.is_finite() || (current - time).abs() > time_tolerance(time) {
            return Err(FmuError::InvalidValue {
                name: "currentCommunicationPoint".into(),
                value: current.to_string(),
                expected: format!(
                    "the FMU's time {time} (within {:e}); use fmi2SetFMUstate to go back in time",
                    time_tolerance(time)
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
        let shaft_speed = self.state.shaft_speed;
        let (supply, viscosity_scale) = (
            self.state.oil_supply_temperature,
            self.state.viscosity_scale,
        );
        let slopes = self.state.input_derivatives;
        let [speed_var, supply_var, scale_var] = *variables::continuous_inputs();
        let live = self.stepping_simulator()?;
        let t0 = live.simulator.time();
        let target = t_end.max(t0);
        // The inputs at the end of the step (the lines clamped to the input ranges).
        let speed_end = extrapolate(speed_var, shaft_speed, slopes.shaft_speed, target - t0);
        let supply_end = extrapolate(
            supply_var,
            supply,
            slopes.oil_supply_temperature,
            target - t0,
        );
        let scale_end = extrapolate(
            scale_var,
            viscosity_scale,
            slopes.viscosity_scale,
            target - t0,
        );
        let oil_ramps = slopes.oil_supply_temperature != 0.0 || slopes.viscosity_scale != 0.0;
        // Integrator steps no longer than the running outputs' resampler allows (at the higher
        // end of a speed ramp); every accepted step is a knot of the resampler.
        let knot = RunningOutputs::max_knot_interval(shaft_speed.max(speed_end));
        // Ramping oil inputs set the film viscosities piecewise, on pieces of that length; else
        // the whole step is one integration.
        let pieces = if oil_ramps {
            (((target - t0) / knot) * (1.0 - 1e-9)).ceil().max(1.0) as u64
        } else {
            1
        };
        let sim_error = |e: crate::transient::SimError| FmuError::Simulation(e.to_string());
        let mut clamped_at: Option<f64> = None;
        let mut run = || -> Result<(), FmuError> {
            if !oil_ramps {
                live.apply_oil(supply, viscosity_scale, false)?;
            }
            live.simulator
                .set_shaft_speed(shaft_speed)
                .map_err(sim_error)?;
            for j in 1..=pieces {
                let a = live.simulator.time();
                let b = if j == pieces {
                    target
                } else {
                    t0 + (target - t0) * (j as f64 / pieces as f64)
                };
                if oil_ramps {
                    // Film viscosities are parameters of the film model: piecewise constant at
                    // the pieces' midpoints (second order in the piece length).
                    let mid = 0.5 * (a + b) - t0;
                    live.apply_oil(
                        extrapolate(supply_var, supply, slopes.oil_supply_temperature, mid),
                        extrapolate(scale_var, viscosity_scale, slopes.viscosity_scale, mid),
                        false,
                    )?;
                }
                let du = slopes.shaft_speed;
                let running = &mut live.running;
                let on_step = &mut |t: f64, y: &[f64]| running.knot(t, y);
                if du == 0.0 {
                    live.simulator
                        .advance_to_observed(b, knot, on_step)
                        .map_err(sim_error)?;
                } else {
                    // The line u(t) = shaft_speed + du (t - t0) starts inside the range, so it
                    // leaves it at most once: ramp to the crossing, hold at the bound after it.
                    let line_b = shaft_speed + du * (b - t0);
                    let lo = speed_var.min.unwrap_or(0.0);
                    let hi = speed_var.max.unwrap_or(f64::INFINITY);
                    if (lo..=hi).contains(&line_b) {
                        let end = if j == pieces { speed_end } else { line_b };
                        live.simulator
                            .advance_ramp_to_observed(b, end, knot, on_step)
                            .map_err(sim_error)?;
                    } else {
                        let bound = if line_b < lo { lo } else { hi };
                        let crossing = t0 + (bound - shaft_speed) / du;
                        if crossing > a && crossing < b {
                            live.simulator
                                .advance_ramp_to_observed(crossing, bound, knot, on_step)
                                .map_err(sim_error)?;
                            clamped_at.get_or_insert(crossing);
                        } else {
                            live.simulator.set_shaft_speed(bound).map_err(sim_error)?;
                            clamped_at.get_or_insert(a);
                        }
                        live.simulator
                            .advance_to_observed(b, knot, on_step)
                            .map_err(sim_error)?;
                    }
                }
            }
            live.running.finish_step(live.simulator.state().shaft_speed);
            if oil_ramps {
                live.apply_oil(supply_end, scale_end, false)?;
            }
            Ok(())
        };
        if let Err(e) = run() {
            self.state.phase = Phase::Error;
            let reason = match e {
                FmuError::Simulation(m) => m,
                other => other.to_string(),
            };
            return Err(FmuError::Simulation(format!(
                "step from t = {current} to {t_end}: {reason}"
            )));
        }
        self.state.shaft_speed = speed_end;
        self.state.oil_supply_temperature = supply_end;
        self.state.viscosity_scale = scale_end;
        self.state.time = t_end;
        self.state.last_successful_time = t_end;
        if let Some(at) = clamped_at {
            self.logger.log(
                fmi2Status::fmi2Warning,
                Category::StatusWarning,
                &format!(
                    "fmi2DoStep: shaft.speed extrapolated with its derivative {} rad/s2 reached the bound {speed_end} rad/s of its range [{}, {}] at t = {at}; held there to t = {t_end}",
                    slopes.shaft_speed,
                    speed_var.min.unwrap_or(0.0),
                    speed_var.max.unwrap_or(f64::INFINITY),
                ),
            );
            return Ok(StepStatus::InputClamped);
        }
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
                live.apply_oil(supply, scale, true)?;
                match &snapshot.running {
                    Some(running) => live.running.restore(running),
                    // A state without running outputs: a fresh window from here.
                    None => {
                        let settings = RunningSettings {
                            window: live.key.parameters.pp_window,
                            sample_interval: live.key.parameters.sample_interval,
                            whirl_threshold: live.key.parameters.whirl_threshold,
                        };
                        live.running = RunningOutputs::new(&settings, &live.simulator)?;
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
        Ok(())
    }

    // ---- variable access -------------------------------------------------------------------

    fn check_readable(&self) -> Result<(), FmuError> {
        allowed(
            self.state.phase,
            &[
                Phase::InitializationMode,
                Phase::StepComplete,
                Phase::Terminated,
                Phase::Error,
            ],
            "InitializationMode, StepComplete, Terminated, Error (debugging)",
        )
    }

    fn lookup(base_type: BaseType, vr: u32) -> Result<&'static Variable, FmuError> {
        variables::find(base_type, vr).ok_or(FmuError::UnknownValueReference {
            base_type,
            value_reference: vr,
        })
    }

    fn outputs(&mut self) -> Result<(&SimOutputs, BearingLayout), FmuError> {
        if self.state.phase == Phase::InitializationMode {
            self.ensure_simulator()?;
        }
        let live = self.live.as_ref().ok_or_else(|| {
            FmuError::Simulation(
                "outputs are not available: no simulator (initialization failed)".into(),
            )
        })?;
        Ok((live.simulator.outputs(), live.layout))
    }

    fn running(&mut self) -> Result<&RunningOutputs, FmuError> {
        self.outputs()?;
        self.live
            .as_ref()
            .map(|live| &live.running)
            .ok_or_else(|| FmuError::Simulation("running outputs are not available".into()))
    }

    fn real_value(&mut self, v: &Variable) -> Result<f64, FmuError> {
        let p = &self.state.parameters;
        Ok(match v.binding {
            Binding::Time => self.state.time,
            Binding::Setting(Setting::ShaftSpeed) => self.state.shaft_speed,
            Binding::Setting(Setting::Gravity) => p.gravity,
            Binding::Setting(Setting::RelativeTolerance) => p.relative_tolerance,
            Binding::Setting(Setting::RingSpeedRatio(s)) => p.ring_speed_ratio[slot_index(s)],
            Binding::Setting(Setting::InnerClearance(s)) => p.inner_clearance[slot_index(s)],
            Binding::Setting(Setting::OuterClearance(s)) => p.outer_clearance[slot_index(s)],
            Binding::Setting(Setting::UnbalancePhaseShift(k)) => p.unbalance_phase_shift[k],
            Binding::Setting(Setting::AlfordScale) => p.alford_scale,
            Binding::Setting(Setting::UnbalanceScale) => p.unbalance_scale,
            Binding::Setting(Setting::OilSupplyTemperature) => self.state.oil_supply_temperature,
            Binding::Setting(Setting::ViscosityScale) => self.state.viscosity_scale,
            Binding::Setting(Setting::RunningWindow) => p.pp_window,
            Binding::Setting(Setting::SampleInterval) => p.sample_interval,
            Binding::Setting(Setting::WhirlThreshold) => p.whirl_threshold,
            Binding::Setting(
                s @ (Setting::ModelFile | Setting::Seized(_) | Setting::RingTorqueBalance(_)),
            ) => {
                unreachable!("{s:?} is not Real")
            }
            Binding::Probe { index, vertical } => {
                let (outputs, _) = self.outputs()?;
                let probe = outputs.probes.get(index).ok_or_else(|| {
                    FmuError::Simulation(format!(
                        "simulator reported {} probes, expected >= {}",
                        outputs.probes.len(),
                        index + 1
                    ))
                })?;
                if vertical {
                    probe.y
                } else {
                    probe.x
                }
            }
            Binding::Bearing(slot, q) => {
                let (outputs, layout) = self.outputs()?;
                let i = layout.index[slot_index(slot)];
                let b: &BearingOutput = outputs.bearings.get(i).ok_or_else(|| {
                    FmuError::Simulation(format!(
                        "simulator reported {} bearings, expected 2",
                        outputs.bearings.len()
                    ))
                })?;
                match q {
                    BearingQuantity::RingSpeed => b.ring_speed,
                    BearingQuantity::RingSpeedRatio => b.ring_speed_ratio,
                    BearingQuantity::InnerEccentricity => b.inner_eccentricity,
                    BearingQuantity::OuterEccentricity => b.outer_eccentricity,
                    BearingQuantity::InnerMinFilm => b.inner_min_film,
                    BearingQuantity::OuterMinFilm => b.outer_min_film,
                    BearingQuantity::ForceX => b.force_x,
                    BearingQuantity::ForceY => b.force_y,
                    BearingQuantity::FrictionPower => b.friction_power,
                }
            }
            Binding::TotalFrictionPower => self.outputs()?.0.total_friction_power,
            // The rotor angle is the last entry of the system state (layout in system/mod.rs).
            Binding::ShaftAngle => {
                let (_, _) = self.outputs()?;
                let live = self.live.as_ref().ok_or_else(|| {
                    FmuError::Simulation("the rotor angle is not available: no simulator".into())
                })?;
                *live
                    .simulator
                    .state()
                    .y
                    .last()
                    .ok_or_else(|| FmuError::Simulation("the simulator state is empty".into()))?
            }
            Binding::PeakToPeak { index, kind } => {
                let kind = match kind {
                    PeakToPeakKind::X => PeakToPeak::X,
                    PeakToPeakKind::Y => PeakToPeak::Y,
                    PeakToPeakKind::Diameter => PeakToPeak::Diameter,
                };
                self.running()?.peak_to_peak(index, kind)
            }
            Binding::Whirl(q) => {
                let w = self.running()?.whirl();
                match q {
                    WhirlQuantity::Frequency => w.frequency,
                    WhirlQuantity::Ratio => w.ratio,
                    WhirlQuantity::Amplitude => w.amplitude,
                    WhirlQuantity::SynchronousAmplitude => w.synchronous_amplitude,
                }
            }
        })
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        self.check_readable()?;
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = Self::lookup(BaseType::Real, *vr)?;
            *out = self.real_value(v)?;
        }
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmuError> {
        self.check_readable()?;
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = Self::lookup(BaseType::Boolean, *vr)?;
            *out = match v.binding {
                Binding::Setting(Setting::Seized(s)) => self.state.parameters.seized[slot_index(s)],
                Binding::Setting(Setting::RingTorqueBalance(s)) => {
                    self.state.parameters.ring_torque_balance[slot_index(s)]
                }
                other => unreachable!("Boolean variable bound to {other:?}"),
            };
        }
        Ok(())
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmuError> {
        self.check_readable()?;
        vrs.iter()
            .map(|vr| {
                let v = Self::lookup(BaseType::String, *vr)?;
                match v.binding {
                    Binding::Setting(Setting::ModelFile) => {
                        Ok(self.state.parameters.model_file.clone())
                    }
                    other => unreachable!("String variable bound to {other:?}"),
                }
            })
            .collect()
    }

    /// May `v` be set now? (FMI 2.0 section 4.2.4, liberal about inputs before initialization.)
    fn check_settable(&self, v: &Variable) -> Result<(), FmuError> {
        match (self.state.phase, v.causality) {
            (
                Phase::Instantiated | Phase::InitializationMode,
                Causality::Parameter | Causality::Input,
            ) => Ok(()),
            (Phase::StepComplete, Causality::Input) => Ok(()),
            (Phase::StepComplete, Causality::Parameter) => Err(FmuError::NotSettable {
                name: v.name,
                reason: "it is a fixed parameter and initialization is over (value unchanged)"
                    .into(),
            }),
            (_, Causality::Output | Causality::Independent) => Err(FmuError::NotSettable {
                name: v.name,
                reason: format!("its causality is {:?}", v.causality),
            }),
            (phase, _) => Err(FmuError::WrongState {
                phase,
                allowed:
                    "Instantiated, InitializationMode (parameters, inputs), StepComplete (inputs)",
            }),
        }
    }

    fn check_real_range(v: &Variable, x: f64) -> Result<(), FmuError> {
        let (lo, hi) = (
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY),
        );
        let inside = if v.open_interval {
            x > lo && x < hi
        } else {
            x >= lo && x <= hi
        };
        if x.is_finite() && inside {
            return Ok(());
        }
        let expected = if v.open_interval {
            format!("a finite value in the open interval ({lo}, {hi})")
        } else {
            format!("a finite value in [{lo}, {hi}]")
        };
        Err(FmuError::InvalidValue {
            name: v.name.into(),
            value: x.to_string(),
            expected,
        })
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        // Validate everything first: a rejected call changes nothing. Two passes instead of a
        // list of rows: masters set inputs every step, and this path allocates nothing.
        for (vr, x) in vrs.iter().zip(values) {
            let v = Self::lookup(BaseType::Real, *vr)?;
            self.check_settable(v)?;
            Self::check_real_range(v, *x)?;
        }
        for (vr, &x) in vrs.iter().zip(values) {
            let v = Self::lookup(BaseType::Real, *vr)?;
            let p = &mut self.state.parameters;
            match v.binding {
                Binding::Setting(Setting::ShaftSpeed) => self.state.shaft_speed = x,
                Binding::Setting(Setting::Gravity) => p.gravity = x,
                Binding::Setting(Setting::RelativeTolerance) => p.relative_tolerance = x,
                Binding::Setting(Setting::RingSpeedRatio(s)) => {
                    p.ring_speed_ratio[slot_index(s)] = x
                }
                Binding::Setting(Setting::InnerClearance(s)) => {
                    p.inner_clearance[slot_index(s)] = x
                }
                Binding::Setting(Setting::OuterClearance(s)) => {
                    p.outer_clearance[slot_index(s)] = x
                }
                Binding::Setting(Setting::UnbalancePhaseShift(k)) => p.unbalance_phase_shift[k] = x,
                Binding::Setting(Setting::AlfordScale) => p.alford_scale = x,
                Binding::Setting(Setting::UnbalanceScale) => p.unbalance_scale = x,
                Binding::Setting(Setting::OilSupplyTemperature) => {
                    self.state.oil_supply_temperature = x
                }
                Binding::Setting(Setting::ViscosityScale) => self.state.viscosity_scale = x,
                Binding::Setting(Setting::RunningWindow) => p.pp_window = x,
                Binding::Setting(Setting::SampleInterval) => p.sample_interval = x,
                Binding::Setting(Setting::WhirlThreshold) => p.whirl_threshold = x,
                other => unreachable!("settable Real bound to {other:?}"),
            }
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives: order 1 sets the slope of a continuous Real input (see
    /// `InputDerivatives`); orders >= 2 are accepted and ignored (the extrapolation is linear).
    /// Everything is validated first: a rejected call changes nothing. Allocates nothing.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<DerivativeOutcome, FmuError> {
        for ((vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = Self::lookup(BaseType::Real, *vr)?;
            if v.causality != Causality::Input {
                return Err(FmuError::NotSettable {
                    name: v.name,
                    reason: format!(
                        "only the derivatives of inputs can be set; its causality is {:?}",
                        v.causality
                    ),
                });
            }
            self.check_settable(v)?;
            if order < 1 {
                return Err(FmuError::InvalidValue {
                    name: format!("order of the derivative of {}", v.name),
                    value: order.to_string(),
                    expected: "an order >= 1 (1 = first time derivative)".into(),
                });
            }
            if !x.is_finite() {
                return Err(FmuError::InvalidValue {
                    name: format!("derivative of order {order} of {}", v.name),
                    value: x.to_string(),
                    expected: "a finite value".into(),
                });
            }
        }
        let mut ignored = 0;
        let mut first = (0, 0);
        for ((vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = Self::lookup(BaseType::Real, *vr)?;
            if order >= 2 {
                if ignored == 0 {
                    first = (*vr, order);
                }
                ignored += 1;
                continue;
            }
            let d = &mut self.state.input_derivatives;
            match v.binding {
                Binding::Setting(Setting::ShaftSpeed) => d.shaft_speed = x,
                Binding::Setting(Setting::OilSupplyTemperature) => d.oil_supply_temperature = x,
                Binding::Setting(Setting::ViscosityScale) => d.viscosity_scale = x,
                other => unreachable!("continuous Real input bound to {other:?}"),
            }
        }
        Ok(if ignored == 0 {
            DerivativeOutcome::Applied
        } else {
            DerivativeOutcome::HigherOrdersIgnored { ignored, first }
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        let mut rows = Vec::with_capacity(vrs.len());
        for (vr, b) in vrs.iter().zip(values) {
            let v = Self::lookup(BaseType::Boolean, *vr)?;
            self.check_settable(v)?;
            rows.push((v, *b));
        }
        for (v, b) in rows {
            match v.binding {
                Binding::Setting(Setting::Seized(s)) => {
                    self.state.parameters.seized[slot_index(s)] = b
                }
                Binding::Setting(Setting::RingTorqueBalance(s)) => {
                    self.state.parameters.ring_torque_balance[slot_index(s)] = b
                }
                other => unreachable!("Boolean variable bound to {other:?}"),
            }
        }
        Ok(())
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<(), FmuError> {
        let mut rows = Vec::with_capacity(vrs.len());
        for (vr, s) in vrs.iter().zip(values) {
            let v = Self::lookup(BaseType::String, *vr)?;
            self.check_settable(v)?;
            rows.push((v, s.clone()));
        }
        for (v, s) in rows {
            match v.binding {
                Binding::Setting(Setting::ModelFile) => self.state.parameters.model_file = s,
                other => unreachable!("String variable bound to {other:?}"),
            }
        }
        Ok(())
    }

    /// Status queries (section 4.2.3) are allowed after initialization.
    pub fn check_status_query(&self) -> Result<(), FmuError> {
        allowed(
            self.state.phase,
            &[Phase::StepComplete, Phase::Terminated],
            "StepComplete, Terminated",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::VARIABLES;
    use crate::model::reference_model;

    #[test]
    fn parameters_are_applied_to_the_model_in_axial_bearing_order() {
        let mut model = reference_model();
        model.bearings.reverse(); // the FMU must not rely on file order
        let layout = bearing_layout(&model).unwrap();
        assert_eq!(layout.index, [1, 0]);
        let p = Parameters {
            seized: [false, true],
            ring_speed_ratio: [0.3, 0.1],
            alford_scale: 2.0,
            unbalance_scale: 0.5,
            ring_torque_balance: [false, true],
            inner_clearance: [3e-5, 0.0],
            outer_clearance: [0.0, 6e-5],
            unbalance_phase_shift: [0.25, -0.5],
            ..Parameters::default()
        };
        let applied = apply_parameters(&model, layout, &p).unwrap();
        let bush = |i: usize| match &applied.bearings[i].kind {
            BearingKind::FloatingBush(fb) => fb.clone(),
            other => panic!("{other:?}"),
        };
        let (compressor, turbine) = (bush(1), bush(0));
        assert!(applied.bearings[1].z < applied.bearings[0].z);
        assert!(!compressor.seized && turbine.seized);
        assert_eq!(compressor.ring_speed, RingSpeed::Ratio(0.3));
        assert_eq!(turbine.ring_speed, RingSpeed::TorqueBalance);
        let original = |i: usize| match &model.bearings[i].kind {
            BearingKind::FloatingBush(fb) => fb.clone(),
            other => panic!("{other:?}"),
        };
        // 0 keeps the model's clearance.
        assert_eq!(compressor.inner_clearance, 3e-5);
        assert_eq!(compressor.outer_clearance, original(1).outer_clearance);
        assert_eq!(turbine.inner_clearance, original(0).inner_clearance);
        assert_eq!(turbine.outer_clearance, 6e-5);
        for (a, b) in applied.alford.iter().zip(&model.alford) {
            assert_eq!(a.k, 2.0 * b.k);
        }
        for ((a, b), shift) in applied
            .unbalances
            .iter()
            .zip(&model.unbalances)
            .zip([0.25, -0.5])
        {
            assert_eq!(a.magnitude, 0.5 * b.magnitude);
            assert_eq!(a.phase, b.phase + shift);
        }
    }

    #[test]
    fn models_that_do_not_fit_are_refused_with_a_reason() {
        let mut three = reference_model();
        three.bearings.push(three.bearings[0].clone());
        assert!(bearing_layout(&three)
            .unwrap_err()
            .to_string()
            .contains("3 bearings"));
        let mut few = reference_model();
        few.probes.truncate(4);
        assert!(bearing_layout(&few)
            .unwrap_err()
            .to_string()
            .contains("4 probes"));
    }

    #[test]
    fn viscosity_law_follows_walther_from_the_film_temperatures() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/models/reference-turbo-oil-temperature.toml");
        let model = load_model_file(&path).unwrap();
        let law = ViscosityLaw::new(&model).unwrap();
        // At the nominal supply temperature the model's viscosities hold exactly.
        assert_eq!(law.scales(NOMINAL_SUPPLY_TEMPERATURE, 1.0), [[1.0; 2]; 2]);
        // 30 K hotter oil: every film 30 K hotter (film temperatures 130/110 and 150/120 degC),
        // viscosity ratio from the Walther law fitted here through the file's catalogue points.
        let oil = WaltherOil::fit(40.0, 64.0, 100.0, 11.0, 855.0, 6.5e-4).unwrap();
        let ratio = |t: f64| oil.dynamic_viscosity(t + 30.0) / oil.dynamic_viscosity(t);
        let s = law.scales(NOMINAL_SUPPLY_TEMPERATURE + 30.0, 2.0);
        let want = [[ratio(130.0), ratio(110.0)], [ratio(150.0), ratio(120.0)]];
        for b in 0..2 {
            for f in 0..2 {
                assert!(
                    (s[b][f] - 2.0 * want[b][f]).abs() < 1e-9,
                    "{s:?} vs {want:?}"
                );
                assert!(s[b][f] < 2.0);
            }
        }
        // Without an oil: the scale alone.
        let plain = ViscosityLaw::new(&reference_model()).unwrap();
        assert_eq!(plain.scales(400.0, 0.5), [[0.5; 2]; 2]);
    }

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

    #[test]
    fn default_parameters_are_the_table_start_values() {
        let p = Parameters::default();
        assert_eq!(p.gravity, 9.80665);
        assert_eq!(p.ring_speed_ratio, [0.2, 0.2]);
        assert_eq!(p.model_file, "");
        assert_eq!(
            InstanceState::default().shaft_speed,
            variables::DEFAULT_SHAFT_SPEED
        );
    }
}
