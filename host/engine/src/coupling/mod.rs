//! The coupled system a master steps: slaves (FMU instances), the connections between their
//! variables, and the cache of output values at the last communication point.
//!
//! Entry points: [`interface`] checks that FMUs have the catenary / pantograph interface and
//! resolves names to value references (the names of [`names`]); [`system::CoupledSystem`]
//! holds slaves and connections. Which FMU plays which part is the caller's choice (the host's
//! scenario plan names them).

pub mod interface;
pub mod names;
pub mod slave;
pub mod system;

#[cfg(test)]
mod tests;
