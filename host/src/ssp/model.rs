//! The parts of an SSP 1.0 system structure this host reads and writes, parsed from
//! `SystemStructure.ssd` and its `.ssv` parameter sets with the rules of the standard that the
//! host relies on checked (our own checks, not a copy of the schema): required elements and
//! attributes, SSP version 1.0, connector kinds and types, unique names, every connection's
//! endpoints existing and pointing the right way, parameter values of their declared type.

use contactline_engine::fmi::Value;

use super::xml::Element;
use super::{NS_OSP, NS_SSC, NS_SSD, NS_SSV, OSP_ANNOTATION, RUN_ANNOTATION, SspError};

/// Connector kind (SSP 1.0 `ssd:Connector/@kind`: these five).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    /// Input.
    Input,
    /// Output.
    Output,
    /// Parameter.
    Parameter,
    /// Calculated parameter.
    CalculatedParameter,
    /// Input and output.
    Inout,
}

impl ConnectorKind {
    /// The attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
        }
    }

    fn parse(text: &str) -> Option<Self> {
        [
            ConnectorKind::Input,
            ConnectorKind::Output,
            ConnectorKind::Parameter,
            ConnectorKind::CalculatedParameter,
            ConnectorKind::Inout,
        ]
        .into_iter()
        .find(|k| k.as_str() == text)
    }
}

/// Connector or parameter type (the `ssc:` type elements; SSP 1.0 also has Enumeration and
/// Binary, which this host does not run).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TypeKind {
    /// `Real` (FMI 2 Real, FMI 3 Float64).
    Real,
    /// `Integer`.
    Integer,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
    /// `Enumeration`.
    Enumeration,
    /// `Binary`.
    Binary,
}

impl TypeKind {
    /// The element name.
    pub fn as_str(self) -> &'static str {
        match self {
            TypeKind::Real => "Real",
            TypeKind::Integer => "Integer",
            TypeKind::Boolean => "Boolean",
            TypeKind::String => "String",
            TypeKind::Enumeration => "Enumeration",
            TypeKind::Binary => "Binary",
        }
    }

    fn parse(text: &str) -> Option<Self> {
        [
            TypeKind::Real,
            TypeKind::Integer,
            TypeKind::Boolean,
            TypeKind::String,
            TypeKind::Enumeration,
            TypeKind::Binary,
        ]
        .into_iter()
        .find(|k| k.as_str() == text)
    }

    /// The type of a parameter value.
    pub fn of(value: &Value) -> Self {
        match value {
            Value::Real(_) => TypeKind::Real,
            Value::Integer(_) => TypeKind::Integer,
            Value::Bool(_) => TypeKind::Boolean,
            Value::Text(_) => TypeKind::String,
        }
    }
}

/// One connector of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// Name (the FMU variable name).
    pub name: String,
    /// Kind.
    pub kind: ConnectorKind,
    /// Declared type, if any.
    pub value_type: Option<TypeKind>,
    /// Unit of a Real connector, if given.
    pub unit: Option<String>,
}

/// One component (an FMU).
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Element name, unique in the system.
    pub name: String,
    /// The FMU, relative to the package root (`resources/X.fmu`).
    pub source: String,
    /// Connectors.
    pub connectors: Vec<Connector>,
    /// Parameter-set files bound to the component, relative to the package root.
    pub parameter_sources: Vec<String>,
    /// Parameter values from the bound sets (read: in binding order).
    pub parameters: Vec<(String, Value)>,
}

impl Component {
    /// The connector `name`.
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

/// One connection; an absent element means a connector of the system itself.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Connection {
    /// Start element.
    pub start_element: Option<String>,
    /// Start connector.
    pub start_connector: String,
    /// End element.
    pub end_element: Option<String>,
    /// End connector.
    pub end_connector: String,
}

impl std::fmt::Display for Connection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let side = |e: &Option<String>, c: &str| match e {
            Some(e) => format!("{e}.{c}"),
            None => format!("(system).{c}"),
        };
        write!(
            f,
            "{} -> {}",
            side(&self.start_element, &self.start_connector),
            side(&self.end_element, &self.end_connector)
        )
    }
}

