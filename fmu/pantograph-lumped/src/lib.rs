//! The EN 50318 reference pantograph as three lumped masses (physics, no FMI).
//!
//! [`parameters`] (values, defaults and their status) → [`system`] (M, C, K and the
//! state-space form) → [`propagator`] (exact zero-order-hold step) → [`pantograph`]
//! ([`ThreeMassPantograph`], the entry point). The FMU adapter is the crate
//! `pantograph-lumped-fmu` (fmu/pantograph-lumped-fmu), whose cdylib is the
//! `PantographLumped` FMU binary.
#![warn(missing_docs)]

pub mod pantograph;
pub mod parameters;
pub mod propagator;
pub mod system;

pub use pantograph::{PantographState, StepError, ThreeMassPantograph};
pub use parameters::{PantographParameters, ParameterError};
