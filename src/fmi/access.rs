//! Variable access of an FMU instance: fmi2Get* and fmi2Set* driven by the variable table
//! (`variables::VARIABLES`), with the state rules of FMI 2.0 section 4.2.4 and the range checks.
//! Validation comes first, so that a rejected call changes nothing; nothing here allocates on
//! the Real paths a master calls every step.

use super::error::FmuError;
use super::instance::{DerivativeOutcome, Instance, Phase};
use super::parameters::ModelInEffect;
use super::parameters::{slot_index, BearingLayout};
use super::variables::{
    self, BaseType, BearingQuantity, Binding, Causality, InEffect, PeakToPeakKind, Setting,
    Variable, WhirlQuantity,
};
use crate::transient::running::{PeakToPeak, RunningOutputs};
use crate::transient::{BearingOutput, SimOutputs};

impl Instance {
    // ---- variable access -------------------------------------------------------------------

    fn check_readable(&self) -> Result<(), FmuError> {
        self.allowed(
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

    /// The model's settings in effect: known once the simulator is built from the parameters.
    fn in_effect(&mut self) -> Result<ModelInEffect, FmuError> {
        self.outputs()?;
        self.live
            .as_ref()
            .map(|live| live.in_effect)
            .ok_or_else(|| FmuError::Simulation("the model is not loaded".into()))
    }

    fn live_simulator(&mut self) -> Result<&crate::transient::Simulator, FmuError> {
        self.outputs()?;
        self.live
            .as_ref()
            .map(|live| &live.simulator)
            .ok_or_else(|| FmuError::Simulation("no simulator (initialization failed)".into()))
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
            Binding::Setting(Setting::StartSpeed) => p.start_speed,
            Binding::Setting(Setting::TurbineTorque) => self.state.turbine_torque,
            Binding::Setting(Setting::CompressorTorque) => self.state.compressor_torque,
            Binding::Setting(
                s @ (Setting::ModelFile
                | Setting::Seized(_)
                | Setting::RingTorqueBalance(_)
                | Setting::FreeShaft),
            ) => {
                unreachable!("{s:?} is not Real")
            }
            Binding::InEffect(q) => {
                let e = self.in_effect()?;
                match q {
                    InEffect::RingSpeedRatio(s) => e.ring_speed_ratio[slot_index(s)],
                    InEffect::InnerClearance(s) => e.inner_clearance[slot_index(s)],
                    InEffect::OuterClearance(s) => e.outer_clearance[slot_index(s)],
                    InEffect::UnbalancePhase(k) => e.unbalance_phase[k],
                    InEffect::PolarMoment => e.polar_moment,
                    InEffect::Seized(_) | InEffect::RingTorqueBalance(_) => {
                        unreachable!("{q:?} is not Real")
                    }
                }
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
                    BearingQuantity::FrictionTorque => b.friction_torque,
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
            Binding::RunningSpeed => self.live_simulator()?.state().shaft_speed,
            Binding::ShaftAcceleration => self.live_simulator()?.state().shaft.acceleration,
            Binding::NetTorque => self.live_simulator()?.net_torque(),
            Binding::RubTorque => self
                .outputs()?
                .0
                .rubs
                .iter()
                .map(|r| r.friction_torque)
                .sum(),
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
            let x = self.real_value(v)?;
            if !x.is_finite() {
                return Err(FmuError::Simulation(format!(
                    "{} = {x} is not finite (the simulator state is unusable; see the earlier error)",
                    v.name
                )));
            }
            *out = x;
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
                Binding::Setting(Setting::FreeShaft) => self.state.parameters.free_shaft,
                Binding::InEffect(InEffect::Seized(s)) => self.in_effect()?.seized[slot_index(s)],
                Binding::InEffect(InEffect::RingTorqueBalance(s)) => {
                    self.in_effect()?.ring_torque_balance[slot_index(s)]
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
            (_, Causality::Output | Causality::Independent | Causality::CalculatedParameter) => {
                Err(FmuError::NotSettable {
                    name: v.name,
                    reason: format!("its causality is {:?}", v.causality),
                })
            }
            (_, _) => self.allowed(
                &[],
                "Instantiated, InitializationMode (parameters, inputs), StepComplete (inputs)",
            ),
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
                Binding::Setting(Setting::StartSpeed) => p.start_speed = x,
                Binding::Setting(Setting::TurbineTorque) => self.state.turbine_torque = x,
                Binding::Setting(Setting::CompressorTorque) => self.state.compressor_torque = x,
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
                Binding::Setting(Setting::TurbineTorque) => d.turbine_torque = x,
                Binding::Setting(Setting::CompressorTorque) => d.compressor_torque = x,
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
                Binding::Setting(Setting::FreeShaft) => self.state.parameters.free_shaft = b,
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
        self.allowed(
            &[Phase::StepComplete, Phase::Terminated],
            "StepComplete, Terminated",
        )
    }
}
