//! The simulator an FMU `doStep` (and the CLI transient) drives: the nonlinear rotor-bearing system
//! integrated with error control, landing exactly on the requested times.

use super::oil::{OilLaw, NOMINAL_SUPPLY_TEMPERATURE};
use crate::model::RotorModel;
use crate::ode::integrator::{DormandPrince, StepControl};
use crate::ode::rosenbrock::{Method, Rosenbrock};
use crate::system::{RotorBearingSystem, SystemOptions};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimSettings {
    /// Gravitational acceleration along -y [m/s^2].
    pub gravity: f64,
    /// Relative tolerance of the error-controlled integrator. The default 3e-3 with the
    /// Rosenbrock method keeps p-p amplitude, whirl frequency, ring speeds and friction power
    /// within 1 % of a tight reference on the reference turbo (docs/performance.md).
    pub relative_tolerance: f64,
    /// Fixed-interface modes of the reduced rotor; None = full-order FE rotor.
    pub modes: Option<usize>,
    /// Longest interval one `advance_to` call may cover [s] (guards against a hang).
    pub max_advance: f64,
    /// Massless floating rings (see `SystemOptions::quasi_static_ring`): removes the stiff ring
    /// mode, the main cost of the explicit integrator.
    pub quasi_static_ring: bool,
    /// Time integration method.
    pub solver: SolverKind,
    /// Steps one Jacobian serves in the Rosenbrock solvers (>= 1; a new communication interval
    /// and a rejected step always start a fresh one).
    pub jacobian_reuse: u32,
    /// Diagnostics: factor the dense reduced iteration matrix instead of its rotor-bearing
    /// structure (`SystemOptions::dense_iteration_matrix`). Same trajectory to about 1e-7, slower.
    #[serde(default)]
    pub dense_iteration_matrix: bool,
}

/// Time integration method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum SolverKind {
    /// `Rosenbrock` when `relative_tolerance >= AUTO_IMPLICIT_RTOL`, else `Explicit`: the
    /// second-order implicit method is the fast choice at engineering accuracy, the fifth-order
    /// explicit one at tight tolerances.
    Auto,
    /// Explicit Dormand-Prince 5(4), error-controlled: accurate, but the stiff ring limits its
    /// steps to about 1 us at 100,000 rpm.
    Explicit,
    /// Linearly implicit Rosenbrock-W 2(3), error-controlled, Jacobian reused within a
    /// communication interval: steps limited by accuracy only.
    Rosenbrock,
    /// Linearly implicit Rosenbrock 4(3) (Kaps-Rentrop, Shampine's parameters), error-controlled,
    /// a fresh analytic Jacobian every step. On the turbo at 100,000 rpm its steps are only about
    /// 20 % longer than `Rosenbrock`'s at the same tolerance (the orbit's harmonics and the ring
    /// set them), but each is far more accurate.
    Rosenbrock4,
    /// Fixed cost for real-time masters: the Rosenbrock 4(3) method with every `advance_to`
    /// interval split into the fewest equal steps no longer than `max_step` [s], a fresh Jacobian
    /// every step, no error control and no rejection, so the work per communication step is
    /// bounded (and proportional to the interval).
    FixedStep { max_step: f64 },
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            gravity: 9.80665,
            relative_tolerance: DEFAULT_RELATIVE_TOLERANCE,
            modes: Some(crate::system::DEFAULT_MODES),
            max_advance: 10.0,
            quasi_static_ring: false,
            solver: SolverKind::Auto,
            // A fresh Jacobian every step: the film damping turns with the whirl, and a stale
            // one costs more in rejected steps than the (cheap, analytic) Jacobian itself.
            jacobian_reuse: 1,
            dense_iteration_matrix: false,
        }
    }
}

/// Default relative tolerance (see `SimSettings::relative_tolerance`).
pub const DEFAULT_RELATIVE_TOLERANCE: f64 = 3e-3;

