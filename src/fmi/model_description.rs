//! `modelDescription.xml`, generated from the variable table (`variables.rs`), the log categories
//! and the capability flags. The GUID is a fingerprint of the rest of the description, so the
//! binary (which computes it with this same code) and the XML always agree.

use super::logging::LOG_CATEGORIES;
use super::variables::{
    BaseType, Causality, Initial, Quantity, Start, Variability, Variable, UNITS, VARIABLES,
};
use std::fmt::Write as _;

pub const MODEL_NAME: &str = "TurboRotor";
/// CoSimulation modelIdentifier: the shared library is binaries/linux64/TurboRotor.so.
pub const MODEL_IDENTIFIER: &str = "TurboRotor";
/// Fixed: a generated description must not depend on the time of the build.
pub const GENERATION_DATE: &str = "2026-12-13T00:00:00Z";
pub const DESCRIPTION: &str = "Rotor dynamics of an automotive turbocharger on two floating-bush \
    (full-floating ring) bearings: prescribed shaft speed and oil supply temperature in; probe \
    displacements, running peak-to-peak amplitudes, sub-synchronous whirl, film eccentricities \
    and thicknesses, transmitted forces and friction power out";

/// DefaultExperiment: (startTime, stopTime, tolerance, stepSize).
pub const DEFAULT_EXPERIMENT: (f64, f64, f64, f64) = (
    0.0,
    0.01,
    crate::transient::DEFAULT_RELATIVE_TOLERANCE,
    1e-4,
);

/// FNV-1a, 64 bit, from a given offset basis (content fingerprint, not cryptographic).
fn fnv1a64_from(basis: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(basis, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// FNV-1a, 64 bit, standard offset basis.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    fnv1a64_from(0xcbf2_9ce4_8422_2325, bytes)
}

pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// xs:double text that parses back to the same f64.
pub fn number(x: f64) -> String {
    format!("{x:?}")
}

pub(crate) fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Continuous => "continuous",
    }
}

/// `    <element name=.. valueReference=.. causality=.. variability=.. [initial=..]` (both
/// standards; `value_reference` is the standard's).
pub(crate) fn variable_head(out: &mut String, element: &str, value_reference: u32, v: &Variable) {
    let _ = write!(
        out,
        "    <{element} name=\"{}\" valueReference=\"{value_reference}\" causality=\"{}\" variability=\"{}\"",
        escape(v.name),
        causality_name(v.causality),
        variability_name(v.variability)
    );
    match v.initial {
        Initial::None => {}
        Initial::Exact => out.push_str(" initial=\"exact\""),
        Initial::Calculated => out.push_str(" initial=\"calculated\""),
    }
}

/// ` quantity=.. unit=.. [displayUnit=..]` of a type definition (both standards).
pub(crate) fn type_attributes(out: &mut String, q: Quantity) {
    let _ = write!(
        out,
        " quantity=\"{}\" unit=\"{}\"",
        q.quantity(),
        escape(q.unit())
    );
    if let Some(d) = q.display_unit() {
        let _ = write!(out, " displayUnit=\"{}\"", escape(d));
    }
}

/// ` declaredType=.. unit=.. [displayUnit=..] [min=..] [max=..] [start=..]` of a Real (FMI 2.0)
/// or Float64 (FMI 3.0) variable.
pub(crate) fn real_attributes(out: &mut String, v: &Variable) {
    let q: Quantity = v.quantity.expect("Real variables have a quantity");
    let _ = write!(
        out,
        " declaredType=\"{}\" unit=\"{}\"",
        q.type_name(),
        escape(q.unit())
    );
    if let Some(d) = q.display_unit() {
        let _ = write!(out, " displayUnit=\"{}\"", escape(d));
    }
    if let Some(min) = v.min {
        let _ = write!(out, " min=\"{}\"", number(min));
    }
    if let Some(max) = v.max {
        let _ = write!(out, " max=\"{}\"", number(max));
    }
    if let Start::Real(s) = v.start {
        let _ = write!(out, " start=\"{}\"", number(s));
    }
}

