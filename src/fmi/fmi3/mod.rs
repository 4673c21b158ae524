//! FMI 3.0 Co-Simulation adapter over the same instance, variable table, variable access and
//! FMU states as FMI 2.0: only the C signatures, the status codes, the value references and the
//! model description differ.
//!
//! - `exports`: the `fmi3*` C functions (Model Exchange and Scheduled Execution refused);
//! - `model_description`: the FMI 3.0 modelDescription.xml and its instantiation token;
//! - `bindings`: C types generated from include/fmi3_turborotor.h.
//!
//! Value references: FMI 3.0 requires them unique over all variables, FMI 2.0 only per base type.
//! Float64 variables keep their FMI 2.0 value reference; Boolean and String variables are moved
//! up by `BOOLEAN_OFFSET` and `STRING_OFFSET`.

pub mod bindings;
pub mod exports;
pub mod model_description;

use super::error::FmuError;
use super::variables::{self, BaseType, Variable};

/// FMI 3.0 value reference of a Boolean variable = its FMI 2.0 value reference + this.
pub const BOOLEAN_OFFSET: u32 = 100_000;
/// FMI 3.0 value reference of a String variable = its FMI 2.0 value reference + this.
pub const STRING_OFFSET: u32 = 200_000;

fn offset(base_type: BaseType) -> u32 {
    match base_type {
        BaseType::Real => 0,
        BaseType::Boolean => BOOLEAN_OFFSET,
        BaseType::String => STRING_OFFSET,
    }
}

/// The FMI 3.0 value reference of a variable of the table.
pub fn value_reference(v: &Variable) -> u32 {
    v.value_reference + offset(v.base_type)
}

/// The FMI 3.0 name of a base type.
pub fn type_name(base_type: BaseType) -> &'static str {
    match base_type {
        BaseType::Real => "Float64",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    }
}

/// The table's (FMI 2.0) value references of FMI 3.0 value references of `base_type`; a value
/// reference that names no variable of that type is refused with the FMI 3.0 number.
pub fn table_references(base_type: BaseType, vrs: &[u32]) -> Result<Vec<u32>, FmuError> {
    let off = offset(base_type);
    vrs.iter()
        .map(|&vr| {
            vr.checked_sub(off)
                .filter(|&table_vr| variables::find(base_type, table_vr).is_some())
                .ok_or(FmuError::UnknownValueReference {
                    base_type,
                    value_reference: vr,
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::VARIABLES;
    use std::collections::HashSet;

    #[test]
    fn value_references_are_unique_over_all_variables_and_map_back() {
        let mut seen = HashSet::new();
        for v in VARIABLES {
            let vr = value_reference(v);
            assert!(seen.insert(vr), "{} reuses value reference {vr}", v.name);
            assert_eq!(
                table_references(v.base_type, &[vr]).unwrap(),
                [v.value_reference]
            );
        }
        let largest_real = VARIABLES
            .iter()
            .filter(|v| v.base_type == BaseType::Real)
            .map(|v| v.value_reference)
            .max()
            .unwrap();
        assert!(largest_real < BOOLEAN_OFFSET);
        let boolean = VARIABLES
            .iter()
            .find(|v| v.base_type == BaseType::Boolean)
            .unwrap();
        let e = table_references(BaseType::Boolean, &[boolean.value_reference]).unwrap_err();
        assert!(e.to_string().contains(&boolean.value_reference.to_string()));
    }
}
