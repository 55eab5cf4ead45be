//! Implicit time integration (being written).