fn scalar_variable(out: &mut String, v: &Variable) {
    variable_head(out, "ScalarVariable", v.value_reference, v);
    let _ = writeln!(out, "\n        description=\"{}\">", escape(v.description));
    match v.base_type {
        BaseType::Real => {
            out.push_str("      <Real");
            real_attributes(out, v);
            out.push_str("/>\n");
        }
        BaseType::Boolean => match v.start {
            Start::Boolean(b) => {
                let _ = writeln!(out, "      <Boolean start=\"{b}\"/>");
            }
            _ => out.push_str("      <Boolean/>\n"),
        },
        BaseType::String => match v.start {
            Start::String(s) => {
                let _ = writeln!(out, "      <String start=\"{}\"/>", escape(s));
            }
            _ => out.push_str("      <String/>\n"),
        },
    }
    out.push_str("    </ScalarVariable>\n");
}

/// The XML declaration and the generated-file comment (both standards).
pub(crate) fn prologue(x: &mut String) {
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    // No "--" inside XML comments: the regeneration command is in the Rust test message.
    x.push_str("<!-- Generated from src/fmi/variables.rs by package-fmu (option write-model-description). Do not edit. -->\n");
}

/// The attributes of `<fmiModelDescription>` from description to variableNamingConvention, one
/// per line (both standards).
pub(crate) fn header_attributes() -> String {
    format!(
        "  description=\"{}\"\n  author=\"TurboRotor contributors\"\n  version=\"{}\"\n  \
         copyright=\"Copyright (c) 2026 TurboRotor contributors\"\n  license=\"{}\"\n  \
         generationTool=\"turborotor {}\"\n  generationDateAndTime=\"{GENERATION_DATE}\"\n  \
         variableNamingConvention=\"structured\"",
        escape(DESCRIPTION),
        env!("CARGO_PKG_VERSION"),
        escape(env!("CARGO_PKG_LICENSE")),
        env!("CARGO_PKG_VERSION"),
    )
}

/// `<UnitDefinitions>` (the same in FMI 2.0 and 3.0).
pub(crate) fn unit_definitions(x: &mut String) {
    x.push_str("  <UnitDefinitions>\n");
    for u in UNITS {
        let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", escape(u.name));
        for (attr, e) in [
            ("kg", u.kg),
            ("m", u.m),
            ("s", u.s),
            ("K", u.k),
            ("rad", u.rad),
        ] {
            if e != 0 {
                let _ = write!(x, " {attr}=\"{e}\"");
            }
        }
        x.push_str("/>\n");
        for (name, factor, offset) in u.display_units {
            let _ = write!(
                x,
                "      <DisplayUnit name=\"{}\" factor=\"{}\"",
                escape(name),
                number(*factor)
            );
            if *offset != 0.0 {
                let _ = write!(x, " offset=\"{}\"", number(*offset));
            }
            x.push_str("/>\n");
        }
        x.push_str("    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");
}

/// `<LogCategories>`; `describe` words a category's description for the standard.
pub(crate) fn log_categories(x: &mut String, describe: impl Fn(&str) -> String) {
    x.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(&describe(description))
        );
    }
    x.push_str("  </LogCategories>\n");
}

/// `<DefaultExperiment>` (the same in FMI 2.0 and 3.0).
pub(crate) fn default_experiment(x: &mut String) {
    let (start, stop, tolerance, step) = DEFAULT_EXPERIMENT;
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>",
        number(start),
        number(stop),
        number(tolerance),
        number(step)
    );
}

/// Outputs are rotor states: no direct feedthrough from the inputs (an empty dependency list).
/// FMI 2.0 section 3.2.2 and FMI 3.0 section 2.4.8 list the same initial unknowns: the
/// calculated outputs and every calculated parameter.
pub(crate) fn is_initial_unknown(v: &Variable) -> bool {
    matches!(
        v.causality,
        Causality::Output | Causality::CalculatedParameter
    ) && v.initial == Initial::Calculated
}

