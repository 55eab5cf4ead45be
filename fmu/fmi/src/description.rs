//! `modelDescription.xml` for FMI 2.0 and FMI 3.0, generated from a [`Model`]'s tables.
//!
//! Entry points: [`fmi2_xml`] and [`fmi3_xml`]. Both list `time` (value reference 0) first, then
//! the table in its order; outputs get `dependencies` from [`Variable::dependencies`] (empty =
//! no direct feedthrough); `InitialUnknowns` hold exactly the calculated outputs and calculated
//! parameters, as `fmpy validate` expects. Capability flags are fixed by what the glue
//! implements: state get/set and serialisation true, variable communication step true,
//! `canBeInstantiatedOnlyOncePerProcess` false, no event mode, no directional derivatives.

use std::fmt::Write as _;

use crate::model::Model;
use crate::status::LOG_CATEGORIES;
use crate::token::token;
use crate::variable::{Causality, Initial, Start, Variable, VariableType};

const GENERATION_TOOL: &str = concat!("contactline fmi-export ", env!("CARGO_PKG_VERSION"));

/// Escape text for an XML attribute value.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest text that parses back to the same `f64`, in a form `xs:double` accepts.
pub fn format_f64(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || (1e-5..1e15).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

fn start_text(start: &Start) -> String {
    match start {
        Start::Float64(v) => format_f64(*v),
        Start::Int32(v) => v.to_string(),
        Start::Boolean(v) => v.to_string(),
        Start::String(v) => escape(v),
    }
}

fn common_attributes(variable: &Variable) -> String {
    let mut text = format!(
        " name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(variable.name),
        variable.value_reference,
        escape(variable.description),
        variable.causality.as_str(),
        variable.variability.as_str()
    );
    if let Some(initial) = variable.initial() {
        let _ = write!(text, " initial=\"{}\"", initial.as_str());
    }
    text
}

fn type_attributes(variable: &Variable) -> String {
    let mut text = String::new();
    if let Some(unit) = variable.unit {
        let _ = write!(text, " unit=\"{}\"", escape(unit));
    }
    if let Some(display_unit) = variable.display_unit {
        let _ = write!(text, " displayUnit=\"{}\"", escape(display_unit));
    }
    let bound = |b: f64| match variable.ty {
        VariableType::Int32 => format!("{}", b as i64),
        _ => format_f64(b),
    };
    if let Some(min) = variable.min {
        let _ = write!(text, " min=\"{}\"", bound(min));
    }
    if let Some(max) = variable.max {
        let _ = write!(text, " max=\"{}\"", bound(max));
    }
    text
}

fn unit_definitions<M: Model>() -> String {
    if M::UNITS.is_empty() {
        return String::new();
    }
    let mut text = String::from("  <UnitDefinitions>\n");
    for unit in M::UNITS {
        let mut base = String::new();
        for (name, exponent) in [
            ("kg", unit.kg),
            ("m", unit.m),
            ("s", unit.s),
            ("rad", unit.rad),
        ] {
            if exponent != 0 {
                let _ = write!(base, " {name}=\"{exponent}\"");
            }
        }
        let _ = write!(
            text,
            "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n",
            escape(unit.name)
        );
        for display in unit.display_units {
            let _ = writeln!(
                text,
                "      <DisplayUnit name=\"{}\" factor=\"{}\" offset=\"{}\"/>",
                escape(display.name),
                format_f64(display.factor),
                format_f64(display.offset)
            );
        }
        text.push_str("    </Unit>\n");
    }
    text.push_str("  </UnitDefinitions>\n");
    text
}

fn log_categories() -> String {
    let mut text = String::from("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(
            text,
            "    <Category name=\"{name}\" description=\"{description}\"/>"
        );
    }
    text.push_str("  </LogCategories>\n");
    text
}

fn default_experiment<M: Model>() -> String {
    let e = M::DEFAULT_EXPERIMENT;
    format!(
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n",
        format_f64(e.start_time),
        format_f64(e.stop_time),
        format_f64(e.step_size)
    )
}

fn is_initial_unknown(variable: &Variable) -> bool {
    variable.causality == Causality::CalculatedParameter
        || (variable.causality == Causality::Output
            && variable.initial() == Some(Initial::Calculated))
}