/// Relative tolerance `SolverKind::Auto` uses at most on a rotor with a seized bush (with
/// Rosenbrock 4(3); see `SimSettings::for_system`).
pub const SEIZED_BUSH_RELATIVE_TOLERANCE: f64 = 1e-4;

/// `SolverKind::Auto` takes the Rosenbrock method from this relative tolerance up.
pub const AUTO_IMPLICIT_RTOL: f64 = 1e-4;

/// Scheme of the fixed-cost mode.
pub const FIXED_COST_METHOD: Method = Method::Ros4;

/// Internal step of `SimSettings::fixed_cost` [s].
pub const FIXED_COST_STEP: f64 = 2.5e-5;

impl SimSettings {
    /// The method `advance_to` uses (`Auto` resolved).
    pub fn effective_solver(&self) -> SolverKind {
        match self.solver {
            SolverKind::Auto if self.relative_tolerance >= AUTO_IMPLICIT_RTOL => {
                SolverKind::Rosenbrock
            }
            SolverKind::Auto => SolverKind::Explicit,
            s => s,
        }
    }

    /// The settings a simulator of `system` runs with: `Auto` on a rotor with a seized bush
    /// takes Rosenbrock 4(3) at `SEIZED_BUSH_RELATIVE_TOLERANCE` or tighter. There the outer
    /// film alone carries the journal at high eccentricity, and the Rosenbrock-W pair's error
    /// estimate misses the error of its steps (friction 21-24 % low at rtol 3e-3, 40 % of the
    /// steps rejected), while Rosenbrock 4(3) at 1e-4 agrees with the converged runs and takes
    /// fewer steps; with a wheel rubbing its housing (the seized-compressor study) 3e-4 still
    /// lands on the wrong one of two contact regimes (docs/performance.md, "Accuracy across
    /// regimes").
    pub fn for_system(&self, system: &RotorBearingSystem) -> SimSettings {
        let mut s = self.clone();
        if s.solver == SolverKind::Auto && system.has_seized_bush() {
            s.solver = SolverKind::Rosenbrock4;
            s.relative_tolerance = s.relative_tolerance.min(SEIZED_BUSH_RELATIVE_TOLERANCE);
        }
        s
    }

    /// The default model with bounded work per communication step (see `SolverKind::FixedStep`).
    pub fn fixed_cost() -> Self {
        SimSettings {
            solver: SolverKind::FixedStep {
                max_step: FIXED_COST_STEP,
            },
            ..SimSettings::default()
        }
    }
}

/// The outputs of state `y` at time `t` and shaft speed `w` (no allocation once the vectors have
/// their length).
fn fill_outputs(sys: &RotorBearingSystem, w: f64, t: f64, y: &[f64], out: &mut SimOutputs) {
    out.probes.resize(sys.probe_count(), ProbeOutput::default());
    for (i, p) in out.probes.iter_mut().enumerate() {
        let (x, y) = sys.probe_position(i, y);
        *p = ProbeOutput { x, y };
    }
    out.bearings
        .resize(sys.bearing_count(), BearingOutput::default());
    out.total_friction_power = 0.0;
    for (i, b) in out.bearings.iter_mut().enumerate() {
        // The integrator has already evaluated this state; a failure here only blanks outputs.
        let r = sys.bearing_report(i, t, y).unwrap_or_default();
        *b = BearingOutput {
            ring_speed: r.ring_speed,
            ring_speed_ratio: if w > 0.0 { r.ring_speed / w } else { 0.0 },
            inner_eccentricity: r.inner_eccentricity,
            outer_eccentricity: r.outer_eccentricity,
            inner_min_film: r.inner_min_film,
            outer_min_film: r.outer_min_film,
            force_x: r.housing_force[0],
            force_y: r.housing_force[1],
            friction_power: r.friction_power,
            friction_torque: -r.shaft_torque,
        };
        out.total_friction_power += r.friction_power;
    }
    out.rubs.resize(sys.rub_count(), RubOutput::default());
    for (i, o) in out.rubs.iter_mut().enumerate() {
        let r = sys.rub_report(i, t, y);
        *o = RubOutput {
            force_x: r.force[0],
            force_y: r.force[1],
            penetration: r.penetration,
            friction_power: r.friction_power,
            friction_torque: r.friction_torque,
        };
    }
}

