//! Where the contact wire is at a given x.

use super::ids::ElementId;
use super::model::{Mesh, WireKind};
use crate::element::shape;
use nalgebra::{SVector, Vector3};

/// A material point on a wire: element and local coordinate ξ ∈ [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WirePoint {
    /// The element.
    pub element: ElementId,
    /// Local coordinate along the element (0 at node A, 1 at node B).
    pub xi: f64,
}

/// How far beyond the first or last node of a contact wire a design x still finds its end
/// element (m): rounding in x = x0 + v t must not turn the last support into "off the line".
pub const CONTACT_WIRE_END_TOLERANCE: f64 = 1e-6;

impl Mesh {
    /// Contact-wire points at design position `x` (m), one per contact wire passing there
    /// (two in an overlap), using the nodes' design x.
    pub fn contact_wire_points_at(&self, x: f64) -> Vec<WirePoint> {
        let mut out = Vec::new();
        for wire in self.wires.iter().filter(|w| w.kind == WireKind::Contact) {
            let first = self.nodes[self.beams[wire.elements[0].0].nodes[0].0].x;
            let last = self.nodes[self.beams[wire.elements.last().unwrap().0].nodes[1].0].x;
            if x < first - CONTACT_WIRE_END_TOLERANCE || x > last + CONTACT_WIRE_END_TOLERANCE {
                continue;
            }
            // Elements are ordered along x: binary search on the end node's x.
            let k = wire
                .elements
                .partition_point(|e| self.nodes[self.beams[e.0].nodes[1].0].x < x)
                .min(wire.elements.len() - 1);
            let e = wire.elements[k];
            let [a, b] = self.beams[e.0].nodes;
            let (xa, xb) = (self.nodes[a.0].x, self.nodes[b.0].x);
            out.push(WirePoint {
                element: e,
                xi: ((x - xa) / (xb - xa)).clamp(0.0, 1.0),
            });
        }
        out
    }

    /// The running contact wire at design position `x`: the lowest one in configuration
    /// `q` (all coordinates) when two run side by side.
    pub fn contact_wire_at(&self, x: f64, q: &[f64]) -> Option<WirePoint> {
        self.contact_wire_points_at(x).into_iter().min_by(|a, b| {
            self.position_of(*a, q)
                .z
                .total_cmp(&self.position_of(*b, q).z)
        })
    }

    /// Element coordinates $e$ of a beam in configuration `q`.
    pub fn beam_coordinates(&self, element: ElementId, q: &[f64]) -> SVector<f64, 12> {
        let ids = self.ancf_coordinates(self.beams[element.0].nodes);
        SVector::<f64, 12>::from_fn(|i, _| q[ids[i].0])
    }

    /// Position of a wire point in configuration `q`.
    pub fn position_of(&self, p: WirePoint, q: &[f64]) -> Vector3<f64> {
        let e = self.beam_coordinates(p.element, q);
        shape::position(&e, p.xi, self.beams[p.element.0].l0)
    }
}
