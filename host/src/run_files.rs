//! A run analysed and written: the one path from a [`RunOutcome`] to the result files of the
//! scenario's output folder, taken by `contactline run` and by every case of a sweep (the
//! co-simulation error study analyses its runs, [`crate::study`], but writes no folder).

use std::path::PathBuf;

use crate::assessment::{PantographResult, analyse};
use crate::record::RunOutcome;
use crate::report::{ReportError, RunInfo, write_results, write_summary};
use crate::scenario::Scenario;

/// Where the time series of the run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Series {
    /// Streamed into the output folder while the run stepped (`contactline run`).
    Streamed,
    /// In the outcome only: written with the other files.
    InOutcome,
}

/// A run analysed and written.
#[derive(Debug)]
pub struct Written {
    /// Statistics and verdict per pantograph (empty when the analysis failed).
    pub results: Vec<PantographResult>,
    /// The failure of the run or of its analysis; the folder is then marked `INCOMPLETE`.
    pub failure: Option<String>,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// Analyses `outcome` (a run of `scenario` by the master named `master`) and writes the result
/// files into the scenario's output folder, beside them the reference comparison the scenario
/// asks for ([`crate::reference::beside_ours`]). A failed analysis is not an error here: it
/// joins the run's failure and the files say what there is.
///
/// # Errors
/// [`ReportError`] for the first file that cannot be written.
pub fn analyse_and_write(
    scenario: &Scenario,
    master: &str,
    outcome: &RunOutcome,
    series: Series,
) -> Result<Written, ReportError> {
    let (results, failure) = match analyse(scenario, outcome) {
        Ok(results) => (results, outcome.failure.clone()),
        Err(error) => (
            Vec::new(),
            Some(match &outcome.failure {
                Some(run) => format!("{run} (analysis: {error})"),
                None => format!("analysis: {error}"),
            }),
        ),
    };
    let info = RunInfo {
        scenario,
        master,
        failure: failure.clone(),
        reference: crate::reference::beside_ours(scenario, &results),
    };
    let dir = &scenario.output.dir;
    let files = match series {
        Series::Streamed => write_summary(dir, &info, outcome, &results)?,
        Series::InOutcome => write_results(dir, &info, outcome, &results)?,
    };
    Ok(Written {
        results,
        failure,
        files,
    })
}