/// [`Simulator::outputs_at`] detached from the simulator, for states it has passed at the speed
/// it had when the evaluator was made. Quasi-static rings start their solution from the warm
/// starts last given by `sync`, as `outputs_at` starts from the simulator's current ones.
#[derive(Debug, Clone)]
pub struct OutputEvaluator {
    system: RotorBearingSystem,
    shaft_speed: f64,
}

impl OutputEvaluator {
    /// Take over the simulator's current warm starts of quasi-static rings.
    pub fn sync(&mut self, ring_guess: &[f64]) {
        self.system.set_ring_guess(ring_guess);
    }

    pub fn outputs_at(&self, t: f64, y: &[f64], out: &mut SimOutputs) {
        fill_outputs(&self.system, self.shaft_speed, t, y, out);
    }
}

/// Error of the transient layer; the system's and the integrator's errors are kept as sources.
#[derive(Debug, Clone, thiserror::Error)]
pub enum SimError {
    /// An argument is out of its allowed range: (what, value, allowed range).
    #[error("{field} = {value} is out of range: expected {expected}")]
    InvalidInput {
        field: String,
        value: f64,
        expected: String,
    },
    /// The model cannot be simulated (missing bearings, etc.).
    #[error("model error: {0}")]
    Model(String),
    /// The rotor-bearing system cannot be built or changed as asked.
    #[error("model error: {0}")]
    System(#[from] crate::system::SystemError),
    /// The integrator stopped (the system could not be evaluated, step size underflow...).
    #[error("solver error: {0}")]
    Integration(#[from] crate::ode::integrator::IntegrationError),
    /// The solution is not usable (a non-finite state after a step...).
    #[error("solver error: {0}")]
    Solver(String),
    /// Free-shaft mode: the torque balance drove the shaft speed out of its valid range.
    #[error("free shaft: the speed {speed} rad/s reached at t = {time} s is outside the valid range (0, {max}] rad/s ({reason})")]
    SpeedOutOfRange {
        time: f64,
        speed: f64,
        max: f64,
        reason: String,
    },
}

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
    /// Ring spin [rad/s] (shaft speed for a seized bush).
    pub ring_speed: f64,
    /// Ring speed / shaft speed [-] (0 when the shaft is at rest).
    pub ring_speed_ratio: f64,
    /// Inner film eccentricity ratio [-] (0 for a seized bush).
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
    /// Friction power dissipated in the films [W].
    pub friction_power: f64,
    /// Drag torque of the films on the journal, as a loss (positive for positive spin) [N m].
    #[serde(default)]
    pub friction_torque: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SimOutputs {
    /// One per model probe, in model order.
    pub probes: Vec<ProbeOutput>,
    /// One per model bearing, in model order.
    pub bearings: Vec<BearingOutput>,
    /// Sum of the bearings' friction power [W].
    pub total_friction_power: f64,
    /// One per model rub, in model order.
    #[serde(default)]
    pub rubs: Vec<RubOutput>,
}

/// A rotor-to-housing rub at the current state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RubOutput {
    /// Contact force on the rotor [N].
    pub force_x: f64,
    pub force_y: f64,
    /// Penetration beyond the clearance (0: no contact) [m].
    pub penetration: f64,
    pub friction_power: f64,
    /// Friction torque on the spinning rotor, as a loss [N m].
    #[serde(default)]
    pub friction_torque: f64,
}

/// Everything that evolves in time. Plain data: a snapshot is a clone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    pub time: f64,
    /// Prescribed shaft speed [rad/s].
    pub shaft_speed: f64,
    /// ODE state of the rotor-bearing system.
    pub y: Vec<f64>,
    /// Integrator controller memory.
    pub control: StepControl,
    pub outputs: SimOutputs,
    /// Quasi-static ring Newton warm starts, (vx, vy) per bearing: kept so that a restored
    /// snapshot continues bit for bit.
    #[serde(default)]
    pub ring_guess: Vec<f64>,
    /// The shaft's torque balance at `time` (free-shaft mode) or the prescribed speed's rate.
    #[serde(default)]
    pub shaft: super::free_shaft::ShaftBalance,
}

