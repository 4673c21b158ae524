//! FMU parameters and how they reach the model: the parameter values (one field per parameter
//! row of the variable table), the experiment, the input derivatives, the check that a model
//! fits the FMU's outputs and the mapping of the parameters onto a copy of the `RotorModel`.

use super::error::FmuError;
use super::variables::{self, BearingSlot, Setting, Start, PROBE_COUNT};
use crate::model::{BearingKind, RingSpeed, RotorModel};
use serde::{Deserialize, Serialize};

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
    /// Free-shaft mode (the speed from the torque balance) and its start speed [rad/s].
    #[serde(default)]
    pub free_shaft: bool,
    #[serde(default = "default_start_speed")]
    pub start_speed: f64,
}

fn default_start_speed() -> f64 {
    real_start(Setting::StartSpeed)
}

pub(super) fn slot_index(slot: BearingSlot) -> usize {
    match slot {
        BearingSlot::Compressor => 0,
        BearingSlot::Turbine => 1,
    }
}

fn slot_bearing(slot: usize) -> BearingSlot {
    [BearingSlot::Compressor, BearingSlot::Turbine][slot]
}

pub(super) fn real_start(setting: Setting) -> f64 {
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
            free_shaft: boolean_start(Setting::FreeShaft),
            start_speed: real_start(Setting::StartSpeed),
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
    #[serde(default)]
    pub turbine_torque: f64,
    #[serde(default)]
    pub compressor_torque: f64,
}

