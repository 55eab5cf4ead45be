//! `contactline run FILE.ssp`: an SSP 1.0 package (ours, or another tool's with the same
//! interface) as a [`Scenario`] that `cosim::run` runs with the host's masters.
//!
//! The package is unpacked with the host's safe zip reader into a private directory, its
//! `.ssd` and `.ssv` files are checked ([`super::model`]), every component's connectors and
//! parameters are checked against its FMU's model description, and the connections must be
//! exactly those [`plan::scenario_connections`] gives for the catenary and pantographs found
//! in the package — all before anything runs.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::Read;
use std::path::{Component as PathComponent, Path, PathBuf};

use clap::ValueEnum;
use contactline_engine::coupling::interface::indexed;
use contactline_engine::fmi::Value;
use contactline_engine::fmi::model_description::{Causality, ModelDescription};
use contactline_engine::fmi::{archive, unpack_dir};
use contactline_engine::input_file;
use tempfile::TempDir;

use crate::plan::{self, Subsystem};
use crate::scenario::{
    Analysis, Catenary, CatenaryNames, LINE_PARAMETER, MasterKind, Output, Pantograph,
    PantographNames, Scenario, Simulation, Train,
};
use crate::stats::band::FilterKind;

use super::export::connector_for;
use super::model::{self, Component, Connection, Package, TypeKind};
use super::{MAX_XML_BYTES, SSD_FILE, SspError};

/// What the command line adds for packages that do not say it (ours always do).
#[derive(Debug, Clone, Default)]
pub struct ImportOptions {
    /// Communication step, s, when the package gives none.
    pub step_s: Option<f64>,
    /// Analysis section (start, end), m, when the package gives none.
    pub analysis: Option<(f64, f64)>,
    /// Unpack below this directory (default: the system temp dir).
    pub temp_parent: Option<PathBuf>,
}

/// A package read for running.
#[derive(Debug)]
pub struct Imported {
    /// The scenario (FMU paths inside the unpacked package, which lives as long as this).
    pub scenario: Scenario,
    /// The system structure as read.
    pub package: Package,
    unpacked: TempDir,
    _lock: File,
}

impl Imported {
    /// Where the package is unpacked.
    pub fn directory(&self) -> PathBuf {
        self.unpacked.path().join(unpack_dir::CONTENT)
    }
}

/// A relative path inside the package (no scheme, no absolute path, no `..`).
pub(super) fn inside(root: &Path, source: &str, what: &str) -> Result<PathBuf, SspError> {
    let relative = source.strip_prefix("./").unwrap_or(source);
    let path = Path::new(relative);
    let has_scheme = relative
        .split_once(':')
        .is_some_and(|(scheme, _)| !scheme.contains('/'));
    let escapes = path
        .components()
        .any(|c| !matches!(c, PathComponent::Normal(_) | PathComponent::CurDir));
    if has_scheme || escapes || relative.is_empty() {
        return Err(SspError::Invalid {
            file: SSD_FILE.into(),
            place: what.into(),
            problem: format!(
                "source '{source}' is not a relative path inside the package (contactline runs \
                 self-contained packages only)"
            ),
        });
    }
    Ok(root.join(path))
}

fn read_capped(path: &Path, limit: u64) -> Result<Vec<u8>, SspError> {
    input_file::read_bytes(path, limit).map_err(|source| SspError::Io {
        path: path.to_path_buf(),
        source,
    })
}

fn text(path: &Path, name: &str) -> Result<String, SspError> {
    String::from_utf8(read_capped(path, MAX_XML_BYTES)?).map_err(|_| SspError::Xml {
        file: name.into(),
        message: "not UTF-8 text".into(),
    })
}

/// The model description inside an FMU archive, read without unpacking the FMU.
fn model_description(fmu: &Path, component: &str) -> Result<ModelDescription, SspError> {
    let bad = |problem: String| SspError::Component {
        component: component.into(),
        problem,
    };
    let file = input_file::open_regular(fmu).map_err(|source| SspError::Io {
        path: fmu.to_path_buf(),
        source,
    })?;
    let mut archive = zip::ZipArchive::new(file)
        .map_err(|e| bad(format!("its FMU is not a zip archive: {e}")))?;
    let mut entry = archive
        .by_name("modelDescription.xml")
        .map_err(|_| bad("its FMU has no modelDescription.xml".into()))?;
    let mut xml = String::new();
    (&mut entry)
        .take(MAX_XML_BYTES + 1)
        .read_to_string(&mut xml)
        .map_err(|e| bad(format!("its modelDescription.xml cannot be read: {e}")))?;
    ModelDescription::parse(&xml).map_err(|e| bad(format!("its modelDescription.xml: {e}")))
}