pub struct Simulator {
    system: RotorBearingSystem,
    integrator: DormandPrince,
    rosenbrock: Rosenbrock,
    settings: SimSettings,
    state: SimState,
    /// Speed ramp of the running `advance_ramp_to` call: (speed at its start, rate, start time).
    ramp: Option<(f64, f64, f64)>,
    /// The model's oil-temperature law (or why the model's oil cannot give one).
    oil_law: Result<OilLaw, SimError>,
    /// Oil inputs of the last `set_oil` (supply temperature [K], viscosity scale) ...
    oil: (f64, f64),
    /// ... and whether the film viscosities are still the ones set from them.
    oil_applied: bool,
}

/// Relative time resolution of `advance_to` (see `Simulator::time_resolution`).
pub const TIME_RESOLUTION: f64 = 1e-12;

/// Upper bound of the shaft speed input [rad/s] (about 477,000 rpm).
pub const MAX_SHAFT_SPEED: f64 = 50_000.0;

impl Simulator {
    /// Build the simulator for a model. The initial time is `start_time`, the shaft at rest and
    /// centred; call `set_shaft_speed` before advancing.
    pub fn new(
        model: &RotorModel,
        settings: &SimSettings,
        start_time: f64,
    ) -> Result<Self, SimError> {
        check_settings(settings)?;
        if !start_time.is_finite() {
            return Err(SimError::InvalidInput {
                field: "start_time".into(),
                value: start_time,
                expected: "a finite time".into(),
            });
        }
        let opts = SystemOptions {
            gravity: settings.gravity,
            modes: settings.modes,
            quasi_static_ring: settings.quasi_static_ring,
            dense_iteration_matrix: settings.dense_iteration_matrix,
            ..SystemOptions::default()
        };
        let mut system = RotorBearingSystem::new(model, &opts)?;
        let resolved = settings.for_system(&system);
        let settings = &resolved;
        system.set_speed(0.0, 0.0, start_time);
        let y = system.initial_state();
        let ring_guess = system.ring_guess().collect();
        let integrator = Self::make_integrator(&system, settings, 0.0);
        let mut rosenbrock = Rosenbrock::new(
            system.state_len(),
            integrator.rtol,
            integrator.atol.clone(),
            integrator.h_max,
        );
        rosenbrock.jacobian_reuse = settings.jacobian_reuse;
        let mut sim = Simulator {
            system,
            integrator,
            rosenbrock,
            settings: settings.clone(),
            ramp: None,
            oil_law: OilLaw::new(model),
            oil: (NOMINAL_SUPPLY_TEMPERATURE, 1.0),
            oil_applied: false,
            state: SimState {
                time: start_time,
                shaft_speed: 0.0,
                y,
                control: StepControl::default(),
                outputs: SimOutputs::default(),
                ring_guess,
                shaft: Default::default(),
            },
        };
        sim.update_outputs();
        Ok(sim)
    }

