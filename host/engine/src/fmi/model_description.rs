//! Parser for FMI 2.0 and FMI 3.0 `modelDescription.xml` (the parts a co-simulation host needs).
//!
//! The entry point is [`ModelDescription::parse`]. It reads the root attributes (version, name,
//! guid / instantiationToken), the `CoSimulation` element (model identifier, capability flags),
//! unit and type definitions, and every model variable with causality, variability, type, unit
//! (own or through `declaredType`) and start value.

use std::collections::HashMap;

use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};

/// Why a model description is rejected.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ModelDescriptionError {
    /// Not well-formed XML.
    #[error("invalid XML: {0}")]
    Xml(String),
    /// Root element is not `fmiModelDescription`.
    #[error("root element is <{0}>, expected <fmiModelDescription>")]
    Root(String),
    /// An attribute the host needs is missing.
    #[error("<{element}> has no {attribute} attribute")]
    MissingAttribute {
        /// Element name.
        element: String,
        /// Attribute name.
        attribute: &'static str,
    },
    /// An attribute has a value the host cannot use.
    #[error("<{element}> {attribute}=\"{value}\" is not valid")]
    BadAttribute {
        /// Element name.
        element: String,
        /// Attribute name.
        attribute: &'static str,
        /// The value found.
        value: String,
    },
    /// The modelIdentifier is not a C identifier (it names the binary, so it may not be a path).
    #[error(
        "<CoSimulation> modelIdentifier=\"{0}\" is not a C identifier (letters, digits and '_', \
         not starting with a digit, as FMI requires): it names the binary \
         binaries/<platform>/<modelIdentifier> and may not be a path"
    )]
    ModelIdentifier(String),
    /// The fmiVersion is neither 2.0 nor 3.x.
    #[error("fmiVersion \"{0}\" is not supported (2.0 or 3.0 expected)")]
    Version(String),
    /// Two variables share a value reference where the standard does not allow it.
    #[error("variables '{first}' and '{second}' have the same valueReference {reference}: {rule}")]
    DuplicateValueReference {
        /// The shared value reference.
        reference: u32,
        /// The variable declared first.
        first: String,
        /// The variable declared later.
        second: String,
        /// The rule broken (FMI 3 uniqueness, or which FMI 2 alias rule).
        rule: &'static str,
    },
    /// No `<CoSimulation>` element: the FMU cannot be co-simulated.
    #[error("the FMU does not support co-simulation (no <CoSimulation> element)")]
    NoCoSimulation,
}

/// FMI major version.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2,
    /// FMI 3.x.
    V3,
}

impl FmiVersion {
    /// "2.0" or "3.0".
    pub fn as_str(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }
}

/// Variable causality (FMI 3 names; FMI 2 uses the same words).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Independent parameter.
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Input.
    Input,
    /// Output.
    Output,
    /// Local (not visible to connections).
    Local,
    /// Independent variable (time).
    Independent,
    /// FMI 3 structural parameter.
    StructuralParameter,
}

/// Variable variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// May change at communication points.
    Tunable,
    /// Changes only at events.
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// Value type of a variable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ValueType {
    /// FMI 2 `Real` or FMI 3 `Float64`.
    Float64,
    /// Any other type (FMI element name, e.g. `Integer`, `Float32`, `Boolean`, `String`).
    Other(String),
}

/// One model variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Variable name.
    pub name: String,
    /// Value reference.
    pub value_reference: u32,
    /// Causality (default local).
    pub causality: Causality,
    /// Variability (default continuous).
    pub variability: Variability,
    /// Value type.
    pub value_type: ValueType,
    /// Unit, own or from the declared type.
    pub unit: Option<String>,
    /// Start value as written.
    pub start: Option<String>,
    /// Description.
    pub description: Option<String>,
    declared_type: Option<String>,
}

/// The `<CoSimulation>` element.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CoSimulation {
    /// File name of the binary without extension.
    pub model_identifier: String,
    /// `canGetAndSetFMUstate` (FMI 2) / `canGetAndSetFMUState` (FMI 3).
    pub can_get_and_set_state: bool,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_step: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    pub only_once_per_process: bool,
}

