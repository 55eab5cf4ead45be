//! The [`Model`] trait: what a physics crate implements to become an FMU.
//!
//! Life cycle as the glue drives it (FMI 3 names; FMI 2 is the same):
//! 1. `fmi3InstantiateCoSimulation` → [`Model::instantiate`] with the resource directory;
//!    the model holds the start values of its table.
//! 2. `fmi3Set*` of parameters and inputs → [`Model::set_f64`] & co. (the glue has already checked
//!    the value reference, type, state, finiteness and min/max against the table).
//! 3. `fmi3EnterInitializationMode` → [`Model::enter_initialization`];
//!    `fmi3ExitInitializationMode` → [`Model::exit_initialization`] (build matrices, static
//!    equilibrium, validate parameters).
//! 4. `fmi3DoStep(t, h)` → [`Model::do_step`] (after the glue checked `t` against its own clock,
//!    `h > 0` and the stop time), then `fmi3Get*` → [`Model::get_f64`] & co.
//! 5. `fmi3GetFMUState` / `fmi3SetFMUState` / (de)serialisation → [`Model::save_state`] /
//!    [`Model::restore_state`], with [`Model::State`] going through serde.
//! 6. `fmi3Reset` drops the model and calls [`Model::instantiate`] again.

use std::path::Path;

use serde::{Serialize, de::DeserializeOwned};

use crate::variable::{DefaultExperiment, Unit, ValueReference, Variable};

/// Result of a successful [`Model::do_step`].
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step reached `t + h`.
    Completed,
    /// The step reached `t + h` and the model asks the master to end the simulation
    /// (FMI 3 `terminateSimulation = true`; FMI 2 `fmi2Terminated` status).
    Terminate {
        /// Why, for the log.
        reason: String,
    },
}

/// Errors a model reports to the glue. The glue turns each into an FMI status and one log line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The value reference is not one of the model's variables of the requested type
    /// (the glue checks the table first, so a model only returns this for its own bookkeeping).
    #[error("value reference {0} is not a variable of this model")]
    UnknownValueReference(ValueReference),
    /// A parameter or input value the model cannot use → `Error`.
    #[error("invalid value for {name}: {reason}")]
    InvalidValue {
        /// Variable name.
        name: String,
        /// What is wrong, e.g. `must be positive, got -1`.
        reason: String,
    },
    /// A file in the resource directory is missing or malformed → `Error`.
    #[error("resource {path}: {reason}")]
    Resource {
        /// The file, as given or as resolved.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// The step could not be completed but the state is the one before the step → `Discard`.
    #[error("step discarded: {0}")]
    StepDiscarded(String),
    /// The model failed; its state is unusable until reset → `Error`.
    #[error("{0}")]
    Failed(String),
}

