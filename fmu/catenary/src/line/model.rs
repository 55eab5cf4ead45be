//! The validated line: every value checked, every name resolved, SI units.

/// A validated overhead line.
#[derive(Debug, Clone)]
pub struct Line {
    /// Human-readable name.
    pub name: String,
    /// Where the line came from (file path or built-in name), for messages.
    pub origin: String,
    /// Gravitational acceleration (m/s²), default 9.81.
    pub gravity: f64,
    /// Design contact-wire height at the supports (m).
    pub contact_wire_height: f64,
    /// Whether form-finding to the design pre-sag is run (default true).
    pub form_finding: bool,
    /// Supports, ordered along x; span `i` runs from support `i` to `i + 1`.
    pub supports: Vec<Support>,
    /// Spans between consecutive supports.
    pub spans: Vec<Span>,
    /// Tension sections, ordered along x.
    pub sections: Vec<Section>,
    /// Largest model this line may build (`[limits]` of the line file).
    pub limits: SizeLimits,
}

/// Largest model a line may build, checked against the size estimate before meshing
/// (`[limits]` in the line file; docs/line-format.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SizeLimits {
    /// Most unknowns (default [`SizeLimits::DEFAULT_MAX_UNKNOWNS`]).
    pub max_unknowns: usize,
    /// Most memory the estimate may reach (GiB, default
    /// [`SizeLimits::DEFAULT_MAX_MEMORY_GIB`]).
    pub max_memory_gib: f64,
}

impl SizeLimits {
    /// Default unknowns limit: 40 times the EN 50318 line (about 25 000 unknowns), whose
    /// step then takes roughly 40 times as long (about 0.1 s on one core).
    pub const DEFAULT_MAX_UNKNOWNS: usize = 1_000_000;
    /// Default memory limit (GiB): a sixth of a 24 GiB machine, so that a mistaken line
    /// fails with a message instead of taking the machine (or the host process) down.
    pub const DEFAULT_MAX_MEMORY_GIB: f64 = 4.0;
}

impl Default for SizeLimits {
    fn default() -> Self {
        Self {
            max_unknowns: Self::DEFAULT_MAX_UNKNOWNS,
            max_memory_gib: Self::DEFAULT_MAX_MEMORY_GIB,
        }
    }
}

/// A support (mast/cantilever) position with what it carries.
#[derive(Debug, Clone)]
pub struct Support {
    /// Position along the track (m).
    pub x: f64,
    /// System height: messenger wire above contact wire at the support (m).
    pub encumbrance: f64,
    /// Default lateral contact-wire position (m, y).
    pub stagger: f64,
    /// Steady arm holding the contact wire, if any.
    pub steady_arm: Option<SteadyArm>,
    /// Messenger-wire support spring, if any (`None` = rigid).
    pub messenger_support: Option<SupportSpring>,
}

/// One span: the wires between two supports and its droppers.
#[derive(Debug, Clone)]
pub struct Span {
    /// Span length (m).
    pub length: f64,
    /// Droppers, ordered along x.
    pub droppers: Vec<DropperSpec>,
}

/// A dropper in a span.
#[derive(Debug, Clone)]
pub struct DropperSpec {
    /// Distance from the span's left support (m), in (0, length).
    pub x_in_span: f64,
    /// Design pre-sag of the contact wire at the dropper, downward positive (m).
    pub pre_sag: f64,
    /// Dropper properties.
    pub kind: DropperType,
}

/// Dropper properties.
#[derive(Debug, Clone, PartialEq)]
pub struct DropperType {
    /// Name in the file.
    pub name: String,
    /// Axial stiffness EA (N), tension only.
    pub axial_stiffness: f64,
    /// Mass per length (kg/m).
    pub mass_per_length: f64,
    /// Clamp mass on the contact wire (kg).
    pub clamp_mass_contact: f64,
    /// Clamp mass on the messenger wire (kg).
    pub clamp_mass_messenger: f64,
}

/// Wire properties.
#[derive(Debug, Clone, PartialEq)]
pub struct Wire {
    /// Name in the file.
    pub name: String,
    /// Mass per length ρA (kg/m).
    pub mass_per_length: f64,
    /// Axial stiffness EA (N).
    pub axial_stiffness: f64,
    /// Bending stiffness EI (N m²).
    pub bending_stiffness: f64,
    /// Design tension (N) in the sagged state.
    pub tension: f64,
    /// Target element length of the mesh (m).
    pub element_length: f64,
}

/// A truss steady arm from a fixed hinge to the contact wire, pulling outward (away
/// from the track centre), i.e. against the zig-zag pull of the contact wire.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyArm {
    /// Hinge-to-wire length (m).
    pub length: f64,
    /// Mass (kg), lumped half at each end.
    pub mass: f64,
    /// Axial stiffness EA (N).
    pub axial_stiffness: f64,
}

/// Linear spring/damper to the ground (messenger support).
#[derive(Debug, Clone, PartialEq)]
pub struct SupportSpring {
    /// Vertical stiffness (N/m).
    pub vertical_stiffness: f64,
    /// Lateral stiffness (N/m).
    pub lateral_stiffness: f64,
    /// Vertical damping (N s/m).
    pub vertical_damping: f64,
    /// Lateral damping (N s/m).
    pub lateral_damping: f64,
}

/// How a wire end is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// Position fixed.
    Fixed,
    /// Balance weight: the wire's design tension acts along x, the end moves along x.
    BalanceWeight,
}

/// A tension section: its own wires between two anchor supports.
#[derive(Debug, Clone)]
pub struct Section {
    /// Name in the file.
    pub name: String,
    /// Index of the first (anchor) support.
    pub first_support: usize,
    /// Index of the last (anchor) support.
    pub last_support: usize,
    /// Contact wire.
    pub contact_wire: Wire,
    /// Messenger wire (`None`: a single wire, no droppers).
    pub messenger_wire: Option<Wire>,
    /// Stitch wire at intermediate supports.
    pub stitch_wire: Option<StitchWire>,
    /// Anchor at the first support.
    pub start_anchor: Anchor,
    /// Anchor at the last support.
    pub end_anchor: Anchor,
    /// Geometry of this section's wires at each of its supports
    /// (`first_support..=last_support`).
    pub at_supports: Vec<SectionAtSupport>,
}

/// Geometry of a section's contact wire at one support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionAtSupport {
    /// Lift of both wires above their design heights (m), e.g. the out-of-running wire in an overlap.
    pub lift: f64,
    /// Lateral position of the contact wire (m).
    pub stagger: f64,
}

/// Stitch wire hung from the messenger either side of a support.
#[derive(Debug, Clone)]
pub struct StitchWire {
    /// Wire properties (tension = stitch tension).
    pub wire: Wire,
    /// Total length along x, centred on the support (m).
    pub length: f64,
    /// Dropper type of the stitch droppers.
    pub dropper: DropperType,
    /// Stitch dropper positions relative to the support (m), inside ±length/2.
    pub dropper_offsets: Vec<f64>,
}

impl Line {
    /// x of the left support of span `span`.
    pub fn span_start(&self, span: usize) -> f64 {
        self.supports[span].x
    }

    /// Index of a central span (the one containing the middle of the line).
    pub fn central_span(&self) -> usize {
        (self.spans.len().saturating_sub(1)) / 2
    }
}

impl Section {
    /// Geometry of this section at global support `support`, if the section reaches it.
    pub fn at_support(&self, support: usize) -> Option<&SectionAtSupport> {
        if support < self.first_support || support > self.last_support {
            return None;
        }
        self.at_supports.get(support - self.first_support)
    }
}