/// A parsed model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// FMI version.
    pub version: FmiVersion,
    /// `modelName`.
    pub model_name: String,
    /// FMI 2 `guid` or FMI 3 `instantiationToken`.
    pub token: String,
    /// Co-simulation interface.
    pub co_simulation: CoSimulation,
    /// Unit names declared in `<UnitDefinitions>`.
    pub units: Vec<String>,
    /// All model variables in document order.
    pub variables: Vec<Variable>,
}

impl ModelDescription {
    /// Looks a variable up by name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The other variables sharing `name`'s value reference and base type (FMI 2 aliases), in
    /// document order; empty for FMI 3, where every variable has its own value reference. Only
    /// the parser's tests ask (the coupling refuses aliased ports through the value references).
    #[cfg(test)]
    pub(crate) fn aliases_of(&self, name: &str) -> Vec<&str> {
        let Some(variable) = self.variable(name) else {
            return Vec::new();
        };
        let base = base_type(&variable.value_type);
        self.variables
            .iter()
            .filter(|v| {
                v.name != name
                    && v.value_reference == variable.value_reference
                    && base_type(&v.value_type) == base
            })
            .map(|v| v.name.as_str())
            .collect()
    }

    /// Parses the text of a `modelDescription.xml`.
    ///
    /// # Errors
    /// [`ModelDescriptionError`] naming the element or attribute at fault.
    pub fn parse(xml: &str) -> Result<Self, ModelDescriptionError> {
        Parser::default().run(xml)
    }
}

