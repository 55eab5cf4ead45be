//! One co-simulation run of a scenario: load the FMUs, check their interfaces, set parameters,
//! initialise in static equilibrium, step with the chosen master and record the time series.
//!
//! The entry point is [`run`]. Loading and set-up problems are errors; a failure during
//! stepping is returned inside [`RunOutcome::failure`] together with everything recorded up to
//! that point, so the caller can still write (incomplete) results.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use contactline_engine::coupling::interface::{
    self, CatenaryPorts, InterfaceError, PantographPorts,
};
use contactline_engine::coupling::names::{
    CATENARY_MODEL, NEWTON_RELATIVE_TOLERANCE, STATIC_CONTACT_FORCE,
};
use contactline_engine::coupling::system::{Connection, CoupledSystem, Port, Quantity};
use contactline_engine::fmi::model_description::ModelDescription;
use contactline_engine::fmi::{Fmu, FmuError, FmuInstance, LoadOptions, Value};
use contactline_engine::master::settings::MasterKind;
use contactline_engine::master::{self, Master, MasterError};

use crate::plan::{self, Endpoint, Subsystem};
use crate::record::{Layout, Progress, RunOutcome, TimeSeries, describe_catenary_model};
use crate::scenario::Scenario;

/// Set-up failures (before the first step).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// An FMU file named in the scenario does not exist.
    #[error("{role} FMU not found: {path}{hint}")]
    MissingFmu {
        /// "catenary" or "pantograph 'name'".
        role: String,
        /// The path looked at.
        path: PathBuf,
        /// How to get it.
        hint: String,
    },
    /// Loading or calling an FMU failed.
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// An FMU lacks the interface it is used for.
    #[error(transparent)]
    Interface(#[from] InterfaceError),
    /// Initialisation exchange failed.
    #[error("initialisation: {0}")]
    Initialization(Box<MasterError>),
    /// The pantographs would leave the line during the run.
    #[error(transparent)]
    Track(#[from] crate::scenario::track::TrackError),
    /// The recorder could not start (e.g. the output file cannot be created).
    #[error("{0}")]
    Output(String),
    /// The catenary refused its internal step, which the host sets to the communication step.
    #[error(
        "communication step {step} s: the catenary integrates with the communication step \
         (its parameter '{name}' is set to it unless [catenary.parameters] sets it) and refused \
         it: {source}",
        step = crate::number::Compact(*.step_s)
    )]
    CatenaryStep {
        /// The communication step, s.
        step_s: f64,
        /// The catenary's time-step parameter.
        name: String,
        /// The FMU's refusal.
        source: Box<FmuError>,
    },
}

/// Options not in the scenario file.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Print the FMUs' log messages.
    pub echo_fmu_log: bool,
    /// Unpack FMUs below this directory (default: the system temp dir).
    pub temp_parent: Option<PathBuf>,
}

fn hint_for(path: &Path) -> String {
    let is_ours = path.components().any(|c| c.as_os_str() == "fmu")
        && path.components().any(|c| c.as_os_str() == "target");
    if is_ours {
        " (build the FMUs with `cargo xtask fmus`)".to_string()
    } else {
        String::new()
    }
}

fn load(
    cache: &mut HashMap<PathBuf, Fmu>,
    path: &Path,
    role: String,
    options: &LoadOptions,
) -> Result<Fmu, RunError> {
    if let Some(fmu) = cache.get(path) {
        return Ok(fmu.clone());
    }
    // Only a missing file is "not found"; a device, a FIFO or a directory is named for what it
    // is by the loader (`input_file::open_regular`).
    if !path.exists() {
        return Err(RunError::MissingFmu {
            role,
            path: path.to_path_buf(),
            hint: hint_for(path),
        });
    }
    let fmu = Fmu::load(path, options)?;
    cache.insert(path.to_path_buf(), fmu.clone());
    Ok(fmu)
}

fn port(slave: usize, (name, reference): &(String, u32)) -> Port {
    Port {
        slave,
        reference: *reference,
        name: name.clone(),
    }
}

