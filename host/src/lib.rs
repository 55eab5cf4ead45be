//! contactline host library: the FMU importer, co-simulation masters, scenarios, post-processing
//! and reports behind the `contactline` binary.
//!
//! Entry points, in the order a run uses them: [`scenario::Scenario`] (what to run),
//! [`fmi::Fmu`] / [`fmi::FmuInstance`] (load and drive FMUs), [`master`] (couple them in time),
//! [`stats`] (filters, EN 50318 statistics, EN 50367 verdicts), [`report`] (files in `--out`).
#![warn(missing_docs)]

pub mod analysis;
pub mod cosim;
pub mod coupling;
pub mod fmi;
pub mod master;
pub mod monolithic;
pub mod output;
pub mod plan;
pub mod record;
pub mod reference;
pub mod report;
pub mod scenario;
pub mod seed378;
pub mod ssp;
pub mod study;
pub mod sweep;

/// Filters, EN 50318 statistics and EN 50367 verdicts (crate `contactline-stats`: no FMI, no
/// model crate).
pub use contactline_stats as stats;
