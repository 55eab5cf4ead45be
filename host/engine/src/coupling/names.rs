//! The variable names of the two coupling interfaces (design.md), as a scenario's
//! `[..variables]` tables rename them for third-party FMUs, and the names of the optional
//! parameters the host reads or sets beside them.

use serde::{Deserialize, Serialize};

/// Variable names of the catenary interface; `{i}` stands for the 1-based pantograph index.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CatenaryNames {
    /// Input: collector displacement.
    pub head_position: String,
    /// Input: collector velocity.
    pub head_velocity: String,
    /// Output: contact force.
    pub contact_force: String,
    /// Optional output: contact-wire height at the contact point.
    pub wire_height: String,
    /// Optional output: contact-point position along the track.
    pub position: String,
    /// Optional parameter: pantograph offset along the track.
    pub offset: String,
    /// Optional parameter: static contact force the catenary starts in equilibrium under;
    /// set from the pantograph's `static_contact_force` unless given in `[catenary.parameters]`.
    pub static_force: String,
    /// Optional parameter: number of pantographs.
    pub pantograph_count: String,
    /// Optional parameter: train speed (m/s).
    pub speed: String,
    /// Optional parameter: the catenary's internal time step (s); set to the communication
    /// step unless given in `[catenary.parameters]`.
    pub time_step: String,
    /// Optional outputs: uplift of support `{j}` (1-based), m.
    pub support_uplift: String,
    /// Optional parameters/outputs: position of support `{j}`, m.
    pub support_position: String,
}

impl Default for CatenaryNames {
    fn default() -> Self {
        Self {
            head_position: "pantograph[{i}].head_position".into(),
            head_velocity: "pantograph[{i}].head_velocity".into(),
            contact_force: "pantograph[{i}].contact_force".into(),
            wire_height: "pantograph[{i}].wire_height".into(),
            position: "pantograph[{i}].x".into(),
            offset: "pantograph[{i}].offset".into(),
            static_force: "pantograph[{i}].static_force".into(),
            pantograph_count: "pantograph_count".into(),
            speed: "speed".into(),
            time_step: "time_step".into(),
            support_uplift: "support[{j}].uplift".into(),
            support_position: "support[{j}].x".into(),
        }
    }
}

/// Variable names of the pantograph interface (rename for third-party FMUs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PantographNames {
    /// Input: contact force, N.
    pub contact_force: String,
    /// Output: collector displacement, m.
    pub head_position: String,
    /// Output: collector velocity, m/s.
    pub head_velocity: String,
}

impl Default for PantographNames {
    fn default() -> Self {
        Self {
            contact_force: "contact_force".into(),
            head_position: "head_position".into(),
            head_velocity: "head_velocity".into(),
        }
    }
}

/// Optional pantograph output/calculated parameter: the contact force that holds it at its
/// initial position, N.
pub const STATIC_CONTACT_FORCE: &str = "static_contact_force";

/// The catenary FMU parameter choosing its model (`linearised` or `nonlinear`).
pub const CATENARY_MODEL: &str = "model";

/// The catenary FMU parameter of the nonlinear model's relative Newton tolerance.
pub const NEWTON_RELATIVE_TOLERANCE: &str = "newton_relative_tolerance";
