//! The coupled system a master steps: slaves (FMU instances), the connections between their
//! variables, and the cache of output values at the last communication point.
//!
//! Entry points: [`interface`] checks that FMUs have the catenary / pantograph interface and
//! resolves names to value references; [`plan`] is the coupling by name (connections and the
//! parameter values the host sets), read by the run and the SSP export;
//! [`system::CoupledSystem`] holds slaves and connections.

pub mod interface;
pub mod plan;
pub mod slave;
pub mod system;

#[cfg(test)]
mod tests;