/// The FMUs of a scenario, loaded, with their interfaces checked.
pub struct LoadedSystem {
    /// The catenary FMU.
    pub catenary: Fmu,
    /// The pantograph FMUs, leading first (one FMU loaded once however often it is used).
    pub pantographs: Vec<Fmu>,
    /// The catenary's interface for the scenario's pantographs.
    pub catenary_ports: CatenaryPorts,
    /// Each pantograph's interface.
    pub pantograph_ports: Vec<PantographPorts>,
}

/// Loads the scenario's FMUs and checks their interfaces.
///
/// # Errors
/// A missing or unloadable FMU, or one without the interface it is used for.
pub fn load_system(scenario: &Scenario, options: &RunOptions) -> Result<LoadedSystem, RunError> {
    let load_options = LoadOptions {
        temp_parent: options.temp_parent.clone(),
        ..LoadOptions::default()
    };
    let mut cache = HashMap::new();
    let catenary = load(
        &mut cache,
        &scenario.catenary.fmu,
        "catenary".into(),
        &load_options,
    )?;
    let mut pantographs = Vec::new();
    for p in &scenario.pantographs {
        pantographs.push(load(
            &mut cache,
            &p.fmu,
            format!("pantograph '{}'", p.name),
            &load_options,
        )?);
    }
    let catenary_ports = interface::resolve_catenary(
        catenary.description(),
        &scenario.catenary.fmu.display().to_string(),
        &scenario.catenary.variables,
        scenario.pantographs.len(),
    )?;
    let mut pantograph_ports = Vec::new();
    for (p, fmu) in scenario.pantographs.iter().zip(&pantographs) {
        pantograph_ports.push(interface::resolve_pantograph(
            fmu.description(),
            &p.fmu.display().to_string(),
            &p.variables,
        )?);
    }
    Ok(LoadedSystem {
        catenary,
        pantographs,
        catenary_ports,
        pantograph_ports,
    })
}

/// Instantiates every pantograph, sets its parameters ([`plan::pantograph_parameters`]),
/// enters initialisation and reads its [`STATIC_CONTACT_FORCE`] if it has one (the force the
/// catenary starts in equilibrium under).
///
/// # Errors
/// Whatever the FMUs report.
pub fn start_pantographs(
    loaded: &LoadedSystem,
    scenario: &Scenario,
    echo_fmu_log: bool,
) -> Result<(Vec<FmuInstance>, Vec<Option<f64>>), RunError> {
    let sim = &scenario.simulation;
    let mut instances = Vec::new();
    let mut static_forces = Vec::new();
    for (i, (p, fmu)) in scenario
        .pantographs
        .iter()
        .zip(&loaded.pantographs)
        .enumerate()
    {
        let mut instance = fmu.instantiate(&p.name, echo_fmu_log)?;
        for (name, value) in plan::pantograph_parameters(scenario, i, fmu.description()) {
            instance.set_value(&name, &value)?;
        }
        instance.enter_initialization(sim.start_time_s, Some(sim.stop_time_s))?;
        static_forces.push(
            if instance
                .description()
                .variable(STATIC_CONTACT_FORCE)
                .is_some()
            {
                Some(instance.get_f64_by_name(STATIC_CONTACT_FORCE)?)
            } else {
                None
            },
        );
        instances.push(instance);
    }
    Ok((instances, static_forces))
}

/// Label of a subsystem's FMU for errors.
fn slaves_label(scenario: &Scenario, subsystem: Subsystem) -> String {
    match subsystem {
        Subsystem::Catenary => scenario.catenary.fmu.display().to_string(),
        Subsystem::Pantograph(i) => scenario.pantographs[i].fmu.display().to_string(),
    }
}