/// What `contactline run` needs beyond SSP 1.0 (our annotation `org.contactline.run`).
#[derive(Debug, Clone, PartialEq)]
pub struct RunSettings {
    /// Report title.
    pub title: String,
    /// Train speed, km/h.
    pub speed_kmh: f64,
    /// Master (`jacobi`, `gauss-seidel`, `iterative`).
    pub master: String,
    /// Hold of the explicit masters (`sample`, `extrapolated`).
    pub hold: String,
    /// Analysis section start, m.
    pub analysis_start_m: f64,
    /// Analysis section end, m.
    pub analysis_end_m: f64,
    /// Filter (`butterworth`, `brick-wall`).
    pub filter: String,
}

/// The system structure: what the host reads and writes.
#[derive(Debug, Clone, PartialEq)]
pub struct Package {
    /// Name of the system structure description.
    pub name: String,
    /// Name of its (one, top-level) system.
    pub system: String,
    /// `DefaultExperiment/@startTime`, s.
    pub start_time: Option<f64>,
    /// `DefaultExperiment/@stopTime`, s.
    pub stop_time: Option<f64>,
    /// Communication step, s: SSP 1.0 has no attribute for it; read from our annotation or
    /// from the OSP annotation (`osp:FixedStepAlgorithm/@baseStepSize`) libcosim reads.
    pub step_size: Option<f64>,
    /// Our run annotation, if present.
    pub run: Option<RunSettings>,
    /// Components.
    pub components: Vec<Component>,
    /// Connections.
    pub connections: Vec<Connection>,
}

impl Package {
    /// The component `name`.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

/// SSD rule violation at `place`.
fn invalid(place: impl Into<String>, problem: impl Into<String>) -> SspError {
    SspError::Invalid {
        file: super::SSD_FILE.to_string(),
        place: place.into(),
        problem: problem.into(),
    }
}

fn required<'a>(e: &'a Element, place: &str, attribute: &str) -> Result<&'a str, SspError> {
    match e.attribute(attribute) {
        Some(v) if !v.is_empty() => Ok(v),
        _ => Err(invalid(
            place,
            format!("required attribute '{attribute}' is missing or empty"),
        )),
    }
}

/// An xs:double that must be finite.
fn double(text: &str, what: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{what} = '{text}' is not a finite number")),
    }
}

fn optional_double(e: &Element, place: &str, attribute: &str) -> Result<Option<f64>, SspError> {
    e.attribute(attribute)
        .map(|v| double(v, attribute).map_err(|p| invalid(place, p)))
        .transpose()
}

