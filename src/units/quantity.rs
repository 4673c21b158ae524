//! The kinds of quantity a caller can ask for, the base-dimension exponents behind them, and an
//! example text of each for messages.

use std::fmt;

/// Kinds of physical quantity a caller can ask for. The SI unit of the returned value is given by
/// [`Quantity::si_unit`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    Length,
    Area,
    Mass,
    Time,
    Density,
    /// Pressure, stress and elastic moduli \[Pa\].
    Pressure,
    Force,
    Torque,
    Energy,
    Power,
    Velocity,
    Acceleration,
    /// Translational stiffness \[N/m\].
    Stiffness,
    /// Translational damping \[N s/m\].
    Damping,
    /// Dynamic viscosity \[Pa s\].
    Viscosity,
    /// Kinematic viscosity \[m^2/s\] (oil catalogue values in cSt).
    KinematicViscosity,
    /// Thermal expansion coefficient \[1/K\] (oil density law).
    ThermalExpansion,
    /// Moment of inertia \[kg m^2\].
    Inertia,
    /// Unbalance, mass times eccentricity \[kg m\].
    Unbalance,
    /// Rotational speed \[rad/s\].
    AngularSpeed,
    /// Plane angle \[rad\].
    Angle,
    /// Absolute temperature \[K\].
    Temperature,
    /// Frequency in cycles per second \[Hz\].
    Frequency,
    Dimensionless,
}

/// Every quantity, in the order used to name the dimension of a unit in error messages.
pub(super) const ALL_QUANTITIES: [Quantity; 24] = [
    Quantity::Length,
    Quantity::Area,
    Quantity::Mass,
    Quantity::Time,
    Quantity::Density,
    Quantity::Pressure,
    Quantity::Force,
    Quantity::Torque,
    Quantity::Energy,
    Quantity::Power,
    Quantity::Velocity,
    Quantity::Acceleration,
    Quantity::Stiffness,
    Quantity::Damping,
    Quantity::Viscosity,
    Quantity::KinematicViscosity,
    Quantity::ThermalExpansion,
    Quantity::Inertia,
    Quantity::Unbalance,
    Quantity::AngularSpeed,
    Quantity::Angle,
    Quantity::Temperature,
    Quantity::Frequency,
    Quantity::Dimensionless,
];

impl Quantity {
    /// Human description with article, for messages: "a length", "a stiffness (force/length)".
    pub fn description(self) -> &'static str {
        match self {
            Quantity::Length => "a length",
            Quantity::Area => "an area",
            Quantity::Mass => "a mass",
            Quantity::Time => "a time",
            Quantity::Density => "a density (mass/length^3)",
            Quantity::Pressure => "a pressure or modulus (force/length^2)",
            Quantity::Force => "a force",
            Quantity::Torque => "a torque (force*length)",
            Quantity::Energy => "an energy",
            Quantity::Power => "a power",
            Quantity::Velocity => "a velocity",
            Quantity::Acceleration => "an acceleration",
            Quantity::Stiffness => "a stiffness (force/length)",
            Quantity::Damping => "a damping coefficient (force*time/length)",
            Quantity::Viscosity => "a dynamic viscosity (pressure*time)",
            Quantity::KinematicViscosity => "a kinematic viscosity (length^2/time)",
            Quantity::ThermalExpansion => "a thermal expansion coefficient (1/temperature)",
            Quantity::Inertia => "a moment of inertia (mass*length^2)",
            Quantity::Unbalance => "an unbalance (mass*length)",
            Quantity::AngularSpeed => "a rotational speed",
            Quantity::Angle => "an angle",
            Quantity::Temperature => "a temperature",
            Quantity::Frequency => "a frequency",
            Quantity::Dimensionless => "a dimensionless number",
        }
    }

    /// The SI unit of values returned by [`parse_quantity`] for this quantity.
    pub fn si_unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Area => "m^2",
            Quantity::Mass => "kg",
            Quantity::Time => "s",
            Quantity::Density => "kg/m^3",
            Quantity::Pressure => "Pa",
            Quantity::Force => "N",
            Quantity::Torque => "N*m",
            Quantity::Energy => "J",
            Quantity::Power => "W",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s^2",
            Quantity::Stiffness => "N/m",
            Quantity::Damping => "N*s/m",
            Quantity::Viscosity => "Pa*s",
            Quantity::KinematicViscosity => "m^2/s",
            Quantity::ThermalExpansion => "1/K",
            Quantity::Inertia => "kg*m^2",
            Quantity::Unbalance => "kg*m",
            Quantity::AngularSpeed => "rad/s",
            Quantity::Angle => "rad",
            Quantity::Temperature => "K",
            Quantity::Frequency => "Hz",
            Quantity::Dimensionless => "",
        }
    }

    /// Physical dimension (angle handled separately by [`Quantity::accepts`]).
    pub(super) fn dimension(self) -> Dim {
        let d = |m, l, t, k| Dim {
            mass: m,
            length: l,
            time: t,
            temperature: k,
            angle: 0,
        };
        match self {
            Quantity::Length => d(0, 1, 0, 0),
            Quantity::Area => d(0, 2, 0, 0),
            Quantity::Mass => d(1, 0, 0, 0),
            Quantity::Time => d(0, 0, 1, 0),
            Quantity::Density => d(1, -3, 0, 0),
            Quantity::Pressure => d(1, -1, -2, 0),
            Quantity::Force => d(1, 1, -2, 0),
            Quantity::Torque | Quantity::Energy => d(1, 2, -2, 0),
            Quantity::Power => d(1, 2, -3, 0),
            Quantity::Velocity => d(0, 1, -1, 0),
            Quantity::Acceleration => d(0, 1, -2, 0),
            Quantity::Stiffness => d(1, 0, -2, 0),
            Quantity::Damping => d(1, 0, -1, 0),
            Quantity::Viscosity => d(1, -1, -1, 0),
            Quantity::KinematicViscosity => d(0, 2, -1, 0),
            Quantity::ThermalExpansion => d(0, 0, 0, -1),
            Quantity::Inertia => d(1, 2, 0, 0),
            Quantity::Unbalance => d(1, 1, 0, 0),
            Quantity::AngularSpeed | Quantity::Frequency => d(0, 0, -1, 0),
            Quantity::Angle => Dim {
                angle: 1,
                ..Dim::NONE
            },
            Quantity::Temperature => d(0, 0, 0, 1),
            Quantity::Dimensionless => Dim::NONE,
        }
    }

    /// Whether a unit of dimension `dim` can express this quantity.
    pub(super) fn accepts(self, dim: Dim) -> bool {
        let mut want = self.dimension();
        match self {
            // rad/s, rpm, Hz (angle 1) and a bare 1/s (angle 0) all work.
            Quantity::AngularSpeed | Quantity::Frequency => {
                want.angle = dim.angle;
                dim.angle <= 1 && dim.angle >= 0 && dim == want
            }
            // Everything else must match exactly, angle included: "deg" is not a ratio.
            _ => dim == want,
        }
    }

    /// Whether a bare number (no unit) is acceptable for this quantity.
    pub fn is_dimensionless(self) -> bool {
        self == Quantity::Dimensionless
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

/// Exponents of the base dimensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct Dim {
    pub(super) mass: i32,
    pub(super) length: i32,
    pub(super) time: i32,
    pub(super) temperature: i32,
    pub(super) angle: i32,
}