/// Every connector and parameter of `component` against its FMU.
fn check_component(component: &Component, md: &ModelDescription) -> Result<(), SspError> {
    let bad = |problem: String| SspError::Component {
        component: component.name.clone(),
        problem,
    };
    for connector in &component.connectors {
        let from_fmu = connector_for(md, &component.name, &connector.name).map_err(|_| {
            bad(format!(
                "connector '{}' is not a variable of its FMU {}",
                connector.name, component.source
            ))
        })?;
        if let Some(t) = connector.value_type
            && Some(t) != from_fmu.value_type
        {
            return Err(bad(format!(
                "connector '{}' is declared {}, its FMU variable is {}",
                connector.name,
                t.as_str(),
                from_fmu
                    .value_type
                    .map_or("of another type", TypeKind::as_str)
            )));
        }
    }
    for (name, value) in &component.parameters {
        let variable = md.variable(name).ok_or_else(|| {
            bad(format!(
                "parameter '{name}' is not a variable of its FMU {}",
                component.source
            ))
        })?;
        if !matches!(
            variable.causality,
            Causality::Parameter | Causality::StructuralParameter | Causality::Input
        ) {
            return Err(bad(format!(
                "parameter '{name}' sets a variable of causality {:?}, which cannot be set",
                variable.causality
            )));
        }
        let expected = connector_for(md, &component.name, name)?.value_type;
        let given = TypeKind::of(value);
        if expected != Some(given) {
            return Err(bad(format!(
                "parameter '{name}' is given as {} ({value}), but the FMU variable is {}",
                given.as_str(),
                expected.map_or("of another type", TypeKind::as_str)
            )));
        }
        if let Some(declared) = component.connector(name).and_then(|c| c.value_type)
            && declared != given
        {
            return Err(bad(format!(
                "parameter '{name}' is given as {}, its connector is declared {}",
                given.as_str(),
                declared.as_str()
            )));
        }
    }
    Ok(())
}

/// The connection ending at `element`.`connector`, if any.
fn driving<'a>(package: &'a Package, element: &str, connector: &str) -> Option<&'a Connection> {
    package
        .connections
        .iter()
        .find(|c| c.end_element.as_deref() == Some(element) && c.end_connector == connector)
}

/// The pantographs in slot order with the names of their interface variables.
fn pantographs(
    package: &Package,
    catenary: &str,
) -> Result<Vec<(String, PantographNames)>, SspError> {
    let names = CatenaryNames::default();
    let mut found = Vec::new();
    for i in 1.. {
        let head_position = indexed(&names.head_position, "{i}", i);
        let Some(position) = driving(package, catenary, &head_position) else {
            break;
        };
        let Some(pantograph) = position.start_element.clone() else {
            return Err(SspError::Coupling(format!(
                "{position} comes from a system connector, not from a pantograph"
            )));
        };
        let head_velocity = indexed(&names.head_velocity, "{i}", i);
        let velocity = driving(package, catenary, &head_velocity)
            .filter(|c| c.start_element.as_deref() == Some(pantograph.as_str()))
            .ok_or_else(|| {
                SspError::Coupling(format!(
                    "pantograph '{pantograph}' drives {catenary}.{head_position} but no \
                     connection from it drives {catenary}.{head_velocity}"
                ))
            })?;
        let force = indexed(&names.contact_force, "{i}", i);
        let contact = package
            .connections
            .iter()
            .find(|c| {
                c.start_element.as_deref() == Some(catenary)
                    && c.start_connector == force
                    && c.end_element.as_deref() == Some(pantograph.as_str())
            })
            .ok_or_else(|| {
                SspError::Coupling(format!(
                    "no connection takes {catenary}.{force} to pantograph '{pantograph}'"
                ))
            })?;
        found.push((
            pantograph,
            PantographNames {
                contact_force: contact.end_connector.clone(),
                head_position: position.start_connector.clone(),
                head_velocity: velocity.start_connector.clone(),
            },
        ));
    }
    Ok(found)
}

fn real_parameter(parameters: &BTreeMap<String, Value>, name: &str) -> Option<f64> {
    match parameters.get(name) {
        Some(Value::Real(v)) => Some(*v),
        _ => None,
    }
}

