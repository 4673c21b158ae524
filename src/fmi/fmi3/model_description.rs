//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table, units, log
//! categories and default experiment as the FMI 2.0 one (`super::super::model_description`).
//! What FMI 3.0 words differently: `instantiationToken` for the GUID, `Float64` variables and
//! `Float64Type` type definitions for FMI 2.0's `Real`, one element per variable type instead of
//! `ScalarVariable`, String start values as `<Start value=..>`, `<Output>` and `<InitialUnknown>`
//! naming value references instead of indices, and the Co-Simulation capability flags.

use super::value_reference;
use crate::fmi::model_description::{
    default_experiment, escape, fingerprint, header_attributes, is_initial_unknown, log_categories,
    prologue, real_attributes, type_attributes, unit_definitions, variable_head, MODEL_IDENTIFIER,
    MODEL_NAME,
};
use crate::fmi::variables::{BaseType, Causality, Quantity, Start, Variable, VARIABLES};
use std::fmt::Write as _;

/// Path of the committed copy, relative to the repository root.
pub const COMMITTED_PATH: &str = "modelDescription/fmi3/modelDescription.xml";

/// FMI 3.0 Co-Simulation has no input derivatives (inputs are held over a communication step):
/// the FMI 2.0 description's clause about them is left out.
const INPUT_DERIVATIVE_CLAUSE: &str =
    ", or extrapolated linearly with the first derivative given by fmi2SetRealInputDerivatives";

fn description(v: &Variable) -> String {
    v.description.replace(INPUT_DERIVATIVE_CLAUSE, "")
}

fn model_variable(out: &mut String, v: &Variable) {
    let element = super::type_name(v.base_type);
    variable_head(out, element, value_reference(v), v);
    let _ = write!(out, "\n      description=\"{}\"", escape(&description(v)));
    match (v.base_type, v.start) {
        (BaseType::Real, _) => {
            real_attributes(out, v);
            out.push_str("/>\n");
        }
        (BaseType::Boolean, Start::Boolean(b)) => {
            let _ = writeln!(out, " start=\"{b}\"/>");
        }
        (BaseType::String, Start::String(s)) => {
            let _ = writeln!(
                out,
                ">\n      <Start value=\"{}\"/>\n    </{element}>",
                escape(s)
            );
        }
        _ => out.push_str("/>\n"),
    }
}

fn render(token: &str) -> String {
    let mut x = String::new();
    prologue(&mut x);
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{MODEL_NAME}\"\n  \
         instantiationToken=\"{token}\"\n{}>",
        header_attributes()
    );
    // No event mode, no intermediate update, no early return: fmi3DoStep always completes the
    // communication step (or fails).
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    needsExecutionTool=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    \
         canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    \
         providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    \
         providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    \
         providesEvaluateDiscreteStates=\"false\"/>"
    );

    unit_definitions(&mut x);

    x.push_str("  <TypeDefinitions>\n");
    for q in Quantity::ALL {
        let _ = write!(x, "    <Float64Type name=\"{}\"", q.type_name());
        type_attributes(&mut x, q);
        x.push_str("/>\n");
    }
    x.push_str("  </TypeDefinitions>\n");

    log_categories(&mut x, crate::fmi::logging::fmi3_wording);
    default_experiment(&mut x);

    x.push_str("  <ModelVariables>\n");
    for v in VARIABLES {
        model_variable(&mut x, v);
    }
    x.push_str("  </ModelVariables>\n");

    // Outputs are rotor states: no direct feedthrough from the inputs (dependencies="").
    x.push_str("  <ModelStructure>\n");
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        let _ = writeln!(
            x,
            "    <Output valueReference=\"{}\" dependencies=\"\"/>",
            value_reference(v)
        );
    }
    for v in VARIABLES.iter().filter(|v| is_initial_unknown(v)) {
        let _ = writeln!(
            x,
            "    <InitialUnknown valueReference=\"{}\"/>",
            value_reference(v)
        );
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The instantiation token: the fingerprint of the description without the token.
pub fn instantiation_token() -> String {
    static TOKEN: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    TOKEN.get_or_init(|| fingerprint(&render(""))).clone()
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn model_description_xml() -> String {
    render(&instantiation_token())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_fmi3_model_description_is_up_to_date() {
        crate::fmi::model_description::assert_committed(COMMITTED_PATH, &model_description_xml());
    }

    #[test]
    fn token_differs_from_the_fmi2_guid_and_is_in_the_description() {
        assert_ne!(instantiation_token(), crate::fmi::model_description::guid());
        assert!(model_description_xml()
            .contains(&format!("instantiationToken=\"{}\"", instantiation_token())));
    }

    #[test]
    fn every_variable_once_outputs_and_initial_unknowns_as_in_fmi2() {
        let xml = model_description_xml();
        let count = |c: Causality| VARIABLES.iter().filter(|v| v.causality == c).count();
        let n_out = count(Causality::Output);
        let n_initial = VARIABLES.iter().filter(|v| is_initial_unknown(v)).count();
        assert_eq!(xml.matches("<Output ").count(), n_out);
        assert_eq!(xml.matches("<InitialUnknown ").count(), n_initial);
        assert_eq!(
            xml.matches(" valueReference=").count(),
            VARIABLES.len() + n_out + n_initial
        );
        assert!(!xml.contains("<Real") && !xml.contains("ScalarVariable"));
        assert!(
            !xml.contains("fmi2"),
            "FMI 2.0 names in the FMI 3.0 description"
        );
    }
}
