//! FMU state snapshots: what `GetFMUState` stores and `SerializeFMUState` writes.
//!
//! A snapshot holds the glue's own state (time, FMI state, stop time) and the model's
//! [`Model::State`](crate::Model::State). Serialised form: JSON with exact float round-trip
//! (`serde_json` `float_roundtrip`), headed by the model identifier and token so that a state of
//! another model or another interface version is rejected with a message instead of misread.

use serde::{Deserialize, Serialize};

use crate::state_machine::FmiState;

/// Tag that marks a live snapshot allocation (checked before a handle is trusted).
pub const SNAPSHOT_MAGIC: u64 = 0x464d_5553_5441_5445; // "FMUSTATE"

/// One saved FMU state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot<S> {
    /// `modelIdentifier` of the model that saved it.
    pub model_identifier: String,
    /// Token of the model that saved it.
    pub token: String,
    /// FMI state at the time of saving.
    pub fmi_state: FmiState,
    /// Communication time.
    pub time: f64,
    /// Start time of the experiment.
    pub start_time: f64,
    /// Stop time of the experiment.
    pub stop_time: Option<f64>,
    /// Whether the model had asked to terminate.
    pub terminate_requested: bool,
    /// FMI 2 `fmi2LastSuccessfulTime` / FMI 3 `lastSuccessfulTime`.
    pub last_successful_time: f64,
    /// The model's own state.
    pub model: S,
}

/// What an FMU state handle points to.
#[derive(Debug)]
pub struct SnapshotHandle<S> {
    /// [`SNAPSHOT_MAGIC`] while alive, 0 after free.
    pub magic: u64,
    /// The snapshot.
    pub snapshot: Snapshot<S>,
}

/// Why a serialised state was rejected.
#[derive(Debug, thiserror::Error)]
pub enum SnapshotError {
    /// Not valid JSON for this model's state type.
    #[error("serialized FMU state is malformed: {0}")]
    Malformed(#[from] serde_json::Error),
    /// Saved by another model or another interface version.
    #[error("serialized FMU state belongs to {found_model} {found_token}, not {model} {token}")]
    Foreign {
        /// Our identifier.
        model: String,
        /// Our token.
        token: String,
        /// Identifier in the bytes.
        found_model: String,
        /// Token in the bytes.
        found_token: String,
    },
}

impl<S: Serialize + for<'de> Deserialize<'de>> Snapshot<S> {
    /// Bytes for `SerializeFMUState`.
    ///
    /// # Errors
    /// When the model state cannot be written (non-finite floats are written as `null` and fail
    /// on the way back, so a model must keep its state finite).
    pub fn to_bytes(&self) -> Result<Vec<u8>, serde_json::Error> {
        serde_json::to_vec(self)
    }

    /// Parse bytes from `SerializeFMUState` of the model `model_identifier` with `token`.
    ///
    /// # Errors
    /// [`SnapshotError::Malformed`] or [`SnapshotError::Foreign`].
    pub fn from_bytes(
        bytes: &[u8],
        model_identifier: &str,
        token: &str,
    ) -> Result<Self, SnapshotError> {
        let snapshot: Snapshot<S> = serde_json::from_slice(bytes)?;
        if snapshot.model_identifier != model_identifier || snapshot.token != token {
            return Err(SnapshotError::Foreign {
                model: model_identifier.to_owned(),
                token: token.to_owned(),
                found_model: snapshot.model_identifier,
                found_token: snapshot.token,
            });
        }
        Ok(snapshot)
    }
}