/// A co-simulation model the glue can export through FMI 2.0 and FMI 3.0.
///
/// Implement it in the FMU adapter crate's `src/lib.rs` and end that file with
/// [`export_fmu!`](crate::export_fmu). The glue owns the FMI state machine, time, logging and
/// all C-pointer handling; the model only sees checked Rust values.
///
/// # Example
/// A first-order lag `T y' = k u − y`, integrated exactly for a held input:
/// ```
/// use fmi_export::{DefaultExperiment, Model, ModelError, StepOutcome, Unit, Variable};
///
/// #[derive(Clone, serde::Serialize, serde::Deserialize)]
/// struct Lag { u: f64, y: f64, k: f64, tau: f64 }
///
/// const U: u32 = 1;
/// const Y: u32 = 2;
/// const K: u32 = 3;
/// const TAU: u32 = 4;
///
/// impl Model for Lag {
///     const MODEL_IDENTIFIER: &'static str = "Lag";
///     const DESCRIPTION: &'static str = "first-order lag";
///     const VARIABLES: &'static [Variable] = &[
///         Variable::float64(U, "u", "input").input().start_f64(0.0),
///         Variable::float64(Y, "y", "output").output().start_f64(0.0),
///         Variable::float64(K, "k", "gain").tunable().start_f64(1.0),
///         Variable::float64(TAU, "tau", "time constant").parameter().start_f64(0.5).unit("s").min(1e-9),
///     ];
///     const UNITS: &'static [Unit] = &[Unit::si("s", 0, 0, 1)];
///     const DEFAULT_EXPERIMENT: DefaultExperiment =
///         DefaultExperiment { start_time: 0.0, stop_time: 2.0, step_size: 0.01 };
///     type State = Lag;
///
///     fn instantiate(_resources: Option<&std::path::Path>) -> Result<Self, ModelError> {
///         Ok(Lag { u: 0.0, y: 0.0, k: 1.0, tau: 0.5 })
///     }
///     fn get_f64(&self, vr: u32) -> Result<f64, ModelError> {
///         Ok(match vr { U => self.u, Y => self.y, K => self.k, TAU => self.tau,
///                       _ => return Err(ModelError::UnknownValueReference(vr)) })
///     }
///     fn set_f64(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
///         match vr { U => self.u = value, K => self.k = value, TAU => self.tau = value,
///                    _ => return Err(ModelError::UnknownValueReference(vr)) }
///         Ok(())
///     }
///     fn exit_initialization(&mut self) -> Result<(), ModelError> { Ok(()) }
///     fn do_step(&mut self, _t: f64, h: f64) -> Result<StepOutcome, ModelError> {
///         let target = self.k * self.u;
///         self.y = target + (self.y - target) * (-h / self.tau).exp();
///         Ok(StepOutcome::Completed)
///     }
///     fn save_state(&self) -> Lag { self.clone() }
///     fn restore_state(&mut self, state: &Lag) -> Result<(), ModelError> {
///         *self = state.clone();
///         Ok(())
///     }
/// }
///
/// // In a cdylib crate this line exports all 34 fmi2* and 75 fmi3* functions:
/// // fmi_export::export_fmu!(Lag);
/// # let mut lag = Lag::instantiate(None).unwrap();
/// # lag.set_f64(U, 1.0).unwrap();
/// # lag.do_step(0.0, 0.5).unwrap();
/// # assert!((lag.y - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
/// ```
pub trait Model: Sized + Send + 'static {
    /// `modelIdentifier`: the library file name inside the FMU and the XML folder name.
    const MODEL_IDENTIFIER: &'static str;
    /// One-line model description for the XML.
    const DESCRIPTION: &'static str;
    /// The variable table (see [`Variable`]); value reference 0 is reserved for `time`.
    const VARIABLES: &'static [Variable];
    /// Every unit used by a variable, with its base units and display units.
    const UNITS: &'static [Unit];
    /// `<DefaultExperiment>` for tools that simulate the FMU alone.
    const DEFAULT_EXPERIMENT: DefaultExperiment;

    /// The part of the model that an FMU state snapshot must hold to reproduce the trajectory bit
    /// for bit (positions, velocities, inputs, parameters…) — not caches that can be rebuilt.
    type State: Clone + Serialize + DeserializeOwned + Send + 'static;

    /// Create a model holding the start values of [`Self::VARIABLES`].
    ///
    /// `resources` is the FMU's `resources/` directory (already parsed from the FMI 2 URI or the
    /// FMI 3 path), `None` when the importer passed none.
    ///
    /// # Errors
    /// [`ModelError::Resource`] when a file it needs cannot be read; the glue then logs and
    /// returns NULL from instantiate.
    fn instantiate(resources: Option<&Path>) -> Result<Self, ModelError>;

    /// Value of a Float64 variable. Called in initialisation mode too, so it must reflect the
    /// current parameters.
    ///
    /// # Errors
    /// [`ModelError::UnknownValueReference`] for a value reference the model does not know.
    fn get_f64(&self, vr: ValueReference) -> Result<f64, ModelError> {
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Set a Float64 parameter or input (finite, within min/max, allowed in the current state).
    ///
    /// # Errors
    /// [`ModelError::InvalidValue`] when the value is unusable for reasons the table cannot state.
    fn set_f64(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        let _ = value;
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Value of an Int32 variable.
    ///
    /// # Errors
    /// As [`Model::get_f64`].
    fn get_i32(&self, vr: ValueReference) -> Result<i32, ModelError> {
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Set an Int32 parameter or input.
    ///
    /// # Errors
    /// As [`Model::set_f64`].
    fn set_i32(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        let _ = value;
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Value of a Boolean variable.
    ///
    /// # Errors
    /// As [`Model::get_f64`].
    fn get_bool(&self, vr: ValueReference) -> Result<bool, ModelError> {
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Set a Boolean parameter or input.
    ///
    /// # Errors
    /// As [`Model::set_f64`].
    fn set_bool(&mut self, vr: ValueReference, value: bool) -> Result<(), ModelError> {
        let _ = value;
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Value of a String variable.
    ///
    /// # Errors
    /// As [`Model::get_f64`].
    fn get_string(&self, vr: ValueReference) -> Result<String, ModelError> {
        Err(ModelError::UnknownValueReference(vr))
    }
    /// Set a String parameter or input (valid UTF-8; the glue rejects anything else).
    ///
    /// # Errors
    /// As [`Model::set_f64`].
    fn set_string(&mut self, vr: ValueReference, value: &str) -> Result<(), ModelError> {
        let _ = value;
        Err(ModelError::UnknownValueReference(vr))
    }

    /// `EnterInitializationMode`: the start time is known; parameters may still change.
    ///
    /// # Errors
    /// Any [`ModelError`] → `Error`.
    fn enter_initialization(&mut self, start_time: f64) -> Result<(), ModelError> {
        let _ = start_time;
        Ok(())
    }

    /// `ExitInitializationMode`: parameters are final. Validate them, build what the steps need
    /// and put the model into its initial (e.g. static equilibrium) state.
    ///
    /// # Errors
    /// [`ModelError::InvalidValue`] naming the parameter; any error → `Error`.
    fn exit_initialization(&mut self) -> Result<(), ModelError>;

    /// Advance from `time` to `time + step` with the inputs held at their current values.
    ///
    /// # Errors
    /// [`ModelError::StepDiscarded`] if the state is still the one at `time` (→ `Discard`);
    /// anything else → `Error`.
    fn do_step(&mut self, time: f64, step: f64) -> Result<StepOutcome, ModelError>;

    /// `Terminate`: the last chance to flush anything. Outputs stay readable.
    fn terminate(&mut self) {}

    /// Snapshot for `GetFMUState` (and, through serde, `SerializeFMUState`).
    fn save_state(&self) -> Self::State;

    /// Restore a snapshot taken by [`Model::save_state`] of an instance of the same model.
    ///
    /// # Errors
    /// [`ModelError::InvalidValue`] if the snapshot does not fit (e.g. a different line length).
    fn restore_state(&mut self, state: &Self::State) -> Result<(), ModelError>;
}