    fn make_integrator(
        system: &RotorBearingSystem,
        settings: &SimSettings,
        omega: f64,
    ) -> DormandPrince {
        let rtol = settings.relative_tolerance;
        let atol = system
            .error_scales(omega)
            .into_iter()
            .map(|s| s * rtol)
            .collect();
        DormandPrince::new(system.state_len(), rtol, atol, 1e-3)
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Shortest interval worth integrating at the current time [s]: `TIME_RESOLUTION` times
    /// max(1, |t| / 1 s), a hundred times the integrators' smallest step. A caller whose clock
    /// moves by less (an FMU master's rounding) holds the state and integrates the interval
    /// together with the next longer one.
    pub fn time_resolution(&self) -> f64 {
        TIME_RESOLUTION * self.state.time.abs().max(1.0)
    }

    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }

    /// Set the shaft speed [rad/s] used from now on. Must be finite, 0 <= speed <= MAX_SHAFT_SPEED.
    pub fn set_shaft_speed(&mut self, speed: f64) -> Result<(), SimError> {
        if !speed.is_finite() || !(0.0..=MAX_SHAFT_SPEED).contains(&speed) {
            return Err(SimError::InvalidInput {
                field: "shaft_speed".into(),
                value: speed,
                expected: format!("a finite speed in [0, {MAX_SHAFT_SPEED}] rad/s"),
            });
        }
        if speed != self.state.shaft_speed {
            self.state.shaft_speed = speed;
            self.apply_speed();
        }
        Ok(())
    }

    fn apply_speed(&mut self) {
        let w = self.state.shaft_speed;
        self.system.set_speed(w, 0.0, self.state.time);
        let rtol = self.settings.relative_tolerance;
        // In place: speed changes happen in the FMU's step loop (no allocation there).
        self.system.error_scales_into(w, &mut self.integrator.atol);
        for a in &mut self.integrator.atol {
            *a *= rtol;
        }
        self.rosenbrock.atol.copy_from_slice(&self.integrator.atol);
        self.integrator.invalidate();
        self.rosenbrock.invalidate();
        self.update_outputs();
    }

    /// Integrate to `t_end` with the shaft speed ramping linearly from its current value to
    /// `speed_end` [rad/s] over the interval (speed change terms of the unbalance and of the
    /// gyroscopic forces included); the speed is `speed_end` from then on.
    pub fn advance_ramp_to(&mut self, t_end: f64, speed_end: f64) -> Result<(), SimError> {
        self.advance_ramp_to_observed(t_end, speed_end, f64::INFINITY, &mut |_, _| {})
    }

