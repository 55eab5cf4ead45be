//! The pantograph side of the design's coupling interface, once for every pantograph FMU
//! (`pantograph-lumped-fmu`, `pantograph-multibody-fmu`): input `contact_force`, outputs
//! `head_position` and `head_velocity` (no direct feedthrough), with their value references
//! and variable-table entries (units N, m, m/s: `fmi_export::Unit::NEWTON` and its siblings).
//! A host swaps one pantograph FMU for another because these are the same in each.

use fmi_export::Variable;

/// Value references of the interface (stable: the token and the XML depend on them).
pub mod vr {
    /// Input: contact force, N.
    pub const CONTACT_FORCE: u32 = 1;
    /// Output: head displacement from the static position, m, up positive.
    pub const HEAD_POSITION: u32 = 2;
    /// Output: head velocity, m/s.
    pub const HEAD_VELOCITY: u32 = 3;
}

/// The `contact_force` input, starting at `start` (N): the pantograph's static contact force.
pub const fn contact_force(start: f64) -> Variable {
    Variable::float64(
        vr::CONTACT_FORCE,
        "contact_force",
        "force from the wire on the collector head, positive pushing it down",
    )
    .input()
    .start_f64(start)
    .unit("N")
}

/// The `head_position` output.
pub const HEAD_POSITION: Variable = Variable::float64(
    vr::HEAD_POSITION,
    "head_position",
    "collector head displacement from its initial static position, up positive",
)
.output()
.start_f64(0.0)
.unit("m");

/// The `head_velocity` output.
pub const HEAD_VELOCITY: Variable = Variable::float64(
    vr::HEAD_VELOCITY,
    "head_velocity",
    "time derivative of head_position",
)
.output()
.start_f64(0.0)
.unit("m/s");