/// The FMI 2.0 model description.
pub fn fmi2_xml<M: Model>() -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        xml,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  guid=\"{token}\"\n  \
         description=\"{description}\"\n  generationTool=\"{GENERATION_TOOL}\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">\n",
        id = M::MODEL_IDENTIFIER,
        token = token(M::MODEL_IDENTIFIER, M::VARIABLES),
        description = escape(M::DESCRIPTION),
    );
    let _ = write!(
        xml,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>\n",
        M::MODEL_IDENTIFIER
    );
    xml.push_str(&unit_definitions::<M>());
    xml.push_str(&log_categories());
    xml.push_str(&default_experiment::<M>());
    xml.push_str("  <ModelVariables>\n");
    xml.push_str(
        "    <!-- index 1 -->\n    <ScalarVariable name=\"time\" valueReference=\"0\" \
         description=\"simulation time\" causality=\"independent\" variability=\"continuous\">\n      \
         <Real/>\n    </ScalarVariable>\n",
    );
    for (row, variable) in M::VARIABLES.iter().enumerate() {
        let element = match variable.ty {
            VariableType::Float64 => "Real",
            VariableType::Int32 => "Integer",
            VariableType::Boolean => "Boolean",
            VariableType::String => "String",
        };
        let start = variable
            .start
            .as_ref()
            .map_or(String::new(), |s| format!(" start=\"{}\"", start_text(s)));
        let _ = write!(
            xml,
            "    <!-- index {} -->\n    <ScalarVariable{}>\n      <{element}{}{start}/>\n    </ScalarVariable>\n",
            row + 2,
            common_attributes(variable),
            type_attributes(variable)
        );
    }
    xml.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let index_of = |vr: u32| {
        M::VARIABLES
            .iter()
            .position(|v| v.value_reference == vr)
            .map_or(0, |row| row + 2)
    };
    let outputs: Vec<_> = M::VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        xml.push_str("    <Outputs>\n");
        for (row, variable) in &outputs {
            let dependencies: Vec<String> = variable
                .dependencies
                .iter()
                .map(|&vr| index_of(vr).to_string())
                .collect();
            let _ = writeln!(
                xml,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                row + 2,
                dependencies.join(" ")
            );
        }
        xml.push_str("    </Outputs>\n");
    }
    let initial: Vec<_> = M::VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| is_initial_unknown(v))
        .collect();
    if !initial.is_empty() {
        xml.push_str("    <InitialUnknowns>\n");
        for (row, _) in &initial {
            let _ = writeln!(xml, "      <Unknown index=\"{}\"/>", row + 2);
        }
        xml.push_str("    </InitialUnknowns>\n");
    }
    xml.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    xml
}

/// The FMI 3.0 model description.
pub fn fmi3_xml<M: Model>() -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        xml,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{id}\"\n  instantiationToken=\"{token}\"\n  \
         description=\"{description}\"\n  generationTool=\"{GENERATION_TOOL}\"\n  \
         variableNamingConvention=\"structured\">\n",
        id = M::MODEL_IDENTIFIER,
        token = token(M::MODEL_IDENTIFIER, M::VARIABLES),
        description = escape(M::DESCRIPTION),
    );
    let _ = write!(
        xml,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    \
         canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    \
         providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    \
         providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    \
         providesEvaluateDiscreteStates=\"false\"/>\n",
        M::MODEL_IDENTIFIER
    );
    xml.push_str(&unit_definitions::<M>());
    xml.push_str(&log_categories());
    xml.push_str(&default_experiment::<M>());
    xml.push_str("  <ModelVariables>\n");
    xml.push_str(
        "    <Float64 name=\"time\" valueReference=\"0\" description=\"simulation time\" \
         causality=\"independent\" variability=\"continuous\"/>\n",
    );
    for variable in M::VARIABLES {
        let element = match variable.ty {
            VariableType::Float64 => "Float64",
            VariableType::Int32 => "Int32",
            VariableType::Boolean => "Boolean",
            VariableType::String => "String",
        };
        let attributes = format!(
            "{}{}",
            common_attributes(variable),
            type_attributes(variable)
        );
        match (&variable.start, variable.ty) {
            (Some(start), VariableType::String) => {
                let _ = write!(
                    xml,
                    "    <String{attributes}>\n      <Start value=\"{}\"/>\n    </String>\n",
                    start_text(start)
                );
            }
            (Some(start), _) => {
                let _ = writeln!(
                    xml,
                    "    <{element}{attributes} start=\"{}\"/>",
                    start_text(start)
                );
            }
            (None, _) => {
                let _ = writeln!(xml, "    <{element}{attributes}/>");
            }
        }
    }
    xml.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for variable in M::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        let dependencies: Vec<String> = variable.dependencies.iter().map(u32::to_string).collect();
        let _ = writeln!(
            xml,
            "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
            variable.value_reference,
            dependencies.join(" ")
        );
    }
    for variable in M::VARIABLES.iter().filter(|v| is_initial_unknown(v)) {
        let _ = writeln!(
            xml,
            "    <InitialUnknown valueReference=\"{}\"/>",
            variable.value_reference
        );
    }
    xml.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    xml
}

/// Body of the exported `fmi_export_model_description` (snprintf contract).
///
/// # Safety
/// `buffer` must be NULL or point to `size` writable bytes.
pub unsafe fn write_c<M: Model>(
    fmi_version: u32,
    buffer: *mut std::ffi::c_char,
    size: usize,
) -> usize {
    let result = std::panic::catch_unwind(|| match fmi_version {
        2 => Some(fmi2_xml::<M>()),
        3 => Some(fmi3_xml::<M>()),
        _ => None,
    });
    let Ok(Some(xml)) = result else {
        return 0;
    };
    if !buffer.is_null() && size > 0 {
        let copied = xml.len().min(size - 1);
        // SAFETY: the caller provides `size` writable bytes; we write `copied + 1 <= size`.
        unsafe {
            std::ptr::copy_nonoverlapping(xml.as_ptr(), buffer as *mut u8, copied);
            *buffer.add(copied) = 0;
        }
    }
    xml.len()
}

#[cfg(test)]
mod tests;
