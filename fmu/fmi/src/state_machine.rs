//! The FMI co-simulation state machine as one table.
//!
//! [`FmiState`] covers FMI 2.0 (instantiated, initializationMode, slaveInitialized, stepFailed,
//! terminated, error, fatal) and FMI 3.0 without event mode (Instantiated, Initialization Mode,
//! Step Mode, Terminated, plus the error states). [`allowed`] is the only place that decides
//! whether a call may be made in a state; the entry wrapper checks it before anything else.

use serde::{Deserialize, Serialize};

/// The state of one FMU instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiState {
    /// After instantiate (and reset): parameters and inputs may be set.
    Instantiated,
    /// Between Enter- and ExitInitializationMode.
    InitializationMode,
    /// Initialised: `doStep` may be called (FMI 2 slaveInitialized, FMI 3 Step Mode).
    StepMode,
    /// The last `doStep` returned Discard: outputs readable, state may be restored.
    StepFailed,
    /// After `terminate`: outputs readable, only reset or free make progress.
    Terminated,
    /// A model call failed: outputs readable for diagnosis, restore a state or reset.
    Error,
    /// A panic or broken invariant: only free is allowed.
    Fatal,
}

/// A group of FMI functions that share one row of the state table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// `SetDebugLogging`.
    SetDebugLogging,
    /// FMI 2 `SetupExperiment`.
    SetupExperiment,
    /// `EnterInitializationMode`.
    EnterInitializationMode,
    /// `ExitInitializationMode`.
    ExitInitializationMode,
    /// Any `Get<Type>` of a variable.
    GetValues,
    /// Any `Set<Type>` of a variable (per-variable rules come from the variable table).
    SetValues,
    /// `DoStep`.
    DoStep,
    /// `Terminate`.
    Terminate,
    /// `Reset`.
    Reset,
    /// `GetFMUState`, `FreeFMUState`, `SerializedFMUStateSize`, `SerializeFMUState`.
    ReadFmuState,
    /// `SetFMUState`, `DeserializeFMUState`.
    WriteFmuState,
    /// FMI 2 `Get*Status`.
    GetStatus,
}

/// May `call` be made in `state`?
pub fn allowed(call: Call, state: FmiState) -> bool {
    use FmiState::*;
    match call {
        Call::SetDebugLogging | Call::Reset | Call::ReadFmuState | Call::WriteFmuState => {
            state != Fatal
        }
        Call::SetupExperiment | Call::EnterInitializationMode => state == Instantiated,
        Call::ExitInitializationMode => state == InitializationMode,
        Call::GetValues => matches!(
            state,
            InitializationMode | StepMode | StepFailed | Terminated | Error
        ),
        Call::SetValues => matches!(state, Instantiated | InitializationMode | StepMode),
        Call::DoStep => state == StepMode,
        Call::Terminate => matches!(state, StepMode | StepFailed),
        Call::GetStatus => matches!(state, StepMode | StepFailed | Terminated),
    }
}

#[cfg(test)]
mod tests;
