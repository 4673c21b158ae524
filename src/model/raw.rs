//! The model file's tables exactly as written (quantities still text with units). Each struct
//! denies unknown keys; `parse` converts and validates them into the SI `RotorModel`.

use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use serde_json::Value;
use std::fmt;

/// A field value as written. Quantities are normally strings with a unit ("0.25 in"); a bare
/// number is kept so the parser can say that a unit is required (or accept it for a dimensionless
/// value). Every value kind deserializes, so that type errors are reported by the parser with the
/// field's path rather than by serde without it.
#[derive(Debug, Clone, PartialEq)]
pub enum QText {
    Text(String),
    Number(f64),
    Bool(bool),
    /// Any other value kind (array, table, null), by description ("an array").
    Other(&'static str),
}

impl QText {
    /// The value as the user wrote it, quoted when it was a string.
    pub fn shown(&self) -> String {
        match self {
            QText::Text(t) => format!("\"{t}\""),
            QText::Number(x) => format!("{x}"),
            QText::Bool(b) => format!("{b}"),
            QText::Other(kind) => kind.to_string(),
        }
    }

    /// What kind of value this is, for type errors.
    pub fn kind(&self) -> &'static str {
        match self {
            QText::Text(_) => "a string",
            QText::Number(_) => "a number",
            QText::Bool(_) => "a boolean",
            QText::Other(kind) => kind,
        }
    }
}

impl<'de> Deserialize<'de> for QText {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct QVisitor;
        impl<'de> Visitor<'de> for QVisitor {
            type Value = QText;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a quantity with its unit as a string, such as \"0.25 in\"")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<QText, E> {
                Ok(QText::Text(v.to_string()))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<QText, E> {
                Ok(QText::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<QText, E> {
                Ok(QText::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<QText, E> {
                Ok(QText::Number(v as f64))
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<QText, E> {
                Ok(QText::Bool(v))
            }
            fn visit_unit<E: de::Error>(self) -> Result<QText, E> {
                Ok(QText::Other("nothing (null)"))
            }
            fn visit_none<E: de::Error>(self) -> Result<QText, E> {
                Ok(QText::Other("nothing (null)"))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<QText, A::Error> {
                while seq.next_element::<de::IgnoredAny>()?.is_some() {}
                Ok(QText::Other("an array"))
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<QText, A::Error> {
                while map
                    .next_entry::<de::IgnoredAny, de::IgnoredAny>()?
                    .is_some()
                {}
                Ok(QText::Other("a table"))
            }
        }
        deserializer.deserialize_any(QVisitor)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHeader {
    pub name: QText,
    pub description: Option<QText>,
}

/// The `[oil]` table: two catalogue points of the Walther law and the density law.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawOil {
    pub name: QText,
    pub viscosity_1: QText,
    pub temperature_1: QText,
    pub viscosity_2: QText,
    pub temperature_2: QText,
    pub density_15c: QText,
    pub density_expansion: Option<QText>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    pub youngs_modulus: QText,
    pub shear_modulus: Option<QText>,
    pub poisson_ratio: Option<QText>,
    pub density: QText,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShaft {
    pub label: Option<QText>,
    pub length: QText,
    pub outer_diameter: QText,
    pub inner_diameter: Option<QText>,
    pub stiffness_diameter: Option<QText>,
    pub material: QText,
    pub elements: QText,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDisk {
    pub name: QText,
    pub z: QText,
    pub mass: QText,
    pub polar_inertia: Option<QText>,
    pub transverse_inertia: Option<QText>,
    pub gyroscopic_factor: Option<QText>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRegion {
    pub name: QText,
    pub from: QText,
    pub to: QText,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRub {
    pub name: QText,
    pub z: QText,
    pub radial_clearance: QText,
    pub radius: QText,
    pub contact_stiffness: Option<QText>,
    pub friction_coefficient: Option<QText>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawProbe {
    pub name: QText,
    pub z: QText,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFloatingBush {
    pub name: QText,
    pub z: QText,
    pub journal_diameter: QText,
    pub inner_length: QText,
    pub inner_clearance_radial: Option<QText>,
    pub inner_clearance_diametral: Option<QText>,
    pub ring_outer_diameter: QText,
    pub outer_length: QText,
    pub outer_clearance_radial: Option<QText>,
    pub outer_clearance_diametral: Option<QText>,
    pub ring_mass: QText,
    pub ring_polar_inertia: QText,
    // Each film takes a viscosity or a temperature (with the file's [oil]), exactly one.
    pub inner_viscosity: Option<QText>,
    pub inner_temperature: Option<QText>,
    pub outer_viscosity: Option<QText>,
    pub outer_temperature: Option<QText>,
    pub ring_speed: Option<QText>,
    pub ring_speed_ratio: Option<QText>,
    pub seized: Option<QText>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPlainJournal {
    pub name: QText,
    pub z: QText,
    pub diameter: QText,
    pub length: QText,
    pub clearance_radial: Option<QText>,
    pub clearance_diametral: Option<QText>,
    pub viscosity: Option<QText>,
    pub temperature: Option<QText>,
}

/// The eight linear coefficients, each optional (missing = 0).
#[derive(Debug, Clone, Default)]
pub struct RawCoefficients {
    pub kxx: Option<QText>,
    pub kxy: Option<QText>,
    pub kyx: Option<QText>,
    pub kyy: Option<QText>,
    pub cxx: Option<QText>,
    pub cxy: Option<QText>,
    pub cyx: Option<QText>,
    pub cyy: Option<QText>,
}

impl RawCoefficients {
    pub fn any(&self) -> bool {
        [
            &self.kxx, &self.kxy, &self.kyx, &self.kyy, &self.cxx, &self.cxy, &self.cyx, &self.cyy,
        ]
        .iter()
        .any(|c| c.is_some())
    }
}

// serde's `flatten` cannot be combined with `deny_unknown_fields`, so the coefficient keys are
// spelled out in both structs below.
macro_rules! coefficient_struct {
    ($(#[$m:meta])* $name:ident { $($extra:ident : $ty:ty),* }) => {
        $(#[$m])*
        #[derive(Debug, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            $(pub $extra: $ty,)*
            pub kxx: Option<QText>,
            pub kxy: Option<QText>,
            pub kyx: Option<QText>,
            pub kyy: Option<QText>,
            pub cxx: Option<QText>,
            pub cxy: Option<QText>,
            pub cyx: Option<QText>,
            pub cyy: Option<QText>,
        }

        impl $name {
            pub fn coefficients(&self) -> RawCoefficients {
                RawCoefficients {
                    kxx: self.kxx.clone(),
                    kxy: self.kxy.clone(),
                    kyx: self.kyx.clone(),
                    kyy: self.kyy.clone(),
                    cxx: self.cxx.clone(),
                    cxy: self.cxy.clone(),
                    cyx: self.cyx.clone(),
                    cyy: self.cyy.clone(),
                }
            }
        }
    };
}

coefficient_struct!(
    /// Linear bearing: constant coefficients or a `table` of rows (kept as raw values so each row
    /// is deserialized with its own path).
    RawLinear { name: QText, z: QText, table: Option<Value> }
);
coefficient_struct!(
    /// One row of a linear bearing table.
    RawLinearRow { speed: QText }
);

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawUnbalance {
    pub z: QText,
    pub magnitude: QText,
    pub phase: Option<QText>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAlford {
    pub z: QText,
    pub k: QText,
    pub reference_speed: Option<QText>,
    pub exponent: Option<QText>,
    pub acts_on_static_offset: Option<QText>,
}