    /// `advance_ramp_to` with a step observer (see `advance_to_observed`).
    pub fn advance_ramp_to_observed(
        &mut self,
        t_end: f64,
        speed_end: f64,
        max_step: f64,
        on_step: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<(), SimError> {
        let t0 = self.state.time;
        if !speed_end.is_finite() || !(0.0..=MAX_SHAFT_SPEED).contains(&speed_end) {
            return Err(SimError::InvalidInput {
                field: "speed_end".into(),
                value: speed_end,
                expected: format!("a finite speed in [0, {MAX_SHAFT_SPEED}] rad/s"),
            });
        }
        if !(t_end.is_finite() && t_end > t0) {
            return Err(SimError::InvalidInput {
                field: "t_end".into(),
                value: t_end,
                expected: format!("a finite time after the current time {t0} s"),
            });
        }
        let w0 = self.state.shaft_speed;
        let rate = (speed_end - w0) / (t_end - t0);
        self.ramp = Some((w0, rate, t0));
        let res = self.advance_to_observed(t_end, max_step, on_step);
        self.ramp = None;
        self.state.shaft_speed = speed_end;
        self.apply_speed();
        res
    }

    /// Film viscosities of bearing `i` (model order) from now on: the model's viscosities times
    /// `inner` and `outer` (see `RotorBearingSystem::set_viscosity_scales`). Takes effect at the
    /// current time without rebuilding anything; allocates nothing. Overrides `set_oil` for
    /// that bearing until `set_oil` is called with other oil inputs.
    pub fn set_viscosity_scales(
        &mut self,
        i: usize,
        inner: f64,
        outer: f64,
    ) -> Result<(), SimError> {
        self.oil_applied = false;
        self.apply_viscosity_scales(i, inner, outer)
    }

    /// The oil inputs from now on: supply temperature `supply` [K] and viscosity scale `scale`
    /// [-]. Every film viscosity follows the model's oil-temperature law (`OilLaw::scales`: the
    /// model's film temperatures move with the supply temperature, the Walther law of its oil
    /// gives the viscosities; without an oil only `scale` acts). At the nominal supply
    /// temperature (`NOMINAL_SUPPLY_TEMPERATURE`, 90 degC) and scale 1 the model's viscosities
    /// hold. All scales are checked before any is applied; the same inputs again cost nothing;
    /// allocates nothing.
    pub fn set_oil(&mut self, supply: f64, scale: f64) -> Result<(), SimError> {
        if self.oil_applied && self.oil == (supply, scale) {
            return Ok(());
        }
        let law = self.oil_law.as_ref().map_err(Clone::clone)?;
        let n = law.bearing_count().min(self.system.bearing_count());
        for i in 0..n {
            if let Some(bad) = law
                .scales(i, supply, scale)
                .into_iter()
                .find(|s| !(s.is_finite() && *s > 0.0))
            {
                return Err(SimError::InvalidInput {
                    field: "oil supply temperature".into(),
                    value: supply,
                    expected: format!(
                        "a temperature in K at which the model's oil gives a finite film viscosity (viscosity scale {bad} at scale input {scale})"
                    ),
                });
            }
        }
        for i in 0..n {
            let [inner, outer] = match &self.oil_law {
                Ok(law) => law.scales(i, supply, scale),
                Err(e) => return Err(e.clone()),
            };
            self.apply_viscosity_scales(i, inner, outer)?;
        }
        self.oil = (supply, scale);
        self.oil_applied = true;
        Ok(())
    }

    /// `set_oil` with the viscosity scale of the last `set_oil` (1 if none).
    pub fn set_oil_supply_temperature(&mut self, supply: f64) -> Result<(), SimError> {
        let (_, scale) = self.oil_inputs();
        self.set_oil(supply, scale)
    }

    /// `set_oil` with the supply temperature of the last `set_oil` (nominal if none).
    pub fn set_viscosity_scale(&mut self, scale: f64) -> Result<(), SimError> {
        let (supply, _) = self.oil_inputs();
        self.set_oil(supply, scale)
    }

    /// The oil inputs of the last `set_oil` (the nominal ones before any).
    pub fn oil_inputs(&self) -> (f64, f64) {
        self.oil
    }

    fn apply_viscosity_scales(&mut self, i: usize, inner: f64, outer: f64) -> Result<(), SimError> {
        for (field, value) in [
            ("inner viscosity scale", inner),
            ("outer viscosity scale", outer),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SimError::InvalidInput {
                    field: format!("bearing {i} {field}"),
                    value,
                    expected: "a finite value > 0".into(),
                });
            }
        }
        self.system.set_viscosity_scales(i, inner, outer)?;
        // The right-hand side changed: no FSAL derivative or Jacobian from before may be reused.
        self.integrator.invalidate();
        self.rosenbrock.invalidate();
        self.update_outputs();
        Ok(())
    }

    /// Integrate from the current time to `t_end` (>= current time), landing exactly on it.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        self.advance_to_observed(t_end, f64::INFINITY, &mut |_, _| {})
    }

    /// `advance_to` with a step observer: `on_step(t, y)` sees the ODE state after every accepted
    /// integrator step (positions, then velocities: see `RotorBearingSystem`), the last at
    /// `t_end`, and no step is longer than `max_step` [s] (infinity: the settings' own limit).
    /// Lets a caller sample the trajectory between communication points (the FMU's running
    /// outputs) without forcing landing points, which would break the integrator's step sequence.
    pub fn advance_to_observed(
        &mut self,
        t_end: f64,
        max_step: f64,
        on_step: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<(), SimError> {
        let t0 = self.state.time;
        if !(max_step > 0.0) {
            return Err(SimError::InvalidInput {
                field: "max_step".into(),
                value: max_step,
                expected: "a step > 0 s (infinity: no limit)".into(),
            });
        }
        if !t_end.is_finite() || t_end < t0 || t_end - t0 > self.settings.max_advance {
            return Err(SimError::InvalidInput {
                field: "t_end".into(),
                value: t_end,
                expected: format!(
                    "a finite time in [{t0}, {}] s (at most max_advance = {} s ahead)",
                    t0 + self.settings.max_advance,
                    self.settings.max_advance
                ),
            });
        }
        // The speed input is held over the interval (or ramps, `advance_ramp_to`); re-anchor
        // the speed profile at t0.
        match self.ramp {
            Some((w0, rate, t_start)) => {
                self.system.set_speed(w0, rate, t_start);
                self.rosenbrock.invalidate();
                self.integrator.invalidate();
            }
            None => self.system.set_speed(self.state.shaft_speed, 0.0, t0),
        }
        let st = &mut self.state;
        let mut t = st.time;
        // The step limit of this call only (restored below).
        let h_max = (self.integrator.h_max, self.rosenbrock.h_max);
        self.integrator.h_max = h_max.0.min(max_step);
        self.rosenbrock.h_max = h_max.1.min(max_step);
        let res = match self.settings.effective_solver() {
            SolverKind::Explicit | SolverKind::Auto => self.integrator.advance_observed(
                &mut self.system,
                &mut t,
                &mut st.y,
                t_end,
                &mut st.control,
                &mut *on_step,
            ),
            kind @ (SolverKind::Rosenbrock | SolverKind::Rosenbrock4) => {
                self.rosenbrock.method = if kind == SolverKind::Rosenbrock4 {
                    Method::Ros4
                } else {
                    Method::W23
                };
                self.rosenbrock.advance_observed(
                    &mut self.system,
                    &mut t,
                    &mut st.y,
                    t_end,
                    &mut st.control,
                    &mut *on_step,
                )
            }
            SolverKind::FixedStep { max_step: fixed } => {
                self.rosenbrock.method = FIXED_COST_METHOD;
                self.rosenbrock.advance_fixed(
                    &mut self.system,
                    &mut t,
                    &mut st.y,
                    t_end,
                    fixed.min(max_step),
                    &mut st.control,
                    &mut *on_step,
                )
            }
        };
        (self.integrator.h_max, self.rosenbrock.h_max) = h_max;
        st.time = t;
        for (g, v) in st.ring_guess.iter_mut().zip(self.system.ring_guess()) {
            *g = v;
        }
        self.update_outputs();
        res?;
        // The last step's result is never fed back into the right-hand side, whose own check
        // would catch it: a diverging step must end here with an error, not as NaN outputs.
        let finite = |v: &[f64]| v.iter().fold(true, |ok, x| ok & x.is_finite());
        if finite(&self.state.y) && self.state.outputs.total_friction_power.is_finite() {
            Ok(())
        } else {
            Err(SimError::Solver(format!(
                "the state became non-finite in the step to t = {t} s (the solution diverged; \
                 a smaller step or tolerance may hold it)"
            )))
        }
    }

    /// Refresh the outputs in place (no allocation once the vectors have their length).
    fn update_outputs(&mut self) {
        let st = &mut self.state;
        fill_outputs(
            &self.system,
            st.shaft_speed,
            st.time,
            &st.y,
            &mut st.outputs,
        );
    }

    /// The outputs at state `y` of time `t` (a state the integrator passed, or one interpolated
    /// between two of its steps: `UniformSampler`), at the current shaft speed.
    pub fn outputs_at(&self, t: f64, y: &[f64], out: &mut SimOutputs) {
        fill_outputs(&self.system, self.state.shaft_speed, t, y, out);
    }

    /// A copy of this simulator's output evaluation ([`Simulator::outputs_at`]) that can run on
    /// another thread while the simulator integrates on: a constant-speed run's recorder.
    pub fn output_evaluator(&self) -> OutputEvaluator {
        OutputEvaluator {
            system: self.system.clone(),
            shaft_speed: self.state.shaft_speed,
        }
    }

    pub fn outputs(&self) -> &SimOutputs {
        &self.state.outputs
    }

    pub fn state(&self) -> &SimState {
        &self.state
    }

    pub(super) fn state_mut(&mut self) -> &mut SimState {
        &mut self.state
    }

    pub fn system(&self) -> &RotorBearingSystem {
        &self.system
    }

    /// Put the rotor at rest at a static point (see `RotorBearingSystem::state_at_rest`) at the
    /// current time: e.g. the static equilibrium at the running speed, so the run starts from
    /// the loaded journals instead of the centred rotor. Alford couplings that do not act on the
    /// static offset act about this point from now on.
    pub fn place_at_rest(
        &mut self,
        displacement: &[f64],
        rings: &[Option<[f64; 2]>],
        ring_speeds: &[Option<f64>],
    ) -> Result<(), SimError> {
        let y = self
            .system
            .state_at_rest(displacement, rings, ring_speeds)?;
        self.system.set_alford_reference(displacement)?;
        self.state.y = y;
        self.state.control = StepControl {
            accepted: self.state.control.accepted,
            rejected: self.state.control.rejected,
            ..StepControl::default()
        };
        self.apply_speed();
        Ok(())
    }

    /// Restore a snapshot taken from a simulator of the same model and settings.
    pub fn restore(&mut self, state: &SimState) -> Result<(), SimError> {
        if state.y.len() != self.system.state_len() || state.y.iter().any(|v| !v.is_finite()) {
            return Err(SimError::Model(format!(
                "snapshot does not belong to this model (state length {} vs {}, or non-finite values)",
                state.y.len(),
                self.system.state_len()
            )));
        }
        self.state = state.clone();
        // The next `set_oil` applies its inputs whatever they were before.
        self.oil_applied = false;
        self.system.set_ring_guess(&state.ring_guess);
        self.state.ring_guess.clear();
        self.state.ring_guess.extend(self.system.ring_guess());
        self.apply_speed();
        Ok(())
    }
}

