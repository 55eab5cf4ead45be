//! Result files in the output directory: `timeseries.csv`, `stats.json`, `report.md` and the
//! SVG plots it shows. A failed run still writes what it has and is marked incomplete
//! (`report.md` starts with the failure, and an `INCOMPLETE` file holds the error).
//!
//! The entry point is [`write_results`].

mod decimate;
pub mod json;
mod markdown;
mod plots;

use std::path::{Path, PathBuf};

use crate::assessment::PantographResult;
use crate::record::RunOutcome;
use crate::scenario::Scenario;

pub use json::StatsJson;

/// Writing results failed.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A plot could not be drawn.
    #[error("cannot draw {path}: {message}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// The plotting error.
        message: String,
    },
}

/// Speed of a run against real time: "N× slower than real time (wall ÷ simulated = r)"
/// or "N× faster …" (never "N× real time", which reads as faster).
pub fn speed_against_real_time(wall_s: f64, simulated_s: f64) -> String {
    if !(wall_s > 0.0 && simulated_s > 0.0) {
        return "speed against real time unknown (no time simulated)".into();
    }
    let ratio = wall_s / simulated_s;
    if ratio >= 1.0 {
        format!("{ratio:.2}× slower than real time (wall ÷ simulated = {ratio:.3})")
    } else {
        format!(
            "{:.2}× faster than real time (wall ÷ simulated = {ratio:.3})",
            1.0 / ratio
        )
    }
}

/// What the report knows about the run besides the time series.
#[derive(Debug, Clone)]
pub struct RunInfo<'a> {
    /// The scenario as run.
    pub scenario: &'a Scenario,
    /// Name of the master.
    pub master: &'a str,
    /// The failure that stopped the run or its analysis, if any.
    pub failure: Option<String>,
    /// The reference comparison shown beside the statistics (Markdown from
    /// `crate::reference::beside_ours`, made by the caller; empty for none).
    pub reference: String,
}

fn write(path: &Path, text: &str) -> Result<(), ReportError> {
    crate::output::write_new(path, text).map_err(|error| ReportError::Write {
        path: path.to_path_buf(),
        source: std::io::Error::other(error.to_string()),
    })
}

/// Writes every result file into `dir` (created if needed), the time series included. Returns
/// the files written.
///
/// # Errors
/// [`ReportError`] for the first file that cannot be written.
pub fn write_results(
    dir: &Path,
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
) -> Result<Vec<PathBuf>, ReportError> {
    std::fs::create_dir_all(dir).map_err(|source| ReportError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    let csv = dir.join(crate::output::TIMESERIES);
    outcome
        .series
        .write_csv(&csv)
        .map_err(|source| ReportError::Write {
            path: csv.clone(),
            source,
        })?;
    let mut written = vec![csv];
    written.extend(write_summary(dir, info, outcome, results)?);
    Ok(written)
}

/// Writes everything but the time series (which `contactline run` streams during the run):
/// `INCOMPLETE` (or removes it for a complete run), `stats.json`, the plots and `report.md`.
/// Returns the files written.
///
/// # Errors
/// [`ReportError`] for the first file that cannot be written.
pub fn write_summary(
    dir: &Path,
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
) -> Result<Vec<PathBuf>, ReportError> {
    let mut written = Vec::new();
    let marker = dir.join(crate::output::INCOMPLETE);
    match &info.failure {
        Some(failure) => {
            write(&marker, &format!("{failure}\n"))?;
            written.push(marker);
        }
        None => {
            crate::output::remove_if_present(&marker).map_err(|error| ReportError::Write {
                path: marker.clone(),
                source: std::io::Error::other(error.to_string()),
            })?;
        }
    }
    let json_path = dir.join("stats.json");
    if !results.is_empty() {
        write(
            &json_path,
            &StatsJson::of_run(info, outcome, results).to_text(),
        )?;
        written.push(json_path);
    }
    let plot_files = plots::draw_all(dir, info, outcome, results)?;
    let report = dir.join("report.md");
    write(
        &report,
        &markdown::report(info, outcome, results, &plot_files),
    )?;
    written.push(report);
    written.extend(plot_files.into_iter().map(|f| dir.join(f)));
    Ok(written)
}

#[cfg(test)]
mod tests;