/// Runs `scenario`; see the module doc for what is an error and what a failure.
///
/// # Errors
/// [`RunError`] for problems before the first step.
pub fn run(
    scenario: &Scenario,
    options: &RunOptions,
    progress: &mut dyn Progress,
) -> Result<RunOutcome, RunError> {
    let loaded = load_system(scenario, options)?;
    let catenary_ports = &loaded.catenary_ports;

    // Instantiate and parameterise (before initialisation mode); the catenary starts in
    // equilibrium under the pantographs' static contact forces.
    let speed = scenario.speed_m_s();
    let sim = &scenario.simulation;
    let start_positions = scenario.start_positions_m();
    let mut catenary = loaded
        .catenary
        .instantiate("catenary", options.echo_fmu_log)?;
    let (pantographs, static_forces) = start_pantographs(&loaded, scenario, options.echo_fmu_log)?;
    for (name, value) in plan::catenary_parameters(
        scenario,
        catenary_ports,
        loaded.catenary.description(),
        &static_forces,
    ) {
        // The catenary integrates with the communication step (as the monolithic run does),
        // unless the scenario says otherwise; a refusal of the step the host chose says so.
        let chosen_step = catenary_ports.time_step.as_deref() == Some(name.as_str())
            && !scenario.catenary.parameters.contains_key(&name);
        match catenary.set_value(&name, &value) {
            Err(source) if chosen_step => {
                return Err(RunError::CatenaryStep {
                    step_s: sim.step_s,
                    name,
                    source: Box::new(source),
                });
            }
            other => other?,
        }
    }
    let declared = |name: &str| -> Option<String> {
        match scenario.catenary.parameters.get(name) {
            Some(Value::Text(text)) => Some(text.clone()),
            Some(other) => Some(other.to_string()),
            None => catenary
                .description()
                .variable(name)
                .and_then(|v| v.start.clone()),
        }
    };
    let catenary_model = describe_catenary_model(
        declared(CATENARY_MODEL).as_deref(),
        declared(NEWTON_RELATIVE_TOLERANCE).as_deref(),
    );
    catenary.enter_initialization(sim.start_time_s, Some(sim.stop_time_s))?;
    let mut slaves = vec![catenary];
    slaves.extend(pantographs);

    // Connections (the coupling table of `plan`, names resolved to value references) and
    // probes.
    let descriptions: Vec<&ModelDescription> = std::iter::once(&loaded.catenary)
        .chain(&loaded.pantographs)
        .map(Fmu::description)
        .collect();
    let port_of = |endpoint: &Endpoint| -> Result<Port, RunError> {
        let slave = endpoint.subsystem.slave();
        let variable = descriptions[slave]
            .variable(&endpoint.variable)
            .ok_or_else(|| InterfaceError::Missing {
                fmu: slaves_label(scenario, endpoint.subsystem),
                interface: "coupling",
                name: endpoint.variable.clone(),
                meaning: "connected variable",
            })?;
        Ok(Port {
            slave,
            reference: variable.value_reference,
            name: endpoint.variable.clone(),
        })
    };
    let mut connections = Vec::new();
    for planned in plan::scenario_connections(scenario) {
        connections.push(Connection {
            from: port_of(&planned.from)?,
            to: port_of(&planned.to)?,
            quantity: planned.quantity,
        });
    }
    let layout = Layout::new(
        scenario
            .pantographs
            .iter()
            .zip(&catenary_ports.slots)
            .map(|(p, slot)| (p.name.as_str(), slot.wire_height.is_some())),
        catenary_ports.support_uplifts.len(),
    );
    // Probes in order: per pantograph its wire height and contact position where the
    // catenary gives them, then every support uplift; probe_columns[k] is probe k's column.
    let mut probes = Vec::new();
    let mut probe_columns: Vec<usize> = Vec::new();
    for (i, (slot, columns)) in catenary_ports
        .slots
        .iter()
        .zip(&layout.pantographs)
        .enumerate()
    {
        let links = plan::pantograph_links(i);
        debug_assert_eq!(connections[links.force].quantity, Quantity::Force);
        debug_assert_eq!(connections[links.position].quantity, Quantity::Position);
        if let (Some(wire), Some(column)) = (&slot.wire_height, columns.wire_height) {
            probes.push(port(0, wire));
            probe_columns.push(column);
        }
        if let Some(position) = &slot.position {
            probes.push(port(0, position));
            probe_columns.push(columns.position);
        }
    }
    for (uplift, &column) in catenary_ports.support_uplifts.iter().zip(&layout.supports) {
        probes.push(port(0, uplift));
        probe_columns.push(column);
    }
    let mut system = CoupledSystem::new(slaves, connections, probes);
    let order: Vec<usize> = (0..system.slaves.len()).collect();
    master::initialize(&mut system, &order, sim.start_time_s)
        .map_err(|e| RunError::Initialization(Box::new(e)))?;
    for slave in &mut system.slaves {
        slave.exit_initialization()?;
    }
    system.refresh_all(sim.start_time_s).map_err(|source| {
        RunError::Initialization(Box::new(MasterError::System {
            time: sim.start_time_s,
            source,
        }))
    })?;
    let mut support_positions = Vec::new();
    for name in &catenary_ports.support_positions {
        support_positions.push(system.slaves[0].get_f64_by_name(name).ok());
    }
    support_positions.resize(layout.supports.len(), None);
    // A catenary with a fixed number of support slots reports x = 0 for unused ones.
    let supports: Vec<(usize, Option<f64>)> = layout
        .supports
        .iter()
        .copied()
        .zip(support_positions)
        .enumerate()
        .filter(|(j, (_, x))| *j == 0 || *x != Some(0.0))
        .map(|(_, support)| support)
        .collect();
    // Stop before the first step when a pantograph would leave the line.
    if let Some((first, last)) =
        crate::scenario::track::line_extent(supports.iter().filter_map(|s| s.1))
    {
        crate::scenario::track::check_line(scenario, first, last)?;
    }

    let mut series = TimeSeries::with_columns(layout.names.clone());
    let row_width = series.names.len();
    let record = |system: &CoupledSystem<FmuInstance>, time: f64, series: &mut TimeSeries| {
        let mut row = vec![0.0; row_width];
        row[0] = time;
        for (i, columns) in layout.pantographs.iter().enumerate() {
            let links = plan::pantograph_links(i);
            row[columns.contact_force] = system.connection_value(links.force);
            row[columns.head_position] = system.connection_value(links.position);
            row[columns.head_velocity] = system.connection_value(links.velocity);
            if catenary_ports.slots[i].position.is_none() {
                row[columns.position] = start_positions[i] + speed * (time - sim.start_time_s);
            }
        }
        for (probe, &column) in probe_columns.iter().enumerate() {
            row[column] = system.probe_value(probe);
        }
        series.push(&row);
        row
    };
    progress.start(&series.names).map_err(RunError::Output)?;
    let first_row = record(&system, sim.start_time_s, &mut series);
    let mut failure = progress.row(&first_row).err();

    let master = match sim.master {
        MasterKind::Jacobi => Master::Jacobi { hold: sim.hold },
        MasterKind::GaussSeidel => Master::GaussSeidel {
            order,
            hold: sim.hold,
        },
        MasterKind::Iterative => Master::Iterative(sim.iteration.clone()),
    };
    let total_steps = scenario.step_count();
    let mut completed_steps = 0;
    let started = Instant::now();
    if failure.is_none() {
        failure = progress.stop();
    }
    if failure.is_none() {
        let result = master::run_steps(
            &master,
            &mut system,
            sim.start_time_s,
            sim.step_s,
            total_steps,
            |system, n, time, _| {
                let row = record(system, time, &mut series);
                completed_steps = n;
                progress.step(n, total_steps, time);
                failure = progress.row(&row).err();
                if failure.is_none() && n < total_steps {
                    failure = progress.stop();
                }
                failure.is_none()
            },
        );
        if let Err(error) = result {
            failure = Some(error.to_string());
        }
    }
    let wall_time_s = started.elapsed().as_secs_f64();
    Ok(RunOutcome {
        series,
        pantographs: layout.pantographs,
        supports,
        completed_steps,
        total_steps,
        wall_time_s,
        failure,
        catenary_model,
        catenary_step_times: system.slaves[0].step_times().summary(),
    })
}
