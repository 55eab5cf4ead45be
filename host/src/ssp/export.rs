//! `contactline export-ssp`: a scenario's coupled system as an SSP 1.0 package.
//!
//! What goes in is what `cosim::run` would do: the same FMU files, the connections of
//! [`plan::scenario_connections`] and the parameter values of [`plan::catenary_parameters`] /
//! [`plan::pantograph_parameters`] (the pantographs' static contact forces read from the FMUs in
//! initialisation mode, as the run does), each value typed as its FMU variable.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use contactline_engine::fmi::Value;
use contactline_engine::fmi::model_description::{Causality, ModelDescription, ValueType};
use contactline_engine::input_file;
use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use crate::cosim::{self, LoadedSystem, RunOptions};
use crate::plan::{self, Subsystem};
use crate::scenario::{LINE_PARAMETER, Scenario};

use super::model::{
    Component, Connection, Connector, ConnectorKind, Package, RunSettings, TypeKind,
};
use super::{RESOURCES, SSD_FILE, SspError, write};

/// Component name of the catenary.
pub const CATENARY_COMPONENT: &str = "catenary";

/// What was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// The system written.
    pub package: Package,
    /// Every file in the package (paths inside it).
    pub files: Vec<String>,
}

/// SSP connector type of an FMU variable type.
fn type_of(value_type: &ValueType) -> Option<TypeKind> {
    match value_type {
        ValueType::Float64 => Some(TypeKind::Real),
        ValueType::Other(t) => match t.as_str() {
            "Real" | "Float32" => Some(TypeKind::Real),
            "Integer" | "Int8" | "UInt8" | "Int16" | "UInt16" | "Int32" | "UInt32" | "Int64"
            | "UInt64" => Some(TypeKind::Integer),
            "Boolean" => Some(TypeKind::Boolean),
            "String" => Some(TypeKind::String),
            "Enumeration" => Some(TypeKind::Enumeration),
            "Binary" => Some(TypeKind::Binary),
            _ => None,
        },
    }
}

/// SSP connector kind of an FMU causality (None: not visible as a connector).
fn kind_of(causality: Causality) -> Option<ConnectorKind> {
    match causality {
        Causality::Input => Some(ConnectorKind::Input),
        Causality::Output => Some(ConnectorKind::Output),
        Causality::Parameter | Causality::StructuralParameter => Some(ConnectorKind::Parameter),
        Causality::CalculatedParameter => Some(ConnectorKind::CalculatedParameter),
        Causality::Local | Causality::Independent => None,
    }
}

/// The connector of FMU variable `name` (its kind and type from the model description).
///
/// # Errors
/// The variable does not exist or is not visible.
pub fn connector_for(
    md: &ModelDescription,
    component: &str,
    name: &str,
) -> Result<Connector, SspError> {
    let variable = md.variable(name).ok_or_else(|| SspError::Component {
        component: component.to_string(),
        problem: format!("the FMU has no variable '{name}'"),
    })?;
    let kind = kind_of(variable.causality).ok_or_else(|| SspError::Component {
        component: component.to_string(),
        problem: format!(
            "variable '{name}' has causality {:?}, which is not a connector",
            variable.causality
        ),
    })?;
    let value_type = type_of(&variable.value_type);
    Ok(Connector {
        name: name.to_string(),
        kind,
        value_type,
        unit: variable
            .unit
            .clone()
            .filter(|_| value_type == Some(TypeKind::Real)),
    })
}

/// `values` with each name once (the last value wins, as setting them in order does), each
/// value typed as its FMU variable (an integer given for a real variable becomes a real).
fn conform(
    values: Vec<(String, Value)>,
    md: &ModelDescription,
    component: &str,
) -> Result<Vec<(String, Value)>, SspError> {
    let mut list: Vec<(String, Value)> = Vec::new();
    for (name, value) in values {
        let connector = connector_for(md, component, &name)?;
        let value = match (connector.value_type, value) {
            (Some(TypeKind::Real), Value::Integer(v)) => Value::Real(v as f64),
            (expected, value) => {
                if expected != Some(TypeKind::of(&value)) {
                    return Err(SspError::Component {
                        component: component.to_string(),
                        problem: format!(
                            "parameter '{name}' = {value} does not fit the FMU variable type {:?}",
                            expected.map(TypeKind::as_str)
                        ),
                    });
                }
                value
            }
        };
        match list.iter_mut().find(|(n, _)| *n == name) {
            Some(entry) => entry.1 = value,
            None => list.push((name, value)),
        }
    }
    Ok(list)
}

