//! Nonlinear ANCF finite-element catenary.
//!
//! Modules form a ladder, each using only those above it:
//! [`line`] (line files) → [`mesh`] (nodes, unknowns) → [`element`] (kernels) →
//! [`assembly`] (global residual, tangent, mass) → [`linalg`] (sparse solves,
//! eigenvalues) → [`statics`] / [`formfind`] / [`dynamics`] → [`analysis`] (static
//! analysis of a line: pre-sag, elasticity, dropper forces) and the coupling layers
//! ([`contact`], [`coupling`], [`simulation`]).
#![warn(missing_docs)]

pub mod analysis;
pub mod assembly;
pub mod contact;
pub mod coupling;
pub mod dynamics;
pub mod element;
pub mod formfind;
pub mod linalg;
pub mod line;
pub mod linearised;
pub mod mesh;
pub mod simulation;
pub mod statics;
