//! Moving penalty contact between the contact wire and N collectors.
//!
//! Entry point: [`ContactSystem`], a [`DynamicSystem`] that wraps the
//! [`StructureSystem`] and adds, per pantograph ([`Collector`]), the penalty contact force
//! $F = k_c \max(0, g)$ with the penetration $g = z_c(t, F) - z_w(q)$ at the design
//! position $x_0 + s\,t$ of the collector. The wire height $z_w$ and the consistent nodal
//! force $S^\top(\xi) F e_z$ come from the Hermite shape functions of the contact-wire
//! element under the collector; where two contact wires run side by side (a section
//! overlap) the collector touches each wire below it, and they share its force. The contact stiffness enters the catenary's own tangent
//! ($k_\text{eff}\, s s^\top$, $s = S_z^\top$); the stepper reuses its factorisation across
//! steps, so the moving contact never forces a refactorisation (modified Newton absorbs the
//! stale contact location, $k_c \ll M/(\beta\Delta t^2)$).
//!
//! The collector height is affine in the contact force over a step ([`CollectorLaw`]):
//! co-simulation gives the head position and velocity at the start of the step and the
//! head is extrapolated linearly inside it (compliance 0); the monolithic coupling gives
//! the head's free response and its compliance over the step, which solves the catenary and
//! the pantograph together ([`crate::coupling`]).

mod collector;
mod system;

pub(crate) use collector::penalty_force;
pub use collector::{Collector, CollectorLaw, ContactOutput};
pub use system::ContactSystem;

#[cfg(test)]
mod tests;
