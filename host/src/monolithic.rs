//! The monolithic reference run: the catenary model (`catenary::simulation`) and the EN 50318
//! three-mass pantograph model (`pantograph-lumped`) solved together in one process, without
//! FMI — the yardstick for the co-simulation error (docs/cosimulation.md).
//!
//! The entry point is [`run`]; [`run_with`] is the same run with a [`Customise`] that may change
//! the catenary's set-up beyond what the scenario names (`contactline validate`: mesh, steady
//! arms) and sees the simulation once it is set up. It accepts the Catenary FMU's parameter
//! names (`catenary::parameters`: `line`, `contact_stiffness`, tensions, Rayleigh damping,
//! `time_step`, `model`, `newton_relative_tolerance`, with the same checks), and for each
//! pantograph the
//! PantographLumped parameter names (`m1`…`m3`, `k1`…`k3`, `c1`…`c3`, `static_force`,
//! `aero_coefficient`); anything else is an error, since the FMUs behind the scenario cannot be
//! replaced in-process. The record has the same columns as a co-simulation; the head velocity
//! is the pantograph model's own.
//!
//! The one in-process pantograph model is the lumped one ([`IN_PROCESS_PANTOGRAPH`]); a
//! scenario whose pantograph FMU is another model (its model description's `modelName`) is
//! refused by name, never run with the lumped model in its place. An FMU file that does not
//! exist is taken by its name: `PantographLumped.fmu` (the built-in default's, run by
//! `contactline validate` without built FMUs) is the lumped model, any other is refused.

use catenary::coupling::MonolithicPantograph;
use catenary::line::resolve_line;
use catenary::parameters::{CatenaryParameters, ParameterValue};
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use contactline_engine::fmi::Value;
use contactline_engine::fmi::describe::read_model_description;
use pantograph_lumped::PantographParameters;
use pantograph_lumped_coupling::LumpedPantograph;

use crate::record::{Layout, Progress, RunOutcome, TimeSeries, describe_catenary_model};
use crate::scenario::Scenario;

/// Why the monolithic run cannot be done.
#[derive(Debug, thiserror::Error)]
pub enum MonolithicError {
    /// A scenario parameter has no in-process equivalent.
    #[error("monolithic run: {owner} parameter '{name}' = {value} is not supported in-process")]
    Parameter {
        /// "catenary" or the pantograph name.
        owner: String,
        /// Parameter name.
        name: String,
        /// Its value.
        value: String,
    },
    /// A pantograph FMU is not the model the monolithic run has in-process.
    #[error(
        "monolithic run: pantograph '{pantograph}' is {model} ({fmu}), but the monolithic run \
         has only the lumped pantograph ({IN_PROCESS_PANTOGRAPH}) in-process: run it as a \
         co-simulation (without --monolithic) or give a {IN_PROCESS_PANTOGRAPH} FMU"
    )]
    PantographModel {
        /// The pantograph's name.
        pantograph: String,
        /// Its FMU file.
        fmu: String,
        /// What the FMU is: "model 'NAME'", or why that is not known.
        model: String,
    },
    /// The line, the pantograph parameters or the set-up are invalid.
    #[error("monolithic run: {0}")]
    Setup(String),
    /// The pantographs would leave the line during the run.
    #[error("monolithic run: {0}")]
    Track(#[from] crate::scenario::track::TrackError),
    /// The recorder could not start (e.g. the output file cannot be created).
    #[error("monolithic run: {0}")]
    Output(String),
}

fn number(owner: &str, name: &str, value: &Value) -> Result<f64, MonolithicError> {
    match value {
        Value::Real(v) => Ok(*v),
        Value::Integer(v) => Ok(*v as f64),
        _ => Err(MonolithicError::Parameter {
            owner: owner.to_string(),
            name: name.to_string(),
            value: value.to_string(),
        }),
    }
}

/// The `modelName` of the one pantograph model the monolithic run has in-process, the lumped
/// model (`modelDescription/PantographLumped/FMI2.xml`, `FMI3.xml`).
pub const IN_PROCESS_PANTOGRAPH: &str = "PantographLumped";

