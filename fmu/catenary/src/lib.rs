//! Nonlinear ANCF finite-element catenary.
//!
//! Modules form a ladder, each using only those above it (tests apart):
//! [`number`] (numbers in messages) · [`parameters`] (every user-settable parameter with
//! unit, range and default) ·
//! [`line`] (line files) · [`element`] (kernels) · [`linalg`] (sparse and banded solves,
//! eigenvalues) → [`mesh`] (nodes, unknowns) → [`assembly`] (global residual, tangent, mass)
//! → [`statics`] / [`formfind`] → [`analysis`] (static analysis of a line: pre-sag,
//! elasticity, dropper forces) → [`dynamics`] → [`coupling`] (the monolithic pantograph
//! trait) → [`contact`] → [`linearised`] (the linearised model's stepper) → [`simulation`].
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
pub mod number;
pub mod parameters;
pub mod simulation;
pub mod statics;
