//! Typed indices: nodes, coordinates, unknowns, elements.

/// Index of a node in [`super::Mesh::nodes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct NodeId(pub usize);

/// Index of a coordinate in the configuration vector (all coordinates, fixed or not).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CoordId(pub usize);

/// Index of an unknown (a free coordinate) in the global system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Dof(pub usize);

/// Index of a wire element in [`super::Mesh::beams`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ElementId(pub usize);
