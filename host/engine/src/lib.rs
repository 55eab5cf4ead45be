//! contactline engine: FMU import, the coupled system and the co-simulation masters. It knows
//! FMUs only through FMI and nothing of scenario files, reports or reference data; the host
//! crate `contactline` builds a run from a scenario on top of it.
//!
//! Entry points, in the order a run uses them: [`fmi::Fmu`] / [`fmi::FmuInstance`] (load and
//! drive FMUs), [`coupling::interface`] (the catenary / pantograph interface of an FMU),
//! [`coupling::system::CoupledSystem`] (slaves and their connections), [`master`] (couple them
//! in time). Feature `clap` derives `clap::ValueEnum` for the masters' settings (host CLI).
//!
//! Modules form a ladder, each using only those above it (`→` starts a lower rung, `·` separates
//! modules of one rung, which do not use each other; host/tests/module_ladder.rs checks it):
//! [`input_file`] (every file read by name: a regular file under a size cap) · [`step_times`]
//! (the wall time of every doStep call, in percentiles) → [`fmi`] (FMU import) → [`coupling`]
//! (interfaces, their names, the coupled system) → [`master`] (masters and their settings).
#![warn(missing_docs)]

pub mod coupling;
pub mod fmi;
pub mod input_file;
pub mod master;
pub mod step_times;
