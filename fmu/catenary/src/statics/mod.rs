//! Statics: equilibrium under gravity by Newton's method with load stepping
//! ([`solve_equilibrium`]), and elasticity, the uplift per unit upward force on the
//! contact wire ([`elasticity_tangent`], [`elasticity_nonlinear`]).

mod elasticity;
mod newton;

#[cfg(test)]
mod tests;

pub use elasticity::{elasticity_nonlinear, elasticity_tangent};
pub use newton::{NewtonOptions, NewtonReport, solve_equilibrium};

use crate::linalg::LinalgError;

/// A static solve failed.
#[derive(Debug, thiserror::Error)]
pub enum StaticsError {
    /// Newton did not converge.
    #[error(
        "static equilibrium did not converge at load factor {load_factor}: residual {residual:.3e} N after {iterations} iterations (largest at unknown {worst_dof})"
    )]
    NotConverged {
        /// Gravity load factor reached.
        load_factor: f64,
        /// Residual norm (max, N).
        residual: f64,
        /// Iterations used.
        iterations: usize,
        /// Unknown with the largest residual.
        worst_dof: usize,
    },
    /// A linear solve failed.
    #[error(transparent)]
    Linalg(#[from] LinalgError),
    /// The state became non-finite.
    #[error("the static solution became non-finite at iteration {iteration}")]
    NonFinite {
        /// Iteration.
        iteration: usize,
    },
}
