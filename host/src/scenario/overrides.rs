//! Command-line overrides of a scenario (`contactline run --speed … --pantograph …`).

use std::path::PathBuf;

use crate::stats::band::FilterKind;

use super::{Hold, MasterKind, Pantograph, PantographNames, Scenario, ScenarioError};

/// Values given on the command line; None/empty = keep the scenario's.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// Catenary FMU.
    pub catenary: Option<PathBuf>,
    /// Pantograph FMUs: the list replaces the scenario's FMUs in order; extra entries add
    /// pantographs `[train] pantograph_spacing_m` behind each other; fewer drop the rest.
    pub pantographs: Vec<PathBuf>,
    /// Distance between consecutive pantographs without their own `behind_m`, m.
    pub pantograph_spacing_m: Option<f64>,
    /// Speed, km/h. With a new speed, step or pantograph list the stop time is recomputed so
    /// that the last pantograph reaches the same position as before, in whole steps.
    pub speed_kmh: Option<f64>,
    /// Master.
    pub master: Option<MasterKind>,
    /// Input hold of the explicit masters.
    pub hold: Option<Hold>,
    /// Communication step, s; the stop time is rounded up to a whole number of steps.
    pub step_s: Option<f64>,
    /// Filter kind.
    pub filter: Option<FilterKind>,
    /// Output directory.
    pub out: Option<PathBuf>,
    /// Catenary parameter `model` (`linearised` or `nonlinear`).
    pub catenary_model: Option<String>,
    /// Catenary parameter `newton_relative_tolerance`.
    pub newton_relative_tolerance: Option<f64>,
}

impl Scenario {
    /// Applies `overrides` and re-validates.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] when the result is inconsistent (e.g. a negative speed).
    pub fn apply(&mut self, overrides: &Overrides) -> Result<(), ScenarioError> {
        // Position the rearmost pantograph reaches at the stop time; kept when retiming.
        let rearmost_start = |s: &Scenario| {
            s.start_positions_m()
                .into_iter()
                .fold(f64::INFINITY, f64::min)
        };
        let reach = self.speed_m_s() * (self.simulation.stop_time_s - self.simulation.start_time_s)
            + rearmost_start(self);
        if let Some(path) = &overrides.catenary {
            self.catenary.fmu = path.clone();
        }
        if !overrides.pantographs.is_empty() {
            self.pantographs.truncate(overrides.pantographs.len());
            for (i, path) in overrides.pantographs.iter().enumerate() {
                match self.pantographs.get_mut(i) {
                    Some(p) => p.fmu = path.clone(),
                    None => self.pantographs.push(Pantograph {
                        name: format!("pantograph{}", i + 1),
                        fmu: path.clone(),
                        behind_m: None,
                        parameter_file: None,
                        parameters: Default::default(),
                        variables: PantographNames::default(),
                    }),
                }
            }
        }
        if let Some(spacing) = overrides.pantograph_spacing_m {
            self.train.pantograph_spacing_m = spacing;
        }
        if let Some(speed) = overrides.speed_kmh {
            self.simulation.speed_kmh = speed;
        }
        let duration = (reach - rearmost_start(self)) / self.speed_m_s();
        let sim = &mut self.simulation;
        if let Some(step) = overrides.step_s {
            sim.step_s = step;
        }
        let retimed = overrides.speed_kmh.is_some()
            || overrides.step_s.is_some()
            || overrides.pantograph_spacing_m.is_some()
            || !overrides.pantographs.is_empty();
        if retimed && sim.step_s > 0.0 && duration.is_finite() {
            let steps = (duration / sim.step_s - 1e-9).ceil().max(1.0);
            sim.stop_time_s = sim.start_time_s + steps * sim.step_s;
        }
        if let Some(master) = overrides.master {
            sim.master = master;
        }
        if let Some(hold) = overrides.hold {
            sim.hold = hold;
        }
        if let Some(filter) = overrides.filter {
            self.analysis.filter = filter;
        }
        if let Some(out) = &overrides.out {
            self.output.dir = out.clone();
        }
        if let Some(model) = &overrides.catenary_model {
            self.catenary.parameters.insert(
                contactline_engine::coupling::names::CATENARY_MODEL.into(),
                contactline_engine::fmi::Value::Text(model.clone()),
            );
        }
        if let Some(tolerance) = overrides.newton_relative_tolerance {
            self.catenary.parameters.insert(
                contactline_engine::coupling::names::NEWTON_RELATIVE_TOLERANCE.into(),
                contactline_engine::fmi::Value::Real(tolerance),
            );
        }
        self.validate("(after command-line overrides)")
    }
}