/// Reads the package at `path` into a runnable scenario.
///
/// # Errors
/// [`SspError`] with the reason the package is refused.
pub fn import(path: &Path, options: &ImportOptions) -> Result<Imported, SspError> {
    let io = |source| SspError::Io {
        path: path.to_path_buf(),
        source,
    };
    let package = input_file::open_regular(path).map_err(io)?;
    let parent = options
        .temp_parent
        .clone()
        .unwrap_or_else(std::env::temp_dir);
    unpack_dir::remove_stale(&parent);
    let (unpacked, lock) = unpack_dir::create(&parent).map_err(|source| SspError::Io {
        path: parent.clone(),
        source,
    })?;
    let root = unpacked.path().join(unpack_dir::CONTENT);
    std::fs::create_dir(&root).map_err(|source| SspError::Io {
        path: root.clone(),
        source,
    })?;
    let package_bytes = package.metadata().map_err(io)?.len();
    archive::extract(package, &root, super::unpacked_cap(package_bytes)).map_err(|source| {
        SspError::Archive {
            path: path.to_path_buf(),
            source: Box::new(source),
        }
    })?;
    let ssd = root.join(SSD_FILE);
    if !ssd.is_file() {
        return Err(SspError::Missing {
            what: "the system structure".into(),
            name: SSD_FILE.into(),
        });
    }
    let read_ssv = |source: &str| -> Result<String, SspError> {
        let file = inside(&root, source, "ssd:ParameterBinding")?;
        if !file.is_file() {
            return Err(SspError::Missing {
                what: "the parameter set".into(),
                name: source.into(),
            });
        }
        text(&file, source)
    };
    let package = model::parse_ssd(&text(&ssd, SSD_FILE)?, &read_ssv)?;

    // Every component's FMU is in the package and fits its connectors and parameters.
    let mut fmus = Vec::new();
    let mut descriptions = Vec::new();
    for component in &package.components {
        let fmu = inside(
            &root,
            &component.source,
            &format!("component '{}'", component.name),
        )?;
        if !fmu.is_file() {
            return Err(SspError::Missing {
                what: format!("the FMU of component '{}'", component.name),
                name: component.source.clone(),
            });
        }
        let md = model_description(&fmu, &component.name)?;
        check_component(component, &md)?;
        fmus.push(fmu);
        descriptions.push(md);
    }
    let fmu_of = |name: &str| {
        package
            .components
            .iter()
            .position(|c| c.name == name)
            .map(|i| fmus[i].clone())
    };

    // The catenary: the component whose first slot is driven by a head position.
    let slot_1 = indexed(&CatenaryNames::default().head_position, "{i}", 1);
    let catenaries: Vec<&Component> = package
        .components
        .iter()
        .filter(|c| driving(&package, &c.name, &slot_1).is_some())
        .collect();
    let catenary = match catenaries.as_slice() {
        [one] => *one,
        [] => {
            return Err(SspError::Coupling(format!(
                "no component has its '{slot_1}' driven by a pantograph"
            )));
        }
        _ => {
            return Err(SspError::Coupling(format!(
                "more than one component has a '{slot_1}' input driven"
            )));
        }
    };
    let found = pantographs(&package, &catenary.name)?;
    for c in &package.components {
        if c.name != catenary.name && !found.iter().any(|(p, _)| *p == c.name) {
            return Err(SspError::Coupling(format!(
                "component '{}' is neither the catenary nor one of its pantographs",
                c.name
            )));
        }
    }

    let mut scenario = scenario(path, &package, catenary, &found, &fmu_of, &root, options)?;

    // The FMUs have the interfaces they are coupled through (as `cosim::run` checks them).
    let md_of = |name: &str| {
        package
            .components
            .iter()
            .position(|c| c.name == name)
            .map(|i| &descriptions[i])
    };
    let interface = |e: contactline_engine::coupling::interface::InterfaceError| {
        SspError::Coupling(e.to_string())
    };
    if let Some(md) = md_of(&catenary.name) {
        contactline_engine::coupling::interface::resolve_catenary(
            md,
            &catenary.name,
            &scenario.catenary.variables,
            found.len(),
        )
        .map_err(interface)?;
    }
    for (name, names) in &found {
        if let Some(md) = md_of(name) {
            contactline_engine::coupling::interface::resolve_pantograph(md, name, names)
                .map_err(interface)?;
        }
    }
    if let Some(catenary_md) = md_of(&catenary.name) {
        let pantographs: Vec<_> = found
            .iter()
            .filter_map(|(name, names)| md_of(name).map(|md| (name.as_str(), md, names)))
            .collect();
        super::roles::check((&catenary.name, catenary_md), &pantographs)?;
        let mut units: Vec<(Option<usize>, &ModelDescription)> = vec![(None, catenary_md)];
        units.extend(
            found
                .iter()
                .enumerate()
                .filter_map(|(i, (name, _))| md_of(name).map(|md| (Some(i), md))),
        );
        take_over_speeds(&mut scenario, &units, package.run.is_some())?;
    }

    // The connections are exactly the host's coupling of these units.
    let unit_name = |subsystem: Subsystem| match subsystem {
        Subsystem::Catenary => catenary.name.clone(),
        Subsystem::Pantograph(i) => found[i].0.clone(),
    };
    let mut expected: Vec<Connection> = plan::scenario_connections(&scenario)
        .into_iter()
        .map(|c| Connection {
            start_element: Some(unit_name(c.from.subsystem)),
            start_connector: c.from.variable,
            end_element: Some(unit_name(c.to.subsystem)),
            end_connector: c.to.variable,
        })
        .collect();
    let mut given = package.connections.clone();
    expected.sort();
    given.sort();
    if let Some(extra) = given.iter().find(|c| !expected.contains(c)) {
        return Err(SspError::Coupling(format!(
            "connection {extra} is not part of the coupling"
        )));
    }
    if let Some(missing) = expected.iter().find(|c| !given.contains(c)) {
        return Err(SspError::Coupling(format!(
            "connection {missing} is missing"
        )));
    }
    Ok(Imported {
        scenario,
        package,
        unpacked,
        _lock: lock,
    })
}

