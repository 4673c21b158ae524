//! The FMU's variable table: one declarative row per scalar variable. It drives the get/set
//! dispatch in `instance.rs`, `modelDescription.xml` and the HTML documentation, so the three can
//! never disagree. Value references are stable: never renumber a released variable.

/// Base type of a scalar variable (value references are unique per base type).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    /// Fixed after initialization and computed by the FMU (the model's settings in effect).
    CalculatedParameter,
    Input,
    Output,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Attribute omitted (inputs, independent).
    None,
    Exact,
    Calculated,
}

/// Physical quantity of a Real variable: the TypeDefinition it declares, with unit and the display
/// unit importers should show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Time,
    AngularVelocity,
    Acceleration,
    Displacement,
    FilmThickness,
    Force,
    Power,
    /// Dimensionless (unit "1").
    Ratio,
    Frequency,
    Temperature,
    Angle,
    Torque,
    AngularAcceleration,
    /// Moment of inertia [kg m^2].
    PolarMoment,
}

impl Quantity {
    pub const ALL: [Quantity; 14] = [
        Quantity::Time,
        Quantity::AngularVelocity,
        Quantity::Acceleration,
        Quantity::Displacement,
        Quantity::FilmThickness,
        Quantity::Force,
        Quantity::Power,
        Quantity::Ratio,
        Quantity::Frequency,
        Quantity::Temperature,
        Quantity::Angle,
        Quantity::Torque,
        Quantity::AngularAcceleration,
        Quantity::PolarMoment,
    ];

    /// Name of the SimpleType in `<TypeDefinitions>`.
    pub fn type_name(self) -> &'static str {
        match self {
            Quantity::Time => "Time",
            Quantity::AngularVelocity => "AngularVelocity",
            Quantity::Acceleration => "Acceleration",
            Quantity::Displacement => "Displacement",
            Quantity::FilmThickness => "FilmThickness",
            Quantity::Force => "Force",
            Quantity::Power => "Power",
            Quantity::Ratio => "Ratio",
            Quantity::Frequency => "Frequency",
            Quantity::Temperature => "Temperature",
            Quantity::Angle => "Angle",
            Quantity::Torque => "Torque",
            Quantity::AngularAcceleration => "AngularAcceleration",
            Quantity::PolarMoment => "MomentOfInertia",
        }
    }

    /// The physical quantity name (the `quantity` attribute).
    pub fn quantity(self) -> &'static str {
        match self {
            Quantity::Time => "Time",
            Quantity::AngularVelocity => "AngularVelocity",
            Quantity::Acceleration => "Acceleration",
            Quantity::Displacement => "Length",
            Quantity::FilmThickness => "Length",
            Quantity::Force => "Force",
            Quantity::Power => "Power",
            Quantity::Ratio => "Dimensionless",
            Quantity::Frequency => "Frequency",
            Quantity::Temperature => "ThermodynamicTemperature",
            Quantity::Angle => "Angle",
            Quantity::Torque => "Torque",
            Quantity::AngularAcceleration => "AngularAcceleration",
            Quantity::PolarMoment => "MomentOfInertia",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Time => "s",
            Quantity::AngularVelocity => "rad/s",
            Quantity::Acceleration => "m/s2",
            Quantity::Displacement | Quantity::FilmThickness => "m",
            Quantity::Force => "N",
            Quantity::Power => "W",
            Quantity::Ratio => "1",
            Quantity::Frequency => "Hz",
            Quantity::Temperature => "K",
            Quantity::Angle => "rad",
            Quantity::Torque => "N.m",
            Quantity::AngularAcceleration => "rad/s2",
            Quantity::PolarMoment => "kg.m2",
        }
    }

    pub fn display_unit(self) -> Option<&'static str> {
        match self {
            Quantity::AngularVelocity => Some("rpm"),
            Quantity::Displacement => Some("mil"),
            Quantity::FilmThickness => Some("um"),
            Quantity::Force => Some("lbf"),
            Quantity::Power => Some("kW"),
            Quantity::Frequency => Some("cpm"),
            Quantity::Temperature => Some("degC"),
            Quantity::Angle => Some("deg"),
            Quantity::Torque => Some("lbf.in"),
            Quantity::AngularAcceleration => Some("rpm/s"),
            _ => None,
        }
    }
}

/// One unit of `<UnitDefinitions>`: SI base-unit exponents and its display units.
pub struct UnitDefinition {
    pub name: &'static str,
    /// Exponents of (kg, m, s, K, rad).
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub k: i32,
    pub rad: i32,
    /// (name, factor, offset): display = factor * value + offset.
    pub display_units: &'static [(&'static str, f64, f64)],
}

/// 60 / (2 pi): rad/s -> rpm.
pub const RPM_PER_RAD_S: f64 = 9.549296585513721;
/// 1 / 25.4e-6: m -> mil (thousandth of an inch).
pub const MIL_PER_M: f64 = 39370.07874015748;
/// 1 / 4.4482216152605: N -> lbf.
pub const LBF_PER_N: f64 = 0.2248089430997105;
/// 1 / (4.4482216152605 N * 0.0254 m): N.m -> lbf.in.
pub const LBF_IN_PER_N_M: f64 = 8.850745791327185;
/// 1 / (0.028349523125 kg * 0.0254 m): kg.m -> oz*in (unbalance).
pub const OZ_IN_PER_KG_M: f64 = 1388.7386594322995;