impl Dim {
    pub(super) const NONE: Dim = Dim {
        mass: 0,
        length: 0,
        time: 0,
        temperature: 0,
        angle: 0,
    };

    pub(super) fn mul(self, o: Dim) -> Dim {
        Dim {
            mass: self.mass + o.mass,
            length: self.length + o.length,
            time: self.time + o.time,
            temperature: self.temperature + o.temperature,
            angle: self.angle + o.angle,
        }
    }

    pub(super) fn pow(self, n: i32) -> Dim {
        Dim {
            mass: self.mass * n,
            length: self.length * n,
            time: self.time * n,
            temperature: self.temperature * n,
            angle: self.angle * n,
        }
    }

    pub(super) fn inv(self) -> Dim {
        self.pow(-1)
    }

    /// Describe a dimension for messages: the named quantity if one matches exactly, otherwise the
    /// SI base-unit formula.
    pub(super) fn describe(self) -> String {
        if let Some(q) = ALL_QUANTITIES.iter().find(|q| q.dimension() == self) {
            return match q {
                Quantity::AngularSpeed | Quantity::Frequency => {
                    "a rotational speed or frequency".to_string()
                }
                Quantity::Torque | Quantity::Energy => "a torque or energy".to_string(),
                _ => q.description().to_string(),
            };
        }
        if self.time == -1
            && self.angle == 1
            && (Dim {
                angle: 0,
                time: 0,
                ..self
            }) == Dim::NONE
        {
            return "a rotational speed or frequency".to_string();
        }
        let mut parts = Vec::new();
        for (name, e) in [
            ("kg", self.mass),
            ("m", self.length),
            ("s", self.time),
            ("K", self.temperature),
            ("rad", self.angle),
        ] {
            match e {
                0 => {}
                1 => parts.push(name.to_string()),
                _ => parts.push(format!("{name}^{e}")),
            }
        }
        format!("dimension {}", parts.join("*"))
    }
}

/// A short example of a valid text for a quantity, for error messages.
pub fn example(q: Quantity) -> &'static str {
    match q {
        Quantity::Length => "0.25 in",
        Quantity::Area => "2 in^2",
        Quantity::Mass => "0.326 lb",
        Quantity::Time => "0.1 s",
        Quantity::Density => "0.283 lb/in^3",
        Quantity::Pressure => "30e6 psi",
        Quantity::Force => "10 lbf",
        Quantity::Torque => "2 N*m",
        Quantity::Energy => "1 J",
        Quantity::Power => "100 W",
        Quantity::Velocity => "10 m/s",
        Quantity::Acceleration => "9.81 m/s^2",
        Quantity::Stiffness => "25000 lbf/in",
        Quantity::Damping => "3 lbf*s/in",
        Quantity::Viscosity => "4.82 mPa*s",
        Quantity::KinematicViscosity => "60 cSt",
        Quantity::ThermalExpansion => "6.5e-4 1/K",
        Quantity::Inertia => "0.092 lb*in^2",
        Quantity::Unbalance => "0.005 oz*in",
        Quantity::AngularSpeed => "100000 rpm",
        Quantity::Angle => "90 deg",
        Quantity::Temperature => "250 degF",
        Quantity::Frequency => "50 Hz",
        Quantity::Dimensionless => "0.2",
    }
}