fn check_settings(s: &SimSettings) -> Result<(), SimError> {
    let bad = |field: &str, value: f64, expected: &str| {
        Err(SimError::InvalidInput {
            field: field.into(),
            value,
            expected: expected.into(),
        })
    };
    if !s.gravity.is_finite() || s.gravity.abs() > 1000.0 {
        return bad(
            "gravity",
            s.gravity,
            "a finite acceleration in [-1000, 1000] m/s^2",
        );
    }
    if !(1e-12..=1e-2).contains(&s.relative_tolerance) {
        return bad(
            "relative_tolerance",
            s.relative_tolerance,
            "a value in [1e-12, 1e-2]",
        );
    }
    if !(s.max_advance > 0.0 && s.max_advance.is_finite()) {
        return bad("max_advance", s.max_advance, "a finite positive time in s");
    }
    if let SolverKind::FixedStep { max_step } = s.solver {
        if !(max_step > 0.0 && max_step <= 1e-3) {
            return bad("solver max_step", max_step, "a step in (0, 1e-3] s");
        }
    }
    if s.jacobian_reuse == 0 {
        return bad("jacobian_reuse", 0.0, "at least 1 step per Jacobian");
    }
    if let Some(m) = s.modes {
        if m > 400 {
            return bad("modes", m as f64, "at most 400 fixed-interface modes");
        }
    }
    Ok(())
}