fn attributes(e: &BytesStart<'_>) -> Result<HashMap<String, String>, ModelDescriptionError> {
    let mut map = HashMap::new();
    for attribute in e.attributes() {
        let attribute = attribute.map_err(|err| ModelDescriptionError::Xml(err.to_string()))?;
        let key = AsRef::<str>::as_ref(&attribute.key).to_string();
        let value = attribute
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| ModelDescriptionError::Xml(err.to_string()))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

fn required(
    attrs: &HashMap<String, String>,
    element: &str,
    attribute: &'static str,
) -> Result<String, ModelDescriptionError> {
    attrs
        .get(attribute)
        .cloned()
        .ok_or_else(|| ModelDescriptionError::MissingAttribute {
            element: element.to_string(),
            attribute,
        })
}

fn flag(attrs: &HashMap<String, String>, names: &[&str]) -> bool {
    names
        .iter()
        .any(|n| attrs.get(*n).is_some_and(|v| v == "true"))
}

fn causality_of(element: &str, value: Option<&String>) -> Result<Causality, ModelDescriptionError> {
    Ok(match value.map(String::as_str) {
        None | Some("local") => Causality::Local,
        Some("parameter") => Causality::Parameter,
        Some("calculatedParameter") => Causality::CalculatedParameter,
        Some("input") => Causality::Input,
        Some("output") => Causality::Output,
        Some("independent") => Causality::Independent,
        Some("structuralParameter") => Causality::StructuralParameter,
        Some(other) => {
            return Err(ModelDescriptionError::BadAttribute {
                element: element.to_string(),
                attribute: "causality",
                value: other.to_string(),
            });
        }
    })
}

fn variability_of(
    element: &str,
    value: Option<&String>,
) -> Result<Variability, ModelDescriptionError> {
    Ok(match value.map(String::as_str) {
        None | Some("continuous") => Variability::Continuous,
        Some("constant") => Variability::Constant,
        Some("fixed") => Variability::Fixed,
        Some("tunable") => Variability::Tunable,
        Some("discrete") => Variability::Discrete,
        Some(other) => {
            return Err(ModelDescriptionError::BadAttribute {
                element: element.to_string(),
                attribute: "variability",
                value: other.to_string(),
            });
        }
    })
}

/// FMI 3 variable element names.
const FMI3_TYPES: &[&str] = &[
    "Float64",
    "Float32",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];
/// FMI 2 type elements inside `<ScalarVariable>`.
const FMI2_TYPES: &[&str] = &["Real", "Integer", "Boolean", "String", "Enumeration"];

/// FMI 2 base types for aliasing: Integer and Enumeration share one (FMI 2 standard); FMI 3
/// has no aliasing through value references, so its types never matter here.
fn base_type(value_type: &ValueType) -> &str {
    match value_type {
        ValueType::Float64 => "Real",
        ValueType::Other(name) if name == "Enumeration" => "Integer",
        ValueType::Other(name) => name,
    }
}

/// A C identifier: `[A-Za-z_][A-Za-z0-9_]*` (FMI 2.0 and 3.0: the modelIdentifier is "a valid
/// C identifier" and the file name of the binary without extension).
fn is_c_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `3.<minor>`, optionally `.<patch>` and a `-<pre-release>` tag such as `3.0-beta.1` (FMI 3.0:
/// "3.0", future minor revisions "3.1", "3.2", development versions "3.0-alpha.2").
fn is_fmi3_version(text: &str) -> bool {
    let (release, pre_release) = match text.split_once('-') {
        Some((release, tag)) => (release, Some(tag)),
        None => (text, None),
    };
    let numbers: Vec<&str> = release.split('.').collect();
    let number = |n: &&str| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit());
    numbers.first() == Some(&"3")
        && (2..=3).contains(&numbers.len())
        && numbers.iter().all(number)
        && pre_release.is_none_or(|tag| {
            !tag.is_empty()
                && tag
                    .split('.')
                    .all(|part| !part.is_empty() && part.bytes().all(|b| b.is_ascii_alphanumeric()))
        })
}

/// Whether two start values (as written) are the same value: numerically when both are numbers.
fn same_value(a: Option<&str>, b: &str) -> bool {
    let Some(a) = a else { return true };
    match (a.trim().parse::<f64>(), b.trim().parse::<f64>()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// Checks that value references are used as the standard allows: FMI 3 gives every variable
/// its own (aliases are `<Alias>` children); FMI 2 lets variables of one base type share one
/// only as aliases of one value, so their start values may not differ and at most one of them
/// may be set by the importer (input or parameter).
fn check_value_references(
    version: FmiVersion,
    variables: &[Variable],
) -> Result<(), ModelDescriptionError> {
    let mut first_of: HashMap<(u32, &str), usize> = HashMap::new();
    // Per alias set (keyed by its first member): the first member with a start, the settable one.
    let mut with_start: HashMap<usize, usize> = HashMap::new();
    let mut settable: HashMap<usize, usize> = HashMap::new();
    for (index, variable) in variables.iter().enumerate() {
        let base = match version {
            FmiVersion::V3 => "",
            FmiVersion::V2 => base_type(&variable.value_type),
        };
        let first = *first_of
            .entry((variable.value_reference, base))
            .or_insert(index);
        let collision = |other: usize, rule| ModelDescriptionError::DuplicateValueReference {
            reference: variable.value_reference,
            first: variables[other].name.clone(),
            second: variable.name.clone(),
            rule,
        };
        if version == FmiVersion::V3 {
            if first != index {
                return Err(collision(
                    first,
                    "FMI 3 requires a unique valueReference for every variable (aliases are \
                     <Alias> elements of one variable)",
                ));
            }
            continue;
        }
        if let Some(start) = &variable.start {
            match with_start.get(&first) {
                Some(&other) if !same_value(variables[other].start.as_deref(), start) => {
                    return Err(collision(
                        other,
                        "FMI 2 aliases (same base type and valueReference) are one value, but \
                         their start values differ",
                    ));
                }
                Some(_) => {}
                None => {
                    with_start.insert(first, index);
                }
            }
        }
        let is_settable = matches!(variable.causality, Causality::Input | Causality::Parameter);
        if is_settable {
            if let Some(&other) = settable.get(&first) {
                return Err(collision(
                    other,
                    "FMI 2 aliases (same base type and valueReference) may contain only one \
                     input or parameter",
                ));
            }
            settable.insert(first, index);
        }
    }
    Ok(())
}

#[derive(Default)]
struct Parser {
    version: Option<FmiVersion>,
    model_name: String,
    token: String,
    co_simulation: Option<CoSimulation>,
    units: Vec<String>,
    /// declaredType name → unit.
    type_units: HashMap<String, String>,
    variables: Vec<Variable>,
    /// Element names from the root down to the current element.
    stack: Vec<String>,
    /// FMI 2 `<ScalarVariable>` being read.
    pending: Option<Variable>,
    /// FMI 2 `<SimpleType>` being read.
    simple_type: Option<String>,
}

impl Parser {
    fn run(mut self, xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        let mut reader = quick_xml::Reader::from_str(xml);
        reader.config_mut().trim_text(true);
        loop {
            let event = reader
                .read_event()
                .map_err(|e| ModelDescriptionError::Xml(e.to_string()))?;
            match event {
                Event::Start(e) => {
                    self.element(&e)?;
                    self.stack
                        .push(AsRef::<str>::as_ref(&e.local_name()).to_string());
                }
                Event::Empty(e) => {
                    self.element(&e)?;
                    let name = AsRef::<str>::as_ref(&e.local_name()).to_string();
                    self.stack.push(name.clone());
                    self.end(&name);
                    self.stack.pop();
                }
                Event::End(e) => {
                    let name = AsRef::<str>::as_ref(&e.local_name()).to_string();
                    self.end(&name);
                    self.stack.pop();
                }
                Event::Eof => break,
                _ => {}
            }
        }
        let version = self
            .version
            .ok_or_else(|| ModelDescriptionError::Root("(none)".to_string()))?;
        let co_simulation = self
            .co_simulation
            .ok_or(ModelDescriptionError::NoCoSimulation)?;
        let mut variables = self.variables;
        check_value_references(version, &variables)?;
        for variable in &mut variables {
            if variable.unit.is_none()
                && let Some(declared) = &variable.declared_type
            {
                variable.unit = self.type_units.get(declared).cloned();
            }
        }
        Ok(ModelDescription {
            version,
            model_name: self.model_name,
            token: self.token,
            co_simulation,
            units: self.units,
            variables,
        })
    }

    fn parent(&self) -> Option<&str> {
        self.stack.last().map(String::as_str)
    }

    fn element(&mut self, e: &BytesStart<'_>) -> Result<(), ModelDescriptionError> {
        let name = AsRef::<str>::as_ref(&e.local_name()).to_string();
        let attrs = attributes(e)?;
        if self.stack.is_empty() {
            return self.root(&name, &attrs);
        }
        match (self.parent(), name.as_str()) {
            (Some("fmiModelDescription"), "CoSimulation") => {
                let model_identifier = required(&attrs, &name, "modelIdentifier")?;
                if !is_c_identifier(&model_identifier) {
                    return Err(ModelDescriptionError::ModelIdentifier(model_identifier));
                }
                self.co_simulation = Some(CoSimulation {
                    model_identifier,
                    can_get_and_set_state: flag(
                        &attrs,
                        &["canGetAndSetFMUstate", "canGetAndSetFMUState"],
                    ),
                    can_handle_variable_step: flag(
                        &attrs,
                        &["canHandleVariableCommunicationStepSize"],
                    ),
                    only_once_per_process: flag(&attrs, &["canBeInstantiatedOnlyOncePerProcess"]),
                });
            }
            (Some("UnitDefinitions"), "Unit") => self.units.push(required(&attrs, &name, "name")?),
            // FMI 2: <SimpleType name="..."><Real unit="..."/></SimpleType>
            (Some("TypeDefinitions"), "SimpleType") => {
                self.simple_type = Some(required(&attrs, &name, "name")?);
            }
            (Some("SimpleType"), _) => {
                if let (Some(type_name), Some(unit)) = (&self.simple_type, attrs.get("unit")) {
                    self.type_units.insert(type_name.clone(), unit.clone());
                }
            }
            // FMI 3: <Float64Type name="..." unit="..."/>
            (Some("TypeDefinitions"), _) => {
                if let (Some(type_name), Some(unit)) = (attrs.get("name"), attrs.get("unit")) {
                    self.type_units.insert(type_name.clone(), unit.clone());
                }
            }
            (Some("ModelVariables"), "ScalarVariable") if self.version == Some(FmiVersion::V2) => {
                let mut variable = self.variable_header(&name, &attrs)?;
                variable.value_type = ValueType::Other(String::new());
                self.pending = Some(variable);
            }
            (Some("ScalarVariable"), type_name) if FMI2_TYPES.contains(&type_name) => {
                if let Some(variable) = &mut self.pending {
                    variable.value_type = if type_name == "Real" {
                        ValueType::Float64
                    } else {
                        ValueType::Other(type_name.to_string())
                    };
                    variable.unit = attrs.get("unit").cloned();
                    variable.start = attrs.get("start").cloned();
                    variable.declared_type = attrs.get("declaredType").cloned();
                }
            }
            (Some("ModelVariables"), type_name)
                if self.version == Some(FmiVersion::V3) && FMI3_TYPES.contains(&type_name) =>
            {
                let mut variable = self.variable_header(&name, &attrs)?;
                variable.value_type = if type_name == "Float64" {
                    ValueType::Float64
                } else {
                    ValueType::Other(type_name.to_string())
                };
                variable.unit = attrs.get("unit").cloned();
                variable.start = attrs.get("start").cloned();
                variable.declared_type = attrs.get("declaredType").cloned();
                self.variables.push(variable);
            }
            // FMI 3: a String variable's start is a child, <String ...><Start value="..."/>.
            (Some("String"), "Start") if self.version == Some(FmiVersion::V3) => {
                if let Some(variable) = self.variables.last_mut()
                    && variable.start.is_none()
                {
                    variable.start = attrs.get("value").cloned();
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn end(&mut self, name: &str) {
        match name {
            "ScalarVariable" => {
                if let Some(variable) = self.pending.take() {
                    self.variables.push(variable);
                }
            }
            "SimpleType" => self.simple_type = None,
            _ => {}
        }
    }

    fn root(
        &mut self,
        name: &str,
        attrs: &HashMap<String, String>,
    ) -> Result<(), ModelDescriptionError> {
        if name != "fmiModelDescription" {
            return Err(ModelDescriptionError::Root(name.to_string()));
        }
        let version = required(attrs, name, "fmiVersion")?;
        self.version = Some(if version == "2.0" {
            FmiVersion::V2
        } else if is_fmi3_version(&version) {
            FmiVersion::V3
        } else {
            return Err(ModelDescriptionError::Version(version));
        });
        self.model_name = required(attrs, name, "modelName")?;
        self.token = match self.version {
            Some(FmiVersion::V2) => required(attrs, name, "guid")?,
            _ => required(attrs, name, "instantiationToken")?,
        };
        Ok(())
    }

    fn variable_header(
        &self,
        element: &str,
        attrs: &HashMap<String, String>,
    ) -> Result<Variable, ModelDescriptionError> {
        let name = required(attrs, element, "name")?;
        let reference = required(attrs, element, "valueReference")?;
        let value_reference =
            reference
                .parse::<u32>()
                .map_err(|_| ModelDescriptionError::BadAttribute {
                    element: format!("{element} name=\"{name}\""),
                    attribute: "valueReference",
                    value: reference.clone(),
                })?;
        Ok(Variable {
            causality: causality_of(element, attrs.get("causality"))?,
            variability: variability_of(element, attrs.get("variability"))?,
            name,
            value_reference,
            value_type: ValueType::Other(String::new()),
            unit: None,
            start: None,
            description: attrs.get("description").cloned(),
            declared_type: None,
        })
    }
}