/// Refuses pantograph `index` unless its FMU is the [`IN_PROCESS_PANTOGRAPH`] model.
fn check_pantograph_model(scenario: &Scenario, index: usize) -> Result<(), MonolithicError> {
    let p = &scenario.pantographs[index];
    let refuse = |model: String| MonolithicError::PantographModel {
        pantograph: p.name.clone(),
        fmu: p.fmu.display().to_string(),
        model,
    };
    if !p.fmu.exists() {
        return if p.fmu.file_stem().and_then(|s| s.to_str()) == Some(IN_PROCESS_PANTOGRAPH) {
            Ok(())
        } else {
            Err(refuse(
                "a file that does not exist, so its model is not known".into(),
            ))
        };
    }
    let description = read_model_description(&p.fmu)
        .map_err(|e| refuse(format!("an FMU whose model cannot be read: {e}")))?;
    if description.model_name == IN_PROCESS_PANTOGRAPH {
        Ok(())
    } else {
        Err(refuse(format!("model '{}'", description.model_name)))
    }
}

fn pantograph(scenario: &Scenario, index: usize) -> Result<LumpedPantograph, MonolithicError> {
    check_pantograph_model(scenario, index)?;
    let p = &scenario.pantographs[index];
    let mut parameters = PantographParameters {
        speed: scenario.speed_m_s(),
        ..PantographParameters::default()
    };
    for (name, value) in &p.parameters {
        let v = number(&p.name, name, value)?;
        let slot = match name.as_str() {
            "m1" | "m2" | "m3" => {
                &mut parameters.masses[name[1..].parse::<usize>().unwrap_or(1) - 1]
            }
            "k1" | "k2" | "k3" => {
                &mut parameters.stiffnesses[name[1..].parse::<usize>().unwrap_or(1) - 1]
            }
            "c1" | "c2" | "c3" => {
                &mut parameters.dampings[name[1..].parse::<usize>().unwrap_or(1) - 1]
            }
            "static_force" => &mut parameters.static_force,
            "aero_coefficient" => &mut parameters.aero_coefficient,
            _ => {
                return Err(MonolithicError::Parameter {
                    owner: p.name.clone(),
                    name: name.clone(),
                    value: value.to_string(),
                });
            }
        };
        *slot = v;
    }
    LumpedPantograph::try_new(parameters)
        .map_err(|e| MonolithicError::Setup(format!("pantograph '{}': {e}", p.name)))
}

/// What a caller of [`run_with`] changes or sees beyond the scenario; both do nothing by
/// default.
pub trait Customise {
    /// Changes the catenary's configuration after the scenario's parameters are applied and
    /// before the simulation is set up.
    ///
    /// # Errors
    /// A message saying why the change cannot be made (a set-up error).
    fn configure(&mut self, _config: &mut SimulationConfig) -> Result<(), String> {
        Ok(())
    }

    /// Sees the simulation once it is set up (form-found, static start), before the first step.
    fn set_up(&mut self, _simulation: &CatenarySimulation) {}
}

/// The scenario as it is.
struct AsIs;

impl Customise for AsIs {}

/// Runs `scenario` monolithically; a failing step ends the run early (see
/// [`RunOutcome::failure`]).
///
/// # Errors
/// [`MonolithicError`] for parameters without an in-process equivalent or a failed set-up.
pub fn run(
    scenario: &Scenario,
    progress: &mut dyn Progress,
) -> Result<RunOutcome, MonolithicError> {
    run_with(scenario, &mut AsIs, progress)
}

