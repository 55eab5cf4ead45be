//! `stats.json`: the statistics of one run, one typed record ([`StatsJson`]) that the report
//! writes ([`StatsJson::of_run`], [`StatsJson::to_text`]) and the sweep table and the
//! validation read back ([`StatsJson::read`]). Units are in the key names (N, mm, %, s).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::assessment::PantographResult;
use crate::record::RunOutcome;
use crate::stats::en50367::Outcome;

use super::RunInfo;

/// The `stats.json` document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StatsJson {
    /// Train speed, km/h.
    pub speed_kmh: f64,
    /// Simulated time of the steps completed, s.
    pub simulated_time_s: f64,
    /// Wall-clock time of the stepping, s.
    pub wall_time_s: f64,
    /// The master (`jacobi`, `gauss-seidel`, `iterative`) or `monolithic`.
    pub master: String,
    /// The catenary model that ran ([`RunOutcome::catenary_model`]).
    pub catenary_model: String,
    /// Communication step, s.
    pub step_s: f64,
    /// The catenary FMU's doStep wall times ([`RunOutcome::catenary_step_times`]); absent
    /// for the monolithic run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub catenary_step_times: Option<contactline_engine::step_times::StepTimeSummary>,
    /// Every pantograph, leading first.
    pub pantographs: Vec<PantographStats>,
}

/// One pantograph's statistics over the analysis section and its EN 50367 verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PantographStats {
    /// Pantograph name.
    pub name: String,
    /// Mean contact force, N.
    #[serde(rename = "mean_N")]
    pub mean_n: f64,
    /// Standard deviation, N.
    #[serde(rename = "std_N")]
    pub std_n: f64,
    /// Standard deviation in the 0–2 Hz band, N.
    #[serde(rename = "std_0_2_N")]
    pub std_0_2_n: f64,
    /// Standard deviation in the 0–5 Hz band, N.
    #[serde(rename = "std_0_5_N")]
    pub std_0_5_n: f64,
    /// Standard deviation in the 5–20 Hz band, N.
    #[serde(rename = "std_5_20_N")]
    pub std_5_20_n: f64,
    /// Statistical maximum (mean + 3σ), N.
    #[serde(rename = "stat_max_N")]
    pub stat_max_n: f64,
    /// Statistical minimum (mean − 3σ), N.
    #[serde(rename = "stat_min_N")]
    pub stat_min_n: f64,
    /// Actual maximum, N.
    #[serde(rename = "max_N")]
    pub max_n: f64,
    /// Actual minimum, N.
    #[serde(rename = "min_N")]
    pub min_n: f64,
    /// Share of samples without contact, %.
    pub loss_of_contact_pct: f64,
    /// Largest uplift of a support in the section while the pantograph passes it, mm; None
    /// without support uplift outputs.
    pub max_support_uplift_mm: Option<f64>,
    /// Peak-to-peak head displacement in the section, mm.
    pub panhead_range_mm: f64,
    /// The EN 50367 verdict.
    pub en50367: VerdictJson,
}

/// An EN 50367 verdict as written ([`crate::stats::en50367::Verdict`] without its rule-set
/// name).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VerdictJson {
    /// Every check evaluated and passed.
    pub pass: bool,
    /// The checks in the rule set's order.
    pub checks: Vec<CheckJson>,
}

/// One EN 50367 check as written ([`crate::stats::en50367::Check`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckJson {
    /// Short identifier, e.g. `mean_force`.
    pub id: String,
    /// The criterion in words with its limits.
    pub criterion: String,
    /// The assessed value (N or mm), None when not available.
    pub value: Option<f64>,
    /// Outcome.
    pub outcome: Outcome,
    /// `outcome == pass`.
    pub pass: bool,
}

/// Reading a `stats.json` failed.
#[derive(Debug, thiserror::Error)]
pub enum StatsJsonError {
    /// The file cannot be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not a `stats.json`.
    #[error("{path}: {source}")]
    Parse {
        /// The file.
        path: std::path::PathBuf,
        /// What does not fit.
        source: serde_json::Error,
    },
}

impl PantographStats {
    /// The record of one analysed pantograph.
    pub fn of(r: &PantographResult) -> Self {
        let s = &r.stats;
        Self {
            name: r.name.clone(),
            mean_n: s.mean,
            std_n: s.std,
            std_0_2_n: s.std_0_2,
            std_0_5_n: s.std_0_5,
            std_5_20_n: s.std_5_20,
            stat_max_n: s.stat_max,
            stat_min_n: s.stat_min,
            max_n: s.max,
            min_n: s.min,
            loss_of_contact_pct: s.loss_of_contact * 100.0,
            max_support_uplift_mm: s.max_support_uplift.map(|u| u * 1e3),
            panhead_range_mm: r.panhead_range * 1e3,
            en50367: VerdictJson {
                pass: r.verdict.pass,
                checks: r
                    .verdict
                    .checks
                    .iter()
                    .map(|c| CheckJson {
                        id: c.id.to_string(),
                        criterion: c.criterion.clone(),
                        value: c.value,
                        outcome: c.outcome,
                        pass: c.pass,
                    })
                    .collect(),
            },
        }
    }
}

impl StatsJson {
    /// The record of an analysed run.
    pub fn of_run(info: &RunInfo<'_>, outcome: &RunOutcome, results: &[PantographResult]) -> Self {
        let simulation = &info.scenario.simulation;
        Self {
            speed_kmh: simulation.speed_kmh,
            simulated_time_s: outcome.completed_steps as f64 * simulation.step_s,
            wall_time_s: outcome.wall_time_s,
            master: info.master.to_string(),
            catenary_model: outcome.catenary_model.clone(),
            step_s: simulation.step_s,
            catenary_step_times: outcome.catenary_step_times,
            pantographs: results.iter().map(PantographStats::of).collect(),
        }
    }

    /// The file's text: pretty-printed with the keys of every object in alphabetical order
    /// (written through [`serde_json::Value`], whose maps are sorted), so a field's place in
    /// the struct does not move it in the file.
    pub fn to_text(&self) -> String {
        let value = serde_json::to_value(self).expect("stats are plain numbers and strings");
        serde_json::to_string_pretty(&value).expect("stats are plain numbers and strings")
    }

    /// Reads `path`.
    ///
    /// # Errors
    /// [`StatsJsonError`] for an unreadable file or one that is not a `stats.json`.
    pub fn read(path: &Path) -> Result<Self, StatsJsonError> {
        // Our own file in an output folder: never through a planted link, under the text cap.
        let text =
            crate::output_file::read_own(path, contactline_engine::input_file::MAX_TEXT_BYTES)
                .map_err(|source| StatsJsonError::Read {
                    path: path.to_path_buf(),
                    source,
                })?;
        serde_json::from_str(&text).map_err(|source| StatsJsonError::Parse {
            path: path.to_path_buf(),
            source,
        })
    }
}

#[cfg(test)]
mod tests;
