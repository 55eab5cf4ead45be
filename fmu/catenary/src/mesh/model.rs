//! The mesh: nodes, coordinates, elements and what the form-finding must meet.

use super::ids::{CoordId, Dof, ElementId, NodeId};
use crate::element::Section;

/// Which wire a chain of beam elements belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WireKind {
    /// Contact wire.
    Contact,
    /// Messenger wire.
    Messenger,
    /// Stitch wire (hung from the messenger either side of a support).
    Stitch,
}

/// A node: three position and three slope ($\partial r/\partial x$) coordinates.
///
/// Dropper end nodes share the position coordinates of the wire node they hang from but
/// have their own slope coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// Position coordinates (x, y, z).
    pub position: [CoordId; 3],
    /// Slope coordinates.
    pub slope: [CoordId; 3],
    /// Design x of the node (m), used for ordering and locating.
    pub x: f64,
}

/// A wire element (ANCF beam).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamElement {
    /// End nodes A, B.
    pub nodes: [NodeId; 2],
    /// Section properties.
    pub section: Section,
    /// Unstrained length (m).
    pub l0: f64,
    /// Index into [`Mesh::wires`].
    pub wire: usize,
}

/// A dropper (ANCF cable) from the contact wire (node A) to the messenger (node B).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropperElement {
    /// Node on the contact wire (A) and on the messenger (B).
    pub nodes: [NodeId; 2],
    /// Section (small EI, tension-only EA).
    pub section: Section,
    /// Unstrained length (m): a form-finding unknown.
    pub l0: f64,
    /// Section index, span index and dropper number (1-based) in the span; stitch
    /// droppers are numbered from 101.
    pub label: (usize, usize, usize),
}

/// A steady arm (truss) from a fixed hinge node to a contact-wire node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyArmElement {
    /// Contact-wire node (A) and hinge node (B, fixed; its z is a form-finding unknown).
    pub nodes: [NodeId; 2],
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Mass per length (kg/m).
    pub rho_a: f64,
    /// Unstrained length (m).
    pub l0: f64,
    /// Section index and support index.
    pub label: (usize, usize),
}

/// A linear spring (and damper) from one coordinate to the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundSpring {
    /// The coordinate it acts on.
    pub coordinate: CoordId,
    /// Stiffness (N/m).
    pub stiffness: f64,
    /// Damping (N s/m).
    pub damping: f64,
    /// Coordinate value at which the spring is unstressed (m).
    pub rest: f64,
}

/// A chain of beam elements forming one wire of one section.
#[derive(Debug, Clone, PartialEq)]
pub struct Wire {
    /// Contact or messenger.
    pub kind: WireKind,
    /// Index of the section in the line.
    pub section: usize,
    /// Elements in order of increasing x.
    pub elements: Vec<ElementId>,
    /// Design tension (N).
    pub tension: f64,
}

/// What a form-finding equation pins: the height of a coordinate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeightTarget {
    /// z coordinate whose value is prescribed.
    pub coordinate: CoordId,
    /// Design value (m).
    pub z: f64,
    /// The unknown that is solved to meet it.
    pub unknown: FormUnknown,
}

/// An unknown of the form-finding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FormUnknown {
    /// Unstrained length of dropper `i` (index into [`Mesh::droppers`]).
    DropperLength(usize),
    /// Height of the hinge of steady arm `i` (index into [`Mesh::steady_arms`]).
    HingeHeight(usize),
    /// Rest height of ground spring `i` (index into [`Mesh::springs`]).
    SpringRest(usize),
}

/// A point of interest on the contact wire (supports and droppers).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPoint {
    /// `support` or `d1`..`dn`.
    pub name: String,
    /// Span index (a support point belongs to the span it starts).
    pub span: usize,
    /// Section index.
    pub section: usize,
    /// Node on the contact wire.
    pub node: NodeId,
    /// Design x (m).
    pub x: f64,
    /// Design pre-sag (m, downward positive).
    pub pre_sag: f64,
    /// Height of the straight line between the contact wire's design heights at the two
    /// supports of the span, at x (m): pre-sag is measured from it.
    pub support_height: f64,
}

/// The finite-element mesh of a line.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Nodes.
    pub nodes: Vec<Node>,
    /// Initial (design) value of every coordinate.
    pub reference: Vec<f64>,
    /// Unknown number of each coordinate, `None` where fixed.
    pub dof_of: Vec<Option<Dof>>,
    /// Number of unknowns.
    pub dof_count: usize,
    /// Wire elements.
    pub beams: Vec<BeamElement>,
    /// Droppers.
    pub droppers: Vec<DropperElement>,
    /// Steady arms.
    pub steady_arms: Vec<SteadyArmElement>,
    /// Ground springs (messenger supports).
    pub springs: Vec<GroundSpring>,
    /// Lumped masses (clamps) at nodes (kg).
    pub point_masses: Vec<(NodeId, f64)>,
    /// Constant external forces on coordinates (balance weights) (N).
    pub constant_forces: Vec<(CoordId, f64)>,
    /// Wires.
    pub wires: Vec<Wire>,
    /// Form-finding equations, one per unknown.
    pub height_targets: Vec<HeightTarget>,
    /// Supports and droppers on the contact wires.
    pub contact_points: Vec<ContactPoint>,
    /// Gravity (m/s²).
    pub gravity: f64,
}

impl Mesh {
    /// Number of coordinates (fixed and free).
    pub fn coordinate_count(&self) -> usize {
        self.reference.len()
    }

    /// The 12 coordinates of a beam or dropper from nodes A, B: $[r_A, r'_A, r_B, r'_B]$.
    pub fn ancf_coordinates(&self, nodes: [NodeId; 2]) -> [CoordId; 12] {
        let a = &self.nodes[nodes[0].0];
        let b = &self.nodes[nodes[1].0];
        let mut out = [CoordId(0); 12];
        out[0..3].copy_from_slice(&a.position);
        out[3..6].copy_from_slice(&a.slope);
        out[6..9].copy_from_slice(&b.position);
        out[9..12].copy_from_slice(&b.slope);
        out
    }

    /// The 6 position coordinates of a truss from nodes A, B.
    pub fn truss_coordinates(&self, nodes: [NodeId; 2]) -> [CoordId; 6] {
        let a = &self.nodes[nodes[0].0];
        let b = &self.nodes[nodes[1].0];
        let mut out = [CoordId(0); 6];
        out[0..3].copy_from_slice(&a.position);
        out[3..6].copy_from_slice(&b.position);
        out
    }

    /// Unknown of a coordinate (`None` if fixed).
    pub fn dof(&self, c: CoordId) -> Option<Dof> {
        self.dof_of[c.0]
    }
}
