//! The EN 50318 reference pantograph as three lumped masses, and its FMU.
//!
//! Physics (no FMI): [`parameters`] (values, defaults and their status) → [`system`] (M, C, K
//! and the state-space form) → [`propagator`] (exact zero-order-hold step) → [`pantograph`]
//! ([`ThreeMassPantograph`], the entry point). The FMU adapter is [`fmu`], which ends in
//! `fmi_export::export_fmu!`; the crate's cdylib is the `PantographLumped` FMU binary.
#![warn(missing_docs)]

pub mod fmu;
pub mod pantograph;
pub mod parameters;
pub mod propagator;
pub mod system;

pub use pantograph::{PantographState, StepError, ThreeMassPantograph};
pub use parameters::{PantographParameters, ParameterError};