/// Parses the text of `SystemStructure.ssd`; `read_ssv(source)` returns the text of a bound
/// parameter set (source relative to the package root).
///
/// # Errors
/// [`SspError`] naming the element and the rule it breaks.
pub fn parse_ssd(
    text: &str,
    read_ssv: &dyn Fn(&str) -> Result<String, SspError>,
) -> Result<Package, SspError> {
    let root = super::xml::parse(text).map_err(|message| SspError::Xml {
        file: super::SSD_FILE.to_string(),
        message,
    })?;
    let place = "ssd:SystemStructureDescription";
    if !root.is(NS_SSD, "SystemStructureDescription") {
        return Err(invalid(
            "root element",
            format!(
                "is <{}> in namespace '{}', not ssd:SystemStructureDescription in {NS_SSD}",
                root.name, root.namespace
            ),
        ));
    }
    let version = required(&root, place, "version")?;
    if version != "1.0" {
        return Err(invalid(
            place,
            format!("version '{version}' is not SSP 1.0 (the version this host reads)"),
        ));
    }
    let name = required(&root, place, "name")?.to_string();
    let mut systems = root.children_named(NS_SSD, "System");
    let system = systems
        .next()
        .ok_or_else(|| invalid(place, "required element ssd:System is missing"))?;
    if systems.next().is_some() {
        return Err(invalid(place, "has more than one ssd:System"));
    }
    let experiments: Vec<&Element> = root.children_named(NS_SSD, "DefaultExperiment").collect();
    if experiments.len() > 1 {
        return Err(invalid(place, "has more than one ssd:DefaultExperiment"));
    }
    let mut package = Package {
        name,
        system: String::new(),
        start_time: None,
        stop_time: None,
        step_size: None,
        run: None,
        components: Vec::new(),
        connections: Vec::new(),
    };
    if let Some(experiment) = experiments.first() {
        let place = "ssd:DefaultExperiment";
        package.start_time = optional_double(experiment, place, "startTime")?;
        package.stop_time = optional_double(experiment, place, "stopTime")?;
        if let (Some(start), Some(stop)) = (package.start_time, package.stop_time)
            && stop <= start
        {
            return Err(invalid(
                place,
                format!("stopTime {stop} is not after startTime {start}"),
            ));
        }
        for annotation in annotations(experiment, place)? {
            if annotation.attribute("type") == Some(OSP_ANNOTATION)
                && let Some(algorithm) = annotation.child(NS_OSP, "Algorithm")
                && let Some(fixed) = algorithm.child(NS_OSP, "FixedStepAlgorithm")
            {
                let step = double(
                    required(fixed, "osp:FixedStepAlgorithm", "baseStepSize")?,
                    "baseStepSize",
                )
                .map_err(|p| invalid("osp:FixedStepAlgorithm", p))?;
                package.step_size.get_or_insert(step);
            }
        }
    }
    for annotation in annotations(&root, place)? {
        if annotation.attribute("type") == Some(RUN_ANNOTATION) {
            if package.run.is_some() {
                return Err(invalid(
                    place,
                    format!(
                        "two ssc:Annotation type=\"{RUN_ANNOTATION}\": which one holds is not \
                         said; give one"
                    ),
                ));
            }
            let (run, step) = run_settings(annotation)?;
            package.run = Some(run);
            // Ours is the host's own statement of the step; it wins over a tool's.
            package.step_size = Some(step);
        }
    }
    read_system(system, &mut package, read_ssv)?;
    Ok(package)
}

/// The `ssc:Annotation` children of `e`'s `Annotations` (ssd: in an .ssd), each with its type.
fn annotations<'a>(e: &'a Element, place: &str) -> Result<Vec<&'a Element>, SspError> {
    let mut list = Vec::new();
    for group in e.children_named(NS_SSD, "Annotations") {
        for annotation in &group.children {
            if !annotation.is(NS_SSC, "Annotation") {
                return Err(invalid(
                    format!("{place}/ssd:Annotations"),
                    format!("<{}> is not an ssc:Annotation", annotation.name),
                ));
            }
            required(annotation, "ssc:Annotation", "type")?;
            list.push(annotation);
        }
    }
    Ok(list)
}

fn run_settings(annotation: &Element) -> Result<(RunSettings, f64), SspError> {
    let place = "ssc:Annotation type=\"org.contactline.run\"";
    let run = annotation
        .children
        .iter()
        .find(|c| c.name == "Run")
        .ok_or_else(|| invalid(place, "has no <Run> element"))?;
    let text = |a: &str| required(run, place, a).map(str::to_string);
    let number = |a: &str| double(required(run, place, a)?, a).map_err(|p| invalid(place, p));
    Ok((
        RunSettings {
            title: text("title")?,
            speed_kmh: number("speedKmh")?,
            master: text("master")?,
            hold: text("hold")?,
            analysis_start_m: number("analysisStart")?,
            analysis_end_m: number("analysisEnd")?,
            filter: text("filter")?,
        },
        number("stepSize")?,
    ))
}