impl InputDerivatives {
    pub fn is_zero(&self) -> bool {
        self.shaft_speed == 0.0
            && self.oil_supply_temperature == 0.0
            && self.viscosity_scale == 0.0
            && self.turbine_torque == 0.0
            && self.compressor_torque == 0.0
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

/// The settings of the simulated model that the FMU's calculated parameters report
/// (`variables::InEffect`), read off the model after `apply_parameters`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInEffect {
    /// [compressor, turbine].
    pub seized: [bool; 2],
    pub ring_torque_balance: [bool; 2],
    /// 0 where the ring spin is a torque-balance state.
    pub ring_speed_ratio: [f64; 2],
    pub inner_clearance: [f64; 2],
    pub outer_clearance: [f64; 2],
    /// Phases of the first two unbalances [rad]; 0 where the model has none.
    pub unbalance_phase: [f64; 2],
    /// The rotor's polar moment of inertia [kg m^2] (set from the built system).
    pub polar_moment: f64,
}

impl ModelInEffect {
    /// Read off a model with the parameters applied.
    pub fn of(model: &RotorModel, layout: BearingLayout) -> Self {
        let mut e = ModelInEffect {
            seized: [false; 2],
            ring_torque_balance: [false; 2],
            ring_speed_ratio: [0.0; 2],
            inner_clearance: [0.0; 2],
            outer_clearance: [0.0; 2],
            unbalance_phase: [0.0; 2],
            polar_moment: 0.0,
        };
        for slot in 0..2 {
            if let BearingKind::FloatingBush(fb) = &model.bearings[layout.index[slot]].kind {
                e.seized[slot] = fb.seized;
                match fb.ring_speed {
                    RingSpeed::TorqueBalance => e.ring_torque_balance[slot] = true,
                    RingSpeed::Ratio(r) => e.ring_speed_ratio[slot] = r,
                }
                e.inner_clearance[slot] = fb.inner_clearance;
                e.outer_clearance[slot] = fb.outer_clearance;
            }
        }
        for (phase, u) in e.unbalance_phase.iter_mut().zip(&model.unbalances) {
            *phase = u.phase;
        }
        e
    }
}

/// The model with the FMU parameters applied: each parameter at its start value keeps the model
/// file's setting.
pub fn apply_parameters(
    model: &RotorModel,
    layout: BearingLayout,
    p: &Parameters,
) -> Result<RotorModel, FmuError> {
    let mut model = model.clone();
    // `bearing_layout` has checked that both slots are floating bushes.
    for slot in 0..2 {
        let prefix = variables::setting_variable(Setting::Seized(slot_bearing(slot)))
            .name
            .trim_end_matches(".seized");
        let ratio = p.ring_speed_ratio[slot];
        if p.ring_torque_balance[slot] && ratio > 0.0 {
            return Err(FmuError::InvalidValue {
                name: format!("{prefix}.ring_speed_ratio"),
                value: ratio.to_string(),
                expected: format!(
                    "0 while {prefix}.ring_torque_balance is true (the ring spin is then a state)"
                ),
            });
        }
        if let BearingKind::FloatingBush(fb) = &mut model.bearings[layout.index[slot]].kind {
            // Every setting keeps the model file's value unless its parameter asks for another.
            fb.seized |= p.seized[slot];
            if p.ring_torque_balance[slot] {
                fb.ring_speed = RingSpeed::TorqueBalance;
            } else if ratio > 0.0 {
                fb.ring_speed = RingSpeed::Ratio(ratio);
            }
            if p.inner_clearance[slot] > 0.0 {
                fb.inner_clearance = p.inner_clearance[slot];
            }
            if p.outer_clearance[slot] > 0.0 {
                fb.outer_clearance = p.outer_clearance[slot];
            }
        }
    }
    for a in &mut model.alford {
        a.law.k *= p.alford_scale;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::InstanceState;
    use crate::model::reference_model;

    #[test]
    fn parameters_are_applied_to_the_model_in_axial_bearing_order() {
        let mut model = reference_model();
        model.bearings.reverse(); // the FMU must not rely on file order
        let layout = bearing_layout(&model).unwrap();
        assert_eq!(layout.index, [1, 0]);
        let p = Parameters {
            seized: [false, true],
            ring_speed_ratio: [0.3, 0.0],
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
            assert_eq!(a.law.k, 2.0 * b.law.k);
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

    fn bush(model: &RotorModel, i: usize) -> crate::model::FloatingBush {
        match &model.bearings[i].kind {
            BearingKind::FloatingBush(fb) => fb.clone(),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn start_values_keep_the_model_files_settings() {
        let mut model = reference_model();
        let layout = bearing_layout(&model).unwrap();
        let [c, t] = layout.index;
        if let BearingKind::FloatingBush(fb) = &mut model.bearings[c].kind {
            fb.ring_speed = RingSpeed::TorqueBalance;
            fb.seized = true;
        }
        if let BearingKind::FloatingBush(fb) = &mut model.bearings[t].kind {
            fb.ring_speed = RingSpeed::Ratio(0.3);
        }
        let kept = apply_parameters(&model, layout, &Parameters::default()).unwrap();
        assert_eq!(kept, model);
        let e = ModelInEffect::of(&kept, layout);
        assert_eq!(e.seized, [true, false]);
        assert_eq!(e.ring_torque_balance, [true, false]);
        assert_eq!(e.ring_speed_ratio, [0.0, 0.3]);
        assert_eq!(e.inner_clearance[1], bush(&model, t).inner_clearance);
        assert_eq!(e.unbalance_phase[0], model.unbalances[0].phase);

        // A ratio replaces the file's torque balance, and torque balance the file's ratio.
        let p = Parameters {
            ring_speed_ratio: [0.25, 0.0],
            ring_torque_balance: [false, true],
            ..Parameters::default()
        };
        let changed = apply_parameters(&model, layout, &p).unwrap();
        assert_eq!(bush(&changed, c).ring_speed, RingSpeed::Ratio(0.25));
        assert_eq!(bush(&changed, t).ring_speed, RingSpeed::TorqueBalance);
        assert!(
            bush(&changed, c).seized,
            "false keeps the file's seized ring"
        );
    }

    #[test]
    fn contradicting_ring_settings_are_refused_by_name() {
        let model = reference_model();
        let layout = bearing_layout(&model).unwrap();
        let both = Parameters {
            ring_speed_ratio: [0.0, 0.3],
            ring_torque_balance: [false, true],
            ..Parameters::default()
        };
        let e = apply_parameters(&model, layout, &both)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("turbine_bearing.ring_speed_ratio") && e.contains("0.3"),
            "{e}"
        );
        assert!(e.contains("ring_torque_balance"), "{e}");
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
    fn default_parameters_are_the_table_start_values() {
        let p = Parameters::default();
        assert_eq!(p.gravity, 9.80665);
        assert_eq!(p.ring_speed_ratio, [0.0, 0.0]);
        assert_eq!(p.model_file, "");
        assert_eq!(
            InstanceState::default().shaft_speed,
            variables::DEFAULT_SHAFT_SPEED
        );
    }
}
