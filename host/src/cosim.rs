//! One co-simulation run of a scenario: load the FMUs, check their interfaces, set parameters,
//! initialise in static equilibrium, step with the chosen master and record the time series.
//!
//! The entry point is [`run`]. Loading and set-up problems are errors; a failure during
//! stepping is returned inside [`RunOutcome::failure`] together with everything recorded up to
//! that point, so the caller can still write (incomplete) results.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::coupling::interface::{self, CatenaryPorts, InterfaceError, PantographPorts};
use crate::coupling::plan::{self, Endpoint, Unit};
use crate::coupling::system::{Connection, CoupledSystem, Port, Role};
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{Fmu, FmuError, FmuInstance, LoadOptions, Value};
use crate::master::{self, Master, MasterError};
use crate::record::TimeSeries;
use crate::scenario::{MasterKind, Scenario};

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

/// Progress reports during stepping, and where recorded rows and interrupts come from.
pub trait Progress {
    /// Called after step `n` of `total` at simulated time `time` (s).
    fn step(&mut self, n: usize, total: usize, time: f64);

    /// Called once after set-up, before the first step, with the column names of the rows to
    /// come; an error stops the run before stepping (a set-up error).
    ///
    /// # Errors
    /// A message saying what failed (e.g. the output file cannot be created).
    fn start(&mut self, _names: &[String]) -> Result<(), String> {
        Ok(())
    }

    /// Called with every recorded row (t0 first); an error ends the run early as a failure.
    ///
    /// # Errors
    /// A message saying what failed (e.g. the disk is full).
    fn row(&mut self, _row: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// Asked before every step: Some(reason) stops the run there (e.g. an interrupt signal);
    /// the run then ends as a failure with that reason.
    fn stop(&mut self) -> Option<String> {
        None
    }
}

impl<F: FnMut(usize, usize, f64)> Progress for F {
    fn step(&mut self, n: usize, total: usize, time: f64) {
        self(n, total, time)
    }
}

/// Where each pantograph's columns are in the time series.
#[derive(Debug, Clone, PartialEq)]
pub struct PantographColumns {
    /// Pantograph name.
    pub name: String,
    /// Contact force column, N.
    pub contact_force: usize,
    /// Position along the track column, m.
    pub position: usize,
    /// Head position column, m.
    pub head_position: usize,
    /// Wire height column if the catenary provides it, m.
    pub wire_height: Option<usize>,
}

/// The recorded run.
#[derive(Debug)]
pub struct RunOutcome {
    /// Time series at every communication point reached (t0 included).
    pub series: TimeSeries,
    /// Column layout per pantograph.
    pub pantographs: Vec<PantographColumns>,
    /// Support uplift columns (m) with the support position if known (m).
    pub supports: Vec<(usize, Option<f64>)>,
    /// Steps completed.
    pub completed_steps: usize,
    /// Steps requested.
    pub total_steps: usize,
    /// Wall-clock time of the stepping, s.
    pub wall_time_s: f64,
    /// The error that ended the run early, if any.
    pub failure: Option<String>,
    /// The catenary model that ran, as the catenary FMU names it (its `model` parameter:
    /// the scenario's value, else the FMU's start value), with the Newton tolerance of the
    /// nonlinear model; "not declared by the catenary FMU" for an FMU without it.
    pub catenary_model: String,
}

/// How reports name the catenary model of `model` (a `model` parameter value, if any) and
/// the nonlinear model's relative Newton tolerance `tolerance`.
pub fn describe_catenary_model(model: Option<&str>, tolerance: Option<&str>) -> String {
    match (model, tolerance) {
        (None, _) => "not declared by the catenary FMU".into(),
        (Some("nonlinear"), Some(t)) => {
            format!("nonlinear (Newton relative tolerance {t})")
        }
        (Some(m), _) => m.to_string(),
    }
}

/// Options not in the scenario file.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Print the FMUs' log messages.
    pub echo_fmu_log: bool,
    /// Unpack FMUs below this directory (default: the system temp dir).
    pub temp_parent: Option<PathBuf>,
}