fn read_system(
    system: &Element,
    package: &mut Package,
    read_ssv: &dyn Fn(&str) -> Result<String, SspError>,
) -> Result<(), SspError> {
    package.system = required(system, "ssd:System", "name")?.to_string();
    let system_place = format!("ssd:System '{}'", package.system);
    let system_connectors = connectors(system, &system_place)?;
    if let Some(elements) = system.child(NS_SSD, "Elements") {
        for e in &elements.children {
            if e.is(NS_SSD, "Component") {
                let component = component(e, read_ssv)?;
                if package.component(&component.name).is_some() {
                    return Err(invalid(
                        &system_place,
                        format!("two elements are named '{}'", component.name),
                    ));
                }
                package.components.push(component);
            } else {
                return Err(invalid(
                    &system_place,
                    format!(
                        "element <{}> is not run by contactline (only ssd:Component FMUs; no \
                         nested systems or signal dictionaries)",
                        e.name
                    ),
                ));
            }
        }
    }
    let mut driven: Vec<(Option<&str>, &str)> = Vec::new();
    if let Some(connections) = system.child(NS_SSD, "Connections") {
        for (index, c) in connections.children.iter().enumerate() {
            let place = format!("ssd:Connection #{}", index + 1);
            if !c.is(NS_SSD, "Connection") {
                return Err(invalid(
                    &system_place,
                    format!("<{}> in ssd:Connections is not an ssd:Connection", c.name),
                ));
            }
            let connection = Connection {
                start_element: c.attribute("startElement").map(str::to_string),
                start_connector: required(c, &place, "startConnector")?.to_string(),
                end_element: c.attribute("endElement").map(str::to_string),
                end_connector: required(c, &place, "endConnector")?.to_string(),
            };
            // SSP 1.0 transformations (ssc:LinearTransformation, the Boolean, Integer and
            // Enumeration mappings) change the value on its way; the host couples values
            // unchanged, so a package with one would run with another meaning: refused.
            if let Some(child) = c
                .children
                .iter()
                .find(|k| !k.is(NS_SSD, "ConnectionGeometry") && !k.is(NS_SSD, "Annotations"))
            {
                return Err(invalid(
                    &place,
                    format!(
                        "{connection}: <{}{}> is not applied by contactline (it couples values \
                         unchanged; SSP transformations are refused rather than dropped)",
                        if child.namespace == NS_SSC {
                            "ssc:"
                        } else {
                            ""
                        },
                        child.name
                    ),
                ));
            }
            let find =
                |element: &Option<String>, name: &str| -> Result<(bool, Connector), SspError> {
                    let (owner, list) = match element {
                        Some(e) => match package.component(e) {
                            Some(component) => (format!("component '{e}'"), &component.connectors),
                            None => {
                                return Err(invalid(
                                    &place,
                                    format!("{connection}: there is no element '{e}'"),
                                ));
                            }
                        },
                        None => (system_place.clone(), &system_connectors),
                    };
                    match list.iter().find(|k| k.name == name) {
                        Some(k) => Ok((element.is_some(), k.clone())),
                        None => Err(invalid(
                            &place,
                            format!("{connection}: {owner} has no connector '{name}'"),
                        )),
                    }
                };
            let (start_is_component, start) =
                find(&connection.start_element, &connection.start_connector)?;
            let (end_is_component, end) = find(&connection.end_element, &connection.end_connector)?;
            // A component's inputs are driven, its outputs drive; a system connector is seen
            // from inside, so the other way round.
            let start_bad = if start_is_component {
                start.kind == ConnectorKind::Input
            } else {
                start.kind == ConnectorKind::Output
            };
            if start_bad {
                return Err(invalid(
                    &place,
                    format!(
                        "{connection}: starts at a connector of kind {}",
                        start.kind.as_str()
                    ),
                ));
            }
            let end_bad = if end_is_component {
                matches!(
                    end.kind,
                    ConnectorKind::Output | ConnectorKind::CalculatedParameter
                )
            } else {
                end.kind == ConnectorKind::Input
            };
            if end_bad {
                return Err(invalid(
                    &place,
                    format!(
                        "{connection}: ends at a connector of kind {}",
                        end.kind.as_str()
                    ),
                ));
            }
            // Different units on the two ends imply a conversion the host does not make.
            if let (Some(a), Some(b)) = (&start.unit, &end.unit)
                && a != b
            {
                return Err(invalid(
                    &place,
                    format!(
                        "{connection}: connects unit '{a}' to unit '{b}' (contactline converts \
                         no units)"
                    ),
                ));
            }
            if let (Some(a), Some(b)) = (start.value_type, end.value_type)
                && a != b
            {
                return Err(invalid(
                    &place,
                    format!(
                        "{connection}: connects a {} to a {}",
                        a.as_str(),
                        b.as_str()
                    ),
                ));
            }
            package.connections.push(connection);
        }
    }
    for c in &package.connections {
        let end = (c.end_element.as_deref(), c.end_connector.as_str());
        if driven.contains(&end) {
            return Err(invalid(
                &system_place,
                format!("the input of {c} is driven by more than one connection"),
            ));
        }
        driven.push(end);
    }
    Ok(())
}

