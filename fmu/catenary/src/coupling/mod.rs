//! Monolithic (strong) coupling with pantograph models in the same process.
//!
//! Entry point: the [`MonolithicPantograph`] trait, which an in-process pantograph
//! implements (adapters live with the caller: physics crates do not depend on each other),
//! and [`crate::simulation::CatenarySimulation::step_monolithic`], which solves the catenary
//! and the pantographs together in one Newton iteration per step.
//!
//! A pantograph tells, before a step, how its head moves over the step as an affine function
//! of the contact force at the end of the step, $h_{n+1}(F_{n+1}) = h^\text{free} - c\,F_{n+1}$
//! ([`HeadResponse`]). That is exact for linear pantograph models with any one-step scheme;
//! the catenary's penalty law then becomes $F = k_c g^\text{free}/(1 + k_c c)$ inside its
//! own Newton iteration, i.e. the pantograph unknowns are eliminated by a scalar Schur
//! complement per pantograph. After the step the pantograph advances with the converged force.

/// The head's motion over the next step as a function of the end-of-step contact force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadResponse {
    /// Head displacement at the end of the step under zero end-of-step force (m, from the
    /// static position, up positive).
    pub free_position: f64,
    /// $-\partial h_{n+1}/\partial F_{n+1}$ (m/N, ≥ 0).
    pub compliance: f64,
}

/// A pantograph model that can be solved strongly coupled with the catenary.
pub trait MonolithicPantograph {
    /// Static contact force (N) the pantograph exerts at its static position.
    fn static_contact_force(&self) -> f64;

    /// How the head moves over the next step of `dt` (s) as a function of the end force.
    ///
    /// # Errors
    /// A message if the model cannot step (bad step size, non-finite state).
    fn step_response(&mut self, dt: f64) -> Result<HeadResponse, String>;

    /// Advances the model by `dt` with end-of-step contact force `force` (N), consistently
    /// with the [`HeadResponse`] it gave for this step.
    ///
    /// # Errors
    /// A message if the model cannot step.
    fn advance(&mut self, dt: f64, force: f64) -> Result<(), String>;

    /// Head displacement from the static position (m, up positive).
    fn head_position(&self) -> f64;

    /// Head velocity (m/s).
    fn head_velocity(&self) -> f64;
}