/// Optional pantograph output/calculated parameter: the contact force that holds it at its
/// initial position, N.
pub const STATIC_CONTACT_FORCE: &str = "static_contact_force";

/// The catenary FMU parameter choosing its model (`linearised` or `nonlinear`).
pub const CATENARY_MODEL: &str = "model";

/// The catenary FMU parameter of the nonlinear model's relative Newton tolerance.
pub const NEWTON_RELATIVE_TOLERANCE: &str = "newton_relative_tolerance";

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

/// Label of a unit's FMU for errors.
fn slaves_label(scenario: &Scenario, unit: Unit) -> String {
    match unit {
        Unit::Catenary => scenario.catenary.fmu.display().to_string(),
        Unit::Pantograph(i) => scenario.pantographs[i].fmu.display().to_string(),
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
        let slave = endpoint.unit.slave();
        let variable = descriptions[slave]
            .variable(&endpoint.variable)
            .ok_or_else(|| InterfaceError::Missing {
                fmu: slaves_label(scenario, endpoint.unit),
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
            role: planned.role,
        });
    }
    let mut probes = Vec::new();
    let mut names = vec!["time_s".to_string()];
    let mut columns = Vec::new();
    let mut probe_columns: Vec<usize> = Vec::new();
    for (i, p) in scenario.pantographs.iter().enumerate() {
        let slot = &catenary_ports.slots[i];
        // plan::connections lists force, position and velocity for each pantograph in turn.
        let force_connection = 3 * i;
        let position_connection = 3 * i + 1;
        debug_assert_eq!(connections[force_connection].role, Role::Force);
        debug_assert_eq!(connections[position_connection].role, Role::Position);
        let base = names.len();
        names.push(format!("{}.contact_force_N", p.name));
        names.push(format!("{}.head_position_m", p.name));
        names.push(format!("{}.head_velocity_m_s", p.name));
        names.push(format!("{}.x_m", p.name));
        if let Some(wire) = &slot.wire_height {
            probe_columns.push(names.len());
            names.push(format!("{}.wire_height_m", p.name));
            probes.push(port(0, wire));
        }
        if let Some(position) = &slot.position {
            probes.push(port(0, position));
            probe_columns.push(base + 3);
        }
        columns.push((
            force_connection,
            position_connection,
            base,
            start_positions[i],
            slot.position.is_some(),
        ));
    }
    let mut support_columns = Vec::new();
    for (j, uplift) in catenary_ports.support_uplifts.iter().enumerate() {
        let column = names.len();
        names.push(format!("support[{}].uplift_m", j + 1));
        probes.push(port(0, uplift));
        probe_columns.push(column);
        support_columns.push(column);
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
    support_positions.resize(support_columns.len(), None);
    // A catenary with a fixed number of support slots reports x = 0 for unused ones.
    let supports: Vec<(usize, Option<f64>)> = support_columns
        .into_iter()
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

    let mut series = TimeSeries::with_columns(names);
    let row_width = series.names.len();
    let record = |system: &CoupledSystem<FmuInstance>, time: f64, series: &mut TimeSeries| {
        let mut row = vec![0.0; row_width];
        row[0] = time;
        for &(force, position, base, start_x, has_position) in &columns {
            row[base] = system.connection_value(force);
            row[base + 1] = system.connection_value(position);
            row[base + 2] = system.connection_value(position + 1);
            if !has_position {
                row[base + 3] = start_x + speed * (time - sim.start_time_s);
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
    let pantographs = scenario
        .pantographs
        .iter()
        .zip(&columns)
        .enumerate()
        .map(|(i, (p, &(_, _, base, _, _)))| PantographColumns {
            name: p.name.clone(),
            contact_force: base,
            head_position: base + 1,
            position: base + 3,
            wire_height: catenary_ports.slots[i]
                .wire_height
                .as_ref()
                .map(|_| base + 4),
        })
        .collect();
    Ok(RunOutcome {
        series,
        pantographs,
        supports,
        completed_steps,
        total_steps,
        wall_time_s,
        failure,
        catenary_model,
    })
}
