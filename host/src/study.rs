//! Co-simulation error study: every master at several communication steps against a reference
//! run (the monolithic run, or a fine iterative co-simulation while the monolithic run is not
//! available), as the Markdown table of docs/cosimulation.md.
//!
//! The entry point is [`run_study`].

use std::fmt::Write;

use contactline_engine::master::settings::{Hold, MasterKind};

use crate::assessment::{AnalysisError, analyse};
use crate::cosim::{self, RunError, RunOptions};
use crate::jobs::{After, run_jobs};
use crate::monolithic::{self, MonolithicError};
use crate::record::{Progress, RunOutcome};
use crate::scenario::{Scenario, ScenarioError};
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
    /// The monolithic reference run could not be set up.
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
    /// The study was stopped (a stop signal) before every run finished.
    #[error("{reason}: {finished} of {total} runs finished")]
    Interrupted {
        /// Why it stopped.
        reason: String,
        /// The runs that finished, as far as they can be tabulated (a co-simulation needs its
        /// reference).
        partial: Box<ErrorStudy>,
        /// Runs finished.
        finished: usize,
        /// Runs in the study.
        total: usize,
    },
}

/// What a study's runs report while they step: nothing to show; they stop before their next
/// step once the study's stop check says why.
struct StopCheck<'a>(&'a (dyn Fn() -> Option<String> + Sync));

impl Progress for StopCheck<'_> {
    fn step(&mut self, _n: usize, _total: usize, _time: f64) {}

    fn stop(&mut self) -> Option<String> {
        (self.0)()
    }
}

/// One run of the study (leading pantograph's statistics).
#[derive(Debug, Clone)]
pub struct StudyRow {
    /// Master name (with the hold when it is not the default).
    pub master: String,
    /// Step, s.
    pub step_s: f64,
    /// Statistics of the leading pantograph.
    pub stats: ContactStatistics,
    /// Wall time, s.
    pub wall_time_s: f64,
}

/// The co-simulations of the study, in table order: every master with the default hold at
/// every step of [`STUDY_STEPS`], then Gauss-Seidel with the sample hold (the textbook scheme,
/// the default until the extrapolating hold) at 0.5 ms for comparison.
pub fn study_runs() -> Vec<(MasterKind, Hold, f64)> {
    let mut runs = Vec::new();
    for master in [
        MasterKind::Jacobi,
        MasterKind::GaussSeidel,
        MasterKind::Iterative,
    ] {
        for step in STUDY_STEPS {
            runs.push((master, Hold::Extrapolated, step));
        }
    }
    runs.push((MasterKind::GaussSeidel, Hold::Sample, 5e-4));
    runs
}

fn label(master: MasterKind, hold: Hold) -> String {
    match (master, hold) {
        (MasterKind::Iterative, _) | (_, Hold::Extrapolated) => master.as_str().to_string(),
        (_, Hold::Sample) => format!("{} (sample hold)", master.as_str()),
    }
}

/// The scenario retimed to communication step `step`.
fn at_step(base: &Scenario, step: f64) -> Result<Scenario, StudyError> {
    let mut scenario = base.clone();
    scenario.apply(&crate::scenario::overrides::Overrides {
        step_s: Some(step),
        ..Default::default()
    })?;
    Ok(scenario)
}