pub static UNITS: &[UnitDefinition] = &[
    UnitDefinition {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        k: 0,
        rad: 0,
        display_units: &[("ms", 1e3, 0.0)],
    },
    UnitDefinition {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        k: 0,
        rad: 1,
        display_units: &[("rpm", RPM_PER_RAD_S, 0.0)],
    },
    UnitDefinition {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        k: 0,
        rad: 0,
        display_units: &[],
    },
    UnitDefinition {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        k: 0,
        rad: 0,
        display_units: &[("mil", MIL_PER_M, 0.0), ("um", 1e6, 0.0)],
    },
    UnitDefinition {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        k: 0,
        rad: 0,
        display_units: &[("lbf", LBF_PER_N, 0.0)],
    },
    UnitDefinition {
        name: "W",
        kg: 1,
        m: 2,
        s: -3,
        k: 0,
        rad: 0,
        display_units: &[("kW", 1e-3, 0.0)],
    },
    UnitDefinition {
        name: "K",
        kg: 0,
        m: 0,
        s: 0,
        k: 1,
        rad: 0,
        display_units: &[("degC", 1.0, -273.15)],
    },
    UnitDefinition {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        k: 0,
        rad: 0,
        display_units: &[("cpm", 60.0, 0.0)],
    },
    UnitDefinition {
        name: "kg.m",
        kg: 1,
        m: 1,
        s: 0,
        k: 0,
        rad: 0,
        display_units: &[("oz*in", OZ_IN_PER_KG_M, 0.0)],
    },
    UnitDefinition {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        k: 0,
        rad: 1,
        display_units: &[("deg", 180.0 / std::f64::consts::PI, 0.0)],
    },
    UnitDefinition {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        k: 0,
        rad: 0,
        display_units: &[("lbf.in", LBF_IN_PER_N_M, 0.0)],
    },
    UnitDefinition {
        name: "rad/s2",
        kg: 0,
        m: 0,
        s: -2,
        k: 0,
        rad: 1,
        display_units: &[("rpm/s", RPM_PER_RAD_S, 0.0)],
    },
    UnitDefinition {
        name: "kg.m2",
        kg: 1,
        m: 2,
        s: 0,
        k: 0,
        rad: 0,
        display_units: &[],
    },
    UnitDefinition {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        k: 0,
        rad: 0,
        display_units: &[],
    },
];

/// Which of the FMU's two bearings (bearing 1 and 2 of the model in axial order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BearingSlot {
    Compressor,
    Turbine,
}

impl BearingSlot {
    pub fn prefix(self) -> &'static str {
        match self {
            BearingSlot::Compressor => "compressor_bearing",
            BearingSlot::Turbine => "turbine_bearing",
        }
    }
}

/// A quantity of one bearing, as in `turborotor::transient::BearingOutput`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BearingQuantity {
    RingSpeed,
    RingSpeedRatio,
    InnerEccentricity,
    OuterEccentricity,
    InnerMinFilm,
    OuterMinFilm,
    ForceX,
    ForceY,
    FrictionPower,
    /// Drag torque of the films on the journal, as a loss [N m].
    FrictionTorque,
}

/// The parameter or input a settable variable stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    ShaftSpeed,
    ModelFile,
    Gravity,
    RelativeTolerance,
    Seized(BearingSlot),
    RingSpeedRatio(BearingSlot),
    /// Ring spin from the torque balance instead of the prescribed ratio.
    RingTorqueBalance(BearingSlot),
    /// Radial clearances [m]; 0 keeps the model file's.
    InnerClearance(BearingSlot),
    OuterClearance(BearingSlot),
    /// Added to the phase of the model's unbalance k (0-based) [rad].
    UnbalancePhaseShift(usize),
    AlfordScale,
    UnbalanceScale,
    /// Input: oil supply temperature [K].
    OilSupplyTemperature,
    /// Input: factor on every film viscosity.
    ViscosityScale,
    /// Trailing window of the running outputs [s].
    RunningWindow,
    /// Uniform sample interval of the running outputs [s].
    SampleInterval,
    /// Sub-synchronous line threshold relative to the 1x line.
    WhirlThreshold,
    /// Free-shaft mode: the speed from the torque balance instead of the input.
    FreeShaft,
    /// Free-shaft mode: the shaft speed at the start time [rad/s].
    StartSpeed,
    /// Free-shaft inputs: turbine and compressor torques [N m].
    TurbineTorque,
    CompressorTorque,
}

/// Running amplitude of a probe over the trailing window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeakToPeakKind {
    X,
    Y,
    Diameter,
}

/// A quantity of the sub-synchronous whirl estimate at probe 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WhirlQuantity {
    Frequency,
    Ratio,
    Amplitude,
    SynchronousAmplitude,
}

/// A setting of the simulated model after the FMU's parameters are applied to the model file:
/// what the rotor runs with (the model file's value wherever the parameter keeps it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InEffect {
    Seized(BearingSlot),
    RingTorqueBalance(BearingSlot),
    /// The prescribed ring speed ratio; 0 when the ring spin is a torque-balance state.
    RingSpeedRatio(BearingSlot),
    InnerClearance(BearingSlot),
    OuterClearance(BearingSlot),
    /// Phase of the model's unbalance k (0-based) with its shift; 0 when the model has none.
    UnbalancePhase(usize),
    /// The rotor's polar moment of inertia [kg m^2].
    PolarMoment,
}

/// Where a variable's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    Time,
    Setting(Setting),
    InEffect(InEffect),
    /// Probe index (0-based, model order), true = y.
    Probe {
        index: usize,
        vertical: bool,
    },
    Bearing(BearingSlot, BearingQuantity),
    TotalFrictionPower,
    /// Running amplitude of probe `index` (0-based).
    PeakToPeak {
        index: usize,
        kind: PeakToPeakKind,
    },
    Whirl(WhirlQuantity),
    /// Rotor angle: the time integral of the shaft speed.
    ShaftAngle,
    /// The speed the rotor runs at (the input, or the free shaft's state).
    RunningSpeed,
    /// dOmega/dt.
    ShaftAcceleration,
    /// I_p dOmega/dt.
    NetTorque,
    /// Sum of the rubs' friction torques.
    RubTorque,
}

/// Start value of a variable (by base type).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Boolean(bool),
    String(&'static str),
}

