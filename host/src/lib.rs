//! contactline host library: scenarios, post-processing and reports behind the `contactline`
//! binary, on the engine crate `contactline-engine` (FMU import, the coupled system, the
//! masters).
//!
//! Entry points, in the order a run uses them: [`scenario::Scenario`] (what to run),
//! [`plan`] (its FMUs coupled by name), [`cosim`] (the run, on
//! [`contactline_engine::fmi::Fmu`] and [`contactline_engine::master`]), [`stats`] (filters,
//! EN 50318 statistics, EN 50367 verdicts), [`report`] (files in `--out`).
//!
//! Modules form a ladder, each using only those above it (`→` starts a lower rung, `·` separates
//! modules of one rung, which do not use each other; host/tests/module_ladder.rs checks it), all
//! of them above the crate `contactline-engine`:
//! [`escape`] (names and text in CSV and Markdown) · [`number`] (numbers in messages) →
//! [`stats`] (crate `contactline-stats`) · [`jobs`] (the job runner) · [`record`] (the record of
//! a run: time series, column layout, outcome) · [`output`] (the `--out` directory) ·
//! [`output_file`] (outputs that are not inputs, links or devices) → [`scenario`] (the scenario
//! file format) → [`plan`] (a scenario's coupling by name) → [`cosim`] (the co-simulation run)
//! · [`monolithic`] (the in-process run) → [`assessment`] (statistics and verdicts per
//! pantograph) → [`report`] (result files) → [`ssp`] (SSP packages) · [`study`] (the
//! co-simulation error study) → [`reference`](crate::reference) (the comparisons with reference
//! data) → [`run_files`] (a run analysed and written, for `run` and every sweep case) →
//! [`sweep`] (parameter studies).
#![warn(missing_docs)]

pub mod assessment;
pub mod cosim;
pub mod escape;
pub mod jobs;
pub mod monolithic;
pub mod number;
pub mod output;
pub mod output_file;
pub mod plan;
pub mod record;
pub mod reference;
pub mod report;
pub mod run_files;
pub mod scenario;
pub mod ssp;
pub mod study;
pub mod sweep;

/// Filters, EN 50318 statistics and EN 50367 verdicts (crate `contactline-stats`: no FMI, no
/// model crate).
pub use contactline_stats as stats;