fn run_one(
    base: &Scenario,
    master: MasterKind,
    hold: Hold,
    step: f64,
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<StudyRow, StudyError> {
    let mut scenario = at_step(base, step)?;
    scenario.simulation.master = master;
    scenario.simulation.hold = hold;
    let (name, step_ms) = (master.as_str(), step * 1e3);
    let outcome =
        cosim::run(&scenario, &RunOptions::default(), &mut StopCheck(stop)).map_err(|source| {
            StudyError::Run {
                master: name,
                step_ms,
                source: Box::new(source),
            }
        })?;
    row(&scenario, &outcome, name, label(master, hold), step)
}

fn run_monolithic(
    base: &Scenario,
    step: f64,
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<StudyRow, StudyError> {
    let scenario = at_step(base, step)?;
    let outcome = monolithic::run(&scenario, &mut StopCheck(stop))?;
    row(
        &scenario,
        &outcome,
        "monolithic",
        "monolithic".to_string(),
        step,
    )
}

/// A study row from a finished run: the leading pantograph's statistics; a run that stopped
/// early is an error naming the master and the step.
fn row(
    scenario: &Scenario,
    outcome: &RunOutcome,
    name: &'static str,
    label: String,
    step: f64,
) -> Result<StudyRow, StudyError> {
    let step_ms = step * 1e3;
    if let Some(failure) = outcome.failure.clone() {
        return Err(StudyError::Failed {
            master: name,
            step_ms,
            failure,
        });
    }
    let mut results = analyse(scenario, outcome).map_err(|source| StudyError::Analysis {
        master: name,
        step_ms,
        source,
    })?;
    Ok(StudyRow {
        master: label,
        step_s: step,
        stats: results.remove(0).stats,
        wall_time_s: outcome.wall_time_s,
    })
}

/// The co-simulation error study (`contactline cosim-study`; a parameter study is
/// `crate::sweep::Study`): its references and co-simulations.
#[derive(Debug, Clone)]
pub struct ErrorStudy {
    /// Reference runs: the monolithic run at every step of [`STUDY_STEPS`], or the one fine
    /// iterative run.
    pub references: Vec<StudyRow>,
    /// Co-simulations, each with the index of its reference.
    pub rows: Vec<(StudyRow, usize)>,
}

/// One run of the study.
#[derive(Debug, Clone, Copy)]
enum Job {
    Monolithic(f64),
    Cosimulation(MasterKind, Hold, f64),
}

/// Order in which the runs are started: the goal's runs first (monolithic and gauss-seidel at
/// 0.5 ms), the most expensive (iterative at 0.25 ms) last, so that a study cut short by the
/// clock still has the important rows (the table is rewritten after every run).
fn priority(job: &Job) -> (u8, u8) {
    let step_rank = |h: f64| {
        if h == 5e-4 {
            0
        } else if h == 2.5e-4 {
            1
        } else {
            2
        }
    };
    match *job {
        Job::Monolithic(h) => (0, step_rank(h)),
        Job::Cosimulation(MasterKind::GaussSeidel, Hold::Extrapolated, h) => (1, step_rank(h)),
        Job::Cosimulation(MasterKind::Jacobi, _, h) => (2, step_rank(h)),
        Job::Cosimulation(MasterKind::Iterative, _, h) => match step_rank(h) {
            1 => (5, 0),
            rank => (3, rank),
        },
        Job::Cosimulation(_, _, h) => (4, step_rank(h)),
    }
}

/// The completed runs as a [`ErrorStudy`] (rows without a completed reference are left out).
fn assemble(slots: &[Option<Result<StudyRow, StudyError>>], reference_count: usize) -> ErrorStudy {
    let done = |slot: &Option<Result<StudyRow, StudyError>>| match slot {
        Some(Ok(row)) => Some(row.clone()),
        _ => None,
    };
    let references: Vec<StudyRow> = slots[..reference_count].iter().filter_map(done).collect();
    let rows = slots[reference_count..]
        .iter()
        .filter_map(done)
        .filter_map(|row| {
            let index = if reference_count == 1 {
                (!references.is_empty()).then_some(0)
            } else {
                references.iter().position(|r| r.step_s == row.step_s)
            }?;
            Some((row, index))
        })
        .collect();
    ErrorStudy { references, rows }
}

/// Runs the references and every co-simulation of [`study_runs`], `workers` at a time (in the
/// order of [`priority`]), calling `progress` with the study so far after each run. Once
/// `stop` gives a reason (an interrupt), no run starts and the running ones stop before their
/// next step.
///
/// With [`Reference::Monolithic`] every step has its own monolithic run at that step, so the
/// catenary discretisation (internal step = communication step, set by the host) is the same
/// on both sides and the deviation is the coupling error alone.
///
/// # Errors
/// The first [`StudyError`] in table order; [`StudyError::Interrupted`] with the finished runs
/// when `stop` ended the study and no run had failed.
pub fn run_study(
    base: &Scenario,
    reference: Reference,
    workers: usize,
    progress: &(dyn Fn(&StudyRow, &ErrorStudy) + Sync),
    stop: &(dyn Fn() -> Option<String> + Sync),
) -> Result<ErrorStudy, StudyError> {
    let mut jobs: Vec<Job> = match reference {
        Reference::Monolithic => STUDY_STEPS.into_iter().map(Job::Monolithic).collect(),
        Reference::FineIterative => vec![Job::Cosimulation(
            MasterKind::Iterative,
            Hold::Extrapolated,
            FINE_REFERENCE_STEP,
        )],
    };
    let reference_count = jobs.len();
    jobs.extend(
        study_runs()
            .into_iter()
            .map(|(m, h, step)| Job::Cosimulation(m, h, step)),
    );
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&j| priority(&jobs[j]));
    let results: std::sync::Mutex<Vec<Option<Result<StudyRow, StudyError>>>> =
        std::sync::Mutex::new((0..jobs.len()).map(|_| None).collect());
    run_jobs(order.len(), workers, &|| stop().is_some(), &|started| {
        let index = order[started];
        let result = match jobs[index] {
            Job::Monolithic(step) => run_monolithic(base, step, stop),
            Job::Cosimulation(master, hold, step) => run_one(base, master, hold, step, stop),
        };
        if result.is_err() && stop().is_some() {
            // Stopped by the interrupt: not a result of the study (and no run starts after it).
            return After::Continue;
        }
        let failed = result.is_err();
        if let Ok(mut slots) = results.lock() {
            let row = result.as_ref().ok().cloned();
            slots[index] = Some(result);
            if let Some(row) = row {
                progress(&row, &assemble(&slots, reference_count));
            }
        }
        if failed {
            // let the other worker finish its run, start no new one
            After::StopStarting
        } else {
            After::Continue
        }
    });
    let mut slots = results
        .into_inner()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(index) = slots.iter().position(|s| matches!(s, Some(Err(_))))
        && let Some(Err(error)) = slots[index].take()
    {
        return Err(error);
    }
    let study = assemble(&slots, reference_count);
    match stop() {
        Some(reason) if slots.iter().any(Option::is_none) => Err(StudyError::Interrupted {
            reason,
            partial: Box::new(study),
            finished: slots.iter().filter(|s| s.is_some()).count(),
            total: jobs.len(),
        }),
        _ => Ok(study),
    }
}

/// The study as Markdown tables: the references, then every co-simulation with its deviations
/// in % of its reference.
pub fn study_table(reference_name: &str, study: &ErrorStudy) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "Reference: {reference_name}.\n");
    let _ = writeln!(
        md,
        "| reference | step (ms) | Fm (N) | σ (N) | max (N) | min (N) | wall (s) |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for r in &study.references {
        let s = &r.stats;
        let _ = writeln!(
            md,
            "| {} | {} | {:.3} | {:.3} | {:.2} | {:.2} | {:.1} |",
            r.master,
            r.step_s * 1e3,
            s.mean,
            s.std,
            s.max,
            s.min,
            r.wall_time_s
        );
    }
    let _ = writeln!(
        md,
        "\n| master | step (ms) | Fm (N) | σ (N) | max (N) | min (N) | ΔFm | Δσ | Δmax | Δmin | wall (s) |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let pct = |value: f64, reference: f64| (value - reference) / reference * 100.0;
    for (row, reference) in &study.rows {
        let r = &study.references[*reference].stats;
        let s = &row.stats;
        let _ = writeln!(
            md,
            "| {} | {} | {:.3} | {:.3} | {:.2} | {:.2} | {:+.3} % | {:+.3} % | {:+.3} % | {:+.3} % | {:.1} |",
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