/// One scalar variable of modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub base_type: BaseType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    /// Real variables only.
    pub quantity: Option<Quantity>,
    pub start: Start,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// True when min and max themselves are excluded (checked by the FMU; XML bounds are inclusive).
    pub open_interval: bool,
    pub description: &'static str,
    pub binding: Binding,
}

const fn real_parameter(
    name: &'static str,
    vr: u32,
    quantity: Quantity,
    start: f64,
    min: f64,
    max: f64,
    open_interval: bool,
    description: &'static str,
    setting: Setting,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        base_type: BaseType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        quantity: Some(quantity),
        start: Start::Real(start),
        min: Some(min),
        max: Some(max),
        open_interval,
        description,
        binding: Binding::Setting(setting),
    }
}

const fn boolean_parameter(
    name: &'static str,
    vr: u32,
    description: &'static str,
    setting: Setting,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        base_type: BaseType::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        quantity: None,
        start: Start::Boolean(false),
        min: None,
        max: None,
        open_interval: false,
        description,
        binding: Binding::Setting(setting),
    }
}

const fn in_effect(
    name: &'static str,
    vr: u32,
    base_type: BaseType,
    quantity: Option<Quantity>,
    description: &'static str,
    what: InEffect,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        base_type,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        initial: Initial::Calculated,
        quantity,
        start: Start::None,
        min: None,
        max: None,
        open_interval: false,
        description,
        binding: Binding::InEffect(what),
    }
}

const fn output(
    name: &'static str,
    vr: u32,
    quantity: Quantity,
    description: &'static str,
    binding: Binding,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        base_type: BaseType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Initial::Calculated,
        quantity: Some(quantity),
        start: Start::None,
        min: None,
        max: None,
        open_interval: false,
        description,
        binding,
    }
}

const fn probe(
    name: &'static str,
    vr: u32,
    index: usize,
    vertical: bool,
    description: &'static str,
) -> Variable {
    output(
        name,
        vr,
        Quantity::Displacement,
        description,
        Binding::Probe { index, vertical },
    )
}

const fn bearing(
    name: &'static str,
    vr: u32,
    slot: BearingSlot,
    q: BearingQuantity,
    quantity: Quantity,
    description: &'static str,
) -> Variable {
    output(name, vr, quantity, description, Binding::Bearing(slot, q))
}

use BearingQuantity as BQ;
use BearingSlot::{Compressor as C, Turbine as T};

/// Default shaft speed: 100,000 rpm in rad/s.
pub const DEFAULT_SHAFT_SPEED: f64 = 10471.975511965977;
/// Upper bound of the shaft speed input [rad/s] (the simulator's accepted range).
pub const MAX_SHAFT_SPEED: f64 = 50_000.0;
/// Range of the torque inputs [N m]: +-1000.
pub const MAX_TORQUE: f64 = 1000.0;
/// Start value (nominal) of the oil supply temperature input: 90 degC in K. The film
/// temperatures of a model file are read as the film temperatures at this supply temperature.
pub use crate::transient::NOMINAL_SUPPLY_TEMPERATURE;
/// Range of the oil supply temperature input [K]: -50 to 200 degC.
pub const MIN_SUPPLY_TEMPERATURE: f64 = 223.15;
pub const MAX_SUPPLY_TEMPERATURE: f64 = 473.15;

#[allow(clippy::too_many_arguments)]
const fn continuous_input(
    name: &'static str,
    vr: u32,
    quantity: Quantity,
    start: f64,
    min: f64,
    max: f64,
    description: &'static str,
    setting: Setting,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        base_type: BaseType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::None,
        quantity: Some(quantity),
        start: Start::Real(start),
        min: Some(min),
        max: Some(max),
        open_interval: false,
        description,
        binding: Binding::Setting(setting),
    }
}

const fn running(
    name: &'static str,
    vr: u32,
    index: usize,
    kind: PeakToPeakKind,
    description: &'static str,
) -> Variable {
    output(
        name,
        vr,
        Quantity::Displacement,
        description,
        Binding::PeakToPeak { index, kind },
    )
}

/// Number of probes the FMU reports (the model may have more; the first five are used).
pub const PROBE_COUNT: usize = crate::transient::running::RUNNING_PROBE_COUNT;