/// [`run`], with `customise` changing the set-up and seeing the simulation.
///
/// # Errors
/// As [`run`]; also what [`Customise::configure`] refuses.
pub fn run_with(
    scenario: &Scenario,
    customise: &mut dyn Customise,
    progress: &mut dyn Progress,
) -> Result<RunOutcome, MonolithicError> {
    let mut pantographs = (0..scenario.pantographs.len())
        .map(|i| pantograph(scenario, i))
        .collect::<Result<Vec<_>, _>>()?;
    // The same names and checks as the Catenary FMU (catenary::parameters); the speed and the
    // time step are the scenario's, as the host sets them on the FMU.
    let mut parameters = CatenaryParameters {
        speed: scenario.speed_m_s(),
        time_step: scenario.simulation.step_s,
        ..CatenaryParameters::default()
    };
    for (name, value) in &scenario.catenary.parameters {
        let value = match value {
            Value::Text(text) => ParameterValue::Text(text),
            other => ParameterValue::Real(number("catenary", name, other)?),
        };
        parameters
            .set(name, value)
            .map_err(|e| MonolithicError::Setup(e.to_string()))?;
    }
    if parameters.time_step != scenario.simulation.step_s {
        return Err(MonolithicError::Setup(format!(
            "catenary time_step = {} s differs from the scenario step {} s: the monolithic run \
             steps catenary and pantograph together once per step",
            parameters.time_step, scenario.simulation.step_s
        )));
    }
    let line_name = &parameters.line;
    let line = resolve_line(line_name)
        .map_err(|e| MonolithicError::Setup(format!("line '{line_name}': {e}")))?;
    if let Some((first, last)) =
        crate::scenario::track::line_extent(line.supports.iter().map(|s| s.x))
    {
        crate::scenario::track::check_line(scenario, first, last)?;
    }
    let placements = scenario
        .start_positions_m()
        .into_iter()
        .zip(&pantographs)
        .map(|(x0, model)| PantographPlacement {
            x0,
            static_force: model.static_contact_force(),
        })
        .collect();
    let mut config = parameters.config(line, placements);
    customise
        .configure(&mut config)
        .map_err(MonolithicError::Setup)?;
    let catenary_model = describe_catenary_model(
        Some(config.model.name()),
        Some(&config.dynamics.relative_tolerance.to_string()),
    );
    let mut sim =
        CatenarySimulation::try_new(&config).map_err(|e| MonolithicError::Setup(e.to_string()))?;
    customise.set_up(&sim);
    let support_x: Vec<f64> = sim.support_positions().to_vec();

    let layout = Layout::new(
        scenario.pantographs.iter().map(|p| (p.name.as_str(), true)),
        support_x.len(),
    );
    let mut series = TimeSeries::with_columns(layout.names.clone());
    let sim_settings = &scenario.simulation;
    let start = sim_settings.start_time_s;
    let row_width = series.names.len();
    let record = |sim: &mut CatenarySimulation,
                  pantographs: &[LumpedPantograph],
                  time: f64,
                  series: &mut TimeSeries| {
        let mut row = vec![0.0; row_width];
        row[0] = time;
        for ((contact, model), columns) in sim
            .contacts()
            .iter()
            .zip(pantographs)
            .zip(&layout.pantographs)
        {
            row[columns.contact_force] = contact.force;
            row[columns.head_position] = model.head_position();
            row[columns.head_velocity] = model.head_velocity();
            row[columns.position] = contact.x;
            if let Some(column) = columns.wire_height {
                row[column] = contact.wire_height;
            }
        }
        for (uplift, &column) in sim.support_uplifts().into_iter().zip(&layout.supports) {
            row[column] = uplift;
        }
        series.push(&row);
        row
    };
    progress
        .start(&series.names)
        .map_err(MonolithicError::Output)?;
    let first_row = record(&mut sim, &pantographs, start, &mut series);
    let total_steps = scenario.step_count();
    let started = std::time::Instant::now();
    let mut completed_steps = 0;
    let mut failure = progress.row(&first_row).err();
    for n in 1..=total_steps {
        if failure.is_none() {
            failure = progress.stop();
        }
        if failure.is_some() {
            break;
        }
        let mut refs: Vec<&mut dyn MonolithicPantograph> = pantographs
            .iter_mut()
            .map(|p| p as &mut dyn MonolithicPantograph)
            .collect();
        if let Err(e) = sim.step_monolithic(&mut refs) {
            failure = Some(format!("monolithic step {n} at t = {} s: {e}", sim.time()));
            break;
        }
        let time = start + n as f64 * sim_settings.step_s;
        let row = record(&mut sim, &pantographs, time, &mut series);
        completed_steps = n;
        progress.step(n, total_steps, time);
        failure = progress.row(&row).err();
    }
    Ok(RunOutcome {
        series,
        supports: layout
            .supports
            .iter()
            .copied()
            .zip(support_x.iter().copied().map(Some))
            .collect(),
        pantographs: layout.pantographs,
        completed_steps,
        total_steps,
        wall_time_s: started.elapsed().as_secs_f64(),
        failure,
        catenary_model,
        catenary_step_times: None,
    })
}