fn connectors(e: &Element, place: &str) -> Result<Vec<Connector>, SspError> {
    let mut list: Vec<Connector> = Vec::new();
    let Some(group) = e.child(NS_SSD, "Connectors") else {
        return Ok(list);
    };
    for c in &group.children {
        if !c.is(NS_SSD, "Connector") {
            return Err(invalid(
                place,
                format!("<{}> in ssd:Connectors is not an ssd:Connector", c.name),
            ));
        }
        let name = required(c, &format!("{place} ssd:Connector"), "name")?.to_string();
        let here = format!("{place} connector '{name}'");
        let kind_text = required(c, &here, "kind")?;
        let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
            invalid(
                &here,
                format!(
                    "kind '{kind_text}' is not one of input, output, parameter, \
                     calculatedParameter, inout (SSP 1.0)"
                ),
            )
        })?;
        let mut value_type = None;
        let mut unit = None;
        for child in &c.children {
            if child.namespace == NS_SSC
                && let Some(t) = TypeKind::parse(&child.name)
            {
                if value_type.is_some() {
                    return Err(invalid(&here, "declares more than one type"));
                }
                value_type = Some(t);
                unit = child.attribute("unit").map(str::to_string);
            }
        }
        if list.iter().any(|k| k.name == name) {
            return Err(invalid(place, format!("two connectors are named '{name}'")));
        }
        list.push(Connector {
            name,
            kind,
            value_type,
            unit,
        });
    }
    Ok(list)
}

fn component(
    e: &Element,
    read_ssv: &dyn Fn(&str) -> Result<String, SspError>,
) -> Result<Component, SspError> {
    let name = required(e, "ssd:Component", "name")?.to_string();
    let place = format!("component '{name}'");
    let source = required(e, &place, "source")?.to_string();
    if let Some(kind) = e.attribute("type")
        && kind != super::FMU_TYPE
    {
        return Err(invalid(
            &place,
            format!(
                "type '{kind}' is not an FMU ({}); contactline runs FMUs",
                super::FMU_TYPE
            ),
        ));
    }
    if let Some(implementation) = e.attribute("implementation")
        && !matches!(implementation, "any" | "CoSimulation")
    {
        return Err(invalid(
            &place,
            format!("implementation '{implementation}': contactline runs FMUs as co-simulation"),
        ));
    }
    let connectors = connectors(e, &place)?;
    let mut component = Component {
        name,
        source,
        connectors,
        parameter_sources: Vec::new(),
        parameters: Vec::new(),
    };
    if let Some(bindings) = e.child(NS_SSD, "ParameterBindings") {
        for binding in &bindings.children {
            if !binding.is(NS_SSD, "ParameterBinding") {
                continue;
            }
            let here = format!("{place} ssd:ParameterBinding");
            if let Some(kind) = binding.attribute("type")
                && kind != super::SSV_TYPE
            {
                return Err(invalid(
                    &here,
                    format!("type '{kind}' is not {}", super::SSV_TYPE),
                ));
            }
            if binding.attribute("sourceBase").is_some_and(|b| b != "SSD") {
                return Err(invalid(
                    &here,
                    "sourceBase 'component' is not supported (sources relative to the .ssd only)",
                ));
            }
            if binding.attribute("prefix").is_some_and(|p| !p.is_empty()) {
                return Err(invalid(&here, "a parameter name prefix is not supported"));
            }
            if binding.child(NS_SSD, "ParameterMapping").is_some() {
                return Err(invalid(&here, "parameter mappings are not supported"));
            }
            let (file, set) = match binding.attribute("source") {
                Some(source) => {
                    let text = read_ssv(source)?;
                    let root = super::xml::parse(&text).map_err(|message| SspError::Xml {
                        file: source.to_string(),
                        message,
                    })?;
                    component.parameter_sources.push(source.to_string());
                    (source.to_string(), root)
                }
                None => {
                    let inline = binding
                        .child(NS_SSD, "ParameterValues")
                        .and_then(|v| v.child(NS_SSV, "ParameterSet"))
                        .ok_or_else(|| {
                            invalid(&here, "has neither a source nor inline ssd:ParameterValues")
                        })?;
                    (super::SSD_FILE.to_string(), inline.clone())
                }
            };
            for (name, value) in parameter_set(&set, &file)? {
                component.parameters.retain(|(n, _)| *n != name);
                component.parameters.push((name, value));
            }
        }
    }
    Ok(component)
}