/// Every scalar variable, in modelDescription.xml order (the 1-based position is the index used
/// by `<ModelStructure>`).
pub static VARIABLES: &[Variable] = &[
    Variable {
        name: "time",
        value_reference: 0,
        base_type: BaseType::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: Initial::None,
        quantity: Some(Quantity::Time),
        start: Start::None,
        min: None,
        max: None,
        open_interval: false,
        description: "Simulation time",
        binding: Binding::Time,
    },
    Variable {
        name: "shaft.speed",
        value_reference: 1,
        base_type: BaseType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::None,
        quantity: Some(Quantity::AngularVelocity),
        start: Start::Real(DEFAULT_SHAFT_SPEED),
        min: Some(0.0),
        max: Some(MAX_SHAFT_SPEED),
        open_interval: false,
        description: "Prescribed shaft spin speed: held over a communication step, or extrapolated linearly with the first derivative given by fmi2SetRealInputDerivatives",
        binding: Binding::Setting(Setting::ShaftSpeed),
    },
    Variable {
        name: "model_file",
        value_reference: 1,
        base_type: BaseType::String,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        quantity: None,
        start: Start::String(""),
        min: None,
        max: None,
        open_interval: false,
        description: "Rotor model file (TOML or JSON); empty = resources/reference-turbo.toml; \
                      a relative path is relative to the FMU's resources directory",
        binding: Binding::Setting(Setting::ModelFile),
    },
    real_parameter(
        "gravity",
        2,
        Quantity::Acceleration,
        9.80665,
        0.0,
        100.0,
        false,
        "Gravitational acceleration acting along -y",
        Setting::Gravity,
    ),
    real_parameter(
        "solver.relative_tolerance",
        3,
        Quantity::Ratio,
        crate::transient::DEFAULT_RELATIVE_TOLERANCE,
        1e-12,
        1e-2,
        false,
        "Relative tolerance of the error-controlled time integrator (from 1e-4 up: Rosenbrock-W, fast; below: explicit Dormand-Prince 5(4))",
        Setting::RelativeTolerance,
    ),
    boolean_parameter(
        "compressor_bearing.seized",
        1,
        "True seizes the compressor bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file's",
        Setting::Seized(C),
    ),
    boolean_parameter(
        "turbine_bearing.seized",
        2,
        "True seizes the turbine bearing ring to the shaft (it then acts as a plain journal bearing); false keeps the model file's",
        Setting::Seized(T),
    ),
    real_parameter(
        "compressor_bearing.ring_speed_ratio",
        4,
        Quantity::Ratio,
        0.0,
        0.0,
        1.0,
        false,
        "Prescribed ring speed / shaft speed of the compressor bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file's ring speed (its ratio or its torque balance)",
        Setting::RingSpeedRatio(C),
    ),
    real_parameter(
        "turbine_bearing.ring_speed_ratio",
        5,
        Quantity::Ratio,
        0.0,
        0.0,
        1.0,
        false,
        "Prescribed ring speed / shaft speed of the turbine bearing, in (0, 1] (1: the ring turns with the journal); 0 keeps the model file's ring speed (its ratio or its torque balance)",
        Setting::RingSpeedRatio(T),
    ),
    boolean_parameter(
        "compressor_bearing.ring_torque_balance",
        3,
        "True: the compressor bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file's ring speed unless ring_speed_ratio prescribes one",
        Setting::RingTorqueBalance(C),
    ),
    boolean_parameter(
        "turbine_bearing.ring_torque_balance",
        4,
        "True: the turbine bearing ring spins as the torque balance of its two films gives (a state); false keeps the model file's ring speed unless ring_speed_ratio prescribes one",
        Setting::RingTorqueBalance(T),
    ),
    real_parameter(
        "compressor_bearing.inner_clearance",
        13,
        Quantity::Displacement,
        0.0,
        0.0,
        1e-3,
        false,
        "Radial clearance of the compressor bearing's inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file's",
        Setting::InnerClearance(C),
    ),
    real_parameter(
        "compressor_bearing.outer_clearance",
        14,
        Quantity::Displacement,
        0.0,
        0.0,
        1e-3,
        false,
        "Radial clearance of the compressor bearing's outer film (ring to housing; floating bush only); 0 keeps the model file's",
        Setting::OuterClearance(C),
    ),
    real_parameter(
        "turbine_bearing.inner_clearance",
        15,
        Quantity::Displacement,
        0.0,
        0.0,
        1e-3,
        false,
        "Radial clearance of the turbine bearing's inner film (journal to ring; of its only film for a plain journal); 0 keeps the model file's",
        Setting::InnerClearance(T),
    ),
    real_parameter(
        "turbine_bearing.outer_clearance",
        16,
        Quantity::Displacement,
        0.0,
        0.0,
        1e-3,
        false,
        "Radial clearance of the turbine bearing's outer film (ring to housing; floating bush only); 0 keeps the model file's",
        Setting::OuterClearance(T),
    ),
    real_parameter(
        "unbalance[1].phase_shift",
        17,
        Quantity::Angle,
        0.0,
        -2.0 * std::f64::consts::PI,
        2.0 * std::f64::consts::PI,
        false,
        "Added to the phase of the model's first unbalance (the reference turbo: compressor wheel); nonzero needs the model to have it",
        Setting::UnbalancePhaseShift(0),
    ),
    real_parameter(
        "unbalance[2].phase_shift",
        18,
        Quantity::Angle,
        0.0,
        -2.0 * std::f64::consts::PI,
        2.0 * std::f64::consts::PI,
        false,
        "Added to the phase of the model's second unbalance (the reference turbo: turbine wheel); nonzero needs the model to have it",
        Setting::UnbalancePhaseShift(1),
    ),
    real_parameter(
        "alford_scale",
        6,
        Quantity::Ratio,
        1.0,
        0.0,
        1000.0,
        false,
        "Factor applied to every Alford aerodynamic cross-coupling stiffness of the model",
        Setting::AlfordScale,
    ),
    real_parameter(
        "unbalance_scale",
        7,
        Quantity::Ratio,
        1.0,
        0.0,
        1000.0,
        false,
        "Factor applied to every unbalance magnitude of the model",
        Setting::UnbalanceScale,
    ),
    continuous_input(
        "oil.supply_temperature",
        8,
        Quantity::Temperature,
        NOMINAL_SUPPLY_TEMPERATURE,
        MIN_SUPPLY_TEMPERATURE,
        MAX_SUPPLY_TEMPERATURE,
        "Oil supply temperature. With an [oil] in the model file, every film given by a temperature runs at that temperature plus (supply - 90 degC), i.e. keeps its rise over the supply, and takes the Walther viscosity of the oil there; a film given by a viscosity is scaled by mu(supply) / mu(90 degC). Without an [oil]: no effect",
        Setting::OilSupplyTemperature,
    ),
    continuous_input(
        "oil.viscosity_scale",
        9,
        Quantity::Ratio,
        1.0,
        0.01,
        100.0,
        "Factor applied to every film viscosity (after the oil temperature law, if any)",
        Setting::ViscosityScale,
    ),
    real_parameter(
        "outputs.pp_window",
        10,
        Quantity::Time,
        0.02,
        1e-3,
        1.0,
        false,
        "Trailing window of the running outputs (p-p amplitudes, orbit diameters, whirl)",
        Setting::RunningWindow,
    ),
    real_parameter(
        "outputs.sample_interval",
        11,
        Quantity::Time,
        2e-5,
        1e-6,
        1e-3,
        false,
        "Uniform sample interval of the running outputs (samples interpolated between integrator steps); the window must hold 16 to 131072 samples",
        Setting::SampleInterval,
    ),
    real_parameter(
        "outputs.whirl_threshold",
        12,
        Quantity::Ratio,
        0.1,
        0.0,
        1000.0,
        false,
        "A sub-synchronous line is reported when its amplitude is at least this fraction of the synchronous (1x) amplitude (and at least 1 nm)",
        Setting::WhirlThreshold,
    ),
    probe(
        "probe[1].x",
        100,
        0,
        false,
        "Horizontal displacement at probe 1 (reference model: compressor_nut)",
    ),
    probe(
        "probe[1].y",
        101,
        0,
        true,
        "Vertical displacement at probe 1 (reference model: compressor_nut)",
    ),
    probe(
        "probe[2].x",
        102,
        1,
        false,
        "Horizontal displacement at probe 2 (reference model: compressor_wheel)",
    ),
    probe(
        "probe[2].y",
        103,
        1,
        true,
        "Vertical displacement at probe 2 (reference model: compressor_wheel)",
    ),
    probe(
        "probe[3].x",
        104,
        2,
        false,
        "Horizontal displacement at probe 3 (reference model: compressor_journal)",
    ),
    probe(
        "probe[3].y",
        105,
        2,
        true,
        "Vertical displacement at probe 3 (reference model: compressor_journal)",
    ),
    probe(
        "probe[4].x",
        106,
        3,
        false,
        "Horizontal displacement at probe 4 (reference model: turbine_journal)",
    ),
    probe(
        "probe[4].y",
        107,
        3,
        true,
        "Vertical displacement at probe 4 (reference model: turbine_journal)",
    ),
    probe(
        "probe[5].x",
        108,
        4,
        false,
        "Horizontal displacement at probe 5 (reference model: turbine_wheel)",
    ),
    probe(
        "probe[5].y",
        109,
        4,
        true,
        "Vertical displacement at probe 5 (reference model: turbine_wheel)",
    ),
    running(
        "probe[1].pp_x",
        110,
        0,
        PeakToPeakKind::X,
        "Peak-to-peak horizontal displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)",
    ),
    running(
        "probe[1].pp_y",
        111,
        0,
        PeakToPeakKind::Y,
        "Peak-to-peak vertical displacement at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)",
    ),
    running(
        "probe[1].orbit_diameter",
        112,
        0,
        PeakToPeakKind::Diameter,
        "Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 1 over the trailing window outputs.pp_window (reference model: compressor_nut)",
    ),
    running(
        "probe[2].pp_x",
        113,
        1,
        PeakToPeakKind::X,
        "Peak-to-peak horizontal displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)",
    ),
    running(
        "probe[2].pp_y",
        114,
        1,
        PeakToPeakKind::Y,
        "Peak-to-peak vertical displacement at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)",
    ),
    running(
        "probe[2].orbit_diameter",
        115,
        1,
        PeakToPeakKind::Diameter,
        "Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 2 over the trailing window outputs.pp_window (reference model: compressor_wheel)",
    ),
    running(
        "probe[3].pp_x",
        116,
        2,
        PeakToPeakKind::X,
        "Peak-to-peak horizontal displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)",
    ),
    running(
        "probe[3].pp_y",
        117,
        2,
        PeakToPeakKind::Y,
        "Peak-to-peak vertical displacement at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)",
    ),
    running(
        "probe[3].orbit_diameter",
        118,
        2,
        PeakToPeakKind::Diameter,
        "Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 3 over the trailing window outputs.pp_window (reference model: compressor_journal)",
    ),
    running(
        "probe[4].pp_x",
        119,
        3,
        PeakToPeakKind::X,
        "Peak-to-peak horizontal displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)",
    ),
    running(
        "probe[4].pp_y",
        120,
        3,
        PeakToPeakKind::Y,
        "Peak-to-peak vertical displacement at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)",
    ),
    running(
        "probe[4].orbit_diameter",
        121,
        3,
        PeakToPeakKind::Diameter,
        "Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 4 over the trailing window outputs.pp_window (reference model: turbine_journal)",
    ),
    running(
        "probe[5].pp_x",
        122,
        4,
        PeakToPeakKind::X,
        "Peak-to-peak horizontal displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)",
    ),
    running(
        "probe[5].pp_y",
        123,
        4,
        PeakToPeakKind::Y,
        "Peak-to-peak vertical displacement at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)",
    ),
    running(
        "probe[5].orbit_diameter",
        124,
        4,
        PeakToPeakKind::Diameter,
        "Orbit diameter (largest extent over 12 directions 15 degrees apart: at most 0.86 % below the true diameter) at probe 5 over the trailing window outputs.pp_window (reference model: turbine_wheel)",
    ),
    bearing(
        "compressor_bearing.ring_speed",
        200,
        C,
        BQ::RingSpeed,
        Quantity::AngularVelocity,
        "Ring spin speed of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.ring_speed_ratio_actual",
        201,
        C,
        BQ::RingSpeedRatio,
        Quantity::Ratio,
        "Ring speed / shaft speed of the compressor bearing (0 at rest)",
    ),
    bearing(
        "compressor_bearing.inner_eccentricity",
        202,
        C,
        BQ::InnerEccentricity,
        Quantity::Ratio,
        "Inner film eccentricity ratio of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.outer_eccentricity",
        203,
        C,
        BQ::OuterEccentricity,
        Quantity::Ratio,
        "Outer film eccentricity ratio of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.inner_min_film",
        204,
        C,
        BQ::InnerMinFilm,
        Quantity::FilmThickness,
        "Minimum inner film thickness of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.outer_min_film",
        205,
        C,
        BQ::OuterMinFilm,
        Quantity::FilmThickness,
        "Minimum outer film thickness of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.force_x",
        206,
        C,
        BQ::ForceX,
        Quantity::Force,
        "Horizontal force transmitted by the compressor bearing to the housing",
    ),
    bearing(
        "compressor_bearing.force_y",
        207,
        C,
        BQ::ForceY,
        Quantity::Force,
        "Vertical force transmitted by the compressor bearing to the housing",
    ),
    bearing(
        "compressor_bearing.friction_power",
        208,
        C,
        BQ::FrictionPower,
        Quantity::Power,
        "Friction power dissipated in both films of the compressor bearing",
    ),
    bearing(
        "compressor_bearing.friction_torque",
        209,
        C,
        BQ::FrictionTorque,
        Quantity::Torque,
        "Drag torque of the compressor bearing's inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin",
    ),
    bearing(
        "turbine_bearing.ring_speed",
        300,
        T,
        BQ::RingSpeed,
        Quantity::AngularVelocity,
        "Ring spin speed of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.ring_speed_ratio_actual",
        301,
        T,
        BQ::RingSpeedRatio,
        Quantity::Ratio,
        "Ring speed / shaft speed of the turbine bearing (0 at rest)",
    ),
    bearing(
        "turbine_bearing.inner_eccentricity",
        302,
        T,
        BQ::InnerEccentricity,
        Quantity::Ratio,
        "Inner film eccentricity ratio of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.outer_eccentricity",
        303,
        T,
        BQ::OuterEccentricity,
        Quantity::Ratio,
        "Outer film eccentricity ratio of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.inner_min_film",
        304,
        T,
        BQ::InnerMinFilm,
        Quantity::FilmThickness,
        "Minimum inner film thickness of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.outer_min_film",
        305,
        T,
        BQ::OuterMinFilm,
        Quantity::FilmThickness,
        "Minimum outer film thickness of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.force_x",
        306,
        T,
        BQ::ForceX,
        Quantity::Force,
        "Horizontal force transmitted by the turbine bearing to the housing",
    ),
    bearing(
        "turbine_bearing.force_y",
        307,
        T,
        BQ::ForceY,
        Quantity::Force,
        "Vertical force transmitted by the turbine bearing to the housing",
    ),
    bearing(
        "turbine_bearing.friction_power",
        308,
        T,
        BQ::FrictionPower,
        Quantity::Power,
        "Friction power dissipated in both films of the turbine bearing",
    ),
    bearing(
        "turbine_bearing.friction_torque",
        309,
        T,
        BQ::FrictionTorque,
        Quantity::Torque,
        "Drag torque of the turbine bearing's inner film on the journal (its only film when seized), as a loss: positive when it brakes the spin",
    ),
    output(
        "total_friction_power",
        400,
        Quantity::Power,
        "Friction power of both bearings",
        Binding::TotalFrictionPower,
    ),
    output(
        "whirl.frequency",
        500,
        Quantity::Frequency,
        "Dominant forward sub-synchronous whirl frequency at probe 1 over the trailing window (0.05 to 0.95 of the running speed, synchronous line excluded); 0 when no line exceeds outputs.whirl_threshold x the 1x amplitude; updated every quarter window once a full window is sampled",
        Binding::Whirl(WhirlQuantity::Frequency),
    ),
    output(
        "whirl.frequency_ratio",
        501,
        Quantity::Ratio,
        "whirl.frequency / running frequency (0 when no sub-synchronous line)",
        Binding::Whirl(WhirlQuantity::Ratio),
    ),
    output(
        "whirl.amplitude",
        502,
        Quantity::Displacement,
        "Radius of the forward circular whirl of the strongest sub-synchronous candidate line at probe 1 (also when below the threshold)",
        Binding::Whirl(WhirlQuantity::Amplitude),
    ),
    output(
        "whirl.synchronous_amplitude",
        503,
        Quantity::Displacement,
        "Radius of the forward synchronous (1x) whirl at probe 1 over the trailing window",
        Binding::Whirl(WhirlQuantity::SynchronousAmplitude),
    ),
    output(
        "shaft.angle",
        600,
        Quantity::Angle,
        "Rotor angle since the start time (the time integral of the shaft speed, not wrapped): the phase reference of the unbalance forces",
        Binding::ShaftAngle,
    ),
    output(
        "shaft.running_speed",
        601,
        Quantity::AngularVelocity,
        "Shaft speed the rotor runs at: the input shaft.speed (along its line), or in free-shaft mode the speed from the torque balance",
        Binding::RunningSpeed,
    ),
    output(
        "shaft.acceleration",
        602,
        Quantity::AngularAcceleration,
        "Time derivative of the shaft speed: in free-shaft mode (turbine.torque - compressor.torque - bearings' and rubs' friction torques) / shaft.polar_moment at the end of the step; with a prescribed speed the slope of its line over the step (0 while held)",
        Binding::ShaftAcceleration,
    ),
    output(
        "shaft.net_torque",
        603,
        Quantity::Torque,
        "Net spin torque on the rotor, shaft.polar_moment x shaft.acceleration: in free-shaft mode turbine.torque - compressor.torque - the bearings' and rubs' friction torques",
        Binding::NetTorque,
    ),
    output(
        "shaft.rub_friction_torque",
        604,
        Quantity::Torque,
        "Sum of the wheel-tip rubs' friction torques on the rotor, as a loss (0 out of contact)",
        Binding::RubTorque,
    ),
    boolean_parameter(
        "free_shaft",
        9,
        "True: free-shaft mode, the shaft speed follows the torque balance I_p dOmega/dt = turbine.torque - compressor.torque - bearings' friction torques - rubs' friction torques from shaft.start_speed on (shaft.speed is then ignored); false: the speed is the input shaft.speed",
        Setting::FreeShaft,
    ),
    real_parameter(
        "shaft.start_speed",
        21,
        Quantity::AngularVelocity,
        DEFAULT_SHAFT_SPEED,
        0.0,
        MAX_SHAFT_SPEED,
        true,
        "Free-shaft mode: the shaft speed at the start time (the free speed must stay in (0, 50000) rad/s)",
        Setting::StartSpeed,
    ),
    continuous_input(
        "turbine.torque",
        19,
        Quantity::Torque,
        0.0,
        -MAX_TORQUE,
        MAX_TORQUE,
        "Free-shaft mode: torque of the turbine on the shaft, driving for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed",
        Setting::TurbineTorque,
    ),
    continuous_input(
        "compressor.torque",
        20,
        Quantity::Torque,
        0.0,
        -MAX_TORQUE,
        MAX_TORQUE,
        "Free-shaft mode: torque the compressor takes from the shaft, braking for positive values; held over a communication step or extrapolated with its derivative. No effect with a prescribed speed",
        Setting::CompressorTorque,
    ),
    in_effect(
        "shaft.polar_moment",
        708,
        BaseType::Real,
        Some(Quantity::PolarMoment),
        "Polar moment of inertia of the rotor about its axis (shaft rho J L plus the disks' polar inertias, in full: independent of the disks' gyroscopic factor): the spin inertia of free-shaft mode",
        InEffect::PolarMoment,
    ),
    in_effect(
        "compressor_bearing.in_effect.seized",
        5,
        BaseType::Boolean,
        None,
        "Whether the compressor bearing ring runs seized to the shaft (the model file's flag or the seized parameter)",
        InEffect::Seized(C),
    ),
    in_effect(
        "compressor_bearing.in_effect.ring_torque_balance",
        6,
        BaseType::Boolean,
        None,
        "Whether the compressor bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)",
        InEffect::RingTorqueBalance(C),
    ),
    in_effect(
        "compressor_bearing.in_effect.ring_speed_ratio",
        700,
        BaseType::Real,
        Some(Quantity::Ratio),
        "The prescribed ring speed / shaft speed the compressor bearing runs with (the model file's or ring_speed_ratio); 0 when its ring spin is a torque-balance state",
        InEffect::RingSpeedRatio(C),
    ),
    in_effect(
        "compressor_bearing.in_effect.inner_clearance",
        701,
        BaseType::Real,
        Some(Quantity::Displacement),
        "The radial clearance of the compressor bearing's inner film the rotor runs with (the model file's or the parameter)",
        InEffect::InnerClearance(C),
    ),
    in_effect(
        "compressor_bearing.in_effect.outer_clearance",
        702,
        BaseType::Real,
        Some(Quantity::Displacement),
        "The radial clearance of the compressor bearing's outer film the rotor runs with (the model file's or the parameter)",
        InEffect::OuterClearance(C),
    ),
    in_effect(
        "turbine_bearing.in_effect.seized",
        7,
        BaseType::Boolean,
        None,
        "Whether the turbine bearing ring runs seized to the shaft (the model file's flag or the seized parameter)",
        InEffect::Seized(T),
    ),
    in_effect(
        "turbine_bearing.in_effect.ring_torque_balance",
        8,
        BaseType::Boolean,
        None,
        "Whether the turbine bearing ring spin is a torque-balance state (as the model file says, or as the parameters change it)",
        InEffect::RingTorqueBalance(T),
    ),
    in_effect(
        "turbine_bearing.in_effect.ring_speed_ratio",
        703,
        BaseType::Real,
        Some(Quantity::Ratio),
        "The prescribed ring speed / shaft speed the turbine bearing runs with (the model file's or ring_speed_ratio); 0 when its ring spin is a torque-balance state",
        InEffect::RingSpeedRatio(T),
    ),
    in_effect(
        "turbine_bearing.in_effect.inner_clearance",
        704,
        BaseType::Real,
        Some(Quantity::Displacement),
        "The radial clearance of the turbine bearing's inner film the rotor runs with (the model file's or the parameter)",
        InEffect::InnerClearance(T),
    ),
    in_effect(
        "turbine_bearing.in_effect.outer_clearance",
        705,
        BaseType::Real,
        Some(Quantity::Displacement),
        "The radial clearance of the turbine bearing's outer film the rotor runs with (the model file's or the parameter)",
        InEffect::OuterClearance(T),
    ),
    in_effect(
        "unbalance[1].in_effect.phase",
        706,
        BaseType::Real,
        Some(Quantity::Angle),
        "Phase of the model's first unbalance with unbalance[1].phase_shift added; 0 when the model has no first unbalance",
        InEffect::UnbalancePhase(0),
    ),
    in_effect(
        "unbalance[2].in_effect.phase",
        707,
        BaseType::Real,
        Some(Quantity::Angle),
        "Phase of the model's second unbalance with unbalance[2].phase_shift added; 0 when the model has no second unbalance",
        InEffect::UnbalancePhase(1),
    ),
];