/// 128 bits of fingerprint of `text`, formatted as 8-4-4-4-12 hex digits (no braces: some
/// importers use the GUID as a directory name).
pub(crate) fn fingerprint(text: &str) -> String {
    let a = fnv1a64(text.as_bytes());
    let b = fnv1a64_from(0x6c62_272e_07bb_0142, text.as_bytes());
    format!(
        "{:08x}-{:04x}-{:04x}-{:04x}-{:012x}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn render(guid: &str) -> String {
    let mut x = String::new();
    prologue(&mut x);
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{MODEL_NAME}\"\n  guid=\"{guid}\"\n{}\n  \
         numberOfEventIndicators=\"0\">",
        header_attributes()
    );
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"true\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    \
         canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    \
         providesDirectionalDerivative=\"false\"/>"
    );

    unit_definitions(&mut x);

    x.push_str("  <TypeDefinitions>\n");
    for q in Quantity::ALL {
        let _ = write!(
            x,
            "    <SimpleType name=\"{}\">\n      <Real",
            q.type_name()
        );
        type_attributes(&mut x, q);
        x.push_str("/>\n    </SimpleType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");

    log_categories(&mut x, |d| d.to_string());
    default_experiment(&mut x);

    x.push_str("  <ModelVariables>\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        let _ = writeln!(x, "    <!-- {} -->", i + 1);
        scalar_variable(&mut x, v);
    }
    x.push_str("  </ModelVariables>\n");

    // Outputs are rotor states: no direct feedthrough from the input (dependencies="").
    x.push_str("  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    for i in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{i}\" dependencies=\"\"/>");
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        if is_initial_unknown(v) {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", i + 1);
        }
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The GUID: the fingerprint of the description without the GUID.
pub fn guid() -> String {
    fingerprint(&render(""))
}

/// The complete modelDescription.xml.
pub fn model_description_xml() -> String {
    render(&guid())
}

/// Path of the committed copy, relative to the repository root.
pub const COMMITTED_PATH: &str = "modelDescription/modelDescription.xml";

/// Fails when the committed file at `relative` (to the repository root) is not `generated`.
#[cfg(test)]
pub(crate) fn assert_committed(relative: &str, generated: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{relative} differs from the text generated from src/fmi/variables.rs; regenerate it \
         with `cargo run --features packager --bin package-fmu -- --write-model-description` and commit it"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_model_description_is_up_to_date() {
        assert_committed(COMMITTED_PATH, &model_description_xml());
    }

    #[test]
    fn guid_is_stable_and_depends_on_the_content() {
        assert_eq!(guid(), guid());
        assert_eq!(guid().len(), 36);
        assert_ne!(
            fnv1a64(render("").as_bytes()),
            fnv1a64(render("x").as_bytes())
        );
        assert!(model_description_xml().contains(&format!("guid=\"{}\"", guid())));
    }

    #[test]
    fn outputs_and_initial_unknowns_list_every_output_once() {
        let xml = model_description_xml();
        let count = |c: Causality| VARIABLES.iter().filter(|v| v.causality == c).count();
        let (n_out, n_calc) = (
            count(Causality::Output),
            count(Causality::CalculatedParameter),
        );
        assert!(n_calc > 0);
        assert_eq!(xml.matches("dependencies=\"\"").count(), n_out);
        // Outputs once in <Outputs>; outputs and calculated parameters once in <InitialUnknowns>.
        assert_eq!(xml.matches("<Unknown index=").count(), 2 * n_out + n_calc);
        assert_eq!(xml.matches("<ScalarVariable ").count(), VARIABLES.len());
    }

    #[test]
    fn xml_escaping() {
        assert_eq!(
            escape("a<b & \"c\">'"),
            "a&lt;b &amp; &quot;c&quot;&gt;&apos;"
        );
    }
}
