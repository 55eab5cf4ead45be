//! contactline host library: the FMU importer, co-simulation masters, scenarios, post-processing
//! and reports behind the `contactline` binary.
//!
//! Entry points, in the order a run uses them: [`scenario::Scenario`] (what to run),
//! [`fmi::Fmu`] / [`fmi::FmuInstance`] (load and drive FMUs), [`master`] (couple them in time),
//! [`stats`] (filters, EN 50318 statistics, EN 50367 verdicts), [`report`] (files in `--out`).
//!
//! Modules form a ladder, each using only those above it (`→` starts a lower rung, `·` separates
//! modules of one rung, which do not use each other; host/tests/module_ladder.rs checks it):
//! [`escape`] (names and text in CSV and Markdown) · [`input_file`] (every file read by name:
//! a regular file under a size cap) · [`number`] (numbers in messages) · [`step_times`] (the
//! wall time of every doStep call, in percentiles) →
//! [`stats`] (crate `contactline-stats`) · [`fmi`] (FMU import) · [`jobs`] (the job runner) ·
//! [`record`] (the record of a run: time series, column layout, outcome) · [`output`] (the
//! `--out` directory) · [`output_file`] (outputs that are not inputs, links or devices) →
//! [`coupling`] (interfaces, their names, the coupled system) → [`master`] (masters and their
//! settings) → [`scenario`] (the scenario file format) → [`plan`] (a scenario's coupling by
//! name) → [`cosim`] (the co-simulation run) · [`monolithic`] (the in-process run) →
//! [`analysis`] (statistics and verdicts per pantograph) → [`report`] (result files) → [`ssp`]
//! (SSP packages) · [`study`] (the co-simulation error study) → [`reference`](crate::reference)
//! (the comparisons with reference data) → [`run_files`] (a run analysed and written, for
//! `run` and every sweep case) → [`sweep`] (parameter studies).
#![warn(missing_docs)]

pub mod analysis;
pub mod cosim;
pub mod coupling;
pub mod escape;
pub mod fmi;
pub mod input_file;
pub mod jobs;
pub mod master;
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
pub mod step_times;
pub mod study;
pub mod sweep;

/// Filters, EN 50318 statistics and EN 50367 verdicts (crate `contactline-stats`: no FMI, no
/// model crate).
pub use contactline_stats as stats;
