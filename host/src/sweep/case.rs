//! One case of a sweep: where its files are, what state it is in, and running it in this
//! process (what `contactline sweep STUDY --case K` does, for the parallel sweep and for one
//! Dask task alike).
//!
//! A case folder `OUT/cases/<id>/` is *done* when it holds `stats.json` and no `INCOMPLETE`
//! marker (the run's own record), *failed* when it holds `FAILED` (the error), otherwise
//! *pending* (never started, or killed mid-run: it is run again).

use std::path::{Path, PathBuf};

use crate::cosim::{self, RunOptions};
use crate::record::Progress;
use crate::run_files::{Series, analyse_and_write};
use crate::scenario::Scenario;

use super::study::{Case, Study};

/// The failure marker of a case folder.
pub const FAILED: &str = "FAILED";

/// State of a case folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CaseState {
    /// Not run, or killed before it finished.
    Pending,
    /// Finished: `stats.json` is the record.
    Done,
    /// Failed, with the error.
    Failed(String),
}

/// The folder of `case` under `out`.
pub fn case_dir(out: &Path, case: &Case) -> PathBuf {
    out.join("cases").join(&case.id)
}

/// The state of `case` in `out`.
pub fn state(out: &Path, case: &Case) -> CaseState {
    let dir = case_dir(out, case);
    if let Ok(error) = crate::output_file::read_own(
        &dir.join(FAILED),
        contactline_engine::input_file::MAX_TEXT_BYTES,
    ) {
        return CaseState::Failed(error.trim().to_string());
    }
    if dir.join("stats.json").is_file() && !dir.join("INCOMPLETE").exists() {
        CaseState::Done
    } else {
        CaseState::Pending
    }
}

/// A case run's progress hooks: nothing to show; the run stops before its next step once the
/// stop check gives a reason (an interrupt).
struct StopCheck<'a>(&'a dyn Fn() -> Option<String>);

impl Progress for StopCheck<'_> {
    fn step(&mut self, _n: usize, _total: usize, _time: f64) {}

    fn stop(&mut self) -> Option<String> {
        (self.0)()
    }
}

/// Runs one scenario to its result files (no terminal output); the error of a failed run. A
/// run stopped by `stop` writes what it has, marked `INCOMPLETE` with the reason.
///
/// # Errors
/// Set-up, stepping, analysis or writing failures, as text.
pub fn run_scenario(scenario: &Scenario, stop: &dyn Fn() -> Option<String>) -> Result<(), String> {
    let outcome = cosim::run(scenario, &RunOptions::default(), &mut StopCheck(stop))
        .map_err(|e| format!("setting up the co-simulation: {e}"))?;
    let failure = analyse_and_write(
        scenario,
        scenario.simulation.master.as_str(),
        &outcome,
        Series::InOutcome,
    )
    .map_err(|e| format!("writing results: {e}"))?
    .failure;
    match failure {
        Some(failure) => Err(format!(
            "the run is incomplete ({} of {} steps): {failure}",
            outcome.completed_steps, outcome.total_steps
        )),
        None => Ok(()),
    }
}

/// Prepares and runs `case` into its folder under `out`, replacing what a killed or failed
/// earlier attempt left; on failure the folder gets a `FAILED` file with the error. A case
/// stopped by `stop` (an interrupt) is not failed: it keeps what it wrote, marked
/// `INCOMPLETE`, and stays pending (run again on `--resume`).
///
/// # Errors
/// The failure, as text (also written to `FAILED` unless the case was stopped).
pub fn run_case(
    study: &Study,
    case: &Case,
    out: &Path,
    stop: &dyn Fn() -> Option<String>,
) -> Result<(), String> {
    let dir = case_dir(out, case);
    if dir.exists() {
        std::fs::remove_dir_all(&dir)
            .map_err(|e| format!("cannot clear {}: {e}", dir.display()))?;
    }
    let result = study
        .prepare(case, &dir, &dir)
        .map_err(|e| e.to_string())
        .and_then(|scenario| run_scenario(&scenario, stop));
    if let Err(error) = &result
        && stop().is_none()
    {
        mark_failed(&dir, error);
    }
    result
}

/// Writes the `FAILED` marker (best effort: the caller reports the error anyway).
pub fn mark_failed(dir: &Path, error: &str) {
    // A link planted as the case folder is removed, not written through.
    let _ = crate::output_file::remove_link(dir);
    let _ = std::fs::create_dir_all(dir);
    let _ = crate::output_file::write(&dir.join(FAILED), format!("{error}\n"));
}
