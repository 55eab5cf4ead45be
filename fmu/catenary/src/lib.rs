//! Nonlinear ANCF finite-element catenary.
//!
//! Modules form a ladder, each using only those above it:
//! [`line`] (line files) → [`mesh`] (nodes, unknowns) → [`element`] (kernels) →
//! [`assembly`] (global residual, tangent, mass) → [`linalg`] (sparse solves,
//! eigenvalues) → [`statics`] / [`formfind`] / [`dynamics`].
#![warn(missing_docs)]

pub mod dynamics;
pub mod element;
pub mod line;
pub mod mesh;
pub mod assembly;
pub mod linalg;
pub mod statics;
pub mod formfind;
pub mod analysis;
pub mod contact;
pub mod coupling;
pub mod simulation;
