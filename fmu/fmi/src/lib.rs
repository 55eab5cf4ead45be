//! Generic FMI 2.0 + FMI 3.0 co-simulation export layer.
//!
//! A physics crate implements [`Model`] (a variable table plus get/set, initialise, step and
//! state snapshot) in its `src/lib.rs` and ends that file with `fmi_export::export_fmu!(MyModel);`.
//! The macro emits, into the crate's cdylib, all 34 `fmi2*` functions (common + co-simulation) and
//! all 75 `fmi3*` functions over one generic [`Instance`], so the same library is packaged as an
//! FMI 2.0 and an FMI 3.0 FMU.
//!
//! What the glue does, so models do not have to:
//! - the FMI state machine as one table ([`state_machine::allowed`]); a call in the wrong state
//!   returns Error and logs why;
//! - `catch_unwind` on every entry point (a panic becomes `Fatal`), NULL checks, `nValues` checks,
//!   type / value-reference / min-max / finiteness checks against the variable table;
//! - token check in instantiate, communication-point and stop-time checks in `doStep`;
//! - logging per FMI 2 (pre-formatted, `%` escaped, environment passed back) and FMI 3 (silent
//!   when logging is off);
//! - FMU state get/set/free/serialise/deserialise (serde of [`Model::State`]);
//! - both `modelDescription.xml` files ([`description`]) and the token ([`token()`]) from the table.
//!
//! No global state: every instance owns its model, logger and buffers.
//!
//! # Writing a new FMU
//! 1. `fmu/<crate>-fmu/src/lib.rs`: a type implementing [`Model`] (see its example), ending with
//!    `fmi_export::export_fmu!(MyFmu);`; the crate has `crate-type = ["rlib", "cdylib"]`.
//! 2. One line in `xtask/src/fmus.rs`; `cargo xtask xml` writes
//!    `modelDescription/<Model>/FMI2.xml` and `FMI3.xml` from the binary; commit them.
//! 3. `cargo xtask fmus` packages both FMUs; `cargo xtask test` validates and exercises them.
#![warn(missing_docs)]

pub mod abi;
pub mod description;
mod export;
pub mod instance;
pub mod logger;
mod model;
pub mod resource;
pub mod snapshot;
pub mod state_machine;
pub mod status;
pub mod token;
mod variable;

pub use instance::Instance;
pub use logger::{Fmi2Logger, Fmi3Logger};
pub use model::{Model, ModelError, StepOutcome};
pub use status::Status;
pub use token::token;
pub use variable::{
    Causality, DefaultExperiment, DisplayUnit, Initial, Start, TIME_VALUE_REFERENCE, Unit,
    ValueReference, Variability, Variable, VariableType,
};