/// One speed runs: every speed parameter (m/s) of the package's parameter sets must be the
/// scenario's speed (the annotation's), and is then left to the host, which sets it from the
/// scenario's speed as for a TOML scenario, so `--speed` changes what runs, not only the
/// report. `units`: (pantograph index or None for the catenary, its model description).
/// Without our annotation (`stated` false) the speed was read from the catenary's parameter
/// itself; the parameters are then kept, so the run is the package's to the last bit, and
/// `run --speed` is refused.
fn take_over_speeds(
    scenario: &mut Scenario,
    units: &[(Option<usize>, &ModelDescription)],
    stated: bool,
) -> Result<(), SspError> {
    let v = scenario.speed_m_s();
    for &(index, md) in units {
        let (component, name, parameters) = match index {
            None => (
                "catenary".to_string(),
                scenario.catenary.variables.speed.clone(),
                &mut scenario.catenary.parameters,
            ),
            Some(i) => (
                format!("pantograph '{}'", scenario.pantographs[i].name),
                plan::PANTOGRAPH_SPEED.to_string(),
                &mut scenario.pantographs[i].parameters,
            ),
        };
        let in_m_s = md
            .variable(&name)
            .is_some_and(|var| var.unit.as_deref().is_none_or(|u| u == "m/s"));
        if !in_m_s {
            continue;
        }
        if let Some(Value::Real(given)) = parameters.get(&name) {
            if (given - v).abs() > 1e-9 * v.abs().max(1.0) {
                return Err(SspError::Coupling(format!(
                    "the {component}'s parameter '{name}' = {} m/s ({} km/h) disagrees with the \
                     package's speed {} km/h; a package states one speed",
                    crate::number::Compact(*given),
                    crate::number::Compact(given * 3.6),
                    crate::number::Compact(scenario.simulation.speed_kmh)
                )));
            }
            if stated {
                parameters.remove(&name);
            }
        }
    }
    Ok(())
}

fn unspecified(what: &str, flag: &str) -> SspError {
    SspError::Unspecified(format!(
        "the package does not give {what} (no {} annotation): give {flag}",
        super::RUN_ANNOTATION
    ))
}