/// A package path for `path` under `resources/` that no other file uses.
fn resource_name(path: &Path, taken: &mut Vec<String>) -> String {
    let stem = path
        .file_stem()
        .map_or("file".into(), |s| s.to_string_lossy().into_owned());
    let extension = path
        .extension()
        .map_or(String::new(), |e| format!(".{}", e.to_string_lossy()));
    let mut candidate = format!("{RESOURCES}/{stem}{extension}");
    let mut n = 2;
    while taken.contains(&candidate) {
        candidate = format!("{RESOURCES}/{stem}-{n}{extension}");
        n += 1;
    }
    taken.push(candidate.clone());
    candidate
}

fn read(path: &Path) -> Result<Vec<u8>, SspError> {
    // An FMU or line file put into the package: regular files only, no larger than a package.
    input_file::read_bytes(path, super::MAX_PACKAGE_BYTES).map_err(|source| SspError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes `scenario` as an SSP 1.0 package to `out` (replaced if it exists; written to a
/// temporary file beside it first, so a failed export leaves no half-written package).
///
/// # Errors
/// Missing FMUs or interfaces (as `contactline run`), a parameter that does not fit its FMU
/// variable, a pantograph named like the catenary component, I/O errors.
pub fn export(scenario: &Scenario, out: &Path, options: &RunOptions) -> Result<Exported, SspError> {
    let mut inputs: Vec<&Path> = std::iter::once(&scenario.catenary.fmu)
        .chain(scenario.pantographs.iter().map(|p| &p.fmu))
        .chain(
            scenario
                .pantographs
                .iter()
                .filter_map(|p| p.parameter_file.as_ref()),
        )
        .map(PathBuf::as_path)
        .collect();
    if let Some(crate::scenario::ParameterValue::Text(line)) =
        scenario.catenary.parameters.get(LINE_PARAMETER)
    {
        inputs.push(Path::new(line.as_str()));
    }
    crate::output_file::check_output_file(out, &inputs).map_err(|problem| SspError::Io {
        path: out.to_path_buf(),
        source: std::io::Error::other(problem),
    })?;
    let loaded: LoadedSystem = cosim::load_system(scenario, options)?;
    let (instances, static_forces) =
        cosim::start_pantographs(&loaded, scenario, options.echo_fmu_log)?;
    drop(instances);

    let names: Vec<String> = std::iter::once(CATENARY_COMPONENT.to_string())
        .chain(scenario.pantographs.iter().map(|p| p.name.clone()))
        .collect();
    if let Some(p) = scenario
        .pantographs
        .iter()
        .find(|p| p.name == CATENARY_COMPONENT)
    {
        return Err(SspError::Component {
            component: p.name.clone(),
            problem: format!(
                "a pantograph cannot be named '{CATENARY_COMPONENT}', the catenary's component name"
            ),
        });
    }
    let descriptions: Vec<&ModelDescription> = std::iter::once(&loaded.catenary)
        .chain(&loaded.pantographs)
        .map(contactline_engine::fmi::Fmu::description)
        .collect();
    let fmu_paths: Vec<&PathBuf> = std::iter::once(&scenario.catenary.fmu)
        .chain(scenario.pantographs.iter().map(|p| &p.fmu))
        .collect();

    let mut files: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    let mut taken: Vec<String> = Vec::new();
    let mut sources: BTreeMap<&PathBuf, String> = BTreeMap::new();
    for path in &fmu_paths {
        if !sources.contains_key(path) {
            let name = resource_name(path, &mut taken);
            files.insert(name.clone(), read(path)?);
            sources.insert(path, name);
        }
    }

    // Parameter values, as the run sets them.
    let mut values = vec![conform(
        plan::catenary_parameters(
            scenario,
            &loaded.catenary_ports,
            descriptions[0],
            &static_forces,
        ),
        descriptions[0],
        CATENARY_COMPONENT,
    )?];
    for (i, md) in descriptions.iter().enumerate().skip(1) {
        values.push(conform(
            plan::pantograph_parameters(scenario, i - 1, md),
            md,
            &names[i],
        )?);
    }
    // The line file travels inside the package; the parameter names its place there (relative
    // to the package root, as every source in the .ssd is).
    for (name, value) in &mut values[0] {
        if name == LINE_PARAMETER
            && let Value::Text(line) = value
            && Path::new(line.as_str()).is_file()
        {
            let inside = resource_name(Path::new(line.as_str()), &mut taken);
            files.insert(inside.clone(), read(Path::new(line.as_str()))?);
            *line = inside;
        }
    }

    // Connectors: every connected variable and every parameter set.
    let connections = plan::scenario_connections(scenario);
    let mut components = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let subsystem = if i == 0 {
            Subsystem::Catenary
        } else {
            Subsystem::Pantograph(i - 1)
        };
        let mut connector_names: Vec<&str> = Vec::new();
        for c in &connections {
            for e in [&c.from, &c.to] {
                if e.subsystem == subsystem && !connector_names.contains(&e.variable.as_str()) {
                    connector_names.push(&e.variable);
                }
            }
        }
        for (p, _) in &values[i] {
            if !connector_names.contains(&p.as_str()) {
                connector_names.push(p);
            }
        }
        let connectors = connector_names
            .iter()
            .map(|n| connector_for(descriptions[i], name, n))
            .collect::<Result<Vec<_>, _>>()?;
        // A file name from the component name, whatever characters the scenario gave it.
        let file: String = name
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let ssv = format!("{RESOURCES}/{file}.ssv");
        let ssv = if taken.contains(&ssv) {
            resource_name(Path::new(&ssv), &mut taken)
        } else {
            taken.push(ssv.clone());
            ssv
        };
        files.insert(ssv.clone(), write::ssv(&values[i]).into_bytes());
        components.push(Component {
            name: name.clone(),
            source: sources[fmu_paths[i]].clone(),
            connectors,
            parameter_sources: vec![ssv],
            parameters: values[i].clone(),
        });
    }
    let component_of = |subsystem: Subsystem| names[subsystem.slave()].clone();
    let sim = &scenario.simulation;
    let package = Package {
        name: out
            .file_stem()
            .map_or("contactline".into(), |s| s.to_string_lossy().into_owned()),
        system: "contactline".into(),
        start_time: Some(sim.start_time_s),
        stop_time: Some(sim.stop_time_s),
        step_size: Some(sim.step_s),
        run: Some(RunSettings {
            title: scenario.title.clone(),
            speed_kmh: sim.speed_kmh,
            master: sim.master.as_str().into(),
            hold: sim.hold.as_str().into(),
            analysis_start_m: scenario.analysis.start_m,
            analysis_end_m: scenario.analysis.end_m,
            filter: super::filter_name(scenario.analysis.filter).into(),
        }),
        components,
        connections: connections
            .iter()
            .map(|c| Connection {
                start_element: Some(component_of(c.from.subsystem)),
                start_connector: c.from.variable.clone(),
                end_element: Some(component_of(c.to.subsystem)),
                end_connector: c.to.variable.clone(),
            })
            .collect(),
    };
    files.insert(SSD_FILE.into(), write::ssd(&package).into_bytes());
    write_zip(out, &files)?;
    Ok(Exported {
        package,
        files: files.keys().cloned().collect(),
    })
}

fn write_zip(out: &Path, files: &BTreeMap<String, Vec<u8>>) -> Result<(), SspError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| SspError::Io { path, source }
    };
    let directory = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(directory).map_err(io(directory))?;
    let temporary = tempfile::NamedTempFile::new_in(directory).map_err(io(directory))?;
    let mut zip = zip::ZipWriter::new(temporary.as_file());
    // The .ssd first (a reader looking for it finds it at once); FMUs are zips already.
    let order = std::iter::once(SSD_FILE)
        .chain(files.keys().map(String::as_str).filter(|n| *n != SSD_FILE));
    for name in order {
        let method = if name.ends_with(".fmu") {
            CompressionMethod::Stored
        } else {
            CompressionMethod::Deflated
        };
        let options = SimpleFileOptions::default()
            .compression_method(method)
            .unix_permissions(0o644);
        let zip_error = |e: zip::result::ZipError| SspError::Io {
            path: out.to_path_buf(),
            source: std::io::Error::other(e),
        };
        zip.start_file(name, options).map_err(zip_error)?;
        zip.write_all(&files[name]).map_err(io(out))?;
    }
    zip.finish().map_err(|e| SspError::Io {
        path: out.to_path_buf(),
        source: std::io::Error::other(e),
    })?;
    temporary.persist(out).map_err(|e| SspError::Io {
        path: out.to_path_buf(),
        source: e.error,
    })?;
    Ok(())
}
