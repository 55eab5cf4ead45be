//! Time-domain simulation of a line with moving pantographs.
//!
//! Entry point: [`CatenarySimulation::try_new`] from a [`SimulationConfig`]: it meshes the
//! line, form-finds it, solves the static equilibrium under the static contact forces of the
//! pantographs at their start positions, places each collector at its static height (wire
//! height plus the static penetration $F_s/k_c$) and prepares the [`crate::dynamics::Stepper`].
//! Then, per step of `dynamics.dt`:
//! - co-simulation: [`CatenarySimulation::step_extrapolated`] with each head's position and
//!   velocity at the start of the step (linear extrapolation inside the step);
//! - monolithic: [`CatenarySimulation::step_monolithic`] with in-process pantographs
//!   ([`crate::coupling::MonolithicPantograph`]).
//!
//! The model ([`CatenaryModel`]): linearised about the static equilibrium
//! ([`crate::linearised::LinearisedStepper`], default) or fully nonlinear
//! ([`crate::dynamics::Stepper`]).
//!
//! [`CatenarySimulation::save_state`] / [`CatenarySimulation::restore_state`] give the
//! rollback an FMU needs; a restored state continues bit for bit in both models.

mod config;
mod run;

pub use config::{CatenaryModel, PantographPlacement, SimulationConfig, SimulationError};
pub use run::{CatenarySimulation, HeadInput, SimulationState};
