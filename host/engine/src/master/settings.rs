//! The masters' settings: which master ([`MasterKind`]), how the explicit masters hold an input
//! over a step ([`Hold`]) and when the iterative master has converged ([`Iteration`]). Files and
//! command lines spell them as the serde names here (the clap names, with feature `clap`, are
//! the same).

use serde::{Deserialize, Serialize};

/// Co-simulation master.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum MasterKind {
    /// All FMUs step in parallel from the outputs at t_n.
    Jacobi,
    /// Catenary first, then the pantographs with the catenary's new contact forces.
    #[default]
    GaussSeidel,
    /// Repeats each step with rollback until the coupling values converge.
    Iterative,
}

impl MasterKind {
    /// Name as written in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            MasterKind::Jacobi => "jacobi",
            MasterKind::GaussSeidel => "gauss-seidel",
            MasterKind::Iterative => "iterative",
        }
    }
}

/// How the explicit masters (Jacobi, Gauss-Seidel) hold an input over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Hold {
    /// The newest output sample, held constant (the textbook zero-order hold).
    Sample,
    /// The iterative master's hold rules (force at the step mean, position at its start value,
    /// velocity at the position secant), each value not yet computed in this step predicted by
    /// linear extrapolation from the last two communication points.
    #[default]
    Extrapolated,
}

impl Hold {
    /// Name as written in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Hold::Sample => "sample",
            Hold::Extrapolated => "extrapolated",
        }
    }
}

/// Convergence settings of the iterative master.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Iteration {
    /// Relative tolerance on every coupling value, -.
    pub relative_tolerance: f64,
    /// Absolute tolerance on forces, N.
    pub force_tolerance_n: f64,
    /// Absolute tolerance on positions, m.
    pub position_tolerance_m: f64,
    /// Absolute tolerance on velocities, m/s.
    pub velocity_tolerance_m_s: f64,
    /// Iterations per step before the run fails.
    pub max_iterations: usize,
}

impl Default for Iteration {
    fn default() -> Self {
        Self {
            relative_tolerance: 1e-6,
            force_tolerance_n: 1e-3,
            position_tolerance_m: 1e-8,
            velocity_tolerance_m_s: 1e-5,
            max_iterations: 30,
        }
    }
}