fn scenario(
    path: &Path,
    package: &Package,
    catenary: &Component,
    found: &[(String, PantographNames)],
    fmu_of: &dyn Fn(&str) -> Option<PathBuf>,
    root: &Path,
    options: &ImportOptions,
) -> Result<Scenario, SspError> {
    let names = CatenaryNames::default();
    let parameters =
        |c: &Component| -> BTreeMap<String, Value> { c.parameters.iter().cloned().collect() };
    let mut catenary_parameters = parameters(catenary);
    // A line file inside the package is named relative to the package root.
    if let Some(Value::Text(line)) = catenary_parameters.get_mut(LINE_PARAMETER)
        && let Ok(file) = inside(root, line, "line")
        && file.is_file()
    {
        *line = file.display().to_string();
    }
    let run = package.run.as_ref();
    let speed_kmh = match run {
        Some(run) => run.speed_kmh,
        None => real_parameter(&catenary_parameters, &names.speed)
            .map(|v| v * 3.6)
            .ok_or_else(|| {
                SspError::Unspecified(format!(
                    "the package gives no train speed (neither the {} annotation nor a Real \
                     catenary parameter '{}')",
                    super::RUN_ANNOTATION,
                    names.speed
                ))
            })?,
    };
    // One speed: a parameter set and the annotation that disagree are refused.
    if let (Some(run), Some(v)) = (run, real_parameter(&catenary_parameters, &names.speed))
        && (v * 3.6 - run.speed_kmh).abs() > 1e-9 * run.speed_kmh.abs().max(1.0)
    {
        return Err(SspError::Invalid {
            file: SSD_FILE.into(),
            place: format!("ssc:Annotation type=\"{}\"", super::RUN_ANNOTATION),
            problem: format!(
                "speedKmh = {} disagrees with the catenary parameter '{}' = {} m/s ({} km/h) \
                 of its parameter set; a package states one speed",
                crate::number::Compact(run.speed_kmh),
                names.speed,
                crate::number::Compact(v),
                crate::number::Compact(v * 3.6)
            ),
        });
    }
    let step_s = package
        .step_size
        .or(options.step_s)
        .ok_or_else(|| unspecified("the communication step", "--step S"))?;
    let stop_time_s = package.stop_time.ok_or_else(|| {
        SspError::Unspecified("the package has no DefaultExperiment stopTime".into())
    })?;
    let (start_m, end_m) = match (options.analysis, run) {
        (Some(section), _) => section,
        (None, Some(run)) => (run.analysis_start_m, run.analysis_end_m),
        (None, None) => {
            return Err(unspecified(
                "the analysis section",
                "--analysis-start M --analysis-end M",
            ));
        }
    };
    let choice = |text: &str, what: &str| SspError::Invalid {
        file: SSD_FILE.into(),
        place: format!("ssc:Annotation type=\"{}\"", super::RUN_ANNOTATION),
        problem: format!("unknown {what} '{text}'"),
    };
    let (master, hold, filter) = match run {
        Some(run) => (
            MasterKind::from_str(&run.master, false).map_err(|_| choice(&run.master, "master"))?,
            crate::scenario::Hold::from_str(&run.hold, false)
                .map_err(|_| choice(&run.hold, "hold"))?,
            FilterKind::from_str(&run.filter, false).map_err(|_| choice(&run.filter, "filter"))?,
        ),
        None => Default::default(),
    };
    // Start positions from the catenary's offsets (the run sets them again from these).
    let offsets: Vec<Option<f64>> = (1..=found.len())
        .map(|i| real_parameter(&catenary_parameters, &indexed(&names.offset, "{i}", i)))
        .collect();
    let leading = offsets.first().copied().flatten();
    let pantographs = found
        .iter()
        .enumerate()
        .map(|(i, (name, variables))| {
            let component = package.component(name).ok_or_else(|| {
                SspError::Coupling(format!("pantograph '{name}' is not a component"))
            })?;
            Ok(Pantograph {
                name: name.clone(),
                fmu: fmu_of(name).unwrap_or_default(),
                behind_m: match (leading, offsets[i]) {
                    (Some(first), Some(x)) => Some(first - x),
                    _ => None,
                },
                parameter_file: None,
                parameters: parameters(component),
                variables: variables.clone(),
            })
        })
        .collect::<Result<Vec<_>, SspError>>()?;
    let stem = path
        .file_stem()
        .map_or("ssp".into(), |s| s.to_string_lossy().into_owned());
    let scenario = Scenario {
        title: run.map_or_else(|| package.name.clone(), |r| r.title.clone()),
        simulation: Simulation {
            speed_kmh,
            start_time_s: package.start_time.unwrap_or(0.0),
            stop_time_s,
            step_s,
            master,
            hold,
            iteration: Default::default(),
        },
        catenary: Catenary {
            fmu: fmu_of(&catenary.name).unwrap_or_default(),
            parameters: catenary_parameters,
            variables: names,
        },
        pantographs,
        train: Train {
            leading_start_m: leading,
            ..Train::default()
        },
        analysis: Analysis {
            start_m,
            end_m,
            filter,
            span_length_m: None,
            first_support_m: 0.0,
        },
        output: Output {
            dir: PathBuf::from("out").join(stem),
        },
        compare: None,
    };
    scenario.validate(&path.display().to_string())?;
    Ok(scenario)
}
