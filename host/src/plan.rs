//! The coupling by name: which variable of which subsystem drives which input, and the parameter
//! values the host sets before initialisation. The one table that the co-simulation run
//! (`cosim::run`, which resolves the names to value references) and the SSP export
//! (`ssp::export`, which writes them as connections and parameter sets) both read.

use contactline_engine::coupling::names::{CatenaryNames, PantographNames};
use contactline_engine::fmi::Value;
use contactline_engine::fmi::model_description::ModelDescription;

use crate::scenario::Scenario;

use contactline_engine::coupling::interface::{CatenaryPorts, indexed};
use contactline_engine::coupling::system::Quantity;

/// One subsystem of the coupled system (a co-simulation unit: one FMU of the run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Subsystem {
    /// The catenary FMU (slave 0 of the run).
    Catenary,
    /// Pantograph `i` (0-based, leading first; slave i + 1 of the run).
    Pantograph(usize),
}

impl Subsystem {
    /// Index of the subsystem in the run's slave list.
    pub fn slave(self) -> usize {
        match self {
            Subsystem::Catenary => 0,
            Subsystem::Pantograph(i) => i + 1,
        }
    }
}

/// A variable of one subsystem, by name.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Endpoint {
    /// The subsystem.
    pub subsystem: Subsystem,
    /// Variable name in that subsystem's FMU.
    pub variable: String,
}

/// Output `from` drives input `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedConnection {
    /// Source output.
    pub from: Endpoint,
    /// Target input.
    pub to: Endpoint,
    /// What it carries (connection indices in [`Quantity::Velocity`] refer to the returned list).
    pub quantity: Quantity,
}

fn endpoint(subsystem: Subsystem, variable: &str) -> Endpoint {
    Endpoint {
        subsystem,
        variable: variable.to_string(),
    }
}

/// Every connection of the catenary with `pantographs` (their variable names, leading first):
/// per pantograph i, the catenary's contact force to the pantograph, the pantograph's head
/// position and head velocity to catenary slot i + 1.
pub fn connections(
    catenary: &CatenaryNames,
    pantographs: &[&PantographNames],
) -> Vec<NamedConnection> {
    let mut list = Vec::with_capacity(3 * pantographs.len());
    for (i, names) in pantographs.iter().enumerate() {
        let slot = |pattern: &str| indexed(pattern, "{i}", i + 1);
        let pantograph = Subsystem::Pantograph(i);
        list.push(NamedConnection {
            from: endpoint(Subsystem::Catenary, &slot(&catenary.contact_force)),
            to: endpoint(pantograph, &names.contact_force),
            quantity: Quantity::Force,
        });
        let position = list.len();
        list.push(NamedConnection {
            from: endpoint(pantograph, &names.head_position),
            to: endpoint(Subsystem::Catenary, &slot(&catenary.head_position)),
            quantity: Quantity::Position,
        });
        list.push(NamedConnection {
            from: endpoint(pantograph, &names.head_velocity),
            to: endpoint(Subsystem::Catenary, &slot(&catenary.head_velocity)),
            quantity: Quantity::Velocity { position },
        });
    }
    list
}

/// Where pantograph `index`'s connections are in the list of [`connections`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PantographLinks {
    /// The catenary's contact force to the pantograph.
    pub force: usize,
    /// The pantograph's head position to the catenary.
    pub position: usize,
    /// The pantograph's head velocity to the catenary.
    pub velocity: usize,
}

/// The indices of pantograph `index`'s connections in the list of [`connections`] (three per
/// pantograph, in the order they are pushed there).
pub fn pantograph_links(index: usize) -> PantographLinks {
    PantographLinks {
        force: 3 * index,
        position: 3 * index + 1,
        velocity: 3 * index + 2,
    }
}

/// The connections of `scenario`.
pub fn scenario_connections(scenario: &Scenario) -> Vec<NamedConnection> {
    let names: Vec<&PantographNames> = scenario.pantographs.iter().map(|p| &p.variables).collect();
    connections(&scenario.catenary.variables, &names)
}

/// Whether `md` has `name` declared in m/s or without unit (a speed in another unit is left
/// alone rather than set wrongly).
fn speed_in_m_s(md: &ModelDescription, name: &str) -> bool {
    md.variable(name)
        .is_some_and(|v| v.unit.as_deref().is_none_or(|u| u == "m/s"))
}

/// Name of the optional pantograph speed parameter.
pub const PANTOGRAPH_SPEED: &str = "speed";

/// The values the host sets on pantograph `index` (FMU description `md`) before
/// initialisation, in order: the train speed (if it has a `speed` in m/s), then the scenario's
/// parameters.
pub fn pantograph_parameters(
    scenario: &Scenario,
    index: usize,
    md: &ModelDescription,
) -> Vec<(String, Value)> {
    let mut values = Vec::new();
    if speed_in_m_s(md, PANTOGRAPH_SPEED) {
        values.push((
            PANTOGRAPH_SPEED.to_string(),
            Value::Real(scenario.speed_m_s()),
        ));
    }
    let p = &scenario.pantographs[index];
    values.extend(p.parameters.iter().map(|(k, v)| (k.clone(), v.clone())));
    values
}

/// The values the host sets on the catenary before initialisation, in order: speed, number of
/// pantographs, their start positions, the internal time step (= the communication step unless
/// the scenario sets it), each pantograph's static contact force (`static_forces[i]`, read from
/// the pantograph in initialisation mode, unless the scenario sets it), then the scenario's
/// catenary parameters. Parameters the catenary does not have are skipped.
pub fn catenary_parameters(
    scenario: &Scenario,
    ports: &CatenaryPorts,
    md: &ModelDescription,
    static_forces: &[Option<f64>],
) -> Vec<(String, Value)> {
    let explicit = &scenario.catenary.parameters;
    let mut values = Vec::new();
    if let Some(name) = ports.speed.as_deref()
        && speed_in_m_s(md, name)
    {
        values.push((name.to_string(), Value::Real(scenario.speed_m_s())));
    }
    if let Some(name) = ports.pantograph_count.as_deref() {
        values.push((
            name.to_string(),
            Value::Integer(scenario.pantographs.len() as i64),
        ));
    }
    for (slot, x) in ports.slots.iter().zip(scenario.start_positions_m()) {
        if let Some(name) = slot.offset.as_deref() {
            values.push((name.to_string(), Value::Real(x)));
        }
    }
    if let Some(name) = ports.time_step.as_deref()
        && !explicit.contains_key(name)
    {
        values.push((name.to_string(), Value::Real(scenario.simulation.step_s)));
    }
    for (slot, force) in ports.slots.iter().zip(static_forces) {
        if let (Some(name), Some(force)) = (slot.static_force.as_deref(), force)
            && !explicit.contains_key(name)
        {
            values.push((name.to_string(), Value::Real(*force)));
        }
    }
    values.extend(explicit.iter().map(|(k, v)| (k.clone(), v.clone())));
    values
}