/// The parameters of an `ssv:ParameterSet` element read from `file`.
///
/// # Errors
/// [`SspError::Invalid`] naming the parameter and the rule.
pub fn parameter_set(set: &Element, file: &str) -> Result<Vec<(String, Value)>, SspError> {
    let bad = |place: String, problem: String| SspError::Invalid {
        file: file.to_string(),
        place,
        problem,
    };
    if !set.is(NS_SSV, "ParameterSet") {
        return Err(bad(
            "root element".into(),
            format!("is <{}>, not ssv:ParameterSet in {NS_SSV}", set.name),
        ));
    }
    match set.attribute("version") {
        Some("1.0") => {}
        other => {
            return Err(bad(
                "ssv:ParameterSet".into(),
                format!("version {other:?} is not SSP 1.0"),
            ));
        }
    }
    if set.attribute("name").is_none_or(str::is_empty) {
        return Err(bad(
            "ssv:ParameterSet".into(),
            "required attribute 'name' is missing".into(),
        ));
    }
    let parameters = set.child(NS_SSV, "Parameters").ok_or_else(|| {
        bad(
            "ssv:ParameterSet".into(),
            "required ssv:Parameters is missing".into(),
        )
    })?;
    let mut values: Vec<(String, Value)> = Vec::new();
    for p in &parameters.children {
        if !p.is(NS_SSV, "Parameter") {
            return Err(bad(
                "ssv:Parameters".into(),
                format!("<{}> is not an ssv:Parameter", p.name),
            ));
        }
        let name = p
            .attribute("name")
            .filter(|n| !n.is_empty())
            .ok_or_else(|| {
                bad(
                    "ssv:Parameter".into(),
                    "required attribute 'name' is missing".into(),
                )
            })?
            .to_string();
        let place = format!("parameter '{name}'");
        if values.iter().any(|(n, _)| *n == name) {
            return Err(bad(place, "is given twice".into()));
        }
        let typed: Vec<&Element> = p
            .children
            .iter()
            .filter(|c| c.namespace == NS_SSV && TypeKind::parse(&c.name).is_some())
            .collect();
        let [typed] = typed.as_slice() else {
            return Err(bad(
                place,
                "needs exactly one of ssv:Real, ssv:Integer, ssv:Boolean, ssv:String".into(),
            ));
        };
        let text = typed
            .attribute("value")
            .ok_or_else(|| bad(place.clone(), format!("ssv:{} has no value", typed.name)))?;
        let value = match TypeKind::parse(&typed.name) {
            Some(TypeKind::Real) => {
                Value::Real(double(text, "value").map_err(|p| bad(place.clone(), p))?)
            }
            Some(TypeKind::Integer) => Value::Integer(
                text.trim()
                    .parse::<i32>()
                    .map_err(|_| {
                        bad(
                            place.clone(),
                            format!("Integer value '{text}' is not a 32-bit integer"),
                        )
                    })?
                    .into(),
            ),
            Some(TypeKind::Boolean) => Value::Bool(match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => {
                    return Err(bad(
                        place,
                        format!("Boolean value '{text}' is not true/false"),
                    ));
                }
            }),
            Some(TypeKind::String) => Value::Text(text.to_string()),
            _ => {
                return Err(bad(
                    place,
                    format!("ssv:{} parameters are not supported", typed.name),
                ));
            }
        };
        values.push((name, value));
    }
    Ok(values)
}
