//! The line file exactly as written in TOML (serde, unknown keys rejected).
//!
//! These raw structs are turned into the validated [`crate::line::Line`] by
//! [`crate::line::validate`]; nothing else reads them.

use serde::Deserialize;
use std::collections::BTreeMap;

/// Root of a line file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineFile {
    /// Human-readable name of the line.
    pub name: String,
    /// Gravitational acceleration (m/s², default 9.81).
    pub gravity: Option<f64>,
    /// Design contact-wire height at the supports (m).
    pub contact_wire_height: f64,
    /// Solve for unstrained lengths so that the design pre-sag is met (default true).
    pub form_finding: Option<bool>,
    /// Wire types by name.
    pub wires: BTreeMap<String, WireFile>,
    /// Dropper types by name.
    #[serde(default)]
    pub droppers: BTreeMap<String, DropperFile>,
    /// Span types by name.
    pub span_types: BTreeMap<String, SpanTypeFile>,
    /// The spans of the line in order.
    pub spans: Vec<SpanFile>,
    /// Support defaults and overrides.
    #[serde(default)]
    pub supports: SupportsFile,
    /// Tension sections.
    pub sections: Vec<SectionFile>,
    /// Size limits of the model (defaults in [`crate::line::SizeLimits`]).
    #[serde(default)]
    pub limits: LimitsFile,
}

/// `[limits]`: raise (or lower) the size limits for this line.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsFile {
    pub max_unknowns: Option<usize>,
    pub max_memory_gib: Option<f64>,
}

/// A wire type.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WireFile {
    pub mass_per_length: f64,
    pub axial_stiffness: f64,
    pub bending_stiffness: f64,
    pub tension: f64,
    pub element_length: Option<f64>,
}

/// A dropper type.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropperFile {
    pub axial_stiffness: f64,
    pub mass_per_length: f64,
    #[serde(default)]
    pub clamp_mass_contact: f64,
    #[serde(default)]
    pub clamp_mass_messenger: f64,
}

/// A span type: length and droppers.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpanTypeFile {
    pub length: f64,
    pub dropper: Option<String>,
    #[serde(default)]
    pub dropper_x: Vec<f64>,
    #[serde(default)]
    pub pre_sag: Vec<f64>,
}

/// One entry of `[[spans]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpanFile {
    #[serde(rename = "type")]
    pub span_type: String,
    pub count: Option<usize>,
}

/// `[supports]`: defaults for all supports and per-support overrides.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportsFile {
    pub encumbrance: Option<f64>,
    #[serde(default)]
    pub stagger: Vec<f64>,
    pub steady_arm: Option<SteadyArmFile>,
    pub messenger_support: Option<SupportSpringFile>,
    #[serde(default)]
    pub overrides: Vec<SupportOverrideFile>,
}

/// A steady arm (truss from a hinge to the contact wire).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteadyArmFile {
    pub length: f64,
    pub mass: f64,
    pub axial_stiffness: f64,
}

/// Spring/damper between a wire and the ground.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSpringFile {
    pub vertical_stiffness: f64,
    pub lateral_stiffness: f64,
    #[serde(default)]
    pub vertical_damping: f64,
    #[serde(default)]
    pub lateral_damping: f64,
}

/// Override of one support.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportOverrideFile {
    pub index: usize,
    pub encumbrance: Option<f64>,
    pub stagger: Option<f64>,
    pub steady_arm: Option<SteadyArmFile>,
    pub messenger_support: Option<SupportSpringFile>,
}

/// A tension section.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionFile {
    pub name: String,
    pub first_support: usize,
    pub last_support: usize,
    pub contact_wire: String,
    pub messenger_wire: Option<String>,
    pub stitch_wire: Option<StitchWireFile>,
    pub start_anchor: AnchorFile,
    pub end_anchor: AnchorFile,
    #[serde(default)]
    pub offsets: Vec<SectionOffsetFile>,
}

/// Anchor kind.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AnchorFile {
    Fixed,
    BalanceWeight,
}

/// Stitch wire at every intermediate support of a section.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StitchWireFile {
    pub wire: String,
    pub length: f64,
    pub dropper: Option<String>,
    #[serde(default)]
    pub dropper_offsets: Vec<f64>,
}

/// Geometry of one section's wires at one support (overlaps).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionOffsetFile {
    pub support: usize,
    #[serde(default)]
    pub lift: f64,
    pub stagger: Option<f64>,
}
