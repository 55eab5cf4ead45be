//! Mesh: nodes, coordinates and unknowns of a line.
//!
//! Entry point: [`mesh_line`]. Order of things: each section's contact wire, then its
//! messenger, are meshed through their hard points (supports, droppers) with elements no
//! longer than the wire's `element_length`; droppers become cables between the two wires,
//! steady arms trusses to fixed hinges, messenger supports ground springs; finally the
//! coordinates are numbered along x, interleaving the wires (a narrow band).

mod build;
mod ids;
mod locate;
mod model;

#[cfg(test)]
mod tests;

pub use build::{DROPPER_BENDING_STIFFNESS, MeshError, mesh_line};
pub use ids::{CoordId, Dof, ElementId, NodeId};
pub use locate::{CONTACT_WIRE_END_TOLERANCE, WirePoint};
pub use model::*;
