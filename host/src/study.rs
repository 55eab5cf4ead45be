//! Co-simulation error study: every master at several communication steps against a reference
//! run (the monolithic run, or a fine iterative co-simulation while the monolithic run is not
//! available), as the Markdown table of docs/cosimulation.md.
//!
//! The entry point is [`run_study`].

use std::fmt::Write;

use crate::analysis::{AnalysisError, analyse};
use crate::cosim::{self, RunError, RunOptions};
use crate::monolithic::{self, MonolithicError};
use crate::scenario::{MasterKind, Scenario, ScenarioError};
use crate::stats::contact::ContactStatistics;

/// The steps of the study, s.
pub const STUDY_STEPS: [f64; 3] = [2.5e-4, 5e-4, 1e-3];
/// Step of the fine iterative reference, s.
pub const FINE_REFERENCE_STEP: f64 = 1.25e-4;

/// What the co-simulations are compared with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Reference {
    /// The monolithic run (catenary and pantograph models in one process).
    Monolithic,
    /// The iterative master at 0.125 ms.
    FineIterative,
}

/// A study run failed.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The scenario cannot be retimed.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The monolithic reference is not available.
    #[error(transparent)]
    Monolithic(#[from] MonolithicError),
    /// A run could not be set up.
    #[error("{master} at {step_ms} ms: {source}")]
    Run {
        /// Master name.
        master: &'static str,
        /// Step, ms.
        step_ms: f64,
        /// The failure.
        source: Box<RunError>,
    },
    /// A run failed while stepping.
    #[error("{master} at {step_ms} ms: {failure}")]
    Failed {
        /// Master name.
        master: &'static str,
        /// Step, ms.
        step_ms: f64,
        /// The failure.
        failure: String,
    },
    /// A run could not be analysed.
    #[error("{master} at {step_ms} ms: {source}")]
    Analysis {
        /// Master name.
        master: &'static str,
        /// Step, ms.
        step_ms: f64,
        /// The failure.
        source: AnalysisError,
    },
}

/// One run of the study (leading pantograph's statistics).
#[derive(Debug, Clone)]
pub struct StudyRow {
    /// Master name.
    pub master: &'static str,
    /// Step, s.
    pub step_s: f64,
    /// Statistics of the leading pantograph.
    pub stats: ContactStatistics,
    /// Wall time, s.
    pub wall_time_s: f64,
}

fn run_one(base: &Scenario, master: MasterKind, step: f64) -> Result<StudyRow, StudyError> {
    let mut scenario = base.clone();
    scenario.simulation.master = master;
    scenario.apply(&crate::scenario::overrides::Overrides {
        step_s: Some(step),
        ..Default::default()
    })?;
    let (name, step_ms) = (master.as_str(), step * 1e3);
    let outcome = cosim::run(
        &scenario,
        &RunOptions::default(),
        &mut |_: usize, _: usize, _: f64| {},
    )
    .map_err(|source| StudyError::Run {
        master: name,
        step_ms,
        source: Box::new(source),
    })?;
    if let Some(failure) = outcome.failure.clone() {
        return Err(StudyError::Failed {
            master: name,
            step_ms,
            failure,
        });
    }
    let mut results = analyse(&scenario, &outcome).map_err(|source| StudyError::Analysis {
        master: name,
        step_ms,
        source,
    })?;
    Ok(StudyRow {
        master: name,
        step_s: step,
        stats: results.remove(0).stats,
        wall_time_s: outcome.wall_time_s,
    })
}

/// Runs the reference and every master at [`STUDY_STEPS`]; returns (reference, rows).
///
/// # Errors
/// The first [`StudyError`].
pub fn run_study(
    base: &Scenario,
    reference: Reference,
) -> Result<(StudyRow, Vec<StudyRow>), StudyError> {
    let reference_row = match reference {
        Reference::Monolithic => {
            let outcome = monolithic::run(base, &mut |_: usize, _: usize, _: f64| {})?;
            let (name, step_ms) = ("monolithic", base.simulation.step_s * 1e3);
            if let Some(failure) = outcome.failure.clone() {
                return Err(StudyError::Failed {
                    master: name,
                    step_ms,
                    failure,
                });
            }
            let mut results = analyse(base, &outcome).map_err(|source| StudyError::Analysis {
                master: name,
                step_ms,
                source,
            })?;
            StudyRow {
                master: name,
                step_s: base.simulation.step_s,
                stats: results.remove(0).stats,
                wall_time_s: outcome.wall_time_s,
            }
        }
        Reference::FineIterative => run_one(base, MasterKind::Iterative, FINE_REFERENCE_STEP)?,
    };
    let mut rows = Vec::new();
    for master in [
        MasterKind::Jacobi,
        MasterKind::GaussSeidel,
        MasterKind::Iterative,
    ] {
        for step in STUDY_STEPS {
            rows.push(run_one(base, master, step)?);
        }
    }
    Ok((reference_row, rows))
}

/// The study as a Markdown table with deviations in % of the reference.
pub fn study_table(reference_name: &str, reference: &StudyRow, rows: &[StudyRow]) -> String {
    let r = &reference.stats;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "Reference: {reference_name} — Fm {:.2} N, σ {:.2} N, max {:.2} N, min {:.2} N.\n",
        r.mean, r.std, r.max, r.min
    );
    let _ = writeln!(
        md,
        "| master | step (ms) | Fm (N) | σ (N) | max (N) | min (N) | ΔFm | Δσ | Δmax | Δmin | wall (s) |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let pct = |value: f64, reference: f64| (value - reference) / reference * 100.0;
    for row in rows {
        let s = &row.stats;
        let _ = writeln!(
            md,
            "| {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:+.3} % | {:+.3} % | {:+.3} % | {:+.3} % | {:.2} |",
            row.master,
            row.step_s * 1e3,
            s.mean,
            s.std,
            s.max,
            s.min,
            pct(s.mean, r.mean),
            pct(s.std, r.std),
            pct(s.max, r.max),
            pct(s.min, r.min),
            row.wall_time_s
        );
    }
    md
}
