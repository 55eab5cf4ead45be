//! Nonlinear ANCF finite-element catenary (skeleton; modules are being written).

pub mod dynamics;
pub mod element;