/// The variable of a base type with this value reference. O(1): masters look up every output
/// at every communication step.
pub fn find(base_type: BaseType, value_reference: u32) -> Option<&'static Variable> {
    let table = &lookup_table()[base_type as usize];
    let row = *table.get(usize::try_from(value_reference).ok()?)?;
    (row != NO_ROW).then(|| &VARIABLES[row as usize])
}

const NO_ROW: u16 = u16::MAX;

/// Per base type: row in VARIABLES by value reference (NO_ROW where there is none). Built on
/// first use (fmi2Instantiate reads the table before any step).
fn lookup_table() -> &'static [Vec<u16>; 3] {
    static TABLE: std::sync::OnceLock<[Vec<u16>; 3]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut table: [Vec<u16>; 3] = Default::default();
        for (row, v) in VARIABLES.iter().enumerate() {
            let t = &mut table[v.base_type as usize];
            let vr = v.value_reference as usize;
            if t.len() <= vr {
                t.resize(vr + 1, NO_ROW);
            }
            // The first row wins, as in a linear search (value references are unique per base
            // type: a unit test checks it).
            if t[vr] == NO_ROW {
                t[vr] = row as u16;
            }
        }
        table
    })
}

/// The variables of the continuous Real inputs: [shaft speed, oil supply temperature, viscosity
/// scale, turbine torque, compressor torque] (looked up once; fmi2DoStep needs their ranges).
pub fn continuous_inputs() -> &'static [&'static Variable; 5] {
    static INPUTS: std::sync::OnceLock<[&'static Variable; 5]> = std::sync::OnceLock::new();
    INPUTS.get_or_init(|| {
        [
            setting_variable(Setting::ShaftSpeed),
            setting_variable(Setting::OilSupplyTemperature),
            setting_variable(Setting::ViscosityScale),
            setting_variable(Setting::TurbineTorque),
            setting_variable(Setting::CompressorTorque),
        ]
    })
}

/// The variable bound to a setting (every setting has exactly one).
pub fn setting_variable(setting: Setting) -> &'static Variable {
    VARIABLES
        .iter()
        .find(|v| v.binding == Binding::Setting(setting))
        .expect("every Setting has a row in VARIABLES (checked by a unit test)")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn find_agrees_with_a_linear_search() {
        for base_type in [BaseType::Real, BaseType::Boolean, BaseType::String] {
            for vr in 0..2000u32 {
                let linear = VARIABLES
                    .iter()
                    .find(|v| v.base_type == base_type && v.value_reference == vr);
                assert_eq!(
                    find(base_type, vr).map(|v| v as *const Variable),
                    linear.map(|v| v as *const Variable),
                    "{base_type:?} {vr}"
                );
            }
        }
        assert!(find(BaseType::Real, u32::MAX).is_none());
        assert!(VARIABLES.len() < NO_ROW as usize);
    }

    #[test]
    fn names_are_unique_and_value_references_unique_per_base_type() {
        let mut names = HashSet::new();
        let mut refs = HashSet::new();
        for v in VARIABLES {
            assert!(names.insert(v.name), "duplicate name {}", v.name);
            assert!(
                refs.insert((v.base_type as u8, v.value_reference)),
                "duplicate vr {} for {}",
                v.value_reference,
                v.name
            );
        }
    }

    #[test]
    fn every_setting_has_one_variable() {
        let settings = [
            Setting::ShaftSpeed,
            Setting::ModelFile,
            Setting::Gravity,
            Setting::RelativeTolerance,
            Setting::Seized(C),
            Setting::Seized(T),
            Setting::RingSpeedRatio(C),
            Setting::RingSpeedRatio(T),
            Setting::RingTorqueBalance(C),
            Setting::RingTorqueBalance(T),
            Setting::InnerClearance(C),
            Setting::InnerClearance(T),
            Setting::OuterClearance(C),
            Setting::OuterClearance(T),
            Setting::UnbalancePhaseShift(0),
            Setting::UnbalancePhaseShift(1),
            Setting::AlfordScale,
            Setting::UnbalanceScale,
            Setting::OilSupplyTemperature,
            Setting::ViscosityScale,
            Setting::RunningWindow,
            Setting::SampleInterval,
            Setting::WhirlThreshold,
            Setting::FreeShaft,
            Setting::StartSpeed,
            Setting::TurbineTorque,
            Setting::CompressorTorque,
        ];
        for s in settings {
            let n = VARIABLES
                .iter()
                .filter(|v| v.binding == Binding::Setting(s))
                .count();
            assert_eq!(n, 1, "{s:?}");
        }
    }

    #[test]
    fn legal_causality_variability_initial_and_start() {
        for v in VARIABLES {
            match v.causality {
                Causality::Parameter => {
                    assert_eq!(v.variability, Variability::Fixed, "{}", v.name);
                    assert_eq!(v.initial, Initial::Exact, "{}", v.name);
                    assert_ne!(v.start, Start::None, "{}", v.name);
                }
                Causality::Input => {
                    assert_eq!(v.initial, Initial::None, "{}", v.name);
                    assert_ne!(v.start, Start::None, "{}", v.name);
                }
                Causality::Output => {
                    assert_eq!(v.initial, Initial::Calculated, "{}", v.name);
                    assert_eq!(v.start, Start::None, "{}", v.name);
                }
                Causality::CalculatedParameter => {
                    assert_eq!(v.variability, Variability::Fixed, "{}", v.name);
                    assert_eq!(v.initial, Initial::Calculated, "{}", v.name);
                    assert_eq!(v.start, Start::None, "{}", v.name);
                }
                Causality::Independent => {
                    assert_eq!(v.start, Start::None, "{}", v.name);
                    assert_eq!(v.base_type, BaseType::Real);
                }
            }
            if v.variability == Variability::Continuous {
                assert_eq!(v.base_type, BaseType::Real, "{}", v.name);
            }
            if v.base_type == BaseType::Real {
                let q = v.quantity.expect("Real variables have a quantity");
                assert!(UNITS.iter().any(|u| u.name == q.unit()));
                if let Some(d) = q.display_unit() {
                    let unit = UNITS.iter().find(|u| u.name == q.unit()).unwrap();
                    assert!(unit.display_units.iter().any(|(n, _, _)| *n == d), "{d}");
                }
            }
        }
    }

    #[test]
    fn display_unit_factors_match_their_definitions() {
        assert!((RPM_PER_RAD_S - 60.0 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
        assert!((MIL_PER_M * 25.4e-6 - 1.0).abs() < 1e-14);
        assert!((LBF_PER_N * 4.4482216152605 - 1.0).abs() < 1e-14);
        assert!((OZ_IN_PER_KG_M * 0.028349523125 * 0.0254 - 1.0).abs() < 1e-12);
        assert!((LBF_IN_PER_N_M * 4.4482216152605 * 0.0254 - 1.0).abs() < 1e-14);
        assert!((DEFAULT_SHAFT_SPEED * RPM_PER_RAD_S - 100_000.0).abs() < 1e-8);
    }
}
